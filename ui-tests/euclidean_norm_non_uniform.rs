// |q̇| of an R-P arm adds rad²/s² to m²/s² (eq. 3.19).
use kinestat::units::{m, rad, s};
use kinestat::Coordinates;

fn main() {
    let rates = Coordinates::from_components((1.0 * rad / s, 0.5 * m / s));
    let _ = rates.norm();
}
