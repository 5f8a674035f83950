//! Algebraic laws of the typed linear algebra, by proptest (1000 cases each).

use kinestat::dimension::{
    AngularVelocity, Dimensionless, InverseLength, Length, Mass, MomentOfInertia,
};
use kinestat::units::UnitSystem;
use kinestat::{shape, Matrix, Metric, Vector};
use nalgebra::{DMatrix, SMatrix};
use proptest::prelude::*;

/// A 3-row space with mixed units (think of a planar twist `(v, ω, ω′)`).
type Rows = shape![Dimensionless, InverseLength, InverseLength];
/// Joint rates of an R-P-R-P arm.
type Joints = shape![Dimensionless, Length, Dimensionless, Length];
type Jac = Matrix<Length, Rows, Joints>;

fn cfg() -> ProptestConfig {
    ProptestConfig::with_cases(1000)
}

fn entries<const N: usize>() -> impl Strategy<Value = [f64; N]> {
    proptest::array::uniform(-2.0f64..2.0)
}

fn matrix<const M: usize, const N: usize>() -> impl Strategy<Value = SMatrix<f64, M, N>> {
    proptest::collection::vec(-2.0f64..2.0, M * N).prop_map(|v| SMatrix::from_column_slice(&v))
}

/// A random symmetric positive-definite matrix, `B Bᵀ + 0.2 I`.
fn spd<const N: usize>() -> impl Strategy<Value = SMatrix<f64, N, N>> {
    matrix::<N, N>().prop_map(|b| b * b.transpose() + SMatrix::identity() * 0.2)
}

/// A coherent unit system with random units of length, mass and time.
fn unit_system() -> impl Strategy<Value = UnitSystem> {
    (-3.0f64..3.0, -2.0f64..2.0, -2.0f64..2.0).prop_map(|(l, mass, t)| {
        UnitSystem::from_base_factors([
            10f64.powf(l),
            10f64.powf(mass),
            10f64.powf(t),
            1.0,
            1.0,
            1.0,
            1.0,
        ])
    })
}

fn rel(a: &[f64], b: &[f64]) -> f64 {
    let diff: f64 = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt();
    let scale: f64 = a.iter().map(|x| x * x).sum::<f64>().sqrt().max(1e-300);
    diff / scale
}

fn well_conditioned(
    a: &Jac,
    mu: &Metric<Mass, Rows>,
    mx: &Metric<MomentOfInertia, Joints>,
) -> bool {
    let s = a.weighted_svd(mu, mx).unwrap().singular_values_squared;
    let (max, min) = (s[0].si(), s[s.len() - 1].si());
    min > 1e-6 * max
}

proptest! {
    #![proptest_config(cfg())]

    /// Eq. 1.75–1.78: the four Penrose conditions of the weighted generalized inverse.
    #[test]
    fn penrose_conditions_of_weighted_inverse(a in matrix::<3, 4>(), mu in spd::<3>(), mx in spd::<4>()) {
        let a = Jac::from_si(a);
        let mu = Metric::<Mass, Rows>::from_si(mu).unwrap();
        let mx = Metric::<MomentOfInertia, Joints>::from_si(mx).unwrap();
        prop_assume!(well_conditioned(&a, &mu, &mx));
        let x = a.weighted_inverse(&mu, &mx).unwrap();
        penrose(&a, &x, &mu, &mx)?;
    }

    /// The same for a rank-deficient `A = F C` (rank 2), through the full-rank factorisation path.
    #[test]
    fn penrose_conditions_rank_deficient(f in matrix::<3, 2>(), c in matrix::<2, 4>(), mu in spd::<3>(), mx in spd::<4>()) {
        let a = Jac::from_si(f * c);
        let mu = Metric::<Mass, Rows>::from_si(mu).unwrap();
        let mx = Metric::<MomentOfInertia, Joints>::from_si(mx).unwrap();
        let s = a.weighted_svd(&mu, &mx).unwrap().singular_values_squared;
        prop_assume!(s[1].si() > 1e-6 * s[0].si());
        let x = a.weighted_inverse(&mu, &mx).unwrap();
        penrose(&a, &x, &mu, &mx)?;
    }

    /// Eq. 4.28–4.38: `A# u` is the same physical vector in any coherent system of units
    /// (all numbers rescaled, metrics included).
    #[test]
    fn weighted_inverse_solution_is_invariant_under_change_of_units(
        a in matrix::<3, 4>(), mu in spd::<3>(), mx in spd::<4>(), u in entries::<3>(), sys in unit_system()
    ) {
        let a = Jac::from_si(a);
        let mu = Metric::<Mass, Rows>::from_si(mu).unwrap();
        let mx = Metric::<MomentOfInertia, Joints>::from_si(mx).unwrap();
        prop_assume!(well_conditioned(&a, &mu, &mx));
        let u = Vector::<kinestat::dimension::Velocity, Rows>::from_si_array(u);
        let x = a.weighted_inverse(&mu, &mx).unwrap() * u;

        // The same problem as a user working in `sys` would type it: bare numbers.
        let a2 = Jac::from_si(a.numbers_in(&sys));
        let mu2 = Metric::<Mass, Rows>::from_si(mu.matrix().numbers_in(&sys)).unwrap();
        let mx2 = Metric::<MomentOfInertia, Joints>::from_si(mx.matrix().numbers_in(&sys)).unwrap();
        let u2 = Vector::<kinestat::dimension::Velocity, Rows>::from_si_array(u.numbers_in(&sys));
        let x2 = a2.weighted_inverse(&mu2, &mx2).unwrap() * u2;
        let back = Vector::<AngularVelocity, Joints>::from_numbers_in(&sys, x2.to_si_array());
        prop_assert!(rel(x.as_si().as_slice(), back.as_si().as_slice()) < 1e-8);
    }

    /// Eq. 1.84: `A# u` is invariant under a change of basis `x = G x'`, `u = T u'` with the
    /// metrics moved by congruence.
    #[test]
    fn weighted_inverse_solution_is_invariant_under_congruence(
        a in matrix::<3, 4>(), mu in spd::<3>(), mx in spd::<4>(), u in entries::<3>(),
        g in matrix::<4, 4>(), t in matrix::<3, 3>()
    ) {
        let a = Jac::from_si(a);
        let mu = Metric::<Mass, Rows>::from_si(mu).unwrap();
        let mx = Metric::<MomentOfInertia, Joints>::from_si(mx).unwrap();
        prop_assume!(well_conditioned(&a, &mu, &mx));
        let g = Matrix::<Dimensionless, Joints, Joints>::from_si(g + SMatrix::identity() * 3.0);
        let t = Matrix::<Dimensionless, Rows, Rows>::from_si(t + SMatrix::identity() * 3.0);
        let (Ok(_), Ok(t_inv)) = (g.try_inverse(), t.try_inverse()) else { return Ok(()); };
        let u = Vector::<kinestat::dimension::Velocity, Rows>::from_si_array(u);
        let x = a.weighted_inverse(&mu, &mx).unwrap() * u;

        let a2 = t_inv * a * g;                      // u' = A' x'
        let mu2 = mu.congruence(&t).unwrap();        // M_u' = Tᵀ M_u T
        let mx2 = mx.congruence(&g).unwrap();        // M_x' = Gᵀ M_x G
        let x2 = a2.weighted_inverse(&mu2, &mx2).unwrap() * (t_inv * u);
        let x_back = g * x2;
        // Forward error of the normal-equation fast path, scaled by the conditioning of the
        // problem (κ(B)², invariant) and of the change of basis (κ(G)², κ(T)² through the
        // congruences of the metrics).
        let s = a.weighted_svd(&mu, &mx).unwrap().singular_values_squared;
        let kappa_b2 = s[0].si() / s[s.len() - 1].si();
        let kappa = |m: &[f64]| m[0] / m[m.len() - 1];
        let kg = kappa(g.as_si().singular_values().as_slice());
        let kt = kappa(t.as_si().singular_values().as_slice());
        let tolerance = 1e-14 * kappa_b2 * kg * kg * kt * kt;
        prop_assume!(tolerance < 1e-6);
        let err = rel(x.as_si().as_slice(), x_back.as_si().as_slice());
        prop_assert!(err < tolerance, "error {err:e} above {tolerance:e}");
    }

    /// The Moore–Penrose pseudo-inverse of a mixed-unit matrix is *not* invariant under a
    /// change of units (why the types refuse it): shown on raw numbers.
    #[test]
    fn moore_penrose_of_mixed_units_changes_with_units(a in matrix::<3, 4>(), u in entries::<3>(), scale in 2.0f64..100.0) {
        let a_typed = Jac::from_si(a);
        let svd = a_typed.as_si().svd(false, false).singular_values;
        prop_assume!(svd[2] > 1e-2 * svd[0]);
        let sys = UnitSystem::si().with_length(kinestat::Quantity::from_si(1.0 / scale));
        let pinv = |m: DMatrix<f64>| m.pseudo_inverse(1e-12).unwrap();
        let x = pinv(DMatrix::from_column_slice(3, 4, a.as_slice())) * DMatrix::from_column_slice(3, 1, &u);
        let u_typed = Vector::<kinestat::dimension::Velocity, Rows>::from_si_array(u);
        let a2 = a_typed.numbers_in(&sys);
        let x2 = pinv(DMatrix::from_column_slice(3, 4, a2.as_slice()))
            * DMatrix::from_column_slice(3, 1, &u_typed.numbers_in(&sys));
        let back = Vector::<kinestat::dimension::AngularVelocity, Joints>::from_numbers_in(
            &sys, [x2[0], x2[1], x2[2], x2[3]]);
        prop_assert!(rel(x.as_slice(), back.as_si().as_slice()) > 1e-6);
    }

    /// Uhlmann (2018): `(D A E)⁻ᵁ = E⁻¹ A⁻ᵁ D⁻¹` for nonsingular diagonal `D`, `E`, with zeros in `A`.
    #[test]
    fn unit_consistent_inverse_diagonal_scaling_law(
        a in matrix::<3, 4>(), mask in proptest::array::uniform12(proptest::bool::weighted(0.8)),
        d in proptest::array::uniform3(0.1f64..10.0), e in proptest::array::uniform4(0.1f64..10.0),
        signs in proptest::array::uniform7(proptest::bool::ANY)
    ) {
        let a = SMatrix::<f64, 3, 4>::from_fn(|i, j| if mask[i * 4 + j] { a[(i, j)] } else { 0.0 });
        let sgn = |k: usize| if signs[k] { -1.0 } else { 1.0 };
        let dd = SMatrix::<f64, 3, 3>::from_diagonal(&nalgebra::Vector3::from_fn(|i, _| d[i] * sgn(i)));
        let ee = SMatrix::<f64, 4, 4>::from_diagonal(&nalgebra::Vector4::from_fn(|j, _| e[j] * sgn(3 + j)));
        let uc = |m: SMatrix<f64, 3, 4>| *Jac::from_si(m).unit_consistent_inverse().unwrap().as_si();
        let lhs = uc(dd * a * ee);
        let rhs = ee.try_inverse().unwrap() * uc(a) * dd.try_inverse().unwrap();
        prop_assert!(rel(rhs.as_slice(), lhs.as_slice()) < 1e-8, "{lhs} vs {rhs}");
    }

    /// The metric-weighted singular values do not change with the units.
    #[test]
    fn weighted_singular_values_are_invariant_under_change_of_units(
        a in matrix::<3, 4>(), mu in spd::<3>(), mx in spd::<4>(), sys in unit_system()
    ) {
        let a = Jac::from_si(a);
        let mu = Metric::<Mass, Rows>::from_si(mu).unwrap();
        let mx = Metric::<MomentOfInertia, Joints>::from_si(mx).unwrap();
        let s1 = a.weighted_svd(&mu, &mx).unwrap().singular_values_squared;
        let a2 = Jac::from_si(a.numbers_in(&sys));
        let mu2 = Metric::<Mass, Rows>::from_si(mu.matrix().numbers_in(&sys)).unwrap();
        let mx2 = Metric::<MomentOfInertia, Joints>::from_si(mx.matrix().numbers_in(&sys)).unwrap();
        let s2 = a2.weighted_svd(&mu2, &mx2).unwrap().singular_values_squared;
        // σ² has dimension Ku k² / Kx = kg·m² / (kg·m²) = 1: the very same numbers.
        let top = s1[0].si();
        for (x, y) in s1.iter().zip(&s2) {
            prop_assert!((x.si() - y.si()).abs() <= 1e-9 * top);
        }
    }

    /// Squarable matrices: `tr A = Σ λᵢ`, `det A = Π λᵢ`, and `det` scales with its units.
    #[test]
    fn trace_and_determinant_of_squarable_matrices(a in matrix::<4, 4>(), sys in unit_system()) {
        let a = Matrix::<AngularVelocity, Joints, Joints>::from_si(a);
        let eig = a.eigenvalues().unwrap();
        let sum_re: f64 = eig.iter().map(|l| l.re.si()).sum();
        let sum_im: f64 = eig.iter().map(|l| l.im.si()).sum();
        let prod = eig.iter().fold(nalgebra::Complex::new(1.0, 0.0), |p, l| p * nalgebra::Complex::new(l.re.si(), l.im.si()));
        let scale = a.as_si().norm().max(1e-3);
        prop_assert!((a.trace().si() - sum_re).abs() < 1e-9 * scale);
        prop_assert!(sum_im.abs() < 1e-9 * scale);
        let det = a.determinant().unwrap();
        prop_assert!((det.si() - prod.re).abs() < 1e-8 * scale.powi(4));
        prop_assert!(prod.im.abs() < 1e-8 * scale.powi(4));
        // The determinant has units s⁻⁴ (the shape's factors cancel): rescale and compare.
        let a2 = Matrix::<AngularVelocity, Joints, Joints>::from_si(a.numbers_in(&sys));
        let det2 = a2.determinant().unwrap().si();
        prop_assert!((det2 - sys.value_of(det)).abs() <= 1e-8 * det2.abs().max(sys.value_of(det).abs()).max(1e-300) + 1e-12 * scale.powi(4) * sys.factor([0, 0, -4, 0, 0, 0, 0]).recip());
    }

    /// Eq. 1.83–1.84: `|x'|_{M'} = |x|_M` for `x = G x'` and `M' = Gᵀ M G`.
    #[test]
    fn metric_norm_is_invariant_under_congruence(m in spd::<4>(), g in matrix::<4, 4>(), x in entries::<4>()) {
        let metric = Metric::<MomentOfInertia, Joints>::from_si(m).unwrap();
        let g = Matrix::<Dimensionless, Joints, Joints>::from_si(g + SMatrix::identity() * 3.0);
        let Ok(moved) = metric.congruence(&g) else { return Ok(()); };
        let x_new = Vector::<AngularVelocity, Joints>::from_si_array(x);
        let x_old = g * x_new;
        let a = metric.norm_squared(&x_old).si();
        let b = moved.norm_squared(&x_new).si();
        prop_assert!((a - b).abs() <= 1e-9 * a.abs().max(1e-12));
    }
}

fn penrose(
    a: &Jac,
    x: &Matrix<kinestat::Inv<Length>, Joints, Rows>,
    mu: &Metric<Mass, Rows>,
    mx: &Metric<MomentOfInertia, Joints>,
) -> Result<(), TestCaseError> {
    let axa = *a * *x * *a;
    prop_assert!(
        rel(a.as_si().as_slice(), axa.as_si().as_slice()) < 1e-7,
        "A A# A = A"
    );
    let xax = *x * *a * *x;
    prop_assert!(
        rel(x.as_si().as_slice(), xax.as_si().as_slice()) < 1e-7,
        "A# A A# = A#"
    );
    let mu_a_x = *mu.matrix() * *a * *x;
    let s = mu_a_x.as_si();
    prop_assert!(
        rel(s.as_slice(), s.transpose().as_slice()) < 1e-7,
        "(M_u A A#)ᵀ = M_u A A#"
    );
    let mx_x_a = *mx.matrix() * *x * *a;
    let s = mx_x_a.as_si();
    prop_assert!(
        rel(s.as_slice(), s.transpose().as_slice()) < 1e-7,
        "(M_x A# A)ᵀ = M_x A# A"
    );
    Ok(())
}

// One law over many more cases: the failures it guards against were 1 in 1 200.
proptest! {
    #![proptest_config(ProptestConfig::with_cases(20_000))]

    /// The same law where it is hard: rank-deficient 3 × 3 matrices (a row a combination of
    /// the others, or a multiple of one) whose entries span 1e±10, with `D`, `E` powers of two
    /// from 2⁻⁶⁰ to 2⁶⁰ of either sign, so that `D A E` is exact and only the inverse can break
    /// the law. Such spreads make 2 × 2 minors that the round-off test must settle the same way
    /// in every unit; it did not for 50 of 60 000 of these before it started its balance from
    /// one that moves with the units (and 20 000 cases here find that often).
    #[test]
    fn unit_consistent_inverse_scaling_law_on_rank_deficient_spread_matrices(
        mantissas in proptest::array::uniform6(-0.5f64..0.5),
        exponents in proptest::array::uniform6(-4.0f64..4.0),
        combination in (-0.5f64..0.5, -0.5f64..0.5, -3.0f64..3.0, 0usize..3),
        spread in proptest::array::uniform6(-6.0f64..6.0),
        transpose in proptest::bool::ANY,
        powers in proptest::array::uniform6(-60i32..=60),
        signs in proptest::array::uniform6(proptest::bool::ANY)
    ) {
        let (alpha, beta, beta_exponent, kind) = combination;
        let mut a = nalgebra::Matrix3::<f64>::zeros();
        for k in 0..6 {
            a[(k / 3, k % 3)] = mantissas[k] * 10f64.powf(exponents[k]);
        }
        // Kind 0: α r₀ + β r₁; kind 1: α r₀; kind 2: the second row a multiple of the first
        // and the third any (rank 2 with a rank-1 block).
        for j in 0..3 {
            a[(2, j)] = match kind {
                0 => alpha * a[(0, j)] + beta * 10f64.powf(beta_exponent) * a[(1, j)],
                1 => alpha * a[(0, j)],
                _ => a[(2, j)] + mantissas[j] * 10f64.powf(exponents[5 - j]),
            };
            if kind == 2 {
                a[(1, j)] = 0.37 * a[(0, j)];
            }
        }
        let row = nalgebra::Matrix3::from_diagonal(&nalgebra::Vector3::new(
            10f64.powf(spread[0]), 10f64.powf(spread[1]), 10f64.powf(spread[2])));
        let column = nalgebra::Matrix3::from_diagonal(&nalgebra::Vector3::new(
            10f64.powf(spread[3]), 10f64.powf(spread[4]), 10f64.powf(spread[5])));
        let mut a = row * a * column;
        if transpose {
            a = a.transpose();
        }
        let factor = |k: usize| if signs[k] { -1.0 } else { 1.0 } * 2f64.powi(powers[k]);
        let dd = nalgebra::Matrix3::from_diagonal(&nalgebra::Vector3::new(factor(0), factor(1), factor(2)));
        let ee = nalgebra::Matrix3::from_diagonal(&nalgebra::Vector3::new(factor(3), factor(4), factor(5)));
        type Uniform3 = Matrix<Length, kinestat::UniformShape<3>, kinestat::UniformShape<3>>;
        let uc = |m: nalgebra::Matrix3<f64>| Uniform3::from_si(m).unit_consistent_inverse().map(|x| *x.as_si());
        let (scaled, reference) = (uc(dd * a * ee), uc(a));
        prop_assert_eq!(scaled.is_ok(), reference.is_ok());
        if let (Ok(scaled), Ok(reference)) = (scaled, reference) {
            let expected = ee.try_inverse().unwrap() * reference * dd.try_inverse().unwrap();
            for i in 0..3 {
                for j in 0..3 {
                    // Against the smaller of the row's and the column's largest entry.
                    let size = (0..3).map(|k| expected[(i, k)].abs()).fold(0.0, f64::max)
                        .min((0..3).map(|k| expected[(k, j)].abs()).fold(0.0, f64::max));
                    let error = (scaled[(i, j)] - expected[(i, j)]).abs();
                    prop_assert!(error <= 1e-8 * size, "({}, {}): {} vs {}", i, j, scaled, expected);
                }
            }
        }
    }
}
