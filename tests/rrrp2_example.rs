//! The RRRP-2 example of eq. 4.42–4.54: the pseudo-inverse answer depends on the frame and
//! on the length unit; the weighted generalized inverse does not.
//!
//! The typed API refuses `J†` of a twist Jacobian (its rows are not uniform), so the
//! pseudo-inverse answers are computed on raw numbers, as the seed does, with eq. 1.74.

use kinestat::catalogue;
use kinestat::catalogue::Rrrp2;
use kinestat::dimension::{AngularVelocity, Mass, MomentOfInertia};
use kinestat::frame::TwistTransform;
use kinestat::robot::{Base, Link};
use kinestat::robot::{JointPositions, JointRates, Joints};
use kinestat::screw::{Twist, TwistShape};
use kinestat::units::{cm, m, UnitSystem};
use kinestat::Metric;
use nalgebra::{Matrix4, SMatrix, SVector};

type J6x4 = SMatrix<f64, 6, 4>;

/// Eq. 1.74 on raw numbers: `(JᵀJ)⁻¹Jᵀ V`.
fn pinv_solve(j: &J6x4, v: &SVector<f64, 6>) -> SVector<f64, 4> {
    let jtj: Matrix4<f64> = j.transpose() * j;
    jtj.try_inverse().unwrap() * j.transpose() * v
}

fn close(a: &[f64], b: &[f64], tol: f64) -> bool {
    a.iter()
        .zip(b)
        .all(|(x, y)| (x - y).abs() <= tol * (1.0 + y.abs()))
}

struct Setup {
    j0: kinestat::chain::Jacobian<Rrrp2, Base<Rrrp2>>,
    j2: kinestat::chain::Jacobian<Rrrp2, Link<Rrrp2, 2>>,
    g: TwistTransform<Base<Rrrp2>, Link<Rrrp2, 2>>,
    v0: Twist<Base<Rrrp2>>,
}

/// Eq. 4.42–4.44: θ = (0.1, 0.2, 0.3) rad, d₄ = 4 m, a₁ = 0.3 m, a₂ = 1 m.
fn setup() -> Setup {
    let chain = catalogue::rrrp2(0.3 * m, 1.0 * m).unwrap();
    let q = JointPositions::<Rrrp2>::from_si_array([0.1, 0.2, 0.3, 4.0]);
    let pose2 = chain.link_pose(2, &q).unwrap();
    Setup {
        j0: chain.jacobian::<0>(&q).unwrap(),
        j2: chain.jacobian::<2>(&q).unwrap(),
        g: TwistTransform::<Base<Rrrp2>, Link<Rrrp2, 2>>::from_pose(&pose2.inverse()),
        v0: Twist::<Base<Rrrp2>>::from_si_array([2.4, 0.2, -7.0, 0.6, -6.0, 1.0]),
    }
}

#[test]
fn frame_change_of_the_desired_twist_eq_4_44() {
    let s = setup();
    let v2 = s.g * s.v0;
    // ERRATA: 0.4641 is 0.4640.
    assert!(
        close(
            &v2.to_si_array(),
            &[1.329, 0.4640, -1.240, 0.1967, 0.9805, 6.030],
            6e-4
        ),
        "{v2}"
    );
    // And ²J = ²G₀ ⁰J.
    assert!((s.g * s.j0).as_si().relative_eq(s.j2.as_si(), 1e-12, 1e-12));
}

#[test]
fn pseudo_inverse_in_frame_0_eq_4_45_and_4_46() {
    let s = setup();
    let q = pinv_solve(s.j0.as_si(), s.v0.as_si());
    assert!(
        close(q.as_slice(), &[1.000, 4.759, 1.271, 4.496], 6e-4),
        "{q}"
    );
    let v = s.j0.as_si() * q;
    // ERRATA: the unit labels of entries 3 and 4 are swapped in print.
    assert!(
        close(
            v.as_slice(),
            &[2.396, 0.2404, -7.000, 0.6020, -6.000, 1.000],
            6e-4
        ),
        "{v}"
    );
}

#[test]
fn pseudo_inverse_in_frame_2_eq_4_49_to_4_51() {
    let s = setup();
    let v2 = s.g * s.v0;
    let q = pinv_solve(s.j2.as_si(), v2.as_si());
    assert!(
        close(q.as_slice(), &[0.9805, 4.759, 1.271, 4.496], 6e-4),
        "{q}"
    );
    let v = s.j2.as_si() * q;
    assert!(
        close(
            v.as_slice(),
            &[1.329, 0.4641, -1.255, 0.1948, 0.9610, 6.030],
            6e-4
        ),
        "{v}"
    );
    let back = s.g.inverse().as_si() * v;
    assert!(
        close(
            back.as_slice(),
            &[2.396, 0.2404, -7.000, 0.6020, -6.000, 0.9805],
            6e-4
        ),
        "{back}"
    );
}

#[test]
fn pseudo_inverse_in_frame_2_with_centimetres_eq_4_52_to_4_54() {
    let s = setup();
    let units = UnitSystem::si().with_length(cm);
    let j = s.j2.numbers_in(&units);
    let v2 = (s.g * s.v0).numbers_in(&units);
    let q = pinv_solve(&j, &SVector::from(v2));
    assert!(
        close(q.as_slice(), &[0.9686, 4.759, 1.271, 449.6], 6e-4),
        "{q}"
    );
    let v = j * q;
    // ERRATA: 132.8 is 132.87 truncated and 46.48 is 46.40.
    assert!(
        close(
            v.as_slice(),
            &[132.87, 46.40, -124.0, 0.1924, 0.9493, 6.030],
            6e-4
        ),
        "{v}"
    );
    // Sec. 4.2 says the first joint rates differ by more than 10 %: they differ by 1.2 %.
    let q_m = pinv_solve(s.j2.as_si(), (s.g * s.v0).as_si());
    let differ = (q[0] - q_m[0]).abs() / q_m[0];
    assert!((differ - 0.012).abs() < 0.001, "{differ}");
}

#[test]
fn weighted_inverse_answer_is_the_same_in_both_frames_and_units() {
    let s = setup();
    // A kinetic-energy-like twist metric in frame 0 and a joint metric.
    let mv0 =
        Metric::<Mass, TwistShape<Base<Rrrp2>>>::from_diagonal_si([2.0, 2.0, 2.0, 0.1, 0.1, 0.1])
            .unwrap();
    let mq =
        Metric::<MomentOfInertia, Joints<Rrrp2>>::from_diagonal_si([0.5, 0.4, 0.2, 3.0]).unwrap();
    let q0: JointRates<Rrrp2> = s.j0.weighted_inverse(&mv0, &mq).unwrap() * s.v0;
    // Frame 2: ²V = G ⁰V, so the metric moves as M' = G⁻ᵀ M G⁻¹ (ERRATA on eq. 4.9, 6.144).
    let mv2 = mv0.congruence(&s.g.inverse()).unwrap();
    let q2: JointRates<Rrrp2> = s.j2.weighted_inverse(&mv2, &mq).unwrap() * (s.g * s.v0);
    assert!(
        close(&q0.to_si_array(), &q2.to_si_array(), 1e-10),
        "{q0} vs {q2}"
    );
    // Centimetres: every number rescaled, metrics included, answer converted back.
    let units = UnitSystem::si().with_length(cm);
    let j = kinestat::chain::Jacobian::<Rrrp2, Link<Rrrp2, 2>>::from_si(s.j2.numbers_in(&units));
    let mv = Metric::<Mass, TwistShape<Link<Rrrp2, 2>>>::from_si(mv2.matrix().numbers_in(&units))
        .unwrap();
    let mqc =
        Metric::<MomentOfInertia, Joints<Rrrp2>>::from_si(mq.matrix().numbers_in(&units)).unwrap();
    let v = Twist::<Link<Rrrp2, 2>>::from_si_array((s.g * s.v0).numbers_in(&units));
    let qc = j.weighted_inverse(&mv, &mqc).unwrap() * v;
    let back = JointRates::<Rrrp2>::from_numbers_in(&units, qc.to_si_array());
    assert!(
        close(&back.to_si_array(), &q0.to_si_array(), 1e-10),
        "{back} vs {q0}"
    );
    let _: kinestat::Quantity<AngularVelocity> = q0.get::<0>();
}
