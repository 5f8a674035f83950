//! The `k` crate's chain of a kinestat DH table, for the benchmarks that compare with `k`.

use k::nalgebra as kna;
use kinestat::chain::{Convention, SerialChain};
use kinestat::robot::Robot;

/// The same chain for `k`: one rotational node per joint whose origin carries the fixed part
/// of the Denavit–Hartenberg transforms before it (the joint offset θ included), and a fixed
/// end node for the last one.
pub fn k_chain<R: Robot>(chain: &SerialChain<R>) -> k::SerialChain<f64> {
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
        let (d, a, alpha, theta) = (row.d.si(), row.a.si(), row.alpha.si(), row.theta.si());
        match chain.convention() {
            Convention::Standard => {
                origins.push(pending * iso([0.0; 3], kna::Vector3::z(), theta));
                pending = iso([a, 0.0, d], x, alpha);
            }
            Convention::Modified => {
                origins.push(
                    pending
                        * iso([0.0; 3], x, alpha)
                        * iso([a, 0.0, 0.0], x, 0.0)
                        * iso([0.0; 3], kna::Vector3::z(), theta),
                );
                pending = iso([0.0, 0.0, d], x, 0.0);
            }
        }
    }
    let (lower, upper) = (
        chain.limits().lower().as_si_slice(),
        chain.limits().upper().as_si_slice(),
    );
    let mut nodes: Vec<k::Node<f64>> = origins
        .into_iter()
        .enumerate()
        .map(|(i, origin)| {
            // The chain's joint limits, where it has them (for k's clamping in its IK).
            let limits = (lower[i].is_finite() && upper[i].is_finite())
                .then(|| k::joint::Range::new(lower[i], upper[i]));
            k::NodeBuilder::new()
                .name(&format!("joint{i}"))
                .joint_type(k::JointType::Rotational {
                    axis: kna::Vector3::z_axis(),
                })
                .limits(limits)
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
    k::SerialChain::new_unchecked(k::Chain::from_nodes(nodes))
}
