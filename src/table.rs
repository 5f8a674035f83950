//! Denavit–Hartenberg tables as text: an arm of the user's own, read from a file whose joint
//! kinds are known only at run time, then checked against a joint list to become a typed
//! [`SerialChain`].
//!
//! The format is comma-separated, one joint per line, with a header naming the columns (in
//! any order) and optionally their units; `#` starts a comment; a `convention` line chooses
//! standard (the default) or modified parameters:
//!
//! ```text
//! # SCARA (Table A.10) with a₁ = 0.7 m, a₂ = 0.45 m
//! convention, standard
//! kind, d [m], a [m], theta [deg], alpha [deg]
//! R, 0,    0.7,  0, 0
//! R, 0,    0.45, 0, 0
//! R, 0,    0,    0, 0
//! P, 0,    0,    0, 0
//! ```
//!
//! A cell is a number in the column's unit, or a quantity with its own unit (`300 mm`,
//! `1.5708 rad`); a number with no unit in a column without one is an error, not metres by
//! default. Kinds are `R`/`revolute` and `P`/`prismatic`.
//!
//! ```
//! use kinestat::catalogue::Scara;
//! use kinestat::robot::JointPositions;
//! use kinestat::table::DhTable;
//! let table: DhTable = "kind, d, a, theta, alpha
//!     R, 0 m, 700 mm, 0 deg, 0 deg
//!     R, 0 m, 450 mm, 0 deg, 0 deg
//!     R, 0 m, 0 m,    0 deg, 0 deg
//!     P, 0 m, 0 m,    0 deg, 0 deg"
//!     .parse()
//!     .unwrap();
//! assert_eq!(table.kinds(), "RRRP");
//! let scara = table.chain::<Scara>().unwrap(); // read as the catalogue's SCARA robot
//! let q = JointPositions::<Scara>::from_si_array([0.0, 0.0, 0.0, 0.1]);
//! let tip = scara.forward_kinematics(&q).translation.vector;
//! assert!((tip.x - 1.15).abs() < 1e-12);
//! // The joint list is checked: this table is not an all-revolute arm.
//! use kinestat::joint::Revolute;
//! kinestat::robot!(FourRevolute: (Revolute, Revolute, Revolute, Revolute));
//! let err = table.chain::<FourRevolute>().unwrap_err();
//! assert_eq!(err.to_string(), "joint 4 is declared Revolute but the table gives a Prismatic joint");
//! ```

use core::fmt;
use core::str::FromStr;

use crate::chain::{ChainError, Convention, DhRow, Rows, SerialChain};
use crate::dimension::{Angle, Dimension, Length, Quantity};
use crate::joint::{JointKind, JointList};
use crate::parse::{parse_unit, ParseError};
use crate::robot::Robot;
use crate::space::Shape;
use crate::typelevel::storage::Length as Len;

/// A Denavit–Hartenberg table whose joint kinds are known at run time.
#[derive(Clone, Debug, PartialEq)]
pub struct DhTable {
    convention: Convention,
    rows: Vec<DhRow>,
}

/// The most joints a table may have (the longest joint list kinestat types).
pub const MAX_JOINTS: usize = 12;

/// What is wrong with a table's text.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum TableError {
    /// The text has no joint rows.
    NoJoints,
    /// More joints than [`MAX_JOINTS`].
    TooManyJoints(usize),
    /// The header is missing, or does not name each of `kind, d, a, theta, alpha` once.
    Header {
        /// The line (1-based).
        line: usize,
        /// What is wrong.
        problem: String,
    },
    /// The `convention` line names neither `standard` nor `modified`.
    Convention {
        /// The line (1-based).
        line: usize,
        /// What it says.
        found: String,
    },
    /// A joint row has another number of cells than the header.
    Cells {
        /// The line (1-based).
        line: usize,
        /// Cells found.
        found: usize,
    },
    /// A joint kind other than `R`, `P`, `revolute`, `prismatic`.
    Kind {
        /// The line (1-based).
        line: usize,
        /// What it says.
        found: String,
    },
    /// A cell that is not a quantity of its column's dimension.
    Cell {
        /// The line (1-based).
        line: usize,
        /// The column's name.
        column: &'static str,
        /// Why.
        error: ParseError,
    },
    /// A bare number in a column whose header gives no unit.
    MissingUnit {
        /// The line (1-based).
        line: usize,
        /// The column's name.
        column: &'static str,
    },
}

impl fmt::Display for TableError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TableError::NoJoints => write!(f, "the table has no joint rows"),
            TableError::TooManyJoints(n) => {
                write!(
                    f,
                    "the table has {n} joints; at most {MAX_JOINTS} are supported"
                )
            }
            TableError::Header { line, problem } => write!(f, "line {line}: header: {problem}"),
            TableError::Convention { line, found } => write!(
                f,
                "line {line}: convention {found:?} is neither \"standard\" nor \"modified\""
            ),
            TableError::Cells { line, found } => {
                write!(f, "line {line}: {found} cells, the header has 5")
            }
            TableError::Kind { line, found } => write!(
                f,
                "line {line}: joint kind {found:?} is not R, P, revolute or prismatic"
            ),
            TableError::Cell {
                line,
                column,
                error,
            } => write!(f, "line {line}, column {column}: {error}"),
            TableError::MissingUnit { line, column } => write!(
                f,
                "line {line}, column {column}: a number without a unit, and the header gives none"
            ),
        }
    }
}

impl std::error::Error for TableError {}

impl DhTable {
    /// A table from its rows; an error if it is empty or longer than [`MAX_JOINTS`]. (The
    /// parameters are checked finite when the table becomes a chain.)
    pub fn new(convention: Convention, rows: Vec<DhRow>) -> Result<Self, TableError> {
        match rows.len() {
            0 => Err(TableError::NoJoints),
            n if n > MAX_JOINTS => Err(TableError::TooManyJoints(n)),
            _ => Ok(DhTable { convention, rows }),
        }
    }

    /// The convention of the table.
    pub fn convention(&self) -> Convention {
        self.convention
    }

    /// The rows.
    pub fn rows(&self) -> &[DhRow] {
        &self.rows
    }

    /// The joint kinds as the seed writes an arm's name: `"RRRP"`.
    pub fn kinds(&self) -> String {
        self.rows
            .iter()
            .map(|r| match r.kind {
                JointKind::Revolute => 'R',
                JointKind::Prismatic => 'P',
            })
            .collect()
    }

    /// The typed chain, if the table has the joints of `J` (count and kinds, in order) and
    /// finite parameters.
    pub fn chain<R: Robot>(&self) -> Result<SerialChain<R>, ChainError> {
        let declared = <R::Joints as JointList>::KINDS.len();
        if self.rows.len() != declared {
            return Err(ChainError::JointCount {
                declared,
                found: self.rows.len(),
            });
        }
        let rows: Rows<R> =
            <<<R::Joints as JointList>::Shape as Shape>::Len as Len>::array_from_fn(|k| {
                // In range: the lengths were just compared.
                self.rows.get(k).copied().unwrap_or(DhRow::revolute(
                    Quantity::from_si(0.0),
                    Quantity::from_si(0.0),
                    Quantity::from_si(0.0),
                    Quantity::from_si(0.0),
                ))
            });
        SerialChain::new(self.convention, rows)
    }
}

/// The five columns, in the order [`DhTable`]'s `Display` writes them.
const COLUMNS: [&str; 5] = ["kind", "d", "a", "theta", "alpha"];

/// One column of the header: its place and its unit (SI factor), if given.
#[derive(Clone)]
struct Column {
    index: usize,
    unit: Option<String>,
}

/// A quantity of dimension `D` from a cell, in the column's unit if the cell has none (read by
/// the quantity parser either way).
fn cell<D: Dimension>(
    text: &str,
    column: &'static str,
    unit: Option<&str>,
    line: usize,
) -> Result<Quantity<D>, TableError> {
    let text = text.trim();
    let bare = !text.is_empty()
        && text
            .chars()
            .all(|c| c.is_ascii_digit() || "+-.eE".contains(c));
    let parsed = match (bare, unit) {
        (false, _) => text.parse::<Quantity<D>>(),
        (true, Some(unit)) => format!("{text} {unit}").parse::<Quantity<D>>(),
        (true, None) => return Err(TableError::MissingUnit { line, column }),
    };
    parsed.map_err(|error| TableError::Cell {
        line,
        column,
        error,
    })
}

/// The header's columns, or why it is not one.
fn header(cells: &[&str], line: usize) -> Result<[Column; 5], TableError> {
    let problem = |p: String| TableError::Header { line, problem: p };
    if cells.len() != 5 {
        return Err(problem(format!(
            "{} columns, expected kind, d, a, theta, alpha",
            cells.len()
        )));
    }
    let mut columns: [Option<Column>; 5] = Default::default();
    for (index, text) in cells.iter().enumerate() {
        let (name, unit) = match text.split_once('[') {
            Some((name, rest)) => {
                let unit = rest
                    .strip_suffix(']')
                    .ok_or_else(|| problem(format!("{text:?}: a unit is written [unit]")))?;
                (name.trim(), Some(unit.trim()))
            }
            None => (text.trim(), None),
        };
        let name = name.to_lowercase();
        let slot = COLUMNS
            .iter()
            .position(|c| *c == name)
            .ok_or_else(|| problem(format!("unknown column {name:?}")))?;
        let expected = match slot {
            0 => None,
            1 | 2 => Some(Length::EXPONENTS),
            _ => Some(Angle::EXPONENTS),
        };
        let unit = match (unit, expected) {
            (None, _) => None,
            (Some(u), None) => return Err(problem(format!("the kind column has no unit ({u:?})"))),
            (Some(u), Some(exponents)) => {
                let (_, found) = parse_unit(u).map_err(|e| problem(e.to_string()))?;
                if found != exponents {
                    return Err(problem(format!(
                        "{u:?} is not a unit of {}",
                        if slot < 3 { "length" } else { "angle" }
                    )));
                }
                Some(u.to_string())
            }
        };
        match columns.get_mut(slot) {
            Some(c @ None) => *c = Some(Column { index, unit }),
            _ => return Err(problem(format!("column {name:?} appears twice"))),
        }
    }
    let [Some(k), Some(d), Some(a), Some(t), Some(al)] = columns else {
        return Err(problem("a column is missing".into()));
    };
    Ok([k, d, a, t, al])
}

impl FromStr for DhTable {
    type Err = TableError;

    /// Reads the format described in the [module documentation](self).
    fn from_str(text: &str) -> Result<Self, TableError> {
        let mut convention = Convention::Standard;
        let mut columns: Option<[Column; 5]> = None;
        let mut rows = Vec::new();
        for (i, raw) in text.lines().enumerate() {
            let line = i + 1;
            let content = raw.split('#').next().unwrap_or("").trim();
            if content.is_empty() {
                continue;
            }
            let cells: Vec<&str> = content.split(',').map(str::trim).collect();
            if cells
                .first()
                .is_some_and(|c| c.eq_ignore_ascii_case("convention"))
            {
                let found = cells.get(1..).unwrap_or(&[]).join(",");
                convention = match found.to_lowercase().as_str() {
                    "standard" => Convention::Standard,
                    "modified" => Convention::Modified,
                    _ => return Err(TableError::Convention { line, found }),
                };
                continue;
            }
            let Some(cols) = &columns else {
                columns = Some(header(&cells, line)?);
                continue;
            };
            if cells.len() != 5 {
                return Err(TableError::Cells {
                    line,
                    found: cells.len(),
                });
            }
            if rows.len() == MAX_JOINTS {
                return Err(TableError::TooManyJoints(MAX_JOINTS + 1));
            }
            let [k, d, a, t, al] = cols;
            let get = |c: &Column| cells.get(c.index).copied().unwrap_or("");
            let kind = match get(k).to_lowercase().as_str() {
                "r" | "revolute" => JointKind::Revolute,
                "p" | "prismatic" => JointKind::Prismatic,
                _ => {
                    return Err(TableError::Kind {
                        line,
                        found: get(k).into(),
                    })
                }
            };
            rows.push(DhRow {
                kind,
                d: cell(get(d), "d", d.unit.as_deref(), line)?,
                a: cell(get(a), "a", a.unit.as_deref(), line)?,
                theta: cell(get(t), "theta", t.unit.as_deref(), line)?,
                alpha: cell(get(al), "alpha", al.unit.as_deref(), line)?,
            });
        }
        if columns.is_none() {
            return Err(TableError::Header {
                line: text.lines().count().max(1),
                problem: "no header (kind, d, a, theta, alpha)".into(),
            });
        }
        DhTable::new(convention, rows)
    }
}

impl fmt::Display for DhTable {
    /// The text format, in metres and radians, with every digit (`parse` reads it back
    /// exactly).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let convention = match self.convention {
            Convention::Standard => "standard",
            Convention::Modified => "modified",
        };
        writeln!(f, "convention, {convention}")?;
        writeln!(f, "kind, d [m], a [m], theta [rad], alpha [rad]")?;
        for r in &self.rows {
            let kind = match r.kind {
                JointKind::Revolute => 'R',
                JointKind::Prismatic => 'P',
            };
            let [d, a, theta, alpha] = [r.d.si(), r.a.si(), r.theta.si(), r.alpha.si()].map(exact);
            writeln!(f, "{kind}, {d}, {a}, {theta}, {alpha}")?;
        }
        Ok(())
    }
}

/// A number that reads back to the same `f64`: plain (`0.4318`) where that is short, else
/// with an exponent.
fn exact(x: f64) -> String {
    if x == 0.0 || (1e-5..1e15).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

impl<R: Robot> From<&SerialChain<R>> for DhTable {
    fn from(chain: &SerialChain<R>) -> Self {
        DhTable {
            convention: chain.convention(),
            rows: chain.rows().to_vec(),
        }
    }
}
