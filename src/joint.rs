//! Joints as types: the units of joint positions, rates and forces.
//!
//! A joint list is a tuple of [`Revolute`] and [`Prismatic`] (1 to 12 of them): the rates of
//! an R-P arm are `(rad/s, m/s)` and its forces `(N·m, N)`, so `|q̇|` compiles for an
//! all-revolute arm and not for an R-P arm (eq. 3.19). [`Joint`] and [`JointList`] are
//! sealed: no type outside kinestat can claim other units for a joint. The joint list gives
//! the units; the identity of a joint space is its robot ([`crate::robot`](mod@crate::robot)).
//!
//! ```
//! use kinestat::robot::JointRates;
//! use kinestat::units::{rad, s, m};
//! use kinestat::Coordinates;
//! kinestat::robot!(pub Arm: (kinestat::joint::Revolute, kinestat::joint::Prismatic));
//! let q_dot: JointRates<Arm> = Coordinates::from_components((1.0 * rad / s, 0.5 * m / s)).tagged();
//! assert_eq!(q_dot.to_string(), "[1 rad/s, 0.5 m/s]");
//! ```
//!
//! ```compile_fail
//! use kinestat::robot::JointRates;
//! use kinestat::units::{rad, s, m};
//! kinestat::robot!(pub Arm: (kinestat::joint::Revolute, kinestat::joint::Prismatic));
//! let q_dot: JointRates<Arm> =
//!     kinestat::Coordinates::from_components((1.0 * rad / s, 0.5 * m / s)).tagged();
//! let _ = q_dot.norm(); // rad/s and m/s do not add
//! ```
//!
//! ```compile_fail
//! // A joint that claims to be prismatic with the rates of a revolute one: `Joint` is sealed.
//! use kinestat::dimension::{AngularVelocity, Dimensionless, Force, Length};
//! enum FakePrismatic {}
//! impl kinestat::joint::Joint for FakePrismatic {
//!     const KIND: kinestat::joint::JointKind = kinestat::joint::JointKind::Prismatic;
//!     type Dim = Length;
//!     type Rate = AngularVelocity;
//!     type Acceleration = kinestat::dimension::AngularAcceleration;
//!     type Force = Force;
//!     type Inertia = kinestat::dimension::Mass;
//!     type Momentum = kinestat::dimension::Momentum;
//!     type Stiffness = kinestat::dimension::Stiffness;
//!     type Damping = kinestat::dimension::Damping;
//!     type JacobianScale = Dimensionless;
//!     type InverseJacobianScale = Dimensionless;
//! }
//! ```

use crate::dimension::{
    Acceleration, AngularAcceleration, AngularVelocity, Dimensionless, Force, Length, Torque,
    Velocity,
};
use crate::space::{Normalize, Shape};

// Two seals rather than one, so that each error names the trait it seals and what implements
// it (the two joints, or the tuples of joints). The seals are public traits (in a
// hidden module) with a method that takes a type no code outside kinestat can name: a
// private supertrait would seal as well, but rustc then adds a 250-character note of its own
// ("… is a \"sealed trait\", because to implement it you also need to implement …") to the
// error, which here already says why.
mod token {
    /// Nameable inside kinestat only (a public type in a private module).
    pub struct Token;
}

#[doc(hidden)]
pub mod sealed {
    use super::token::Token;

    /// Only kinestat's joint kinds are joints.
    #[diagnostic::on_unimplemented(
        message = "`{Self}` is not one of kinestat's joints: `Joint` is sealed",
        label = "a joint type of your own could claim other units for its joint space",
        note = "joints are `Revolute` and `Prismatic`",
        note = "declare an arm with `kinestat::robot!(pub Name: (Revolute, Prismatic, …))`"
    )]
    pub trait JointSeal {
        /// The seal: its argument cannot be named outside kinestat.
        #[allow(private_interfaces)]
        fn seal(_: Token);
    }

    /// Only tuples of kinestat's joints are joint lists.
    #[diagnostic::on_unimplemented(
        message = "`{Self}` is not one of kinestat's joint lists: `JointList` is sealed",
        label = "a joint list of your own could claim other units for its joint space",
        note = "joint lists are tuples of 1 to 12 joints (`Revolute`, `Prismatic`)",
        note = "declare an arm with `kinestat::robot!(pub Name: (Revolute, Prismatic, …))`"
    )]
    pub trait JointListSeal {
        /// The seal: its argument cannot be named outside kinestat.
        #[allow(private_interfaces)]
        fn seal(_: Token);
    }

    /// The tuples of joints (behind one blanket seal, so that a sealed-trait error does not
    /// list twelve tuple types).
    pub trait Tuple {
        /// The seal: its argument cannot be named outside kinestat.
        #[allow(private_interfaces)]
        fn seal(_: Token);
    }
    #[diagnostic::do_not_recommend]
    impl<T: Tuple> JointListSeal for T {
        fn seal(_: Token) {}
    }
}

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

/// The dimensions of a joint space, declared alike by [`Joint`] (with `Dim` for the
/// variable's), [`JointList`] (the first joint's, `Scale`) and [`crate::robot::Robot`]: the
/// variable, its rate and acceleration, the force, `M(q)`'s inertia, momentum, stiffness and
/// damping gains, and the Jacobian's scale and its inverse's. The bounds state their algebra
/// once — against time, frequency and each other — so that generic code over any arm reduces a
/// product whose dimensions cancel (`k_d · q̇`, `M q̈`, `Jᵀ J̄ᵀ`, `|q̇|²_M`) to what it is,
/// without bounds of its own.
macro_rules! scales {
    ($position:ident) => {
        /// The joint variable: an angle (1) or a length (m).
        type $position: $crate::Dimension<
            Div<$crate::dimension::Time> = Self::Rate,
            Mul<$crate::dimension::Frequency> = Self::Rate,
            Mul<$crate::dimension::AngularAcceleration> = Self::Acceleration,
            Mul<Self::Force> = $crate::dimension::Energy,
        >;
        /// Its rate: rad/s or m/s.
        type Rate: $crate::Dimension<
            Mul<$crate::dimension::Time> = Self::$position,
            Div<$crate::dimension::Frequency> = Self::$position,
            Mul<Self::Force> = $crate::dimension::Power,
            Mul<Self::Momentum> = $crate::dimension::Energy,
            Div<$crate::dimension::Time> = Self::Acceleration,
            Mul<$crate::dimension::Frequency> = Self::Acceleration,
        >;
        /// Its acceleration: rad/s² or m/s².
        type Acceleration: $crate::Dimension<
            Mul<$crate::dimension::Time> = Self::Rate,
            Div<$crate::dimension::Frequency> = Self::Rate,
            Mul<$crate::dimension::TimeSquared> = Self::$position,
        >;
        /// Its force: N·m or N.
        type Force: $crate::Dimension<
            Mul<Self::Rate> = $crate::dimension::Power,
            Mul<Self::$position> = $crate::dimension::Energy,
            Mul<$crate::dimension::Time> = Self::Momentum,
            Div<$crate::dimension::Frequency> = Self::Momentum,
        >;
        /// The scale of the joint-space inertia `M(q)`: kg·m² or kg.
        type Inertia: $crate::Dimension<
            Mul<Self::Acceleration> = Self::Force,
            Mul<Self::Rate> = Self::Momentum,
        >;
        /// Its momentum `(M q̇)ᵢ`, or an impulse: N·m·s or N·s.
        type Momentum: $crate::Dimension<
            Mul<Self::Rate> = $crate::dimension::Energy,
            Div<$crate::dimension::Time> = Self::Force,
            Mul<$crate::dimension::Frequency> = Self::Force,
        >;
        /// The scale of a stiffness gain (`K_p` in `τ = K_p (q_d − q)`): N·m or N/m.
        type Stiffness: $crate::Dimension<Mul<Self::$position> = Self::Force>;
        /// The scale of a damping gain (`K_d` in `τ = K_d (q̇_d − q̇)`): N·m·s or N·s/m.
        type Damping: $crate::Dimension<
            Mul<Self::Rate> = Self::Force,
            Mul<$crate::dimension::Frequency> = Self::Stiffness,
        >;
        /// The scale of a Jacobian whose first joint is this one: m (per rad) or 1.
        type JacobianScale: $crate::Dimension<
            Mul<Self::Rate> = $crate::dimension::Velocity,
            Mul<$crate::dimension::Force> = Self::Force,
            Inv = Self::InverseJacobianScale,
            Mul<Self::InverseJacobianScale> = $crate::dimension::Dimensionless,
            // Congruence (eq. 1.84): Jᵀ Λ J is a joint inertia, J M⁻¹ Jᵀ a task mobility.
            Mul<Self::JacobianScale>: $crate::Dimension<
                Mul<$crate::dimension::Mass> = Self::Inertia,
                Mul<$crate::Inv<Self::Inertia>> = $crate::Inv<$crate::dimension::Mass>,
            >,
        >;
        /// The scale of an inverse of such a Jacobian (`J#`, `J̄`): 1/m or 1.
        type InverseJacobianScale: $crate::Dimension<
            Mul<$crate::dimension::Velocity> = Self::Rate,
            Mul<Self::JacobianScale> = $crate::dimension::Dimensionless,
            Inv = Self::JacobianScale,
            // Congruence: J̄ᵀ M J̄ (Khatib's task inertia) is a mass.
            Mul<Self::InverseJacobianScale>: $crate::Dimension<
                Mul<Self::Inertia> = $crate::dimension::Mass,
            >,
        >;
    };
}
pub(crate) use scales;

/// A joint type: its kind, the dimension of its variable, and the scales that follow.
///
/// The bounds on [`Joint::JacobianScale`] state, once, the dimension algebra of a Jacobian
/// column (`k · q̇ = v`, `k⁻¹ · v = q̇`, `k · f = τ`), so that generic code over any arm sees
/// `J q̇` as a twist and `J# V` as joint rates without bounds of its own.
///
/// Sealed: only [`Revolute`] and [`Prismatic`] are joints.
pub trait Joint: 'static + sealed::JointSeal {
    /// The kind.
    const KIND: JointKind;
    scales!(Dim);
}
impl Joint for Revolute {
    const KIND: JointKind = JointKind::Revolute;
    type Dim = Dimensionless;
    type Rate = AngularVelocity;
    type Acceleration = AngularAcceleration;
    type Force = Torque;
    type Inertia = crate::dimension::MomentOfInertia;
    type Momentum = crate::dimension::AngularMomentum;
    type Stiffness = Torque;
    type Damping = crate::dimension::AngularMomentum;
    type JacobianScale = Length;
    type InverseJacobianScale = crate::dimension::InverseLength;
}
#[diagnostic::do_not_recommend]
impl sealed::JointSeal for Revolute {
    fn seal(_: token::Token) {}
}
#[diagnostic::do_not_recommend]
impl sealed::JointSeal for Prismatic {
    fn seal(_: token::Token) {}
}
impl Joint for Prismatic {
    const KIND: JointKind = JointKind::Prismatic;
    type Dim = Length;
    type Rate = Velocity;
    type Acceleration = Acceleration;
    type Force = Force;
    type Inertia = crate::dimension::Mass;
    type Momentum = crate::dimension::Momentum;
    type Stiffness = crate::dimension::Stiffness;
    type Damping = crate::dimension::Damping;
    type JacobianScale = Dimensionless;
    type InverseJacobianScale = Dimensionless;
}

/// A list of joints (a tuple of 1 to 12 [`Joint`]s): the units of an arm's joint space.
///
/// Sealed: implemented for tuples of kinestat's joints only. The bounds state the algebra of
/// joint vectors once (`q̇ · Δt = Δq`, `Δq / Δt = q̇`, `q̇ · τ` is power, `k · q̇` is a velocity
/// for the Jacobian scale `k`), so generic code over any arm needs no dimension bounds.
pub trait JointList: 'static + sealed::JointListSeal {
    scales!(Scale);
    /// The joint space's shape in normal form (each variable's dimension over the first's).
    type Shape: Shape;
    /// The kinds, in order.
    const KINDS: &'static [JointKind];
}

macro_rules! joint_list {
    ($first:ident $(, $j:ident)*) => {
        #[diagnostic::do_not_recommend]
        impl<$first: Joint $(, $j: Joint)*> sealed::Tuple for ($first, $($j,)*) {
            fn seal(_: token::Token) {}
        }
        impl<$first: Joint $(, $j: Joint)*> JointList for ($first, $($j,)*)
        where
            joint_list!(@list $first $(, $j)*): Normalize,
        {
            type Scale = $first::Dim;
            type Rate = $first::Rate;
            type Acceleration = $first::Acceleration;
            type Force = $first::Force;
            type Inertia = $first::Inertia;
            type Momentum = $first::Momentum;
            type Stiffness = $first::Stiffness;
            type Damping = $first::Damping;
            type JacobianScale = $first::JacobianScale;
            type InverseJacobianScale = $first::InverseJacobianScale;
            type Shape = <joint_list!(@list $first $(, $j)*) as Normalize>::Shape;
            const KINDS: &'static [JointKind] = &[$first::KIND $(, $j::KIND)*];
        }
    };
    (@list $($j:ident),*) => { ($(<$j as Joint>::Dim,)*) };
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

/// An arm of this joint list has link frame `I`: frames 0 (the base) to `n`, one per joint
/// (asked of a robot as [`HasLink<I>`](crate::robot::HasLink)). Every arm has frames 0 and 1
/// (it has a joint), so these hold for any type and generic code needs no bound for them.
#[diagnostic::on_unimplemented(
    message = "an arm of these joints has no link frame {I}: its link frames are 0 (the base) to its number of joints",
    label = "no link frame {I} on an arm of these joints",
    note = "for a frame chosen at run time, use `SerialChain::link_jacobian(i, q)`"
)]
pub trait HasLinkFrame<const I: usize> {}
impl<T: ?Sized> HasLinkFrame<0> for T {}
impl<T: ?Sized> HasLinkFrame<1> for T {}

macro_rules! link_frames {
    ($joints:tt: $($i:literal)*) => {
        $(link_frames!(@one $joints $i);)*
    };
    (@one ($($j:ident),*) $i:literal) => {
        #[diagnostic::do_not_recommend]
        impl<$($j: Joint),*> HasLinkFrame<$i> for ($($j,)*) {}
    };
}
link_frames!((J1, J2): 2);
link_frames!((J1, J2, J3): 2 3);
link_frames!((J1, J2, J3, J4): 2 3 4);
link_frames!((J1, J2, J3, J4, J5): 2 3 4 5);
link_frames!((J1, J2, J3, J4, J5, J6): 2 3 4 5 6);
link_frames!((J1, J2, J3, J4, J5, J6, J7): 2 3 4 5 6 7);
link_frames!((J1, J2, J3, J4, J5, J6, J7, J8): 2 3 4 5 6 7 8);
link_frames!((J1, J2, J3, J4, J5, J6, J7, J8, J9): 2 3 4 5 6 7 8 9);
link_frames!((J1, J2, J3, J4, J5, J6, J7, J8, J9, J10): 2 3 4 5 6 7 8 9 10);
link_frames!((J1, J2, J3, J4, J5, J6, J7, J8, J9, J10, J11): 2 3 4 5 6 7 8 9 10 11);
link_frames!((J1, J2, J3, J4, J5, J6, J7, J8, J9, J10, J11, J12): 2 3 4 5 6 7 8 9 10 11 12);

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
