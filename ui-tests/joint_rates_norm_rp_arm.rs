// |q̇| of an R-P arm (eq. 3.19).
use kinestat::joint::{Prismatic, Revolute};
use kinestat::robot::JointRates;
use kinestat::units::{m, rad, s};

kinestat::robot!(Rp: (Revolute, Prismatic));

fn main() {
    let q_dot: JointRates<Rp> = kinestat::Coordinates::from_components((1.0 * rad / s, 0.1 * m / s)).tagged();
    let _ = q_dot.norm();
}
