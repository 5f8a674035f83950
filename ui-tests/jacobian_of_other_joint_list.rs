// The Jacobian of an R-R-R-P arm cannot take the joint rates of an R-P-R arm.
use kinestat::catalogue;
use kinestat::joint::{Prismatic, Revolute, Rrrp};
use kinestat::robot::{JointPositions, JointRates};
use kinestat::units::m;

fn main() {
    let chain = catalogue::scara(0.4 * m, 0.3 * m).unwrap();
    let j = chain.jacobian::<0>(&JointPositions::<Rrrp>::zeros()).unwrap();
    let rates = JointRates::<(Revolute, Prismatic, Revolute)>::zeros();
    let _ = j * rates;
}
