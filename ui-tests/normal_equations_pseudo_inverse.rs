// (JᵀJ)⁻¹Jᵀ: Jᵀ maps wrenches, J produces twists; Jᵀ cannot take J's output.
use kinestat::catalogue::{self, Puma560};
use kinestat::robot::JointPositions;

fn main() {
    let j = catalogue::puma560().jacobian::<0>(&JointPositions::<Puma560>::zeros()).unwrap();
    let _ = (j.transpose() * j).try_inverse().unwrap() * j.transpose();
}
