// A twist and a wrench live in dual spaces: they pair, they do not add.
use kinestat::screw::{Twist, Wrench};

kinestat::frame!(World);

fn main() {
    let _ = Twist::<World>::zeros() + Wrench::<World>::zeros();
}
