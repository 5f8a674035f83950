// A joint list of the user's own could declare a revolute-prismatic arm with uniform units:
// `JointList` is sealed (joint lists are tuples of kinestat's joints).
use kinestat::dimension::{AngularAcceleration, AngularVelocity, Dimensionless, Length, Torque};
use kinestat::joint::{JointKind, JointList};
use kinestat::UniformShape;

enum RevolutePrismatic {}

impl JointList for RevolutePrismatic {
    type Scale = Dimensionless;
    type Rate = AngularVelocity;
    type Acceleration = AngularAcceleration;
    type Force = Torque;
    type JacobianScale = Length;
    type Shape = UniformShape<2>;
    const KINDS: &'static [JointKind] = &[JointKind::Revolute, JointKind::Prismatic];
}

fn main() {}
