//! Laws of screws, frames and manipulator Jacobians, by proptest (1000 cases each).

use kinestat::catalogue;
use kinestat::catalogue::{Panda, PlanarRrr, Puma560, Scara};
use kinestat::dimension::{Mass, MomentOfInertia};
use kinestat::frame::{TwistTransform, WrenchTransform};
use kinestat::robot::{Base, Link};
use kinestat::robot::{JointPositions, JointRates, Joints};
use kinestat::screw::{Twist, TwistShape, Wrench};
use kinestat::units::{mm, UnitSystem};
use kinestat::Metric;
use nalgebra::{Matrix6, Rotation3, SMatrix, Vector3};
use proptest::prelude::*;

kinestat::frame!(Other);
// The screw laws hold in any frame; these are the base frame of a SCARA.

fn cfg() -> ProptestConfig {
    ProptestConfig::with_cases(1000)
}

fn transform() -> impl Strategy<Value = TwistTransform<Base<Scara>, Other>> {
    (
        proptest::array::uniform3(-3.0f64..3.0),
        proptest::array::uniform3(-2.0f64..2.0),
    )
        .prop_map(|(r, b)| {
            TwistTransform::<Base<Scara>, Other>::new(
                Rotation3::from_scaled_axis(Vector3::from(r)),
                Vector3::from(b),
            )
        })
}

fn six() -> impl Strategy<Value = [f64; 6]> {
    proptest::array::uniform6(-2.0f64..2.0)
}

fn angles<const N: usize>() -> impl Strategy<Value = [f64; N]> {
    proptest::array::uniform(-3.0f64..3.0)
}

/// Klein form `Δ = [[0, I], [I, 0]]` (eq. 1.29–1.33).
fn delta() -> Matrix6<f64> {
    let mut d = Matrix6::zeros();
    for i in 0..3 {
        d[(i, i + 3)] = 1.0;
        d[(i + 3, i)] = 1.0;
    }
    d
}

fn spd6(seed: [f64; 6]) -> Matrix6<f64> {
    let b = Matrix6::from_fn(|i, j| (seed[(i + 2 * j) % 6] * (1 + i * j) as f64).sin());
    b * b.transpose() + Matrix6::identity() * 0.3
}

proptest! {
    #![proptest_config(cfg())]

    /// Theorem 1: the reciprocal product of a twist and a wrench (power, eq. 1.35) and of two
    /// twists (eq. 1.33) does not change with the frame.
    #[test]
    fn theorem_1_reciprocal_products_are_frame_invariant(g in transform(), v in six(), w in six(), u in six()) {
        let v = Twist::<Base<Scara>>::from_si_array(v);
        let u = Twist::<Base<Scara>>::from_si_array(u);
        let w = Wrench::<Base<Scara>>::from_si_array(w);
        let a: WrenchTransform<Base<Scara>, Other> = g.wrench_transform();
        let (p0, p1) = (v.pair(&w).si(), (g * v).pair(&(a * w)).si());
        prop_assert!((p0 - p1).abs() < 1e-10 * (1.0 + p0.abs()));
        let (k0, k1) = (v.reciprocal(&u).si(), (g * v).reciprocal(&(g * u)).si());
        prop_assert!((k0 - k1).abs() < 1e-10 * (1.0 + k0.abs()));
    }

    /// Eq. 1.10, 1.16–1.18: `G⁻¹` in closed form, `A = G⁻ᵀ` with the block form of (1.16),
    /// and `Gᵀ` is the wrench transformation of the opposite direction.
    #[test]
    fn transformation_identities_eq_1_10_to_1_18(g in transform()) {
        let id = g.inverse() * g;
        prop_assert!((id.as_si() - Matrix6::identity()).norm() < 1e-12);
        let numeric = g.as_si().try_inverse().unwrap();
        prop_assert!((g.inverse().as_si() - numeric).norm() < 1e-10);
        let a = g.wrench_transform();
        prop_assert!((a.as_si() - numeric.transpose()).norm() < 1e-10);
        // (1.16): top-right block zero, diagonal blocks R.
        prop_assert!(a.as_si().fixed_view::<3, 3>(0, 3).norm() < 1e-15);
        prop_assert!((a.as_si().fixed_view::<3, 3>(0, 0) - g.as_si().fixed_view::<3, 3>(0, 0)).norm() < 1e-15);
        // (1.18): (ʲGᵢ)ᵀ = ⁱAⱼ — a typed identity: Gᵀ *is* a wrench transform Other → Base<Scara>.
        let back: WrenchTransform<Other, Base<Scara>> = g.transpose();
        prop_assert!((back.as_si() - g.inverse().wrench_transform().as_si()).norm() < 1e-10);
    }

    /// Theorem 2 (reciprocity): every twist of freedom pairs to zero power with every wrench
    /// of constraint; shown for the SCARA (rank 4) and a stretched-out PUMA (rank 5).
    #[test]
    fn theorem_2_freedom_and_constraint_are_reciprocal(q in angles::<6>()) {
        let scara = catalogue::scara(kinestat::units::m * 0.4, kinestat::units::m * 0.3).unwrap();
        let j = scara.jacobian::<0>(&JointPositions::<Scara>::from_si_array([q[0], q[1], q[2], 0.2])).unwrap();
        let free = j.subspaces().unwrap().range;
        let constraint = j.transpose().subspaces().unwrap().null;
        prop_assert_eq!((free.len(), constraint.len()), (4, 2));
        for v in &free {
            for w in &constraint {
                prop_assert!(v.pair(w).si().abs() < 1e-9);
            }
        }
        // PUMA at a wrist singularity (θ₅ = 0: joints 4 and 6 aligned), rank 5.
        let puma = catalogue::puma560();
        let j = puma.jacobian::<0>(&JointPositions::<Puma560>::from_si_array([q[0], q[1], 0.0, q[3], 0.0, q[5]])).unwrap();
        let s = j.subspaces().unwrap();
        let c = j.transpose().subspaces().unwrap().null;
        prop_assert_eq!(s.range.len() + c.len(), 6);
        for v in &s.range {
            for w in &c {
                prop_assert!(v.pair(w).si().abs() < 1e-9);
            }
        }
    }

    /// Theorem 11: each column of a Jacobian is self-reciprocal, `Sⱼ ∘ Sⱼ = 0`; and
    /// Theorem 16: `JᵀΔJ = 0` in one frame iff in every frame (here: the planar RRR, which is
    /// self-reciprocal, and the Panda, which is not).
    #[test]
    fn theorems_11_and_16(q in angles::<7>()) {
        let panda = catalogue::panda();
        let q7 = JointPositions::<Panda>::from_si_array(q);
        let j0 = panda.jacobian::<0>(&q7).unwrap();
        let j3 = panda.jacobian::<3>(&q7).unwrap();
        let d = delta();
        let k0 = j0.as_si().transpose() * d * j0.as_si();
        let k3 = j3.as_si().transpose() * d * j3.as_si();
        for i in 0..7 {
            prop_assert!(k0[(i, i)].abs() < 1e-12);
        }
        // JᵀΔJ is itself frame invariant (Theorem 1 column by column).
        prop_assert!((k0 - k3).norm() < 1e-10);
        prop_assert!(k0.norm() > 1e-6);
        let planar = catalogue::planar_rrr(kinestat::units::m * 0.7, kinestat::units::m * 0.5).unwrap();
        let qp = JointPositions::<PlanarRrr>::from_si_array([q[0], q[1], q[2]]);
        for k in [planar.jacobian::<0>(&qp).unwrap().into_si(), planar.jacobian::<2>(&qp).unwrap().into_si()] {
            prop_assert!((k.transpose() * d * k).norm() < 1e-12);
        }
    }

    /// `J#` does not depend on the frame of expression once the twist metric is moved with
    /// it (eq. 1.84), nor on metres versus millimetres once the metrics are rescaled
    /// (eq. 4.28–4.38); and it satisfies the Penrose conditions (1.75–1.78).
    #[test]
    fn weighted_inverse_is_frame_and_unit_invariant(q in angles::<6>(), seed in six(), v in six()) {
        let puma = catalogue::puma560();
        let q6 = JointPositions::<Puma560>::from_si_array(q);
        let j0 = puma.jacobian::<0>(&q6).unwrap();
        let j6 = puma.jacobian::<6>(&q6).unwrap();
        let mv0 = Metric::<Mass, TwistShape<Base<Puma560>>>::from_si(spd6(seed)).unwrap();
        let mq = Metric::<MomentOfInertia, Joints<Puma560>>::from_si(spd6([seed[1], seed[0], 0.3, 0.1, -0.4, 1.0])).unwrap();
        let s = j0.weighted_svd(&mv0, &mq).unwrap().singular_values_squared;
        prop_assume!(s[5].si() > 1e-8 * s[0].si());
        let v0 = Twist::<Base<Puma560>>::from_si_array(v);
        let q_dot: JointRates<Puma560> = j0.weighted_inverse(&mv0, &mq).unwrap() * v0;

        // Frame 6: ⁶V = G ⁰V, M' = G⁻ᵀ M G⁻¹.
        let pose6 = puma.link_pose(6, &q6).unwrap();
        let g = TwistTransform::<Base<Puma560>, Link<Puma560, 6>>::from_pose(&pose6.inverse());
        prop_assert!((g * j0).as_si().relative_eq(j6.as_si(), 1e-10, 1e-10));
        let mv6 = mv0.congruence(&g.inverse()).unwrap();
        let q6_dot = j6.weighted_inverse(&mv6, &mq).unwrap() * (g * v0);
        let scale = 1.0 + q_dot.as_si().norm();
        prop_assert!((q6_dot.as_si() - q_dot.as_si()).norm() < 1e-7 * scale);

        // Millimetres.
        let units = UnitSystem::si().with_length(mm);
        let j_mm = kinestat::chain::Jacobian::<Puma560, Base<Puma560>>::from_si(j0.numbers_in(&units));
        let mv_mm = Metric::<Mass, TwistShape<Base<Puma560>>>::from_si(mv0.matrix().numbers_in(&units)).unwrap();
        let mq_mm = Metric::<MomentOfInertia, Joints<Puma560>>::from_si(mq.matrix().numbers_in(&units)).unwrap();
        let v_mm = Twist::<Base<Puma560>>::from_si_array(v0.numbers_in(&units));
        let q_mm = j_mm.weighted_inverse(&mv_mm, &mq_mm).unwrap() * v_mm;
        let back = JointRates::<Puma560>::from_numbers_in(&units, q_mm.to_si_array());
        prop_assert!((back.as_si() - q_dot.as_si()).norm() < 1e-7 * scale);

        // Penrose conditions of J# for the redundant Panda at the same angles.
        let panda = catalogue::panda();
        let jp = panda.jacobian::<0>(&JointPositions::<Panda>::from_si_array([q[0], q[1], q[2], q[3], q[4], q[5], 0.4])).unwrap();
        let mq7 = Metric::<MomentOfInertia, Joints<Panda>>::from_diagonal_si([1.0, 2.0, 1.0, 0.5, 0.2, 0.2, 0.1]).unwrap();
        let mv0 = Metric::<Mass, TwistShape<Base<Panda>>>::from_si(*mv0.matrix().as_si()).unwrap();
        let x = jp.weighted_inverse(&mv0, &mq7).unwrap();
        let (a, xs) = (jp.as_si(), x.as_si());
        prop_assert!((a * xs * a - a).norm() < 1e-8 * a.norm());
        prop_assert!((xs * a * xs - xs).norm() < 1e-6 * xs.norm().max(1.0));
        let mva = mv0.matrix().as_si() * a * xs;
        prop_assert!((mva - mva.transpose()).norm() < 1e-7 * mva.norm().max(1.0));
        let mxa = mq7.matrix().as_si() * xs * a;
        prop_assert!((mxa - mxa.transpose()).norm() < 1e-7 * mxa.norm().max(1.0));
    }
}

/// Eq. 4.26–4.28: rescaling lengths by `s` is `J_s = S_v J S_q⁻¹`.
#[test]
fn change_of_units_is_the_scaling_matrices_of_eq_4_26_4_27() {
    let chain = catalogue::scara(kinestat::units::m * 0.4, kinestat::units::m * 0.3).unwrap();
    let j = chain
        .jacobian::<0>(&JointPositions::<Scara>::from_si_array([
            0.3, 0.9, -0.2, 0.1,
        ]))
        .unwrap();
    let units = UnitSystem::si().with_length(mm);
    let s = 1000.0;
    let s_v = Matrix6::from_diagonal(&nalgebra::Vector6::new(s, s, s, 1.0, 1.0, 1.0));
    let s_q = SMatrix::<f64, 4, 4>::from_diagonal(&nalgebra::Vector4::new(1.0, 1.0, 1.0, s));
    assert_eq!(kinestat::screw::twist_scaling(&units), s_v);
    assert_eq!(kinestat::robot::joint_scaling::<Scara>(&units), s_q);
    let expected = s_v * j.as_si() * s_q.try_inverse().unwrap();
    assert!((j.numbers_in(&units) - expected).norm() < 1e-9);
    // With minutes as well, α_v = 60 000 mm/min per m/s and α_ω = 60 (eq. 4.26, in the text).
    let per_minute = units.with_time(kinestat::units::min);
    let s_v = kinestat::screw::twist_scaling(&per_minute);
    assert!((s_v[(0, 0)] - 60_000.0).abs() < 1e-6 && (s_v[(5, 5)] - 60.0).abs() < 1e-12);
    // and S_q (eq. 4.27): α_ω = 60 rad/min per rad/s at the revolute joints, α_v at the
    // prismatic one.
    let s_q = kinestat::robot::joint_scaling::<Scara>(&per_minute);
    for (i, expected) in [60.0, 60.0, 60.0, 60_000.0].into_iter().enumerate() {
        assert!((s_q[(i, i)] - expected).abs() < 1e-9 * expected, "S_q[{i}]");
    }
}

/// Eq. 5.6–5.7: a joint metric making `|q̇|²` an energy has entries in kg·m² (R–R), kg·m (R–P)
/// and kg (P–P).
#[test]
fn joint_metric_units_eq_5_6_5_7() {
    type M = kinestat::Matrix<MomentOfInertia, kinestat::Dual<Joints<Scara>>, Joints<Scara>>;
    assert_eq!(
        kinestat::units::symbol(M::entry_exponents(0, 1).unwrap()),
        "kg·m²"
    );
    assert_eq!(
        kinestat::units::symbol(M::entry_exponents(0, 3).unwrap()),
        "kg·m"
    );
    assert_eq!(
        kinestat::units::symbol(M::entry_exponents(3, 3).unwrap()),
        "kg"
    );
}
