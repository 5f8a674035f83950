// A twist metric measures twists, not joint rates.
use kinestat::dimension::{Dimensionless, InverseLength, Mass};
use kinestat::units::{m, rad, s};
use kinestat::{shape, Metric, Coordinates};

type Planar = shape![Dimensionless, InverseLength];

fn main() {
    let mv = Metric::<Mass, Planar>::from_diagonal_si([1.0, 0.1]).unwrap();
    let rates = Coordinates::from_components((1.0 * rad / s, 0.5 * m / s));
    let _ = mv.norm_squared(&rates);
}
