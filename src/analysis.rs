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

mod classification;
mod decouple;
mod length_powers;
mod polynomial;
mod witness;

pub use classification::{
    is_self_reciprocal, manipulability, Manipulability, ManipulabilityError, ScrewSystemClass,
};
pub use decouple::{decouple_set, DecoupleSet, DecoupleSetIn};
pub use length_powers::LengthPowers;
pub use polynomial::{fit_polynomial, Polynomial};
pub(crate) use witness::in_working_length;
pub use witness::{pseudo_inverse_witness, DecoupleWitness, InconsistentEntry, WitnessError};
