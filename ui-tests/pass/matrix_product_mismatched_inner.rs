// J J# is the twist filter P_v (eq. 6.10): inner units agree.
use kinestat::dimension::{Dimensionless, InverseLength, Length, Mass, MomentOfInertia};
use kinestat::{shape, Matrix, Metric};

type Planar = shape![Dimensionless, InverseLength];
type Rp = shape![Dimensionless, Length];

fn main() {
    let j = Matrix::<Length, Planar, Rp>::from_si_rows([[0.5, 1.0], [1.0, 0.0]]);
    let mv = Metric::<Mass, Planar>::from_diagonal_si([1.0, 0.1]).unwrap();
    let mq = Metric::<MomentOfInertia, Rp>::from_diagonal_si([1.0, 1.0]).unwrap();
    let j_sharp = j.weighted_inverse(&mv, &mq).unwrap();
    let p_v: Matrix<Dimensionless, Planar, Planar> = j * j_sharp;
    assert!((p_v.trace().value() - 2.0).abs() < 1e-12);
}
