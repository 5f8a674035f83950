// JᵀJ of a twist Jacobian adds (m/s)² to (rad/s)² (Theorem 5).
use kinestat::catalogue::{self, Puma560};
use kinestat::robot::JointPositions;

fn main() {
    let j = catalogue::puma560().jacobian::<0>(&JointPositions::<Puma560>::zeros()).unwrap();
    let _ = j.transpose_mul_self();
}
