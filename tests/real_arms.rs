//! Three real arms from URDF (issue 13): the Franka Panda as franka_description places its
//! frames, the KUKA LBR iiwa 14 and the UFACTORY xArm6 from their published DH tables. Each is
//! loaded through the run-time path (`UrdfArm`: joints read from the file) and the typed one
//! (`UrdfChain<R>`), and its tip pose and Jacobian are checked against values computed by an
//! independent URDF reader and finite differences of its forward kinematics
//! (`tests/data/scripts/urdf_reference.py`, numpy, output committed as
//! `tests/data/real_arms.json`), and against the arm's own Denavit–Hartenberg chain.
#![cfg(all(feature = "urdf", feature = "serde"))]

use kinestat::catalogue::{self, Panda};
use kinestat::chain::SerialChain;
use kinestat::joint::{JointKind, R6, R7};
use kinestat::nalgebra::{Isometry3, Matrix3};
use kinestat::robot::{JointPositions, Robot};
use kinestat::table::DhTable;
use kinestat::urdf::{UrdfArm, UrdfChain, UrdfError};

kinestat::robot!(Iiwa14: R7);
kinestat::robot!(Xarm6: R6);

#[derive(serde::Deserialize)]
struct Case {
    q: Vec<f64>,
    tip_position: [f64; 3],
    tip_rotation: [[f64; 3]; 3],
    jacobian: Vec<Vec<f64>>,
}

#[derive(serde::Deserialize)]
struct Arm {
    file: String,
    base: String,
    tip: String,
    cases: Vec<Case>,
}

fn reference() -> std::collections::BTreeMap<String, Arm> {
    serde_json::from_str(include_str!("data/real_arms.json")).unwrap()
}

fn urdf(arm: &Arm) -> String {
    std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(&arm.file))
        .unwrap()
}

/// The pose and Jacobian of the run-time arm against the independent values.
fn check_against_reference(name: &str, arm: &UrdfArm, reference: &Arm) {
    for case in &reference.cases {
        let pose = arm.forward_kinematics(&case.q).unwrap();
        let p = pose.translation.vector;
        for (got, want) in p.iter().zip(case.tip_position) {
            assert!(
                (got - want).abs() < 1e-12,
                "{name}: tip position {got} vs {want}"
            );
        }
        let r = pose.rotation.to_rotation_matrix();
        let want = Matrix3::from_fn(|i, j| case.tip_rotation[i][j]);
        assert!((r.matrix() - want).norm() < 1e-12, "{name}: tip rotation");
        let columns = arm.jacobian_columns(&case.q).unwrap();
        for (c, column) in columns.iter().enumerate() {
            for (r, got) in column.iter().enumerate() {
                let want = case.jacobian[r][c];
                // Central differences with h = 1e-6: errors of order h² and ε/h.
                assert!(
                    (got - want).abs() < 1e-8,
                    "{name}: J[{r}][{c}] = {got}, differences give {want}"
                );
            }
        }
    }
}

/// The typed chain of robot `R` gives the run-time arm's numbers.
fn check_typed<R: Robot>(name: &str, typed: &UrdfChain<R>, arm: &UrdfArm, reference: &Arm) {
    for case in &reference.cases {
        let q = JointPositions::<R>::from_si_fn(|i| case.q[i]);
        let (a, b) = (
            typed.forward_kinematics(&q),
            arm.forward_kinematics(&case.q).unwrap(),
        );
        assert!(
            (a.translation.vector - b.translation.vector).norm() < 1e-15,
            "{name}"
        );
        let j = typed.jacobian(&q);
        for (c, column) in arm.jacobian_columns(&case.q).unwrap().iter().enumerate() {
            for (r, x) in column.iter().enumerate() {
                assert_eq!(j.get_si(r, c), Some(*x), "{name}");
            }
        }
    }
}

/// The arm's Denavit–Hartenberg chain (with a tool for the Panda's flange) against its URDF.
fn check_against_dh<R: Robot>(
    name: &str,
    dh: &SerialChain<R>,
    typed: &UrdfChain<R>,
    reference: &Arm,
) {
    for case in &reference.cases {
        let q = JointPositions::<R>::from_si_fn(|i| case.q[i]);
        let (a, b): (Isometry3<f64>, Isometry3<f64>) =
            (dh.tool_pose(&q).unwrap(), typed.forward_kinematics(&q));
        assert!(
            (a.translation.vector - b.translation.vector).norm() < 1e-12,
            "{name}: DH tip"
        );
        let (ra, rb) = (
            a.rotation.to_rotation_matrix(),
            b.rotation.to_rotation_matrix(),
        );
        assert!(
            (ra.matrix() - rb.matrix()).norm() < 1e-12,
            "{name}: DH tip rotation"
        );
        let (ja, jb) = (dh.jacobian::<0>(&q).unwrap(), typed.jacobian(&q));
        for r in 0..6 {
            for c in 0..kinestat::robot::joint_count::<R>() {
                let (x, y) = (ja.get_si(r, c).unwrap(), jb.get_si(r, c).unwrap());
                assert!(
                    (x - y).abs() < 1e-12,
                    "{name}: DH Jacobian ({r}, {c}): {x} vs {y}"
                );
            }
        }
    }
}

#[test]
fn the_panda_from_franka_description() {
    let all = reference();
    let reference = &all["panda"];
    let arm = UrdfArm::from_urdf_str(&urdf(reference), &reference.base, &reference.tip).unwrap();
    assert_eq!(arm.kinds(), [JointKind::Revolute; 7]);
    assert_eq!(arm.joint_names()[6], "panda_joint7");
    check_against_reference("Panda", &arm, reference);
    let typed = arm.typed::<Panda>().unwrap();
    check_typed("Panda", &typed, &arm, reference);
    // The manufacturer's modified DH table and the flange, 0.107 m along z₇.
    let dh = catalogue::panda()
        .with_tool(Isometry3::translation(0.0, 0.0, 0.107))
        .unwrap();
    check_against_dh("Panda", &dh, &typed, reference);
}

#[test]
fn the_iiwa_14_from_its_dh_table() {
    let all = reference();
    let reference = &all["iiwa14"];
    let arm = UrdfArm::from_urdf_str(&urdf(reference), &reference.base, &reference.tip).unwrap();
    check_against_reference("iiwa 14", &arm, reference);
    let typed = arm.typed::<Iiwa14>().unwrap();
    check_typed("iiwa 14", &typed, &arm, reference);
    let dh: DhTable = "kind, d [m], a [m], theta [deg], alpha [deg]
        R, 0.36,  0, 0, -90
        R, 0,     0, 0, 90
        R, 0.42,  0, 0, 90
        R, 0,     0, 0, -90
        R, 0.40,  0, 0, -90
        R, 0,     0, 0, 90
        R, 0.126, 0, 0, 0"
        .parse()
        .unwrap();
    check_against_dh("iiwa 14", &dh.chain::<Iiwa14>().unwrap(), &typed, reference);
}

#[test]
fn the_xarm6_from_its_dh_table() {
    let all = reference();
    let reference = &all["xarm6"];
    let arm = UrdfArm::from_urdf_str(&urdf(reference), &reference.base, &reference.tip).unwrap();
    check_against_reference("xArm6", &arm, reference);
    let typed = arm.typed::<Xarm6>().unwrap();
    check_typed("xArm6", &typed, &arm, reference);
    let dh: DhTable = "kind, d [m], a [m], theta [rad], alpha [deg]
        R, 0.267,  0,          0,          -90
        R, 0,      0.28948866, -1.3849179, 0
        R, 0,      0.0775,     1.3849179,  -90
        R, 0.3425, 0,          0,          90
        R, 0,      0.076,      0,          -90
        R, 0.097,  0,          0,          0"
        .parse()
        .unwrap();
    check_against_dh("xArm6", &dh.chain::<Xarm6>().unwrap(), &typed, reference);
}

/// The run-time path's errors: a typed robot of other joints, joint values of the wrong count
/// or not finite.
#[test]
fn the_run_time_path_checks_what_it_is_given() {
    let all = reference();
    let reference = &all["xarm6"];
    let arm = UrdfArm::from_urdf_str(&urdf(reference), &reference.base, &reference.tip).unwrap();
    assert!(matches!(
        arm.typed::<Iiwa14>(),
        Err(UrdfError::JointCount {
            declared: 7,
            found: 6
        })
    ));
    kinestat::robot!(Rrrrrp: (kinestat::joint::Revolute, kinestat::joint::Revolute, kinestat::joint::Revolute,
        kinestat::joint::Revolute, kinestat::joint::Revolute, kinestat::joint::Prismatic));
    let err = arm.typed::<Rrrrrp>().unwrap_err();
    assert!(
        matches!(&err, UrdfError::JointMismatch { joint, .. } if joint == "joint6"),
        "{err}"
    );
    assert_eq!(
        arm.forward_kinematics(&[0.0; 5]).unwrap_err(),
        UrdfError::JointValues {
            expected: 6,
            found: 5
        }
    );
    let err = arm
        .jacobian_columns(&[0.0, 0.0, f64::NAN, 0.0, 0.0, 0.0])
        .unwrap_err();
    assert_eq!(
        err,
        UrdfError::NotFinite {
            joint: "joint3".into()
        }
    );
}
