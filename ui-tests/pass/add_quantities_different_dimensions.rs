// Lengths add; a velocity times a time is a length.
use kinestat::units::{m, s};

fn main() {
    let d = 1.0 * m + (2.0 * m / s) * (3.0 * s);
    assert_eq!(d.value_in(m), 7.0);
}
