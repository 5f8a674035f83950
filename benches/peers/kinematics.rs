//! Forward kinematics and Jacobians of the PUMA 560, UR5 and Panda: kinestat against the
//! `k` crate (openrr) on chains built from the same Denavit–Hartenberg data, in one run.
//!
//! `cargo bench -p kinestat-peers --bench kinematics`

use criterion::{criterion_group, criterion_main, Criterion};
use k::nalgebra as kna;
use kinestat::catalogue;
use kinestat::chain::SerialChain;
use kinestat::robot::JointPositions;
use kinestat::robot::Robot;
use kinestat::typelevel::VectorStorage;
use std::hint::black_box;
use std::time::Duration;

#[path = "k_chain.rs"]
mod k_chain;
use k_chain::k_chain;

fn compare<J: Robot>(c: &mut Criterion, name: &str, chain: &SerialChain<J>, q: &[f64]) {
    let q_typed = JointPositions::<J>::from_si(VectorStorage::from_slice(q));
    let arm = k_chain(chain);
    arm.set_joint_positions_unchecked(q);
    // Same kinematics: the end poses agree.
    let ours = chain.forward_kinematics(&q_typed);
    let theirs = arm.end_transform();
    let dt = (ours.translation.vector - kinestat_vector(&theirs.translation.vector)).norm();
    assert!(dt < 1e-12, "{name}: the k chain differs by {dt} m");

    let mut g = c.benchmark_group(format!("{name} forward kinematics"));
    g.bench_function("kinestat", |b| {
        b.iter(|| black_box(chain.forward_kinematics_matrix(black_box(&q_typed))))
    });
    g.bench_function("k", |b| {
        b.iter(|| {
            arm.set_joint_positions_unchecked(black_box(q));
            black_box(arm.end_transform())
        })
    });
    g.finish();
    let mut g = c.benchmark_group(format!("{name} Jacobian"));
    g.bench_function("kinestat", |b| {
        b.iter(|| black_box(chain.jacobian::<0>(black_box(&q_typed))))
    });
    g.bench_function("k", |b| {
        b.iter(|| {
            arm.set_joint_positions_unchecked(black_box(q));
            black_box(k::jacobian(&arm))
        })
    });
    g.finish();
}

fn kinestat_vector(v: &kna::Vector3<f64>) -> nalgebra::Vector3<f64> {
    nalgebra::Vector3::new(v.x, v.y, v.z)
}

fn kinematics(c: &mut Criterion) {
    let q = [0.3, -0.7, 0.5, -1.9, 0.4, 1.6, -0.8];
    compare(c, "PUMA 560", &catalogue::puma560(), &q[..6]);
    compare(c, "UR5", &catalogue::ur5(), &q[..6]);
    compare(c, "Panda", &catalogue::panda(), &q);
}

fn config() -> Criterion {
    Criterion::default()
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
}

criterion_group! {
    name = benches;
    config = config();
    targets = kinematics
}
criterion_main!(benches);
