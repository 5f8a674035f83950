//! Behaviour of the typed algebra on concrete values: displays, units, decompositions and
//! the errors it returns instead of panicking.

use kinestat::dimension::{
    Dimensionless, Energy, InverseLength, Length, Mass, MomentOfInertia, Velocity,
};
use kinestat::units::{deg, ft, inch, kg, lbf, m, mm, rad, rpm, s, J, N, W};
use kinestat::{shape, Coordinates, Dual, LinalgError, Matrix, Metric, Quantity, UniformShape};

type Planar = shape![Dimensionless, InverseLength];
type Rp = shape![Dimensionless, Length];

#[test]
fn quantities_print_in_si_with_readable_symbols() {
    assert_eq!((1.5 * m / s).to_string(), "1.5 m/s");
    assert_eq!((2.0 * N * m).to_string(), "2 N·m");
    assert_eq!((3.0 * rad / s).to_string(), "3 rad/s");
    assert_eq!((4.0 * kg * m * m).to_string(), "4 kg·m²");
    assert_eq!((5.0 * W).to_string(), "5 W");
    assert_eq!(format!("{:.2}", 1.0 / (3.0 * m)), "0.33 1/m");
    assert_eq!((2.0 * kinestat::units::Ohm).to_string(), "2 Ω");
    assert_eq!((2.0 * kinestat::units::S).to_string(), "2 S");
    assert_eq!((2.0 * kinestat::units::V).to_string(), "2 V");
    assert_eq!((2.0 * m * m * m / s / s / s).to_string(), "2 m³/s³");
}

#[test]
fn named_units_convert_by_their_definitions() {
    // NIST SP 811: 1 in = 25.4 mm, 1 ft = 0.3048 m, 1 lbf = 4.448 221 615 260 5 N.
    assert!(((1.0 * inch).value_in(mm) - 25.4).abs() < 1e-12);
    assert!(((1.0 * ft).value_in(inch) - 12.0).abs() < 1e-12);
    assert!(((1.0 * lbf * ft).value_in(N * m) - 1.355_817_948_331_400_4).abs() < 1e-12);
    assert!(((180.0 * deg).value_in(rad) - core::f64::consts::PI).abs() < 1e-15);
    assert!(((1.0 * rpm).value_in(deg / s) - 6.0).abs() < 1e-12);
    let work: Quantity<Energy> = (2.0 * N) * (3.0 * m);
    assert_eq!(work.value_in(J), 6.0);
    assert!((1.0 * m) > 999.0 * mm && (1.0 * m).abs() == (-1.0 * m).abs());
    assert_eq!((1.0 * m).min(2.0 * ft), 2.0 * ft);
}

#[test]
fn vector_display_and_component_access_carry_units() {
    let twist = Coordinates::from_components((1.0 * m / s, 0.5 * rad / s));
    assert_eq!(twist.to_string(), "[1 m/s, 0.5 rad/s]");
    let v: Quantity<Velocity> = twist.get::<0>();
    assert_eq!(v.value_in(mm / s), 1000.0);
    let mut t2 = twist;
    t2.set::<1>(90.0 * deg / s);
    assert!((t2.get::<1>().value_in(rad / s) - core::f64::consts::FRAC_PI_2).abs() < 1e-15);
}

#[test]
fn matrix_display_shows_each_entry_with_its_units() {
    let j = Matrix::<Length, Planar, Rp>::from_si_rows([[0.5, 1.0], [1.0, 0.0]]);
    assert_eq!(j.to_string(), "[0.5 m, 1]\n[1, 0 1/m]\n");
    assert_eq!(j.transpose().get::<1, 0>().value(), 1.0);
}

#[test]
fn svd_of_all_ones_matrix_has_sqrt_15() {
    // nalgebra issue #1172: the 3×5 all-ones matrix has the single singular value √15.
    let a = Matrix::<Length, UniformShape<3>, UniformShape<5>>::from_si_rows([[1.0; 5]; 3]);
    let svd = a.svd().unwrap();
    assert!((svd.singular_values[0].value_in(m) - 15f64.sqrt()).abs() < 1e-12);
    assert!(svd.singular_values[1].si().abs() < 1e-12);
    let sigma = nalgebra::DMatrix::from_diagonal(&nalgebra::DVector::from_iterator(
        3,
        svd.singular_values.iter().map(|q| q.si()),
    ));
    let back = &svd.u * sigma * &svd.v_t;
    for v in back.iter() {
        assert!((v - 1.0).abs() < 1e-12);
    }
}

#[test]
fn svd_of_full_rank_integer_matrix_from_nalgebra_1172() {
    // Σσ² = ‖A‖²_F = 21 for [[1,2,2],[2,−1,−1],[2,1,−1]] (the report's full-rank case).
    let a = Matrix::<Length, UniformShape<3>, UniformShape<3>>::from_si_rows([
        [1.0, 2.0, 2.0],
        [2.0, -1.0, -1.0],
        [2.0, 1.0, -1.0],
    ]);
    let sum: f64 = a
        .svd()
        .unwrap()
        .singular_values
        .iter()
        .map(|x: &Quantity<Length>| x.si().powi(2))
        .sum();
    assert!((sum - 21.0).abs() < 1e-12);
    // And |det| = Πσ.
    let prod: f64 = a
        .svd()
        .unwrap()
        .singular_values
        .iter()
        .map(|x: &Quantity<Length>| x.si())
        .product();
    assert!((prod - a.determinant().unwrap().si().abs()).abs() < 1e-12);
}

#[test]
fn metric_rejects_bad_matrices_with_the_reason() {
    type M = Matrix<Mass, Dual<Planar>, Planar>;
    let indefinite = M::from_si_rows([[1.0, 2.0], [2.0, 1.0]]);
    assert_eq!(
        Metric::new(indefinite).unwrap_err(),
        LinalgError::NotPositiveDefinite { pivot: 1 }
    );
    let asymmetric = M::from_si_rows([[1.0, 0.5], [0.0, 1.0]]);
    assert!(matches!(
        Metric::new(asymmetric).unwrap_err(),
        LinalgError::NotSymmetric {
            row: 1,
            column: 0,
            ..
        }
    ));
    let nan = M::from_si_rows([[1.0, 0.0], [0.0, f64::NAN]]);
    assert!(matches!(
        Metric::new(nan).unwrap_err(),
        LinalgError::NotFinite {
            row: 1,
            column: 1,
            ..
        }
    ));
    assert!(Metric::<Mass, Planar>::from_diagonal_si([1.0, -1.0]).is_err());
    let msg = LinalgError::NotPositiveDefinite { pivot: 1 }.to_string();
    assert!(msg.contains("not positive definite"), "{msg}");
}

#[test]
fn inverse_rank_checks_are_errors() {
    let singular = Matrix::<Length, Planar, Rp>::from_si_rows([[1.0, 2.0], [2.0, 4.0]]);
    assert!(matches!(
        singular.try_inverse(),
        Err(LinalgError::Singular { .. })
    ));
    // Nearly singular in any units: the balanced condition number is what counts.
    let near = Matrix::<Length, Planar, Rp>::from_si_rows([[1.0, 2.0], [2.0, 4.0 + 1e-15]]);
    assert!(near.try_inverse().is_err());
    let mq = Metric::<MomentOfInertia, Rp>::from_diagonal_si([1.0, 1.0]).unwrap();
    assert_eq!(
        singular.weighted_right_inverse(&mq).unwrap_err(),
        LinalgError::RankDeficient {
            rank: 1,
            required: 2
        }
    );
    let mv = Metric::<Mass, Planar>::from_diagonal_si([1.0, 1.0]).unwrap();
    assert!(matches!(
        singular.weighted_left_inverse(&mv),
        Err(LinalgError::RankDeficient { .. })
    ));
    // The general weighted inverse handles rank 1 and satisfies A A# A = A.
    let x = singular.weighted_inverse(&mv, &mq).unwrap();
    let back = singular * x * singular;
    assert!((back.as_si() - singular.as_si()).norm() < 1e-12);
    let bad = Matrix::<Length, Planar, Rp>::from_si_rows([[1.0, f64::INFINITY], [0.0, 1.0]]);
    assert!(matches!(
        bad.weighted_inverse(&mv, &mq),
        Err(LinalgError::NotFinite {
            row: 0,
            column: 1,
            ..
        })
    ));
}

#[test]
fn badly_scaled_but_regular_matrices_invert() {
    // Entries spanning 24 orders of magnitude, as a Jacobian in µm next to one in km would:
    // balancing removes the units before the rank check.
    let a = Matrix::<Length, Planar, Rp>::from_si_rows([[1e-12, 3.0], [2.0, 1e12]]);
    let inv = a.try_inverse().unwrap();
    // Entry by entry against the closed form (1/det)[[d, −b], [−c, a]], det = 1 − 6 = −5:
    // each to its own rounding. (A·A⁻¹ is no test here: its (1, 0) entry is −4e11 + 4e11,
    // whose rounding is 1e-4 whatever the inverse.)
    let exact = [[-2e11, 0.6], [0.4, -2e-13]];
    for (i, row) in exact.iter().enumerate() {
        for (j, x) in row.iter().enumerate() {
            let got = inv.as_si()[(i, j)];
            assert!(
                (got - x).abs() <= 1e-14 * x.abs(),
                "({i}, {j}): {got} vs {x}"
            );
        }
    }
}

#[test]
fn cholesky_solves_and_inverts() {
    let a = Matrix::<Mass, Dual<Rp>, Rp>::from_si_rows([[4.0, 2.0], [2.0, 3.0]]);
    let c = a.cholesky().unwrap();
    let b = Coordinates::from_components((8.0 * N * m, 7.0 * N));
    // M x = b with x of scale N·m/kg = m²/s², shape (1, 1/m) ... solved and checked by M x.
    let x = c.solve(&b);
    let back = a * x;
    assert!((back.as_si() - b.as_si()).norm() < 1e-12);
    let id = a * c.inverse();
    assert!((id.as_si() - nalgebra::Matrix2::identity()).norm() < 1e-12);
    assert!((c.determinant().unwrap().si() - 8.0).abs() < 1e-12);
}

#[test]
fn unit_consistent_inverse_equals_inverse_for_regular_matrices() {
    let a = Matrix::<Length, Planar, Rp>::from_si_rows([[0.5, 1.0], [1.0, 0.25]]);
    let uc = a.unit_consistent_inverse().unwrap();
    let inv = a.try_inverse().unwrap();
    assert!((uc.as_si() - inv.as_si()).norm() < 1e-12);
}

/// Uhlmann (2018), `(D A E)⁻ᵁ = E⁻¹ A⁻ᵁ D⁻¹`, for a singular matrix with an entry of 1e-10
/// beside entries of 1 and 10: small, but a value, not round-off (no 2 × 2 minor makes it
/// one), so the balancing that gives `A⁻ᵁ` keeps it whatever the scale of the rows and
/// columns — the test of round-off compares logarithms of the minors' products, which no
/// change of units moves.
#[test]
fn unit_consistent_inverse_keeps_a_small_true_entry_at_every_scale() {
    type Uniform3 = Matrix<Length, UniformShape<3>, UniformShape<3>>;
    // Rank 2: the last row is twice the second.
    let a = nalgebra::Matrix3::new(1e-10, 1.0, 2.0, 1.0, 10.0, 3.0, 2.0, 20.0, 6.0);
    let uc = |x: nalgebra::Matrix3<f64>| {
        *Uniform3::from_si(x)
            .unit_consistent_inverse()
            .unwrap()
            .as_si()
    };
    // The matrix and its transpose, so that rows and columns each carry the dependence.
    for (a, (d, e)) in [a, a.transpose()].into_iter().flat_map(|a| {
        [
            ([1.0, 1.0, 1.0], [1e3, 1e3, 1e3]),
            ([1e-6, 1e-6, 1e-6], [1.0, 1.0, 1.0]),
            ([1e5, 1.0, 1e-3], [1e-4, 7.0, 1e2]),
            ([1e-8, 1e2, 3.0], [1e6, 1e-2, 0.5]),
        ]
        .map(|scales| (a, scales))
    }) {
        let reference = uc(a);
        let dd = nalgebra::Matrix3::from_diagonal(&nalgebra::Vector3::from(d));
        let ee = nalgebra::Matrix3::from_diagonal(&nalgebra::Vector3::from(e));
        let scaled = uc(dd * a * ee);
        let expected = ee.try_inverse().unwrap() * reference * dd.try_inverse().unwrap();
        for (x, y) in scaled.iter().zip(expected.iter()) {
            assert!(
                (x - y).abs() <= 1e-8 * y.abs().max(1e-300),
                "{scaled} vs {expected} (D = {d:?}, E = {e:?})"
            );
        }
    }
}

/// Uhlmann (2018), `(D A E)⁻ᵁ = E⁻¹ A⁻ᵁ D⁻¹` with `D`, `E` powers of two (so `D A E` is
/// exact), for a rank-2 matrix whose entries span 1e-8…2e8: its minor through `a₁₀ = −53.9`
/// and `a₀₁ = 5.25e-8` is 4e-15 of the other diagonal, below the round-off test's 64 ε, so
/// the test must pick one of the two as round-off, and pick it the same way in every unit.
/// It did not (the balancing it used started from the SI numbers): the two sides differed by
/// 5 times the entries' size. Found by a random search over 60 000 such matrices (50 broke
/// the law).
#[test]
fn unit_consistent_inverse_decides_round_off_alike_in_every_unit() {
    type Uniform3 = Matrix<Length, UniformShape<3>, UniformShape<3>>;
    let a = nalgebra::Matrix3::from_column_slice(&[
        163968.38719824178,
        -53.86221140443905,
        181636601.93388417,
        5.250264755656532e-8,
        4543.088803422495,
        235602.5437201007,
        -0.6278325229600777,
        2.4268671195316167,
        -569.6383123816366,
    ]);
    let uc = |x: nalgebra::Matrix3<f64>| {
        *Uniform3::from_si(x)
            .unit_consistent_inverse()
            .unwrap()
            .as_si()
    };
    let p = |k: i32| 2f64.powi(k);
    let dd = nalgebra::Matrix3::from_diagonal(&nalgebra::Vector3::new(p(17), 1.0, p(-10)));
    let ee = nalgebra::Matrix3::from_diagonal(&nalgebra::Vector3::new(p(-13), 8.0, p(7)));
    let scaled = uc(dd * a * ee);
    let expected = ee.try_inverse().unwrap() * uc(a) * dd.try_inverse().unwrap();
    for i in 0..3 {
        for j in 0..3 {
            // Against the smaller of the row's and the column's largest entry: the entries of
            // a generalized inverse of so wide a spread are not each accurate to its own size.
            let size = (0..3)
                .map(|k| expected[(i, k)].abs())
                .fold(0.0, f64::max)
                .min((0..3).map(|k| expected[(k, j)].abs()).fold(0.0, f64::max));
            let error = (scaled[(i, j)] - expected[(i, j)]).abs();
            assert!(error <= 1e-8 * size, "({i}, {j}): {scaled} vs {expected}");
        }
    }
}

#[test]
fn metric_inverse_is_the_dual_metric() {
    let mv = Metric::<Mass, Planar>::from_diagonal_si([2.0, 0.5]).unwrap();
    let dual = mv.inverse();
    let wrench = Coordinates::from_components((2.0 * N, 1.0 * N * m));
    // |w|²_{M⁻¹} = 2²/2 + 1²/0.5 = 4 N²/kg.
    assert!((dual.norm_squared(&wrench).si() - 4.0).abs() < 1e-12);
    let twist = Coordinates::from_components((1.0 * m / s, 2.0 * rad / s));
    assert!((mv.norm_squared(&twist).value_in(J) - 4.0).abs() < 1e-12);
}

/// The helpers on one quantity do to its SI number what `f64` does, and the dimension follows
/// (`|−2 m| = 2 m`, `min`/`max` ignore NaN as `f64::min`/`max` do, `(3 m)² = 9 m²`,
/// `√(9 m²) = 3 m`, `1/(4 s) = 0.25 Hz`; finite only if neither infinite nor NaN).
#[test]
fn quantity_helpers_follow_f64() {
    use kinestat::dimension::{Area, Frequency, Length};
    let (a, b) = (-2.0 * m, 0.5 * m);
    assert_eq!(a.abs().value_in(m), 2.0);
    assert_eq!(a.min(b).value_in(m), -2.0);
    assert_eq!(a.max(b).value_in(m), 0.5);
    let nan = Quantity::<Length>::from_si(f64::NAN);
    assert_eq!(nan.max(b).value_in(m), 0.5);
    assert_eq!(b.min(nan).value_in(m), 0.5);
    assert!(a.is_finite());
    assert!(!nan.is_finite());
    assert!(!Quantity::<Length>::from_si(f64::INFINITY).is_finite());
    let area: Quantity<Area> = (3.0 * m).squared();
    assert_eq!(area.si(), 9.0);
    assert_eq!(area.sqrt().value_in(m), 3.0);
    let f: Quantity<Frequency> = (4.0 * s).recip();
    assert_eq!(f.si(), 0.25);
    assert_eq!(Quantity::<Length>::zero().si(), 0.0);
    assert_eq!((1500.0 * mm).value_in(m), 1.5);
    let mut x = 2.0 * m;
    x *= 3.0;
    assert_eq!(x.value_in(m), 6.0);
    x /= 4.0;
    assert_eq!(x.value_in(m), 1.5);
    x += 500.0 * mm;
    assert_eq!(x.value_in(m), 2.0);
    x -= 0.5 * m;
    assert_eq!(x.value_in(m), 1.5);
}

/// The weighted singular values are those of `L_uᵀ A L_x⁻ᵀ` (eq. 1.80 with Cholesky factors):
/// for `A = diag(3, 4)`, `M_u = diag(4, 1)` and `M_x = I` that is `diag(6, 4)`, so `σ = 6, 4`,
/// and `singular_values` are the square roots of `singular_values_squared`.
#[test]
fn weighted_singular_values_of_a_diagonal_matrix() {
    use kinestat::dimension::{Dimensionless, Mass};
    type Plane = shape![Dimensionless, Dimensionless];
    let a = Matrix::<Dimensionless, Plane, Plane>::from_si_rows([[3.0, 0.0], [0.0, 4.0]]);
    let mu = Metric::<Mass, Plane>::from_diagonal_si([4.0, 1.0]).unwrap();
    let mx = Metric::<Mass, Plane>::from_diagonal_si([1.0, 1.0]).unwrap();
    let svd = a.weighted_svd(&mu, &mx).unwrap();
    let mut sigma: Vec<f64> = svd
        .singular_values()
        .iter()
        .map(|value| value.si())
        .collect();
    sigma.sort_by(|x, y| y.total_cmp(x));
    assert_eq!(sigma.len(), 2);
    assert!(
        (sigma[0] - 6.0).abs() < 1e-12 && (sigma[1] - 4.0).abs() < 1e-12,
        "{sigma:?}"
    );
    for (value, squared) in svd
        .singular_values()
        .iter()
        .zip(&svd.singular_values_squared)
    {
        assert!((value.si() * value.si() - squared.si()).abs() < 1e-12);
    }
}

/// The error of a matrix that is not positive definite names the first pivot at which the
/// Cholesky factorisation `A = L Lᵀ` fails, worked by hand: `[[4, 4, 6], [4, 5, 1],
/// [6, 1, 10]]` has `L` columns `(2, 2, 3)`, `(1, −5)` and a last pivot `10 − 9 − 25 < 0`:
/// pivot 2. A negative first entry fails at pivot 0; `[[1, 1], [1, 1]]` (semi-definite)
/// at pivot 1, where the pivot is exactly zero.
#[test]
fn not_positive_definite_names_the_failing_pivot() {
    type Space = UniformShape<3>;
    let third = Matrix::<Mass, Dual<Space>, Space>::from_si_rows([
        [4.0, 4.0, 6.0],
        [4.0, 5.0, 1.0],
        [6.0, 1.0, 10.0],
    ]);
    assert_eq!(
        Metric::new(third).unwrap_err(),
        LinalgError::NotPositiveDefinite { pivot: 2 }
    );
    let first = Matrix::<Mass, Dual<Space>, Space>::from_si_rows([
        [-1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
    ]);
    assert_eq!(
        Metric::new(first).unwrap_err(),
        LinalgError::NotPositiveDefinite { pivot: 0 }
    );
    type Two = UniformShape<2>;
    let semi = Matrix::<Mass, Dual<Two>, Two>::from_si_rows([[1.0, 1.0], [1.0, 1.0]]);
    assert_eq!(
        Metric::new(semi).unwrap_err(),
        LinalgError::NotPositiveDefinite { pivot: 1 }
    );
}

/// A failure late in the factorisation is named where it happens, not earlier, whatever the
/// elimination before it: by Sylvester's criterion the Cholesky pivot `j` of a symmetric
/// matrix is `Δⱼ₊₁ / Δⱼ` (ratio of leading principal minors), so the first failing pivot is
/// the first leading minor that is not positive. Here the minors are 4, 12, 20 and −92: every
/// entry of `L` above the last row enters the last pivot, and the failure is at pivot 3.
#[test]
fn not_positive_definite_names_the_first_non_positive_leading_minor() {
    type Space = UniformShape<4>;
    let rows = [
        [4.0, -2.0, 3.0, 4.0],
        [-2.0, 4.0, -2.0, -2.0],
        [3.0, -2.0, 4.0, 2.0],
        [4.0, -2.0, 2.0, 0.0],
    ];
    let a = nalgebra::Matrix4::from_fn(|i, j| rows[i][j]);
    let first_non_positive = (1..=4)
        .find(|&k| a.view((0, 0), (k, k)).determinant() <= 0.0)
        .unwrap()
        - 1;
    assert_eq!(first_non_positive, 3);
    let matrix = Matrix::<Mass, Dual<Space>, Space>::from_si_rows(rows);
    assert_eq!(
        Metric::new(matrix).unwrap_err(),
        LinalgError::NotPositiveDefinite {
            pivot: first_non_positive
        }
    );
}

/// Matrices compare by their values; eigenvalues print as `re + im·i` with their units.
#[test]
fn matrices_compare_and_eigenvalues_print() {
    type Two = UniformShape<2>;
    let a = Matrix::<Length, Two, Two>::from_si_rows([[0.0, -1.0], [1.0, 0.0]]);
    let b = Matrix::<Length, Two, Two>::from_si_rows([[0.0, -1.0], [1.0, 1e-9]]);
    assert!(a == a);
    assert!(a != b);
    let eigenvalues = a.eigenvalues().unwrap();
    assert_eq!(eigenvalues.len(), 2);
    let shown = format!("{:?}", eigenvalues[0]);
    assert!(shown.contains("·i") && shown.contains('m'), "{shown}");
    assert!(eigenvalues
        .iter()
        .all(|e| e.re.si().abs() < 1e-12 && (e.im.si().abs() - 1.0).abs() < 1e-12));
}

/// A matrix times or over a number or a quantity scales every entry and the dimension
/// follows (`A / (2 s)` of metres is in m/s); sums and differences are entrywise.
#[test]
fn matrix_scaling_and_sums_are_entrywise() {
    type Two = UniformShape<2>;
    let a = Matrix::<Length, Two, Two>::from_si_rows([[1.0, -2.0], [3.0, 4.0]]);
    let b = Matrix::<Length, Two, Two>::from_si_rows([[0.5, 0.5], [-1.0, 2.0]]);
    let entries = |x: &[f64]| x.to_vec();
    let numbers = |r: [[f64; 2]; 2]| vec![r[0][0], r[1][0], r[0][1], r[1][1]];
    assert_eq!(
        entries((a * 2.0).as_si().as_slice()),
        numbers([[2.0, -4.0], [6.0, 8.0]])
    );
    assert_eq!(
        entries((2.0 * a).as_si().as_slice()),
        numbers([[2.0, -4.0], [6.0, 8.0]])
    );
    assert_eq!(
        entries((a / 4.0).as_si().as_slice()),
        numbers([[0.25, -0.5], [0.75, 1.0]])
    );
    let v: Matrix<Velocity, Two, Two> = a / (2.0 * s);
    assert_eq!(
        entries(v.as_si().as_slice()),
        numbers([[0.5, -1.0], [1.5, 2.0]])
    );
    let e = a * (3.0 * N);
    assert_eq!(
        entries(e.as_si().as_slice()),
        numbers([[3.0, -6.0], [9.0, 12.0]])
    );
    let e2 = (3.0 * N) * a;
    assert_eq!(e, e2);
    assert_eq!(
        entries((a + b).as_si().as_slice()),
        numbers([[1.5, -1.5], [2.0, 6.0]])
    );
    assert_eq!(
        entries((a - b).as_si().as_slice()),
        numbers([[0.5, -2.5], [4.0, 2.0]])
    );
}

/// `matrix!` takes each entry in its own units and a bare number where the entry is
/// dimensionless (a transistor's hybrid parameters: `h_re` and `h_fe` are pure numbers).
#[test]
fn matrix_macro_takes_units_per_entry_and_numbers_where_dimensionless() {
    use kinestat::dimension::{Conductance, Resistance};
    use kinestat::units::{kOhm, uS, Ohm, S};
    type Inputs = shape![Dimensionless, Resistance];
    type Outputs = shape![Dimensionless, Conductance];
    let h = kinestat::matrix![Resistance, Outputs, Inputs;
        [3.7 * kOhm, 1.3e-4],
        [120.0, 8.7 * uS],
    ];
    assert!((h.get::<0, 0>().value_in(Ohm) - 3700.0).abs() < 1e-9);
    assert_eq!(h.get_si(0, 1), Some(1.3e-4));
    assert_eq!(h.get_si(1, 0), Some(120.0));
    assert!((h.get::<1, 1>().value_in(S) - 8.7e-6).abs() < 1e-18);
}

/// Theorem 5: a vector of uniform units has a Euclidean norm, in its own unit — the joint
/// rates (3, 4, 12) rad/s of an all-revolute arm have |q̇| = 13 rad/s and |q̇|² = 169 rad²/s².
#[test]
fn the_euclidean_norm_of_uniform_units() {
    use kinestat::robot::JointRates;
    use kinestat::units::{rad, s};
    kinestat::robot!(ThreeR: kinestat::joint::Rrr);
    let rates = JointRates::<ThreeR>::from_si_array([3.0, 4.0, 12.0]);
    assert_eq!(rates.norm().value_in(rad / s), 13.0);
    assert_eq!(rates.norm_squared().value_in(rad * rad / s / s), 169.0);
    assert_eq!(rates.dot(&rates).value_in(rad * rad / s / s), 169.0);
}

/// Eq. 4.7 (`M_x⁻¹ Aᵀ (A M_x⁻¹ Aᵀ)⁻¹`, wide) and eq. 4.8 (`(Aᵀ M_u A)⁻¹ Aᵀ M_u`, tall) on
/// dense nalgebra products, the oracle for the diagonal metrics' row scalings.
#[test]
fn diagonal_metrics_give_eq_4_7_and_4_8() {
    type Rpr = shape![Dimensionless, Length, Dimensionless];
    let wide = Matrix::<Length, Planar, Rpr>::from_si_rows([[0.5, 1.0, -0.3], [1.0, 0.2, 0.7]]);
    let mx = Metric::<MomentOfInertia, Rpr>::from_diagonal_si([2.0, 0.5, 3.0]).unwrap();
    let mv = Metric::<Mass, Planar>::from_diagonal_si([1.5, 0.25]).unwrap();
    assert!(mx.is_diagonal() && mv.is_diagonal() && mx.inverse().is_diagonal());
    let (a, mx_inv) = (*wide.as_si(), mx.matrix().as_si().try_inverse().unwrap());
    let eq_4_7 = mx_inv * a.transpose() * (a * mx_inv * a.transpose()).try_inverse().unwrap();
    let x = wide.weighted_inverse(&mv, &mx).unwrap();
    assert!((x.as_si() - eq_4_7).norm() < 1e-14 * eq_4_7.norm());
    let tall = Matrix::<Length, Rpr, Planar>::from_si_rows([[0.5, 1.0], [1.0, 0.2], [-0.3, 0.7]]);
    let mu = Metric::<Mass, Rpr>::from_diagonal_si([2.0, 0.5, 3.0]).unwrap();
    let mq = Metric::<MomentOfInertia, Planar>::from_diagonal_si([1.0, 4.0]).unwrap();
    let (b, w) = (*tall.as_si(), *mu.matrix().as_si());
    let eq_4_8 = (b.transpose() * w * b).try_inverse().unwrap() * b.transpose() * w;
    let y = tall.weighted_inverse(&mu, &mq).unwrap();
    assert!((y.as_si() - eq_4_8).norm() < 1e-14 * eq_4_8.norm());
    // An off-diagonal entry of 1e-300 takes the dense products, with the same numbers.
    let mut nearly = *mu.matrix().as_si();
    nearly[(0, 1)] = 1e-300;
    nearly[(1, 0)] = 1e-300;
    let dense = Metric::<Mass, Rpr>::from_si(nearly).unwrap();
    assert!(!dense.is_diagonal());
    assert_eq!(tall.weighted_inverse(&dense, &mq).unwrap(), y);
    let mut into = Matrix::zeros();
    let tolerance = kinestat::inverse::RANK_TOLERANCE;
    tall.weighted_inverse_to(&mu, &mq, tolerance, &mut into)
        .unwrap();
    assert_eq!(into, y);
}

/// The zero matrix has rank 0 (no singular value above the tolerance relative to the largest,
/// which is 0 itself); a rank-one outer product has rank 1 in any units.
#[test]
fn rank_of_the_zero_matrix_and_of_an_outer_product() {
    let zero = Matrix::<Length, UniformShape<3>, UniformShape<4>>::from_si_rows([[0.0; 4]; 3]);
    assert_eq!(zero.rank().unwrap(), 0);
    let outer = Matrix::<Length, UniformShape<3>, UniformShape<4>>::from_si_rows(
        [1.0, -2.0, 0.5].map(|a| [3.0, 1.0, -1.0, 2.0].map(|b| a * b)),
    );
    assert_eq!(outer.rank().unwrap(), 1);
}

/// `Aᵀ x` without forming `Aᵀ` is `Aᵀ x` with it, to the bit (the same sums), for a vector
/// and for a matrix right factor, and it keeps the product's type.
#[test]
fn transpose_mul_is_the_product_with_the_transpose() {
    type Uniform3 = Matrix<Length, UniformShape<3>, UniformShape<3>>;
    let a = Matrix::<Length, Planar, Rp>::from_si_rows([[0.5, 1.0], [-2.0, 0.25]]);
    let w = Coordinates::from_components((2.0 * N, 1.0 * N * m));
    let (fused, formed) = (a.transpose_mul(&w), a.transpose() * w);
    assert_eq!(fused, formed);
    let b = Uniform3::from_si_rows([[1.0, 2.0, 3.0], [0.5, -1.0, 4.0], [2.0, 0.0, -3.0]]);
    let c = Uniform3::from_si_rows([[0.1, 0.2, 0.3], [1.5, -0.5, 2.0], [-1.0, 3.0, 0.7]]);
    let fused = b.transpose_mul(&c);
    assert_eq!(fused, b.transpose() * c);
    // Entry (0, 1) of Bᵀ C by hand: 1·0.2 + 0.5·(−0.5) + 2·3.
    assert_eq!(fused.get_si(0, 1), Some(0.2 - 0.25 + 6.0));
}
