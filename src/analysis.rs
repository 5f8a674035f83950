//! Layer 6: what depends on values rather than units — consistency by scaling.
//!
//! The types reject `J†` and `det(JᵀJ)` of a twist Jacobian because they are inconsistent
//! *in general*. At particular frames (decouple frames, Definition 1) zeros in the Jacobian
//! make them consistent. This module decides that from the values, by rescaling the unit of
//! length (eq. 4.28–4.31, Theorem 9, Fact 1):
//!
//! * [`pseudo_inverse_witness`] computes `J†` and returns it as a typed matrix only when every
//!   entry scales as its type says it must — the frame is then a decouple frame — and
//!   otherwise names the entries that do not.
//! * [`LengthPowers::of_det_jtj`] and [`LengthPowers::of_det_jjt`] give the *naive* units of
//!   `det(JᵀJ)` and `det(J Jᵀ)`: the set of powers of length their terms carry
//!   (`L^4`, `U + L^2 + L^4`), as Tables 3.2 and 3.3 write them.
//!
//! How the powers are found: with every length scaled by `λ`, each entry of a consistent
//! matrix is multiplied by `λ^eᵢⱼ` (eᵢⱼ from its type), so `det(J_λᵀ J_λ) = Σₚ cₚ λᵖ` is a
//! Laurent polynomial in `λ`. Evaluating it at the `N`-th roots of unity and taking a discrete
//! Fourier transform recovers every coefficient `cₚ` exactly up to round-off — no fitting, no
//! ill-conditioned Vandermonde system.

use core::fmt;

use nalgebra::{Complex, DMatrix};

use crate::dimension::{Dimension, Inv};
use crate::error::LinalgError;
use crate::inverse::{generalized_inverse, Weights, RANK_TOLERANCE};
use crate::matrix::{Matrix, MatrixSi};
use crate::space::Shape;
use crate::typelevel::storage::{Length, MatrixStorage};
use crate::units::UnitSystem;

/// The powers of length that the terms of a scalar carry, with their share of the value.
#[derive(Clone, Debug, PartialEq)]
pub struct LengthPowers {
    /// `(p, c_p)` for each power `p` with a nonzero coefficient, in increasing `p`.
    pub terms: Vec<(i32, f64)>,
}

/// Roots of unity used; powers are recovered modulo this, so it exceeds any span of powers a
/// determinant of at most 16×16 entries of length exponent ±2 can reach.
const POINTS: usize = 128;

/// Coefficients below this fraction of the largest are round-off.
const NEGLIGIBLE: f64 = 1e-9;

impl LengthPowers {
    /// The naive units of `det(AᵀA)`, the manipulability measure of a non-redundant arm
    /// (Table 3.2). `A` is any typed matrix; only the length exponents of its entries matter.
    pub fn of_det_jtj<K: Dimension, R: Shape, C: Shape>(a: &Matrix<K, R, C>) -> Self {
        Self::of(a, |m| m.transpose() * m)
    }

    /// The naive units of `det(A Aᵀ)` (Table 3.3, redundant arms).
    pub fn of_det_jjt<K: Dimension, R: Shape, C: Shape>(a: &Matrix<K, R, C>) -> Self {
        Self::of(a, |m| m * m.transpose())
    }

    fn of<K: Dimension, R: Shape, C: Shape>(
        a: &Matrix<K, R, C>,
        gram: impl Fn(&DMatrix<Complex<f64>>) -> DMatrix<Complex<f64>>,
    ) -> Self {
        let (m, n) = (R::LEN, C::LEN);
        let exponent = |i: usize, j: usize| {
            Matrix::<K, R, C>::entry_exponents(i, j).map_or(0, |e| i32::from(e[0]))
        };
        let values = a.as_si();
        let samples: Vec<Complex<f64>> = (0..POINTS)
            .map(|k| {
                let lambda =
                    Complex::from_polar(1.0, core::f64::consts::TAU * k as f64 / POINTS as f64);
                let scaled = DMatrix::from_fn(m, n, |i, j| {
                    lambda.powi(exponent(i, j)) * values.get(i, j).unwrap_or(0.0)
                });
                gram(&scaled).determinant()
            })
            .collect();
        // c_p = (1/N) Σ_k f(ω^k) ω^{−kp}.
        let mut coefficients: Vec<(i32, f64)> = (0..POINTS)
            .map(|p| {
                let sum: Complex<f64> = samples
                    .iter()
                    .enumerate()
                    .map(|(k, f)| {
                        let angle = -core::f64::consts::TAU * (k * p) as f64 / POINTS as f64;
                        f * Complex::from_polar(1.0, angle)
                    })
                    .sum();
                let power = if p > POINTS / 2 {
                    p as i32 - POINTS as i32
                } else {
                    p as i32
                };
                (power, sum.re / POINTS as f64)
            })
            .collect();
        let largest = coefficients
            .iter()
            .map(|(_, c)| c.abs())
            .fold(0.0, f64::max);
        coefficients.retain(|(_, c)| c.abs() > NEGLIGIBLE * largest);
        coefficients.sort_by_key(|(p, _)| *p);
        LengthPowers {
            terms: coefficients,
        }
    }

    /// The powers present.
    pub fn powers(&self) -> Vec<i32> {
        self.terms.iter().map(|(p, _)| *p).collect()
    }

    /// Whether the scalar is physically consistent: a single power of length (or zero).
    pub fn is_consistent(&self) -> bool {
        self.terms.len() <= 1
    }
}

impl fmt::Display for LengthPowers {
    /// As the seed writes units: `U`, `L^2`, `U + L^2 + L^4`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.terms.is_empty() {
            return write!(f, "0");
        }
        for (k, (p, _)) in self.terms.iter().enumerate() {
            if k > 0 {
                write!(f, " + ")?;
            }
            match p {
                0 => write!(f, "U")?,
                1 => write!(f, "L")?,
                p => write!(f, "L^{p}")?,
            }
        }
        Ok(())
    }
}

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

impl std::error::Error for WitnessError {}

impl From<LinalgError> for WitnessError {
    fn from(e: LinalgError) -> Self {
        WitnessError::Linalg(e)
    }
}

/// `A†` (Moore–Penrose, computed on the SI numbers) as a typed matrix — but only if it is
/// physically consistent at these values, i.e. if recomputing it with lengths in other units
/// gives every entry scaled by its units (Fact 1, Theorem 9). For a Jacobian this decides
/// whether its frame is a decouple frame (Definition 1), and the returned matrix is the
/// witness. Otherwise the error names the offending entries.
pub fn pseudo_inverse_witness<K: Dimension, R: Shape, C: Shape>(
    a: &Matrix<K, R, C>,
) -> Result<Matrix<Inv<K>, C, R>, WitnessError> {
    a.check_finite()?;
    // The Moore–Penrose inverse of the bare numbers, whatever their units.
    let raw = |m: &MatrixSi<R, C>| -> Result<MatrixSi<C, R>, LinalgError> {
        let (iu, ix) = (R::Len::identity(), C::Len::identity());
        let u = Weights {
            m: &iu,
            l: &iu,
            inv: &iu,
        };
        let w = Weights {
            m: &ix,
            l: &ix,
            inv: &ix,
        };
        generalized_inverse::<R, C>(m, u, w, RANK_TOLERANCE)
    };
    let x = raw(a.as_si())?;
    let mut offending = Vec::new();
    for scale in [10.0, 0.125] {
        let units = UnitSystem::si().with_length(crate::dimension::Quantity::from_si(1.0 / scale));
        let scaled = a.values_in(&units);
        let xs = raw(&scaled)?;
        // Expected: each entry of A† in the new units.
        let expected = Matrix::<Inv<K>, C, R>::from_si(x).values_in(&units);
        for j in 0..R::LEN {
            for i in 0..C::LEN {
                let (got, want) = (
                    xs.get(i, j).unwrap_or(0.0),
                    expected.get(i, j).unwrap_or(0.0),
                );
                let size = got.abs().max(want.abs());
                let differs = (got - want).abs() > 1e-8 * size.max(1e-300)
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
        Ok(Matrix::from_si(x))
    } else {
        Err(WitnessError::Inconsistent(offending))
    }
}

fn max_abs(values: &[f64]) -> f64 {
    values.iter().fold(0.0, |a, v| a.max(v.abs()))
}
