//! Sections `joints`, `3.2`/`3.3` and `decouple` for one arm given by its DH table, by the
//! library's analysis of arms known only at run time (`kinestat::runtime`: the revolute
//! equivalent, columns ordered revolute first).

use kinestat::analysis::{DecoupleSet, LengthPowers};
use kinestat::joint::JointKind;
use kinestat::runtime::RuntimeError;
use kinestat::table::DhTable;
use kinestat::Quantity;

use crate::options::Options;
use crate::report::{Report, Value};

/// The rows of the arm `name` with the DH table `table`; an error for an arm the report
/// cannot analyse at all (more than 7 joints), a problem recorded for one whose analysis
/// fails.
pub fn add(
    report: &mut Report,
    options: &Options,
    name: &str,
    table: &DhTable,
) -> Result<(), String> {
    let kinds: Vec<JointKind> = table.rows().iter().map(|r| r.kind).collect();
    joints_row(report, options, name, &kinds);
    let q = joint_values(options, &kinds);
    analysis_rows(
        report,
        options,
        name,
        &kinds,
        kinestat::runtime::analyse_table(table, &q),
    )
}

#[cfg(feature = "urdf")]
/// The rows of an arm read from URDF: the analysis of its base-frame Jacobian (the base frame
/// and a general frame: a URDF has no DH link frames).
pub fn add_urdf(
    report: &mut Report,
    options: &Options,
    name: &str,
    arm: &kinestat::urdf::UrdfArm,
) -> Result<(), String> {
    let kinds = arm.kinds();
    joints_row(report, options, name, &kinds);
    let q = joint_values(options, &kinds);
    let columns = arm.jacobian_columns(&q).map_err(|e| e.to_string())?;
    analysis_rows(
        report,
        options,
        name,
        &kinds,
        kinestat::runtime::analyse_base_columns(&kinds, &columns),
    )
}

/// The rows of an analysis, or its problem.
fn analysis_rows(
    report: &mut Report,
    options: &Options,
    name: &str,
    kinds: &[JointKind],
    analysis: Result<kinestat::runtime::ArmAnalysis, RuntimeError>,
) -> Result<(), String> {
    let analysis = match analysis {
        Ok(analysis) => analysis,
        Err(RuntimeError::TooManyJoints(n)) => {
            return Err(format!(
                "the report analyses arms of up to 7 joints; {name} has {n}"
            ))
        }
        Err(e) => {
            report.problem(name, format!("{name}: {e}"));
            return Ok(());
        }
    };
    let redundant = kinds.len() > 6;
    let d = analysis.decompositions;
    decouple_rows(
        report,
        options,
        name,
        &analysis.decouple_set,
        (
            d.inaccessible_twists,
            d.driving_wrenches,
            d.radical_dimension,
        ),
        analysis.det_at_decouple_point.as_ref(),
        redundant,
    );
    let results = analysis
        .frames
        .iter()
        .map(|f| {
            (
                f.frame.to_string(),
                f.det_units.to_string(),
                f.pseudo_inverse_consistent,
            )
        })
        .collect();
    table_rows(report, name, results, redundant);
    Ok(())
}

/// The joint values in use for an arm with joints `kinds`: `--joints` (or the defaults), a
/// prismatic joint's value in the `--units` length unit, as SI numbers.
pub fn joint_values(options: &Options, kinds: &[JointKind]) -> Vec<f64> {
    kinds
        .iter()
        .zip(options.joints.values)
        .map(|(kind, v)| match kind {
            JointKind::Revolute => v,
            JointKind::Prismatic => v * options.length.si,
        })
        .collect()
}

/// The `joints` row of an arm: the values its tables use, with their units.
pub fn joints_row(report: &mut Report, options: &Options, name: &str, kinds: &[JointKind]) {
    let units = kinds
        .iter()
        .map(|kind| match kind {
            JointKind::Revolute => "rad".to_string(),
            JointKind::Prismatic => options.length.symbol.clone(),
        })
        .collect();
    let values = options
        .joints
        .values
        .iter()
        .take(kinds.len())
        .copied()
        .collect();
    report.push(
        "joints",
        name,
        "-",
        "joint values",
        Value::Numbers {
            values,
            units,
            decimals: None,
        },
    );
}

/// Sections 3.2/3.3 and `decouple` from per-frame results (frame, units of the
/// determinant, whether `J†` is consistent): frames with equal results are grouped, as the
/// seed prints them.
pub fn table_rows(
    report: &mut Report,
    name: &str,
    results: Vec<(String, String, bool)>,
    redundant: bool,
) {
    let section = if redundant { "3.3" } else { "3.2" };
    let quantity = if redundant {
        "units of Det[J Jᵀ]"
    } else {
        "units of Det[JᵀJ]"
    };
    let mut groups: Vec<(Vec<String>, String, bool)> = Vec::new();
    for (frame, units, decouples) in results {
        match groups
            .iter_mut()
            .find(|(_, u, d)| *u == units && *d == decouples)
        {
            Some(g) => g.0.push(frame),
            None => groups.push((vec![frame], units, decouples)),
        }
    }
    for (frames, units, decouples) in groups {
        let frame = frames.join(",");
        let consistent = if units.contains('+') {
            "inconsistent"
        } else {
            "consistent"
        };
        report.push(section, name, &frame, quantity, Value::Text(units));
        report.push(
            section,
            name,
            &frame,
            "determinant",
            Value::Text(consistent.into()),
        );
        report.push(
            "decouple",
            name,
            &frame,
            "J† consistent (decouple frame)",
            Value::Flag(decouples),
        );
    }
}

/// Section `decouple`: the decouple set in the base frame, which decompositions of ch. 6.2–6.5
/// exist there (inaccessible twists, driving wrenches, the radical's dimension) and, at a
/// point of the set, the manipulability measure, which is consistent there.
pub fn decouple_rows(
    report: &mut Report,
    options: &Options,
    name: &str,
    set: &DecoupleSet,
    (inaccessible, driving, radical): (bool, bool, usize),
    at_point: Option<&LengthPowers>,
    redundant: bool,
) {
    let split = match (inaccessible, driving) {
        (true, true) => "V = V_f ⊕ V_i and W = W_d ⊕ W_c",
        (true, false) => "V = V_f ⊕ V_i; W_nc is no subspace",
        (false, true) => "W = W_d ⊕ W_c; V_nf is no subspace",
        (false, false) => "none: V_nf and W_nc are no subspaces",
    };
    let radical = match radical {
        0 => "{0}: the defect is empty".to_string(),
        k => format!("dimension {k}: the defect is not empty (no subspace)"),
    };
    let length = &options.length;
    let shown = match set.display_in(&length.symbol) {
        Ok(shown) => shown.to_string(),
        Err(_) => set.to_string(),
    };
    for (quantity, value) in [
        ("inaccessible twists, driving wrenches", split.to_string()),
        ("radical ΔV_f ∩ W_c", radical),
        ("decouple set", shown),
    ] {
        report.push("decouple", name, "0", quantity, Value::Text(value));
    }
    if let Some(units) = at_point {
        let what = if redundant {
            "Det[J Jᵀ] at a decouple point"
        } else {
            "Det[JᵀJ] at a decouple point"
        };
        let value = Value::Number {
            value: units.value_in(Quantity::from_si(length.si)),
            units: Some(units.to_string()),
            length_unit: (length.symbol != "m").then(|| length.symbol.clone()),
        };
        report.push("decouple", name, "t", what, value);
    }
}
