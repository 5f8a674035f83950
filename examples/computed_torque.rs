//! Computed-torque control of a Franka Emika Panda, every vector typed.
//!
//! The controller knows the arm's published inertial parameters
//! ([`catalogue::panda_bodies`]); the simulated arm also carries a 0.73 kg hand on link 7
//! that the controller does not know. The reference is a smooth joint trajectory; the law is
//! `τ = M(q) (q̈_d + K_d ė + K_p e) + h(q, q̇) + g(q)` (eq. 5.16 inverted), the plant is
//! `q̈ = FD(q, q̇, τ)` integrated at 1 kHz. At the end, the operational-space inertia at the
//! tool turns a commanded tool acceleration into the tool wrench it needs.
//!
//! Run: `cargo run --release --example computed_torque`. It asserts the tracking error it
//! prints, so CI runs it as a check.

use kinestat::catalogue::{self, Panda};
use kinestat::dimension::{Angle, Frequency, Prod, Torque};
use kinestat::dynamics::{Dynamics, Gravity};
use kinestat::inertia::RigidBody;
use kinestat::robot::{JointAccelerations, JointForces, JointPositions, JointRates, Tool};
use kinestat::screw::{SpatialAcceleration, Wrench};
use kinestat::units as u;
use kinestat::Quantity;

/// The reference: each joint swings about a home pose, `qₖ(t) = q₀ₖ + Aₖ sin(ω t + φₖ)`.
fn reference(
    t: Quantity<kinestat::dimension::Time>,
) -> (
    JointPositions<Panda>,
    JointRates<Panda>,
    JointAccelerations<Panda>,
) {
    let home = [0.0, -0.4, 0.0, -2.0, 0.0, 1.8, 0.8];
    let omega = 2.0 * u::rad / u::s;
    let amplitude = 0.3 * u::rad;
    let phase = |k: usize| 0.7 * k as f64 * u::rad;
    let angle = |k: usize| (omega * t + phase(k)).value_in(u::rad);
    let q = JointPositions::from_si_fn(|k| home[k] + (amplitude * angle(k).sin()).si());
    let q_dot = JointRates::from_si_fn(|k| (amplitude * omega * angle(k).cos()).si());
    let q_ddot =
        JointAccelerations::from_si_fn(|k| (-(amplitude * omega * omega) * angle(k).sin()).si());
    (q, q_dot, q_ddot)
}

fn main() {
    let model = Dynamics::new(
        catalogue::panda(),
        &catalogue::panda_bodies(),
        Gravity::standard(),
    )
    .expect("the published parameters are a body each");
    // The simulated arm: the same, with Franka's hand (example-robot-data's panda_hand
    // inertial, 0.73 kg, 0.107 m beyond frame 7 along z) on link 7.
    let mut bodies = catalogue::panda_bodies();
    let hand = RigidBody::new(
        0.73 * u::kg,
        [-0.01 * u::m, 0.0 * u::m, (0.107 + 0.03) * u::m],
        [0.001, 0.0025, 0.0017].map(|i| i * u::kg * u::m * u::m),
    );
    bodies[6] = bodies[6].combined(&hand);
    let plant = Dynamics::new(catalogue::panda(), &bodies, Gravity::standard()).expect("a body");

    let exact = track(&model, &model);
    let (with_hand, peak_torque, q) = track(&model, &plant);
    println!(
        "tracking error after 0.5 s: {:.2e} rad with the exact model, {:.2e} rad with an unmodelled 0.73 kg hand (peak torque {:.1} N·m)",
        exact.0.value_in(u::rad),
        with_hand.value_in(u::rad),
        peak_torque.value_in(u::N * u::m)
    );
    assert!(
        exact.0.value_in(u::rad) < 1e-3,
        "tracking error {}",
        exact.0
    );
    assert!(
        with_hand.value_in(u::rad) < 2e-2,
        "tracking error {with_hand}"
    );
    assert!(with_hand > exact.0 * 2.0, "the unmodelled hand must show");

    // Operational space: the tool wrench that gives the tool a commanded acceleration, and
    // the joint torques that exert it, `τ = Jᵀ Λ A` (Khatib), at the final configuration.
    let j = model.kinematics().jacobian_tool(&q).expect("finite q");
    let lambda = model
        .task_inertia(&q, &j)
        .expect("the Panda is not singular here");
    let a = SpatialAcceleration::<Tool<Panda>>::from_si_array([0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
    let wrench: Wrench<Tool<Panda>> = *lambda.matrix() * a;
    let tau_task: JointForces<Panda> = j.transpose() * wrench;
    println!(
        "1 m/s² of the tool along its z takes {:.3} N there, and joint torques {}",
        wrench.get::<2>().value_in(u::N),
        tau_task
    );
}

/// Runs the controller (built on `model`) against `plant` for 2 s at 1 kHz: the largest joint
/// error after the first 0.5 s, the largest joint torque, and the final configuration.
fn track(
    model: &Dynamics<Panda>,
    plant: &Dynamics<Panda>,
) -> (Quantity<Angle>, Quantity<Torque>, JointPositions<Panda>) {
    // Critically damped error dynamics with a 10 Hz natural frequency.
    let natural: Quantity<Frequency> = 10.0 * u::Hz * (2.0 * core::f64::consts::PI);
    let k_p: Quantity<Prod<Frequency, Frequency>> = natural * natural;
    let k_d: Quantity<Frequency> = 2.0 * natural;

    let dt = 1.0 * u::ms;
    let (mut q, mut q_dot, _) = reference(0.0 * u::s);
    let mut worst = Quantity::<Angle>::from_si(0.0);
    let mut peak_torque = Quantity::<Torque>::from_si(0.0);
    for step in 0..2000 {
        let t = dt * step as f64;
        let (q_d, q_dot_d, q_ddot_d) = reference(t);
        // The reference acceleration: rad/s² + 1/s · rad/s + 1/s² · rad.
        let q_ddot_ref: JointAccelerations<Panda> =
            q_ddot_d + (q_dot_d - q_dot) * k_d + (q_d - q) * k_p;
        let mass = model.joint_inertia(&q).expect("M(q) is positive definite");
        let tau: JointForces<Panda> =
            *mass.matrix() * q_ddot_ref + model.bias_forces(&q, &q_dot).expect("finite state");
        for k in 0..7 {
            peak_torque = peak_torque.max(Quantity::from_si(tau.as_si()[k].abs()));
        }
        // The plant, semi-implicit Euler.
        let q_ddot: JointAccelerations<Panda> = plant
            .forward_dynamics(&q, &q_dot, &tau)
            .expect("finite state");
        q_dot += q_ddot * dt;
        q += q_dot * dt;
        if step >= 500 {
            let (q_d, _, _) = reference(t + dt);
            for k in 0..7 {
                worst = worst.max(Quantity::from_si((q.as_si()[k] - q_d.as_si()[k]).abs()));
            }
        }
    }
    (worst, peak_torque, q)
}
