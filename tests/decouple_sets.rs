//! Decouple sets (Definition 2) for the seed's classes of ch. 7, at several generic
//! configurations, each checked against the scaling test of `J†` at points on and off it.

use kinestat::analysis::{decouple_set, pseudo_inverse_witness, DecoupleSet};
use kinestat::catalogue;
use kinestat::catalogue::SphericalRrr;
use kinestat::chain::SerialChain;
use kinestat::frame::TwistTransform;
use kinestat::robot::Base;
use kinestat::robot::JointPositions;
use kinestat::robot::Robot;
use kinestat::typelevel::VectorStorage;
use kinestat::units::m;
use nalgebra::{Rotation3, Vector3};

kinestat::frame!(T);

const CONFIGS: [[f64; 7]; 3] = [
    [0.37, -0.81, 1.23, 0.52, -0.44, 0.9, 0.3],
    [1.1, 0.6, -0.35, 1.9, 0.75, -1.2, 0.4],
    [-0.5, 1.7, 0.25, -0.9, 1.3, 0.2, -0.6],
];

/// The decouple set in the base frame, with the scaling test of `J†` agreeing on points of
/// the set and disagreeing off it (where the set is not everything).
fn class_of<J: Robot>(chain: &SerialChain<J>, q: &[f64]) -> DecoupleSet {
    let q = JointPositions::<J>::from_si(VectorStorage::from_slice(q));
    let j0 = chain.jacobian::<0>(&q).unwrap();
    let set = decouple_set(&j0).unwrap();
    let decouples_at = |t: Vector3<f64>| {
        // A frame at t (axes turned: rotation does not matter): the origin of the base is
        // at −t seen from t.
        let g = TwistTransform::<Base<J>, T>::new(
            Rotation3::from_euler_angles(0.2, -0.3, 0.4),
            Rotation3::from_euler_angles(0.2, -0.3, 0.4) * -t,
        );
        pseudo_inverse_witness(&(g * j0)).is_ok()
    };
    let probe = Vector3::new(0.23, -0.41, 0.37);
    let on = match set {
        DecoupleSet::Everywhere => Some(probe),
        DecoupleSet::Nowhere => None,
        DecoupleSet::Point(p) => Some(Vector3::from(p)),
        DecoupleSet::Line { point, direction } => {
            Some(Vector3::from(point) + 0.7 * Vector3::from(direction))
        }
        DecoupleSet::Plane { point, normal } => {
            let n = Vector3::from(normal);
            let u = n.cross(&Vector3::new(0.3, 0.5, 0.8)).normalize();
            Some(Vector3::from(point) + 0.6 * u + 0.2 * n.cross(&u))
        }
    };
    if let Some(p) = on {
        assert!(decouples_at(p), "{set}: J† should be consistent at {p}");
    }
    // The point the set offers as its representative is one of its points.
    if let Some(p) = set.point() {
        assert!(set.contains(p, 1e-9), "{set}: its point {p:?} is not in it");
        assert!(
            decouples_at(Vector3::from(p)),
            "{set}: J† should be consistent at its point"
        );
    }
    if !matches!(set, DecoupleSet::Everywhere) && !set.contains(probe.into(), 1e-6) {
        assert!(
            !decouples_at(probe),
            "{set}: J† should be inconsistent at {probe}"
        );
    }
    set
}

fn expect<J: Robot>(name: &str, chain: &SerialChain<J>, class: &str) {
    for q in CONFIGS {
        let set = class_of(chain, &q);
        assert_eq!(set.class(), class, "{name} at {q:?}: {set}");
    }
}

#[test]
fn planar_rrr_and_scara_decouple_everywhere() {
    expect(
        "planar RRR",
        &catalogue::planar_rrr(0.7 * m, 0.45 * m).unwrap(),
        "every point",
    );
    expect(
        "SCARA",
        &catalogue::scara(0.4 * m, 0.3 * m).unwrap(),
        "every point",
    );
    expect("PPP", &catalogue::ppp().unwrap(), "every point");
}

#[test]
fn sar_and_rrrp2_decouple_on_a_plane() {
    expect("SAR (PRP)", &catalogue::sar().unwrap(), "plane");
    // The seed shows only that frame 0 decouples (eq. 4.39); at generic configurations the
    // set is the plane through z₀ spanned by z₀ and the parallel axes of joints 2 and 3 —
    // confirmed point by point by the scaling test of J† in `class_of` — not a line.
    expect(
        "RRRP-2",
        &catalogue::rrrp2(0.3 * m, 1.0 * m).unwrap(),
        "plane",
    );
}

#[test]
fn p50_and_pr_virtual_decouple_on_a_line() {
    expect(
        "GE P50",
        &catalogue::ge_p50(0.5 * m, 0.4 * m).unwrap(),
        "line",
    );
    expect(
        "PR virtual",
        &catalogue::pr_virtual(0.3 * m).unwrap(),
        "line",
    );
}

#[test]
fn spherical_rrr_decouples_at_one_point_the_centre() {
    expect(
        "spherical RRR",
        &catalogue::spherical_rrr().unwrap(),
        "point",
    );
    let q = JointPositions::<SphericalRrr>::from_si_array([0.3, 0.7, -0.2]);
    let set = decouple_set(
        &catalogue::spherical_rrr()
            .unwrap()
            .jacobian::<0>(&q)
            .unwrap(),
    )
    .unwrap();
    assert!(set.contains([0.0, 0.0, 0.0], 1e-9), "{set}");
}

#[test]
fn rpr_and_nonplanar_rrr_decouple_nowhere() {
    expect("RPR", &catalogue::rpr().unwrap(), "none");
    expect(
        "non-planar RRR",
        &catalogue::nonplanar_rrr(0.7 * m, 0.45 * m, 0.2 * m).unwrap(),
        "none",
    );
}

#[test]
fn redundant_arms_decouple_everywhere_unless_their_joints_are_mixed() {
    // An all-revolute 7R arm has a consistent J† = Jᵀ(J Jᵀ)⁻¹ in every frame; the 2R-P-4R
    // GP66+1 has a null space mixing rad/s and m/s, which no frame can fix (Table 3.3:
    // Det[J Jᵀ] is L⁴ + L⁶).
    expect("Panda", &catalogue::panda(), "every point");
    expect(
        "GP66+1",
        &catalogue::gp66_plus_1(0.4 * m, 0.3 * m).unwrap(),
        "none",
    );
}

/// A set shown in another length unit shows its points' coordinates in that unit, and its
/// directions and normals (numbers without a unit) unchanged.
#[test]
fn decouple_sets_are_shown_in_the_unit_asked_for() {
    let point = DecoupleSet::Point([0.25, 0.0, -0.5]);
    assert_eq!(
        point.display_in("mm").unwrap().to_string(),
        "the point (250.0000, 0.0000, -500.0000) mm"
    );
    let line = DecoupleSet::Line {
        point: [1500.0, -250.0, 0.0],
        direction: [0.0, 0.6, 0.8],
    };
    assert_eq!(
        line.display_in("km").unwrap().to_string(),
        "the line through (1.5000, -0.2500, 0.0000) km along (0.0000, 0.6000, 0.8000)"
    );
    let plane = DecoupleSet::Plane {
        point: [0.0, 0.0, 0.3],
        normal: [0.0, 0.0, 1.0],
    };
    assert_eq!(
        plane.to_string(),
        plane.display_in("m").unwrap().to_string()
    );
    assert!(plane
        .display_in("cm")
        .unwrap()
        .to_string()
        .contains("30.0000) cm"));
    assert!(point.display_in("rad").is_err());
}
