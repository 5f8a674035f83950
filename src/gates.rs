//! Gating traits of the typed operations: each is implemented only when an operation is
//! physically consistent, and its `#[diagnostic::on_unimplemented]` message is the compile
//! error a user sees otherwise. (The gates of earlier layers live with them:
//! `SameDimensionAs` in [`crate::dimension`], Hart's classes in [`crate::space`].)
//!
//! Most are *reflexive* (`impl<T> Gate<T> for T`) and are asked of computed types
//! (`U2: Pairing<Dual<U>>`). A reflexive impl never half-matches, so rustc reports the gate
//! itself, with its message, instead of a type mismatch deep inside the type-level lists.
//! Operators are generic over their right operand for the same reason: with one concrete
//! impl, rustc would infer the operand type and report a bare `E0308`. They are asked of
//! shapes and scales rather than of whole vectors, so that the line naming the two types
//! stays short; and their names are unique in the build, so rustc prints them without a path.

use crate::dimension::Dimension;
use crate::space::Shape;

/// The scales of two vectors or matrices are equal, for `+` and `-` (their shapes are asked
/// [`SameSpace`] or [`SameMatrixSpace`]).
#[diagnostic::on_unimplemented(
    // The two scales are named by rustc's help line below the message; in generic code they
    // are long projections, so the message itself does not repeat them.
    message = "cannot add or subtract vectors or matrices of different scales",
    label = "this one has another scale",
    note = "a scale is the units of the first component (m/s for a twist, N for a wrench, N·m for torques)"
)]
pub trait SameScale<S> {}
impl<S> SameScale<S> for S {}

/// The shapes of two vectors are the same units space, for `+` and `-` (their scales are
/// asked [`SameScale`]).
#[diagnostic::on_unimplemented(
    message = "cannot add or subtract vectors of different units spaces (a twist and a wrench, two frames or two robots)",
    label = "this vector has other units",
    note = "`x + y` needs both vectors in the same units space and frame (of the same robot)",
    note = "change frames first (`G * v`, eq. 1.4), and pair twists with wrenches (`v.pair(&w)`, eq. 1.35)"
)]
pub trait SameSpace<U: Shape>: Shape<Len = U::Len> {}
impl<U: Shape> SameSpace<U> for U {}

/// The second operand of a Euclidean dot product has the identity of the first (the same
/// frame, the same robot's joint space), for `x.dot(&y)`; asked of [`Shape::Identity`]
/// (with [`SameUnits`] of [`Shape::Units`]), so that the error names two frames or robots
/// rather than two shapes.
#[diagnostic::on_unimplemented(
    message = "cannot take the dot product of vectors in different spaces (two frames, two robots' joint spaces, or a tagged and an untagged vector)",
    label = "this vector is in another space",
    note = "`x.dot(&y)` needs both vectors in one frame or joint space; change frames first (`G * v`, eq. 1.4)"
)]
pub trait SameTag<T> {}
impl<T> SameTag<T> for T {}

/// The second operand of a Euclidean dot product has the units of the first, for
/// `x.dot(&y)` (asked of [`Shape::Units`], with [`SameTag`]).
#[diagnostic::on_unimplemented(
    message = "cannot take the dot product of vectors of different units",
    label = "this vector has other units",
    note = "`x.dot(&y)` needs both vectors in the same uniform units; `x.pair(&w)` pairs a vector with its dual (eq. 1.35)"
)]
pub trait SameUnits<U: Shape>: Shape {}
impl<U: Shape> SameUnits<U> for U {}

/// A vector's units are those of the space it is tagged into, for `x.tagged()`.
#[diagnostic::on_unimplemented(
    message = "`tagged()` keeps the units: this vector's units are not those of the space it is tagged into",
    label = "units of another space",
    note = "a twist is `[m/s, m/s, m/s, rad/s, rad/s, rad/s]`, a wrench `[N, N, N, N·m, N·m, N·m]`",
    note = "joint rates are rad/s and m/s in the order of the robot's joints"
)]
pub trait UnitsOf<U: Shape>: Shape<Len = U::Len> {}
impl<U: Shape> UnitsOf<U> for U {}

/// What a spatial inertia of frame `F` acts on: screws of motion (twists, spatial
/// accelerations) in `F`, for `I * x`.
#[diagnostic::on_unimplemented(
    message = "a spatial inertia acts on twists and spatial accelerations of its own frame, not on this vector",
    label = "not a twist in the inertia's frame",
    note = "`I V` is a momentum and `I A` a wrench (eq. 3.3–3.5); a wrench is already a force",
    note = "a twist of another frame needs `G` first (or the inertia `expressed_in` that frame)"
)]
pub trait MotionOf<U: Shape>: Shape<Len = U::Len> {}
impl<U: Shape> MotionOf<U> for U {}

/// The row (or column) shapes of two matrices are the same units space, for `+` and `-`
/// (their scales are asked [`SameScale`]).
#[diagnostic::on_unimplemented(
    message = "cannot add or subtract matrices with different units, frames or robots",
    label = "this matrix has other units",
    note = "`A + B` needs equal scale, row units and column units, in the same frames and joint spaces"
)]
pub trait SameMatrixSpace<U: Shape>: Shape<Len = U::Len> {}
impl<U: Shape> SameMatrixSpace<U> for U {}

/// The second operand of a pairing `⟨x, y⟩ = xᵀy` is in the dual space of the first.
#[diagnostic::on_unimplemented(
    message = "these vectors cannot be paired: the second is not in the dual space of the first (other units, or another frame or robot)",
    label = "not the dual of the first vector's space",
    note = "`⟨x, y⟩` needs shape(y) = shape(x)* (a twist pairs with a wrench to give power, eq. 1.35)"
)]
pub trait Pairing<T: Shape>: Shape<Len = T::Len> {}
impl<T: Shape> Pairing<T> for T {}

/// A vector in the column space of a matrix, for `A x`.
#[diagnostic::on_unimplemented(
    message = "this `Matrix` cannot act on this `Vector`: the vector's units, frame or robot are not those of the matrix's columns",
    label = "vector of the wrong units space",
    note = "`A x` needs the column units of `A` to be the shape of `x` (eq. 2.6–2.8)"
)]
pub trait ActsOn<C: Shape>: Shape<Len = C::Len> {}
impl<C: Shape> ActsOn<C> for C {}

/// Matrices whose inner units agree, for `A B`.
#[diagnostic::on_unimplemented(
    message = "cannot multiply these matrices: the rows of the right factor are not in the units (or frame) of the columns of the left",
    label = "inner units do not match",
    note = "`A B` needs C(A) = R(B)"
)]
pub trait Composable<C: Shape>: Shape<Len = C::Len> {}
impl<C: Shape> Composable<C> for C {}

/// A vector in the space a metric is defined on.
#[diagnostic::on_unimplemented(
    message = "this `Metric` is defined on another units space (or frame, or robot) than the one it is used on",
    label = "metric of another space",
    note = "a metric measures vectors of its own space only; move it by congruence (M' = GᵀMG, eq. 1.84) first"
)]
pub trait MetricOn<U: Shape>: Shape<Len = U::Len> {
    /// The dimension `D` of what the metric measures: `D` itself. The return types of the
    /// metric's products go through it, so that where the gate fails the result has no type
    /// and rustc reports the gate alone, not also a mismatch of an unreduced product.
    type Measured<D: Dimension>: Dimension;
}
impl<U: Shape> MetricOn<U> for U {
    type Measured<D: Dimension> = D;
}

/// Rows and columns in one and the same unit, for `symmetric_eigen`: only then are the
/// symmetry of a squarable matrix's numbers and the unit length of its eigenvectors the same
/// in every system of units (Theorem 3 makes only the eigenvalues invariant when `R = C` is
/// mixed). Asked as `R: SymmetricEigenUnits<C>`.
#[diagnostic::on_unimplemented(
    message = "`symmetric_eigen` needs a matrix from a space to itself whose rows and columns are all in one unit",
    label = "other row and column units, or mixed ones",
    note = "mixed units make symmetry and unit eigenvectors depend on the units; with R = C, `eigenvalues()` is consistent (Theorem 3)",
    note = "between two spaces (J Jᵀ: wrenches to twists, Λ: twists to wrenches) none is consistent; use `weighted_svd` or a `Metric`"
)]
pub trait SymmetricEigenUnits<C: Shape>: Shape<Len = C::Len> {}
#[diagnostic::do_not_recommend]
impl<U: crate::space::Uniform> SymmetricEigenUnits<U> for U {}
