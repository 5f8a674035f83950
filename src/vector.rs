//! Typed vectors: components in SI, units space `(S, U)` in the type.
//!
//! Every vector has a scale `S` (the units of its first component) and a shape `U` (each
//! component's units divided by the scale), and its kind is chosen by the shape
//! ([`Shape::Vector`]): [`Twist<F, S>`](crate::screw::Twist) for
//! `TwistShape<F>`, [`Wrench<F, S>`](crate::screw::Wrench) for `WrenchShape<F>`,
//! [`JointVector<R, S>`](crate::robot::JointVector) for a robot's joint space, and
//! [`Coordinates<S, U>`] for a shape written as a list. Each kind is a type of its own so
//! that a compile error names it (``expected `Twist<Base>`, found `Wrench<Base>` ``);
//! generic code names any of them [`Vector<S, U>`], and they share the methods and
//! operators below.
//!
//! ```
//! use kinestat::Coordinates;
//! use kinestat::units::{m, s, rad, N};
//! let rates = Coordinates::from_components((1.0 * rad / s, 0.5 * m / s));      // an R-P arm
//! let forces = Coordinates::from_components((2.0 * N * m, 4.0 * N));             // its joint forces
//! assert!((rates.pair(&forces).value_in(N * m / s) - 4.0).abs() < 1e-12);     // power, eq. 1.35
//! ```
//!
//! A Euclidean norm needs uniform units: the joint rates of an R-P arm have none (eq. 3.19).
//!
//! ```compile_fail
//! use kinestat::Coordinates;
//! use kinestat::units::{m, s, rad};
//! let rates = Coordinates::from_components((1.0 * rad / s, 0.5 * m / s));
//! let _ = rates.norm(); // the units of this vector … are not uniform
//! ```
//!
//! A Euclidean dot product needs two vectors of one space, not velocities in two frames:
//!
//! ```compile_fail
//! use kinestat::robot::{Base, Link};
//! use kinestat::{Coordinates, UniformShape};
//! use kinestat::dimension::Velocity;
//! kinestat::robot!(Arm: kinestat::joint::Rrr);
//! let a = Coordinates::<Velocity, UniformShape<3>>::zeros().tagged_with::<Base<Arm>>();
//! let b = Coordinates::<Velocity, UniformShape<3>>::zeros().tagged_with::<Link<Arm, 2>>();
//! let _ = a.dot(&b); // velocities in two frames
//! ```
//!
//! A vector becomes a twist or the joint rates of a robot by [`tagged`](Coordinates::tagged),
//! and only with that space's units:
//!
//! ```
//! use kinestat::joint::{Prismatic, Revolute};
//! use kinestat::robot::JointRates;
//! use kinestat::units::{m, rad, s};
//! kinestat::robot!(Rp: (Revolute, Prismatic));
//! let q_dot: JointRates<Rp> =
//!     kinestat::Coordinates::from_components((1.0 * rad / s, 0.5 * m / s)).tagged();
//! ```
//!
//! ```compile_fail
//! # use kinestat::joint::{Prismatic, Revolute};
//! # use kinestat::robot::JointRates;
//! # use kinestat::units::{m, rad, s};
//! # kinestat::robot!(Rp: (Revolute, Prismatic));
//! let q_dot: JointRates<Rp> = // the joints are in the other order
//!     kinestat::Coordinates::from_components((0.5 * m / s, 1.0 * rad / s)).tagged();
//! ```

use core::marker::PhantomData;

use crate::dimension::{Dimension, Prod, Quantity};
use crate::gates::{Pairing, SameTag, SameUnits, UnitsOf};
use crate::space::{Dual, InFrame, Normalize, Shape, Tag, TaggedSpace, Uniform};
pub use crate::space::{TypedVector, VectorSi};
use crate::typelevel::list::Component;
use crate::typelevel::storage::{Size, VectorStorage};
use crate::units::UnitSystem;

/// The vector of scale `S` in the units space of shape `U`, whichever its kind: a
/// [`Twist<F, S>`](crate::screw::Twist) for `U = TwistShape<F>`, a
/// [`Coordinates<S, U>`] for a list. The name generic code uses.
pub type Vector<S, U> = <U as Shape>::Vector<S>;

/// `[f64; N]` for a vector of shape `U`.
pub type ArraySi<U> = <<U as Shape>::Len as Size>::Array<f64>;

/// A vector of a shape written as a list (`(Dimensionless, Length)`), or of such a list in
/// a frame: component `i` has units `S · Uᵢ`. Twists, wrenches and joint-space vectors are
/// kinds of their own ([`Shape::Vector`]); generic code names any of them `Vector<S, U>`.
/// (A `Coordinates` of a twist's shape is not a twist: the library makes none.)
///
/// ```
/// use kinestat::Coordinates;
/// use kinestat::units::{m, s};
/// // The polynomial coefficients of the fit example: m, m/s, m/s².
/// let x = Coordinates::from_components((3.0 * m, 2.0 * m / s, -1.0 * m / s / s));
/// assert_eq!(x.get::<1>(), 2.0 * m / s);
/// assert_eq!(x.to_string(), "[3 m, 2 m/s, -1 m/s²]");
/// ```
#[repr(transparent)]
pub struct Coordinates<S: Dimension, U: Shape> {
    pub(crate) si: VectorSi<U>,
    pub(crate) space: core::marker::PhantomData<fn() -> S>,
}

/// Building vectors from tuples of quantities: the units space is read off the components.
pub trait Components {
    /// The scale: the dimension of the first component.
    type Scale: Dimension;
    /// The shape: each component's dimension divided by the first's.
    type Shape: Shape;
    /// The SI values.
    fn into_si(self) -> VectorSi<Self::Shape>;
}

macro_rules! components {
    ($n:literal; $($d:ident $q:ident),+) => {
        impl<$($d: Dimension),+> Components for ($(Quantity<$d>,)+)
        where
            components!(@list $($d),+): Normalize,
            <components!(@list $($d),+) as Normalize>::Shape:
                Shape<Len = nalgebra::Const<$n>>,
        {
            type Scale = <components!(@list $($d),+) as Normalize>::Scale;
            type Shape = <components!(@list $($d),+) as Normalize>::Shape;
            #[inline(always)]
            fn into_si(self) -> VectorSi<Self::Shape> {
                let ($($q,)+) = self;
                nalgebra::SVector::<f64, $n>::from([$($q.si()),+])
            }
        }
    };
    (@list $($d:ident),*) => { ($($d,)*) };
}
components!(1; D0 q0);
components!(2; D0 q0, D1 q1);
components!(3; D0 q0, D1 q1, D2 q2);
components!(4; D0 q0, D1 q1, D2 q2, D3 q3);
components!(5; D0 q0, D1 q1, D2 q2, D3 q3, D4 q4);
components!(6; D0 q0, D1 q1, D2 q2, D3 q3, D4 q4, D5 q5);
components!(7; D0 q0, D1 q1, D2 q2, D3 q3, D4 q4, D5 q5, D6 q6);
components!(8; D0 q0, D1 q1, D2 q2, D3 q3, D4 q4, D5 q5, D6 q6, D7 q7);
components!(9; D0 q0, D1 q1, D2 q2, D3 q3, D4 q4, D5 q5, D6 q6, D7 q7, D8 q8);
components!(10; D0 q0, D1 q1, D2 q2, D3 q3, D4 q4, D5 q5, D6 q6, D7 q7, D8 q8, D9 q9);
components!(11; D0 q0, D1 q1, D2 q2, D3 q3, D4 q4, D5 q5, D6 q6, D7 q7, D8 q8, D9 q9, D10 q10);
components!(12; D0 q0, D1 q1, D2 q2, D3 q3, D4 q4, D5 q5, D6 q6, D7 q7, D8 q8, D9 q9, D10 q10, D11 q11);

impl<S: Dimension, U: Shape> Coordinates<S, U> {
    /// From a tuple of quantities, one per component, in any named units; the units space
    /// is inferred (or checked against an annotation).
    #[inline(always)]
    pub fn from_components<T: Components<Scale = S, Shape = U>>(components: T) -> Self {
        Self::from_si(components.into_si())
    }

    /// From SI values held in an nalgebra vector.
    #[inline(always)]
    pub const fn from_si(si: VectorSi<U>) -> Self {
        Coordinates {
            si,
            space: PhantomData,
        }
    }

    /// From SI values held in an array.
    #[inline(always)]
    pub fn from_si_array(values: ArraySi<U>) -> Self {
        Self::from_si(VectorStorage::from_array(values))
    }

    /// From SI values `f(0), f(1), …`: the form generic code uses, where the number of
    /// components is a type.
    #[inline(always)]
    pub fn from_si_fn(f: impl FnMut(usize) -> f64) -> Self {
        Self::from_si_array(U::Len::array_from_fn(f))
    }

    /// The zero vector.
    #[inline(always)]
    pub fn zeros() -> Self {
        Self::from_si(VectorStorage::zeros())
    }

    /// From bare numbers given in a coherent unit system: an escape hatch, like
    /// [`Coordinates::from_si`] — nothing checks where the numbers came from.
    pub fn from_numbers_in(units: &UnitSystem, values: ArraySi<U>) -> Self {
        let mut si: VectorSi<U> = VectorStorage::from_array(values);
        for (i, v) in si.as_mut_slice().iter_mut().enumerate() {
            if let Some(e) = Self::component_exponents(i) {
                *v *= units.factor(e);
            }
        }
        Self::from_si(si)
    }

    /// The exponents of component `i`'s dimension, if there is one.
    pub fn component_exponents(i: usize) -> Option<[i8; 7]> {
        component_exponents::<S, U>(i)
    }

    /// The number of components.
    pub const LEN: usize = U::LEN;

    /// The SI values, as nalgebra's vector: the explicit way out of the typed world.
    #[inline(always)]
    pub const fn as_si(&self) -> &VectorSi<U> {
        &self.si
    }

    /// The SI values as a slice, component 0 first: readable in code generic over the space,
    /// where [`Coordinates::as_si`]'s nalgebra type is not named.
    ///
    /// ```
    /// use kinestat::{catalogue::Panda, robot::JointPositions};
    /// fn largest<R: kinestat::robot::Robot>(q: &JointPositions<R>) -> f64 {
    ///     q.as_si_slice().iter().fold(0.0, |m, x| x.abs().max(m))
    /// }
    /// assert_eq!(largest(&JointPositions::<Panda>::from_si_array([0.1, -0.7, 0.0, -2.0, 0.0, 1.5, 0.0])), 2.0);
    /// ```
    #[inline(always)]
    pub fn as_si_slice(&self) -> &[f64] {
        self.si.as_slice()
    }

    /// The SI values, by value.
    #[inline(always)]
    pub fn into_si(self) -> VectorSi<U> {
        self.si
    }

    /// The SI values as an array.
    #[inline(always)]
    pub fn to_si_array(&self) -> ArraySi<U> {
        self.si.to_array()
    }

    /// The same vector in a tagged space — a frame, a robot's joint space — of the same
    /// units: how a vector built by [`Coordinates::from_components`] becomes a twist in
    /// frame `F` or the joint rates of robot `R`. The kind `T` is inferred from the
    /// annotation; units other than its space's do not compile (see the module's examples).
    #[inline(always)]
    pub fn tagged<T>(self) -> T
    where
        T: TypedVector<Scale = S>,
        T::Shape: TaggedSpace,
        U: UnitsOf<<T::Shape as TaggedSpace>::Untagged>,
    {
        T::from_si(self.si)
    }

    /// The same vector with its own units, tagged with `T` (a frame): for shapes that have
    /// no named tagged space, such as three velocities in a frame. Twists, wrenches and
    /// joint vectors are tagged with [`Coordinates::tagged`] into `TwistShape<F>`,
    /// `Joints<R>`, ….
    ///
    /// ```
    /// use kinestat::dimension::Velocity;
    /// use kinestat::{Coordinates, UniformShape};
    /// kinestat::frame!(Base);
    /// let v = Coordinates::<Velocity, UniformShape<3>>::zeros().tagged_with::<Base>();
    /// assert_eq!(v.untagged(), Coordinates::zeros());
    /// ```
    #[inline(always)]
    pub fn tagged_with<T: Tag>(self) -> Coordinates<S, InFrame<T, U>> {
        Coordinates::from_si(self.si)
    }

    /// The same vector without its tag (frame or joint list): the explicit way to forget
    /// which frame a twist is expressed in.
    #[inline(always)]
    pub fn untagged(self) -> Vector<S, U::Untagged>
    where
        U: TaggedSpace,
    {
        TypedVector::from_si(self.si)
    }

    /// Whether every component is finite.
    pub fn is_finite(&self) -> bool {
        self.si.as_slice().iter().all(|v| v.is_finite())
    }

    /// Component `I` as a quantity of its own dimension `S · Uᵢ`.
    #[inline(always)]
    pub fn get<const I: usize>(&self) -> Quantity<Prod<S, <U as Component<I>>::Dim>>
    where
        U: Component<I>,
    {
        Quantity::from_si(self.si.as_slice().get(I).copied().unwrap_or(f64::NAN))
    }

    /// Sets component `I`.
    #[inline(always)]
    pub fn set<const I: usize>(&mut self, value: Quantity<Prod<S, <U as Component<I>>::Dim>>)
    where
        U: Component<I>,
    {
        if let Some(c) = self.si.as_mut_slice().get_mut(I) {
            *c = value.si();
        }
    }

    /// The components as bare numbers in a coherent unit system (e.g. millimetres): an
    /// escape hatch, like [`Coordinates::as_si`] — the numbers no longer say what they are.
    pub fn numbers_in(&self, units: &UnitSystem) -> ArraySi<U> {
        let mut out = self.si;
        for (i, v) in out.as_mut_slice().iter_mut().enumerate() {
            if let Some(e) = Self::component_exponents(i) {
                *v /= units.factor(e);
            }
        }
        out.to_array()
    }

    /// The pairing `⟨x, y⟩ = xᵀy` with a vector of the dual space: power for a twist and a
    /// wrench (eq. 1.35), work for joint rates and joint forces.
    #[inline(always)]
    pub fn pair<V: TypedVector>(&self, y: &V) -> Quantity<Prod<S, V::Scale>>
    where
        V::Shape: Pairing<Dual<U>>,
    {
        Quantity::from_si(si_dot(self.si.as_slice(), y.as_si().as_slice()))
    }

    /// Euclidean dot product; only for uniform units (Theorem 5, 6) and two vectors of one
    /// space: the same frame or the same robot's joint space.
    #[inline(always)]
    pub fn dot<V: TypedVector>(&self, y: &V) -> Quantity<Prod<S, V::Scale>>
    where
        U: Uniform,
        <V::Shape as Shape>::Identity: SameTag<U::Identity>,
        <V::Shape as Shape>::Units: SameUnits<U::Units>,
    {
        Quantity::from_si(si_dot(self.si.as_slice(), y.as_si().as_slice()))
    }

    /// Squared Euclidean norm; only for uniform units.
    #[inline(always)]
    pub fn norm_squared(&self) -> Quantity<Prod<S, S>>
    where
        U: Uniform,
    {
        Quantity::from_si(self.si.dot(&self.si))
    }

    /// Euclidean norm; only for uniform units: a twist or the joint rates of an R-P arm
    /// have none (eq. 3.19). Right wherever the norm is an `f64`: where the sum of squares
    /// leaves the normal range (entries beyond 1e154 or below 1e-154), it is summed again on
    /// the entries scaled by a power of two.
    #[inline(always)]
    pub fn norm(&self) -> Quantity<S>
    where
        U: Uniform,
    {
        Quantity::from_si(crate::kernels::euclidean_norm(self.si.as_slice()))
    }
}

impl<S: Dimension, U: Shape> TypedVector for Coordinates<S, U> {
    type Scale = S;
    type Shape = U;
    #[inline(always)]
    fn from_si(si: VectorSi<U>) -> Self {
        Coordinates::from_si(si)
    }
    #[inline(always)]
    fn as_si(&self) -> &VectorSi<U> {
        &self.si
    }
}

/// The operators of a kind of vector `$name<…>` of scale `$s` and shape `$shape`, written
/// once over [`TypedVector`]; the methods are [`Coordinates`]'s, which the other kinds
/// dereference to.
macro_rules! vector_operators {
    ($name:ident<$($p:ident: $b:path),*>, scale $s:ident, shape $shape:ty) => {
        impl<$($p: $b),*> $crate::space::Operand for $name<$($p),*> {
            type Scale = $s;
            type Rows = $shape;
            type Columns = $crate::space::NoColumns;
            #[inline(always)]
            fn storage(&self) -> &$crate::space::VectorSi<$shape> {
                $crate::space::TypedVector::as_si(self)
            }
        }

        /// `A x` needs the matrix's columns to be the vector's shape (eq. 2.6–2.8).
        impl<$($p: $b,)* C: $crate::space::Shape> $crate::space::RightFactor<C> for $name<$($p),*>
        where
            $shape: $crate::gates::ActsOn<C>,
        {
        }

        impl<$($p: $b),*> Clone for $name<$($p),*> {
            #[inline(always)]
            fn clone(&self) -> Self {
                *self
            }
        }
        impl<$($p: $b),*> Copy for $name<$($p),*> {}

        impl<$($p: $b),*> PartialEq for $name<$($p),*> {
            fn eq(&self, other: &Self) -> bool {
                $crate::space::TypedVector::as_si(self) == $crate::space::TypedVector::as_si(other)
            }
        }

        impl<$($p: $b,)* V: $crate::space::TypedVector> core::ops::Add<V> for $name<$($p),*>
        where
            V::Scale: $crate::gates::SameScale<$s>,
            V::Shape: $crate::gates::SameSpace<$shape>,
        {
            type Output = Self;
            #[inline(always)]
            fn add(self, rhs: V) -> Self {
                $crate::space::TypedVector::from_si(
                    $crate::space::TypedVector::into_si(self) + rhs.into_si(),
                )
            }
        }

        impl<$($p: $b,)* V: $crate::space::TypedVector> core::ops::Sub<V> for $name<$($p),*>
        where
            V::Scale: $crate::gates::SameScale<$s>,
            V::Shape: $crate::gates::SameSpace<$shape>,
        {
            type Output = Self;
            #[inline(always)]
            fn sub(self, rhs: V) -> Self {
                $crate::space::TypedVector::from_si(
                    $crate::space::TypedVector::into_si(self) - rhs.into_si(),
                )
            }
        }

        impl<$($p: $b,)* V: $crate::space::TypedVector> core::ops::AddAssign<V> for $name<$($p),*>
        where
            V::Scale: $crate::gates::SameScale<$s>,
            V::Shape: $crate::gates::SameSpace<$shape>,
        {
            #[inline(always)]
            fn add_assign(&mut self, rhs: V) {
                *self = *self + rhs;
            }
        }

        impl<$($p: $b,)* V: $crate::space::TypedVector> core::ops::SubAssign<V> for $name<$($p),*>
        where
            V::Scale: $crate::gates::SameScale<$s>,
            V::Shape: $crate::gates::SameSpace<$shape>,
        {
            #[inline(always)]
            fn sub_assign(&mut self, rhs: V) {
                *self = *self - rhs;
            }
        }

        /// The sum of vectors of one space (`twists.into_iter().sum()`), zero for none.
        impl<$($p: $b),*> core::iter::Sum for $name<$($p),*> {
            fn sum<I: Iterator<Item = Self>>(iter: I) -> Self {
                iter.fold($crate::space::TypedVector::zeros(), |a: Self, b| a + b)
            }
        }

        impl<'a, $($p: $b),*> core::iter::Sum<&'a $name<$($p),*>> for $name<$($p),*> {
            fn sum<I: Iterator<Item = &'a Self>>(iter: I) -> Self {
                iter.fold($crate::space::TypedVector::zeros(), |a: Self, b| a + *b)
            }
        }

        impl<$($p: $b),*> core::ops::Neg for $name<$($p),*> {
            type Output = Self;
            #[inline(always)]
            fn neg(self) -> Self {
                $crate::space::TypedVector::from_si(-$crate::space::TypedVector::into_si(self))
            }
        }

        impl<$($p: $b),*> core::ops::Mul<f64> for $name<$($p),*> {
            type Output = Self;
            #[inline(always)]
            fn mul(self, k: f64) -> Self {
                $crate::space::TypedVector::from_si($crate::space::TypedVector::into_si(self) * k)
            }
        }

        impl<$($p: $b),*> core::ops::Div<f64> for $name<$($p),*> {
            type Output = Self;
            #[inline(always)]
            fn div(self, k: f64) -> Self {
                $crate::space::TypedVector::from_si(
                    $crate::space::TypedVector::into_si(self) * (1.0 / k),
                )
            }
        }

        impl<$($p: $b),*> core::ops::Mul<$name<$($p),*>> for f64 {
            type Output = $name<$($p),*>;
            #[inline(always)]
            fn mul(self, x: $name<$($p),*>) -> $name<$($p),*> {
                $crate::space::TypedVector::from_si($crate::space::TypedVector::into_si(x) * self)
            }
        }

        impl<$($p: $b,)* D: $crate::dimension::Dimension>
            core::ops::Mul<$crate::dimension::Quantity<D>> for $name<$($p),*>
        {
            type Output = $crate::vector::Vector<$crate::dimension::Prod<$s, D>, $shape>;
            #[inline(always)]
            fn mul(self, k: $crate::dimension::Quantity<D>) -> Self::Output {
                $crate::space::TypedVector::from_si(
                    $crate::space::TypedVector::into_si(self) * k.si(),
                )
            }
        }

        impl<$($p: $b,)* D: $crate::dimension::Dimension>
            core::ops::Div<$crate::dimension::Quantity<D>> for $name<$($p),*>
        {
            type Output = $crate::vector::Vector<$crate::dimension::Quot<$s, D>, $shape>;
            #[inline(always)]
            fn div(self, k: $crate::dimension::Quantity<D>) -> Self::Output {
                $crate::space::TypedVector::from_si(
                    $crate::space::TypedVector::into_si(self) * (1.0 / k.si()),
                )
            }
        }

        impl<$($p: $b,)* D: $crate::dimension::Dimension> core::ops::Mul<$name<$($p),*>>
            for $crate::dimension::Quantity<D>
        {
            // `k x` has the scale of `x k`, written with the vector's scale first so that
            // generic code reduces it with the bounds of that scale (a joint list's rate times
            // a frequency is its acceleration).
            type Output = $crate::vector::Vector<$crate::dimension::Prod<$s, D>, $shape>;
            #[inline(always)]
            fn mul(self, x: $name<$($p),*>) -> Self::Output {
                $crate::space::TypedVector::from_si(
                    $crate::space::TypedVector::into_si(x) * self.si(),
                )
            }
        }

        impl<$($p: $b),*> core::fmt::Display for $name<$($p),*> {
            /// `[1 m/s, 0 m/s, 0 m/s, 0.5 rad/s, 0 rad/s, 0 rad/s]`: each component with
            /// its units, formatted as a `Quantity` is (precision, sign, width apply to each).
            fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                $crate::vector::write_components::<$s, $shape>(
                    f,
                    $crate::typelevel::storage::VectorStorage::as_slice(
                        $crate::space::TypedVector::as_si(self),
                    ),
                    $crate::units::Notation::Readable,
                )
            }
        }

        impl<$($p: $b),*> core::fmt::LowerExp for $name<$($p),*> {
            /// Each component in scientific notation (`{:e}`, `{:.3e}`).
            fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                $crate::vector::write_components::<$s, $shape>(
                    f,
                    $crate::typelevel::storage::VectorStorage::as_slice(
                        $crate::space::TypedVector::as_si(self),
                    ),
                    $crate::units::Notation::LowerExp,
                )
            }
        }

        impl<$($p: $b),*> core::fmt::Debug for $name<$($p),*> {
            fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                write!(f, stringify!($name))?;
                core::fmt::Display::fmt(self, f)
            }
        }
    };
}
pub(crate) use vector_operators;

vector_operators!(Coordinates<S: Dimension, U: Shape>, scale S, shape U);

/// A kind of vector of its own name, `$name<…>`, holding the [`Coordinates`] of its shape:
/// its constructors, its operators, and [`Coordinates`]'s methods by dereference (so that
/// each method and its rule are written, and reported, once).
macro_rules! vector_kind {
    ($name:ident<$($p:ident: $b:path),*>, scale $s:ident, shape $shape:ty) => {
        impl<$($p: $b),*> $name<$($p),*> {
            /// From SI values held in an nalgebra vector.
            #[inline(always)]
            pub const fn from_si(si: $crate::space::VectorSi<$shape>) -> Self {
                $name($crate::vector::Coordinates::from_si(si))
            }

            /// From SI values held in an array.
            #[inline(always)]
            pub fn from_si_array(values: $crate::vector::ArraySi<$shape>) -> Self {
                $name($crate::vector::Coordinates::from_si_array(values))
            }

            /// From SI values `f(0), f(1), …`: the form generic code uses, where the number
            /// of components is a type.
            #[inline(always)]
            pub fn from_si_fn(f: impl FnMut(usize) -> f64) -> Self {
                $name($crate::vector::Coordinates::from_si_fn(f))
            }

            /// The zero vector.
            #[inline(always)]
            pub fn zeros() -> Self {
                $name($crate::vector::Coordinates::zeros())
            }

            /// From bare numbers given in a coherent unit system: an escape hatch — nothing
            /// checks where the numbers came from.
            pub fn from_numbers_in(
                units: &$crate::units::UnitSystem,
                values: $crate::vector::ArraySi<$shape>,
            ) -> Self {
                $name($crate::vector::Coordinates::from_numbers_in(units, values))
            }

            /// The exponents of component `i`'s dimension, if there is one.
            pub fn component_exponents(i: usize) -> Option<[i8; 7]> {
                $crate::vector::component_exponents::<$s, $shape>(i)
            }

            /// The number of components.
            pub const LEN: usize = <$shape as $crate::space::Shape>::LEN;
        }

        /// The methods of every vector ([`Coordinates`](crate::Coordinates)'s).
        impl<$($p: $b),*> core::ops::Deref for $name<$($p),*> {
            type Target = $crate::vector::Coordinates<$s, $shape>;
            #[inline(always)]
            fn deref(&self) -> &Self::Target {
                &self.0
            }
        }

        impl<$($p: $b),*> core::ops::DerefMut for $name<$($p),*> {
            #[inline(always)]
            fn deref_mut(&mut self) -> &mut Self::Target {
                &mut self.0
            }
        }

        impl<$($p: $b),*> $crate::space::TypedVector for $name<$($p),*> {
            type Scale = $s;
            type Shape = $shape;
            #[inline(always)]
            fn from_si(si: $crate::space::VectorSi<$shape>) -> Self {
                Self::from_si(si)
            }
            #[inline(always)]
            fn as_si(&self) -> &$crate::space::VectorSi<$shape> {
                self.0.as_si()
            }
        }

        $crate::vector::vector_operators!($name<$($p: $b),*>, scale $s, shape $shape);
    };
}
pub(crate) use vector_kind;

/// The exponents of component `i` of a vector of scale `S` and shape `U`.
pub(crate) fn component_exponents<S: Dimension, U: Shape>(i: usize) -> Option<[i8; 7]> {
    U::exponents(i).map(|e| add_exponents(e, S::EXPONENTS))
}

/// `[1 m/s, 0 m/s, …]`: the components of a vector of scale `S` and shape `U`.
pub(crate) fn write_components<S: Dimension, U: Shape>(
    f: &mut core::fmt::Formatter<'_>,
    si: &[f64],
    notation: crate::units::Notation,
) -> core::fmt::Result {
    write!(f, "[")?;
    for (i, v) in si.iter().enumerate() {
        if i > 0 {
            write!(f, ", ")?;
        }
        let e = component_exponents::<S, U>(i).unwrap_or([0; 7]);
        crate::units::write_value(f, *v, crate::units::symbol(e), notation)?;
    }
    write!(f, "]")
}

/// `Σ aᵢ bᵢ` of two SI slices: the pairing and the Euclidean dot share it; only their type
/// rules differ.
#[inline(always)]
pub(crate) fn si_dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

pub(crate) fn add_exponents(a: [i8; 7], b: [i8; 7]) -> [i8; 7] {
    let mut out = a;
    for (o, e) in out.iter_mut().zip(b) {
        *o = o.saturating_add(e);
    }
    out
}
