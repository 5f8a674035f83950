// The square root of an area is a length.
use kinestat::units::m;

fn main() {
    let side = ((2.0 * m) * (8.0 * m)).sqrt();
    assert_eq!(side.value_in(m), 4.0);
}
