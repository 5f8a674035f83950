//! Section `rrrp2`: eq. 4.42–4.54, the RRRP-2's `J† V` changing with the frame and the
//! length unit, and `J# V` not.

use kinestat::catalogue::{self, Rrrp2};
use kinestat::dimension::{Mass, MomentOfInertia};
use kinestat::frame::TwistTransform;
use kinestat::nalgebra::{Matrix4, SMatrix, SVector};
use kinestat::robot::{Base, JointPositions, JointRates, Joints, Link};
use kinestat::screw::{Twist, TwistShape};
use kinestat::units::{cm, m, UnitSystem};
use kinestat::Metric;

use crate::report::{Report, Value};

/// `J† V = (JᵀJ)⁻¹JᵀV` (eq. 1.74) on bare numbers: what the typed API refuses to do.
fn pseudo_inverse_solve(j: &SMatrix<f64, 6, 4>, v: &SVector<f64, 6>) -> Option<SVector<f64, 4>> {
    let jtj: Matrix4<f64> = j.transpose() * j;
    Some(jtj.try_inverse()? * j.transpose() * v)
}

/// The rows of the section; `None` if a step fails.
pub fn add(report: &mut Report) -> Option<()> {
    let chain = catalogue::rrrp2(0.3 * m, 1.0 * m).ok()?;
    let q = JointPositions::<Rrrp2>::from_si_array([0.1, 0.2, 0.3, 4.0]);
    let (j0, j2) = (chain.jacobian::<0>(&q).ok()?, chain.jacobian::<2>(&q).ok()?);
    let g = TwistTransform::<Base<Rrrp2>, Link<Rrrp2, 2>>::from_pose(
        &chain.link_pose(2, &q).ok()?.inverse(),
    );
    let v0 = Twist::<Base<Rrrp2>>::from_si_array([2.4, 0.2, -7.0, 0.6, -6.0, 1.0]);
    let v2 = g * v0;
    let cm_units = UnitSystem::si().with_length(cm);
    let rates = |values: &[f64], prismatic: &str| Value::Numbers {
        values: values.to_vec(),
        units: ["rad/s", "rad/s", "rad/s", prismatic]
            .map(String::from)
            .to_vec(),
        decimals: Some(4),
    };
    let mut push = |frame: &str, quantity: &str, value: Value| {
        report.push("rrrp2", "RRRP-2", frame, quantity, value)
    };
    push(
        "0",
        "J† V (rad/s ×3, m/s), eq. 4.45",
        rates(
            pseudo_inverse_solve(j0.as_si(), v0.as_si())?.as_slice(),
            "m/s",
        ),
    );
    push(
        "2",
        "J† V (rad/s ×3, m/s), eq. 4.49",
        rates(
            pseudo_inverse_solve(j2.as_si(), v2.as_si())?.as_slice(),
            "m/s",
        ),
    );
    let q_cm = pseudo_inverse_solve(
        &j2.numbers_in(&cm_units),
        &SVector::from(v2.numbers_in(&cm_units)),
    )?;
    push(
        "2",
        "J† V in cm (rad/s ×3, cm/s), eq. 4.52",
        rates(q_cm.as_slice(), "cm/s"),
    );
    let mv0 =
        Metric::<Mass, TwistShape<Base<Rrrp2>>>::from_diagonal_si([2.0, 2.0, 2.0, 0.1, 0.1, 0.1])
            .ok()?;
    let mq =
        Metric::<MomentOfInertia, Joints<Rrrp2>>::from_diagonal_si([0.5, 0.4, 0.2, 3.0]).ok()?;
    let q0: JointRates<Rrrp2> = j0.weighted_inverse(&mv0, &mq).ok()? * v0;
    let mv2 = mv0.congruence(&g.inverse()).ok()?;
    let q2: JointRates<Rrrp2> = j2.weighted_inverse(&mv2, &mq).ok()? * v2;
    push("0", "J# V (rad/s ×3, m/s)", rates(&q0.to_si_array(), "m/s"));
    push("2", "J# V (rad/s ×3, m/s)", rates(&q2.to_si_array(), "m/s"));
    Some(())
}
