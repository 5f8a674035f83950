// Comparing a torque with a force is meaningless.
use kinestat::units::{m, N};

fn main() {
    let _ = 1.0 * N * m < 2.0 * N;
}
