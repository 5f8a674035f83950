// [[1, 2/m], [2 m, 1]] is symmetric in metres and [[1, 0.002], [2000, 1]] in millimetres is
// not: a squarable matrix of mixed units has consistent eigenvalues (Theorem 3), but no
// consistent symmetric eigen-decomposition.
use kinestat::dimension::{Dimensionless, Length};
use kinestat::{shape, Matrix};

type Rp = shape![Dimensionless, Length];

fn main() {
    let a = Matrix::<Dimensionless, Rp, Rp>::from_si_rows([[1.0, 2.0], [2.0, 1.0]]);
    let _ = a.symmetric_eigen();
}
