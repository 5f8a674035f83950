//! Typed matrices: Hart's multipliable matrices, `a_ij = k · r_i / c_j` (eq. 2.6–2.8).
//!
//! A [`Matrix<K, R, C>`] maps vectors of shape `C` and any scale `s` to vectors of shape `R`
//! and scale `K · s`. Every operation of the type-rules table of `docs/design.md` is here, with exactly
//! those rules; the ones that are not physically consistent have no impl and fail to
//! compile with a message that says why.

#[cfg(feature = "alloc")]
use alloc::vec::Vec;
use core::fmt;
use core::marker::PhantomData;
use core::ops::{Add, Div, Mul, Neg, Sub};

use crate::dimension::{Dimension, Dimensionless, Inv, Prod, Quantity, Quot};
use crate::error::LinalgError;
use crate::gates::{ActsOn, Composable, SameMatrixSpace, SameScale};
#[cfg(feature = "alloc")]
use crate::space::Squarable;
use crate::space::{Columns, Operand, RightFactor, TypedVector};
use crate::space::{DimensionallySymmetric, Dual, Shape, Uniform};
use crate::typelevel::list::Component;
use crate::typelevel::storage::{MatrixStorage, Size, VectorStorage};
use crate::units::UnitSystem;
use crate::vector::Coordinates;
use crate::vector::{add_exponents, Vector, VectorSi};

/// The storage of a matrix with rows `R` and columns `C`: `SMatrix<f64, M, N>`.
pub type MatrixSi<R, C> = <<R as Shape>::Len as Size>::Matrix<<C as Shape>::Len>;
/// The units of entry `(I, J)` of a `Matrix<K, R, C>`: `K · R_I / C_J` (eq. 2.6–2.8).
pub type EntryDim<K, R, C, const I: usize, const J: usize> =
    Prod<K, Quot<<R as Component<I>>::Dim, <C as Component<J>>::Dim>>;

/// A matrix from its entries as quantities, row by row, each checked at compile time against
/// the units of its place, `K · Rᵢ / Cⱼ`; a bare number fits a dimensionless entry, and the
/// number of rows and columns must be the matrix's (checked in a `const` item, so the three
/// types must be concrete; in generic code, chain [`Matrix::with_entry`] instead).
///
/// The two-port of a transistor, `[v_be; i_c] = H [i_b; v_ce]` with the h-parameters
/// `h_ie = 3.7 kΩ`, `h_re = 1.3e-4`, `h_fe = 120`, `h_oe = 8.7 µS`:
///
/// ```
/// use kinestat::dimension::{Conductance, Dimensionless, Resistance};
/// use kinestat::units::{kOhm, uS, Ohm, S};
/// use kinestat::{matrix, shape};
/// type Inputs = shape![Dimensionless, Resistance];    // (i_b, v_ce): A, V
/// type Outputs = shape![Dimensionless, Conductance];  // (v_be, i_c): V, A
/// let h = matrix![Resistance, Outputs, Inputs;
///     [3.7 * kOhm, 1.3e-4],
///     [120.0,      8.7 * uS],
/// ];
/// assert!((h.get::<0, 0>().value_in(Ohm) - 3700.0).abs() < 1e-9);
/// assert!((h.get::<1, 1>().value_in(S) - 8.7e-6).abs() < 1e-18);
/// ```
///
/// ```compile_fail
/// use kinestat::dimension::{Conductance, Dimensionless, Resistance};
/// use kinestat::units::{kOhm, uS};
/// type Inputs = kinestat::shape![Dimensionless, Resistance];
/// type Outputs = kinestat::shape![Dimensionless, Conductance];
/// let h = kinestat::matrix![Resistance, Outputs, Inputs;
///     [3.7 * kOhm, 1.3e-4],
///     [120.0,      8.7 * kOhm], // h_oe in Ω: not the units of entry (1, 1)
/// ];
/// ```
#[macro_export]
macro_rules! matrix {
    ($k:ty, $r:ty, $c:ty; $([$($e:expr),* $(,)?]),+ $(,)?) => {{
        const _: () = {
            let rows: &[usize] = &[$($crate::matrix!(@count $($e),*)),+];
            assert!(
                rows.len() == <$r as $crate::Shape>::LEN,
                "matrix!: the number of rows is not the matrix's"
            );
            let mut i = 0;
            while i < rows.len() {
                assert!(
                    rows[i] == <$c as $crate::Shape>::LEN,
                    "matrix!: a row's number of entries is not the matrix's number of columns"
                );
                i += 1;
            }
        };
        let zeros = $crate::Matrix::<$k, $r, $c>::zeros(); // not `m`, a unit the caller may import
        $crate::matrix!(@rows zeros; [0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15]; $([$($e),*]),+)
    }};
    (@count $($e:expr),*) => { <[()]>::len(&[$($crate::matrix!(@unit $e)),*]) };
    (@unit $e:expr) => { () };
    (@rows $m:expr; [$i:tt $($is:tt)*]; [$($e:expr),*] $(, $rest:tt)*) => {
        $crate::matrix!(@rows
            $crate::matrix!(@columns $m, $i; [0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15]; $($e),*);
            [$($is)*]; $($rest),*)
    };
    (@rows $m:expr; [$($is:tt)*];) => { $m };
    (@columns $m:expr, $i:tt; [$j:tt $($js:tt)*]; $e:expr $(, $rest:expr)*) => {
        $crate::matrix!(@columns $m.with_entry::<$i, $j, _>($e), $i; [$($js)*]; $($rest),*)
    };
    (@columns $m:expr, $i:tt; [$($js:tt)*];) => { $m };
}

/// `[[f64; N]; M]`, the SI entries of a matrix row by row.
pub type RowsSi<R, C> = <<R as Shape>::Len as Size>::Array<<<C as Shape>::Len as Size>::Array<f64>>;
/// The dimension of `det A` for a square `Matrix<K, R, C>`: `kⁿ Π rᵢ / Π cᵢ`.
pub type Det<K, R, C> = Quot<
    Prod<<K as Dimension>::Pow<<R as Shape>::Count>, <R as Shape>::Product>,
    <C as Shape>::Product,
>;

/// A physically consistent matrix: entry `(i, j)` has units `K · Rᵢ / Cⱼ`.
///
/// ```
/// use kinestat::{shape, Coordinates, Matrix, UniformShape};
/// use kinestat::dimension::{Dimensionless, Time};
/// use kinestat::units::{m, s};
/// // Polynomial fit y(t) = x₀ + x₁ t + x₂ t² at t = 0, 1, 2 s: F has units 1, s, s².
/// use kinestat::dimension::{Frequency, Prod};
/// type Coefficients = shape![Dimensionless, Frequency, Prod<Frequency, Frequency>];
/// let f = Matrix::<Dimensionless, UniformShape<3>, Coefficients>::from_si_rows(
///     [[1.0, 0.0, 0.0], [1.0, 1.0, 1.0], [1.0, 2.0, 4.0]]);
/// let y = Coordinates::from_components((3.0 * m, 4.0 * m, 5.0 * m));
/// let x = f.try_inverse().unwrap() * y;
/// assert!((x.get::<1>().value_in(m / s) - 1.0).abs() < 1e-12);
/// ```
#[repr(transparent)]
pub struct Matrix<K, R: Shape, C: Shape> {
    si: MatrixSi<R, C>,
    units: PhantomData<fn() -> K>,
}

impl<K, R: Shape, C: Shape> Matrix<K, R, C> {
    /// From SI entries held in an nalgebra matrix.
    #[inline(always)]
    pub const fn from_si(si: MatrixSi<R, C>) -> Self {
        Matrix {
            si,
            units: PhantomData,
        }
    }

    /// From SI entries given row by row.
    #[inline]
    pub fn from_si_rows(rows: RowsSi<R, C>) -> Self {
        let rows = rows.as_ref();
        Self::from_si(MatrixStorage::from_fn(|i, j| {
            rows.get(i)
                .and_then(|r| r.as_ref().get(j))
                .copied()
                .unwrap_or(f64::NAN)
        }))
    }

    /// The matrix with entry `(I, J)` set from a value of its units `K · R_I / C_J`; a value of
    /// other units does not compile. [`matrix!`](crate::matrix!) writes a whole matrix this way.
    #[inline(always)]
    pub fn with_entry<const I: usize, const J: usize, Q>(mut self, value: Q) -> Self
    where
        K: Dimension,
        R: Component<I>,
        C: Component<J>,
        Q: Entry<EntryDim<K, R, C, I, J>>,
    {
        if let Some(slot) = self.si.as_mut_slice().get_mut(I + J * R::LEN) {
            *slot = value.entry_si();
        }
        self
    }

    /// The zero matrix.
    #[inline(always)]
    pub fn zeros() -> Self {
        Self::from_si(MatrixStorage::zeros())
    }

    /// The SI entries as nalgebra's matrix: the explicit way out of the typed world.
    #[inline(always)]
    pub const fn as_si(&self) -> &MatrixSi<R, C> {
        &self.si
    }

    /// The SI entries to write in place (the crate's kernels that fill a caller's matrix).
    #[inline(always)]
    pub(crate) fn as_si_mut(&mut self) -> &mut MatrixSi<R, C> {
        &mut self.si
    }

    /// The SI entries, by value.
    #[inline(always)]
    pub fn into_si(self) -> MatrixSi<R, C> {
        self.si
    }

    /// Entry `(i, j)` in SI, if in range.
    #[inline(always)]
    pub fn get_si(&self, i: usize, j: usize) -> Option<f64> {
        self.si.get(i, j)
    }

    /// Number of rows.
    pub const ROWS: usize = R::LEN;
    /// Number of columns.
    pub const COLUMNS: usize = C::LEN;

    /// The first non-finite entry, as an error.
    pub fn check_finite(&self) -> Result<(), LinalgError> {
        crate::kernels::check_finite_si(self.si.as_slice(), R::LEN)
    }

    /// `Aᵀ`, mapping the dual of `R` to the dual of `C` with the same scale: so `Jᵀ` maps
    /// wrenches to joint forces (eq. 1.14).
    #[inline(always)]
    pub fn transpose(&self) -> Matrix<K, Dual<C>, Dual<R>> {
        Matrix::from_si(self.si.transpose())
    }

    /// `Aᵀ x` for a vector or a matrix `x`: the value of `self.transpose() * x`, under the
    /// same rule, without forming `Aᵀ` (nalgebra's `tr_mul`; the transpose is a copy of the
    /// whole matrix first). The joint forces that hold a wrench, `τ = Jᵀ w`:
    ///
    /// ```
    /// use kinestat::{catalogue, robot::{Base, JointPositions}, screw::Wrench};
    /// let scara = catalogue::scara(0.4 * kinestat::units::m, 0.3 * kinestat::units::m).unwrap();
    /// let j = scara.jacobian::<0>(&JointPositions::from_si_array([0.1, 0.2, 0.3, 0.05])).unwrap();
    /// let w = Wrench::<Base<_>>::from_si_array([1.0, -2.0, 0.5, 0.3, 0.2, -0.1]);
    /// let tau = j.transpose_mul(&w);
    /// assert_eq!(tau, j.transpose() * w);
    /// ```
    #[inline(always)]
    pub fn transpose_mul<X: Operand + RightFactor<Dual<R>>>(
        &self,
        x: &X,
    ) -> <X::Columns as Columns>::Product<Prod<K, X::Scale>, Dual<C>>
    where
        K: Dimension,
    {
        <X::Columns as Columns>::tr_premultiply::<Prod<K, X::Scale>, Dual<C>, R::Len>(
            &self.si,
            x.storage(),
        )
    }
}

impl<U: Shape> Matrix<Dimensionless, U, U> {
    /// The identity of a units space (consistent for any shape: its diagonal is
    /// dimensionless and its off-diagonal entries are zero).
    #[inline(always)]
    pub fn identity() -> Self {
        Self::from_si(U::Len::identity())
    }
}

impl<K: Dimension, R: Shape, C: Shape> Matrix<K, R, C> {
    /// Entry `(I, J)` as a quantity of its own dimension `K · Rᵢ / Cⱼ`.
    #[inline(always)]
    #[allow(clippy::type_complexity)]
    pub fn get<const I: usize, const J: usize>(
        &self,
    ) -> Quantity<Quot<Prod<K, <R as Component<I>>::Dim>, <C as Component<J>>::Dim>>
    where
        R: Component<I>,
        C: Component<J>,
    {
        Quantity::from_si(self.si.get(I, J).unwrap_or(f64::NAN))
    }

    /// Column `J` as a vector of shape `R` (scale `K / Cⱼ`): for a Jacobian, joint `J`'s twist.
    #[inline(always)]
    pub fn column<const J: usize>(&self) -> Vector<Quot<K, <C as Component<J>>::Dim>, R>
    where
        C: Component<J>,
    {
        TypedVector::from_si(self.si.column(J))
    }

    /// The exponents of entry `(i, j)`'s dimension.
    pub fn entry_exponents(i: usize, j: usize) -> Option<[i8; 7]> {
        let r = R::exponents(i)?;
        let c = C::exponents(j)?;
        let mut e = add_exponents(K::EXPONENTS, r);
        for (x, y) in e.iter_mut().zip(c) {
            *x = x.saturating_sub(y);
        }
        Some(e)
    }

    /// The entries as bare numbers in a coherent unit system (e.g. with lengths in
    /// millimetres): the change of units of eq. 4.26–4.31. An escape hatch, like
    /// [`Matrix::as_si`].
    pub fn numbers_in(&self, units: &UnitSystem) -> MatrixSi<R, C> {
        let mut out = self.si;
        let rows = R::LEN;
        for (k, v) in out.as_mut_slice().iter_mut().enumerate() {
            if let Some(e) = Self::entry_exponents(k % rows, k / rows) {
                *v /= units.factor(e);
            }
        }
        out
    }

    /// From bare numbers given in a coherent unit system, row by row: an escape hatch, like
    /// [`Matrix::from_si_rows`].
    pub fn from_numbers_in(units: &UnitSystem, rows: RowsSi<R, C>) -> Self {
        let mut m = Self::from_si_rows(rows);
        let n = R::LEN;
        for (k, v) in m.si.as_mut_slice().iter_mut().enumerate() {
            if let Some(e) = Self::entry_exponents(k % n, k / n) {
                *v *= units.factor(e);
            }
        }
        m
    }

    /// `G A` for a dimensionless `G` (a change of frame, eq. 1.12): the same as `g * a`, but
    /// typed `Matrix<K, R2, C>` even in generic code, where the compiler cannot simplify
    /// `1 · K` to `K`.
    #[inline(always)]
    pub fn expressed_in<R2: Shape, G>(&self, g: &Matrix<Dimensionless, R2, G>) -> Matrix<K, R2, C>
    where
        R: Composable<G>,
        G: Shape,
    {
        Matrix::from_si(g.si.mul_matrix::<C::Len>(&self.si))
    }

    /// `Aᵀ A`; consistent only when the rows are uniform (Theorem 5), and then
    /// dimensionally symmetric.
    #[inline]
    pub fn transpose_mul_self(&self) -> Matrix<Prod<K, K>, Dual<C>, C>
    where
        R: Uniform,
    {
        Matrix::from_si(self.si.transpose().mul_matrix::<C::Len>(&self.si))
    }

    /// `A Aᵀ`; consistent only when the columns are uniform (Theorem 6), and then
    /// dimensionally symmetric.
    #[inline]
    pub fn mul_self_transpose(&self) -> Matrix<Prod<K, K>, R, Dual<R>>
    where
        C: Uniform,
    {
        Matrix::from_si(self.si.mul_matrix::<R::Len>(&self.si.transpose()))
    }
}

/// Square matrices: inverse and determinant need only equal lengths.
impl<K: Dimension, R: Shape, C: Shape<Len = R::Len>> Matrix<K, R, C> {
    /// `A⁻¹`, of type `(C, R, 1/k)`, with a run-time rank check.
    ///
    /// The check is unit-invariant: the matrix is first balanced by the diagonal scaling of
    /// [`Matrix::unit_consistent_inverse`] (which removes any choice of units), and the
    /// 1-norm reciprocal condition number of the balanced matrix must exceed
    /// [`INVERSE_TOLERANCE`]. Otherwise the error says how close to singular it was.
    pub fn try_inverse(&self) -> Result<Matrix<Inv<K>, C, R>, LinalgError> {
        self.check_finite()?;
        // The balancing brings every row and column near 1 (by powers of two first, so its
        // own products stay in range at any scale) and the factors are undone at the end.
        let a = self.si;
        let (mut d, mut e): (VectorSi<R>, VectorSi<C>) =
            (VectorStorage::zeros(), VectorStorage::zeros());
        crate::kernels::balance(
            a.as_slice(),
            R::LEN,
            C::LEN,
            d.as_mut_slice(),
            e.as_mut_slice(),
        )?;
        let b = a.scale_rows_columns(&d, &e);
        let singular = |rcond| LinalgError::Singular {
            rcond,
            tolerance: INVERSE_TOLERANCE,
        };
        let b_inv = R::Len::try_inverse(&b).ok_or(singular(0.0))?;
        let rcond = 1.0 / (norm1(b.as_slice(), R::LEN) * norm1(b_inv.as_slice(), R::LEN));
        if !(rcond >= INVERSE_TOLERANCE) {
            return Err(singular(if rcond.is_nan() { 0.0 } else { rcond }));
        }
        // A = D⁻¹ B E⁻¹  ⇒  A⁻¹ = E B⁻¹ D.
        let inverse = b_inv.scale_rows_columns(&e, &d);
        crate::kernels::check_in_range(inverse.as_slice(), "inverse")?;
        Ok(Matrix::from_si(inverse))
    }

    /// `det A`, of dimension `kⁿ Π rᵢ / Π cᵢ`.
    ///
    /// ```
    /// use kinestat::{Matrix, shape};
    /// use kinestat::dimension::{Dimensionless, Length, Quot, Time, Velocity};
    /// // [[1, 0], [0, 2 m]] scaled by 1/s: det = 2 m/s².
    /// type Shp = shape![Dimensionless, Length];
    /// let a = Matrix::<Quot<Dimensionless, Time>, Shp, kinestat::UniformShape<2>>::from_si_rows(
    ///     [[1.0, 0.0], [0.0, 2.0]]);
    /// let det: kinestat::Quantity<kinestat::dimension::Quot<Length, kinestat::dimension::Prod<Time, Time>>> =
    ///     a.determinant().unwrap();
    /// assert_eq!(det.to_string(), "2 m/s²");
    /// ```
    ///
    /// The pivots' product is kept as a mantissa and a power of two, so no partial product
    /// overflows: the answer is right (to the LU decomposition's accuracy) wherever `det A` is
    /// zero or a normal `f64`, and otherwise [`LinalgError::Overflow`] — for a 3 × 3 matrix of
    /// entries 10ᵏ, |k| ≤ 102 — never ∞ or a 0 for a nonsingular matrix.
    #[inline]
    pub fn determinant(&self) -> Result<Quantity<Det<K, R, C>>, LinalgError> {
        self.check_finite()?;
        R::Len::determinant(&self.si)
            .value()
            .map(Quantity::from_si)
            .ok_or(LinalgError::Overflow {
                algorithm: "determinant",
            })
    }
}

/// The 1-norm of a column-major `n × n` matrix.
fn norm1(a: &[f64], n: usize) -> f64 {
    a.chunks(n.max(1))
        .map(|c| c.iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// Smallest reciprocal condition number (after balancing) that [`Matrix::try_inverse`]
/// accepts: `1e-14`, about fifty times machine epsilon.
pub const INVERSE_TOLERANCE: f64 = 1e-14;

#[cfg(feature = "alloc")]
/// A real eigenvalue pair `re ± i·im` of a squarable matrix, in the matrix's scale.
#[derive(Clone, Copy, PartialEq)]
pub struct Eigenvalue<K> {
    /// Real part.
    pub re: Quantity<K>,
    /// Imaginary part.
    pub im: Quantity<K>,
}

#[cfg(feature = "alloc")]
impl<K: Dimension> fmt::Debug for Eigenvalue<K> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} + {}·i", self.re, self.im)
    }
}

#[cfg(feature = "alloc")]
/// The eigen-decomposition `A = V Λ Vᵀ` of a symmetric matrix of uniform units.
pub struct SymmetricEigen<K: Dimension, U: Shape> {
    /// The eigenvalues, each of the matrix's scale `K`, in nalgebra's order.
    pub values: Vector<K, <U as Shape>::Ones>,
    /// The eigenvectors as columns (each a vector of shape `U`, of unit length).
    pub vectors: Matrix<Dimensionless, U, <U as Shape>::Ones>,
}

#[cfg(feature = "alloc")]
/// Squarable matrices (`R = C`, Theorem 3): trace and eigen-decompositions.
impl<K: Dimension, R: Shape, C: Shape> Matrix<K, R, C> {
    /// `tr A`, of the matrix's scale; only for squarable matrices.
    #[inline]
    pub fn trace(&self) -> Quantity<K>
    where
        R: Squarable<C>,
    {
        Quantity::from_si(R::Len::trace(&self.si))
    }

    /// Eigenvalues and orthonormal eigenvectors of a symmetric matrix whose rows and columns
    /// are all in one unit (`R = C` uniform); an error if its numbers are not symmetric.
    ///
    /// Only for uniform units: for a squarable matrix of mixed units (`R = C` mixed,
    /// Theorem 3) the eigenvalues are consistent — [`Matrix::eigenvalues`] gives them — but
    /// the symmetry of its numbers is not (`[[1, 2/m], [2 m, 1]]` is symmetric in metres,
    /// `[[1, 0.002], [2000, 1]]` in millimetres), and neither is the unit length of its
    /// eigenvectors.
    ///
    /// ```compile_fail
    /// use kinestat::{shape, Matrix};
    /// use kinestat::dimension::{Dimensionless, Length};
    /// type Rp = shape![Dimensionless, Length];
    /// let a = Matrix::<Dimensionless, Rp, Rp>::from_si_rows([[1.0, 2.0], [2.0, 1.0]]);
    /// let _ = a.symmetric_eigen(); // symmetric in metres, not in millimetres
    /// ```
    pub fn symmetric_eigen(&self) -> Result<SymmetricEigen<K, R>, LinalgError>
    where
        // One bound (it implies `R = C`), so that a mistake gets one error.
        R: crate::gates::SymmetricEigenUnits<C>,
    {
        self.check_finite()?;
        check_symmetric(self.si.as_slice(), R::LEN)?;
        // λ(2ᵖ A) = 2ᵖ λ(A), same eigenvectors: decomposed near 1, where the QR sweeps'
        // squares stay in range, and the eigenvalues scaled back exactly.
        let mut a = self.si.to_dmatrix();
        let p = crate::kernels::normalising_exponent(a.as_slice());
        crate::kernels::scale_by_power_of_two(a.as_mut_slice(), p);
        let eig =
            nalgebra::SymmetricEigen::try_new(a, crate::kernels::EIGEN_EPSILON, MAX_ITERATIONS)
                .ok_or(LinalgError::NoConvergence {
                    algorithm: "symmetric eigen-decomposition",
                })?;
        let mut values = eig.eigenvalues;
        crate::kernels::scale_by_power_of_two(values.as_mut_slice(), -p);
        crate::kernels::check_in_range(values.as_slice(), "eigen-decomposition")?;
        Ok(SymmetricEigen {
            values: TypedVector::from_si(VectorStorage::from_slice(values.as_slice())),
            vectors: Matrix::from_si(MatrixStorage::from_column_slice(
                eig.eigenvectors.as_slice(),
            )),
        })
    }

    /// All eigenvalues of a squarable matrix, complex ones as `re ± i·im` pairs.
    pub fn eigenvalues(&self) -> Result<Vec<Eigenvalue<K>>, LinalgError>
    where
        R: Squarable<C>,
    {
        self.check_finite()?;
        // nalgebra's `complex_eigenvalues()` iterates without a limit and never returns on
        // some inputs with subnormal entries (found by the `numeric` fuzz target); bounded.
        // Its Francis double-shift iteration has no exceptional shifts (LAPACK's `dlahqr` takes
        // one every ten sweeps), so on some matrices it cycles without deflating: a plain 4 × 4
        // of entries in [-2, 2] from CI, and about one in a million random ones. `Aᵀ` and the
        // reversal `P A P` (P the exchange matrix) have exactly the same eigenvalues — no
        // rounding, only a reordering — and other Hessenberg forms, so they are tried in turn.
        // λ(2ᵖ A) = 2ᵖ λ(A): the Schur form is computed near 1 (its Householder norms square
        // the entries) and the eigenvalues scaled back exactly.
        let mut a = self.si.to_dmatrix();
        let p = crate::kernels::normalising_exponent(a.as_slice());
        crate::kernels::scale_by_power_of_two(a.as_mut_slice(), p);
        let n = a.nrows();
        let reversed = || {
            let order: Vec<usize> = (0..n).rev().collect();
            a.select_rows(&order).select_columns(&order)
        };
        let schur = nalgebra::Schur::try_new(a.clone(), f64::EPSILON, MAX_ITERATIONS)
            .or_else(|| nalgebra::Schur::try_new(a.transpose(), f64::EPSILON, MAX_ITERATIONS))
            .or_else(|| nalgebra::Schur::try_new(reversed(), f64::EPSILON, MAX_ITERATIONS))
            .ok_or(LinalgError::NoConvergence {
                algorithm: "Schur decomposition (eigenvalues)",
            })?;
        let values: Vec<Eigenvalue<K>> = schur
            .complex_eigenvalues()
            .iter()
            .map(|z| Eigenvalue {
                re: Quantity::from_si(crate::kernels::times_power_of_two(z.re, -p)),
                im: Quantity::from_si(crate::kernels::times_power_of_two(z.im, -p)),
            })
            .collect();
        let parts: Vec<f64> = values.iter().flat_map(|z| [z.re.si(), z.im.si()]).collect();
        crate::kernels::check_in_range(&parts, "eigenvalues")?;
        Ok(values)
    }
}

/// Symmetry within a relative tolerance. Unit-invariant where `a_ij` and `a_ji` always have
/// the same units: dimensionally symmetric matrices (`R = C*`, metrics, Gram matrices) and
/// uniform ones. For a squarable matrix of mixed units (`R = C`) they do not (`K·Rᵢ/Rⱼ` against
/// `K·Rⱼ/Rᵢ`), so the check is not asked of those.
#[allow(clippy::indexing_slicing)] // Indices run over 0..n of an n × n column-major slice, checked by the callers.
pub(crate) fn check_symmetric(a: &[f64], n: usize) -> Result<(), LinalgError> {
    for j in 0..n {
        for i in j + 1..n {
            let (upper, lower) = (a[j * n + i], a[i * n + j]);
            let scale = upper.abs().max(lower.abs());
            if (upper - lower).abs() > SYMMETRY_TOLERANCE * scale {
                return Err(LinalgError::NotSymmetric {
                    row: i,
                    column: j,
                    upper,
                    lower,
                });
            }
        }
    }
    Ok(())
}

#[cfg(feature = "alloc")]
/// The iteration limit of nalgebra's eigen-decompositions (QR sweeps); its default, 0,
/// means no limit.
const MAX_ITERATIONS: usize = 10_000;

/// Relative tolerance of the symmetry checks: `1e-10`.
pub const SYMMETRY_TOLERANCE: f64 = 1e-10;

#[cfg(feature = "alloc")]
/// The singular value decomposition of a uniform matrix.
pub struct Svd<K> {
    /// Singular values in decreasing order, of the matrix's scale.
    pub singular_values: Vec<Quantity<K>>,
    /// Left singular vectors (dimensionless, as columns).
    pub u: nalgebra::DMatrix<f64>,
    /// Right singular vectors, transposed (dimensionless, as rows).
    pub v_t: nalgebra::DMatrix<f64>,
}

#[cfg(feature = "alloc")]
impl<K: Dimension, R: Shape, C: Shape> Matrix<K, R, C> {
    /// The SVD, only for uniform rows and columns (Theorem 4: a noncommensurate system never
    /// has a physically consistent SVD). For any units use [`Matrix::weighted_svd`].
    #[allow(clippy::indexing_slicing)] // Indices run over 0..n of an n × n column-major slice, checked by the callers.
    pub fn svd(&self) -> Result<Svd<K>, LinalgError>
    where
        R: Uniform,
        C: Uniform,
    {
        self.check_finite()?;
        let (m, n) = (R::LEN, C::LEN);
        // One-sided Jacobi on A (tall) or Aᵀ (wide): X V = W, σⱼ = |wⱼ|.
        let tall = m >= n;
        let (rows, cols) = if tall { (m, n) } else { (n, m) };
        let mut w = if tall {
            self.si.to_dmatrix()
        } else {
            self.si.to_dmatrix().transpose()
        };
        let mut v = nalgebra::DMatrix::<f64>::identity(cols, cols);
        let sigma = crate::kernels::jacobi_svd(w.as_mut_slice(), rows, cols, v.as_mut_slice())?;
        let order = sigma.descending();
        let k = m.min(n);
        let mut left = nalgebra::DMatrix::<f64>::zeros(rows, k);
        let mut right = nalgebra::DMatrix::<f64>::zeros(cols, k);
        let mut values = Vec::with_capacity(k);
        for (out, &j) in order.iter().take(k).enumerate() {
            let s = sigma.values()[j];
            values.push(Quantity::from_si(s));
            let wj = w.column(j) / if s > 0.0 { s } else { 1.0 };
            left.set_column(out, &wj);
            right.set_column(out, &v.column(j));
        }
        // For A: A V = W ⇒ U = W Σ⁻¹, V = V. For Aᵀ: Aᵀ V = W ⇒ A = V Σ Uᵀ with U = W Σ⁻¹.
        let (u, v_t) = if tall {
            (left, right.transpose())
        } else {
            (right, left.transpose())
        };
        Ok(Svd {
            singular_values: values,
            u,
            v_t,
        })
    }
}

/// The Cholesky factorisation `M = L Lᵀ` of a dimensionally symmetric positive-definite
/// matrix `M` with column shape `U`. `L` itself has half-integer units in general (√kg for
/// a kinetic-energy metric), so it stays inside; what comes out is typed.
pub struct Cholesky<K, U: Shape> {
    l: MatrixSi<U, U>,
    units: PhantomData<fn() -> K>,
}

impl<K: Dimension, R: Shape, C: Shape> Matrix<K, R, C> {
    /// Cholesky factorisation; only for dimensionally symmetric matrices (`R = C*`), and an
    /// error unless finite, symmetric and positive definite to working precision (as
    /// [`crate::Metric::new`]).
    pub fn cholesky(&self) -> Result<Cholesky<K, C>, LinalgError>
    where
        R: DimensionallySymmetric<Dual<C>>,
    {
        Ok(Cholesky {
            l: definite_cholesky::<C>(&self.si)?,
            units: PhantomData,
        })
    }
}

/// The Cholesky factor of a finite, symmetric matrix that is positive definite to working
/// precision — every pivot `Lᵢᵢ² ≥ n ε Mᵢᵢ`, a ratio no change of units moves — for
/// [`Matrix::cholesky`] and [`crate::Metric::new`]. A pivot that is round-off against its
/// diagonal entry means a singular matrix that rounding made look definite (the `numeric`
/// fuzz target's rank-one metric of equal entries 8.9e-159, whose inverse overflowed `J#`).
pub(crate) fn definite_cholesky<U: Shape>(
    m: &MatrixSi<U, U>,
) -> Result<MatrixSi<U, U>, LinalgError> {
    crate::kernels::check_finite_si(m.as_slice(), U::LEN)?;
    check_symmetric(m.as_slice(), U::LEN)?;
    // The failing pivot is looked for only on failure.
    let l = U::Len::cholesky(m).ok_or_else(|| {
        let mut scratch = *m;
        LinalgError::NotPositiveDefinite {
            pivot: crate::kernels::first_bad_pivot(m.as_slice(), scratch.as_mut_slice(), U::LEN),
        }
    })?;
    for i in 0..U::LEN {
        let (pivot, diagonal) = (l.get(i, i).unwrap_or(0.0), m.get(i, i).unwrap_or(0.0));
        if !(pivot * pivot >= U::LEN as f64 * f64::EPSILON * diagonal) {
            return Err(LinalgError::NotPositiveDefinite { pivot: i });
        }
    }
    Ok(l)
}

impl<K: Dimension, U: Shape> Cholesky<K, U> {
    /// `M⁻¹ b` for `b` in the dual space: of shape `U` and scale `s / K`.
    #[inline]
    pub fn solve<B: TypedVector>(&self, b: &B) -> Vector<Quot<B::Scale, K>, U>
    where
        B::Shape: ActsOn<Dual<U>>,
    {
        let si: &VectorSi<B::Shape> = b.as_si();
        let y = U::Len::solve_lower_vector(&self.l, si);
        TypedVector::from_si(U::Len::solve_lower_transpose_vector(&self.l, &y))
    }

    /// `M⁻¹`.
    pub fn inverse(&self) -> Matrix<Inv<K>, U, Dual<U>> {
        let id = U::Len::identity();
        let y = U::Len::solve_lower::<U::Len>(&self.l, &id);
        Matrix::from_si(U::Len::solve_lower_transpose::<U::Len>(&self.l, &y))
    }

    /// `det M = Π Lᵢᵢ²`, kept as a mantissa and a power of two until the end: right wherever
    /// it is a normal `f64`, [`LinalgError::Overflow`] where it is not.
    pub fn determinant(&self) -> Result<Quantity<Det<K, Dual<U>, U>>, LinalgError> {
        (0..U::LEN)
            .map(|i| self.l.get(i, i).unwrap_or(f64::NAN))
            .fold(crate::kernels::ScaledProduct::ONE, |p, d| {
                p.times(d).times(d)
            })
            .value()
            .map(Quantity::from_si)
            .ok_or(LinalgError::Overflow {
                algorithm: "determinant",
            })
    }

    /// The lower-triangular factor in SI (its entries have half-integer units in general).
    pub fn l_si(&self) -> &MatrixSi<U, U> {
        &self.l
    }
}

// ---- operators --------------------------------------------------------------------------

impl<K, R: Shape, C: Shape> Clone for Matrix<K, R, C> {
    #[inline(always)]
    fn clone(&self) -> Self {
        *self
    }
}
impl<K, R: Shape, C: Shape> Copy for Matrix<K, R, C> {}

impl<K, R: Shape, C: Shape> PartialEq for Matrix<K, R, C> {
    fn eq(&self, other: &Self) -> bool {
        self.si == other.si
    }
}

impl<K, R: Shape, C: Shape, K2, R2, C2> Add<Matrix<K2, R2, C2>> for Matrix<K, R, C>
where
    K2: SameScale<K>,
    R2: SameMatrixSpace<R>,
    C2: SameMatrixSpace<C>,
{
    type Output = Matrix<K, R, C>;
    #[inline(always)]
    fn add(self, rhs: Matrix<K2, R2, C2>) -> Self::Output {
        Matrix::from_si(self.si + rhs.si)
    }
}

impl<K, R: Shape, C: Shape, K2, R2, C2> Sub<Matrix<K2, R2, C2>> for Matrix<K, R, C>
where
    K2: SameScale<K>,
    R2: SameMatrixSpace<R>,
    C2: SameMatrixSpace<C>,
{
    type Output = Matrix<K, R, C>;
    #[inline(always)]
    fn sub(self, rhs: Matrix<K2, R2, C2>) -> Self::Output {
        Matrix::from_si(self.si - rhs.si)
    }
}

/// A value for an entry of a matrix whose units are `D` (`K · Rᵢ / Cⱼ` for entry `(i, j)` of a
/// `Matrix<K, R, C>`): a quantity of exactly that dimension, or a bare number where `D` is
/// dimensionless. Asked by [`matrix!`](crate::matrix!).
#[diagnostic::on_unimplemented(
    message = "this entry does not have the units of its place in the matrix",
    label = "entry of other units",
    note = "entry (i, j) of a `Matrix<K, R, C>` has the units K · Rᵢ / Cⱼ (eq. 2.6–2.8); a bare number only fits a dimensionless entry"
)]
pub trait Entry<D> {
    /// The value in SI.
    fn entry_si(self) -> f64;
}
impl<D> Entry<D> for Quantity<D> {
    #[inline(always)]
    fn entry_si(self) -> f64 {
        self.si()
    }
}
impl Entry<Dimensionless> for f64 {
    #[inline(always)]
    fn entry_si(self) -> f64 {
        self
    }
}

// A vector method, here because it takes a `Matrix`: vectors come first in the layers.
impl<S: Dimension, U: Shape> Coordinates<S, U> {
    /// `G x` for a dimensionless `G` (a change of frame, eq. 1.11): the same as `g * x`, but
    /// typed `Vector<S, R2>` even in generic code.
    #[inline(always)]
    pub fn expressed_in<R2: Shape, G: Shape>(
        &self,
        g: &Matrix<Dimensionless, R2, G>,
    ) -> Vector<S, R2>
    where
        U: ActsOn<G>,
    {
        TypedVector::from_si(MatrixStorage::mul_vector(g.as_si(), self.as_si()))
    }
}

/// The sum of matrices of one type, zero for none.
impl<K, R: Shape, C: Shape> core::iter::Sum for Matrix<K, R, C> {
    fn sum<I: Iterator<Item = Self>>(iter: I) -> Self {
        iter.fold(Self::zeros(), |a, b| Matrix::from_si(a.si + b.si))
    }
}

impl<K, R: Shape, C: Shape> Neg for Matrix<K, R, C> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Matrix::from_si(-self.si)
    }
}

impl<K, R: Shape, C: Shape> Mul<f64> for Matrix<K, R, C> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, k: f64) -> Self {
        Matrix::from_si(self.si * k)
    }
}

impl<K, R: Shape, C: Shape> Div<f64> for Matrix<K, R, C> {
    type Output = Self;
    #[inline(always)]
    fn div(self, k: f64) -> Self {
        Matrix::from_si(self.si * (1.0 / k))
    }
}

impl<K, R: Shape, C: Shape> Mul<Matrix<K, R, C>> for f64 {
    type Output = Matrix<K, R, C>;
    #[inline(always)]
    fn mul(self, a: Matrix<K, R, C>) -> Matrix<K, R, C> {
        Matrix::from_si(a.si * self)
    }
}

impl<K: Dimension, D: Dimension, R: Shape, C: Shape> Mul<Quantity<D>> for Matrix<K, R, C> {
    type Output = Matrix<Prod<K, D>, R, C>;
    #[inline(always)]
    fn mul(self, q: Quantity<D>) -> Self::Output {
        Matrix::from_si(self.si * q.si())
    }
}

impl<K: Dimension, D: Dimension, R: Shape, C: Shape> Div<Quantity<D>> for Matrix<K, R, C> {
    type Output = Matrix<Quot<K, D>, R, C>;
    #[inline(always)]
    fn div(self, q: Quantity<D>) -> Self::Output {
        Matrix::from_si(self.si * (1.0 / q.si()))
    }
}

impl<K: Dimension, D: Dimension, R: Shape, C: Shape> Mul<Matrix<K, R, C>> for Quantity<D> {
    // The matrix's scale first, as for vectors: generic code reduces it with its bounds.
    type Output = Matrix<Prod<K, D>, R, C>;
    #[inline(always)]
    fn mul(self, a: Matrix<K, R, C>) -> Self::Output {
        Matrix::from_si(a.si * self.si())
    }
}

/// `A x` and `A B`: one operator for every right factor ([`Operand`]), each asking its own
/// rule ([`RightFactor`]: `C(A) = shape(x)`, eq. 2.6–2.8, or `C(A) = R(B)`); scales
/// multiply.
impl<K: Dimension, R: Shape, C: Shape, X: Operand + RightFactor<C>> Mul<X> for Matrix<K, R, C> {
    type Output = <X::Columns as Columns>::Product<Prod<K, X::Scale>, R>;
    #[inline(always)]
    fn mul(self, x: X) -> Self::Output {
        <X::Columns as Columns>::premultiply::<Prod<K, X::Scale>, R, C::Len>(&self.si, x.storage())
    }
}

/// `A x` and `A B` by reference.
impl<K: Dimension, R: Shape, C: Shape, X: Operand + RightFactor<C>> Mul<&X> for &Matrix<K, R, C> {
    type Output = <X::Columns as Columns>::Product<Prod<K, X::Scale>, R>;
    #[inline(always)]
    fn mul(self, x: &X) -> Self::Output {
        <X::Columns as Columns>::premultiply::<Prod<K, X::Scale>, R, C::Len>(&self.si, x.storage())
    }
}

/// The columns of a matrix as a right factor.
pub struct MatrixColumns<C>(
    core::marker::PhantomData<fn() -> C>,
    core::convert::Infallible,
);

impl<C2: Shape> Columns for MatrixColumns<C2> {
    type Storage<L: Size> = L::Matrix<C2::Len>;
    type Product<K: Dimension, R: Shape> = Matrix<K, R, C2>;
    #[inline(always)]
    fn premultiply<K: Dimension, R: Shape, L: Size>(
        a: &<R::Len as Size>::Matrix<L>,
        x: &L::Matrix<C2::Len>,
    ) -> Matrix<K, R, C2> {
        Matrix::from_si(a.mul_matrix::<C2::Len>(x))
    }
    #[inline(always)]
    fn tr_premultiply<K: Dimension, R: Shape, L: Size>(
        a: &L::Matrix<R::Len>,
        x: &L::Matrix<C2::Len>,
    ) -> Matrix<K, R, C2> {
        Matrix::from_si(a.tr_mul_matrix::<C2::Len>(x))
    }
}

impl<K: Dimension, R: Shape, C: Shape> Operand for Matrix<K, R, C> {
    type Scale = K;
    type Rows = R;
    type Columns = MatrixColumns<C>;
    #[inline(always)]
    fn storage(&self) -> &MatrixSi<R, C> {
        &self.si
    }
}

/// `A B` needs `C(A) = R(B)`.
impl<C: Shape, K2: Dimension, R2: Composable<C>, C2: Shape> RightFactor<C> for Matrix<K2, R2, C2> {}

impl<K: Dimension, R: Shape, C: Shape> Matrix<K, R, C> {
    fn write_rows(
        &self,
        f: &mut fmt::Formatter<'_>,
        notation: crate::units::Notation,
    ) -> fmt::Result {
        for i in 0..R::LEN {
            write!(f, "[")?;
            for j in 0..C::LEN {
                if j > 0 {
                    write!(f, ", ")?;
                }
                let v = self.si.get(i, j).unwrap_or(f64::NAN);
                let unit = crate::units::symbol(Self::entry_exponents(i, j).unwrap_or([0; 7]));
                crate::units::write_value(f, v, unit, notation)?;
            }
            writeln!(f, "]")?;
        }
        Ok(())
    }
}

impl<K: Dimension, R: Shape, C: Shape> fmt::Display for Matrix<K, R, C> {
    /// One row per line, each entry with its units, formatted as a `Quantity` is.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.write_rows(f, crate::units::Notation::Readable)
    }
}

impl<K: Dimension, R: Shape, C: Shape> fmt::LowerExp for Matrix<K, R, C> {
    /// Each entry in scientific notation (`{:e}`, `{:.3e}`).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.write_rows(f, crate::units::Notation::LowerExp)
    }
}

impl<K: Dimension, R: Shape, C: Shape> fmt::Debug for Matrix<K, R, C> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "Matrix")?;
        fmt::Display::fmt(self, f)
    }
}
