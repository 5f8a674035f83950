//! Tables 3.2 and 3.3: the naive units of `det(JᵀJ)` and `det(J Jᵀ)` for the seed's
//! manipulators, frame by frame, at several generic configurations — computed by
//! `LengthPowers` from the numeric Jacobians.

use kinestat::analysis::LengthPowers;
use kinestat::catalogue;
use kinestat::chain::SerialChain;
use kinestat::frame::TwistTransform;
use kinestat::robot::JointPositions;
use kinestat::robot::Link;
use kinestat::robot::Robot;
use kinestat::typelevel::VectorStorage;
use kinestat::units::m;
use nalgebra::{Rotation3, Vector3};

kinestat::frame!(General);

const CONFIGS: [[f64; 7]; 3] = [
    [0.37, -0.81, 1.23, 0.52, -0.44, 0.9, 0.3],
    [1.1, 0.6, -0.35, 1.9, 0.75, -1.2, 0.4],
    [-0.5, 1.7, 0.25, -0.9, 1.3, 0.2, -0.6],
];

/// The units of det(ⁱJᵀ ⁱJ) (or det(J Jᵀ)) for every link frame `i` and for a frame in
/// general position, as strings.
fn units<J: Robot>(chain: &SerialChain<J>, q: &[f64], redundant: bool) -> (Vec<String>, String) {
    let q = JointPositions::<J>::from_si(VectorStorage::from_slice(q));
    let per_frame = (0..=chain.joints())
        .map(|i| det_units(&chain.link_jacobian(i, &q).unwrap(), redundant))
        .collect();
    // A frame translated from the base and turned: "general" in the tables.
    let g = TwistTransform::<Link<J, 0>, General>::new(
        Rotation3::from_euler_angles(0.3, -0.2, 0.5),
        Vector3::new(0.31, -0.47, 0.23),
    );
    let general = det_units(
        &chain.jacobian::<0>(&q).unwrap().expressed_in(&g),
        redundant,
    );
    (per_frame, general)
}

fn det_units<J: Robot, F: kinestat::frame::Frame>(
    j: &kinestat::chain::Jacobian<J, F>,
    redundant: bool,
) -> String {
    let powers = if redundant {
        LengthPowers::of_det_jjt(j).unwrap()
    } else {
        LengthPowers::of_det_jtj(j).unwrap()
    };
    powers.to_string()
}

fn check<J: Robot>(
    name: &str,
    chain: &SerialChain<J>,
    frames: &[(&[usize], &str)],
    general: &str,
    redundant: bool,
) {
    for q in CONFIGS {
        let (per_frame, gen) = units(chain, &q, redundant);
        for (list, expected) in frames {
            for &i in *list {
                assert_eq!(per_frame[i], *expected, "{name}, frame {i}");
            }
        }
        assert_eq!(
            gen, general,
            "{name}, general frame (frames: {per_frame:?})"
        );
    }
}

#[test]
fn table_3_2_non_redundant_manipulators() {
    let (a1, a2, d2) = (0.7 * m, 0.45 * m, 0.2 * m);
    check(
        "PR virtual",
        &catalogue::pr_virtual(0.3 * m).unwrap(),
        &[(&[0, 1, 2], "U")],
        "U + L^2",
        false,
    );
    check(
        "Planar RRR",
        &catalogue::planar_rrr(a1, a2).unwrap(),
        &[(&[0, 1, 2, 3], "L^4")],
        "L^4",
        false,
    );
    // The printed table gives U + L² + L⁴ for a general frame too; but by Cauchy–Binet the
    // L⁶ coefficient of det(ᵗJᵀ ᵗJ) is det(ᵗJ_v)², the square of the 3×3 linear-velocity
    // block, which vanishes in frames 0–2 and for translations along z₂ but not for a
    // general translation (checked: 1.03e-2 at p = (0.3, −0.4, 0.2) m).
    check(
        "Non-planar RRR",
        &catalogue::nonplanar_rrr(a1, a2, d2).unwrap(),
        &[(&[0, 1, 2], "U + L^2 + L^4")],
        "U + L^2 + L^4 + L^6",
        false,
    );
    let general = catalogue::GeneralRrrParameters {
        d: [0.1 * m, 0.25 * m, 0.05 * m],
        a: [0.3 * m, 0.45 * m, 0.2 * m],
        alpha: [0.6, 1.1, -0.4].map(|v| v * kinestat::units::rad),
    };
    // As for the non-planar RRR: det(ᵗJ_v)² adds L⁶ in a general frame.
    check(
        "General RRR",
        &catalogue::general_rrr(general).unwrap(),
        &[(&[0, 1, 2], "U + L^2 + L^4")],
        "U + L^2 + L^4 + L^6",
        false,
    );
    check(
        "PPP",
        &catalogue::ppp().unwrap(),
        &[(&[0, 1, 2, 3], "U")],
        "U",
        false,
    );
    check(
        "SAR (PRP)",
        &catalogue::sar().unwrap(),
        &[(&[0, 1, 2], "U"), (&[3], "U + L^2")],
        "U + L^2",
        false,
    );
    check(
        "RPR",
        &catalogue::rpr().unwrap(),
        &[(&[0, 1, 2, 3], "U + L^2")],
        "U + L^2 + L^4",
        false,
    );
    check(
        "SCARA (RRRP)",
        &catalogue::scara(a1, a2).unwrap(),
        &[(&[0, 1, 2, 3, 4], "L^4")],
        "L^4",
        false,
    );
    check(
        "RRRP-2",
        &catalogue::rrrp2(a1, a2).unwrap(),
        &[(&[0], "L^2"), (&[1, 2, 3, 4], "L^2 + L^4")],
        "L^2 + L^4",
        false,
    );
    check(
        "RRRP-3",
        &catalogue::rrrp3(a1, a2).unwrap(),
        &[(&[0, 1], "U + L^2"), (&[2, 3, 4], "U + L^2 + L^4")],
        "U + L^2 + L^4",
        false,
    );
    check(
        "P50 (5R)",
        &catalogue::ge_p50(a1, a2).unwrap(),
        &[(&[0, 1, 2, 3, 4, 5], "L^4 + L^6")],
        "L^4 + L^6",
        false,
    );
    check(
        "PUMA 560 (6R)",
        &catalogue::puma560(),
        &[(&[0, 1, 2, 3, 4, 5, 6], "L^6")],
        "L^6",
        false,
    );
}

#[test]
fn table_3_3_redundant_manipulators() {
    let (a, b) = (0.4 * m, 0.3 * m);
    check(
        "Anthropomorphic (7R)",
        &catalogue::anthropomorphic_7r(a, b).unwrap(),
        &[(&[0, 1, 2, 3, 4, 5, 6, 7], "L^6")],
        "L^6",
        true,
    );
    check(
        "PUMA-260+1 (7R)",
        &catalogue::puma260_plus_1(a, 0.12 * m, b).unwrap(),
        &[(&[0, 1, 2, 3, 4, 5, 6, 7], "L^6")],
        "L^6",
        true,
    );
    let cesar = catalogue::CesarParameters::default();
    check(
        "CESAR (7R)",
        &catalogue::cesar(cesar).unwrap(),
        &[(&[0, 1, 2, 3, 4, 5, 6, 7], "L^6")],
        "L^6",
        true,
    );
    check(
        "K-1207 (7R)",
        &catalogue::k1207([0.1 * m; 6], 0.3 * m, 0.3 * m).unwrap(),
        &[(&[0, 1, 2, 3, 4, 5, 6, 7], "L^6")],
        "L^6",
        true,
    );
    check(
        "3P-4R",
        &catalogue::p3r4_spherical_wrist().unwrap(),
        &[(&[0, 1, 2, 3, 4, 5, 6, 7], "U")],
        "U",
        true,
    );
    check(
        "GP66+1 (2R-P-4R)",
        &catalogue::gp66_plus_1(a, b).unwrap(),
        &[(&[0, 1, 2, 3, 4, 5, 6, 7], "L^4 + L^6")],
        "L^4 + L^6",
        true,
    );
    check(
        "Panda (7R)",
        &catalogue::panda(),
        &[(&[0, 1, 2, 3, 4, 5, 6, 7], "L^6")],
        "L^6",
        true,
    );
}
