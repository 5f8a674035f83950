//! Quantities read from text and written in chosen units.

use kinestat::dimension::{
    Acceleration, Angle, AngularVelocity, Dimensionless, Length, MomentOfInertia, Torque, Velocity,
};
use kinestat::parse::{parse_unit, ParseError};
use kinestat::Quantity;
use proptest::prelude::*;

fn si<D: kinestat::Dimension>(text: &str) -> f64 {
    text.parse::<Quantity<D>>().unwrap().si()
}

#[test]
fn reads_named_units_and_expressions() {
    assert!((si::<Velocity>("12.5 mm/s") - 0.0125).abs() < 1e-15);
    assert!((si::<Angle>("90 deg") - core::f64::consts::FRAC_PI_2).abs() < 1e-15);
    assert!((si::<Angle>("90°") - core::f64::consts::FRAC_PI_2).abs() < 1e-15);
    assert!((si::<AngularVelocity>("60 rpm") - core::f64::consts::TAU).abs() < 1e-12);
    assert!((si::<Torque>("2 N·m") - 2.0).abs() < 1e-15);
    assert!((si::<Torque>("1 lbf*ft") - 1.355_817_948_331_400_4).abs() < 1e-12);
    assert!((si::<Acceleration>("9.81 m/s²") - 9.81).abs() < 1e-15);
    assert!((si::<Acceleration>("9.81 m/s^2") - 9.81).abs() < 1e-15);
    assert!((si::<MomentOfInertia>("3 kg m^2") - 3.0).abs() < 1e-15);
    assert!((si::<AngularVelocity>("2 1/s") - 2.0).abs() < 1e-15);
    assert!((si::<Length>("-1.5e3 mm") + 1.5).abs() < 1e-12);
    assert!((si::<Dimensionless>("0.25") - 0.25).abs() < 1e-15);
    assert_eq!(parse_unit("N·m").unwrap().1, [2, 1, -2, 0, 0, 0, 0]);
}

#[test]
fn errors_say_what_is_wrong() {
    assert_eq!(
        "".parse::<Quantity<Length>>().unwrap_err(),
        ParseError::Empty
    );
    assert!(matches!(
        "abc m".parse::<Quantity<Length>>(),
        Err(ParseError::Number(_))
    ));
    assert_eq!(
        "3 furlong".parse::<Quantity<Length>>().unwrap_err(),
        ParseError::UnknownUnit("furlong".into())
    );
    assert!(matches!(
        "3 m/".parse::<Quantity<Length>>(),
        Err(ParseError::Syntax(_))
    ));
    assert!(matches!(
        "3 m^x".parse::<Quantity<Length>>(),
        Err(ParseError::Syntax(_))
    ));
    let err = "3 s".parse::<Quantity<Length>>().unwrap_err();
    assert_eq!(err.to_string(), "\"s\" has dimension s, expected m");
    assert!("inf m".parse::<Quantity<Length>>().is_err());
    assert!((0.5 * kinestat::units::m).format_in("s").is_err());
}

#[test]
fn writes_in_chosen_units() {
    let v: Quantity<Velocity> = "0.25 m/s".parse().unwrap();
    assert_eq!(v.format_in("mm/s").unwrap(), "250 mm/s");
    let w: Quantity<AngularVelocity> = "3.141592653589793 rad/s".parse().unwrap();
    assert_eq!(w.format_in("deg/s").unwrap(), "180 deg/s");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1000))]
    /// Writing in a unit and reading back gives the same quantity.
    #[test]
    fn round_trip(value in -1e6f64..1e6, unit in proptest::sample::select(vec!["m/s", "mm/s", "cm/min", "ft/s", "km/h", "in/min"])) {
        let q = Quantity::<Velocity>::from_si(value);
        let back: Quantity<Velocity> = q.format_in(unit).unwrap().parse().unwrap();
        prop_assert!((back.si() - value).abs() <= 1e-12 * value.abs().max(1e-300));
    }
}

/// Found by the `quantity` fuzz target: `g^-117` is 1e351 kg⁻¹¹⁷, beyond `f64`; it used to
/// parse to an infinite factor. Also a finite number that overflows once in SI.
#[test]
fn units_and_values_beyond_f64_are_out_of_range_errors() {
    use kinestat::dimension::{Dimensionless, Length};
    use kinestat::parse::{parse_unit, ParseError};
    use kinestat::Quantity;
    assert!(matches!(
        parse_unit("g^-117"),
        Err(ParseError::OutOfRange(_))
    ));
    assert!(matches!(
        parse_unit("g^117"),
        Err(ParseError::OutOfRange(_))
    ));
    // Exponent sums that overflow `i32` (the fuzzer's `Ω^-911111111`), and `i32::MIN`.
    assert!(matches!(
        parse_unit("Ω^-911111111"),
        Err(ParseError::OutOfRange(_))
    ));
    assert!(matches!(
        parse_unit("1/m^-2147483648"),
        Err(ParseError::OutOfRange(_))
    ));
    assert!(matches!(
        "1e308 km".parse::<Quantity<Length>>(),
        Err(ParseError::OutOfRange(_))
    ));
    assert!(matches!(
        "1 g^-117 kg^117".parse::<Quantity<Dimensionless>>(),
        Err(ParseError::OutOfRange(_))
    ));
    let big: Quantity<Length> = "1e307 m".parse().unwrap();
    assert!(matches!(
        big.format_in("um"),
        Err(ParseError::OutOfRange(_))
    ));
    let back: Quantity<Length> = big.format_in("km").unwrap().parse().unwrap();
    assert!((back.si() - 1e307).abs() <= 1e-12 * 1e307);
}
