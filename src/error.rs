//! Errors of the typed linear algebra: what failed, and with which values.

use core::fmt;

/// A linear-algebra operation could not be carried out on these values.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum LinalgError {
    /// An entry is NaN or infinite.
    NotFinite {
        /// Row of the first non-finite entry.
        row: usize,
        /// Column of the first non-finite entry.
        column: usize,
        /// Its value.
        value: f64,
    },
    /// The matrix is singular or too close to singular to invert: its reciprocal
    /// condition number, measured after unit-invariant balancing, is below the tolerance.
    Singular {
        /// Estimated reciprocal condition number (0 for exactly singular).
        rcond: f64,
        /// The tolerance it was compared with.
        tolerance: f64,
    },
    /// A full-rank formula was asked of a rank-deficient matrix.
    RankDeficient {
        /// The numerical rank found.
        rank: usize,
        /// The rank the formula needs.
        required: usize,
    },
    /// The matrix is not positive definite (Cholesky failed at this pivot).
    NotPositiveDefinite {
        /// Index of the first non-positive pivot.
        pivot: usize,
    },
    /// The matrix is not symmetric within tolerance.
    NotSymmetric {
        /// Row of the worst asymmetric pair.
        row: usize,
        /// Column of the worst asymmetric pair.
        column: usize,
        /// `a[row][column]` in SI.
        upper: f64,
        /// `a[column][row]` in SI.
        lower: f64,
    },
    /// An iterative algorithm (SVD, eigen-decomposition, scaling) did not converge.
    NoConvergence {
        /// Which algorithm.
        algorithm: &'static str,
    },
    /// A scalar argument outside its domain (a negative or non-finite damping).
    InvalidParameter {
        /// Which argument.
        parameter: &'static str,
        /// Its value in SI.
        value: f64,
    },
    /// Finite input whose result does not fit in an `f64`: beyond its largest number, or
    /// nonzero but below its smallest normal one (where it would lose its digits or read 0).
    Overflow {
        /// Which computation.
        algorithm: &'static str,
    },
}

impl fmt::Display for LinalgError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            LinalgError::NotFinite { row, column, value } => {
                write!(f, "entry ({row}, {column}) is not finite: {value}")
            }
            LinalgError::Singular { rcond, tolerance } => write!(
                f,
                "matrix is singular to working precision: reciprocal condition {rcond:e} below tolerance {tolerance:e}"
            ),
            LinalgError::RankDeficient { rank, required } => {
                write!(f, "matrix has rank {rank}, the formula needs rank {required}")
            }
            LinalgError::NotPositiveDefinite { pivot } => {
                write!(f, "matrix is not positive definite (pivot {pivot} is not positive)")
            }
            LinalgError::NotSymmetric {
                row,
                column,
                upper,
                lower,
            } => write!(
                f,
                "matrix is not symmetric: entry ({row}, {column}) = {upper} but ({column}, {row}) = {lower}"
            ),
            LinalgError::NoConvergence { algorithm } => write!(f, "{algorithm} did not converge"),
            LinalgError::InvalidParameter { parameter, value } => {
                write!(f, "{parameter} must be finite and not negative, not {value}")
            }
            LinalgError::Overflow { algorithm } => {
                write!(f, "the {algorithm} of these values is beyond the range of f64")
            }
        }
    }
}

impl core::error::Error for LinalgError {}
