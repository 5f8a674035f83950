// The metric norm |q̇|²_M is consistent for any units (eq. 1.83).
use kinestat::dimension::{Dimensionless, Length, MomentOfInertia};
use kinestat::units::{m, rad, s, J};
use kinestat::{shape, Metric, Coordinates};

type Rp = shape![Dimensionless, Length];

fn main() {
    let rates = Coordinates::from_components((1.0 * rad / s, 0.5 * m / s));
    // kg·m² for the revolute joint, kg for the prismatic one.
    let m_q = Metric::<MomentOfInertia, Rp>::from_diagonal_si([2.0, 4.0]).unwrap();
    let energy = m_q.norm_squared(&rates);
    assert!((energy.value_in(J) - 3.0).abs() < 1e-12);
    // An all-revolute arm has a Euclidean norm.
    let rr = Coordinates::from_components((3.0 * rad / s, 4.0 * rad / s));
    assert!((rr.norm().value_in(rad / s) - 5.0).abs() < 1e-12);
}
