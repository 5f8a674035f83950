//! Type-level lists of dimensions, the raw material of units spaces.

use nalgebra::Const;

use super::dim::Dimension;
use super::dim::Dimensionless;
use super::exponent::*;
use super::logic::{Bool, True};
use super::storage::Size;

/// A list of dimensions: a tuple `(D₁, D₂, …, Dₙ)` of 0 to 16 of them.
///
/// Tuples rather than a recursive list, so that a shape prints as what it is —
/// `(Dimensionless, InverseLength)` — in every compile error.
pub trait List: 'static {
    /// Its length as a type.
    type Len: Size;
    /// Its length as an exponent (for `kⁿ` in determinants).
    type Count: Exponent;
    /// Every entry inverted.
    type Inv: List<Len = Self::Len, Count = Self::Count, Inv = Self>;
    /// Every entry multiplied by `X`.
    type Scaled<X: Dimension>: List<Len = Self::Len, Count = Self::Count>;
    /// The list of the same length with every entry dimensionless.
    type Ones: AllDimensionless + List<Len = Self::Len, Count = Self::Count>;
    /// The product of the entries.
    type Product: Dimension;
    /// Whether every entry is dimensionless.
    type Unitless: Bool;
    /// Exponents of entry `i`, if there is one.
    fn exponents(i: usize) -> Option<[i8; 7]>;
}

impl List for () {
    type Len = Const<0>;
    type Count = Z;
    type Inv = ();
    type Scaled<X: Dimension> = ();
    type Ones = ();
    type Product = Dimensionless;
    type Unitless = True;
    fn exponents(_: usize) -> Option<[i8; 7]> {
        None
    }
}
impl Sealed for () {}
impl AllDimensionless for () {}

/// A list whose entries are all dimensionless.
#[diagnostic::on_unimplemented(
    message = "this `Vector` or `Matrix` has components in different units, so this Euclidean operation is not consistent",
    label = "units not all the same",
    note = "Euclidean norms and dot products, the SVD, AᵀA, AAᵀ and the Moore–Penrose inverse need uniform units",
    note = "(Theorems 4–6, eq. 3.19); use a `Metric` (eq. 1.83), `weighted_svd` or `weighted_inverse` instead"
)]
pub trait AllDimensionless: List<Inv = Self> {}

/// Entry `I` of a list (or of a units space).
#[diagnostic::on_unimplemented(
    message = "this vector or matrix has no component {I}",
    label = "index {I} is out of range"
)]
pub trait Component<const I: usize> {
    /// The dimension of entry `I`.
    type Dim: Dimension;
}

// The product `D₁ × (D₂ × (… × 1))` and the conjunction of the entries' dimensionlessness.
macro_rules! product {
    () => { $crate::typelevel::dim::Dimensionless };
    ($d:ident $(, $rest:ident)*) => {
        <$d as $crate::typelevel::dim::Dimension>::Mul<product!($($rest),*)>
    };
}
macro_rules! unitless {
    () => { $crate::typelevel::logic::True };
    ($d:ident $(, $rest:ident)*) => {
        <<$d as $crate::typelevel::dim::Dimension>::IsDimensionless as $crate::typelevel::logic::Bool>::And<
            unitless!($($rest),*),
        >
    };
}
macro_rules! dimensionless {
    ($d:ident) => {
        $crate::typelevel::dim::Dimensionless
    };
}
pub(crate) use {dimensionless, product, unitless};

/// The list and component impls of the tuples of one length (their shape impls are in
/// [`crate::space`]).
macro_rules! tuple_list {
    ($n:literal, $count:ident: $first:ident $i0:literal $(, $d:ident $i:literal)*) => {
        impl<$first: Dimension $(, $d: Dimension)*> Sealed for ($first, $($d,)*) {}
        impl<$first: Dimension $(, $d: Dimension)*> List for ($first, $($d,)*) {
            type Len = Const<$n>;
            type Count = $count;
            type Inv = ($first::Inv, $($d::Inv,)*);
            type Scaled<X: Dimension> = ($first::Mul<X>, $($d::Mul<X>,)*);
            type Ones = (Dimensionless, $(dimensionless!($d),)*);
            type Product = product!($first $(, $d)*);
            type Unitless = unitless!($first $(, $d)*);
            fn exponents(i: usize) -> Option<[i8; 7]> {
                [$first::EXPONENTS $(, $d::EXPONENTS)*].get(i).copied()
            }
        }
        impl AllDimensionless for (Dimensionless, $(dimensionless!($d),)*) {}
        tuple_list!(@components [$first $(, $d)*] $first $i0 $(, $d $i)*);

    };
    (@components $all:tt $($d:ident $i:literal),+) => {
        $(tuple_list!(@component $all $d $i);)+
    };
    (@component [$($all:ident),+] $d:ident $i:literal) => {
        impl<$($all: Dimension),+> Component<$i> for ($($all,)+) {
            type Dim = $d;
        }
    };
}

tuple_list!(1, P1: D1 0);
tuple_list!(2, P2: D1 0, D2 1);
tuple_list!(3, P3: D1 0, D2 1, D3 2);
tuple_list!(4, P4: D1 0, D2 1, D3 2, D4 3);
tuple_list!(5, P5: D1 0, D2 1, D3 2, D4 3, D5 4);
tuple_list!(6, P6: D1 0, D2 1, D3 2, D4 3, D5 4, D6 5);
tuple_list!(7, P7: D1 0, D2 1, D3 2, D4 3, D5 4, D6 5, D7 6);
tuple_list!(8, P8: D1 0, D2 1, D3 2, D4 3, D5 4, D6 5, D7 6, D8 7);
tuple_list!(9, P9: D1 0, D2 1, D3 2, D4 3, D5 4, D6 5, D7 6, D8 7, D9 8);
tuple_list!(10, P10: D1 0, D2 1, D3 2, D4 3, D5 4, D6 5, D7 6, D8 7, D9 8, D10 9);
tuple_list!(11, P11: D1 0, D2 1, D3 2, D4 3, D5 4, D6 5, D7 6, D8 7, D9 8, D10 9, D11 10);
tuple_list!(12, P12: D1 0, D2 1, D3 2, D4 3, D5 4, D6 5, D7 6, D8 7, D9 8, D10 9, D11 10, D12 11);
tuple_list!(13, P13: D1 0, D2 1, D3 2, D4 3, D5 4, D6 5, D7 6, D8 7, D9 8, D10 9, D11 10, D12 11, D13 12);
tuple_list!(14, P14: D1 0, D2 1, D3 2, D4 3, D5 4, D6 5, D7 6, D8 7, D9 8, D10 9, D11 10, D12 11, D13 12, D14 13);
tuple_list!(15, P15: D1 0, D2 1, D3 2, D4 3, D5 4, D6 5, D7 6, D8 7, D9 8, D10 9, D11 10, D12 11, D13 12, D14 13, D15 14);
tuple_list!(16, P16: D1 0, D2 1, D3 2, D4 3, D5 4, D6 5, D7 6, D8 7, D9 8, D10 9, D11 10, D12 11, D13 12, D14 13, D15 14, D16 15);
