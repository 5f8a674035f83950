//! The weighted right inverse (eq. 4.7) written by hand on raw nalgebra: what
//! `benches/typed_vs_raw.rs` and `benches/peers/peers.rs` compare kinestat's `J#` with.

// `!(x > 0.0)` is deliberate: it also rejects NaN, as the library does.
#![allow(clippy::neg_cmp_op_on_partial_ord, dead_code)]

use nalgebra::{Cholesky, SMatrix};

/// The same arithmetic as kinestat's fast path, on bare numbers: `W = M_x⁻¹ Aᵀ`,
/// `G = A W`, `G` scaled to unit diagonal `Ĝ = D G D`, `Ĝ⁻¹` from its `L D Lᵀ` factors by
/// forward substitution, the Frobenius condition `‖Ĝ‖ ‖Ĝ⁻¹‖` checked against 1e8,
/// `X = W D Ĝ⁻¹ D`, and one Newton–Schulz step `X + X (I − A X)` only where that
/// condition is above 1 000 (the typed call's rule); where AVX2 is enabled the products
/// `A W`, `A X` and `X E` by nalgebra's `mul_to`, as the typed call does (its `*` reads rows
/// with gather instructions there).
pub fn equilibrated_right_inverse<const M: usize, const N: usize>(
    a: &SMatrix<f64, M, N>,
    mx_inv: &SMatrix<f64, N, N>,
) -> Option<SMatrix<f64, N, M>> {
    let at = a.transpose();
    let w = mx_inv * at;
    // As the typed call: `(Aᵀ)ᵀ W` by dot products without AVX2, `A W` by `mul_to` with it.
    let g = if cfg!(target_feature = "avx2") {
        product(a, &w)
    } else {
        at.tr_mul(&w)
    };
    let mut d = [0.0; M];
    for i in 0..M {
        if !(g[(i, i)] > 0.0) {
            return None;
        }
        d[i] = 1.0 / g[(i, i)].sqrt();
    }
    let scaled = SMatrix::<f64, M, M>::from_fn(|i, j| d[i] * g[(i, j)] * d[j]);
    // Ĝ = L D Lᵀ (L unit lower), then Y = L⁻¹ and Ĝ⁻¹ = Yᵀ D⁻¹ Y.
    let mut l = SMatrix::<f64, M, M>::zeros();
    let mut c = SMatrix::<f64, M, M>::zeros();
    let mut r = [0.0; M];
    for j in 0..M {
        let mut s = scaled[(j, j)];
        for k in 0..j {
            s -= l[(j, k)] * c[(j, k)];
        }
        if !(s > 0.0) {
            return None;
        }
        r[j] = 1.0 / s;
        for i in j + 1..M {
            let mut s = scaled[(i, j)];
            for k in 0..j {
                s -= l[(i, k)] * c[(j, k)];
            }
            c[(i, j)] = s;
            l[(i, j)] = s * r[j];
        }
    }
    let mut y = SMatrix::<f64, M, M>::identity();
    for j in 0..M {
        for i in j + 1..M {
            let mut s = -l[(i, j)];
            for k in j + 1..i {
                s -= l[(i, k)] * y[(k, j)];
            }
            y[(i, j)] = s;
        }
    }
    let z = SMatrix::<f64, M, M>::from_fn(|i, j| r[i] * y[(i, j)]);
    let inv = y.tr_mul(&z);
    let cond = scaled.norm() * inv.norm();
    if !(cond <= 1e8) {
        return None;
    }
    let g_inv = SMatrix::<f64, M, M>::from_fn(|i, j| d[i] * inv[(i, j)] * d[j]);
    let mut x = SMatrix::<f64, N, M>::zeros();
    w.mul_to(&g_inv, &mut x);
    if cond <= 1000.0 {
        return Some(x);
    }
    let e = SMatrix::<f64, M, M>::identity() - product(a, &x);
    Some(x + product(&x, &e))
}

/// `A B`: `mul_to` with AVX2, the operator without (the faster of the two in each build).
#[inline(always)]
fn product<const M: usize, const K: usize, const P: usize>(
    a: &SMatrix<f64, M, K>,
    b: &SMatrix<f64, K, P>,
) -> SMatrix<f64, M, P> {
    if cfg!(target_feature = "avx2") {
        let mut out = SMatrix::<f64, M, P>::zeros();
        a.mul_to(b, &mut out);
        out
    } else {
        a * b
    }
}

/// Eq. 4.7 the short way a careful user writes it with nalgebra: `W = M_x⁻¹ Aᵀ`,
/// `G = A W`, nalgebra's Cholesky of `G`, and `X = (G⁻¹ Wᵀ)ᵀ` by its two triangular
/// solves — no equilibration, condition check or Newton step.
pub fn cholesky_right_inverse<const M: usize, const N: usize>(
    a: &SMatrix<f64, M, N>,
    mx_inv: &SMatrix<f64, N, N>,
) -> Option<SMatrix<f64, N, M>> {
    let w = mx_inv * a.transpose();
    let g = a * w;
    Some(Cholesky::new(g)?.solve(&w.transpose()).transpose())
}
