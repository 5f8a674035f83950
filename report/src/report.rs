//! The report as data: rows of sections, the problems met while building them, and the
//! selection the options ask for.

use std::path::Path;

use kinestat::table::DhTable;

use crate::catalogue;
use crate::options::Options;
use crate::sections;

/// One row of the report.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// `joints`, `rules`, `3.2`, `3.3`, `decouple`, `rrrp2` or `det-poly`.
    pub section: &'static str,
    /// The manipulator's name.
    pub manipulator: String,
    /// The frames the row is about (`-` for none), grouped as `0,1,2` where results agree.
    pub frame: String,
    /// What is shown.
    pub quantity: String,
    /// Its value.
    pub value: Value,
}

/// The value of a row, as data: the output formats decide how it reads.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// Words: units of a determinant (`L^2 + L^4`), a verdict, a decomposition, a set.
    Text(String),
    /// Yes or no.
    Flag(bool),
    /// A number with the units of its quantity in powers of length (`L^4`) and the length
    /// unit it is in (`None` for metres), or without units (a coefficient).
    Number {
        /// The value.
        value: f64,
        /// Its units, if any.
        units: Option<String>,
        /// The length unit of the value, where it is not the metre.
        length_unit: Option<String>,
    },
    /// Numbers each with its unit (joint values, joint rates).
    Numbers {
        /// The values.
        values: Vec<f64>,
        /// The unit of each.
        units: Vec<String>,
        /// Decimals to print, or the shortest form with each unit after its number.
        decimals: Option<usize>,
    },
    /// What the types do with an operation, and the test that proves it.
    Rule {
        /// `compiles` or `rejected: …`.
        verdict: &'static str,
        /// The compile-fail or compile-pass test.
        test: &'static str,
    },
}

/// The rows built so far and what went wrong while building them.
#[derive(Default)]
pub struct Report {
    /// The rows, in the order the sections added them.
    pub rows: Vec<Row>,
    /// Problems, each with the manipulator it concerns (`-` for none).
    pub problems: Vec<(String, String)>,
}

impl Report {
    /// Adds a row.
    pub fn push(
        &mut self,
        section: &'static str,
        manipulator: &str,
        frame: &str,
        quantity: &str,
        value: Value,
    ) {
        self.rows.push(Row {
            section,
            manipulator: manipulator.into(),
            frame: frame.into(),
            quantity: quantity.into(),
            value,
        });
    }

    /// Records a problem with the arm `name`: the report goes on, then fails with status 1
    /// and says what happened, if the arm is among those selected.
    pub fn problem(&mut self, name: &str, message: String) {
        self.problems.push((name.to_string(), message));
    }
}

/// Why the report cannot run: a bad command line (status 2) or a failure while running
/// (status 1).
#[derive(Debug)]
pub enum Failure {
    /// The message, first line `error: …`.
    Usage(String),
    /// Each problem, one line each.
    Run(Vec<String>),
}

impl Failure {
    /// The exit status.
    pub fn status(&self) -> i32 {
        match self {
            Failure::Usage(_) => 2,
            Failure::Run(_) => 1,
        }
    }

    /// What to print on standard error.
    pub fn message(&self) -> String {
        match self {
            Failure::Usage(message) => message.clone(),
            Failure::Run(problems) => problems.iter().map(|p| format!("error: {p}\n")).collect(),
        }
    }
}

/// The rows the options ask for.
pub fn build(options: &Options) -> Result<Report, Failure> {
    let mut report = Report::default();
    if let Some(urdf) = &options.urdf {
        add_urdf(&mut report, options, urdf)?;
    } else if options.dh.is_empty() {
        sections::rules::add(&mut report);
        catalogue::each_arm(&mut catalogue::Tables {
            report: &mut report,
            options,
        });
        sections::det_poly::add(&mut report);
        if sections::rrrp2::add(&mut report).is_none() {
            report.problem(
                "RRRP-2",
                "the RRRP-2 demonstration (eq. 4.42–4.54) failed".into(),
            );
        }
    } else {
        for path in &options.dh {
            let (name, table) = read_dh(path)?;
            sections::tables::add(&mut report, options, &name, &table)
                .map_err(|e| Failure::Run(vec![format!("--dh {}: {e}", path.display())]))?;
        }
    }
    select(report, options)
}

/// The rows of a URDF arm (`--urdf`, feature `urdf`).
#[cfg(feature = "urdf")]
fn add_urdf(
    report: &mut Report,
    options: &Options,
    urdf: &crate::options::Urdf,
) -> Result<(), Failure> {
    let (name, arm) = read_urdf(urdf)?;
    sections::tables::add_urdf(report, options, &name, &arm)
        .map_err(|e| Failure::Run(vec![format!("--urdf {}: {e}", urdf.path.display())]))
}

/// Without the feature, `--urdf` says how to build the report that has it.
#[cfg(not(feature = "urdf"))]
fn add_urdf(
    _report: &mut Report,
    _options: &Options,
    urdf: &crate::options::Urdf,
) -> Result<(), Failure> {
    Err(Failure::Usage(format!(
        "error: --urdf needs the report built with its feature urdf: cargo run --release -p kinestat-report --features urdf -- --urdf {}",
        urdf.path.display()
    )))
}

/// A URDF file's chain between its base and tip links (the file's root and only leaf unless
/// given), and the name its rows go by: `ur5 base_link-tool0 (RRRRRR)`.
#[cfg(feature = "urdf")]
fn read_urdf(urdf: &crate::options::Urdf) -> Result<(String, kinestat::urdf::UrdfArm), Failure> {
    let path = &urdf.path;
    let fail =
        |e: &dyn std::fmt::Display| Failure::Run(vec![format!("--urdf {}: {e}", path.display())]);
    let text = std::fs::read_to_string(path).map_err(|e| fail(&e))?;
    let (roots, leaves) = kinestat::urdf::chain_ends(&text).map_err(|e| fail(&e))?;
    let pick =
        |given: &Option<String>, found: &[String], what: &str, option: &str| match (given, found) {
            (Some(link), _) => Ok(link.clone()),
            (None, [only]) => Ok(only.clone()),
            (None, _) => {
                let list: String = found.iter().map(|n| format!("\n  {n}")).collect();
                Err(Failure::Usage(format!(
                    "error: --urdf {}: {} {what} links; give {option} LINK:{list}",
                    path.display(),
                    found.len()
                )))
            }
        };
    let base = pick(&urdf.base, &roots, "root", "--base")?;
    let tip = pick(&urdf.tip, &leaves, "leaf", "--tip")?;
    let arm = kinestat::urdf::UrdfArm::from_urdf_str(&text, &base, &tip).map_err(|e| fail(&e))?;
    let kinds: String = arm
        .kinds()
        .iter()
        .map(|k| match k {
            kinestat::joint::JointKind::Revolute => 'R',
            kinestat::joint::JointKind::Prismatic => 'P',
        })
        .collect();
    let stem = path.file_stem().map_or(path.display().to_string(), |s| {
        s.to_string_lossy().into_owned()
    });
    Ok((format!("{stem} {base}-{tip} ({kinds})"), arm))
}

/// A DH table file and the name its rows go by: `scara (RRRP)`.
fn read_dh(path: &Path) -> Result<(String, DhTable), Failure> {
    let fail =
        |e: &dyn std::fmt::Display| Failure::Run(vec![format!("--dh {}: {e}", path.display())]);
    let text = std::fs::read_to_string(path).map_err(|e| fail(&e))?;
    let table: DhTable = text.parse().map_err(|e| fail(&e))?;
    let stem = path.file_stem().map_or(path.display().to_string(), |s| {
        s.to_string_lossy().into_owned()
    });
    let name = format!("{stem} ({})", table.kinds());
    Ok((name, table))
}

/// The selection of `--manipulator`, `--frame` and the check of `--joints`; then the
/// problems of the selected arms, if any.
fn select(mut report: Report, options: &Options) -> Result<Report, Failure> {
    if let Some(name) = &options.manipulator {
        let lower = name.to_lowercase();
        let keep = |arm: &str| arm.to_lowercase().contains(&lower);
        report.rows.retain(|r| keep(&r.manipulator));
        report.problems.retain(|(arm, _)| arm == "-" || keep(arm));
        if report.rows.is_empty() {
            let mut known = Vec::new();
            catalogue::each_arm(&mut catalogue::Names(&mut known));
            known.push(sections::rules::MANIPULATOR.to_string());
            let list: String = known.iter().map(|n| format!("\n  {n}")).collect();
            return Err(Failure::Usage(format!(
                "error: --manipulator: no manipulator's name contains {name:?}\nthe catalogue has:{list}"
            )));
        }
    }
    if let Some(frame) = &options.frame {
        select_frame(&mut report.rows, frame);
        if report.rows.iter().all(|r| r.frame == "-") {
            return Err(Failure::Usage(format!(
                "error: --frame: no selected manipulator has a frame {frame:?} (frames are 0 to n, general and t)"
            )));
        }
    }
    if let Some(given) = options.joints.given {
        let other: Vec<String> = report
            .rows
            .iter()
            .filter_map(|r| match (&r.value, r.section) {
                (Value::Numbers { values, .. }, "joints") if values.len() != given => {
                    Some(format!("{} ({})", r.manipulator, values.len()))
                }
                _ => None,
            })
            .collect();
        if !other.is_empty() {
            return Err(Failure::Usage(format!(
                "error: --joints gives {given} values, but these arms have other numbers of joints: {}; select arms with --manipulator",
                other.join(", ")
            )));
        }
    }
    if !report.problems.is_empty() {
        return Err(Failure::Run(
            report
                .problems
                .into_iter()
                .map(|(_, message)| message)
                .collect(),
        ));
    }
    Ok(report)
}

/// `--frame F`: the rows about frame `F` (and those about no frame); rows of grouped frames
/// (`0,1,2`) keep only the one asked for.
pub fn select_frame(rows: &mut Vec<Row>, frame: &str) {
    rows.retain_mut(|r| {
        if r.frame == "-" {
            return true;
        }
        let keep = r.frame.split(',').any(|f| f == frame);
        if keep {
            r.frame = frame.to_string();
        }
        keep
    });
}
