// The consistent replacements of `generic_computed_torque_gains_swapped`,
// `generic_null_space_projector_of_rates` and `generic_kinetic_energy_with_dual_metric`:
// controllers generic over any robot, written as the physics reads (issue 26).
use kinestat::catalogue::{self, Panda};
use kinestat::chain::Jacobian;
use kinestat::dimension::{AngularAcceleration, Energy, Frequency, Quantity};
use kinestat::dynamics::{Dynamics, Gravity};
use kinestat::frame::Frame;
use kinestat::inertia::{JointInertia, JointInertiaMatrix};
use kinestat::robot::{JointAccelerations, JointForces, JointPositions, JointRates, Robot};
use kinestat::{units, LinalgError, Matrix};

/// `τ = M (q̈_d + k_d ė + k_p e) + h`, gains in 1/s and 1/s².
fn computed_torque<R: Robot>(
    inertia: &JointInertiaMatrix<R>,
    h: &JointForces<R>,
    e: &JointPositions<R>,
    e_dot: &JointRates<R>,
    q_ddot_d: &JointAccelerations<R>,
    k_p: Quantity<AngularAcceleration>,
    k_d: Quantity<Frequency>,
) -> JointForces<R> {
    *inertia * (*q_ddot_d + *e_dot * k_d + *e * k_p) + *h
}

/// `(I − Jᵀ J̄ᵀ) τ₀`.
fn null_space_torque<R: Robot, F: Frame>(
    j: &Jacobian<R, F>,
    inertia: &JointInertia<R>,
    tau_0: &JointForces<R>,
) -> Result<JointForces<R>, LinalgError> {
    let j_bar = j.weighted_right_inverse(inertia)?;
    Ok((Matrix::identity() - j.transpose() * j_bar.transpose()) * *tau_0)
}

/// `½ |q̇|²_M`.
fn kinetic_energy<R: Robot>(inertia: &JointInertia<R>, q_dot: &JointRates<R>) -> Quantity<Energy> {
    inertia.norm_squared(q_dot) * 0.5
}

fn main() {
    let dynamics = Dynamics::new(catalogue::panda(), &catalogue::panda_bodies(), Gravity::standard())
        .unwrap();
    let q = JointPositions::<Panda>::from_si_fn(|i| 0.1 * i as f64);
    let q_dot = JointRates::<Panda>::from_si_fn(|i| 0.2 - 0.05 * i as f64);
    let inertia = dynamics.joint_inertia(&q).unwrap();
    let h = dynamics.bias_forces(&q, &q_dot).unwrap();
    let tau = computed_torque(
        &dynamics.joint_inertia_matrix(&q).unwrap(),
        &h,
        &JointPositions::zeros(),
        &JointRates::zeros(),
        &JointAccelerations::zeros(),
        100.0 / (units::s * units::s),
        20.0 / units::s,
    );
    assert_eq!(tau, h);
    let j = catalogue::panda().jacobian::<0>(&q).unwrap();
    assert!(null_space_torque(&j, &inertia, &h).is_ok());
    assert!(kinetic_energy(&inertia, &q_dot).si() > 0.0);
}
