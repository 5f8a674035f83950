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

#[cfg(feature = "alloc")]
use alloc::vec::Vec;
use nalgebra::SMatrix;
#[cfg(not(any(feature = "std", test)))]
use num_traits::Float as _;

use crate::error::LinalgError;

/// `M⁻¹` of a symmetric positive definite `M` by its factorisation `M = L D Lᵀ` (`L` unit
/// lower triangular, `D` diagonal — Cholesky's `L D^½` without the square roots):
/// `M⁻¹ = L⁻ᵀ D⁻¹ L⁻¹`, with `L⁻¹` by forward substitution, symmetric by construction.
/// `None` if a pivot `dⱼ` is not positive (not positive definite to working precision, or
/// NaN). Reads the lower triangle of `M` only.
///
/// `L D Lᵀ` rather than `L Lᵀ` for speed: the factorisation is a chain, each column waiting
/// for the pivot of the one before, and Cholesky's chain holds a square root and a division
/// per column where this one holds the division only. The pivots are the same numbers
/// (`dⱼ` is Cholesky's `Lⱼⱼ²`), so the definiteness test is too.
#[inline(always)]
pub(crate) fn spd_inverse<const N: usize>(m: &SMatrix<f64, N, N>) -> Option<SMatrix<f64, N, N>> {
    // Column by column: c = L D (entry (i, j) is lᵢⱼ dⱼ) and L, with the reciprocals of D.
    let mut l = SMatrix::<f64, N, N>::zeros();
    let mut c = SMatrix::<f64, N, N>::zeros();
    let mut reciprocal = [0.0_f64; N];
    for j in 0..N {
        let mut d = m[(j, j)];
        for k in 0..j {
            d -= l[(j, k)] * c[(j, k)];
        }
        if !(d > 0.0) {
            return None;
        }
        let r = 1.0 / d;
        reciprocal[j] = r;
        for i in j + 1..N {
            let mut s = m[(i, j)];
            for k in 0..j {
                s -= l[(i, k)] * c[(j, k)];
            }
            c[(i, j)] = s;
            l[(i, j)] = s * r;
        }
    }
    // Y = L⁻¹ (unit lower), column by column: L y_j = e_j; and Z = D⁻¹ Y.
    let mut y = SMatrix::<f64, N, N>::zeros();
    let mut z = SMatrix::<f64, N, N>::zeros();
    for j in 0..N {
        y[(j, j)] = 1.0;
        z[(j, j)] = reciprocal[j];
        for i in j + 1..N {
            let mut s = -l[(i, j)];
            for k in j + 1..i {
                s -= l[(i, k)] * y[(k, j)];
            }
            y[(i, j)] = s;
            z[(i, j)] = s * reciprocal[i];
        }
    }
    // M⁻¹ = Yᵀ Z: entry (i, j) sums over k ≥ max(i, j), where both columns are nonzero.
    let mut inv = SMatrix::<f64, N, N>::zeros();
    for j in 0..N {
        for i in j..N {
            let mut s = 0.0;
            for k in i..N {
                s += y[(k, i)] * z[(k, j)];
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

/// The largest `|x|` of `values`, NaN ignored (as [`f64::max`] does), 0 for none.
///
/// Four running maxima rather than one: a single fold is a chain of dependent `max`es, one
/// per entry, and with AVX2 each link costs a compare and a blend — 42 links were a fifth of
/// a 6 × 7 `J#`'s time in a `target-cpu=x86-64-v3` build.
#[inline(always)]
pub(crate) fn largest_magnitude(values: &[f64]) -> f64 {
    let mut lanes = [0.0_f64; 4];
    let chunks = values.chunks_exact(4);
    let rest = chunks.remainder();
    for chunk in chunks {
        for (lane, x) in lanes.iter_mut().zip(chunk) {
            *lane = lane.max(x.abs());
        }
    }
    for (lane, x) in lanes.iter_mut().zip(rest) {
        *lane = lane.max(x.abs());
    }
    lanes[0].max(lanes[1]).max(lanes[2].max(lanes[3]))
}

/// Whether every value is finite, branch-free: `x · 0` is 0 for a finite `x` and NaN for an
/// infinite or NaN one, summed on four independent lanes (as [`largest_magnitude`]) so that
/// the additions do not wait on each other (one dependent chain over a 7 × 7 `M(q)` cost the
/// CRBA 6 %).
#[inline(always)]
pub(crate) fn all_finite(values: &[f64]) -> bool {
    let mut lanes = [0.0_f64; 4];
    let chunks = values.chunks_exact(4);
    let rest = chunks.remainder();
    for chunk in chunks {
        for (lane, x) in lanes.iter_mut().zip(chunk) {
            *lane += x * 0.0;
        }
    }
    for (lane, x) in lanes.iter_mut().zip(rest) {
        *lane += x * 0.0;
    }
    (lanes[0] + lanes[1]) + (lanes[2] + lanes[3]) == 0.0
}

/// Convergence tolerance handed to nalgebra's symmetric eigen-decomposition (its default).
#[cfg(feature = "alloc")]
pub(crate) const EIGEN_EPSILON: f64 = 5.0 * f64::EPSILON;

/// The first non-finite entry of a column-major matrix with `rows` rows, as an error.
pub(crate) fn check_finite_si(a: &[f64], rows: usize) -> Result<(), LinalgError> {
    match a.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(k) => Err(LinalgError::NotFinite {
            row: k % rows.max(1),
            column: k / rows.max(1),
            value: a.get(k).copied().unwrap_or(f64::NAN),
        }),
    }
}

/// `√Σ xᵢ²`, right wherever the norm itself is an `f64`: the plain sum first, and where it
/// leaves the normal range, again on the values scaled by a power of two (exact).
#[inline(always)]
pub(crate) fn euclidean_norm(values: &[f64]) -> f64 {
    let sum: f64 = values.iter().map(|x| x * x).sum();
    if sum.is_finite() && sum >= f64::MIN_POSITIVE {
        return sum.sqrt();
    }
    let p = normalising_exponent(values);
    let scaled: f64 = values
        .iter()
        .map(|x| {
            let y = times_power_of_two(*x, p);
            y * y
        })
        .sum();
    times_power_of_two(scaled.sqrt(), -p)
}

/// An answer scaled back from near 1 must be in range: every entry finite, and the largest
/// (if any is nonzero) a normal number — below that its digits are gone, or it reads 0.
pub(crate) fn check_in_range(values: &[f64], algorithm: &'static str) -> Result<(), LinalgError> {
    let largest = largest_magnitude(values);
    if all_finite(values) && (largest == 0.0 || largest >= f64::MIN_POSITIVE) {
        Ok(())
    } else {
        Err(LinalgError::Overflow { algorithm })
    }
}

/// Singular values of a matrix with at most 16 columns, unsorted.
pub(crate) struct SingularValues {
    values: [f64; 16],
    len: usize,
}

impl SingularValues {
    pub(crate) fn values(&self) -> &[f64] {
        self.values.get(..self.len).unwrap_or(&[])
    }
    pub(crate) fn max(&self) -> f64 {
        self.values().iter().copied().fold(0.0, f64::max)
    }
    #[cfg(feature = "alloc")]
    /// The indices of the values, largest first. Sorted here, in code that is not generic, so
    /// that the sort is compiled once rather than once per matrix type that asks for it.
    pub(crate) fn descending(&self) -> Vec<usize> {
        let values = self.values();
        let mut order: Vec<usize> = (0..values.len()).collect();
        order.sort_by(|&a, &b| values[b].total_cmp(&values[a]));
        order
    }
}

/// A product of many factors kept as `m · 2ᵉ` (`m` in `[1, 2)` up to sign, or 0), so that no
/// partial product leaves the range of `f64`: determinants and the manipulability `Π σᵢ²`
/// whose factors are each an `f64` but whose product need not be. (`pub` in this private
/// module because the sealed storage trait returns it; no user can name it.)
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScaledProduct {
    mantissa: f64,
    exponent: i64,
}

impl ScaledProduct {
    /// The empty product.
    pub(crate) const ONE: ScaledProduct = ScaledProduct {
        mantissa: 1.0,
        exponent: 0,
    };

    /// `self · x`; a factor that is not finite makes the product NaN.
    #[inline]
    pub(crate) fn times(self, x: f64) -> ScaledProduct {
        if !x.is_finite() {
            return ScaledProduct {
                mantissa: f64::NAN,
                exponent: 0,
            };
        }
        let (m, e) = split(x);
        let (m, f) = split(self.mantissa * m);
        ScaledProduct {
            mantissa: m,
            exponent: self.exponent + e + f,
        }
    }

    /// `-self`.
    #[inline]
    pub(crate) fn negated(self) -> ScaledProduct {
        ScaledProduct {
            mantissa: -self.mantissa,
            ..self
        }
    }

    /// The product as an `f64`, `None` where it is beyond the normal numbers (an exact zero
    /// factor gives `Some(0)`; NaN for a NaN factor).
    #[inline]
    pub(crate) fn value(self) -> Option<f64> {
        if self.mantissa == 0.0 || self.mantissa.is_nan() {
            return Some(self.mantissa);
        }
        (-1022..=1023)
            .contains(&self.exponent)
            .then(|| times_power_of_two(self.mantissa, self.exponent as i32))
    }

    /// `ln |product|`: a number whatever the exponent, −∞ for a zero factor.
    #[inline]
    pub(crate) fn ln_abs(self) -> f64 {
        self.mantissa.abs().ln() + self.exponent as f64 * core::f64::consts::LN_2
    }

    /// Whether the product is negative.
    #[inline]
    pub(crate) fn is_negative(self) -> bool {
        self.mantissa < 0.0
    }
}

/// `x = m · 2ᵉ` with `|m|` in `[1, 2)` for a finite nonzero `x` (subnormals included); `(x, 0)`
/// for zero. Exact: only the exponent bits move.
#[inline]
fn split(x: f64) -> (f64, i64) {
    if x == 0.0 || !x.is_finite() {
        return (x, 0);
    }
    // A subnormal number is first brought into the normal range, exactly.
    let (x, bias) = if x.abs() < f64::MIN_POSITIVE {
        (x * 2f64.powi(54), -54)
    } else {
        (x, 0)
    };
    let bits = x.to_bits();
    let exponent = ((bits >> 52) & 0x7ff) as i64 - 1023;
    let mantissa = f64::from_bits((bits & !(0x7ff_u64 << 52)) | (1023_u64 << 52));
    (mantissa, exponent + bias)
}

/// `x · 2ⁿ`, in two steps so that `2ⁿ` itself need not fit an `f64` (|n| up to about 2 000):
/// exact unless the result leaves the normal range.
#[inline(always)]
pub(crate) fn times_power_of_two(x: f64, n: i32) -> f64 {
    let half = n / 2;
    x * 2.0_f64.powi(half) * 2.0_f64.powi(n - half)
}

/// The `e` for which `2ᵉ max|xᵢ|` lies in `[1, 2)` (0 for all zeros): the exact rescaling
/// that brings a matrix to numbers near 1, where no product or sum of squares of its entries
/// leaves the range of `f64`, for the kernels whose answer scales with their input.
#[inline]
pub(crate) fn normalising_exponent(values: &[f64]) -> i32 {
    let largest = largest_magnitude(values);
    if largest > 0.0 && largest.is_finite() {
        -(split(largest).1 as i32)
    } else {
        0
    }
}

/// Every value times `2ⁿ` in place ([`times_power_of_two`]): the exact rescaling the kernels
/// use to bring a matrix near 1 and back.
#[inline(always)]
pub(crate) fn scale_by_power_of_two(values: &mut [f64], n: i32) {
    if n != 0 {
        for x in values {
            *x = times_power_of_two(*x, n);
        }
    }
}

/// One-sided Jacobi SVD (Hestenes): rotates the `n` columns of the column-major `m × n`
/// matrix `w` until they are mutually orthogonal, accumulating the rotations in the `n × n`
/// matrix `v` (which must start as the identity), so that `B V = W` and `σⱼ = |wⱼ|`.
///
/// Written here because nalgebra 0.35's SVD can return wrong singular values when singular
/// vectors are requested (nalgebra issue #1172, reproduced on rank-deficient 3×4 matrices
/// in this crate's property tests). Jacobi is accurate to high relative precision and, on
/// matrices of at most 16 columns, converges in a handful of sweeps without allocating.
#[allow(clippy::indexing_slicing)] // Column indices run over 0..cols of the slice of cols × rows values built here.
pub(crate) fn jacobi_svd(
    w: &mut [f64],
    m: usize,
    n: usize,
    v: &mut [f64],
) -> Result<SingularValues, LinalgError> {
    const SWEEPS: usize = 60;
    let tolerance = f64::EPSILON * m.max(1) as f64;
    let col = |j: usize| j * m..(j + 1) * m;
    // The sweeps square entries (column norms and their products), which leave the range of
    // f64 for entries beyond about 1e±77 although the SVD is scale-invariant: they run on
    // 2ᵉ W with the largest entry in [1, 2) — exact, a power of two — and W and the σⱼ are
    // scaled back.
    let e = normalising_exponent(w);
    scale_by_power_of_two(w, e);
    // Columns this small are round-off of a zero singular value: rotating them against the
    // others only shuffles noise and would never converge.
    let total: f64 = w.iter().map(|x| x * x).sum();
    let negligible = f64::EPSILON * f64::EPSILON * total * (m.max(n) as f64);
    for _ in 0..SWEEPS {
        let mut rotated = false;
        for p in 0..n {
            for q in p + 1..n {
                let (mut alpha, mut beta, mut gamma) = (0.0, 0.0, 0.0);
                for (a, b) in w[col(p)].iter().zip(&w[col(q)]) {
                    alpha += a * a;
                    beta += b * b;
                    gamma += a * b;
                }
                if alpha <= negligible || beta <= negligible {
                    continue;
                }
                // Columns orthogonal to working precision (relative to their lengths).
                if !(gamma.abs() > tolerance * (alpha * beta).sqrt()) {
                    continue;
                }
                let zeta = (beta - alpha) / (2.0 * gamma);
                let t = zeta.signum() / (zeta.abs() + (1.0 + zeta * zeta).sqrt());
                let c = 1.0 / (1.0 + t * t).sqrt();
                let s = c * t;
                if s == 0.0 {
                    continue; // the rotation underflows to the identity
                }
                rotated = true;
                rotate(w, m, p, q, c, s);
                rotate(v, n, p, q, c, s);
            }
        }
        if !rotated {
            let mut values = [0.0; 16];
            for (j, out) in values.iter_mut().enumerate().take(n) {
                let scaled = w[col(j)].iter().map(|x| x * x).sum::<f64>().sqrt();
                *out = times_power_of_two(scaled, -e);
            }
            scale_by_power_of_two(w, -e);
            // σ ≤ √(mn) max|aᵢⱼ|: beyond f64 only for entries within √(mn) of its largest.
            if values.iter().any(|s| !s.is_finite()) {
                return Err(LinalgError::Overflow {
                    algorithm: "singular value decomposition",
                });
            }
            return Ok(SingularValues {
                values,
                len: n.min(16),
            });
        }
    }
    Err(LinalgError::NoConvergence {
        algorithm: "Jacobi SVD",
    })
}

/// Columns `p`, `q` of a column-major matrix with `rows` rows: `(a, b) ← (c a − s b, s a + c b)`.
#[allow(clippy::indexing_slicing)] // Column indices run over 0..cols of the slice of cols × rows values built here.
fn rotate(a: &mut [f64], rows: usize, p: usize, q: usize, c: f64, s: f64) {
    for i in 0..rows {
        let (x, y) = (a[p * rows + i], a[q * rows + i]);
        a[p * rows + i] = c * x - s * y;
        a[q * rows + i] = s * x + c * y;
    }
}

/// Uhlmann's unit-consistent scaling: positive `d`, `e` such that the product of the nonzero
/// magnitudes of every row and column of `diag(d) A diag(e)` is 1 (computed in logarithms
/// by alternating exact row and column updates, which converge for any pattern of zeros).
/// Rows or columns that are entirely zero keep the factor 1.
///
/// Entries that are round-off rather than values (a `1e-16` where the kinematics has an exact
/// zero) would dominate the logarithmic means and distort the scaling by orders of magnitude,
/// so they are left out: `a_ij` counts as zero when some 2×2 minor through it is dominated
/// by its other diagonal, `|a_ij a_kl| ≤ 64 ε |a_il a_kj|`. Both products have the same units
/// in a consistent matrix, so this test does not depend on the units; which entry of that
/// diagonal is the round-off is read off a balanced matrix that moves with the units (see
/// `Entries::new`), so that choice does not depend on them either.
///
/// `a` is column-major with `m` rows and `n` columns; the factors are written into `d`
/// (length `m`) and `e` (length `n`).
pub(crate) fn balance(
    a: &[f64],
    m: usize,
    n: usize,
    d: &mut [f64],
    e: &mut [f64],
) -> Result<(), LinalgError> {
    let entries = Entries::new(a, m, n)?;
    // The kept entries refine the first balance: where they fall into groups that share no
    // row or column, each group keeps the factor that balance gave it, which moves with a
    // change of units as a start of 1 would not.
    for (x, r) in d.iter_mut().zip(entries.row) {
        *x = r;
    }
    for (x, c) in e.iter_mut().zip(entries.column) {
        *x = c;
    }
    let get = |i: usize, j: usize| {
        if i < m {
            a.get(j * m + i).copied()
        } else {
            None
        }
    };
    balance_logarithms(get, m, n, |i, j| entries.significant(i, j), d, e)?;
    for x in d.iter_mut().chain(e.iter_mut()) {
        *x = x.exp();
    }
    Ok(())
}

/// The largest matrix [`balance`] takes (rows and columns).
const MOST: usize = 32;

/// A matrix's entries as logarithms, balanced in their largest entries, for the round-off test
/// of [`balance`].
struct Entries {
    logs: [f64; MOST * MOST],
    row: [f64; MOST],
    column: [f64; MOST],
    m: usize,
    n: usize,
}

impl Entries {
    fn new(a: &[f64], m: usize, n: usize) -> Result<Entries, LinalgError> {
        if m > MOST || n > MOST {
            return Err(LinalgError::InvalidParameter {
                parameter: "matrix size for the unit-consistent scaling (at most 32)",
                value: m.max(n) as f64,
            });
        }
        // The test compares products of two entries, which underflow for a matrix whose
        // entries span more than 1e±154 (lengths of 1e165 m beside unit rotations); so it
        // compares sums of logarithms.
        let mut logs = [f64::NEG_INFINITY; MOST * MOST];
        for j in 0..n {
            for i in 0..m {
                let x = a.get(j * m + i).map_or(0.0, |v| v.abs());
                if let Some(l) = logs.get_mut(j * MOST + i) {
                    *l = if x > 0.0 { x.ln() } else { f64::NEG_INFINITY };
                }
            }
        }
        let mut entries = Entries {
            logs,
            row: [0.0; MOST],
            column: [0.0; MOST],
            m,
            n,
        };
        // Ruiz's equilibration (every row's and column's largest entry brought to 1, in
        // logarithms), which round-off does not move. Its fixed point is not unique where the
        // zeros (or a wide spread) leave freedom, and the one it reaches depends on its start,
        // so it starts from a balance that a change of units moves with the matrix: the
        // product balance of every nonzero entry (unique in the balanced matrix). From 0 (the
        // SI numbers) the round-off test kept an entry in one set of units and dropped it in
        // another, and the inverse then broke `(D A E)⁻ᵁ = E⁻¹ A⁻ᵁ D⁻¹`.
        let get = |i: usize, j: usize| (i < m).then(|| a.get(j * m + i).copied()).flatten();
        let (r, c) = (entries.row.get_mut(..m), entries.column.get_mut(..n));
        if let (Some(r), Some(c)) = (r, c) {
            balance_logarithms(get, m, n, |_, _| true, r, c)?;
        }
        for _ in 0..RUIZ_SWEEPS {
            for i in 0..m {
                let top = (0..n).fold(f64::NEG_INFINITY, |t, j| {
                    t.max(entries.ln(i, j) + entries.column.get(j).copied().unwrap_or(0.0))
                });
                if let Some(r) = entries.row.get_mut(i).filter(|_| top > f64::NEG_INFINITY) {
                    // ρᵢ ← ρᵢ − ½ max_j (L_ij + ρᵢ + γⱼ); `top` is the max without ρᵢ.
                    *r = 0.5 * (*r - top);
                }
            }
            for j in 0..n {
                let top = (0..m).fold(f64::NEG_INFINITY, |t, i| {
                    t.max(entries.ln(i, j) + entries.row.get(i).copied().unwrap_or(0.0))
                });
                if let Some(c) = entries
                    .column
                    .get_mut(j)
                    .filter(|_| top > f64::NEG_INFINITY)
                {
                    *c = 0.5 * (*c - top);
                }
            }
        }
        Ok(entries)
    }

    fn ln(&self, i: usize, j: usize) -> f64 {
        self.logs
            .get(j * MOST + i)
            .copied()
            .unwrap_or(f64::NEG_INFINITY)
    }

    /// `ln |b_ij|` of the balanced matrix.
    fn balanced(&self, i: usize, j: usize) -> f64 {
        self.ln(i, j)
            + self.row.get(i).copied().unwrap_or(0.0)
            + self.column.get(j).copied().unwrap_or(0.0)
    }

    /// Whether `a_ij` is a value: not an entry of the diagonal of a 2 × 2 minor whose product
    /// is round-off against the other diagonal's, `|a_ij a_kl| ≤ 64 ε |a_il a_kj|`, that is
    /// itself below the geometric mean of that bound in the balanced matrix,
    /// `|b_ij|² ≤ 64 ε |b_il b_kj|` — at least one of the two is, and a true entry beside a
    /// round-off one is not. (Both entries of the diagonal were dropped once, and an exact
    /// zero at one scale that rounding made 1e-17 at another dropped true entries with it.)
    fn significant(&self, i: usize, j: usize) -> bool {
        let threshold = (64.0 * f64::EPSILON).ln();
        let x = self.ln(i, j);
        x > f64::NEG_INFINITY
            && !(0..self.m).any(|k| {
                k != i
                    && (0..self.n).any(|l| {
                        let y = self.ln(k, l);
                        l != j
                            && y > f64::NEG_INFINITY
                            && x + y <= threshold + self.ln(i, l) + self.ln(k, j)
                            && 2.0 * self.balanced(i, j)
                                <= threshold + self.balanced(i, l) + self.balanced(k, j)
                    })
            })
    }
}

/// Sweeps of Ruiz's equilibration in [`balance`]: each halves the distance to its fixed point,
/// so 64 bring any start within 2⁻⁶⁴ of the 1e±300 a matrix can span.
const RUIZ_SWEEPS: usize = 64;

/// The product balance of the entries `keep` selects, by alternating exact row and column
/// updates; `u`, `v` hold the logarithms of the factors, at the start and at the end.
fn balance_logarithms(
    get: impl Fn(usize, usize) -> Option<f64>,
    m: usize,
    n: usize,
    keep: impl Fn(usize, usize) -> bool,
    u: &mut [f64],
    v: &mut [f64],
) -> Result<(), LinalgError> {
    let log = |i: usize, j: usize| -> Option<f64> {
        let v = get(i, j)?.abs();
        (v > 0.0 && keep(i, j)).then(|| v.ln())
    };
    const SWEEPS: usize = 500;
    // The updates are means of logarithms, which round at their own size: for a matrix of
    // 1e-295 (logarithms near -680) a change below 1e-13 is below one ulp.
    let size = (0..m)
        .flat_map(|i| (0..n).filter_map(move |j| log(i, j)))
        .fold(1.0f64, |s, l| s.max(l.abs()));
    let tolerance = 1e-13 * size;
    for _ in 0..SWEEPS {
        let mut change: f64 = 0.0;
        for i in 0..m {
            let (mut sum, mut count) = (0.0, 0usize);
            for j in 0..n {
                if let Some(l) = log(i, j) {
                    sum += l + v.get(j).copied().unwrap_or(0.0);
                    count += 1;
                }
            }
            if count > 0 {
                let new = -sum / count as f64;
                if let Some(ui) = u.get_mut(i) {
                    change = change.max((new - *ui).abs());
                    *ui = new;
                }
            }
        }
        for j in 0..n {
            let (mut sum, mut count) = (0.0, 0usize);
            for i in 0..m {
                if let Some(l) = log(i, j) {
                    sum += l + u.get(i).copied().unwrap_or(0.0);
                    count += 1;
                }
            }
            if count > 0 {
                let new = -sum / count as f64;
                if let Some(vj) = v.get_mut(j) {
                    change = change.max((new - *vj).abs());
                    *vj = new;
                }
            }
        }
        if change < tolerance {
            return Ok(());
        }
    }
    Err(LinalgError::NoConvergence {
        algorithm: "unit-consistent scaling",
    })
}

/// Index of the first pivot at which an unpivoted Cholesky factorisation fails; `l` is
/// scratch space of `n × n` values.
#[allow(clippy::indexing_slicing)] // Indices run over 0..n of an n × n column-major slice, checked by the callers.
pub(crate) fn first_bad_pivot(a: &[f64], l: &mut [f64], n: usize) -> usize {
    for j in 0..n {
        let mut d = a[j * n + j];
        for k in 0..j {
            d -= l[k * n + j] * l[k * n + j];
        }
        if !(d > 0.0) {
            return j;
        }
        let d = d.sqrt();
        l[j * n + j] = d;
        for i in j + 1..n {
            let mut s = a[j * n + i];
            for k in 0..j {
                s -= l[k * n + i] * l[k * n + j];
            }
            l[j * n + i] = s / d;
        }
    }
    n
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::vec::Vec;

    /// The largest magnitude wherever it sits (in the four lanes or the remainder), NaN
    /// ignored as `f64::max` ignores it, and 0 for no values.
    #[test]
    fn scaled_products_hold_what_a_plain_product_cannot() {
        // 1e200 · 1e200 · 1e-300 = 1e100, through a partial product of 1e400.
        let p = ScaledProduct::ONE.times(1e200).times(1e200).times(1e-300);
        let v = p.value().unwrap();
        assert!((v / 1e100 - 1.0).abs() < 1e-14, "{v}");
        // Beyond f64 either way: no value, but the logarithm.
        let big = ScaledProduct::ONE.times(1e200).times(1e200);
        assert_eq!(big.value(), None);
        assert!((big.ln_abs() - 400.0 * core::f64::consts::LN_10).abs() < 1e-10);
        let small = ScaledProduct::ONE.times(1e-200).times(-1e-200);
        assert_eq!(small.value(), None);
        assert!(small.is_negative());
        assert!((small.ln_abs() + 400.0 * core::f64::consts::LN_10).abs() < 1e-10);
        // Subnormal factors, exact zeros, negation, NaN.
        let p = ScaledProduct::ONE.times(5e-324).times(1e300);
        assert!((p.value().unwrap() / 4.94e-24 - 1.0).abs() < 1e-2);
        assert_eq!(
            ScaledProduct::ONE.times(0.0).times(1e300).value(),
            Some(0.0)
        );
        assert_eq!(ScaledProduct::ONE.times(3.0).negated().value(), Some(-3.0));
        assert!(ScaledProduct::ONE
            .times(f64::INFINITY)
            .value()
            .unwrap()
            .is_nan());
        assert_eq!(split(1.0), (1.0, 0));
        assert_eq!(split(-6.0), (-1.5, 2));
        assert_eq!(split(f64::MAX).1, 1023);
        assert_eq!(split(f64::MIN_POSITIVE), (1.0, -1022));
    }

    #[test]
    fn largest_magnitude_in_every_position() {
        assert_eq!(largest_magnitude(&[]), 0.0);
        for n in 1..12 {
            for at in 0..n {
                let mut v: Vec<f64> = (0..n).map(|k| 0.5 - 0.01 * k as f64).collect();
                v[at] = -3.0;
                assert_eq!(largest_magnitude(&v), 3.0, "n = {n}, at {at}");
                v[(at + 1) % n] = f64::NAN;
                if n > 1 {
                    assert_eq!(largest_magnitude(&v), 3.0, "n = {n}, at {at}, with a NaN");
                }
            }
        }
    }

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
