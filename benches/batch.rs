//! Throughput of a sweep: Jacobian + `J#` of the Panda over 4 096 configurations, one core
//! (a plain loop) against every core (`kinestat::batch::par_map`, feature `rayon`).
//!
//! `cargo bench --features rayon --bench batch`; configurations per second per core are in
//! `benches/README.md`.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use kinestat::catalogue::{self, Panda};
use kinestat::dimension::{Mass, MomentOfInertia};
use kinestat::robot::{Base, JointPositions, Joints};
use kinestat::screw::TwistShape;
use kinestat::Metric;
use std::hint::black_box;
use std::time::Duration;

fn sweep(c: &mut Criterion) {
    let panda = catalogue::panda();
    let mv =
        Metric::<Mass, TwistShape<Base<Panda>>>::from_diagonal_si([1.0, 1.0, 1.0, 0.1, 0.1, 0.1])
            .unwrap();
    let mq = Metric::<MomentOfInertia, Joints<Panda>>::from_diagonal_si([
        1.0, 0.8, 0.6, 0.5, 0.3, 0.2, 0.1,
    ])
    .unwrap();
    let grid: Vec<JointPositions<Panda>> = (0..4096)
        .map(|k| JointPositions::from_si_fn(|j| ((k * (j + 3)) % 628) as f64 * 0.01 - 3.0))
        .collect();
    let one = |q: &JointPositions<Panda>| {
        panda
            .jacobian::<0>(q)
            .ok()
            .and_then(|j| j.weighted_inverse(&mv, &mq).ok())
    };
    let mut group = c.benchmark_group("Panda Jacobian + J#, 4096 configurations");
    group.throughput(Throughput::Elements(grid.len() as u64));
    group.bench_function("one core (loop)", |b| {
        b.iter(|| black_box(grid.iter().map(one).collect::<Vec<_>>()))
    });
    group.bench_function(
        format!(
            "every core (par_map, {} threads)",
            rayon::current_num_threads()
        ),
        |b| b.iter(|| black_box(kinestat::batch::par_map(&grid, one))),
    );
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(3));
    targets = sweep
}
criterion_main!(benches);
