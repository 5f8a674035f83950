//! The compile-fail suite: every file in `ui-tests/` is a physically inconsistent operation
//! that must be rejected with the committed message, and every file in `ui-tests/pass/`
//! is its consistent replacement, which must compile and run.
//!
//! Regenerate the snapshots after a deliberate change of message with
//! `TRYBUILD=overwrite cargo test --all-features --test ui`, and read the diff.

/// The snapshots are taken as the README's test command builds the crate: every feature on
/// (`cargo test --all-features`). rustc shortens or spells out the paths it prints depending
/// on the items the build has, so the same errors differ in spelling between feature sets;
/// this test runs in that one set only.
#[cfg(all(
    feature = "std",
    feature = "runtime",
    feature = "serde",
    feature = "uom",
    feature = "urdf",
    feature = "rayon"
))]
#[test]
fn inconsistent_operations_do_not_compile() {
    let t = trybuild::TestCases::new();
    t.compile_fail("ui-tests/*.rs");
}

#[test]
fn consistent_replacements_compile_and_run() {
    let t = trybuild::TestCases::new();
    t.pass("ui-tests/pass/*.rs");
}

/// The uom conversions are checked by dimension (feature `uom`). Its snapshot is taken with
/// every feature on, as `.ci/run` tests it: `TRYBUILD=overwrite cargo test --all-features
/// --test ui`.
#[cfg(feature = "uom")]
#[test]
fn uom_conversions_of_another_dimension_do_not_compile() {
    let t = trybuild::TestCases::new();
    t.compile_fail("ui-tests/uom/*.rs");
}

/// The README shows two compile errors whole; they must be the committed snapshots, so that a
/// change of message cannot leave the README behind.
#[test]
fn readme_error_excerpts_are_the_snapshots() {
    let readme = std::fs::read_to_string("README.md").expect("README.md");
    for snapshot in [
        "ui-tests/euclidean_norm_non_uniform.stderr",
        "ui-tests/wrench_where_twist_expected.stderr",
    ] {
        let error = std::fs::read_to_string(snapshot).expect("snapshot");
        assert!(
            readme.contains(error.trim_end()),
            "README.md does not show {snapshot} as committed"
        );
    }
}
