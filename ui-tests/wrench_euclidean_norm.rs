// |W| of a wrench adds N² to (N·m)².
use kinestat::robot::Base;
use kinestat::screw::Wrench;

fn main() {
    let w = Wrench::<Base>::zeros();
    let _ = w.norm();
}
