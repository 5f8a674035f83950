//! Scale-aware kernels (the plain SVD is swept in `tests/range.rs`): the weighted SVD of a
//! matrix scaled by 10^k, k from −300 to 300, either obeys the scaling law of the unscaled
//! answer — σᵢ²(10ᵏ A) = 10²ᵏ σᵢ²(A), σᵢ²(A; 10ᵏ M_u) = 10ᵏ σᵢ²(A; M_u) (eq. 1.80: the
//! σᵢ² are those of L_uᵀ A L_x⁻ᵀ) — or is an error. Never `Ok` with a wrong, infinite or zero
//! value. Before the power-of-two equilibration inside the Jacobi sweeps, the weighted SVD
//! returned the unrotated column norms for k ≥ 78 and did not converge for k ≤ −90.

use kinestat::catalogue::{self, Panda};
use kinestat::dimension::{Mass, MomentOfInertia};
use kinestat::robot::{Base, JointPositions, Joints};
use kinestat::screw::TwistShape;
use kinestat::{LinalgError, Metric};

fn panda_jacobian() -> kinestat::chain::Jacobian<Panda, Base<Panda>> {
    let q = JointPositions::<Panda>::from_si_array([0.3, -0.7, 0.5, -1.9, 0.4, 1.6, -0.8]);
    catalogue::panda().jacobian::<0>(&q).unwrap()
}

/// A twist metric (kg: mass on the linear rows) and a joint metric (kg·m²) of the Panda.
type Metrics = (
    Metric<Mass, TwistShape<Base<Panda>>>,
    Metric<MomentOfInertia, Joints<Panda>>,
);

/// The Panda's ⁰J and its weighted σᵢ² with the metrics of [`metrics`], checked against a
/// sum that needs no SVD: Σσᵢ² = ‖B‖²_F = tr(M_u J M_x⁻¹ Jᵀ) for B = L_uᵀ J L_x⁻ᵀ (eq. 1.80).
fn panda_reference() -> (kinestat::chain::Jacobian<Panda, Base<Panda>>, Vec<f64>) {
    let j = panda_jacobian();
    let (mv, mq) = metrics(1.0);
    let reference: Vec<f64> = j
        .weighted_svd(&mv, &mq)
        .unwrap()
        .singular_values_squared
        .iter()
        .map(|s| s.si())
        .collect();
    let a = j.as_si();
    let trace = (mv.matrix().as_si() * a * mq.inverse_si() * a.transpose()).trace();
    let sum: f64 = reference.iter().sum();
    assert!((sum - trace).abs() <= 1e-12 * trace, "{sum} vs {trace}");
    (j, reference)
}

fn metrics(twist_scale: f64) -> Metrics {
    (
        Metric::from_diagonal_si([2.0, 2.0, 2.0, 0.05, 0.05, 0.05].map(|x| x * twist_scale))
            .unwrap(),
        Metric::from_diagonal_si([0.5, 0.4, 0.3, 0.3, 0.1, 0.1, 0.05]).unwrap(),
    )
}

/// The Panda's ⁰J with lengths scaled: J × 10ᵏ gives σᵢ² × 10²ᵏ, Ok wherever 10²ᵏ σ₁² and
/// 10²ᵏ σ₆² are normal numbers (|k| ≤ 150 here), an error where they are not.
#[test]
fn weighted_svd_obeys_its_scaling_law_or_is_an_error() {
    let (j, reference) = panda_reference();
    let (mv, mq) = metrics(1.0);
    // A 6 × 7 Jacobian of full row rank: six σ², all well away from zero here.
    assert_eq!(reference.len(), 6);
    assert!(reference[5] > 1e-6 * reference[0], "{reference:?}");
    let (mut ok, mut err) = (Vec::new(), Vec::new());
    for k in -300..=300 {
        let scale = 10f64.powi(k);
        match (j * scale).weighted_svd(&mv, &mq) {
            Ok(svd) => {
                ok.push(k);
                for (i, (s, r)) in svd
                    .singular_values_squared
                    .iter()
                    .zip(&reference)
                    .enumerate()
                {
                    let back = s.si() / scale / scale;
                    assert!(s.si().is_finite(), "k = {k}: σ²_{i} = {}", s.si());
                    assert!(
                        (back - r).abs() <= 1e-10 * reference[0],
                        "k = {k}: σ²_{i} = {} ≠ {r} · 10^{}",
                        s.si(),
                        2 * k
                    );
                }
            }
            Err(e) => {
                assert!(matches!(e, LinalgError::Overflow { .. }), "k = {k}: {e}");
                err.push(k);
            }
        }
    }
    for k in -150..=150 {
        assert!(ok.contains(&k), "k = {k} should be in range: {err:?}");
    }
    // 10^310 · σ₁² is no f64: beyond k = 155 every answer is an error.
    assert!((156..=300).all(|k| err.contains(&k)), "{ok:?}");
}

/// The twist metric scaled: M_u × 10ᵏ gives σᵢ² × 10ᵏ (eq. 1.80), for |k| ≤ 150 (where
/// 10ᵏ σᵢ² stays a normal number).
#[test]
fn weighted_svd_follows_the_metric_scale() {
    let (j, reference) = panda_reference();
    let (_, mq) = metrics(1.0);
    for k in -150..=150 {
        let scale = 10f64.powi(k);
        let (mv_k, _) = metrics(scale);
        let svd = j
            .weighted_svd(&mv_k, &mq)
            .unwrap_or_else(|e| panic!("k = {k}: {e}"));
        for (s, r) in svd.singular_values_squared.iter().zip(&reference).take(6) {
            let back = s.si() / scale;
            assert!(
                (back - r).abs() <= 1e-10 * reference[0],
                "k = {k}: {} vs {r}",
                s.si()
            );
        }
    }
}

/// `J#` does not depend on the scale of either metric (eq. 1.80: scaling `M_u` by c scales
/// `L_u` by √c and `B†` by 1/√c). With the metrics of the SCARA (tall: the left-inverse
/// path) and of the Panda (wide: the right-inverse path) scaled by 10ᵏ, k from −300 to 300,
/// and down to the last normal numbers, `J#` is the unscaled one. Below, a metric with
/// subnormal entries (1e-310), whose inverse is beyond `f64`, is refused: it was accepted,
/// and `J#` with it was `Ok(NaN)` for the SCARA and 88 % off for the Panda.
#[test]
fn weighted_inverse_does_not_depend_on_the_metrics_scale() {
    // A macro, not a generic function: the storage of a generic robot's matrices is a type
    // the test cannot do arithmetic on.
    macro_rules! check {
        ($robot:ty, $j:expr, $twist:expr, $joints:expr) => {{
            let (j, twist, joints) = ($j, $twist, $joints);
            let metric_v = |scale: f64| {
                Metric::<Mass, TwistShape<Base<$robot>>>::from_diagonal_si(
                    twist.map(|x: f64| x * scale),
                )
            };
            let metric_q = |scale: f64| {
                Metric::<MomentOfInertia, Joints<$robot>>::from_diagonal_si(
                    joints.map(|x: f64| x * scale),
                )
            };
            let reference = j
                .weighted_inverse(&metric_v(1.0).unwrap(), &metric_q(1.0).unwrap())
                .unwrap();
            let size = reference.as_si().amax();
            // Powers of ten, and the last decades above the subnormal range for the smallest
            // entry (0.05): 5e-307 · 0.05 = 2.5e-308 is still a normal number.
            let scales = (-300..=300)
                .map(|k| 10f64.powi(k))
                .chain([1e-303, 1e-304, 1e-305, 1e-306, 5e-307]);
            for scale in scales {
                for (mv, mq) in [
                    (metric_v(scale), metric_q(1.0)),
                    (metric_v(1.0), metric_q(scale)),
                    (metric_v(scale), metric_q(scale)),
                ] {
                    let (mv, mq) = (mv.unwrap(), mq.unwrap());
                    let inverse = j
                        .weighted_inverse(&mv, &mq)
                        .unwrap_or_else(|e| panic!("scale {scale:e}: {e}"));
                    let error = (inverse.as_si() - reference.as_si()).amax();
                    assert!(
                        error <= 1e-9 * size,
                        "scale {scale:e}: off by {error} of {size}"
                    );
                }
            }
            // Below the normal range the metric itself is refused: its inverse is no f64.
            assert!(matches!(
                metric_v(1e-310),
                Err(LinalgError::Overflow { .. })
            ));
            assert!(matches!(
                metric_q(1e-310),
                Err(LinalgError::Overflow { .. })
            ));
        }};
    }
    let q4 = JointPositions::<catalogue::Scara>::from_si_array([0.3, 0.8, -0.4, 0.1]);
    let scara = catalogue::scara(0.4 * kinestat::units::m, 0.3 * kinestat::units::m)
        .unwrap()
        .jacobian::<0>(&q4)
        .unwrap();
    check!(
        catalogue::Scara,
        scara,
        [2.0, 2.0, 2.0, 0.05, 0.05, 0.05],
        [0.5, 0.3, 0.1, 2.0]
    );
    check!(
        Panda,
        panda_jacobian(),
        [2.0, 2.0, 2.0, 0.05, 0.05, 0.05],
        [0.5, 0.4, 0.3, 0.3, 0.1, 0.1, 0.05]
    );
}

/// The damped inverse `D(A, λ) = (AᵀM_uA + λM_x)⁻¹AᵀM_u` obeys `D(cA, c²λ) = D(A, λ)/c`.
/// For the SCARA with λ = 0 (its weighted left inverse, eq. 4.8) and the Panda with λ > 0,
/// c = 10ᵏ from 1e-300 to 1e300: right, or an error. With J × 1e-160 and λ = 0 it was `Ok`
/// and 0.8 % off (a Gram matrix of subnormal numbers).
#[test]
fn damped_inverse_obeys_its_scaling_law() {
    use kinestat::chain::JacobianDamping;
    use kinestat::Quantity;
    macro_rules! check {
        ($robot:ty, $j:expr, $twist:expr, $joints:expr, $lambda:expr) => {{
            let j = $j;
            let mv = Metric::<Mass, TwistShape<Base<$robot>>>::from_diagonal_si($twist).unwrap();
            let mq = Metric::<MomentOfInertia, Joints<$robot>>::from_diagonal_si($joints).unwrap();
            let lambda: f64 = $lambda;
            let damping = |c: f64| {
                Quantity::<JacobianDamping<$robot, Mass, MomentOfInertia>>::from_si(lambda * c * c)
            };
            let reference = j.damped_inverse(&mv, &mq, damping(1.0)).unwrap();
            let size = reference.as_si().amax();
            let mut ok = 0;
            for k in -300..=300 {
                let c = 10f64.powi(k);
                // c²λ itself must be a number for the law to be asked.
                if !(lambda * c * c).is_finite()
                    || (lambda > 0.0 && (lambda * c * c) < f64::MIN_POSITIVE)
                {
                    continue;
                }
                match (j * c).damped_inverse(&mv, &mq, damping(c)) {
                    Ok(d) => {
                        let error = (d.as_si() * c - reference.as_si()).amax();
                        assert!(error <= 1e-9 * size, "k = {k}: off by {error} of {size}");
                        ok += 1;
                    }
                    Err(e) => assert!(matches!(e, LinalgError::Overflow { .. }), "k = {k}: {e}"),
                }
            }
            ok
        }};
    }
    let q4 = JointPositions::<catalogue::Scara>::from_si_array([0.3, 0.8, -0.4, 0.1]);
    let scara = catalogue::scara(0.4 * kinestat::units::m, 0.3 * kinestat::units::m)
        .unwrap()
        .jacobian::<0>(&q4)
        .unwrap();
    let ok = check!(
        catalogue::Scara,
        scara,
        [2.0, 2.0, 2.0, 0.05, 0.05, 0.05],
        [0.5, 0.3, 0.1, 2.0],
        0.0
    );
    // D(cA) = D(A)/c fits an f64 from 1e-300 to 1e300: every scale answers.
    assert_eq!(ok, 601);
    let ok = check!(
        Panda,
        panda_jacobian(),
        [2.0, 2.0, 2.0, 0.05, 0.05, 0.05],
        [0.5, 0.4, 0.3, 0.3, 0.1, 0.1, 0.05],
        1e-3
    );
    assert!(ok > 250, "{ok}");
}

/// With J × 1e-160 and a damping of 1 the damping outweighs `JᵀM_uJ` by 1e320: the answer is
/// `λ⁻¹ M_x⁻¹ JᵀM_u` (the first term of `(λM_x + JᵀM_uJ)⁻¹` in powers of `J`) to rounding,
/// of order 1e-160 — a number, so it must be given, not refused because the damping scaled
/// with J would overflow.
#[test]
fn damped_inverse_of_a_tiny_jacobian_with_a_large_damping_is_the_damping_term() {
    use kinestat::chain::JacobianDamping;
    use kinestat::Quantity;
    let j = panda_jacobian() * 1e-160;
    let (mv, mq) = metrics(1.0);
    let lambda = Quantity::<JacobianDamping<Panda, Mass, MomentOfInertia>>::from_si(1.0);
    let d = j.damped_inverse(&mv, &mq, lambda).unwrap();
    let expected = mq.inverse_si() * j.as_si().transpose() * mv.matrix().as_si();
    let size = expected.amax();
    assert!(size > 1e-161 && size < 1e-158, "{size}");
    assert!((d.as_si() - expected).amax() <= 1e-12 * size);
}
