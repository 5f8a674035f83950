//! Section `rules`: which operations the types accept on a planar R-P arm's Jacobian; each
//! rejection is a compile-fail test of kinestat's, each acceptance a compile-pass one.

use crate::report::{Report, Value};

/// The arm the rules are shown on (what `--manipulator` matches).
pub const MANIPULATOR: &str = "Planar R-P arm";

/// The rows of the section.
pub fn add(report: &mut Report) {
    for (op, verdict, test) in [
        (
            "J q̇",
            "compiles",
            "ui-tests/pass/matrix_vector_wrong_space.rs",
        ),
        (
            "|q̇| (Euclidean)",
            "rejected: rad/s and m/s do not add (eq. 3.19)",
            "ui-tests/euclidean_norm_non_uniform.rs",
        ),
        (
            "|q̇|²_M",
            "compiles",
            "ui-tests/pass/euclidean_norm_non_uniform.rs",
        ),
        (
            "JᵀJ",
            "rejected: rows not uniform (Theorem 5)",
            "ui-tests/ata_non_uniform_rows.rs",
        ),
        (
            "svd(J)",
            "rejected: noncommensurate (Theorem 4)",
            "ui-tests/svd_non_uniform.rs",
        ),
        (
            "eig(J Jᵀ)",
            "rejected: not squarable (Theorem 3)",
            "ui-tests/manipulability_ellipsoid.rs",
        ),
        (
            "Jᵀ(J Jᵀ)⁻¹",
            "rejected: joints not commensurate",
            "ui-tests/moore_penrose_rule_fails.rs",
        ),
        (
            "J#",
            "compiles (eq. 1.79–1.81)",
            "ui-tests/pass/moore_penrose_rule_fails.rs",
        ),
        (
            "twist + wrench",
            "rejected: dual spaces",
            "ui-tests/twist_plus_wrench.rs",
        ),
    ] {
        report.push("rules", MANIPULATOR, "-", op, Value::Rule { verdict, test });
    }
}
