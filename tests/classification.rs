//! Screw-system classes (Definitions 7–10, Facts 4–8): self-reciprocity `JᵀΔJ = 0` and the
//! prismatic-only, planar and spherical classes, at generic configurations.

use kinestat::analysis::{is_self_reciprocal, ScrewSystemClass};
use kinestat::catalogue;
use kinestat::catalogue::{GeneralRrr, PlanarRrr, Ppp, Puma560, RrArm, Scara, SphericalRrr};
use kinestat::robot::JointPositions;
use kinestat::units::{m, rad};

const Q: [f64; 6] = [0.37, -0.81, 1.23, 0.52, -0.44, 0.9];

#[test]
fn fact_6_self_reciprocal_manipulators_are_prismatic_planar_or_spherical() {
    let q3 = JointPositions::<Ppp>::from_si_array([0.1, 0.2, 0.3]);
    let ppp = catalogue::ppp().unwrap();
    assert_eq!(
        ppp.screw_system_class(&q3).unwrap(),
        ScrewSystemClass::PrismaticOnly
    );

    let planar = catalogue::planar_rrr(0.7 * m, 0.45 * m).unwrap();
    let q = JointPositions::<PlanarRrr>::from_si_array([Q[0], Q[1], Q[2]]);
    let ScrewSystemClass::Planar { normal } = planar.screw_system_class(&q).unwrap() else {
        panic!("planar RRR")
    };
    assert!((normal[2].abs() - 1.0).abs() < 1e-12);
    assert!(is_self_reciprocal(&planar.jacobian::<0>(&q).unwrap()));
    assert!(is_self_reciprocal(&planar.jacobian::<2>(&q).unwrap())); // Theorem 16

    let spherical = catalogue::spherical_rrr().unwrap();
    let q = JointPositions::<SphericalRrr>::from_si_array([Q[0], Q[1], Q[2]]);
    let ScrewSystemClass::Spherical { centre } = spherical.screw_system_class(&q).unwrap() else {
        panic!("spherical RRR")
    };
    assert!(centre.iter().all(|c| c.abs() < 1e-12));
    assert!(is_self_reciprocal(&spherical.jacobian::<2>(&q).unwrap()));

    let rr = catalogue::rr(0.9 * rad).unwrap();
    let q2 = JointPositions::<RrArm>::from_si_array([Q[0], Q[1]]);
    assert!(matches!(
        rr.screw_system_class(&q2).unwrap(),
        ScrewSystemClass::Spherical { .. }
    ));
}

#[test]
fn scara_and_puma_are_not_self_reciprocal() {
    // The SCARA decouples everywhere but its prismatic axis is parallel to the revolute ones,
    // so it is not planar in the sense of Fact 4 and JᵀΔJ ≠ 0.
    let scara = catalogue::scara(0.4 * m, 0.3 * m).unwrap();
    let q = JointPositions::<Scara>::from_si_array([Q[0], Q[1], Q[2], 0.2]);
    assert_eq!(
        scara.screw_system_class(&q).unwrap(),
        ScrewSystemClass::NotSelfReciprocal
    );
    let puma = catalogue::puma560();
    let q6 = JointPositions::<Puma560>::from_si_array(Q);
    assert_eq!(
        puma.screw_system_class(&q6).unwrap(),
        ScrewSystemClass::NotSelfReciprocal
    );
    assert!(!is_self_reciprocal(&puma.jacobian::<3>(&q6).unwrap()));
    // Eq. 6.128–6.129: a general RRR is self-reciprocal only when planar or spherical.
    let general = catalogue::general_rrr(catalogue::GeneralRrrParameters {
        d: [0.1 * m, 0.25 * m, 0.05 * m],
        a: [0.3 * m, 0.45 * m, 0.2 * m],
        alpha: [0.6 * rad, 1.1 * rad, -0.4 * rad],
    })
    .unwrap();
    let q = JointPositions::<GeneralRrr>::from_si_array([Q[0], Q[1], Q[2]]);
    assert!(!is_self_reciprocal(&general.jacobian::<2>(&q).unwrap()));
}

/// The tolerance of Definition 7 is relative to the sizes of the screws, so the verdict does
/// not depend on the unit system or the size of the arm: a revolute axis along `z` through
/// the origin and a second through `p` (1 km, 1 m or 1 mm away) tilted by `δ` from `z` have
/// the reciprocal product `z · (p × d) = p_x sin δ` against screws of size `|p|` —
/// self-reciprocal at `δ = 0` (parallel axes) and at `δ = 1e-12` (a hundredth of the 1e-10
/// tolerance), not at `δ = 1e-8` (a hundred times above it), whatever the size.
#[test]
fn self_reciprocity_is_judged_relative_to_the_screws_at_any_size() {
    use kinestat::chain::Jacobian;
    use kinestat::typelevel::MatrixStorage;
    use nalgebra::{SMatrix, Vector3};
    kinestat::robot!(TwoAxes: kinestat::joint::Rr);
    let jacobian = |size: f64, delta: f64| {
        let p = Vector3::new(1.0, -0.7, 0.4) * size;
        let (z, d) = (Vector3::z(), Vector3::new(0.0, delta.sin(), delta.cos()));
        // A revolute joint's twist: (p × ω, ω) for an axis through p.
        let (v1, v2) = (Vector3::zeros(), p.cross(&d));
        let columns = SMatrix::<f64, 6, 2>::from_columns(&[
            nalgebra::Vector6::new(v1.x, v1.y, v1.z, z.x, z.y, z.z),
            nalgebra::Vector6::new(v2.x, v2.y, v2.z, d.x, d.y, d.z),
        ]);
        Jacobian::<TwoAxes, kinestat::robot::Base<TwoAxes>>::from_si(
            MatrixStorage::from_column_slice(columns.as_slice()),
        )
    };
    for size in [1e3, 1.0, 1e-3] {
        assert!(
            is_self_reciprocal(&jacobian(size, 0.0)),
            "parallel axes, size {size} m"
        );
        assert!(
            !is_self_reciprocal(&jacobian(size, 1e-8)),
            "tilted by 1e-8, size {size} m"
        );
        // 1e-12 is a hundredth of the tolerance: parallel, within round-off, at any size.
        assert!(
            is_self_reciprocal(&jacobian(size, 1e-12)),
            "tilted by 1e-12, size {size} m"
        );
    }
}

/// A single revolute joint is a pure rotation (pitch zero), so it is reciprocal to itself
/// whatever its axis: `V ∘ V = 2 v·ω = 0` for `v = p × ω`. An axis along (1, 2, 3) through
/// (0.5, −1, 2), where every component of `v` and `ω` is nonzero (v = (−7, 0.5, 2)), so every
/// one of the six products of the reciprocal product counts and they cancel only as a whole.
#[test]
fn one_revolute_joint_is_self_reciprocal_about_any_axis() {
    use kinestat::chain::Jacobian;
    use kinestat::typelevel::MatrixStorage;
    kinestat::robot!(OneAxis: (kinestat::joint::Revolute,));
    let (w, p) = ([1.0, 2.0, 3.0], [0.5, -1.0, 2.0]);
    let v = [
        p[1] * w[2] - p[2] * w[1],
        p[2] * w[0] - p[0] * w[2],
        p[0] * w[1] - p[1] * w[0],
    ];
    let column = [v[0], v[1], v[2], w[0], w[1], w[2]];
    let j = Jacobian::<OneAxis, kinestat::robot::Base<OneAxis>>::from_si(
        MatrixStorage::from_column_slice(&column),
    );
    assert!(is_self_reciprocal(&j));
    // With a pitch (v gains a part along ω) it is not.
    let pitched = [v[0] + 0.2, v[1], v[2] + 0.2, w[0], w[1], w[2]];
    let j = Jacobian::<OneAxis, kinestat::robot::Base<OneAxis>>::from_si(
        MatrixStorage::from_column_slice(&pitched),
    );
    assert!(!is_self_reciprocal(&j));
}

/// Fact 5's spherical class is found wherever the common point of the axes is, not only at the
/// base origin: a general RRR with `d₁ = ℓ`, `a = 0` and twisted axes (Table A.3) has all three
/// axes through `(0, 0, ℓ)` (standard DH: axis 1 is `z₀`, axes 2 and 3 pass through frame 1's
/// origin). The centre found must be that point, for an arm of 0.5 mm, 0.5 m or 0.5 km, and
/// must lie on every joint axis (`v = c × ω` for each column of the base Jacobian).
#[test]
fn fact_5_spherical_centre_off_the_origin_at_any_size() {
    for ell in [5e-4, 0.5, 500.0] {
        let arm = catalogue::general_rrr(catalogue::GeneralRrrParameters {
            d: [ell * m, 0.0 * m, 0.0 * m],
            a: [0.0 * m, 0.0 * m, 0.0 * m],
            alpha: [1.1 * rad, -0.7 * rad, 0.4 * rad],
        })
        .unwrap();
        let q = JointPositions::<GeneralRrr>::from_si_array([Q[0], Q[1], Q[2]]);
        let ScrewSystemClass::Spherical { centre } = arm.screw_system_class(&q).unwrap() else {
            panic!(
                "axes through one point, ℓ = {ell} m: {:?}",
                arm.screw_system_class(&q)
            )
        };
        let expected = [0.0, 0.0, ell];
        for (c, e) in centre.iter().zip(expected) {
            assert!(
                (c - e).abs() < 1e-12 * ell,
                "ℓ = {ell} m: centre {centre:?}"
            );
        }
        let j = arm.jacobian::<0>(&q).unwrap();
        for col in 0..3 {
            let g = |r: usize| j.get_si(r, col).unwrap();
            let (v, w) = ([g(0), g(1), g(2)], [g(3), g(4), g(5)]);
            let c_cross_w = [
                centre[1] * w[2] - centre[2] * w[1],
                centre[2] * w[0] - centre[0] * w[2],
                centre[0] * w[1] - centre[1] * w[0],
            ];
            for (a, b) in v.iter().zip(c_cross_w) {
                assert!((a - b).abs() < 1e-12 * ell, "ℓ = {ell} m, axis {col}");
            }
        }
    }
}
