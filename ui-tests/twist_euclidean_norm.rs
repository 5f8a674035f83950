// |V| of a twist adds (m/s)² to (rad/s)²: it changes with the length unit (ch. 3).
use kinestat::robot::Base;
use kinestat::screw::Twist;

fn main() {
    let v = Twist::<Base>::zeros();
    let _ = v.norm();
}
