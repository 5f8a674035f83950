// Computed torque for any robot with the gains swapped: `k_p` (1/s²) on the rate error and
// `k_d` (1/s) on the position error add joint jerks and joint rates to accelerations.
use kinestat::dimension::{AngularAcceleration, Frequency, Quantity};
use kinestat::inertia::JointInertiaMatrix;
use kinestat::robot::{JointAccelerations, JointForces, JointPositions, JointRates, Robot};

fn computed_torque<R: Robot>(
    inertia: &JointInertiaMatrix<R>,
    h: &JointForces<R>,
    e: &JointPositions<R>,
    e_dot: &JointRates<R>,
    q_ddot_d: &JointAccelerations<R>,
    k_p: Quantity<AngularAcceleration>,
    k_d: Quantity<Frequency>,
) -> JointForces<R> {
    *inertia * (*q_ddot_d + *e_dot * k_p + *e * k_d) + *h
}

fn main() {}
