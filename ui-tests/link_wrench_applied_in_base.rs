// A contact wrench measured in link 7's frame (a wrist force sensor) applied as an external
// wrench without moving it to the base frame by `A = G⁻ᵀ` (eq. 1.16).
use kinestat::catalogue::Panda;
use kinestat::dynamics::LinkWrenches;
use kinestat::robot::Link;
use kinestat::screw::Wrench;

fn main() {
    let sensed = Wrench::<Link<Panda, 7>>::zeros();
    let mut external: LinkWrenches<Panda> = [Wrench::zeros(); 7];
    external[6] = sensed;
}
