// A twist Jacobian is noncommensurate: it has no physically consistent SVD (Theorem 4).
use kinestat::catalogue::{self, Puma560};
use kinestat::robot::JointPositions;

fn main() {
    let j = catalogue::puma560().jacobian::<0>(&JointPositions::<Puma560>::zeros()).unwrap();
    let _ = j.svd();
}
