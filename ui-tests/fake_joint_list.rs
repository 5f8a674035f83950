// A joint list of the user's own could declare a revolute-prismatic arm with uniform units:
// `JointList` is sealed (joint lists are tuples of kinestat's joints).
use kinestat::dimension::{AngularAcceleration, AngularMomentum, AngularVelocity, Dimensionless};
use kinestat::dimension::{InverseLength, Length, MomentOfInertia, Torque};
use kinestat::joint::{JointKind, JointList};
use kinestat::UniformShape;

enum RevolutePrismatic {}

impl JointList for RevolutePrismatic {
    type Scale = Dimensionless;
    type Rate = AngularVelocity;
    type Acceleration = AngularAcceleration;
    type Force = Torque;
    type Inertia = MomentOfInertia;
    type Momentum = AngularMomentum;
    type Stiffness = Torque;
    type Damping = AngularMomentum;
    type JacobianScale = Length;
    type InverseJacobianScale = InverseLength;
    type Shape = UniformShape<2>;
    const KINDS: &'static [JointKind] = &[JointKind::Revolute, JointKind::Prismatic];
}

fn main() {}
