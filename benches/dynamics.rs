//! Inverse dynamics (RNEA), the joint-space inertia (CRBA) and forward dynamics of the
//! PUMA 560, UR5 and Panda: typed kinestat against the same algorithms written by hand on raw
//! nalgebra, side by side in one run.
//!
//! `cargo bench --bench dynamics`; the ratios are in `benches/README.md`. The raw side is
//! what a careful hand-written version does: closed-form DH transforms with `sin α, cos α`
//! computed once, every spatial vector as two `Vector3`s in the base frame, each link's
//! inertia as (mass, first moment, rotational inertia about the origin) moved to the base by
//! its pose, and a fixed-size Cholesky for `M(q)`.

use criterion::{criterion_group, criterion_main, Criterion};
use kinestat::catalogue::{self, Panda, Puma560, Ur5};
use kinestat::chain::SerialChain;
use kinestat::dynamics::{Dynamics, Gravity};
use kinestat::inertia::RigidBody;
use kinestat::robot::{JointAccelerations, JointForces, JointPositions, JointRates, Robot};
use kinestat::typelevel::Size;
use nalgebra::SVector;
use std::hint::black_box;
use std::time::Duration;

#[path = "common/raw_dynamics.rs"]
mod raw_dynamics;
use raw_dynamics::raw_arm;

fn config() -> Criterion {
    Criterion::default()
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
}

fn arm<R: Robot, const N: usize>(
    c: &mut Criterion,
    name: &str,
    chain: SerialChain<R>,
    bodies: kinestat::inertia::Bodies<R>,
) where
    <<<R as Robot>::Joints as kinestat::joint::JointList>::Shape as kinestat::Shape>::Len:
        Size<Vector = SVector<f64, N>, Array<RigidBody> = [RigidBody; N]>,
{
    let raw = raw_arm(
        &chain,
        &std::array::from_fn::<RigidBody, N, _>(|k| bodies[k]),
    );
    let typed = Dynamics::new(chain, &bodies, Gravity::standard()).unwrap();
    let q_raw = SVector::<f64, N>::from_fn(|k, _| 0.3 - 0.2 * k as f64);
    let qd_raw = SVector::<f64, N>::from_fn(|k, _| 0.5 * (k as f64).cos());
    let qdd_raw = SVector::<f64, N>::from_fn(|k, _| 1.0 - 0.3 * k as f64);
    let q = JointPositions::<R>::from_si(q_raw);
    let qd = JointRates::<R>::from_si(qd_raw);
    let qdd = JointAccelerations::<R>::from_si(qdd_raw);
    // Both sides compute the same numbers.
    let tau = typed.inverse_dynamics(&q, &qd, &qdd).unwrap();
    let tau_raw = raw.rnea(&q_raw, &qd_raw, &qdd_raw);
    assert!((tau.as_si() - tau_raw).norm() < 1e-12 * tau_raw.norm());
    let tau_in = JointForces::<R>::from_si(tau_raw);
    let fd = typed.forward_dynamics(&q, &qd, &tau_in).unwrap();
    assert!((fd.as_si() - qdd_raw).norm() < 1e-9 * qdd_raw.norm());

    let mut grp = c.benchmark_group(format!("RNEA {name}"));
    grp.bench_function("typed", |b| {
        b.iter(|| black_box(typed.inverse_dynamics(black_box(&q), black_box(&qd), black_box(&qdd))))
    });
    grp.bench_function("raw", |b| {
        b.iter(|| black_box(raw.rnea(black_box(&q_raw), black_box(&qd_raw), black_box(&qdd_raw))))
    });
    grp.finish();
    let mut grp = c.benchmark_group(format!("CRBA {name}"));
    grp.bench_function("typed", |b| {
        b.iter(|| black_box(typed.joint_inertia_matrix(black_box(&q))))
    });
    grp.bench_function("raw", |b| b.iter(|| black_box(raw.crba(black_box(&q_raw)))));
    grp.bench_function(
        "typed, as a Metric (with its Cholesky factor and inverse)",
        |b| b.iter(|| black_box(typed.joint_inertia(black_box(&q)))),
    );
    grp.finish();
    let mut grp = c.benchmark_group(format!("FD {name}"));
    grp.bench_function("typed", |b| {
        b.iter(|| {
            black_box(typed.forward_dynamics(black_box(&q), black_box(&qd), black_box(&tau_in)))
        })
    });
    grp.bench_function("raw", |b| {
        b.iter(|| {
            black_box(raw.forward(black_box(&q_raw), black_box(&qd_raw), black_box(&tau_raw)))
        })
    });
    grp.finish();
}

fn dynamics(c: &mut Criterion) {
    arm::<Puma560, 6>(
        c,
        "PUMA 560",
        catalogue::puma560(),
        catalogue::puma560_bodies(),
    );
    arm::<Ur5, 6>(c, "UR5", catalogue::ur5(), catalogue::ur5_bodies());
    arm::<Panda, 7>(c, "Panda", catalogue::panda(), catalogue::panda_bodies());
}

criterion_group! {
    name = benches;
    config = config();
    targets = dynamics
}
criterion_main!(benches);
