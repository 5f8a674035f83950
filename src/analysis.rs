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
use crate::inverse::pseudo_inverse_si;
use crate::kernels::jacobi_svd;
use crate::matrix::{Matrix, MatrixSi};
use crate::space::Shape;
use crate::typelevel::storage::{MatrixStorage, Size};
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

/// The length unit `ℓ` (in metres) in which the entries of `a` are closest to one size: the
/// least-squares slope of `ln max|a_ij|` against the length exponent, over the groups of
/// entries of equal exponent (the largest of each group, so that round-off entries do not
/// count); 1 m if all entries have one exponent. Any unit gives the same answers in exact
/// arithmetic; this one keeps floating point from losing the small rows.
fn balancing_length<K: Dimension, R: Shape, C: Shape>(a: &Matrix<K, R, C>) -> f64 {
    let mut groups: Vec<(i8, f64)> = Vec::new();
    for i in 0..R::LEN {
        for j in 0..C::LEN {
            let value = a.get_si(i, j).unwrap_or(0.0).abs();
            let e = Matrix::<K, R, C>::entry_exponents(i, j).map_or(0, |e| e[0]);
            if !(value > 0.0 && value.is_finite()) {
                continue;
            }
            match groups.iter_mut().find(|(g, _)| *g == e) {
                Some((_, largest)) => *largest = largest.max(value),
                None => groups.push((e, value)),
            }
        }
    }
    let n = groups.len() as f64;
    let points: Vec<(f64, f64)> = groups
        .iter()
        .map(|(e, v)| (f64::from(*e), v.ln()))
        .collect();
    let (me, ml) = points
        .iter()
        .fold((0.0, 0.0), |(a, b), (e, l)| (a + e / n, b + l / n));
    let (cov, var) = points.iter().fold((0.0, 0.0), |(c, v), (e, l)| {
        (c + (e - me) * (l - ml), v + (e - me) * (e - me))
    });
    if var > 0.0 {
        (cov / var).exp().clamp(1e-12, 1e12)
    } else {
        1.0
    }
}

/// The length unit to compute in: the balancing one if its numbers are much better
/// conditioned (`‖A‖_F ‖A†‖_F` four times smaller) than the SI ones, else the metre. The
/// comparison guards the case where every entry carrying a length is round-off (a revolute
/// axis through the reference point): there the fit picks 1e-17 m and would blow the
/// round-off up to the size of the true entries, and the SI numbers are the better ones.
pub(crate) fn working_length<K: Dimension, R: Shape, C: Shape>(a: &Matrix<K, R, C>) -> f64 {
    let ell = balancing_length(a);
    if ell == 1.0 {
        return 1.0;
    }
    let condition = |m: &MatrixSi<R, C>| {
        pseudo_inverse_si::<R, C>(m)
            .map_or(f64::INFINITY, |x| m.frobenius_norm() * x.frobenius_norm())
    };
    let balanced = a.numbers_in(&lengths_in(ell));
    if condition(&balanced) * 4.0 < condition(a.as_si()) {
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
    (ell, Matrix::from_si(a.numbers_in(&lengths_in(ell))))
}

/// A unit system of SI units but for the length unit `metres` (in metres).
pub(crate) fn lengths_in(metres: f64) -> UnitSystem {
    UnitSystem::si().with_length(crate::dimension::Quantity::from_si(metres))
}

fn max_abs(values: &[f64]) -> f64 {
    values.iter().fold(0.0, |a, v| a.max(v.abs()))
}

/// The set of points at which frames are decouple frames (Definition 2), as geometry in the
/// frame the Jacobian is expressed in (metres).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum DecoupleSet {
    /// Every point (planar and SCARA-type arms, square arms of full rank).
    Everywhere,
    /// A plane through `point` with unit `normal`.
    Plane {
        /// A point of the plane.
        point: [f64; 3],
        /// Its unit normal.
        normal: [f64; 3],
    },
    /// A line through `point` with unit `direction`.
    Line {
        /// A point of the line.
        point: [f64; 3],
        /// Its unit direction.
        direction: [f64; 3],
    },
    /// A single point.
    Point([f64; 3]),
    /// No point.
    Nowhere,
}

impl DecoupleSet {
    /// Whether `p` (metres, in the expressing frame) belongs to the set, within `tolerance`
    /// metres.
    pub fn contains(&self, p: [f64; 3], tolerance: f64) -> bool {
        let p = nalgebra::Vector3::from(p);
        match *self {
            DecoupleSet::Everywhere => true,
            DecoupleSet::Nowhere => false,
            DecoupleSet::Point(q) => (p - nalgebra::Vector3::from(q)).norm() <= tolerance,
            DecoupleSet::Line { point, direction } => {
                let d = p - nalgebra::Vector3::from(point);
                d.cross(&nalgebra::Vector3::from(direction)).norm() <= tolerance
            }
            DecoupleSet::Plane { point, normal } => {
                (p - nalgebra::Vector3::from(point))
                    .dot(&nalgebra::Vector3::from(normal))
                    .abs()
                    <= tolerance
            }
        }
    }

    /// A point of the set (the base origin where every point decouples), in metres; `None`
    /// if the arm decouples nowhere.
    pub fn point(&self) -> Option<[f64; 3]> {
        match *self {
            DecoupleSet::Everywhere => Some([0.0; 3]),
            DecoupleSet::Point(p)
            | DecoupleSet::Line { point: p, .. }
            | DecoupleSet::Plane { point: p, .. } => Some(p),
            DecoupleSet::Nowhere => None,
        }
    }

    /// The name of the class: `every point`, `plane`, `line`, `point`, `none`.
    pub fn class(&self) -> &'static str {
        match self {
            DecoupleSet::Everywhere => "every point",
            DecoupleSet::Plane { .. } => "plane",
            DecoupleSet::Line { .. } => "line",
            DecoupleSet::Point(_) => "point",
            DecoupleSet::Nowhere => "none",
        }
    }
}

impl DecoupleSet {
    /// A [`Display`](fmt::Display) with points in the length unit `unit` (`"mm"`, `"in"`);
    /// an error if `unit` is not a length.
    ///
    /// ```
    /// use kinestat::analysis::DecoupleSet;
    /// let set = DecoupleSet::Point([0.25, 0.0, -0.5]);
    /// assert_eq!(set.to_string(), "the point (0.2500, 0.0000, -0.5000) m");
    /// assert_eq!(
    ///     set.display_in("mm").unwrap().to_string(),
    ///     "the point (250.0000, 0.0000, -500.0000) mm"
    /// );
    /// assert!(set.display_in("s").is_err());
    /// ```
    pub fn display_in<'a>(
        &self,
        unit: &'a str,
    ) -> Result<DecoupleSetIn<'a>, crate::parse::ParseError> {
        let factor = crate::parse::factor_of::<crate::dimension::Length>(unit)?;
        Ok(DecoupleSetIn {
            set: *self,
            factor,
            unit: unit.trim(),
        })
    }
}

/// A decouple set shown with its points in a chosen length unit, from
/// [`DecoupleSet::display_in`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DecoupleSetIn<'a> {
    set: DecoupleSet,
    factor: f64,
    unit: &'a str,
}

impl fmt::Display for DecoupleSet {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        DecoupleSetIn {
            set: *self,
            factor: 1.0,
            unit: "m",
        }
        .fmt(f)
    }
}

impl fmt::Display for DecoupleSetIn<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (s, u) = (self.factor, self.unit);
        // Round-off below the printed precision is shown as 0, not −0.0000.
        let c = |x: f64| if x.abs() < 5e-5 { 0.0 } else { x };
        let v = |x: [f64; 3]| format!("({:.4}, {:.4}, {:.4})", c(x[0]), c(x[1]), c(x[2]));
        let p = |x: [f64; 3]| v(x.map(|e| e / s));
        match self.set {
            DecoupleSet::Everywhere => write!(f, "every point"),
            DecoupleSet::Nowhere => write!(f, "none"),
            DecoupleSet::Point(x) => write!(f, "the point {} {u}", p(x)),
            DecoupleSet::Line { point, direction } => {
                write!(
                    f,
                    "the line through {} {u} along {}",
                    p(point),
                    v(direction)
                )
            }
            DecoupleSet::Plane { point, normal } => {
                write!(
                    f,
                    "the plane through {} {u} with normal {}",
                    p(point),
                    v(normal)
                )
            }
        }
    }
}

/// The decouple set of a manipulator at a configuration, from its Jacobian in any frame `F`.
///
/// A frame at `t` decouples when the wrenches of constraint `W_c = Null Jᵀ` (eq. 1.19) split
/// into pure moments and pure forces through `t` (`W_c = W_c^z`, Theorems 12–13) and the
/// twists of freedom `V_f = Range J` (eq. 1.13) split into pure translations and pure
/// rotations about axes through `t` (`V_f = V_f^z`, Theorems 14–15). For each space, its
/// "free vectors" (couples, translations) do not depend on `t`, and each remaining basis
/// screw `[d; m]` (force and moment, or angular and linear velocity at the origin) can be made
/// pure at `t` by adding a free vector — the translation of eq. 6.99 — iff `t × d − m` is in
/// their span. All these conditions are *linear* in `t`, so the set is an affine subspace:
/// every point, a plane, a line, a point, or none. The answer is checked against the scaling
/// test of `J†` in the tests, at points on and off the set.
///
/// **Accuracy.** The rank and purity decisions use a relative tolerance of 1e-9 on unit
/// basis screws, in the length unit that balances `j`'s numbers (so they do not depend on the
/// caller's units). Across µm, mm, cm, m and km the class is the same and the geometry agrees
/// to 1e-9 of the arm's size, at 3 random configurations of all 21 catalogue arms
/// (`tests/accuracy.rs`).
pub fn decouple_set<K: Dimension, F: crate::frame::Frame, C: Shape>(
    j: &Matrix<K, crate::screw::TwistShape<F>, C>,
) -> Result<DecoupleSet, LinalgError> {
    j.check_finite()?;
    // In the balancing length unit the numbers, and so every rank decision below, are the
    // same whatever unit the caller's numbers are in (µm to km: tests/accuracy.rs); the
    // geometry comes back in metres.
    let (ell, balanced) = in_working_length(j);
    Ok(decouple_set_si(&balanced)?.scaled(ell))
}

impl DecoupleSet {
    /// The set with its points multiplied by `factor`.
    fn scaled(self, factor: f64) -> Self {
        let s = |p: [f64; 3]| p.map(|x| x * factor);
        match self {
            DecoupleSet::Point(p) => DecoupleSet::Point(s(p)),
            DecoupleSet::Line { point, direction } => DecoupleSet::Line {
                point: s(point),
                direction,
            },
            DecoupleSet::Plane { point, normal } => DecoupleSet::Plane {
                point: s(point),
                normal,
            },
            other => other,
        }
    }
}

/// [`decouple_set`] on numbers taken as they are.
fn decouple_set_si<K: Dimension, F: crate::frame::Frame, C: Shape>(
    j: &Matrix<K, crate::screw::TwistShape<F>, C>,
) -> Result<DecoupleSet, LinalgError> {
    use nalgebra::Vector3;
    let subspaces = j.subspaces()?;
    let freedom: Vec<[f64; 6]> = subspaces.range.iter().map(|v| v.to_si_array()).collect();
    let constraint: Vec<[f64; 6]> = j
        .transpose()
        .subspaces()?
        .null
        .iter()
        .map(|w| w.to_si_array())
        .collect();
    let mut rows: Vec<(Vector3<f64>, f64)> = Vec::new();
    // Wrenches [f; n]: direction f (rows 0–2), moment n (rows 3–5).
    purity_conditions(&constraint, 0, 3, &mut rows)?;
    // Twists [v; ω]: direction ω (rows 3–5), moment v (rows 0–2).
    purity_conditions(&freedom, 3, 0, &mut rows)?;
    let set = solve_affine(&rows)?;
    // The joint side: with a null space of mixed joint units (a redundant arm of revolute and
    // prismatic joints), J† can be inconsistent although the screw spaces decouple. That
    // condition does not depend on the frame (Null J and Range Jᵀ are the same in every
    // frame), so one scaling test of J† at a point of the set decides it for the whole set.
    let probe = match set {
        DecoupleSet::Nowhere => return Ok(set),
        DecoupleSet::Everywhere => [0.0; 3],
        DecoupleSet::Point(p)
        | DecoupleSet::Line { point: p, .. }
        | DecoupleSet::Plane { point: p, .. } => p,
    };
    let at_probe = translated(j, probe);
    match pseudo_inverse_witness(&at_probe) {
        Ok(_) => Ok(set),
        Err(WitnessError::Inconsistent(_)) => Ok(DecoupleSet::Nowhere),
        Err(WitnessError::Linalg(e)) => Err(e),
    }
}

/// `J` referenced at the point `p` (metres), axes unchanged: `[[I, [−p×]], [0, I]] J`.
fn translated<K: Dimension, F: crate::frame::Frame, C: Shape>(
    j: &Matrix<K, crate::screw::TwistShape<F>, C>,
    p: [f64; 3],
) -> Matrix<K, crate::screw::TwistShape<F>, C> {
    let mut out = *j.as_si();
    let p = nalgebra::Vector3::from(p);
    for c in 0..C::LEN {
        let v = nalgebra::Vector3::new(
            j.get_si(0, c).unwrap_or(0.0),
            j.get_si(1, c).unwrap_or(0.0),
            j.get_si(2, c).unwrap_or(0.0),
        );
        let w = nalgebra::Vector3::new(
            j.get_si(3, c).unwrap_or(0.0),
            j.get_si(4, c).unwrap_or(0.0),
            j.get_si(5, c).unwrap_or(0.0),
        );
        // Velocity at p of the twist [v; ω] given at the origin: v + ω × p.
        let vp = v + w.cross(&p);
        let slice = out.as_mut_slice();
        for (r, value) in vp.iter().enumerate() {
            if let Some(x) = slice.get_mut(c * 6 + r) {
                *x = *value;
            }
        }
    }
    Matrix::from_si(out)
}

/// Appends the linear conditions `P(t × dᵢ − mᵢ) = 0` on `t` under which every screw of the
/// space spanned by `basis` is the sum of a free vector (zero direction part) and a screw
/// through `t`; `P` removes the span of the free vectors' moment parts.
#[allow(clippy::indexing_slicing)] // Indices run over the fixed sizes of the matrices and vectors built just above.
fn purity_conditions(
    basis: &[[f64; 6]],
    direction: usize,
    moment: usize,
    rows: &mut Vec<(nalgebra::Vector3<f64>, f64)>,
) -> Result<(), LinalgError> {
    use nalgebra::{DMatrix as D, Matrix3, Vector3};
    let k = basis.len();
    if k == 0 {
        return Ok(());
    }
    let part = |offset: usize| {
        D::from_fn(3, k, |r, c| {
            basis
                .get(c)
                .and_then(|s| s.get(offset + r))
                .copied()
                .unwrap_or(0.0)
        })
    };
    let (dirs, moms) = (part(direction), part(moment));
    // Jacobi SVD of the direction parts (one physical unit each: Euclidean is consistent
    // here): columns with σ = 0 are free vectors. (nalgebra's SVD: see its issue #1172.)
    let mut w = dirs.clone();
    let mut v = D::<f64>::identity(k, k);
    let sigma = jacobi_svd(w.as_mut_slice(), 3, k, v.as_mut_slice())?;
    let tol = 1e-9 * sigma.max().max(1e-300);
    let mut free: Vec<Vector3<f64>> = Vec::new();
    let mut proper: Vec<(Vector3<f64>, Vector3<f64>)> = Vec::new();
    for (i, s) in sigma.values().iter().enumerate() {
        let c = v.column(i).into_owned();
        let (d, m) = (&dirs * &c, &moms * &c);
        let (d, m) = (
            Vector3::new(d[0], d[1], d[2]),
            Vector3::new(m[0], m[1], m[2]),
        );
        if *s > tol {
            proper.push((d, m));
        } else {
            free.push(m);
        }
    }
    // An orthonormal basis of the free vectors' moment parts (one unit: Euclidean is fine).
    let mut q: Vec<Vector3<f64>> = Vec::new();
    let scale = free.iter().map(|m| m.norm()).fold(0.0, f64::max);
    for m in free {
        let r = q.iter().fold(m, |acc, e| acc - e * e.dot(&acc));
        if r.norm() > 1e-9 * scale.max(1e-300) {
            q.push(r.normalize());
        }
    }
    let project_out = |x: Vector3<f64>| q.iter().fold(x, |acc, e| acc - e * e.dot(&acc));
    for (d, m) in &proper {
        // Scaled to |d| = 1, the conditions are in metres and their sizes comparable.
        let (d, m) = (d / d.norm(), m / d.norm());
        // t × d = −[d×] t.
        let a = -Matrix3::new(0.0, -d.z, d.y, d.z, 0.0, -d.x, -d.y, d.x, 0.0);
        let rhs = project_out(m);
        let cols = [0, 1, 2].map(|c| project_out(a.column(c).into_owned()));
        let projected = Matrix3::from_columns(&cols);
        for r in 0..3 {
            rows.push((projected.row(r).transpose(), rhs[r]));
        }
    }
    Ok(())
}

/// The solution set of the stacked conditions `aᵢ · t = bᵢ`.
#[allow(clippy::indexing_slicing)] // Indices run over the fixed sizes of the matrices and vectors built just above.
fn solve_affine(rows: &[(nalgebra::Vector3<f64>, f64)]) -> Result<DecoupleSet, LinalgError> {
    use nalgebra::{DMatrix as D, DVector, Vector3};
    if rows.is_empty() {
        return Ok(DecoupleSet::Everywhere);
    }
    let a = D::from_fn(rows.len(), 3, |r, c| {
        rows.get(r).map_or(0.0, |(row, _)| row[c])
    });
    let b = DVector::from_iterator(rows.len(), rows.iter().map(|(_, v)| *v));
    // Least squares by Jacobi: A V = W, t = Σ vⱼ (wⱼᵀ b) / σⱼ² over σⱼ > tol.
    let mut w = a.clone();
    let mut v = D::<f64>::identity(3, 3);
    let sigma = jacobi_svd(w.as_mut_slice(), rows.len(), 3, v.as_mut_slice())?;
    // The rows come from unit directions, so their singular values are on the scale of 1:
    // below 1e-9 is round-off.
    let mut t = Vector3::zeros();
    let mut free: Vec<Vector3<f64>> = Vec::new();
    for (j, s) in sigma.values().iter().enumerate() {
        let vj = Vector3::new(v[(0, j)], v[(1, j)], v[(2, j)]);
        if *s > 1e-9 {
            t += vj * (w.column(j).dot(&b) / (s * s));
        } else {
            free.push(vj);
        }
    }
    let residual = (&a * DVector::from_column_slice(t.as_slice()) - &b).norm();
    if residual > 1e-9 * (1.0 + b.norm()) {
        return Ok(DecoupleSet::Nowhere);
    }
    let point = [t.x, t.y, t.z];
    Ok(match free.len() {
        0 => DecoupleSet::Point(point),
        1 => {
            let d = free.first().copied().unwrap_or_else(Vector3::z).normalize();
            DecoupleSet::Line {
                point,
                direction: [d.x, d.y, d.z],
            }
        }
        2 => {
            let (u, w) = (
                free.first().copied().unwrap_or_else(Vector3::x),
                free.get(1).copied().unwrap_or_else(Vector3::y),
            );
            let n = u.cross(&w).normalize();
            DecoupleSet::Plane {
                point,
                normal: [n.x, n.y, n.z],
            }
        }
        _ => DecoupleSet::Everywhere,
    })
}

/// The screw-system classes of Facts 4–8 for an arm at a configuration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ScrewSystemClass {
    /// Only prismatic joints (self-reciprocal, decouples everywhere: Fact 7).
    PrismaticOnly,
    /// Planar (Fact 4): revolute axes parallel to `normal`, prismatic axes orthogonal to it
    /// (self-reciprocal, decouples everywhere: Fact 7).
    Planar {
        /// The common direction of the revolute axes (or the plane's normal).
        normal: [f64; 3],
    },
    /// Spherical (Fact 5): revolute joints only, all axes through `centre` (metres, base
    /// frame); self-reciprocal, decouples at the centre (Fact 8).
    Spherical {
        /// The common point of the axes.
        centre: [f64; 3],
    },
    /// `JᵀΔJ = 0` at this configuration without being one of the classes above (a special
    /// configuration, not the self-reciprocity of Definition 8).
    SelfReciprocalHere,
    /// Not self-reciprocal: `JᵀΔJ ≠ 0` (Definition 7).
    NotSelfReciprocal,
}

/// Whether `JᵀΔJ = 0` (Definition 7), within a relative tolerance: the reciprocal products of
/// every pair of joint screws vanish. By Theorem 16 this holds in every frame or in none.
#[allow(clippy::indexing_slicing)] // Indices run over the fixed sizes of the matrices and vectors built just above.
pub fn is_self_reciprocal<K: Dimension, F: crate::frame::Frame, C: Shape>(
    j: &Matrix<K, crate::screw::TwistShape<F>, C>,
) -> bool {
    let n = C::LEN;
    let col = |c: usize| -> [f64; 6] { core::array::from_fn(|r| j.get_si(r, c).unwrap_or(0.0)) };
    let mut largest: f64 = 0.0;
    let mut worst: f64 = 0.0;
    for a in 0..n {
        let x = col(a);
        for b in 0..n {
            let y = col(b);
            // Vᵢ ∘ Vⱼ = vᵢ·ωⱼ + ωᵢ·vⱼ; compared with |vᵢ||ωⱼ| + |ωᵢ||vⱼ|.
            let k =
                x[0] * y[3] + x[1] * y[4] + x[2] * y[5] + x[3] * y[0] + x[4] * y[1] + x[5] * y[2];
            let norm3 = |v: &[f64; 6], o: usize| {
                (v[o] * v[o] + v[o + 1] * v[o + 1] + v[o + 2] * v[o + 2]).sqrt()
            };
            let scale = norm3(&x, 0) * norm3(&y, 3) + norm3(&x, 3) * norm3(&y, 0);
            largest = largest.max(scale);
            worst = worst.max(k.abs());
        }
    }
    worst <= 1e-10 * largest.max(1e-300)
}

impl<R: crate::robot::Robot> crate::chain::SerialChain<R> {
    /// The screw-system class of the arm at `q` (Facts 4–8), from its joint axes.
    pub fn screw_system_class(
        &self,
        q: &crate::robot::JointPositions<R>,
    ) -> Result<ScrewSystemClass, crate::chain::ChainError> {
        use crate::joint::JointKind;
        use nalgebra::{Matrix3, Vector3};
        let j = self.jacobian::<0>(q)?;
        let mut revolute: Vec<(Vector3<f64>, Vector3<f64>)> = Vec::new(); // (direction, point)
        let mut prismatic: Vec<Vector3<f64>> = Vec::new();
        for (c, kind) in <R::Joints as crate::joint::JointList>::KINDS
            .iter()
            .enumerate()
        {
            let get = |r: usize| j.get_si(r, c).unwrap_or(0.0);
            let (v, w) = (
                Vector3::new(get(0), get(1), get(2)),
                Vector3::new(get(3), get(4), get(5)),
            );
            match kind {
                // v = p × z at the origin ⇒ the point of the axis nearest the origin is z × v.
                JointKind::Revolute => revolute.push((w, w.cross(&v))),
                JointKind::Prismatic => prismatic.push(v),
            }
        }
        let tol = 1e-9;
        if revolute.is_empty() {
            return Ok(ScrewSystemClass::PrismaticOnly);
        }
        let n = revolute.first().map_or(Vector3::z(), |(d, _)| *d);
        let parallel = revolute.iter().all(|(d, _)| d.cross(&n).norm() <= tol);
        let orthogonal = prismatic.iter().all(|p| p.dot(&n).abs() <= tol);
        if parallel && orthogonal {
            return Ok(ScrewSystemClass::Planar {
                normal: [n.x, n.y, n.z],
            });
        }
        if prismatic.is_empty() {
            // The point nearest all axes: Σ (I − d dᵀ) c = Σ (I − d dᵀ) p.
            let mut a = Matrix3::zeros();
            let mut b = Vector3::zeros();
            for (d, p) in &revolute {
                let proj = Matrix3::identity() - d * d.transpose();
                a += proj;
                b += proj * p;
            }
            if let Some(centre) = a.try_inverse().map(|inv| inv * b) {
                let on_all = revolute
                    .iter()
                    .all(|(d, p)| (centre - p).cross(d).norm() <= 1e-9 * (1.0 + p.norm()));
                if on_all {
                    return Ok(ScrewSystemClass::Spherical {
                        centre: [centre.x, centre.y, centre.z],
                    });
                }
            }
        }
        Ok(if is_self_reciprocal(&j) {
            ScrewSystemClass::SelfReciprocalHere
        } else {
            ScrewSystemClass::NotSelfReciprocal
        })
    }
}

/// The manipulability measure `det(JᵀJ)` (or `det(J Jᵀ)` for a redundant arm), offered only
/// where it is physically consistent — at a decouple point, or for commensurate Jacobians.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Manipulability {
    /// The value in SI (metres to the power below).
    pub value: f64,
    /// Its units: `L^length_power`.
    pub length_power: i32,
}

/// `det(JᵀJ)` for at most six joints, `det(J Jᵀ)` for more, with its units — or, where it is
/// inconsistent (its terms carry different powers of length, Tables 3.2–3.3), the powers it
/// would mix, as the error. The ellipsoid forms (eigenvectors of `J Jᵀ`, ch. 5) stay compile
/// errors.
pub fn manipulability<K: Dimension, F: crate::frame::Frame, C: Shape>(
    j: &Matrix<K, crate::screw::TwistShape<F>, C>,
) -> Result<Manipulability, LengthPowers> {
    let powers = if C::LEN <= 6 {
        LengthPowers::of_det_jtj(j)
    } else {
        LengthPowers::of_det_jjt(j)
    };
    match powers.terms.as_slice() {
        [] => Ok(Manipulability {
            value: 0.0,
            length_power: 0,
        }),
        [(p, c)] => Ok(Manipulability {
            value: *c,
            length_power: *p,
        }),
        _ => Err(powers),
    }
}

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
