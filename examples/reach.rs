//! A Franka Panda with its flange moved through a list of poses by inverse kinematics
//! (`kinestat::ik`): each solve starts from the last answer, and prints how far the flange is
//! from its target — in metres and in radians, apart, as the solver judges them — and how far
//! the joints moved. Every answer is within the Panda's joint limits, and is checked here by
//! forward kinematics.
//!
//! `cargo run --release --example reach`

use kinestat::catalogue::{self, Panda};
use kinestat::ik::{IkOptions, Target};
use kinestat::nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use kinestat::robot::{JointPositions, Tool};
use kinestat::units as u;

fn main() {
    // The flange is 0.107 m beyond link frame 7.
    let panda = catalogue::panda()
        .with_tool(Isometry3::translation(0.0, 0.0, 0.107))
        .expect("a finite tool");
    // Tool pointing down (x of the flange along the base's x), at points of a square over a
    // table, then one turned 45° about the vertical.
    let down = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI);
    let poses = [
        (0.45, -0.2, 0.3, 0.0),
        (0.45, 0.2, 0.3, 0.0),
        (0.65, 0.2, 0.3, 0.0),
        (0.65, -0.2, 0.3, 0.0),
        (0.55, 0.0, 0.15, 45.0),
    ]
    .map(|(x, y, z, turn)| {
        let about_z = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), (turn * u::deg).si());
        Isometry3::from_parts(Translation3::new(x, y, z), about_z * down)
    });
    // Tighter than the default 10 µm and 10 µrad, in the units the task is thought in; restarts
    // counted, not timed, so a debug build or a busy machine gives the same answers.
    let options = IkOptions::<Panda>::default()
        .tolerances(1.0 * (1e-3 * u::mm), 1e-6 * u::rad)
        .budget(None)
        .attempts(200);
    let mut q: JointPositions<Panda> = panda.limits().middle();
    println!("pose  position error  orientation error  largest joint step  iterations");
    for (k, goal) in poses.iter().enumerate() {
        let target = Target::<Tool<Panda>>::pose(goal);
        let solution = match panda.inverse_kinematics(&target, &q, &options) {
            Ok(solution) => solution,
            Err(e) => panic!("pose {k}: {e}"),
        };
        // Checked apart from the solver: the flange's pose at the answer.
        let reached = panda.tool_pose(&solution.joints).expect("finite joints");
        let distance = (reached.translation.vector - goal.translation.vector).norm() * u::m;
        let angle = reached.rotation.angle_to(&goal.rotation) * u::rad;
        assert!(distance <= 1e-3 * u::mm && angle <= 1e-6 * u::rad);
        assert!(panda.limits().contains(&solution.joints));
        // Angles are dimensionless quantities: printed with their unit by hand.
        let motion = (solution.joints.into_si() - q.into_si()).amax();
        println!(
            "{k:>4}  {:>14.3e}  {:>13.3e} rad  {:>14.3} rad  {:>10}",
            distance,
            angle.si(),
            motion,
            solution.iterations
        );
        q = solution.joints;
    }
}
