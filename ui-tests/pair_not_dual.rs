// A twist pairs with a wrench, not with another twist.
use kinestat::units::{m, rad, s};
use kinestat::Coordinates;

fn main() {
    let a = Coordinates::from_components((1.0 * m / s, 1.0 * rad / s));
    let b = Coordinates::from_components((2.0 * m / s, 2.0 * rad / s));
    let _ = a.pair(&b);
}
