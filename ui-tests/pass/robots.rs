// The consistent counterparts of the robot rejections: two arms meet in a shared frame after
// each one's own transform; a robot's Jacobian takes its own joint rates; dot products and
// pairings in one frame; metrics of the arm's own frame and joint space; joints are the
// crate's own; a function of the Jacobian in one link frame takes it from that frame.
use kinestat::catalogue::{self, Panda, Puma560, Rrrp2, Scara};
use kinestat::chain::Jacobian;
use kinestat::dimension::{Mass, MomentOfInertia, Velocity};
use kinestat::frame::TwistTransform;
use kinestat::joint::Rrrp;
use kinestat::robot::{Base, JointPositions, JointRates, Joints, Link};
use kinestat::screw::{Twist, TwistShape, Wrench};
use kinestat::units::{m, ms};
use kinestat::{Metric, UniformShape, Vector};
use nalgebra::{Rotation3, Vector3};

kinestat::robot!(Left: Rrrp);
kinestat::robot!(Right: Rrrp);
kinestat::frame!(World);

fn main() {
    // Two SCARAs, each taken to the world by its own G before they meet.
    let left = catalogue::scara(0.4 * m, 0.3 * m).unwrap().as_robot::<Left>();
    let right = catalogue::scara(0.4 * m, 0.3 * m).unwrap().as_robot::<Right>();
    let g_left = TwistTransform::<Base<Left>, World>::new(Rotation3::identity(), Vector3::new(-0.5, 0.0, 0.0));
    let g_right = TwistTransform::<Base<Right>, World>::new(Rotation3::identity(), Vector3::new(0.5, 0.0, 0.0));
    let q = JointPositions::<Left>::zeros();
    let v_left = g_left * (left.jacobian::<0>(&q).unwrap() * JointRates::<Left>::zeros());
    let v_right = g_right * (right.jacobian::<0>(&JointPositions::<Right>::zeros()).unwrap() * JointRates::<Right>::zeros());
    let _difference: Twist<World> = v_left - v_right;
    // Frame 2 of each arm meets the other's after a change of frame.
    let g = TwistTransform::<Link<Rrrp2, 2>, Link<Scara, 2>>::new(Rotation3::identity(), Vector3::zeros());
    let _ = Twist::<Link<Scara, 2>>::zeros() + g * Twist::<Link<Rrrp2, 2>>::zeros();
    // Each Jacobian takes its own robot's joint rates; same-robot Jacobians add.
    let scara = catalogue::scara(0.4 * m, 0.3 * m).unwrap();
    let j = scara.jacobian::<0>(&JointPositions::<Scara>::zeros()).unwrap();
    let _ = j * JointRates::<Scara>::zeros();
    let _ = j + j;
    // Dot products in one frame, of one robot's joint rates; pairings in one frame.
    let a = Vector::<Velocity, UniformShape<3>>::zeros().tagged_with::<Base<Scara>>();
    let _ = a.dot(&a);
    let rates = JointRates::<Puma560>::zeros();
    let _ = rates.dot(&rates);
    let _ = Twist::<Base<Panda>>::zeros().pair(&Wrench::<Base<Panda>>::zeros());
    // Metrics of the arm's own frame and joint space; the sum and an Euler step of joint rates.
    let mv = Metric::<Mass, TwistShape<Base<Scara>>>::from_diagonal_si([1.0; 6]).unwrap();
    let mq = Metric::<MomentOfInertia, Joints<Scara>>::from_diagonal_si([1.0; 4]).unwrap();
    let _ = j.weighted_inverse(&mv, &mq);
    let total: JointRates<Scara> = [JointRates::<Scara>::zeros(); 3].iter().sum();
    let _next: JointPositions<Scara> = JointPositions::<Scara>::zeros() + total * (10.0 * ms);
    // A Jacobian in link frame 2: the chain's own, or the base frame's after G (eq. 1.4).
    let arm = catalogue::rrrp2(0.7 * m, 0.45 * m).unwrap();
    let q = JointPositions::<Rrrp2>::zeros();
    let g02 = TwistTransform::<Link<Rrrp2, 0>, Link<Rrrp2, 2>>::new(Rotation3::identity(), Vector3::zeros());
    let _ = first_column_speed(&arm.jacobian::<2>(&q).unwrap());
    let _ = first_column_speed(&(g02 * arm.jacobian::<0>(&q).unwrap()));
    // Generic code asks `HasLink<I>` for a frame beyond the first link; a frame chosen at
    // run time goes through link_jacobian.
    let _ = third_link_jacobian(&arm, &q);
    let _ = arm.link_jacobian(4, &q).unwrap();
}

fn third_link_jacobian<R: kinestat::robot::HasLink<3>>(
    chain: &kinestat::chain::SerialChain<R>,
    q: &JointPositions<R>,
) -> Jacobian<R, Link<R, 3>> {
    chain.jacobian::<3>(q).unwrap()
}

fn first_column_speed(j: &Jacobian<Rrrp2, Link<Rrrp2, 2>>) -> f64 {
    j.get_si(0, 0).unwrap_or(0.0)
}
