// The Jacobian of an R-R-R-P arm cannot take the joint rates of an R-P-R arm.
use kinestat::catalogue::{self, Scara};
use kinestat::joint::{Prismatic, Revolute};
use kinestat::robot::{JointPositions, JointRates};
use kinestat::units::m;

kinestat::robot!(Rpr: (Revolute, Prismatic, Revolute));

fn main() {
    let chain = catalogue::scara(0.4 * m, 0.3 * m).unwrap();
    let j = chain.jacobian::<0>(&JointPositions::<Scara>::zeros()).unwrap();
    let rates = JointRates::<Rpr>::zeros();
    let _ = j * rates;
}
