// A squarable matrix (R = C) has eigenvalues of its own scale, whatever its shape
// (Theorem 3); a symmetric one of uniform units also has orthonormal eigenvectors.
use kinestat::dimension::{AngularVelocity, Dimensionless, Length};
use kinestat::units::{m, mm, UnitSystem};
use kinestat::{shape, Matrix, UniformShape};

type Rp = shape![Dimensionless, Length];

fn main() {
    // entries 1/s, m/s, 1/(m·s), 1/s: the eigenvalues 1/s and 3/s in any units.
    let a = Matrix::<AngularVelocity, Rp, Rp>::from_si_rows([[2.0, 1.0], [1.0, 2.0]]);
    let mm_units = UnitSystem::si().with_length(mm);
    let a_mm = Matrix::<AngularVelocity, Rp, Rp>::from_si(a.numbers_in(&mm_units));
    for matrix in [a, a_mm] {
        let mut values: Vec<f64> = matrix.eigenvalues().unwrap().iter().map(|l| l.re.si()).collect();
        values.sort_by(f64::total_cmp);
        assert!((values[0] - 1.0).abs() < 1e-9 && (values[1] - 3.0).abs() < 1e-9);
        assert!((matrix.trace().si() - 4.0).abs() < 1e-9);
    }
    let _ = m;
    // Uniform units: symmetric eigen-decomposition.
    let u = Matrix::<AngularVelocity, UniformShape<2>, UniformShape<2>>::from_si_rows([[2.0, 1.0], [1.0, 2.0]]);
    let eig = u.symmetric_eigen().unwrap();
    let mut values = eig.values.to_si_array();
    values.sort_by(f64::total_cmp);
    assert!((values[0] - 1.0).abs() < 1e-12 && (values[1] - 3.0).abs() < 1e-12);
}
