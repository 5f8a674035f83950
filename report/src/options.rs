//! The command line, parsed once into [`Options`]: every other module takes the options as a
//! value.

use std::path::PathBuf;

use kinestat::dimension::Length;
use kinestat::Quantity;

use crate::report::Failure;

/// What the report was asked for.
#[derive(Clone, Debug)]
pub struct Options {
    /// How the rows are written.
    pub format: Format,
    /// Only the manipulators whose name contains this (lower case).
    pub manipulator: Option<String>,
    /// Only the rows about this frame.
    pub frame: Option<String>,
    /// The joint values in use (rad, or the length unit), and whether `--joints` gave them.
    pub joints: Joints,
    /// The length unit of prismatic joint values, decouple-set points and determinants.
    pub length: LengthUnit,
    /// DH table files to analyse instead of the catalogue.
    pub dh: Vec<PathBuf>,
    /// A URDF file to analyse instead of the catalogue, with the chain's base and tip links
    /// if given.
    pub urdf: Option<Urdf>,
    /// Write the catalogue's DH tables to this folder, and nothing else.
    pub export_dh: Option<PathBuf>,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            format: Format::Table,
            manipulator: None,
            frame: None,
            joints: Joints::default(),
            length: LengthUnit::metre(),
            dh: Vec::new(),
            urdf: None,
            export_dh: None,
        }
    }
}

/// `--urdf FILE [--base LINK] [--tip LINK]`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Urdf {
    /// The file.
    pub path: PathBuf,
    /// The chain's base link (default: the file's root).
    pub base: Option<String>,
    /// The chain's tip link (default: the file's only leaf).
    pub tip: Option<String>,
}

/// The output format (`--format`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// Readable tables, frames with equal results grouped as the seed prints them.
    Table,
    /// Tab-separated rows, one per frame.
    Tsv,
    /// The rows as JSON data: numbers as numbers, units apart.
    Json,
}

/// Default joint values (rad or the length unit), generic in the sense of the seed's tables.
pub const DEFAULT_JOINTS: [f64; 7] = [0.37, -0.81, 1.23, 0.52, -0.44, 0.9, 0.3];

/// The joint values of the tables: `--joints`, padded with the defaults.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Joints {
    /// A value per joint, for arms of up to 7 joints.
    pub values: [f64; 7],
    /// How many `--joints` gave (`None`: the defaults, for arms of any joint count).
    pub given: Option<usize>,
}

impl Default for Joints {
    fn default() -> Self {
        Joints {
            values: DEFAULT_JOINTS,
            given: None,
        }
    }
}

/// A length unit as the user wrote it (`--units mm`), and its size.
#[derive(Clone, Debug, PartialEq)]
pub struct LengthUnit {
    /// Its size in metres.
    pub si: f64,
    /// As written.
    pub symbol: String,
}

impl LengthUnit {
    /// The metre, the default.
    pub fn metre() -> Self {
        LengthUnit {
            si: 1.0,
            symbol: "m".into(),
        }
    }

    /// The unit written `text`, if it is a unit of length.
    pub fn parse(text: &str) -> Option<Self> {
        let one: Quantity<Length> = format!("1 {text}").parse().ok()?;
        Some(LengthUnit {
            si: one.si(),
            symbol: text.trim().to_string(),
        })
    }
}

/// What the command line asks: an answer printed as it is (`--help`, `--version`), or a
/// report.
pub enum Parsed {
    /// Text to print, with exit status 0.
    Answer(String),
    /// The report with these options.
    Run(Box<Options>),
}

/// What the report's notation means, printed once (and in `--help`).
pub const LEGEND: &str =
    "Notation: U = dimensionless; L^k = the k-th power of length. A determinant whose units are a
sum such as L^2 + L^4 adds terms of different powers of length, so its value depends on the
length unit: it is physically inconsistent. Frames: 0, 1, ..., n are the link frames (0 the
base); general = a frame translated and turned from the base; t = the frame at a decouple point,
with the base's axes. Joint values: rad for revolute joints, the length unit for prismatic ones.";

/// The command line: every option, its value's form, and the legend in `--help`.
fn command() -> clap::Command {
    use clap::{Arg, ArgAction, Command};
    Command::new("kinestat-report")
        .version(env!("CARGO_PKG_VERSION"))
        .about("The physical consistency of Jacobian functions (Schwartz 1995): the seed's tables, computed")
        .after_help(LEGEND)
        .arg(
            Arg::new("format")
                .long("format")
                .value_name("FORMAT")
                .value_parser(["table", "tsv", "json"])
                .default_value("table")
                .help("table: readable tables; tsv: tab-separated rows (section, manipulator, frame, quantity, value); json: the rows as data, numbers and units apart"),
        )
        .arg(
            Arg::new("manipulator")
                .long("manipulator")
                .value_name("NAME")
                .help("only the manipulators whose name contains NAME (case-insensitive), in every section"),
        )
        .arg(
            Arg::new("frame")
                .long("frame")
                .value_name("F")
                .help("only the rows about frame F: 0, 1, ..., n, general or t"),
        )
        .arg(
            Arg::new("joints")
                .long("joints")
                .value_name("q1,q2,...")
                .help("joint values, one per joint of each selected arm: rad for revolute joints, UNIT for prismatic ones (default: 0.37,-0.81,1.23,0.52,-0.44,0.9,0.3)"),
        )
        .arg(
            Arg::new("units")
                .long("units")
                .value_name("UNIT")
                .help("the length unit of prismatic joint values, decouple-set geometry and determinants (m, cm, mm, um, km, in, ft; default m)"),
        )
        .arg(
            Arg::new("dh")
                .long("dh")
                .value_name("FILE")
                .action(ArgAction::Append)
                .help("analyse the arm in FILE (a DH table: format in kinestat::table) instead of the catalogue; repeatable"),
        )
        .arg(
            Arg::new("urdf")
                .long("urdf")
                .value_name("FILE")
                .conflicts_with("dh")
                .help("analyse the arm in the URDF file FILE (its movable joints between --base and --tip) instead of the catalogue"),
        )
        .arg(
            Arg::new("base")
                .long("base")
                .value_name("LINK")
                .requires("urdf")
                .help("with --urdf: the chain's base link (default: the file's root link)"),
        )
        .arg(
            Arg::new("tip")
                .long("tip")
                .value_name("LINK")
                .requires("urdf")
                .help("with --urdf: the chain's tip link (default: the file's only leaf link; needed where the file has more than one)"),
        )
        .arg(
            Arg::new("export-dh")
                .long("export-dh")
                .value_name("DIR")
                .help("write the catalogue's arms to DIR as DH table files, one per arm, and stop"),
        )
}

/// Parses the arguments (without the program name).
pub fn parse<I: IntoIterator<Item = String>>(args: I) -> Result<Parsed, Failure> {
    use clap::error::ErrorKind;
    let matches = match command().no_binary_name(true).try_get_matches_from(args) {
        Ok(matches) => matches,
        // `--help` and `--version` are answers, not errors.
        Err(e) if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) => {
            return Ok(Parsed::Answer(e.render().to_string()))
        }
        // clap's message in one line: its first, with the pointer to `--help`.
        Err(e) => {
            let text = e.render().to_string();
            let mut lines = text.lines().map(str::trim).filter(|l| !l.is_empty());
            let mut first = lines.next().unwrap_or("error: bad arguments").to_string();
            // "… were not provided:" names them on the next line.
            if first.ends_with(':') {
                if let Some(next) = lines.next() {
                    first = format!("{first} {next}");
                }
            }
            return Err(Failure::Usage(format!("{first} (see --help)")));
        }
    };
    let get = |name: &str| matches.get_one::<String>(name).cloned();
    let mut options = Options {
        format: match get("format").as_deref() {
            Some("tsv") => Format::Tsv,
            Some("json") => Format::Json,
            _ => Format::Table,
        },
        manipulator: get("manipulator"),
        frame: get("frame"),
        export_dh: get("export-dh").map(PathBuf::from),
        urdf: get("urdf").map(|path| Urdf {
            path: PathBuf::from(path),
            base: get("base"),
            tip: get("tip"),
        }),
        dh: matches
            .get_many::<String>("dh")
            .map(|v| v.map(PathBuf::from).collect())
            .unwrap_or_default(),
        ..Options::default()
    };
    if let Some(list) = get("joints") {
        let values = parse_joints(&list).map_err(Failure::Usage)?;
        options.joints.values[..values.len()].copy_from_slice(&values);
        options.joints.given = Some(values.len());
    }
    if let Some(unit) = get("units") {
        options.length = LengthUnit::parse(&unit).ok_or_else(|| {
            Failure::Usage(format!(
                "error: --units: {unit:?} is not a unit of length (m, mm, in, ...)"
            ))
        })?;
    }
    Ok(Parsed::Run(Box::new(options)))
}

/// `--joints`: comma-separated finite numbers, at most 7, each at most 1e6 in size (rad or the
/// length unit): beyond that no angle or length of an arm is meant.
fn parse_joints(list: &str) -> Result<Vec<f64>, String> {
    let values = list
        .split(',')
        .map(|x| {
            let x = x.trim();
            match x.parse::<f64>() {
                Ok(v) if v.is_finite() && v.abs() <= 1e6 => Ok(v),
                Ok(_) => Err(format!(
                    "error: --joints: {x} is not a joint value (finite, at most 1e6 in size)"
                )),
                Err(_) => Err(format!("error: --joints: {x:?} is not a number")),
            }
        })
        .collect::<Result<Vec<f64>, String>>()?;
    if values.len() > 7 {
        return Err(format!(
            "error: --joints: {} values given; the report's arms have at most 7 joints",
            values.len()
        ));
    }
    Ok(values)
}
