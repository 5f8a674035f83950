// The consistent counterparts of the dynamics' compile-fail tests: a wrist wrench moved to
// the base by A = G⁻ᵀ before it is applied, each arm's torques kept to its own joints, the
// inertia measuring twists, the operational-space inertia used as a metric, and an Euler step
// that multiplies accelerations by a time.
use kinestat::catalogue::{self, Panda};
use kinestat::dynamics::{Dynamics, Gravity, LinkWrenches};
use kinestat::frame::TwistTransform;
use kinestat::robot::{Base, JointForces, JointPositions, JointRates, Link};
use kinestat::screw::{Twist, Wrench};
use kinestat::units::{ms, N};

fn main() {
    let panda = Dynamics::new(catalogue::panda(), &catalogue::panda_bodies(), Gravity::standard()).unwrap();
    let q = JointPositions::<Panda>::from_si_array([0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.8]);
    let sensed = Wrench::<Link<Panda, 7>>::new([0.0 * N, 0.0 * N, -5.0 * N], [0.0 * N * kinestat::units::m; 3]);
    let pose = panda.kinematics().link_pose(7, &q).unwrap();
    let a = TwistTransform::<Link<Panda, 7>, Base<Panda>>::from_pose(&pose).wrench_transform();
    let mut external: LinkWrenches<Panda> = [Wrench::zeros(); 7];
    external[6] = a * sensed;
    let mut q_dot = JointRates::<Panda>::zeros();
    let tau: JointForces<Panda> = panda.gravity_forces(&q).unwrap();
    let q_ddot = panda.forward_dynamics_with(&q, &q_dot, &tau, &external).unwrap();
    q_dot += q_ddot * (1.0 * ms);
    // Each arm with its own bodies; another arm of the same model takes them by `as_robot`.
    kinestat::robot!(Second: kinestat::joint::R7);
    let second = Dynamics::new(
        catalogue::panda().as_robot::<Second>(),
        &catalogue::panda_bodies().as_robot::<Second>(),
        Gravity::standard(),
    );
    assert!(second.is_ok());
    let body = catalogue::panda_bodies()[6].spatial_inertia::<Link<Panda, 7>>();
    let twist = Twist::<Link<Panda, 7>>::zeros();
    let _momentum = body * twist;
    let _energy = body.metric().unwrap().norm_squared(&twist);
    let j = panda.kinematics().jacobian_tool(&q).unwrap();
    let lambda = panda.task_inertia(&q, &j).unwrap();
    let _twice_the_kinetic_energy = lambda.norm_squared(&(j * q_dot));
}
