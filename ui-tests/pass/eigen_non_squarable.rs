// A squarable matrix (R = C) has eigenvalues of its own scale, whatever its shape.
use kinestat::dimension::{AngularVelocity, Dimensionless, Length};
use kinestat::{shape, Matrix};

type Rp = shape![Dimensionless, Length];

fn main() {
    // entries 1/s, m/s, 1/(m·s), 1/s
    let a = Matrix::<AngularVelocity, Rp, Rp>::from_si_rows([[2.0, 1.0], [1.0, 2.0]]);
    let eig = a.symmetric_eigen().unwrap();
    let mut values = eig.values.to_si_array();
    values.sort_by(f64::total_cmp);
    assert!((values[0] - 1.0).abs() < 1e-12 && (values[1] - 3.0).abs() < 1e-12);
    assert!((a.trace().si() - 4.0).abs() < 1e-12);
    let _ = a.eigenvalues().unwrap();
}
