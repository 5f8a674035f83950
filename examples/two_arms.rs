//! Two arms in one cell holding one object: a Franka Panda and a UR5 facing each other, and
//! a rigid bar in both grippers. The bar's twist, given in the cell's `World` frame, is taken
//! to each arm's base by that arm's own transform, turned into joint rates by the weighted
//! inverse `J#`, and taken back: both arms must then move the bar the same way, and the two
//! twists are compared only in `World`. Each arm's twists and joint rates are types of that
//! arm: `Twist<Base<Panda>>` and `Twist<Base<Ur5>>` do not add, so the comparison cannot
//! forget a transform (`ui-tests/two_arms_untransformed_sum.rs` shows the error).
//!
//! `cargo run --release --example two_arms`

use kinestat::catalogue::{self, Panda, Ur5};
use kinestat::dimension::{Mass, MomentOfInertia};
use kinestat::frame::TwistTransform;
use kinestat::robot::{Base, JointPositions, JointRates, Joints, Robot};
use kinestat::screw::{Twist, TwistShape, Wrench};
use kinestat::units as u;
use kinestat::{LinalgError, Metric};
use nalgebra::{Isometry3, Translation3, UnitQuaternion};

kinestat::frame!(
    /// The cell: z up, the Panda's base at the origin, the UR5's 1.2 m along x, turned to
    /// face it.
    World
);

/// The joint rates that move `R`'s end effector with the twist `v` (in `R`'s base frame),
/// least-norm in the joint metric `M_q` where the arm is redundant.
fn joint_rates<R: Robot>(
    j: &kinestat::chain::Jacobian<R, Base<R>>,
    v: &Twist<Base<R>>,
) -> Result<JointRates<R>, LinalgError> {
    // A twist metric with a 1 m length scale (kg on velocities, kg·m² on rotations) and a
    // unit moment-of-inertia metric on joint rates: J# does not depend on the frame or the
    // units these are written in.
    let m_v =
        Metric::<Mass, TwistShape<Base<R>>>::from_diagonal_si([1.0, 1.0, 1.0, 1.0, 1.0, 1.0])?;
    let m_q = Metric::<MomentOfInertia, Joints<R>>::from_diagonal_si_fn(|_| 1.0)?;
    Ok(j.weighted_inverse(&m_v, &m_q)? * *v)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let panda = catalogue::panda();
    let ur5 = catalogue::ur5();
    let q_panda = JointPositions::<Panda>::from_si_array([0.0, 0.3, 0.0, -1.8, 0.0, 2.1, 0.8]);
    let q_ur5 = JointPositions::<Ur5>::from_si_array([0.2, -1.2, 1.6, -1.9, -1.57, 0.4]);

    // Where each base stands in the cell: ᵂT_base, and from it G = World ← base.
    let panda_in_world = Isometry3::identity();
    let ur5_in_world = Isometry3::from_parts(
        Translation3::new(1.2, 0.0, 0.0),
        UnitQuaternion::from_euler_angles(0.0, 0.0, 180.0_f64.to_radians()),
    );
    let panda_to_world = TwistTransform::<Base<Panda>, World>::from_pose(&panda_in_world);
    let ur5_to_world = TwistTransform::<Base<Ur5>, World>::from_pose(&ur5_in_world);

    // The bar turns at 10 deg/s about the vertical through (0.6, 0, 0.4) m and rises at
    // 50 mm/s: its twist in World, referenced at World's origin (v = p × ω + v_rise).
    let (p, omega) = (
        [0.6, 0.0, 0.4],
        (10.0 * u::deg / u::s).value_in(u::rad / u::s),
    );
    let bar = Twist::<World>::new(
        [
            p[1] * omega * u::m / u::s,
            -p[0] * omega * u::m / u::s,
            50.0 * u::mm / u::s,
        ],
        [
            0.0 * u::rad / u::s,
            0.0 * u::rad / u::s,
            10.0 * u::deg / u::s,
        ],
    );

    // Each arm: the bar's twist in its own base, J# there, and the twist its joints produce.
    let v_panda = panda_to_world.inverse() * bar;
    let v_ur5 = ur5_to_world.inverse() * bar;
    let j_panda = panda.jacobian::<0>(&q_panda)?;
    let j_ur5 = ur5.jacobian::<0>(&q_ur5)?;
    let rates_panda = joint_rates(&j_panda, &v_panda)?;
    let rates_ur5 = joint_rates(&j_ur5, &v_ur5)?;
    println!("bar twist in World:      {bar:.4}");
    println!("Panda joint rates:       {rates_panda:.4}");
    println!("UR5 joint rates:         {rates_ur5:.4}");

    // Back to World, where the two may be compared.
    // let _ = j_panda * rates_panda - j_ur5 * rates_ur5; // does not compile: two arms' frames
    let by_panda = panda_to_world * (j_panda * rates_panda);
    let by_ur5 = ur5_to_world * (j_ur5 * rates_ur5);
    let gap = by_panda - by_ur5;
    let size = bar.as_si().abs().max();
    println!("Panda moves the bar:     {by_panda:.4}");
    println!("UR5 moves the bar:       {by_ur5:.4}");
    println!(
        "largest difference in World: {:.2e} (of components up to {size:.3})",
        gap.as_si().abs().max()
    );
    assert!(
        gap.as_si().abs().max() < 1e-12 * size,
        "the arms disagree: {gap}"
    );
    assert!((by_panda - bar).as_si().abs().max() < 1e-12 * size);

    // The bar's weight (2 kg at the turning axis, 0.4 m up) does the same work in every frame:
    // the power of the bar's twist against it, in World and in each base (A = G⁻ᵀ, eq. 1.17).
    let weight = Wrench::<World>::new(
        [
            0.0 * u::N,
            0.0 * u::N,
            -2.0 * u::kg * 9.81 * u::m / u::s / u::s,
        ],
        [
            p[1] * (-19.62) * u::N * u::m,
            -p[0] * (-19.62) * u::N * u::m,
            0.0 * u::N * u::m,
        ],
    );
    let in_world = bar.pair(&weight);
    let in_panda = v_panda.pair(&(panda_to_world.inverse().wrench_transform() * weight));
    let in_ur5 = v_ur5.pair(&(ur5_to_world.inverse().wrench_transform() * weight));
    println!(
        "power of the weight: {:.6} W in World, {:.6} W in the Panda's base, {:.6} W in the UR5's",
        in_world.value_in(u::W),
        in_panda.value_in(u::W),
        in_ur5.value_in(u::W)
    );
    // Rising at 50 mm/s against 19.62 N: −0.981 W.
    assert!((in_world.value_in(u::W) + 0.981).abs() < 1e-12);
    assert!((in_panda - in_world).abs().value_in(u::W) < 1e-12);
    assert!((in_ur5 - in_world).abs().value_in(u::W) < 1e-12);
    Ok(())
}
