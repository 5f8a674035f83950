// The null-space projector of joint rates, `I − J̄ J`, applied to a posture torque: it acts
// on joint rates, and joint forces need its transpose `I − Jᵀ J̄ᵀ`.
use kinestat::chain::Jacobian;
use kinestat::frame::Frame;
use kinestat::inertia::JointInertia;
use kinestat::robot::{JointForces, Robot};
use kinestat::{LinalgError, Matrix};

fn null_space_torque<R: Robot, F: Frame>(
    j: &Jacobian<R, F>,
    inertia: &JointInertia<R>,
    tau_0: &JointForces<R>,
) -> Result<JointForces<R>, LinalgError> {
    let j_bar = j.weighted_right_inverse(inertia)?;
    Ok((Matrix::identity() - j_bar * *j) * *tau_0)
}

fn main() {}
