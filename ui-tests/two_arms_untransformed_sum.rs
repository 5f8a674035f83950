// Two SCARAs hold one object: the object's twist from each arm's Jacobian is in that arm's
// base frame, and the two do not meet before each is taken to the shared frame by its G.
use kinestat::catalogue;
use kinestat::joint::Rrrp;
use kinestat::robot::{JointPositions, JointRates};
use kinestat::units::m;

kinestat::robot!(Left: Rrrp);
kinestat::robot!(Right: Rrrp);

fn main() {
    let left = catalogue::scara(0.4 * m, 0.3 * m).unwrap().as_robot::<Left>();
    let right = catalogue::scara(0.4 * m, 0.3 * m).unwrap().as_robot::<Right>();
    let v_left = left.jacobian::<4>(&JointPositions::<Left>::zeros()).unwrap() * JointRates::<Left>::zeros();
    let v_right = right.jacobian::<4>(&JointPositions::<Right>::zeros()).unwrap() * JointRates::<Right>::zeros();
    let _ = v_left - v_right;
}
