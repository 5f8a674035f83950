//! Range and null spaces of typed matrices, with unit-consistent bases: twists of freedom
//! `Range J` (eq. 1.13) and wrenches of constraint `Null Jᵀ` (eq. 1.19).
//!
//! A mixed-unit subspace has no physically meaningful orthonormal basis (orthogonality is
//! Euclidean), but it does have bases. The rank is decided on the matrix balanced by
//! Uhlmann's diagonal scaling `B = D A E` (which removes any choice of units), with the
//! relative tolerance [`crate::inverse::RANK_TOLERANCE`]; given the rank, the bases are the
//! leading left and trailing right singular directions of the SI numbers (an orthogonal
//! decomposition, so no round-off is amplified). The subspaces are the same in any units;
//! only the particular basis vectors are not.

#[cfg(feature = "alloc")]
use alloc::vec::Vec;

use crate::dimension::Dimension;
#[cfg(feature = "alloc")]
use crate::dimension::Dimensionless;
use crate::error::LinalgError;
use crate::inverse::RANK_TOLERANCE;
use crate::kernels::{balance, jacobi_svd};
use crate::matrix::Matrix;
use crate::space::Shape;
#[cfg(feature = "alloc")]
use crate::space::TypedVector;
use crate::typelevel::storage::{MatrixStorage, Size, VectorStorage};
#[cfg(feature = "alloc")]
use crate::vector::Vector;

/// Bases of the range and the null space of a matrix.
#[cfg(feature = "alloc")]
pub struct Subspaces<K: Dimension, R: Shape, C: Shape> {
    /// A basis of `Range A`: vectors `A x` for `x` of unit scale, so of scale `K`.
    pub range: Vec<Vector<K, R>>,
    /// A basis of `Null A`, as dimensionless-scale vectors of the column space.
    pub null: Vec<Vector<Dimensionless, C>>,
}

impl<K: Dimension, R: Shape, C: Shape> Matrix<K, R, C> {
    /// Bases of `Range A` and `Null A`, unit-consistent (see the [module docs](crate::subspace)).
    #[cfg(feature = "alloc")]
    ///
    /// For a Jacobian, `range` holds the twists of freedom (per unit joint rate) and
    /// `j.transpose().subspaces()?.null` the wrenches of constraint; every twist of freedom
    /// pairs to zero power with every wrench of constraint (Theorem 2).
    pub fn subspaces(&self) -> Result<Subspaces<K, R, C>, LinalgError> {
        self.check_finite()?;
        let (range, null) = subspaces_si::<R::Len, C::Len>(self.as_si())?;
        Ok(Subspaces {
            range: range.into_iter().map(TypedVector::from_si).collect(),
            null: null.into_iter().map(TypedVector::from_si).collect(),
        })
    }

    /// The numerical rank, decided unit-invariantly as in [`Matrix::subspaces`].
    pub fn rank(&self) -> Result<usize, LinalgError> {
        self.check_finite()?;
        rank_si::<R::Len, C::Len>(self.as_si())
    }
}

/// The rank of the SI numbers of an `M × N` matrix, on the balanced matrix (independent of
/// the units).
fn rank_si<M: Size, N: Size>(a: &M::Matrix<N>) -> Result<usize, LinalgError> {
    let (m, n) = (M::N, N::N);
    let (mut d, mut e): (M::Vector, N::Vector) = (VectorStorage::zeros(), VectorStorage::zeros());
    balance(a.as_slice(), m, n, d.as_mut_slice(), e.as_mut_slice())?;
    let mut b: M::Matrix<N> = a.scale_rows_columns(&d, &e);
    let mut vb: N::Matrix<N> = N::identity();
    let balanced = jacobi_svd(b.as_mut_slice(), m, n, vb.as_mut_slice())?;
    let top = balanced.max();
    Ok(balanced
        .values()
        .iter()
        .filter(|&&s| s > RANK_TOLERANCE * top)
        .count())
}

/// The SI numbers of bases of the range (`M` components each) and of the null space (`N`).
#[cfg(feature = "alloc")]
type Bases<M, N> = (Vec<<M as Size>::Vector>, Vec<<N as Size>::Vector>);

/// [`Matrix::subspaces`] on the SI numbers of an `M × N` matrix. Generic over the sizes only,
/// so it is compiled once per size rather than once per pair of units spaces.
#[cfg(feature = "alloc")]
#[allow(clippy::indexing_slicing)] // The order is a permutation of the singular values' indices.
fn subspaces_si<M: Size, N: Size>(a: &M::Matrix<N>) -> Result<Bases<M, N>, LinalgError> {
    let (m, n) = (M::N, N::N);
    let rank = rank_si::<M, N>(a)?;
    // The bases, from an orthogonal decomposition of the SI numbers themselves: with the
    // rank known, the r largest singular directions span the range whatever the units,
    // and mapping back from the balanced matrix would amplify round-off by its scaling.
    let mut w: M::Matrix<N> = *a;
    let mut v: N::Matrix<N> = N::identity();
    let sigma = jacobi_svd(w.as_mut_slice(), m, n, v.as_mut_slice())?;
    let mut range = Vec::new();
    let mut null = Vec::new();
    for (position, j) in sigma.descending().into_iter().enumerate() {
        if position < rank {
            let s = sigma.values()[j];
            let mut u: M::Vector = VectorStorage::zeros();
            for (i, ui) in u.as_mut_slice().iter_mut().enumerate() {
                *ui = w.get(i, j).unwrap_or(0.0) / s;
            }
            range.push(u);
        } else {
            let mut x: N::Vector = VectorStorage::zeros();
            for (i, xi) in x.as_mut_slice().iter_mut().enumerate() {
                *xi = v.get(i, j).unwrap_or(0.0);
            }
            null.push(x);
        }
    }
    Ok((range, null))
}
