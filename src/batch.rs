//! Sweeps over many configurations on every core (feature `rayon`): a workspace map of `J#`,
//! of the weighted manipulability, of the decouple set — any per-configuration computation,
//! run on rayon's thread pool, each configuration exactly as the single call computes it.
//!
//! ```
//! use kinestat::batch;
//! use kinestat::catalogue::{self, Panda};
//! use kinestat::dimension::{Mass, MomentOfInertia};
//! use kinestat::robot::{Base, JointPositions, Joints};
//! use kinestat::screw::TwistShape;
//! use kinestat::Metric;
//! let panda = catalogue::panda();
//! let mv = Metric::<Mass, TwistShape<Base<Panda>>>::from_diagonal_si([1.0, 1.0, 1.0, 0.1, 0.1, 0.1]).unwrap();
//! let mq = Metric::<MomentOfInertia, Joints<Panda>>::identity();
//! let grid: Vec<JointPositions<Panda>> = (0..1000)
//!     .map(|k| JointPositions::from_si_fn(|j| 0.001 * (k * (j + 1)) as f64 - 0.5))
//!     .collect();
//! // J# at every configuration of the grid, on every core, in the grid's order.
//! let inverses = batch::par_map(&grid, |q| {
//!     panda.jacobian::<0>(q).ok()?.weighted_inverse(&mv, &mq).ok()
//! });
//! assert_eq!(inverses.len(), grid.len());
//! let single = panda.jacobian::<0>(&grid[7]).unwrap().weighted_inverse(&mv, &mq).unwrap();
//! assert_eq!(inverses[7].unwrap(), single); // bit for bit the single call
//! ```

use alloc::vec::Vec;
use rayon::prelude::*;

/// The smallest run of items a thread takes at a time: enough that the scheduling costs
/// nothing next to one Jacobian (≈ 0.2 µs), few enough that two cores share a short sweep.
const MIN_RUN: usize = 64;

/// `items.iter().map(f).collect()`, on every core of rayon's global pool; the results in the
/// order of `items`. `f` runs once per item, on some thread; it must not depend on which.
pub fn par_map<T, U, F>(items: &[T], f: F) -> Vec<U>
where
    T: Sync,
    U: Send,
    F: Fn(&T) -> U + Sync + Send,
{
    items.par_iter().with_min_len(MIN_RUN).map(f).collect()
}

/// [`par_map`] into the caller's buffer (no allocation): `out[i] = f(&items[i])`. The two
/// slices must have the same length; extra items or places are left alone.
pub fn par_map_into<T, U, F>(items: &[T], out: &mut [U], f: F)
where
    T: Sync,
    U: Send,
    F: Fn(&T) -> U + Sync + Send,
{
    items
        .par_iter()
        .zip(out.par_iter_mut())
        .with_min_len(MIN_RUN)
        .for_each(|(item, place)| *place = f(item));
}
