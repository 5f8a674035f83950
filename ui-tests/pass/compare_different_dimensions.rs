// Quantities of one dimension compare, in any units.
use kinestat::units::{lbf, N};

fn main() {
    assert!(1.0 * lbf > 4.0 * N);
    assert_eq!((3.0 * N).max(1.0 * lbf), 1.0 * lbf);
}
