// √m is not a physical dimension.
use kinestat::units::m;

fn main() {
    let _ = (2.0 * m).sqrt();
}
