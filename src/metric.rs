//! Metrics: symmetric positive-definite, dimensionally symmetric matrices that measure
//! vectors of one units space (eq. 1.83) and move by congruence (eq. 1.84).

use core::fmt;

use crate::dimension::{Dimension, Inv, Prod, Quantity, Sqrt, SquareRoot};
use crate::error::LinalgError;
use crate::gates::MetricOn;
use crate::matrix::{Matrix, MatrixSi};
use crate::space::TypedVector;
use crate::space::{DimensionallySymmetric, Dual, Shape, Uniform};
use crate::typelevel::storage::{MatrixStorage, Size, VectorStorage};
use crate::vector::ArraySi;

/// The scale `Kg² · K` of the metric `Gᵀ M G` moved by a change of basis of scale `Kg`
/// (`Kg` first, so that a robot's Jacobian scale, squared, meets a concrete `K`: `Jᵀ Λ J`
/// is the robot's joint inertia in generic code).
pub type Congruent<K, Kg> = Prod<Prod<Kg, Kg>, K>;

// `K · s_x · s_y`.
type Inner<K, X, Y> = Prod<Prod<K, <X as TypedVector>::Scale>, <Y as TypedVector>::Scale>;

/// The dimension of `xᵀ M y` for a metric of scale `K` on the space `U`: `K · s_x · s_y` (an
/// energy, J, for the kinetic-energy metric on twists or joint rates). It is asked of the
/// metric's space through [`MetricOn`], so where `x` or `y` is of another space the product
/// has no dimension and the compiler reports that alone.
pub type InnerProduct<K, X, Y, U> = <<Y as TypedVector>::Shape as MetricOn<U>>::Measured<
    <<X as TypedVector>::Shape as MetricOn<U>>::Measured<Inner<K, X, Y>>,
>;

/// A metric on the units space of shape `U`: `|x|²_M = xᵀ M x` (eq. 1.83).
///
/// Its matrix has type `Matrix<K, Dual<U>, U>` (dimensionally symmetric), so for a vector
/// of scale `S` the squared norm has dimension `K · S²`: with the kinetic-energy metric of
/// a rigid body (`K` = kg) on twists (`S` = m/s) it is an energy, in joules.
///
/// A metric is checked when built: finite, symmetric (relative tolerance
/// [`crate::matrix::SYMMETRY_TOLERANCE`]), positive definite (Cholesky), and with an inverse
/// that fits an `f64` (entries down to about 1e-308, the smallest normal numbers). Its
/// Cholesky factor and inverse are kept, so norms and generalized inverses reuse them.
///
/// ```
/// use kinestat::{Metric, Coordinates, Matrix, shape, Dual};
/// use kinestat::dimension::{Dimensionless, InverseLength, Mass};
/// use kinestat::units::{kg, m, s, rad, J};
/// // A point mass of 2 kg with 0.5 kg·m² of rotational inertia about one axis:
/// // twists (v, ω) in m/s and rad/s have shape (1, 1/m).
/// type PlanarTwist = shape![Dimensionless, InverseLength];
/// let mass = Matrix::<Mass, Dual<PlanarTwist>, PlanarTwist>::from_si_rows([[2.0, 0.0], [0.0, 0.5]]);
/// let metric = Metric::new(mass).unwrap();
/// let twist = Coordinates::from_components((1.0 * m / s, 2.0 * rad / s));
/// // 2 × kinetic energy = 2·1² + 0.5·2² = 4 J.
/// assert!((metric.norm_squared(&twist).value_in(J) - 4.0).abs() < 1e-12);
/// ```
pub struct Metric<K, U: Shape> {
    matrix: Matrix<K, Dual<U>, U>,
    /// Lower Cholesky factor of the SI matrix.
    l: MatrixSi<U, U>,
    /// The SI inverse, for the right-inverse formula of `A#` (eq. 4.7).
    inverse: MatrixSi<U, U>,
    /// Whether every entry off the diagonal is zero (joint weights, the identity): then the
    /// products of `A#` with the metric are row scalings, exact as the full products.
    diagonal: bool,
}

impl<K: Dimension, U: Shape> Metric<K, U> {
    /// A metric from a dimensionally symmetric matrix; an error unless it is finite,
    /// symmetric and positive definite to working precision (every Cholesky pivot `Lᵢᵢ²` at
    /// least `n ε Mᵢᵢ`, which no change of units alters).
    pub fn new<R>(matrix: Matrix<K, R, U>) -> Result<Self, LinalgError>
    where
        R: DimensionallySymmetric<Dual<U>>,
    {
        let matrix: Matrix<K, Dual<U>, U> = Matrix::from_si(matrix.into_si());
        let l = crate::matrix::definite_cholesky::<U>(matrix.as_si())?;
        let inverse = inverse_from_factor::<U>(&l);
        // Entries below about 1e-308 (subnormal) have an inverse beyond f64.
        if !inverse.as_slice().iter().all(|v| v.is_finite()) {
            return Err(LinalgError::Overflow {
                algorithm: "inverse of the metric",
            });
        }
        let n = U::LEN;
        let diagonal = (matrix.as_si().as_slice().iter().enumerate())
            .all(|(k, v)| *v == 0.0 || k % (n + 1) == 0);
        Ok(Metric {
            matrix,
            l,
            inverse,
            diagonal,
        })
    }

    /// A metric from its SI matrix; checked as [`Metric::new`].
    pub fn from_si(matrix: MatrixSi<U, U>) -> Result<Self, LinalgError> {
        Self::new(Matrix::<K, Dual<U>, U>::from_si(matrix))
    }

    /// A metric from bare numbers in a coherent unit system, row by row (its entry `(i, j)` in
    /// units `K / (Uᵢ Uⱼ)` of that system); checked as [`Metric::new`]. An escape hatch, like
    /// [`Metric::from_si`].
    pub fn from_numbers_in(
        units: &crate::units::UnitSystem,
        rows: crate::matrix::RowsSi<Dual<U>, U>,
    ) -> Result<Self, LinalgError> {
        Self::new(Matrix::<K, Dual<U>, U>::from_numbers_in(units, rows))
    }

    /// A diagonal metric from SI values (each must be positive and finite). Diagonal
    /// metrics are consistent for any shape: entry `i` has units `K / Uᵢ²`.
    pub fn from_diagonal_si(values: ArraySi<U>) -> Result<Self, LinalgError> {
        let d: <U::Len as Size>::Vector = VectorStorage::from_array(values);
        Self::new(Matrix::<K, Dual<U>, U>::from_si(U::Len::from_diagonal(&d)))
    }

    /// A diagonal metric whose entry `i` (in SI) is `f(i)`: the form generic code uses, where
    /// the number of components is a type (`Metric::<Kq, Joints<R>>::from_diagonal_si_fn(|_| 1.0)`).
    pub fn from_diagonal_si_fn(f: impl FnMut(usize) -> f64) -> Result<Self, LinalgError> {
        Self::from_diagonal_si(U::Len::array_from_fn(f))
    }

    /// The identity metric of a uniform space (the Euclidean one, scaled by one unit of `K`).
    pub fn identity() -> Self
    where
        U: Uniform,
    {
        Metric {
            matrix: Matrix::from_si(U::Len::identity()),
            l: U::Len::identity(),
            inverse: U::Len::identity(),
            diagonal: true,
        }
    }

    /// The metric's matrix.
    #[inline(always)]
    pub fn matrix(&self) -> &Matrix<K, Dual<U>, U> {
        &self.matrix
    }

    /// The lower Cholesky factor `L` of the SI matrix, `M = L Lᵀ` (entries of half-integer
    /// units in general, hence untyped).
    #[inline(always)]
    pub fn cholesky_si(&self) -> &MatrixSi<U, U> {
        &self.l
    }

    /// `M⁻¹` in SI (untyped: see [`Metric::inverse`] for the typed dual metric).
    #[inline(always)]
    pub fn inverse_si(&self) -> &MatrixSi<U, U> {
        &self.inverse
    }

    /// Whether the matrix is diagonal (every entry off the diagonal zero in SI, hence in
    /// every unit system).
    #[inline(always)]
    pub fn is_diagonal(&self) -> bool {
        self.diagonal
    }

    /// `|x|²_M = xᵀ M x`, of dimension `K · S²` (eq. 1.83).
    #[inline]
    pub fn norm_squared<X: TypedVector>(&self, x: &X) -> Quantity<InnerProduct<K, X, X, U>>
    where
        X::Shape: MetricOn<U>,
    {
        // |x|² = |Lᵀ x|²; cheaper than forming M x and exact for the stored factor.
        // Column j of L (column-major) against x, from the diagonal down.
        let n = U::LEN;
        let xs = x.as_si().as_slice();
        let sum = self
            .l
            .as_slice()
            .chunks_exact(n.max(1))
            .enumerate()
            .map(|(j, column)| {
                let t: f64 = column.iter().zip(xs).skip(j).map(|(l, xi)| l * xi).sum();
                t * t
            })
            .sum();
        Quantity::from_si(sum)
    }

    /// `|x|_M`, where `K · S²` has a square root. A kinetic-energy metric gives joules,
    /// which have none (√kg is no dimension): use [`Metric::norm_squared`] there. Right
    /// wherever `|x|_M` is an `f64` (`|Lᵀx|` by `Vector::norm`'s
    /// rescaling); `norm_squared` itself, a square, follows `f64` arithmetic.
    #[inline]
    pub fn norm<X: TypedVector>(&self, x: &X) -> Quantity<Sqrt<InnerProduct<K, X, X, U>>>
    where
        X::Shape: MetricOn<U>,
        InnerProduct<K, X, X, U>: SquareRoot,
    {
        // Lᵀ x, column j of L against x from the diagonal down (as in `norm_squared`).
        let n = U::LEN;
        let xs = x.as_si().as_slice();
        let mut y = [0.0_f64; 16];
        for ((j, column), yj) in self
            .l
            .as_slice()
            .chunks_exact(n.max(1))
            .enumerate()
            .zip(&mut y)
        {
            *yj = column.iter().zip(xs).skip(j).map(|(l, xi)| l * xi).sum();
        }
        Quantity::from_si(crate::kernels::euclidean_norm(&y))
    }

    /// The inner product `xᵀ M y`.
    #[inline]
    pub fn inner<X: TypedVector, Y: TypedVector>(
        &self,
        x: &X,
        y: &Y,
    ) -> Quantity<InnerProduct<K, X, Y, U>>
    where
        X::Shape: MetricOn<U>,
        Y::Shape: MetricOn<U>,
    {
        let my = self.matrix.as_si().mul_vector(y.as_si());
        Quantity::from_si(x.as_si().dot(&my))
    }

    /// The congruence `M' = Gᵀ M G` (eq. 1.84): the metric of the space `x'` with `x = G x'`,
    /// so that `|x'|_{M'} = |x|_M`. An error if `G` is singular (then `M'` is not definite).
    pub fn congruence<Kg: Dimension, U2: Shape, V>(
        &self,
        g: &Matrix<Kg, V, U2>,
    ) -> Result<Metric<Congruent<K, Kg>, U2>, LinalgError>
    where
        V: MetricOn<U>,
    {
        let gm: MatrixSi<V, U2> = *g.as_si();
        let m2 = gm.transpose().mul_matrix::<U::Len>(self.matrix.as_si());
        let m2 = m2.mul_matrix::<U2::Len>(&gm);
        // Symmetrise the round-off of the product before the checks.
        let sym = MatrixStorage::from_fn(|i, j| {
            0.5 * (m2.get(i, j).unwrap_or(f64::NAN) + m2.get(j, i).unwrap_or(f64::NAN))
        });
        Metric::new(Matrix::<Congruent<K, Kg>, Dual<U2>, U2>::from_si(sym))
    }

    /// `M⁻¹`, the dual metric (on wrenches for a twist metric).
    pub fn inverse(&self) -> Metric<Inv<K>, Dual<U>> {
        let inv = self.inverse;
        let sym = MatrixStorage::from_fn(|i, j| {
            0.5 * (inv.get(i, j).unwrap_or(f64::NAN) + inv.get(j, i).unwrap_or(f64::NAN))
        });
        let l = U::Len::cholesky(&sym).unwrap_or(sym);
        Metric {
            matrix: Matrix::from_si(sym),
            l,
            inverse: *self.matrix.as_si(),
            diagonal: self.diagonal,
        }
    }

    /// The metric scaled by a positive quantity (e.g. to change its value dimension).
    pub fn scaled<D: Dimension>(
        &self,
        k: Quantity<D>,
    ) -> Result<Metric<Prod<K, D>, U>, LinalgError> {
        Metric::new(self.matrix * k)
    }
}

impl<K, U: Shape> Clone for Metric<K, U> {
    fn clone(&self) -> Self {
        Metric {
            matrix: self.matrix,
            l: self.l,
            inverse: self.inverse,
            diagonal: self.diagonal,
        }
    }
}

/// `M⁻¹ = L⁻ᵀ L⁻¹`, symmetrised.
fn inverse_from_factor<U: Shape>(l: &MatrixSi<U, U>) -> MatrixSi<U, U> {
    let y = U::Len::solve_lower::<U::Len>(l, &U::Len::identity());
    let inv = U::Len::solve_lower_transpose::<U::Len>(l, &y);
    MatrixStorage::from_fn(|i, j| {
        0.5 * (inv.get(i, j).unwrap_or(f64::NAN) + inv.get(j, i).unwrap_or(f64::NAN))
    })
}

impl<K: Dimension, U: Shape> fmt::Debug for Metric<K, U> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Metric\n{}", self.matrix)
    }
}
