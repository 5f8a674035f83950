// The consistent replacements of the IK rejections: a target of the robot's own tool in its
// base, tolerances as a length and an angle, a world target moved into the base first.
use kinestat::catalogue::{self, Panda};
use kinestat::ik::{IkOptions, Target};
use kinestat::nalgebra::Isometry3;
use kinestat::robot::{JointPositions, Tool};
use kinestat::units::{mm, rad};

fn main() {
    let panda = catalogue::panda();
    let q = JointPositions::<Panda>::from_si_array([0.2, -0.4, 0.1, -2.0, 0.1, 1.7, 0.6]);
    let world_from_base = Isometry3::translation(1.0, 0.5, 0.8);
    let goal_in_world = world_from_base * panda.tool_pose(&q).unwrap();
    let goal_in_base = world_from_base.inverse() * goal_in_world;
    let options = IkOptions::<Panda>::default().tolerances(0.01 * mm, 1e-5 * rad);
    let solution = panda
        .inverse_kinematics(&Target::<Tool<Panda>>::pose(&goal_in_base), &panda.limits().middle(), &options)
        .unwrap();
    assert!(solution.position_error <= 0.01 * mm);
}
