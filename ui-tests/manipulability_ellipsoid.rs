// The eigenvectors of J Jᵀ (the manipulability ellipsoid, ch. 5): even for an all-revolute
// arm, J Jᵀ maps wrench units to twist units, so it is not squarable (Theorem 3).
use kinestat::catalogue::{self, Puma560};
use kinestat::robot::JointPositions;

fn main() {
    let j = catalogue::puma560().jacobian::<0>(&JointPositions::<Puma560>::zeros()).unwrap();
    let _ = j.mul_self_transpose().symmetric_eigen();
}
