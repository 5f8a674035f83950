//! uom interop (feature `uom`): conversions between kinestat quantities and
//! `uom::si::f64` quantities of the same dimension, both ways.
//!
//! Both crates spell dimensions with typenum's integers, so a `Quantity<D>` converts into the
//! uom quantity with the same seven exponents and nothing else; a wrong dimension is a
//! missing `From` impl, a compile error.
//!
//! ```
//! use kinestat::units::{m, s};
//! use uom::si::f64::{Length, Velocity};
//! use uom::si::velocity::meter_per_second;
//! let v: Velocity = (1.5 * m / s).into();
//! assert_eq!(v.get::<meter_per_second>(), 1.5);
//! let back: kinestat::Quantity<kinestat::dimension::Velocity> = v.into();
//! assert_eq!(back.value_in(m / s), 1.5);
//! let _: Length = (2.0 * m).into();
//! ```
//!
//! ```compile_fail
//! use kinestat::units::{m, s};
//! let _: uom::si::f64::Length = (1.5 * m / s).into(); // a velocity is not a length
//! ```

use core::marker::PhantomData;

/// The uom crate, re-exported so that code using the interop names the same version.
pub use uom;

use crate::dimension::Quantity;
use crate::typelevel::{Dim, Exponent};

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
