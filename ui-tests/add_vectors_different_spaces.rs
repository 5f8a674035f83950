// Joint rates of an R-P arm (rad/s, m/s) and of a P-R arm (m/s, rad/s) are different spaces.
use kinestat::units::{m, rad, s};
use kinestat::Coordinates;

fn main() {
    let rp = Coordinates::from_components((1.0 * rad / s, 1.0 * m / s));
    let pr = Coordinates::from_components((1.0 * m / s, 1.0 * rad / s));
    let _ = rp + pr;
}
