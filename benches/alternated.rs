//! Typed kinestat against the same arithmetic on raw nalgebra, alternated batch by batch.
//!
//! `cargo bench --bench alternated`. Criterion (`typed_vs_raw`) times one function's samples
//! and then the next; on a shared 2-core machine the clock and the load drift between the
//! two by more than the 2 % the typed/raw goal allows. Here each round times a batch of the
//! typed call and a batch of the raw one back to back (in alternating order), so both sides
//! meet the same machine; a side's figure is its fastest batch, the ratio that of the
//! fastest batches, with the ratio of the medians beside it.
// `!(x > 0.0)` is deliberate in the raw kernels: it also rejects NaN, as the library does.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use kinestat::catalogue::Panda;
use kinestat::robot::{Base, JointRates};
use kinestat::screw::Wrench;
use std::hint::black_box;
use std::time::Instant;

#[path = "common/inverse_cases.rs"]
mod inverse_cases;
#[path = "common/raw_inverse.rs"]
mod raw_inverse;
use raw_inverse::{cholesky_right_inverse, equilibrated_right_inverse as raw_right_inverse};

/// Rounds and calls per batch: `cargo bench` passes `--bench`; `cargo test --all-targets`
/// runs this binary without it (in the debug build), and then one short round checks that
/// every row runs, as criterion's benchmarks do in that case.
fn sizes() -> (usize, usize) {
    if std::env::args().any(|a| a == "--bench") {
        (41, 20_000)
    } else {
        (1, 10)
    }
}

/// Nanoseconds per call of `f` over one batch of `calls`.
fn batch(f: &mut dyn FnMut(), calls: usize) -> f64 {
    let start = Instant::now();
    for _ in 0..calls {
        f();
    }
    start.elapsed().as_nanos() as f64 / calls as f64
}

/// Times `typed` and `raw` alternately and prints a row of the table.
fn compare(name: &str, mut typed: impl FnMut(), mut raw: impl FnMut()) {
    let (rounds, calls) = sizes();
    let (mut t, mut r) = (Vec::with_capacity(rounds), Vec::with_capacity(rounds));
    let batch = |f: &mut dyn FnMut()| batch(f, calls);
    batch(&mut typed);
    batch(&mut raw);
    for round in 0..rounds {
        if round % 2 == 0 {
            t.push(batch(&mut typed));
            r.push(batch(&mut raw));
        } else {
            r.push(batch(&mut raw));
            t.push(batch(&mut typed));
        }
    }
    let fastest = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let (tf, rf) = (fastest(&t), fastest(&r));
    let (tm, rm) = (median(&mut t), median(&mut r));
    println!(
        "| {name} | {tf:.1} ns | {rf:.1} ns | {:.3} | {:.3} |",
        tf / rf,
        tm / rm
    );
}

fn main() {
    // The configurations and metrics of `typed_vs_raw`.
    let (panda, puma) = (inverse_cases::panda(), inverse_cases::puma());
    let (j7, mv, mq7) = (panda.j, panda.mv, panda.mq);
    let (j6, mv6, mq6) = (puma.j, puma.mv, puma.mq);
    let (a7, i7) = (*j7.as_si(), *mq7.inverse_si());
    let (a6, i6) = (*j6.as_si(), *mq6.inverse_si());
    let rates = JointRates::<Panda>::from_si_array([0.1, -0.2, 0.3, 0.1, 0.2, -0.1, 0.3]);
    let rates_raw = *rates.as_si();
    let w = Wrench::<Base<Panda>>::from_si_array([1.0, -2.0, 0.5, 0.3, 0.2, -0.1]);
    let w_raw = *w.as_si();

    if sizes().0 == 1 {
        println!(
            "(not `cargo bench`: one short round, to check that the rows run; no measurement)"
        );
    }
    println!("| operation | typed (fastest batch) | raw | typed / raw, fastest | medians |");
    println!("|---|---|---|---|---|");
    compare(
        "`J q̇`, Panda 6×7",
        || {
            black_box(black_box(j7) * black_box(rates));
        },
        || {
            black_box(black_box(a7) * black_box(rates_raw));
        },
    );
    // Jᵀ W both ways a user writes it, each against the same arithmetic: without forming
    // Jᵀ (`transpose_mul`, nalgebra's `tr_mul`), and through the transposed copy.
    compare(
        "`Jᵀ W`, 7×6 (`transpose_mul` / `tr_mul`)",
        || {
            black_box(black_box(j7).transpose_mul(&black_box(w)));
        },
        || {
            black_box(black_box(a7).tr_mul(&black_box(w_raw)));
        },
    );
    compare(
        "`Jᵀ W`, 7×6 (`transpose() *` on both sides)",
        || {
            black_box(black_box(j7).transpose() * black_box(w));
        },
        || {
            black_box(black_box(a7).transpose() * black_box(w_raw));
        },
    );
    compare(
        "`J#` Panda 6×7, two metrics",
        || {
            let _ = black_box(black_box(&j7).weighted_inverse(&mv, &mq7));
        },
        || {
            black_box(raw_right_inverse(black_box(&a7), &i7));
        },
    );
    compare(
        "`J#` PUMA 560 6×6, two metrics",
        || {
            let _ = black_box(black_box(&j6).weighted_inverse(&mv6, &mq6));
        },
        || {
            black_box(raw_right_inverse(black_box(&a6), &i6));
        },
    );
    // Goal 2 of the performance issue: `J#` against other arithmetic, a hand-written
    // Cholesky solve of eq. 4.7 (no equilibration, condition check or range scaling).
    compare(
        "`J#` Panda against a hand-written Cholesky solve",
        || {
            let _ = black_box(black_box(&j7).weighted_inverse(&mv, &mq7));
        },
        || {
            black_box(cholesky_right_inverse(black_box(&a7), &i7));
        },
    );
    compare(
        "`J#` PUMA 560 against a hand-written Cholesky solve",
        || {
            let _ = black_box(black_box(&j6).weighted_inverse(&mv6, &mq6));
        },
        || {
            black_box(cholesky_right_inverse(black_box(&a6), &i6));
        },
    );
    compare(
        "kinestatic filters, 6×7",
        || {
            let _ = black_box(black_box(&j7).kinestatic_filters(&mv, &mq7));
        },
        || {
            let a = black_box(&a7);
            if let Some(x) = raw_right_inverse(a, &i7) {
                let (pv, pq) = (a * x, x * a);
                black_box((pv, pq, pv.transpose(), pq.transpose()));
            }
        },
    );
}
