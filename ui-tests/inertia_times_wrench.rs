// `I V` is a momentum for a twist `V`; an inertia does not act on wrenches.
use kinestat::inertia::RigidBody;
use kinestat::screw::Wrench;
use kinestat::units::{kg, m};

kinestat::frame!(Body);

fn main() {
    let body = RigidBody::new(2.0 * kg, [0.0 * m; 3], [0.1 * kg * m * m; 3]);
    let _ = body.spatial_inertia::<Body>() * Wrench::<Body>::zeros();
}
