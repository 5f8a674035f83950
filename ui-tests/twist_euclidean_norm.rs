// |V| of a twist adds (m/s)² to (rad/s)²: it changes with the length unit (ch. 3).
use kinestat::catalogue::Ur5;
use kinestat::robot::Base;
use kinestat::screw::Twist;

fn main() {
    let v = Twist::<Base<Ur5>>::zeros();
    let _ = v.norm();
}
