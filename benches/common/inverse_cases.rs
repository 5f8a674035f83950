//! The Jacobians and metrics that `typed_vs_raw` and `alternated` time `J#` on: the Panda
//! and the PUMA 560 at one configuration each, with dense metrics on both spaces.

use kinestat::catalogue::{self, Panda, Puma560};
use kinestat::chain::Jacobian;
use kinestat::dimension::{Mass, MomentOfInertia};
use kinestat::robot::{Base, JointPositions, Joints};
use kinestat::screw::TwistShape;
use kinestat::Metric;
use nalgebra::SMatrix;

/// A symmetric positive definite `N × N` matrix, `B Bᵀ + I/2` with `B` from `seed`.
pub fn spd<const N: usize>(seed: f64) -> SMatrix<f64, N, N> {
    let b = SMatrix::<f64, N, N>::from_fn(|i, j| ((i * 7 + j * 3) as f64 * 0.37 + seed).sin());
    b * b.transpose() + SMatrix::identity() * 0.5
}

/// The Panda's base-frame Jacobian with a twist metric and a joint metric.
pub struct PandaCase {
    pub j: Jacobian<Panda, Base<Panda>>,
    pub mv: Metric<Mass, TwistShape<Base<Panda>>>,
    pub mq: Metric<MomentOfInertia, Joints<Panda>>,
}

/// The PUMA 560's, the same way.
pub struct PumaCase {
    pub j: Jacobian<Puma560, Base<Puma560>>,
    pub mv: Metric<Mass, TwistShape<Base<Puma560>>>,
    pub mq: Metric<MomentOfInertia, Joints<Puma560>>,
}

pub fn panda() -> PandaCase {
    let q = JointPositions::<Panda>::from_si_array([0.3, -0.7, 0.5, -1.9, 0.4, 1.6, -0.8]);
    PandaCase {
        j: catalogue::panda().jacobian::<0>(&q).unwrap(),
        mv: Metric::from_si(spd::<6>(0.6)).unwrap(),
        mq: Metric::from_si(spd::<7>(0.8)).unwrap(),
    }
}

pub fn puma() -> PumaCase {
    let q = JointPositions::<Puma560>::from_si_array([0.3, -0.7, 0.5, -1.9, 0.4, 1.6]);
    PumaCase {
        j: catalogue::puma560().jacobian::<0>(&q).unwrap(),
        mv: Metric::from_si(spd::<6>(0.6)).unwrap(),
        mq: Metric::from_si(spd::<6>(0.7)).unwrap(),
    }
}
