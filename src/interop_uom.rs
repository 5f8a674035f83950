//! uom interop (feature `uom`): conversions between kinestat quantities and
//! `uom::si::f64` quantities of the same dimension, both ways.
//!
//! uom spells dimensions with typenum's integers and kinestat with its own exponents; the
//! two map one to one, so a `Quantity<D>` converts into the
//! uom quantity with the same seven exponents and nothing else. [`Quantity::to_uom`] and
//! [`Quantity::from_uom`] say so in the compiler's message when the dimensions differ
//! (`ui-tests/uom/`); `From`/`Into` work too, with rustc's own message.
//!
//! ```
//! use kinestat::units::{m, s};
//! use uom::si::f64::{Length, Velocity};
//! use uom::si::velocity::meter_per_second;
//! let v: Velocity = (1.5 * m / s).to_uom();
//! assert_eq!(v.get::<meter_per_second>(), 1.5);
//! let back = kinestat::Quantity::<kinestat::dimension::Velocity>::from_uom(v);
//! assert_eq!(back.value_in(m / s), 1.5);
//! let _: Length = (2.0 * m).into();
//! ```
//!
//! ```compile_fail
//! use kinestat::units::{m, s};
//! let _: uom::si::f64::Length = (1.5 * m / s).to_uom(); // a velocity is not a length
//! ```

use core::marker::PhantomData;

/// The uom crate, re-exported so that code using the interop names the same version.
pub use uom;

use crate::dimension::{Dimension, Lookup, Quantity};
use crate::typelevel::exponent::*;

/// A kinestat exponent as typenum's integer (uom spells its exponents in typenum).
pub trait ToTypenum: Exponent {
    /// typenum's integer of the same value.
    type Integer: typenum::Integer;
}

/// A typenum integer as a kinestat exponent.
pub trait FromTypenum: typenum::Integer {
    /// The kinestat exponent of the same value.
    type Exponent: Exponent;
}

macro_rules! exponents {
    ($($ours:ident = $theirs:ident),* $(,)?) => {$(
        impl ToTypenum for $ours {
            type Integer = typenum::consts::$theirs;
        }
        impl FromTypenum for typenum::consts::$theirs {
            type Exponent = $ours;
        }
    )*};
}
exponents!(
    N32 = N32,
    N31 = N31,
    N30 = N30,
    N29 = N29,
    N28 = N28,
    N27 = N27,
    N26 = N26,
    N25 = N25,
    N24 = N24,
    N23 = N23,
    N22 = N22,
    N21 = N21,
    N20 = N20,
    N19 = N19,
    N18 = N18,
    N17 = N17,
    N16 = N16,
    N15 = N15,
    N14 = N14,
    N13 = N13,
    N12 = N12,
    N11 = N11,
    N10 = N10,
    N9 = N9,
    N8 = N8,
    N7 = N7,
    N6 = N6,
    N5 = N5,
    N4 = N4,
    N3 = N3,
    N2 = N2,
    N1 = N1,
    Z = Z0,
    P1 = P1,
    P2 = P2,
    P3 = P3,
    P4 = P4,
    P5 = P5,
    P6 = P6,
    P7 = P7,
    P8 = P8,
    P9 = P9,
    P10 = P10,
    P11 = P11,
    P12 = P12,
    P13 = P13,
    P14 = P14,
    P15 = P15,
    P16 = P16,
    P17 = P17,
    P18 = P18,
    P19 = P19,
    P20 = P20,
    P21 = P21,
    P22 = P22,
    P23 = P23,
    P24 = P24,
    P25 = P25,
    P26 = P26,
    P27 = P27,
    P28 = P28,
    P29 = P29,
    P30 = P30,
    P31 = P31,
    P32 = P32,
);

/// The typenum integer of exponent `E`.
type Int<E> = <E as ToTypenum>::Integer;

/// The uom quantity with dimension `D` and uom kind `K` (uom tells torque from energy and
/// angular velocity from frequency by kind; kinestat, like SI, does not), in SI with `f64`.
type UomOfDimension<D, K> = Uom<
    Int<<D as Dimension>::Length>,
    Int<<D as Dimension>::Mass>,
    Int<<D as Dimension>::Time>,
    Int<<D as Dimension>::Current>,
    Int<<D as Dimension>::Temperature>,
    Int<<D as Dimension>::Amount>,
    Int<<D as Dimension>::Luminosity>,
    K,
>;

/// The uom quantity with these exponents and uom kind `K`, in SI with `f64`.
type Uom<L, M, T, I, Th, N, J, K> =
    uom::si::Quantity<uom::si::ISQ<L, M, T, I, Th, N, J, K>, uom::si::SI<f64>, f64>;

/// A uom quantity in SI with `f64`, of any dimension and kind, with its kinestat dimension.
pub trait UomQuantity {
    /// Its dimension, as kinestat names it.
    type Dimension: Dimension;
    /// The uom quantity of this SI value.
    fn from_si(value: f64) -> Self;
    /// Its SI value.
    fn si(&self) -> f64;
}

impl<L, M, T, I, Th, N, J, K> UomQuantity for Uom<L, M, T, I, Th, N, J, K>
where
    L: FromTypenum,
    M: FromTypenum,
    T: FromTypenum,
    I: FromTypenum,
    Th: FromTypenum,
    N: FromTypenum,
    J: FromTypenum,
    K: ?Sized + uom::Kind,
{
    type Dimension = Lookup<Exp<L>, Exp<M>, Exp<T>, Exp<I>, Exp<Th>, Exp<N>, Exp<J>>;

    fn from_si(value: f64) -> Self {
        uom::si::Quantity {
            dimension: PhantomData,
            units: PhantomData,
            value,
        }
    }

    fn si(&self) -> f64 {
        self.value
    }
}

/// A uom quantity's dimension is the kinestat quantity's (asked of the two dimensions, so
/// that the message names them rather than uom's type).
#[diagnostic::on_unimplemented(
    message = "this uom quantity has another dimension than the kinestat `Quantity`: `{Self}`, not `{D}`",
    label = "dimensions differ",
    note = "kinestat and uom quantities convert only between equal dimensions (the same seven SI exponents)"
)]
pub trait SameUomDimension<D> {}
impl<D> SameUomDimension<D> for D {}

impl<D: Dimension> Quantity<D> {
    /// The uom quantity `U` of the same dimension (feature `uom`); another dimension does not
    /// compile, and the message says why (`ui-tests/uom/`).
    pub fn to_uom<U: UomQuantity>(self) -> U
    where
        U::Dimension: SameUomDimension<D>,
    {
        U::from_si(self.si())
    }

    /// The quantity from a uom quantity of the same dimension (feature `uom`).
    pub fn from_uom<U: UomQuantity>(value: U) -> Self
    where
        U::Dimension: SameUomDimension<D>,
    {
        Quantity::from_si(value.si())
    }
}

impl<D, K> From<Quantity<D>> for UomOfDimension<D, K>
where
    D: Dimension<
        Length: ToTypenum,
        Mass: ToTypenum,
        Time: ToTypenum,
        Current: ToTypenum,
        Temperature: ToTypenum,
        Amount: ToTypenum,
        Luminosity: ToTypenum,
    >,
    K: ?Sized + uom::Kind,
{
    fn from(q: Quantity<D>) -> Self {
        uom::si::Quantity {
            dimension: PhantomData,
            units: PhantomData,
            value: q.si(),
        }
    }
}

/// The kinestat exponent of typenum integer `I`.
type Exp<I> = <I as FromTypenum>::Exponent;

impl<L, M, T, I, Th, N, J, K> From<Uom<L, M, T, I, Th, N, J, K>>
    for Quantity<Lookup<Exp<L>, Exp<M>, Exp<T>, Exp<I>, Exp<Th>, Exp<N>, Exp<J>>>
where
    K: ?Sized + uom::Kind,
    L: FromTypenum,
    M: FromTypenum,
    T: FromTypenum,
    I: FromTypenum,
    Th: FromTypenum,
    N: FromTypenum,
    J: FromTypenum,
{
    fn from(q: Uom<L, M, T, I, Th, N, J, K>) -> Self {
        Quantity::from_si(q.value)
    }
}
