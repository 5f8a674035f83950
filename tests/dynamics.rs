//! Kinetic-energy metrics: the twist inertia of a body (eq. 3.3–3.5) and `M(q)` by the
//! composite-rigid-body algorithm, checked against the textbook planar 2R arm and against
//! the sum `Σₖ Jₖᵀ Mₖ Jₖ` over links.

use kinestat::catalogue;
use kinestat::catalogue::Panda;
use kinestat::dimension::Dimensionless;
use kinestat::inertia::{Bodies, RigidBody};
use kinestat::robot::Link;
use kinestat::robot::{JointPositions, JointRates};
use kinestat::screw::Twist;
use kinestat::units::{kg, m, J};
use kinestat::{Metric, Quantity};
use nalgebra::{Isometry3, Vector3};

#[test]
fn twist_inertia_is_the_parallel_axis_theorem_eq_3_5() {
    kinestat::frame!(Body);
    // 2 kg, principal moments (0.1, 0.2, 0.3) kg·m², centre of mass at (0.5, 0, 0) m.
    let body = RigidBody::new(
        2.0 * kg,
        [0.5 * m, 0.0 * m, 0.0 * m],
        [0.1, 0.2, 0.3].map(|i| i * kg * m * m),
    );
    let mv = body.twist_inertia::<Body>().unwrap();
    let m6 = mv.matrix().as_si();
    // Rotation about z through the origin at 1 rad/s: the centre of mass moves at 0.5 m/s,
    // so 2 K = m v² + I_zz ω² = 2·0.25 + 0.3 = 0.8 J.
    let spin = Twist::<Body>::from_si_array([0.0, 0.0, 0.0, 0.0, 0.0, 1.0]);
    assert!((mv.norm_squared(&spin).value_in(J) - 0.8).abs() < 1e-12);
    // The inertia about the frame axes: I_zz' = I_zz + m d² = 0.3 + 0.5 (eq. 3.5, parallel axes).
    assert!((m6[(5, 5)] - 0.8).abs() < 1e-12 && (m6[(4, 4)] - 0.7).abs() < 1e-12);
    // The momentum block: m [c×]ᵀ-type coupling of magnitude m·d = 1 kg·m.
    assert!((m6[(1, 5)].abs() - 1.0).abs() < 1e-12);
    // A translation of the body at 1 m/s: 2 K = m v².
    let slide = Twist::<Body>::from_si_array([1.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    assert!((mv.norm_squared(&slide).value_in(J) - 2.0).abs() < 1e-12);
}

/// Spong, Hutchinson & Vidyasagar, *Robot Modeling and Control*, eq. 7.87: the planar 2R arm
/// with centres of mass at distances `l_c1`, `l_c2` along the links and moments `I₁`, `I₂`.
#[test]
fn crba_matches_the_planar_2r_arm_of_spong() {
    let (l1, l2) = (1.0, 0.8);
    let (m1, m2) = (3.0, 2.0);
    let (i1, i2) = (0.25, 0.1);
    // DH frame k sits at the end of link k: the centre of mass at l_c is at x = l_c − l.
    let (lc1, lc2) = (0.6, 0.3);
    let chain = kinestat::catalogue::planar_rrr(l1 * m, l2 * m).unwrap();
    // Use the first two joints of the planar RRR as a 2R arm.
    let rows = [chain.rows()[0], chain.rows()[1]];
    kinestat::robot!(Planar2r: kinestat::joint::Rr);
    let arm =
        kinestat::chain::SerialChain::<Planar2r>::new(kinestat::chain::Convention::Standard, rows)
            .unwrap();
    let bodies = [
        RigidBody::new(
            m1 * kg,
            [(lc1 - l1) * m, 0.0 * m, 0.0 * m],
            [0.05, 0.05, i1].map(|v| v * kg * m * m),
        ),
        RigidBody::new(
            m2 * kg,
            [(lc2 - l2) * m, 0.0 * m, 0.0 * m],
            [0.05, 0.05, i2].map(|v| v * kg * m * m),
        ),
    ];
    for q2 in [0.0, 0.4, 1.3, -2.0] {
        let q = JointPositions::<Planar2r>::from_si_array([0.7, q2]);
        let mq = arm.joint_inertia(&q, &Bodies::new(bodies)).unwrap();
        let mm = mq.matrix().as_si();
        let c2 = f64::cos(q2);
        let d11 = m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2.0 * l1 * lc2 * c2) + i1 + i2;
        let d12 = m2 * (lc2 * lc2 + l1 * lc2 * c2) + i2;
        let d22 = m2 * lc2 * lc2 + i2;
        assert!((mm[(0, 0)] - d11).abs() < 1e-12, "{mm}");
        assert!((mm[(0, 1)] - d12).abs() < 1e-12 && (mm[(1, 0)] - d12).abs() < 1e-12);
        assert!((mm[(1, 1)] - d22).abs() < 1e-12);
    }
}

fn panda_bodies() -> Bodies<Panda> {
    Bodies::from_fn(|k| {
        let f = k as f64;
        // Given in its principal frame, whose axes are turned away from the link frame.
        RigidBody::new(
            (3.0 - 0.3 * f) * kg,
            [0.0 * m; 3],
            [0.02 + 0.003 * f, 0.03, 0.015 + 0.002 * f].map(|v| v * kg * m * m),
        )
        .moved(&Isometry3::new(
            Vector3::new(0.01 * f, -0.02, 0.03 * (f - 3.0)),
            Vector3::new(0.1 * f, -0.2, 0.3),
        ))
    })
}

#[test]
fn crba_equals_the_sum_over_links_of_jt_m_j() {
    let chain = catalogue::panda();
    let bodies = panda_bodies();
    let q = JointPositions::<Panda>::from_si_array([0.3, -0.7, 0.5, -1.9, 0.4, 1.6, -0.8]);
    let mq = chain.joint_inertia(&q, &bodies).unwrap();
    // Independent path: Σₖ Jₖᵀ Mₖ Jₖ with Jₖ the Jacobian in frame k with joints > k zeroed.
    let mut sum = nalgebra::SMatrix::<f64, 7, 7>::zeros();
    macro_rules! link {
        ($k:literal) => {{
            let jk = chain.jacobian::<$k>(&q).unwrap();
            let mut raw = *jk.as_si();
            // Joints beyond link k do not move it.
            raw.columns_mut($k, 7 - $k).fill(0.0);
            let jk = kinestat::chain::Jacobian::<Panda, Link<Panda, $k>>::from_si(raw);
            let mk = bodies[$k - 1].twist_inertia::<Link<Panda, $k>>().unwrap();
            sum += mk
                .congruence(&jk)
                .map(|metric| *metric.matrix().as_si())
                .unwrap_or_else(|_| {
                    // Jₖ is rank deficient for k < 7, so its congruence is only semidefinite:
                    // form Jₖᵀ Mₖ Jₖ directly.
                    jk.as_si().transpose() * mk.matrix().as_si() * jk.as_si()
                });
        }};
    }
    link!(1);
    link!(2);
    link!(3);
    link!(4);
    link!(5);
    link!(6);
    link!(7);
    let diff = (mq.matrix().as_si() - sum).norm();
    assert!(diff < 1e-12 * sum.norm(), "{diff}");
    // |q̇|²_M is twice the kinetic energy of all links (eq. 5.16).
    let q_dot = JointRates::<Panda>::from_si_array([0.1, -0.2, 0.3, 0.4, -0.5, 0.6, 0.7]);
    let two_k: Quantity<_> = mq.norm_squared(&q_dot);
    assert!(two_k.value_in(J) > 0.0);
}

#[test]
fn weighted_right_inverse_with_m_q_is_dynamically_consistent() {
    // Khatib's condition for J̄ = M⁻¹Jᵀ(J M⁻¹ Jᵀ)⁻¹ (eq. 4.7 with M_x = M(q)):
    // J J̄ = I and J M⁻¹ (I − J̄ J)ᵀ = 0, so null-space motions create no task-space force.
    let chain = catalogue::panda();
    let q = JointPositions::<Panda>::from_si_array([0.3, -0.7, 0.5, -1.9, 0.4, 1.6, -0.8]);
    let mq = chain.joint_inertia(&q, &panda_bodies()).unwrap();
    let j = chain.jacobian::<0>(&q).unwrap();
    let j_bar = j.weighted_right_inverse(&mq).unwrap();
    let id = j * j_bar;
    assert!((id.as_si() - nalgebra::Matrix6::identity()).norm() < 1e-9);
    let n = nalgebra::SMatrix::<f64, 7, 7>::identity() - (j_bar * j).as_si();
    let m_inv = mq.inverse();
    let k = j.as_si() * m_inv.matrix().as_si() * n.transpose();
    assert!(
        k.norm() < 1e-9 * j.as_si().norm() * m_inv.matrix().as_si().norm(),
        "{k}"
    );
    let _: Metric<Dimensionless, kinestat::robot::Joints<Panda>> = Metric::identity();
}

/// The arm keeps the bodies it is given, link 1 first, and gravity prints with its frame and
/// its value (the `Debug` a user reads when a dynamics call surprises them).
#[test]
fn dynamics_keeps_its_bodies_and_gravity_prints_its_frame() {
    use kinestat::dynamics::{Dynamics, Gravity};
    let bodies = Bodies::<Panda>::from_fn(|k| {
        RigidBody::new(
            (1.0 + k as f64) * kg,
            [0.01 * k as f64 * m, 0.0 * m, 0.02 * m],
            [0.01, 0.02, 0.03].map(|i| i * kg * m * m),
        )
    });
    let arm = Dynamics::new(catalogue::panda(), &bodies, Gravity::standard()).unwrap();
    assert_eq!(arm.bodies(), &bodies[..]);
    // Bodies compare by their links: a copy is equal, other links make them differ.
    let copy = bodies;
    assert_eq!(copy, bodies);
    let heavier =
        bodies.map(|b| RigidBody::new(b.mass() * 2.0, [0.0 * m; 3], [0.01 * kg * m * m; 3]));
    assert_ne!(heavier, bodies);
    kinestat::frame!(Ground);
    let g = Gravity::<Ground>::down(9.5 * m / kinestat::units::s / kinestat::units::s);
    let shown = format!("{g:?}");
    assert!(
        shown.contains("Ground") && shown.contains("-9.5"),
        "{shown}"
    );
}

/// Joint rates of 1e155 rad/s make Coriolis forces of order (1e155)² = 1e310 and a kinetic
/// energy as large, beyond `f64`: every call says so, none answers inf or NaN, and forward
/// dynamics does not blame a massless joint. At 1e150 the same calls still answer, and the
/// Coriolis forces are quadratic in the rates (h(q, k q̇) = k² h(q, q̇)).
#[test]
fn rates_whose_results_overflow_are_errors_not_infinities() {
    use kinestat::dynamics::{Dynamics, DynamicsError, Gravity};
    use kinestat::robot::{JointAccelerations, JointForces};
    let arm = Dynamics::new(
        catalogue::panda(),
        &catalogue::panda_bodies(),
        Gravity::standard(),
    )
    .unwrap();
    let q = JointPositions::<Panda>::from_si_array([0.1, -0.4, 0.2, -2.0, 0.3, 1.8, 0.8]);
    let rates = [0.3, -0.2, 0.4, 0.1, -0.5, 0.2, 0.6];
    let at = |k: f64| JointRates::<Panda>::from_si_array(rates.map(|r| r * k));
    let overflow = |output| DynamicsError::Overflow { output };
    let fast = at(1e155);
    let zero = JointAccelerations::<Panda>::zeros();
    assert_eq!(
        arm.coriolis_forces(&q, &fast),
        Err(overflow("joint forces"))
    );
    assert_eq!(arm.bias_forces(&q, &fast), Err(overflow("joint forces")));
    assert_eq!(
        arm.inverse_dynamics(&q, &fast, &zero),
        Err(overflow("joint forces"))
    );
    assert_eq!(
        arm.kinetic_energy(&q, &fast),
        Err(overflow("kinetic energy"))
    );
    assert_eq!(
        arm.forward_dynamics(&q, &fast, &JointForces::zeros()),
        Err(overflow("bias forces"))
    );
    let message = overflow("joint forces").to_string();
    assert!(message.contains("beyond the range of f64"), "{message}");
    // Still in range: the answers obey the scaling law of a quadratic form.
    let (h1, h) = (
        arm.coriolis_forces(&q, &at(1.0)).unwrap(),
        arm.coriolis_forces(&q, &at(1e150)).unwrap(),
    );
    let size = h1.as_si().amax();
    assert!(size > 0.0);
    for (a, b) in h1.as_si().iter().zip(h.as_si().iter()) {
        assert!((b / 1e300 - a).abs() <= 1e-12 * size, "{a} {b}");
    }
    let (e1, e) = (
        arm.kinetic_energy(&q, &at(1.0)).unwrap(),
        arm.kinetic_energy(&q, &at(1e150)).unwrap(),
    );
    assert!((e.si() / 1e300 - e1.si()).abs() <= 1e-12 * e1.si());
}

/// `M(q)` of arms with general link twists — not the 0 and ±π/2 of the catalogue arms, where
/// the joint-frame steps' turns about `x` have `sin 2α = 0` — in both conventions and with a
/// prismatic joint among revolute ones: every column against inverse dynamics at `q̇ = 0`,
/// `q̈ = eₖ` and no gravity (`M eₖ`, by the RNEA in base coordinates: another algorithm).
#[test]
fn joint_inertia_is_the_inverse_dynamics_of_unit_accelerations_for_any_twist() {
    use kinestat::chain::{Convention, DhRow, SerialChain};
    use kinestat::dynamics::{Dynamics, Gravity};
    use kinestat::joint::{Prismatic, Revolute};
    use kinestat::robot::JointAccelerations;
    use kinestat::units::rad;
    kinestat::robot!(Twisted: (Revolute, Prismatic, Revolute, Revolute, Revolute));
    let rows = [
        DhRow::revolute(0.3 * m, 0.1 * m, 0.2 * rad, 0.4 * rad),
        DhRow::prismatic(0.2 * m, -0.15 * m, 0.5 * rad, -1.1 * rad),
        DhRow::revolute(-0.1 * m, 0.25 * m, -0.3 * rad, 2.0 * rad),
        DhRow::revolute(0.05 * m, 0.0 * m, 0.0 * rad, 0.7 * rad),
        DhRow::revolute(0.12 * m, 0.08 * m, 1.0 * rad, -0.3 * rad),
    ];
    let bodies = Bodies::<Twisted>::from_fn(|k| {
        let f = k as f64;
        RigidBody::new(
            (2.0 - 0.2 * f) * kg,
            [0.0 * m; 3],
            [0.02 + 0.004 * f, 0.03, 0.012 + 0.003 * f].map(|v| v * kg * m * m),
        )
        .moved(&Isometry3::new(
            Vector3::new(0.02 * f, -0.03, 0.04 * (f - 2.0)),
            Vector3::new(0.2 * f, -0.3, 0.5),
        ))
    });
    for convention in [Convention::Standard, Convention::Modified] {
        let chain = SerialChain::<Twisted>::new(convention, rows).unwrap();
        let arm = Dynamics::new(chain, &bodies, Gravity::none()).unwrap();
        for q in [[0.3, 0.1, -0.7, 1.2, 0.4], [-1.4, -0.05, 2.1, -0.6, 2.8]] {
            let q = JointPositions::<Twisted>::from_si_array(q);
            let mq = arm.joint_inertia_matrix(&q).unwrap();
            let rest = JointRates::<Twisted>::from_si_fn(|_| 0.0);
            let size = (0..5).fold(0.0_f64, |s, i| s.max(mq.get_si(i, i).unwrap()));
            for k in 0..5 {
                let unit =
                    JointAccelerations::<Twisted>::from_si_fn(|i| if i == k { 1.0 } else { 0.0 });
                let column = arm.inverse_dynamics(&q, &rest, &unit).unwrap();
                for i in 0..5 {
                    let (a, b) = (mq.get_si(i, k).unwrap(), column.as_si()[i]);
                    assert!(
                        (a - b).abs() <= 1e-12 * size,
                        "{convention:?}: M[{i}][{k}] = {a:e}, RNEA {b:e}"
                    );
                }
            }
        }
    }
}
