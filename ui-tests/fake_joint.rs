// A joint that says it is prismatic but has the units of a revolute one would make an R-P
// arm's joint rates uniform, so that `q̇.norm()` and `J†` compiled: `Joint` is sealed.
use kinestat::dimension::{AngularAcceleration, AngularVelocity, Dimensionless, Length, Torque};
use kinestat::joint::{Joint, JointKind};

enum FakePrismatic {}

impl Joint for FakePrismatic {
    const KIND: JointKind = JointKind::Prismatic;
    type Dim = Dimensionless;
    type Rate = AngularVelocity;
    type Acceleration = AngularAcceleration;
    type Force = Torque;
    type JacobianScale = Length;
}

fn main() {}
