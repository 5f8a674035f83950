// The consistent counterparts of the screw rejections: pairing, metric norms, J#, frame
// changes first, and transforms that chain.
use kinestat::catalogue::{self, Puma560, Rrrp2};
use kinestat::dimension::{Mass, MomentOfInertia};
use kinestat::frame::TwistTransform;
use kinestat::robot::{Base, JointPositions, JointRates, Joints, Link};
use kinestat::screw::{Twist, TwistShape, Wrench};
use kinestat::units::{m, rad, s, N, W};
use kinestat::Metric;
use nalgebra::{Rotation3, Vector3};

fn main() {
    // V ∘ W: power (instead of V + W or |V|).
    let v = Twist::<Base<Rrrp2>>::new([0.1 * m / s; 3], [1.0 * rad / s; 3]);
    let w = Wrench::<Base<Rrrp2>>::new([2.0 * N; 3], [0.5 * N * m; 3]);
    assert!((v.pair(&w).value_in(W) - 2.1).abs() < 1e-12);
    // |V|²_M with a twist metric.
    let mv = Metric::<Mass, TwistShape<Base<Rrrp2>>>::from_diagonal_si([2.0, 2.0, 2.0, 0.1, 0.1, 0.1]).unwrap();
    let _energy = mv.norm_squared(&v);
    // A frame change first, then add.
    let g = TwistTransform::<Link<Rrrp2, 2>, Base<Rrrp2>>::new(Rotation3::identity(), Vector3::new(0.0, 0.0, 1.0));
    let _sum = v + g * Twist::<Link<Rrrp2, 2>>::zeros();
    // Transforms that chain.
    let g01 = TwistTransform::<Base<Rrrp2>, Link<Rrrp2, 1>>::new(Rotation3::identity(), Vector3::zeros());
    let g12 = TwistTransform::<Link<Rrrp2, 1>, Link<Rrrp2, 2>>::new(Rotation3::identity(), Vector3::zeros());
    let _g02 = g12 * g01;
    // J#, with metrics on the twist and joint spaces of the same frame and robot; Jᵀ W.
    let chain = catalogue::rrrp2(0.3 * m, 1.0 * m).unwrap();
    let q = JointPositions::<Rrrp2>::from_si_array([0.1, 0.2, 0.3, 4.0]);
    let j0 = chain.jacobian::<0>(&q).unwrap();
    let mq = Metric::<MomentOfInertia, Joints<Rrrp2>>::from_diagonal_si([1.0; 4]).unwrap();
    let rates: JointRates<Rrrp2> = j0.weighted_inverse(&mv, &mq).unwrap() * v;
    let _forces = j0.transpose() * w;
    let _back = j0 * rates;
    // |q̇| of an all-revolute arm is consistent.
    let r6 = JointRates::<Puma560>::from_si_array([1.0; 6]);
    let _ = r6.norm();
    // The kinestatic filters J J#, J# J.
    let j_sharp = j0.weighted_inverse(&mv, &mq).unwrap();
    let _p_v = j0 * j_sharp;
    let _p_q = j_sharp * j0;
}
