//! Downstream use: one resolved-rate control step `q̇ = J# V`, written once for any arm and
//! any frame, used for the SCARA, the GE P50 and the Panda.
//!
//! Its bounds are one per type parameter: `J: Robot` for the arm and `F: Frame` for the
//! frame of expression; the metrics' scales are `Dimension`s.

use kinestat::catalogue::{GeP50, Panda, Scara};
use kinestat::chain::{Jacobian, SerialChain};
use kinestat::dimension::{Mass, MomentOfInertia};
use kinestat::frame::Frame;
use kinestat::robot::Robot;
use kinestat::robot::{JointPositions, JointRates, Joints};
use kinestat::screw::{Twist, TwistShape};
use kinestat::units::{m, rad, s};
use kinestat::{Dimension, LinalgError, Metric};

/// One resolved-rate step: the joint rates of least `M_q`-norm whose twist is closest, in
/// `M_v`, to the desired twist.
fn resolved_rate_step<J, F, Kv, Kq>(
    jacobian: &Jacobian<J, F>,
    desired: &Twist<F>,
    twist_metric: &Metric<Kv, TwistShape<F>>,
    joint_metric: &Metric<Kq, Joints<J>>,
) -> Result<JointRates<J>, LinalgError>
where
    J: Robot,
    F: Frame,
    Kv: Dimension,
    Kq: Dimension,
{
    Ok(jacobian.weighted_inverse(twist_metric, joint_metric)? * *desired)
}

fn twist_metric<F: Frame>() -> Metric<Mass, TwistShape<F>> {
    Metric::from_diagonal_si([2.0, 2.0, 2.0, 0.05, 0.05, 0.05]).unwrap()
}

/// Closing the loop on a reachable twist: the step reproduces it exactly (it is a twist of
/// freedom), in any frame.
fn reproduces<J: Robot, F: Frame>(
    j: &Jacobian<J, F>,
    mq: &Metric<MomentOfInertia, Joints<J>>,
    rates: &JointRates<J>,
) {
    let v = *j * *rates;
    let q_dot = resolved_rate_step(j, &v, &twist_metric::<F>(), mq).unwrap();
    let back = *j * q_dot;
    assert!((back.as_si() - v.as_si()).norm() < 1e-9 * (1.0 + v.as_si().norm()));
}

#[test]
fn scara_p50_and_panda_share_one_generic_step() {
    let scara: SerialChain<Scara> = kinestat::catalogue::scara(0.4 * m, 0.3 * m).unwrap();
    let q = JointPositions::<Scara>::from_si_array([0.3, 0.8, -0.4, 0.1]);
    let mq =
        Metric::<MomentOfInertia, Joints<Scara>>::from_diagonal_si([0.5, 0.3, 0.1, 2.0]).unwrap();
    let rates: JointRates<Scara> = kinestat::Coordinates::from_components((
        0.2 * rad / s,
        -0.1 * rad / s,
        0.3 * rad / s,
        0.05 * m / s,
    ))
    .tagged();
    reproduces(&scara.jacobian::<0>(&q).unwrap(), &mq, &rates);
    reproduces(&scara.jacobian::<2>(&q).unwrap(), &mq, &rates);

    let p50 = kinestat::catalogue::ge_p50(0.5 * m, 0.4 * m).unwrap();
    let q = JointPositions::<GeP50>::from_si_array([0.1, 0.7, -0.9, 0.5, 0.3]);
    let mq = Metric::<MomentOfInertia, Joints<GeP50>>::from_diagonal_si([1.0, 1.0, 0.5, 0.1, 0.1])
        .unwrap();
    let rates = JointRates::<GeP50>::from_si_array([0.1, 0.2, -0.3, 0.4, 0.5]);
    reproduces(&p50.jacobian::<3>(&q).unwrap(), &mq, &rates);

    let panda = kinestat::catalogue::panda();
    let q = JointPositions::<Panda>::from_si_array([0.3, -0.7, 0.5, -1.9, 0.4, 1.6, -0.8]);
    let mq = Metric::<MomentOfInertia, Joints<Panda>>::from_diagonal_si([
        1.0, 2.0, 1.0, 0.5, 0.2, 0.2, 0.1,
    ])
    .unwrap();
    let rates = JointRates::<Panda>::from_si_array([0.1, -0.2, 0.3, 0.1, 0.2, -0.1, 0.3]);
    reproduces(&panda.jacobian::<0>(&q).unwrap(), &mq, &rates);
    reproduces(&panda.jacobian::<7>(&q).unwrap(), &mq, &rates);
}
