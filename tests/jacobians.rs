//! The seed's printed Jacobians (appendix A), evaluated at sampled joint values and link
//! parameters and compared with the chain's numeric Jacobians. Where the OCR dropped a row
//! of zeros (ERRATA.md: A.8, A.20, A.25, …) the comparison restores it.

use core::f64::consts::FRAC_PI_2;

use kinestat::catalogue;
use kinestat::catalogue::{Panda, PlanarRrr, Puma560, SphericalRrr};
use kinestat::chain::{ChainError, Convention, DhRow, SerialChain};
use kinestat::robot::JointPositions;
use kinestat::robot::Robot;
use kinestat::typelevel::MatrixStorage;
use kinestat::units::{m, rad};
use kinestat::Quantity;
use nalgebra::DMatrix;

/// The Jacobian in frame `I` as a dynamic matrix of SI numbers.
fn jac<J: Robot, const I: usize>(chain: &SerialChain<J>, q: &[f64]) -> DMatrix<f64>
where
    J::Joints: kinestat::joint::HasLinkFrame<I>,
{
    let q = JointPositions::<J>::from_si(kinestat::typelevel::VectorStorage::from_slice(q));
    let j = chain.jacobian::<I>(&q).unwrap();
    DMatrix::from_column_slice(6, kinestat::robot::joint_count::<J>(), j.as_si().as_slice())
}

/// Compares with a printed matrix given row by row; a printed matrix of 5 rows is compared
/// after removing one row of zeros from the computed one (OCR dropped it).
fn assert_printed(computed: &DMatrix<f64>, printed: &[&[f64]], what: &str) {
    let n = computed.ncols();
    let close = |rows: &[usize]| {
        rows.iter().zip(printed).all(|(&r, p)| {
            (0..n).all(|c| (computed[(r, c)] - p[c]).abs() < 1e-12 * (1.0 + p[c].abs()))
        })
    };
    let ok = if printed.len() == 6 {
        close(&[0, 1, 2, 3, 4, 5])
    } else {
        (0..6).any(|dropped| {
            computed.row(dropped).iter().all(|v| v.abs() < 1e-12)
                && close(&(0..6).filter(|&r| r != dropped).collect::<Vec<_>>())
        })
    };
    assert!(ok, "{what}: computed {computed} printed {printed:?}");
}

const Q: [f64; 5] = [0.37, -0.81, 1.23, 0.52, -0.44];

#[test]
fn planar_rrr_frame2_eq_a8() {
    let (a1, a2) = (0.7, 0.45);
    let chain = catalogue::planar_rrr(a1 * m, a2 * m).unwrap();
    let (s2, c2) = Q[1].sin_cos();
    let j = jac::<_, 2>(&chain, &Q[..3]);
    assert_printed(
        &j,
        &[
            &[a1 * s2, 0.0, 0.0],
            &[a2 + a1 * c2, a2, 0.0],
            &[0.0; 3],
            &[0.0; 3],
            &[1.0, 1.0, 1.0],
        ],
        "A.8 ²J",
    );
}

#[test]
fn scara_frame2_eq_a22() {
    let (a1, a2) = (0.4, 0.3);
    let chain = catalogue::scara(a1 * m, a2 * m).unwrap();
    let (s2, c2) = Q[1].sin_cos();
    let j = jac::<_, 2>(&chain, &Q[..4]);
    assert_printed(
        &j,
        &[
            &[a1 * s2, 0.0, 0.0, 0.0],
            &[a2 + a1 * c2, a2, 0.0, 0.0],
            &[0.0, 0.0, 0.0, 1.0],
            &[0.0; 4],
            &[0.0; 4],
            &[1.0, 1.0, 1.0, 0.0],
        ],
        "A.22 ²J",
    );
}

#[test]
fn rrrp2_frames_0_and_2_eq_a25() {
    let (a1, a2) = (0.3, 1.0);
    let chain = catalogue::rrrp2(a1 * m, a2 * m).unwrap();
    let q: [f64; 4] = [0.1, 0.2, 0.3, 4.0]; // eq. 4.42
    let (s1, c1) = q[0].sin_cos();
    let (s2, c2) = q[1].sin_cos();
    let (s3, c3) = q[2].sin_cos();
    let (s23, c23) = (q[1] + q[2]).sin_cos();
    assert_printed(
        &jac::<_, 0>(&chain, &q),
        &[
            &[0.0, 0.0, a2 * c1 * s2, c1 * s23],
            &[0.0, 0.0, a2 * s1 * s2, s1 * s23],
            &[0.0, -a1, -a1 - a2 * c2, -c23],
            &[0.0, s1, s1, 0.0],
            &[0.0, -c1, -c1, 0.0],
            &[1.0, 0.0, 0.0, 0.0],
        ],
        "A.25 ⁰J",
    );
    // The OCR of A.25 lost the fifth row of ²J, and it is not a row of zeros: eq. 4.41
    // (²V = ²J q̇) shows it is `[c₂, 0, 0, 0]`.
    assert_printed(
        &jac::<_, 2>(&chain, &q),
        &[
            &[0.0, 0.0, 0.0, s3],
            &[0.0, a2, 0.0, -c3],
            &[-a1 - a2 * c2, 0.0, 0.0, 0.0],
            &[s2, 0.0, 0.0, 0.0],
            &[c2, 0.0, 0.0, 0.0],
            &[0.0, 1.0, 1.0, 0.0],
        ],
        "A.25 ²J (row 5 from eq. 4.41)",
    );
}

#[test]
fn spherical_rrr_frame2_eq_a10() {
    let chain = catalogue::spherical_rrr().unwrap();
    let (s2, c2) = Q[1].sin_cos();
    assert_printed(
        &jac::<_, 2>(&chain, &Q[..3]),
        &[
            &[0.0; 3],
            &[0.0; 3],
            &[0.0; 3],
            &[s2, 0.0, 0.0],
            &[0.0, 1.0, 0.0],
            &[-c2, 0.0, 1.0],
        ],
        "A.10 ²J",
    );
}

#[test]
fn nonplanar_rrr_frames_1_and_2_eq_a12() {
    let (a1, a2, d2) = (0.5, 0.35, 0.2);
    let chain = catalogue::nonplanar_rrr(a1 * m, a2 * m, d2 * m).unwrap();
    let (s2, c2) = Q[1].sin_cos();
    assert_printed(
        &jac::<_, 1>(&chain, &Q[..3]),
        &[
            &[0.0, 0.0, c2 * d2],
            &[0.0, 0.0, d2 * s2],
            &[-a1, 0.0, -a2],
            &[0.0, 0.0, s2],
            &[1.0, 0.0, -c2],
            &[0.0, 1.0, 0.0],
        ],
        "A.12 ¹J",
    );
    assert_printed(
        &jac::<_, 2>(&chain, &Q[..3]),
        &[
            &[d2 * c2, 0.0, 0.0],
            &[-a1 - a2 * c2, 0.0, 0.0],
            &[d2 * s2, -a2, 0.0],
            &[s2, 0.0, 0.0],
            &[0.0, 1.0, 0.0],
            &[-c2, 0.0, 1.0],
        ],
        "A.12 ²J",
    );
}

#[test]
fn sar_frames_2_and_3_eq_a18() {
    let chain = catalogue::sar().unwrap();
    let q = [0.6, Q[1], 0.45];
    let d3 = q[2];
    assert_printed(
        &jac::<_, 2>(&chain, &q),
        &[
            &[0.0; 3],
            &[1.0, 0.0, 0.0],
            &[0.0, 0.0, 1.0],
            &[0.0; 3],
            &[0.0, 1.0, 0.0],
            &[0.0; 3],
        ],
        "A.18 ²J",
    );
    assert_printed(
        &jac::<_, 3>(&chain, &q),
        &[
            &[0.0, d3, 0.0],
            &[1.0, 0.0, 0.0],
            &[0.0, 0.0, 1.0],
            &[0.0; 3],
            &[0.0, 1.0, 0.0],
            &[0.0; 3],
        ],
        "A.18 ³J",
    );
}

#[test]
fn rpr_frame2_eq_a20() {
    let chain = catalogue::rpr().unwrap();
    let q = [Q[0], 0.8, Q[2]];
    let d2 = q[1];
    assert_printed(
        &jac::<_, 2>(&chain, &q),
        &[
            &[0.0; 3],
            &[0.0, 1.0, 0.0],
            &[d2, 0.0, 0.0],
            &[1.0, 0.0, 0.0],
            &[0.0, 0.0, 1.0],
        ],
        "A.20 ²J",
    );
}

#[test]
fn rrrp3_frames_1_and_2_eq_a28() {
    let (a2, a3) = (0.6, 0.25);
    let chain = catalogue::rrrp3(a2 * m, a3 * m).unwrap();
    let q = [Q[0], Q[1], Q[2], 0.9];
    let (s2, c2) = q[1].sin_cos();
    let (s3, c3) = q[2].sin_cos();
    assert_printed(
        &jac::<_, 1>(&chain, &q),
        &[
            &[0.0, 0.0, 0.0, c2 * s3],
            &[0.0, 0.0, 0.0, s2 * s3],
            &[0.0, 0.0, -a2, -c3],
            &[0.0, 0.0, s2, 0.0],
            &[1.0, 0.0, -c2, 0.0],
            &[0.0, 1.0, 0.0, 0.0],
        ],
        "A.28 ¹J",
    );
    assert_printed(
        &jac::<_, 2>(&chain, &q),
        &[
            &[0.0, 0.0, 0.0, s3],
            &[-a2 * c2, 0.0, 0.0, -c3],
            &[0.0, -a2, 0.0, 0.0],
            &[s2, 0.0, 0.0, 0.0],
            &[0.0, 1.0, 0.0, 0.0],
            &[-c2, 0.0, 1.0, 0.0],
        ],
        "A.28 ²J",
    );
}

#[test]
fn ge_p50_frames_2_and_3_eq_3_20_a31_a32() {
    let (a2, a3) = (0.5, 0.4);
    let chain = catalogue::ge_p50(a2 * m, a3 * m).unwrap();
    let q = Q;
    let (s2, c2) = q[1].sin_cos();
    let (s3, c3) = q[2].sin_cos();
    let (s4, c4) = q[3].sin_cos();
    let (s23, c23) = (q[1] + q[2]).sin_cos();
    let (s34, c34) = (q[2] + q[3]).sin_cos();
    assert_printed(
        &jac::<_, 2>(&chain, &q),
        &[
            &[0.0, 0.0, 0.0, a3 * s3, 0.0],
            &[0.0, a2, 0.0, -a3 * c3, 0.0],
            &[-a2 * c2, 0.0, 0.0, 0.0, -a3 * c4],
            &[s2, 0.0, 0.0, 0.0, s34],
            &[c2, 0.0, 0.0, 0.0, -c34],
            &[0.0, 1.0, 1.0, 1.0, 0.0],
        ],
        "3.20/A.31 ²J",
    );
    assert_printed(
        &jac::<_, 3>(&chain, &q),
        &[
            &[0.0, a2 * s3, 0.0, 0.0, 0.0],
            &[0.0, a3 + a2 * c3, a3, 0.0, 0.0],
            &[-a2 * c2 - a3 * c23, 0.0, 0.0, 0.0, 0.0],
            &[s23, 0.0, 0.0, 0.0, s4],
            &[c23, 0.0, 0.0, 0.0, -c4],
            &[0.0, 1.0, 1.0, 1.0, 0.0],
        ],
        "A.32 ³J",
    );
}

#[test]
fn pr_virtual_and_rr_eq_a1_a3() {
    let chain = catalogue::pr_virtual(0.3 * m).unwrap();
    assert_printed(
        &jac::<_, 2>(&chain, &[0.7, Q[1]]),
        &[
            &[0.0, 0.0],
            &[0.0, 0.0],
            &[1.0, 0.0],
            &[0.0, 0.0],
            &[0.0, 0.0],
            &[0.0, 1.0],
        ],
        "A.1 ²J",
    );
    let alpha1 = 0.9;
    let chain = catalogue::rr(alpha1 * rad).unwrap();
    let (s2, c2) = Q[1].sin_cos();
    let (sg, kp) = alpha1.sin_cos();
    assert_printed(
        &jac::<_, 2>(&chain, &Q[..2]),
        &[
            &[0.0, 0.0],
            &[0.0, 0.0],
            &[0.0, 0.0],
            &[sg * s2, 0.0],
            &[c2 * sg, 0.0],
            &[kp, 1.0],
        ],
        "A.3 ²J",
    );
}

#[test]
fn general_rrr_frame2_eq_a6() {
    let (d, a, al) = ([0.1, 0.25, 0.05], [0.3, 0.45, 0.2], [0.6, 1.1, -0.4]);
    let chain = catalogue::general_rrr(catalogue::GeneralRrrParameters {
        d: d.map(|v| v * m),
        a: a.map(|v| v * m),
        alpha: al.map(|v| v * rad),
    })
    .unwrap();
    let (s2, c2) = Q[1].sin_cos();
    let (s1a, k1) = al[0].sin_cos();
    let (s2a, k2) = al[1].sin_cos();
    let (a1, a2, d2) = (a[0], a[1], d[1]);
    assert_printed(
        &jac::<_, 2>(&chain, &Q[..3]),
        &[
            &[d2 * c2 * s1a + a1 * k1 * s2, 0.0, 0.0],
            &[
                a2 * k1 * k2 + a1 * k1 * k2 * c2
                    - a1 * s1a * s2a
                    - a2 * c2 * s1a * s2a
                    - d2 * k2 * s1a * s2,
                a2 * k2,
                0.0,
            ],
            &[
                -a1 * k2 * s1a - a2 * k2 * c2 * s1a - a2 * k1 * s2a - a1 * k1 * c2 * s2a
                    + d2 * s1a * s2a * s2,
                -a2 * s2a,
                0.0,
            ],
            &[s1a * s2, 0.0, 0.0],
            &[k2 * c2 * s1a + k1 * s2a, s2a, 0.0],
            &[k1 * k2 - c2 * s1a * s2a, k2, 1.0],
        ],
        "A.6 ²J",
    );
}

/// For the real arms there is no printed Jacobian: the base-frame Jacobian must be the
/// derivative of forward kinematics (central differences).
fn check_against_finite_differences<J: Robot>(chain: &SerialChain<J>, q: &[f64]) {
    let n = q.len();
    let j0 = jac::<_, 0>(chain, q);
    let h = 1e-6;
    let pose = |q: &[f64]| {
        let v = JointPositions::<J>::from_si(kinestat::typelevel::VectorStorage::from_slice(q));
        chain.forward_kinematics(&v)
    };
    let tool = pose(q).translation.vector;
    for k in 0..n {
        let (mut qp, mut qm) = (q.to_vec(), q.to_vec());
        qp[k] += h;
        qm[k] -= h;
        let (tp, tm) = (pose(&qp), pose(&qm));
        let dp = (tp.translation.vector - tm.translation.vector) / (2.0 * h);
        let dr = (tp.rotation * tm.rotation.inverse()).scaled_axis() / (2.0 * h);
        // ⁰J column k references the base origin: v_origin = v_tool − ω × p_tool.
        let v0 = dp - dr.cross(&tool);
        for r in 0..3 {
            assert!(
                (j0[(r, k)] - v0[r]).abs() < 1e-6,
                "v, joint {k}: {} vs {}",
                j0[(r, k)],
                v0[r]
            );
            assert!((j0[(r + 3, k)] - dr[r]).abs() < 1e-6, "ω, joint {k}");
        }
    }
}

#[test]
fn real_arms_jacobians_are_derivatives_of_forward_kinematics() {
    let q7 = [0.3, -0.7, 0.5, -1.9, 0.4, 1.6, -0.8];
    check_against_finite_differences(&catalogue::puma560(), &q7[..6]);
    check_against_finite_differences(&catalogue::ur5(), &q7[..6]);
    check_against_finite_differences(&catalogue::panda(), &q7);
    check_against_finite_differences(
        &catalogue::rrrp2(0.3 * m, 1.0 * m).unwrap(),
        &[0.1, 0.2, 0.3, 4.0],
    );
}

#[test]
fn panda_home_pose_matches_the_manufacturer_geometry() {
    // At q = 0 the flange-less frame 7 of the Panda sits at x = 0.088 m, z = 0.333 + 0.316 + 0.384 m.
    let q = JointPositions::<Panda>::zeros();
    let t = catalogue::panda().forward_kinematics(&q).translation.vector;
    assert!(
        (t.x - 0.088).abs() < 1e-12 && t.y.abs() < 1e-12 && (t.z - 1.033).abs() < 1e-12,
        "{t}"
    );
}

#[test]
fn mismatched_tables_are_typed_errors() {
    let rows = [
        DhRow::revolute(0.0 * m, 0.0 * m, 0.0 * rad, 0.0 * rad),
        DhRow::prismatic(0.0 * m, 0.0 * m, 0.0 * rad, FRAC_PI_2 * rad),
        DhRow::revolute(0.0 * m, 0.0 * m, 0.0 * rad, 0.0 * rad),
    ];
    let err = SerialChain::<PlanarRrr>::new(Convention::Standard, rows).unwrap_err();
    assert_eq!(
        err,
        ChainError::JointMismatch {
            joint: 1,
            declared: kinestat::joint::JointKind::Revolute,
            found: kinestat::joint::JointKind::Prismatic
        }
    );
    let bad = [DhRow::revolute(Quantity::from_si(f64::NAN), 0.0 * m, 0.0 * rad, 0.0 * rad); 3];
    assert!(matches!(
        SerialChain::<PlanarRrr>::new(Convention::Standard, bad),
        Err(ChainError::NotFinite {
            joint: 0,
            parameter: "d",
            ..
        })
    ));
    let chain = catalogue::planar_rrr(1.0 * m, 1.0 * m).unwrap();
    let q = JointPositions::<PlanarRrr>::zeros();
    // Frame 4 of a three-joint arm: `jacobian::<4>` does not compile
    // (`ui-tests/jacobian_frame_beyond_the_arm.rs`); chosen at run time, it is an error.
    assert_eq!(
        chain.link_jacobian(4, &q).unwrap_err(),
        ChainError::FrameOutOfRange { frame: 4, links: 3 }
    );
    let (typed, any) = (
        chain.jacobian::<3>(&q).unwrap(),
        chain.link_jacobian(3, &q).unwrap(),
    );
    assert_eq!(typed.as_si(), any.as_si());
}

/// `det(ⁱJ ⁱJᵀ)` for every link frame `i` of a 7-joint arm.
fn det_jjt_all_frames<J: Robot>(chain: &SerialChain<J>, q: &[f64]) -> Vec<f64> {
    let q = JointPositions::<J>::from_si(kinestat::typelevel::VectorStorage::from_slice(q));
    (0..=7)
        .map(|i| {
            let j = chain.link_jacobian(i, &q).unwrap();
            let j = DMatrix::from_column_slice(6, 7, j.as_si().as_slice());
            (&j * j.transpose()).determinant()
        })
        .collect()
}

#[test]
fn puma_260_plus_1_det_jjt_eq_a45_with_the_errata_wrist_factor() {
    let (a2, d3, d4) = (0.4, 0.12, 0.35);
    let chain = catalogue::puma260_plus_1(a2 * m, d3 * m, d4 * m).unwrap();
    let q: [f64; 7] = [0.4, 0.9, -0.6, 1.1, 0.7, -0.3, 0.5];
    let c2 = q[1].cos();
    let (_, c3) = q[2].sin_cos();
    let (s5, c5) = q[4].sin_cos();
    let (s6, c6) = q[5].sin_cos();
    let s23 = (q[1] + q[2]).sin();
    let wrist = (1.0 + 2.0 * s5 * s5 + 2.0 * s6 * s6 - c5 * c5 * c6 * c6 - s5 * s5 * s6 * s6
        + s5 * s5 * c6 * c6
        + c5 * c5 * s6 * s6)
        / 2.0;
    let expected = a2 * a2 * c3 * c3 * d4 * d4 * (a2 * c2 + d4 * s23).powi(2) * wrist;
    let dets = det_jjt_all_frames(&chain, &q);
    let matching: Vec<usize> = (0..8)
        .filter(|&i| (dets[i] - expected).abs() < 1e-9 * expected.abs())
        .collect();
    assert!(
        !matching.is_empty(),
        "A.45 = {expected}, frames give {dets:?}"
    );
}

#[test]
fn p3r4_det_jjt_eq_a47() {
    let chain = catalogue::p3r4_spherical_wrist().unwrap();
    let q: [f64; 7] = [0.3, -0.2, 0.5, 1.1, 0.7, -0.3, 0.5];
    let (s5, c5) = q[4].sin_cos();
    let (s6, c6) = q[5].sin_cos();
    let expected = (1.0 + 2.0 * s5 * s5 + 2.0 * s6 * s6 - c5 * c5 * c6 * c6 - s5 * s5 * s6 * s6
        + s5 * s5 * c6 * c6
        + c5 * c5 * s6 * s6)
        / 2.0;
    let dets = det_jjt_all_frames(&chain, &q);
    let matching: Vec<usize> = (0..8)
        .filter(|&i| (dets[i] - expected).abs() < 1e-9 * expected.abs())
        .collect();
    assert!(
        !matching.is_empty(),
        "A.47 = {expected}, frames give {dets:?}"
    );
}

#[test]
fn seven_joint_catalogue_arms_are_derivatives_of_their_kinematics() {
    let q = [0.3, -0.7, 0.5, -1.9, 0.4, 1.6, -0.8];
    check_against_finite_differences(
        &catalogue::anthropomorphic_7r(0.4 * m, 0.3 * m).unwrap(),
        &q,
    );
    let cesar = catalogue::CesarParameters::default();
    check_against_finite_differences(&catalogue::cesar(cesar).unwrap(), &q);
    check_against_finite_differences(
        &catalogue::k1207([0.1 * m; 6], 0.3 * m, 0.3 * m).unwrap(),
        &q,
    );
    check_against_finite_differences(&catalogue::gp66_plus_1(0.4 * m, 0.2 * m).unwrap(), &q);
}

/// Eq. 4.21: a frame `t` translated from frame `i` by `p` (the position of `oᵢ` seen from
/// `t`) has `ᵗJ = [[I, [p×]], [0, I]] ⁱJ`; the printed `ᵗJ` of A.8 (planar RRR) and A.10
/// (spherical RRR) follow.
#[test]
fn translated_frame_jacobians_eq_a8_a10() {
    use kinestat::frame::TwistTransform;
    use kinestat::robot::Link;
    kinestat::frame!(T);
    let (px, py, pz) = (0.3, -0.45, 0.2);
    let g = TwistTransform::<Link<PlanarRrr, 2>, T>::new(
        nalgebra::Rotation3::identity(),
        nalgebra::Vector3::new(px, py, pz),
    );
    let (a1, a2) = (0.7, 0.45);
    let chain = catalogue::planar_rrr(a1 * m, a2 * m).unwrap();
    let q = JointPositions::<PlanarRrr>::from_si_array([Q[0], Q[1], Q[2]]);
    let jt = g * chain.jacobian::<2>(&q).unwrap();
    let jt = DMatrix::from_column_slice(6, 3, jt.as_si().as_slice());
    let (s2, c2) = Q[1].sin_cos();
    // A.8 as printed has only v_x, v_y, ω_z non-zero for p_z = 0; with p_z the ω row adds
    // p × ω terms: v_x gains p_y·1, v_y gains −p_x·1, and v_z is zero.
    assert_printed(
        &jt,
        &[
            &[py + a1 * s2, py, py],
            &[a2 - px + a1 * c2, a2 - px, -px],
            &[0.0; 3],
            &[0.0; 3],
            &[0.0; 3],
            &[1.0, 1.0, 1.0],
        ],
        "A.8 ᵗJ",
    );
    // The same translation from the spherical RRR's frame 2.
    let g = TwistTransform::<Link<SphericalRrr, 2>, T>::new(
        nalgebra::Rotation3::identity(),
        nalgebra::Vector3::new(px, py, pz),
    );
    let chain = catalogue::spherical_rrr().unwrap();
    let q = JointPositions::<SphericalRrr>::from_si_array([Q[0], Q[1], Q[2]]);
    let jt = g * chain.jacobian::<2>(&q).unwrap();
    let jt = DMatrix::from_column_slice(6, 3, jt.as_si().as_slice());
    assert_printed(
        &jt,
        &[
            &[-py * c2, -pz, py],
            &[px * c2 + pz * s2, 0.0, -px],
            &[-py * s2, px, 0.0],
            &[s2, 0.0, 0.0],
            &[0.0, 1.0, 0.0],
            &[-c2, 0.0, 1.0],
        ],
        "A.10 ᵗJ",
    );
}

/// A.13, the non-planar RRR in frame 3, with the errata's entry (3, 1) = d₂s₂ and the OCR's
/// duplicated second row removed.
#[test]
fn nonplanar_rrr_frame3_eq_a13() {
    let (a1, a2, d2) = (0.5, 0.35, 0.2);
    let chain = catalogue::nonplanar_rrr(a1 * m, a2 * m, d2 * m).unwrap();
    let (s2, c2) = Q[1].sin_cos();
    let (s3, c3) = Q[2].sin_cos();
    assert_printed(
        &jac::<_, 3>(&chain, &Q[..3]),
        &[
            &[c2 * c3 * d2 - a1 * s3 - a2 * c2 * s3, 0.0, 0.0],
            &[-a1 * c3 - a2 * c2 * c3 - c2 * d2 * s3, 0.0, 0.0],
            &[d2 * s2, -a2, 0.0],
            &[c3 * s2, s3, 0.0],
            &[-s2 * s3, c3, 0.0],
            &[-c2, 0.0, 1.0],
        ],
        "A.13 ³J",
    );
}

/// At a wrist singularity of the PUMA 560 (θ₅ = 0) the Jacobian has rank 5: the weighted
/// inverse goes through the full-rank factorisation and still satisfies A A# A = A.
#[test]
fn puma_wrist_singularity_uses_the_full_rank_factorisation() {
    use kinestat::dimension::{Mass, MomentOfInertia};

    use kinestat::robot::Joints;
    use kinestat::screw::TwistShape;
    let puma = catalogue::puma560();
    let q = JointPositions::<Puma560>::from_si_array([0.3, -0.6, 0.4, 0.8, 0.0, -0.2]);
    let j = puma.jacobian::<0>(&q).unwrap();
    assert_eq!(j.rank().unwrap(), 5);
    let mv =
        kinestat::Metric::<Mass, TwistShape<kinestat::robot::Base<Puma560>>>::from_diagonal_si([
            2.0, 2.0, 2.0, 0.1, 0.1, 0.1,
        ])
        .unwrap();
    let mq =
        kinestat::Metric::<MomentOfInertia, Joints<Puma560>>::from_diagonal_si([1.0; 6]).unwrap();
    let x = j.weighted_inverse(&mv, &mq).unwrap();
    let (a, xs) = (j.as_si(), x.as_si());
    assert!((a * xs * a - a).norm() < 1e-9);
    assert!((xs * a * xs - xs).norm() < 1e-9 * xs.norm());
    assert!(
        j.weighted_left_inverse(&mv).is_err(),
        "rank 5 has no left inverse"
    );
}
