//! Polynomials in named parameters, fitted to a determinant's values (Tables 3.2, 3.3 in
//! closed form).

use crate::error::LinalgError;
use alloc::format;
use alloc::string::String;
use alloc::string::ToString;
use alloc::vec;
use alloc::vec::Vec;
#[cfg(not(any(feature = "std", test)))]
use num_traits::Float as _;

/// A polynomial in named parameters, as found by [`fit_polynomial`]: `(exponents, coefficient)`
/// per monomial, exponents in the order of the parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct Polynomial {
    /// The parameters' names (`beta`, `gamma`, `a1`, …).
    pub variables: Vec<String>,
    /// The monomials with nonzero coefficients, by increasing total degree.
    pub terms: Vec<(Vec<u32>, f64)>,
}

impl Polynomial {
    /// A monomial as text: `beta^5 gamma`, or `1`.
    pub fn monomial(&self, exponents: &[u32]) -> String {
        let parts: Vec<String> = self
            .variables
            .iter()
            .zip(exponents)
            .filter(|(_, &e)| e > 0)
            .map(|(v, &e)| {
                if e == 1 {
                    v.clone()
                } else {
                    format!("{v}^{e}")
                }
            })
            .collect();
        if parts.is_empty() {
            "1".into()
        } else {
            parts.join(" ")
        }
    }
}

/// The polynomial of total degree at most `degree` in `variables.len()` parameters that `f`
/// is, recovered from samples of `f` by least squares (QR) on deterministic, well-spread
/// parameter values in `[0.5, 1.5]`. Exact up to round-off when `f` is such a polynomial —
/// as `det(JᵀJ)` and `det(J Jᵀ)` are in the link lengths — and then the residual is at the
/// level of round-off; an error otherwise (the residual is reported).
#[allow(clippy::indexing_slicing)] // Indices run over the fixed sizes of the matrices and vectors built just above.
pub fn fit_polynomial(
    variables: &[&str],
    degree: u32,
    f: impl Fn(&[f64]) -> f64,
) -> Result<Polynomial, LinalgError> {
    let k = variables.len();
    // All exponent vectors of total degree ≤ degree.
    let mut monomials: Vec<Vec<u32>> = vec![vec![]];
    for _ in 0..k {
        monomials = monomials
            .into_iter()
            .flat_map(|m| {
                let used: u32 = m.iter().sum();
                (0..=degree - used).map(move |e| {
                    let mut n = m.clone();
                    n.push(e);
                    n
                })
            })
            .collect();
    }
    monomials.sort_by_key(|m| (m.iter().sum::<u32>(), core::cmp::Reverse(m.clone())));
    let unknowns = monomials.len();
    let samples = 3 * unknowns + 10;
    // A low-discrepancy (Kronecker) sequence: steps √p mod 1 for the primes p.
    const PRIMES: [f64; 8] = [2.0, 3.0, 5.0, 7.0, 11.0, 13.0, 17.0, 19.0];
    let steps: Vec<f64> = (0..k)
        .map(|i| {
            PRIMES
                .get(i)
                .copied()
                .unwrap_or(23.0 + i as f64)
                .sqrt()
                .fract()
        })
        .collect();
    let points: Vec<Vec<f64>> = (0..samples)
        .map(|s| {
            steps
                .iter()
                .map(|g| 0.5 + ((s as f64 + 1.0) * g).fract())
                .collect()
        })
        .collect();
    let a = nalgebra::DMatrix::from_fn(samples, unknowns, |r, c| {
        let (p, m) = (&points[r], &monomials[c]);
        p.iter().zip(m).map(|(x, &e)| x.powi(e as i32)).product()
    });
    let b = nalgebra::DVector::from_iterator(samples, points.iter().map(|p| f(p)));
    let qr = a.clone().qr();
    let rhs = qr.q().transpose() * &b;
    let coefficients = qr
        .r()
        .solve_upper_triangular(&rhs)
        .ok_or(LinalgError::Singular {
            rcond: 0.0,
            tolerance: 0.0,
        })?;
    let residual = (&a * &coefficients - &b).norm();
    if !(residual <= 1e-8 * b.norm().max(1e-300)) {
        return Err(LinalgError::NoConvergence {
            algorithm: "polynomial fit (the function is not a polynomial of this degree)",
        });
    }
    let largest = coefficients.iter().fold(0.0f64, |m, c| m.max(c.abs()));
    let terms = monomials
        .into_iter()
        .zip(coefficients.iter())
        .filter(|(_, c)| c.abs() > 1e-9 * largest)
        .map(|(m, c)| (m, *c))
        .collect();
    Ok(Polynomial {
        variables: variables.iter().map(|v| (*v).to_string()).collect(),
        terms,
    })
}
