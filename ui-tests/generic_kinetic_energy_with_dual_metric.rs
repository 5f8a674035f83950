// The kinetic energy of any robot measured with `M⁻¹`, the metric of joint forces, instead
// of `M`: joint rates are not in its space.
use kinestat::dimension::{Energy, Quantity};
use kinestat::inertia::JointInertia;
use kinestat::robot::{JointRates, Robot};

fn kinetic_energy<R: Robot>(
    inertia: &JointInertia<R>,
    q_dot: &JointRates<R>,
) -> Quantity<Energy> {
    inertia.inverse().norm_squared(q_dot) * 0.5
}

fn main() {}
