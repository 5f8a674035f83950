// Jᵀ M_v J is consistent for any units (the joint-space image of a twist metric); AᵀA is
// consistent when the rows are uniform.
use kinestat::dimension::{Dimensionless, InverseLength, Length, Mass};
use kinestat::{shape, Matrix, Metric, UniformShape};

type Planar = shape![Dimensionless, InverseLength];
type Rp = shape![Dimensionless, Length];

fn main() {
    let j = Matrix::<Length, Planar, Rp>::from_si_rows([[0.5, 1.0], [1.0, 0.0]]);
    let mv = Metric::<Mass, Planar>::from_diagonal_si([1.0, 0.1]).unwrap();
    let jt_m_j = j.transpose() * *mv.matrix() * j;
    let _ = Metric::new(jt_m_j).unwrap();
    let a = Matrix::<Length, UniformShape<2>, Rp>::from_si_rows([[0.5, 1.0], [1.0, 0.0]]);
    let _ = a.transpose_mul_self().cholesky().unwrap();
}
