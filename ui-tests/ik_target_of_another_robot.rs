// An inverse-kinematics target of the UR5's tool cannot be solved on the Panda.
use kinestat::catalogue::{self, Ur5};
use kinestat::ik::{IkOptions, Target};
use kinestat::nalgebra::Isometry3;
use kinestat::robot::Tool;

fn main() {
    let panda = catalogue::panda();
    let target = Target::<Tool<Ur5>>::pose(&Isometry3::translation(0.4, 0.0, 0.3));
    let _ = panda.inverse_kinematics(&target, &panda.limits().middle(), &IkOptions::default());
}
