//! Type-level lists of dimensions, the raw material of units spaces.

use core::marker::PhantomData;

use nalgebra::Const;

use super::dim::Dimension;
use super::exponent::{Exponent, Sealed};
use super::logic::{Bool, True};
use super::storage::{Next, Size};
use crate::dimension::Dimensionless;

/// The empty list.
pub enum Nil {}

/// A list with head `D` and tail `T`.
pub struct Cons<D, T>(PhantomData<fn() -> (D, T)>);

/// A list of dimensions.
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

impl List for Nil {
    type Len = Const<0>;
    type Count = super::exponent::Z;
    type Inv = Nil;
    type Scaled<X: Dimension> = Nil;
    type Ones = Nil;
    type Product = Dimensionless;
    type Unitless = True;
    fn exponents(_: usize) -> Option<[i8; 7]> {
        None
    }
}

impl<D: Dimension, T: List> List for Cons<D, T>
where
    T::Len: Next,
{
    type Len = <T::Len as Next>::Next;
    type Count = <T::Count as Exponent>::Succ;
    type Inv = Cons<D::Inv, T::Inv>;
    type Scaled<X: Dimension> = Cons<D::Mul<X>, T::Scaled<X>>;
    type Ones = Cons<Dimensionless, T::Ones>;
    type Product = D::Mul<T::Product>;
    type Unitless = <D::IsDimensionless as Bool>::And<T::Unitless>;
    fn exponents(i: usize) -> Option<[i8; 7]> {
        if i == 0 {
            Some(D::EXPONENTS)
        } else {
            T::exponents(i - 1)
        }
    }
}

/// A list whose entries are all dimensionless.
#[diagnostic::on_unimplemented(
    message = "this `Vector` or `Matrix` has components in different units (as a `Twist`, a `Wrench` or mixed `JointRates` do), so this Euclidean operation is not physically consistent",
    label = "units not all the same",
    note = "Euclidean norms and dot products, the SVD, AᵀA, AAᵀ and the Moore–Penrose inverse need uniform units (Theorems 4–6, eq. 3.19); use a `Metric` (|x|_M, eq. 1.83), `weighted_svd` or the weighted generalized inverse `weighted_inverse` instead"
)]
pub trait AllDimensionless: List<Inv = Self> {}
impl AllDimensionless for Nil {}
#[diagnostic::do_not_recommend]
impl<T: AllDimensionless> AllDimensionless for Cons<Dimensionless, T> where T::Len: Next {}

/// Entry `I` of a list (or of a units space).
#[diagnostic::on_unimplemented(
    message = "this vector or matrix has no component {I}",
    label = "index {I} is out of range"
)]
pub trait Component<const I: usize> {
    /// The dimension of entry `I`.
    type Dim: Dimension;
}

impl<D: Dimension, T> Component<0> for Cons<D, T> {
    type Dim = D;
}

macro_rules! component {
    ($($i:literal => $p:literal),*) => {
        $(impl<D, T: Component<$p>> Component<$i> for Cons<D, T> {
            type Dim = <T as Component<$p>>::Dim;
        })*
    };
}
component!(1 => 0, 2 => 1, 3 => 2, 4 => 3, 5 => 4, 6 => 5, 7 => 6, 8 => 7, 9 => 8, 10 => 9,
           11 => 10, 12 => 11, 13 => 12, 14 => 13, 15 => 14);

/// A units space `U` tagged with `T`: a coordinate frame for twists and wrenches, a joint
/// list for joint rates. Same units, different space: a twist in frame 2 is not added to
/// one in frame 0.
pub struct Tagged<T, U>(PhantomData<fn() -> (T, U)>);

impl<T, U: Component<I>, const I: usize> Component<I> for Tagged<T, U> {
    type Dim = <U as Component<I>>::Dim;
}

impl Sealed for Nil {}
impl<D, T> Sealed for Cons<D, T> {}
impl<T, U> Sealed for Tagged<T, U> {}
