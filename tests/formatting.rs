//! Quantities, vectors and matrices print with the standard format options, and by default in
//! a form a person reads: the shortest decimals that read back to the same number, in plain
//! notation from 1e-4 to 1e16 and in scientific notation outside — the rule of Python's
//! `repr` for floats — never seventeen zeros before the digits.

use kinestat::catalogue::Scara;
use kinestat::dimension::{Length, Velocity};
use kinestat::robot::{Base, JointRates};
use kinestat::screw::Twist;
use kinestat::units::{m, mm, rad, s, symbol, N};
use kinestat::{Coordinates, Quantity};
use proptest::prelude::*;

#[test]
fn the_default_is_plain_decimals_where_they_are_short() {
    assert_eq!((1.5 * m / s).to_string(), "1.5 m/s");
    assert_eq!((0.0 * m).to_string(), "0 m");
    assert_eq!((-2.0 * N).to_string(), "-2 N");
    assert_eq!((1e-4 * m).to_string(), "0.0001 m");
    assert_eq!((123_456_789.25 * m).to_string(), "123456789.25 m");
    assert_eq!((9.999e15 * m).to_string(), "9999000000000000 m");
}

/// The value the issue reported as `0.00000000000000001908… rad/s`.
#[test]
fn very_small_and_very_large_values_are_scientific() {
    assert_eq!((1.908e-17 * rad / s).to_string(), "1.908e-17 rad/s");
    assert_eq!((9.99e-5 * m).to_string(), "9.99e-5 m");
    assert_eq!((1e16 * m).to_string(), "1e16 m");
    assert_eq!((-3.5e300 * N).to_string(), "-3.5e300 N");
    assert_eq!(
        (f64::MIN_POSITIVE * m).to_string(),
        "2.2250738585072014e-308 m"
    );
}

#[test]
fn non_finite_values_print_as_rust_prints_them() {
    assert_eq!(
        Quantity::<Length>::from_si(f64::INFINITY).to_string(),
        "inf m"
    );
    assert_eq!(Quantity::<Length>::from_si(f64::NAN).to_string(), "NaN m");
}

#[test]
fn precision_sign_width_fill_and_alignment_apply() {
    let q = 2.0 / 3.0 * m;
    assert_eq!(format!("{q:.3}"), "0.667 m");
    // A precision asks for fixed decimals, at any size.
    assert_eq!(format!("{:.2}", 1.908e-17 * m), "0.00 m");
    assert_eq!(format!("{:+}", 2.0 * m), "+2 m");
    assert_eq!(format!("{:+.1}", -2.0 * m), "-2.0 m");
    // Width counts characters of the number and its unit together (`²` is one).
    assert_eq!(format!("{:>9}", 9.81 * m / (s * s)), "9.81 m/s²");
    assert_eq!(format!("{:>11}", 9.81 * m / (s * s)), "  9.81 m/s²");
    assert_eq!(format!("{:<8}|", 2.0 * m), "2 m     |");
    assert_eq!(format!("{:^9}|", 2.0 * m), "   2 m   |");
    assert_eq!(format!("{:*>7}", 2.0 * m), "****2 m");
    // A width smaller than the text leaves it whole.
    assert_eq!(format!("{:2}", 12.5 * m), "12.5 m");
}

#[test]
fn scientific_notation_on_request() {
    assert_eq!(format!("{:e}", 1234.5 * m), "1.2345e3 m");
    assert_eq!(format!("{:.2e}", 1234.5 * m), "1.23e3 m");
    assert_eq!(format!("{:E}", 1234.5 * m), "1.2345E3 m");
    assert_eq!(format!("{:e}", 0.0 * m), "0e0 m");
    assert_eq!(format!("{:>12e}", 1234.5 * m), "  1.2345e3 m");
}

#[test]
fn vectors_and_matrices_format_each_entry() {
    let rates = Coordinates::from_components((1.0 * rad / s, 0.5 * m / s));
    assert_eq!(rates.to_string(), "[1 rad/s, 0.5 m/s]");
    assert_eq!(format!("{rates:.2}"), "[1.00 rad/s, 0.50 m/s]");
    assert_eq!(format!("{rates:e}"), "[1e0 rad/s, 5e-1 m/s]");
    let v = Twist::<Base<Scara>>::from_si_array([1e-20, 0.0, 0.0, 0.0, 0.0, 2.0]);
    assert_eq!(
        v.to_string(),
        "[1e-20 m/s, 0 m/s, 0 m/s, 0 rad/s, 0 rad/s, 2 rad/s]"
    );
    let q_dot = JointRates::<Scara>::from_si_array([0.1, 0.2, 0.3, 0.04]);
    assert_eq!(
        format!("{q_dot:+.1}"),
        "[+0.1 rad/s, +0.2 rad/s, +0.3 rad/s, +0.0 m/s]"
    );
    let j = kinestat::catalogue::scara(0.4 * m, 0.3 * m)
        .unwrap()
        .jacobian::<0>(&kinestat::robot::JointPositions::<Scara>::from_si_array(
            [0.0; 4],
        ))
        .unwrap();
    // ⁰J of an RRRP arm has entries of units K·Rᵢ/Cⱼ with K = m (eq. 2.6–2.8): m in the
    // linear rows at revolute joints, none at the prismatic one; none in the angular rows at
    // revolute joints, 1/m at the prismatic one. Every number in scientific notation.
    let text = format!("{j:e}");
    let rows: Vec<Vec<&str>> = text
        .lines()
        .map(|l| {
            l.strip_prefix('[')
                .and_then(|l| l.strip_suffix(']'))
                .unwrap()
                .split(", ")
                .collect()
        })
        .collect();
    assert_eq!(rows.len(), 6, "{text}");
    for (i, row) in rows.iter().enumerate() {
        assert_eq!(row.len(), 4, "{text}");
        for (j, entry) in row.iter().enumerate() {
            let mut parts = entry.splitn(2, ' ');
            let number = parts.next().unwrap();
            assert!(number.contains('e'), "{entry}");
            assert!(number.parse::<f64>().is_ok(), "{entry}");
            let expected = match (i < 3, j < 3) {
                (true, true) => Some("m"),
                (false, false) => Some("1/m"),
                _ => None,
            };
            assert_eq!(parts.next(), expected, "row {i}, column {j}: {text}");
        }
    }
}

#[test]
fn display_in_a_chosen_unit_takes_the_options_too() {
    let v = 0.25 * m / s;
    assert_eq!(format!("{}", v.display_in("mm/s").unwrap()), "250 mm/s");
    assert_eq!(format!("{:e}", v.display_in("mm/s").unwrap()), "2.5e2 mm/s");
    assert_eq!(
        format!("{:>10.1}", v.display_in("mm/s").unwrap()),
        "250.0 mm/s"
    );
    assert_eq!(
        format!("{:>12.1}", v.display_in("mm/s").unwrap()),
        "  250.0 mm/s"
    );
    // 0.0625 and 1000 are exact, so the quotient is the double nearest to 6.25e-5.
    assert_eq!(
        (0.0625 * m).display_in("km").unwrap().to_string(),
        "6.25e-5 km"
    );
    assert_eq!((1.0 * mm).display_in("mm").unwrap().to_string(), "1 mm");
}

#[test]
fn the_weighted_manipulability_prints_with_its_units() {
    use kinestat::inverse::WeightedManipulability;
    let w = WeightedManipulability::from_si(0.0015, [2, 1, 0, 0, 0, 0, 0]);
    assert_eq!(w.to_string(), "0.0015 kg·m²");
    assert_eq!(format!("{w:.1}"), "0.0 kg·m²");
    // Exponents beyond an i8 are clamped for the symbol (a product of many σ²).
    let w = WeightedManipulability::from_si(2.0, [-300, 0, 0, 0, 0, 0, 0]);
    assert_eq!(w.to_string(), "2 1/m¹²⁷");
}

#[test]
fn unit_symbols_print_without_allocating_and_compare_with_text() {
    assert_eq!(symbol([1, 0, -1, 0, 0, 0, 0]), "m/s");
    assert_eq!(symbol([2, 1, -2, 0, 0, 0, 0]), "N·m");
    assert_eq!(symbol([-3, 0, 0, 0, 0, 0, 0]), "1/m³");
    assert_eq!(symbol([12, 0, 0, 0, 0, 0, 0]), "m¹²");
    assert_eq!(symbol([120, 0, 0, 0, 0, 0, 0]), "m¹²⁰");
    assert_eq!(symbol([i8::MIN, 0, 0, 0, 0, 0, 0]), "1/m¹²⁸");
    assert_eq!(symbol([2, 1, 0, 0, 0, 0, 0]), "kg·m²");
    assert!(symbol([0; 7]).is_empty());
    assert!(!symbol([1, 0, 0, 0, 0, 0, 0]).is_empty());
    assert!(!symbol([0, 0, 0, 0, 0, 0, -1]).is_empty());
    assert_eq!(symbol([0; 7]), "");
    assert!(symbol([1, 0, 0, 0, 0, 0, 0]) != "m/s");
    assert!(symbol([1, 0, -1, 0, 0, 0, 0]) != "m");
    assert!(symbol([1, 0, -1, 0, 0, 0, 0]) != "m/s²");
}

proptest! {
    /// Whatever the value, the default form reads back to the same quantity: no digits are
    /// lost by the switch to scientific notation.
    #[test]
    fn the_default_form_reads_back_exactly(x in proptest::num::f64::NORMAL | proptest::num::f64::SUBNORMAL | proptest::num::f64::ZERO) {
        let q = Quantity::<Velocity>::from_si(x);
        let text = q.to_string();
        let back: Quantity<Velocity> = text.parse().unwrap();
        prop_assert_eq!(back.si(), x, "{}", text);
        let number = text.split(' ').next().unwrap();
        let plain = x == 0.0 || (1e-4..1e16).contains(&x.abs());
        prop_assert_eq!(number.contains('e'), !plain, "{}", text);
    }
}

/// A manipulability beyond `f64` prints the decimal form of its logarithm: the unscaled arm's
/// digits, and its exponent moved by the scaling law (Π σᵢ²(cJ) = c¹² Π σᵢ²(J), six σ).
#[test]
fn a_manipulability_beyond_f64_prints_its_digits_and_exponent() {
    use kinestat::catalogue::{self, Panda};
    use kinestat::dimension::{Mass, MomentOfInertia};
    use kinestat::robot::{Base, JointPositions, Joints};
    use kinestat::screw::TwistShape;
    use kinestat::Metric;
    let panda = catalogue::panda();
    let q = JointPositions::<Panda>::from_si_array([0.3, -0.4, 0.2, -2.0, 0.1, 1.9, 0.5]);
    let j = panda.jacobian::<0>(&q).unwrap();
    let mv =
        Metric::<Mass, TwistShape<Base<Panda>>>::from_diagonal_si([2.0, 2.0, 2.0, 0.2, 0.2, 0.2])
            .unwrap();
    let mq =
        Metric::<MomentOfInertia, Joints<Panda>>::from_diagonal_si_fn(|k| 1.0 + 0.1 * k as f64)
            .unwrap();
    let plain = j.weighted_svd(&mv, &mq).unwrap().manipulability_squared();
    let value = plain.value().unwrap();
    // 3.217e-3 → "3.217" and -3, by Rust's own formatting of the f64.
    let scientific = format!("{value:.3e}");
    let (digits, exponent) = scientific.split_once('e').unwrap();
    let exponent: i32 = exponent.parse().unwrap();
    let tiny = (j * 1e-100)
        .weighted_svd(&mv, &mq)
        .unwrap()
        .manipulability_squared();
    assert!(tiny.value().is_err(), "1e-1200 is beyond f64");
    let shown = tiny.to_string();
    let number = shown.split(' ').next().unwrap();
    assert_eq!(number, format!("{digits}e{}", exponent - 1200), "{shown}");
}
