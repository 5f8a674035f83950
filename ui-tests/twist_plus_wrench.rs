// A twist and a wrench live in dual spaces: they pair, they do not add.
use kinestat::robot::Base;
use kinestat::screw::{Twist, Wrench};

fn main() {
    let _ = Twist::<Base>::zeros() + Wrench::<Base>::zeros();
}
