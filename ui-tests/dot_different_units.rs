// A dot product of two speeds with a speed and an angular speed: the second vector is not in
// the first's units, so `x · y` would add m²/s² (m/s · m/s) to m/s² (m/s · rad/s).
use kinestat::units::{m, rad, s};
use kinestat::Coordinates;

fn main() {
    let speeds = Coordinates::from_components((1.0 * m / s, 2.0 * m / s));
    let mixed = Coordinates::from_components((1.0 * m / s, 2.0 * rad / s));
    let _ = speeds.dot(&mixed);
}
