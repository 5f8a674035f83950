// A target given in a world frame is not a pose of the robot's own frame: it must first be
// moved into the robot's base.
use kinestat::catalogue;
use kinestat::ik::{IkOptions, Target};
use kinestat::nalgebra::Isometry3;

kinestat::frame!(World);

fn main() {
    let panda = catalogue::panda();
    let target = Target::<World>::pose(&Isometry3::translation(0.4, 0.0, 0.3));
    let _ = panda.inverse_kinematics(&target, &panda.limits().middle(), &IkOptions::default());
}
