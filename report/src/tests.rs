//! The report's own checks, run by `cargo test`: the path a user's DH file takes gives the
//! very rows the typed catalogue chains give, and the options select and scale as they say.

use std::collections::BTreeMap;

use kinestat::analysis::{decouple_set, pseudo_inverse_witness, LengthPowers};
use kinestat::catalogue;
use kinestat::chain::{Jacobian, SerialChain};
use kinestat::decomposition::decompose;
use kinestat::frame::{Frame, TwistTransform};
use kinestat::joint::JointList;
use kinestat::nalgebra::{Rotation3, Vector3};
use kinestat::robot::{Base, JointPositions, Robot};
use kinestat::table::DhTable;
use kinestat::units::m;

use crate::catalogue::{each_arm, export, slug, Tables, Visit};
use crate::options::{LengthUnit, Options};
use crate::output::text;
use crate::report::{select_frame, Report, Row};
use crate::sections::tables::{decouple_rows, joint_values, joints_row, table_rows};

kinestat::frame!(
    /// A frame in general position (translated and turned from the base).
    General
);

fn general_frame<R: Robot>() -> TwistTransform<Base<R>, General> {
    TwistTransform::new(
        Rotation3::from_euler_angles(0.3, -0.2, 0.5),
        Vector3::new(0.31, -0.47, 0.23),
    )
}

/// Units of det(JᵀJ) (or det(J Jᵀ)) and decoupling for one Jacobian.
fn analyse<J: Robot, F: Frame>(j: &Jacobian<J, F>, redundant: bool) -> (String, bool) {
    let units = if redundant {
        LengthPowers::of_det_jjt(j).unwrap()
    } else {
        LengthPowers::of_det_jtj(j).unwrap()
    };
    (units.to_string(), pseudo_inverse_witness(j).is_ok())
}

/// Table rows for one catalogue arm from its typed chain: the reference the report's DH path
/// is checked against.
fn typed_rows<J: Robot>(
    report: &mut Report,
    options: &Options,
    name: &str,
    chain: &SerialChain<J>,
    redundant: bool,
) {
    let kinds = <J::Joints as JointList>::KINDS;
    joints_row(report, options, name, kinds);
    let values = joint_values(options, kinds);
    let q = JointPositions::<J>::from_si_fn(|i| values[i]);
    let mut results: Vec<(String, String, bool)> = Vec::new();
    for i in 0..=chain.joints() {
        match chain.link_jacobian(i, &q) {
            Ok(j) if j.check_finite().is_ok() => {
                let (u, d) = analyse(&j, redundant);
                results.push((i.to_string(), u, d));
            }
            Ok(_) => report.problem(name, format!("{name}: frame {i} is not finite")),
            Err(e) => report.problem(name, format!("{name}: {e}")),
        }
    }
    let j0 = match chain.jacobian::<0>(&q) {
        Ok(j0) if j0.check_finite().is_ok() => j0,
        _ => return,
    };
    let (u, d) = analyse(&j0.expressed_in(&general_frame()), redundant);
    results.push(("general".to_string(), u, d));
    let set = decouple_set(&j0).unwrap();
    let decomposition = decompose(&j0).unwrap();
    let at_point = set.point().map(|p| {
        let g = TwistTransform::<Base<J>, General>::new(Rotation3::identity(), -Vector3::from(p));
        let jt = j0.expressed_in(&g);
        if redundant {
            LengthPowers::of_det_jjt(&jt).unwrap()
        } else {
            LengthPowers::of_det_jtj(&jt).unwrap()
        }
    });
    decouple_rows(
        report,
        options,
        name,
        &set,
        (
            decomposition.inaccessible_twists().is_some(),
            decomposition.driving_wrenches().is_some(),
            decomposition.radical().len(),
        ),
        at_point.as_ref(),
        redundant,
    );
    table_rows(report, name, results, redundant);
}

/// Every arm through its typed chain.
struct Typed<'a>(&'a mut Report, &'a Options);

impl Visit for Typed<'_> {
    fn arm<J: Robot>(&mut self, name: &str, chain: &SerialChain<J>, redundant: bool) {
        typed_rows(self.0, self.1, name, chain, redundant);
    }
}

/// The rows of sections 3.2, 3.3 and `decouple` per arm, frames split.
fn by_arm(rows: &[Row]) -> BTreeMap<String, Vec<[String; 4]>> {
    let mut out: BTreeMap<String, Vec<[String; 4]>> = Default::default();
    for r in rows
        .iter()
        .filter(|r| matches!(r.section, "3.2" | "3.3" | "decouple"))
    {
        for frame in r.frame.split(',') {
            out.entry(r.manipulator.clone()).or_default().push([
                r.section.to_string(),
                frame.to_string(),
                r.quantity.clone(),
                text(&r.value),
            ]);
        }
    }
    for rows in out.values_mut() {
        rows.sort();
    }
    out
}

/// Every catalogue arm written as a DH table file and read back (the path a user's own arm
/// takes: revolute equivalent, prismatic columns, columns reordered) gives the very rows the
/// typed catalogue chain gives — units per frame, decouple frames, the decouple set and the
/// determinant at a decouple point. The arms put prismatic joints first (PR, SAR), in the
/// middle (RPR, GP66+1) and last (SCARA, RRRP), and redundant.
#[test]
fn a_users_dh_file_gives_the_typed_catalogue_rows() {
    let options = Options::default();
    let mut typed = Report::default();
    each_arm(&mut Typed(&mut typed, &options));
    let expected = by_arm(&typed.rows);
    assert_eq!(expected.len(), 21);
    assert!(typed.problems.is_empty(), "{:?}", typed.problems);
    let dir = std::env::temp_dir().join(format!("kinestat-report-{}", std::process::id()));
    export(&dir).unwrap();
    let mut user = Report::default();
    for name in expected.keys() {
        let path = dir.join(format!("{}.csv", slug(name)));
        let table: DhTable = std::fs::read_to_string(&path).unwrap().parse().unwrap();
        crate::sections::tables::add(&mut user, &options, name, &table).unwrap();
    }
    std::fs::remove_dir_all(&dir).unwrap();
    let found = by_arm(&user.rows);
    for (name, rows) in &expected {
        assert_eq!(found.get(name), Some(rows), "{name}");
    }
    // And the catalogue's own pass (what the report prints) is the user's path.
    let mut catalogue_rows = Report::default();
    each_arm(&mut Tables {
        report: &mut catalogue_rows,
        options: &options,
    });
    assert_eq!(by_arm(&catalogue_rows.rows), found);
}

/// `--frame 2`: the RRRP-2's rows for frame 2 only — `L^2 + L^4` and no decouple frame
/// (Table 3.2, eq. 4.40) — and the grouped rows split.
#[test]
fn frame_selects_the_rows_of_one_frame() {
    let mut report = Report::default();
    let arm = catalogue::rrrp2(0.7 * m, 0.45 * m).unwrap();
    typed_rows(&mut report, &Options::default(), "RRRP-2", &arm, false);
    let mut rows = report.rows;
    select_frame(&mut rows, "2");
    // The rows about no frame (the joint values) stay.
    assert!(rows.iter().all(|r| r.frame == "2" || r.section == "joints"));
    let value = |q: &str| text(&rows.iter().find(|r| r.quantity == q).unwrap().value);
    assert_eq!(value("units of Det[JᵀJ]"), "L^2 + L^4");
    assert_eq!(value("J† consistent (decouple frame)"), "no");
    select_frame(&mut rows, "0");
    assert!(rows.iter().all(|r| r.section == "joints"));
}

/// `--units mm`: the determinant at a decouple point, `L^2` for the RRRP-2 (Table 3.2,
/// frame 0), is 10⁶ times its value in m², and the decouple set's geometry is in mm.
#[test]
fn units_change_the_numbers_by_their_powers_of_length() {
    let arm = catalogue::rrrp2(0.7 * m, 0.45 * m).unwrap();
    let run = |unit: &str| {
        let options = Options {
            length: LengthUnit::parse(unit).unwrap(),
            ..Options::default()
        };
        let mut report = Report::default();
        typed_rows(&mut report, &options, "RRRP-2", &arm, false);
        report.rows
    };
    let (metres, millimetres) = (run("m"), run("mm"));
    let t = |rows: &[Row]| text(&rows.iter().find(|r| r.frame == "t").unwrap().value);
    let det = |rows: &[Row]| -> f64 { t(rows).split(' ').next().unwrap().parse().unwrap() };
    let (a, b) = (det(&metres), det(&millimetres));
    assert!((b / a - 1e6).abs() < 1e6 * 1e-6, "{a} m^2 vs {b} mm^2");
    assert!(
        t(&millimetres).ends_with("(L^2, lengths in mm)"),
        "{}",
        t(&millimetres)
    );
    // At generic configurations the RRRP-2 decouples on a plane (tests/decouple_sets.rs).
    let set = |rows: &[Row]| {
        text(
            &rows
                .iter()
                .find(|r| r.quantity == "decouple set")
                .unwrap()
                .value,
        )
    };
    assert!(set(&metres).contains(") m with normal"), "{}", set(&metres));
    assert!(
        set(&millimetres).contains(") mm with normal"),
        "{}",
        set(&millimetres)
    );
}
