//! Definition 1 by scaling (Fact 1, Theorem 9): `J†` is returned as a typed witness only in
//! decouple frames, and otherwise the offending entries are named.

use kinestat::analysis::{pseudo_inverse_witness, WitnessError};
use kinestat::catalogue;
use kinestat::catalogue::{GeP50, Panda, PlanarRrr, Rrrp2, Sar, Scara};
use kinestat::frame::TwistTransform;
use kinestat::robot::JointPositions;
use kinestat::robot::Link;
use kinestat::robot::Robot;
use kinestat::units::m;
use nalgebra::{Rotation3, Vector3};

kinestat::frame!(T);

#[test]
fn rrrp2_decouples_in_frame_0_but_not_in_frame_2_eq_4_39_4_40() {
    let chain = catalogue::rrrp2(0.3 * m, 1.0 * m).unwrap();
    let q = JointPositions::<Rrrp2>::from_si_array([0.1, 0.2, 0.3, 4.0]);
    let j0 = chain.jacobian::<0>(&q).unwrap();
    let witness = pseudo_inverse_witness(&j0).expect("frame 0 is a decouple frame");
    // The witness is a left inverse of the full-column-rank Jacobian.
    let id = *witness.pseudo_inverse() * j0;
    assert!((id.as_si() - nalgebra::Matrix4::identity()).norm() < 1e-10);
    // Eq. 4.40: in frame 2 only the first row of ²J† is inconsistent.
    match pseudo_inverse_witness(&chain.jacobian::<2>(&q).unwrap()) {
        Err(WitnessError::Inconsistent(entries)) => {
            assert!(!entries.is_empty());
            assert!(entries.iter().all(|e| e.row == 0), "{entries:?}");
        }
        other => panic!("frame 2 should not decouple: {other:?}"),
    }
}

#[test]
fn planar_rrr_and_scara_decouple_in_every_frame() {
    let planar = catalogue::planar_rrr(1.0 * m, 1.0 * m).unwrap();
    let q = JointPositions::<PlanarRrr>::from_si_array([0.7, 0.5, -0.3]);
    let scara = catalogue::scara(0.4 * m, 0.3 * m).unwrap();
    let qs = JointPositions::<Scara>::from_si_array([0.7, 0.5, -0.3, 0.2]);
    for p in [[0.0, 0.0, 0.0], [0.3, -0.2, 0.9], [-1.0, 2.0, -0.5]] {
        fn to_t<R: Robot>(p: [f64; 3]) -> TwistTransform<Link<R, 2>, T> {
            TwistTransform::new(
                Rotation3::from_euler_angles(0.2, 0.4, -0.1),
                Vector3::from(p),
            )
        }
        assert!(
            pseudo_inverse_witness(&(to_t(p) * planar.jacobian::<2>(&q).unwrap())).is_ok(),
            "planar at {p:?}"
        );
        assert!(
            pseudo_inverse_witness(&(to_t(p) * scara.jacobian::<2>(&qs).unwrap())).is_ok(),
            "SCARA at {p:?}"
        );
    }
}

#[test]
fn ge_p50_decouples_at_the_point_of_eq_a35() {
    let (a2, a3) = (0.5, 0.4);
    let chain = catalogue::ge_p50(a2 * m, a3 * m).unwrap();
    let qv = [0.1, 0.7, -0.9, 0.5, 0.3];
    let q = JointPositions::<GeP50>::from_si_array(qv);
    let j3 = chain.jacobian::<3>(&q).unwrap();
    assert!(matches!(
        pseudo_inverse_witness(&j3),
        Err(WitnessError::Inconsistent(_))
    ));
    // Eq. A.35: p = ((a₂c₂ + a₃c₂₊₃)s₄, −(a₂c₂ + a₃c₂₊₃)c₄, 0) / s₂₊₃₊₄, used as in eq. 4.21:
    // ᵗJ = [[I, [p×]], [0, I]] ³J, p the position of o₃ seen from t (ERRATA.md).
    let (c2, c23) = (qv[1].cos(), (qv[1] + qv[2]).cos());
    let (s4, c4) = qv[3].sin_cos();
    let s234 = (qv[1] + qv[2] + qv[3]).sin();
    let r = a2 * c2 + a3 * c23;
    let p = Vector3::new(r * s4 / s234, -r * c4 / s234, 0.0);
    let g = TwistTransform::<Link<GeP50, 3>, T>::new(Rotation3::identity(), p);
    let witness =
        pseudo_inverse_witness(&(g * j3)).expect("the translated frame of eq. A.35 decouples");
    // In that frame det(ᵗJᵀ ᵗJ) is consistent, L⁴ (Table 3.2, eq. A.37).
    assert_eq!(
        kinestat::analysis::LengthPowers::of_det_jtj(&(g * j3))
            .unwrap()
            .to_string(),
        "L^4"
    );
    let _ = witness;
    // The opposite sign is no decouple point (ERRATA.md).
    let g = TwistTransform::<Link<GeP50, 3>, T>::new(Rotation3::identity(), -p);
    assert!(pseudo_inverse_witness(&(g * j3)).is_err());
}

#[test]
fn manipulability_only_where_consistent() {
    use kinestat::analysis::manipulability;
    let chain = catalogue::rrrp2(0.3 * m, 1.0 * m).unwrap();
    let q = JointPositions::<Rrrp2>::from_si_array([0.1, 0.2, 0.3, 4.0]);
    // Eq. A.26: Det[⁰(JᵀJ)] = a₂² s₃², in m².
    let measure = manipulability(&chain.jacobian::<0>(&q).unwrap()).unwrap();
    assert_eq!(measure.length_power, 2);
    assert!((measure.value - 0.3f64.sin().powi(2)).abs() < 1e-12);
    // Eq. A.27: frame 2 mixes L² and L⁴.
    let Err(kinestat::analysis::ManipulabilityError::Inconsistent(mixed)) =
        manipulability(&chain.jacobian::<2>(&q).unwrap())
    else {
        panic!("frame 2's det mixes powers of length");
    };
    assert_eq!(mixed.powers(), vec![2, 4]);
    // A.27 term by term: the L² part is a₂²s₃², the L⁴ part a₁²a₂²s₃² + 2a₁a₂³c₂s₃² + a₂⁴c₂²s₃².
    let (a1, a2, c2, s3) = (0.3f64, 1.0f64, 0.2f64.cos(), 0.3f64.sin());
    let l2 = a2 * a2 * s3 * s3;
    let l4 = a1 * a1 * a2 * a2 * s3 * s3
        + 2.0 * a1 * a2.powi(3) * c2 * s3 * s3
        + a2.powi(4) * c2 * c2 * s3 * s3;
    assert!((mixed.terms[0].1 - l2).abs() < 1e-12, "{:?}", mixed.terms);
    assert!((mixed.terms[1].1 - l4).abs() < 1e-12, "{:?}", mixed.terms);
}

/// Theorem 10 and eq. 4.66–4.67: in frame 2 of the SAR, J† = Jᵀ, and the twist metrics that
/// give J# = J† are those with the pattern of (4.67).
#[test]
fn sar_equivalent_metrics_eq_4_66_4_67_and_selection_matrices() {
    use kinestat::dimension::{Mass, MomentOfInertia};

    use kinestat::robot::Joints;
    use kinestat::screw::TwistShape;
    use kinestat::Metric;
    let sar = catalogue::sar().unwrap();
    let q = JointPositions::<Sar>::from_si_array([0.4, 0.9, 0.3]);
    let j2 = sar.jacobian::<2>(&q).unwrap();
    let witness = pseudo_inverse_witness(&j2).expect("frame 2 of the SAR decouples");
    // (4.66): ²J† = ²Jᵀ.
    assert!((witness.pseudo_inverse().as_si() - j2.as_si().transpose()).norm() < 1e-12);
    // (4.67): allowed entries (1-based) 11 14 16 22 23 25 33 35 44 46 55 66 and their mirrors.
    let allowed = [
        (1, 1),
        (1, 4),
        (1, 6),
        (2, 2),
        (2, 3),
        (2, 5),
        (3, 3),
        (3, 5),
        (4, 4),
        (4, 6),
        (5, 5),
        (6, 6),
    ];
    let pattern = witness.equivalent_row_metric_pattern();
    for (i, row) in pattern.iter().enumerate() {
        for (j, &free) in row.iter().enumerate() {
            let expected = allowed.contains(&(i.min(j) + 1, i.max(j) + 1));
            assert_eq!(free, expected, "entry ({}, {})", i + 1, j + 1);
        }
    }
    // A positive-definite metric of that pattern gives J# = J†; one that couples (1, 2) does not.
    let mut metric = nalgebra::Matrix6::<f64>::identity() * 3.0;
    metric[(0, 3)] = 0.5;
    metric[(3, 0)] = 0.5;
    metric[(1, 4)] = -0.7;
    metric[(4, 1)] = -0.7;
    let good = Metric::<Mass, TwistShape<kinestat::robot::Link<Sar, 2>>>::from_si(metric).unwrap();
    assert!(witness.is_equivalent_row_metric(&good));
    let mq = Metric::<MomentOfInertia, Joints<Sar>>::from_diagonal_si([1.0, 2.0, 3.0]).unwrap();
    let j_sharp = j2.weighted_inverse(&good, &mq).unwrap();
    assert!((j_sharp.as_si() - witness.pseudo_inverse().as_si()).norm() < 1e-12);
    metric[(0, 1)] = 0.8;
    metric[(1, 0)] = 0.8;
    let bad = Metric::<Mass, TwistShape<kinestat::robot::Link<Sar, 2>>>::from_si(metric).unwrap();
    assert!(!witness.is_equivalent_row_metric(&bad));
    let j_sharp = j2.weighted_inverse(&bad, &mq).unwrap();
    assert!((j_sharp.as_si() - witness.pseudo_inverse().as_si()).norm() > 1e-3);
    // Right column of Theorem 10: for full column rank P_q = I, so every joint metric works.
    assert!(witness.is_equivalent_column_metric(&mq));
    // Mason–Raibert: S_v selects the twists of freedom (v_y, v_z, ω_y), S_w the rest.
    let (s_v, s_w) = witness.selection_matrices();
    let diag_v: Vec<f64> = (0..6).map(|i| s_v.as_si()[(i, i)]).collect();
    let diag_w: Vec<f64> = (0..6).map(|i| s_w.as_si()[(i, i)]).collect();
    for (a, b) in diag_v.iter().zip(&[0.0, 1.0, 1.0, 0.0, 1.0, 0.0]) {
        assert!((a - b).abs() < 1e-12);
    }
    for (a, b) in diag_w.iter().zip(&[1.0, 0.0, 0.0, 1.0, 0.0, 1.0]) {
        assert!((a - b).abs() < 1e-12);
    }
}

#[test]
fn redundant_arm_joint_metrics_equivalent_to_the_pseudo_inverse() {
    use kinestat::dimension::{Mass, MomentOfInertia};

    use kinestat::robot::Joints;
    use kinestat::screw::TwistShape;
    use kinestat::Metric;
    let panda = catalogue::panda();
    let q = JointPositions::<Panda>::from_si_array([0.3, -0.7, 0.5, -1.9, 0.4, 1.6, -0.8]);
    let j = panda.jacobian::<0>(&q).unwrap();
    let witness = pseudo_inverse_witness(&j).expect("an all-revolute 7R arm decouples everywhere");
    let mv = Metric::<Mass, TwistShape<kinestat::robot::Base<Panda>>>::from_diagonal_si([
        2.0, 2.0, 2.0, 0.1, 0.1, 0.1,
    ])
    .unwrap();
    // M_q = 2 I commutes with P_q = J† J: J# = J†. A non-uniform diagonal does not.
    let uniform = Metric::<MomentOfInertia, Joints<Panda>>::from_diagonal_si([2.0; 7]).unwrap();
    let skewed = Metric::<MomentOfInertia, Joints<Panda>>::from_diagonal_si([
        1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0,
    ])
    .unwrap();
    assert!(witness.is_equivalent_column_metric(&uniform));
    assert!(!witness.is_equivalent_column_metric(&skewed));
    let pinv = *witness.pseudo_inverse().as_si();
    let with_uniform = *j.weighted_inverse(&mv, &uniform).unwrap().as_si();
    let with_skewed = *j.weighted_inverse(&mv, &skewed).unwrap().as_si();
    assert!((with_uniform - pinv).norm() < 1e-10);
    assert!((with_skewed - pinv).norm() > 1e-3);
}
