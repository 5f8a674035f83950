//! Section `det-poly`: determinants as polynomials in link parameters, found by fitting the
//! numeric determinant over sampled parameter values (exact up to round-off): the redundant
//! arms at θᵢ = i rad (and dᵢ = i m for a prismatic joint) with the seed's parameter
//! identifications, and the general RRR's `Det[²JᵀJ]` of eq. A.7.

use kinestat::analysis::{fit_polynomial, LengthPowers};
use kinestat::catalogue::{self, CesarParameters, GeneralRrr, GeneralRrrParameters, Gp66Plus1};
use kinestat::chain::Jacobian;
use kinestat::frame::Frame;
use kinestat::robot::{JointPositions, Robot};
use kinestat::units::{m, rad};

use crate::report::{Report, Value};

/// The rows of one determinant, a coefficient per monomial.
fn det_poly(
    report: &mut Report,
    name: &str,
    frame: &str,
    variables: &[&str],
    degree: u32,
    det: impl Fn(&[f64]) -> Option<f64>,
) {
    match fit_polynomial(variables, degree, |x| det(x).unwrap_or(f64::NAN)) {
        Ok(p) => {
            for (e, c) in &p.terms {
                let value = Value::Number {
                    value: *c,
                    units: None,
                    length_unit: None,
                };
                report.push("det-poly", name, frame, &p.monomial(e), value);
            }
        }
        Err(e) => report.problem(name, format!("{name}: determinant polynomial: {e}")),
    }
}

/// `Det[J Jᵀ]` (redundant) or `Det[JᵀJ]` in m-based numbers.
fn det_of<J: Robot, F: Frame>(j: &Jacobian<J, F>, redundant: bool) -> Option<f64> {
    let p = if redundant {
        LengthPowers::of_det_jjt(j)
    } else {
        LengthPowers::of_det_jtj(j)
    };
    // Beyond f64 (no sampled arm is), the sample is missing and the fit fails.
    p.ok().map(|p| p.value_in(m))
}

/// The joint values `q` of robot `R`.
fn at<R: Robot>(q: &[f64]) -> JointPositions<R> {
    JointPositions::from_si_fn(|i| q.get(i).copied().unwrap_or(f64::NAN))
}

/// The rows of the section.
pub fn add(report: &mut Report) {
    let q7 = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0];
    det_poly(
        report,
        "Anthropomorphic Arm (7R)",
        "-",
        &["a3", "a5"],
        6,
        |x| {
            let j = catalogue::anthropomorphic_7r(x[0] * m, x[1] * m)
                .ok()?
                .jacobian::<0>(&at(&q7))
                .ok()?;
            det_of(&j, true)
        },
    );
    det_poly(report, "CESAR (7R)", "-", &["beta", "gamma"], 6, |x| {
        let k = CesarParameters {
            d2: x[1] * m,
            d3: x[1] * m,
            a3: x[0] * m,
            a4: x[0] * m,
            d7: 0.15 * m,
        };
        let j = catalogue::cesar(k).ok()?.jacobian::<0>(&at(&q7)).ok()?;
        det_of(&j, true)
    });
    det_poly(report, "K-1207 (7R)", "-", &["beta", "gamma"], 6, |x| {
        let j = catalogue::k1207([x[0] * m; 6], x[1] * m, x[1] * m)
            .ok()?
            .jacobian::<0>(&at(&q7))
            .ok()?;
        det_of(&j, true)
    });
    det_poly(
        report,
        "Puma-260 + 1 (7R)",
        "-",
        &["a2", "d3", "d4"],
        6,
        |x| {
            let j = catalogue::puma260_plus_1(x[0] * m, x[1] * m, x[2] * m)
                .ok()?
                .jacobian::<0>(&at(&q7))
                .ok()?;
            det_of(&j, true)
        },
    );
    det_poly(report, "GP66 +1 (2R-P-4R)", "-", &["a2", "d5"], 6, |x| {
        let chain = catalogue::gp66_plus_1(x[0] * m, x[1] * m).ok()?;
        det_of(&chain.jacobian::<0>(&at::<Gp66Plus1>(&q7)).ok()?, true)
    });
    // Eq. A.49 in the seed's own variables: a₂ = d₅ = β, and the prismatic joint's d₃ (θ₃ = 3
    // in the seed's list) left as a variable.
    det_poly(
        report,
        "GP66 +1 (2R-P-4R), eq. A.49",
        "-",
        &["beta", "d3"],
        6,
        |x| {
            let chain = catalogue::gp66_plus_1(x[0] * m, x[0] * m).ok()?;
            let mut q = q7;
            q[2] = x[1];
            det_of(&chain.jacobian::<0>(&at::<Gp66Plus1>(&q)).ok()?, true)
        },
    );
    // Eq. A.7: α₁ = π/3, α₂ = π/4, θ₂ = π/5 (the print repeats α₁), in a₁, a₂, d₂.
    det_poly(report, "General RRR", "2", &["a1", "a2", "d2"], 4, |x| {
        let k = GeneralRrrParameters {
            d: [0.0 * m, x[2] * m, 0.0 * m],
            a: [x[0] * m, x[1] * m, 0.0 * m],
            alpha: [
                core::f64::consts::FRAC_PI_3 * rad,
                core::f64::consts::FRAC_PI_4 * rad,
                0.0 * rad,
            ],
        };
        let q =
            JointPositions::<GeneralRrr>::from_si_array([0.0, core::f64::consts::PI / 5.0, 0.0]);
        det_of(
            &catalogue::general_rrr(k).ok()?.jacobian::<2>(&q).ok()?,
            false,
        )
    });
}
