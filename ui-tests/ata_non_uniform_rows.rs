// JᵀJ of a twist Jacobian adds (m/s)² to (rad/s)² (Theorem 5).
use kinestat::dimension::{Dimensionless, InverseLength, Length};
use kinestat::{shape, Matrix};

type Planar = shape![Dimensionless, InverseLength];
type Rp = shape![Dimensionless, Length];

fn main() {
    let j = Matrix::<Length, Planar, Rp>::from_si_rows([[0.5, 1.0], [1.0, 0.0]]);
    let _ = j.transpose_mul_self();
}
