//! The powers of length in a determinant's terms (Tables 3.2, 3.3), by a discrete Fourier
//! transform over a rescaled unit of length.

use crate::dimension::Dimension;
use crate::error::LinalgError;
use crate::matrix::Matrix;
use crate::space::Shape;
use crate::typelevel::storage::MatrixStorage;
use alloc::vec::Vec;
use core::fmt;
use nalgebra::{Complex, DMatrix};
#[cfg(not(any(feature = "std", test)))]
use num_traits::Float as _;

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

/// Which Gram matrix of `A` the determinant is taken of.
#[derive(Clone, Copy)]
enum Gram {
    /// `AᵀA`.
    TransposeFirst,
    /// `A Aᵀ`.
    TransposeSecond,
}

impl LengthPowers {
    /// The naive units of `det(AᵀA)`, the manipulability measure of a non-redundant arm
    /// (Table 3.2). `A` is any typed matrix; only the length exponents of its entries matter.
    ///
    /// The terms are found in the length unit (a power of two) that brings the entries
    /// carrying length nearest 1, so which powers are present does not depend on the unit
    /// the numbers came in; [`LinalgError::Overflow`] if a term's coefficient in SI is beyond
    /// the range of `f64` (an arm of lengths 1e305 m), rather than a power dropped or a 0.
    pub fn of_det_jtj<K: Dimension, R: Shape, C: Shape>(
        a: &Matrix<K, R, C>,
    ) -> Result<Self, LinalgError> {
        Self::of(a, Gram::TransposeFirst)
    }

    /// The naive units of `det(A Aᵀ)` (Table 3.3, redundant arms), as
    /// [`LengthPowers::of_det_jtj`].
    pub fn of_det_jjt<K: Dimension, R: Shape, C: Shape>(
        a: &Matrix<K, R, C>,
    ) -> Result<Self, LinalgError> {
        Self::of(a, Gram::TransposeSecond)
    }

    /// The terms of a scalar found in the length unit `2ˢ` m, in metres: `c_p 2^{s p}`,
    /// exactly, or [`LinalgError::Overflow`] where one leaves the range of `f64`.
    #[cfg(feature = "runtime")]
    pub(crate) fn in_metres_from(&self, s: i32) -> Result<Self, LinalgError> {
        let terms = self
            .terms
            .iter()
            .map(|&(p, c)| {
                let metres = crate::kernels::times_power_of_two(c, s * p);
                if metres.is_finite() && metres.abs() >= f64::MIN_POSITIVE {
                    Ok((p, metres))
                } else {
                    Err(LinalgError::Overflow {
                        algorithm: "determinant's terms",
                    })
                }
            })
            .collect::<Result<_, _>>()?;
        Ok(LengthPowers { terms })
    }

    /// Only the entries' length exponents and numbers depend on the types; the rest is
    /// `of_numbers`, compiled once rather than once per matrix type.
    fn of<K: Dimension, R: Shape, C: Shape>(
        a: &Matrix<K, R, C>,
        gram: Gram,
    ) -> Result<Self, LinalgError> {
        a.check_finite()?;
        // The length unit the analysis balances in (a power of two, or the metre where every
        // entry carrying length is round-off: then balancing would blow the round-off up into
        // terms of its own).
        let s = super::witness::working_length(a).log2().round() as i32;
        let (m, n) = (R::LEN, C::LEN);
        let values = a.as_si();
        let mut exponents = Vec::with_capacity(m * n);
        let mut numbers = Vec::with_capacity(m * n);
        for i in 0..m {
            for j in 0..n {
                let e = Matrix::<K, R, C>::entry_exponents(i, j).map_or(0, |e| i32::from(e[0]));
                exponents.push(e);
                numbers.push(values.get(i, j).unwrap_or(0.0));
            }
        }
        // Where the numbers overflow in that unit (lengths of 1e305 m, whose balancing the
        // metre passes for well conditioned), again in the balancing unit itself.
        Self::of_numbers(m, n, &exponents, &numbers, gram, s).or_else(|e| {
            let fitted = super::witness::balancing_exponent(a);
            if fitted == s {
                Err(e)
            } else {
                Self::of_numbers(m, n, &exponents, &numbers, gram, fitted)
            }
        })
    }

    /// The powers of length in `det` of the Gram matrix of the `m × n` matrix whose entry
    /// `(i, j)` (row-major in both slices) is `numbers` times length to `exponents`.
    fn of_numbers(
        m: usize,
        n: usize,
        exponents: &[i32],
        numbers: &[f64],
        gram: Gram,
        s: i32,
    ) -> Result<Self, LinalgError> {
        // In the working unit 2ˢ m an entry x of length power e reads x / 2^{s e}, exactly;
        // the coefficients come back as c_p = c'_p 2^{s p}.
        let exponent = |i: usize, j: usize| exponents.get(i * n + j).copied().unwrap_or(0);
        let number = |i: usize, j: usize| {
            let x = numbers.get(i * n + j).copied().unwrap_or(0.0);
            crate::kernels::times_power_of_two(x, -s * exponent(i, j))
        };
        let samples: Vec<Complex<f64>> = (0..POINTS)
            .map(|k| {
                let lambda = unit_complex(core::f64::consts::TAU * k as f64 / POINTS as f64);
                let scaled =
                    DMatrix::from_fn(m, n, |i, j| lambda.powi(exponent(i, j)) * number(i, j));
                match gram {
                    Gram::TransposeFirst => (scaled.transpose() * &scaled).determinant(),
                    Gram::TransposeSecond => (&scaled * scaled.transpose()).determinant(),
                }
            })
            .collect();
        if samples
            .iter()
            .any(|f| !(f.re.is_finite() && f.im.is_finite()))
        {
            return Err(LinalgError::Overflow {
                algorithm: "determinant's terms",
            });
        }
        // c_p = (1/N) Σ_k f(ω^k) ω^{−kp}.
        let mut coefficients: Vec<(i32, f64)> = (0..POINTS)
            .map(|p| {
                let sum: Complex<f64> = samples
                    .iter()
                    .enumerate()
                    .map(|(k, f)| {
                        let angle = -core::f64::consts::TAU * (k * p) as f64 / POINTS as f64;
                        f * unit_complex(angle)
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
        let mut terms = Vec::with_capacity(coefficients.len());
        for (p, c) in coefficients {
            let si = crate::kernels::times_power_of_two(c, s * p);
            if !si.is_finite() || si.abs() < f64::MIN_POSITIVE {
                return Err(LinalgError::Overflow {
                    algorithm: "determinant's terms",
                });
            }
            terms.push((p, si));
        }
        Ok(LengthPowers { terms })
    }

    /// The powers present.
    pub fn powers(&self) -> Vec<i32> {
        self.terms.iter().map(|(p, _)| *p).collect()
    }

    /// Whether the scalar is physically consistent: a single power of length (or zero).
    pub fn is_consistent(&self) -> bool {
        self.terms.len() <= 1
    }

    /// The scalar's number when lengths are measured in `unit`: `Σ c_p / uᵖ` — one number
    /// times `unitᵖ` if consistent, and a number that changes with the unit otherwise (the
    /// seed's point).
    ///
    /// ```
    /// use kinestat::analysis::LengthPowers;
    /// use kinestat::units::mm;
    /// let det = LengthPowers { terms: vec![(2, 0.25)] }; // 0.25 m²
    /// assert!((det.value_in(mm) - 250_000.0).abs() < 1e-9);
    /// ```
    pub fn value_in(&self, unit: crate::Quantity<crate::dimension::Length>) -> f64 {
        self.terms.iter().map(|(p, c)| c / unit.si().powi(*p)).sum()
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

/// `e^{iθ}` (num-complex's `from_polar` needs `std`).
fn unit_complex(angle: f64) -> Complex<f64> {
    let (sin, cos) = angle.sin_cos();
    Complex::new(cos, sin)
}
