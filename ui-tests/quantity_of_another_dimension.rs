// A speed is not a length: the annotation names one dimension, the expression has another.
use kinestat::dimension::Length;
use kinestat::units::{m, s};
use kinestat::Quantity;

fn main() {
    let _x: Quantity<Length> = 1.0 * m / s;
}
