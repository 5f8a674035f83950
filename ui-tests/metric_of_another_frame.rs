// A twist metric in frame 0 used with a Jacobian in frame 2.
use kinestat::catalogue::{self, Rrrp2};
use kinestat::dimension::{Mass, MomentOfInertia};
use kinestat::robot::{Base, JointPositions, Joints};
use kinestat::screw::TwistShape;
use kinestat::units::m;
use kinestat::Metric;

fn main() {
    let chain = catalogue::rrrp2(0.3 * m, 1.0 * m).unwrap();
    let j2 = chain.jacobian::<2>(&JointPositions::<Rrrp2>::zeros()).unwrap();
    let mv0 = Metric::<Mass, TwistShape<Base<Rrrp2>>>::from_diagonal_si([1.0; 6]).unwrap();
    let mq = Metric::<MomentOfInertia, Joints<Rrrp2>>::from_diagonal_si([1.0; 4]).unwrap();
    let _ = j2.weighted_inverse(&mv0, &mq);
}
