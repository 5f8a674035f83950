// The joint rates of a robot have no dot product with a vector of no joint space.
use kinestat::catalogue::Puma560;
use kinestat::dimension::AngularVelocity;
use kinestat::robot::JointRates;
use kinestat::{UniformShape, Vector};

fn main() {
    let rates = JointRates::<Puma560>::zeros();
    let other = Vector::<AngularVelocity, UniformShape<6>>::zeros();
    let _ = rates.dot(&other);
}
