//! Layer 1: dimensions and quantities.
//!
//! A [`Quantity<D>`] is an `f64` in SI base units tagged with its dimension `D`. Quantities
//! of equal dimension add, subtract and compare; any two multiply and divide, and the
//! dimension of the result is computed by the compiler; `sqrt` exists only where every
//! exponent is even.
//!
//! ```
//! use kinestat::units::{m, mm, s};
//! let v = 1.5 * m / s;
//! let d = v * (2.0 * s) + 3.0 * mm;
//! assert!((d.value_in(m) - 3.003).abs() < 1e-12);
//! assert_eq!(v.to_string(), "1.5 m/s");
//! ```
//!
//! Adding a length to a time does not compile:
//!
//! ```compile_fail
//! use kinestat::units::{m, s};
//! let _ = 1.0 * m + 1.0 * s; // cannot combine quantities of different dimensions
//! ```

use core::cmp::Ordering;
use core::fmt;
use core::marker::PhantomData;
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};
#[cfg(not(any(feature = "std", test)))]
use num_traits::Float as _;

use crate::typelevel::dim::{step, ByLength, Cont};
pub use crate::typelevel::dim::{Dimension, SquareRoot};
use crate::typelevel::exponent::{Exponent, Sealed, N1, N2, N3, P1, P2, P3, Z};
use crate::typelevel::logic::{Bool, True};

mod names;

/// The dimension `A × B`.
pub type Prod<A, B> = <A as Dimension>::Mul<B>;
/// The dimension `A / B`.
pub type Quot<A, B> = <A as Dimension>::Div<B>;
/// The dimension `1 / A`.
pub type Inv<A> = <A as Dimension>::Inv;
/// The dimension `√A`.
pub type Sqrt<A> = <A as Dimension>::Root;

/// The dimension with exponents `L … J`: its named type, or `Derived<L, …, J>`.
pub(crate) type Lookup<L, M, T, I, Th, N, J> =
    <ByLength<names::Root> as Cont>::Apply<L, M, T, I, Th, N, J>;

// The arithmetic of a dimension with exponents `$l … $j`: computed on the exponents, then
// looked up by name. Only the inverse of `Derived` is structural (see `Derived`).
macro_rules! arithmetic {
    ($l:ty, $m:ty, $t:ty, $i:ty, $th:ty, $n:ty, $j:ty) => {
        type Length = $l;
        type Mass = $m;
        type Time = $t;
        type Current = $i;
        type Temperature = $th;
        type Amount = $n;
        type Luminosity = $j;
        type Mul<R: Dimension> = Lookup<
            <$l as Exponent>::Add<R::Length>,
            <$m as Exponent>::Add<R::Mass>,
            <$t as Exponent>::Add<R::Time>,
            <$i as Exponent>::Add<R::Current>,
            <$th as Exponent>::Add<R::Temperature>,
            <$n as Exponent>::Add<R::Amount>,
            <$j as Exponent>::Add<R::Luminosity>,
        >;
        type Div<R: Dimension> = Self::Mul<R::Inv>;
        type Pow<E: Exponent> = Lookup<
            <$l as Exponent>::Times<E>,
            <$m as Exponent>::Times<E>,
            <$t as Exponent>::Times<E>,
            <$i as Exponent>::Times<E>,
            <$th as Exponent>::Times<E>,
            <$n as Exponent>::Times<E>,
            <$j as Exponent>::Times<E>,
        >;
        type IsDimensionless = <<$l as Exponent>::IsZero as Bool>::And<
            <<$m as Exponent>::IsZero as Bool>::And<
                <<$t as Exponent>::IsZero as Bool>::And<
                    <<$i as Exponent>::IsZero as Bool>::And<
                        <<$th as Exponent>::IsZero as Bool>::And<
                            <<$n as Exponent>::IsZero as Bool>::And<<$j as Exponent>::IsZero>,
                        >,
                    >,
                >,
            >,
        >;
        type Root = Lookup<
            <$l as Exponent>::Half,
            <$m as Exponent>::Half,
            <$t as Exponent>::Half,
            <$i as Exponent>::Half,
            <$th as Exponent>::Half,
            <$n as Exponent>::Half,
            <$j as Exponent>::Half,
        >;
    };
}

macro_rules! named {
    ($($(#[$doc:meta])* $name:ident = $l:ident, $m:ident, $t:ident;)*) => {$(
        $(#[$doc])*
        pub enum $name {}
        impl_named!($name = $l, $m, $t);
    )*};
}

macro_rules! impl_named {
    ($name:ident = $l:ident, $m:ident, $t:ident) => {
        impl Sealed for $name {}
        impl Dimension for $name {
            arithmetic!($l, $m, $t, Z, Z, Z, Z);
            type Inv = Lookup<
                <$l as Exponent>::Neg,
                <$m as Exponent>::Neg,
                <$t as Exponent>::Neg,
                Z,
                Z,
                Z,
                Z,
            >;
        }
    };
}

// Dimensionless is defined with the machinery, which needs it as the first entry of every
// shape in normal form; its arithmetic is here with the others'.
pub use crate::typelevel::dim::Dimensionless;
impl Sealed for Dimensionless {}
/// The unit of the product: `1 × R` *is* `R` (every dimension is in its looked-up form), also
/// where `R` is not known — in generic code `I − Jᵀ J̄ᵀ` applied to joint forces gives joint
/// forces.
impl Dimension for Dimensionless {
    type Length = Z;
    type Mass = Z;
    type Time = Z;
    type Current = Z;
    type Temperature = Z;
    type Amount = Z;
    type Luminosity = Z;
    type Mul<R: Dimension> = R;
    type Div<R: Dimension> = R::Inv;
    type Inv = Dimensionless;
    type Pow<E: Exponent> = Dimensionless;
    type Root = Dimensionless;
    type IsDimensionless = True;
}

named! {
    /// Length, m.
    Length = P1, Z, Z;
    /// 1/m, the units of the angular rows of a twist's shape.
    InverseLength = N1, Z, Z;
    /// Area, m².
    Area = P2, Z, Z;
    /// 1/m².
    InverseArea = N2, Z, Z;
    /// Volume, m³.
    Volume = P3, Z, Z;
    /// 1/m³.
    InverseVolume = N3, Z, Z;
    /// Mass, kg.
    Mass = Z, P1, Z;
    /// 1/kg.
    InverseMass = Z, N1, Z;
    /// Time, s.
    Time = Z, Z, P1;
    /// Angular velocity, rad/s; also frequency, 1/s ([`Frequency`]).
    AngularVelocity = Z, Z, N1;
    /// s².
    TimeSquared = Z, Z, P2;
    /// Angular acceleration, rad/s².
    AngularAcceleration = Z, Z, N2;
    /// s³.
    TimeCubed = Z, Z, P3;
    /// Angular jerk, rad/s³; also 1/s³ (the gain of a third-order controller).
    AngularJerk = Z, Z, N3;
    /// Velocity, m/s.
    Velocity = P1, Z, N1;
    /// s/m.
    InverseVelocity = N1, Z, P1;
    /// Acceleration, m/s².
    Acceleration = P1, Z, N2;
    /// s²/m.
    InverseAcceleration = N1, Z, P2;
    /// Jerk, m/s³.
    Jerk = P1, Z, N3;
    /// s³/m.
    InverseJerk = N1, Z, P3;
    /// Force, N.
    Force = P1, P1, N2;
    /// 1/N.
    InverseForce = N1, N1, P2;
    /// Torque or moment, N·m; also energy, J ([`Energy`]).
    Torque = P2, P1, N2;
    /// 1/(N·m).
    InverseTorque = N2, N1, P2;
    /// Power, W.
    Power = P2, P1, N3;
    /// 1/W.
    InversePower = N2, N1, P3;
    /// Linear momentum, N·s.
    Momentum = P1, P1, N1;
    /// 1/(N·s).
    InverseMomentum = N1, N1, P1;
    /// Angular momentum, N·m·s.
    AngularMomentum = P2, P1, N1;
    /// 1/(N·m·s).
    InverseAngularMomentum = N2, N1, P1;
    /// Moment of inertia, kg·m².
    MomentOfInertia = P2, P1, Z;
    /// 1/(kg·m²).
    InverseMomentOfInertia = N2, N1, Z;
    /// Pressure or stress, Pa.
    Pressure = N1, P1, N2;
    /// 1/Pa.
    InversePressure = P1, N1, P2;
    /// Linear stiffness, N/m.
    Stiffness = Z, P1, N2;
    /// Linear compliance, m/N.
    Compliance = Z, N1, P2;
    /// Linear damping, N·s/m.
    Damping = Z, P1, N1;
    /// m/(N·s).
    InverseDamping = Z, N1, P1;
}

/// A dimension without a name of its own: `Derived<P2, Z, N4, Z, Z, Z, Z>` is m² s⁻⁴.
///
/// Every dimension kinestat computes is looked up by its exponents, so a dimension with a
/// name is always that type (`Length × Length` *is* [`Area`]) and `Derived` only ever holds
/// exponents without one. Never instantiated.
#[allow(clippy::type_complexity)] // a phantom of the seven exponents
pub struct Derived<L, M, T, I, Th, N, J>(PhantomData<fn() -> (L, M, T, I, Th, N, J)>);

impl<L, M, T, I, Th, N, J> Sealed for Derived<L, M, T, I, Th, N, J> {}

impl<L, M, T, I, Th, N, J> Dimension for Derived<L, M, T, I, Th, N, J>
where
    L: Exponent,
    M: Exponent,
    T: Exponent,
    I: Exponent,
    Th: Exponent,
    N: Exponent,
    J: Exponent,
{
    arithmetic!(L, M, T, I, Th, N, J);
    // Structural, so that `Inv<Inv<D>> = D` holds in generic code; it is the lookup too,
    // because the named dimensions are closed under inversion (every name has its
    // `Inverse…`), so the inverse of an unnamed dimension is unnamed.
    type Inv = Derived<L::Neg, M::Neg, T::Neg, I::Neg, Th::Neg, N::Neg, J::Neg>;
}

/// The end of a lookup without a name.
#[doc(hidden)]
pub enum Unnamed {}

impl Cont for Unnamed {
    step!(Derived<L, M, T, I, Th, N, J>);
}

/// Plane angle, rad (dimensionless).
pub type Angle = Dimensionless;
/// Frequency, Hz = 1/s: the same dimension as [`AngularVelocity`] (plane angle is
/// dimensionless), named for what is not a rotation (a sampling rate, a bandwidth, a
/// coefficient per second).
pub type Frequency = AngularVelocity;
/// Energy, J: the dimension of [`Torque`].
pub type Energy = Torque;
/// Electric current, A.
pub type Current = Derived<Z, Z, Z, P1, Z, Z, Z>;
/// Thermodynamic temperature, K.
pub type Temperature = Derived<Z, Z, Z, Z, P1, Z, Z>;
/// Amount of substance, mol.
pub type Amount = Derived<Z, Z, Z, Z, Z, P1, Z>;
/// Luminous intensity, cd.
pub type LuminousIntensity = Derived<Z, Z, Z, Z, Z, Z, P1>;
/// Electric charge, C.
pub type Charge = Derived<Z, Z, P1, P1, Z, Z, Z>;
/// Voltage, V.
pub type Voltage = Derived<P2, P1, N3, N1, Z, Z, Z>;
/// Resistance, Ω.
pub type Resistance = Derived<P2, P1, N3, N2, Z, Z, Z>;
/// Conductance, S.
pub type Conductance = Derived<N2, N1, P3, P2, Z, Z, Z>;

/// Quantities of the same dimension, for `+`, `-` and comparisons.
#[diagnostic::on_unimplemented(
    message = "cannot combine quantities of different dimensions",
    label = "this quantity has another dimension",
    note = "`+`, `-` and comparisons need equal dimensions; `*` and `/` combine any two"
)]
pub trait SameDimensionAs<D> {}
impl<D> SameDimensionAs<D> for D {}

/// A physical quantity: an `f64` in SI base units, with dimension `D` in its type.
///
/// Build one from a named unit (`2.0 * mm`) or from SI ([`Quantity::from_si`]); read it
/// back in any unit of the same dimension ([`Quantity::value_in`]).
#[repr(transparent)]
pub struct Quantity<D> {
    si: f64,
    dimension: PhantomData<fn() -> D>,
}

impl<D> Quantity<D> {
    /// A quantity of `value` SI base units (m, kg, s, A, K, mol, cd and their products).
    #[inline(always)]
    pub const fn from_si(value: f64) -> Self {
        Quantity {
            si: value,
            dimension: PhantomData,
        }
    }

    /// The value in SI base units.
    #[inline(always)]
    pub const fn si(self) -> f64 {
        self.si
    }

    /// Zero.
    #[inline(always)]
    pub const fn zero() -> Self {
        Self::from_si(0.0)
    }

    /// The value in `unit`, a quantity of the same dimension: `(3.0 * m).value_in(mm) == 3000.0`.
    #[inline(always)]
    pub fn value_in(self, unit: Quantity<D>) -> f64 {
        self.si / unit.si
    }

    /// Absolute value.
    #[inline(always)]
    pub fn abs(self) -> Self {
        Self::from_si(self.si.abs())
    }

    /// The smaller of two quantities (NaN-ignoring, as [`f64::min`]).
    #[inline(always)]
    pub fn min(self, other: Self) -> Self {
        Self::from_si(self.si.min(other.si))
    }

    /// The larger of two quantities (NaN-ignoring, as [`f64::max`]).
    #[inline(always)]
    pub fn max(self, other: Self) -> Self {
        Self::from_si(self.si.max(other.si))
    }

    /// Whether the value is neither infinite nor NaN.
    #[inline(always)]
    pub fn is_finite(self) -> bool {
        self.si.is_finite()
    }
}

impl<D: Dimension> Quantity<D> {
    /// The square, of dimension `D²`.
    #[inline(always)]
    pub fn squared(self) -> Quantity<Prod<D, D>> {
        Quantity::from_si(self.si * self.si)
    }

    /// The square root, of dimension `√D`; only for dimensions with even exponents.
    ///
    /// ```
    /// use kinestat::units::m;
    /// let area = (3.0 * m) * (12.0 * m);
    /// assert_eq!(area.sqrt().value_in(m), 6.0);
    /// ```
    ///
    /// ```compile_fail
    /// use kinestat::units::m;
    /// let _ = (2.0 * m).sqrt(); // √m is no dimension
    /// ```
    #[inline(always)]
    pub fn sqrt(self) -> Quantity<Sqrt<D>>
    where
        D: SquareRoot,
    {
        Quantity::from_si(self.si.sqrt())
    }

    /// `1 / self`.
    #[inline(always)]
    pub fn recip(self) -> Quantity<Inv<D>> {
        Quantity::from_si(1.0 / self.si)
    }
}

impl Quantity<Dimensionless> {
    /// The plain number of a dimensionless quantity (an angle in radians, a ratio).
    #[inline(always)]
    pub const fn value(self) -> f64 {
        self.si
    }
}

impl<D> Clone for Quantity<D> {
    #[inline(always)]
    fn clone(&self) -> Self {
        *self
    }
}
impl<D> Copy for Quantity<D> {}

impl<D> Default for Quantity<D> {
    fn default() -> Self {
        Self::zero()
    }
}

impl<D, D2: SameDimensionAs<D>> PartialEq<Quantity<D2>> for Quantity<D> {
    #[inline(always)]
    fn eq(&self, other: &Quantity<D2>) -> bool {
        self.si == other.si
    }
}

impl<D, D2: SameDimensionAs<D>> PartialOrd<Quantity<D2>> for Quantity<D> {
    #[inline(always)]
    fn partial_cmp(&self, other: &Quantity<D2>) -> Option<Ordering> {
        self.si.partial_cmp(&other.si)
    }
}

impl<D, D2: SameDimensionAs<D>> Add<Quantity<D2>> for Quantity<D> {
    type Output = Quantity<D>;
    #[inline(always)]
    fn add(self, rhs: Quantity<D2>) -> Self::Output {
        Quantity::from_si(self.si + rhs.si)
    }
}

impl<D, D2: SameDimensionAs<D>> Sub<Quantity<D2>> for Quantity<D> {
    type Output = Quantity<D>;
    #[inline(always)]
    fn sub(self, rhs: Quantity<D2>) -> Self::Output {
        Quantity::from_si(self.si - rhs.si)
    }
}

impl<D, D2: SameDimensionAs<D>> AddAssign<Quantity<D2>> for Quantity<D> {
    #[inline(always)]
    fn add_assign(&mut self, rhs: Quantity<D2>) {
        self.si += rhs.si;
    }
}

impl<D, D2: SameDimensionAs<D>> SubAssign<Quantity<D2>> for Quantity<D> {
    #[inline(always)]
    fn sub_assign(&mut self, rhs: Quantity<D2>) {
        self.si -= rhs.si;
    }
}

impl<D> Neg for Quantity<D> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Quantity::from_si(-self.si)
    }
}

impl<D: Dimension, D2: Dimension> Mul<Quantity<D2>> for Quantity<D> {
    type Output = Quantity<Prod<D, D2>>;
    #[inline(always)]
    fn mul(self, rhs: Quantity<D2>) -> Self::Output {
        Quantity::from_si(self.si * rhs.si)
    }
}

impl<D: Dimension, D2: Dimension> Div<Quantity<D2>> for Quantity<D> {
    type Output = Quantity<Quot<D, D2>>;
    #[inline(always)]
    fn div(self, rhs: Quantity<D2>) -> Self::Output {
        Quantity::from_si(self.si / rhs.si)
    }
}

impl<D> Mul<f64> for Quantity<D> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, rhs: f64) -> Self {
        Quantity::from_si(self.si * rhs)
    }
}

impl<D> Div<f64> for Quantity<D> {
    type Output = Self;
    #[inline(always)]
    fn div(self, rhs: f64) -> Self {
        Quantity::from_si(self.si / rhs)
    }
}

impl<D> MulAssign<f64> for Quantity<D> {
    #[inline(always)]
    fn mul_assign(&mut self, rhs: f64) {
        self.si *= rhs;
    }
}

impl<D> DivAssign<f64> for Quantity<D> {
    #[inline(always)]
    fn div_assign(&mut self, rhs: f64) {
        self.si /= rhs;
    }
}

impl<D> Mul<Quantity<D>> for f64 {
    type Output = Quantity<D>;
    #[inline(always)]
    fn mul(self, rhs: Quantity<D>) -> Quantity<D> {
        Quantity::from_si(self * rhs.si)
    }
}

impl<D: Dimension> Div<Quantity<D>> for f64 {
    type Output = Quantity<Inv<D>>;
    #[inline(always)]
    fn div(self, rhs: Quantity<D>) -> Quantity<Inv<D>> {
        Quantity::from_si(self / rhs.si)
    }
}

impl<D> core::iter::Sum for Quantity<D> {
    fn sum<I: Iterator<Item = Self>>(iter: I) -> Self {
        Quantity::from_si(iter.map(|q| q.si).sum())
    }
}

impl<D: Dimension> fmt::Debug for Quantity<D> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Quantity(")?;
        fmt::Display::fmt(self, f)?;
        write!(f, ")")
    }
}
