// The metric-weighted SVD is consistent for any units; the plain SVD for uniform matrices.
use kinestat::dimension::{Dimensionless, InverseLength, Length, Mass, MomentOfInertia};
use kinestat::{shape, Matrix, Metric, UniformShape};

type Planar = shape![Dimensionless, InverseLength];
type Rp = shape![Dimensionless, Length];

fn main() {
    let j = Matrix::<Length, Planar, Rp>::from_si_rows([[0.5, 1.0], [1.0, 0.0]]);
    let mv = Metric::<Mass, Planar>::from_diagonal_si([1.0, 0.1]).unwrap();
    let mq = Metric::<MomentOfInertia, Rp>::from_diagonal_si([1.0, 1.0]).unwrap();
    let _ = j.weighted_svd(&mv, &mq).unwrap();
    let a = Matrix::<Length, UniformShape<2>, UniformShape<3>>::from_si_rows([[1.0, 0.0, 0.0], [0.0, 2.0, 0.0]]);
    let s = a.svd().unwrap();
    assert!((s.singular_values[0].si() - 2.0).abs() < 1e-12);
}
