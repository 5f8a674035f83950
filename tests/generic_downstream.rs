//! Generic code as a downstream user writes it: one function for any units spaces, with the
//! short set of bounds the README lists (`Dimension` for scales, `Shape` for shapes).

use kinestat::dimension::{
    AngularAcceleration, AngularVelocity, Conductance, Dimensionless, Mass, MomentOfInertia,
    Resistance,
};
use kinestat::units::{m, mA, s, A, V};
use kinestat::Dimension;
use kinestat::{shape, Inv, LinalgError, Matrix, Metric, Prod, Shape, UniformShape, Vector};

/// `x = A# u`, the least-`M_u`-squares, least-`M_x`-norm solution of `u = A x`, for any
/// units spaces.
fn weighted_solve<K, S, R, C, Ku, Kx>(
    a: &Matrix<K, R, C>,
    u: &Vector<S, R>,
    mu: &Metric<Ku, R>,
    mx: &Metric<Kx, C>,
) -> Result<Vector<Prod<Inv<K>, S>, C>, LinalgError>
where
    K: Dimension,
    S: Dimension,
    R: Shape,
    C: Shape,
    Ku: Dimension,
    Kx: Dimension,
{
    Ok(a.weighted_inverse(mu, mx)? * *u)
}

/// The residual `|u − A x|²_M` of a candidate solution, for any units spaces.
fn residual<K, S, R, C, Ku>(
    a: &Matrix<K, R, C>,
    x: &Vector<S, C>,
    u: &Vector<Prod<K, S>, R>,
    mu: &Metric<Ku, R>,
) -> f64
where
    K: Dimension,
    S: Dimension,
    R: Shape,
    C: Shape,
    Ku: Dimension,
{
    mu.norm_squared(&(*u - *a * *x)).si()
}

#[test]
fn generic_solve_for_the_polynomial_fit() {
    type Coefficients = shape![Dimensionless, AngularVelocity, AngularAcceleration];
    let f = Matrix::<Dimensionless, UniformShape<3>, Coefficients>::from_si_rows([
        [1.0, 0.0, 0.0],
        [1.0, 1.0, 1.0],
        [1.0, 2.0, 4.0],
    ]);
    let y = Vector::from_components((3.0 * m, 4.0 * m, 5.0 * m));
    let mu = Metric::<Dimensionless, UniformShape<3>>::identity();
    let mx = Metric::<Mass, Coefficients>::from_diagonal_si([1.0, 1.0, 1.0]).unwrap();
    let x = weighted_solve(&f, &y, &mu, &mx).unwrap();
    assert!((x.get::<1>().value_in(m / s) - 1.0).abs() < 1e-12);
    assert!(residual(&f, &x, &y, &mu) < 1e-24);
}

#[test]
fn generic_solve_for_the_two_port() {
    type Inputs = shape![Dimensionless, Resistance];
    type Outputs = shape![Dimensionless, Conductance];
    let h = Matrix::<Resistance, Outputs, Inputs>::from_si_rows([[1e3, 2.5e-4], [50.0, 25e-6]]);
    let u = Vector::from_components((11.25e-3 * V, 0.625e-3 * A));
    let mu = Metric::<Resistance, Outputs>::from_diagonal_si([1.0, 1e6]).unwrap();
    let mx = Metric::<MomentOfInertia, Inputs>::from_diagonal_si([1.0, 1.0]).unwrap();
    let x = weighted_solve(&h, &u, &mu, &mx).unwrap();
    assert!((x.get::<0>().value_in(mA) - 0.01).abs() < 1e-12);
    assert!((x.get::<1>().value_in(V) - 5.0).abs() < 1e-9);
}
