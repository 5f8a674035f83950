// Frame 2 of the SCARA is not frame 2 of the RRRP-2, though both arms have the joints R-R-R-P.
use kinestat::catalogue::{Rrrp2, Scara};
use kinestat::robot::Link;
use kinestat::screw::Twist;

fn main() {
    let _ = Twist::<Link<Scara, 2>>::zeros() + Twist::<Link<Rrrp2, 2>>::zeros();
}
