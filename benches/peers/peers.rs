//! kinestat's side of the peer comparison with Pinocchio (`benches/peers/run.sh`).
//!
//! - `cargo bench -p kinestat-peers --bench peers -- --export FILE` writes the PUMA 560, UR5 and Panda (DH rows,
//!   link inertias in the DH link frames, a configuration) for `pinocchio_bench.cpp`;
//! - `cargo bench -p kinestat-peers --bench peers -- --compare FILE` reads what Pinocchio printed, checks that
//!   its pose, WORLD Jacobian, `rnea`, `crba` and `aba` equal kinestat's, times kinestat's calls
//!   the same way (median over 15 batches of 20 000 calls, after a warm-up), and the `k`
//!   crate's forward kinematics and Jacobian, and prints the table with the ratios.
//!
//! Without either (as `cargo test --all-targets` runs it) it checks that the export parses.

use kinestat::catalogue::{self, Panda, Puma560, Ur5};
use kinestat::chain::{Convention, SerialChain};
use kinestat::dimension::{Mass, MomentOfInertia};
use kinestat::dynamics::{Dynamics, Gravity};
use kinestat::inertia::RigidBody;
use kinestat::robot::{
    Base, JointAccelerations, JointForces, JointPositions, JointRates, Joints, Robot,
};
use kinestat::screw::TwistShape;
use kinestat::typelevel::{MatrixStorage, VectorStorage};
use kinestat::Metric;
use std::fmt::Write as _;

#[path = "k_chain.rs"]
mod k_chain;
use k_chain::k_chain;
use std::hint::black_box;
use std::time::Instant;

fn median_ns(mut f: impl FnMut()) -> f64 {
    let batch = 20_000;
    for _ in 0..3 * batch {
        f();
    }
    let mut times: Vec<f64> = (0..15)
        .map(|_| {
            let start = Instant::now();
            for _ in 0..batch {
                f();
            }
            start.elapsed().as_nanos() as f64 / batch as f64
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[times.len() / 2]
}

/// One arm and its benchmark state.
struct Case<R: Robot> {
    name: &'static str,
    dynamics: Dynamics<R>,
    q: JointPositions<R>,
    v: JointRates<R>,
    a: JointAccelerations<R>,
    tau: JointForces<R>,
}

fn case<R: Robot>(
    name: &'static str,
    chain: SerialChain<R>,
    bodies: &kinestat::inertia::Bodies<R>,
) -> Case<R> {
    let n = kinestat::robot::joint_count::<R>();
    let _ = n;
    Case {
        name,
        dynamics: Dynamics::new(chain, bodies, Gravity::standard()).expect("published bodies"),
        q: JointPositions::from_si_fn(|k| 0.3 - 0.2 * k as f64),
        v: JointRates::from_si_fn(|k| 0.5 * (k as f64).cos()),
        a: JointAccelerations::from_si_fn(|k| 1.0 - 0.3 * k as f64),
        tau: JointForces::from_si_fn(|k| 5.0 - 1.5 * k as f64),
    }
}

fn export<R: Robot>(c: &Case<R>, out: &mut String) {
    let chain = c.dynamics.kinematics();
    let convention = match chain.convention() {
        Convention::Standard => "standard",
        Convention::Modified => "modified",
    };
    let _ = writeln!(out, "arm {} {convention}", c.name);
    for row in chain.rows() {
        let _ = writeln!(
            out,
            "row {:e} {:e} {:e} {:e}",
            row.d.si(),
            row.a.si(),
            row.theta.si(),
            row.alpha.si()
        );
    }
    for body in c.dynamics.bodies() {
        let cm = body.centre_of_mass().map(|x| x.si());
        let i = body.inertia_tensor();
        let _ = writeln!(
            out,
            "body {:e} {:e} {:e} {:e} {:e} {:e} {:e} {:e} {:e} {:e}",
            body.mass().si(),
            cm[0],
            cm[1],
            cm[2],
            i[0][0].si(),
            i[0][1].si(),
            i[0][2].si(),
            i[1][1].si(),
            i[1][2].si(),
            i[2][2].si()
        );
    }
    let line = |tag: &str, x: &[f64], out: &mut String| {
        let _ = writeln!(
            out,
            "{tag} {}",
            x.iter()
                .map(|v| format!("{v:e}"))
                .collect::<Vec<_>>()
                .join(" ")
        );
    };
    line("q", c.q.as_si().as_slice(), out);
    line("v", c.v.as_si().as_slice(), out);
    line("a", c.a.as_si().as_slice(), out);
    line("tau", c.tau.as_si().as_slice(), out);
}

fn numbers(v: &serde_json::Value) -> Vec<f64> {
    v.as_array()
        .expect("an array")
        .iter()
        .map(|x| x.as_f64().expect("a number"))
        .collect()
}

fn agree(what: &str, ours: &[f64], theirs: &[f64], tolerance: f64) {
    assert_eq!(ours.len(), theirs.len(), "{what}: lengths");
    let scale = theirs.iter().fold(1.0_f64, |m, x| m.max(x.abs()));
    let worst = ours
        .iter()
        .zip(theirs)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(
        worst <= tolerance * scale,
        "{what}: kinestat and Pinocchio differ by {worst:e}"
    );
}

/// The rows of one arm; returns kinestat's `J#` time (for [`nalgebra_rows`]).
fn compare<R: Robot>(
    c: &Case<R>,
    theirs: &serde_json::Value,
    table: &mut String,
    times: &mut serde_json::Map<String, serde_json::Value>,
) -> f64 {
    let d = &c.dynamics;
    let chain = d.kinematics();
    let n = kinestat::robot::joint_count::<R>();
    // The same numbers first.
    let (r, p) = chain.forward_kinematics_matrix(&c.q);
    let pose: Vec<f64> = (0..3)
        .flat_map(|i| (0..4).map(move |j| (i, j)))
        .map(|(i, j)| if j < 3 { r[(i, j)] } else { p[i] })
        .collect();
    agree("pose", &pose, &numbers(&theirs["pose"]), 1e-12);
    let j = chain.jacobian::<0>(&c.q).expect("finite");
    let jac: Vec<f64> = (0..6)
        .flat_map(|i| (0..n).map(move |k| (i, k)))
        .map(|(i, k)| j.as_si().get(i, k).unwrap_or(f64::NAN))
        .collect();
    agree("jacobian", &jac, &numbers(&theirs["jacobian"]), 1e-12);
    let tau = d.inverse_dynamics(&c.q, &c.v, &c.a).expect("finite");
    agree(
        "rnea",
        tau.as_si().as_slice(),
        &numbers(&theirs["rnea"]),
        1e-10,
    );
    let m = d.joint_inertia_matrix(&c.q).expect("finite");
    let flat: Vec<f64> = (0..n * n)
        .map(|k| m.as_si().get(k / n, k % n).unwrap_or(f64::NAN))
        .collect();
    agree("crba", &flat, &numbers(&theirs["crba"]), 1e-10);
    let qdd = d
        .forward_dynamics(&c.q, &c.v, &c.tau)
        .expect("M(q) positive definite");
    agree(
        "aba",
        qdd.as_si().as_slice(),
        &numbers(&theirs["aba"]),
        1e-8,
    );
    let kc = k_chain(chain);
    // Unchecked: the benchmark configuration is beyond some catalogue arms' joint limits
    // (the Panda's joint 6 from -0.0175 rad), which clamping would move.
    kc.set_joint_positions_unchecked(c.q.as_si().as_slice());
    let k_end = kc.end_transform();
    assert!(
        (k_end.translation.vector[0] - p[0]).abs() < 1e-12,
        "k's pose differs"
    );

    // Then the times.
    let fk = median_ns(|| {
        black_box(chain.forward_kinematics_matrix(black_box(&c.q)));
    });
    let jt = median_ns(|| {
        let _ = black_box(chain.jacobian::<0>(black_box(&c.q)));
    });
    let rn = median_ns(|| {
        let _ = black_box(d.inverse_dynamics(black_box(&c.q), black_box(&c.v), black_box(&c.a)));
    });
    let cr = median_ns(|| {
        let _ = black_box(d.joint_inertia_matrix(black_box(&c.q)));
    });
    let cr_metric = median_ns(|| {
        let _ = black_box(d.joint_inertia(black_box(&c.q)));
    });
    let ab = median_ns(|| {
        let _ = black_box(d.forward_dynamics(black_box(&c.q), black_box(&c.v), black_box(&c.tau)));
    });
    let q = c.q.as_si().as_slice().to_vec();
    let k_fk = median_ns(|| {
        kc.set_joint_positions_unchecked(black_box(&q));
        black_box(kc.end_transform());
    });
    let k_jac = median_ns(|| {
        kc.set_joint_positions_unchecked(black_box(&q));
        black_box(k::jacobian(&kc));
    });
    let ns = &theirs["ns"];
    let pin = |key: &str| ns[key].as_f64().unwrap_or(f64::NAN);
    let row = |table: &mut String, what: &str, ours: f64, key: &str| {
        let _ = writeln!(
            table,
            "| {} | {what} | {ours:.1} ns | {:.1} ns | {:.2} |",
            c.name,
            pin(key),
            ours / pin(key)
        );
    };
    for (call, t) in [
        ("forward_kinematics", fk),
        ("jacobian", jt),
        ("rnea", rn),
        ("crba", cr),
        ("aba", ab),
    ] {
        times.insert(format!("{}/{call}", c.name), t.into());
    }
    row(table, "forward kinematics", fk, "forward_kinematics");
    row(table, "Jacobian (base frame)", jt, "jacobian");
    row(table, "inverse dynamics (RNEA)", rn, "rnea");
    row(table, "M(q) (CRBA)", cr, "crba");
    row(
        table,
        "M(q) as a `Metric` (CRBA + Cholesky + inverse)",
        cr_metric,
        "crba",
    );
    row(
        table,
        "forward dynamics (kinestat CRBA + Cholesky, Pinocchio ABA)",
        ab,
        "aba",
    );
    let _ = writeln!(table, "| {} | `k` 0.32: forward kinematics / Jacobian | {k_fk:.1} / {k_jac:.1} ns | | kinestat / k: {:.2} / {:.2} |", c.name, fk / k_fk, jt / k_jac);

    // J# with identity metrics (numerically; in kg and kg·m² here), against Eigen's LLT of
    // eq. 4.7 with one Newton step.
    let mv = Metric::<Mass, TwistShape<Base<R>>>::from_diagonal_si_fn(|_| 1.0).expect("identity");
    let mq = Metric::<MomentOfInertia, Joints<R>>::from_diagonal_si_fn(|_| 1.0).expect("identity");
    let x = j.weighted_inverse(&mv, &mq).expect("full rank here");
    let ours: Vec<f64> = (0..n)
        .flat_map(|i| (0..6).map(move |k| (i, k)))
        .map(|(i, k)| x.as_si().get(i, k).unwrap_or(f64::NAN))
        .collect();
    agree("J#", &ours, &numbers(&theirs["jsharp"]), 1e-10);
    let js = median_ns(|| {
        let _ = black_box(black_box(&j).weighted_inverse(black_box(&mv), black_box(&mq)));
    });
    row(
        table,
        "J# (identity metrics; Pinocchio side: Eigen LLT of eq. 4.7 + one Newton step)",
        js,
        "jsharp",
    );
    times.insert(format!("{}/jsharp", c.name), js.into());
    js
}

/// The nalgebra-only rows of an arm's J# with identity metrics: the same equation by hand
/// (Cholesky of `J Jᵀ`, two triangular solves, no equilibration, condition check or Newton
/// step), and damped least squares `Jᵀ (J Jᵀ + λ² I)⁻¹` with λ = 1e-3; `jsharp` is
/// kinestat's time for the same matrix, from [`compare`].
fn nalgebra_rows<const N: usize>(
    name: &str,
    j: &nalgebra::SMatrix<f64, 6, N>,
    jsharp: f64,
    table: &mut String,
) {
    let cholesky = |j: &nalgebra::SMatrix<f64, 6, N>| -> Option<nalgebra::SMatrix<f64, N, 6>> {
        let g = j * j.transpose();
        let chol = nalgebra::Cholesky::new(g)?;
        Some(chol.solve(j).transpose())
    };
    let damped = |j: &nalgebra::SMatrix<f64, 6, N>| -> Option<nalgebra::SMatrix<f64, N, 6>> {
        let g = j * j.transpose() + nalgebra::Matrix6::identity() * 1e-6;
        let chol = nalgebra::Cholesky::new(g)?;
        Some(chol.solve(j).transpose())
    };
    let t_chol = median_ns(|| {
        black_box(cholesky(black_box(j)));
    });
    let t_dls = median_ns(|| {
        black_box(damped(black_box(j)));
    });
    let _ = writeln!(table, "| {name} | nalgebra only: Cholesky of eq. 4.7 by hand / damped least squares | {t_chol:.1} / {t_dls:.1} ns | | kinestat J# / by hand: {:.2} |", jsharp / t_chol);
}

/// The SI Jacobian of a case, in the base frame.
fn jacobian_si<R: Robot>(
    c: &Case<R>,
) -> kinestat::matrix::MatrixSi<TwistShape<Base<R>>, Joints<R>> {
    *c.dynamics
        .kinematics()
        .jacobian::<0>(&c.q)
        .expect("finite")
        .as_si()
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let flag = |name: &str| {
        args.iter()
            .position(|a| a == name)
            .and_then(|i| args.get(i + 1))
    };
    let puma = case::<Puma560>(
        "puma560",
        catalogue::puma560(),
        &catalogue::puma560_bodies(),
    );
    let ur5 = case::<Ur5>("ur5", catalogue::ur5(), &catalogue::ur5_bodies());
    let panda = case::<Panda>("panda", catalogue::panda(), &catalogue::panda_bodies());
    let mut text = String::new();
    export(&puma, &mut text);
    export(&ur5, &mut text);
    export(&panda, &mut text);
    if let Some(path) = flag("--export") {
        std::fs::write(path, &text).expect("writable export path");
        return;
    }
    if let Some(path) = flag("--compare") {
        let theirs: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(path).expect("Pinocchio's output"))
                .expect("Pinocchio's output is JSON");
        let mut table = String::from(
            "| arm | what | kinestat | Pinocchio | kinestat / Pinocchio |\n|---|---|---|---|---|\n",
        );
        let mut times = serde_json::Map::new();
        let js_puma = compare(&puma, &theirs["arms"]["puma560"], &mut table, &mut times);
        compare(&ur5, &theirs["arms"]["ur5"], &mut table, &mut times);
        let js_panda = compare(&panda, &theirs["arms"]["panda"], &mut table, &mut times);
        if let Some(out) = flag("--times") {
            let text = serde_json::Value::Object(times).to_string();
            std::fs::write(out, text).expect("writable times path");
        }
        nalgebra_rows("puma560", &jacobian_si(&puma), js_puma, &mut table);
        nalgebra_rows("panda", &jacobian_si(&panda), js_panda, &mut table);
        println!("Pinocchio {}; results agree (pose and Jacobian to 1e-12, rnea and crba to 1e-10, aba to 1e-8).\n", theirs["pinocchio"]);
        print!("{table}");
        return;
    }
    if let Some(dir) = flag("--summarise") {
        print!("{}", summary(std::path::Path::new(dir)));
        return;
    }
    // As a test target: the export has every arm and its bodies.
    assert_eq!(text.matches("arm ").count(), 3);
    assert_eq!(text.matches("body ").count(), 6 + 6 + 7);
    let _: Vec<RigidBody> = catalogue::panda_bodies().to_vec();
}

/// The table over every round in `dir` (`pinocchio_R.json` and `kinestat_R.json` for rounds
/// `R = 1, 2, …`): per arm and call, each side's best round and its median round, and the
/// ratios of the bests and of the medians. Pinocchio's time in a round is its faster
/// convention there (WORLD or LOCAL for the Jacobian, `crba` and `aba`).
fn summary(dir: &std::path::Path) -> String {
    let read = |name: String| -> Option<serde_json::Value> {
        let text = std::fs::read_to_string(dir.join(name)).ok()?;
        serde_json::from_str(&text).ok()
    };
    let mut rounds = Vec::new();
    for r in 1.. {
        match (
            read(format!("pinocchio_{r}.json")),
            read(format!("kinestat_{r}.json")),
        ) {
            (Some(p), Some(k)) => rounds.push((p, k)),
            _ => break,
        }
    }
    let best_and_median = |mut t: Vec<f64>| -> (f64, f64) {
        t.sort_by(f64::total_cmp);
        let median = if t.is_empty() {
            f64::NAN
        } else if t.len() % 2 == 1 {
            t[t.len() / 2]
        } else {
            0.5 * (t[t.len() / 2 - 1] + t[t.len() / 2])
        };
        (t.first().copied().unwrap_or(f64::NAN), median)
    };
    let mut out = format!(
        "{} rounds; best round (median round) of each side, Pinocchio's faster convention per round\n\n\
         | arm | call | Pinocchio | kinestat | kinestat / Pinocchio, best (medians) |\n|---|---|---|---|---|\n",
        rounds.len()
    );
    let calls = [
        ("forward_kinematics", "forward kinematics", None),
        ("jacobian", "Jacobian (base frame)", Some("jacobian_local")),
        ("rnea", "inverse dynamics (RNEA)", None),
        ("crba", "M(q) (CRBA)", Some("crba_local")),
        (
            "aba",
            "forward dynamics (CRBA + Cholesky; Pinocchio ABA)",
            Some("aba_local"),
        ),
        (
            "jsharp",
            "J# (identity metrics; Eigen LLT + Newton step)",
            None,
        ),
    ];
    for arm in ["puma560", "ur5", "panda"] {
        for (key, what, other) in calls {
            let pin: Vec<f64> = rounds
                .iter()
                .map(|(p, _)| {
                    let ns = &p["arms"][arm]["ns"];
                    let world = ns[key].as_f64().unwrap_or(f64::NAN);
                    other
                        .and_then(|o| ns[o].as_f64())
                        .map_or(world, |local| world.min(local))
                })
                .collect();
            let ours: Vec<f64> = rounds
                .iter()
                .map(|(_, k)| k[format!("{arm}/{key}")].as_f64().unwrap_or(f64::NAN))
                .collect();
            let ((pb, pm), (kb, km)) = (best_and_median(pin), best_and_median(ours));
            let _ = writeln!(
                out,
                "| {arm} | {what} | {pb:.1} ({pm:.1}) ns | {kb:.1} ({km:.1}) ns | **{:.2}** ({:.2}) |",
                kb / pb,
                km / pm
            );
        }
    }
    out
}
