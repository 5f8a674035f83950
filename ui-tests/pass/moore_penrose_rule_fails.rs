// The weighted generalized inverse is always consistent; A† where its rule holds.
use kinestat::dimension::{Dimensionless, InverseLength, Length, Mass, MomentOfInertia};
use kinestat::{shape, Matrix, Metric, UniformShape};

type Planar = shape![Dimensionless, InverseLength];
type Rp = shape![Dimensionless, Length];

fn main() {
    let j = Matrix::<Length, Planar, Rp>::from_si_rows([[0.5, 1.0], [1.0, 0.0]]);
    let mv = Metric::<Mass, Planar>::from_diagonal_si([1.0, 0.1]).unwrap();
    let mq = Metric::<MomentOfInertia, Rp>::from_diagonal_si([1.0, 1.0]).unwrap();
    let _ = j.weighted_inverse(&mv, &mq).unwrap();
    let _ = j.weighted_right_inverse(&mq).unwrap();
    let _ = j.unit_consistent_inverse().unwrap();
    // An all-revolute planar arm: uniform columns, so A† = Aᵀ(AAᵀ)⁻¹ type-checks.
    let rr = Matrix::<Length, Planar, UniformShape<3>>::from_si_rows([[0.5, 1.0, 0.2], [1.0, 1.0, 1.0]]);
    let _ = rr.pseudo_inverse_right().unwrap();
}
