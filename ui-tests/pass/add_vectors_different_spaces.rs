// Vectors of the same units space add, whatever units they were written in.
use kinestat::units::{deg, m, mm, rad, s};
use kinestat::Coordinates;

fn main() {
    let a = Coordinates::from_components((1.0 * rad / s, 1.0 * m / s));
    let b = Coordinates::from_components((90.0 * deg / s, 500.0 * mm / s));
    let c = a + b;
    assert!((c.get::<1>().value_in(m / s) - 1.5).abs() < 1e-12);
}
