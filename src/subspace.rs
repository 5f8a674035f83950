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

use crate::dimension::{Dimension, Dimensionless};
use crate::error::LinalgError;
use crate::inverse::RANK_TOLERANCE;
use crate::kernels::{balance, jacobi_svd};
use crate::matrix::{Matrix, MatrixSi};
use crate::space::Shape;
use crate::space::TypedVector;
use crate::typelevel::storage::{MatrixStorage, Size, VectorStorage};
use crate::vector::{Vector, VectorSi};

/// Bases of the range and the null space of a matrix.
pub struct Subspaces<K: Dimension, R: Shape, C: Shape> {
    /// A basis of `Range A`: vectors `A x` for `x` of unit scale, so of scale `K`.
    pub range: Vec<Vector<K, R>>,
    /// A basis of `Null A`, as dimensionless-scale vectors of the column space.
    pub null: Vec<Vector<Dimensionless, C>>,
}

impl<K: Dimension, R: Shape, C: Shape> Matrix<K, R, C> {
    /// Bases of `Range A` and `Null A`, unit-consistent (see the [module docs](crate::subspace)).
    ///
    /// For a Jacobian, `range` holds the twists of freedom (per unit joint rate) and
    /// `j.transpose().subspaces()?.null` the wrenches of constraint; every twist of freedom
    /// pairs to zero power with every wrench of constraint (Theorem 2).
    #[allow(clippy::indexing_slicing)] // The order is a permutation of the singular values' indices.
    pub fn subspaces(&self) -> Result<Subspaces<K, R, C>, LinalgError> {
        self.check_finite()?;
        let (m, n) = (R::LEN, C::LEN);
        // The rank, on the balanced matrix (independent of the units).
        let (mut d, mut e): (VectorSi<R>, VectorSi<C>) =
            (VectorStorage::zeros(), VectorStorage::zeros());
        balance(
            self.as_si().as_slice(),
            R::LEN,
            C::LEN,
            d.as_mut_slice(),
            e.as_mut_slice(),
        )?;
        let mut b: MatrixSi<R, C> = self.as_si().scale_rows_columns(&d, &e);
        let mut vb: MatrixSi<C, C> = C::Len::identity();
        let balanced = jacobi_svd(b.as_mut_slice(), m, n, vb.as_mut_slice())?;
        let top = balanced.max();
        let rank = balanced
            .values()
            .iter()
            .filter(|&&s| s > RANK_TOLERANCE * top)
            .count();
        // The bases, from an orthogonal decomposition of the SI numbers themselves: with the
        // rank known, the r largest singular directions span the range whatever the units,
        // and mapping back from the balanced matrix would amplify round-off by its scaling.
        let mut w: MatrixSi<R, C> = *self.as_si();
        let mut v: MatrixSi<C, C> = C::Len::identity();
        let sigma = jacobi_svd(w.as_mut_slice(), m, n, v.as_mut_slice())?;
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by(|&i, &j| sigma.values()[j].total_cmp(&sigma.values()[i]));
        let mut range = Vec::new();
        let mut null = Vec::new();
        for (position, &j) in order.iter().enumerate() {
            if position < rank {
                let s = sigma.values()[j];
                let mut u: VectorSi<R> = VectorStorage::zeros();
                for (i, ui) in u.as_mut_slice().iter_mut().enumerate() {
                    *ui = w.get(i, j).unwrap_or(0.0) / s;
                }
                range.push(TypedVector::from_si(u));
            } else {
                let mut x: VectorSi<C> = VectorStorage::zeros();
                for (i, xi) in x.as_mut_slice().iter_mut().enumerate() {
                    *xi = v.get(i, j).unwrap_or(0.0);
                }
                null.push(TypedVector::from_si(x));
            }
        }
        Ok(Subspaces { range, null })
    }

    /// The numerical rank, decided unit-invariantly as in [`Matrix::subspaces`].
    pub fn rank(&self) -> Result<usize, LinalgError> {
        self.subspaces().map(|s| s.range.len())
    }
}
