//! Quantities at the edges: reading them from text (`"12.5 mm/s"`, `"90 deg"`) and writing
//! them in chosen units.
//!
//! ```
//! use kinestat::Quantity;
//! use kinestat::dimension::{AngularVelocity, Velocity};
//! let v: Quantity<Velocity> = "12.5 mm/s".parse().unwrap();
//! assert!((v.si() - 0.0125).abs() < 1e-15);
//! let w: Quantity<AngularVelocity> = "90 deg/s".parse().unwrap();
//! assert_eq!(w.format_in("deg/s").unwrap(), "90 deg/s");
//! // A wrong dimension is an error that says what was expected.
//! let err = "3 N".parse::<Quantity<Velocity>>().unwrap_err();
//! assert_eq!(err.to_string(), "\"N\" has dimension N, expected m/s");
//! ```
//!
//! Unit expressions are products and quotients of the symbols of [`crate::units`] with
//! integer powers: `N·m`, `N*m`, `kg m^2`, `m/s²`, `1/s`, `rad/s`, `lbf·ft`.

use alloc::string::String;
use alloc::string::ToString;
use core::fmt;
use core::str::FromStr;
#[cfg(not(any(feature = "std", test)))]
use num_traits::Float as _;

use crate::analysis::{DecoupleSet, DecoupleSetIn};
use crate::dimension::{Dimension, Length, Quantity};
use crate::units::symbol;

/// Why a quantity or a unit could not be read.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum ParseError {
    /// Nothing to read.
    Empty,
    /// The number part is not a finite number.
    Number(String),
    /// An unknown unit symbol.
    UnknownUnit(String),
    /// A malformed unit expression (a dangling operator, a bad exponent).
    Syntax(String),
    /// A unit or a value that does not fit in an `f64` once in SI (`g^-117`, `1e308 km`).
    OutOfRange(String),
    /// The unit is of another dimension than the quantity asked for.
    Dimension {
        /// The unit as written.
        unit: String,
        /// Its dimension.
        found: String,
        /// The dimension asked for.
        expected: String,
    },
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ParseError::Empty => write!(f, "empty input"),
            ParseError::Number(n) => write!(f, "{n:?} is not a finite number"),
            ParseError::UnknownUnit(u) => write!(f, "unknown unit {u:?}"),
            ParseError::Syntax(s) => write!(f, "malformed unit expression {s:?}"),
            ParseError::OutOfRange(s) => {
                write!(f, "{s:?} is out of the range of f64 once written in SI")
            }
            ParseError::Dimension {
                unit,
                found,
                expected,
            } => {
                let name = |s: &str| {
                    if s.is_empty() {
                        "1 (a pure number)".to_string()
                    } else {
                        s.to_string()
                    }
                };
                write!(
                    f,
                    "{unit:?} has dimension {}, expected {}",
                    name(found),
                    name(expected)
                )
            }
        }
    }
}

impl core::error::Error for ParseError {}

/// Unit symbols: name, size in SI, exponents (L, M, T, I, Θ, N, J).
const SYMBOLS: &[(&str, f64, [i8; 7])] = &[
    ("m", 1.0, [1, 0, 0, 0, 0, 0, 0]),
    ("km", 1e3, [1, 0, 0, 0, 0, 0, 0]),
    ("cm", 1e-2, [1, 0, 0, 0, 0, 0, 0]),
    ("mm", 1e-3, [1, 0, 0, 0, 0, 0, 0]),
    ("um", 1e-6, [1, 0, 0, 0, 0, 0, 0]),
    ("µm", 1e-6, [1, 0, 0, 0, 0, 0, 0]),
    ("in", 0.0254, [1, 0, 0, 0, 0, 0, 0]),
    ("ft", 0.3048, [1, 0, 0, 0, 0, 0, 0]),
    ("s", 1.0, [0, 0, 1, 0, 0, 0, 0]),
    ("ms", 1e-3, [0, 0, 1, 0, 0, 0, 0]),
    ("min", 60.0, [0, 0, 1, 0, 0, 0, 0]),
    ("h", 3600.0, [0, 0, 1, 0, 0, 0, 0]),
    ("kg", 1.0, [0, 1, 0, 0, 0, 0, 0]),
    ("g", 1e-3, [0, 1, 0, 0, 0, 0, 0]),
    ("rad", 1.0, [0; 7]),
    ("deg", core::f64::consts::PI / 180.0, [0; 7]),
    ("°", core::f64::consts::PI / 180.0, [0; 7]),
    ("rev", core::f64::consts::TAU, [0; 7]),
    ("rpm", core::f64::consts::TAU / 60.0, [0, 0, -1, 0, 0, 0, 0]),
    ("N", 1.0, [1, 1, -2, 0, 0, 0, 0]),
    ("kN", 1e3, [1, 1, -2, 0, 0, 0, 0]),
    ("lbf", 4.448_221_615_260_5, [1, 1, -2, 0, 0, 0, 0]),
    ("J", 1.0, [2, 1, -2, 0, 0, 0, 0]),
    ("W", 1.0, [2, 1, -3, 0, 0, 0, 0]),
    ("kW", 1e3, [2, 1, -3, 0, 0, 0, 0]),
    ("Pa", 1.0, [-1, 1, -2, 0, 0, 0, 0]),
    ("A", 1.0, [0, 0, 0, 1, 0, 0, 0]),
    ("mA", 1e-3, [0, 0, 0, 1, 0, 0, 0]),
    ("V", 1.0, [2, 1, -3, -1, 0, 0, 0]),
    ("Ohm", 1.0, [2, 1, -3, -2, 0, 0, 0]),
    ("Ω", 1.0, [2, 1, -3, -2, 0, 0, 0]),
    ("kOhm", 1e3, [2, 1, -3, -2, 0, 0, 0]),
    ("S", 1.0, [-2, -1, 3, 2, 0, 0, 0]),
    ("mS", 1e-3, [-2, -1, 3, 2, 0, 0, 0]),
    ("uS", 1e-6, [-2, -1, 3, 2, 0, 0, 0]),
    ("µS", 1e-6, [-2, -1, 3, 2, 0, 0, 0]),
    ("Hz", 1.0, [0, 0, -1, 0, 0, 0, 0]),
    ("kHz", 1e3, [0, 0, -1, 0, 0, 0, 0]),
    ("C", 1.0, [0, 0, 1, 1, 0, 0, 0]),
    ("K", 1.0, [0, 0, 0, 0, 1, 0, 0]),
    ("mol", 1.0, [0, 0, 0, 0, 0, 1, 0]),
    ("cd", 1.0, [0, 0, 0, 0, 0, 0, 1]),
];

/// A unit expression's size in SI and its dimension's exponents.
pub fn parse_unit(expression: &str) -> Result<(f64, [i8; 7]), ParseError> {
    let text = expression.trim();
    if text.is_empty() {
        return Ok((1.0, [0; 7]));
    }
    let mut factor = 1.0;
    let mut exponents = [0i32; 7];
    let mut sign = 1;
    let mut expect_term = true;
    let mut chars = text.chars().peekable();
    while let Some(&c) = chars.peek() {
        match c {
            '*' | '·' | '⋅' | ' ' => {
                chars.next();
                if c != ' ' && expect_term {
                    return Err(ParseError::Syntax(text.into()));
                }
                if c != ' ' {
                    expect_term = true;
                }
            }
            '/' => {
                chars.next();
                if expect_term && sign == -1 {
                    return Err(ParseError::Syntax(text.into()));
                }
                sign = -1;
                expect_term = true;
            }
            _ => {
                let mut name = String::new();
                while let Some(&d) = chars.peek() {
                    if d.is_alphabetic()
                        || d == '°'
                        || d == 'µ'
                        || (d.is_ascii_digit() && name.is_empty() && d == '1')
                    {
                        name.push(d);
                        chars.next();
                        if name == "1" {
                            break;
                        }
                    } else {
                        break;
                    }
                }
                if name.is_empty() {
                    return Err(ParseError::Syntax(text.into()));
                }
                let mut power: i32 = 1;
                if chars.peek() == Some(&'^') {
                    chars.next();
                    let mut digits = String::new();
                    while let Some(&d) = chars.peek() {
                        if d.is_ascii_digit() || (d == '-' && digits.is_empty()) {
                            digits.push(d);
                            chars.next();
                        } else {
                            break;
                        }
                    }
                    power = digits
                        .parse()
                        .map_err(|_| ParseError::Syntax(text.into()))?;
                } else {
                    let mut digits = String::new();
                    while let Some(&d) = chars.peek() {
                        match "⁰¹²³⁴⁵⁶⁷⁸⁹".chars().position(|s| s == d) {
                            Some(k) => {
                                digits.push(char::from(b'0' + k as u8));
                                chars.next();
                            }
                            None => break,
                        }
                    }
                    if !digits.is_empty() {
                        power = digits
                            .parse()
                            .map_err(|_| ParseError::Syntax(text.into()))?;
                    }
                }
                let (size, dims) = if name == "1" {
                    (1.0, [0i8; 7])
                } else {
                    SYMBOLS
                        .iter()
                        .find(|(s, _, _)| *s == name)
                        .map(|(_, f, d)| (*f, *d))
                        .ok_or(ParseError::UnknownUnit(name.clone()))?
                };
                // Checked: `Ω^-911111111` overflowed the exponent sums (found by the
                // `quantity` fuzz target).
                let out_of_range = || ParseError::OutOfRange(text.into());
                let p = power.checked_mul(sign).ok_or_else(out_of_range)?;
                factor *= size.powi(p);
                for (e, d) in exponents.iter_mut().zip(dims) {
                    *e = p
                        .checked_mul(i32::from(d))
                        .and_then(|x| e.checked_add(x))
                        .ok_or_else(out_of_range)?;
                }
                expect_term = false;
            }
        }
    }
    if expect_term {
        return Err(ParseError::Syntax(text.into()));
    }
    // `g^-117` is 1e351 kg^-117: no f64 holds it (found by the `quantity` fuzz target).
    if !factor.is_finite() || factor == 0.0 {
        return Err(ParseError::OutOfRange(text.into()));
    }
    let mut out = [0i8; 7];
    for (o, e) in out.iter_mut().zip(exponents) {
        *o = i8::try_from(e).map_err(|_| ParseError::Syntax(text.into()))?;
    }
    Ok((factor, out))
}

/// Splits `"12.5 mm/s"` into the number and the unit expression.
fn split_number(text: &str) -> Result<(f64, &str), ParseError> {
    let text = text.trim();
    if text.is_empty() {
        return Err(ParseError::Empty);
    }
    let end = text
        .char_indices()
        .find(|&(i, c)| {
            !(c.is_ascii_digit()
                || c == '.'
                || c == '+'
                || c == '-'
                || ((c == 'e' || c == 'E')
                    && i > 0
                    && text[i + c.len_utf8()..]
                        .starts_with(|d: char| d.is_ascii_digit() || d == '-' || d == '+')))
        })
        .map_or(text.len(), |(i, _)| i);
    let (number, unit) = text.split_at(end);
    let value: f64 = number
        .parse()
        .map_err(|_| ParseError::Number(number.into()))?;
    if !value.is_finite() {
        return Err(ParseError::Number(number.into()));
    }
    Ok((value, unit))
}

/// The SI value of one `unit`, which must be of dimension `D`.
pub(crate) fn factor_of<D: Dimension>(unit: &str) -> Result<f64, ParseError> {
    let (factor, exponents) = parse_unit(unit)?;
    if exponents != D::EXPONENTS {
        return Err(ParseError::Dimension {
            unit: unit.trim().into(),
            found: symbol(exponents).to_string(),
            expected: symbol(D::EXPONENTS).to_string(),
        });
    }
    Ok(factor)
}

impl<D: Dimension> FromStr for Quantity<D> {
    type Err = ParseError;

    /// A number followed by a unit expression of dimension `D`.
    fn from_str(text: &str) -> Result<Self, ParseError> {
        let (value, unit) = split_number(text)?;
        let si = value * factor_of::<D>(unit)?;
        if !si.is_finite() {
            return Err(ParseError::OutOfRange(text.trim().into()));
        }
        Ok(Quantity::from_si(si))
    }
}

impl<D: Dimension> Quantity<D> {
    /// The quantity written in the unit expression `unit` (`"mm/s"`, `"deg"`), which must
    /// be of dimension `D`.
    pub fn format_in(&self, unit: &str) -> Result<String, ParseError> {
        Ok(self.display_in(unit)?.to_string())
    }

    /// A [`Display`](fmt::Display) of the quantity in the unit expression `unit`, which must be
    /// of dimension `D`; the formatter's precision applies to the number.
    ///
    /// ```
    /// use kinestat::units::{deg, s};
    /// let w = 1.0 * deg / s;
    /// assert_eq!(format!("{:.3}", w.display_in("rad/s").unwrap()), "0.017 rad/s");
    /// assert!(w.display_in("m").is_err());
    /// ```
    pub fn display_in<'a>(&self, unit: &'a str) -> Result<InUnits<'a>, ParseError> {
        let factor = factor_of::<D>(unit)?;
        let value = self.si() / factor;
        if value.is_infinite() && self.si().is_finite() {
            return Err(ParseError::OutOfRange(unit.trim().into()));
        }
        Ok(InUnits {
            value,
            unit: unit.trim(),
        })
    }
}

/// A quantity shown in a chosen unit, from [`Quantity::display_in`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InUnits<'a> {
    value: f64,
    unit: &'a str,
}

impl fmt::Display for InUnits<'_> {
    /// Formatted as a `Quantity` is: precision and sign on the number, width on the whole.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        crate::units::write_value(f, self.value, self.unit, crate::units::Notation::Readable)
    }
}

impl fmt::LowerExp for InUnits<'_> {
    /// The number in scientific notation: `format!("{:e}", q.display_in("mm")?)`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        crate::units::write_value(f, self.value, self.unit, crate::units::Notation::LowerExp)
    }
}

// A method of the analysis layer's decouple sets, here because it reads a unit's name.
impl DecoupleSet {
    /// A [`Display`](fmt::Display) with points in the length unit `unit` (`"mm"`, `"in"`);
    /// an error if `unit` is not a length.
    ///
    /// ```
    /// use kinestat::analysis::DecoupleSet;
    /// let set = DecoupleSet::Point([0.25, 0.0, -0.5]);
    /// assert_eq!(set.to_string(), "the point (0.2500, 0.0000, -0.5000) m");
    /// assert_eq!(
    ///     set.display_in("mm").unwrap().to_string(),
    ///     "the point (250.0000, 0.0000, -500.0000) mm"
    /// );
    /// assert!(set.display_in("s").is_err());
    /// ```
    pub fn display_in<'a>(&self, unit: &'a str) -> Result<DecoupleSetIn<'a>, ParseError> {
        let factor = factor_of::<Length>(unit)?;
        Ok(DecoupleSetIn {
            set: *self,
            factor,
            unit: unit.trim(),
        })
    }
}
