// A twist metric of the SCARA's base frame used with the RRRP-2's base-frame Jacobian.
use kinestat::catalogue::{self, Rrrp2, Scara};
use kinestat::dimension::{Mass, MomentOfInertia};
use kinestat::robot::{Base, JointPositions, Joints};
use kinestat::screw::TwistShape;
use kinestat::units::m;
use kinestat::Metric;

fn main() {
    let rrrp2 = catalogue::rrrp2(0.3 * m, 1.0 * m).unwrap();
    let j = rrrp2.jacobian::<0>(&JointPositions::<Rrrp2>::zeros()).unwrap();
    let mv = Metric::<Mass, TwistShape<Base<Scara>>>::from_diagonal_si([1.0; 6]).unwrap();
    let mq = Metric::<MomentOfInertia, Joints<Rrrp2>>::from_diagonal_si([1.0; 4]).unwrap();
    let _ = j.weighted_inverse(&mv, &mq);
}
