//! uom interop (feature `uom`): conversions between kinestat quantities and
//! `uom::si::f64` quantities of the same dimension, both ways.
//!
//! Both crates spell dimensions with typenum's integers, so a `Quantity<D>` converts into the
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

use crate::dimension::{Dimension, Quantity};
use crate::typelevel::{Dim, Exponent};

/// The uom quantities (in SI, `f64`) of kinestat's dimension `D`: those with the same seven
/// exponents, of any uom kind.
#[diagnostic::on_unimplemented(
    message = "this uom quantity has another dimension than the kinestat `Quantity`",
    label = "dimensions differ",
    note = "kinestat and uom quantities convert only between equal dimensions (the same seven SI exponents)"
)]
pub trait UomOf<D: Dimension> {
    /// The uom quantity of this SI value.
    fn from_si(value: f64) -> Self;
    /// Its SI value.
    fn si(&self) -> f64;
}

impl<L, M, T, I, Th, N, J, K> UomOf<Dim<L, M, T, I, Th, N, J>> for Uom<L, M, T, I, Th, N, J, K>
where
    K: ?Sized + uom::Kind,
    L: Exponent + typenum::Integer,
    M: Exponent + typenum::Integer,
    T: Exponent + typenum::Integer,
    I: Exponent + typenum::Integer,
    Th: Exponent + typenum::Integer,
    N: Exponent + typenum::Integer,
    J: Exponent + typenum::Integer,
{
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

impl<D: Dimension> Quantity<D> {
    /// The uom quantity `U` of the same dimension (feature `uom`); another dimension does not
    /// compile, and the message says why (`ui-tests/uom/`).
    pub fn to_uom<U: UomOf<D>>(self) -> U {
        U::from_si(self.si())
    }

    /// The quantity from a uom quantity of the same dimension (feature `uom`).
    pub fn from_uom<U: UomOf<D>>(value: U) -> Self {
        Quantity::from_si(value.si())
    }
}

/// The uom quantity with these exponents and uom kind `K` (uom tells torque from energy and
/// angular velocity from frequency by kind; kinestat, like SI, does not), in SI with `f64`.
type Uom<L, M, T, I, Th, N, J, K> =
    uom::si::Quantity<uom::si::ISQ<L, M, T, I, Th, N, J, K>, uom::si::SI<f64>, f64>;

impl<L, M, T, I, Th, N, J, K> From<Quantity<Dim<L, M, T, I, Th, N, J>>>
    for Uom<L, M, T, I, Th, N, J, K>
where
    K: ?Sized + uom::Kind,
    L: Exponent + typenum::Integer,
    M: Exponent + typenum::Integer,
    T: Exponent + typenum::Integer,
    I: Exponent + typenum::Integer,
    Th: Exponent + typenum::Integer,
    N: Exponent + typenum::Integer,
    J: Exponent + typenum::Integer,
{
    fn from(q: Quantity<Dim<L, M, T, I, Th, N, J>>) -> Self {
        uom::si::Quantity {
            dimension: PhantomData,
            units: PhantomData,
            value: q.si(),
        }
    }
}

impl<L, M, T, I, Th, N, J, K> From<Uom<L, M, T, I, Th, N, J, K>>
    for Quantity<Dim<L, M, T, I, Th, N, J>>
where
    K: ?Sized + uom::Kind,
    L: Exponent + typenum::Integer,
    M: Exponent + typenum::Integer,
    T: Exponent + typenum::Integer,
    I: Exponent + typenum::Integer,
    Th: Exponent + typenum::Integer,
    N: Exponent + typenum::Integer,
    J: Exponent + typenum::Integer,
{
    fn from(q: Uom<L, M, T, I, Th, N, J, K>) -> Self {
        Quantity::from_si(q.value)
    }
}
