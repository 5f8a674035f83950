// Computed torque on a concrete arm with the gains swapped: `k_p` (1/s²) times the rate error
// is a joint jerk (rad/s³), not an acceleration.
use kinestat::catalogue::Panda;
use kinestat::dimension::{AngularAcceleration, Frequency, Quantity};
use kinestat::robot::{JointAccelerations, JointPositions, JointRates};

fn acceleration(
    e: JointPositions<Panda>,
    e_dot: JointRates<Panda>,
    k_p: Quantity<AngularAcceleration>,
    k_d: Quantity<Frequency>,
) -> JointAccelerations<Panda> {
    e_dot * k_p + e * k_d
}

fn main() {}
