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
//! Ten more columns, all or none, give the body each joint moves, in its DH link frame, for
//! [`crate::dynamics`]: `mass`, the centre of mass `cx, cy, cz`, and the inertia tensor about
//! it `ixx, iyy, izz, ixy, ixz, iyz` (the tensor's entries, URDF's sign):
//!
//! ```
//! use kinestat::dynamics::Gravity;
//! use kinestat::joint::Rr;
//! use kinestat::robot::JointPositions;
//! use kinestat::table::DhTable;
//! kinestat::robot!(pub Planar: Rr);
//! let table: DhTable = "kind, d [m], a [m], theta [deg], alpha [deg], mass [kg], cx [mm], cy [mm], cz [mm], \
//!                       ixx [kg m^2], iyy [kg m^2], izz [kg m^2], ixy [kg m^2], ixz [kg m^2], iyz [kg m^2]
//!     R, 0, 1.0, 0, 0, 3, -400, 0, 0, 0.01, 0.01, 0.25, 0, 0, 0
//!     R, 0, 0.8, 0, 0, 2, -500, 0, 0, 0.01, 0.01, 0.1, 0, 0, 0"
//!     .replace("\\\n", "")
//!     .parse()
//!     .unwrap();
//! let arm = table.dynamics::<Planar>(Gravity::standard()).unwrap();
//! assert_eq!(arm.bodies()[0].mass().si(), 3.0);
//! let _ = arm.gravity_forces(&JointPositions::from_si_array([0.3, 0.2])).unwrap();
//! ```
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

use alloc::format;
use alloc::string::String;
use alloc::string::ToString;
use alloc::vec;
use alloc::vec::Vec;
use core::fmt;
use core::str::FromStr;

use crate::chain::{ChainError, Convention, DhRow, Rows, SerialChain};
use crate::dimension::{Angle, Dimension, Length, Mass, MomentOfInertia, Quantity};
use crate::dynamics::{Dynamics, DynamicsError, Gravity};
use crate::inertia::{Bodies, RigidBody};
use crate::joint::{JointKind, JointList};
use crate::parse::{parse_unit, ParseError};
use crate::robot::Base;
use crate::robot::Robot;
use crate::space::Shape;
use crate::typelevel::storage::Size as Len;

/// A Denavit–Hartenberg table whose joint kinds are known at run time.
#[derive(Clone, Debug, PartialEq)]
pub struct DhTable {
    convention: Convention,
    rows: Vec<DhRow>,
    /// The body of each link, when the table has the inertial columns.
    bodies: Option<Vec<RigidBody>>,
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
    /// Another number of bodies than rows.
    Bodies {
        /// Rows in the table.
        rows: usize,
        /// Bodies given.
        bodies: usize,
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
                write!(f, "line {line}: {found} cells, not as many as the header's")
            }
            TableError::Bodies { rows, bodies } => {
                write!(f, "{bodies} bodies for a table of {rows} rows")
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

impl core::error::Error for TableError {}

impl DhTable {
    /// A table from its rows; an error if it is empty or longer than [`MAX_JOINTS`]. (The
    /// parameters are checked finite when the table becomes a chain.)
    pub fn new(convention: Convention, rows: Vec<DhRow>) -> Result<Self, TableError> {
        match rows.len() {
            0 => Err(TableError::NoJoints),
            n if n > MAX_JOINTS => Err(TableError::TooManyJoints(n)),
            _ => Ok(DhTable {
                convention,
                rows,
                bodies: None,
            }),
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

    /// The table with the body each link carries (in its DH link frame); an error if their
    /// number is not the table's.
    pub fn with_bodies(mut self, bodies: Vec<RigidBody>) -> Result<Self, TableError> {
        if bodies.len() != self.rows.len() {
            return Err(TableError::Bodies {
                rows: self.rows.len(),
                bodies: bodies.len(),
            });
        }
        self.bodies = Some(bodies);
        Ok(self)
    }

    /// The bodies of the links, if the table has the inertial columns.
    pub fn bodies(&self) -> Option<&[RigidBody]> {
        self.bodies.as_deref()
    }

    /// The dynamics of the table's arm as robot `R` under `gravity`: an error if the table has
    /// no inertial columns ([`DynamicsError::NoBodies`]), does not have `R`'s joints, or a
    /// body is not one.
    pub fn dynamics<R: Robot>(
        &self,
        gravity: Gravity<Base<R>>,
    ) -> Result<Dynamics<R>, DynamicsError> {
        let chain = self.chain::<R>()?;
        let list = self.bodies.as_deref().ok_or(DynamicsError::NoBodies)?;
        let bodies = Bodies::<R>::new(
            <<<R::Joints as JointList>::Shape as Shape>::Len as Len>::array_from_fn(|k| {
                // In range: `chain` checked the count, and there is a body per row.
                list.get(k).copied().unwrap_or(RigidBody::MASSLESS)
            }),
        );
        Dynamics::new(chain, &bodies, gravity)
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

/// The columns, in the order [`DhTable`]'s `Display` writes them: five of the chain, then ten
/// of the bodies (all or none).
const COLUMNS: [&str; 15] = [
    "kind", "d", "a", "theta", "alpha", "mass", "cx", "cy", "cz", "ixx", "iyy", "izz", "ixy",
    "ixz", "iyz",
];
/// The chain's columns.
const CHAIN: usize = 5;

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

/// The dimension of column `slot`, and its name for messages; `None` for the kind.
fn column_dimension(slot: usize) -> Option<([i8; 7], &'static str)> {
    match slot {
        0 => None,
        1 | 2 | 6..=8 => Some((Length::EXPONENTS, "length")),
        3 | 4 => Some((Angle::EXPONENTS, "angle")),
        5 => Some((Mass::EXPONENTS, "mass")),
        _ => Some((MomentOfInertia::EXPONENTS, "moment of inertia")),
    }
}

/// The header's columns (the chain's five, and the bodies' ten if given), or why it is not
/// one.
fn header(cells: &[&str], line: usize) -> Result<Vec<Column>, TableError> {
    let problem = |p: String| TableError::Header { line, problem: p };
    if cells.len() != CHAIN && cells.len() != COLUMNS.len() {
        return Err(problem(format!(
            "{} columns, expected kind, d, a, theta, alpha (and, for the bodies, mass, cx, cy, cz, \
             ixx, iyy, izz, ixy, ixz, iyz)",
            cells.len()
        )));
    }
    let mut columns: Vec<Option<Column>> = vec![None; COLUMNS.len()];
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
        let unit = match (unit, column_dimension(slot)) {
            (None, _) => None,
            (Some(u), None) => return Err(problem(format!("the kind column has no unit ({u:?})"))),
            (Some(u), Some((exponents, what))) => {
                let (_, found) = parse_unit(u).map_err(|e| problem(e.to_string()))?;
                if found != exponents {
                    return Err(problem(format!("{u:?} is not a unit of {what}")));
                }
                Some(u.to_string())
            }
        };
        match columns.get_mut(slot) {
            Some(c @ None) => *c = Some(Column { index, unit }),
            _ => return Err(problem(format!("column {name:?} appears twice"))),
        }
    }
    let wanted = cells.len();
    let found: Vec<Column> = columns.into_iter().take(wanted).flatten().collect();
    if found.len() != wanted {
        return Err(problem(if wanted == CHAIN {
            "a column is missing".into()
        } else {
            "the body columns are mass, cx, cy, cz, ixx, iyy, izz, ixy, ixz, iyz, all or none"
                .into()
        }));
    }
    Ok(found)
}

impl FromStr for DhTable {
    type Err = TableError;

    /// Reads the format described in the [module documentation](self).
    fn from_str(text: &str) -> Result<Self, TableError> {
        let mut convention = Convention::Standard;
        let mut columns: Option<Vec<Column>> = None;
        let mut rows = Vec::new();
        let mut bodies = Vec::new();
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
            if cells.len() != cols.len() {
                return Err(TableError::Cells {
                    line,
                    found: cells.len(),
                });
            }
            if rows.len() == MAX_JOINTS {
                return Err(TableError::TooManyJoints(MAX_JOINTS + 1));
            }
            let get = |c: &Column| cells.get(c.index).copied().unwrap_or("");
            let [k, d, a, t, al] = match cols.get(..CHAIN) {
                Some([k, d, a, t, al]) => [k, d, a, t, al],
                _ => {
                    return Err(TableError::Cells {
                        line,
                        found: cells.len(),
                    })
                }
            };
            if let Some(body) = cols.get(CHAIN..).filter(|b| !b.is_empty()) {
                bodies.push(body_cells(body, &get, line)?);
            }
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
        let table = DhTable::new(convention, rows)?;
        if bodies.is_empty() {
            Ok(table)
        } else {
            table.with_bodies(bodies)
        }
    }
}

/// A body from the ten body columns of a row.
fn body_cells<'a>(
    columns: &[Column],
    get: &impl Fn(&Column) -> &'a str,
    line: usize,
) -> Result<RigidBody, TableError> {
    let value = |slot: usize| -> Result<f64, TableError> {
        let (Some(column), Some(name)) = (columns.get(slot - CHAIN), COLUMNS.get(slot)) else {
            return Err(TableError::Cells { line, found: 0 });
        };
        let unit = column.unit.as_deref();
        let text = get(column);
        Ok(match slot {
            5 => cell::<Mass>(text, name, unit, line)?.si(),
            6..=8 => cell::<Length>(text, name, unit, line)?.si(),
            _ => cell::<MomentOfInertia>(text, name, unit, line)?.si(),
        })
    };
    let mut v = [0.0; 10];
    for (slot, x) in (CHAIN..COLUMNS.len()).zip(v.iter_mut()) {
        *x = value(slot)?;
    }
    let [mass, cx, cy, cz, ixx, iyy, izz, ixy, ixz, iyz] = v;
    let i = Quantity::<MomentOfInertia>::from_si;
    Ok(RigidBody::from_inertia_tensor(
        Quantity::from_si(mass),
        [cx, cy, cz].map(Quantity::from_si),
        [
            [i(ixx), i(ixy), i(ixz)],
            [i(ixy), i(iyy), i(iyz)],
            [i(ixz), i(iyz), i(izz)],
        ],
    ))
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
        write!(f, "kind, d [m], a [m], theta [rad], alpha [rad]")?;
        if self.bodies.is_some() {
            write!(
                f,
                ", mass [kg], cx [m], cy [m], cz [m], ixx [kg m^2], iyy [kg m^2], izz [kg m^2], \
                 ixy [kg m^2], ixz [kg m^2], iyz [kg m^2]"
            )?;
        }
        writeln!(f)?;
        for (k, r) in self.rows.iter().enumerate() {
            let kind = match r.kind {
                JointKind::Revolute => 'R',
                JointKind::Prismatic => 'P',
            };
            let [d, a, theta, alpha] = [r.d.si(), r.a.si(), r.theta.si(), r.alpha.si()].map(exact);
            write!(f, "{kind}, {d}, {a}, {theta}, {alpha}")?;
            if let Some(body) = self.bodies.as_ref().and_then(|b| b.get(k)) {
                let c = body.centre_of_mass().map(|x| x.si());
                let t = body.inertia_tensor().map(|row| row.map(|x| x.si()));
                let [r0, r1, r2] = t;
                let numbers = [
                    body.mass().si(),
                    c[0],
                    c[1],
                    c[2],
                    r0[0],
                    r1[1],
                    r2[2],
                    r0[1],
                    r0[2],
                    r1[2],
                ]
                .map(exact);
                write!(f, ", {}", numbers.join(", "))?;
            }
            writeln!(f)?;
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
            bodies: None,
        }
    }
}
