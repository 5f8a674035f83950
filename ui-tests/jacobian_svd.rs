// A twist Jacobian is noncommensurate: it has no physically consistent SVD (Theorem 4).
use kinestat::catalogue;
use kinestat::joint::{JointPositions, R6};

fn main() {
    let j = catalogue::puma560().jacobian::<0>(&JointPositions::<R6>::zeros()).unwrap();
    let _ = j.svd();
}
