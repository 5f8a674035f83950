// With a unit imported bare, its name is a constant pattern: `let m = …` does not bind a
// new name but tries to match the metre. The examples and the README import the module
// (`use kinestat::units as u;`, `0.4 * u::m`) so that this cannot happen.
use kinestat::catalogue::{self, Panda};
use kinestat::dynamics::{Dynamics, Gravity};
use kinestat::robot::JointPositions;
use kinestat::units::m;

fn main() {
    let dynamics = Dynamics::new(catalogue::panda(), &catalogue::panda_bodies(), Gravity::standard()).unwrap();
    let q = JointPositions::<Panda>::zeros();
    let m = dynamics.joint_inertia(&q).unwrap();
    let _ = (0.5 * m, m);
}
