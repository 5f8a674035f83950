// A twist of one arm's base and a wrench on another's: no power before a change of frame.
use kinestat::catalogue::{Panda, Ur5};
use kinestat::robot::Base;
use kinestat::screw::{Twist, Wrench};

fn main() {
    let v = Twist::<Base<Panda>>::zeros();
    let w = Wrench::<Base<Ur5>>::zeros();
    let _ = v.pair(&w);
}
