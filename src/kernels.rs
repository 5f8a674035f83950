//! Numerical kernels on plain SI numbers, below every typed layer.
//!
//! These know nothing of units: the typed layers call them on the SI numbers they store and
//! put the types back on the result. Written for the fixed sizes of a manipulator (≤ 7),
//! where nalgebra's general-purpose factorisations spend more time in their bookkeeping
//! than in the arithmetic (the right inverse of a 6 × 7 Jacobian spent half its time in
//! `Cholesky::inverse`'s solves against the identity).

// Every index below is a loop variable under the const size `N` of the matrix it indexes,
// so no index can panic, and after unrolling the compiler drops the checks.
#![allow(clippy::indexing_slicing)]

use nalgebra::SMatrix;

/// `M⁻¹` of a symmetric positive definite `M` by its Cholesky factor `M = L Lᵀ`:
/// `M⁻¹ = L⁻ᵀ L⁻¹`, with `L⁻¹` by forward substitution, symmetric by construction.
/// `None` if a pivot is not positive (not positive definite to working precision, or NaN).
/// Reads the lower triangle of `M` only.
#[inline(always)]
pub(crate) fn spd_inverse<const N: usize>(m: &SMatrix<f64, N, N>) -> Option<SMatrix<f64, N, N>> {
    // L, column by column (the Cholesky–Crout order), with the reciprocals of its diagonal.
    let mut l = SMatrix::<f64, N, N>::zeros();
    let mut reciprocal = [0.0_f64; N];
    for j in 0..N {
        let mut d = m[(j, j)];
        for k in 0..j {
            d -= l[(j, k)] * l[(j, k)];
        }
        if !(d > 0.0) {
            return None;
        }
        let ljj = d.sqrt();
        let r = 1.0 / ljj;
        l[(j, j)] = ljj;
        reciprocal[j] = r;
        for i in j + 1..N {
            let mut s = m[(i, j)];
            for k in 0..j {
                s -= l[(i, k)] * l[(j, k)];
            }
            l[(i, j)] = s * r;
        }
    }
    // Y = L⁻¹ (lower), column by column: L y_j = e_j.
    let mut y = SMatrix::<f64, N, N>::zeros();
    for j in 0..N {
        y[(j, j)] = reciprocal[j];
        for i in j + 1..N {
            let mut s = 0.0;
            for k in j..i {
                s -= l[(i, k)] * y[(k, j)];
            }
            y[(i, j)] = s * reciprocal[i];
        }
    }
    // M⁻¹ = Yᵀ Y: entry (i, j) sums over k ≥ max(i, j), where both columns are nonzero.
    let mut inv = SMatrix::<f64, N, N>::zeros();
    for j in 0..N {
        for i in j..N {
            let mut s = 0.0;
            for k in i..N {
                s += y[(k, i)] * y[(k, j)];
            }
            inv[(i, j)] = s;
            inv[(j, i)] = s;
        }
    }
    Some(inv)
}

/// `G⁻¹` of a symmetric positive semi-definite Gram matrix and the Frobenius condition
/// `‖Ĝ‖_F ‖Ĝ⁻¹‖_F` of its unit-diagonal scaling `Ĝ = D G D`, `D = diag(1/√gᵢᵢ)` — the
/// scaling that removes any choice of units, and the best diagonal one to within `√N`
/// (van der Sluis). `G⁻¹ = D Ĝ⁻¹ D`. `None` if a diagonal entry is not positive or `Ĝ`
/// is not positive definite to working precision. Reads the lower triangle of `G` only.
#[inline(always)]
pub(crate) fn equilibrated_inverse<const N: usize>(
    g: &SMatrix<f64, N, N>,
) -> Option<(SMatrix<f64, N, N>, f64)> {
    let mut d = [0.0_f64; N];
    for (i, di) in d.iter_mut().enumerate() {
        let gii = g[(i, i)];
        if !(gii > 0.0) {
            return None;
        }
        *di = 1.0 / gii.sqrt();
    }
    let scale = |i: usize| d[i];
    // Ĝ is symmetric: its lower triangle is all the Cholesky factorisation reads.
    let mut scaled = SMatrix::<f64, N, N>::zeros();
    for j in 0..N {
        for i in j..N {
            scaled[(i, j)] = scale(i) * g[(i, j)] * scale(j);
        }
    }
    let norm = lower_frobenius_squared(&scaled);
    let mut inv = spd_inverse(&scaled)?;
    let inv_norm = lower_frobenius_squared(&inv);
    for j in 0..N {
        for i in 0..N {
            inv[(i, j)] *= scale(i) * scale(j);
        }
    }
    Some((inv, (norm * inv_norm).sqrt()))
}

/// `‖S‖_F²` of a symmetric `S` from its lower triangle, one partial sum per column (so
/// that the additions do not wait on each other).
#[inline(always)]
fn lower_frobenius_squared<const N: usize>(s: &SMatrix<f64, N, N>) -> f64 {
    let mut columns = [0.0_f64; N];
    for (j, sum) in columns.iter_mut().enumerate() {
        let v = s[(j, j)];
        *sum = v * v;
        for i in j + 1..N {
            let v = s[(i, j)];
            *sum += 2.0 * v * v;
        }
    }
    columns.iter().sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `M M⁻¹ = I` for a positive definite matrix with a spread of scales, and `None` for an
    /// indefinite one and for NaN.
    #[test]
    fn inverse_of_a_positive_definite_matrix() {
        let b = SMatrix::<f64, 6, 6>::from_fn(|i, j| ((i * 7 + j * 3) as f64 * 0.37).sin());
        let m = b * b.transpose() + SMatrix::identity() * 0.5;
        let inv = spd_inverse(&m).unwrap();
        assert!((m * inv - SMatrix::<f64, 6, 6>::identity()).norm() < 1e-12);
        assert_eq!(inv, inv.transpose());
        let mut indefinite = m;
        indefinite[(3, 3)] = -1.0;
        assert!(spd_inverse(&indefinite).is_none());
        let mut nan = m;
        nan[(2, 1)] = f64::NAN;
        nan[(1, 2)] = f64::NAN;
        assert!(spd_inverse(&nan).is_none());
    }

    /// The condition is `‖Ĝ‖_F ‖Ĝ⁻¹‖_F` of the unit-diagonal scaling, computed here with
    /// nalgebra's norms and LU inverse, and the inverse is `G⁻¹`.
    #[test]
    fn equilibrated_inverse_and_its_condition() {
        let b = SMatrix::<f64, 5, 5>::from_fn(|i, j| ((i * 5 + j * 2) as f64 * 0.61).cos());
        let g = b * b.transpose() + SMatrix::identity() * 0.1;
        let (inv, cond) = equilibrated_inverse(&g).unwrap();
        assert!((g * inv - SMatrix::<f64, 5, 5>::identity()).norm() < 1e-10);
        let d =
            SMatrix::<f64, 5, 5>::from_fn(|i, j| if i == j { 1.0 / g[(i, i)].sqrt() } else { 0.0 });
        let scaled = d * g * d;
        let expected = scaled.norm() * scaled.try_inverse().unwrap().norm();
        assert!(
            (cond - expected).abs() < 1e-9 * expected,
            "{cond} against {expected}"
        );
        let mut zero_diagonal = g;
        zero_diagonal[(4, 4)] = 0.0;
        assert!(equilibrated_inverse(&zero_diagonal).is_none());
    }
}
