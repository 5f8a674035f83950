//! The decomposition of the twist and wrench spaces of an arm at a configuration (ch. 6.2–6.5):
//! twists of freedom and of nonfreedom, wrenches of constraint and of nonconstraint, the
//! inaccessible twists and driving wrenches where those subspaces exist, and the radical and
//! defect of the ray-coordinate decomposition.
//!
//! The seed's point is that only some of these are subspaces. The twists of freedom
//! `V_f = Range J` (eq. 1.13) and the wrenches of constraint `W_c = Null Jᵀ` (eq. 1.19) are;
//! the twists of *nonfreedom* `V_nf = V − V_f` (Definition 3, eq. 6.48) and the wrenches of
//! *nonconstraint* `W_nc = W − W_c` (Definition 5, eq. 6.54) are not — their orthogonal
//! complements would mix metres and radians — so they are offered as membership tests only.
//! The inaccessible twists `V_i` (Definition 4) exist when every wrench of constraint can be
//! read as a twist, i.e. `W_c` has a basis of pure forces and pure couples (`W_c = W_c^z`);
//! the driving wrenches `W_d` (Definition 6) when `V_f` has a basis of pure translations and
//! pure rotations about axes through the origin (`V_f = V_f^z`). Then `V = V_f ⊕ V_i`
//! (eq. 6.53) and `W = W_d ⊕ W_c` (eq. 6.58).
//!
//! The radical `R = ΔV_f ∩ W_c` (eq. 6.68) is a subspace, and self-reciprocal (Corollary 4);
//! the defect `D` (eq. 6.69), what neither `ΔV_f` nor `W_c` reaches, is not a subspace, and it
//! is empty exactly when the radical is (`dim(ΔV_f + W_c) = 6 − dim R`, since
//! `dim V_f + dim W_c = 6`).
//!
//! ```
//! use kinestat::{catalogue, decomposition::decompose};
//! use kinestat::catalogue::Sar;
//! use kinestat::robot::JointPositions;
//! use kinestat::screw::Twist;
//! use kinestat::units::{m, rad, s};
//! // The SAR (PRP) arm in frame 3, eq. 6.47 and 6.50.
//! let sar = catalogue::sar().unwrap();
//! let q = JointPositions::<Sar>::from_si_array([0.4, 0.7, 0.3]);
//! let d = decompose(&sar.jacobian::<3>(&q).unwrap()).unwrap();
//! let a = Twist::new([0.0 * m / s, 0.0 * m / s, 1.0 * m / s], [1.0 * rad / s, 0.0 * rad / s, 0.0 * rad / s]);
//! let b = Twist::new([0.0 * m / s; 3], [-1.0 * rad / s, 0.0 * rad / s, 0.0 * rad / s]);
//! assert!(!d.is_twist_of_freedom(&a) && !d.is_twist_of_freedom(&b)); // twists of nonfreedom
//! assert!(d.is_twist_of_freedom(&(a + b)));                          // their sum is not
//! assert!(d.inaccessible_twists().is_none()); // V_nf is no subspace here (eq. 6.51)
//! // The radical: the couple about z₃, also a translation along z₃ in ray coordinates.
//! let r = d.radical();
//! assert_eq!(r.len(), 1);
//! assert!((r[0].to_si_array()[5].abs() - 1.0).abs() < 1e-12);
//! assert!(!d.defect_is_empty());
//! ```
//!
//! **Differs from the seed:** eq. 6.75 gives the SAR an empty radical in frame 3, but the
//! bases of eq. 6.47 (the same frame) put the couple about `z₃` both in `W_c` and, as the
//! ray coordinates of the translation of joint 3, in `ΔV_f`; and the radical cannot depend on
//! the frame, since `Δ G Δ = G⁻ᵀ` maps `ΔV_f` as wrenches are mapped. 6.75's `W_c` basis
//! lists the force `[0, 0, 1, 0, 0, 0]` instead, which does work on joint 3. kinestat finds
//! the radical of eq. 6.73 (frame 2) in every frame.

use crate::analysis::in_working_length;
use crate::dimension::Dimension;
use crate::error::LinalgError;
use crate::frame::Frame;
use crate::kernels::jacobi_svd;
use crate::matrix::Matrix;
use crate::screw::{Twist, TwistShape, Wrench};
use crate::space::Shape;
use alloc::vec::Vec;
#[cfg(not(any(feature = "std", test)))]
use num_traits::Float as _;

/// The decomposition of an arm's twist and wrench spaces at one configuration, in frame `F`;
/// from [`decompose`].
#[derive(Clone, Debug)]
pub struct Decomposition<F: Frame> {
    /// The balancing length unit (metres) the decisions are made in.
    ell: f64,
    freedom: Vec<Twist<F>>,
    constraint: Vec<Wrench<F>>,
    inaccessible: Option<Vec<Twist<F>>>,
    driving: Option<Vec<Wrench<F>>>,
    radical: Vec<Wrench<F>>,
}

/// Relative tolerance of the membership tests and of the rank decisions (on unit basis
/// vectors, in the balancing length unit).
const TOLERANCE: f64 = 1e-9;

impl<F: Frame> Decomposition<F> {
    /// A basis of the twists of freedom `V_f = Range J` (eq. 1.13).
    pub fn twists_of_freedom(&self) -> &[Twist<F>] {
        &self.freedom
    }

    /// A basis of the wrenches of constraint `W_c = Null Jᵀ` (eq. 1.19).
    pub fn wrenches_of_constraint(&self) -> &[Wrench<F>] {
        &self.constraint
    }

    /// Whether `v` is a twist of freedom; if not, it is a twist of nonfreedom (Definition 3).
    /// Decided by the power of `v` with each wrench of constraint (zero exactly on `V_f`,
    /// Theorem 2), relative to the sizes of both, measured in the balancing length unit: the
    /// same verdict in any unit system.
    pub fn is_twist_of_freedom(&self, v: &Twist<F>) -> bool {
        let v = self.balanced_twist(v);
        self.constraint
            .iter()
            .all(|w| negligible_power(&self.balanced_wrench(w), &v))
    }

    /// Whether `w` is a wrench of constraint; if not, it is a wrench of nonconstraint
    /// (Definition 5: it does work on some twist of freedom).
    pub fn is_wrench_of_constraint(&self, w: &Wrench<F>) -> bool {
        let w = self.balanced_wrench(w);
        self.freedom
            .iter()
            .all(|v| negligible_power(&w, &self.balanced_twist(v)))
    }

    /// A twist's numbers with lengths in the balancing unit.
    fn balanced_twist(&self, v: &Twist<F>) -> [f64; 6] {
        let x = v.to_si_array();
        let l = self.ell;
        [x[0] / l, x[1] / l, x[2] / l, x[3], x[4], x[5]]
    }

    /// A wrench's numbers with lengths in the balancing unit.
    fn balanced_wrench(&self, w: &Wrench<F>) -> [f64; 6] {
        let x = w.to_si_array();
        let l = self.ell;
        [x[0], x[1], x[2], x[3] / l, x[4] / l, x[5] / l]
    }

    /// A basis of the inaccessible twists `V_i` (Definition 4) — pure translations (m/s) and
    /// pure rotations about axes through the origin (rad/s) — if every wrench of constraint
    /// can be read as a twist (`W_c = W_c^z`), so that `V = V_f ⊕ V_i` (eq. 6.53); `None`
    /// otherwise (the twists of nonfreedom are then no subspace, eq. 6.51).
    pub fn inaccessible_twists(&self) -> Option<&[Twist<F>]> {
        self.inaccessible.as_deref()
    }

    /// A basis of the driving wrenches `W_d` (Definition 6) — pure forces (N) through the
    /// origin and couples (N·m) — if every twist of freedom can be read as a wrench
    /// (`V_f = V_f^z`), so that `W = W_d ⊕ W_c` (eq. 6.58); `None` otherwise.
    pub fn driving_wrenches(&self) -> Option<&[Wrench<F>]> {
        self.driving.as_deref()
    }

    /// A basis of the radical `R = ΔV_f ∩ W_c` (eq. 6.68): the wrenches of constraint whose
    /// screws are also twists of freedom in ray coordinates. Self-reciprocal (Corollary 4).
    pub fn radical(&self) -> &[Wrench<F>] {
        &self.radical
    }

    /// Whether the defect `D` (eq. 6.69) is empty: `ΔV_f` and `W_c` together span the screw
    /// space, which is the case exactly when the radical is empty. A nonempty defect is not a
    /// subspace (the seed's counterexample to [24, 37], eq. 6.74), so no basis is offered.
    pub fn defect_is_empty(&self) -> bool {
        self.radical.is_empty()
    }
}

/// `|w · v| ≤ τ |w| |v|` on balanced numbers: the power is zero to round-off.
fn negligible_power(w: &[f64; 6], v: &[f64; 6]) -> bool {
    let norm = |x: &[f64; 6]| x.iter().map(|a| a * a).sum::<f64>().sqrt();
    let power: f64 = w.iter().zip(v).map(|(a, b)| a * b).sum();
    power.abs() <= TOLERANCE * norm(w) * norm(v)
}

/// The decomposition of the twist and wrench spaces at the configuration of the Jacobian `j`,
/// expressed and referenced in frame `F` (see the [module docs](self)). The rank decisions are
/// made in the length unit that balances `j`'s numbers, so the answer is the same in every
/// unit system.
pub fn decompose<K: Dimension, F: Frame, C: Shape>(
    j: &Matrix<K, TwistShape<F>, C>,
) -> Result<Decomposition<F>, LinalgError> {
    j.check_finite()?;
    let (ell, balanced) = in_working_length(j);
    // Orthonormal bases of the balanced numbers: columns of unit length, so round-off is on
    // the scale of ε and the tolerance can be absolute.
    let freedom: Vec<[f64; 6]> = balanced
        .subspaces()?
        .range
        .iter()
        .map(|v| unit(v.to_si_array()))
        .collect();
    let constraint: Vec<[f64; 6]> = balanced
        .transpose()
        .subspaces()?
        .null
        .iter()
        .map(|w| unit(w.to_si_array()))
        .collect();
    // Back to SI: a twist's linear part and a wrench's moment part carry one length.
    let twist = |x: [f64; 6]| {
        Twist::<F>::from_si_array([x[0] * ell, x[1] * ell, x[2] * ell, x[3], x[4], x[5]])
    };
    let wrench = |x: [f64; 6]| {
        Wrench::<F>::from_si_array([x[0], x[1], x[2], x[3] * ell, x[4] * ell, x[5] * ell])
    };
    // W_c = W_c^z: pure couples (f = 0) and pure forces through the origin (n = 0) span it.
    let inaccessible = pure_split(&constraint, 0, 3)?.map(|(couples, forces)| {
        // A couple about n reads as a rotation about n, a force along f as a translation.
        let rotations = couples.into_iter().map(|x| part(x, 3));
        let translations = forces.into_iter().map(|x| part(x, 0));
        rotations
            .chain(translations)
            .map(Twist::<F>::from_si_array)
            .collect()
    });
    // V_f = V_f^z: pure rotations through the origin (v = 0) and translations (ω = 0).
    let driving = pure_split(&freedom, 0, 3)?.map(|(rotations, translations)| {
        let couples = rotations.into_iter().map(|x| part(x, 3));
        let forces = translations.into_iter().map(|x| part(x, 0));
        couples
            .chain(forces)
            .map(Wrench::<F>::from_si_array)
            .collect()
    });
    let radical = radical(&constraint)?;
    Ok(Decomposition {
        ell,
        freedom: freedom.into_iter().map(twist).collect(),
        constraint: constraint.into_iter().map(wrench).collect(),
        inaccessible,
        driving,
        radical: radical.into_iter().map(wrench).collect(),
    })
}

fn unit(x: [f64; 6]) -> [f64; 6] {
    let norm = x.iter().map(|v| v * v).sum::<f64>().sqrt();
    if norm > 0.0 {
        x.map(|v| v / norm)
    } else {
        x
    }
}

/// The screw `x` with only its part at `offset..offset + 3`, that part of unit length.
fn part(x: [f64; 6], offset: usize) -> [f64; 6] {
    let mut out = [0.0; 6];
    let mut norm = 0.0;
    for (k, o) in out.iter_mut().enumerate() {
        if (offset..offset + 3).contains(&k) {
            *o = x.get(k).copied().unwrap_or(0.0);
            norm += *o * *o;
        }
    }
    let norm = norm.sqrt();
    out.map(|v| if norm > 0.0 { v / norm } else { v })
}

/// Screws with a zero first part, and screws with a zero second part.
type Split = (Vec<[f64; 6]>, Vec<[f64; 6]>);

/// If the space spanned by the orthonormal `basis` has a basis of screws with a zero first
/// part (rows `first..first + 3`) and screws with a zero second part (rows `second..`), those
/// two bases; `None` if they do not span it.
fn pure_split(
    basis: &[[f64; 6]],
    first: usize,
    second: usize,
) -> Result<Option<Split>, LinalgError> {
    let zero_first = null_combinations(basis, first)?;
    let zero_second = null_combinations(basis, second)?;
    if zero_first.len() + zero_second.len() == basis.len() {
        Ok(Some((zero_first, zero_second)))
    } else {
        Ok(None)
    }
}

/// The combinations of `basis` whose rows `offset..offset + 3` vanish.
fn null_combinations(basis: &[[f64; 6]], offset: usize) -> Result<Vec<[f64; 6]>, LinalgError> {
    let k = basis.len();
    if k == 0 {
        return Ok(Vec::new());
    }
    // The 3 × k block (column-major); its right singular vectors of zero singular value
    // are the combinations sought.
    let mut block: Vec<f64> = (0..k)
        .flat_map(|c| (0..3).map(move |r| (c, r)))
        .map(|(c, r)| {
            basis
                .get(c)
                .and_then(|s| s.get(offset + r))
                .copied()
                .unwrap_or(0.0)
        })
        .collect();
    let mut v = nalgebra::DMatrix::<f64>::identity(k, k);
    let sigma = jacobi_svd(&mut block, 3, k, v.as_mut_slice())?;
    Ok(sigma
        .values()
        .iter()
        .enumerate()
        .filter(|(_, s)| **s <= TOLERANCE)
        .map(|(i, _)| combination(basis, &v.column(i).iter().copied().collect::<Vec<_>>()))
        .collect())
}

/// `Σ yᵢ basisᵢ`.
fn combination(basis: &[[f64; 6]], y: &[f64]) -> [f64; 6] {
    let mut out = [0.0; 6];
    for (b, c) in basis.iter().zip(y) {
        for (o, x) in out.iter_mut().zip(b) {
            *o += c * x;
        }
    }
    out
}

/// `R = ΔV_f ∩ W_c` from an orthonormal basis `C` of `W_c`: `W_c ∩ ΔV_f` is the set of `C y`
/// with `Δ C y` reciprocal to all of `W_c` (as `V_f` is exactly what is reciprocal to `W_c`),
/// i.e. the null space of the symmetric `Cᵀ Δ C`.
fn radical(constraint: &[[f64; 6]]) -> Result<Vec<[f64; 6]>, LinalgError> {
    let c = constraint.len();
    if c == 0 {
        return Ok(Vec::new());
    }
    // (Cᵀ Δ C)_ij = f_i · n_j + n_i · f_j.
    let klein = crate::screw::klein_si;
    let mut m: Vec<f64> = (0..c)
        .flat_map(|j| (0..c).map(move |i| (i, j)))
        .map(|(i, j)| match (constraint.get(i), constraint.get(j)) {
            (Some(a), Some(b)) => klein(a, b),
            _ => 0.0,
        })
        .collect();
    let mut v = nalgebra::DMatrix::<f64>::identity(c, c);
    let sigma = jacobi_svd(&mut m, c, c, v.as_mut_slice())?;
    Ok(sigma
        .values()
        .iter()
        .enumerate()
        .filter(|(_, s)| **s <= TOLERANCE)
        .map(|(i, _)| {
            unit(combination(
                constraint,
                &v.column(i).iter().copied().collect::<Vec<_>>(),
            ))
        })
        .collect())
}
