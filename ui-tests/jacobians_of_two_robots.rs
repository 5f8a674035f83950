// The Jacobians of two arms in "their" frame 2 are matrices of different spaces.
use kinestat::catalogue::{self, Rrrp2, Scara};
use kinestat::robot::JointPositions;
use kinestat::units::m;

fn main() {
    let scara = catalogue::scara(0.4 * m, 0.3 * m).unwrap();
    let rrrp2 = catalogue::rrrp2(0.3 * m, 1.0 * m).unwrap();
    let j_scara = scara.jacobian::<2>(&JointPositions::<Scara>::zeros()).unwrap();
    let j_rrrp2 = rrrp2.jacobian::<2>(&JointPositions::<Rrrp2>::zeros()).unwrap();
    let _ = j_scara + j_rrrp2;
}
