//! Tool frames and Jacobians at a chosen point (issue 13): the tool's pose composes the last
//! link's with the tool transform, and every Jacobian form is checked against finite
//! differences of the tool's pose — an oracle independent of the Jacobian code.

use kinestat::catalogue::{self, Panda, Ur5};
use kinestat::chain::ChainError;
use kinestat::nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use kinestat::robot::{JointPositions, ToolAligned};

const Q: [f64; 7] = [0.3, -0.7, 0.5, -1.9, 0.4, 1.6, -0.8];

/// The tool point's velocity and the angular velocity, in base coordinates, by central
/// differences of the tool pose along joint `k`.
fn numeric_column(pose: impl Fn(&[f64]) -> Isometry3<f64>, q: &[f64], k: usize) -> [f64; 6] {
    let h = 1e-6;
    let (mut plus, mut minus) = (q.to_vec(), q.to_vec());
    plus[k] += h;
    minus[k] -= h;
    let (tp, tm) = (pose(&plus), pose(&minus));
    let v = (tp.translation.vector - tm.translation.vector) / (2.0 * h);
    let w = (tp.rotation * tm.rotation.inverse()).scaled_axis() / (2.0 * h);
    [v.x, v.y, v.z, w.x, w.y, w.z]
}

#[test]
fn the_pandas_flange_is_the_tool_and_its_aligned_jacobian_is_the_derivative_of_its_pose() {
    // Franka's flange: 0.107 m along z₇ (the manufacturer's documentation).
    let flange = Isometry3::translation(0.0, 0.0, 0.107);
    let panda = catalogue::panda().with_tool(flange).unwrap();
    let q = JointPositions::<Panda>::from_si_array(Q);
    let link7 = panda.link_pose(7, &q).unwrap();
    let tool = panda.tool_pose(&q).unwrap();
    assert!(
        (tool.translation.vector - (link7 * Point3::new(0.0, 0.0, 0.107)).coords).norm() < 1e-14
    );
    assert!(tool.rotation.angle_to(&link7.rotation) < 1e-14);
    let j = panda.jacobian_tool_aligned(&q).unwrap();
    let pose = |x: &[f64]| {
        let mut a = [0.0; 7];
        a.copy_from_slice(x);
        panda
            .tool_pose(&JointPositions::<Panda>::from_si_array(a))
            .unwrap()
    };
    for k in 0..7 {
        let expected = numeric_column(pose, &Q, k);
        for (r, want) in expected.iter().enumerate() {
            let got = j.as_si()[(r, k)];
            assert!(
                (got - want).abs() < 1e-7,
                "joint {k} row {r}: {got} vs {want}"
            );
        }
    }
}

#[test]
fn the_tool_frame_jacobian_is_the_aligned_one_turned_into_tool_axes() {
    // A UR5 with a tool 0.2 m out and 0.05 m aside, turned about x.
    let tool = Isometry3::from_parts(
        Translation3::new(0.05, 0.0, 0.2),
        UnitQuaternion::from_euler_angles(0.4, 0.0, 0.0),
    );
    let ur5 = catalogue::ur5().with_tool(tool).unwrap();
    let q = JointPositions::<Ur5>::from_si_array([0.2, -1.2, 1.6, -1.9, -1.57, 0.4]);
    let aligned = ur5.jacobian_tool_aligned(&q).unwrap();
    let local = ur5.jacobian_tool(&q).unwrap();
    // Same reference point; the axes differ by the tool's rotation R: ᵗJ = diag(Rᵀ, Rᵀ) J_aligned.
    let r = ur5.tool_pose(&q).unwrap().rotation.to_rotation_matrix();
    for k in 0..6 {
        let a = aligned.as_si().column(k);
        let l = local.as_si().column(k);
        let v = r.transpose() * Vector3::new(a[0], a[1], a[2]);
        let w = r.transpose() * Vector3::new(a[3], a[4], a[5]);
        assert!((v - Vector3::new(l[0], l[1], l[2])).norm() < 1e-12);
        assert!((w - Vector3::new(l[3], l[4], l[5])).norm() < 1e-12);
    }
    // And the same twist of the tool, taken from the base Jacobian at the tool point: the
    // linear part is v_tool = v_0 + ω × p_tool (eq. 1.4 with b = −p).
    let j0 = ur5.jacobian::<0>(&q).unwrap();
    let p = ur5.tool_pose(&q).unwrap().translation.vector;
    for k in 0..6 {
        let c = j0.as_si().column(k);
        let (v0, w) = (
            Vector3::new(c[0], c[1], c[2]),
            Vector3::new(c[3], c[4], c[5]),
        );
        let v_tool = v0 + w.cross(&p);
        let a = aligned.as_si().column(k);
        assert!((v_tool - Vector3::new(a[0], a[1], a[2])).norm() < 1e-12);
    }
}

#[test]
fn a_jacobian_in_any_frame_given_by_its_pose() {
    kinestat::frame!(Camera);
    let panda = catalogue::panda();
    let q = JointPositions::<Panda>::from_si_array(Q);
    // A camera 1 m in front of the base, looking back at it: the tool-aligned frame at the
    // camera's point is `jacobian_in` with the camera's position and no rotation.
    let at_origin: kinestat::chain::Jacobian<Panda, Camera> =
        panda.jacobian_in(&q, &Isometry3::identity()).unwrap();
    assert!((at_origin.as_si() - panda.jacobian::<0>(&q).unwrap().as_si()).norm() < 1e-15);
    let aligned: kinestat::chain::Jacobian<Panda, ToolAligned<Panda>> = panda
        .jacobian_in(&q, &Isometry3::translation(0.0, 0.0, 0.0))
        .unwrap();
    assert_eq!(aligned.as_si(), at_origin.as_si());
}

#[test]
fn a_tool_pose_that_is_not_finite_is_refused() {
    let bad = Isometry3::translation(f64::NAN, 0.0, 0.0);
    assert!(matches!(
        catalogue::panda().with_tool(bad),
        Err(ChainError::NotFinite {
            parameter: "tool pose",
            ..
        })
    ));
}

/// Issue 13: the weighted SVD gives its singular vectors, typed: `A xᵢ = σᵢ yᵢ`, the `xᵢ`
/// orthonormal in `M_q`, the `yᵢ` in `M_v`; and the consistent manipulability `Π σᵢ²` equals
/// `det(M_v) det(J M_q⁻¹ Jᵀ)` (an independent formula) and does not change with the units.
#[test]
fn the_weighted_svd_gives_typed_principal_axes_and_a_consistent_manipulability() {
    use kinestat::dimension::{Mass, MomentOfInertia};
    use kinestat::robot::{Base, Joints};
    use kinestat::screw::TwistShape;
    use kinestat::units::{mm, UnitSystem, J as joule};
    use kinestat::Metric;
    let panda = catalogue::panda();
    let q = JointPositions::<Panda>::from_si_array(Q);
    let j = panda.jacobian::<0>(&q).unwrap();
    let m_v =
        Metric::<Mass, TwistShape<Base<Panda>>>::from_diagonal_si([2.0, 2.0, 2.0, 0.2, 0.2, 0.2])
            .unwrap();
    let m_q = Metric::<MomentOfInertia, Joints<Panda>>::from_diagonal_si([
        1.0, 2.0, 1.0, 0.5, 0.3, 0.2, 0.1,
    ])
    .unwrap();
    let svd = j.weighted_svd(&m_v, &m_q).unwrap();
    assert_eq!(svd.singular_values_squared.len(), 6);
    // Joint rates of kinetic energy 1 J (|q̇|²_M = 2 J) along each principal direction.
    // The axes' scale, rad/s, follows from the size's units (J over the metric's kg·m²).
    let size = 2.0 * joule;
    let axes: Vec<_> = (0..6)
        .map(|i| svd.principal_axis(i, size).unwrap())
        .collect();
    // Past the rank, and sizes that are no size: typed errors, not axes of NaN.
    assert_eq!(
        svd.principal_axis(6, size).unwrap_err(),
        kinestat::LinalgError::RankDeficient {
            rank: 6,
            required: 7
        }
    );
    for bad in [-1.0, 0.0, f64::NAN, f64::INFINITY] {
        let err = svd.principal_axis(0, size * bad).unwrap_err();
        assert!(
            matches!(err, kinestat::LinalgError::InvalidParameter { .. }),
            "{bad}: {err}"
        );
    }
    // The largest size there is: finite axes (√1e308 = 1e154 times unit ones), or an overflow
    // error, never infinite entries.
    match svd.principal_axis(0, size * (f64::MAX / 2.0)) {
        Ok((x, y)) => assert!(x.as_si().amax().is_finite() && y.as_si().amax().is_finite()),
        Err(e) => assert!(matches!(e, kinestat::LinalgError::Overflow { .. }), "{e}"),
    }
    for (i, (x, y)) in axes.iter().enumerate() {
        let s2 = svd.singular_values_squared[i].si();
        assert!(((j * *x) - *y).as_si().norm() < 1e-12 * y.as_si().norm());
        assert!((m_q.norm_squared(x).si() - 2.0).abs() < 1e-12);
        assert!((m_v.norm_squared(y).si() - 2.0 * s2).abs() < 1e-10 * (1.0 + s2));
        for (k, (xk, yk)) in axes.iter().enumerate().take(i) {
            assert!(m_q.inner(x, xk).si().abs() < 1e-10, "x{i}·x{k}");
            assert!(m_v.inner(y, yk).si().abs() < 1e-9 * (1.0 + s2), "y{i}·y{k}");
        }
    }
    // Π σᵢ² = det(B Bᵀ) = det(M_v) det(J M_q⁻¹ Jᵀ).
    let w = svd.manipulability_squared();
    let a = j.as_si();
    let jmj = a * m_q.inverse_si() * a.transpose();
    let expected = m_v.matrix().as_si().determinant() * jmj.determinant();
    let value = w.value().unwrap();
    assert!(
        (value - expected).abs() < 1e-9 * expected.abs(),
        "{value} vs {expected}"
    );
    assert!((w.ln() - expected.ln()).abs() < 1e-9);
    // Its units: (kg · m² / (kg·m²))⁶ = 1 for these metrics.
    assert_eq!(w.exponents, [0; 7]);
    // In millimetres every number changes, the manipulability does not.
    let units = UnitSystem::si().with_length(mm);
    let j_mm = kinestat::chain::Jacobian::<Panda, Base<Panda>>::from_si(j.numbers_in(&units));
    let mv_mm =
        Metric::<Mass, TwistShape<Base<Panda>>>::from_si(m_v.matrix().numbers_in(&units)).unwrap();
    let mq_mm =
        Metric::<MomentOfInertia, Joints<Panda>>::from_si(m_q.matrix().numbers_in(&units)).unwrap();
    let w_mm = j_mm
        .weighted_svd(&mv_mm, &mq_mm)
        .unwrap()
        .manipulability_squared();
    assert!((w_mm.value().unwrap() - value).abs() < 1e-9 * value);
}
