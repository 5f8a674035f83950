//! Named units for building and reading quantities, coherent unit systems, and the symbols
//! used to print dimensions.
//!
//! A unit is simply a [`Quantity`] of one of itself: `2.0 * mm` is two millimetres, and
//! `q.value_in(deg)` reads an angle in degrees. Products and quotients of units are units:
//! `mm / s`, `N * m`.
//!
//! ```
//! use kinestat::units::{deg, rad, rpm, s, N, m, lbf, ft};
//! assert!(((90.0 * deg).value_in(rad) - core::f64::consts::FRAC_PI_2).abs() < 1e-15);
//! assert!(((60.0 * rpm) * (1.0 * s) - 360.0 * deg).abs() < 1e-12 * rad);
//! let torque = 10.0 * lbf * (2.0 * ft);
//! assert!((torque.value_in(N * m) - 27.1163).abs() < 1e-4);
//! ```
//!
//! The constants are named by their SI symbols, so once imported bare they are *patterns*
//! too: with `m` in scope, `let m = dynamics.joint_inertia(&q)?` or a closure `|s| …` does not
//! bind a new name but tries to match the constant, and rustc's error ("expected `Metric<…>`,
//! found `Quantity<Length>`") does not say so. So import the module under a short name, as
//! the README and the examples do, and `m` and `s` stay free for your variables:
//!
//! ```
//! use kinestat::units as u;
//! let m = 2.0 * u::kg;                 // a mass named m, beside the metre u::m
//! let speed = 0.5 * u::m / u::s;
//! assert_eq!((m * speed).value_in(u::N * u::s), 1.0);
//! ```
#![allow(non_upper_case_globals)]

use core::fmt;
#[cfg(not(any(feature = "std", test)))]
use num_traits::Float as _;

use crate::dimension::*;

// Length
/// Metre.
pub const m: Quantity<Length> = Quantity::from_si(1.0);
/// Kilometre.
pub const km: Quantity<Length> = Quantity::from_si(1e3);
/// Centimetre.
pub const cm: Quantity<Length> = Quantity::from_si(1e-2);
/// Millimetre.
pub const mm: Quantity<Length> = Quantity::from_si(1e-3);
/// Micrometre.
pub const um: Quantity<Length> = Quantity::from_si(1e-6);
/// International inch (25.4 mm). (`in` is a Rust keyword.)
pub const inch: Quantity<Length> = Quantity::from_si(0.0254);
/// International foot (0.3048 m).
pub const ft: Quantity<Length> = Quantity::from_si(0.3048);

// Time
/// Second.
pub const s: Quantity<Time> = Quantity::from_si(1.0);
/// Millisecond.
pub const ms: Quantity<Time> = Quantity::from_si(1e-3);
/// Minute.
pub const min: Quantity<Time> = Quantity::from_si(60.0);
/// Hour.
pub const h: Quantity<Time> = Quantity::from_si(3600.0);

// Mass
/// Kilogram.
pub const kg: Quantity<Mass> = Quantity::from_si(1.0);
/// Gram.
pub const g: Quantity<Mass> = Quantity::from_si(1e-3);

// Angle (dimensionless)
/// Radian.
pub const rad: Quantity<Angle> = Quantity::from_si(1.0);
/// Degree.
pub const deg: Quantity<Angle> = Quantity::from_si(core::f64::consts::PI / 180.0);
/// Revolution (2π rad).
pub const rev: Quantity<Angle> = Quantity::from_si(core::f64::consts::TAU);
/// Revolutions per minute.
pub const rpm: Quantity<AngularVelocity> = Quantity::from_si(core::f64::consts::TAU / 60.0);

// Mechanics
/// Newton.
pub const N: Quantity<Force> = Quantity::from_si(1.0);
/// Kilonewton.
pub const kN: Quantity<Force> = Quantity::from_si(1e3);
/// Pound-force (4.448 221 615 260 5 N).
pub const lbf: Quantity<Force> = Quantity::from_si(4.448_221_615_260_5);
/// Newton metre.
pub const N_m: Quantity<Torque> = Quantity::from_si(1.0);
/// Joule.
pub const J: Quantity<Energy> = Quantity::from_si(1.0);
/// Watt.
pub const W: Quantity<Power> = Quantity::from_si(1.0);
/// Kilowatt.
pub const kW: Quantity<Power> = Quantity::from_si(1e3);

// Electricity
/// Ampere.
pub const A: Quantity<Current> = Quantity::from_si(1.0);
/// Milliampere.
pub const mA: Quantity<Current> = Quantity::from_si(1e-3);
/// Volt.
pub const V: Quantity<Voltage> = Quantity::from_si(1.0);
/// Ohm.
pub const Ohm: Quantity<Resistance> = Quantity::from_si(1.0);
/// Kilohm.
pub const kOhm: Quantity<Resistance> = Quantity::from_si(1e3);
/// Siemens.
pub const S: Quantity<Conductance> = Quantity::from_si(1.0);
/// Millisiemens.
pub const mS: Quantity<Conductance> = Quantity::from_si(1e-3);
/// Microsiemens (µS), as in a transistor's output admittance `h_oe`.
pub const uS: Quantity<Conductance> = Quantity::from_si(1e-6);
/// Hertz, 1/s.
pub const Hz: Quantity<Frequency> = Quantity::from_si(1.0);
/// Kilohertz.
pub const kHz: Quantity<Frequency> = Quantity::from_si(1e3);

/// A coherent system of units: one unit for each base dimension. The unit of any
/// dimension `L^a M^b T^c …` is then `ℓ^a m^b t^c …`.
///
/// This is the change of units of eq. 4.26–4.31: reading a matrix in [`UnitSystem::si`] with
/// the length unit set to millimetres multiplies every entry by `1000^(length exponent)`.
///
/// ```
/// use kinestat::units::{mm, UnitSystem};
/// use kinestat::dimension::{Quantity, Velocity};
/// let sys = UnitSystem::si().with_length(mm);
/// let v = Quantity::<Velocity>::from_si(0.25);
/// assert!((sys.value_of(v) - 250.0).abs() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnitSystem {
    /// Size in SI of the unit of each base dimension (L, M, T, I, Θ, N, J).
    base: [f64; 7],
}

impl UnitSystem {
    /// SI: metre, kilogram, second, ampere, kelvin, mole, candela.
    pub const fn si() -> Self {
        UnitSystem { base: [1.0; 7] }
    }
    /// With `unit` as the unit of length.
    pub const fn with_length(mut self, unit: Quantity<Length>) -> Self {
        self.base[0] = unit.si();
        self
    }
    /// With `unit` as the unit of mass.
    pub const fn with_mass(mut self, unit: Quantity<Mass>) -> Self {
        self.base[1] = unit.si();
        self
    }
    /// With `unit` as the unit of time.
    pub const fn with_time(mut self, unit: Quantity<Time>) -> Self {
        self.base[2] = unit.si();
        self
    }
    /// With `unit` as the unit of electric current.
    pub const fn with_current(mut self, unit: Quantity<Current>) -> Self {
        self.base[3] = unit.si();
        self
    }
    /// With base units given as SI factors in the order L, M, T, I, Θ, N, J (for scaling tests).
    pub const fn from_base_factors(base: [f64; 7]) -> Self {
        UnitSystem { base }
    }
    /// The SI size of the unit of a dimension with these exponents.
    pub fn factor(&self, exponents: [i8; 7]) -> f64 {
        self.base
            .iter()
            .zip(exponents)
            .map(|(b, e)| b.powi(i32::from(e)))
            .product()
    }
    /// The number that represents `q` in this system.
    pub fn value_of<D: Dimension>(&self, q: Quantity<D>) -> f64 {
        q.si() / self.factor(D::EXPONENTS)
    }
    /// The quantity that `value` represents in this system.
    pub fn quantity<D: Dimension>(&self, value: f64) -> Quantity<D> {
        Quantity::from_si(value * self.factor(D::EXPONENTS))
    }
}

impl Default for UnitSystem {
    fn default() -> Self {
        Self::si()
    }
}

/// Named SI symbols for common dimensions, tried before the general `kg·m²/s³` form.
const NAMED: &[([i8; 7], &str)] = &[
    ([0, 0, -1, 0, 0, 0, 0], "rad/s"),
    ([0, 0, -2, 0, 0, 0, 0], "rad/s²"),
    ([1, 0, -1, 0, 0, 0, 0], "m/s"),
    ([1, 0, -2, 0, 0, 0, 0], "m/s²"),
    ([1, 1, -2, 0, 0, 0, 0], "N"),
    ([2, 1, -2, 0, 0, 0, 0], "N·m"),
    ([2, 1, -3, 0, 0, 0, 0], "W"),
    ([1, 1, -1, 0, 0, 0, 0], "N·s"),
    ([2, 1, -1, 0, 0, 0, 0], "N·m·s"),
    ([-1, 1, -2, 0, 0, 0, 0], "Pa"),
    ([0, 1, -2, 0, 0, 0, 0], "N/m"),
    ([0, 1, -1, 0, 0, 0, 0], "N·s/m"),
    ([0, 0, 1, 1, 0, 0, 0], "C"),
    ([2, 1, -3, -1, 0, 0, 0], "V"),
    ([2, 1, -3, -2, 0, 0, 0], "Ω"),
    ([-2, -1, 3, 2, 0, 0, 0], "S"),
];

const BASE: [&str; 7] = ["m", "kg", "s", "A", "K", "mol", "cd"];
/// Order in which base symbols are written: kg, m, s, A, K, mol, cd.
const ORDER: [usize; 7] = [1, 0, 2, 3, 4, 5, 6];

/// The symbol of a dimension: `m/s`, `N·m`, `kg·m²`, `1/m`, and nothing for a pure number.
/// A value that prints it (no allocation); `symbol(e).to_string()` gives the text.
///
/// ```
/// use kinestat::units::symbol;
/// assert_eq!(symbol([2, 1, -2, 0, 0, 0, 0]).to_string(), "N·m");
/// assert_eq!(symbol([-1, 0, 0, 0, 0, 0, 0]), "1/m");
/// assert!(symbol([0; 7]).is_empty());
/// ```
pub fn symbol(exponents: [i8; 7]) -> Symbol {
    Symbol(exponents)
}

/// The symbol of the dimension with these exponents (L, M, T, I, Θ, N, J), from [`symbol`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Symbol([i8; 7]);

impl Symbol {
    /// Whether it prints nothing: the dimension of a pure number.
    pub fn is_empty(&self) -> bool {
        self.0 == [0; 7]
    }
}

impl PartialEq<&str> for Symbol {
    fn eq(&self, other: &&str) -> bool {
        let mut rest = *other;
        let mut matches = Matches(&mut rest);
        fmt::write(&mut matches, format_args!("{self}")).is_ok() && rest.is_empty()
    }
}

/// A writer that consumes a text it must equal, failing at the first difference.
struct Matches<'a, 'b>(&'a mut &'b str);

impl fmt::Write for Matches<'_, '_> {
    fn write_str(&mut self, text: &str) -> fmt::Result {
        *self.0 = self.0.strip_prefix(text).ok_or(fmt::Error)?;
        Ok(())
    }
}

impl fmt::Display for Symbol {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let exponents = self.0;
        if let Some((_, name)) = NAMED.iter().find(|(e, _)| *e == exponents) {
            return f.write_str(name);
        }
        let part = |f: &mut fmt::Formatter<'_>, positive: bool| -> fmt::Result {
            let mut first = true;
            for &i in &ORDER {
                let (Some(&e), Some(name)) = (exponents.get(i), BASE.get(i)) else {
                    continue;
                };
                if e == 0 || (e > 0) != positive {
                    continue;
                }
                if !first {
                    f.write_str("·")?;
                }
                first = false;
                f.write_str(name)?;
                superscript(e.unsigned_abs(), f)?;
            }
            Ok(())
        };
        let (num, den) = (
            exponents.iter().any(|&e| e > 0),
            exponents.iter().any(|&e| e < 0),
        );
        match (num, den) {
            (_, false) => part(f, true),
            (false, true) => {
                f.write_str("1/")?;
                part(f, false)
            }
            (true, true) => {
                part(f, true)?;
                f.write_str("/")?;
                part(f, false)
            }
        }
    }
}

fn superscript(e: u8, f: &mut fmt::Formatter<'_>) -> fmt::Result {
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    if e <= 1 {
        return Ok(());
    }
    let digits = [e / 100, e / 10 % 10, e % 10];
    let skip = if e >= 100 {
        0
    } else if e >= 10 {
        1
    } else {
        2
    };
    for d in digits.iter().skip(skip) {
        if let Some(c) = DIGITS.get(usize::from(*d)) {
            fmt::Write::write_char(f, *c)?;
        }
    }
    Ok(())
}

// Here rather than with `Quantity`: the symbols are the units', and dimensions come first.
impl<D: Dimension> fmt::Display for Quantity<D> {
    /// The SI value and a readable symbol (`1.5 m/s`, `2 N·m`, `3 rad/s`). The standard
    /// options apply: precision and sign to the number (`{:.3}`, `{:+}`), width, fill and
    /// alignment to the whole (`{:>12}`); `{:e}` ([`fmt::LowerExp`]) writes the number in
    /// scientific notation. Without a precision the number is the shortest that reads back
    /// to the same value, in plain decimals from 1e-4 to 1e16 and in scientific notation
    /// outside (`1.908e-17 rad/s`, not seventeen zeros).
    ///
    /// ```
    /// use kinestat::units::{m, rad, s};
    /// assert_eq!((1.5 * m / s).to_string(), "1.5 m/s");
    /// assert_eq!((1.908e-17 * rad / s).to_string(), "1.908e-17 rad/s");
    /// assert_eq!(format!("{:.2}", 2.0 / 3.0 * m), "0.67 m");
    /// assert_eq!(format!("{:e}", 1234.5 * m), "1.2345e3 m");
    /// assert_eq!(format!("{:>8}", 2.0 * m), "     2 m");
    /// ```
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_value(f, self.si(), symbol(D::EXPONENTS), Notation::Readable)
    }
}

impl<D: Dimension> fmt::LowerExp for Quantity<D> {
    /// The number in scientific notation (`{:e}`, `{:.3e}`): `1.2345e3 m`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_value(f, self.si(), symbol(D::EXPONENTS), Notation::LowerExp)
    }
}

impl<D: Dimension> fmt::UpperExp for Quantity<D> {
    /// The number in scientific notation with a capital `E` (`{:E}`): `1.2345E3 m`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_value(f, self.si(), symbol(D::EXPONENTS), Notation::UpperExp)
    }
}

/// How [`write_value`] writes the number.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(crate) enum Notation {
    /// `{}`: plain decimals where they are short (1e-4 ≤ |x| < 1e16 or a precision given),
    /// else scientific.
    Readable,
    /// `{:e}`.
    LowerExp,
    /// `{:E}`.
    UpperExp,
}

/// Writes `value` and its unit `unit` (after a space, if any) with the formatter's options:
/// precision and `+` on the number, width, fill and alignment on the whole.
pub(crate) fn write_value(
    f: &mut fmt::Formatter<'_>,
    value: f64,
    unit: impl fmt::Display,
    notation: Notation,
) -> fmt::Result {
    let (precision, plus) = (f.precision(), f.sign_plus());
    let body = |out: &mut dyn fmt::Write| -> fmt::Result {
        if plus && value.is_sign_positive() && !value.is_nan() {
            out.write_char('+')?;
        }
        write_number(out, value, precision, notation)?;
        let mut unit_text = Counter(0);
        let _ = fmt::write(&mut unit_text, format_args!("{unit}"));
        if unit_text.0 > 0 {
            write!(out, " {unit}")?;
        }
        Ok(())
    };
    let Some(width) = f.width() else {
        return body(f);
    };
    let mut counter = Counter(0);
    body(&mut counter)?;
    let pad = width.saturating_sub(counter.0);
    let (before, after) = match f.align() {
        Some(fmt::Alignment::Left) => (0, pad),
        Some(fmt::Alignment::Center) => (pad / 2, pad - pad / 2),
        // Numbers align right by default.
        Some(fmt::Alignment::Right) | None => (pad, 0),
    };
    let fill = f.fill();
    for _ in 0..before {
        fmt::Write::write_char(f, fill)?;
    }
    body(f)?;
    for _ in 0..after {
        fmt::Write::write_char(f, fill)?;
    }
    Ok(())
}

/// The number alone, as [`write_value`] writes it.
fn write_number(
    out: &mut dyn fmt::Write,
    value: f64,
    precision: Option<usize>,
    notation: Notation,
) -> fmt::Result {
    let scientific = match notation {
        Notation::Readable => {
            precision.is_none()
                && value.is_finite()
                && value != 0.0
                && !(1e-4..1e16).contains(&value.abs())
        }
        Notation::LowerExp | Notation::UpperExp => true,
    };
    match (scientific, notation == Notation::UpperExp, precision) {
        (false, _, Some(p)) => write!(out, "{value:.p$}"),
        (false, _, None) => write!(out, "{value}"),
        (true, false, Some(p)) => write!(out, "{value:.p$e}"),
        (true, false, None) => write!(out, "{value:e}"),
        (true, true, Some(p)) => write!(out, "{value:.p$E}"),
        (true, true, None) => write!(out, "{value:E}"),
    }
}

/// Counts the characters written to it.
struct Counter(usize);

impl fmt::Write for Counter {
    fn write_str(&mut self, text: &str) -> fmt::Result {
        self.0 += text.chars().count();
        Ok(())
    }
}
