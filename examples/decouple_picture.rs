//! Where an arm's frames decouple (Definition 2): the decouple set, computed from the base
//! Jacobian by [`decouple_set`], drawn over the arm's link frames in a 3-D projection — a
//! plane for the RRRP-2, a line for the GE P50, a point for the spherical RRR.
//!
//! `cargo run --release --example decouple_picture -- docs/decouple_sets.svg`

use kinestat::analysis::{decouple_set, DecoupleSet};
use kinestat::catalogue;
use kinestat::chain::SerialChain;
use kinestat::robot::JointPositions;
use kinestat::robot::Robot;
use kinestat::units as u;
use nalgebra::Vector3;
use plotters::coord::Shift;
use plotters::prelude::*;

type Panel<'a> = DrawingArea<SVGBackend<'a>, Shift>;
/// A link frame's origin and z axis.
type FrameAxis = (Vector3<f64>, Vector3<f64>);
type Fallible<T> = Result<T, Box<dyn std::error::Error>>;

/// The link frames' origins and z axes (the joint axes) in the base frame, and the decouple
/// set in the base frame, at `q`.
fn arm<J: Robot>(
    chain: &SerialChain<J>,
    q: &JointPositions<J>,
) -> Fallible<(Vec<FrameAxis>, DecoupleSet)> {
    let frames = (0..=chain.joints())
        .map(|i| {
            let pose = chain.link_pose(i, q)?;
            Ok((pose.translation.vector, pose.rotation * Vector3::z()))
        })
        .collect::<Result<Vec<_>, kinestat::chain::ChainError>>()?;
    Ok((frames, decouple_set(&chain.jacobian::<0>(q)?)?))
}

/// Plotters' 3-D y axis is the vertical one; the robot's is z.
fn plot(p: Vector3<f64>) -> (f64, f64, f64) {
    (p.x, p.z, p.y)
}

fn draw_panel(
    area: &Panel<'_>,
    title: &str,
    frames: &[FrameAxis],
    set: DecoupleSet,
) -> Fallible<()> {
    let r = 1.3;
    let mut chart = ChartBuilder::on(area)
        .caption(
            format!("{title}: a {} (base frame, m, z up)", set.class()),
            ("sans-serif", 18),
        )
        .margin(6)
        .build_cartesian_3d(-r..r, -r..r, -r..r)?;
    chart.with_projection(|mut p| {
        p.yaw = 0.6;
        p.pitch = 0.35;
        p.scale = 0.8;
        p.into_matrix()
    });
    chart.configure_axes().max_light_lines(2).draw()?;
    // The base frame's axes, named (the panel's own axis ticks are in metres).
    for (end, name) in [
        (Vector3::new(r, 0.0, 0.0), "x₀"),
        (Vector3::new(0.0, r, 0.0), "y₀"),
        (Vector3::new(0.0, 0.0, r), "z₀"),
    ] {
        chart.draw_series(LineSeries::new(
            [plot(Vector3::zeros()), plot(end)],
            RGBColor(120, 120, 120).stroke_width(1),
        ))?;
        chart.draw_series(std::iter::once(Text::new(
            name,
            plot(end * 1.05),
            ("sans-serif", 16).into_font().color(&BLACK),
        )))?;
    }

    let set_colour = RGBColor(230, 120, 0);
    match set {
        DecoupleSet::Plane { point, normal } => {
            let n = Vector3::from(normal);
            let helper = if n.z.abs() < 0.9 {
                Vector3::z()
            } else {
                Vector3::x()
            };
            let (u, v) = (
                n.cross(&helper).normalize(),
                n.cross(&n.cross(&helper)).normalize(),
            );
            let c = Vector3::from(point);
            let corners = [(1.0, 1.0), (1.0, -1.0), (-1.0, -1.0), (-1.0, 1.0)]
                .iter()
                .map(|&(a, b): &(f64, f64)| plot(c + 0.9 * (a * u + b * v)))
                .collect::<Vec<_>>();
            chart
                .draw_series(std::iter::once(Polygon::new(corners, set_colour.mix(0.35))))?
                .label("decouple set")
                .legend(move |(x, y)| {
                    Rectangle::new([(x, y - 5), (x + 16, y + 5)], set_colour.mix(0.35).filled())
                });
        }
        DecoupleSet::Line { point, direction } => {
            let (c, d) = (Vector3::from(point), Vector3::from(direction));
            chart
                .draw_series(LineSeries::new(
                    [plot(c - 1.1 * d), plot(c + 1.1 * d)],
                    set_colour.stroke_width(4),
                ))?
                .label("decouple set")
                .legend(move |(x, y)| {
                    PathElement::new([(x, y), (x + 16, y)], set_colour.stroke_width(4))
                });
        }
        DecoupleSet::Point(p) => {
            chart
                .draw_series(std::iter::once(Circle::new(
                    plot(Vector3::from(p)),
                    8,
                    set_colour.filled(),
                )))?
                .label("decouple set")
                .legend(move |(x, y)| Circle::new((x + 8, y), 6, set_colour.filled()));
        }
        DecoupleSet::Everywhere | DecoupleSet::Nowhere => {}
    }

    // The links as a polyline through the frame origins, and each joint axis.
    chart
        .draw_series(LineSeries::new(
            frames.iter().map(|(o, _)| plot(*o)),
            BLACK.stroke_width(3),
        ))?
        .label("links; dots: link frame origins")
        .legend(|(x, y)| PathElement::new([(x, y), (x + 16, y)], BLACK.stroke_width(3)));
    for (k, (o, z)) in frames.iter().enumerate() {
        let axis = chart.draw_series(LineSeries::new(
            [plot(o - 0.25 * z), plot(o + 0.25 * z)],
            BLUE.stroke_width(2),
        ))?;
        if k == 0 {
            axis.label("joint axes (z of each link frame)")
                .legend(|(x, y)| PathElement::new([(x, y), (x + 16, y)], BLUE.stroke_width(2)));
        }
        chart.draw_series(std::iter::once(Circle::new(plot(*o), 3, BLACK.filled())))?;
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .label_font(("sans-serif", 13))
        .draw()?;
    Ok(())
}

fn main() -> Fallible<()> {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "docs/decouple_sets.svg".into());
    // The report's link lengths and configuration (`report/src/main.rs`).
    let (a1, a2) = (0.7 * u::m, 0.45 * u::m);

    let rrrp2 = catalogue::rrrp2(a1, a2)?;
    let (rrrp2_frames, rrrp2_set) = arm(
        &rrrp2,
        &JointPositions::from_si_array([0.37, -0.81, 1.23, 0.52]),
    )?;
    let p50 = catalogue::ge_p50(a1, a2)?;
    let (p50_frames, p50_set) = arm(
        &p50,
        &JointPositions::from_si_array([0.37, -0.81, 1.23, 0.52, -0.44]),
    )?;
    let spherical = catalogue::spherical_rrr()?;
    let (spherical_frames, spherical_set) = arm(
        &spherical,
        &JointPositions::from_si_array([0.37, -0.81, 1.23]),
    )?;
    for (name, set) in [
        ("RRRP-2", rrrp2_set),
        ("P50", p50_set),
        ("spherical RRR", spherical_set),
    ] {
        println!("{name}: decouple set {set}");
    }

    let root = SVGBackend::new(&path, (1200, 440)).into_drawing_area();
    root.fill(&WHITE)?;
    let panels = root.split_evenly((1, 3));
    draw_panel(&panels[0], "RRRP-2", &rrrp2_frames, rrrp2_set)?;
    draw_panel(&panels[1], "GE P50", &p50_frames, p50_set)?;
    draw_panel(
        &panels[2],
        "Spherical RRR",
        &spherical_frames,
        spherical_set,
    )?;
    root.present()?;
    println!("drawn to {path} (black: links through the frame origins; blue: joint axes; orange: the decouple set)");
    Ok(())
}
