//! The RRRP-2 example of eq. 4.42–4.54: `J† V` in frames 0 and 2, in metres and centimetres,
//! against the weighted generalized inverse, which does not move.
//!
//! `cargo run --release --example rrrp2`

use kinestat::catalogue;
use kinestat::catalogue::Rrrp2;
use kinestat::chain::Jacobian;
use kinestat::dimension::{Mass, MomentOfInertia};
use kinestat::frame::TwistTransform;
use kinestat::robot::{Base, Link};
use kinestat::robot::{JointPositions, JointRates, Joints};
use kinestat::screw::{Twist, TwistShape};
use kinestat::units as u;
use kinestat::units::UnitSystem;
use kinestat::Metric;
use nalgebra::{Matrix4, SMatrix, SVector};

/// `J† V = (JᵀJ)⁻¹JᵀV` (eq. 1.74) on bare numbers: what the typed API refuses to do.
fn pseudo_inverse_solve(j: &SMatrix<f64, 6, 4>, v: &SVector<f64, 6>) -> SVector<f64, 4> {
    let jtj: Matrix4<f64> = j.transpose() * j;
    jtj.try_inverse()
        .expect("full column rank at this configuration")
        * j.transpose()
        * v
}

fn row(label: &str, q: &[f64]) {
    println!(
        "  {label:<34} [{:>8.4}, {:>8.4}, {:>8.4}, {:>9.4}]",
        q[0], q[1], q[2], q[3]
    );
}

fn main() {
    // Eq. 4.42–4.43.
    let chain = catalogue::rrrp2(0.3 * u::m, 1.0 * u::m).expect("finite table");
    let q = JointPositions::<Rrrp2>::from_si_array([0.1, 0.2, 0.3, 4.0]);
    let j0 = chain.jacobian::<0>(&q).expect("frame 0 exists");
    let j2 = chain.jacobian::<2>(&q).expect("frame 2 exists");
    let pose2 = chain.link_pose(2, &q).expect("frame 2 exists");
    let g = TwistTransform::<Base<Rrrp2>, Link<Rrrp2, 2>>::from_pose(&pose2.inverse());
    let v0 = Twist::<Base<Rrrp2>>::from_si_array([2.4, 0.2, -7.0, 0.6, -6.0, 1.0]); // eq. 4.44
    let v2 = g * v0;

    println!("RRRP-2 at θ = (0.1, 0.2, 0.3) rad, d₄ = 4 m; a₁ = 0.3 m, a₂ = 1 m");
    println!("desired twist ⁰V = {v0:.4}");
    println!("              ²V = {v2:.4}\n");
    println!("pseudo-inverse J† V (units of the results: rad/s ×3, then m/s or cm/s):");
    row(
        "frame 0, metres (eq. 4.45)",
        pseudo_inverse_solve(j0.as_si(), v0.as_si()).as_slice(),
    );
    row(
        "frame 2, metres (eq. 4.49)",
        pseudo_inverse_solve(j2.as_si(), v2.as_si()).as_slice(),
    );
    let units = UnitSystem::si().with_length(u::cm);
    let q_cm = pseudo_inverse_solve(
        &j2.numbers_in(&units),
        &SVector::from(v2.numbers_in(&units)),
    );
    row("frame 2, centimetres (eq. 4.52)", q_cm.as_slice());
    println!("  → the first joint rate depends on the frame and on the length unit.\n");

    // The weighted generalized inverse, with a twist metric moved with the frame
    // (M' = G⁻ᵀ M G⁻¹ for V' = G V) and every number rescaled for centimetres.
    let mv0 =
        Metric::<Mass, TwistShape<Base<Rrrp2>>>::from_diagonal_si([2.0, 2.0, 2.0, 0.1, 0.1, 0.1])
            .expect("positive");
    let mq = Metric::<MomentOfInertia, Joints<Rrrp2>>::from_diagonal_si([0.5, 0.4, 0.2, 3.0])
        .expect("positive");
    let mv2 = mv0.congruence(&g.inverse()).expect("G is regular");
    let q0: JointRates<Rrrp2> = j0.weighted_inverse(&mv0, &mq).expect("metrics given") * v0;
    let q2: JointRates<Rrrp2> = j2.weighted_inverse(&mv2, &mq).expect("metrics given") * v2;
    let jc = Jacobian::<Rrrp2, Link<Rrrp2, 2>>::from_si(j2.numbers_in(&units));
    let mvc = Metric::<Mass, TwistShape<Link<Rrrp2, 2>>>::from_si(mv2.matrix().numbers_in(&units))
        .expect("still a metric");
    let mqc = Metric::<MomentOfInertia, Joints<Rrrp2>>::from_si(mq.matrix().numbers_in(&units))
        .expect("still a metric");
    let vc = Twist::<Link<Rrrp2, 2>>::from_si_array(v2.numbers_in(&units));
    let qc = jc.weighted_inverse(&mvc, &mqc).expect("metrics given") * vc;
    println!("weighted generalized inverse J# V:");
    row("frame 0, metres", &q0.to_si_array());
    row("frame 2, metres", &q2.to_si_array());
    row("frame 2, centimetres", &qc.to_si_array());
    println!("  → one physical answer: {q0:.4}");
}
