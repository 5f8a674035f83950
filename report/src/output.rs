//! The output formats: readable tables, tab-separated rows, JSON. They only read the rows.

use std::fmt::Write;

use serde_json::{json, Map, Value as Json};

use crate::options::{Format, Options, LEGEND};
use crate::report::{Report, Row, Value};

/// The report in the format the options ask for.
pub fn render(report: &Report, options: &Options) -> String {
    match options.format {
        Format::Table => table(&report.rows),
        Format::Tsv => tsv(&report.rows),
        Format::Json => json(&report.rows, options),
    }
}

/// A number as the report prints it, to 7 significant digits: fixed point where that is
/// readable (1e-3 to 1e6), else scientific (`5.748057e10`).
pub fn number(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else if (1e-3..1e6).contains(&x.abs()) {
        let decimals = (6 - x.abs().log10().floor() as i32).clamp(0, 9) as usize;
        format!("{x:.decimals$}")
    } else {
        format!("{x:.6e}")
    }
}

/// A value as the tables and the TSV rows write it.
pub fn text(value: &Value) -> String {
    match value {
        Value::Text(text) => text.clone(),
        Value::Flag(yes) => if *yes { "yes" } else { "no" }.into(),
        Value::Number {
            value,
            units,
            length_unit,
        } => match (units, length_unit) {
            (None, _) => number(*value),
            (Some(units), None) => format!("{} ({units})", number(*value)),
            (Some(units), Some(length)) => {
                format!("{} ({units}, lengths in {length})", number(*value))
            }
        },
        Value::Numbers {
            values,
            units,
            decimals,
        } => {
            let shown: Vec<String> = match decimals {
                Some(p) => values.iter().map(|x| format!("{x:.p$}")).collect(),
                None => values
                    .iter()
                    .zip(units)
                    .map(|(x, unit)| format!("{x} {unit}"))
                    .collect(),
            };
            shown.join(", ")
        }
        Value::Rule { verdict, test } => format!("{verdict} [{test}]"),
    }
}

/// The section titles of the readable tables, in order.
const TITLES: [(&str, &str); 7] = [
    ("joints", "Joint values used by the tables below"),
    (
        "rules",
        "The type rules on a planar R-P arm's Jacobian (each rejection is a compile-fail test)",
    ),
    ("3.2", "Table 3.2 — units of Det[JᵀJ] for non-redundant manipulators"),
    ("3.3", "Table 3.3 — units of Det[J Jᵀ] for redundant manipulators"),
    (
        "decouple",
        "Decouple frames (Definition 1): is J† physically consistent in the frame?",
    ),
    (
        "rrrp2",
        "RRRP-2, eq. 4.42–4.54: J† V depends on the frame and the units; J# V does not",
    ),
    (
        "det-poly",
        "Determinants as polynomials in the link parameters (θᵢ = i rad; eq. A.7 for the general RRR)",
    ),
];

/// Readable tables, one per section, columns as wide as their longest entry.
fn table(rows: &[Row]) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "kinestat report — physical consistency of Jacobian functions (Schwartz 1995)\n\n{LEGEND}\n"
    );
    for (section, title) in TITLES {
        let selected: Vec<(&Row, String)> = rows
            .iter()
            .filter(|r| r.section == section)
            .map(|r| (r, text(&r.value)))
            .collect();
        if selected.is_empty() {
            continue;
        }
        let _ = writeln!(out, "{title}");
        let width = |column: fn(&Row) -> &str, heading: &str| {
            selected
                .iter()
                .map(|(r, _)| column(r).chars().count())
                .fold(heading.chars().count(), usize::max)
        };
        let w_name = width(|r| &r.manipulator, "manipulator");
        let w_frame = width(|r| &r.frame, "frame");
        let w_quantity = width(|r| &r.quantity, "quantity");
        let _ = writeln!(
            out,
            "  {:<w_name$}  {:<w_frame$}  {:<w_quantity$}  value",
            "manipulator", "frame", "quantity"
        );
        for (r, value) in selected {
            let _ = writeln!(
                out,
                "  {:<w_name$}  {:<w_frame$}  {:<w_quantity$}  {value}",
                r.manipulator, r.frame, r.quantity
            );
        }
        let _ = writeln!(out);
    }
    out
}

/// One row per frame (the readable tables group equal frames as the seed does); the `rules`
/// section is for reading only.
fn tsv(rows: &[Row]) -> String {
    let mut out = String::from("section\tmanipulator\tframe\tquantity\tvalue\n");
    for r in rows.iter().filter(|r| r.section != "rules") {
        let value = text(&r.value);
        for frame in r.frame.split(',') {
            let _ = writeln!(
                out,
                "{}\t{}\t{frame}\t{}\t{value}",
                r.section, r.manipulator, r.quantity
            );
        }
    }
    out
}

/// The rows as data: `{"report": …, "length_unit": …, "rows": [{"section", "manipulator",
/// "frames", "quantity", "value", …}]}`, numbers as JSON numbers, units in fields of their
/// own.
fn json(rows: &[Row], options: &Options) -> String {
    let rows: Vec<Json> = rows
        .iter()
        .map(|r| {
            let mut row = Map::new();
            row.insert("section".into(), json!(r.section));
            row.insert("manipulator".into(), json!(r.manipulator));
            let frames: Vec<&str> = match r.frame.as_str() {
                "-" => Vec::new(),
                frames => frames.split(',').collect(),
            };
            row.insert("frames".into(), json!(frames));
            row.insert("quantity".into(), json!(r.quantity));
            match &r.value {
                Value::Text(text) => {
                    row.insert("value".into(), json!(text));
                }
                Value::Flag(yes) => {
                    row.insert("value".into(), json!(yes));
                }
                Value::Number {
                    value,
                    units,
                    length_unit,
                } => {
                    row.insert("value".into(), json!(value));
                    if let Some(units) = units {
                        row.insert("units".into(), json!(units));
                    }
                    if let Some(length) = length_unit {
                        row.insert("length_unit".into(), json!(length));
                    }
                }
                Value::Numbers { values, units, .. } => {
                    row.insert("value".into(), json!(values));
                    row.insert("units".into(), json!(units));
                }
                Value::Rule { verdict, test } => {
                    row.insert("value".into(), json!(verdict));
                    row.insert("test".into(), json!(test));
                }
            }
            Json::Object(row)
        })
        .collect();
    let document = json!({
        "report": "kinestat-report",
        "version": env!("CARGO_PKG_VERSION"),
        "length_unit": options.length.symbol,
        "rows": rows,
    });
    let mut out = serde_json::to_string_pretty(&document).unwrap_or_default();
    out.push('\n');
    out
}
