//! Robots as types: every frame and every joint space belongs to one robot.
//!
//! A robot is declared in one line, naming its joint list:
//!
//! ```
//! use kinestat::joint::Rrrp;
//! kinestat::robot!(pub Left: Rrrp);
//! kinestat::robot!(pub Right: Rrrp);
//! ```
//!
//! Its link frames are [`Link<Left, I>`] ([`Base<Left>`] is `Link<Left, 0>`) and its joint
//! space is [`Joints<Left>`], so the twists, Jacobians and joint rates of `Left` and `Right`
//! are different types even though their joint lists are equal: what relates two robots is a
//! typed transform between their frames (a [`TwistTransform`](crate::frame::TwistTransform)
//! to a shared [`frame!`](crate::frame!) such as the world). Catalogue arms each have their own
//! robot type ([`crate::catalogue`]), and a chain becomes another robot of the same joints
//! with [`SerialChain::as_robot`](crate::chain::SerialChain::as_robot) (two SCARAs in one cell).
//!
//! ```compile_fail
//! use kinestat::robot::{Base, Link};
//! use kinestat::screw::Twist;
//! kinestat::robot!(pub Left: kinestat::joint::Rrrp);
//! kinestat::robot!(pub Right: kinestat::joint::Rrrp);
//! let _ = Twist::<Link<Left, 2>>::zeros() + Twist::<Link<Right, 2>>::zeros(); // two robots' frames
//! ```
//!
//! The robot adds identity only; the units come from its joint list, whose [`Joint`]s are
//! sealed, so no robot can claim other units for its joints.
//!
//! [`Joint`]: crate::joint::Joint

use core::convert::Infallible;
use core::marker::PhantomData;

use crate::dimension::Dimension;
use crate::frame::Frame;
use crate::joint::{JointKind, JointList};
use crate::space::{Shape, Tag};
use crate::space::{TaggedSpace, Uniform};
use crate::typelevel::list::Component;
use crate::typelevel::logic::Bool;

/// A robot: the identity of a set of link frames and of a joint space, with the joint list
/// that gives the units. Declare one with [`robot!`](crate::robot!).
pub trait Robot: 'static + Sized {
    /// The joints, in order from the base. Its dimensions are the robot's own below, so that
    /// generic code and its errors name them short (`<R as Robot>::Rate`).
    type Joints: JointList<
        Scale = Self::Scale,
        Rate = Self::Rate,
        Acceleration = Self::Acceleration,
        Force = Self::Force,
        Inertia = Self::Inertia,
        Momentum = Self::Momentum,
        Stiffness = Self::Stiffness,
        Damping = Self::Damping,
        JacobianScale = Self::JacobianScale,
        InverseJacobianScale = Self::InverseJacobianScale,
    >;
    crate::joint::scales!(Scale);
    /// The robot's name, written with serialized data (`"Scara"`).
    const NAME: &'static str;
    /// Which side of [`Joints<Self, _>`](Joints) joint forces live on: [`Rates`] when every
    /// joint has the units of the first (an all-revolute arm: the joint space is its own
    /// dual), else [`Forces`]. [`robot!`](crate::robot!) writes it as
    /// [`ForcesSideOf<Self>`]. The choice is made here, once per robot, so that generic
    /// code still knows that the dual of the dual is the joint space.
    type ForcesSide: Side<Dual<Self> = Rates> + SideOf<JointShape<Self>>;
    /// The other side's dual: `Rates` when joint forces are on `Forces`, else `Forces`
    /// (then never used). [`robot!`](crate::robot!) writes it as [`OtherSideOf<Self>`].
    type OtherSide: Side<Dual<Self> = Forces>;
}

/// The units of robot `R`'s joint space, without the robot: its joint list's shape.
pub type JointShape<R> = <<R as Robot>::Joints as JointList>::Shape;

/// [`Robot::ForcesSide`] as [`robot!`](crate::robot!) writes it.
pub type ForcesSideOf<R> = <<JointShape<R> as Shape>::IsUniform as Bool>::Pick<Rates, Forces>;

/// [`Robot::OtherSide`] as [`robot!`](crate::robot!) writes it.
pub type OtherSideOf<R> = <<JointShape<R> as Shape>::IsUniform as Bool>::Pick<Forces, Rates>;

/// Robot `R` has link frame `I`: frames 0 (the base) to `n`, one per joint.
/// [`SerialChain::jacobian::<I>`](crate::chain::SerialChain::jacobian) asks for it, so a frame
/// beyond the arm is a compile error. Every robot has frames 0 and 1, so generic code needs
/// no bound for them; for another frame, bound `R: HasLink<I>`.
#[diagnostic::on_unimplemented(
    message = "`{Self}` has no link frame {I}: its link frames are 0 (the base) to its number of joints",
    label = "no link frame {I} on this arm",
    note = "for a frame chosen at run time, use `SerialChain::link_jacobian(i, q)`"
)]
pub trait HasLink<const I: usize>: Robot {}
#[diagnostic::do_not_recommend]
impl<R: Robot, const I: usize> HasLink<I> for R where R::Joints: crate::joint::HasLinkFrame<I> {}

/// The dimensions of a robot with joint list `$joints` (its joint list's), as
/// [`robot!`](crate::robot!) writes them — for a `Robot` implemented by hand:
///
/// ```
/// use kinestat::joint::{Prismatic, Revolute};
/// use kinestat::robot::{Forces, Robot};
/// enum Arm {}
/// impl Robot for Arm {
///     type Joints = (Revolute, Prismatic);
///     kinestat::robot_scales!((Revolute, Prismatic));
///     const NAME: &'static str = "Arm";
///     type ForcesSide = Forces; // joints of two kinds: forces on their own side
///     type OtherSide = kinestat::robot::Rates;
/// }
/// ```
#[macro_export]
macro_rules! robot_scales {
    ($joints:ty) => {
        type Scale = <$joints as $crate::joint::JointList>::Scale;
        type Rate = <$joints as $crate::joint::JointList>::Rate;
        type Acceleration = <$joints as $crate::joint::JointList>::Acceleration;
        type Force = <$joints as $crate::joint::JointList>::Force;
        type Inertia = <$joints as $crate::joint::JointList>::Inertia;
        type Momentum = <$joints as $crate::joint::JointList>::Momentum;
        type Stiffness = <$joints as $crate::joint::JointList>::Stiffness;
        type Damping = <$joints as $crate::joint::JointList>::Damping;
        type JacobianScale = <$joints as $crate::joint::JointList>::JacobianScale;
        type InverseJacobianScale = <$joints as $crate::joint::JointList>::InverseJacobianScale;
    };
}

/// Declares a robot type with its joint list: `kinestat::robot!(pub Scara: Rrrp);`.
#[macro_export]
macro_rules! robot {
    ($(#[$meta:meta])* $vis:vis $name:ident : $joints:ty) => {
        $(#[$meta])*
        #[derive(Debug)]
        $vis enum $name {}
        impl $crate::robot::Robot for $name {
            type Joints = $joints;
            $crate::robot_scales!($joints);
            const NAME: &'static str = stringify!($name);
            type ForcesSide = $crate::robot::ForcesSideOf<$name>;
            type OtherSide = $crate::robot::OtherSideOf<$name>;
        }
    };
}

/// A robot's joint space is tagged with the robot itself.
impl<R: Robot> Tag for R {
    fn kind() -> &'static str {
        "joints"
    }
    fn write_name(out: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        out.write_str(R::NAME)
    }
    fn is_angle(i: usize) -> bool {
        <R::Joints as JointList>::KINDS.get(i) == Some(&JointKind::Revolute)
    }
}

/// The Denavit–Hartenberg frame attached to link `I` of robot `R` (frame `I` of the seed).
/// Never constructed: a phantom type.
pub struct Link<R, const I: usize> {
    _robot: PhantomData<fn() -> R>,
    _never: Infallible,
}

impl<R: Robot, const I: usize> Tag for Link<R, I> {
    fn write_name(out: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(out, "{} link {I}", R::NAME)
    }
    fn write_identity(out: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(out, "{} link {I}", core::any::type_name::<R>())
    }
}
impl<R: Robot, const I: usize> Frame for Link<R, I> {}

/// The base frame of robot `R`, `Link<R, 0>`.
pub type Base<R> = Link<R, 0>;

/// A frame of robot `R` besides its link frames: a phantom type named after the robot.
macro_rules! robot_frame {
    ($(#[$meta:meta])* $name:ident, $suffix:literal) => {
        $(#[$meta])*
        pub struct $name<R> {
            _robot: PhantomData<fn() -> R>,
            _never: Infallible,
        }

        impl<R: Robot> Tag for $name<R> {
            fn write_name(out: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                write!(out, concat!("{} ", $suffix), R::NAME)
            }
            fn write_identity(out: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                write!(out, concat!("{} ", $suffix), core::any::type_name::<R>())
            }
        }
        impl<R: Robot> Frame for $name<R> {}
    };
}

robot_frame!(
    /// The tool frame of robot `R` (its flange or tool centre point): fixed to the last link
    /// by the chain's tool transform
    /// ([`SerialChain::with_tool`](crate::chain::SerialChain::with_tool)).
    Tool,
    "tool"
);

robot_frame!(
    /// A link frame of robot `R` chosen by its number at run time
    /// ([`SerialChain::link_jacobian`](crate::chain::SerialChain::link_jacobian)): which one
    /// is a value, so its twists and Jacobians meet those of no [`Link<R, I>`].
    AnyLink,
    "link chosen at run time"
);

robot_frame!(
    /// The frame at robot `R`'s tool point with the base's axes — the reference of most
    /// Cartesian controllers (Pinocchio's `LOCAL_WORLD_ALIGNED`): a twist in it is the tool
    /// point's velocity and the angular velocity, both in base coordinates.
    ToolAligned,
    "tool, base axes"
);

/// The shape of robot `R`'s joint space: its joint list's units ([`JointShape<R>`]) with the
/// robot's identity. `Joints<R>` (side [`Rates`]) is where joint positions, rates and
/// accelerations live; its dual, where joint forces live, is `Joints<R>` again for an
/// all-revolute arm and `Joints<R, Forces>` (the inverse units: N·m and N for rad and m)
/// for an arm with joints of different units. Never constructed.
pub struct Joints<R, S = Rates> {
    _robot: PhantomData<fn() -> (R, S)>,
    _never: Infallible,
}

/// A side of a joint space: [`Rates`] or [`Forces`].
pub trait Side: 'static {
    /// The units of this side of a joint space of units `U`.
    type Units<U: Shape>: Shape<Len = U::Len, Count = U::Count>;
    /// The side of the dual space, for robot `R`.
    type Dual<R: Robot>: Side<Dual<R> = Self>;
}

/// Whether a side may hold the joint forces of a joint space of units `U`: [`Forces`] always
/// (the two spaces kept apart), [`Rates`] only for a uniform `U`, whose joint forces have the
/// rates' units up to one scale (N·m per rad/s for every joint of an all-revolute arm). A
/// robot that put the joint forces of a revolute–prismatic arm on the rates' side would make
/// `q̇ · q̇`, `tr M` and the eigenvalues of `M` compile.
#[diagnostic::on_unimplemented(
    message = "joint forces cannot live on the joint rates' side of this robot: its joints do not all have the units of the first",
    label = "`ForcesSide = Rates` needs joints of one kind",
    note = "declare robots with `kinestat::robot!(pub Name: (Revolute, Prismatic, …))`, which chooses the side"
)]
pub trait SideOf<U: Shape>: Side {}
impl<U: Shape> SideOf<U> for Forces {}
// Not recommended, so that the error is the robot's side, not the type-level test behind it.
#[diagnostic::do_not_recommend]
impl<U: Shape> SideOf<U> for Rates where U::IsUniform: OneKindOfJoint {}

/// `True` for a joint space whose joints all have the units of the first: the bound that
/// lets [`Rates`] hold its joint forces ([`SideOf`]).
pub trait OneKindOfJoint: Bool {}
impl OneKindOfJoint for crate::typelevel::logic::True {}

/// The side of a joint space where joint rates live (the joint list's own units).
pub enum Rates {}
/// The side of a joint space where joint forces live when it is not the rates' side.
pub enum Forces {}

impl Side for Rates {
    type Units<U: Shape> = U;
    type Dual<R: Robot> = R::ForcesSide;
}

impl Side for Forces {
    type Units<U: Shape> = U::Dual;
    type Dual<R: Robot> = R::OtherSide;
}

impl<R, S> crate::typelevel::exponent::Sealed for Joints<R, S> {}

impl<R: Robot, S: Side> Shape for Joints<R, S> {
    type Len = <JointShape<R> as Shape>::Len;
    type Count = <JointShape<R> as Shape>::Count;
    type Dual = Joints<R, S::Dual<R>>;
    type Ones = <S::Units<JointShape<R>> as Shape>::Ones;
    type Product = <S::Units<JointShape<R>> as Shape>::Product;
    type IsUniform = <S::Units<JointShape<R>> as Shape>::IsUniform;
    type Identity = Self;
    type Units = S::Units<JointShape<R>>;
    type Vector<D: Dimension> = JointVector<R, D, S>;
    fn exponents(i: usize) -> Option<[i8; 7]> {
        <S::Units<JointShape<R>> as Shape>::exponents(i)
    }
    fn tag() -> Option<crate::space::TagName> {
        Some(crate::space::TagName::of::<R>())
    }
    fn is_angle(i: usize) -> bool {
        R::is_angle(i)
    }
}

impl<R: Robot, S: Side> TaggedSpace for Joints<R, S> {
    type Untagged = S::Units<JointShape<R>>;
}

impl<R: Robot, S: Side, const I: usize> Component<I> for Joints<R, S>
where
    S::Units<JointShape<R>>: Component<I>,
{
    type Dim = <S::Units<JointShape<R>> as Component<I>>::Dim;
}

/// A joint space of all-equal units is uniform: the Euclidean norm of an all-revolute
/// arm's joint rates is consistent (Theorem 5).
#[diagnostic::do_not_recommend]
impl<R: Robot<ForcesSide = Rates>> Uniform for Joints<R> where JointShape<R>: Uniform {}

/// A vector of robot `R`'s joint space of scale `S`: joint positions (`S` the first joint's
/// units), rates, accelerations ([`JointRates<R>`], …) on the side [`Rates`], joint forces
/// on the side of the dual ([`JointForces<R>`]). Every vector of a shape [`Joints<R, J>`]
/// is a `JointVector`; which one the scale says (`JointVector<Scara, AngularVelocity>` for
/// joint rates).
#[repr(transparent)]
pub struct JointVector<R: Robot, S: Dimension, J: Side = Rates>(
    crate::vector::Coordinates<S, Joints<R, J>>,
);
crate::vector::vector_kind!(JointVector<R: Robot, S: Dimension, J: Side>, scale S, shape Joints<R, J>);

/// Joint positions: rad for revolute joints, m for prismatic ones.
pub type JointPositions<R> = JointVector<R, <R as Robot>::Scale>;
/// Joint rates: rad/s and m/s.
pub type JointRates<R> = JointVector<R, <R as Robot>::Rate>;
/// Joint accelerations: rad/s² and m/s².
pub type JointAccelerations<R> = JointVector<R, <R as Robot>::Acceleration>;
/// Joint forces: N·m for revolute joints, N for prismatic ones — the dual of the rates, so
/// `q̇ᵀ τ` is a power.
pub type JointForces<R> = JointVector<R, <R as Robot>::Force, <R as Robot>::ForcesSide>;

/// The scale of robot `R`'s Jacobians: m (per rad) for a revolute-first arm, 1 for a
/// prismatic-first one ([`Joint::JacobianScale`](crate::joint::Joint::JacobianScale)).
pub type JacobianScale<R> = <R as Robot>::JacobianScale;

/// The change-of-units matrix of joint rates `S_q` (eq. 4.27): `α_ω` for a revolute joint,
/// `α_v` for a prismatic one, as the diagonal of a matrix on the joint space.
pub fn joint_scaling<R: Robot>(
    units: &crate::units::UnitSystem,
) -> crate::matrix::MatrixSi<Joints<R>, Joints<R>> {
    use crate::typelevel::storage::MatrixStorage;
    let alpha_v = 1.0 / units.factor([1, 0, -1, 0, 0, 0, 0]);
    let alpha_w = 1.0 / units.factor([0, 0, -1, 0, 0, 0, 0]);
    let kinds = <R::Joints as JointList>::KINDS;
    MatrixStorage::from_fn(|i, j| match (i == j, kinds.get(i)) {
        (true, Some(JointKind::Revolute)) => alpha_w,
        (true, Some(JointKind::Prismatic)) => alpha_v,
        _ => 0.0,
    })
}

/// The number of joints of robot `R`.
pub const fn joint_count<R: Robot>() -> usize {
    <<R::Joints as JointList>::Shape as Shape>::LEN
}
