//! Fixed-size nalgebra storage chosen by a type-level length.
//!
//! A units space knows its length only as a type (`Const<6>`), never as a `const N: usize`
//! that could be written into `SMatrix<f64, M, N>` (stable Rust cannot compute const
//! arguments from associated items). So the storage of a vector or matrix is an associated
//! type of its length, and each storage operation is a trait method. All of it is
//! implemented once, generically, for every `Const<N>`: after inlining, the typed
//! operations are exactly nalgebra's.

#[cfg(feature = "alloc")]
use nalgebra::DMatrix;
use nalgebra::{Const, SMatrix, SVector};

/// A length of a units space, `Const<N>` for some `N`; carries the fixed-size storage.
pub trait Size: Copy + 'static + Send + Sync {
    /// The number of components.
    const N: usize;
    /// `[T; N]`.
    type Array<T: Copy>: Copy + AsRef<[T]> + AsMut<[T]>;
    /// `SVector<f64, N>`.
    type Vector: VectorStorage<Self>;
    /// `[f(0), f(1), …, f(N − 1)]`, calling `f` in order.
    fn array_from_fn<T: Copy>(f: impl FnMut(usize) -> T) -> Self::Array<T>;
    /// `[value; N]`, built in place (no closure, no move of the finished array).
    fn array_filled<T: Copy>(value: T) -> Self::Array<T>;
    /// `SMatrix<f64, N, C::N>`, the storage of a matrix with `N` rows and `C` columns.
    type Matrix<C: Size>: MatrixStorage<Self, C>;
    /// `SMatrix<f64, M, N>`: the storage of a matrix with this many *columns*.
    #[doc(hidden)]
    type Rows<const M: usize>: MatrixStorage<Const<M>, Self>;

    /// `a · b` where `b` has this many columns.
    #[doc(hidden)]
    fn premul<const M: usize, const K: usize>(
        a: &SMatrix<f64, M, K>,
        b: &<Const<K> as Size>::Matrix<Self>,
    ) -> <Const<M> as Size>::Matrix<Self>;

    /// `a · b` into `out`, where `b` has this many columns.
    #[doc(hidden)]
    fn premul_to<const M: usize, const K: usize>(
        a: &SMatrix<f64, M, K>,
        b: &<Const<K> as Size>::Matrix<Self>,
        out: &mut <Const<M> as Size>::Matrix<Self>,
    );

    /// `aᵀ · b` where `b` has this many columns.
    #[doc(hidden)]
    fn tr_premul<const K: usize, const M: usize>(
        a: &SMatrix<f64, K, M>,
        b: &<Const<K> as Size>::Matrix<Self>,
    ) -> <Const<M> as Size>::Matrix<Self>;
    /// `L⁻¹ b` where `b` has this many columns (dispatch helper for [`Size::solve_lower`]).
    #[doc(hidden)]
    fn solve_lower_rows<const K: usize>(
        l: &SMatrix<f64, K, K>,
        b: &<Const<K> as Size>::Matrix<Self>,
    ) -> <Const<K> as Size>::Matrix<Self>;
    /// `L⁻ᵀ b` where `b` has this many columns.
    #[doc(hidden)]
    fn solve_lower_transpose_rows<const K: usize>(
        l: &SMatrix<f64, K, K>,
        b: &<Const<K> as Size>::Matrix<Self>,
    ) -> <Const<K> as Size>::Matrix<Self>;
    /// `M⁻¹` by Cholesky; `None` if not positive definite.
    fn cholesky_inverse(m: &Self::Matrix<Self>) -> Option<Self::Matrix<Self>>;
    /// A Gram matrix's inverse and the Frobenius condition of its unit-diagonal scaling
    /// (`kernels::equilibrated_inverse`).
    #[doc(hidden)]
    fn equilibrated_inverse(m: &Self::Matrix<Self>) -> Option<(Self::Matrix<Self>, f64)>;

    /// Inverse by LU decomposition; `None` if exactly singular.
    fn try_inverse(m: &Self::Matrix<Self>) -> Option<Self::Matrix<Self>>;
    /// Determinant by LU decomposition, as a product that cannot overflow.
    fn determinant(m: &Self::Matrix<Self>) -> crate::kernels::ScaledProduct;
    /// Trace.
    fn trace(m: &Self::Matrix<Self>) -> f64;
    /// Lower Cholesky factor `L` with `m = L Lᵀ`; `None` if not positive definite.
    fn cholesky(m: &Self::Matrix<Self>) -> Option<Self::Matrix<Self>>;
    /// `L⁻¹ b` for lower-triangular `L`, for each column of `b`.
    fn solve_lower<C: Size>(l: &Self::Matrix<Self>, b: &Self::Matrix<C>) -> Self::Matrix<C>;
    /// `L⁻ᵀ b` for lower-triangular `L`, for each column of `b`.
    fn solve_lower_transpose<C: Size>(
        l: &Self::Matrix<Self>,
        b: &Self::Matrix<C>,
    ) -> Self::Matrix<C>;
    /// `L⁻¹ b` for one vector.
    fn solve_lower_vector(l: &Self::Matrix<Self>, b: &Self::Vector) -> Self::Vector;
    /// `L⁻ᵀ b` for one vector.
    fn solve_lower_transpose_vector(l: &Self::Matrix<Self>, b: &Self::Vector) -> Self::Vector;
    /// The identity.
    fn identity() -> Self::Matrix<Self>;
    /// A diagonal matrix.
    fn from_diagonal(d: &Self::Vector) -> Self::Matrix<Self>;
}

/// Storage of a vector: `SVector<f64, N>`.
pub trait VectorStorage<L: Size>:
    Copy
    + PartialEq
    + core::fmt::Debug
    + Send
    + Sync
    + core::ops::Add<Output = Self>
    + core::ops::Sub<Output = Self>
    + core::ops::Neg<Output = Self>
    + core::ops::Mul<f64, Output = Self>
    + core::ops::AddAssign
    + core::ops::SubAssign
{
    /// All zeros.
    fn zeros() -> Self;
    /// From an array.
    fn from_array(a: L::Array<f64>) -> Self;
    /// To an array.
    fn to_array(&self) -> L::Array<f64>;
    /// From a slice; missing entries are NaN.
    fn from_slice(s: &[f64]) -> Self;
    /// The components.
    fn as_slice(&self) -> &[f64];
    /// The components, mutably.
    fn as_mut_slice(&mut self) -> &mut [f64];
    /// `Σ aᵢ bᵢ`.
    fn dot(&self, b: &Self) -> f64;
    /// Componentwise product.
    fn component_mul(&self, b: &Self) -> Self;
    #[cfg(feature = "alloc")]
    /// A dynamic copy.
    fn to_dvector(&self) -> nalgebra::DVector<f64>;
}

/// Storage of a matrix: `SMatrix<f64, R::N, C::N>`.
pub trait MatrixStorage<R: Size, C: Size>:
    Copy
    + PartialEq
    + core::fmt::Debug
    + Send
    + Sync
    + core::ops::Add<Output = Self>
    + core::ops::Sub<Output = Self>
    + core::ops::Neg<Output = Self>
    + core::ops::Mul<f64, Output = Self>
    + core::ops::AddAssign
    + core::ops::SubAssign
{
    /// All zeros.
    fn zeros() -> Self;
    /// Entry `(i, j)` from a function.
    fn from_fn(f: impl FnMut(usize, usize) -> f64) -> Self;
    /// Entry `(i, j)`, if in range.
    fn get(&self, i: usize, j: usize) -> Option<f64>;
    /// The entries in column-major order.
    fn as_slice(&self) -> &[f64];
    /// The entries in column-major order, mutably.
    fn as_mut_slice(&mut self) -> &mut [f64];
    /// The Frobenius norm.
    fn frobenius_norm(&self) -> f64;
    /// `A x`.
    fn mul_vector(&self, x: &C::Vector) -> R::Vector;
    /// `A B`.
    fn mul_matrix<P: Size>(&self, b: &C::Matrix<P>) -> R::Matrix<P>;
    /// `A B` into `out` (no copy of the product on its way to its place).
    fn mul_matrix_to<P: Size>(&self, b: &C::Matrix<P>, out: &mut R::Matrix<P>);
    /// `Aᵀ`.
    fn transpose(&self) -> C::Matrix<R>;
    /// `Aᵀ x`.
    fn tr_mul_vector(&self, x: &R::Vector) -> C::Vector;
    /// `Aᵀ B`, without forming `Aᵀ`.
    fn tr_mul_matrix<P: Size>(&self, b: &R::Matrix<P>) -> C::Matrix<P>;
    /// Column `j`.
    fn column(&self, j: usize) -> R::Vector;
    #[cfg(feature = "alloc")]
    /// A dynamic copy.
    fn to_dmatrix(&self) -> DMatrix<f64>;
    /// From a dynamic matrix of the same size, column-major.
    fn from_column_slice(s: &[f64]) -> Self;
    /// Multiplies row `i` by `d[i]` and column `j` by `e[j]`.
    fn scale_rows_columns(&self, d: &R::Vector, e: &C::Vector) -> Self;
}

impl<const N: usize> Size for Const<N> {
    const N: usize = N;
    type Array<T: Copy> = [T; N];
    type Vector = SVector<f64, N>;
    type Matrix<C: Size> = C::Rows<N>;
    type Rows<const M: usize> = SMatrix<f64, M, N>;

    #[inline(always)]
    fn array_from_fn<T: Copy>(f: impl FnMut(usize) -> T) -> [T; N] {
        core::array::from_fn(f)
    }

    #[inline(always)]
    fn array_filled<T: Copy>(value: T) -> [T; N] {
        [value; N]
    }

    #[inline(always)]
    fn premul<const M: usize, const K: usize>(
        a: &SMatrix<f64, M, K>,
        b: &SMatrix<f64, K, N>,
    ) -> SMatrix<f64, M, N> {
        // With AVX2 enabled (`-C target-cpu=native`, `x86-64-v3`) nalgebra's product operator
        // reads the rows of `a` with gather instructions, and its `mul_to` (columns of `a`
        // times entries of `b`, all contiguous) is much the faster: 6 × 7 · 7 × 6 in 16 ns
        // against 44 (`native`), the Panda's `J#` 367 → 297 ns. Without AVX2 the operator is
        // the faster in context (`J#` 300 against 320 ns). Both sum each entry in the same
        // order: the same numbers either way.
        if cfg!(target_feature = "avx2") {
            let mut out = SMatrix::<f64, M, N>::zeros();
            a.mul_to(b, &mut out);
            out
        } else {
            a * b
        }
    }
    #[inline(always)]
    fn premul_to<const M: usize, const K: usize>(
        a: &SMatrix<f64, M, K>,
        b: &SMatrix<f64, K, N>,
        out: &mut SMatrix<f64, M, N>,
    ) {
        a.mul_to(b, out)
    }
    #[inline]
    fn try_inverse(m: &SMatrix<f64, N, N>) -> Option<SMatrix<f64, N, N>> {
        m.try_inverse()
    }
    #[inline]
    #[allow(clippy::indexing_slicing)] // Indices run over 0..N of an N × N matrix.
    fn determinant(m: &SMatrix<f64, N, N>) -> crate::kernels::ScaledProduct {
        // Gaussian elimination with partial pivoting (nalgebra's `determinant` needs
        // `DimMin` bounds that a generic `Const<N>` cannot satisfy).
        let mut a = *m;
        let mut det = crate::kernels::ScaledProduct::ONE;
        for k in 0..N {
            let (mut p, mut best) = (k, a[(k, k)].abs());
            for i in k + 1..N {
                if a[(i, k)].abs() > best {
                    (p, best) = (i, a[(i, k)].abs());
                }
            }
            if best == 0.0 {
                return det.times(0.0);
            }
            if p != k {
                a.swap_rows(p, k);
                det = det.negated();
            }
            let pivot = a[(k, k)];
            det = det.times(pivot);
            for i in k + 1..N {
                let f = a[(i, k)] / pivot;
                for j in k + 1..N {
                    a[(i, j)] -= f * a[(k, j)];
                }
            }
        }
        det
    }
    #[inline]
    fn trace(m: &SMatrix<f64, N, N>) -> f64 {
        m.trace()
    }
    #[inline]
    fn cholesky(m: &SMatrix<f64, N, N>) -> Option<SMatrix<f64, N, N>> {
        nalgebra::Cholesky::new(*m).map(|c| c.unpack())
    }
    #[inline(always)]
    fn tr_premul<const K: usize, const M: usize>(
        a: &SMatrix<f64, K, M>,
        b: &SMatrix<f64, K, N>,
    ) -> SMatrix<f64, M, N> {
        a.tr_mul(b)
    }
    #[inline(always)]
    fn solve_lower_rows<const K: usize>(
        l: &SMatrix<f64, K, K>,
        b: &SMatrix<f64, K, N>,
    ) -> SMatrix<f64, K, N> {
        l.solve_lower_triangular(b)
            .unwrap_or_else(|| SMatrix::repeat(f64::NAN))
    }
    #[inline(always)]
    fn solve_lower_transpose_rows<const K: usize>(
        l: &SMatrix<f64, K, K>,
        b: &SMatrix<f64, K, N>,
    ) -> SMatrix<f64, K, N> {
        l.tr_solve_lower_triangular(b)
            .unwrap_or_else(|| SMatrix::repeat(f64::NAN))
    }
    #[inline]
    fn cholesky_inverse(m: &SMatrix<f64, N, N>) -> Option<SMatrix<f64, N, N>> {
        crate::kernels::spd_inverse(m)
    }
    #[inline(always)]
    fn equilibrated_inverse(m: &SMatrix<f64, N, N>) -> Option<(SMatrix<f64, N, N>, f64)> {
        crate::kernels::equilibrated_inverse(m)
    }
    #[inline(always)]
    fn solve_lower<C: Size>(
        l: &SMatrix<f64, N, N>,
        b: &<Const<N> as Size>::Matrix<C>,
    ) -> <Const<N> as Size>::Matrix<C> {
        C::solve_lower_rows::<N>(l, b)
    }
    #[inline(always)]
    fn solve_lower_transpose<C: Size>(
        l: &SMatrix<f64, N, N>,
        b: &<Const<N> as Size>::Matrix<C>,
    ) -> <Const<N> as Size>::Matrix<C> {
        C::solve_lower_transpose_rows::<N>(l, b)
    }
    #[inline]
    fn solve_lower_vector(l: &SMatrix<f64, N, N>, b: &SVector<f64, N>) -> SVector<f64, N> {
        l.solve_lower_triangular(b)
            .unwrap_or_else(|| SVector::repeat(f64::NAN))
    }
    #[inline]
    fn solve_lower_transpose_vector(
        l: &SMatrix<f64, N, N>,
        b: &SVector<f64, N>,
    ) -> SVector<f64, N> {
        l.tr_solve_lower_triangular(b)
            .unwrap_or_else(|| SVector::repeat(f64::NAN))
    }
    #[inline]
    fn identity() -> SMatrix<f64, N, N> {
        SMatrix::identity()
    }
    #[inline]
    fn from_diagonal(d: &SVector<f64, N>) -> SMatrix<f64, N, N> {
        SMatrix::from_diagonal(d)
    }
}

impl<const N: usize> VectorStorage<Const<N>> for SVector<f64, N> {
    #[inline(always)]
    fn zeros() -> Self {
        SVector::zeros()
    }
    #[inline(always)]
    fn from_array(a: [f64; N]) -> Self {
        SVector::from(a)
    }
    #[inline(always)]
    fn to_array(&self) -> [f64; N] {
        self.data.0[0]
    }
    fn from_slice(s: &[f64]) -> Self {
        SVector::from_fn(|i, _| s.get(i).copied().unwrap_or(f64::NAN))
    }
    #[inline(always)]
    fn as_slice(&self) -> &[f64] {
        nalgebra::Matrix::as_slice(self)
    }
    #[inline(always)]
    fn as_mut_slice(&mut self) -> &mut [f64] {
        nalgebra::Matrix::as_mut_slice(self)
    }
    #[inline(always)]
    fn dot(&self, b: &Self) -> f64 {
        nalgebra::Matrix::dot(self, b)
    }
    #[inline(always)]
    fn component_mul(&self, b: &Self) -> Self {
        nalgebra::Matrix::component_mul(self, b)
    }
    #[cfg(feature = "alloc")]
    fn to_dvector(&self) -> nalgebra::DVector<f64> {
        nalgebra::DVector::from_column_slice(nalgebra::Matrix::as_slice(self))
    }
}

impl<const M: usize, const N: usize> MatrixStorage<Const<M>, Const<N>> for SMatrix<f64, M, N> {
    #[inline(always)]
    fn zeros() -> Self {
        SMatrix::zeros()
    }
    #[inline(always)]
    fn from_fn(f: impl FnMut(usize, usize) -> f64) -> Self {
        SMatrix::from_fn(f)
    }
    #[inline(always)]
    fn get(&self, i: usize, j: usize) -> Option<f64> {
        nalgebra::Matrix::get(self, (i, j)).copied()
    }
    #[inline(always)]
    fn as_slice(&self) -> &[f64] {
        nalgebra::Matrix::as_slice(self)
    }
    #[inline(always)]
    fn as_mut_slice(&mut self) -> &mut [f64] {
        nalgebra::Matrix::as_mut_slice(self)
    }
    #[inline(always)]
    fn frobenius_norm(&self) -> f64 {
        self.norm()
    }
    #[inline(always)]
    fn mul_vector(&self, x: &SVector<f64, N>) -> SVector<f64, M> {
        self * x
    }
    #[inline(always)]
    fn mul_matrix<P: Size>(&self, b: &P::Rows<N>) -> P::Rows<M> {
        P::premul::<M, N>(self, b)
    }
    #[inline(always)]
    fn mul_matrix_to<P: Size>(&self, b: &P::Rows<N>, out: &mut P::Rows<M>) {
        P::premul_to::<M, N>(self, b, out)
    }
    #[inline(always)]
    fn transpose(&self) -> SMatrix<f64, N, M> {
        nalgebra::Matrix::transpose(self)
    }
    #[inline(always)]
    fn tr_mul_vector(&self, x: &SVector<f64, M>) -> SVector<f64, N> {
        self.tr_mul(x)
    }
    #[inline(always)]
    fn tr_mul_matrix<P: Size>(&self, b: &P::Rows<M>) -> P::Rows<N> {
        P::tr_premul::<M, N>(self, b)
    }
    #[inline(always)]
    fn column(&self, j: usize) -> SVector<f64, M> {
        nalgebra::Matrix::column(self, j).into_owned()
    }
    #[cfg(feature = "alloc")]
    fn to_dmatrix(&self) -> DMatrix<f64> {
        DMatrix::from_column_slice(M, N, nalgebra::Matrix::as_slice(self))
    }
    fn from_column_slice(s: &[f64]) -> Self {
        SMatrix::from_column_slice(s)
    }
    #[inline(always)]
    fn scale_rows_columns(&self, d: &SVector<f64, M>, e: &SVector<f64, N>) -> Self {
        SMatrix::from_fn(|i, j| d[i] * self[(i, j)] * e[j])
    }
}
