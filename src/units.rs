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
//! The constants are named by their SI symbols, so once imported they are *patterns* too:
//! with `m` in scope, `let m = 2.0;` or a closure `|m| …` does not bind a new name but tries
//! to match the constant. Import only the units you use, or write them qualified
//! (`units::m`).
#![allow(non_upper_case_globals)]

use core::fmt;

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

fn superscript(e: u8, out: &mut String) {
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    if e > 1 {
        for c in e.to_string().chars() {
            if let Some(d) = c.to_digit(10).and_then(|d| DIGITS.get(d as usize)) {
                out.push(*d);
            }
        }
    }
}

/// The symbol of a dimension, `""` for a pure number: `m/s`, `N·m`, `kg·m²`, `1/m`.
pub fn symbol(exponents: [i8; 7]) -> String {
    if let Some((_, name)) = NAMED.iter().find(|(e, _)| *e == exponents) {
        return (*name).to_string();
    }
    let mut num = String::new();
    let mut den = String::new();
    for &i in &ORDER {
        let (Some(&e), Some(name)) = (exponents.get(i), BASE.get(i)) else {
            continue;
        };
        let (part, mag) = match e.cmp(&0) {
            core::cmp::Ordering::Greater => (&mut num, e.unsigned_abs()),
            core::cmp::Ordering::Less => (&mut den, e.unsigned_abs()),
            core::cmp::Ordering::Equal => continue,
        };
        if !part.is_empty() {
            part.push('·');
        }
        part.push_str(name);
        superscript(mag, part);
    }
    match (num.is_empty(), den.is_empty()) {
        (_, true) => num,
        (true, false) => format!("1/{den}"),
        (false, false) => format!("{num}/{den}"),
    }
}

// Here rather than with `Quantity`: the symbols are the units', and dimensions come first.
impl<D: Dimension> core::fmt::Display for Quantity<D> {
    /// The SI value and a readable symbol (`1.5 m/s`, `2 N·m`, `3 rad/s`); the formatter's
    /// precision applies to the number.
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write_value(f, self.si(), D::EXPONENTS)
    }
}

/// Writes `value` and the symbol of its dimension, honouring the formatter's precision.
pub(crate) fn write_value(
    f: &mut fmt::Formatter<'_>,
    value: f64,
    exponents: [i8; 7],
) -> fmt::Result {
    match f.precision() {
        Some(p) => write!(f, "{value:.p$}")?,
        None => write!(f, "{value}")?,
    }
    let sym = symbol(exponents);
    if sym.is_empty() {
        Ok(())
    } else {
        write!(f, " {sym}")
    }
}
