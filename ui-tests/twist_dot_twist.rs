// The Euclidean dot product of two twists is not physically consistent.
use kinestat::robot::Base;
use kinestat::screw::Twist;

fn main() {
    let (a, b) = (Twist::<Base>::zeros(), Twist::<Base>::zeros());
    let _ = a.dot(&b);
}
