// The SCARA's Jacobian cannot take the RRRP-2's joint rates: same joint list, other robot.
use kinestat::catalogue::{self, Rrrp2, Scara};
use kinestat::robot::{JointPositions, JointRates};
use kinestat::units::m;

fn main() {
    let scara = catalogue::scara(0.4 * m, 0.3 * m).unwrap();
    let j = scara.jacobian::<0>(&JointPositions::<Scara>::zeros()).unwrap();
    let _ = j * JointRates::<Rrrp2>::zeros();
}
