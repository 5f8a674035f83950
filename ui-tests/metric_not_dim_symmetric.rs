// A metric must be dimensionally symmetric: R = C*.
use kinestat::dimension::{Dimensionless, Length, Mass};
use kinestat::{shape, Matrix, Metric};

type Rp = shape![Dimensionless, Length];

fn main() {
    let a = Matrix::<Mass, Rp, Rp>::from_si_rows([[2.0, 0.0], [0.0, 2.0]]);
    let _ = Metric::new(a);
}
