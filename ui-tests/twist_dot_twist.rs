// The Euclidean dot product of two twists is not physically consistent.
use kinestat::catalogue::Ur5;
use kinestat::robot::Base;
use kinestat::screw::Twist;

fn main() {
    let (a, b) = (Twist::<Base<Ur5>>::zeros(), Twist::<Base<Ur5>>::zeros());
    let _ = a.dot(&b);
}
