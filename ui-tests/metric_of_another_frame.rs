// A twist metric in frame 0 used with a Jacobian in frame 2.
use kinestat::catalogue;
use kinestat::dimension::{Mass, MomentOfInertia};
use kinestat::robot::Base;
use kinestat::joint::Rrrp;
use kinestat::robot::{JointPositions, Joints};
use kinestat::screw::TwistShape;
use kinestat::units::m;
use kinestat::Metric;

fn main() {
    let chain = catalogue::rrrp2(0.3 * m, 1.0 * m).unwrap();
    let j2 = chain.jacobian::<2>(&JointPositions::<Rrrp>::zeros()).unwrap();
    let mv0 = Metric::<Mass, TwistShape<Base>>::from_diagonal_si([1.0; 6]).unwrap();
    let mq = Metric::<MomentOfInertia, Joints<Rrrp>>::from_diagonal_si([1.0; 4]).unwrap();
    let _ = j2.weighted_inverse(&mv0, &mq);
}
