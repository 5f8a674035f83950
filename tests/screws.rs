//! Screws: pitch and axis (eq. 1.26–1.28), the infinite-pitch case, `Δ` and ray
//! coordinates (eq. 1.29–1.33), lines (eq. 1.21–1.22), joint screws (eq. 1.42–1.48), and the
//! kinestatic filters (eq. 6.10–6.14).

use kinestat::catalogue;
use kinestat::catalogue::{Rrrp2, Scara};
use kinestat::dimension::{Length, Mass, MomentOfInertia, Velocity};
use kinestat::robot::Base;
use kinestat::robot::{JointPositions, JointRates, Joints};
use kinestat::screw::{delta, prismatic_screw, revolute_screw, Line, Twist, TwistShape, Wrench};
use kinestat::units::{m, mm, rad, s, N};
use kinestat::{Metric, Quantity};

// A frame of the world, for the screw laws that need no arm.
kinestat::frame!(Ground);

#[test]
fn pitch_and_axis_of_a_twist_eq_1_26_to_1_28() {
    // ω = 2 rad/s about z through (1, 0, 0) m with pitch 0.1 m: v = p × ω + h ω at the origin.
    let v = Twist::<Ground>::new(
        [0.0 * m / s, -2.0 * m / s, 0.2 * m / s],
        [0.0 * rad / s, 0.0 * rad / s, 2.0 * rad / s],
    );
    let h: Quantity<Length> = v.pitch().unwrap();
    assert!((h.value_in(mm) - 100.0).abs() < 1e-9);
    let (p, d) = v.axis().unwrap();
    assert!(
        (p[0].value_in(m) - 1.0).abs() < 1e-12
            && p[1].si().abs() < 1e-12
            && p[2].si().abs() < 1e-12
    );
    assert_eq!(d, [0.0, 0.0, 1.0]);
    // Infinite pitch: a pure translation has a direction but no axis.
    let t = Twist::<Ground>::new([0.0 * m / s, 3.0 * m / s, 4.0 * m / s], [0.0 * rad / s; 3]);
    assert!(t.pitch().is_none() && t.axis().is_none());
    assert_eq!(t.direction().unwrap(), [0.0, 0.6, 0.8]);
}

#[test]
fn delta_exchanges_ray_and_axis_coordinates_eq_1_29_to_1_33() {
    let a = Twist::<Ground>::from_si_array([1.0, 2.0, 3.0, 0.1, -0.2, 0.3]);
    let b = Twist::<Ground>::from_si_array([-0.5, 0.4, 2.0, 0.7, 0.0, -1.0]);
    let ray = delta::<Ground>() * b;
    assert_eq!(ray.to_si_array(), [0.7, 0.0, -1.0, -0.5, 0.4, 2.0]);
    // V₁ ∘ V₂ = V₁ᵀ Δ V₂ is the pairing of V₁ with the ray coordinates of V₂.
    assert!((a.reciprocal(&b).si() - a.pair(&ray).si()).abs() < 1e-15);
    // Symmetric, and a screw is reciprocal to itself only when its pitch is zero.
    assert!((a.reciprocal(&b).si() - b.reciprocal(&a).si()).abs() < 1e-15);
    let pure = revolute_screw::<Ground>([0.0, 0.0, 1.0], [1.0 * m, 2.0 * m, 0.0 * m]);
    assert!(pure.reciprocal(&pure).si().abs() < 1e-15);
}

#[test]
fn lines_and_the_mutual_moment() {
    // Two intersecting lines: a force along one does no work on a rotation about the other.
    let l1 = Line::<Ground>::through([1.0 * m, 0.0 * m, 0.0 * m], [0.0, 0.0, 1.0]).unwrap();
    let l2 = Line::<Ground>::through([1.0 * m, 0.0 * m, 0.0 * m], [0.0, 1.0, 0.0]).unwrap();
    assert!(l1.axis().pair(&l2.ray()).si().abs() < 1e-15);
    // Skew lines at distance 0.5 m, perpendicular: mutual moment ±0.5 m.
    let l3 = Line::<Ground>::through([1.5 * m, 0.0 * m, 0.0 * m], [0.0, 1.0, 0.0]).unwrap();
    assert!((l1.axis().pair(&l3.ray()).si().abs() - 0.5).abs() < 1e-15);
    // d × m is the point closest to the origin (eq. 1.22).
    let p = l3.closest_point();
    assert!((p[0].si() - 1.5).abs() < 1e-15 && p[1].si().abs() < 1e-15 && p[2].si().abs() < 1e-15);
    assert!(Line::<Ground>::through([0.0 * m; 3], [0.0; 3]).is_none());
    // The direction is the given one made unit: (0, 3, 4)/5.
    let l4 = Line::<Ground>::through([0.0 * m, 0.0 * m, 2.0 * m], [0.0, 3.0, 4.0]).unwrap();
    let d = l4.direction();
    assert!(d[0].abs() < 1e-15 && (d[1] - 0.6).abs() < 1e-15 && (d[2] - 0.8).abs() < 1e-15);
    // A force along the line: f × lever arm about the origin.
    let w = kinestat::screw::force_along_line::<Ground>(
        [0.0 * N, 2.0 * N, 0.0 * N],
        [1.0 * m, 0.0 * m, 0.0 * m],
    );
    assert_eq!(w.to_si_array(), [0.0, 2.0, 0.0, 0.0, 0.0, 2.0]);
}

#[test]
fn jacobian_columns_are_the_joint_screws_eq_1_42_to_1_48() {
    let chain = catalogue::scara(0.4 * m, 0.3 * m).unwrap();
    let q = JointPositions::<Scara>::from_si_array([0.3, 0.8, -0.4, 0.1]);
    let j = chain.jacobian::<0>(&q).unwrap();
    for k in 0..3 {
        let pose = chain.link_pose(k, &q).unwrap();
        let z = pose.rotation * nalgebra::Vector3::z();
        let o = pose.translation.vector;
        let screw = revolute_screw::<Base<Scara>>(z.into(), [o.x * m, o.y * m, o.z * m]);
        for r in 0..6 {
            assert!((j.as_si()[(r, k)] - screw.as_si()[r]).abs() < 1e-12);
        }
    }
    let pose = chain.link_pose(3, &q).unwrap();
    let z = pose.rotation * nalgebra::Vector3::z();
    let screw = prismatic_screw::<Base<Scara>>(z.into());
    for r in 0..6 {
        assert!((j.as_si()[(r, 3)] - screw.as_si()[r]).abs() < 1e-12);
    }
}

#[test]
fn kinestatic_filters_and_the_metric_decompositions_eq_6_10_to_6_14() {
    let chain = catalogue::rrrp2(0.3 * m, 1.0 * m).unwrap();
    let q = JointPositions::<Rrrp2>::from_si_array([0.1, 0.2, 0.3, 4.0]);
    let j = chain.jacobian::<0>(&q).unwrap();
    let mv =
        Metric::<Mass, TwistShape<Base<Rrrp2>>>::from_diagonal_si([2.0, 2.0, 2.0, 0.1, 0.1, 0.1])
            .unwrap();
    let mq =
        Metric::<MomentOfInertia, Joints<Rrrp2>>::from_diagonal_si([0.5, 0.4, 0.2, 3.0]).unwrap();
    let f = j.kinestatic_filters(&mv, &mq).unwrap();
    // Projections: idempotent, P_v J = J, and P_w = P_vᵀ.
    let pv = f.twist.as_si();
    assert!((pv * pv - pv).norm() < 1e-12);
    assert!(((f.twist * j).as_si() - j.as_si()).norm() < 1e-12);
    assert!((f.wrench.as_si() - pv.transpose()).norm() < 1e-15);
    // 6.11: the desired twist of eq. 4.44 is (nearly, but) not a twist of freedom; its parts
    // are M_v-orthogonal.
    let v = Twist::<Base<Rrrp2>>::from_si_array([2.4, 0.2, -7.0, 0.6, -6.0, 1.0]);
    let (free, rest) = f.split_twist(&v);
    assert!(mv.inner(&free, &rest).si().abs() < 1e-10);
    assert!(rest.as_si().norm() > 1e-3);
    // The twist of freedom is reached exactly by J# V.
    let rates: JointRates<Rrrp2> = j.weighted_inverse(&mv, &mq).unwrap() * v;
    assert!(((j * rates).as_si() - free.as_si()).norm() < 1e-10);
    // 6.13: the part of a wrench outside Range P_w needs no joint forces (a wrench of constraint).
    let w = Wrench::<Base<Rrrp2>>::from_si_array([1.0, -2.0, 0.5, 0.3, 0.2, -0.1]);
    let (_, constraint) = f.split_wrench(&w);
    assert!((j.transpose() * constraint).as_si().norm() < 1e-12);
    // 6.12, 6.14 for joint rates and forces.
    let (moving, null) = f.split_joint(&rates);
    assert!(mq.inner(&moving, &null).si().abs() < 1e-12);
    let tau = j.transpose() * w;
    let (active, rest) = f.split_force(&tau);
    assert!(((active + rest).as_si() - tau.as_si()).norm() < 1e-12);
    let _: Quantity<Velocity> = free.get::<0>();
}

/// A screw's linear part is its first three components with the screw's scale; a pure
/// translation (infinite pitch, `ω = 0`) has the direction of `v`.
#[test]
fn linear_part_and_the_direction_of_a_pure_translation() {
    let v = Twist::<Ground>::from_si_array([0.0, 3.0, 4.0, 0.0, 0.0, 0.0]);
    let linear = v.linear().map(|x| x.value_in(m / s));
    assert_eq!(linear, [0.0, 3.0, 4.0]);
    let d = v.direction().unwrap();
    assert!((d[0]).abs() < 1e-15 && (d[1] - 0.6).abs() < 1e-15 && (d[2] - 0.8).abs() < 1e-15);
    let spin = Twist::<Ground>::from_si_array([1.0, 0.0, 0.0, 0.0, 0.0, -2.0]);
    assert_eq!(spin.direction().unwrap(), [0.0, 0.0, -1.0]);
    assert_eq!(Twist::<Ground>::zeros().direction(), None);
}

/// A twist has six components and no seventh: `[v; ω]` in m/s and rad/s, and `None` past the
/// end (for the vector and for a matrix's entries alike).
#[test]
fn component_dimensions_stop_at_the_end_of_the_space() {
    assert_eq!(
        Twist::<Ground>::component_exponents(0),
        Some([1, 0, -1, 0, 0, 0, 0])
    );
    assert_eq!(
        Twist::<Ground>::component_exponents(5),
        Some([0, 0, -1, 0, 0, 0, 0])
    );
    assert_eq!(Twist::<Ground>::component_exponents(6), None);
    type J = kinestat::chain::Jacobian<Scara, Base<Scara>>;
    assert_eq!(J::entry_exponents(0, 0), Some([1, 0, 0, 0, 0, 0, 0]));
    assert_eq!(J::entry_exponents(6, 0), None);
    assert_eq!(J::entry_exponents(0, 4), None);
}
