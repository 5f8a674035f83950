//! Dimensions as seven typenum exponents, with their arithmetic as associated types.

use core::marker::PhantomData;

use super::exponent::{Even, Exponent, Sealed};

/// A physical dimension `L^a M^b T^c I^d Θ^e N^f J^g`, one exponent per SI base dimension
/// (length, mass, time, electric current, temperature, amount of substance, luminous
/// intensity). Plane angle is dimensionless, as SI and the screw algebra (`v = ω × r`)
/// require.
///
/// Never instantiated; users name dimensions through the aliases of
/// [`crate::dimension`] (`Length`, `Velocity`, `Torque`, …).
#[allow(clippy::type_complexity)] // a phantom of the seven exponents
pub struct Dim<L, M, T, I, Th, N, J>(PhantomData<fn() -> (L, M, T, I, Th, N, J)>);

/// A physical dimension.
///
/// Products, quotients and powers are associated types, so generic code can name
/// `K::Mul<S>` (or the aliases [`crate::Prod`], [`crate::Quot`]) with no further bounds.
pub trait Dimension: 'static + Sealed {
    /// Exponent of length.
    type Length: Exponent;
    /// Exponent of mass.
    type Mass: Exponent;
    /// Exponent of time.
    type Time: Exponent;
    /// Exponent of electric current.
    type Current: Exponent;
    /// Exponent of thermodynamic temperature.
    type Temperature: Exponent;
    /// Exponent of amount of substance.
    type Amount: Exponent;
    /// Exponent of luminous intensity.
    type Luminosity: Exponent;

    /// `Self × R`.
    type Mul<R: Dimension>: Dimension;
    /// `Self / R`.
    type Div<R: Dimension>: Dimension;
    /// `1 / Self`.
    type Inv: Dimension<Inv = Self>;
    /// `Self^E` for an integer exponent `E`.
    type Pow<E: Exponent>: Dimension;
    /// `√Self`; meaningful only where [`SquareRoot`] holds (every exponent even).
    type Root: Dimension;

    /// The seven exponents in the order L, M, T, I, Θ, N, J.
    const EXPONENTS: [i8; 7];
}

impl<L, M, T, I, Th, N, J> Sealed for Dim<L, M, T, I, Th, N, J> {}

impl<L, M, T, I, Th, N, J> Dimension for Dim<L, M, T, I, Th, N, J>
where
    L: Exponent,
    M: Exponent,
    T: Exponent,
    I: Exponent,
    Th: Exponent,
    N: Exponent,
    J: Exponent,
{
    type Length = L;
    type Mass = M;
    type Time = T;
    type Current = I;
    type Temperature = Th;
    type Amount = N;
    type Luminosity = J;

    type Mul<R: Dimension> = Dim<
        L::Add<R::Length>,
        M::Add<R::Mass>,
        T::Add<R::Time>,
        I::Add<R::Current>,
        Th::Add<R::Temperature>,
        N::Add<R::Amount>,
        J::Add<R::Luminosity>,
    >;
    type Div<R: Dimension> = Self::Mul<R::Inv>;
    type Inv = Dim<L::Neg, M::Neg, T::Neg, I::Neg, Th::Neg, N::Neg, J::Neg>;
    type Pow<E: Exponent> = Dim<
        L::Times<E>,
        M::Times<E>,
        T::Times<E>,
        I::Times<E>,
        Th::Times<E>,
        N::Times<E>,
        J::Times<E>,
    >;

    type Root = Dim<L::Half, M::Half, T::Half, I::Half, Th::Half, N::Half, J::Half>;

    const EXPONENTS: [i8; 7] = [
        L::VALUE,
        M::VALUE,
        T::VALUE,
        I::VALUE,
        Th::VALUE,
        N::VALUE,
        J::VALUE,
    ];
}

/// A dimension with a square root: all its exponents are even.
#[diagnostic::on_unimplemented(
    message = "`sqrt` needs a quantity whose dimension has only even exponents, and this one has an odd exponent",
    label = "no square root of this dimension",
    note = "the square root of an odd power of a unit (e.g. √m) is not a physical dimension"
)]
pub trait SquareRoot: Dimension {}

impl<L, M, T, I, Th, N, J> SquareRoot for Dim<L, M, T, I, Th, N, J>
where
    L: Even,
    M: Even,
    T: Even,
    I: Even,
    Th: Even,
    N: Even,
    J: Even,
{
}
