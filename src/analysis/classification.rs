//! Screw-system classes (Facts 4–8) and the manipulability measure where it is consistent.

use crate::dimension::Dimension;
use crate::matrix::Matrix;
use crate::space::Shape;
use alloc::vec::Vec;
#[cfg(not(any(feature = "std", test)))]
use num_traits::Float as _;

use super::length_powers::LengthPowers;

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
/// would mix, as the error; or an error where its terms are beyond the range of `f64`. The
/// ellipsoid forms (eigenvectors of `J Jᵀ`, ch. 5) stay compile errors.
pub fn manipulability<K: Dimension, F: crate::frame::Frame, C: Shape>(
    j: &Matrix<K, crate::screw::TwistShape<F>, C>,
) -> Result<Manipulability, ManipulabilityError> {
    let powers = if C::LEN <= 6 {
        LengthPowers::of_det_jtj(j)
    } else {
        LengthPowers::of_det_jjt(j)
    }
    .map_err(ManipulabilityError::Linalg)?;
    match powers.terms.as_slice() {
        [] => Ok(Manipulability {
            value: 0.0,
            length_power: 0,
        }),
        [(p, c)] => Ok(Manipulability {
            value: *c,
            length_power: *p,
        }),
        _ => Err(ManipulabilityError::Inconsistent(powers)),
    }
}

/// Why [`manipulability`] has no answer.
#[derive(Clone, Debug, PartialEq)]
pub enum ManipulabilityError {
    /// `det` mixes powers of length: no physical quantity (the seed's Tables 3.2–3.3).
    Inconsistent(LengthPowers),
    /// Its terms are beyond the range of `f64`, or the Jacobian is not finite.
    Linalg(crate::error::LinalgError),
}

impl core::fmt::Display for ManipulabilityError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            ManipulabilityError::Inconsistent(powers) => {
                write!(f, "det mixes powers of length ({powers}): it has no units")
            }
            ManipulabilityError::Linalg(e) => write!(f, "{e}"),
        }
    }
}

impl core::error::Error for ManipulabilityError {}
