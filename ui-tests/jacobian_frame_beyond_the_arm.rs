// The Jacobian in link frame 5 of a four-joint SCARA: its link frames are 0 to 4.
use kinestat::catalogue;
use kinestat::robot::JointPositions;
use kinestat::units::m;

fn main() {
    let scara = catalogue::scara(0.4 * m, 0.3 * m).unwrap();
    let _ = scara.jacobian::<5>(&JointPositions::zeros());
}
