// Velocities of points in two frames have uniform units, but no dot product before a change
// of frame.
use kinestat::catalogue::Scara;
use kinestat::dimension::Velocity;
use kinestat::robot::{Base, Link};
use kinestat::{UniformShape, Vector};

fn main() {
    let a = Vector::<Velocity, UniformShape<3>>::zeros().tagged_with::<Base<Scara>>();
    let b = Vector::<Velocity, UniformShape<3>>::zeros().tagged_with::<Link<Scara, 2>>();
    let _ = a.dot(&b);
}
