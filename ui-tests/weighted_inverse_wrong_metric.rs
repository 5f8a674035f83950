// J# needs a metric on the joint space, not a second twist metric.
use kinestat::dimension::{Dimensionless, InverseLength, Length, Mass};
use kinestat::{shape, Matrix, Metric};

type Planar = shape![Dimensionless, InverseLength];
type Rp = shape![Dimensionless, Length];

fn main() {
    let j = Matrix::<Length, Planar, Rp>::from_si_rows([[0.5, 1.0], [1.0, 0.0]]);
    let mv = Metric::<Mass, Planar>::from_diagonal_si([1.0, 0.1]).unwrap();
    let _ = j.weighted_inverse(&mv, &mv);
}
