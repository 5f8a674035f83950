// The consistent replacement of `unit_constant_as_binding`: the units module imported under a
// short name, so `m` is free for the inertia matrix.
use kinestat::catalogue::{self, Panda};
use kinestat::dynamics::{Dynamics, Gravity};
use kinestat::robot::JointPositions;
use kinestat::units as u;

fn main() {
    let dynamics = Dynamics::new(catalogue::panda(), &catalogue::panda_bodies(), Gravity::standard()).unwrap();
    let q = JointPositions::<Panda>::zeros();
    let m = dynamics.joint_inertia(&q).unwrap();
    let s = |x: f64| x * u::s;
    assert!(m.matrix().get_si(0, 0).unwrap() > 0.0 && s(2.0).value_in(u::ms) == 2000.0);
}
