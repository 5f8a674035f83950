// Generic code is checked too: a quantity of any dimension `D` cannot be added to a length.
use kinestat::dimension::Length;
use kinestat::{Dimension, Quantity};

fn offset<D: Dimension>(x: Quantity<D>, d: Quantity<Length>) -> Quantity<D> {
    x + d
}

fn main() {
    let _ = offset(kinestat::units::m, kinestat::units::m);
}
