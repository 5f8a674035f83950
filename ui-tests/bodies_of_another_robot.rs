// A PUMA 560's link bodies on a UR5: both arms have six revolute joints, but the bodies are
// given in the PUMA's link frames.
use kinestat::catalogue;
use kinestat::dynamics::{Dynamics, Gravity};

fn main() {
    let _ = Dynamics::new(catalogue::ur5(), &catalogue::puma560_bodies(), Gravity::standard());
}
