// A function of twists does not take a wrench: they are the two dual spaces of screws.
use kinestat::screw::{Twist, Wrench};

kinestat::frame!(Base);

fn speed_along_x(v: &Twist<Base>) -> f64 {
    v.as_si()[0]
}

fn main() {
    let w = Wrench::<Base>::zeros();
    let _ = speed_along_x(&w);
}
