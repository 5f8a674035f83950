// A spatial inertia maps twists to momenta; as a metric it measures twists (twice the kinetic
// energy). Measuring a wrench with it has no meaning: kg times N² is nothing.
use kinestat::inertia::RigidBody;
use kinestat::screw::Wrench;
use kinestat::units::{kg, m};

kinestat::frame!(Body);

fn main() {
    let body = RigidBody::new(2.0 * kg, [0.0 * m; 3], [0.1 * kg * m * m; 3]);
    let metric = body.spatial_inertia::<Body>().metric().unwrap();
    let _ = metric.norm_squared(&Wrench::<Body>::zeros());
}
