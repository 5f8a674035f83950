// A Jacobian of an R-P arm cannot act on the joint rates of a P-R arm.
use kinestat::dimension::{Dimensionless, InverseLength, Length};
use kinestat::units::{m, rad, s};
use kinestat::{shape, Matrix, Coordinates};

type Planar = shape![Dimensionless, InverseLength];
type Rp = shape![Dimensionless, Length];

fn main() {
    let j = Matrix::<Length, Planar, Rp>::from_si_rows([[0.5, 1.0], [1.0, 0.0]]);
    let pr_rates = Coordinates::from_components((1.0 * m / s, 1.0 * rad / s));
    let _ = j * pr_rates;
}
