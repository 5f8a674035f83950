//! URDF chains (feature `urdf`): the product-of-exponentials Jacobian equals the
//! Denavit–Hartenberg one of the same arm, and every mismatch is a typed error.
#![cfg(feature = "urdf")]

use kinestat::catalogue::{self, Ur5};
use kinestat::joint::{JointKind, Prismatic, Revolute, R5};
use kinestat::robot::JointPositions;
use kinestat::urdf::{UrdfChain, UrdfError};

const UR5: &str = include_str!("data/ur5.urdf");

#[test]
fn ur5_urdf_jacobian_equals_its_dh_jacobian() {
    let urdf = UrdfChain::<Ur5>::from_urdf_str(UR5, "base_link", "tool0").unwrap();
    assert_eq!(urdf.joint_names()[0], "shoulder_pan_joint");
    let dh = catalogue::ur5();
    for q in [
        [0.0; 6],
        [0.37, -0.81, 1.23, 0.52, -0.44, 0.9],
        [-2.1, 0.4, -1.7, 2.9, 1.1, -0.6],
    ] {
        let q = JointPositions::<Ur5>::from_si_array(q);
        let (a, b) = (urdf.jacobian(&q), dh.jacobian::<0>(&q).unwrap());
        let diff = (a.as_si() - b.as_si()).abs().max();
        assert!(diff < 1e-12, "{diff}\n{a}\n{b}");
        let (ta, tb) = (urdf.forward_kinematics(&q), dh.forward_kinematics(&q));
        assert!((ta.translation.vector - tb.translation.vector).norm() < 1e-12);
        assert!(ta.rotation.angle_to(&tb.rotation) < 1e-12);
    }
    // From the world link, through a fixed joint, is the same chain.
    let from_world = UrdfChain::<Ur5>::from_urdf_str(UR5, "world", "tool0").unwrap();
    let q = JointPositions::<Ur5>::from_si_array([0.3; 6]);
    assert_eq!(from_world.jacobian(&q), urdf.jacobian(&q));
}

/// An R-P arm: the Jacobian against finite differences of the forward kinematics (the base
/// twist's linear part is the velocity of the point at the base origin, ṗ − ω × p).
#[test]
fn prismatic_columns_match_finite_differences() {
    let text = r#"<robot name="rp">
      <link name="a"/><link name="b"/><link name="c"/>
      <joint name="turn" type="revolute"><parent link="a"/><child link="b"/>
        <origin xyz="0.1 0 0.2" rpy="0.3 0 0"/><axis xyz="0 0 1"/>
        <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
      <joint name="slide" type="prismatic"><parent link="b"/><child link="c"/>
        <origin xyz="0.4 0.1 0" rpy="0 0.5 0.2"/><axis xyz="1 0 0"/>
        <limit lower="0" upper="1" effort="1" velocity="1"/></joint>
    </robot>"#;
    kinestat::robot!(Rp: (Revolute, Prismatic));
    let chain = UrdfChain::<Rp>::from_urdf_str(text, "a", "c").unwrap();
    // Its Debug names the robot type it was read for.
    let shown = format!("{chain:?}");
    assert!(
        shown.starts_with("UrdfChain") && shown.contains("\"Rp\""),
        "{shown}"
    );
    let q0 = [0.7, 0.25];
    let j = chain.jacobian(&JointPositions::<Rp>::from_si_array(q0));
    let h = 1e-6;
    for k in 0..2 {
        let (mut plus, mut minus) = (q0, q0);
        plus[k] += h;
        minus[k] -= h;
        let tp = chain.forward_kinematics(&JointPositions::<Rp>::from_si_array(plus));
        let tm = chain.forward_kinematics(&JointPositions::<Rp>::from_si_array(minus));
        let p_dot = (tp.translation.vector - tm.translation.vector) / (2.0 * h);
        let omega = (tp.rotation * tm.rotation.inverse()).scaled_axis() / (2.0 * h);
        let p = chain
            .forward_kinematics(&JointPositions::<Rp>::from_si_array(q0))
            .translation
            .vector;
        let v = p_dot - omega.cross(&p);
        let column = j.as_si().column(k);
        for r in 0..3 {
            assert!((column[r] - v[r]).abs() < 1e-8, "joint {k} row {r}");
            assert!(
                (column[r + 3] - omega[r]).abs() < 1e-8,
                "joint {k} row {}",
                r + 3
            );
        }
    }
}

#[test]
fn mismatches_are_typed_errors_naming_the_joint() {
    kinestat::robot!(Five: R5);
    let five = UrdfChain::<Five>::from_urdf_str(UR5, "base_link", "tool0").unwrap_err();
    assert_eq!(
        five,
        UrdfError::JointCount {
            declared: 5,
            found: 6
        }
    );
    kinestat::robot!(Rprrrr: (Revolute, Prismatic, Revolute, Revolute, Revolute, Revolute));
    let kind = UrdfChain::<Rprrrr>::from_urdf_str(UR5, "base_link", "tool0").unwrap_err();
    assert_eq!(
        kind,
        UrdfError::JointMismatch {
            joint: "shoulder_lift_joint".into(),
            declared: JointKind::Prismatic,
            found: JointKind::Revolute,
        }
    );
    let continuous = UR5.replacen(
        r#"name="elbow_joint" type="revolute""#,
        r#"name="elbow_joint" type="continuous""#,
        1,
    );
    // A continuous joint is a revolute joint without limits: the same chain.
    let as_continuous = UrdfChain::<Ur5>::from_urdf_str(&continuous, "base_link", "tool0").unwrap();
    let q = JointPositions::<Ur5>::from_si_array([0.3, -0.2, 1.1, 0.4, -0.6, 0.9]);
    let reference = UrdfChain::<Ur5>::from_urdf_str(UR5, "base_link", "tool0").unwrap();
    assert_eq!(as_continuous.jacobian(&q), reference.jacobian(&q));
    // A floating joint has no place in a serial chain.
    let floating = UR5.replacen(
        r#"name="elbow_joint" type="revolute""#,
        r#"name="elbow_joint" type="floating""#,
        1,
    );
    let err = UrdfChain::<Ur5>::from_urdf_str(&floating, "base_link", "tool0").unwrap_err();
    assert_eq!(
        err,
        UrdfError::Unsupported {
            joint: "elbow_joint".into(),
            kind: "floating"
        }
    );
    assert!(err.to_string().contains("elbow_joint"), "{err}");
    // A joint whose parent link does not exist says so.
    let orphan = UR5.replacen(
        r#"<parent link="upper_arm_link"/>"#,
        r#"<parent link="no_such_link"/>"#,
        1,
    );
    assert_ne!(orphan, UR5);
    let err = UrdfChain::<Ur5>::from_urdf_str(&orphan, "base_link", "tool0").unwrap_err();
    assert!(
        matches!(&err, UrdfError::NoParent { parent, .. } if parent == "no_such_link"),
        "{err}"
    );
    assert!(err.to_string().contains("no_such_link"), "{err}");
    assert_eq!(
        UrdfChain::<Ur5>::from_urdf_str(UR5, "base_link", "tool9").unwrap_err(),
        UrdfError::NoLink("tool9".into())
    );
    assert!(matches!(
        UrdfChain::<Ur5>::from_urdf_str(UR5, "tool0", "base_link").unwrap_err(),
        UrdfError::NoPath { .. }
    ));
    assert!(matches!(
        UrdfChain::<Ur5>::from_urdf_str("<robot", "a", "b").unwrap_err(),
        UrdfError::Parse(_)
    ));
    let zero_axis = UR5.replacen(r#"<axis xyz="0 0 1"/>"#, r#"<axis xyz="0 0 0"/>"#, 1);
    assert_eq!(
        UrdfChain::<Ur5>::from_urdf_str(&zero_axis, "base_link", "tool0").unwrap_err(),
        UrdfError::BadGeometry {
            joint: "shoulder_pan_joint".into()
        }
    );
}

/// Found by the `urdf` fuzz target: a joint whose parent is its own child link (here the UR5's
/// `wrist_3_joint` edited to `wrist_3_link → wrist_3_link`) made the walk from the tip to
/// the base loop for ever. It is now the error `Loop`.
#[test]
fn a_loop_of_joints_is_an_error_not_a_hang() {
    use kinestat::urdf::UrdfError;
    let text = UR5.replace(
        r#"<parent link="wrist_2_link"/><child link="wrist_3_link"/>"#,
        r#"<parent link="wrist_3_link"/><child link="wrist_3_link"/>"#,
    );
    assert_ne!(text, UR5, "the edit must apply");
    let err = UrdfChain::<Ur5>::from_urdf_str(&text, "base_link", "tool0").unwrap_err();
    assert!(matches!(err, UrdfError::Loop { .. }), "{err}");
    // A two-link loop too.
    let text = r#"<robot name="loop">
      <link name="a"/><link name="b"/><link name="c"/>
      <joint name="ab" type="revolute"><parent link="b"/><child link="a"/>
        <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
      <joint name="ba" type="revolute"><parent link="a"/><child link="b"/>
        <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
    </robot>"#;
    let err = UrdfChain::<Ur5>::from_urdf_str(text, "c", "a").unwrap_err();
    assert!(matches!(err, UrdfError::Loop { .. }), "{err}");
}

/// Found by the `urdf` fuzz target: this document made urdf-rs's XML layer (RustyXML 0.3's
/// writer) panic with "No namespace prefix bound". It is now a parse error.
#[test]
fn a_document_that_panics_the_xml_layer_is_a_parse_error() {
    use kinestat::urdf::UrdfError;
    let document = ">    <lmiit xmlns=\"-3\n  intl5\nf<+?xml<link name=\":a\"/me=\"b\"/><!ml<li\n";
    let err = UrdfChain::<Ur5>::from_urdf_str(document, "a", "2c").unwrap_err();
    assert!(matches!(err, UrdfError::Parse(_)), "{err}");
}

/// A link fixed to the last moving one moves with it: a 2 kg hand fixed 0.3 m along x and
/// 0.1 m along z of a massless moving link is, in that link's frame, a 2 kg body centred at
/// (0.3, 0, 0.1) m — the fixed joint's origin, not its inverse.
#[test]
fn a_fixed_link_is_folded_into_the_moving_link_at_its_origin() {
    let text = r#"<robot name="hand">
      <link name="a"/>
      <link name="b"/>
      <link name="c"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="2"/>
        <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/></inertial></link>
      <joint name="turn" type="revolute"><parent link="a"/><child link="b"/>
        <origin xyz="0 0 0.5" rpy="0 0 0"/><axis xyz="0 0 1"/>
        <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
      <joint name="flange" type="fixed"><parent link="b"/><child link="c"/>
        <origin xyz="0.3 0 0.1" rpy="0 0 0"/></joint>
    </robot>"#;
    let arm = kinestat::urdf::UrdfArm::from_urdf_str(text, "a", "c").unwrap();
    let bodies = arm.bodies();
    assert_eq!(bodies.len(), 1);
    assert_eq!(bodies[0].mass().si(), 2.0);
    let c = bodies[0].centre_of_mass().map(|x| x.si());
    assert!(
        (c[0] - 0.3).abs() < 1e-15 && c[1].abs() < 1e-15 && (c[2] - 0.1).abs() < 1e-15,
        "{c:?}"
    );
    assert!((bodies[0].inertia_tensor()[2][2].si() - 0.03).abs() < 1e-15);
}

/// A tip that does not descend from the base is `NoPath`, also when the walk up from the tip
/// passes every joint of the document before it runs out of parents (here both joints, up
/// to the root `a`, while the base `d` is a link of its own): it is not a loop.
#[test]
fn a_walk_through_every_joint_that_misses_the_base_is_no_path_not_a_loop() {
    kinestat::robot!(Two: (Revolute, Revolute));
    let text = r#"<robot name="two">
      <link name="a"/><link name="b"/><link name="c"/><link name="d"/>
      <joint name="first" type="revolute"><parent link="a"/><child link="b"/>
        <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/>
        <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
      <joint name="second" type="revolute"><parent link="b"/><child link="c"/>
        <origin xyz="0.3 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
        <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
    </robot>"#;
    assert!(UrdfChain::<Two>::from_urdf_str(text, "a", "c").is_ok());
    let err = UrdfChain::<Two>::from_urdf_str(text, "d", "c").unwrap_err();
    assert!(matches!(err, UrdfError::NoPath { .. }), "{err}");
}
