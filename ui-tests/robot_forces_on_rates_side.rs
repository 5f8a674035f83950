// A hand-written robot that puts the joint forces of a revolute–prismatic arm on the rates'
// side: `q̇ · q̇`, `tr M(q)` and the eigenvalues of `M(q)` would compile.
use kinestat::joint::{Prismatic, Revolute};
use kinestat::robot::{Forces, Rates, Robot};

enum Arm {}

impl Robot for Arm {
    type Joints = (Revolute, Prismatic);
    kinestat::robot_scales!((Revolute, Prismatic));
    const NAME: &'static str = "Arm";
    type ForcesSide = Rates;
    type OtherSide = Forces;
}

fn main() {}
