//! The report as a command: every bad input is an error whose first line says what went wrong
//! and a non-zero exit status (2 for a bad command line, 1 for a failure while running: a file
//! that cannot be read, an analysis that cannot be done), and good input prints the tables.

use std::process::{Command, Output};

fn report(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_kinestat-report"))
        .args(args)
        .output()
        .expect("the report runs")
}

/// The status, and stderr as text; stdout must be empty when it fails.
fn fails(args: &[&str], status: i32) -> String {
    let out = report(args);
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(status), "{args:?}: {stderr}");
    assert!(out.stdout.is_empty(), "{args:?} printed a report as well");
    assert_eq!(
        stderr.trim_end().lines().count(),
        1,
        "{args:?}: not one line: {stderr}"
    );
    assert!(stderr.starts_with("error: "), "{args:?}: {stderr}");
    stderr
}

#[test]
fn unknown_options_and_bad_values_are_usage_errors() {
    assert!(fails(&["--bogus"], 2).contains("'--bogus'"));
    assert!(fails(&["--format", "xml"], 2).contains("'xml'"));
    assert!(fails(&["--units"], 2).contains("--units"));
    assert!(fails(&["--dh"], 2).contains("--dh"));
    assert!(fails(&["--units", "s"], 2).contains("not a unit of length"));
    assert!(fails(&["--joints", "1,x"], 2).contains("\"x\" is not a number"));
    assert!(fails(&["--joints", "1,2,3,4,5,6,7,8"], 2).contains("at most 7 joints"));
}

#[test]
fn a_frame_or_manipulator_that_does_not_exist_is_an_error() {
    assert!(fails(&["--frame", "99"], 2).contains("frame \"99\""));
    // A short first line, then the catalogue, one arm per line.
    let out = report(&["--manipulator", "nosuch"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    let stderr = String::from_utf8_lossy(&out.stderr);
    let first = stderr.lines().next().unwrap();
    assert!(
        first.starts_with("error: ") && first.contains("\"nosuch\""),
        "{stderr}"
    );
    assert!(first.chars().count() <= 80, "{first}");
    assert!(
        stderr.lines().any(|l| l.trim() == "SCARA (RRRP)"),
        "{stderr}"
    );
    assert!(stderr.lines().all(|l| l.chars().count() <= 80), "{stderr}");
    // Frame 5 exists for the P50 but not for the SCARA.
    assert!(fails(&["--manipulator", "scara", "--frame", "5"], 2).contains("frame \"5\""));
}

#[test]
fn joint_values_must_match_the_arms_and_be_meant() {
    // Two values for arms of three and more joints: no silent defaults for the rest.
    let message = fails(&["--joints", "1,2"], 2);
    assert!(message.contains("SCARA (RRRP) (4)"), "{message}");
    assert!(fails(&["--joints", "1e308,1,1,1"], 2).contains("1e308"));
    assert!(fails(&["--joints", "NaN,1,1,1"], 2).contains("NaN"));
    // The right count for the selected arm is accepted, and the values are printed.
    let out = report(&["--manipulator", "scara", "--joints", "0.1,0.2,0.3,0.4"]);
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("0.1 rad, 0.2 rad, 0.3 rad, 0.4 m"), "{text}");
}

#[test]
fn an_arm_whose_numbers_overflow_is_an_analysis_error() {
    let dir = std::env::temp_dir().join(format!("kinestat-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let huge = dir.join("huge.csv");
    std::fs::write(
        &huge,
        "kind, d [m], a [m], theta [rad], alpha [rad]\nR, 0, 1e308, 0, 0\nR, 0, 1e308, 0, 0\n",
    )
    .unwrap();
    // The Jacobian of links of 1e308 m is computed in the arm's own unit (2¹⁰²³ m), but
    // det(JᵀJ) ~ a⁴ is not an f64 in metres.
    let message = fails(&["--dh", huge.to_str().unwrap()], 1);
    assert!(message.contains("beyond the range of f64"), "{message}");
    // One joint of a = 1e308 mm: det(JᵀJ) = a² + 1 has a term beyond f64. It printed units
    // "0", "consistent" and exit status 0; now the analysis says why it has no answer.
    let one = dir.join("one.csv");
    std::fs::write(
        &one,
        "kind, d [mm], a [mm], theta [deg], alpha [deg]\nR, 0, 1e308, 0, 0\n",
    )
    .unwrap();
    let message = fails(&["--dh", one.to_str().unwrap(), "--units", "mm"], 1);
    assert!(message.contains("beyond the range of f64"), "{message}");
    // A file that does not exist, and one that is not a DH table: failures while running
    // (status 1), not usage errors.
    assert!(fails(&["--dh", dir.join("none.csv").to_str().unwrap()], 1).contains("none.csv"));
    let bad = dir.join("bad.csv");
    std::fs::write(&bad, "kind, d, a, theta, alpha\nR, 1, 0 m, 0 rad, 0 rad\n").unwrap();
    assert!(fails(&["--dh", bad.to_str().unwrap()], 1).contains("line 2"));
    // Exporting into a place that cannot be written: a file where a folder is wanted.
    let file = dir.join("a-file");
    std::fs::write(&file, "").unwrap();
    assert!(fails(&["--export-dh", file.to_str().unwrap()], 1).contains("--export-dh"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_report_says_what_its_notation_means_and_help_is_not_an_error() {
    let out = report(&[]);
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8_lossy(&out.stdout);
    for needle in [
        "U = dimensionless",
        "L^k",
        "general =",
        "t = the frame",
        "Spherical RRR",
        "joint values",
    ] {
        assert!(text.contains(needle), "{needle}");
    }
    // One spelling of JᵀJ, and no exponent without its sign-less digits spelled `e0`.
    assert!(!text.contains("J^T"));
    assert!(!text.contains("e0 "));
    let help = report(&["--help"]);
    assert_eq!(help.status.code(), Some(0));
    let help = String::from_utf8_lossy(&help.stdout);
    assert!(
        help.contains("--joints") && help.contains("U = dimensionless"),
        "{help}"
    );
}

#[test]
fn tsv_has_every_row_of_table_3_2() {
    let out = report(&["--format", "tsv"]);
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.lines().filter(|l| l.starts_with("3.2\t")).count() > 50);
    assert!(text.starts_with("section\tmanipulator\tframe\tquantity\tvalue\n"));
}

#[test]
fn version_is_an_answer() {
    let out = report(&["--version"]);
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        text.trim_end(),
        format!("kinestat-report {}", env!("CARGO_PKG_VERSION"))
    );
}

/// `--format json`: numbers are JSON numbers and units fields of their own, where the TSV
/// writes prose (`5.205263e10 (L^4, lengths in mm)`); the rows are the TSV's rows.
#[test]
fn json_gives_numbers_and_units_as_data() {
    let out = report(&["--format", "json", "--units", "mm"]);
    assert_eq!(out.status.code(), Some(0));
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(doc["length_unit"], "mm");
    let rows = doc["rows"].as_array().unwrap();
    let find = |manipulator: &str, quantity: &str| {
        rows.iter()
            .find(|r| r["manipulator"] == manipulator && r["quantity"] == quantity)
            .unwrap_or_else(|| panic!("{manipulator}: {quantity}"))
    };
    // The RRRP-2 decouples on a plane; at a point of it Det[JᵀJ] is of units L^2 (Table
    // 3.2, frame 0), here in mm².
    let det = find("RRRP-2", "Det[JᵀJ] at a decouple point");
    assert_eq!(det["units"], "L^2");
    assert_eq!(det["length_unit"], "mm");
    assert_eq!(det["frames"], serde_json::json!(["t"]));
    assert!(det["value"].as_f64().unwrap() > 0.0);
    // Joint values: numbers, each with its unit.
    let joints = find("SCARA (RRRP)", "joint values");
    assert_eq!(
        joints["value"],
        serde_json::json!([0.37, -0.81, 1.23, 0.52])
    );
    assert_eq!(
        joints["units"],
        serde_json::json!(["rad", "rad", "rad", "mm"])
    );
    // Decouple frames: booleans. Frame 0 of the RRRP-2 is one (eq. 4.39), frame 2 not (4.40).
    let flags: Vec<&serde_json::Value> = rows
        .iter()
        .filter(|r| {
            r["manipulator"] == "RRRP-2" && r["quantity"] == "J† consistent (decouple frame)"
        })
        .collect();
    let frame_of = |f: &str| {
        flags
            .iter()
            .find(|r| r["frames"].as_array().unwrap().iter().any(|x| x == f))
            .unwrap()["value"]
            .clone()
    };
    assert_eq!(frame_of("0"), serde_json::json!(true));
    assert_eq!(frame_of("2"), serde_json::json!(false));
    // As many rows, frames split, as the TSV (which leaves out the rules).
    let tsv = report(&["--format", "tsv", "--units", "mm"]);
    let tsv_rows = String::from_utf8_lossy(&tsv.stdout).lines().count() - 1;
    let json_rows: usize = rows
        .iter()
        .filter(|r| r["section"] != "rules")
        .map(|r| r["frames"].as_array().unwrap().len().max(1))
        .sum();
    assert_eq!(json_rows, tsv_rows);
}

/// `--manipulator` filters every section, the type rules (shown on a planar R-P arm) too.
#[test]
fn manipulator_filters_every_section() {
    let text = |args: &[&str]| String::from_utf8_lossy(&report(args).stdout).into_owned();
    let scara = text(&["--manipulator", "scara"]);
    assert!(!scara.contains("The type rules"), "{scara}");
    assert!(scara.contains("SCARA (RRRP)"));
    let rules = text(&["--manipulator", "r-p arm"]);
    assert!(rules.contains("The type rules"), "{rules}");
    assert!(!rules.contains("Table 3.2"), "{rules}");
}

/// The commands the example data files tell users to run do run.
#[test]
fn the_example_files_commands_run() {
    let data = concat!(env!("CARGO_MANIFEST_DIR"), "/../examples/data");
    let mut checked = 0;
    for entry in std::fs::read_dir(data).unwrap() {
        let path = entry.unwrap().path();
        let text = std::fs::read_to_string(&path).unwrap();
        for line in text.lines().filter(|l| l.starts_with('#')) {
            let Some((_, command)) = line.split_once("Run: ") else {
                continue;
            };
            let (program, args) = command.split_once(" -- ").unwrap_or((command, ""));
            assert_eq!(
                program.trim(),
                "cargo run --release -p kinestat-report",
                "{}: {line}",
                path.display()
            );
            let args: Vec<&str> = args.split_whitespace().collect();
            let out = Command::new(env!("CARGO_BIN_EXE_kinestat-report"))
                .args(&args)
                .current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
                .output()
                .unwrap();
            assert_eq!(
                out.status.code(),
                Some(0),
                "{}: {line}: {}",
                path.display(),
                String::from_utf8_lossy(&out.stderr)
            );
            checked += 1;
        }
    }
    assert!(checked >= 1);
}

/// Issue 25: the report analyses an arm read from URDF (the base frame and a general frame),
/// with its feature `urdf` (the README's test command turns every feature on).
#[cfg(feature = "urdf")]
#[test]
fn a_urdf_arm_is_analysed_and_its_chain_chosen() {
    let data = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/data/");
    let ur5 = format!("{data}ur5.urdf");
    let out = report(&["--urdf", &ur5, "--format", "tsv"]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // One root (world) and one leaf (tool0): the chain between them, six revolute joints.
    assert!(
        stdout.contains("ur5 world-tool0 (RRRRRR)\t0\tunits of Det[JᵀJ]\tL^6"),
        "{stdout}"
    );
    assert!(
        stdout.contains("\tgeneral\tdeterminant\tconsistent"),
        "{stdout}"
    );
    // A file with three leaves asks for --tip, listing them one per line.
    let panda = format!("{data}panda_inertial.urdf");
    let out = report(&["--urdf", &panda]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    let first = stderr.lines().next().unwrap();
    assert!(
        first.starts_with("error: --urdf") && first.contains("--tip"),
        "{stderr}"
    );
    assert!(
        stderr.lines().any(|l| l.trim() == "panda_hand_tcp"),
        "{stderr}"
    );
    let out = report(&[
        "--urdf",
        &panda,
        "--base",
        "panda_link0",
        "--tip",
        "panda_hand_tcp",
    ]);
    assert_eq!(out.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&out.stdout).contains("panda_link0-panda_hand_tcp (RRRRRRR)"));
    // A tip that does not exist, a file that does not exist: failures at run time.
    assert!(fails(&["--urdf", &ur5, "--tip", "nosuch"], 1).contains("no link named \"nosuch\""));
    assert!(fails(&["--urdf", "/no/such.urdf"], 1).contains("/no/such.urdf"));
    // --tip without --urdf, or --urdf with --dh, is a usage error.
    assert!(fails(&["--tip", "tool0"], 2).contains("--urdf"));
    assert!(fails(&["--urdf", &ur5, "--dh", &ur5], 2).contains("--dh"));
}

/// Without the feature, `--urdf` is a usage error that gives the command that has it.
#[cfg(not(feature = "urdf"))]
#[test]
fn urdf_without_the_feature_says_how_to_build_it() {
    assert!(fails(&["--urdf", "arm.urdf"], 2).contains("--features urdf"));
}
