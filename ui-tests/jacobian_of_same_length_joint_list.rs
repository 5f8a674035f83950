// The Jacobian of an R-R-R-P arm cannot take the joint rates of an R-R-P-R arm: four joints
// each, in other units.
use kinestat::catalogue::{self, Scara};
use kinestat::joint::{Prismatic, Revolute};
use kinestat::robot::{JointPositions, JointRates};
use kinestat::units::m;

kinestat::robot!(Rrpr: (Revolute, Revolute, Prismatic, Revolute));

fn main() {
    let scara = catalogue::scara(0.4 * m, 0.3 * m).unwrap();
    let j = scara.jacobian::<0>(&JointPositions::<Scara>::zeros()).unwrap();
    let _ = j * JointRates::<Rrpr>::zeros();
}
