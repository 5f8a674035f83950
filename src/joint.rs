//! Joints as types, and the units spaces of joint positions, rates and forces.
//!
//! A joint list is a tuple of [`Revolute`] and [`Prismatic`]: the rates of an R-P arm are
//! `(rad/s, m/s)` and its forces `(N·m, N)`, so `|q̇|` compiles for an all-revolute arm and
//! not for an R-P arm (eq. 3.19).
//!
//! ```
//! use kinestat::joint::{JointRates, Revolute, Prismatic};
//! use kinestat::units::{rad, s, m};
//! use kinestat::Vector;
//! type Rp = (Revolute, Prismatic);
//! let q_dot: JointRates<Rp> = Vector::from_components((1.0 * rad / s, 0.5 * m / s)).tagged();
//! assert_eq!(q_dot.to_string(), "[1 rad/s, 0.5 m/s]");
//! ```
//!
//! ```compile_fail
//! use kinestat::joint::{JointRates, Revolute, Prismatic};
//! use kinestat::units::{rad, s, m};
//! let q_dot: JointRates<(Revolute, Prismatic)> =
//!     kinestat::Vector::from_components((1.0 * rad / s, 0.5 * m / s)).tagged();
//! let _ = q_dot.norm(); // rad/s and m/s do not add
//! ```

use crate::dimension::{
    AngularVelocity, Dimension, Dimensionless, Force, Length, Torque, Velocity,
};
use crate::space::{Dual, Normalize, Shape};
use crate::typelevel::list::{Cons, Nil, Tagged};
use crate::vector::Vector;

/// The kind of a joint, at run time.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum JointKind {
    /// Turns about its axis; its variable is an angle.
    Revolute,
    /// Slides along its axis; its variable is a length.
    Prismatic,
}

/// A revolute joint.
pub enum Revolute {}
/// A prismatic joint.
pub enum Prismatic {}

/// A joint type: its kind, the dimension of its variable, and the scales that follow.
///
/// The bounds on [`Joint::JacobianScale`] state, once, the dimension algebra of a Jacobian
/// column (`k · q̇ = v`, `k⁻¹ · v = q̇`, `k · f = τ`), so that generic code over any arm sees
/// `J q̇` as a twist and `J# V` as joint rates without bounds of its own.
pub trait Joint: 'static {
    /// The kind.
    const KIND: JointKind;
    /// The dimension of the joint variable: an angle (1) or a length (m).
    type Dim: Dimension;
    /// The dimension of its rate: rad/s or m/s.
    type Rate: Dimension;
    /// The dimension of its force: N·m or N.
    type Force: Dimension;
    /// The scale of a Jacobian whose first joint is this one: m (per rad) or 1.
    type JacobianScale: Dimension<
        Mul<Self::Rate> = Velocity,
        Mul<Force> = Self::Force,
        Inv: Dimension<Mul<Velocity> = Self::Rate>,
    >;
}
impl Joint for Revolute {
    const KIND: JointKind = JointKind::Revolute;
    type Dim = Dimensionless;
    type Rate = AngularVelocity;
    type Force = Torque;
    type JacobianScale = Length;
}
impl Joint for Prismatic {
    const KIND: JointKind = JointKind::Prismatic;
    type Dim = Length;
    type Rate = Velocity;
    type Force = Force;
    type JacobianScale = Dimensionless;
}

/// A list of joints (a tuple of 1 to 12 [`Joint`]s): the identity of an arm's joint space.
pub trait JointList: 'static {
    /// The dimension of the first joint's variable: the scale of the joint space.
    type Scale: Dimension;
    /// The scale of joint rates (the first joint's rate).
    type Rate: Dimension;
    /// The scale of joint forces (the first joint's force).
    type Force: Dimension;
    /// The scale of the arm's Jacobians (see [`Joint::JacobianScale`]).
    type JacobianScale: Dimension<
        Mul<Self::Rate> = Velocity,
        Mul<Force> = Self::Force,
        Inv: Dimension<Mul<Velocity> = Self::Rate>,
    >;
    /// The joint space's shape in normal form (each variable's dimension over the first's).
    type Shape: Shape;
    /// The kinds, in order.
    const KINDS: &'static [JointKind];
}

/// The shape of an arm's joint space, tagged with its joint list.
pub type Joints<J> = Tagged<J, <J as JointList>::Shape>;
/// Joint positions: rad for revolute joints, m for prismatic ones.
pub type JointPositions<J> = Vector<<J as JointList>::Scale, Joints<J>>;
/// Joint rates: rad/s and m/s.
pub type JointRates<J> = Vector<<J as JointList>::Rate, Joints<J>>;
/// Joint forces: N·m for revolute joints, N for prismatic ones — the dual of the rates, so
/// `q̇ᵀ τ` is a power.
pub type JointForces<J> = Vector<<J as JointList>::Force, Dual<Joints<J>>>;

/// The change-of-units matrix of joint rates `S_q` (eq. 4.27): `α_ω` for a revolute joint,
/// `α_v` for a prismatic one, as the diagonal of a matrix on the joint space.
pub fn joint_scaling<J: JointList>(
    units: &crate::units::UnitSystem,
) -> crate::matrix::MatrixSi<Joints<J>, Joints<J>> {
    use crate::typelevel::storage::MatrixStorage;
    let alpha_v = 1.0 / units.factor([1, 0, -1, 0, 0, 0, 0]);
    let alpha_w = 1.0 / units.factor([0, 0, -1, 0, 0, 0, 0]);
    MatrixStorage::from_fn(|i, j| match (i == j, J::KINDS.get(i)) {
        (true, Some(JointKind::Revolute)) => alpha_w,
        (true, Some(JointKind::Prismatic)) => alpha_v,
        _ => 0.0,
    })
}

macro_rules! joint_list {
    ($first:ident $(, $j:ident)*) => {
        impl<$first: Joint $(, $j: Joint)*> JointList for ($first, $($j,)*)
        where
            joint_list!(@list $first $(, $j)*): Normalize,
        {
            type Scale = $first::Dim;
            type Rate = $first::Rate;
            type Force = $first::Force;
            type JacobianScale = $first::JacobianScale;
            type Shape = <joint_list!(@list $first $(, $j)*) as Normalize>::Shape;
            const KINDS: &'static [JointKind] = &[$first::KIND $(, $j::KIND)*];
        }
    };
    (@list $j:ident $(, $rest:ident)*) => { Cons<<$j as Joint>::Dim, joint_list!(@list $($rest),*)> };
    (@list) => { Nil };
}
joint_list!(J1);
joint_list!(J1, J2);
joint_list!(J1, J2, J3);
joint_list!(J1, J2, J3, J4);
joint_list!(J1, J2, J3, J4, J5);
joint_list!(J1, J2, J3, J4, J5, J6);
joint_list!(J1, J2, J3, J4, J5, J6, J7);
joint_list!(J1, J2, J3, J4, J5, J6, J7, J8);
joint_list!(J1, J2, J3, J4, J5, J6, J7, J8, J9);
joint_list!(J1, J2, J3, J4, J5, J6, J7, J8, J9, J10);
joint_list!(J1, J2, J3, J4, J5, J6, J7, J8, J9, J10, J11);
joint_list!(J1, J2, J3, J4, J5, J6, J7, J8, J9, J10, J11, J12);

/// Two revolute joints.
pub type Rr = (Revolute, Revolute);
/// Three revolute joints.
pub type Rrr = (Revolute, Revolute, Revolute);
/// Three revolute joints and a prismatic one (SCARA, RRRP-2, RRRP-3).
pub type Rrrp = (Revolute, Revolute, Revolute, Prismatic);
/// Prismatic, revolute, prismatic (the SAR).
pub type Prp = (Prismatic, Revolute, Prismatic);
/// Five revolute joints (GE P50).
pub type R5 = (Revolute, Revolute, Revolute, Revolute, Revolute);
/// Six revolute joints (PUMA 560, UR5).
pub type R6 = (Revolute, Revolute, Revolute, Revolute, Revolute, Revolute);
/// Seven revolute joints (Panda, CESAR, K-1207, …).
pub type R7 = (
    Revolute,
    Revolute,
    Revolute,
    Revolute,
    Revolute,
    Revolute,
    Revolute,
);
