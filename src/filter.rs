//! Kinestatic filters (eq. 6.10) and the metric decompositions of the twist, joint-rate,
//! wrench and joint-force spaces (eq. 6.11–6.14).
//!
//! With `J#` the weighted generalized inverse for metrics `M_v` and `M_q`,
//! `P_v = J J#` projects twists onto the twists of freedom, `P_q = J# J` projects joint
//! rates onto the rates that move the end effector, and their transposes `P_w`, `P_τ` act
//! on wrenches and joint forces. Each space splits into the range and the null space of its
//! filter, orthogonal in the metric (`M_v`, `M_q`, `M_v⁻¹`, `M_q⁻¹`).

use crate::dimension::{Dimension, Dimensionless};
use crate::error::LinalgError;
use crate::gates::MetricOn;
use crate::matrix::Matrix;
use crate::metric::Metric;
use crate::space::TypedVector;
use crate::space::{Dual, Shape};
use crate::vector::Vector;

/// The four kinestatic filters of a matrix `J` with metrics on both spaces (eq. 6.10).
pub struct KinestaticFilters<R: Shape, C: Shape> {
    /// `P_v = J J#`, on the row space (twists).
    pub twist: Matrix<Dimensionless, R, R>,
    /// `P_q = J# J`, on the column space (joint rates).
    pub joint: Matrix<Dimensionless, C, C>,
    /// `P_w = (J J#)ᵀ`, on the dual of the row space (wrenches).
    pub wrench: Matrix<Dimensionless, Dual<R>, Dual<R>>,
    /// `P_τ = (J# J)ᵀ`, on the dual of the column space (joint forces).
    pub force: Matrix<Dimensionless, Dual<C>, Dual<C>>,
}

impl<K: Dimension, R: Shape, C: Shape> Matrix<K, R, C> {
    /// The kinestatic filters for the metrics `M_v` (rows) and `M_q` (columns).
    pub fn kinestatic_filters<Kv: Dimension, Kq: Dimension, Rv, Cq>(
        &self,
        mv: &Metric<Kv, Rv>,
        mq: &Metric<Kq, Cq>,
    ) -> Result<KinestaticFilters<R, C>, LinalgError>
    where
        Rv: MetricOn<R>,
        Cq: MetricOn<C>,
    {
        let x = self.weighted_inverse(mv, mq)?;
        // K · K⁻¹ = 1: the filters are dimensionless (the storage is the same).
        let twist = Matrix::<Dimensionless, R, R>::from_si((self * &x).into_si());
        let joint = Matrix::<Dimensionless, C, C>::from_si((&x * self).into_si());
        Ok(KinestaticFilters {
            wrench: twist.transpose(),
            force: joint.transpose(),
            twist,
            joint,
        })
    }
}

impl<R: Shape, C: Shape> KinestaticFilters<R, C> {
    /// Eq. 6.11: a twist as `P_v V` (in the twists of freedom) plus the rest, the two parts
    /// `M_v`-orthogonal.
    pub fn split_twist<S: Dimension>(&self, v: &Vector<S, R>) -> (Vector<S, R>, Vector<S, R>) {
        let free: Vector<S, R> = TypedVector::from_si((&self.twist * v).into_si());
        (free, *v - free)
    }

    /// Eq. 6.12: joint rates as `P_q q̇` plus a null-space motion, `M_q`-orthogonal.
    pub fn split_joint<S: Dimension>(&self, q: &Vector<S, C>) -> (Vector<S, C>, Vector<S, C>) {
        let moving: Vector<S, C> = TypedVector::from_si((&self.joint * q).into_si());
        (moving, *q - moving)
    }

    /// Eq. 6.13: a wrench as `P_w W` plus a part in `Null[(J J#)ᵀ]` — the wrenches of
    /// constraint — the two `M_v⁻¹`-orthogonal.
    pub fn split_wrench<S: Dimension>(
        &self,
        w: &Vector<S, Dual<R>>,
    ) -> (Vector<S, Dual<R>>, Vector<S, Dual<R>>) {
        let driving: Vector<S, Dual<R>> = TypedVector::from_si((&self.wrench * w).into_si());
        (driving, *w - driving)
    }

    /// Eq. 6.14: joint forces as `P_τ τ` plus the rest.
    pub fn split_force<S: Dimension>(
        &self,
        t: &Vector<S, Dual<C>>,
    ) -> (Vector<S, Dual<C>>, Vector<S, Dual<C>>) {
        let active: Vector<S, Dual<C>> = TypedVector::from_si((&self.force * t).into_si());
        (active, *t - active)
    }
}
