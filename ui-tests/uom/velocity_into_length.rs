// A velocity does not convert into a uom length: the dimensions must match.
use kinestat::interop_uom::uom::si::f64::Length;
use kinestat::units::{m, s};

fn main() {
    let _: Length = (1.5 * m / s).to_uom();
}
