//! Numerical honesty over the whole range of `f64`: every public call that computes numbers,
//! given finite inputs scaled by 10ᵏ for k from −300 to 300, either answers what the
//! unscaled answer and the call's scaling law say it must (to the accuracy its docs state), or
//! returns an error. Never a third kind: `Ok` with NaN, an infinity, a zero where the true value
//! is not zero, or a number off by more than the stated accuracy.
//!
//! The laws are those of a change of units (the seed's eq. 4.26–4.27 and their analogues):
//! scaling a matrix by `c` scales its singular values and eigenvalues by `c`, its inverses by
//! `1/c` and its determinant by `cⁿ`; scaling a robot's lengths by `c` scales the linear part of
//! every pose and of every revolute joint's screw by `c`, its moments of inertia by `c²`; masses
//! and joint rates scale the dynamics linearly and quadratically. Lengths, metrics, masses and
//! rates are scaled apart.
//!
//! Each sweep records where the call was right and where it was an error; the table is printed
//! (`cargo test --test range -- --nocapture`) and each test asserts that nothing was wrong and
//! that the call was right over the range where its true answer is an `f64`.

use std::fmt::Write as _;

use kinestat::catalogue::{self, Panda};
use kinestat::chain::{DhRow, SerialChain};
use kinestat::dimension::{Length, Mass, MomentOfInertia};
use kinestat::dynamics::{Dynamics, Gravity};
use kinestat::inertia::RigidBody;
use kinestat::robot::{Base, JointAccelerations, JointForces, JointPositions, JointRates, Joints};
use kinestat::screw::TwistShape;
use kinestat::units::{m, rad};
use kinestat::{Matrix, Metric, Quantity, UniformShape};

/// The exponents swept: 10ᵏ for k from −300 to 300.
const EXPONENTS: std::ops::RangeInclusive<i32> = -300..=300;

/// What a call gave at one scale.
enum Outcome {
    /// The scaled answer obeys the law.
    Right,
    /// A typed error (its message).
    Error(String),
    /// `Ok` with a wrong number: what was wrong.
    Wrong(String),
}

/// One call's sweep: where it was right, where an error, and what was wrong.
struct Sweep {
    call: &'static str,
    right: Vec<i32>,
    error: Vec<(i32, String)>,
    wrong: Vec<(i32, String)>,
}

impl Sweep {
    fn run(call: &'static str, mut f: impl FnMut(i32, f64) -> Outcome) -> Sweep {
        let mut sweep = Sweep {
            call,
            right: Vec::new(),
            error: Vec::new(),
            wrong: Vec::new(),
        };
        for k in EXPONENTS {
            match f(k, 10f64.powi(k)) {
                Outcome::Right => sweep.right.push(k),
                Outcome::Error(e) => sweep.error.push((k, e)),
                Outcome::Wrong(w) => sweep.wrong.push((k, w)),
            }
        }
        println!("{}", sweep.line());
        sweep
    }

    /// `call | right k | error k`, as the note's table gives it.
    fn line(&self) -> String {
        let errors: Vec<i32> = self.error.iter().map(|(k, _)| *k).collect();
        let mut line = format!(
            "| `{}` | {} | {} |",
            self.call,
            spans(&self.right),
            spans(&errors)
        );
        if let Some((k, e)) = self.error.first() {
            let _ = write!(line, " first error (k = {k}): {e} |");
        }
        for (k, w) in self.wrong.iter().take(3) {
            let _ = write!(line, " WRONG at k = {k}: {w} |");
        }
        line
    }

    /// Nothing wrong, and right for every k in `range` (where the true answer is an `f64`).
    fn right_over(self, range: std::ops::RangeInclusive<i32>) {
        assert!(
            self.wrong.is_empty(),
            "{}: wrong answers: {:?}",
            self.call,
            self.wrong.iter().take(5).collect::<Vec<_>>()
        );
        let missing: Vec<i32> = range.filter(|k| !self.right.contains(k)).collect();
        assert!(
            missing.is_empty(),
            "{}: not right at k in {}: {:?}",
            self.call,
            spans(&missing),
            self.error.iter().take(3).collect::<Vec<_>>()
        );
    }
}

/// `−300…155, 160` for a sorted list of exponents.
fn spans(ks: &[i32]) -> String {
    if ks.is_empty() {
        return "—".into();
    }
    let mut out = Vec::new();
    let mut start = ks[0];
    let mut end = ks[0];
    for &k in &ks[1..] {
        if k == end + 1 {
            end = k;
        } else {
            out.push((start, end));
            start = k;
            end = k;
        }
    }
    out.push((start, end));
    out.iter()
        .map(|&(a, b)| {
            if a == b {
                format!("{a}")
            } else {
                format!("{a}…{b}")
            }
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// Whether `got` is `expected` to `tolerance` of the largest `|expected|` (normwise), with
/// every number finite; `unscale` maps a scaled answer back (it divides by the law's factor).
fn compare(got: &[f64], expected: &[f64], unscale: impl Fn(f64) -> f64, tolerance: f64) -> Outcome {
    if got.len() != expected.len() {
        return Outcome::Wrong(format!(
            "{} numbers, expected {}",
            got.len(),
            expected.len()
        ));
    }
    if let Some(x) = got.iter().find(|x| !x.is_finite()) {
        return Outcome::Wrong(format!("Ok({x})"));
    }
    let size = expected.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
    let error = got
        .iter()
        .zip(expected)
        .map(|(g, e)| (unscale(*g) - e).abs())
        .fold(0.0_f64, f64::max);
    if error <= tolerance * size {
        Outcome::Right
    } else {
        Outcome::Wrong(format!("off by {:.2e} of {size:.2e}", error))
    }
}

/// An `Ok` compared with `compare`, an `Err` recorded as an error.
fn judged<T, E: std::fmt::Display>(
    result: Result<T, E>,
    numbers: impl FnOnce(T) -> Vec<f64>,
    expected: &[f64],
    unscale: impl Fn(f64) -> f64,
    tolerance: f64,
) -> Outcome {
    match result {
        Ok(value) => compare(&numbers(value), expected, unscale, tolerance),
        Err(e) => Outcome::Error(e.to_string()),
    }
}

/// Relative accuracy asked of the kernels at every scale: that of the unscaled answer, which
/// the power-of-two rescaling keeps bit for bit where it applies.
const ACCURACY: f64 = 1e-9;

// ---------------------------------------------------------------------------------------------
// Linear algebra: a matrix scaled by c.

type Uniform3 = Matrix<Length, UniformShape<3>, UniformShape<3>>;

/// The 3 × 3 integer matrix of `tests/linalg.rs` (σ² sum to 21, det = 10).
const A: [[f64; 3]; 3] = [[1.0, 2.0, 2.0], [2.0, -1.0, -1.0], [2.0, 1.0, -1.0]];
/// A symmetric positive definite matrix.
const S: [[f64; 3]; 3] = [[4.0, 1.0, 0.5], [1.0, 3.0, 0.2], [0.5, 0.2, 2.0]];
/// A matrix with a complex pair of eigenvalues.
const E: [[f64; 3]; 3] = [[1.0, 2.0, 0.0], [-1.0, 1.0, 3.0], [0.5, 0.0, 2.0]];

fn scaled<const R: usize, const C: usize>(rows: [[f64; C]; R], c: f64) -> [[f64; C]; R] {
    rows.map(|row| row.map(|x| x * c))
}

/// A typed matrix's SI numbers, column-major.
macro_rules! si {
    ($a:expr) => {
        $a.as_si().iter().copied().collect::<Vec<f64>>()
    };
}

#[test]
fn square_matrices_inverse_determinant_trace() {
    let a = Uniform3::from_si_rows(A);
    let inverse = si!(&a.try_inverse().unwrap());
    Sweep::run("Matrix::try_inverse", |_, c| {
        judged(
            Uniform3::from_si_rows(scaled(A, c)).try_inverse(),
            |x| si!(&x),
            &inverse,
            |x| x * c,
            ACCURACY,
        )
    })
    .right_over(EXPONENTS);

    let det = a.determinant().unwrap().si();
    assert!((det - 10.0).abs() < 1e-12, "{det}");
    // det(cA) = c³ det A is an f64 for |3k| ≤ 307.
    Sweep::run("Matrix::determinant", |_, c| {
        judged(
            Uniform3::from_si_rows(scaled(A, c)).determinant(),
            |d| vec![d.si()],
            &[det],
            |x| x / c / c / c,
            ACCURACY,
        )
    })
    .right_over(-102..=102);

    let trace = a.trace().si();
    Sweep::run("Matrix::trace", |_, c| {
        compare(
            &[Uniform3::from_si_rows(scaled(A, c)).trace().si()],
            &[trace],
            |x| x / c,
            ACCURACY,
        )
    })
    .right_over(EXPONENTS);

    let s = Matrix::<Length, UniformShape<3>, UniformShape<3>>::from_si_rows(S);
    let unit = si!(&s.unit_consistent_inverse().unwrap());
    Sweep::run("Matrix::unit_consistent_inverse", |_, c| {
        judged(
            Uniform3::from_si_rows(scaled(S, c)).unit_consistent_inverse(),
            |x| si!(&x),
            &unit,
            |x| x * c,
            ACCURACY,
        )
    })
    .right_over(EXPONENTS);
}

#[test]
fn decompositions_eigen_svd_cholesky() {
    let a = Uniform3::from_si_rows(A);
    let sigma: Vec<f64> = a
        .svd()
        .unwrap()
        .singular_values
        .iter()
        .map(|s| s.si())
        .collect();
    // An oracle apart from the SVD: Σσᵢ² = ‖A‖²_F = 21.
    let sum: f64 = sigma.iter().map(|s| s * s).sum();
    assert!((sum - 21.0).abs() < 1e-12, "{sum}");
    Sweep::run("Matrix::svd", |_, c| {
        judged(
            Uniform3::from_si_rows(scaled(A, c)).svd(),
            |svd| svd.singular_values.iter().map(|s| s.si()).collect(),
            &sigma,
            |x| x / c,
            ACCURACY,
        )
    })
    .right_over(EXPONENTS);

    // Eigenvalues as (re, im) sorted by real part then imaginary part.
    let eigen = |rows: [[f64; 3]; 3]| {
        Uniform3::from_si_rows(rows).eigenvalues().map(|values| {
            let mut pairs: Vec<(f64, f64)> =
                values.iter().map(|z| (z.re.si(), z.im.si())).collect();
            pairs.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
            pairs
                .into_iter()
                .flat_map(|(re, im)| [re, im])
                .collect::<Vec<f64>>()
        })
    };
    let lambda = eigen(E).unwrap();
    assert!(
        lambda.iter().skip(1).step_by(2).any(|im| im.abs() > 0.1),
        "{lambda:?}"
    );
    Sweep::run("Matrix::eigenvalues", |_, c| {
        judged(eigen(scaled(E, c)), |x| x, &lambda, |x| x / c, ACCURACY)
    })
    .right_over(EXPONENTS);

    let s = Uniform3::from_si_rows(S);
    let reference = s.symmetric_eigen().unwrap();
    let values: Vec<f64> = reference.values.as_si().iter().copied().collect();
    Sweep::run("Matrix::symmetric_eigen", |_, c| {
        match Uniform3::from_si_rows(scaled(S, c)).symmetric_eigen() {
            Err(e) => Outcome::Error(e.to_string()),
            Ok(eig) => {
                let got: Vec<f64> = eig.values.as_si().iter().copied().collect();
                match compare(&got, &values, |x| x / c, ACCURACY) {
                    Outcome::Right => {
                        // The same eigenvectors, up to sign: |vᵢ · v'ᵢ| = 1.
                        let (v, w) = (eig.vectors.as_si(), reference.vectors.as_si());
                        let worst = (0..3)
                            .map(|j| (v.column(j).dot(&w.column(j)).abs() - 1.0).abs())
                            .fold(0.0, f64::max);
                        if worst <= 1e-9 {
                            Outcome::Right
                        } else {
                            Outcome::Wrong(format!("eigenvectors turned by {worst:.1e}"))
                        }
                    }
                    other => other,
                }
            }
        }
    })
    .right_over(EXPONENTS);

    // The Cholesky factorisation's solve, inverse and determinant: S⁻¹b/c, S⁻¹/c, c³ det S.
    let chol = s.cholesky().unwrap();
    let b = kinestat::Vector::<Length, UniformShape<3>>::from_si_array([1.0, -2.0, 0.5]);
    let solved: Vec<f64> = chol.solve(&b).as_si().iter().copied().collect();
    let inverse = si!(&chol.inverse());
    let det = chol.determinant().unwrap().si();
    Sweep::run("Cholesky::solve", |_, c| {
        judged(
            Uniform3::from_si_rows(scaled(S, c)).cholesky(),
            |ch| ch.solve(&b).as_si().iter().copied().collect(),
            &solved,
            |x| x * c,
            ACCURACY,
        )
    })
    .right_over(EXPONENTS);
    Sweep::run("Cholesky::inverse", |_, c| {
        judged(
            Uniform3::from_si_rows(scaled(S, c)).cholesky(),
            |ch| si!(&ch.inverse()),
            &inverse,
            |x| x * c,
            ACCURACY,
        )
    })
    .right_over(EXPONENTS);
    Sweep::run(
        "Cholesky::determinant",
        |_, c| match Uniform3::from_si_rows(scaled(S, c)).cholesky() {
            Ok(ch) => judged(
                ch.determinant(),
                |d| vec![d.si()],
                &[det],
                |x| x / c / c / c,
                ACCURACY,
            ),
            Err(e) => Outcome::Error(e.to_string()),
        },
    )
    .right_over(-102..=102);
}

#[test]
fn pseudo_inverses_rank_and_subspaces() {
    type Wide = Matrix<Length, UniformShape<3>, UniformShape<4>>;
    type Tall = Matrix<Length, UniformShape<4>, UniformShape<3>>;
    let wide = [
        [1.0, 2.0, 2.0, 0.5],
        [2.0, -1.0, -1.0, 1.0],
        [2.0, 1.0, -1.0, -0.5],
    ];
    let tall = [
        [1.0, 2.0, 2.0],
        [2.0, -1.0, -1.0],
        [2.0, 1.0, -1.0],
        [0.5, 1.0, -0.5],
    ];
    // (cA)⁺ = A⁺/c for each form of the pseudo-inverse.
    macro_rules! sweep {
        ($call:literal, $matrix:ident, $rows:expr, $method:ident) => {{
            let reference = si!(&$matrix::from_si_rows($rows).$method().unwrap());
            Sweep::run($call, |_, c| {
                judged(
                    $matrix::from_si_rows(scaled($rows, c)).$method(),
                    |x| si!(&x),
                    &reference,
                    |x| x * c,
                    ACCURACY,
                )
            })
            .right_over(EXPONENTS);
        }};
    }
    sweep!("Matrix::pseudo_inverse (wide)", Wide, wide, pseudo_inverse);
    sweep!(
        "Matrix::pseudo_inverse_left",
        Tall,
        tall,
        pseudo_inverse_left
    );
    sweep!(
        "Matrix::pseudo_inverse_right",
        Wide,
        wide,
        pseudo_inverse_right
    );

    // A rank-2 matrix: rank and the null space's projector do not change with the scale.
    let deficient = [[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [1.0, 0.0, -1.0]];
    let projector = |rows| {
        Uniform3::from_si_rows(rows).subspaces().map(|s| {
            let mut p = [0.0; 9];
            for v in &s.null {
                let x = v.to_si_array();
                let n2: f64 = x.iter().map(|a| a * a).sum();
                for i in 0..3 {
                    for j in 0..3 {
                        p[3 * i + j] += x[i] * x[j] / n2;
                    }
                }
            }
            let mut out = p.to_vec();
            out.push(s.range.len() as f64);
            out
        })
    };
    let reference = projector(deficient).unwrap();
    assert_eq!(reference[9], 2.0);
    Sweep::run("Matrix::subspaces", |_, c| {
        judged(
            projector(scaled(deficient, c)),
            |x| x,
            &reference,
            |x| x,
            ACCURACY,
        )
    })
    .right_over(EXPONENTS);
    Sweep::run("Matrix::rank", |_, c| {
        judged(
            Uniform3::from_si_rows(scaled(deficient, c)).rank(),
            |r| vec![r as f64],
            &[2.0],
            |x| x,
            0.0,
        )
    })
    .right_over(EXPONENTS);
}

#[test]
fn vector_and_metric_norms() {
    type V3 = kinestat::Vector<Length, UniformShape<3>>;
    let x = [3.0, -4.0, 12.0];
    // |cx| = 13 c: an f64 at every scale swept.
    Sweep::run("Vector::norm", |_, c| {
        compare(
            &[V3::from_si_array(x.map(|v| v * c)).norm().si()],
            &[13.0],
            |n| n / c,
            ACCURACY,
        )
    })
    .right_over(EXPONENTS);

    type M3 = Metric<kinestat::dimension::Dimensionless, UniformShape<3>>;
    let metric = M3::from_si(nalgebra::Matrix3::from_row_slice(&S.concat())).unwrap();
    let y = kinestat::Vector::<Length, UniformShape<3>>::from_si_array([0.3, -0.2, 0.5]);
    let norm = metric.norm(&y).si();
    let inverse = si!(metric.inverse().matrix());
    // |y|_{cM} = √c |y|_M (in metres: the metric is dimensionless); (cM)⁻¹ = M⁻¹/c.
    Sweep::run("Metric::norm", |_, c| {
        judged(
            M3::from_si(nalgebra::Matrix3::from_row_slice(&scaled(S, c).concat())),
            |mc| vec![mc.norm(&y).si()],
            &[norm],
            |n| n / c.sqrt(),
            ACCURACY,
        )
    })
    .right_over(EXPONENTS);
    Sweep::run("Metric::inverse", |_, c| {
        judged(
            M3::from_si(nalgebra::Matrix3::from_row_slice(&scaled(S, c).concat())),
            |mc| si!(mc.inverse().matrix()),
            &inverse,
            |x| x * c,
            ACCURACY,
        )
    })
    .right_over(EXPONENTS);
    // |c y|_M = c |y|_M.
    Sweep::run("Metric::norm (vector scaled)", |_, c| {
        let yc = kinestat::Vector::<Length, UniformShape<3>>::from_si_array(
            [0.3, -0.2, 0.5].map(|v| v * c),
        );
        compare(&[metric.norm(&yc).si()], &[norm], |n| n / c, ACCURACY)
    })
    .right_over(EXPONENTS);
}

// ---------------------------------------------------------------------------------------------
// A Jacobian scaled by c, with the metrics of `tests/scaling.rs`.

fn panda_q() -> JointPositions<Panda> {
    JointPositions::<Panda>::from_si_array([0.3, -0.7, 0.5, -1.9, 0.4, 1.6, -0.8])
}

/// A twist metric (kg on the linear rows) and a joint metric (kg·m²) of the Panda.
type PandaMetrics = (
    Metric<Mass, TwistShape<Base<Panda>>>,
    Metric<MomentOfInertia, Joints<Panda>>,
);

fn panda_metrics() -> PandaMetrics {
    (
        Metric::from_diagonal_si([2.0, 2.0, 2.0, 0.05, 0.05, 0.05]).unwrap(),
        Metric::from_diagonal_si([0.5, 0.4, 0.3, 0.3, 0.1, 0.1, 0.05]).unwrap(),
    )
}

#[test]
fn weighted_inverse_svd_filters_of_a_scaled_jacobian() {
    let j = catalogue::panda().jacobian::<0>(&panda_q()).unwrap();
    let (mv, mq) = panda_metrics();
    let inverse = si!(&j.weighted_inverse(&mv, &mq).unwrap());
    Sweep::run("Matrix::weighted_inverse (J scaled)", |_, c| {
        judged(
            (j * c).weighted_inverse(&mv, &mq),
            |x| si!(&x),
            &inverse,
            |x| x * c,
            ACCURACY,
        )
    })
    .right_over(EXPONENTS);
    let right = si!(&j.weighted_right_inverse(&mq).unwrap());
    Sweep::run("Matrix::weighted_right_inverse", |_, c| {
        judged(
            (j * c).weighted_right_inverse(&mq),
            |x| si!(&x),
            &right,
            |x| x * c,
            ACCURACY,
        )
    })
    .right_over(EXPONENTS);

    let filters = j.kinestatic_filters(&mv, &mq).unwrap();
    type Filters = kinestat::filter::KinestaticFilters<TwistShape<Base<Panda>>, Joints<Panda>>;
    let numbers = |f: &Filters| {
        let mut v = si!(&f.twist);
        v.extend(si!(&f.joint));
        v
    };
    let reference = numbers(&filters);
    Sweep::run("Matrix::kinestatic_filters", |_, c| {
        judged(
            (j * c).kinestatic_filters(&mv, &mq),
            |f| numbers(&f),
            &reference,
            |x| x,
            ACCURACY,
        )
    })
    .right_over(EXPONENTS);

    let svd = j.weighted_svd(&mv, &mq).unwrap();
    let sigma: Vec<f64> = svd.singular_values().iter().map(|s| s.si()).collect();
    // σ(cJ) = c σ(J): an f64 at every scale, though σ² is not beyond |k| = 155.
    Sweep::run("WeightedSvd::singular_values", |_, c| {
        judged(
            (j * c).weighted_svd(&mv, &mq),
            |s| s.singular_values().iter().map(|x| x.si()).collect(),
            &sigma,
            |x| x / c,
            ACCURACY,
        )
    })
    .right_over(-150..=150);

    // Π σᵢ² over six values: c¹² Π σᵢ²(J), whose logarithm is always a number.
    let manipulability = svd.manipulability_squared();
    let ln = manipulability.ln();
    Sweep::run(
        "WeightedSvd::manipulability_squared (ln)",
        |k, c| match (j * c).weighted_svd(&mv, &mq) {
            Err(e) => Outcome::Error(e.to_string()),
            Ok(s) => {
                let got = s.manipulability_squared();
                let expected = ln + 12.0 * f64::from(k) * std::f64::consts::LN_10;
                compare(
                    &[got.ln()],
                    &[expected],
                    |x| x,
                    1e-12 * expected.abs().max(1.0),
                )
                .and_value(&got, c)
            }
        },
    )
    .right_over(-150..=150);

    // The principal axes: x the same, A x scaled by c.
    let size = Quantity::<MomentOfInertia>::from_si(2.0);
    macro_rules! axis {
        ($s:expr) => {
            $s.principal_axis(0, size).map(|(x, y)| {
                let mut v: Vec<f64> = x.as_si_slice().to_vec();
                v.extend(y.as_si_slice().iter().copied());
                v
            })
        };
    }
    let reference = axis!(svd).unwrap();
    Sweep::run("WeightedSvd::principal_axis", |_, c| {
        match (j * c).weighted_svd(&mv, &mq) {
            Err(e) => Outcome::Error(e.to_string()),
            Ok(s) => match axis!(s) {
                Err(e) => Outcome::Error(e.to_string()),
                // x is unchanged, A x scaled by c: compare both parts apart.
                Ok(got) => {
                    let (x, y) = got.split_at(7);
                    match compare(x, &reference[..7], |v| v, ACCURACY) {
                        Outcome::Right => compare(y, &reference[7..], |v| v / c, ACCURACY),
                        other => other,
                    }
                }
            },
        }
    })
    .right_over(-150..=150);
}

impl Outcome {
    /// A right logarithm must come with a value that is right too where it is an `f64`:
    /// `value` is `exp(ln)` or, beyond f64, infinite only if the true value is.
    fn and_value(self, got: &kinestat::inverse::WeightedManipulability, _c: f64) -> Outcome {
        match self {
            Outcome::Right => {
                let exact = got.ln().exp();
                let value = got.value().ok();
                let fits = exact.is_finite() && exact >= f64::MIN_POSITIVE;
                match value {
                    Some(v) if fits && (v - exact).abs() <= 1e-9 * exact => Outcome::Right,
                    None if !fits => Outcome::Right,
                    other => Outcome::Wrong(format!("value {other:?} for ln {}", got.ln())),
                }
            }
            other => other,
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Kinematics: a robot's lengths scaled by c.

/// The Panda's DH table with every length times `c`.
fn panda_scaled(c: f64) -> SerialChain<Panda> {
    let chain = catalogue::panda();
    let rows: [DhRow; 7] = std::array::from_fn(|i| {
        let row = chain.rows()[i];
        DhRow {
            d: row.d * c,
            a: row.a * c,
            ..row
        }
    });
    SerialChain::new(chain.convention(), rows).unwrap()
}

fn pose_numbers(pose: &nalgebra::Isometry3<f64>) -> Vec<f64> {
    let r = pose.rotation.to_rotation_matrix();
    let mut v: Vec<f64> = r.matrix().iter().copied().collect();
    v.extend(pose.translation.vector.iter().copied());
    v
}

#[test]
fn kinematics_of_a_scaled_robot() {
    let q = panda_q();
    let pose = catalogue::panda().forward_kinematics(&q);
    let reference = pose_numbers(&pose);
    // The rotation is the same; the translation scales with the lengths.
    let split = |got: Vec<f64>, c: f64| match compare(&got[..9], &reference[..9], |x| x, ACCURACY) {
        Outcome::Right => compare(&got[9..], &reference[9..], |x| x / c, ACCURACY),
        other => other,
    };
    Sweep::run("SerialChain::forward_kinematics", |_, c| {
        split(pose_numbers(&panda_scaled(c).forward_kinematics(&q)), c)
    })
    .right_over(EXPONENTS);
    Sweep::run("SerialChain::link_pose", |_, c| {
        match panda_scaled(c).link_pose(7, &q) {
            Ok(p) => split(pose_numbers(&p), c),
            Err(e) => Outcome::Error(e.to_string()),
        }
    })
    .right_over(EXPONENTS);

    // A revolute joint's screw: its linear rows are lengths.
    let j = catalogue::panda().jacobian::<0>(&q).unwrap();
    let reference = si!(&j);
    let jacobian = |c: f64| -> Outcome {
        match panda_scaled(c).jacobian::<0>(&q) {
            Err(e) => Outcome::Error(e.to_string()),
            Ok(jc) => {
                let got = si!(&jc);
                // Column-major 6 × 7: rows 0–2 of each column are lengths.
                let unscaled: Vec<f64> = got
                    .iter()
                    .enumerate()
                    .map(|(i, x)| if i % 6 < 3 { x / c } else { *x })
                    .collect();
                compare(&unscaled, &reference, |x| x, ACCURACY)
            }
        }
    };
    Sweep::run("SerialChain::jacobian", |_, c| jacobian(c)).right_over(EXPONENTS);

    // The rank of ⁰J and of ⁰Jᵀ, decided unit-invariantly (balanced first).
    let ranks = |c: f64| -> Result<Vec<f64>, String> {
        let jc = panda_scaled(c)
            .jacobian::<0>(&q)
            .map_err(|e| e.to_string())?;
        let r = jc.rank().map_err(|e| e.to_string())?;
        let rt = jc.transpose().rank().map_err(|e| e.to_string())?;
        Ok(vec![r as f64, rt as f64])
    };
    Sweep::run("Matrix::rank (a Jacobian, lengths × c)", |_, c| {
        judged(ranks(c), |x| x, &[6.0, 6.0], |x| x, 0.0)
    })
    .right_over(EXPONENTS);

    // The decomposition's counts (ch. 6) are properties of the arm, not of its unit.
    let counts = |d: kinestat::decomposition::Decomposition<Base<Panda>>| {
        vec![
            d.twists_of_freedom().len() as f64,
            d.wrenches_of_constraint().len() as f64,
            d.radical().len() as f64,
            f64::from(u8::from(d.inaccessible_twists().is_some())),
        ]
    };
    let reference = counts(kinestat::decomposition::decompose(&j).unwrap());
    Sweep::run("decomposition::decompose", |_, c| {
        match panda_scaled(c).jacobian::<0>(&q) {
            Err(e) => Outcome::Error(e.to_string()),
            Ok(jc) => judged(
                kinestat::decomposition::decompose(&jc),
                counts,
                &reference,
                |x| x,
                0.0,
            ),
        }
    })
    .right_over(EXPONENTS);
}

#[test]
fn inverse_kinematics_of_a_scaled_robot() {
    use kinestat::ik::{IkOptions, Target};
    let goal = JointPositions::<Panda>::from_si_array([0.2, -0.5, 0.4, -2.1, 0.3, 1.9, 0.6]);
    let seed = JointPositions::<Panda>::from_si_array([0.0, -0.3, 0.0, -2.0, 0.0, 1.6, 0.8]);
    let options = |c: f64| {
        IkOptions::<Panda>::default()
            .budget(None)
            .attempts(3)
            .tolerances(1e-9 * c * m, 1e-9 * rad)
    };
    let chain = catalogue::panda().with_limits(*catalogue::panda().limits());
    let target = Target::tool(&chain.forward_kinematics(&goal));
    let reference: Vec<f64> = chain
        .inverse_kinematics(&target, &seed, &options(1.0))
        .unwrap()
        .joints
        .as_si_slice()
        .to_vec();
    // The same joints at every scale (eq. 4.26: the solver's costs are in the arm's own
    // length), to the accuracy the angular tolerance allows.
    Sweep::run("ik::solve", |_, c| {
        let arm = panda_scaled(c).with_limits(*catalogue::panda().limits());
        let target = Target::tool(&arm.forward_kinematics(&goal));
        judged(
            arm.inverse_kinematics(&target, &seed, &options(c)),
            |s| s.joints.as_si_slice().to_vec(),
            &reference,
            |x| x,
            1e-6,
        )
    })
    // The solver's costs are squares of lengths: lengths from 1e-150 to 1e150 m (the
    // characteristic length's Σ|v|² leaves f64 beyond), an error outside.
    .right_over(-150..=150);
}

// ---------------------------------------------------------------------------------------------
// Dynamics: masses, rates and lengths of the Panda scaled apart.

fn body_scaled(body: &RigidBody, mass: f64, length: f64) -> RigidBody {
    let com = body.centre_of_mass().map(|x| x * length);
    let tensor = body
        .inertia_tensor()
        .map(|row| row.map(|x| x * (mass * length * length)));
    RigidBody::from_inertia_tensor(body.mass() * mass, com, tensor)
}

fn panda_dynamics(mass: f64, length: f64) -> Result<Dynamics<Panda, SerialChain<Panda>>, String> {
    let bodies = catalogue::panda_bodies().map(|b| body_scaled(b, mass, length));
    let g = 9.81 * length;
    Dynamics::new(
        panda_scaled(length),
        &bodies,
        Gravity::down(Quantity::from_si(g)),
    )
    .map_err(|e| e.to_string())
}

/// The numbers of every dynamics call at `(q, q̇, q̈, τ)`: τ(ID), g(q), h(q, q̇), M(q), q̈(FD),
/// kinetic and potential energy, each recorded apart so that each has its own sweep.
struct Calls {
    inverse_dynamics: Result<Vec<f64>, String>,
    gravity_forces: Result<Vec<f64>, String>,
    coriolis_forces: Result<Vec<f64>, String>,
    joint_inertia: Result<Vec<f64>, String>,
    forward_dynamics: Result<Vec<f64>, String>,
    kinetic_energy: Result<Vec<f64>, String>,
    potential_energy: Result<Vec<f64>, String>,
    task_inertia: Result<Vec<f64>, String>,
}

fn calls(
    arm: &Result<Dynamics<Panda, SerialChain<Panda>>, String>,
    rate: f64,
    force: f64,
) -> Calls {
    let q = panda_q();
    let q_dot =
        JointRates::<Panda>::from_si_array([0.3, -0.2, 0.4, 0.1, -0.5, 0.2, 0.6].map(|r| r * rate));
    let q_ddot = JointAccelerations::<Panda>::from_si_array(
        [0.5, 0.1, -0.3, 0.2, 0.4, -0.1, 0.3].map(|a| a * rate * rate),
    );
    let tau = JointForces::<Panda>::from_si_array(
        [1.0, -2.0, 0.5, 3.0, -0.5, 0.2, 0.1].map(|t| t * force),
    );
    let v = |x: &[f64]| x.to_vec();
    let arm = match arm {
        Ok(a) => a,
        Err(e) => {
            let e = || Err(e.clone());
            return Calls {
                inverse_dynamics: e(),
                gravity_forces: e(),
                coriolis_forces: e(),
                joint_inertia: e(),
                forward_dynamics: e(),
                kinetic_energy: e(),
                potential_energy: e(),
                task_inertia: e(),
            };
        }
    };
    let s = |e: kinestat::dynamics::DynamicsError| e.to_string();
    Calls {
        inverse_dynamics: arm
            .inverse_dynamics(&q, &q_dot, &q_ddot)
            .map(|t| v(t.as_si_slice()))
            .map_err(s),
        gravity_forces: arm
            .gravity_forces(&q)
            .map(|t| v(t.as_si_slice()))
            .map_err(s),
        coriolis_forces: arm
            .coriolis_forces(&q, &q_dot)
            .map(|t| v(t.as_si_slice()))
            .map_err(s),
        joint_inertia: arm.joint_inertia(&q).map(|mq| si!(mq.matrix())).map_err(s),
        forward_dynamics: arm
            .forward_dynamics(&q, &q_dot, &tau)
            .map(|a| v(a.as_si_slice()))
            .map_err(s),
        kinetic_energy: arm
            .kinetic_energy(&q, &q_dot)
            .map(|e| vec![e.si()])
            .map_err(s),
        potential_energy: arm.potential_energy(&q).map(|e| vec![e.si()]).map_err(s),
        task_inertia: arm
            .kinematics()
            .jacobian_tool(&q)
            .map_err(|e| e.to_string())
            .and_then(|j| arm.task_inertia(&q, &j).map_err(s))
            .map(|l| si!(l.matrix())),
    }
}

/// A call and the power of `c` each entry of its answer carries.
type Law = (&'static str, fn(usize) -> i32);

/// One sweep per call: `scale(k, c)` gives the arm and the rate and force factors at this
/// scale, and `laws` the factor each call's numbers carry (applied per entry to undo them).
fn dynamics_sweeps(
    what: &'static str,
    scale: impl Fn(
        f64,
    ) -> (
        Result<Dynamics<Panda, SerialChain<Panda>>, String>,
        f64,
        f64,
    ),
    laws: [Law; 8],
    ranges: [std::ops::RangeInclusive<i32>; 8],
) {
    let (arm, rate, force) = scale(1.0);
    let reference = calls(&arm, rate, force);
    let pick = |c: &Calls, i: usize| -> Result<Vec<f64>, String> {
        match i {
            0 => c.inverse_dynamics.clone(),
            1 => c.gravity_forces.clone(),
            2 => c.coriolis_forces.clone(),
            3 => c.joint_inertia.clone(),
            4 => c.forward_dynamics.clone(),
            5 => c.kinetic_energy.clone(),
            6 => c.potential_energy.clone(),
            _ => c.task_inertia.clone(),
        }
    };
    let all: Vec<(i32, Calls)> = EXPONENTS
        .map(|k| {
            let c = 10f64.powi(k);
            let (arm, rate, force) = scale(c);
            (k, calls(&arm, rate, force))
        })
        .collect();
    let mut failures = Vec::new();
    for (i, ((name, law), range)) in laws.iter().zip(ranges).enumerate() {
        let expected = pick(&reference, i).unwrap();
        let call: &'static str = Box::leak(format!("Dynamics::{name} ({what})").into_boxed_str());
        let mut results = all.iter();
        let sweep = Sweep::run(call, |_, c| {
            let (_, calls) = results.next().unwrap();
            match pick(calls, i) {
                Err(e) => Outcome::Error(e),
                Ok(got) => {
                    let unscaled: Vec<f64> = got
                        .iter()
                        .enumerate()
                        .map(|(entry, x)| divided(*x, c, law(entry)))
                        .collect();
                    if got.iter().any(|x| !x.is_finite()) {
                        Outcome::Wrong(format!("Ok({got:?})"))
                    } else {
                        compare(&unscaled, &expected, |x| x, ACCURACY)
                    }
                }
            }
        });
        failures.push(std::panic::catch_unwind(move || sweep.right_over(range)));
    }
    assert!(failures.iter().all(Result::is_ok), "see the panics above");
}

/// `x / cᵖ`, one factor at a time (cᵖ itself need not be an `f64`).
fn divided(x: f64, c: f64, p: i32) -> f64 {
    (0..p.abs()).fold(x, |x, _| if p > 0 { x / c } else { x * c })
}

#[test]
fn dynamics_with_masses_scaled() {
    // τ, g, h, M, energies and Λ scale with the masses; q̈ under τ × c does not.
    let linear: fn(usize) -> i32 = |_| 1;
    let same: fn(usize) -> i32 = |_| 0;
    dynamics_sweeps(
        "masses × c",
        |c| (panda_dynamics(c, 1.0), 1.0, c),
        [
            ("inverse_dynamics", linear),
            ("gravity_forces", linear),
            ("coriolis_forces", linear),
            ("joint_inertia", linear),
            ("forward_dynamics", same),
            ("kinetic_energy", linear),
            ("potential_energy", linear),
            ("task_inertia", linear),
        ],
        // Masses from 1e-100 to 1e100 kg (`DynamicsError::OutOfRange` beyond; the Panda's
        // links weigh 0.68 to 4.97 kg).
        std::array::from_fn(|_| -99..=99),
    );
}

#[test]
fn dynamics_with_rates_scaled() {
    // No gravity: τ(c q̇, c² q̈) = c² τ, h = c² h, KE = c² KE, q̈(c² τ) = c² q̈; M and Λ and
    // the potential energy do not move.
    let quadratic: fn(usize) -> i32 = |_| 2;
    let same: fn(usize) -> i32 = |_| 0;
    let without_gravity = || {
        panda_dynamics(1.0, 1.0)
            .and_then(|a| a.with_gravity(Gravity::none()).map_err(|e| e.to_string()))
    };
    dynamics_sweeps(
        "rates × c",
        |c| (without_gravity(), c, c * c),
        [
            ("inverse_dynamics", quadratic),
            ("gravity_forces", same),
            ("coriolis_forces", quadratic),
            ("joint_inertia", same),
            ("forward_dynamics", quadratic),
            ("kinetic_energy", quadratic),
            ("potential_energy", same),
            ("task_inertia", same),
        ],
        // c² times an answer of order 1 is a normal f64 (with all its digits: above 2⁻⁹⁶⁹)
        // for k from −145 to 153.
        [
            -145..=153,
            -300..=300,
            -145..=153,
            -300..=300,
            -145..=153,
            -145..=153,
            -300..=300,
            -300..=300,
        ],
    );
}

#[test]
fn dynamics_with_lengths_scaled() {
    // Lengths × c, moments of inertia × c², gravity × c (it is m/s²): for the all-revolute
    // Panda τ (N·m) and every energy scale by c², M(q) (kg·m²) by c², q̈ under c² τ not at all,
    // and Λ (kg on the linear rows, kg·m on the mixed, kg·m² on the angular) by c⁰, c¹, c².
    let quadratic: fn(usize) -> i32 = |_| 2;
    let same: fn(usize) -> i32 = |_| 0;
    let task: fn(usize) -> i32 = |entry| {
        let (row, column) = (entry % 6, entry / 6);
        match (row < 3, column < 3) {
            (true, true) => 0,
            (false, false) => 2,
            _ => 1,
        }
    };
    dynamics_sweeps(
        "lengths × c",
        |c| (panda_dynamics(1.0, c), 1.0, c * c),
        [
            ("inverse_dynamics", quadratic),
            ("gravity_forces", quadratic),
            ("coriolis_forces", quadratic),
            ("joint_inertia", quadratic),
            ("forward_dynamics", same),
            ("kinetic_energy", quadratic),
            ("potential_energy", quadratic),
            ("task_inertia", task),
        ],
        // Lengths (and gravity in m/s²) from 1e-50 to 1e50 (`DynamicsError::OutOfRange`
        // beyond): 9.81 × 10⁴⁹ is the last gravity in range, and the smallest centre-of-mass
        // offset (3.9 mm) leaves it below 10⁻⁴⁷.
        std::array::from_fn(|_| -47..=49),
    );
}

// ---------------------------------------------------------------------------------------------
// The analysis of a DH table whose lengths are scaled.

/// The powers of length of `det(J Jᵀ)` (Table 3.3) and `det(JᵀJ)` (Table 3.2) of arms with
/// their lengths scaled by c: the same powers, each coefficient `c_p cᵖ`, or an overflow error
/// where a term leaves `f64`.
#[test]
fn length_powers_of_a_scaled_arm() {
    use kinestat::analysis::LengthPowers;
    let numbers = |powers: LengthPowers, c: f64| -> Vec<f64> {
        let mut v: Vec<f64> = powers.powers().iter().map(|p| f64::from(*p)).collect();
        v.extend(powers.terms.iter().map(|&(p, x)| divided(x, c, p)));
        v
    };
    let panda =
        |c: f64| LengthPowers::of_det_jjt(&panda_scaled(c).jacobian::<0>(&panda_q()).unwrap());
    let reference = numbers(panda(1.0).unwrap(), 1.0);
    Sweep::run("LengthPowers::of_det_jjt (Panda, lengths × c)", |_, c| {
        judged(panda(c), |p| numbers(p, c), &reference, |x| x, ACCURACY)
    })
    .right_over(-50..=50);
    // The RRRP-2 of Table 3.2 (prismatic last, its joint value a length too): det(JᵀJ) ∝ L².
    let rrrp = |c: f64| {
        let chain = catalogue::rrrp2(0.5 * c * m, 0.3 * c * m).unwrap();
        let q = JointPositions::from_si_array([0.3, -0.6, 0.9, 0.4 * c]);
        LengthPowers::of_det_jtj(&chain.jacobian::<0>(&q).unwrap())
    };
    let reference = numbers(rrrp(1.0).unwrap(), 1.0);
    assert_eq!(rrrp(1.0).unwrap().powers(), [2]);
    Sweep::run("LengthPowers::of_det_jtj (RRRP-2, lengths × c)", |_, c| {
        judged(rrrp(c), |p| numbers(p, c), &reference, |x| x, ACCURACY)
    })
    .right_over(-150..=150);
}

#[test]
fn runtime_analysis_of_a_scaled_table() {
    use kinestat::runtime::analyse_table;
    use kinestat::table::DhTable;
    // The RRRP arm of Table 3.2 (`rrrp2`), prismatic joint at 0.4 m.
    let chain = catalogue::rrrp2(0.5 * m, 0.3 * m).unwrap();
    let q = [0.3, -0.6, 0.9, 0.4];
    let table = |c: f64| {
        let rows: Vec<DhRow> = chain
            .rows()
            .iter()
            .map(|r| DhRow {
                d: r.d * c,
                a: r.a * c,
                ..*r
            })
            .collect();
        DhTable::new(chain.convention(), rows).unwrap()
    };
    let reference = analysis_numbers(analyse_table(&table(1.0), &q).unwrap(), 1.0);
    // The unscaled arm's decouple set is a plane (Table 3.2's RRRP-2): the sweep compares it.
    assert_eq!(
        analyse_table(&table(1.0), &q).unwrap().decouple_set.class(),
        "plane"
    );
    Sweep::run("runtime::analyse_table (lengths × c)", |_, c| {
        let qc = [q[0], q[1], q[2], q[3] * c];
        judged(
            analyse_table(&table(c), &qc),
            |a| analysis_numbers(a, c),
            &reference,
            |x| x,
            ACCURACY,
        )
    })
    // Where a term of det(JᵀJ) (c⁴ times that of the metre arm) leaves the normal range of
    // f64, an error: the general frame's L⁴ term, 3.8e-5 m⁴ at c = 1, first (k = −76).
    .right_over(-75..=77);
}

/// A run-time analysis as numbers: its discrete results (a change is off by 1 or more), and
/// with them the determinants' coefficients of the link frames, c_p / cᵖ (a term of power p
/// is cᵖ times the unscaled one), and the decouple set's point / c and direction.
fn analysis_numbers(a: kinestat::runtime::ArmAnalysis, c: f64) -> Vec<f64> {
    use kinestat::analysis::DecoupleSet;
    use kinestat::runtime::FrameName;
    let mut v = Vec::new();
    for f in &a.frames {
        v.extend(f.det_units.powers().iter().map(|p| f64::from(*p)));
        // The general frame sits at the same place of the arm only to within the power of two
        // its size is rounded to (`FrameName::General`), so its coefficients move with c.
        if f.frame != FrameName::General {
            v.extend(f.det_units.terms.iter().map(|&(p, x)| divided(x, c, p)));
        }
        v.push(f64::from(u8::from(f.pseudo_inverse_consistent)));
        v.push(-1.0);
    }
    v.push(a.decouple_set.class().len() as f64);
    match a.decouple_set {
        DecoupleSet::Plane {
            point,
            normal: axis,
        }
        | DecoupleSet::Line {
            point,
            direction: axis,
        } => {
            v.extend(point.map(|x| x / c));
            v.extend(axis);
        }
        DecoupleSet::Point(point) => v.extend(point.map(|x| x / c)),
        DecoupleSet::Everywhere | DecoupleSet::Nowhere => {}
    }
    if let Some(det) = a.det_at_decouple_point {
        v.extend(det.terms.iter().map(|&(p, x)| divided(x, c, p)));
    }
    v.push(f64::from(u8::from(a.decompositions.inaccessible_twists)));
    v.push(f64::from(u8::from(a.decompositions.driving_wrenches)));
    v.push(a.decompositions.radical_dimension as f64);
    v
}

/// The analysis of an arm from its base-frame columns (the URDF path), the Panda's with its
/// lengths scaled: a revolute column's linear rows times c.
#[test]
fn runtime_analysis_of_scaled_base_columns() {
    use kinestat::joint::JointKind;
    use kinestat::runtime::analyse_base_columns;
    let j = catalogue::panda().jacobian::<0>(&panda_q()).unwrap();
    let columns = |c: f64| -> Vec<[f64; 6]> {
        (0..7)
            .map(|k| std::array::from_fn(|r| j.get_si(r, k).unwrap() * if r < 3 { c } else { 1.0 }))
            .collect()
    };
    let kinds = [JointKind::Revolute; 7];
    let unscaled = analyse_base_columns(&kinds, &columns(1.0)).unwrap();
    let reference = analysis_numbers(unscaled, 1.0);
    Sweep::run(
        "runtime::analyse_base_columns (Panda, lengths × c)",
        |_, c| {
            judged(
                analyse_base_columns(&kinds, &columns(c)),
                |a| analysis_numbers(a, c),
                &reference,
                |x| x,
                ACCURACY,
            )
        },
    )
    .right_over(-50..=50);
}

/// The dynamics' range (`Dynamics::new`): every parameter out of it is named, and the edges
/// inside it are accepted.
#[test]
fn the_dynamics_refuse_what_is_out_of_their_range_and_say_which() {
    use kinestat::dynamics::DynamicsError;
    let body = |mass: f64, com: f64, inertia: f64| {
        RigidBody::new(
            Quantity::from_si(mass),
            [
                Quantity::from_si(com),
                Quantity::from_si(0.0),
                Quantity::from_si(0.0),
            ],
            [Quantity::from_si(inertia); 3],
        )
    };
    let refused = |bodies: kinestat::inertia::Bodies<Panda>, chain: SerialChain<Panda>, g: f64| {
        match Dynamics::new(chain, &bodies, Gravity::down(Quantity::from_si(g))) {
            Err(DynamicsError::OutOfRange {
                parameter, link, ..
            }) => Some((parameter, link)),
            Ok(_) => None,
            Err(e) => panic!("{e}"),
        }
    };
    let fine = catalogue::panda_bodies();
    let with = |k: usize, b: RigidBody| {
        let mut bodies = fine;
        bodies[k] = b;
        bodies
    };
    let panda = catalogue::panda;
    assert_eq!(refused(fine, panda(), 9.81), None);
    // Masses: 1e-100 … 1e100 kg, zero allowed.
    assert_eq!(
        refused(with(2, body(1e-101, 0.1, 1e-103)), panda(), 9.81),
        Some(("mass", 3))
    );
    assert_eq!(
        refused(with(2, body(2e100, 0.1, 1e98)), panda(), 9.81),
        Some(("mass", 3))
    );
    assert_eq!(
        refused(with(2, body(1e-99, 0.1, 1e-101)), panda(), 9.81),
        None
    );
    assert_eq!(refused(with(2, body(0.0, 0.0, 0.0)), panda(), 9.81), None);
    // Lengths: a centre of mass, a radius of gyration √(tr I / m), the link offsets, gravity.
    assert_eq!(
        refused(with(0, body(1.0, 2e50, 1.0)), panda(), 9.81),
        Some(("centre of mass", 1))
    );
    assert_eq!(
        refused(with(0, body(1.0, 1e-51, 1.0)), panda(), 9.81),
        Some(("centre of mass", 1))
    );
    // tr I / m = 3e-120 m²: a radius of 1.7e-60 m (the product of the moments would be 0).
    assert_eq!(
        refused(with(4, body(1.0, 0.1, 1e-120)), panda(), 9.81),
        Some(("radius of gyration", 5))
    );
    assert_eq!(refused(with(4, body(1.0, 0.1, 1e-98)), panda(), 9.81), None);
    assert_eq!(
        refused(fine, panda_scaled(1e51), 9.81),
        Some(("link offset", 1))
    );
    assert_eq!(refused(fine, panda(), 2e50), Some(("gravity", 0)));
    assert_eq!(refused(fine, panda(), 1e-51), Some(("gravity", 0)));
    assert_eq!(refused(fine, panda(), 0.0), None);
    // And `with_gravity` checks the same range.
    let arm = Dynamics::new(panda(), &fine, Gravity::standard()).unwrap();
    assert!(matches!(
        arm.with_gravity(Gravity::down(Quantity::from_si(1e60))),
        Err(DynamicsError::OutOfRange {
            parameter: "gravity",
            ..
        })
    ));
    let message = DynamicsError::OutOfRange {
        parameter: "mass",
        link: 3,
        value: 1e-101,
    }
    .to_string();
    assert!(
        message.starts_with("link 3: mass 1e-101 (SI) is outside the range"),
        "{message}"
    );
}

/// An exact zero is an answer, not an underflow: a massless arm needs no force and has no
/// kinetic energy at any rates, also where the rescaling of the time unit is tried (the rates
/// are not near 1, and a zero answer is below the normal range).
#[test]
fn a_massless_arm_needs_exactly_zero_force_at_any_rate() {
    let arm = Dynamics::new(
        catalogue::panda(),
        &kinestat::inertia::Bodies::new([RigidBody::MASSLESS; 7]),
        Gravity::none(),
    )
    .unwrap();
    let q = panda_q();
    for rate in [0.3, 1e-200, 1e200] {
        let q_dot = JointRates::<Panda>::from_si_array([rate; 7]);
        let q_ddot = JointAccelerations::<Panda>::from_si_array([rate; 7]);
        let tau = arm.inverse_dynamics(&q, &q_dot, &q_ddot).unwrap();
        assert!(tau.as_si_slice().iter().all(|t| *t == 0.0), "{rate}");
        let h = arm.coriolis_forces(&q, &q_dot).unwrap();
        assert!(h.as_si_slice().iter().all(|t| *t == 0.0), "{rate}");
        assert_eq!(arm.kinetic_energy(&q, &q_dot).unwrap().si(), 0.0, "{rate}");
    }
}
