// A function of the Jacobian in link frame 2 does not take the one in the base frame: the
// twists it gives are in another frame (the two are related by a twist transformation G,
// eq. 1.4: J₂ = G J₀).
use kinestat::catalogue::{self, Rrrp2};
use kinestat::chain::Jacobian;
use kinestat::robot::{JointPositions, Link};
use kinestat::units::m;

fn first_column_speed(j: &Jacobian<Rrrp2, Link<Rrrp2, 2>>) -> f64 {
    j.get_si(0, 0).unwrap_or(0.0)
}

fn main() {
    let arm = catalogue::rrrp2(0.7 * m, 0.45 * m).unwrap();
    let j0 = arm.jacobian::<0>(&JointPositions::<Rrrp2>::zeros()).unwrap();
    let _ = first_column_speed(&j0);
}
