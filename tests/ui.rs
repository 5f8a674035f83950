//! The compile-fail suite: every file in `ui-tests/` is a physically inconsistent operation
//! that must be rejected with the committed message, and every file in `ui-tests/pass/`
//! is its consistent replacement, which must compile and run.
//!
//! Regenerate the snapshots after a deliberate change of message with
//! `TRYBUILD=overwrite cargo test --test ui`, and read the diff.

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
