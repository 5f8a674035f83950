//! Dimensions: the [`Dimension`] trait, its arithmetic as associated types, and the trie that
//! looks a computed dimension's exponents up to its name.
//!
//! Every dimension is a type of its own (`Velocity`, `Force`, …, or `Derived<…>` for one
//! without a name), so that a compile error prints `Quantity<Velocity>`, never seven
//! exponents. A product is computed on the exponents and then looked up: the trie of
//! [`Table`]s dispatches on one exponent per level, through associated types only, so the
//! lookup is total and generic code needs no bound to name `K::Mul<S>`.

use super::exponent::{Even, Exponent, Sealed};
use super::logic::Bool;

/// A physical dimension `L^a M^b T^c I^d Θ^e N^f J^g`, one exponent per SI base dimension
/// (length, mass, time, electric current, temperature, amount of substance, luminous
/// intensity). Plane angle is dimensionless, as SI and the screw algebra (`v = ω × r`)
/// require.
///
/// Implemented by the named dimensions of [`crate::dimension`] (`Length`, `Velocity`,
/// `Torque`, …) and by `Derived<…>` for the rest. Products, quotients and powers are
/// associated types, so generic code can name `K::Mul<S>` (or the aliases [`crate::Prod`],
/// [`crate::Quot`]) with no further bounds.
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
    /// Whether every exponent is zero.
    type IsDimensionless: Bool;

    /// The seven exponents in the order L, M, T, I, Θ, N, J.
    const EXPONENTS: [i8; 7] = [
        <Self::Length as Exponent>::VALUE,
        <Self::Mass as Exponent>::VALUE,
        <Self::Time as Exponent>::VALUE,
        <Self::Current as Exponent>::VALUE,
        <Self::Temperature as Exponent>::VALUE,
        <Self::Amount as Exponent>::VALUE,
        <Self::Luminosity as Exponent>::VALUE,
    ];
}

/// A pure number; also plane angle (rad) and other ratios. (Its [`Dimension`] impl is with
/// the other named dimensions', in [`crate::dimension`].)
pub enum Dimensionless {}

/// A dimension with a square root: all its exponents are even.
#[diagnostic::on_unimplemented(
    message = "`sqrt` needs a quantity whose dimension has only even exponents, and this one has an odd exponent",
    label = "no square root of this dimension",
    note = "the square root of an odd power of a unit (e.g. √m) is not a physical dimension"
)]
pub trait SquareRoot: Dimension {}

#[diagnostic::do_not_recommend]
impl<D: Dimension> SquareRoot for D
where
    D::Length: Even,
    D::Mass: Even,
    D::Time: Even,
    D::Current: Even,
    D::Temperature: Even,
    D::Amount: Even,
    D::Luminosity: Even,
{
}

/// One node of the name trie: where each value of the next exponent leads (a value outside
/// −3…3 leads to no name).
pub trait Table {
    /// For the exponent −3.
    type AtN3: Cont;
    /// For −2.
    type AtN2: Cont;
    /// For −1.
    type AtN1: Cont;
    /// For 0.
    type AtZ: Cont;
    /// For 1.
    type AtP1: Cont;
    /// For 2.
    type AtP2: Cont;
    /// For 3.
    type AtP3: Cont;
    /// For any other exponent.
    type Else: Cont;
}

/// A step of the lookup: given all seven exponents, the dimension (or the next dispatch).
pub trait Cont {
    /// The dimension with exponents `L … J`, as far as this step knows.
    type Apply<
        L: Exponent,
        M: Exponent,
        T: Exponent,
        I: Exponent,
        Th: Exponent,
        N: Exponent,
        J: Exponent,
    >: Dimension;
}

/// A [`Cont`] step's `Apply`, the one signature every step repeats: `step!(Derived<L, M, …>)`.
macro_rules! step {
    ($body:ty) => {
        type Apply<
            L: Exponent,
            M: Exponent,
            T: Exponent,
            I: Exponent,
            Th: Exponent,
            N: Exponent,
            J: Exponent,
        > = $body;
    };
}
pub(crate) use step;

/// The end of the lookup at a named dimension.
pub struct Named<D>(core::marker::PhantomData<fn() -> D>);

impl<D: Dimension> Cont for Named<D> {
    step!(D);
}

macro_rules! dispatch {
    ($($(#[$doc:meta])* $by:ident on $e:ident;)*) => {$(
        $(#[$doc])*
        pub struct $by<Tb>(core::marker::PhantomData<fn() -> Tb>);
        impl<Tb: Table> Cont for $by<Tb> {
            step!(<<$e as Exponent>::Pick<Tb> as Cont>::Apply<L, M, T, I, Th, N, J>);
        }
    )*};
}
dispatch! {
    /// Look the length exponent up in `Tb`.
    ByLength on L;
    /// Look the mass exponent up in `Tb`.
    ByMass on M;
    /// Look the time exponent up in `Tb`.
    ByTime on T;
    /// Look the current exponent up in `Tb`.
    ByCurrent on I;
    /// Look the temperature exponent up in `Tb`.
    ByTemperature on Th;
    /// Look the amount exponent up in `Tb`.
    ByAmount on N;
    /// Look the luminosity exponent up in `Tb`.
    ByLuminosity on J;
}

/// A node of the trie, one line per node (`src/dimension/names.rs`, generated).
macro_rules! table {
    ($name:ident, $base:ident: $n3:ty, $n2:ty, $n1:ty, $z:ty, $p1:ty, $p2:ty, $p3:ty) => {
        #[doc = concat!("A node of the name trie: the ", stringify!($base), " exponent.")]
        pub enum $name {}
        impl $crate::typelevel::dim::Table for $name {
            type AtN3 = $n3;
            type AtN2 = $n2;
            type AtN1 = $n1;
            type AtZ = $z;
            type AtP1 = $p1;
            type AtP2 = $p2;
            type AtP3 = $p3;
            type Else = Unnamed;
        }
    };
}
pub(crate) use table;
