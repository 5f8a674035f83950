//! The pseudo-inverse as a witness of a decouple frame (Fact 1, Theorem 9), and the length
//! unit computations are done in.

use crate::dimension::{Dimension, Inv};
use crate::error::LinalgError;
use crate::inverse::pseudo_inverse_si;
use crate::matrix::{Matrix, MatrixSi};
use crate::space::Shape;
use crate::typelevel::storage::{MatrixStorage, Size};
use crate::units::UnitSystem;
use alloc::vec::Vec;
use core::fmt;
#[cfg(not(any(feature = "std", test)))]
use num_traits::Float as _;

/// A pseudo-inverse entry that does not scale as its units say it must.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InconsistentEntry {
    /// Row of `A†`.
    pub row: usize,
    /// Column of `A†`.
    pub column: usize,
    /// Its value in SI.
    pub value: f64,
}

/// Why `A†` is not a witness of a decouple frame.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum WitnessError {
    /// The pseudo-inverse could not be computed.
    Linalg(LinalgError),
    /// These entries of `A†` change with the unit of length otherwise than their units say
    /// (Fact 1): `A†` is physically inconsistent at these values.
    Inconsistent(Vec<InconsistentEntry>),
}

impl fmt::Display for WitnessError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            WitnessError::Linalg(e) => write!(f, "{e}"),
            WitnessError::Inconsistent(entries) => {
                write!(
                    f,
                    "the pseudo-inverse is not physically consistent: entries"
                )?;
                for e in entries {
                    write!(f, " ({}, {})", e.row, e.column)?;
                }
                write!(f, " change with the unit of length")
            }
        }
    }
}

impl core::error::Error for WitnessError {}

impl From<LinalgError> for WitnessError {
    fn from(e: LinalgError) -> Self {
        WitnessError::Linalg(e)
    }
}

/// Proof that `A†` is physically consistent at these values (for a Jacobian: that its frame is
/// a decouple frame). Only [`pseudo_inverse_witness`] makes one; what is only consistent at
/// decouple frames — the pseudo-inverse, Mason–Raibert selection matrices, the metrics
/// equivalent to the Euclidean one — is offered through it.
pub struct DecoupleWitness<K: Dimension, R: Shape, C: Shape> {
    matrix: Matrix<K, R, C>,
    pseudo_inverse: Matrix<Inv<K>, C, R>,
}

impl<K: Dimension, R: Shape, C: Shape> Clone for DecoupleWitness<K, R, C> {
    fn clone(&self) -> Self {
        DecoupleWitness {
            matrix: self.matrix,
            pseudo_inverse: self.pseudo_inverse,
        }
    }
}

impl<K: Dimension, R: Shape, C: Shape> fmt::Debug for DecoupleWitness<K, R, C> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "DecoupleWitness\n{}", self.pseudo_inverse)
    }
}

impl<K: Dimension, R: Shape, C: Shape> DecoupleWitness<K, R, C> {
    /// `A†`, physically consistent here.
    pub fn pseudo_inverse(&self) -> &Matrix<Inv<K>, C, R> {
        &self.pseudo_inverse
    }

    /// The matrix `A` the witness is about.
    pub fn matrix(&self) -> &Matrix<K, R, C> {
        &self.matrix
    }

    /// Mason–Raibert selection matrices (eq. 6.59–6.66) at this decouple frame: the twist
    /// selection `S_v = A A†` (projection onto the twists of freedom) and the wrench selection
    /// `S_w = I − S_vᵀ` (onto the wrenches of constraint). Elsewhere use
    /// [`Matrix::kinestatic_filters`], the metric-based decomposition (eq. 6.11–6.14).
    #[allow(clippy::type_complexity)]
    pub fn selection_matrices(
        &self,
    ) -> (
        Matrix<crate::dimension::Dimensionless, R, R>,
        Matrix<crate::dimension::Dimensionless, crate::space::Dual<R>, crate::space::Dual<R>>,
    ) {
        let s_v = Matrix::<crate::dimension::Dimensionless, R, R>::from_si(
            self.matrix
                .as_si()
                .mul_matrix::<R::Len>(self.pseudo_inverse.as_si()),
        );
        let identity = R::Len::identity();
        let s_w = Matrix::from_si(identity - s_v.transpose().into_si());
        (s_v, s_w)
    }

    /// Whether a row-space metric gives `A# = A†` (Theorem 10, eq. 4.64–4.65: `M P = P M` with
    /// `P = A A†`), i.e. whether it is one of the metrics equivalent to the Euclidean one here.
    pub fn is_equivalent_row_metric<Km: Dimension>(
        &self,
        m: &crate::metric::Metric<Km, R>,
    ) -> bool {
        let p = self
            .matrix
            .as_si()
            .mul_matrix::<R::Len>(self.pseudo_inverse.as_si());
        commutes::<R>(m.matrix().as_si(), &p)
    }

    /// Whether a column-space metric (a joint metric) gives `A# = A†` (Theorem 10, right
    /// column: `M_q P_q = P_q M_q` with `P_q = A† A`).
    pub fn is_equivalent_column_metric<Km: Dimension>(
        &self,
        m: &crate::metric::Metric<Km, C>,
    ) -> bool {
        let p = self
            .pseudo_inverse
            .as_si()
            .mul_matrix::<C::Len>(self.matrix.as_si());
        commutes::<C>(m.matrix().as_si(), &p)
    }

    /// The pattern of entries a row-space metric may have nonzero and still give `A# = A†`
    /// (eq. 4.67 for the SAR): `M = P X P + (I − P) Y (I − P)` for symmetric `X`, `Y`, where
    /// `P = A A†`; entry `(i, j)` is free when `P` or `I − P` couples `i` and `j`.
    #[allow(clippy::indexing_slicing)] // Indices run over the fixed sizes of the matrices and vectors built just above.
    pub fn equivalent_row_metric_pattern(&self) -> Vec<Vec<bool>> {
        let n = R::LEN;
        let p = self
            .matrix
            .as_si()
            .mul_matrix::<R::Len>(self.pseudo_inverse.as_si());
        let at = |i: usize, j: usize| p.get(i, j).unwrap_or(0.0);
        let q = |i: usize, j: usize| if i == j { 1.0 - at(i, j) } else { -at(i, j) };
        let rows_p: Vec<bool> = (0..n)
            .map(|i| (0..n).any(|k| at(i, k).abs() > 1e-9))
            .collect();
        let rows_q: Vec<bool> = (0..n)
            .map(|i| (0..n).any(|k| q(i, k).abs() > 1e-9))
            .collect();
        (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| (rows_p[i] && rows_p[j]) || (rows_q[i] && rows_q[j]))
                    .collect()
            })
            .collect()
    }
}

fn commutes<U: Shape>(m: &MatrixSi<U, U>, p: &MatrixSi<U, U>) -> bool {
    let mp = m.mul_matrix::<U::Len>(p);
    let pm = p.mul_matrix::<U::Len>(m);
    let scale = m.frobenius_norm().max(1e-300);
    (mp - pm).frobenius_norm() <= 1e-9 * scale
}

/// `A†` (Moore–Penrose, computed on the SI numbers) as a typed matrix — but only if it is
/// physically consistent at these values, i.e. if recomputing it with lengths in other units
/// gives every entry scaled by its units (Fact 1, Theorem 9). For a Jacobian this decides
/// whether its frame is a decouple frame (Definition 1), and the returned matrix is the
/// witness. Otherwise the error names the offending entries.
///
/// **Accuracy.** An entry is inconsistent when it moves by more than `max(1e-8 |entry|,
/// 64 ε κ ‖A†‖_max)` (κ = ‖A‖_F ‖A†‖_F, what floating point can resolve) under the change of
/// units; `A†` is computed in the length unit that balances `A`'s numbers. The verdict is the
/// same for numbers in µm to km at all catalogue arms (`tests/accuracy.rs`); inconsistencies
/// smaller than that floor cannot be seen.
pub fn pseudo_inverse_witness<K: Dimension, R: Shape, C: Shape>(
    a: &Matrix<K, R, C>,
) -> Result<DecoupleWitness<K, R, C>, WitnessError> {
    a.check_finite()?;
    // The Moore–Penrose inverse of the bare numbers, whatever their units — computed in the
    // length unit that balances the numbers: consistency does not depend on the unit system
    // (Fact 1), but floating point does, and with lengths in µm or km the rows of a twist
    // Jacobian are 1e6 apart and the SVD loses the small entries (tests/accuracy.rs).
    let raw = pseudo_inverse_si::<R, C>;
    let length = lengths_in;
    let (ell, balanced) = in_working_length(a);
    let balanced = raw(balanced.as_si())?;
    // Numbers in units of ℓ back to SI: `numbers_in` with the unit 1/ℓ multiplies by ℓᵉ.
    let x = Matrix::<Inv<K>, C, R>::from_si(balanced).numbers_in(&length(1.0 / ell));
    let mut offending = Vec::new();
    for scale in [10.0, 0.125] {
        let units = length(ell / scale);
        let scaled = a.numbers_in(&units);
        let xs = raw(&scaled)?;
        // Expected: each entry of A† in the new units.
        let expected = Matrix::<Inv<K>, C, R>::from_si(x).numbers_in(&units);
        // What floating point can tell apart: the SVD gives A† to about κ ε ‖A†‖ (normwise),
        // κ estimated by ‖A‖_F ‖A†‖_F.
        let kappa = scaled.frobenius_norm() * xs.frobenius_norm();
        let floor = 64.0 * f64::EPSILON * kappa * max_abs(expected.as_slice());
        for j in 0..R::LEN {
            for i in 0..C::LEN {
                let (got, want) = (
                    xs.get(i, j).unwrap_or(0.0),
                    expected.get(i, j).unwrap_or(0.0),
                );
                let size = got.abs().max(want.abs());
                let differs = (got - want).abs() > (1e-8 * size).max(floor)
                    && size > 1e-12 * max_abs(expected.as_slice());
                let known = offending
                    .iter()
                    .any(|e: &InconsistentEntry| e.row == i && e.column == j);
                if differs && !known {
                    offending.push(InconsistentEntry {
                        row: i,
                        column: j,
                        value: x.get(i, j).unwrap_or(f64::NAN),
                    });
                }
            }
        }
    }
    if offending.is_empty() {
        Ok(DecoupleWitness {
            matrix: *a,
            pseudo_inverse: Matrix::from_si(x),
        })
    } else {
        Err(WitnessError::Inconsistent(offending))
    }
}

/// The exponent `s` of the length unit `2ˢ` m in which the entries of `a` are closest to one
/// size ([`fitted_exponent`] over all its entries); 0 (the metre) if all entries have one
/// exponent. Any unit gives the same answers in exact arithmetic; this one keeps floating
/// point from losing the small rows. No clamp: an arm of nanometres or of light-years
/// balances in its own unit as well (a clamp at 1e±12 m made the decompositions of an arm
/// scaled by 1e-76 differ from its own).
pub(crate) fn balancing_exponent<K: Dimension, R: Shape, C: Shape>(a: &Matrix<K, R, C>) -> i32 {
    let (exponents, numbers): (Vec<i32>, Vec<f64>) = (0..R::LEN)
        .flat_map(|i| (0..C::LEN).map(move |j| (i, j)))
        .map(|(i, j)| {
            let e = Matrix::<K, R, C>::entry_exponents(i, j).map_or(0, |e| i32::from(e[0]));
            (e, a.get_si(i, j).unwrap_or(0.0))
        })
        .unzip();
    // A unit beyond the range of f64 itself (entries spanning more than 1e±308 per power of
    // length) is no unit to compute in.
    fitted_exponent(&exponents, &numbers)
        .filter(|s| s.abs() <= 1022)
        .unwrap_or(0)
}

/// The exponent `s` of the unit `2ˢ` m in which the largest entries of each length exponent
/// are nearest one size: the least-squares slope of `log₂ max|x|` against the exponent, over
/// the groups of entries of equal exponent (the largest of each, so that round-off entries
/// weigh little); `None` if the nonzero finite entries have one exponent only.
pub(crate) fn fitted_exponent(exponents: &[i32], numbers: &[f64]) -> Option<i32> {
    let mut groups: Vec<(i32, f64)> = Vec::new();
    for (&e, &x) in exponents.iter().zip(numbers) {
        let x = x.abs();
        if !(x > 0.0 && x.is_finite()) {
            continue;
        }
        match groups.iter_mut().find(|(g, _)| *g == e) {
            Some((_, largest)) => *largest = largest.max(x),
            None => groups.push((e, x)),
        }
    }
    let n = groups.len() as f64;
    let (me, ml) = groups.iter().fold((0.0, 0.0), |(a, b), (e, x)| {
        (a + f64::from(*e) / n, b + x.log2() / n)
    });
    let (cov, var) = groups.iter().fold((0.0, 0.0), |(c, v), (e, x)| {
        let de = f64::from(*e) - me;
        (c + de * (x.log2() - ml), v + de * de)
    });
    let s = cov / var;
    (var > 0.0 && s.is_finite()).then(|| s.round() as i32)
}

/// The length unit to compute in: the balancing one if its numbers keep more rank than the SI
/// ones, or the same rank much better conditioned (`‖A‖_F ‖A†‖_F` four times smaller), else
/// the metre. The
/// comparison guards the case where every entry carrying a length is round-off (a revolute
/// axis through the reference point): there the fit picks 1e-17 m and would blow the
/// round-off up to the size of the true entries, and the SI numbers are the better ones.
pub(crate) fn working_length<K: Dimension, R: Shape, C: Shape>(a: &Matrix<K, R, C>) -> f64 {
    // A power of two, so that the change to it is exact ([`in_length`]) at every scale.
    let ell = crate::kernels::times_power_of_two(1.0, balancing_exponent(a));
    if ell == 1.0 {
        return 1.0;
    }
    // The rank A⁺A's trace counts, and the condition ‖A‖_F ‖A⁺‖_F of what that rank keeps.
    let measured = |m: &MatrixSi<R, C>| {
        pseudo_inverse_si::<R, C>(m).map_or((0, f64::INFINITY), |x| {
            let trace: f64 = (0..C::LEN)
                .flat_map(|i| (0..R::LEN).map(move |k| (i, k)))
                .map(|(i, k)| x.get(i, k).unwrap_or(0.0) * m.get(k, i).unwrap_or(0.0))
                .sum();
            (
                trace.round() as usize,
                m.frobenius_norm() * x.frobenius_norm(),
            )
        })
    };
    let balanced = in_length(a, ell);
    let ((rank, condition), (rank_si, condition_si)) = (measured(&balanced), measured(a.as_si()));
    // The metre loses rank where lengths are far from a metre (an arm of 1e20 m: its
    // rotations are round-off beside its lengths in SI), which the condition of what is left
    // does not show; then the balancing unit is the one.
    if rank > rank_si || (rank == rank_si && condition * 4.0 < condition_si) {
        ell
    } else {
        1.0
    }
}

/// `a`'s numbers in the [`working_length`] `ℓ`, taken as SI numbers, and `ℓ`.
pub(crate) fn in_working_length<K: Dimension, R: Shape, C: Shape>(
    a: &Matrix<K, R, C>,
) -> (f64, Matrix<K, R, C>) {
    let ell = working_length(a);
    (ell, Matrix::from_si(in_length(a, ell)))
}

/// `a`'s numbers with lengths in the unit `ell = 2ˢ` metres: entry `x` of length power `e`
/// reads `x 2^{−s e}`, exactly (a unit system's factor `ellᵉ` would itself leave `f64` for an
/// arm of 1e-300 m).
fn in_length<K: Dimension, R: Shape, C: Shape>(a: &Matrix<K, R, C>, ell: f64) -> MatrixSi<R, C> {
    let s = ell.log2().round() as i32;
    let mut out = *a.as_si();
    // Column-major: entry k is (k mod rows, k div rows).
    for (k, x) in out.as_mut_slice().iter_mut().enumerate() {
        let (i, j) = (k % R::LEN.max(1), k / R::LEN.max(1));
        let e = Matrix::<K, R, C>::entry_exponents(i, j).map_or(0, |e| i32::from(e[0]));
        *x = crate::kernels::times_power_of_two(*x, -s * e);
    }
    out
}

/// A unit system of SI units but for the length unit `metres` (in metres).
pub(crate) fn lengths_in(metres: f64) -> UnitSystem {
    UnitSystem::si().with_length(crate::dimension::Quantity::from_si(metres))
}

fn max_abs(values: &[f64]) -> f64 {
    values.iter().fold(0.0, |a, v| a.max(v.abs()))
}
