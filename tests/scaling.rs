//! Scale-aware kernels: the SVD and the weighted SVD of a matrix scaled by 10^k, k from −300 to
//! 300, either obey the scaling law of the unscaled answer — σᵢ(10ᵏ A) = 10ᵏ σᵢ(A), and for the
//! weighted SVD σᵢ²(10ᵏ A) = 10²ᵏ σᵢ²(A), σᵢ²(A; 10ᵏ M_u) = 10ᵏ σᵢ²(A; M_u) (eq. 1.80: the
//! σᵢ² are those of L_uᵀ A L_x⁻ᵀ) — or are an error. Never `Ok` with a wrong, infinite or zero
//! value. Before the power-of-two equilibration inside the Jacobi sweeps, the weighted SVD
//! returned the unrotated column norms for k ≥ 78 and did not converge for k ≤ −90.

use kinestat::catalogue::{self, Panda};
use kinestat::dimension::{Length, Mass, MomentOfInertia};
use kinestat::robot::{Base, JointPositions, Joints};
use kinestat::screw::TwistShape;
use kinestat::{LinalgError, Matrix, Metric, UniformShape};

/// σᵢ of the 3 × 3 integer matrix of `tests/linalg.rs` (Σσ² = ‖A‖²_F = 21) times 10ᵏ.
#[test]
fn svd_obeys_its_scaling_law_from_1e_minus_300_to_1e300() {
    let rows = [[1.0, 2.0, 2.0], [2.0, -1.0, -1.0], [2.0, 1.0, -1.0]];
    let a = Matrix::<Length, UniformShape<3>, UniformShape<3>>::from_si_rows(rows);
    let reference: Vec<f64> = a
        .svd()
        .unwrap()
        .singular_values
        .iter()
        .map(|s| s.si())
        .collect();
    let sum: f64 = reference.iter().map(|s| s * s).sum();
    assert!((sum - 21.0).abs() < 1e-12);
    for k in -300..=300 {
        let scale = 10f64.powi(k);
        let scaled = Matrix::<Length, UniformShape<3>, UniformShape<3>>::from_si_rows(
            rows.map(|row| row.map(|x| x * scale)),
        );
        // Every σ fits an f64 here (at most √21 · 10³⁰⁰): the answer must be Ok and right.
        let svd = scaled.svd().unwrap_or_else(|e| panic!("k = {k}: {e}"));
        for (s, r) in svd.singular_values.iter().zip(&reference) {
            let back = s.si() / scale;
            assert!(
                (back - r).abs() <= 1e-13 * reference[0],
                "k = {k}: σ = {} ≠ {r} · 10^{k}",
                s.si()
            );
        }
    }
}

fn panda_jacobian() -> kinestat::chain::Jacobian<Panda, Base<Panda>> {
    let q = JointPositions::<Panda>::from_si_array([0.3, -0.7, 0.5, -1.9, 0.4, 1.6, -0.8]);
    catalogue::panda().jacobian::<0>(&q).unwrap()
}

/// A twist metric (kg: mass on the linear rows) and a joint metric (kg·m²) of the Panda.
type Metrics = (
    Metric<Mass, TwistShape<Base<Panda>>>,
    Metric<MomentOfInertia, Joints<Panda>>,
);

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
    let j = panda_jacobian();
    let (mv, mq) = metrics(1.0);
    let reference: Vec<f64> = j
        .weighted_svd(&mv, &mq)
        .unwrap()
        .singular_values_squared
        .iter()
        .map(|s| s.si())
        .collect();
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

/// The twist metric scaled: M_u × 10ᵏ gives σᵢ² × 10ᵏ (eq. 1.80), over the whole range where
/// the metric itself is accepted.
#[test]
fn weighted_svd_follows_the_metric_scale() {
    let j = panda_jacobian();
    let (mv, mq) = metrics(1.0);
    let reference: Vec<f64> = j
        .weighted_svd(&mv, &mq)
        .unwrap()
        .singular_values_squared
        .iter()
        .map(|s| s.si())
        .collect();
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
