//! serde (feature `serde`): units written explicitly, checked on reading.
#![cfg(feature = "serde")]

use kinestat::dimension::{Length, Velocity};
use kinestat::frame::Base;
use kinestat::joint::{JointRates, Prismatic, Revolute};
use kinestat::screw::Twist;
use kinestat::Quantity;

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
