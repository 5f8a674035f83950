//! Range and null spaces of typed matrices, with unit-consistent bases: twists of freedom
//! `Range J` (eq. 1.13) and wrenches of constraint `Null Jᵀ` (eq. 1.19).
//!
//! A mixed-unit subspace has no orthonormal basis (orthogonality is Euclidean), but it does
//! have bases. Here they are computed on the matrix balanced by Uhlmann's diagonal scaling
//! `B = D A E` (which removes any choice of units) and mapped back: `Range A = D⁻¹ Range B`,
//! `Null A = E Null B`. The rank is decided on `B`'s singular values with the relative
//! tolerance [`crate::inverse::RANK_TOLERANCE`], so it does not depend on the units either.

use crate::dimension::{Dimension, Dimensionless};
use crate::error::LinalgError;
use crate::inverse::{balance, jacobi_svd, RANK_TOLERANCE};
use crate::matrix::{Matrix, MatrixSi};
use crate::space::Shape;
use crate::typelevel::storage::{Length, MatrixStorage, VectorStorage};
use crate::vector::{Vector, VectorSi};

/// Bases of the range and the null space of a matrix.
pub struct Subspaces<K, R: Shape, C: Shape> {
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
    pub fn subspaces(&self) -> Result<Subspaces<K, R, C>, LinalgError> {
        self.check_finite()?;
        let (m, n) = (R::LEN, C::LEN);
        let (d, e) = balance::<R, C>(self.as_si())?;
        let mut w: MatrixSi<R, C> = self.as_si().scale_rows_columns(&d, &e);
        let mut v: MatrixSi<C, C> = C::Len::identity();
        let sigma = jacobi_svd(w.as_mut_slice(), m, n, v.as_mut_slice())?;
        let max = sigma.max();
        let mut range = Vec::new();
        let mut null = Vec::new();
        for (j, &s) in sigma.values().iter().enumerate() {
            if s > RANK_TOLERANCE * max {
                // D⁻¹ wⱼ / σⱼ.
                let mut u: VectorSi<R> = VectorStorage::zeros();
                for (i, ui) in u.as_mut_slice().iter_mut().enumerate() {
                    let wij = w.get(i, j).unwrap_or(0.0);
                    *ui = wij / s / d.as_slice().get(i).copied().unwrap_or(1.0);
                }
                range.push(Vector::from_si(u));
            } else {
                // E vⱼ.
                let mut x: VectorSi<C> = VectorStorage::zeros();
                for (i, xi) in x.as_mut_slice().iter_mut().enumerate() {
                    *xi = v.get(i, j).unwrap_or(0.0) * e.as_slice().get(i).copied().unwrap_or(1.0);
                }
                null.push(Vector::from_si(x));
            }
        }
        Ok(Subspaces { range, null })
    }

    /// The numerical rank, decided unit-invariantly as in [`Matrix::subspaces`].
    pub fn rank(&self) -> Result<usize, LinalgError> {
        self.subspaces().map(|s| s.range.len())
    }
}
