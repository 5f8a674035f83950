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

use typenum::consts::{N1, N2, N3, P1, P2, P3, Z0};

pub use crate::typelevel::dim::{Dimension, SquareRoot};
use crate::typelevel::gates::SameDimension;
use crate::typelevel::Dim;

/// The dimension `A × B`.
pub type Prod<A, B> = <A as Dimension>::Mul<B>;
/// The dimension `A / B`.
pub type Quot<A, B> = <A as Dimension>::Div<B>;
/// The dimension `1 / A`.
pub type Inv<A> = <A as Dimension>::Inv;
/// The dimension `√A`.
pub type Sqrt<A> = <A as Dimension>::Root;

/// A pure number; also plane angle (rad) and other ratios.
pub type Dimensionless = Dim<Z0, Z0, Z0, Z0, Z0, Z0, Z0>;
/// Length, m.
pub type Length = Dim<P1, Z0, Z0, Z0, Z0, Z0, Z0>;
/// Mass, kg.
pub type Mass = Dim<Z0, P1, Z0, Z0, Z0, Z0, Z0>;
/// Time, s.
pub type Time = Dim<Z0, Z0, P1, Z0, Z0, Z0, Z0>;
/// Electric current, A.
pub type Current = Dim<Z0, Z0, Z0, P1, Z0, Z0, Z0>;
/// Thermodynamic temperature, K.
pub type Temperature = Dim<Z0, Z0, Z0, Z0, P1, Z0, Z0>;
/// Amount of substance, mol.
pub type Amount = Dim<Z0, Z0, Z0, Z0, Z0, P1, Z0>;
/// Luminous intensity, cd.
pub type LuminousIntensity = Dim<Z0, Z0, Z0, Z0, Z0, Z0, P1>;

/// Plane angle, rad (dimensionless).
pub type Angle = Dimensionless;
/// 1/m, the units of the angular rows of a twist's shape.
pub type InverseLength = Dim<N1, Z0, Z0, Z0, Z0, Z0, Z0>;
/// Area, m².
pub type Area = Dim<P2, Z0, Z0, Z0, Z0, Z0, Z0>;
/// Volume, m³.
pub type Volume = Dim<P3, Z0, Z0, Z0, Z0, Z0, Z0>;
/// Velocity, m/s.
pub type Velocity = Dim<P1, Z0, N1, Z0, Z0, Z0, Z0>;
/// Acceleration, m/s².
pub type Acceleration = Dim<P1, Z0, N2, Z0, Z0, Z0, Z0>;
/// Angular velocity, rad/s.
pub type AngularVelocity = Dim<Z0, Z0, N1, Z0, Z0, Z0, Z0>;
/// Frequency, Hz = 1/s: the same dimension as [`AngularVelocity`] (plane angle is
/// dimensionless), named for what is not a rotation (a sampling rate, a bandwidth, a
/// coefficient per second).
pub type Frequency = Dim<Z0, Z0, N1, Z0, Z0, Z0, Z0>;
/// Angular acceleration, rad/s².
pub type AngularAcceleration = Dim<Z0, Z0, N2, Z0, Z0, Z0, Z0>;
/// Force, N.
pub type Force = Dim<P1, P1, N2, Z0, Z0, Z0, Z0>;
/// Torque or moment, N·m (the dimension of energy).
pub type Torque = Dim<P2, P1, N2, Z0, Z0, Z0, Z0>;
/// Energy, J.
pub type Energy = Torque;
/// Power, W.
pub type Power = Dim<P2, P1, N3, Z0, Z0, Z0, Z0>;
/// Linear momentum, N·s.
pub type Momentum = Dim<P1, P1, N1, Z0, Z0, Z0, Z0>;
/// Angular momentum, N·m·s.
pub type AngularMomentum = Dim<P2, P1, N1, Z0, Z0, Z0, Z0>;
/// Moment of inertia, kg·m².
pub type MomentOfInertia = Dim<P2, P1, Z0, Z0, Z0, Z0, Z0>;
/// Pressure or stress, Pa.
pub type Pressure = Dim<N1, P1, N2, Z0, Z0, Z0, Z0>;
/// Electric charge, C.
pub type Charge = Dim<Z0, Z0, P1, P1, Z0, Z0, Z0>;
/// Voltage, V.
pub type Voltage = Dim<P2, P1, N3, N1, Z0, Z0, Z0>;
/// Resistance, Ω.
pub type Resistance = Dim<P2, P1, N3, N2, Z0, Z0, Z0>;
/// Conductance, S.
pub type Conductance = Dim<N2, N1, P3, P2, Z0, Z0, Z0>;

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

impl<D, D2: SameDimension<D>> PartialEq<Quantity<D2>> for Quantity<D> {
    #[inline(always)]
    fn eq(&self, other: &Quantity<D2>) -> bool {
        self.si == other.si
    }
}

impl<D, D2: SameDimension<D>> PartialOrd<Quantity<D2>> for Quantity<D> {
    #[inline(always)]
    fn partial_cmp(&self, other: &Quantity<D2>) -> Option<Ordering> {
        self.si.partial_cmp(&other.si)
    }
}

impl<D, D2: SameDimension<D>> Add<Quantity<D2>> for Quantity<D> {
    type Output = Quantity<D>;
    #[inline(always)]
    fn add(self, rhs: Quantity<D2>) -> Self::Output {
        Quantity::from_si(self.si + rhs.si)
    }
}

impl<D, D2: SameDimension<D>> Sub<Quantity<D2>> for Quantity<D> {
    type Output = Quantity<D>;
    #[inline(always)]
    fn sub(self, rhs: Quantity<D2>) -> Self::Output {
        Quantity::from_si(self.si - rhs.si)
    }
}

impl<D, D2: SameDimension<D>> AddAssign<Quantity<D2>> for Quantity<D> {
    #[inline(always)]
    fn add_assign(&mut self, rhs: Quantity<D2>) {
        self.si += rhs.si;
    }
}

impl<D, D2: SameDimension<D>> SubAssign<Quantity<D2>> for Quantity<D> {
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

impl<D: Dimension> fmt::Display for Quantity<D> {
    /// The SI value and a readable symbol (`1.5 m/s`, `2 N·m`, `3 rad/s`); the formatter's
    /// precision applies to the number.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        crate::units::write_value(f, self.si, D::EXPONENTS)
    }
}

impl<D: Dimension> fmt::Debug for Quantity<D> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Quantity(")?;
        fmt::Display::fmt(self, f)?;
        write!(f, ")")
    }
}
