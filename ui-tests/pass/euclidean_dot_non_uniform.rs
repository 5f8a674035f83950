// Pair with the dual space instead (power), or use a metric's inner product.
use kinestat::dimension::{Dimensionless, InverseLength, Mass};
use kinestat::units::{m, rad, s, N, W};
use kinestat::{shape, Metric, Coordinates};

type Planar = shape![Dimensionless, InverseLength];

fn main() {
    let a = Coordinates::from_components((1.0 * m / s, 1.0 * rad / s));
    let w = Coordinates::from_components((2.0 * N, 3.0 * N * m));
    assert!((a.pair(&w).value_in(W) - 5.0).abs() < 1e-12);
    let mv = Metric::<Mass, Planar>::from_diagonal_si([1.0, 0.25]).unwrap();
    let b = Coordinates::from_components((2.0 * m / s, 2.0 * rad / s));
    let _energy = mv.inner(&a, &b);
}
