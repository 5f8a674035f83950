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

/// Every named unit is its SI definition: a prefixed unit is its prefix times the unit, and
/// a derived unit is the expression that defines it (W = J/s, Ω = V/A, S = A/V, …) — the
/// same dimension, and the factor times the prefix.
#[test]
fn named_units_are_their_si_definitions() {
    let same = |name: &str, prefix: f64, definition: &str| {
        let (a, b) = (parse_unit(name).unwrap(), parse_unit(definition).unwrap());
        assert_eq!(a.1, b.1, "{name} against {definition}");
        let expected = prefix * b.0;
        assert!(
            (a.0 - expected).abs() <= 1e-15 * expected,
            "{name}: {} against {expected}",
            a.0
        );
    };
    for (name, prefix, definition) in [
        ("kN", 1e3, "N"),
        ("N", 1.0, "kg*m/s^2"),
        ("J", 1.0, "N*m"),
        ("W", 1.0, "J/s"),
        ("kW", 1e3, "J/s"),
        ("Pa", 1.0, "N/m^2"),
        ("A", 1.0, "C/s"),
        ("mA", 1e-3, "A"),
        ("V", 1.0, "W/A"),
        ("Ohm", 1.0, "V/A"),
        ("Ω", 1.0, "V/A"),
        ("kOhm", 1e3, "V/A"),
        ("S", 1.0, "A/V"),
        ("mS", 1e-3, "A/V"),
        ("uS", 1e-6, "A/V"),
        ("µS", 1e-6, "A/V"),
        ("Hz", 1.0, "1/s"),
        ("kHz", 1e3, "1/s"),
        ("rpm", 1.0, "rev/min"),
        ("°", 1.0, "deg"),
        ("g", 1e-3, "kg"),
    ] {
        same(name, prefix, definition);
    }
}

/// Numbers with negative and positive exponents (`1e-3`, `2.5E+2`) are read whole.
#[test]
fn reads_numbers_with_signed_exponents() {
    assert!((si::<Length>("1e-3 m") - 1e-3).abs() < 1e-18);
    assert!((si::<Length>("2.5E+2 mm") - 0.25).abs() < 1e-15);
    assert!((si::<Length>("4e2mm") - 0.4).abs() < 1e-15);
}

/// A quantity printed in SI reads back as itself, in every dimension that has a named
/// symbol (N·s, N·m·s, N/m, N·s/m, Pa, C, V, Ω, S, rad/s², …): the symbols written are the
/// dimension's, so the dimension survives the round trip, and they are the named ones.
#[test]
fn printed_quantities_read_back_with_their_named_symbols() {
    use kinestat::dimension::*;
    fn round_trip<D: kinestat::Dimension>(symbol: &str) {
        let q = Quantity::<D>::from_si(2.5);
        let text = q.to_string();
        assert!(
            text.ends_with(symbol),
            "{text} should be written in {symbol}"
        );
        assert_eq!(text.parse::<Quantity<D>>().unwrap().si(), 2.5, "{text}");
    }
    round_trip::<AngularVelocity>("rad/s");
    round_trip::<AngularAcceleration>("rad/s²");
    round_trip::<Velocity>("m/s");
    round_trip::<Acceleration>("m/s²");
    round_trip::<Force>("N");
    round_trip::<Torque>("N·m");
    round_trip::<Power>("W");
    round_trip::<Momentum>("N·s");
    round_trip::<AngularMomentum>("N·m·s");
    round_trip::<Pressure>("Pa");
    round_trip::<Prod<Force, InverseLength>>("N/m");
    round_trip::<Quot<Momentum, Length>>("N·s/m");
    round_trip::<Charge>("C");
    round_trip::<Voltage>("V");
    round_trip::<Resistance>("Ω");
    round_trip::<Conductance>("S");
}

/// Dimensions without a named symbol are written in the general form and read back as
/// themselves: the mirrors of the named ones (m·s is not m/s, kg·m·s² is not N), so that no
/// named symbol is ever written for a dimension it does not denote.
#[test]
fn unnamed_dimensions_round_trip_in_the_general_form() {
    use kinestat::dimension::*;
    fn round_trip<D: kinestat::Dimension>() -> String {
        let q = Quantity::<D>::from_si(2.5);
        let text = q.to_string();
        assert_eq!(text.parse::<Quantity<D>>().unwrap().si(), 2.5, "{text}");
        text
    }
    type Squared<D> = Prod<D, D>;
    let written = [
        round_trip::<Squared<Time>>(),
        round_trip::<Prod<Length, Time>>(),
        round_trip::<Prod<Length, Squared<Time>>>(),
        round_trip::<Prod<Prod<Mass, Length>, Squared<Time>>>(),
        round_trip::<Prod<Prod<Mass, Squared<Length>>, Squared<Time>>>(),
        round_trip::<Prod<Prod<Mass, Squared<Length>>, Prod<Time, Squared<Time>>>>(),
    ];
    for text in written {
        assert!(!text.contains('/'), "{text}: nothing is divided here");
    }
}
