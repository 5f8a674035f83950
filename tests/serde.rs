//! serde (feature `serde`): units written explicitly, checked on reading.
#![cfg(feature = "serde")]

use kinestat::catalogue;
use kinestat::chain::SerialChain;
use kinestat::dimension::{Length, Mass, Velocity};
use kinestat::frame::{Base, Link};
use kinestat::joint::{JointPositions, JointRates, Prismatic, Revolute, Rrr, Rrrp};
use kinestat::screw::{Twist, TwistShape};
use kinestat::units::m;
use kinestat::{Metric, Quantity};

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
    let v = Twist::<Base>::from_si_array([0.1, 0.0, 0.0, 0.0, 0.0, 1.5]);
    let text = serde_json::to_string(&v).unwrap();
    assert!(text.starts_with(r#"[{"value":0.1,"unit":"m/s"}"#), "{text}");
    assert!(text.ends_with(r#"{"value":1.5,"unit":"rad/s"}]"#), "{text}");
    let back: Twist<Base> = serde_json::from_str(&text).unwrap();
    assert_eq!(back, v);
    // Joint rates of an R-P arm in other units; a swapped pair of units is refused.
    type Rp = (Revolute, Prismatic);
    let rates: JointRates<Rp> =
        serde_json::from_str(r#"[{"value": 90, "unit": "deg/s"}, {"value": 5, "unit": "cm/s"}]"#)
            .unwrap();
    assert!((rates.get::<1>().si() - 0.05).abs() < 1e-15);
    let err = serde_json::from_str::<JointRates<Rp>>(
        r#"[{"value": 5, "unit": "cm/s"}, {"value": 90, "unit": "deg/s"}]"#,
    )
    .unwrap_err();
    assert!(err.to_string().contains("component 0"), "{err}");
    assert!(serde_json::from_str::<JointRates<Rp>>(r#"[{"value": 1, "unit": "rad/s"}]"#).is_err());
    let _: Quantity<Velocity> = rates.get::<1>();
}

#[test]
fn jacobians_round_trip_entry_by_entry() {
    let chain = catalogue::scara(0.7 * m, 0.45 * m).unwrap();
    let q = JointPositions::<Rrrp>::from_si_array([0.37, -0.81, 1.23, 0.2]);
    let j = chain.jacobian::<0>(&q).unwrap();
    let text = serde_json::to_string(&j).unwrap();
    // Linear rows: m/s per rad/s (m) for the revolute joints, m/s per m/s (1) for the
    // slider; angular rows: rad/s per rad/s (1), rad/s per m/s (1/m).
    let value: serde_json::Value = serde_json::from_str(&text).unwrap();
    let units = |r: usize| -> Vec<String> {
        (0..4)
            .map(|c| value[r][c]["unit"].as_str().unwrap().to_owned())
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
    type Inertia = Metric<Mass, TwistShape<Link<2>>>;
    let inertia = Inertia::from_diagonal_si([2.0, 2.0, 2.0, 0.1, 0.2, 0.3]).unwrap();
    let text = serde_json::to_string(&inertia).unwrap();
    let back: Inertia = serde_json::from_str(&text).unwrap();
    assert_eq!(back.matrix(), inertia.matrix());
    // Eq. 3.4's units: kg on the linear block, kg·m off it, kg·m² on the rotational block;
    // 0.1 kg·m² may be written as 1000 kg·cm².
    assert!(text.starts_with(r#"[[{"value":2.0,"unit":"kg"}"#), "{text}");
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
    let read: SerialChain<Rrr> = serde_json::from_str(table).unwrap();
    let built = catalogue::planar_rrr(0.7 * m, 0.45 * m).unwrap();
    let q = JointPositions::<Rrr>::from_si_array([0.37, -0.81, 1.23]);
    let (a, b) = (
        read.jacobian::<0>(&q).unwrap(),
        built.jacobian::<0>(&q).unwrap(),
    );
    assert!((a - b).as_si().abs().max() < 1e-12);

    // The UR5 round-trips, and reads back with the same forward kinematics.
    let ur5 = catalogue::ur5();
    let text = serde_json::to_string(&ur5).unwrap();
    assert!(
        text.starts_with(r#"{"convention":"standard","rows":[{"kind":"revolute""#),
        "{text}"
    );
    let back: SerialChain<kinestat::joint::R6> = serde_json::from_str(&text).unwrap();
    assert_eq!(back.rows(), ur5.rows());

    // The wrong joint list: a prismatic row where the list says revolute, and a row too few.
    let rrrp = serde_json::to_string(&catalogue::scara(0.7 * m, 0.45 * m).unwrap()).unwrap();
    type R4 = (Revolute, Revolute, Revolute, Revolute);
    let err = serde_json::from_str::<SerialChain<R4>>(&rrrp)
        .map(|_| ())
        .unwrap_err();
    assert!(
        err.to_string().contains("joint 4 is declared Revolute"),
        "{err}"
    );
    let err = serde_json::from_str::<SerialChain<Rrr>>(&rrrp)
        .map(|_| ())
        .unwrap_err();
    assert!(err.to_string().contains("4 rows"), "{err}");
    // A length where an angle belongs.
    let bad = table.replacen(
        r#""theta": {"value": 0, "unit": "deg"}"#,
        r#""theta": {"value": 0, "unit": "mm"}"#,
        1,
    );
    assert!(serde_json::from_str::<SerialChain<Rrr>>(&bad).is_err());
}
