// The bodies of a URDF chain, given in its URDF link frames, on the DH chain of the same
// robot: the link frames differ.
use kinestat::catalogue::{self, Panda};
use kinestat::dynamics::{Dynamics, Gravity};
use kinestat::urdf::UrdfChain;

fn main() {
    let urdf = UrdfChain::<Panda>::from_urdf_str("", "panda_link0", "panda_link7").unwrap();
    let _ = Dynamics::new(catalogue::panda(), &urdf.bodies(), Gravity::standard());
}
