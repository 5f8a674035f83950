//! Inverse and forward dynamics against oracles that do not come from kinestat:
//!
//! - Pinocchio 4.1 (`pin` from PyPI) on Corke's PUMA 560 and on the published URDFs of the
//!   Panda and the UR5 (example-robot-data 6.0), computed once by
//!   `tests/data/scripts/dynamics_reference.py` into `tests/data/dynamics_reference.json`:
//!   `rnea`, `computeGeneralizedGravity`, `crba` and `aba`;
//! - the closed form of the planar 2R arm (Spong, Hutchinson & Vidyasagar, *Robot Modeling
//!   and Control*, §7.4);
//! - the laws of mechanics: `ID(q, 0, q̈) − ID(q, 0, 0) = M q̈`, `Ṁ − 2C` skew-symmetric, the
//!   energy balance `d/dt (T + U) = q̇ᵀτ`, `FD(ID(q̈)) = q̈`, `g = ∂U/∂q`, and the invariance of
//!   `τ` under a change of the base frame and of the length unit.

use kinestat::catalogue::{self, Panda, Puma560, Ur5};
use kinestat::chain::{Convention, DhRow, SerialChain};
use kinestat::dynamics::{Dynamics, DynamicsError, Gravity, LinkWrenches};
use kinestat::inertia::{Bodies, InertiaError, RigidBody};
use kinestat::joint::{Rr, Rrrp};
use kinestat::robot::{Base, JointAccelerations, JointForces, JointPositions, JointRates, Robot};
use kinestat::screw::Wrench;
use kinestat::typelevel::{MatrixStorage, VectorStorage};
use kinestat::units::{kg, m, mm, rad, s, J, N, W};
use kinestat::{Coordinates, Quantity};
use serde_json::Value;

fn reference() -> Value {
    serde_json::from_str(include_str!("data/dynamics_reference.json")).unwrap()
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// Pinocchio's gravity, (0, 0, −9.81) m/s².
fn pinocchio_gravity<R: Robot>() -> Gravity<Base<R>> {
    Gravity::down(9.81 * m / s / s)
}

fn close(a: &[f64], b: &[f64], tolerance: f64, what: &str) {
    let scale = b.iter().fold(1.0_f64, |acc, x| acc.max(x.abs()));
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        assert!(
            (x - y).abs() <= tolerance * scale,
            "{what}[{k}]: kinestat {x}, Pinocchio {y}"
        );
    }
}

fn against_pinocchio<R: Robot, K: kinestat::dynamics::Kinematics<R>>(
    arm: &Dynamics<R, K>,
    name: &str,
) {
    let data = reference();
    let cases = data["arms"][name].as_array().unwrap();
    assert!(cases.len() >= 4);
    for case in cases {
        let q = JointPositions::<R>::from_si_fn(|k| numbers(&case["q"])[k]);
        let v = JointRates::<R>::from_si_fn(|k| numbers(&case["v"])[k]);
        let a = JointAccelerations::<R>::from_si_fn(|k| numbers(&case["a"])[k]);
        let tau = arm.inverse_dynamics(&q, &v, &a).unwrap();
        close(tau.as_si().as_slice(), &numbers(&case["tau"]), 1e-9, "rnea");
        let g = arm.gravity_forces(&q).unwrap();
        close(
            g.as_si().as_slice(),
            &numbers(&case["gravity"]),
            1e-9,
            "gravity",
        );
        let mass = arm.joint_inertia(&q).unwrap();
        let flat: Vec<f64> = case["inertia"]
            .as_array()
            .unwrap()
            .iter()
            .flat_map(numbers)
            .collect();
        let n = kinestat::robot::joint_count::<R>();
        let ours: Vec<f64> = (0..n * n)
            .map(|k| mass.matrix().as_si().get(k / n, k % n).unwrap())
            .collect();
        close(&ours, &flat, 1e-9, "crba");
        let tau_in = JointForces::<R>::from_si_fn(|k| numbers(&case["tau_in"])[k]);
        let q_ddot = arm.forward_dynamics(&q, &v, &tau_in).unwrap();
        close(
            q_ddot.as_si().as_slice(),
            &numbers(&case["aba"]),
            1e-8,
            "aba",
        );
    }
}

#[test]
fn puma560_of_corke_matches_pinocchio_rnea_crba_aba() {
    let arm = Dynamics::new(
        catalogue::puma560(),
        &catalogue::puma560_bodies(),
        pinocchio_gravity::<Puma560>(),
    )
    .unwrap();
    against_pinocchio(&arm, "puma560");
}

#[test]
fn panda_urdf_inertials_match_pinocchio_rnea_crba_aba() {
    let arm = Dynamics::new(
        catalogue::panda(),
        &catalogue::panda_bodies(),
        pinocchio_gravity::<Panda>(),
    )
    .unwrap();
    against_pinocchio(&arm, "panda");
}

#[test]
fn ur5_urdf_inertials_in_dh_frames_match_pinocchio_rnea_crba_aba() {
    let arm = Dynamics::new(
        catalogue::ur5(),
        &catalogue::ur5_bodies(),
        pinocchio_gravity::<Ur5>(),
    )
    .unwrap();
    against_pinocchio(&arm, "ur5");
}

/// The URDF reader's `<inertial>` elements and its product-of-exponentials chain, against
/// Pinocchio's own URDF reader on the same files (`tests/data/*_inertial.urdf`, the URDFs of
/// example-robot-data without meshes).
#[cfg(feature = "urdf")]
#[test]
fn urdf_inertials_of_the_ur5_and_panda_match_pinocchio_on_the_same_urdfs() {
    use kinestat::urdf::UrdfChain;
    kinestat::robot!(Ur5Urdf: kinestat::joint::R6);
    kinestat::robot!(PandaUrdf: kinestat::joint::R7);
    let ur5 = UrdfChain::<Ur5Urdf>::from_urdf_str(
        include_str!("data/ur5_inertial.urdf"),
        "base_link",
        "ee_link",
    )
    .unwrap();
    let bodies = ur5.bodies();
    assert_eq!(bodies[1].mass().value_in(kg), 8.393);
    let ur5 = Dynamics::new(ur5, &bodies, pinocchio_gravity::<Ur5Urdf>()).unwrap();
    against_pinocchio(&ur5, "ur5");
    // The Panda's arm alone (the reference without hand and fingers): the file with the hand's
    // joint taken out, so that nothing hangs on link 8.
    let text = include_str!("data/panda_inertial.urdf");
    let start = text.find(r#"<joint name="panda_hand_joint""#).unwrap();
    let end = start + text[start..].find("</joint>").unwrap() + "</joint>".len();
    let arm_only = format!("{}{}", &text[..start], &text[end..]);
    let panda =
        UrdfChain::<PandaUrdf>::from_urdf_str(&arm_only, "panda_link0", "panda_link8").unwrap();
    let bodies = panda.bodies();
    let panda = Dynamics::new(panda, &bodies, pinocchio_gravity::<PandaUrdf>()).unwrap();
    against_pinocchio(&panda, "panda");
}

/// Issue 25: a URDF robot as a whole model. The Panda with its hand, grasp frame and fingers,
/// the finger joints locked at 0.02 m, against Pinocchio's `buildReducedModel` of the same file
/// with the same joints locked: everything that hangs on link 7 is folded into its body, off
/// the path to the tip as well as on it, so the chain to the flange and the chain to the grasp
/// frame have the same dynamics.
#[cfg(feature = "urdf")]
#[test]
fn the_panda_with_its_hand_and_locked_fingers_matches_pinocchios_reduced_model() {
    use kinestat::urdf::{UrdfChain, UrdfError};
    kinestat::robot!(PandaUrdf: kinestat::joint::R7);
    let text = include_str!("data/panda_inertial.urdf");
    let opening = reference()["finger_opening"].as_f64().unwrap();
    let locked = [
        ("panda_finger_joint1", opening),
        ("panda_finger_joint2", opening),
    ];
    for tip in ["panda_link8", "panda_hand", "panda_hand_tcp"] {
        let chain = UrdfChain::<PandaUrdf>::from_urdf_str_locked(text, "panda_link0", tip, &locked)
            .unwrap();
        let bodies = chain.bodies();
        // Link 7 carries 0.735522 kg, the hand 0.73 kg, each finger 0.015 kg.
        let total = bodies[6].mass().value_in(kg);
        assert!(
            (total - (0.735522 + 0.73 + 0.03)).abs() < 1e-12,
            "{tip}: {total}"
        );
        let arm = Dynamics::new(chain, &bodies, pinocchio_gravity::<PandaUrdf>()).unwrap();
        against_pinocchio(&arm, "panda_hand");
    }
    // Without locking, the fingers move on their own and are not part of the chain's bodies.
    let free = UrdfChain::<PandaUrdf>::from_urdf_str(text, "panda_link0", "panda_link8").unwrap();
    let hand_only = free.bodies()[6].mass().value_in(kg);
    assert!((hand_only - (0.735522 + 0.73)).abs() < 1e-12);
    // A name that is not a joint, or a value that is not finite, is an error.
    assert_eq!(
        UrdfChain::<PandaUrdf>::from_urdf_str_locked(
            text,
            "panda_link0",
            "panda_link8",
            &[("thumb", 0.0)]
        )
        .unwrap_err(),
        UrdfError::NoJoint("thumb".into())
    );
    assert!(matches!(
        UrdfChain::<PandaUrdf>::from_urdf_str_locked(
            text,
            "panda_link0",
            "panda_link8",
            &[("panda_finger_joint1", f64::NAN)]
        ),
        Err(UrdfError::NotFinite { .. })
    ));
    // Locking a joint of the path takes it out of the chain: six joints are left.
    kinestat::robot!(SixOfPanda: kinestat::joint::R6);
    let six = UrdfChain::<SixOfPanda>::from_urdf_str_locked(
        text,
        "panda_link0",
        "panda_link8",
        &[("panda_joint7", 0.5)],
    )
    .unwrap();
    let q7 = JointPositions::<PandaUrdf>::from_si_array([0.1, -0.3, 0.2, -1.5, 0.4, 1.2, 0.5]);
    let q6 = JointPositions::<SixOfPanda>::from_si_array([0.1, -0.3, 0.2, -1.5, 0.4, 1.2]);
    let seven = UrdfChain::<PandaUrdf>::from_urdf_str(text, "panda_link0", "panda_link8").unwrap();
    let (a, b) = (seven.forward_kinematics(&q7), six.forward_kinematics(&q6));
    assert!((a.translation.vector - b.translation.vector).norm() < 1e-12);
    assert!(a.rotation.angle_to(&b.rotation) < 1e-12);
}

kinestat::robot!(Planar2r: Rr);

/// The planar 2R arm of Spong et al. §7.4.1 (links of length `l`, centres of mass at `l_c`
/// along them, moments `I` about the centres), gravity along −y of the base.
fn planar_2r(l: [f64; 2], lc: [f64; 2], mass: [f64; 2], moment: [f64; 2]) -> Dynamics<Planar2r> {
    let rows = [0, 1].map(|k| DhRow::revolute(0.0 * m, l[k] * m, 0.0 * rad, 0.0 * rad));
    let chain = SerialChain::<Planar2r>::new(Convention::Standard, rows).unwrap();
    // DH frame k sits at the far end of link k: the centre of mass is at x = l_c − l.
    let bodies = [0, 1].map(|k| {
        RigidBody::new(
            mass[k] * kg,
            [(lc[k] - l[k]) * m, 0.0 * m, 0.0 * m],
            [0.01, 0.01, moment[k]].map(|i| i * kg * m * m),
        )
    });
    let g = 9.81 * m / s / s;
    Dynamics::new(
        chain,
        &Bodies::new(bodies),
        Gravity::new([0.0 * m / s / s, -1.0 * g, 0.0 * m / s / s]),
    )
    .unwrap()
}

/// Spong, Hutchinson & Vidyasagar eq. 7.87–7.91: `d₁₁, d₁₂, d₂₂`, the Christoffel terms
/// `h = −m₂ l₁ l_c2 sin q₂` and the gravity terms `φ₁, φ₂`.
#[test]
fn planar_2r_matches_the_closed_form_of_spong() {
    let (l, lc, mass, moment) = ([1.0, 0.8], [0.6, 0.3], [3.0, 2.0], [0.25, 0.1]);
    let arm = planar_2r(l, lc, mass, moment);
    let g = 9.81;
    for (q1, q2, v1, v2, a1, a2) in [
        (0.7, 0.4, 0.3, -1.1, 0.5, 2.0),
        (-1.2, 2.1, -0.8, 0.6, -1.5, 0.2),
        (0.0, 0.0, 1.0, 1.0, 0.0, 0.0),
    ] {
        let q = JointPositions::<Planar2r>::from_si_array([q1, q2]);
        let v = JointRates::<Planar2r>::from_si_array([v1, v2]);
        let a = JointAccelerations::<Planar2r>::from_si_array([a1, a2]);
        let tau = arm.inverse_dynamics(&q, &v, &a).unwrap();
        let (m1, m2) = (mass[0], mass[1]);
        let (l1, lc1, lc2) = (l[0], lc[0], lc[1]);
        let c2 = q2.cos();
        let d11 = m1 * lc1 * lc1
            + m2 * (l1 * l1 + lc2 * lc2 + 2.0 * l1 * lc2 * c2)
            + moment[0]
            + moment[1];
        let d12 = m2 * (lc2 * lc2 + l1 * lc2 * c2) + moment[1];
        let d22 = m2 * lc2 * lc2 + moment[1];
        let h = -m2 * l1 * lc2 * q2.sin();
        let phi1 = (m1 * lc1 + m2 * l1) * g * q1.cos() + m2 * lc2 * g * (q1 + q2).cos();
        let phi2 = m2 * lc2 * g * (q1 + q2).cos();
        let tau1 = d11 * a1 + d12 * a2 + h * v2 * v2 + 2.0 * h * v1 * v2 + phi1;
        let tau2 = d12 * a1 + d22 * a2 - h * v1 * v1 + phi2;
        let ours = tau.as_si();
        assert!(
            (ours[0] - tau1).abs() < 1e-12 * tau1.abs().max(1.0),
            "{ours} vs {tau1}"
        );
        assert!(
            (ours[1] - tau2).abs() < 1e-12 * tau2.abs().max(1.0),
            "{ours} vs {tau2}"
        );
    }
}

fn panda() -> Dynamics<Panda> {
    Dynamics::new(
        catalogue::panda(),
        &catalogue::panda_bodies(),
        Gravity::standard(),
    )
    .unwrap()
}

fn panda_state() -> (
    JointPositions<Panda>,
    JointRates<Panda>,
    JointAccelerations<Panda>,
) {
    (
        JointPositions::from_si_array([0.3, -0.7, 0.5, -1.9, 0.4, 1.6, -0.8]),
        JointRates::from_si_array([0.4, -0.3, 0.9, 0.2, -1.1, 0.6, 1.3]),
        JointAccelerations::from_si_array([1.0, -2.0, 0.5, 0.3, 2.5, -1.0, 0.7]),
    )
}

/// eq. 5.16 is linear in `q̈` with coefficient `M(q)`.
#[test]
fn inverse_dynamics_is_affine_in_acceleration_with_the_crba_inertia() {
    let arm = panda();
    let (q, _, a) = panda_state();
    let zero = JointRates::<Panda>::zeros();
    let tau = arm.inverse_dynamics(&q, &zero, &a).unwrap();
    let g = arm
        .inverse_dynamics(&q, &zero, &JointAccelerations::zeros())
        .unwrap();
    let mass = arm.joint_inertia(&q).unwrap();
    let m_a: JointForces<Panda> = *mass.matrix() * a;
    let diff = (tau - g - m_a).as_si().norm();
    assert!(diff < 1e-12 * m_a.as_si().norm(), "{diff}");
    // and g(q) is the same from both entry points.
    assert_eq!(g, arm.gravity_forces(&q).unwrap());
}

/// `FD(q, q̇, ID(q, q̇, q̈)) = q̈` and back, for every arm with published parameters.
#[test]
fn forward_dynamics_inverts_inverse_dynamics() {
    let arm = panda();
    let (q, v, a) = panda_state();
    let tau = arm.inverse_dynamics(&q, &v, &a).unwrap();
    let back = arm.forward_dynamics(&q, &v, &tau).unwrap();
    assert!((back - a).as_si().norm() < 1e-10 * a.as_si().norm());
    let tau_back = arm.inverse_dynamics(&q, &v, &back).unwrap();
    assert!((tau_back - tau).as_si().norm() < 1e-10 * tau.as_si().norm());
}

/// The coefficient matrix `C(q, q̇)` of `h = C q̇` is `Ċ`-free: with `Ṁ` by central
/// differences along `q̇` and `C` by differences of `h` (Christoffel symbols from `M`), the
/// matrix `Ṁ − 2C` is skew-symmetric, i.e. `xᵀ (Ṁ − 2C) x = 0` for every `x` — checked as
/// `q̇ᵀ Ṁ q̇ = 2 q̇ᵀ h(q, q̇)` (the power of the Coriolis forces is half the rate of `M`).
#[test]
fn coriolis_power_is_half_the_rate_of_the_inertia() {
    let arm = panda();
    let (q, v, _) = panda_state();
    let dt = 1e-6;
    let step = |sign: f64| -> JointPositions<Panda> {
        JointPositions::from_si_fn(|k| q.as_si()[k] + sign * dt * v.as_si()[k])
    };
    let m_plus = *arm.joint_inertia(&step(1.0)).unwrap().matrix().as_si();
    let m_minus = *arm.joint_inertia(&step(-1.0)).unwrap().matrix().as_si();
    let m_dot = (m_plus - m_minus) / (2.0 * dt);
    let lhs = (v.as_si().transpose() * m_dot * v.as_si())[(0, 0)];
    let h = arm.coriolis_forces(&q, &v).unwrap();
    let rhs = 2.0 * v.pair(&h).value_in(W);
    assert!(
        (lhs - rhs).abs() < 1e-6 * lhs.abs().max(1.0),
        "{lhs} vs {rhs}"
    );
}

/// `Ṁ − 2C` skew-symmetric as a matrix: `C` from the Christoffel symbols of `M`,
/// `C_kj = Σᵢ ½ (∂M_kj/∂qᵢ + ∂M_ki/∂q_j − ∂M_ij/∂q_k) q̇ᵢ`, all derivatives by central
/// differences of the CRBA; and `C q̇` equals the RNEA's `h(q, q̇)`.
#[test]
fn inertia_rate_minus_twice_coriolis_is_skew_symmetric() {
    let arm = panda();
    let (q, v, _) = panda_state();
    let n = 7;
    let dt = 1e-6;
    let dm: Vec<nalgebra::SMatrix<f64, 7, 7>> = (0..n)
        .map(|i| {
            let shifted = |sign: f64| {
                let p = JointPositions::<Panda>::from_si_fn(|k| {
                    q.as_si()[k] + if k == i { sign * dt } else { 0.0 }
                });
                *arm.joint_inertia(&p).unwrap().matrix().as_si()
            };
            (shifted(1.0) - shifted(-1.0)) / (2.0 * dt)
        })
        .collect();
    let qd = v.as_si();
    let c = nalgebra::SMatrix::<f64, 7, 7>::from_fn(|k, j| {
        (0..n)
            .map(|i| 0.5 * (dm[i][(k, j)] + dm[j][(k, i)] - dm[k][(i, j)]) * qd[i])
            .sum()
    });
    let m_dot: nalgebra::SMatrix<f64, 7, 7> = (0..n).map(|i| dm[i] * qd[i]).sum();
    let n_matrix = m_dot - 2.0 * c;
    let skew = (n_matrix + n_matrix.transpose()).norm();
    assert!(skew < 1e-6 * m_dot.norm(), "{skew}");
    let h = arm.coriolis_forces(&q, &v).unwrap();
    assert!((c * qd - h.as_si()).norm() < 1e-6 * h.as_si().norm());
}

/// `g(q) = ∂U/∂q` with `U` the potential energy of gravity.
#[test]
fn gravity_forces_are_the_gradient_of_the_potential_energy() {
    let arm = panda();
    let (q, _, _) = panda_state();
    let g = arm.gravity_forces(&q).unwrap();
    let dq = 1e-6;
    for i in 0..7 {
        let shifted = |sign: f64| {
            let p = JointPositions::<Panda>::from_si_fn(|k| {
                q.as_si()[k] + if k == i { sign * dq } else { 0.0 }
            });
            arm.potential_energy(&p).unwrap().value_in(J)
        };
        let du = (shifted(1.0) - shifted(-1.0)) / (2.0 * dq);
        assert!(
            (du - g.as_si()[i]).abs() < 1e-6,
            "joint {i}: {du} vs {}",
            g.as_si()[i]
        );
    }
}

/// Energy balance along a simulated trajectory: `T + U` changes by the work of the joint
/// forces, `∫ q̇ᵀτ dt` (fourth-order Runge–Kutta on `FD`, 1 ms steps for 0.5 s).
#[test]
fn energy_balance_along_a_simulated_trajectory() {
    let arm = panda();
    let (mut q, mut v, _) = panda_state();
    let tau_of = |t: f64| -> JointForces<Panda> {
        JointForces::from_si_fn(|k| 2.0 * (3.0 * t + k as f64).sin())
    };
    let energy = |q: &JointPositions<Panda>, v: &JointRates<Panda>| {
        (arm.kinetic_energy(q, v).unwrap() + arm.potential_energy(q).unwrap()).value_in(J)
    };
    let start = energy(&q, &v);
    let dt = 1e-3;
    let mut work = 0.0;
    let power = |v: &JointRates<Panda>, t: f64| v.pair(&tau_of(t)).value_in(W);
    for step in 0..500 {
        let t = step as f64 * dt;
        let f = |q: &JointPositions<Panda>, v: &JointRates<Panda>, t: f64| {
            arm.forward_dynamics(q, v, &tau_of(t)).unwrap()
        };
        let h = dt * s;
        let k1v = f(&q, &v, t);
        let k1q = v;
        let k2v = f(&(q + k1q * (h / 2.0)), &(v + k1v * (h / 2.0)), t + dt / 2.0);
        let k2q = v + k1v * (h / 2.0);
        let k3v = f(&(q + k2q * (h / 2.0)), &(v + k2v * (h / 2.0)), t + dt / 2.0);
        let k3q = v + k2v * (h / 2.0);
        let k4v = f(&(q + k3q * h), &(v + k3v * h), t + dt);
        let k4q = v + k3v * h;
        // Simpson's rule for the work, with the RK4 stages' rates.
        work += dt / 6.0
            * (power(&k1q, t)
                + 2.0 * power(&k2q, t + dt / 2.0)
                + 2.0 * power(&k3q, t + dt / 2.0)
                + power(&k4q, t + dt));
        q += (k1q + k2q * 2.0 + k3q * 2.0 + k4q) * (h / 6.0);
        v += (k1v + k2v * 2.0 + k3v * 2.0 + k4v) * (h / 6.0);
    }
    let end = energy(&q, &v);
    assert!(
        (end - start - work).abs() < 1e-6 * work.abs().max(1.0),
        "ΔE = {}, work = {work}",
        end - start
    );
}

/// Joint forces do not depend on where the base frame is, once gravity is expressed in it:
/// the same arm mounted in a frame moved and turned (an extra fixed first link, i.e. a
/// constant offset in the first DH row, with gravity turned with it) needs the same τ.
#[test]
fn joint_forces_do_not_depend_on_the_base_frame() {
    kinestat::robot!(Turned: kinestat::joint::R7);
    let arm = panda();
    let (q, v, a) = panda_state();
    let tau = arm.inverse_dynamics(&q, &v, &a).unwrap();
    // Turn the base by 0.9 rad about z and lift it by 0.25 m: gravity (along −z) is the same
    // in the new base; the first modified-DH row absorbs the offset.
    let mut rows = arm.kinematics().rows().to_vec();
    rows[0].theta += 0.9 * rad;
    rows[0].d += 0.25 * m;
    let rows: [DhRow; 7] = rows.try_into().unwrap();
    let turned = Dynamics::new(
        SerialChain::<Turned>::new(Convention::Modified, rows).unwrap(),
        &catalogue::panda_bodies().as_robot(),
        Gravity::standard(),
    )
    .unwrap();
    let tau2 = turned
        .inverse_dynamics(
            &JointPositions::from_si(*q.as_si()),
            &JointRates::from_si(*v.as_si()),
            &JointAccelerations::from_si(*a.as_si()),
        )
        .unwrap();
    assert!((tau2.as_si() - tau.as_si()).norm() < 1e-12 * tau.as_si().norm());
    // Gravity given in a world frame tilted against the base: expressed in the base by G.
    kinestat::frame!(World);
    let g_world = Gravity::<World>::standard();
    let base_in_world = kinestat::frame::TwistTransform::<Base<Panda>, World>::new(
        nalgebra::Rotation3::from_euler_angles(0.0, core::f64::consts::FRAC_PI_2, 0.0),
        nalgebra::Vector3::zeros(),
    );
    let g_base = g_world.expressed_in(&base_in_world.inverse());
    let wall = panda().with_gravity(g_base).unwrap();
    // On a wall (base x up), the arm held at q feels gravity along its base x.
    assert!((wall.gravity().acceleration()[0].si() - 9.80665).abs() < 1e-12);
    let gravity_forces = wall.gravity_forces(&q).unwrap();
    assert!(gravity_forces.as_si()[0].abs() > 0.1);
}

/// The same arm with its lengths given in millimetres, and the same motion, needs the same
/// joint forces: τ is a physical quantity, not a function of the unit system.
#[test]
fn joint_forces_do_not_depend_on_the_length_unit() {
    kinestat::robot!(Scara: Rrrp);
    let rows_in = |unit: Quantity<kinestat::dimension::Length>| {
        [
            DhRow::revolute(
                400.0 / 1000.0 / unit.si() * unit,
                350.0e-3 / unit.si() * unit,
                0.0 * rad,
                0.0 * rad,
            ),
            DhRow::revolute(0.0 * m, 250.0e-3 / unit.si() * unit, 0.0 * rad, 0.0 * rad),
            DhRow::revolute(0.0 * m, 0.0 * m, 0.0 * rad, core::f64::consts::PI * rad),
            DhRow::prismatic(0.0 * m, 0.0 * m, 0.0 * rad, 0.0 * rad),
        ]
    };
    let bodies = [
        RigidBody::new(
            5.0 * kg,
            [-175.0 * mm, 0.0 * mm, 0.0 * mm],
            [0.02, 0.05, 0.05].map(|i| i * kg * m * m),
        ),
        RigidBody::new(
            3.0 * kg,
            [-125.0 * mm, 0.0 * mm, 0.0 * mm],
            [0.01, 0.02, 0.02].map(|i| i * kg * m * m),
        ),
        RigidBody::new(
            0.5 * kg,
            [0.0 * mm, 0.0 * mm, 10.0 * mm],
            [1e-3, 1e-3, 5e-4].map(|i| i * kg * m * m),
        ),
        RigidBody::new(
            0.8 * kg,
            [0.0 * mm, 0.0 * mm, -100.0 * mm],
            [4e-3, 4e-3, 1e-4].map(|i| i * kg * m * m),
        ),
    ];
    let metres = Dynamics::new(
        SerialChain::<Scara>::new(Convention::Standard, rows_in(m)).unwrap(),
        &Bodies::new(bodies),
        Gravity::standard(),
    )
    .unwrap();
    let millimetres = Dynamics::new(
        SerialChain::<Scara>::new(Convention::Standard, rows_in(mm)).unwrap(),
        &Bodies::new(bodies),
        Gravity::standard(),
    )
    .unwrap();
    let q: JointPositions<Scara> =
        Coordinates::from_components((0.4 * rad, -0.9 * rad, 0.3 * rad, 120.0 * mm)).tagged();
    let v: JointRates<Scara> = Coordinates::from_components((
        0.5 * rad / s,
        1.0 * rad / s,
        -2.0 * rad / s,
        250.0 * mm / s,
    ))
    .tagged();
    let a = JointAccelerations::<Scara>::from_si_array([1.0, -0.5, 3.0, -2.0]);
    let t1 = metres.inverse_dynamics(&q, &v, &a).unwrap();
    let t2 = millimetres.inverse_dynamics(&q, &v, &a).unwrap();
    assert!((t1 - t2).as_si().norm() < 1e-12 * t1.as_si().norm());
    // The prismatic joint's force is in newtons and holds the quill's weight plus its push.
    let quill: Quantity<kinestat::dimension::Force> = t1.get::<3>();
    assert!(quill.value_in(N).abs() > 1.0);
}

/// An external wrench on the last link: the joints take `Jᵀ W` more to hold it still
/// (eq. 1.14), with `W` the wrench the arm must resist.
#[test]
fn an_external_wrench_adds_the_jacobian_transpose_times_the_wrench() {
    let arm = panda();
    let (q, v, a) = panda_state();
    let free = arm.inverse_dynamics(&q, &v, &a).unwrap();
    let push = Wrench::<Base<Panda>>::new(
        [3.0 * N, -1.0 * N, 4.0 * N],
        [0.5 * N * m, 0.0 * N * m, -0.2 * N * m],
    );
    let mut wrenches: LinkWrenches<Panda> = [Wrench::zeros(); 7];
    wrenches[6] = push;
    let pushed = arm.inverse_dynamics_with(&q, &v, &a, &wrenches).unwrap();
    let j = arm.kinematics().jacobian::<0>(&q).unwrap();
    let jt_w: JointForces<Panda> = j.transpose() * push;
    let diff = (free - pushed - jt_w).as_si().norm();
    assert!(diff < 1e-12 * free.as_si().norm(), "{diff}");
    // And forward dynamics under the same wrench gives back q̈.
    let back = arm
        .forward_dynamics_with(&q, &v, &pushed, &wrenches)
        .unwrap();
    assert!((back - a).as_si().norm() < 1e-9);
}

/// `Λ = (J M⁻¹ Jᵀ)⁻¹` equals `(J#)ᵀ M J#` with Khatib's dynamically consistent inverse
/// (eq. 5.31), and `|V|²_Λ` is twice the least kinetic energy of a motion with tool twist V.
#[test]
fn task_inertia_is_the_dynamic_manipulability_metric_of_eq_5_31() {
    let arm = panda();
    let (q, _, _) = panda_state();
    let j = arm.kinematics().jacobian_tool(&q).unwrap();
    let lambda = arm.task_inertia(&q, &j).unwrap();
    let mass = arm.joint_inertia(&q).unwrap();
    let j_sharp = j.weighted_right_inverse(&mass).unwrap();
    let form = mass.congruence(&j_sharp).unwrap();
    let diff = (lambda.matrix().as_si() - form.matrix().as_si()).norm();
    assert!(diff < 1e-9 * lambda.matrix().as_si().norm(), "{diff}");
    // The least-energy joint rates for a tool twist V are J# V; their energy is ½|V|²_Λ.
    let twist = kinestat::screw::Twist::<kinestat::robot::Tool<Panda>>::new(
        [0.1 * m / s, -0.2 * m / s, 0.05 * m / s],
        [0.3 * rad / s, 0.0 * rad / s, -0.4 * rad / s],
    );
    let rates = j_sharp * twist;
    let kinetic = arm.kinetic_energy(&q, &rates).unwrap();
    let from_lambda = lambda.norm_squared(&twist) * 0.5;
    assert!((kinetic - from_lambda).value_in(J).abs() < 1e-12);
}

#[test]
fn bad_inputs_are_typed_errors() {
    let arm = panda();
    let (q, v, a) = panda_state();
    let mut bad = v;
    bad.set::<2>(f64::NAN * rad / s);
    assert!(matches!(
        arm.inverse_dynamics(&q, &bad, &a),
        Err(DynamicsError::NotFinite {
            input: "joint rate",
            joint: 2,
            ..
        })
    ));
    let mut bodies = catalogue::panda_bodies();
    bodies[3] = RigidBody::new(-1.0 * kg, [0.0 * m; 3], [0.1 * kg * m * m; 3]);
    assert!(matches!(
        Dynamics::new(catalogue::panda(), &bodies, Gravity::standard()),
        Err(DynamicsError::Body {
            link: 4,
            error: InertiaError::NegativeMass(_)
        })
    ));
    bodies[3] = RigidBody::new(
        1.0 * kg,
        [0.0 * m; 3],
        [0.1, -0.1, 0.1].map(|i| i * kg * m * m),
    );
    assert!(matches!(
        Dynamics::new(catalogue::panda(), &bodies, Gravity::standard()),
        Err(DynamicsError::Body {
            link: 4,
            error: InertiaError::NegativeMoment(_)
        })
    ));
    // A last link without mass or inertia: its joint moves nothing, M(q) is singular.
    let mut bodies = catalogue::panda_bodies();
    bodies[6] = RigidBody::new(0.0 * kg, [0.0 * m; 3], [0.0 * kg * m * m; 3]);
    let limp = Dynamics::new(catalogue::panda(), &bodies, Gravity::standard()).unwrap();
    assert_eq!(
        limp.forward_dynamics(&q, &v, &JointForces::zeros()),
        Err(DynamicsError::SingularInertia)
    );
    assert_eq!(
        limp.joint_inertia(&q).unwrap_err(),
        DynamicsError::SingularInertia
    );
    let mut wrenches: LinkWrenches<Panda> = [Wrench::zeros(); 7];
    wrenches[1] = Wrench::from_si_array([f64::INFINITY, 0.0, 0.0, 0.0, 0.0, 0.0]);
    assert_eq!(
        arm.inverse_dynamics_with(&q, &v, &a, &wrenches),
        Err(DynamicsError::ExternalWrench { link: 2 })
    );
    assert_eq!(
        arm.clone()
            .with_gravity(Gravity::new([f64::NAN * m / s / s; 3]))
            .unwrap_err(),
        DynamicsError::Gravity
    );
}

/// The catalogue's Panda bodies are example-robot-data's `panda.urdf` inertials unchanged
/// (its link frames are the modified DH frames): read here from the committed URDF with a
/// scan of its attributes, independent of the crate's URDF reader. This also checks the
/// parameters the joint forces cannot see, such as link 1's centre of mass along its own
/// axis (it changes only the potential energy, by a constant).
#[test]
fn panda_bodies_are_the_urdf_inertials() {
    let urdf = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/panda_inertial.urdf"
    ))
    .unwrap();
    let attribute = |text: &str, name: &str| -> Vec<f64> {
        let start = text.find(&format!(" {name}=\"")).unwrap() + name.len() + 3;
        let end = start + text[start..].find('"').unwrap();
        text[start..end]
            .split_whitespace()
            .map(|v| v.parse().unwrap())
            .collect()
    };
    for (k, body) in catalogue::panda_bodies().iter().enumerate() {
        let open = format!("<link name=\"panda_link{}\">", k + 1);
        let start = urdf.find(&open).unwrap();
        let link = &urdf[start..start + urdf[start..].find("</link>").unwrap()];
        assert_eq!(attribute(link, "rpy"), vec![0.0; 3], "link {}", k + 1);
        let mass = attribute(link, "value")[0];
        assert_eq!(body.mass().si(), mass, "link {} mass", k + 1);
        let com: Vec<f64> = body.centre_of_mass().iter().map(|c| c.si()).collect();
        assert_eq!(com, attribute(link, "xyz"), "link {} centre of mass", k + 1);
        let tensor = body.inertia_tensor();
        let i = |r: usize, c: usize| tensor[r][c].si();
        let urdf_tensor = ["ixx", "iyy", "izz", "ixy", "ixz", "iyz"].map(|n| attribute(link, n)[0]);
        let ours = [i(0, 0), i(1, 1), i(2, 2), i(0, 1), i(0, 2), i(1, 2)];
        for (a, b) in ours.iter().zip(urdf_tensor) {
            assert!(
                (a - b).abs() <= 1e-15 * b.abs().max(1e-3),
                "link {}: {ours:?} against {urdf_tensor:?}",
                k + 1
            );
        }
    }
}

/// Bodies without mass (a motor's rotor alone, as Corke's PUMA link 1) combine: no centre of
/// mass to average, the moments add, and the result passes the checks.
#[test]
fn massless_bodies_combine_by_adding_their_moments() {
    let rotor = RigidBody::new(
        0.0 * kg,
        [0.0 * m; 3],
        [
            Quantity::from_si(0.0),
            Quantity::from_si(0.35),
            Quantity::from_si(0.0),
        ],
    );
    let both = rotor.combined(&rotor);
    assert_eq!(both.mass().si(), 0.0);
    assert!(both.centre_of_mass().iter().all(|c| c.si() == 0.0));
    assert_eq!(both.inertia_tensor()[1][1].si(), 0.7);
    assert!(both.check().is_ok());
}

/// Each inertia error says what was wrong, with the offending value where there is one.
#[test]
fn inertia_errors_say_what_was_wrong() {
    assert!(InertiaError::NegativeMass(-1.5)
        .to_string()
        .contains("-1.5 kg"));
    assert!(InertiaError::NegativeMoment(-0.2)
        .to_string()
        .contains("negative principal moment (-0.2"));
    assert!(InertiaError::NotSymmetric
        .to_string()
        .contains("not symmetric"));
    assert!(InertiaError::NotFinite.to_string().contains("not finite"));
}

/// A spatial inertia knows its body's centre of mass, and carries it along when expressed in
/// another frame: 2 kg at (0.1, −0.2, 0.3) m in a frame whose origin is at (1, 0, 0) m in
/// the lab, axes parallel, is at (1.1, −0.2, 0.3) m in the lab. A massless body has none.
#[test]
fn spatial_inertia_centre_of_mass_moves_with_the_frame() {
    use kinestat::frame::TwistTransform;
    use nalgebra::{Rotation3, Vector3};
    kinestat::frame!(Link);
    kinestat::frame!(Lab);
    let body = RigidBody::new(
        2.0 * kg,
        [0.1 * m, -0.2 * m, 0.3 * m],
        [Quantity::from_si(0.01); 3],
    );
    let inertia = body.spatial_inertia::<Link>();
    let c = inertia.centre_of_mass().unwrap().map(|x| x.si());
    assert!((c[0] - 0.1).abs() < 1e-15 && (c[1] + 0.2).abs() < 1e-15 && (c[2] - 0.3).abs() < 1e-15);
    // G takes twists in Link to twists in Lab; Link's origin is at (1, 0, 0) in Lab.
    let g = TwistTransform::<Link, Lab>::new(Rotation3::identity(), Vector3::new(1.0, 0.0, 0.0));
    let moved = inertia
        .expressed_in(&g)
        .centre_of_mass()
        .unwrap()
        .map(|x| x.si());
    assert!(
        (moved[0] - 1.1).abs() < 1e-12
            && (moved[1] + 0.2).abs() < 1e-12
            && (moved[2] - 0.3).abs() < 1e-12,
        "{moved:?}"
    );
    assert!(RigidBody::MASSLESS
        .spatial_inertia::<Link>()
        .centre_of_mass()
        .is_none());
}

/// At the UR5's wrist singularity (θ₅ = 0: the axes of joints 4 and 6 parallel) its Jacobian
/// has rank 5, so `J M⁻¹ Jᵀ` is singular and there is no task-space inertia: the error says
/// so, with the rank, rather than that some pivot of a Cholesky factorisation failed.
#[test]
fn task_inertia_at_a_singularity_says_the_jacobian_lost_rank() {
    let arm = Dynamics::new(
        catalogue::ur5(),
        &catalogue::ur5_bodies(),
        Gravity::standard(),
    )
    .unwrap();
    let q = JointPositions::<Ur5>::from_si_array([0.3, -1.1, 1.4, -0.6, 0.0, 0.7]);
    let j = arm.kinematics().jacobian_tool(&q).unwrap();
    let err = arm.task_inertia(&q, &j).unwrap_err();
    assert_eq!(
        err,
        DynamicsError::TaskRank {
            rank: 5,
            required: 6
        }
    );
    assert!(err.to_string().contains("not full row rank"), "{err}");
    // Away from it, Λ exists.
    let q = JointPositions::<Ur5>::from_si_array([0.3, -1.1, 1.4, -0.6, 0.5, 0.7]);
    let j = arm.kinematics().jacobian_tool(&q).unwrap();
    assert!(arm.task_inertia(&q, &j).is_ok());
}
