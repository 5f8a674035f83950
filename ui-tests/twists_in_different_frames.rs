// A twist in frame 2 is not added to one in frame 0 without a change of frame.
use kinestat::catalogue::Scara;
use kinestat::robot::{Base, Link};
use kinestat::screw::Twist;

fn main() {
    let _ = Twist::<Base<Scara>>::zeros() + Twist::<Link<Scara, 2>>::zeros();
}
