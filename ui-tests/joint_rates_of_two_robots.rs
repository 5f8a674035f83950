// Two robots with equal joint lists have two joint spaces.
use kinestat::catalogue::{Rrrp2, Scara};
use kinestat::robot::JointRates;

fn main() {
    let _ = JointRates::<Scara>::zeros() + JointRates::<Rrrp2>::zeros();
}
