// Move the metric by congruence (eq. 1.84) and measure in the other space.
use kinestat::dimension::{Dimensionless, InverseLength, Length, Mass};
use kinestat::units::{m, rad, s};
use kinestat::{shape, Matrix, Metric, Coordinates};

type Planar = shape![Dimensionless, InverseLength];
type Rp = shape![Dimensionless, Length];

fn main() {
    let mv = Metric::<Mass, Planar>::from_diagonal_si([1.0, 0.1]).unwrap();
    let j = Matrix::<Length, Planar, Rp>::from_si_rows([[0.5, 1.0], [1.0, 0.0]]);
    let mq = mv.congruence(&j).unwrap(); // Jᵀ M_v J on joint rates
    let rates = Coordinates::from_components((1.0 * rad / s, 0.5 * m / s));
    let twist = j * rates;
    let a = mq.norm_squared(&rates).si();
    let b = mv.norm_squared(&twist).si();
    assert!((a - b).abs() < 1e-12);
}
