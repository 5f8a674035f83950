// The Euclidean dot product of two mixed-unit vectors is not physically consistent.
use kinestat::units::{m, rad, s};
use kinestat::Coordinates;

fn main() {
    let a = Coordinates::from_components((1.0 * m / s, 1.0 * rad / s));
    let b = Coordinates::from_components((2.0 * m / s, 2.0 * rad / s));
    let _ = a.dot(&b);
}
