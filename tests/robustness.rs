//! Bad numbers at the public API (issue 7, item 2): NaN and infinite input, tiny and huge
//! lengths, singular configurations — each an error or a result of stated accuracy.

use kinestat::catalogue;
use kinestat::catalogue::{PlanarRrr, Puma560, Scara};
use kinestat::dimension::{Dimensionless, Mass};
use kinestat::error::LinalgError;
use kinestat::robot::Base;
use kinestat::robot::{JointPositions, Joints};
use kinestat::screw::{Twist, TwistShape};
use kinestat::units::m;
use kinestat::Metric;

type TwistMetric<R> = Metric<Mass, TwistShape<Base<R>>>;

fn twist_metric<R: kinestat::robot::Robot>() -> TwistMetric<R> {
    TwistMetric::from_diagonal_si([1.0, 1.0, 1.0, 0.1, 0.1, 0.1]).unwrap()
}

#[test]
fn nan_joint_values_give_not_finite_errors_not_garbage() {
    use kinestat::chain::ChainError;
    let arm = catalogue::puma560();
    let q = JointPositions::<Puma560>::from_si_array([0.1, f64::NAN, 0.3, 0.4, 0.5, 0.6]);
    let err = arm.jacobian::<0>(&q).unwrap_err();
    assert!(
        matches!(err, ChainError::NotFinite { joint: 1, .. }),
        "{err}"
    );
    assert_eq!(err.to_string(), "joint 2: joint value is not finite (NaN)");
    let q = JointPositions::<Puma560>::from_si_array([0.1, 0.2, 0.3, 0.4, 0.5, f64::INFINITY]);
    assert!(matches!(
        arm.link_pose(3, &q),
        Err(ChainError::NotFinite { joint: 5, .. })
    ));
    // A Jacobian with non-finite entries built by other means is refused downstream.
    let q = JointPositions::<Puma560>::from_si_array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6]);
    let mut rows = arm.jacobian::<0>(&q).unwrap().into_si();
    rows[(2, 3)] = f64::NAN;
    let j = kinestat::chain::Jacobian::<Puma560, Base<Puma560>>::from_si(rows);
    let mq = Metric::<Dimensionless, Joints<Puma560>>::identity();
    let err = j.weighted_inverse(&twist_metric(), &mq).unwrap_err();
    assert!(
        matches!(
            err,
            LinalgError::NotFinite {
                row: 2,
                column: 3,
                ..
            }
        ),
        "{err}"
    );
    assert!(kinestat::analysis::decouple_set(&j).is_err());
    assert!(kinestat::analysis::pseudo_inverse_witness(&j).is_err());
}

#[test]
fn nan_link_parameters_are_refused_when_the_chain_is_built() {
    assert!(catalogue::planar_rrr(f64::NAN * m, 1.0 * m).is_err());
    assert!(catalogue::scara(1.0 * m, f64::INFINITY * m).is_err());
}

#[test]
fn metrics_that_are_not_positive_definite_are_refused() {
    for diagonal in [
        [1.0, 1.0, 1.0, 0.1, 0.1, -0.1],
        [1.0, 1.0, 1.0, 0.1, 0.1, 0.0],
        [1.0, 1.0, f64::NAN, 0.1, 0.1, 0.1],
    ] {
        assert!(
            TwistMetric::<Puma560>::from_diagonal_si(diagonal).is_err(),
            "{diagonal:?}"
        );
    }
}

/// A planar RRR from 1 pm to 1000 km: `J# V` in rad/s does not change when every length,
/// the twist's linear part and the metric's weights move with the unit (eq. 4.26–4.27);
/// relative error below 1e-10 over 18 orders of magnitude.
#[test]
fn weighted_inverse_holds_from_picometres_to_megametres() {
    let q = JointPositions::<PlanarRrr>::from_si_array([0.37, -0.81, 1.23]);
    let reference = {
        let j = catalogue::planar_rrr(0.7 * m, 0.45 * m)
            .unwrap()
            .jacobian::<0>(&q)
            .unwrap();
        let v = Twist::<Base<PlanarRrr>>::from_si_array([0.1, 0.2, 0.0, 0.0, 0.0, 0.5]);
        let mq = Metric::<Mass, Joints<PlanarRrr>>::from_diagonal_si([1.0; 3]).unwrap();
        (j.weighted_inverse(&twist_metric(), &mq).unwrap() * v).to_si_array()
    };
    for scale in [1e-12, 1e-6, 1e-3, 1e3, 1e6] {
        let arm = catalogue::planar_rrr(0.7 * scale * m, 0.45 * scale * m).unwrap();
        let j = arm.jacobian::<0>(&q).unwrap();
        let v =
            Twist::<Base<PlanarRrr>>::from_si_array([0.1 * scale, 0.2 * scale, 0.0, 0.0, 0.0, 0.5]);
        // Mass-weighted: kg for translations, kg·m² for rotations.
        let mv = TwistMetric::from_diagonal_si([
            1.0,
            1.0,
            1.0,
            0.1 * scale * scale,
            0.1 * scale * scale,
            0.1 * scale * scale,
        ])
        .unwrap();
        let mq = Metric::<Mass, Joints<PlanarRrr>>::from_diagonal_si([scale * scale; 3]).unwrap();
        let rates = (j.weighted_inverse(&mv, &mq).unwrap() * v).to_si_array();
        for (a, b) in rates.iter().zip(&reference) {
            assert!(
                (a - b).abs() <= 1e-10 * b.abs().max(1.0),
                "scale {scale}: {a} vs {b}"
            );
        }
    }
}

/// At singular configurations `J#` goes through the full-rank factorisation (eq. 1.79–1.81)
/// and still satisfies the Penrose conditions J J# J = J and J# J J# = J#.
#[test]
fn singular_configurations_satisfy_penrose_conditions() {
    let mq6 = Metric::<Dimensionless, Joints<Puma560>>::identity();
    // PUMA 560 stretched: the elbow angle where det J changes sign near θ₃ = −π/2 (not
    // exactly there, because of the a₃ offset), found by bisection; and at a wrist
    // singularity (θ₅ = 0).
    let puma = catalogue::puma560();
    let det = |t3: f64| {
        let q = JointPositions::<Puma560>::from_si_array([0.3, 0.2, t3, 0.4, 0.7, 0.1]);
        puma.jacobian::<0>(&q).unwrap().as_si().determinant()
    };
    let (mut lo, mut hi) = (-2.0, -1.2);
    assert!(det(lo) * det(hi) < 0.0, "no elbow singularity bracketed");
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if det(lo) * det(mid) <= 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    for q in [
        [0.3, 0.2, lo, 0.4, 0.7, 0.1],
        [0.3, 0.2, 0.5, 0.4, 0.0, 0.1],
    ] {
        let j = puma
            .jacobian::<0>(&JointPositions::<Puma560>::from_si_array(q))
            .unwrap();
        let sigma = j.as_si().singular_values();
        assert!(sigma.min() < 1e-12 * sigma.max(), "{q:?} is not singular");
        let ji = j.weighted_inverse(&twist_metric(), &mq6).unwrap();
        let jjj = j * ji * j;
        let scale = j.as_si().abs().max();
        assert!(
            (jjj.as_si() - j.as_si()).abs().max() < 1e-9 * scale,
            "{q:?}"
        );
        let iji = ji * j * ji;
        assert!(
            (iji.as_si() - ji.as_si()).abs().max() < 1e-9 * ji.as_si().abs().max(),
            "{q:?}"
        );
    }
    // SCARA with θ₂ = 0: the arm is stretched, rank 3.
    let scara = catalogue::scara(0.7 * m, 0.45 * m).unwrap();
    let j = scara
        .jacobian::<0>(&JointPositions::<Scara>::from_si_array([
            0.3, 0.0, 0.4, 0.1,
        ]))
        .unwrap();
    let sigma = j.as_si().singular_values();
    assert!(
        sigma.min() < 1e-12 * sigma.max(),
        "SCARA at θ₂ = 0 is singular"
    );
    let mq = Metric::<Mass, Joints<Scara>>::from_diagonal_si([1.0, 1.0, 1.0, 1.0]).unwrap();
    let ji = j.weighted_inverse(&twist_metric(), &mq).unwrap();
    let jjj = j * ji * j;
    assert!((jjj.as_si() - j.as_si()).abs().max() < 1e-9);
}

/// Found by the `numeric` fuzz target: a 3×3 matrix whose only non-zero entries are subnormal
/// (2.07e-317) made nalgebra's Schur iteration run forever. Eigenvalues now come back (here:
/// all of them negligible) or a `NoConvergence` error, never a hang.
#[test]
fn eigenvalues_of_a_subnormal_matrix_return() {
    use kinestat::Matrix;
    kinestat::robot!(Arm: kinestat::joint::Rrr);
    let tiny = 2.070238e-317;
    let a = Matrix::<Dimensionless, Joints<Arm>, Joints<Arm>>::from_si_rows([
        [0.0, 0.0, 0.0],
        [tiny, 0.0, 0.0],
        [0.0, tiny, 0.0],
    ]);
    match a.eigenvalues() {
        Ok(values) => {
            assert_eq!(values.len(), 3);
            assert!(values
                .iter()
                .all(|l| l.re.si().abs() < 1e-300 && l.im.si().abs() < 1e-300));
        }
        Err(e) => assert!(matches!(e, LinalgError::NoConvergence { .. }), "{e}"),
    }
}

/// Found by CI (the `trace_and_determinant_of_squarable_matrices` property): on this plain
/// 4 × 4 (its first entry anywhere in about 1.7953..1.7956) nalgebra's Francis iteration cycles
/// without deflating — it has no exceptional shifts — and the call returned `NoConvergence`;
/// the second matrix is one in a million random ones that does the same. The eigenvalues now
/// come back, and they are the right ones: the elementary symmetric functions of the four
/// values are the sums of principal minors of each order (the coefficients of `det(λI − A)`).
#[test]
fn eigenvalues_of_matrices_on_which_the_francis_iteration_cycles() {
    use kinestat::dimension::AngularVelocity;
    use kinestat::Matrix;
    use nalgebra::{Complex, DMatrix};
    kinestat::robot!(Arm: kinestat::joint::Rrrp);
    let ci_columns = [
        1.79535,
        0.46679421109719504,
        1.378989509670162,
        0.18958019391879236,
        -0.3749794755807241,
        -0.004869986131838422,
        0.10007487483967481,
        -0.6372353884571778,
        0.45713309796972246,
        -1.4015027640696058,
        -0.6032370330350776,
        0.6532125882440883,
        -1.186864311787058,
        -1.3661050522696916,
        0.29610558438545503,
        1.1681468718027168,
    ];
    let random_columns = [
        0.25750387090399807,
        -1.8891281469250676,
        -1.3509004475318172,
        1.4880536565422569,
        -0.8754014540331423,
        1.0105946417696363,
        -1.9598382198870712,
        0.3518369080927779,
        -0.7460531479341048,
        -1.045272894821211,
        -0.4425294540597906,
        -1.5893753390906031,
        1.5825860458935033,
        -0.7336157113357631,
        0.6010263467694696,
        -1.5191097349181928,
    ];
    for columns in [ci_columns, random_columns] {
        let a = DMatrix::from_column_slice(4, 4, &columns);
        let typed =
            Matrix::<AngularVelocity, Joints<Arm>, Joints<Arm>>::from_si(nalgebra::SMatrix::<
                f64,
                4,
                4,
            >::from_column_slice(
                &columns
            ));
        let values: Vec<Complex<f64>> = typed
            .eigenvalues()
            .expect("the eigenvalues of a well-scaled 4 × 4")
            .iter()
            .map(|l| Complex::new(l.re.si(), l.im.si()))
            .collect();
        assert_eq!(values.len(), 4);
        // e_k(λ) from the values, by the recurrence of Π (1 + λᵢ t).
        let mut e = [
            Complex::new(1.0, 0.0),
            Complex::default(),
            Complex::default(),
            Complex::default(),
            Complex::default(),
        ];
        for l in &values {
            for k in (1..=4).rev() {
                let previous = e[k - 1];
                e[k] += previous * l;
            }
        }
        // Σ of the principal k × k minors, from the matrix alone.
        let minors = |k: usize| -> f64 {
            (0u32..16)
                .filter(|mask| mask.count_ones() as usize == k)
                .map(|mask| {
                    let rows: Vec<usize> = (0..4).filter(|i| mask & (1 << i) != 0).collect();
                    a.select_rows(&rows).select_columns(&rows).determinant()
                })
                .sum()
        };
        for (k, ek) in e.iter().enumerate().skip(1) {
            let expected = minors(k);
            let tolerance = 1e-12 * 4f64.powi(k as i32);
            assert!(
                (ek.re - expected).abs() < tolerance && ek.im.abs() < tolerance,
                "e_{k}: {ek} against the principal minors' {expected}"
            );
        }
    }
}

/// Found by the `numeric` fuzz target: a metric whose entries are all 8.9e-159 is singular
/// (rank one), but rounding let its Cholesky factorisation through, and `J#` overflowed to
/// infinity. Such a metric is now refused: a pivot that is round-off against its diagonal is
/// not positive definite, in any units.
#[test]
fn a_rank_one_metric_is_refused_even_when_rounding_lets_cholesky_through() {
    let c = 8.89096555368769e-159;
    let err =
        TwistMetric::<Puma560>::from_si(nalgebra::SMatrix::<f64, 6, 6>::repeat(c)).unwrap_err();
    assert!(
        matches!(err, LinalgError::NotPositiveDefinite { .. }),
        "{err}"
    );
    // Scaled to ordinary sizes it is refused too, and a well-conditioned tiny metric is not.
    assert!(TwistMetric::<Puma560>::from_si(nalgebra::SMatrix::<f64, 6, 6>::repeat(1.0)).is_err());
    assert!(
        TwistMetric::<Puma560>::from_si(nalgebra::SMatrix::<f64, 6, 6>::identity() * c).is_ok()
    );
    // The same check guards `Matrix::cholesky`, which `Metric::new` shares.
    type Gram = kinestat::Matrix<
        Mass,
        kinestat::space::Dual<TwistShape<Base<Puma560>>>,
        TwistShape<Base<Puma560>>,
    >;
    let err = Gram::from_si(nalgebra::SMatrix::<f64, 6, 6>::repeat(c))
        .cholesky()
        .err();
    assert!(matches!(err, Some(LinalgError::NotPositiveDefinite { .. })));
}

/// `J#` over the whole range of `f64` (issue 14, goal 3): a finite Jacobian scaled by `s`
/// from 1e-300 to 1e300, metrics fixed, gives `J#(J) / s` to 1e-8 relative wherever that is
/// a normal `f64`, or a typed error — never `Ok` with NaN, ∞ or zeros. The law checked is
/// `(s J)# = J# / s`, which holds for every weighted inverse.
#[test]
fn weighted_inverse_over_the_whole_range_of_f64() {
    use kinestat::catalogue::Panda;
    use kinestat::chain::Jacobian;
    use kinestat::dimension::MomentOfInertia;
    let q = JointPositions::<Panda>::from_si_array([0.3, -0.7, 0.5, -1.9, 0.4, 1.6, -0.8]);
    let j = catalogue::panda().jacobian::<0>(&q).unwrap();
    let mv = twist_metric::<Panda>();
    let mq = Metric::<MomentOfInertia, Joints<Panda>>::from_diagonal_si([
        1.0, 0.8, 0.6, 0.5, 0.3, 0.2, 0.1,
    ])
    .unwrap();
    let reference = *j.weighted_inverse(&mv, &mq).unwrap().as_si();
    let right = *j.weighted_right_inverse(&mq).unwrap().as_si();
    let largest = reference.amax();
    let mut answered = 0;
    for k in -30..=30 {
        let s = 10f64.powi(10 * k);
        let scaled = Jacobian::<Panda, Base<Panda>>::from_si(j.as_si() * s);
        for (what, result, base) in [
            ("J#", scaled.weighted_inverse(&mv, &mq), reference),
            ("right J#", scaled.weighted_right_inverse(&mq), right),
        ] {
            match result {
                Ok(x) => {
                    let x = x.as_si();
                    assert!(
                        x.iter().all(|v| v.is_finite()),
                        "{what} s = {s:e}: not finite"
                    );
                    let expected = base / s;
                    let error = (x - expected).amax() / (largest / s);
                    assert!(error < 1e-8, "{what} s = {s:e}: relative error {error:e}");
                    answered += 1;
                }
                Err(e) => {
                    // Only where J#/s is not a normal f64 may the answer be an error.
                    let out_of_range =
                        largest / s > f64::MAX / 10.0 || largest / s < f64::MIN_POSITIVE * 1e16;
                    assert!(out_of_range, "{what} s = {s:e}: {e}");
                }
            }
        }
    }
    assert!(answered >= 2 * 59, "answered {answered}");
    // One huge entry: an answer that is right (Penrose: J J# J = J) or a typed error.
    let mut one_huge = *j.as_si();
    one_huge[(2, 3)] = 1e300;
    let one_huge = Jacobian::<Panda, Base<Panda>>::from_si(one_huge);
    if let Ok(x) = one_huge.weighted_inverse(&mv, &mq) {
        let x = x.as_si();
        assert!(x.iter().all(|v| v.is_finite()) && x.amax() > 0.0);
        let back = one_huge.as_si() * x * one_huge.as_si();
        assert!((back - one_huge.as_si()).amax() <= 1e-8 * one_huge.as_si().amax());
    }
}

/// A damping `λ` that is negative (it would undo the regularization: `JᵀMJ + λM_x` can lose
/// definiteness), infinite or NaN is a typed error naming `λ`, not a solve; `λ = 0` is the
/// weighted inverse.
#[test]
fn a_damping_that_is_negative_or_not_finite_is_refused() {
    use kinestat::dimension::MomentOfInertia;
    use kinestat::Quantity;
    let scara = catalogue::scara(0.4 * m, 0.3 * m).unwrap();
    let q = JointPositions::<Scara>::from_si_array([0.3, 0.8, 0.0, 0.1]);
    let j = scara.jacobian::<0>(&q).unwrap();
    let mv =
        Metric::<Mass, TwistShape<Base<Scara>>>::from_diagonal_si([1.0, 1.0, 1.0, 0.1, 0.1, 0.1])
            .unwrap();
    let mq = Metric::<MomentOfInertia, Joints<Scara>>::from_diagonal_si_fn(|_| 1.0).unwrap();
    assert!(j.damped_inverse(&mv, &mq, Quantity::from_si(0.0)).is_ok());
    for bad in [-0.1, -f64::MIN_POSITIVE, f64::INFINITY, f64::NAN] {
        let err = j
            .damped_inverse(&mv, &mq, Quantity::from_si(bad))
            .unwrap_err();
        assert!(
            matches!(
                err,
                LinalgError::InvalidParameter {
                    parameter: "the damping λ",
                    ..
                }
            ),
            "λ = {bad}: {err}"
        );
    }
}

/// The powers of length of `det(JᵀJ)` (Table 3.2) for an arm whose terms leave `f64` in SI —
/// a SCARA of links 1e200 m (terms up to L⁴ = 1e800 m⁴) or 1e-200 m — are an overflow
/// error, never an infinite or a dropped coefficient; at 1 m they are an answer.
#[test]
fn length_powers_beyond_f64_are_an_overflow_error() {
    use kinestat::analysis::LengthPowers;
    let q = JointPositions::<Scara>::from_si_array([0.3, 0.8, 0.0, 0.1]);
    let powers = |l: f64| {
        let scara = catalogue::scara(0.4 * l * m, 0.3 * l * m).unwrap();
        LengthPowers::of_det_jtj(&scara.jacobian::<0>(&q).unwrap())
    };
    let plain = powers(1.0).unwrap();
    assert!(plain.terms.iter().all(|(_, c)| c.is_finite() && *c != 0.0));
    for l in [1e200, 1e-200] {
        assert!(
            matches!(powers(l), Err(LinalgError::Overflow { .. })),
            "lengths × {l:e}: {:?}",
            powers(l)
        );
    }
}
