//! The planar RRR example of eq. 6.140–6.144: the pseudo-inverse answer drifts as the
//! expressing frame moves off the plane (`p_z`); the weighted inverse stays put.
//!
//! `cargo run --release --example planar_rrr`

use core::f64::consts::PI;

use kinestat::catalogue;
use kinestat::dimension::{Dimensionless, Mass};
use kinestat::frame::{Link, TwistTransform};
use kinestat::joint::{JointPositions, Joints, Rrr};
use kinestat::screw::{Twist, TwistShape};
use kinestat::units::m;
use kinestat::Metric;
use nalgebra::{Matrix3, Rotation3, SMatrix, SVector, Vector3};

kinestat::frame!(
    /// Frame 2 translated by `p`.
    Translated
);

fn pseudo_inverse_solve(j: &SMatrix<f64, 6, 3>, v: &SVector<f64, 6>) -> SVector<f64, 3> {
    let jtj: Matrix3<f64> = j.transpose() * j;
    jtj.try_inverse()
        .expect("full column rank at this configuration")
        * j.transpose()
        * v
}

fn main() {
    let chain = catalogue::planar_rrr(1.0 * m, 1.0 * m).expect("finite table");
    let q = JointPositions::<Rrr>::from_si_array([PI / 4.0, PI / 6.0, PI / 7.0]);
    let j2 = chain.jacobian::<2>(&q).expect("frame 2 exists");
    let v2 = Twist::<Link<2>>::from_si_array([1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
    let mv2 = Metric::<Mass, TwistShape<Link<2>>>::from_diagonal_si([1.0; 6]).expect("positive");
    let mq = Metric::<Dimensionless, Joints<Rrr>>::identity();

    println!("planar RRR, a₁ = a₂ = 1 m, θ = (π/4, π/6, π/7); ²V = (1, 2, 3 m/s, 4, 5, 6 rad/s)");
    println!(
        "{:>6} | {:^30} | {:^30}",
        "p_z/m", "J† ᵗV (rad/s)", "ᵗJ# ᵗV (rad/s)"
    );
    for step in 0..=8 {
        let pz = -1.0 + 0.25 * f64::from(step);
        let g = TwistTransform::<Link<2>, Translated>::new(
            Rotation3::identity(),
            Vector3::new(0.3, -0.2, pz),
        );
        let (jt, vt) = (g * j2, g * v2);
        let qp = pseudo_inverse_solve(jt.as_si(), vt.as_si());
        let mvt = mv2.congruence(&g.inverse()).expect("G is regular");
        let qw = jt.weighted_inverse(&mvt, &mq).expect("metrics given") * vt;
        let qw = qw.to_si_array();
        println!(
            "{pz:>6.2} | {:>9.4} {:>9.4} {:>9.4}  | {:>9.4} {:>9.4} {:>9.4}",
            qp[0], qp[1], qp[2], qw[0], qw[1], qw[2]
        );
    }
    println!("The pseudo-inverse answer follows eq. 6.142, q̇ = (2, −1.732, 5.732) + p_z (−10, 22.66, −12.66);");
    println!("the weighted inverse with the metric moved by congruence (eq. 6.144) is frame 2's answer everywhere.");
}
