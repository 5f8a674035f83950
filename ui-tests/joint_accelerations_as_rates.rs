// Joint accelerations (rad/s²) are not joint rates (rad/s): an integrator step without the
// time step does not compile.
use kinestat::catalogue::{self, Panda};
use kinestat::dynamics::{Dynamics, Gravity};
use kinestat::robot::{JointForces, JointPositions, JointRates};

fn main() {
    let panda = Dynamics::new(catalogue::panda(), &catalogue::panda_bodies(), Gravity::standard()).unwrap();
    let q = JointPositions::<Panda>::zeros();
    let mut q_dot = JointRates::<Panda>::zeros();
    let q_ddot = panda.forward_dynamics(&q, &q_dot, &JointForces::zeros()).unwrap();
    q_dot += q_ddot;
}
