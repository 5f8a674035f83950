// |W| of a wrench adds N² to (N·m)².
use kinestat::catalogue::Ur5;
use kinestat::robot::Base;
use kinestat::screw::Wrench;

fn main() {
    let w = Wrench::<Base<Ur5>>::zeros();
    let _ = w.norm();
}
