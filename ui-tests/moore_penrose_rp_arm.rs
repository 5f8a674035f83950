// J† of an arm with revolute and prismatic joints: its columns are not commensurate.
use kinestat::catalogue::{self, Scara};
use kinestat::robot::JointPositions;
use kinestat::units::m;

fn main() {
    let chain = catalogue::scara(0.4 * m, 0.3 * m).unwrap();
    let j = chain.jacobian::<0>(&JointPositions::<Scara>::zeros()).unwrap();
    let _ = j.pseudo_inverse_right();
}
