// A length plus a time has no physical meaning.
use kinestat::units::{m, s};

fn main() {
    let _ = 1.0 * m + 2.0 * s;
}
