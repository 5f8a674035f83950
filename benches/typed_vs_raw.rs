//! Typed kinestat operations against the same arithmetic on raw nalgebra, side by side.
//!
//! `cargo bench --bench typed_vs_raw`; the ratios typed/raw are in `benches/README.md`.
// `!(x > 0.0)` is deliberate: it also rejects NaN, as the library does.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use criterion::{criterion_group, criterion_main, Criterion};
use kinestat::catalogue;
use kinestat::catalogue::{Panda, Puma560};
use kinestat::dimension::{Mass, MomentOfInertia};
use kinestat::frame::TwistTransform;
use kinestat::robot::Base;
use kinestat::robot::{JointPositions, JointRates, Joints};
use kinestat::screw::{Twist, TwistShape, Wrench};
use kinestat::{Matrix, Metric};
use nalgebra::{Rotation3, SMatrix, Vector3};
use std::hint::black_box;
use std::time::Duration;

#[path = "common/inverse_cases.rs"]
mod inverse_cases;
use inverse_cases::spd;
#[path = "common/raw_inverse.rs"]
mod raw_inverse;
use raw_inverse::{cholesky_right_inverse, equilibrated_right_inverse as raw_right_inverse};

fn config() -> Criterion {
    Criterion::default()
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
}

fn products(c: &mut Criterion) {
    let panda = catalogue::panda();
    let q = JointPositions::<Panda>::from_si_array([0.3, -0.7, 0.5, -1.9, 0.4, 1.6, -0.8]);
    let j = panda.jacobian::<0>(&q).unwrap();
    let j_raw = *j.as_si();
    let rates = JointRates::<Panda>::from_si_array([0.1, -0.2, 0.3, 0.1, 0.2, -0.1, 0.3]);
    let rates_raw = *rates.as_si();
    let w = Wrench::<Base<Panda>>::from_si_array([1.0, -2.0, 0.5, 0.3, 0.2, -0.1]);
    let w_raw = *w.as_si();
    let v = Twist::<Base<Panda>>::from_si_array([0.1, 0.2, -0.1, 0.3, 0.0, 0.2]);
    let v_raw = *v.as_si();
    kinestat::frame!(Other);
    let g = TwistTransform::<Base<Panda>, Other>::new(
        Rotation3::from_euler_angles(0.1, 0.2, 0.3),
        Vector3::new(0.1, -0.2, 0.3),
    );
    let g_raw = *g.as_si();

    let mut grp = c.benchmark_group("J qdot (6x7)");
    grp.bench_function("typed", |b| {
        b.iter(|| black_box(black_box(j) * black_box(rates)))
    });
    grp.bench_function("raw", |b| {
        b.iter(|| black_box(black_box(j_raw) * black_box(rates_raw)))
    });
    grp.finish();

    let mut grp = c.benchmark_group("J^T W (7x6)");
    grp.bench_function("typed", |b| {
        b.iter(|| black_box(black_box(j).transpose() * black_box(w)))
    });
    grp.bench_function("raw", |b| {
        b.iter(|| black_box(black_box(j_raw).tr_mul(&black_box(w_raw))))
    });
    grp.finish();

    let mut grp = c.benchmark_group("G V (6x6)");
    grp.bench_function("typed", |b| {
        b.iter(|| black_box(black_box(g) * black_box(v)))
    });
    grp.bench_function("raw", |b| {
        b.iter(|| black_box(black_box(g_raw) * black_box(v_raw)))
    });
    grp.finish();

    let mut grp = c.benchmark_group("V . W (power)");
    grp.bench_function("typed", |b| {
        b.iter(|| black_box(black_box(v).pair(&black_box(w))))
    });
    grp.bench_function("raw", |b| {
        b.iter(|| black_box(black_box(v_raw).dot(&black_box(w_raw))))
    });
    grp.finish();

    // The raw side as one writes it by hand: v₁·ω₂ + ω₁·v₂ on the halves (no 6 × 6 Δ).
    let mut grp = c.benchmark_group("V1 o V2 (Klein)");
    grp.bench_function("typed", |b| {
        b.iter(|| black_box(black_box(v).reciprocal(&black_box(v))))
    });
    grp.bench_function("raw", |b| {
        b.iter(|| {
            let (a, b) = (black_box(v_raw), black_box(v_raw));
            black_box(
                a.fixed_rows::<3>(0).dot(&b.fixed_rows::<3>(3))
                    + a.fixed_rows::<3>(3).dot(&b.fixed_rows::<3>(0)),
            )
        })
    });
    grp.finish();

    // A B: the Jacobian times a 7×6 matrix from its twist space to its joint space.
    let b_raw = SMatrix::<f64, 7, 6>::from_fn(|i, k| ((i * 5 + k) as f64 * 0.3).cos());
    let b = Matrix::<
        kinestat::Inv<kinestat::dimension::Length>,
        Joints<Panda>,
        TwistShape<Base<Panda>>,
    >::from_si(b_raw);
    let mut grp = c.benchmark_group("A B (6x7 x 7x6)");
    grp.bench_function("typed", |bn| {
        bn.iter(|| black_box(black_box(j) * black_box(b)))
    });
    grp.bench_function("raw", |bn| {
        bn.iter(|| black_box(black_box(j_raw) * black_box(b_raw)))
    });
    grp.finish();

    let mut grp = c.benchmark_group("transpose (6x7)");
    grp.bench_function("typed", |b| b.iter(|| black_box(black_box(j).transpose())));
    grp.bench_function("raw", |b| {
        b.iter(|| black_box(black_box(j_raw).transpose()))
    });
    grp.finish();
}

fn metric_norm(c: &mut Criterion) {
    let m_raw = spd::<6>(0.3);
    let metric = Metric::<Mass, TwistShape<Base<Puma560>>>::from_si(m_raw).unwrap();
    let v = Twist::<Base<Puma560>>::from_si_array([0.1, 0.2, -0.1, 0.3, 0.0, 0.2]);
    let v_raw = *v.as_si();
    let l_raw = *metric.cholesky_si();
    let mut g = c.benchmark_group("|V|^2_M (6)");
    g.bench_function("typed", |b| {
        b.iter(|| black_box(black_box(&metric).norm_squared(black_box(&v))))
    });
    // The raw side as one writes it by hand with the factor kept: |Lᵀ v|² over the lower
    // triangle only (the typed code does the same); the dense products are not the same
    // arithmetic and are no longer in the zero-cost table.
    g.bench_function("raw |L^T v|^2 (triangle)", |b| {
        b.iter(|| {
            let (l, x) = (black_box(&l_raw), black_box(&v_raw));
            let mut sum = 0.0;
            for j in 0..6 {
                let mut t = 0.0;
                for i in j..6 {
                    t += l[(i, j)] * x[i];
                }
                sum += t * t;
            }
            black_box(sum)
        })
    });
    let _ = m_raw;
    g.finish();
}

fn weighted_inverses(c: &mut Criterion) {
    let (panda, puma) = (inverse_cases::panda(), inverse_cases::puma());
    let (j7, mv, mq7) = (panda.j, panda.mv, panda.mq);
    let (j6, mv6, mq6) = (puma.j, puma.mv, puma.mq);

    let mut g = c.benchmark_group("J# (6x6, PUMA)");
    let (a, inv) = (*j6.as_si(), *mq6.inverse_si());
    g.bench_function("typed", |b| {
        b.iter(|| black_box(black_box(j6).weighted_inverse(&mv6, &mq6)))
    });
    g.bench_function("raw", |b| {
        b.iter(|| black_box(raw_right_inverse(&black_box(a), &inv)))
    });
    g.bench_function("hand-written Cholesky solve", |b| {
        b.iter(|| black_box(cholesky_right_inverse(&black_box(a), &inv)))
    });
    g.finish();

    let mut g = c.benchmark_group("J# (6x7, Panda)");
    let (a, inv) = (*j7.as_si(), *mq7.inverse_si());
    g.bench_function("typed", |b| {
        b.iter(|| black_box(black_box(j7).weighted_inverse(&mv, &mq7)))
    });
    g.bench_function("raw", |b| {
        b.iter(|| black_box(raw_right_inverse(&black_box(a), &inv)))
    });
    g.bench_function("hand-written Cholesky solve", |b| {
        b.iter(|| black_box(cholesky_right_inverse(&black_box(a), &inv)))
    });
    g.bench_function("nalgebra SVD pseudo-inverse", |b| {
        b.iter(|| black_box(black_box(a).pseudo_inverse(1e-12)))
    });
    g.finish();

    // Rank-deficient 6×5: five columns of the PUMA at its wrist singularity (rank 4): the
    // Jacobi-SVD path of the full-rank factorisation.
    let singular = JointPositions::<Puma560>::from_si_array([0.3, -0.6, 0.4, 0.8, 0.0, -0.2]);
    let js = catalogue::puma560().jacobian::<0>(&singular).unwrap();
    let cols = SMatrix::<f64, 6, 5>::from_fn(|i, k| js.as_si()[(i, k + 1)]);
    kinestat::robot!(FiveOfPuma: kinestat::joint::R5);
    let j5 = Matrix::<kinestat::dimension::Length, TwistShape<Base<Puma560>>, Joints<FiveOfPuma>>::from_si(cols);
    let mq5 = Metric::<MomentOfInertia, Joints<FiveOfPuma>>::from_si(spd::<5>(0.9)).unwrap();
    let mut g = c.benchmark_group("J# (6x5, rank-deficient)");
    g.bench_function("typed", |b| {
        b.iter(|| black_box(black_box(j5).weighted_inverse(&mv6, &mq5)))
    });
    g.bench_function("nalgebra SVD pseudo-inverse (unweighted)", |b| {
        b.iter(|| black_box(black_box(cols).pseudo_inverse(1e-10)))
    });
    g.finish();

    let mut g = c.benchmark_group("kinestatic filters (6x7)");
    g.bench_function("typed", |b| {
        b.iter(|| black_box(black_box(j7).kinestatic_filters(&mv, &mq7)))
    });
    g.bench_function("raw", |b| {
        b.iter(|| {
            let x = raw_right_inverse(&black_box(a), &inv).unwrap();
            let (pv, pq) = (a * x, x * a);
            black_box((pv, pq, pv.transpose(), pq.transpose()))
        })
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = config();
    targets = products, metric_norm, weighted_inverses
}
criterion_main!(benches);
