//! Decouple sets (Definition 2): the points at which frames decouple, as geometry.

use crate::dimension::Dimension;
use crate::error::LinalgError;
use crate::kernels::jacobi_svd;
use crate::matrix::Matrix;
use crate::space::Shape;
use crate::typelevel::storage::MatrixStorage;
use alloc::format;
use alloc::vec::Vec;
use core::fmt;

use super::witness::{in_working_length, pseudo_inverse_witness, WitnessError};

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

/// A decouple set shown with its points in a chosen length unit, from
/// [`DecoupleSet::display_in`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DecoupleSetIn<'a> {
    pub(crate) set: DecoupleSet,
    pub(crate) factor: f64,
    pub(crate) unit: &'a str,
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
        self.map_points(|p| p.map(|x| x * factor))
    }

    /// The set with each of its points (not its directions) moved by `f`: a change of the
    /// unit of length.
    pub(crate) fn map_points(self, f: impl Fn([f64; 3]) -> [f64; 3]) -> Self {
        match self {
            DecoupleSet::Point(p) => DecoupleSet::Point(f(p)),
            DecoupleSet::Line { point, direction } => DecoupleSet::Line {
                point: f(point),
                direction,
            },
            DecoupleSet::Plane { point, normal } => DecoupleSet::Plane {
                point: f(point),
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
