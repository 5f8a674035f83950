// A dimensionally symmetric matrix (R = C*) factors.
use kinestat::dimension::{Dimensionless, Length, Mass};
use kinestat::{shape, Dual, Matrix};

type Rp = shape![Dimensionless, Length];

fn main() {
    let a = Matrix::<Mass, Dual<Rp>, Rp>::from_si_rows([[2.0, 1.0], [1.0, 2.0]]);
    let c = a.cholesky().unwrap();
    assert!((c.determinant().unwrap().si() - 3.0).abs() < 1e-12);
}
