//! kinestat without `std` and without `alloc`: what an embedded controller runs. Each function
//! is compiled into the library with everything it calls: quantities, twists and
//! wrenches, DH forward kinematics and Jacobians, `J#` with typed metrics, the dynamics.
#![no_std]
#![forbid(unsafe_code)]

use kinestat::catalogue::{self, Panda};
use kinestat::dimension::{Mass, MomentOfInertia};
use kinestat::dynamics::{Dynamics, Gravity};
use kinestat::robot::{Base, JointForces, JointPositions, JointRates, Joints};
use kinestat::screw::{Twist, TwistShape, Wrench};
use kinestat::units::{m, s};
use kinestat::Metric;

/// The joint rates `J# V` of the Panda at `q` for the tool twist `v` (SI numbers in and out);
/// `false` on any error.
pub fn kinestat_panda_weighted_inverse(
    q: &[f64; 7],
    v: &[f64; 6],
    rates: &mut [f64; 7],
) -> bool {
    let panda = catalogue::panda();
    let q = JointPositions::<Panda>::from_si_array(*q);
    let Ok(j) = panda.jacobian::<0>(&q) else {
        return false;
    };
    let Ok(m_v) = Metric::<Mass, TwistShape<Base<Panda>>>::from_diagonal_si([
        1.0, 1.0, 1.0, 0.1, 0.1, 0.1,
    ]) else {
        return false;
    };
    let Ok(m_q) = Metric::<MomentOfInertia, Joints<Panda>>::from_diagonal_si([1.0; 7]) else {
        return false;
    };
    let v = Twist::<Base<Panda>>::from_si_array(*v);
    let Ok(inverse) = j.weighted_inverse(&m_v, &m_q) else {
        return false;
    };
    let out: JointRates<Panda> = inverse * v;
    *rates = out.to_si_array();
    true
}

/// The power of a wrench on the Panda's tool twist at `q` for joint rates `q_dot`, in W.
pub fn kinestat_panda_power(q: &[f64; 7], q_dot: &[f64; 7], w: &[f64; 6]) -> f64 {
    let panda = catalogue::panda();
    let q = JointPositions::<Panda>::from_si_array(*q);
    let Ok(j) = panda.jacobian::<0>(&q) else {
        return f64::NAN;
    };
    let twist = j * JointRates::<Panda>::from_si_array(*q_dot);
    let wrench = Wrench::<Base<Panda>>::from_si_array(*w);
    let speed = 1.0 * m / s;
    twist.pair(&wrench).si() * speed.si()
}

/// The gravity torques `g(q)` of the Panda, N·m.
pub fn kinestat_panda_gravity(q: &[f64; 7], torques: &mut [f64; 7]) -> bool {
    let Ok(panda) =
        Dynamics::new(catalogue::panda(), &catalogue::panda_bodies(), Gravity::standard())
    else {
        return false;
    };
    let q = JointPositions::<Panda>::from_si_array(*q);
    let Ok(g): Result<JointForces<Panda>, _> = panda.gravity_forces(&q) else {
        return false;
    };
    *torques = g.to_si_array();
    true
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo<'_>) -> ! {
    loop {}
}
