//! serde (feature `serde`): units written explicitly, checked on reading.
#![cfg(feature = "serde")]

use kinestat::catalogue::{self, PlanarRrr, Rrrp2, Scara, Ur5};
use kinestat::chain::{Jacobian, SerialChain};
use kinestat::dimension::{Length, Mass, Velocity};
use kinestat::joint::{Prismatic, Revolute, Rrr};
use kinestat::robot::{Base, JointPositions, JointRates, Link};
use kinestat::screw::{Twist, TwistShape, Wrench};
use kinestat::units::m;
use kinestat::{Metric, Quantity};

kinestat::robot!(Rp: (Revolute, Prismatic));

#[test]
fn quantities_carry_their_units() {
    let q: Quantity<Length> = serde_json::from_str(r#"{"value": 12.5, "unit": "mm"}"#).unwrap();
    assert!((q.si() - 0.0125).abs() < 1e-15);
    let text = serde_json::to_string(&q).unwrap();
    assert_eq!(text, r#"{"value":0.0125,"unit":"m"}"#);
    let err = serde_json::from_str::<Quantity<Length>>(r#"{"value": 1, "unit": "s"}"#).unwrap_err();
    assert!(err.to_string().contains("expected m"), "{err}");
    assert!(serde_json::from_str::<Quantity<Length>>(r#"{"value": 1, "unit": "parsec"}"#).is_err());
    assert!(serde_json::from_str::<Quantity<Length>>(r#"{"value": 1}"#).is_err());
}

#[test]
fn vectors_write_each_component_with_its_units() {
    let v = Twist::<Base<Scara>>::from_si_array([0.1, 0.0, 0.0, 0.0, 0.0, 1.5]);
    let text = serde_json::to_string(&v).unwrap();
    assert!(
        text.starts_with(r#"{"frame":"kinestat::catalogue::Scara link 0","components":[{"value":0.1,"unit":"m/s"}"#),
        "{text}"
    );
    assert!(
        text.ends_with(r#"{"value":1.5,"unit":"rad/s"}]}"#),
        "{text}"
    );
    let back: Twist<Base<Scara>> = serde_json::from_str(&text).unwrap();
    assert_eq!(back, v);
    // Joint rates of an R-P arm in other units; a swapped pair of units is refused.
    let rates: JointRates<Rp> = serde_json::from_str(
        r#"{"joints": "serde::Rp", "components": [{"value": 90, "unit": "deg/s"}, {"value": 5, "unit": "cm/s"}]}"#,
    )
    .unwrap();
    assert!((rates.get::<1>().si() - 0.05).abs() < 1e-15);
    let err = serde_json::from_str::<JointRates<Rp>>(
        r#"{"joints": "serde::Rp", "components": [{"value": 5, "unit": "cm/s"}, {"value": 90, "unit": "deg/s"}]}"#,
    )
    .unwrap_err();
    assert!(err.to_string().contains("component 0"), "{err}");
    assert!(serde_json::from_str::<JointRates<Rp>>(
        r#"{"joints": "serde::Rp", "components": [{"value": 1, "unit": "rad/s"}]}"#
    )
    .is_err());
    let _: Quantity<Velocity> = rates.get::<1>();
}

#[test]
fn jacobians_round_trip_entry_by_entry() {
    let chain = catalogue::scara(0.7 * m, 0.45 * m).unwrap();
    let q = JointPositions::<Scara>::from_si_array([0.37, -0.81, 1.23, 0.2]);
    let j = chain.jacobian::<0>(&q).unwrap();
    let text = serde_json::to_string(&j).unwrap();
    // The Jacobian says where it lives: twists of the SCARA's base, its joint space.
    let value: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(value["row_frame"], "kinestat::catalogue::Scara link 0");
    assert_eq!(value["column_joints"], "kinestat::catalogue::Scara");
    // Linear rows: m/s per rad/s (m) for the revolute joints, m/s per m/s (1) for the
    // slider; angular rows: rad/s per rad/s (1), rad/s per m/s (1/m).
    let units = |r: usize| -> Vec<String> {
        (0..4)
            .map(|c| value["rows"][r][c]["unit"].as_str().unwrap().to_owned())
            .collect()
    };
    assert_eq!(units(0), ["m", "m", "m", ""]);
    assert_eq!(units(5), ["", "", "", "1/m"]);
    let back: kinestat::Matrix<_, _, _> = serde_json::from_str(&text).unwrap();
    assert_eq!(back, j);
    // Entry (0, 0) written in s instead of m is refused, naming the entry.
    let wrong = text.replacen(r#""unit":"m""#, r#""unit":"s""#, 1);
    let err = serde_json::from_str::<kinestat::Matrix<_, _, _>>(&wrong)
        .map(|back| back == j)
        .unwrap_err();
    assert!(err.to_string().contains("entry (0, 0)"), "{err}");
}

#[test]
fn metrics_are_checked_positive_definite_on_reading() {
    type Inertia = Metric<Mass, TwistShape<Link<Scara, 2>>>;
    let inertia = Inertia::from_diagonal_si([2.0, 2.0, 2.0, 0.1, 0.2, 0.3]).unwrap();
    let text = serde_json::to_string(&inertia).unwrap();
    let back: Inertia = serde_json::from_str(&text).unwrap();
    assert_eq!(back.matrix(), inertia.matrix());
    // Eq. 3.4's units: kg on the linear block, kg·m off it, kg·m² on the rotational block;
    // 0.1 kg·m² may be written as 1000 kg·cm².
    assert!(
        text.starts_with(
            r#"{"row_frame":"kinestat::catalogue::Scara link 2","column_frame":"kinestat::catalogue::Scara link 2","rows":[[{"value":2.0,"unit":"kg"}"#
        ),
        "{text}"
    );
    assert!(text.contains(r#"{"value":0.0,"unit":"kg·m"}"#), "{text}");
    let in_cm = text.replacen(
        r#"{"value":0.1,"unit":"kg·m²"}"#,
        r#"{"value":1000,"unit":"kg·cm^2"}"#,
        1,
    );
    assert_ne!(in_cm, text);
    let back: Inertia = serde_json::from_str(&in_cm).unwrap();
    assert!(
        (back.matrix().as_si() - inertia.matrix().as_si())
            .abs()
            .max()
            < 1e-15
    );
    // A negative mass is not a metric.
    let negative = text.replacen(r#"{"value":2.0"#, r#"{"value":-2.0"#, 1);
    assert_ne!(negative, text);
    let err = serde_json::from_str::<Inertia>(&negative)
        .map(|_| ())
        .unwrap_err();
    assert!(err.to_string().contains("not a metric"), "{err}");
}

#[test]
fn dh_tables_read_in_any_units_and_are_checked_against_the_joint_list() {
    // Table A.4 (planar RRR) written in millimetres and degrees.
    let table = r#"{"convention": "standard", "rows": [
        {"kind": "revolute", "d": {"value": 0, "unit": "mm"}, "a": {"value": 700, "unit": "mm"},
         "theta": {"value": 0, "unit": "deg"}, "alpha": {"value": 0, "unit": "deg"}},
        {"kind": "revolute", "d": {"value": 0, "unit": "mm"}, "a": {"value": 450, "unit": "mm"},
         "theta": {"value": 0, "unit": "deg"}, "alpha": {"value": 0, "unit": "deg"}},
        {"kind": "revolute", "d": {"value": 0, "unit": "m"}, "a": {"value": 0, "unit": "m"},
         "theta": {"value": 0, "unit": "rad"}, "alpha": {"value": 0, "unit": "rad"}}]}"#;
    let read: SerialChain<PlanarRrr> = serde_json::from_str(table).unwrap();
    let built = catalogue::planar_rrr(0.7 * m, 0.45 * m).unwrap();
    let q = JointPositions::<PlanarRrr>::from_si_array([0.37, -0.81, 1.23]);
    let (a, b) = (
        read.jacobian::<0>(&q).unwrap(),
        built.jacobian::<0>(&q).unwrap(),
    );
    assert!((a - b).as_si().abs().max() < 1e-12);

    // The UR5 round-trips, and reads back with the same forward kinematics.
    let ur5 = catalogue::ur5();
    let text = serde_json::to_string(&ur5).unwrap();
    assert!(
        text.starts_with(r#"{"robot":"kinestat::catalogue::Ur5","convention":"standard","rows":[{"kind":"revolute""#),
        "{text}"
    );
    let back: SerialChain<Ur5> = serde_json::from_str(&text).unwrap();
    assert_eq!(back.rows(), ur5.rows());

    // The wrong joint list: a prismatic row where the list says revolute, and a row too few.
    // (The robot's name is left out here: a bare description reads into any robot.)
    kinestat::robot!(R4: (Revolute, Revolute, Revolute, Revolute));
    kinestat::robot!(ThreeR: Rrr);
    let scara = serde_json::to_string(&catalogue::scara(0.7 * m, 0.45 * m).unwrap()).unwrap();
    let rrrp = scara.replacen(r#""robot":"kinestat::catalogue::Scara","#, "", 1);
    assert_ne!(rrrp, scara);
    let err = serde_json::from_str::<SerialChain<R4>>(&rrrp)
        .map(|_| ())
        .unwrap_err();
    assert!(
        err.to_string().contains("joint 4 is declared Revolute"),
        "{err}"
    );
    let err = serde_json::from_str::<SerialChain<ThreeR>>(&rrrp)
        .map(|_| ())
        .unwrap_err();
    assert!(err.to_string().contains("4 rows"), "{err}");
    // A chain that names its robot reads into that robot only.
    let err = serde_json::from_str::<SerialChain<Rrrp2>>(&scara)
        .map(|_| ())
        .unwrap_err();
    assert!(
        err.to_string()
            .contains(r#"written in robot "kinestat::catalogue::Scara", read as robot "kinestat::catalogue::Rrrp2""#),
        "{err}"
    );
    // A length where an angle belongs.
    let bad = table.replacen(
        r#""theta": {"value": 0, "unit": "deg"}"#,
        r#""theta": {"value": 0, "unit": "mm"}"#,
        1,
    );
    assert!(serde_json::from_str::<SerialChain<PlanarRrr>>(&bad).is_err());
}

/// Issue 11, item 4: data records its frame (with the robot) and joint space by name, and
/// reading it into another frame, another robot's frame or another robot's joint space is an
/// error, whatever the units.
#[test]
fn data_read_into_another_frame_or_robot_is_refused() {
    let v = Twist::<Base<Scara>>::from_si_array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6]);
    let text = serde_json::to_string(&v).unwrap();
    // Another link of the same robot.
    let err = serde_json::from_str::<Twist<Link<Scara, 2>>>(&text).unwrap_err();
    assert!(
        err.to_string()
            .contains(r#"written in frame "kinestat::catalogue::Scara link 0", read as frame "kinestat::catalogue::Scara link 2""#),
        "{err}"
    );
    // The same link of another robot with the same joints.
    let err = serde_json::from_str::<Twist<Base<Rrrp2>>>(&text).unwrap_err();
    assert!(
        err.to_string()
            .contains(r#"read as frame "kinestat::catalogue::Rrrp2 link 0""#),
        "{err}"
    );
    // A user frame.
    kinestat::frame!(World);
    assert!(serde_json::from_str::<Twist<World>>(&text).is_err());
    // Data without its frame is refused by a framed type.
    let bare = r#"[{"value":1,"unit":"m/s"},{"value":0,"unit":"m/s"},{"value":0,"unit":"m/s"},
                   {"value":0,"unit":"rad/s"},{"value":0,"unit":"rad/s"},{"value":0,"unit":"rad/s"}]"#;
    assert!(serde_json::from_str::<Twist<World>>(bare).is_err());
    // A wrench written in World comes back in World only.
    let w = Wrench::<World>::from_si_array([1.0, 0.0, 0.0, 0.0, 0.0, 2.0]);
    let text = serde_json::to_string(&w).unwrap();
    assert_eq!(serde_json::from_str::<Wrench<World>>(&text).unwrap(), w);
    assert!(serde_json::from_str::<Wrench<Base<Scara>>>(&text).is_err());

    // Joint rates of the SCARA are not those of the RRRP-2, though both are (R, R, R, P).
    let rates = JointRates::<Scara>::from_si_array([0.1, 0.2, 0.3, 0.4]);
    let text = serde_json::to_string(&rates).unwrap();
    assert!(
        text.starts_with(r#"{"joints":"kinestat::catalogue::Scara","components":"#),
        "{text}"
    );
    assert_eq!(
        serde_json::from_str::<JointRates<Scara>>(&text).unwrap(),
        rates
    );
    let err = serde_json::from_str::<JointRates<Rrrp2>>(&text).unwrap_err();
    assert!(
        err.to_string()
            .contains(r#"written in joints "kinestat::catalogue::Scara", read as joints "kinestat::catalogue::Rrrp2""#),
        "{err}"
    );

    // A Jacobian of one arm does not read as another's, by frame or by joint space.
    let q = JointPositions::<Scara>::from_si_array([0.37, -0.81, 1.23, 0.2]);
    let j = catalogue::scara(0.7 * m, 0.45 * m)
        .unwrap()
        .jacobian::<2>(&q)
        .unwrap();
    let text = serde_json::to_string(&j).unwrap();
    let back = serde_json::from_str::<Jacobian<Scara, Link<Scara, 2>>>(&text).unwrap();
    assert!((back - j).as_si().abs().max() < 1e-15);
    let err = serde_json::from_str::<Jacobian<Scara, Link<Scara, 0>>>(&text).unwrap_err();
    assert!(err.to_string().contains("row frame"), "{err}");
    let err = serde_json::from_str::<Jacobian<Rrrp2, Link<Scara, 2>>>(&text).unwrap_err();
    assert!(err.to_string().contains("column joints"), "{err}");
}

/// Issue 11, item 4: a revolute joint's position is an angle, written `rad` (a prismatic one's
/// in m), and an angle in degrees reads back.
#[test]
fn joint_angles_are_written_in_radians() {
    let q = JointPositions::<Scara>::from_si_array([0.5, -0.25, 1.0, 0.2]);
    let text = serde_json::to_string(&q).unwrap();
    let value: serde_json::Value = serde_json::from_str(&text).unwrap();
    let units: Vec<&str> = (0..4)
        .map(|i| value["components"][i]["unit"].as_str().unwrap())
        .collect();
    assert_eq!(units, ["rad", "rad", "rad", "m"]);
    let in_degrees = r#"{"joints": "kinestat::catalogue::Scara", "components": [
        {"value": 90, "unit": "deg"}, {"value": 0, "unit": "rad"},
        {"value": 0, "unit": "rad"}, {"value": 200, "unit": "mm"}]}"#;
    let back: JointPositions<Scara> = serde_json::from_str(in_degrees).unwrap();
    assert!((back.to_si_array()[0] - core::f64::consts::FRAC_PI_2).abs() < 1e-15);
    assert!((back.to_si_array()[3] - 0.2).abs() < 1e-15);
    // An angle where a length belongs is refused.
    let wrong = in_degrees.replacen(
        r#"{"value": 200, "unit": "mm"}"#,
        r#"{"value": 1, "unit": "rad"}"#,
        1,
    );
    assert!(serde_json::from_str::<JointPositions<Scara>>(&wrong).is_err());
}

/// A dimensionless component is written as an angle (`rad`) only where the space says it is
/// one — a revolute joint's position — and as a plain number in an untagged space.
#[test]
fn only_angles_are_written_in_radians() {
    type Mixed = kinestat::shape![kinestat::dimension::Dimensionless, Length];
    let plain =
        kinestat::Vector::<kinestat::dimension::Dimensionless, Mixed>::from_si_array([0.5, 2.0]);
    let text = serde_json::to_string(&plain).unwrap();
    assert!(!text.contains("rad"), "{text}");
    let q = JointPositions::<Rp>::from_si_array([0.5, 2.0]);
    let text = serde_json::to_string(&q).unwrap();
    assert!(text.contains(r#"{"value":0.5,"unit":"rad"}"#), "{text}");
}

/// Which components are angles is the joint's kind, not the component's dimension: the
/// gradient of a length along the joints of the RP arm, `∂ℓ/∂q` (a covector of the joint
/// space: m per rad, m per m), has a dimensionless component at the prismatic joint, and it
/// is a plain number, not radians.
#[test]
fn a_dimensionless_component_at_a_prismatic_joint_is_not_an_angle() {
    use kinestat::robot::Joints;
    use kinestat::space::Dual;
    let gradient = kinestat::Vector::<Length, Dual<Joints<Rp>>>::from_si_array([0.3, 0.8]);
    let text = serde_json::to_string(&gradient).unwrap();
    let value: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(value["components"][0]["unit"], "m", "{text}");
    assert!(!text.contains("rad"), "{text}");
    let back: kinestat::Vector<Length, Dual<Joints<Rp>>> = serde_json::from_str(&text).unwrap();
    assert_eq!(back.to_si_array(), [0.3, 0.8]);
}

/// A matrix tagged on one side only — twists of a frame by an untagged uniform space, the
/// columns of a screw basis — reads back as written: its frame is kept and checked, its
/// untagged side has none.
#[test]
fn a_matrix_tagged_on_one_side_round_trips() {
    use kinestat::space::UniformShape;
    use kinestat::typelevel::MatrixStorage;
    kinestat::frame!(Ground);
    type Basis<F> = kinestat::Matrix<Velocity, TwistShape<F>, UniformShape<2>>;
    let numbers: Vec<f64> = (0..12).map(|k| 0.25 * k as f64 - 1.0).collect();
    let basis = Basis::<Ground>::from_si(MatrixStorage::from_column_slice(&numbers));
    let text = serde_json::to_string(&basis).unwrap();
    assert!(text.contains("Ground"), "{text}");
    let back: Basis<Ground> = serde_json::from_str(&text).unwrap();
    assert_eq!(back, basis);
    kinestat::frame!(Elsewhere);
    assert!(serde_json::from_str::<Basis<Elsewhere>>(&text).is_err());
}

/// Bare numbers where quantities are expected: the error says what was expected, in the
/// user's terms (it named the internal struct `Written` before).
#[test]
fn bare_numbers_where_quantities_are_expected_say_what_was_expected() {
    let err = serde_json::from_str::<Quantity<Length>>("0.25").unwrap_err();
    let text = err.to_string();
    assert!(
        text.contains(
            r#"expected a quantity with its unit, such as {"value": 0.25, "unit": "m/s"}"#
        ),
        "{text}"
    );
    assert!(!text.contains("Written"), "{text}");
    let err = serde_json::from_str::<Twist<Base<Scara>>>(
        r#"{"frame": "kinestat::catalogue::Scara link 0", "components": [0.1, 0, 0, 0, 0, 1.5]}"#,
    )
    .unwrap_err();
    assert!(
        err.to_string().contains("a quantity with its unit"),
        "{err}"
    );
    let err = serde_json::from_str::<Quantity<Length>>(r#"{"value": 1, "unit": "m", "unit": "m"}"#)
        .unwrap_err();
    assert!(err.to_string().contains("given twice"), "{err}");
    let err = serde_json::from_str::<Quantity<Length>>(r#"{"value": 1, "value": 2, "unit": "m"}"#)
        .unwrap_err();
    assert!(
        err.to_string().contains("field `value` given twice"),
        "{err}"
    );
    let err =
        serde_json::from_str::<Quantity<Length>>(r#"{"value": 1, "units": "m"}"#).unwrap_err();
    assert!(err.to_string().contains("unknown field `units`"), "{err}");
}

/// Issue 26's hole, and issue 25's limits: a chain written and read back keeps its tool and
/// its joint limits (the Panda's flange, 0.107 m beyond frame 7, was lost with `Ok`).
#[test]
fn a_chain_keeps_its_tool_and_limits_through_serde() {
    use kinestat::catalogue::Panda;
    use kinestat::nalgebra::{Isometry3, UnitQuaternion, Vector3};
    let flange = Isometry3::from_parts(
        Vector3::new(0.0, 0.0, 0.107).into(),
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), -0.785),
    );
    let panda = catalogue::panda().with_tool(flange).unwrap();
    let text = serde_json::to_string(&panda).unwrap();
    let back: SerialChain<Panda> = serde_json::from_str(&text).unwrap();
    let q = JointPositions::<Panda>::from_si_array([0.3, -0.7, 0.5, -1.9, 0.4, 1.6, -0.8]);
    let (a, b) = (panda.tool_pose(&q).unwrap(), back.tool_pose(&q).unwrap());
    assert!((a.translation.vector - b.translation.vector).norm() < 1e-15);
    assert!(a.rotation.angle_to(&b.rotation) < 1e-15);
    assert_eq!(back.limits(), panda.limits());
    // A chain without a tool or limits writes neither.
    let scara = catalogue::scara(0.4 * m, 0.3 * m).unwrap();
    let plain = serde_json::to_string(&scara).unwrap();
    assert!(
        !plain.contains("tool") && !plain.contains("limits"),
        "{plain}"
    );
    // Unlimited joints are written as null, and read back as unlimited.
    let ur5: SerialChain<Ur5> = catalogue::ur5();
    let mut value: serde_json::Value = serde_json::to_value(&ur5).unwrap();
    value["limits"]["lower"][0] = serde_json::Value::Null;
    let read: SerialChain<Ur5> = serde_json::from_value(value.clone()).unwrap();
    assert_eq!(read.limits().lower().as_si_slice()[0], f64::NEG_INFINITY);
    // A rotation that is not a unit quaternion, or limits out of order, are errors.
    let mut bad = serde_json::to_value(&panda).unwrap();
    bad["tool"]["rotation_wxyz"] = serde_json::json!([2.0, 0.0, 0.0, 0.0]);
    let err = serde_json::from_value::<SerialChain<Panda>>(bad).unwrap_err();
    assert!(err.to_string().contains("not a unit quaternion"), "{err}");
    value["limits"]["upper"][1] = serde_json::json!(-10.0);
    let err = serde_json::from_value::<SerialChain<Ur5>>(value).unwrap_err();
    assert!(err.to_string().contains("joint 2"), "{err}");
}

/// Issue 26: two robots of one name (a user's `Scara` and the catalogue's) and a hand-written
/// tag that calls itself "Scara link 2" do not read each other's data: the written identity is
/// the type's path, not its name.
#[test]
fn robots_and_frames_of_one_name_do_not_read_each_others_data() {
    mod mine {
        kinestat::robot!(pub Scara: kinestat::joint::Rrrp);
    }
    let theirs = JointRates::<Scara>::from_si_array([0.1, 0.2, 0.3, 0.4]);
    let text = serde_json::to_string(&theirs).unwrap();
    let err = serde_json::from_str::<JointRates<mine::Scara>>(&text).unwrap_err();
    assert!(
        err.to_string().contains(
            "serde::robots_and_frames_of_one_name_do_not_read_each_others_data::mine::Scara"
        ),
        "{err}"
    );
    // Their names are equal, and print so.
    assert_eq!(
        <mine::Scara as kinestat::robot::Robot>::NAME,
        <Scara as kinestat::robot::Robot>::NAME
    );
    let twist = Twist::<Link<Scara, 2>>::from_si_array([0.1, 0.0, 0.0, 0.0, 0.0, 1.5]);
    let text = serde_json::to_string(&twist).unwrap();
    assert!(serde_json::from_str::<Twist<Link<mine::Scara, 2>>>(&text).is_err());
    // A tag of one's own named as the catalogue's link frame.
    enum Impostor {}
    impl kinestat::space::Tag for Impostor {
        fn write_name(out: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
            out.write_str("Scara link 2")
        }
    }
    impl kinestat::frame::Frame for Impostor {}
    let forged = serde_json::to_string(&Twist::<Impostor>::from_si_array([1.0; 6])).unwrap();
    let err = serde_json::from_str::<Twist<Link<Scara, 2>>>(&forged).unwrap_err();
    assert!(err.to_string().contains("Impostor"), "{err}");
    // Its own data it reads.
    assert!(serde_json::from_str::<Twist<Impostor>>(&forged).is_ok());
}
