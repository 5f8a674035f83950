//! Forward kinematics and Jacobians of the PUMA 560, UR5 and Panda: kinestat against the
//! `k` crate (openrr) on chains built from the same Denavit–Hartenberg data, in one run.
//!
//! `cargo bench --bench kinematics`

use criterion::{criterion_group, criterion_main, Criterion};
use k::nalgebra as kna;
use kinestat::catalogue;
use kinestat::chain::{Convention, SerialChain};
use kinestat::robot::JointPositions;
use kinestat::robot::Robot;
use kinestat::typelevel::VectorStorage;
use std::hint::black_box;
use std::time::Duration;

/// The same chain for `k`: one rotational node per joint whose origin carries the fixed part
/// of the Denavit–Hartenberg transforms before it, and a fixed end node for the last one.
fn k_chain<J: Robot>(chain: &SerialChain<J>) -> k::SerialChain<f64> {
    let iso = |t: [f64; 3], axis: kna::Vector3<f64>, angle: f64| {
        kna::Isometry3::from_parts(
            kna::Translation3::new(t[0], t[1], t[2]),
            kna::UnitQuaternion::from_axis_angle(&kna::Unit::new_normalize(axis), angle),
        )
    };
    let x = kna::Vector3::x();
    let mut origins = Vec::new();
    let mut pending = kna::Isometry3::identity();
    for row in chain.rows() {
        let (d, a, alpha) = (row.d.si(), row.a.si(), row.alpha.si());
        match chain.convention() {
            Convention::Standard => {
                origins.push(pending);
                // Trans_z(d) Trans_x(a) Rot_x(α), applied after this joint's rotation.
                pending = iso([a, 0.0, d], x, alpha);
            }
            Convention::Modified => {
                // Trans_z(d_{i−1}) Rot_x(α_{i−1}) Trans_x(a_{i−1}) before the rotation.
                origins.push(pending * iso([0.0; 3], x, alpha) * iso([a, 0.0, 0.0], x, 0.0));
                pending = iso([0.0, 0.0, d], x, 0.0);
            }
        }
    }
    let mut nodes: Vec<k::Node<f64>> = origins
        .into_iter()
        .enumerate()
        .map(|(i, origin)| {
            k::NodeBuilder::new()
                .name(&format!("joint{i}"))
                .joint_type(k::JointType::Rotational {
                    axis: kna::Vector3::z_axis(),
                })
                .origin(origin)
                .into_node()
        })
        .collect();
    nodes.push(
        k::NodeBuilder::new()
            .name("end")
            .origin(pending)
            .into_node(),
    );
    for pair in nodes.windows(2) {
        pair[1].set_parent(&pair[0]);
    }
    let end = nodes.last().expect("at least one node");
    k::SerialChain::from_end(end)
}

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
