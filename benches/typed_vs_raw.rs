//! Typed kinestat operations against the same arithmetic on raw nalgebra, side by side.
//!
//! `cargo bench --bench typed_vs_raw`; the ratios typed/raw are in `benches/README.md`.

use criterion::{criterion_group, criterion_main, Criterion};
use kinestat::dimension::{Dimensionless, Length, Mass, MomentOfInertia, Velocity};
use kinestat::{shape, Matrix, Metric, Vector};
use nalgebra::{Cholesky, SMatrix, SVector};
use std::hint::black_box;
use std::time::Duration;

/// Twists as the crate defines them (no frame tag needed here).
type Twist = kinestat::screw::AxisShape;
type Joints7 = shape![
    Dimensionless,
    Dimensionless,
    Length,
    Dimensionless,
    Dimensionless,
    Dimensionless,
    Dimensionless
];
type Joints6 = shape![
    Dimensionless,
    Dimensionless,
    Dimensionless,
    Dimensionless,
    Dimensionless,
    Length
];

fn filled<const M: usize, const N: usize>(seed: f64) -> SMatrix<f64, M, N> {
    SMatrix::from_fn(|i, j| ((i * 7 + j * 3) as f64 * 0.37 + seed).sin())
}

fn spd<const N: usize>(seed: f64) -> SMatrix<f64, N, N> {
    let b = filled::<N, N>(seed);
    b * b.transpose() + SMatrix::identity() * 0.5
}

/// The fast path of `weighted_inverse` (wide or square `A`), the same nalgebra calls
/// written directly: `Bᵀ = L_x⁻¹ Aᵀ L_u`, `H = B Bᵀ`, `A# = L_x⁻ᵀ Bᵀ H⁻¹ L_uᵀ`.
fn raw_weighted_inverse<const M: usize, const N: usize>(
    a: &SMatrix<f64, M, N>,
    lu: &SMatrix<f64, M, M>,
    lx: &SMatrix<f64, N, N>,
) -> Option<SMatrix<f64, N, M>> {
    let bt = lx.solve_lower_triangular(&a.tr_mul(lu))?;
    let h = bt.tr_mul(&bt);
    let h_inv = Cholesky::new(h)?.inverse();
    if h.norm() * h_inv.norm() > 1e8 {
        return None;
    }
    let x = lx.tr_solve_lower_triangular(&(bt * h_inv))?;
    Some(x * lu.transpose())
}

fn config() -> Criterion {
    Criterion::default()
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
}

fn products(c: &mut Criterion) {
    let a_raw = filled::<6, 7>(0.1);
    let b_raw = filled::<7, 6>(0.2);
    let x_raw = SVector::<f64, 7>::from_fn(|i, _| (i as f64).cos());
    let a = Matrix::<Length, Twist, Joints7>::from_si(a_raw);
    let b = Matrix::<kinestat::Inv<Length>, Joints7, Twist>::from_si(b_raw);
    let x = Vector::<kinestat::dimension::AngularVelocity, Joints7>::from_si(x_raw);

    let mut g = c.benchmark_group("A x (6x7)");
    g.bench_function("typed", |bench| {
        bench.iter(|| black_box(black_box(a) * black_box(x)))
    });
    g.bench_function("raw", |bench| {
        bench.iter(|| black_box(black_box(a_raw) * black_box(x_raw)))
    });
    g.finish();

    let mut g = c.benchmark_group("A B (6x7 x 7x6)");
    g.bench_function("typed", |bench| {
        bench.iter(|| black_box(black_box(a) * black_box(b)))
    });
    g.bench_function("raw", |bench| {
        bench.iter(|| black_box(black_box(a_raw) * black_box(b_raw)))
    });
    g.finish();

    let mut g = c.benchmark_group("transpose (6x7)");
    g.bench_function("typed", |bench| {
        bench.iter(|| black_box(black_box(a).transpose()))
    });
    g.bench_function("raw", |bench| {
        bench.iter(|| black_box(black_box(a_raw).transpose()))
    });
    g.finish();
}

fn metric_norm(c: &mut Criterion) {
    let m_raw = spd::<6>(0.3);
    let v_raw = SVector::<f64, 6>::from_fn(|i, _| (i as f64 * 0.7).sin());
    let metric = Metric::<Mass, Twist>::from_si(m_raw).unwrap();
    let v = Vector::<Velocity, Twist>::from_si(v_raw);
    let mut g = c.benchmark_group("|V|^2_M (6)");
    g.bench_function("typed", |bench| {
        bench.iter(|| black_box(black_box(&metric).norm_squared(black_box(&v))))
    });
    g.bench_function("raw", |bench| {
        bench.iter(|| black_box(black_box(v_raw).dot(&(black_box(m_raw) * black_box(v_raw)))))
    });
    g.finish();
}

fn weighted_inverses(c: &mut Criterion) {
    // 6×6 (non-redundant) and 6×7 (redundant) Jacobian-shaped matrices.
    let a6_raw = filled::<6, 6>(0.4) * 0.3 + SMatrix::identity();
    let a7_raw = filled::<6, 7>(0.5) * 0.3 + SMatrix::identity();
    let mu = Metric::<Mass, Twist>::from_si(spd::<6>(0.6)).unwrap();
    let mx6 = Metric::<MomentOfInertia, Joints6>::from_si(spd::<6>(0.7)).unwrap();
    let mx7 = Metric::<MomentOfInertia, Joints7>::from_si(spd::<7>(0.8)).unwrap();
    let a6 = Matrix::<Length, Twist, Joints6>::from_si(a6_raw);
    let a7 = Matrix::<Length, Twist, Joints7>::from_si(a7_raw);
    let (lu, lx6, lx7) = (*mu.cholesky_si(), *mx6.cholesky_si(), *mx7.cholesky_si());

    let mut g = c.benchmark_group("J# (6x6)");
    g.bench_function("typed", |bench| {
        bench.iter(|| black_box(black_box(a6).weighted_inverse(&mu, &mx6)))
    });
    g.bench_function("raw", |bench| {
        bench.iter(|| black_box(raw_weighted_inverse(&black_box(a6_raw), &lu, &lx6)))
    });
    g.finish();

    let mut g = c.benchmark_group("J# (6x7)");
    g.bench_function("typed", |bench| {
        bench.iter(|| black_box(black_box(a7).weighted_inverse(&mu, &mx7)))
    });
    g.bench_function("raw", |bench| {
        bench.iter(|| black_box(raw_weighted_inverse(&black_box(a7_raw), &lu, &lx7)))
    });
    g.bench_function("nalgebra SVD pseudo-inverse", |bench| {
        bench.iter(|| black_box(black_box(a7_raw).pseudo_inverse(1e-12)))
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = config();
    targets = products, metric_norm, weighted_inverses
}
criterion_main!(benches);
