// The dynamic-manipulability form (J#)ᵀ M J# (eq. 5.31) is a metric on the tool's twists
// (the operational-space inertia), so its eigensystem is not physical (the seed, after
// eq. 5.31): its entries are kg, kg·m and kg·m².
use kinestat::catalogue::{self, Panda};
use kinestat::dynamics::{Dynamics, Gravity};
use kinestat::robot::JointPositions;

fn main() {
    let panda = Dynamics::new(catalogue::panda(), &catalogue::panda_bodies(), Gravity::standard()).unwrap();
    let q = JointPositions::<Panda>::from_si_array([0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.8]);
    let j = panda.kinematics().jacobian_tool(&q).unwrap();
    let lambda = panda.task_inertia(&q, &j).unwrap();
    let _ = lambda.matrix().symmetric_eigen();
}
