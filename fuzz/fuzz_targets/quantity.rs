//! Quantities and unit expressions from text: never a panic; a parsed quantity is finite, and
//! writing it in the unit it was read in and reading it back gives the same value.
#![no_main]

use kinestat::dimension::{AngularVelocity, Dimensionless, Torque, Velocity};
use kinestat::parse::parse_unit;
use kinestat::Quantity;
use libfuzzer_sys::fuzz_target;

fn round_trip<D: kinestat::dimension::Dimension>(text: &str) {
    let Ok(q) = text.parse::<Quantity<D>>() else {
        return;
    };
    assert!(q.si().is_finite(), "{text:?} parsed to {}", q.si());
    // The unit part as written: whatever follows the number.
    let unit = text
        .trim()
        .trim_start_matches(|c: char| c.is_ascii_digit() || "+-.eE".contains(c));
    if let Ok(written) = q.format_in(unit) {
        if let Ok(again) = written.parse::<Quantity<D>>() {
            let (a, b) = (q.si(), again.si());
            assert!(
                (a - b).abs() <= 1e-12 * a.abs().max(b.abs()) || a == b,
                "{text:?} → {written:?}: {a} vs {b}"
            );
        }
    }
}

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok((factor, _)) = parse_unit(text) {
        assert!(factor.is_finite(), "{text:?} has factor {factor}");
    }
    round_trip::<Velocity>(text);
    round_trip::<AngularVelocity>(text);
    round_trip::<Torque>(text);
    round_trip::<Dimensionless>(text);
});
