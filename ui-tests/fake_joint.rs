// A joint that says it is prismatic but has the units of a revolute one would make an R-P
// arm's joint rates uniform, so that `q̇.norm()` and `J†` compiled: `Joint` is sealed.
use kinestat::dimension::{AngularAcceleration, AngularMomentum, AngularVelocity, Dimensionless};
use kinestat::dimension::{InverseLength, Length, MomentOfInertia, Torque};
use kinestat::joint::{Joint, JointKind};

enum FakePrismatic {}

impl Joint for FakePrismatic {
    const KIND: JointKind = JointKind::Prismatic;
    type Dim = Dimensionless;
    type Rate = AngularVelocity;
    type Acceleration = AngularAcceleration;
    type Force = Torque;
    type Inertia = MomentOfInertia;
    type Momentum = AngularMomentum;
    type Stiffness = Torque;
    type Damping = AngularMomentum;
    type JacobianScale = Length;
    type InverseJacobianScale = InverseLength;
}

fn main() {}
