//! The planar RRR example of eq. 6.140–6.144: the pseudo-inverse answer drifts as the
//! expressing frame moves off the plane (`p_z`); the weighted inverse stays put.
//!
//! `cargo run --release --example planar_rrr` prints the table;
//! `cargo run --release --example planar_rrr -- --svg docs/planar_rrr_drift.svg` also draws
//! it: the three pseudo-inverse joint rates against `p_z`, over the flat weighted-inverse ones.

use core::f64::consts::PI;

use kinestat::catalogue;
use kinestat::catalogue::PlanarRrr;
use kinestat::dimension::{Dimensionless, Mass};
use kinestat::frame::TwistTransform;
use kinestat::robot::Link;
use kinestat::robot::{JointPositions, Joints};
use kinestat::screw::{Twist, TwistShape};
use kinestat::units as u;
use kinestat::Metric;
use nalgebra::{Matrix3, Rotation3, SMatrix, SVector, Vector3};
use plotters::prelude::*;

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

/// The joint rates `(J† ᵗV, ᵗJ# ᵗV)` with the twist expressed in frame 2 translated by
/// `(0.3, −0.2, p_z)` m.
fn joint_rates(pz: f64) -> ([f64; 3], [f64; 3]) {
    let chain = catalogue::planar_rrr(1.0 * u::m, 1.0 * u::m).expect("finite table");
    let q = JointPositions::<PlanarRrr>::from_si_array([PI / 4.0, PI / 6.0, PI / 7.0]);
    let j2 = chain.jacobian::<2>(&q).expect("frame 2 exists");
    let v2 = Twist::<Link<PlanarRrr, 2>>::from_si_array([1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
    let mv2 = Metric::<Mass, TwistShape<Link<PlanarRrr, 2>>>::from_diagonal_si([1.0; 6])
        .expect("positive");
    let mq = Metric::<Dimensionless, Joints<PlanarRrr>>::identity();
    let g = TwistTransform::<Link<PlanarRrr, 2>, Translated>::new(
        Rotation3::identity(),
        Vector3::new(0.3, -0.2, pz),
    );
    let (jt, vt) = (g * j2, g * v2);
    let qp = pseudo_inverse_solve(jt.as_si(), vt.as_si());
    let mvt = mv2.congruence(&g.inverse()).expect("G is regular");
    let qw = jt.weighted_inverse(&mvt, &mq).expect("metrics given") * vt;
    ([qp[0], qp[1], qp[2]], qw.to_si_array())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    println!("planar RRR, a₁ = a₂ = 1 m, θ = (π/4, π/6, π/7); ²V = (1, 2, 3 m/s, 4, 5, 6 rad/s)");
    println!(
        "{:>6} | {:^30} | {:^30}",
        "p_z/m", "J† ᵗV (rad/s)", "ᵗJ# ᵗV (rad/s)"
    );
    for step in 0..=8 {
        let pz = -1.0 + 0.25 * f64::from(step);
        let (qp, qw) = joint_rates(pz);
        println!(
            "{pz:>6.2} | {:>9.4} {:>9.4} {:>9.4}  | {:>9.4} {:>9.4} {:>9.4}",
            qp[0], qp[1], qp[2], qw[0], qw[1], qw[2]
        );
    }
    println!("The pseudo-inverse answer follows eq. 6.142, q̇ = (2, −1.732, 5.732) + p_z (−10, 22.66, −12.66);");
    println!("the weighted inverse with the metric moved by congruence (eq. 6.144) is frame 2's answer everywhere.");

    let args: Vec<String> = std::env::args().collect();
    if let Some(i) = args.iter().position(|a| a == "--svg") {
        let path = args.get(i + 1).ok_or("--svg needs a file name")?;
        draw(path)?;
        println!("drawn to {path}");
    }
    Ok(())
}

/// The seed's argument in one picture: each pseudo-inverse joint rate is a line in `p_z`
/// (eq. 6.142), each weighted-inverse one is flat.
fn draw(path: &str) -> Result<(), Box<dyn std::error::Error>> {
    let samples: Vec<(f64, [f64; 3], [f64; 3])> = (0..=80)
        .map(|k| {
            let pz = -1.0 + 0.025 * f64::from(k);
            let (qp, qw) = joint_rates(pz);
            (pz, qp, qw)
        })
        .collect();
    let colours = [RED, BLUE, RGBColor(0, 150, 60)];
    let root = SVGBackend::new(path, (860, 540)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Planar RRR (eq. 6.140–6.144): joint rates vs. the frame's offset p_z",
            ("sans-serif", 20),
        )
        .margin(14)
        .x_label_area_size(44)
        .y_label_area_size(56)
        .build_cartesian_2d(-1.0..1.0, -30.0..30.0)?;
    chart
        .configure_mesh()
        .x_desc("p_z of the expressing frame (m)")
        .y_desc("joint rate (rad/s)")
        .draw()?;
    for (joint, &colour) in colours.iter().enumerate() {
        let pseudo = samples.iter().map(|(pz, qp, _)| (*pz, qp[joint]));
        chart
            .draw_series(LineSeries::new(pseudo, colour.stroke_width(2)))?
            .label(format!("J† V, joint {}", joint + 1))
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
            });
        let weighted = samples.iter().map(|(pz, _, qw)| (*pz, qw[joint]));
        let dashed = colour.mix(0.55).stroke_width(4);
        chart
            .draw_series(LineSeries::new(weighted, dashed))?
            .label(format!("J# V (metric by congruence), joint {}", joint + 1))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], dashed));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(SeriesLabelPosition::LowerRight)
        .draw()?;
    root.present()?;
    Ok(())
}
