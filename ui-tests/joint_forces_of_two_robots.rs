// Two Pandas in one cell: the joint torques of one are not torques of the other, although
// both are seven N·m numbers.
use kinestat::catalogue::Panda;
use kinestat::robot::JointForces;

kinestat::robot!(Right: kinestat::joint::R7);

fn main() {
    let left = JointForces::<Panda>::zeros();
    let right = JointForces::<Right>::zeros();
    let _ = left + right;
}
