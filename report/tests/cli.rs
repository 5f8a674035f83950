//! The report as a command: every bad input is an error with a one-line message and a
//! non-zero exit status (2 for usage, 1 for an analysis that cannot be done), and good input
//! prints the tables.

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
    assert!(fails(&["--format", "json"], 2).contains("'json'"));
    assert!(fails(&["--units"], 2).contains("--units"));
    assert!(fails(&["--dh"], 2).contains("--dh"));
    assert!(fails(&["--units", "s"], 2).contains("not a unit of length"));
    assert!(fails(&["--joints", "1,x"], 2).contains("\"x\" is not a number"));
    assert!(fails(&["--joints", "1,2,3,4,5,6,7,8"], 2).contains("at most 7 joints"));
}

#[test]
fn a_frame_or_manipulator_that_does_not_exist_is_an_error() {
    assert!(fails(&["--frame", "99"], 2).contains("frame \"99\""));
    let message = fails(&["--manipulator", "nosuch"], 2);
    assert!(
        message.contains("\"nosuch\"") && message.contains("SCARA (RRRP)"),
        "{message}"
    );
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
    let message = fails(&["--dh", huge.to_str().unwrap()], 1);
    assert!(message.contains("not finite"), "{message}");
    // A file that does not exist, and one that is not a DH table.
    assert!(fails(&["--dh", dir.join("none.csv").to_str().unwrap()], 2).contains("none.csv"));
    let bad = dir.join("bad.csv");
    std::fs::write(&bad, "kind, d, a, theta, alpha\nR, 1, 0 m, 0 rad, 0 rad\n").unwrap();
    assert!(fails(&["--dh", bad.to_str().unwrap()], 2).contains("line 2"));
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
