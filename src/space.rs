//! Layer 2: units spaces in normal form.
//!
//! A vector whose components carry units `s·u₁, s·u₂, …, s·uₙ` lives in the units space
//! with *scale* `s` (a [`Dimension`]) and *shape* `u = (1, u₂, …, uₙ)` (a [`Shape`]): the
//! first entry of a shape is always dimensionless. In this normal form, proportional units
//! are equal types, and the dual space (covectors: wrenches for twists) is the entrywise
//! inverse shape [`Dual<U>`], again in normal form.
//!
//! | space | scale | shape |
//! |---|---|---|
//! | twist `[v; ω]` | m/s | `(1, 1, 1, 1/m, 1/m, 1/m)` |
//! | wrench `[f; n]` | N | `(1, 1, 1, m, m, m)` = twist shape* |
//! | joint rates of an R-R-R-P arm | rad/s | `(1, 1, 1, m)` |
//!
//! Shapes are written with [`shape!`](crate::shape), or [`UniformShape<N>`] for `N`
//! components of the same units. Hart's classes of matrices are marker traits:
//! [`Uniform`] (on a shape), [`Squarable`] (`R = C`) and [`DimensionallySymmetric`]
//! (`R = C*`).
//!
//! ```
//! use kinestat::{shape, Shape, Dual};
//! use kinestat::dimension::{Dimensionless, InverseLength, Length};
//! type Twist = shape![Dimensionless, Dimensionless, Dimensionless, InverseLength, InverseLength, InverseLength];
//! type Wrench = shape![Dimensionless, Dimensionless, Dimensionless, Length, Length, Length];
//! fn same<T>(_: core::marker::PhantomData<T>, _: core::marker::PhantomData<T>) {}
//! same(core::marker::PhantomData::<Dual<Twist>>, core::marker::PhantomData::<Wrench>);
//! assert_eq!(<Twist as Shape>::LEN, 6);
//! ```

use core::fmt;
use core::ops::{Add, AddAssign, Div, Mul, Neg, Sub, SubAssign};

use nalgebra::Const;

use crate::dimension::Dimensionless;
use crate::typelevel::exponent::*;
use crate::typelevel::exponent::{Exponent, Sealed};
use crate::typelevel::list::{dimensionless, product, unitless, Component, List};
use crate::typelevel::logic::Bool;
use crate::typelevel::storage::Size;
pub use crate::typelevel::Dimension;

/// A units space's shape in normal form: a list of dimensions whose first entry is
/// dimensionless.
///
/// This (with [`Dimension`] for scales) is the only bound generic code needs.
#[diagnostic::on_unimplemented(
    message = "`{Self}` is not a units-space shape in normal form",
    note = "a shape is a list of dimensions whose first entry is dimensionless, written with `shape![…]` or `UniformShape<N>`"
)]
pub trait Shape: 'static + Sealed + Sized {
    /// The number of components, as a type.
    type Len: Size;
    /// The number of components, as an exponent (for `kⁿ` in determinants).
    type Count: Exponent;
    /// The dual shape `u* = (1, 1/u₂, …, 1/uₙ)`.
    type Dual: Shape<Len = Self::Len, Count = Self::Count, Dual = Self>;
    /// The uniform shape of the same length.
    type Ones: Uniform + Shape<Len = Self::Len, Count = Self::Count>;
    /// `Π uᵢ`.
    type Product: Dimension;
    /// Whether the shape is uniform, `(1, 1, …, 1)`, as a type (the choice of a robot's
    /// joint-force space, [`crate::robot::Robot::ForcesSide`]).
    type IsUniform: Bool;
    /// The identity of the space: the space itself for a named tagged space
    /// (`TwistShape<F>`, `Joints<R>`), the frame of an [`InFrame`], [`Untagged`] for a shape
    /// written as a list. With [`Shape::Units`] it determines the shape, and gates that
    /// compare spaces compare the two apart, so that their errors name a frame or a robot
    /// rather than two lists of dimensions.
    type Identity: 'static;
    /// The units of the space without its identity (the shape itself for a list).
    type Units: Shape;
    /// The vectors of scale `S` in this space: [`crate::screw::Twist<F, S>`] for
    /// `TwistShape<F>`, [`crate::screw::Wrench<F, S>`], [`crate::robot::JointVector<R, S>`]
    /// for a joint space, [`Coordinates<S, U>`](crate::Coordinates) for a list or an
    /// [`InFrame`]. Chosen by the shape alone, so that a product's type is known in generic
    /// code (`Vector<Prod<K, S>, R>`); its bounds are what generic code knows of a vector.
    type Vector<S: Dimension>: TypedVector<Scale = S, Shape = Self>
        + Operand<Scale = S, Rows = Self, Columns = NoColumns>
        + RightFactor<Self>
        + Add<Output = Self::Vector<S>>
        + Sub<Output = Self::Vector<S>>
        + AddAssign
        + SubAssign
        + Neg<Output = Self::Vector<S>>
        + Mul<f64, Output = Self::Vector<S>>
        + Div<f64, Output = Self::Vector<S>>
        + core::iter::Sum
        + for<'a> core::iter::Sum<&'a Self::Vector<S>>;
    /// The number of components.
    const LEN: usize = <Self::Len as Size>::N;
    /// Exponents of the shape's entry `i`, if there is one.
    fn exponents(i: usize) -> Option<[i8; 7]>;
    /// The identity of the space, if it is tagged: its kind (`"frame"` or `"joints"`) and
    /// name (`"Scara link 2"`, `"Scara"`).
    fn tag() -> Option<TagName> {
        None
    }
    /// Whether dimensionless component `i` is an angle (a revolute joint's position), so
    /// that it is written `rad` rather than as a pure number.
    fn is_angle(_i: usize) -> bool {
        false
    }
}

/// The SI storage of a vector of shape `U`: `SVector<f64, N>`.
pub type VectorSi<U> = <<U as Shape>::Len as Size>::Vector;

/// A vector in a units space: what every kind of vector is ([`Shape::Vector`]), and what
/// generic code over a shape `U` knows of a `Vector<S, U>`. The operations are methods and
/// operators of the kinds themselves; this trait is their common core.
pub trait TypedVector: Copy + PartialEq + fmt::Debug + fmt::Display + 'static {
    /// The scale `S`: the units of the first component.
    type Scale: Dimension;
    /// The shape `U`: each component's units divided by the scale.
    type Shape: Shape;
    /// From SI values.
    fn from_si(si: VectorSi<Self::Shape>) -> Self;
    /// The SI values.
    fn as_si(&self) -> &VectorSi<Self::Shape>;
    /// The SI values, by value.
    fn into_si(self) -> VectorSi<Self::Shape> {
        *self.as_si()
    }
    /// The zero vector.
    fn zeros() -> Self {
        Self::from_si(crate::typelevel::storage::VectorStorage::zeros())
    }
}

/// What a matrix multiplies from the right — a vector or a matrix — by its scale, its rows
/// and its columns (none for a vector). `A x` and `A B` are one operator over this trait, so
/// that a mistake is reported by the right factor's own rule ([`RightFactor`]) and `A x`
/// compiles in code generic over the shapes.
pub trait Operand: Sized {
    /// The scale: of a vector, the units of its first component; of a matrix, its `K`.
    type Scale: Dimension;
    /// The shape of a vector, the rows of a matrix.
    type Rows: Shape;
    /// [`NoColumns`] for a vector, the columns of a matrix.
    type Columns: Columns;
    /// The SI values.
    fn storage(&self) -> &<Self::Columns as Columns>::Storage<<Self::Rows as Shape>::Len>;
}

/// A right factor — a vector or a matrix — that a matrix with columns `C` multiplies: a
/// vector whose shape the matrix acts on ([`ActsOn`](crate::gates::ActsOn)), a matrix whose
/// rows are `C` ([`Composable`](crate::gates::Composable)). Each kind asks its own gate, so
/// the error says which rule failed.
pub trait RightFactor<C: Shape>: Operand<Rows: Shape<Len = C::Len>> {}

/// The columns of a right factor ([`Operand`]): what its storage is and what `A x` gives.
pub trait Columns: 'static {
    /// The storage of a factor with `L` rows.
    type Storage<L: Size>;
    /// `A x` for `A` of scale `K` and rows `R`.
    type Product<K: Dimension, R: Shape>;
    /// `A x` on the SI values.
    fn premultiply<K: Dimension, R: Shape, L: Size>(
        a: &<R::Len as Size>::Matrix<L>,
        x: &Self::Storage<L>,
    ) -> Self::Product<K, R>;
    /// `Aᵀ x` on the SI values for `A` with `L` rows and `R` columns, `Aᵀ` not formed.
    fn tr_premultiply<K: Dimension, R: Shape, L: Size>(
        a: &L::Matrix<R::Len>,
        x: &Self::Storage<L>,
    ) -> Self::Product<K, R>;
}

/// The columns of a vector: none.
pub enum NoColumns {}

impl Columns for NoColumns {
    type Storage<L: Size> = L::Vector;
    type Product<K: Dimension, R: Shape> = R::Vector<K>;
    #[inline(always)]
    fn premultiply<K: Dimension, R: Shape, L: Size>(
        a: &<R::Len as Size>::Matrix<L>,
        x: &L::Vector,
    ) -> R::Vector<K> {
        TypedVector::from_si(crate::typelevel::storage::MatrixStorage::mul_vector(a, x))
    }
    #[inline(always)]
    fn tr_premultiply<K: Dimension, R: Shape, L: Size>(
        a: &L::Matrix<R::Len>,
        x: &L::Vector,
    ) -> R::Vector<K> {
        TypedVector::from_si(crate::typelevel::storage::MatrixStorage::tr_mul_vector(
            a, x,
        ))
    }
}

/// A coordinate frame, used as a phantom type. Its name ([`Tag::write_name`]) is written with serialized
/// twists, wrenches and matrices and checked when they are read back. Declare one with
/// [`frame!`](crate::frame!).
pub trait Frame: Tag {}

/// The identity of a tagged units space: a coordinate frame ([`crate::frame::Frame`]) or a
/// robot's joint space ([`crate::robot::Robot`]). Two spaces of equal units but different
/// tags are different types, so their vectors neither add nor pair.
pub trait Tag: 'static {
    /// What the tag names: `"frame"` or `"joints"` (a robot's joint space).
    fn kind() -> &'static str {
        "frame"
    }
    /// Writes the name that serialized data carries and that is checked on reading
    /// (`"Scara link 2"`); [`TagName::of`] makes it a value that prints it.
    fn write_name(out: &mut core::fmt::Formatter<'_>) -> core::fmt::Result;
    /// Writes the identity that serialized data carries and that is checked on reading: unique
    /// per type, so that two robots or frames of one name (a user's `Scara` and the
    /// catalogue's, a hand-written tag named "Scara link 2") do not read each other's data.
    /// The type's path (`"kinestat::catalogue::Scara"`); a robot's link frames add their
    /// number (`"kinestat::catalogue::Scara link 2"`).
    ///
    /// The path is `core::any::type_name`'s, whose exact text Rust does not promise to keep
    /// from one compiler release to the next: data written by a build of one release and read
    /// by a build of another whose text differs is refused (a mismatch of identity), never read
    /// as another space's. For files kept across toolchains, a hand-written tag can write an
    /// identity of its own here.
    fn write_identity(out: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        out.write_str(core::any::type_name::<Self>())
    }
    /// Whether dimensionless component `i` of a space with this tag is an angle.
    fn is_angle(_i: usize) -> bool {
        false
    }
}

/// The identity of a tagged space as data: the kind of its [`Tag`] (`"frame"` or `"joints"`)
/// and, through `Display`, its name. Needs no allocation.
///
/// ```
/// use kinestat::catalogue::Scara;
/// use kinestat::robot::Link;
/// use kinestat::space::TagName;
/// let tag = TagName::of::<Link<Scara, 2>>();
/// assert_eq!((tag.kind(), tag.to_string().as_str()), ("frame", "Scara link 2"));
/// ```
#[derive(Clone, Copy)]
pub struct TagName {
    kind: &'static str,
    write: fn(&mut core::fmt::Formatter<'_>) -> core::fmt::Result,
    identity: fn(&mut core::fmt::Formatter<'_>) -> core::fmt::Result,
}

impl TagName {
    /// The identity of the tag `T`.
    pub fn of<T: Tag>() -> Self {
        TagName {
            kind: T::kind(),
            write: T::write_name,
            identity: T::write_identity,
        }
    }
    /// What the tag names: `"frame"` or `"joints"`.
    pub fn kind(&self) -> &'static str {
        self.kind
    }
    /// The written identity ([`Tag::write_identity`]), as serialized data carries it.
    ///
    /// ```
    /// use kinestat::catalogue::Scara;
    /// use kinestat::robot::Link;
    /// use kinestat::space::TagName;
    /// let tag = TagName::of::<Link<Scara, 2>>();
    /// assert_eq!(tag.identity().to_string(), "kinestat::catalogue::Scara link 2");
    /// ```
    pub fn identity(&self) -> impl core::fmt::Display {
        struct Identity(fn(&mut core::fmt::Formatter<'_>) -> core::fmt::Result);
        impl core::fmt::Display for Identity {
            fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                (self.0)(f)
            }
        }
        Identity(self.identity)
    }
}

impl core::fmt::Display for TagName {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        (self.write)(f)
    }
}

impl core::fmt::Debug for TagName {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(f, "{}({:?})", self.kind, format_args!("{self}"))
    }
}

/// The identity ([`Shape::Identity`]) of a shape written as a list of dimensions: no frame,
/// no robot. Never constructed.
pub enum Untagged {}

/// A units space `U` tagged with `T`, a frame: for shapes without a named tagged space
/// (three velocities in a frame), made by [`crate::Coordinates::tagged_with`]. Same units,
/// different space: a vector in frame 2 is not added to one in frame 0.
pub struct InFrame<T, U>(core::marker::PhantomData<fn() -> (T, U)>);

impl<T, U: Component<I>, const I: usize> Component<I> for InFrame<T, U> {
    type Dim = <U as Component<I>>::Dim;
}

impl<T, U> crate::typelevel::exponent::Sealed for InFrame<T, U> {}

/// A tagged space has the units of its untagged one; only its identity differs.
impl<T: Tag, U: Shape> Shape for InFrame<T, U> {
    type Len = U::Len;
    type Count = U::Count;
    type Dual = InFrame<T, U::Dual>;
    type Ones = U::Ones;
    type Product = U::Product;
    type IsUniform = U::IsUniform;
    type Identity = T;
    type Units = U;
    type Vector<S: Dimension> = crate::vector::Coordinates<S, Self>;
    fn exponents(i: usize) -> Option<[i8; 7]> {
        U::exponents(i)
    }
    fn tag() -> Option<TagName> {
        Some(TagName::of::<T>())
    }
    fn is_angle(i: usize) -> bool {
        T::is_angle(i)
    }
}

impl<T: Tag, U: Shape> TaggedSpace for InFrame<T, U> {
    type Untagged = U;
}

/// A units space with an identity — a frame, a robot's joint space — and the shape of its
/// units without it: [`crate::screw::TwistShape<F>`] has the units of
/// [`crate::screw::AxisShape`], [`crate::robot::Joints<R>`] those of `R`'s joint list.
pub trait TaggedSpace: Shape {
    /// The same units, without the identity.
    type Untagged: Shape<Len = Self::Len>;
}

/// A named tagged space: `$name<P>` has the units of `$untagged` and the identity of `P`.
///
/// Twists, wrenches and joint spaces are types of their own rather than `InFrame<F, …>`, so
/// that a compile error prints `TwistShape<Base>`, not a list of exponents.
macro_rules! tagged_space {
    ($(#[$doc:meta])* $name:ident<$p:ident: $bound:path>, units $untagged:ty, dual $dual:ty, vectors $vector:ident) => {
        $(#[$doc])*
        pub struct $name<$p> {
            _tag: core::marker::PhantomData<fn() -> $p>,
            _never: core::convert::Infallible,
        }
        impl<$p> $crate::typelevel::exponent::Sealed for $name<$p> {}
        impl<$p: $bound> $crate::space::Shape for $name<$p> {
            type Len = <$untagged as $crate::space::Shape>::Len;
            type Count = <$untagged as $crate::space::Shape>::Count;
            type Dual = $dual;
            type Ones = <$untagged as $crate::space::Shape>::Ones;
            type Product = <$untagged as $crate::space::Shape>::Product;
            type IsUniform = <$untagged as $crate::space::Shape>::IsUniform;
            type Identity = Self;
            type Units = $untagged;
            type Vector<S: $crate::dimension::Dimension> = $vector<$p, S>;
            fn exponents(i: usize) -> Option<[i8; 7]> {
                <$untagged as $crate::space::Shape>::exponents(i)
            }
            fn tag() -> Option<$crate::space::TagName> {
                Some($crate::space::TagName::of::<$p>())
            }
            fn is_angle(i: usize) -> bool {
                <$p as $crate::space::Tag>::is_angle(i)
            }
        }
        impl<$p: $bound> $crate::space::TaggedSpace for $name<$p> {
            type Untagged = $untagged;
        }
        impl<$p: $bound, const I: usize> $crate::typelevel::list::Component<I> for $name<$p>
        where
            $untagged: $crate::typelevel::list::Component<I>,
        {
            type Dim = <$untagged as $crate::typelevel::list::Component<I>>::Dim;
        }
    };
}
pub(crate) use tagged_space;

#[diagnostic::do_not_recommend]
impl<T: Tag, U: Uniform> Uniform for InFrame<T, U> {}

/// Hart's *uniform* class: every component in the same units (shape `(1, 1, …, 1)`), so
/// Euclidean norms, dot products and the SVD are physically consistent.
#[diagnostic::on_unimplemented(
    message = "this `Vector` or `Matrix` has components in different units, so this Euclidean operation is not consistent",
    label = "units not all the same",
    note = "Euclidean norms and dot products, the SVD, AᵀA, AAᵀ and the Moore–Penrose inverse need uniform units",
    note = "(Theorems 4–6, eq. 3.19); use a `Metric` (eq. 1.83), `weighted_svd` or `weighted_inverse` instead"
)]
pub trait Uniform: Shape<Dual = Self> {}

/// Hart's *squarable* class: row units equal column units (`R = C`), so `A x = λ x` is
/// physically consistent (Theorem 3, eq. 2.15). Asked as `R: Squarable<C>`.
#[diagnostic::on_unimplemented(
    message = "this `Matrix` is not squarable: its row units differ from its column units, so its eigenvalues and trace are not consistent",
    label = "row units ≠ column units",
    note = "eigenvalues, eigenvectors and the trace need R = C (Theorem 3, eq. 2.15)",
    note = "for a manipulability measure use a metric (`Metric`, `weighted_svd`)"
)]
pub trait Squarable<C: Shape>: Shape<Len = C::Len> {}
impl<C: Shape> Squarable<C> for C {}

/// Hart's *dimensionally symmetric* class: row units are the dual of the column units
/// (`R = C*`), as for a metric or a Cholesky factorisation. Asked as
/// `R: DimensionallySymmetric<Dual<C>>`.
#[diagnostic::on_unimplemented(
    message = "this `Matrix` is not dimensionally symmetric: its row units are not the dual of its column units",
    label = "R ≠ C*",
    note = "metrics and Cholesky factorisations need R = C*, so that xᵀ M x is one quantity (eq. 1.83)"
)]
pub trait DimensionallySymmetric<T: Shape>: Shape<Len = T::Len> {}
impl<T: Shape> DimensionallySymmetric<T> for T {}

/// The dual shape `u*` of `U` (wrenches for twists, joint forces for joint rates).
pub type Dual<U> = <U as Shape>::Dual;

/// `N` components in the same units.
pub type UniformShape<const N: usize> = <Const<N> as UniformOf>::Shape;

/// The uniform shape of each length from 1 to 16.
pub trait UniformOf {
    /// `(1, 1, …, 1)`.
    type Shape: Uniform;
}

/// A list of component dimensions split into normal form: `(d₁, …, dₙ) = d₁ · (1, d₂/d₁, …)`.
pub trait Normalize {
    /// `d₁`.
    type Scale: Dimension;
    /// `(1, d₂/d₁, …, dₙ/d₁)`.
    type Shape: Shape;
}

/// The shape, uniform, normal-form and uniform-of-length impls of the tuples of one length:
/// a tuple is a shape when its first entry is dimensionless.
macro_rules! tuple_shape {
    ($n:literal, $count:ident: $($d:ident),*) => {
        impl<$($d: Dimension),*> Shape for (Dimensionless, $($d,)*) {
            type Len = Const<$n>;
            type Count = $count;
            type Dual = (Dimensionless, $($d::Inv,)*);
            type Ones = (Dimensionless, $(dimensionless!($d),)*);
            type Product = product!($($d),*);
            type IsUniform = unitless!($($d),*);
            type Identity = Untagged;
            type Units = Self;
            type Vector<S: Dimension> = crate::vector::Coordinates<S, Self>;
            fn exponents(i: usize) -> Option<[i8; 7]> {
                <Self as List>::exponents(i)
            }
        }
        #[diagnostic::do_not_recommend]
        impl Uniform for (Dimensionless, $(dimensionless!($d),)*) {}

        impl<D1: Dimension $(, $d: Dimension)*> Normalize for (D1, $($d,)*) {
            type Scale = D1;
            type Shape = (Dimensionless, $($d::Div<D1>,)*);
        }

        impl UniformOf for Const<$n> {
            type Shape = (Dimensionless, $(dimensionless!($d),)*);
        }
    };
}
tuple_shape!(1, P1: );
tuple_shape!(2, P2: D2);
tuple_shape!(3, P3: D2, D3);
tuple_shape!(4, P4: D2, D3, D4);
tuple_shape!(5, P5: D2, D3, D4, D5);
tuple_shape!(6, P6: D2, D3, D4, D5, D6);
tuple_shape!(7, P7: D2, D3, D4, D5, D6, D7);
tuple_shape!(8, P8: D2, D3, D4, D5, D6, D7, D8);
tuple_shape!(9, P9: D2, D3, D4, D5, D6, D7, D8, D9);
tuple_shape!(10, P10: D2, D3, D4, D5, D6, D7, D8, D9, D10);
tuple_shape!(11, P11: D2, D3, D4, D5, D6, D7, D8, D9, D10, D11);
tuple_shape!(12, P12: D2, D3, D4, D5, D6, D7, D8, D9, D10, D11, D12);
tuple_shape!(13, P13: D2, D3, D4, D5, D6, D7, D8, D9, D10, D11, D12, D13);
tuple_shape!(14, P14: D2, D3, D4, D5, D6, D7, D8, D9, D10, D11, D12, D13, D14);
tuple_shape!(15, P15: D2, D3, D4, D5, D6, D7, D8, D9, D10, D11, D12, D13, D14, D15);
tuple_shape!(16, P16: D2, D3, D4, D5, D6, D7, D8, D9, D10, D11, D12, D13, D14, D15, D16);

/// A shape from its entries: `shape![Dimensionless, Dimensionless, InverseLength]`.
///
/// The first entry must be `Dimensionless` (normal form); to describe a space by the
/// dimensions of its components instead, use [`Normalize`] through [`crate::Coordinates::from_components`].
#[macro_export]
macro_rules! shape {
    ($($entry:ty),* $(,)?) => { ($($entry,)*) };
}
