// Cholesky needs R = C*; a squarable non-uniform matrix is not dimensionally symmetric.
use kinestat::dimension::{Dimensionless, Length, Mass};
use kinestat::{shape, Matrix};

type Rp = shape![Dimensionless, Length];

fn main() {
    let a = Matrix::<Mass, Rp, Rp>::from_si_rows([[2.0, 0.0], [0.0, 2.0]]);
    let _ = a.cholesky();
}
