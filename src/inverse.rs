//! Generalized inverses: the weighted generalized inverse `A#` (eq. 1.79–1.81, 4.4–4.8),
//! the Moore–Penrose `A†` where its type rule holds, the metric-weighted SVD, and the
//! unit-consistent inverse of Uhlmann (SIAM J. Matrix Anal. Appl. 39(2), 2018).
//!
//! # How `A#` is computed, and the rank tolerance
//!
//! * Fast path (no allocation, no SVD): eq. 4.7, `A# = M_x⁻¹ Aᵀ (A M_x⁻¹ Aᵀ)⁻¹`, when `A` is
//!   wide or square, and eq. 4.8, `A# = (Aᵀ M_u A)⁻¹ Aᵀ M_u`, when it is tall — each needs
//!   only one of the metrics (the metric keeps its inverse and Cholesky factor). It is taken
//!   when the Gram matrix `H`, scaled to unit diagonal (which removes any choice of units),
//!   is well conditioned: `‖Ĥ‖_F ‖Ĥ⁻¹‖_F ≤` [`FAST_PATH_CONDITION`]. `Ĥ⁻¹` comes from its
//!   `L D Lᵀ` factorisation by a fixed-size kernel. Where that condition is above 1 000, one
//!   Newton–Schulz step (`X + X(I − AX)`, or `X + (I − XA)X` when tall) follows, since the
//!   normal equations alone leave residuals that grow like `κ(Ĥ) ε`, up to `κ²ε`; below it
//!   they are within the accuracy statement already (the worst over `tests/accuracy.rs`
//!   is 11 κε) and the step, two of the five matrix products, is skipped. A diagonal metric
//!   ([`Metric::is_diagonal`]: joint weights, the identity) enters as a row scaling rather
//!   than a product, with the same numbers. The kernels write into the caller's place
//!   ([`Matrix::weighted_inverse_to`]), so the result is not copied on its way out.
//! * Otherwise, with Cholesky factors `M_u = L_u L_uᵀ` and `M_x = L_x L_xᵀ`, the
//!   metric-normalised matrix `B = L_uᵀ A L_x⁻ᵀ` — the same for every choice of units and
//!   frames once the metrics are transformed with them — gives `A# = L_x⁻ᵀ B† L_uᵀ`, and the
//!   rank is decided on the singular values of `B`: `r = #{σᵢ > τ σ_max}` with
//!   the relative tolerance `τ` ([`RANK_TOLERANCE`] = 1e-10 unless given), and `A#` is the
//!   full-rank-factorisation form (1.80) with `F = L_u⁻ᵀ U_r Σ_r`, `C = V_rᵀ L_xᵀ`, which
//!   reduces to `A# = L_x⁻ᵀ V_r Σ_r⁻¹ U_rᵀ L_uᵀ`. The SVD is a one-sided Jacobi SVD on the
//!   fixed-size storage (nalgebra's SVD is avoided: see its issue #1172); no allocation.
//!
//! The slow path's rank decision depends on `B` only, so it too is invariant under changes
//! of units. The explicit full-rank forms ([`Matrix::weighted_right_inverse`],
//! [`Matrix::weighted_left_inverse`]) refuse a Gram matrix whose unit-diagonal scaling has a
//! Frobenius condition above `n / τ²`.
//!
//! # Accuracy
//!
//! With `κ` the ratio of the largest to the smallest weighted singular value
//! ([`Matrix::weighted_svd`], the same in every unit system), the four Penrose conditions
//! hold to `c κ ε` in the metrics' coordinates (`D_u A D_x⁻¹`, `D = diag(√mᵢᵢ)`), and `A#`
//! computed in any unit system from µm to km is the same to `c κ ε`: `c ≤ 32`, measured
//! worst 10.7 at 20 catalogue arms × 20 random configurations × 2 frames × 5 unit systems, and
//! 11.2 approaching the PUMA 560's wrist and the SCARA's elbow singularities up to
//! `κ = 1.2e10` (`tests/accuracy.rs`). Beyond `1/τ` the rank is truncated.

use crate::dimension::{Dimension, Inv, Prod, Quantity, Quot};
#[cfg(feature = "alloc")]
use crate::dimension::{Sqrt, SquareRoot};
use crate::error::LinalgError;
use crate::gates::MetricOn;
use crate::kernels::{
    balance, check_finite_si, jacobi_svd, scale_by_power_of_two, times_power_of_two, ScaledProduct,
    SingularValues,
};
use crate::matrix::{Matrix, MatrixSi};
use crate::metric::Metric;
#[cfg(feature = "alloc")]
use crate::space::TypedVector;
use crate::space::{Shape, Uniform};
use crate::typelevel::storage::{MatrixStorage, Size, VectorStorage};
use crate::vector::{Vector, VectorSi};
#[cfg(feature = "alloc")]
use alloc::vec::Vec;
#[cfg(not(any(feature = "std", test)))]
use num_traits::Float as _;

/// Default relative tolerance on singular values for rank decisions: `1e-10`.
pub const RANK_TOLERANCE: f64 = 1e-10;

/// Largest Frobenius condition number of the Gram matrix for which the Cholesky fast path
/// is used: `1e8` (so `B` has condition ≲ 1e4 and the normal equations lose ≲ 8 digits).
pub const FAST_PATH_CONDITION: f64 = 1e8;

/// The dimension of the squared singular values of `A` weighted by metrics of scales `Ku`
/// (rows) and `Kx` (columns): `Ku k² / Kx`.
pub type WeightedSingularSquared<K, Ku, Kx> = Quot<Prod<Ku, Prod<K, K>>, Kx>;

/// The dimension of the damping `λ` of [`Matrix::damped_inverse`] for a matrix of scale `K`
/// and metrics of scales `Ku` (rows) and `Kx` (columns): `K² Ku / Kx`, so that
/// `Aᵀ M_u A + λ M_x` is one metric (dimensionless for a revolute arm's Jacobian, of scale m,
/// with a mass metric on twists and a moment-of-inertia metric on joint rates).
pub type Damping<K, Ku, Kx> = WeightedSingularSquared<K, Ku, Kx>;

#[cfg(feature = "alloc")]
/// The weighted singular value decomposition of a `Matrix<K, R, C>` with metrics of scales
/// `Ku` on its rows and `Kx` on its columns: `A xᵢ = σᵢ yᵢ` with the `xᵢ` orthonormal in
/// `M_x` and the `yᵢ` orthonormal in `M_u` (ch. 5: the consistent form of the manipulability
/// ellipsoid). The `σᵢ²` and the directions do not depend on the units or the frame.
#[derive(Clone)]
pub struct WeightedSvd<K: Dimension, Ku: Dimension, Kx: Dimension, R: Shape, C: Shape> {
    /// `σᵢ²` in decreasing order, of dimension `Ku k² / Kx`.
    pub singular_values_squared: Vec<Quantity<WeightedSingularSquared<K, Ku, Kx>>>,
    /// `xᵢ` in SI numbers, of `M_x`-norm 1 in SI.
    inputs: Vec<VectorSi<C>>,
    /// `yᵢ` in SI numbers, of `M_u`-norm 1 in SI.
    outputs: Vec<VectorSi<R>>,
}

#[cfg(feature = "alloc")]
impl<K: Dimension, Ku: Dimension, Kx: Dimension, R: Shape, C: Shape> core::fmt::Debug
    for WeightedSvd<K, Ku, Kx, R, C>
{
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("WeightedSvd")
            .field("singular_values_squared", &self.singular_values_squared)
            .finish()
    }
}

#[cfg(feature = "alloc")]
impl<K: Dimension, Ku: Dimension, Kx: Dimension, R: Shape, C: Shape> WeightedSvd<K, Ku, Kx, R, C> {
    /// `σᵢ`, where the dimension has a square root (as when both metrics have the same scale).
    pub fn singular_values(&self) -> Vec<Quantity<Sqrt<WeightedSingularSquared<K, Ku, Kx>>>>
    where
        WeightedSingularSquared<K, Ku, Kx>: SquareRoot,
    {
        self.singular_values_squared
            .iter()
            .map(|s| Quantity::from_si(s.si().sqrt()))
            .collect()
    }

    /// The `i`-th principal direction of the column space (joint rates, for a Jacobian) with
    /// `|x|²_{M_x} = size` — a quantity of the metric's own units (`Kx S²`: twice a kinetic
    /// energy for a kinetic-energy metric), since "unit length" in a metric is no physical
    /// size — and what `A` makes of it, `A x = σᵢ yᵢ`, of `M_u`-size `σᵢ² · size`. The
    /// principal axes of the manipulability ellipsoid `{A x : |x|²_{M_x} ≤ size}` are the
    /// second vectors (eq. 5.24–5.31 with the metrics made explicit).
    ///
    /// [`LinalgError::RankDeficient`] past the rank found (`σᵢ > 0`),
    /// [`LinalgError::InvalidParameter`] for a size that is not positive and finite, and
    /// [`LinalgError::Overflow`] where the axis does not fit an `f64`.
    ///
    /// The axis' scale follows from the size's units: `√(size / K_x)` (rad/s for a size in J
    /// and a joint metric in kg·m²), so a call needs no annotation:
    ///
    /// ```
    /// use kinestat::catalogue::{self, Panda};
    /// use kinestat::dimension::{Mass, MomentOfInertia};
    /// use kinestat::robot::{Base, JointPositions, Joints};
    /// use kinestat::screw::TwistShape;
    /// use kinestat::units::J;
    /// use kinestat::Metric;
    /// let q = JointPositions::<Panda>::from_si_array([0.1, -0.4, 0.2, -1.8, 0.1, 1.5, 0.7]);
    /// let jacobian = catalogue::panda().jacobian::<0>(&q).unwrap();
    /// let m_v = Metric::<Mass, TwistShape<Base<Panda>>>::from_diagonal_si([2.0, 2.0, 2.0, 0.2, 0.2, 0.2]).unwrap();
    /// let m_q = Metric::<MomentOfInertia, Joints<Panda>>::from_diagonal_si([1.0; 7]).unwrap();
    /// let svd = jacobian.weighted_svd(&m_v, &m_q).unwrap();
    /// let (rates, twist) = svd.principal_axis(0, 2.0 * J).unwrap(); // q̇ with ½|q̇|²_M = 1 J
    /// assert!((m_q.norm_squared(&rates) - 2.0 * J).abs().si() < 1e-12);
    /// assert!(m_v.norm_squared(&(jacobian * rates - twist)).si() < 1e-20);
    /// ```
    pub fn principal_axis<D: Dimension>(
        &self,
        i: usize,
        size: Quantity<D>,
    ) -> Result<PrincipalAxis<K, AxisScale<D, Kx>, R, C>, LinalgError>
    where
        Quot<D, Kx>: SquareRoot,
    {
        if !(size.si() > 0.0 && size.si().is_finite()) {
            return Err(LinalgError::InvalidParameter {
                parameter: "size of a principal axis",
                value: size.si(),
            });
        }
        let (Some(x), Some(y), Some(sigma_squared)) = (
            self.inputs.get(i),
            self.outputs.get(i),
            self.singular_values_squared.get(i),
        ) else {
            return Err(LinalgError::RankDeficient {
                rank: self.inputs.len(),
                required: i + 1,
            });
        };
        let scale = size.si().sqrt();
        let (x, y) = (*x * scale, *y * (scale * sigma_squared.si().sqrt()));
        check_finite_si(x.as_slice(), C::LEN)
            .and_then(|()| check_finite_si(y.as_slice(), R::LEN))
            .map_err(|_| LinalgError::Overflow {
                algorithm: "principal axis",
            })?;
        Ok((TypedVector::from_si(x), TypedVector::from_si(y)))
    }

    /// The consistent manipulability: the product of the weighted singular values squared,
    /// `Π σᵢ² = det(B Bᵀ)` (or `det(Bᵀ B)`) with `B = L_uᵀ A L_x⁻ᵀ`, over the `min(rows,
    /// columns)` values — the volume of the ellipsoid above, squared, in units of
    /// `(Ku k² / Kx)^min(rows, columns)`. Unlike `det(JᵀJ)` it is the same in every system of
    /// units and frame, and it says which metrics it depends on. Zero at a singularity.
    ///
    /// A product of six σᵢ² leaves the range of `f64` long before the σᵢ² do (a Jacobian scaled
    /// by 10²⁶ already), so it is kept as a mantissa and a power of two:
    /// [`WeightedManipulability::ln`] is a number wherever the σᵢ² are, and
    /// [`WeightedManipulability::value`] is the product where it is an `f64` and an error where
    /// it is not.
    pub fn manipulability_squared(&self) -> WeightedManipulability {
        let product = self
            .singular_values_squared
            .iter()
            .fold(ScaledProduct::ONE, |p, s| p.times(s.si()));
        let factors = self.singular_values_squared.len();
        let per_factor = WeightedSingularSquared::<K, Ku, Kx>::EXPONENTS;
        WeightedManipulability {
            product,
            exponents: per_factor.map(|e| i32::from(e) * factors as i32),
        }
    }
}

/// The scale of a principal axis of `M_x`-size of dimension `D` ([`WeightedSvd::principal_axis`]):
/// `√(D / K_x)`.
#[cfg(feature = "alloc")]
pub type AxisScale<D, Kx> = Sqrt<Quot<D, Kx>>;

/// A principal axis of a weighted SVD: a direction `x` of the column space (scale `S`) and
/// the `A x` it gives (scale `K S`), [`WeightedSvd::principal_axis`].
pub type PrincipalAxis<K, S, R, C> = (Vector<S, C>, Vector<Prod<K, S>, R>);

/// `Π σᵢ²` of a weighted SVD ([`WeightedSvd::manipulability_squared`]): its value in SI
/// units, kept so that it cannot overflow, and the exponents of its units (L, M, T, I, Θ, N, J).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WeightedManipulability {
    product: ScaledProduct,
    /// The exponents of its units.
    pub exponents: [i32; 7],
}

impl WeightedManipulability {
    /// A manipulability of `value` (SI) in units of the given exponents (for a value computed
    /// elsewhere, or a test).
    ///
    /// ```
    /// use kinestat::inverse::WeightedManipulability;
    /// let w = WeightedManipulability::from_si(0.0015, [2, 1, 0, 0, 0, 0, 0]);
    /// assert_eq!(w.to_string(), "0.0015 kg·m²");
    /// ```
    pub fn from_si(value: f64, exponents: [i32; 7]) -> Self {
        WeightedManipulability {
            product: ScaledProduct::ONE.times(value),
            exponents,
        }
    }

    /// The value in SI units; [`LinalgError::Overflow`] where the product is beyond the
    /// normal numbers of `f64` (read [`WeightedManipulability::ln`] there).
    pub fn value(&self) -> Result<f64, LinalgError> {
        self.product.value().ok_or(LinalgError::Overflow {
            algorithm: "manipulability (a product of σ²)",
        })
    }

    /// `ln Π σᵢ²` (SI): a number wherever the σᵢ² are, −∞ at a singularity. Scaling the
    /// matrix by `c` adds `2 min(rows, columns) ln c`.
    pub fn ln(&self) -> f64 {
        self.product.ln_abs()
    }
}

impl core::fmt::Display for WeightedManipulability {
    /// `0.0015 kg·m²`: the value and its SI units, formatted as a `Quantity` is; beyond `f64`,
    /// the decimal form of its logarithm (`3.2e-400 kg·m²`).
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let e = self.exponents.map(|x| x.clamp(-127, 127) as i8);
        let unit = crate::units::symbol(e);
        match self.value() {
            Ok(value) => {
                crate::units::write_value(f, value, unit, crate::units::Notation::Readable)
            }
            Err(_) => {
                let log10 = self.ln() / core::f64::consts::LN_10;
                let exponent = log10.floor();
                let mantissa = 10f64.powf(log10 - exponent);
                let sign = if self.product.is_negative() { "-" } else { "" };
                match f.precision() {
                    Some(p) => write!(f, "{sign}{mantissa:.p$}e{exponent} {unit}"),
                    None => write!(f, "{sign}{mantissa:.3}e{exponent} {unit}"),
                }
            }
        }
    }
}

impl<K: Dimension, R: Shape, C: Shape> Matrix<K, R, C> {
    /// The weighted generalized inverse `A#` (eq. 1.79–1.81): `x = A# u` is the least
    /// `M_u`-squares solution of `u = A x` of least `M_x`-norm. Always physically
    /// consistent, of type `(C, R, 1/k)`; any rank (see the [module docs](crate::inverse)
    /// for the method and the rank tolerance).
    ///
    /// ```
    /// use kinestat::{shape, Coordinates, Dual, Matrix, Metric};
    /// use kinestat::dimension::{Dimensionless, Length, Mass, InverseLength, Time, Inv};
    /// use kinestat::units::{m, s, kg, rad};
    /// type Rp = shape![Dimensionless, Length];                 // joint rates: rad/s, m/s
    /// type Planar = shape![Dimensionless, InverseLength];      // a 1-D twist (v, ω)
    /// // v = 0.5 m · θ̇ + ḋ, ω = θ̇: a Jacobian of scale m.
    /// let j = Matrix::<Length, Planar, Rp>::from_si_rows([[0.5, 1.0], [1.0, 0.0]]);
    /// let mv = Metric::<Mass, Planar>::from_diagonal_si([1.0, 0.1]).unwrap();
    /// let mq = Metric::<Prod<Mass, Prod<Length, Length>>, Rp>::from_diagonal_si([1.0, 1.0]).unwrap();
    /// # use kinestat::dimension::Prod;
    /// let jinv = j.weighted_inverse(&mv, &mq).unwrap();
    /// let twist = Coordinates::from_components((1.0 * m / s, 1.0 * rad / s));
    /// let rates = jinv * twist;
    /// assert!((rates.get::<0>().value_in(rad / s) - 1.0).abs() < 1e-12);
    /// assert!((rates.get::<1>().value_in(m / s) - 0.5).abs() < 1e-12);
    /// ```
    #[inline(always)]
    pub fn weighted_inverse<Ku: Dimension, Kx: Dimension, Ru, Cx>(
        &self,
        mu: &Metric<Ku, Ru>,
        mx: &Metric<Kx, Cx>,
    ) -> Result<Matrix<Inv<K>, C, R>, LinalgError>
    where
        Ru: MetricOn<R>,
        Cx: MetricOn<C>,
    {
        self.weighted_inverse_with_tolerance(mu, mx, RANK_TOLERANCE)
    }

    /// [`Matrix::weighted_inverse`] with a chosen relative rank tolerance `τ`.
    #[inline(always)]
    pub fn weighted_inverse_with_tolerance<Ku: Dimension, Kx: Dimension, Ru, Cx>(
        &self,
        mu: &Metric<Ku, Ru>,
        mx: &Metric<Kx, Cx>,
        tolerance: f64,
    ) -> Result<Matrix<Inv<K>, C, R>, LinalgError>
    where
        Ru: MetricOn<R>,
        Cx: MetricOn<C>,
    {
        let mut inverse = Matrix::zeros();
        self.weighted_inverse_to(mu, mx, tolerance, &mut inverse)?;
        Ok(inverse)
    }

    /// [`Matrix::weighted_inverse_with_tolerance`] written into `out` (as nalgebra's
    /// `mul_to`): no copy of the result on its way to the caller, for loops that reuse one
    /// place. On an error `out` holds unspecified finite or non-finite numbers.
    ///
    /// ```
    /// use kinestat::{shape, Matrix, Metric};
    /// use kinestat::dimension::{Dimensionless, InverseLength, Length, Mass, MomentOfInertia};
    /// use kinestat::inverse::RANK_TOLERANCE;
    /// type Rp = shape![Dimensionless, Length];
    /// type Planar = shape![Dimensionless, InverseLength];
    /// let j = Matrix::<Length, Planar, Rp>::from_si_rows([[0.5, 1.0], [1.0, 0.0]]);
    /// let mv = Metric::<Mass, Planar>::from_diagonal_si([1.0, 0.1]).unwrap();
    /// let mq = Metric::<MomentOfInertia, Rp>::from_diagonal_si([1.0, 1.0]).unwrap();
    /// let mut jinv = Matrix::zeros();
    /// j.weighted_inverse_to(&mv, &mq, RANK_TOLERANCE, &mut jinv).unwrap();
    /// assert_eq!(jinv, j.weighted_inverse(&mv, &mq).unwrap());
    /// ```
    #[inline(always)]
    pub fn weighted_inverse_to<Ku: Dimension, Kx: Dimension, Ru, Cx>(
        &self,
        mu: &Metric<Ku, Ru>,
        mx: &Metric<Kx, Cx>,
        tolerance: f64,
        out: &mut Matrix<Inv<K>, C, R>,
    ) -> Result<(), LinalgError>
    where
        Ru: MetricOn<R>,
        Cx: MetricOn<C>,
    {
        let (u, x) = (Weights::of(mu), Weights::of(mx));
        generalized_inverse::<R, C>(self.as_si(), u, x, tolerance, out.as_si_mut())
    }

    /// The weighted right inverse `A# = M_x⁻¹ Aᵀ (A M_x⁻¹ Aᵀ)⁻¹` (eq. 4.7) of a matrix of
    /// full row rank: the least-`M_x`-norm exact solution, independent of any metric on the
    /// row space (the case of a redundant manipulator). An error if the rank is deficient.
    pub fn weighted_right_inverse<Kx: Dimension, Cx>(
        &self,
        mx: &Metric<Kx, Cx>,
    ) -> Result<Matrix<Inv<K>, C, R>, LinalgError>
    where
        Cx: MetricOn<C>,
    {
        let mut inverse = Matrix::zeros();
        if right_inverse::<R, C>(
            self.as_si(),
            Weights::of(mx),
            rank_limit(R::LEN),
            inverse.as_si_mut(),
        ) {
            Ok(inverse)
        } else {
            Err(self.rank_failure(R::LEN))
        }
    }

    /// The weighted left inverse `A# = (Aᵀ M_u A)⁻¹ Aᵀ M_u` (eq. 4.8) of a matrix of full
    /// column rank: the least-`M_u`-squares solution, independent of any metric on the
    /// column space. An error if the rank is deficient.
    pub fn weighted_left_inverse<Ku: Dimension, Ru>(
        &self,
        mu: &Metric<Ku, Ru>,
    ) -> Result<Matrix<Inv<K>, C, R>, LinalgError>
    where
        Ru: MetricOn<R>,
    {
        let mut inverse = Matrix::zeros();
        if left_inverse::<R, C>(
            self.as_si(),
            Weights::of(mu),
            rank_limit(C::LEN),
            inverse.as_si_mut(),
        ) {
            Ok(inverse)
        } else {
            Err(self.rank_failure(C::LEN))
        }
    }

    /// The damped weighted inverse `(Aᵀ M_u A + λ M_x)⁻¹ Aᵀ M_u`: the `x` that minimises
    /// `|u − A x|²_{M_u} + λ |x|²_{M_x}` (damped least squares, the usual resolved-rate step
    /// near singularities). `λ` has the dimension that makes the two terms one quantity,
    /// [`Damping<K, Ku, Kx>`]`= K² Ku / Kx`, so the result is typed like `A#` and is the same in
    /// every system of units and frame. Defined at every rank for `λ > 0`; `λ = 0` is the
    /// weighted left inverse (eq. 4.8). An error if `λ` is negative or not finite, or if
    /// `Aᵀ M_u A + λ M_x` is not positive definite to working precision.
    ///
    /// ```
    /// use kinestat::{shape, Coordinates, Matrix, Metric, Quantity};
    /// use kinestat::dimension::{Dimensionless, InverseLength, Length, Mass, MomentOfInertia};
    /// use kinestat::units::{m, rad, s};
    /// type Rp = shape![Dimensionless, Length];
    /// type Planar = shape![Dimensionless, InverseLength];
    /// let j = Matrix::<Length, Planar, Rp>::from_si_rows([[0.5, 1.0], [1.0, 0.0]]);
    /// let mv = Metric::<Mass, Planar>::from_diagonal_si([1.0, 0.1]).unwrap();
    /// let mq = Metric::<MomentOfInertia, Rp>::from_diagonal_si([1.0, 1.0]).unwrap();
    /// // λ of dimension m² · kg / (kg·m²) = 1. λ = 0: the weighted inverse; λ > 0 shortens the step.
    /// let twist = Coordinates::from_components((1.0 * m / s, 1.0 * rad / s));
    /// let exact = j.damped_inverse(&mv, &mq, Quantity::from_si(0.0)).unwrap() * twist;
    /// let damped = j.damped_inverse(&mv, &mq, Quantity::from_si(0.1)).unwrap() * twist;
    /// assert!((exact.get::<1>().value_in(m / s) - 0.5).abs() < 1e-12);
    /// assert!(mq.norm_squared(&damped) < mq.norm_squared(&exact));
    /// ```
    pub fn damped_inverse<Ku: Dimension, Kx: Dimension, Ru, Cx>(
        &self,
        mu: &Metric<Ku, Ru>,
        mx: &Metric<Kx, Cx>,
        lambda: Quantity<Damping<K, Ku, Kx>>,
    ) -> Result<Matrix<Inv<K>, C, R>, LinalgError>
    where
        Ru: MetricOn<R>,
        Cx: MetricOn<C>,
    {
        let DampedSolver { l, v, e } = self.damped_factor(mu, mx, lambda.si())?;
        let y = C::Len::solve_lower::<R::Len>(&l, &v);
        let mut x = C::Len::solve_lower_transpose::<R::Len>(&l, &y);
        let overflow = LinalgError::Overflow {
            algorithm: "damped inverse",
        };
        if e != 0 && !unscaled::<C, R>(&mut x, e) {
            return Err(overflow);
        }
        check_finite_si(x.as_slice(), C::LEN).map_err(|_| overflow)?;
        Ok(Matrix::from_si(x))
    }

    /// [`Matrix::damped_inverse`] applied to one vector, `(Aᵀ M_u A + λ M_x)⁻¹ Aᵀ M_u u`, on SI
    /// numbers: one right-hand side instead of the inverse's columns (the inverse kinematics'
    /// step). Also returns a solver for more right-hand sides of the same matrix.
    pub(crate) fn damped_solve_si<Ku: Dimension, Kx: Dimension, Ru, Cx>(
        &self,
        mu: &Metric<Ku, Ru>,
        mx: &Metric<Kx, Cx>,
        lambda: f64,
    ) -> Result<DampedSolver<R, C>, LinalgError>
    where
        Ru: MetricOn<R>,
        Cx: MetricOn<C>,
    {
        self.damped_factor(mu, mx, lambda)
    }

    /// The Cholesky factor `L` of `A'ᵀ M_u A' + 2⁻²ᵉλ M_x` and `A'ᵀ M_u`, for `A = 2ᵉ A'`.
    #[inline]
    fn damped_factor<Ku: Dimension, Kx: Dimension, Ru, Cx>(
        &self,
        mu: &Metric<Ku, Ru>,
        mx: &Metric<Kx, Cx>,
        lambda: f64,
    ) -> Result<DampedSolver<R, C>, LinalgError>
    where
        Ru: MetricOn<R>,
        Cx: MetricOn<C>,
    {
        self.check_finite()?;
        if !(lambda >= 0.0 && lambda.is_finite()) {
            return Err(LinalgError::InvalidParameter {
                parameter: "the damping λ",
                value: lambda,
            });
        }
        // A = 2ᵉ A' with A' near 1 (exact): (AᵀMA + λM_x)⁻¹AᵀM = 2⁻ᵉ (A'ᵀMA' + 2⁻²ᵉλ M_x)⁻¹A'ᵀM,
        // so the Gram matrix neither overflows nor underflows for any finite A (A of 1e-160
        // squared to subnormal numbers and an answer 1 % off).
        // Where 2⁻²ᵉλ leaves f64 the damping outweighs A'ᵀMA' beyond working precision, and
        // the unscaled numbers are as good.
        let (a, e, lambda) = match binary_scaled::<R, C>(self.as_si()) {
            Some((a, e)) if times_power_of_two(lambda, -2 * e).is_finite() => {
                (a, e, times_power_of_two(lambda, -2 * e))
            }
            _ => (*self.as_si(), 0, lambda),
        };
        let m = mu.matrix().as_si();
        // A diagonal metric (the usual one) scales A's rows: no full product.
        let v = if mu.is_diagonal() {
            let d = <<R as Shape>::Len as Size>::Vector::from_array(R::Len::array_from_fn(|i| {
                m.get(i, i).unwrap_or(0.0)
            }));
            let ones = <<C as Shape>::Len as Size>::Vector::from_array(C::Len::array_filled(1.0));
            a.scale_rows_columns(&d, &ones).transpose()
        } else {
            a.tr_mul_matrix::<R::Len>(m)
        };
        let mut h = v.mul_matrix::<C::Len>(&a);
        let mxs = mx.matrix().as_si();
        for (i, hij) in h.as_mut_slice().iter_mut().enumerate() {
            let (row, column) = (i % C::LEN, i / C::LEN);
            *hij += lambda * mxs.get(row, column).unwrap_or(0.0);
        }
        // Symmetrise the round-off of the product before the positive-definiteness check.
        let h = MatrixStorage::from_fn(|i, j| {
            0.5 * (h.get(i, j).unwrap_or(f64::NAN) + h.get(j, i).unwrap_or(f64::NAN))
        });
        let l = crate::matrix::definite_cholesky::<C>(&h)?;
        Ok(DampedSolver { l, v, e })
    }

    /// Why a full-rank formula failed: a non-finite entry, or the rank it found.
    fn rank_failure(&self, required: usize) -> LinalgError {
        if let Err(e) = self.check_finite() {
            return e;
        }
        let rank = self.rank().unwrap_or(0);
        if rank >= required {
            // Of full rank, but the inverse's entries are beyond `f64` (an `A` of 1e-308).
            return LinalgError::Overflow {
                algorithm: "weighted inverse (its entries)",
            };
        }
        LinalgError::RankDeficient {
            rank: rank.min(required.saturating_sub(1)),
            required,
        }
    }

    /// The Moore–Penrose pseudo-inverse `A†` of a matrix of any rank; only where both
    /// spaces are uniform (both shapes uniform for a matrix of any rank).
    pub fn pseudo_inverse(&self) -> Result<Matrix<Inv<K>, C, R>, LinalgError>
    where
        R: Uniform,
        C: Uniform,
    {
        pseudo_inverse_si::<R, C>(self.as_si()).map(Matrix::from_si)
    }

    /// `A† = Aᵀ (A Aᵀ)⁻¹` (eq. 1.73) for full row rank; only where the column units are
    /// uniform (Theorem 6). For a Jacobian of twists this is the form that type-checks when
    /// all joints are commensurate; otherwise use [`Matrix::weighted_right_inverse`].
    pub fn pseudo_inverse_right(&self) -> Result<Matrix<Inv<K>, C, R>, LinalgError>
    where
        C: Uniform,
    {
        self.weighted_right_inverse(&Metric::<crate::dimension::Dimensionless, C>::identity())
    }

    /// `A† = (AᵀA)⁻¹ Aᵀ` (eq. 1.74) for full column rank; only where the row units are
    /// uniform (Theorem 5).
    pub fn pseudo_inverse_left(&self) -> Result<Matrix<Inv<K>, C, R>, LinalgError>
    where
        R: Uniform,
    {
        self.weighted_left_inverse(&Metric::<crate::dimension::Dimensionless, R>::identity())
    }

    #[cfg(feature = "alloc")]
    /// The singular values of `A` measured by metrics on both spaces: those of
    /// `Q_u A Q_x⁻¹` with `M = QᵀQ`. Consistent for any units; unchanged by a change of
    /// units or frame with the metrics transformed.
    pub fn weighted_svd<Ku: Dimension, Kx: Dimension, Ru, Cx>(
        &self,
        mu: &Metric<Ku, Ru>,
        mx: &Metric<Kx, Cx>,
    ) -> Result<WeightedSvd<K, Ku, Kx, R, C>, LinalgError>
    where
        Ru: MetricOn<R>,
        Cx: MetricOn<C>,
    {
        self.check_finite()?;
        let lu: MatrixSi<R, R> = *mu.cholesky_si();
        let lx: MatrixSi<C, C> = *mx.cholesky_si();
        let b = normalised::<R, C>(&self.si_ref(), &lu, &lx);
        // B = U Σ Vᵀ by one-sided Jacobi on B (or Bᵀ, whichever is tall): the rotated
        // columns are σⱼ times one family of singular vectors, the rotations the other.
        let (m, n) = (R::LEN, C::LEN);
        let mut pairs: Vec<(f64, VectorSi<C>, VectorSi<R>)> = Vec::new();
        let column = |w: &[f64], rows: usize, j: usize| -> Vec<f64> {
            w.get(j * rows..(j + 1) * rows).unwrap_or(&[]).to_vec()
        };
        if m >= n {
            let mut w = b;
            let mut v: MatrixSi<C, C> = C::Len::identity();
            let sigma = jacobi_svd(w.as_mut_slice(), m, n, v.as_mut_slice())?;
            for j in sigma.descending() {
                let s = sigma.values().get(j).copied().unwrap_or(0.0);
                let u: Vec<f64> = column(w.as_slice(), m, j).iter().map(|x| x / s).collect();
                pairs.push((
                    s,
                    VectorStorage::from_slice(&column(v.as_slice(), n, j)),
                    VectorStorage::from_slice(&u),
                ));
            }
        } else {
            let mut w = b.transpose();
            let mut v: MatrixSi<R, R> = R::Len::identity();
            let sigma = jacobi_svd(w.as_mut_slice(), n, m, v.as_mut_slice())?;
            for j in sigma.descending() {
                let s = sigma.values().get(j).copied().unwrap_or(0.0);
                let x: Vec<f64> = column(w.as_slice(), n, j).iter().map(|x| x / s).collect();
                pairs.push((
                    s,
                    VectorStorage::from_slice(&x),
                    VectorStorage::from_slice(&column(v.as_slice(), m, j)),
                ));
            }
        }
        // Back from the metrics' coordinates: x = L_x⁻ᵀ x̄, y = L_u⁻ᵀ ȳ.
        let (mut inputs, mut outputs, mut values) = (Vec::new(), Vec::new(), Vec::new());
        let largest = pairs.first().map_or(0.0, |p| p.0);
        for (s, x, y) in pairs {
            // σ² of a matrix of 1e160 (or 1e-170) does not fit an f64: an error, not ∞ or 0;
            // but a σ at round-off of σ₁ is a zero whose square may underflow.
            let squared = s * s;
            let squared = if squared.is_normal() || s == 0.0 {
                squared
            } else if squared.is_finite() && s <= RANK_TOLERANCE * largest {
                0.0
            } else {
                return Err(LinalgError::Overflow {
                    algorithm: "weighted SVD (a σ²)",
                });
            };
            values.push(Quantity::from_si(squared));
            if s > 0.0 && s.is_finite() {
                inputs.push(C::Len::solve_lower_transpose_vector(&lx, &x));
                outputs.push(R::Len::solve_lower_transpose_vector(&lu, &y));
            }
        }
        Ok(WeightedSvd {
            singular_values_squared: values,
            inputs,
            outputs,
        })
    }

    /// The unit-consistent generalized inverse `A⁻ᵁ` of Uhlmann (2018): `A⁻ᵁ = E (D A E)† D`
    /// where the positive diagonal `D`, `E` balance `A` so that the product of the nonzero
    /// magnitudes in every row and column is 1. It needs no metric and satisfies
    /// `(D' A E')⁻ᵁ = E'⁻¹ A⁻ᵁ D'⁻¹` for any nonsingular diagonal `D'`, `E'`, so it is
    /// invariant under every change of units. Any rank.
    pub fn unit_consistent_inverse(&self) -> Result<Matrix<Inv<K>, C, R>, LinalgError> {
        self.check_finite()?;
        let (mut d, mut e): (VectorSi<R>, VectorSi<C>) =
            (VectorStorage::zeros(), VectorStorage::zeros());
        balance(
            self.si_ref().as_slice(),
            R::LEN,
            C::LEN,
            d.as_mut_slice(),
            e.as_mut_slice(),
        )?;
        let b = self.si_ref().scale_rows_columns(&d, &e);
        let b_pinv = pseudo_inverse_si::<R, C>(&b)?;
        Ok(Matrix::from_si(b_pinv.scale_rows_columns(&e, &d)))
    }

    #[inline(always)]
    fn si_ref(&self) -> MatrixSi<R, C> {
        *self.as_si()
    }
}

/// `B = L_uᵀ A L_x⁻ᵀ`.
#[cfg(feature = "alloc")]
fn normalised<R: Shape, C: Shape>(
    a: &MatrixSi<R, C>,
    lu: &MatrixSi<R, R>,
    lx: &MatrixSi<C, C>,
) -> MatrixSi<R, C> {
    let t = lu.transpose().mul_matrix::<C::Len>(a);
    // B = T L_x⁻ᵀ  ⇔  Bᵀ = L_x⁻¹ Tᵀ.
    C::Len::solve_lower::<R::Len>(lx, &t.transpose()).transpose()
}

/// The Moore–Penrose inverse of the SI numbers, whatever their units (identity metrics).
pub(crate) fn pseudo_inverse_si<R: Shape, C: Shape>(
    a: &MatrixSi<R, C>,
) -> Result<MatrixSi<C, R>, LinalgError> {
    let (iu, ix) = (R::Len::identity(), C::Len::identity());
    let u = Weights {
        m: &iu,
        l: &iu,
        inv: &iu,
        diagonal: true,
    };
    let x = Weights {
        m: &ix,
        l: &ix,
        inv: &ix,
        diagonal: true,
    };
    let mut inverse = MatrixStorage::zeros();
    generalized_inverse::<R, C>(a, u, x, RANK_TOLERANCE, &mut inverse)?;
    Ok(inverse)
}

/// A metric's SI matrix, Cholesky factor and inverse.
pub(crate) struct Weights<'a, U: Shape> {
    pub(crate) m: &'a MatrixSi<U, U>,
    pub(crate) l: &'a MatrixSi<U, U>,
    pub(crate) inv: &'a MatrixSi<U, U>,
    /// [`Metric::is_diagonal`].
    pub(crate) diagonal: bool,
}

// By hand: a derive would ask `U: Copy` of the shape, which is only a type-level list.
impl<U: Shape> Clone for Weights<'_, U> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<U: Shape> Copy for Weights<'_, U> {}

impl<'a, U: Shape> Weights<'a, U> {
    /// The numbers of `metric` that the inverses use.
    #[inline(always)]
    pub(crate) fn of<K: Dimension, U2: Shape + MetricOn<U>>(metric: &'a Metric<K, U2>) -> Self {
        Weights {
            m: metric.matrix().as_si(),
            l: metric.cholesky_si(),
            inv: metric.inverse_si(),
            diagonal: metric.is_diagonal(),
        }
    }

    /// `M⁻¹ B`: a row scaling when the metric is diagonal (the same numbers as the product,
    /// whose other terms are exact zeros), the product otherwise.
    #[inline(always)]
    fn inverse_times<P: Size>(
        &self,
        b: &<U::Len as Size>::Matrix<P>,
    ) -> <U::Len as Size>::Matrix<P> {
        if self.diagonal {
            scale_rows::<U, P>(self.inv, b)
        } else {
            self.inv.mul_matrix::<P>(b)
        }
    }

    /// `M B`, as [`Weights::inverse_times`].
    #[inline(always)]
    fn times<P: Size>(&self, b: &<U::Len as Size>::Matrix<P>) -> <U::Len as Size>::Matrix<P> {
        if self.diagonal {
            scale_rows::<U, P>(self.m, b)
        } else {
            self.m.mul_matrix::<P>(b)
        }
    }
}

/// `D B` for the diagonal of `D`: row `i` of `B` times `Dᵢᵢ`.
#[inline(always)]
fn scale_rows<U: Shape, P: Size>(
    d: &MatrixSi<U, U>,
    b: &<U::Len as Size>::Matrix<P>,
) -> <U::Len as Size>::Matrix<P> {
    let n = U::LEN;
    let mut out = *b;
    for column in out.as_mut_slice().chunks_exact_mut(n) {
        for (v, dii) in column.iter_mut().zip(d.as_slice().iter().step_by(n + 1)) {
            *v *= dii;
        }
    }
    out
}

/// `A#` for metrics `u` (rows) and `x` (columns).
///
/// Fast path: eq. 4.7 (`M_x⁻¹ Aᵀ (A M_x⁻¹ Aᵀ)⁻¹`) for wide or square `A`, eq. 4.8
/// (`(Aᵀ M_u A)⁻¹ Aᵀ M_u`) for tall `A`, when the Gram matrix is well conditioned. Otherwise
/// `A# = L_x⁻ᵀ B† L_uᵀ` with `B = L_uᵀ A L_x⁻ᵀ` and `B†` by a Jacobi SVD with rank tolerance
/// `τ` (the full-rank factorisation of eq. 1.80).
///
/// Non-finite input makes the fast path's Cholesky fail, so it is reported (as
/// [`LinalgError::NotFinite`]) on the slow path only, at no cost to well-posed calls.
#[inline(always)]
pub(crate) fn generalized_inverse<R: Shape, C: Shape>(
    a: &MatrixSi<R, C>,
    u: Weights<'_, R>,
    x: Weights<'_, C>,
    tolerance: f64,
    out: &mut MatrixSi<C, R>,
) -> Result<(), LinalgError> {
    let fast = if R::LEN <= C::LEN {
        right_inverse::<R, C>(a, x, FAST_PATH_CONDITION, out)
    } else {
        left_inverse::<R, C>(a, u, FAST_PATH_CONDITION, out)
    };
    if fast {
        return Ok(());
    }
    check_finite_si(a.as_slice(), R::LEN)?;
    // In the range of the factorisation, as the fast path (`binary_scaled`).
    let (a, e) = binary_scaled::<R, C>(a).unwrap_or((*a, 0));
    // Bᵀ = L_x⁻¹ (L_uᵀ A)ᵀ = L_x⁻¹ Aᵀ L_u.
    let bt = C::Len::solve_lower::<R::Len>(x.l, &a.tr_mul_matrix::<R::Len>(u.l));
    let b_pinv = svd_pinv::<R, C>(&bt.transpose(), tolerance)?;
    let y = C::Len::solve_lower_transpose::<R::Len>(x.l, &b_pinv);
    *out = y.mul_matrix::<R::Len>(&u.l.transpose());
    // Finite input with an answer outside `f64` (entries beyond 1e±308) is an error, not ∞
    // or 0; the zero matrix's inverse is zero.
    let zero = a.as_slice().iter().all(|v| *v == 0.0);
    if unscaled::<C, R>(out, e) || zero && out.as_slice().iter().all(|v| *v == 0.0) {
        Ok(())
    } else {
        Err(LinalgError::Overflow {
            algorithm: "weighted generalized inverse",
        })
    }
}

/// Eq. 4.7, `M_x⁻¹ Aᵀ (A M_x⁻¹ Aᵀ)⁻¹` into `out`, if the Gram matrix passes `limit`.
#[inline(always)]
fn right_inverse<R: Shape, C: Shape>(
    a: &MatrixSi<R, C>,
    mx: Weights<'_, C>,
    limit: f64,
    out: &mut MatrixSi<C, R>,
) -> bool {
    in_range::<R, C>(a, out, |a, out| {
        right_inverse_scaled::<R, C>(a, mx, limit, out)
    })
}

/// `A = 2ᵉ A'` with the largest entry of `A'` between ½ and 1: `A'` in place of `A`
/// keeps the Gram matrix `A' M⁻¹ A'ᵀ` far from overflow and underflow for any finite `A`
/// (`A` of 1e±200 would square out of range), and a power of two scales without rounding.
/// `None` (no copy) when `A` is in range already, or zero, NaN or ∞ (refused later).
#[inline(always)]
fn binary_scaled<R: Shape, C: Shape>(a: &MatrixSi<R, C>) -> Option<(MatrixSi<R, C>, i32)> {
    let largest = crate::kernels::largest_magnitude(a.as_slice());
    if !(largest > 0.0) || !largest.is_finite() || (1e-3..=1e3).contains(&largest) {
        return None;
    }
    let e = largest.log2().ceil() as i32;
    let mut scaled = *a;
    scale_by_power_of_two(scaled.as_mut_slice(), -e);
    Some((scaled, e))
}

/// An inverse `kernel` of `A` computed into `out` on `A` scaled into range
/// ([`binary_scaled`]) and scaled back ([`unscaled`]): the one place both normal-equation
/// forms get their range. The kernels write the caller's place rather than return a
/// matrix, which `Option` and `Result` would copy on the way out.
#[inline(always)]
fn in_range<R: Shape, C: Shape>(
    a: &MatrixSi<R, C>,
    out: &mut MatrixSi<C, R>,
    kernel: impl FnOnce(&MatrixSi<R, C>, &mut MatrixSi<C, R>) -> bool,
) -> bool {
    match binary_scaled::<R, C>(a) {
        // In range: the inverse of a matrix with entries within 1e±3 and a Gram condition
        // within the rank limit is within range too.
        None => kernel(a, out),
        Some((scaled, e)) => kernel(&scaled, out) && unscaled::<C, R>(out, e),
    }
}

/// The inverse of `2ᵉ A'` from that of `A'` in place: `2⁻ᵉ A'#`, and whether it is finite
/// and not below the normal range (an answer that does not fit an `f64` is not returned as
/// ∞ or 0).
#[inline(always)]
fn unscaled<C: Shape, R: Shape>(x: &mut MatrixSi<C, R>, e: i32) -> bool {
    scale_by_power_of_two(x.as_mut_slice(), -e);
    let largest = crate::kernels::largest_magnitude(x.as_slice());
    largest.is_finite() && largest >= f64::MIN_POSITIVE
}

#[inline(always)]
fn right_inverse_scaled<R: Shape, C: Shape>(
    a: &MatrixSi<R, C>,
    mx: Weights<'_, C>,
    limit: f64,
    out: &mut MatrixSi<C, R>,
) -> bool {
    // G = A W as the column dot products of Aᵀ and W (G is symmetric; only its lower half
    // is read).
    let at = a.transpose();
    let w = mx.inverse_times::<R::Len>(&at);
    let g = gram::<R, C>(a, &at, &w);
    let Some((g_inv, cond)) = equilibrated_inverse::<R>(&g, limit) else {
        return false;
    };
    w.mul_matrix_to::<R::Len>(&g_inv, out);
    if cond > NEWTON_CONDITION {
        // One Newton–Schulz step, X + X (I − A X): the normal equations leave residuals of
        // κ²ε, the step brings them to κε (tests/accuracy.rs); X stays in the range of M_x⁻¹Aᵀ.
        let e = identity::<R>() - a.mul_matrix::<R::Len>(out);
        *out += out.mul_matrix::<R::Len>(&e);
    }
    true
}

/// `G = A W` of [`right_inverse`] (`W = M_x⁻¹ Aᵀ`, `at = Aᵀ`). Without AVX2, as the dot
/// products of the columns of `Aᵀ` and `W` (`(Aᵀ)ᵀ W`, nalgebra's `tr_mul`): 4 % more
/// configurations per second than `A W` in `benches/batch.rs`. With it, as `A W` (the
/// storage's product, which does not gather there; `tr_mul` does). The two differ in
/// rounding only.
#[inline(always)]
fn gram<R: Shape, C: Shape>(
    a: &MatrixSi<R, C>,
    at: &MatrixSi<C, R>,
    w: &MatrixSi<C, R>,
) -> MatrixSi<R, R> {
    if cfg!(target_feature = "avx2") {
        a.mul_matrix::<R::Len>(w)
    } else {
        at.tr_mul_matrix::<R::Len>(w)
    }
}

/// The identity of `U × U`.
#[inline(always)]
fn identity<U: Shape>() -> MatrixSi<U, U> {
    MatrixStorage::from_fn(|i, j| if i == j { 1.0 } else { 0.0 })
}

/// Eq. 4.8, `(Aᵀ M_u A)⁻¹ Aᵀ M_u` into `out`, if the Gram matrix passes `limit`.
#[inline(always)]
fn left_inverse<R: Shape, C: Shape>(
    a: &MatrixSi<R, C>,
    mu: Weights<'_, R>,
    limit: f64,
    out: &mut MatrixSi<C, R>,
) -> bool {
    in_range::<R, C>(a, out, |a, out| {
        left_inverse_scaled::<R, C>(a, mu, limit, out)
    })
}

#[inline(always)]
fn left_inverse_scaled<R: Shape, C: Shape>(
    a: &MatrixSi<R, C>,
    mu: Weights<'_, R>,
    limit: f64,
    out: &mut MatrixSi<C, R>,
) -> bool {
    // V = Aᵀ M_u = (M_u A)ᵀ (M_u is symmetric).
    let v = mu.times::<C::Len>(a).transpose();
    let h = v.mul_matrix::<C::Len>(a);
    let Some((h_inv, cond)) = equilibrated_inverse::<C>(&h, limit) else {
        return false;
    };
    h_inv.mul_matrix_to::<R::Len>(&v, out);
    if cond > NEWTON_CONDITION {
        // The Newton–Schulz step of `right_inverse`, from the other side: X + (I − X A) X.
        let e = identity::<C>() - out.mul_matrix::<C::Len>(a);
        *out += e.mul_matrix::<R::Len>(out);
    }
    true
}

/// The largest Frobenius condition of the equilibrated Gram matrix at which the normal
/// equations are accurate enough without the Newton–Schulz step. Their residuals grow like
/// `κ(Ĝ) ε` and the accuracy statement allows `32 κ ε` (`tests/accuracy.rs`): over that
/// suite's catalogue arms the worst residual is 10.7 κε with this limit, 10.6 with 500,
/// 14.1 with 2 000, 6.5 with the step always taken, and 44 κε — a failure — with 10 000
/// (with the `L D Lᵀ` kernel; with the earlier `L Lᵀ` one, 24 κε already at 1 000, so
/// the limit was 500).
const NEWTON_CONDITION: f64 = 1000.0;

/// The largest Frobenius condition of an equilibrated Gram matrix that a full-rank formula
/// accepts as of full rank: `n / τ²` (singular values above `τ σ_max`).
fn rank_limit(n: usize) -> f64 {
    n as f64 / (RANK_TOLERANCE * RANK_TOLERANCE)
}

/// `H⁻¹` of a Gram matrix by Cholesky, judged after scaling `H` to unit diagonal — which
/// removes any choice of units — by its Frobenius condition `‖Ĥ‖ ‖Ĥ⁻¹‖ ≤ limit`, and that
/// condition.
#[inline(always)]
fn equilibrated_inverse<U: Shape>(h: &MatrixSi<U, U>, limit: f64) -> Option<(MatrixSi<U, U>, f64)> {
    // A NaN or overflowed inverse gives a NaN or infinite condition and is refused.
    U::Len::equilibrated_inverse(h).filter(|(_, cond)| *cond <= limit)
}

/// `B†` by a one-sided Jacobi SVD with the rank decided by `τ`: `V_r Σ_r⁻¹ U_rᵀ`.
fn svd_pinv<R: Shape, C: Shape>(
    b: &MatrixSi<R, C>,
    tolerance: f64,
) -> Result<MatrixSi<C, R>, LinalgError> {
    let (m, n) = (R::LEN, C::LEN);
    let mut out: MatrixSi<C, R> = MatrixStorage::zeros();
    if m >= n {
        // B V = W  ⇒  B† = V diag(1/σ²) Wᵀ.
        let mut w = *b;
        let mut v: MatrixSi<C, C> = C::Len::identity();
        let sigma = jacobi_svd(w.as_mut_slice(), m, n, v.as_mut_slice())?;
        accumulate_pinv(
            out.as_mut_slice(),
            v.as_slice(),
            w.as_slice(),
            &sigma,
            n,
            m,
            tolerance,
        );
    } else {
        // Bᵀ V = W  ⇒  B = V Wᵀ  ⇒  B† = W diag(1/σ²) Vᵀ.
        let mut w = b.transpose();
        let mut v: MatrixSi<R, R> = R::Len::identity();
        let sigma = jacobi_svd(w.as_mut_slice(), n, m, v.as_mut_slice())?;
        accumulate_pinv(
            out.as_mut_slice(),
            w.as_slice(),
            v.as_slice(),
            &sigma,
            n,
            m,
            tolerance,
        );
    }
    Ok(out)
}

/// `out (rows × cols) = Σⱼ xⱼ yⱼᵀ / σⱼ²` over the columns `j` with `σⱼ > τ σ_max`, where
/// `x` has `rows` rows and `y` has `cols` rows (both column-major).
fn accumulate_pinv(
    out: &mut [f64],
    x: &[f64],
    y: &[f64],
    sigma: &SingularValues,
    rows: usize,
    cols: usize,
    tolerance: f64,
) {
    let max = sigma.max();
    for (j, &s) in sigma.values().iter().enumerate() {
        if !(s > tolerance * max) {
            continue;
        }
        let inv = 1.0 / (s * s);
        let xj = x.get(j * rows..(j + 1) * rows).unwrap_or(&[]);
        let yj = y.get(j * cols..(j + 1) * cols).unwrap_or(&[]);
        for (c, yc) in yj.iter().enumerate() {
            for (r, xr) in xj.iter().enumerate() {
                if let Some(o) = out.get_mut(c * rows + r) {
                    *o += xr * yc * inv;
                }
            }
        }
    }
}

/// The damped normal equations of a matrix, factored once: `x = (Aᵀ M_u A + λ M_x)⁻¹ Aᵀ M_u u`
/// for any number of `u`, on SI numbers.
pub(crate) struct DampedSolver<R: Shape, C: Shape> {
    l: MatrixSi<C, C>,
    v: MatrixSi<C, R>,
    e: i32,
}

impl<R: Shape, C: Shape> DampedSolver<R, C> {
    /// `x` for `u`; `None` if it is not finite.
    #[inline]
    pub(crate) fn solve(&self, u: &VectorSi<R>) -> Option<VectorSi<C>> {
        let y = C::Len::solve_lower_vector(&self.l, &self.v.mul_vector(u));
        let mut x = C::Len::solve_lower_transpose_vector(&self.l, &y);
        scale_by_power_of_two(x.as_mut_slice(), -self.e);
        crate::kernels::all_finite(x.as_slice()).then_some(x)
    }
}
