//! The kinestat report: the seed's consistency tables, computed from the catalogue, and the
//! same analysis of a user's own arm read from a DH table file.
//!
//! `cargo run --release -p kinestat-report` prints readable tables; `-- --format tsv`
//! prints every row, one per frame, as tab-separated `section, manipulator, frame, quantity,
//! value`; `-- --help` lists the options. Every bad input (an unknown option, a value that
//! does not parse, a frame or manipulator that does not exist, joint values of the wrong
//! count, an arm whose numbers overflow, a folder that cannot be written) is an error with a
//! one-line message and exit status 2 (usage) or 1 (analysis).
//!
//! Sections: `joints` (the joint values used), `rules` (the type rules at work on a planar
//! R-P arm), `3.2` (units of `det(JᵀJ)` per frame, Table 3.2), `3.3` (units of `det(J Jᵀ)`,
//! Table 3.3), `decouple` (whether `J†` is consistent — a decouple frame — in each frame),
//! `rrrp2` (the demonstration of eq. 4.42–4.54), `det-poly` (determinants of the redundant
//! arms at θᵢ = i rad as polynomials in their link parameters, and eq. A.7).

use kinestat::analysis::{fit_polynomial, DecoupleSet, LengthPowers};
use kinestat::catalogue::{self, CesarParameters, GeneralRrrParameters};
use kinestat::catalogue::{GeneralRrr, Gp66Plus1, Rrrp2};
use kinestat::chain::{Jacobian, SerialChain};
use kinestat::dimension::{Mass, MomentOfInertia};
use kinestat::frame::{Frame, TwistTransform};
use kinestat::joint::JointKind;
use kinestat::nalgebra::{Matrix4, SMatrix, SVector};
use kinestat::robot::Robot;
use kinestat::robot::{Base, Link};
use kinestat::robot::{JointPositions, JointRates, Joints};
use kinestat::runtime::RuntimeError;
use kinestat::screw::{Twist, TwistShape};
use kinestat::table::{DhTable, TableError};
use kinestat::typelevel::VectorStorage;
use kinestat::units::{cm, m, rad, UnitSystem};
use kinestat::{Metric, Quantity};

// The tests' reference path: the typed analysis of each catalogue chain.
#[cfg(test)]
use kinestat::{
    analysis::{decouple_set, pseudo_inverse_witness},
    chain::ChainError,
    decomposition::decompose,
    joint::JointList,
    nalgebra::{Rotation3, Vector3},
};

kinestat::frame!(
    /// A frame in general position (translated and turned from the base).
    General
);

/// One row of the report.
struct Row {
    section: &'static str,
    manipulator: String,
    frame: String,
    quantity: String,
    value: String,
}

/// Default joint values (rad or m), generic in the sense of the seed's tables.
const CONFIG: [f64; 7] = [0.37, -0.81, 1.23, 0.52, -0.44, 0.9, 0.3];

/// The length unit of the report's numbers (`--units`).
#[derive(Clone, Copy)]
struct LengthUnit {
    /// Its size in metres.
    si: f64,
    /// As written.
    symbol: &'static str,
}

thread_local! {
    /// What went wrong while building the rows: reported, and the exit status is 1.
    static PROBLEMS: core::cell::RefCell<Vec<(String, String)>> = const { core::cell::RefCell::new(Vec::new()) };
    /// Whether `--joints` was given (then its count must be each arm's joint count).
    static JOINTS_GIVEN: core::cell::Cell<bool> = const { core::cell::Cell::new(false) };
    /// The joint values in use (`--joints`), and how many were given.
    static JOINTS: core::cell::Cell<([f64; 7], usize)> = const { core::cell::Cell::new((CONFIG, 7)) };
    /// The length unit in use (`--units`).
    static LENGTH: core::cell::Cell<LengthUnit> =
        const { core::cell::Cell::new(LengthUnit { si: 1.0, symbol: "m" }) };
}

/// Records a problem with the arm `name` (`"-"` for none): the report goes on, then exits
/// with status 1 and says what happened, if the arm is among those selected.
fn problem(name: &str, message: String) {
    PROBLEMS.with(|p| p.borrow_mut().push((name.to_string(), message)));
}

/// A number as the report prints it, to 7 significant digits: fixed point where that is
/// readable (1e-3 to 1e6), else scientific (`5.748057e10`).
fn number(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else if (1e-3..1e6).contains(&x.abs()) {
        let decimals = (6 - x.abs().log10().floor() as i32).clamp(0, 9) as usize;
        format!("{x:.decimals$}")
    } else {
        format!("{x:.6e}")
    }
}

/// What the report's notation means, printed once (and in `--help`).
const LEGEND: &str =
    "Notation: U = dimensionless; L^k = the k-th power of length. A determinant whose units are a
sum such as L^2 + L^4 adds terms of different powers of length, so its value depends on the
length unit: it is physically inconsistent. Frames: 0, 1, ..., n are the link frames (0 the
base); general = a frame translated and turned from the base; t = the frame at a decouple point,
with the base's axes. Joint values: rad for revolute joints, the length unit for prismatic ones.";

#[cfg(test)]
fn general_frame<R: Robot>() -> TwistTransform<Base<R>, General> {
    TwistTransform::new(
        Rotation3::from_euler_angles(0.3, -0.2, 0.5),
        Vector3::new(0.31, -0.47, 0.23),
    )
}

/// Units of det(JᵀJ) (or det(J Jᵀ)) and decoupling for one Jacobian.
#[cfg(test)]
fn analyse<J: Robot, F: Frame>(j: &Jacobian<J, F>, redundant: bool) -> (String, bool) {
    let units = if redundant {
        LengthPowers::of_det_jjt(j)
    } else {
        LengthPowers::of_det_jtj(j)
    };
    (units.to_string(), pseudo_inverse_witness(j).is_ok())
}

/// The joint values in use for an arm with joints `kinds`: `--joints` (or the defaults), a
/// prismatic joint's value in the `--units` length unit.
fn joint_values(kinds: &[JointKind]) -> Vec<f64> {
    let (values, length) = (JOINTS.with(|j| j.get()), LENGTH.with(|l| l.get()));
    let values = values.0;
    kinds
        .iter()
        .zip(values)
        .map(|(kind, v)| match kind {
            JointKind::Revolute => v,
            JointKind::Prismatic => v * length.si,
        })
        .collect()
}

/// The `joints` row of an arm: the values its tables use, with their units.
fn joints_row(rows: &mut Vec<Row>, name: &str, kinds: &[JointKind]) {
    let length = LENGTH.with(|l| l.get());
    let values = JOINTS.with(|j| j.get().0);
    let shown: Vec<String> = kinds
        .iter()
        .zip(values)
        .map(|(kind, v)| match kind {
            JointKind::Revolute => format!("{v} rad"),
            JointKind::Prismatic => format!("{v} {}", length.symbol),
        })
        .collect();
    rows.push(Row {
        section: "joints",
        manipulator: name.into(),
        frame: "-".into(),
        quantity: "joint values".into(),
        value: shown.join(", "),
    });
}

/// Table rows for one catalogue arm, from its typed chain. The report itself takes every arm
/// through its DH table ([`user_arm`]), which needs one instantiation per joint list rather
/// than one per robot; this direct path is the tests' reference for it.
#[cfg(test)]
fn table<J: Robot>(rows: &mut Vec<Row>, name: &str, chain: &SerialChain<J>, redundant: bool) {
    let kinds = <J::Joints as JointList>::KINDS;
    joints_row(rows, name, kinds);
    let q = JointPositions::<J>::from_si(VectorStorage::from_slice(&joint_values(kinds)));
    let mut results: Vec<(String, String, bool)> = Vec::new();
    macro_rules! frames {
        ($($i:literal),*) => {
            $(match chain.jacobian::<$i>(&q) {
                Ok(j) if j.check_finite().is_ok() => {
                    let (u, d) = analyse(&j, redundant);
                    results.push(($i.to_string(), u, d));
                }
                Ok(_) => problem(name, format!("{name}: the Jacobian in frame {} is not finite (the numbers overflow)", $i)),
                Err(ChainError::FrameOutOfRange { .. }) => {}
                Err(e) => problem(name, format!("{name}: {e}")),
            })*
        };
    }
    frames!(0, 1, 2, 3, 4, 5, 6, 7);
    let j0 = match chain.jacobian::<0>(&q) {
        Ok(j0) if j0.check_finite().is_ok() => j0,
        _ => return,
    };
    let (u, d) = analyse(&j0.expressed_in(&general_frame()), redundant);
    results.push(("general".to_string(), u, d));
    decouple_rows(rows, name, &j0, redundant);
    table_rows(rows, name, results, redundant);
}

/// Sections 3.2/3.3 and `decouple` from per-frame results: frames with equal results are
/// grouped, as the seed prints them.
fn table_rows(
    rows: &mut Vec<Row>,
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
        rows.push(Row {
            section,
            manipulator: name.into(),
            frame: frame.clone(),
            quantity: quantity.into(),
            value: units,
        });
        rows.push(Row {
            section,
            manipulator: name.into(),
            frame: frame.clone(),
            quantity: "determinant".into(),
            value: consistent.into(),
        });
        rows.push(Row {
            section: "decouple",
            manipulator: name.into(),
            frame,
            quantity: "J† consistent (decouple frame)".into(),
            value: if decouples { "yes" } else { "no" }.into(),
        });
    }
}

/// A user's arm from a DH table file (`--dh FILE`), and every catalogue arm through its DH
/// table: sections 3.2/3.3 and `decouple`, by the library's analysis of arms known only at
/// run time (`kinestat::runtime`: the revolute equivalent, columns ordered revolute first).
fn user_arm(rows: &mut Vec<Row>, name: &str, table: &DhTable) -> Result<(), String> {
    let kinds: Vec<JointKind> = table.rows().iter().map(|r| r.kind).collect();
    joints_row(rows, name, &kinds);
    let q = joint_values(&kinds);
    let analysis = match kinestat::runtime::analyse_table(table, &q) {
        Ok(analysis) => analysis,
        Err(RuntimeError::TooManyJoints(n)) => {
            return Err(format!(
                "the report analyses arms of up to 7 joints; {name} has {n}"
            ))
        }
        Err(e) => {
            problem(name, format!("{name}: {e}"));
            return Ok(());
        }
    };
    let redundant = kinds.len() > 6;
    let d = analysis.decompositions;
    decouple_rows_from(
        rows,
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
    table_rows(rows, name, results, redundant);
    Ok(())
}

/// Section `decouple` from a typed base-frame Jacobian (the tests' reference path).
#[cfg(test)]
fn decouple_rows<J: Robot>(
    rows: &mut Vec<Row>,
    name: &str,
    j0: &Jacobian<J, Base<J>>,
    redundant: bool,
) {
    let set = match decouple_set(j0) {
        Ok(set) => set,
        Err(e) => {
            problem(name, format!("{name}: decouple set: {e}"));
            return;
        }
    };
    let Ok(d) = decompose(j0) else { return };
    let point = set.point();
    let at_point = point.map(|p| {
        let g = TwistTransform::<Base<J>, General>::new(Rotation3::identity(), -Vector3::from(p));
        let jt = j0.expressed_in(&g);
        if redundant {
            LengthPowers::of_det_jjt(&jt)
        } else {
            LengthPowers::of_det_jtj(&jt)
        }
    });
    decouple_rows_from(
        rows,
        name,
        &set,
        (
            d.inaccessible_twists().is_some(),
            d.driving_wrenches().is_some(),
            d.radical().len(),
        ),
        at_point.as_ref(),
        redundant,
    );
}

/// Section `decouple`: the decouple set in the base frame, which decompositions of ch. 6.2–6.5
/// exist there (inaccessible twists, driving wrenches, the radical's dimension) and, at a
/// point of the set, the manipulability measure, which is consistent there.
fn decouple_rows_from(
    rows: &mut Vec<Row>,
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
    let shown = LENGTH.with(|l| match set.display_in(l.get().symbol) {
        Ok(shown) => shown.to_string(),
        Err(_) => set.to_string(),
    });
    for (quantity, value) in [
        ("inaccessible twists, driving wrenches", split.to_string()),
        ("radical ΔV_f ∩ W_c", radical),
        ("decouple set", shown),
    ] {
        rows.push(Row {
            section: "decouple",
            manipulator: name.into(),
            frame: "0".into(),
            quantity: quantity.into(),
            value,
        });
    }
    if let Some(units) = at_point {
        let length = LENGTH.with(|l| l.get());
        let value = units.value_in(Quantity::from_si(length.si));
        let what = if redundant {
            "Det[J Jᵀ] at a decouple point"
        } else {
            "Det[JᵀJ] at a decouple point"
        };
        rows.push(Row {
            section: "decouple",
            manipulator: name.into(),
            frame: "t".into(),
            quantity: what.into(),
            value: if length.symbol == "m" {
                format!("{} ({units})", number(value))
            } else {
                format!("{} ({units}, lengths in {})", number(value), length.symbol)
            },
        });
    }
}

/// Section `det-poly`: a determinant as a polynomial in link parameters, found by fitting the
/// numeric determinant over sampled parameter values (exact up to round-off).
fn det_poly(
    rows: &mut Vec<Row>,
    name: &str,
    frame: &str,
    variables: &[&str],
    degree: u32,
    det: impl Fn(&[f64]) -> Option<f64>,
) {
    match fit_polynomial(variables, degree, |x| det(x).unwrap_or(f64::NAN)) {
        Ok(p) => {
            for (e, c) in &p.terms {
                rows.push(Row {
                    section: "det-poly",
                    manipulator: name.into(),
                    frame: frame.into(),
                    quantity: p.monomial(e),
                    value: number(*c),
                });
            }
        }
        Err(e) => problem(name, format!("{name}: determinant polynomial: {e}")),
    }
}

fn det_of<J: Robot, F: Frame>(j: &Jacobian<J, F>, redundant: bool) -> f64 {
    let p = if redundant {
        LengthPowers::of_det_jjt(j)
    } else {
        LengthPowers::of_det_jtj(j)
    };
    p.value_in(m)
}

/// The redundant arms at θᵢ = i rad (and dᵢ = i m for a prismatic joint), with the seed's
/// parameter identifications, and the general RRR's `Det[²JᵀJ]` of eq. A.7.
fn det_polynomials(rows: &mut Vec<Row>) {
    let q7 = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0];
    fn at<R: Robot>(q: &[f64]) -> JointPositions<R> {
        JointPositions::from_si(VectorStorage::from_slice(q))
    }
    det_poly(
        rows,
        "Anthropomorphic Arm (7R)",
        "-",
        &["a3", "a5"],
        6,
        |x| {
            let j = catalogue::anthropomorphic_7r(x[0] * m, x[1] * m)
                .ok()?
                .jacobian::<0>(&at(&q7))
                .ok()?;
            Some(det_of(&j, true))
        },
    );
    det_poly(rows, "CESAR (7R)", "-", &["beta", "gamma"], 6, |x| {
        let k = CesarParameters {
            d2: x[1] * m,
            d3: x[1] * m,
            a3: x[0] * m,
            a4: x[0] * m,
            d7: 0.15 * m,
        };
        let j = catalogue::cesar(k).ok()?.jacobian::<0>(&at(&q7)).ok()?;
        Some(det_of(&j, true))
    });
    det_poly(rows, "K-1207 (7R)", "-", &["beta", "gamma"], 6, |x| {
        let j = catalogue::k1207([x[0] * m; 6], x[1] * m, x[1] * m)
            .ok()?
            .jacobian::<0>(&at(&q7))
            .ok()?;
        Some(det_of(&j, true))
    });
    det_poly(
        rows,
        "Puma-260 + 1 (7R)",
        "-",
        &["a2", "d3", "d4"],
        6,
        |x| {
            let j = catalogue::puma260_plus_1(x[0] * m, x[1] * m, x[2] * m)
                .ok()?
                .jacobian::<0>(&at(&q7))
                .ok()?;
            Some(det_of(&j, true))
        },
    );
    det_poly(rows, "GP66 +1 (2R-P-4R)", "-", &["a2", "d5"], 6, |x| {
        let chain = catalogue::gp66_plus_1(x[0] * m, x[1] * m).ok()?;
        let q = JointPositions::<Gp66Plus1>::from_si(VectorStorage::from_slice(&q7));
        Some(det_of(&chain.jacobian::<0>(&q).ok()?, true))
    });
    // Eq. A.49 in the seed's own variables: a₂ = d₅ = β, and the prismatic joint's d₃ (θ₃ = 3
    // in the seed's list) left as a variable.
    det_poly(
        rows,
        "GP66 +1 (2R-P-4R), eq. A.49",
        "-",
        &["beta", "d3"],
        6,
        |x| {
            let chain = catalogue::gp66_plus_1(x[0] * m, x[0] * m).ok()?;
            let mut q = q7;
            q[2] = x[1];
            let q = JointPositions::<Gp66Plus1>::from_si(VectorStorage::from_slice(&q));
            Some(det_of(&chain.jacobian::<0>(&q).ok()?, true))
        },
    );
    // Eq. A.7: α₁ = π/3, α₂ = π/4, θ₂ = π/5 (the print repeats α₁), in a₁, a₂, d₂.
    det_poly(rows, "General RRR", "2", &["a1", "a2", "d2"], 4, |x| {
        let k = GeneralRrrParameters {
            d: [0.0 * m, x[2] * m, 0.0 * m],
            a: [x[0] * m, x[1] * m, 0.0 * m],
            alpha: [
                core::f64::consts::FRAC_PI_3 * rad,
                core::f64::consts::FRAC_PI_4 * rad,
                0.0 * rad,
            ],
        };
        let q =
            JointPositions::<GeneralRrr>::from_si_array([0.0, core::f64::consts::PI / 5.0, 0.0]);
        Some(det_of(
            &catalogue::general_rrr(k).ok()?.jacobian::<2>(&q).ok()?,
            false,
        ))
    });
}

/// `J† V = (JᵀJ)⁻¹JᵀV` (eq. 1.74) on bare numbers: what the typed API refuses to do.
fn pseudo_inverse_solve(j: &SMatrix<f64, 6, 4>, v: &SVector<f64, 6>) -> Option<SVector<f64, 4>> {
    let jtj: Matrix4<f64> = j.transpose() * j;
    Some(jtj.try_inverse()? * j.transpose() * v)
}

/// Section `rrrp2`: eq. 4.42–4.54.
fn rrrp2(rows: &mut Vec<Row>) -> Option<()> {
    let chain = catalogue::rrrp2(0.3 * m, 1.0 * m).ok()?;
    let q = JointPositions::<Rrrp2>::from_si_array([0.1, 0.2, 0.3, 4.0]);
    let (j0, j2) = (chain.jacobian::<0>(&q).ok()?, chain.jacobian::<2>(&q).ok()?);
    let g = TwistTransform::<Base<Rrrp2>, Link<Rrrp2, 2>>::from_pose(
        &chain.link_pose(2, &q).ok()?.inverse(),
    );
    let v0 = Twist::<Base<Rrrp2>>::from_si_array([2.4, 0.2, -7.0, 0.6, -6.0, 1.0]);
    let v2 = g * v0;
    let cm_units = UnitSystem::si().with_length(cm);
    let fmt = |v: &[f64]| {
        v.iter()
            .map(|x| format!("{x:.4}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let mut push = |frame: &str, quantity: &str, value: String| {
        rows.push(Row {
            section: "rrrp2",
            manipulator: "RRRP-2".into(),
            frame: frame.into(),
            quantity: quantity.into(),
            value,
        })
    };
    push(
        "0",
        "J† V (rad/s ×3, m/s), eq. 4.45",
        fmt(pseudo_inverse_solve(j0.as_si(), v0.as_si())?.as_slice()),
    );
    push(
        "2",
        "J† V (rad/s ×3, m/s), eq. 4.49",
        fmt(pseudo_inverse_solve(j2.as_si(), v2.as_si())?.as_slice()),
    );
    let q_cm = pseudo_inverse_solve(
        &j2.numbers_in(&cm_units),
        &SVector::from(v2.numbers_in(&cm_units)),
    )?;
    push(
        "2",
        "J† V in cm (rad/s ×3, cm/s), eq. 4.52",
        fmt(q_cm.as_slice()),
    );
    let mv0 =
        Metric::<Mass, TwistShape<Base<Rrrp2>>>::from_diagonal_si([2.0, 2.0, 2.0, 0.1, 0.1, 0.1])
            .ok()?;
    let mq =
        Metric::<MomentOfInertia, Joints<Rrrp2>>::from_diagonal_si([0.5, 0.4, 0.2, 3.0]).ok()?;
    let q0: JointRates<Rrrp2> = j0.weighted_inverse(&mv0, &mq).ok()? * v0;
    let mv2 = mv0.congruence(&g.inverse()).ok()?;
    let q2: JointRates<Rrrp2> = j2.weighted_inverse(&mv2, &mq).ok()? * v2;
    push("0", "J# V (rad/s ×3, m/s)", fmt(&q0.to_si_array()));
    push("2", "J# V (rad/s ×3, m/s)", fmt(&q2.to_si_array()));
    Some(())
}

/// Section `rules`: which operations the types accept on a planar R-P arm's Jacobian; each
/// rejection is a compile-fail test.
fn rules(rows: &mut Vec<Row>) {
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
        rows.push(Row {
            section: "rules",
            manipulator: "-".into(),
            frame: "-".into(),
            quantity: op.into(),
            value: format!("{verdict} [{test}]"),
        });
    }
}

/// What is done with each catalogue arm: its tables, or its DH table file.
trait Visit {
    fn arm<J: Robot>(&mut self, name: &str, chain: &SerialChain<J>, redundant: bool);
}

/// Sections 3.2/3.3 and `decouple` for each arm.
struct Tables<'a>(&'a mut Vec<Row>);

impl Visit for Tables<'_> {
    fn arm<J: Robot>(&mut self, name: &str, chain: &SerialChain<J>, redundant: bool) {
        // The DH path: one instantiation per joint list, not per robot (see `table`).
        let _ = redundant;
        if let Err(e) = user_arm(self.0, name, &DhTable::from(chain)) {
            problem(name, e);
        }
    }
}

/// Each arm's DH table written to a file in a folder (`--export-dh`).
struct Export<'a> {
    dir: &'a std::path::Path,
    result: std::io::Result<()>,
}

impl Visit for Export<'_> {
    fn arm<J: Robot>(&mut self, name: &str, chain: &SerialChain<J>, _: bool) {
        let file = self.dir.join(format!("{}.csv", slug(name)));
        let text = format!(
            "# {name}, from the kinestat catalogue\n{}",
            DhTable::from(chain)
        );
        if self.result.is_ok() {
            self.result = std::fs::write(file, text);
        }
    }
}

/// A file name for an arm: `"SCARA (RRRP)"` → `"scara-rrrp"`.
fn slug(name: &str) -> String {
    let lower: String = name
        .to_lowercase()
        .chars()
        .map(|c| if c.is_alphanumeric() { c } else { '-' })
        .collect();
    lower
        .split('-')
        .filter(|w| !w.is_empty())
        .collect::<Vec<_>>()
        .join("-")
}

/// `--export-dh DIR`.
fn export(dir: &std::path::Path) -> std::io::Result<()> {
    std::fs::create_dir_all(dir)?;
    let mut visit = Export {
        dir,
        result: Ok(()),
    };
    each_arm(&mut visit);
    visit.result
}

fn build() -> Vec<Row> {
    let mut rows = Vec::new();
    rules(&mut rows);
    each_arm(&mut Tables(&mut rows));
    det_polynomials(&mut rows);
    if rrrp2(&mut rows).is_none() {
        problem(
            "RRRP-2",
            "the RRRP-2 demonstration (eq. 4.42–4.54) failed".into(),
        );
    }
    rows
}

/// The catalogue arms of the report, with the link parameters of its tables.
fn each_arm(visit: &mut impl Visit) {
    let (a1, a2) = (0.7 * m, 0.45 * m);
    macro_rules! arm {
        ($name:expr, $chain:expr, $redundant:expr) => {
            match $chain {
                Ok(c) => visit.arm($name, &c, $redundant),
                Err(e) => problem($name, format!("{}: {e}", $name)),
            }
        };
    }
    arm!("PR Virtual", catalogue::pr_virtual(0.3 * m), false);
    arm!("Planar RRR", catalogue::planar_rrr(a1, a2), false);
    arm!(
        "Non-planar RRR",
        catalogue::nonplanar_rrr(a1, a2, 0.2 * m),
        false
    );
    let general = GeneralRrrParameters {
        d: [0.1 * m, 0.25 * m, 0.05 * m],
        a: [0.3 * m, a2, 0.2 * m],
        alpha: [0.6 * rad, 1.1 * rad, -0.4 * rad],
    };
    arm!("General RRR", catalogue::general_rrr(general), false);
    arm!("Spherical RRR", catalogue::spherical_rrr(), false);
    arm!("PPP Orthogonal", catalogue::ppp(), false);
    arm!("SAR (PRP)", catalogue::sar(), false);
    arm!("RPR", catalogue::rpr(), false);
    arm!("SCARA (RRRP)", catalogue::scara(a1, a2), false);
    arm!("RRRP-2", catalogue::rrrp2(a1, a2), false);
    arm!("RRRP-3", catalogue::rrrp3(a1, a2), false);
    arm!("P50 (5R)", catalogue::ge_p50(a1, a2), false);
    arm!(
        "PUMA 560 (6R)",
        Ok::<_, kinestat::chain::ChainError>(catalogue::puma560()),
        false
    );
    arm!(
        "UR5 (6R)",
        Ok::<_, kinestat::chain::ChainError>(catalogue::ur5()),
        false
    );
    arm!(
        "Anthropomorphic Arm (7R)",
        catalogue::anthropomorphic_7r(a1, a2),
        true
    );
    arm!(
        "Puma-260 + 1 (7R)",
        catalogue::puma260_plus_1(a1, 0.12 * m, a2),
        true
    );
    arm!(
        "CESAR (7R)",
        catalogue::cesar(CesarParameters::default()),
        true
    );
    arm!(
        "K-1207 (7R)",
        catalogue::k1207([0.1 * m; 6], 0.3 * m, 0.3 * m),
        true
    );
    arm!("3P-4R", catalogue::p3r4_spherical_wrist(), true);
    arm!("GP66 +1 (2R-P-4R)", catalogue::gp66_plus_1(a1, a2), true);
    arm!(
        "Panda (7R)",
        Ok::<_, kinestat::chain::ChainError>(catalogue::panda()),
        true
    );
}

/// The size in metres of a length unit expression (`mm`, `in`), if it is one.
fn unit_size(unit: &str) -> Option<f64> {
    let one: Quantity<kinestat::dimension::Length> = format!("1 {unit}").parse().ok()?;
    Some(one.si())
}

/// `--frame F`: the rows about frame `F` (and those about no frame); rows of grouped frames
/// (`0,1,2`) keep only the one asked for.
fn select_frame(rows: &mut Vec<Row>, frame: &str) {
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

/// The command line: every option, its value's form, and the legend in `--help`.
fn command() -> clap::Command {
    use clap::{Arg, ArgAction, Command};
    Command::new("kinestat-report")
        .about("The physical consistency of Jacobian functions (Schwartz 1995): the seed's tables, computed")
        .after_help(LEGEND)
        .arg(
            Arg::new("format")
                .long("format")
                .value_name("FORMAT")
                .value_parser(["table", "tsv"])
                .default_value("table")
                .help("table: readable tables; tsv: tab-separated rows (section, manipulator, frame, quantity, value)"),
        )
        .arg(
            Arg::new("manipulator")
                .long("manipulator")
                .value_name("NAME")
                .help("only the manipulators whose name contains NAME (case-insensitive)"),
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
            Arg::new("export-dh")
                .long("export-dh")
                .value_name("DIR")
                .help("write the catalogue's arms to DIR as DH table files, one per arm, and stop"),
        )
}

/// Why the report cannot run: a usage error (status 2) or a failed analysis (status 1).
enum Failure {
    Usage(String),
    Analysis(Vec<String>),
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

/// The report for these arguments (without the program name): its text, or why not.
fn run<I: IntoIterator<Item = String>>(args: I) -> Result<String, Failure> {
    use std::fmt::Write;
    let matches = match command().no_binary_name(true).try_get_matches_from(args) {
        Ok(matches) => matches,
        // `--help` is an answer, not an error.
        Err(e) if e.kind() == clap::error::ErrorKind::DisplayHelp => {
            return Ok(e.render().to_string())
        }
        // clap's message in one line: its first, with the pointer to `--help`.
        Err(e) => {
            let text = e.render().to_string();
            let first = text.lines().next().unwrap_or("error: bad arguments");
            return Err(Failure::Usage(format!("{first} (see --help)")));
        }
    };
    let get = |name: &str| matches.get_one::<String>(name).cloned();
    let tsv = get("format").as_deref() == Some("tsv");
    if let Some(list) = get("joints") {
        let values = parse_joints(&list).map_err(Failure::Usage)?;
        let mut q = CONFIG;
        q[..values.len()].copy_from_slice(&values);
        JOINTS.with(|j| j.set((q, values.len())));
        JOINTS_GIVEN.with(|g| g.set(true));
    }
    if let Some(unit) = get("units") {
        let si = unit_size(&unit).ok_or_else(|| {
            Failure::Usage(format!(
                "error: --units: {unit:?} is not a unit of length (m, mm, in, ...)"
            ))
        })?;
        let symbol: &'static str = Box::leak(unit.trim().to_string().into_boxed_str());
        LENGTH.with(|l| l.set(LengthUnit { si, symbol }));
    }
    if let Some(dir) = get("export-dh") {
        export(std::path::Path::new(&dir))
            .map_err(|e| Failure::Analysis(vec![format!("--export-dh {dir}: {e}")]))?;
        return Ok(format!("wrote the catalogue's DH tables to {dir}\n"));
    }
    let files: Vec<String> = matches
        .get_many::<String>("dh")
        .map(|v| v.cloned().collect())
        .unwrap_or_default();
    let mut rows = if files.is_empty() {
        build()
    } else {
        let mut rows = Vec::new();
        for path in files {
            let text = std::fs::read_to_string(&path)
                .map_err(|e| Failure::Usage(format!("error: --dh {path}: {e}")))?;
            let table: DhTable = text
                .parse()
                .map_err(|e: TableError| Failure::Usage(format!("error: --dh {path}: {e}")))?;
            let stem = std::path::Path::new(&path)
                .file_stem()
                .map_or(path.clone(), |s| s.to_string_lossy().into_owned());
            let name = format!("{stem} ({})", table.kinds());
            user_arm(&mut rows, &name, &table)
                .map_err(|e| Failure::Usage(format!("error: --dh {path}: {e}")))?;
        }
        rows
    };
    let mut problems = PROBLEMS.with(|p| core::mem::take(&mut *p.borrow_mut()));
    if let Some(name) = get("manipulator") {
        let lower = name.to_lowercase();
        rows.retain(|r| r.manipulator == "-" || r.manipulator.to_lowercase().contains(&lower));
        problems.retain(|(arm, _)| arm == "-" || arm.to_lowercase().contains(&lower));
        if rows.iter().all(|r| r.manipulator == "-") {
            let mut known: Vec<&str> = Vec::new();
            let mut all = Vec::new();
            each_arm(&mut Names(&mut all));
            known.extend(all.iter().map(String::as_str));
            return Err(Failure::Usage(format!(
                "error: --manipulator: no manipulator's name contains {name:?}; the catalogue has {}",
                known.join(", ")
            )));
        }
    }
    if let Some(frame) = get("frame") {
        select_frame(&mut rows, &frame);
        if rows.iter().all(|r| r.frame == "-") {
            return Err(Failure::Usage(format!(
                "error: --frame: no selected manipulator has a frame {frame:?} (frames are 0 to n, general and t)"
            )));
        }
    }
    if JOINTS_GIVEN.with(|g| g.get()) {
        let given = JOINTS.with(|j| j.get().1);
        let other: Vec<String> = rows
            .iter()
            .filter(|r| r.section == "joints")
            .filter_map(|r| {
                let n = r.value.split(", ").count();
                (n != given).then(|| format!("{} ({n})", r.manipulator))
            })
            .collect();
        if !other.is_empty() {
            return Err(Failure::Usage(format!(
                "error: --joints gives {given} values, but these arms have other numbers of joints: {}; select arms with --manipulator",
                other.join(", ")
            )));
        }
    }
    if !problems.is_empty() {
        return Err(Failure::Analysis(
            problems.into_iter().map(|(_, message)| message).collect(),
        ));
    }
    let mut out = String::new();
    if tsv {
        // One row per frame (the readable tables group equal frames as the seed does);
        // the `rules` section is for reading only.
        let _ = writeln!(out, "section\tmanipulator\tframe\tquantity\tvalue");
        for r in rows.iter().filter(|r| r.section != "rules") {
            for frame in r.frame.split(',') {
                let _ = writeln!(
                    out,
                    "{}\t{}\t{}\t{}\t{}",
                    r.section, r.manipulator, frame, r.quantity, r.value
                );
            }
        }
        return Ok(out);
    }
    let _ = writeln!(
        out,
        "kinestat report — physical consistency of Jacobian functions (Schwartz 1995)\n\n{LEGEND}\n"
    );
    let titles = [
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
    for (section, title) in titles {
        let selected: Vec<&Row> = rows.iter().filter(|r| r.section == section).collect();
        if selected.is_empty() {
            continue;
        }
        let _ = writeln!(out, "{title}");
        // Column widths: the longest entry, or the heading.
        let width = |column: fn(&Row) -> &str, heading: &str| {
            selected
                .iter()
                .map(|r| column(r).chars().count())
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
        for r in selected {
            let _ = writeln!(
                out,
                "  {:<w_name$}  {:<w_frame$}  {:<w_quantity$}  {}",
                r.manipulator, r.frame, r.quantity, r.value
            );
        }
        let _ = writeln!(out);
    }
    Ok(out)
}

/// The names of the catalogue's arms (for the message of a `--manipulator` that matches none).
struct Names<'a>(&'a mut Vec<String>);

impl Visit for Names<'_> {
    fn arm<J: Robot>(&mut self, name: &str, _: &SerialChain<J>, _: bool) {
        self.0.push(name.to_string());
    }
}

fn main() {
    match run(std::env::args().skip(1)) {
        Ok(text) => print!("{text}"),
        Err(Failure::Usage(message)) => {
            eprintln!("{}", message.trim_end());
            std::process::exit(2);
        }
        Err(Failure::Analysis(problems)) => {
            for p in problems {
                eprintln!("error: {p}");
            }
            std::process::exit(1);
        }
    }
}

/// The report's own checks, run by `cargo test`.
#[cfg(test)]
mod tests {
    use super::*;

    /// The rows of sections 3.2, 3.3 and `decouple` per arm, frames split.
    fn by_arm(rows: &[Row]) -> std::collections::BTreeMap<String, Vec<[String; 4]>> {
        let mut out: std::collections::BTreeMap<String, Vec<[String; 4]>> = Default::default();
        for r in rows
            .iter()
            .filter(|r| matches!(r.section, "3.2" | "3.3" | "decouple"))
        {
            for frame in r.frame.split(',') {
                out.entry(r.manipulator.clone()).or_default().push([
                    r.section.to_string(),
                    frame.to_string(),
                    r.quantity.clone(),
                    r.value.clone(),
                ]);
            }
        }
        for rows in out.values_mut() {
            rows.sort();
        }
        out
    }

    /// Every catalogue arm written as a DH table file and read back through `--dh` (the path a
    /// user's own arm takes: revolute equivalent, prismatic columns, columns reordered) gives
    /// the very rows the typed catalogue chain gives — units per frame, decouple frames, the
    /// decouple set and the determinant at a decouple point. The arms put prismatic joints
    /// first (PR, SAR), in the middle (RPR, GP66+1) and last (SCARA, RRRP), and redundant.
    #[test]
    fn a_users_dh_file_gives_the_catalogue_rows() {
        let mut catalogue_rows = Vec::new();
        each_arm(&mut Tables(&mut catalogue_rows));
        let expected = by_arm(&catalogue_rows);
        assert_eq!(expected.len(), 21);
        let dir = std::env::temp_dir().join(format!("kinestat-report-{}", std::process::id()));
        export(&dir).unwrap();
        let mut user_rows = Vec::new();
        for name in expected.keys() {
            let path = dir.join(format!("{}.csv", slug(name)));
            let table: DhTable = std::fs::read_to_string(&path).unwrap().parse().unwrap();
            user_arm(&mut user_rows, name, &table).unwrap();
        }
        std::fs::remove_dir_all(&dir).unwrap();
        let found = by_arm(&user_rows);
        for (name, rows) in &expected {
            assert_eq!(found.get(name), Some(rows), "{name}");
        }
    }

    /// `--frame 2`: the RRRP-2's rows for frame 2 only — `L^2 + L^4` and no decouple frame
    /// (Table 3.2, eq. 4.40) — and the grouped rows split.
    #[test]
    fn frame_selects_the_rows_of_one_frame() {
        let mut rows = Vec::new();
        table(
            &mut rows,
            "RRRP-2",
            &catalogue::rrrp2(0.7 * m, 0.45 * m).unwrap(),
            false,
        );
        select_frame(&mut rows, "2");
        // The rows about no frame (the joint values) stay.
        assert!(rows.iter().all(|r| r.frame == "2" || r.section == "joints"));
        let value = |q: &str| rows.iter().find(|r| r.quantity == q).unwrap().value.clone();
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
        let run = |unit: LengthUnit| {
            LENGTH.with(|l| l.set(unit));
            let mut rows = Vec::new();
            table(&mut rows, "RRRP-2", &arm, false);
            LENGTH.with(|l| {
                l.set(LengthUnit {
                    si: 1.0,
                    symbol: "m",
                })
            });
            rows
        };
        let metres = run(LengthUnit {
            si: 1.0,
            symbol: "m",
        });
        let millimetres = run(LengthUnit {
            si: 1e-3,
            symbol: "mm",
        });
        let det = |rows: &[Row]| -> f64 {
            let row = rows.iter().find(|r| r.frame == "t").unwrap();
            row.value.split(' ').next().unwrap().parse().unwrap()
        };
        let (a, b) = (det(&metres), det(&millimetres));
        assert!((b / a - 1e6).abs() < 1e6 * 1e-6, "{a} m^2 vs {b} mm^2");
        let t = |rows: &[Row]| rows.iter().find(|r| r.frame == "t").unwrap().value.clone();
        assert!(
            t(&millimetres).ends_with("(L^2, lengths in mm)"),
            "{}",
            t(&millimetres)
        );
        // At generic configurations the RRRP-2 decouples on a plane (tests/decouple_sets.rs).
        let set = |rows: &[Row]| {
            let row = rows.iter().find(|r| r.quantity == "decouple set").unwrap();
            row.value.clone()
        };
        assert!(set(&metres).contains(") m with normal"), "{}", set(&metres));
        assert!(
            set(&millimetres).contains(") mm with normal"),
            "{}",
            set(&millimetres)
        );
    }
}
