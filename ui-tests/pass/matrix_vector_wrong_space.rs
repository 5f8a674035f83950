// J q̇ with the right joint rates is a twist.
use kinestat::dimension::{Dimensionless, InverseLength, Length};
use kinestat::units::{m, rad, s};
use kinestat::{shape, Matrix, Coordinates};

type Planar = shape![Dimensionless, InverseLength];
type Rp = shape![Dimensionless, Length];

fn main() {
    let j = Matrix::<Length, Planar, Rp>::from_si_rows([[0.5, 1.0], [1.0, 0.0]]);
    let rates = Coordinates::from_components((1.0 * rad / s, 1.0 * m / s));
    let twist = j * rates;
    assert!((twist.get::<0>().value_in(m / s) - 1.5).abs() < 1e-12);
    assert!((twist.get::<1>().value_in(rad / s) - 1.0).abs() < 1e-12);
}
