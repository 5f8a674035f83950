// G from frame 0 to 1 followed by G from frame 2 to 3: the frames do not chain.
use kinestat::catalogue::Puma560;
use kinestat::frame::TwistTransform;
use kinestat::robot::{Base, Link};
use nalgebra::{Rotation3, Vector3};

fn main() {
    let g01 = TwistTransform::<Base<Puma560>, Link<Puma560, 1>>::new(Rotation3::identity(), Vector3::zeros());
    let g23 = TwistTransform::<Link<Puma560, 2>, Link<Puma560, 3>>::new(Rotation3::identity(), Vector3::zeros());
    let _ = g23 * g01;
}
