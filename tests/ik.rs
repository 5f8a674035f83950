//! Inverse kinematics (`kinestat::ik`): every answer checked by forward kinematics computed
//! another way (the chain's link-frame composition, not the solver's walk), within tolerance
//! and within the joint limits; TRAC-IK's protocol of random reachable targets; the seed's unit
//! invariance (eq. 4.26: an arm and target scaled by α, lengths and tolerances with them, take
//! the same joint angles); unreachable targets, singular seeds, free directions, link-frame
//! targets, null-space objectives and typed errors.

use kinestat::catalogue::{self, GeP50, Panda, Puma560, Ur5};
use kinestat::chain::{DhRow, SerialChain};
use kinestat::ik::{IkError, IkOptions, Objective, Target};
use kinestat::nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use kinestat::robot::{JointPositions, Link, Robot, Tool};
use kinestat::units::{m, mm, rad};
use kinestat::Quantity;

/// A small deterministic generator for the test's own random configurations (not the
/// solver's).
struct Lcg(u64);
impl Lcg {
    fn unit(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Uniform within the limits (revolute joints without limits in ±π).
fn random_within<R: Robot>(chain: &SerialChain<R>, random: &mut Lcg) -> JointPositions<R> {
    let (lower, upper) = (
        chain.limits().lower().as_si_slice().to_vec(),
        chain.limits().upper().as_si_slice().to_vec(),
    );
    JointPositions::from_si_fn(|i| {
        let (l, u) = (
            lower[i].max(-std::f64::consts::PI),
            upper[i].min(std::f64::consts::PI),
        );
        l + (u - l) * random.unit()
    })
}

/// Deterministic options: attempts instead of a clock.
fn deterministic<R: Robot>() -> IkOptions<R> {
    IkOptions::default().budget(None).attempts(400)
}

/// Distance and angle between two poses, computed apart.
fn pose_errors(a: &Isometry3<f64>, b: &Isometry3<f64>) -> (f64, f64) {
    (
        (a.translation.vector - b.translation.vector).norm(),
        a.rotation.angle_to(&b.rotation),
    )
}

fn round_trips<R: Robot>(chain: &SerialChain<R>, count: usize, seed: u64) {
    let mut random = Lcg(seed);
    for _ in 0..count {
        let q = random_within(chain, &mut random);
        let goal = chain.tool_pose(&q).unwrap();
        let solution = chain
            .inverse_kinematics(
                &Target::<Tool<R>>::pose(&goal),
                &chain.limits().middle(),
                &deterministic(),
            )
            .unwrap_or_else(|e| panic!("{}: {e} for q = {:?}", R::NAME, q.as_si_slice()));
        let (dp, da) = pose_errors(&chain.tool_pose(&solution.joints).unwrap(), &goal);
        assert!(dp <= 1e-5 && da <= 1e-5, "{}: {dp} m, {da} rad", R::NAME);
        assert!(chain.limits().contains(&solution.joints));
        // The reported errors are the ones forward kinematics finds.
        assert!((solution.position_error.si() - dp).abs() < 1e-9);
        assert!((solution.orientation_error.si() - da).abs() < 1e-9);
    }
}

#[test]
fn random_reachable_targets_round_trip_within_tolerance_and_limits() {
    // TRAC-IK's protocol (random configurations within the limits → pose → solve from the
    // middle of the ranges), smaller: the full 10 000 per arm are the benchmark's.
    round_trips(&catalogue::panda(), 300, 1);
    round_trips(&catalogue::ur5(), 300, 2);
    round_trips(&catalogue::puma560(), 300, 3);
}

/// The Panda's table with every length multiplied by `k`.
fn scaled_panda(k: f64) -> SerialChain<Panda> {
    let panda = catalogue::panda();
    let rows: [DhRow; 7] = panda
        .rows()
        .iter()
        .map(|r| DhRow {
            a: r.a * k,
            d: r.d * k,
            ..*r
        })
        .collect::<Vec<_>>()
        .try_into()
        .unwrap();
    SerialChain::new(panda.convention(), rows)
        .unwrap()
        .with_limits(*panda.limits())
}

#[test]
fn the_same_arm_and_target_in_other_units_take_the_same_joint_angles() {
    // Eq. 4.26: a change of length unit multiplies every length's number by α. The arm in
    // millimetres is the arm whose SI numbers are the millimetre numbers; with the target, the
    // position tolerance and the characteristic length in millimetres too, each step is the
    // same. For α = 1024 every product is exact and the iterates are equal bit for bit; for
    // α = 1000 to round-off.
    let q = JointPositions::<Panda>::from_si_array([0.4, -0.3, 0.6, -2.1, 0.2, 2.2, -0.4]);
    let metres = catalogue::panda();
    let goal = metres.tool_pose(&q).unwrap();
    let solve = |chain: &SerialChain<Panda>, alpha: f64| {
        let mut target = goal;
        target.translation.vector *= alpha;
        let options = deterministic::<Panda>().tolerances(1e-5 * alpha * m, 1e-5 * rad);
        chain
            .inverse_kinematics(
                &Target::<Tool<Panda>>::pose(&target),
                &chain.limits().middle(),
                &options,
            )
            .unwrap()
    };
    let reference = solve(&metres, 1.0);
    let exact = solve(&scaled_panda(1024.0), 1024.0);
    assert_eq!(exact.joints, reference.joints);
    assert_eq!(exact.iterations, reference.iterations);
    let millimetres = solve(&scaled_panda(1000.0), 1000.0);
    let gap = (millimetres.joints.into_si() - reference.joints.into_si()).amax();
    assert!(gap < 1e-9, "{gap} rad");
    // And the position error scales with the unit: the same error, in mm.
    assert!(
        (millimetres.position_error.si() / 1000.0 - reference.position_error.si()).abs() < 1e-9
    );
}

#[test]
fn the_characteristic_length_chooses_the_path_not_the_target() {
    // The seed (ch. 4): a weighting of mixed units is a choice. Another `L` takes the
    // redundant Panda along another path, to other joint angles, and every path meets the
    // same tolerances, judged apart. The default (the arm's own length) is one of them.
    let panda = catalogue::panda();
    let goal = panda
        .tool_pose(&JointPositions::from_si_array([
            -0.5, 0.3, 0.2, -1.5, -0.3, 1.4, 0.9,
        ]))
        .unwrap();
    let target = Target::<Tool<Panda>>::pose(&goal);
    let seed = panda.limits().middle();
    let answers: Vec<_> = [None, Some(20.0 * mm), Some(2.0 * m)]
        .into_iter()
        .map(|length| {
            let options = match length {
                Some(l) => deterministic().characteristic_length(l),
                None => deterministic(),
            };
            let s = panda.inverse_kinematics(&target, &seed, &options).unwrap();
            let (dp, da) = pose_errors(&panda.tool_pose(&s.joints).unwrap(), &goal);
            assert!(dp <= 1e-5 && da <= 1e-5);
            s.joints
        })
        .collect();
    let gap =
        |a: &JointPositions<Panda>, b: &JointPositions<Panda>| (a.into_si() - b.into_si()).amax();
    assert!(gap(&answers[1], &answers[2]) > 1e-6, "{answers:?}");
}

#[test]
fn an_unreachable_target_reports_the_best_configuration_and_its_errors() {
    let panda = catalogue::panda();
    // 2 m from the base: the Panda reaches about 0.86 m from its shoulder.
    let goal = Isometry3::translation(2.0, 0.0, 0.3);
    let err = panda
        .inverse_kinematics(
            &Target::<Tool<Panda>>::pose(&goal),
            &panda.limits().middle(),
            &IkOptions::default().budget(None).attempts(5),
        )
        .unwrap_err();
    let IkError::NotReached(best) = err else {
        panic!("{err}")
    };
    assert_eq!(best.attempts, 5);
    assert!(panda.limits().contains(&best.joints));
    let (dp, _) = pose_errors(&panda.tool_pose(&best.joints).unwrap(), &goal);
    assert!((best.position_error.si() - dp).abs() < 1e-9);
    assert!(dp > 0.9, "{dp}");
    // The message gives both errors in their own units.
    let text = err.to_string();
    assert!(text.contains(" m and ") && text.ends_with(" rad"), "{text}");
}

#[test]
fn a_time_budget_ends_the_search() {
    let panda = catalogue::panda();
    let start = std::time::Instant::now();
    let err = panda
        .inverse_kinematics(
            &Target::<Tool<Panda>>::pose(&Isometry3::translation(2.0, 0.0, 0.3)),
            &panda.limits().middle(),
            &IkOptions::default().budget(Some(std::time::Duration::from_millis(20))),
        )
        .unwrap_err();
    assert!(matches!(err, IkError::NotReached(_)));
    // A loose bound: the machine is shared.
    assert!(start.elapsed() < std::time::Duration::from_secs(2));
}

/// Solves for the tool pose of `wanted` from `seed`; asserts the answer by forward kinematics
/// and the limits.
fn solved_from<R: Robot>(
    chain: &SerialChain<R>,
    wanted: &JointPositions<R>,
    seed: &JointPositions<R>,
) -> JointPositions<R> {
    let goal = chain.tool_pose(wanted).unwrap();
    let solution = chain
        .inverse_kinematics(&Target::<Tool<R>>::pose(&goal), seed, &deterministic())
        .unwrap();
    let (dp, da) = pose_errors(&chain.tool_pose(&solution.joints).unwrap(), &goal);
    assert!(dp <= 1e-5 && da <= 1e-5, "{}: {dp} m, {da} rad", R::NAME);
    assert!(chain.limits().contains(&solution.joints));
    solution.joints
}

#[test]
fn singular_seeds_are_left() {
    // The UR5 at zero has its wrist singular (θ₅ = 0) and its arm stretched; the PUMA at zero
    // has θ₅ = 0 too.
    let ur5 = catalogue::ur5();
    let q = JointPositions::<Ur5>::from_si_array([0.5, -1.2, 1.4, -0.6, 1.1, 0.3]);
    solved_from(&ur5, &q, &JointPositions::zeros());
    let puma = catalogue::puma560();
    let q = JointPositions::<Puma560>::from_si_array([0.2, 0.5, -0.8, 0.4, 0.9, -0.3]);
    solved_from(&puma, &q, &JointPositions::zeros());
}

#[test]
fn a_seed_outside_the_limits_is_clamped_and_no_answer_leaves_them() {
    // The Panda's elbow (joint 4) lives in −3.07 … −0.07 rad: zero is outside.
    let panda = catalogue::panda();
    let q = JointPositions::<Panda>::from_si_array([0.1, 0.2, -0.1, -1.0, 0.3, 1.2, 0.2]);
    assert!(!panda.limits().contains(&JointPositions::zeros()));
    solved_from(&panda, &q, &JointPositions::zeros());
}

#[test]
fn non_finite_inputs_and_unusable_options_are_typed_errors() {
    let panda = catalogue::panda();
    let seed = panda.limits().middle();
    let mut goal = Isometry3::translation(0.4, 0.0, 0.4);
    goal.translation.vector.y = f64::NAN;
    let target = Target::<Tool<Panda>>::pose(&goal);
    let err = panda
        .inverse_kinematics(&target, &seed, &IkOptions::default())
        .unwrap_err();
    assert!(
        matches!(
            err,
            IkError::NotFinite {
                input: "target",
                ..
            }
        ),
        "{err}"
    );

    let target = Target::<Tool<Panda>>::pose(&Isometry3::translation(0.4, 0.0, 0.4));
    let nan_seed = JointPositions::<Panda>::from_si_fn(|i| if i == 2 { f64::NAN } else { 0.0 });
    let err = panda
        .inverse_kinematics(&target, &nan_seed, &IkOptions::default())
        .unwrap_err();
    assert!(
        matches!(err, IkError::NotFinite { input: "seed", .. }),
        "{err}"
    );

    let cases: [(IkOptions<Panda>, &str); 5] = [
        (
            IkOptions::default().tolerances(-1e-5 * m, 1e-5 * rad),
            "position tolerance",
        ),
        (
            IkOptions::default().tolerances(1e-5 * m, 0.0 * rad),
            "orientation tolerance",
        ),
        (
            IkOptions::default().characteristic_length(0.0 * m),
            "characteristic length",
        ),
        (IkOptions::default().damping(-1.0), "damping"),
        (
            IkOptions::default().objective(Objective::CentreOfLimits { gain: 2.0 }),
            "objective gain",
        ),
    ];
    for (options, name) in cases {
        match panda.inverse_kinematics(&target, &seed, &options) {
            Err(IkError::InvalidOption { option, .. }) => assert_eq!(option, name),
            other => panic!("{name}: {other:?}"),
        }
    }
    let negative_bound = target.with_position_bounds([Quantity::from_si(-1.0); 3]);
    assert!(matches!(
        panda.inverse_kinematics(&negative_bound, &seed, &IkOptions::default()),
        Err(IkError::InvalidOption {
            option: "target bound",
            ..
        })
    ));
}

#[test]
fn a_five_joint_arm_reaches_a_position_with_its_orientation_free() {
    // The GE P50 has five joints: it cannot take a general pose, but any reachable point.
    let p50: SerialChain<GeP50> = catalogue::ge_p50(0.5 * m, 0.4 * m).unwrap();
    let q = JointPositions::<GeP50>::from_si_array([0.3, 0.9, -1.1, 0.4, 0.7]);
    let point = p50.tool_pose(&q).unwrap().translation.vector;
    let target = Target::<Tool<GeP50>>::position([point.x * m, point.y * m, point.z * m]);
    let solution = p50
        .inverse_kinematics(&target, &JointPositions::zeros(), &deterministic())
        .unwrap();
    let reached = p50.tool_pose(&solution.joints).unwrap().translation.vector;
    assert!((reached - point).norm() <= 1e-5);
    assert_eq!(solution.orientation_error.si(), 0.0);
}

#[test]
fn a_free_turn_about_the_tool_axis_keeps_the_axis_and_the_point() {
    let panda = catalogue::panda();
    let q = JointPositions::<Panda>::from_si_array([0.2, -0.5, 0.3, -2.2, 0.1, 1.8, 0.4]);
    let pose = panda.tool_pose(&q).unwrap();
    // The same point and z axis, turned 1 rad about z: a pose the solver may meet at any turn.
    let turned = pose * UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 1.0);
    let target = Target::<Tool<Panda>>::pose(&turned).free_rotation_about_z();
    let solution = panda
        .inverse_kinematics(&target, &panda.limits().middle(), &deterministic())
        .unwrap();
    let reached = panda.tool_pose(&solution.joints).unwrap();
    assert!((reached.translation.vector - pose.translation.vector).norm() <= 1e-5);
    let (z_reached, z_goal) = (
        reached.rotation * Vector3::z(),
        pose.rotation * Vector3::z(),
    );
    assert!(z_reached.angle(&z_goal) <= 1e-5);

    // Bounds in millimetres: a box of ±2 mm along the target's x axis is accepted.
    let offset = pose * Translation3::new(0.0015, 0.0, 0.0);
    let boxed =
        Target::<Tool<Panda>>::pose(&offset).with_position_bounds([2.0 * mm, 0.0 * mm, 0.0 * mm]);
    let solution = panda
        .inverse_kinematics(&boxed, &q, &deterministic())
        .unwrap();
    // Already within the box at the seed: no iteration.
    assert_eq!(solution.iterations, 0);
    assert_eq!(solution.joints, q);
}

#[test]
fn a_link_frame_can_be_the_target() {
    let panda = catalogue::panda();
    let q = JointPositions::<Panda>::from_si_array([0.6, 0.4, -0.3, -1.7, 0.5, 1.5, 0.0]);
    let goal = panda.link_pose(4, &q).unwrap();
    let solution = panda
        .inverse_kinematics(
            &Target::<Link<Panda, 4>>::pose(&goal),
            &panda.limits().middle(),
            &deterministic(),
        )
        .unwrap();
    let (dp, da) = pose_errors(&panda.link_pose(4, &solution.joints).unwrap(), &goal);
    assert!(dp <= 1e-5 && da <= 1e-5);
    // Joints beyond link 4 do not move it, so the solver leaves them where they started.
    let (start, end) = (panda.limits().middle(), solution.joints);
    for i in 4..7 {
        assert_eq!(start.as_si_slice()[i], end.as_si_slice()[i]);
    }
}

#[test]
fn a_posture_objective_chooses_among_the_solutions_of_a_redundant_arm() {
    // The Panda has one joint more than a pose needs. The objective acts in each iteration
    // until the target is met: from the same seed, a posture term that pulls towards one of
    // the solutions ends nearer to it than the plain solve, and the target is met as well.
    let panda = catalogue::panda();
    let mut random = Lcg(11);
    let (mut nearer, mut cases) = (0, 0);
    for _ in 0..20 {
        let wanted = random_within(&panda, &mut random);
        let goal = panda.tool_pose(&wanted).unwrap();
        let target = Target::<Tool<Panda>>::pose(&goal);
        let seed = panda.limits().middle();
        let Ok(plain) = panda.inverse_kinematics(&target, &seed, &deterministic().attempts(1))
        else {
            continue;
        };
        let options = deterministic().attempts(1).objective(Objective::Posture {
            posture: wanted,
            gain: 0.2,
        });
        let Ok(pulled) = panda.inverse_kinematics(&target, &seed, &options) else {
            continue;
        };
        let (dp, da) = pose_errors(&panda.tool_pose(&pulled.joints).unwrap(), &goal);
        assert!(dp <= 1e-5 && da <= 1e-5);
        let distance = |x: &JointPositions<Panda>| (x.into_si() - wanted.into_si()).norm();
        cases += 1;
        if distance(&pulled.joints) < distance(&plain.joints) {
            nearer += 1;
        }
    }
    assert!(
        cases >= 10 && nearer * 10 >= cases * 8,
        "{nearer} of {cases}"
    );
}

#[test]
fn the_search_is_deterministic_given_its_seed() {
    let panda = catalogue::panda();
    let mut random = Lcg(99);
    for _ in 0..20 {
        let goal = panda
            .tool_pose(&random_within(&panda, &mut random))
            .unwrap();
        let target = Target::<Tool<Panda>>::pose(&goal);
        let seed = panda.limits().middle();
        let a = panda.inverse_kinematics(&target, &seed, &deterministic());
        let b = panda.inverse_kinematics(&target, &seed, &deterministic());
        assert_eq!(a, b);
    }
}

#[test]
fn joint_limits_are_checked_and_used() {
    use kinestat::limits::{JointLimits, LimitError};
    let scara = catalogue::scara(0.4 * m, 0.3 * m).unwrap();
    assert_eq!(
        scara.limits(),
        &JointLimits::unlimited(),
        "a table alone has no limits"
    );
    let inverted = JointLimits::<catalogue::Scara>::new(
        JointPositions::from_si_array([0.0, 0.0, 1.0, 0.0]),
        JointPositions::from_si_array([1.0, 1.0, 0.0, 0.1]),
    );
    assert_eq!(
        inverted.unwrap_err(),
        LimitError::Inverted {
            joint: 2,
            lower: 1.0,
            upper: 0.0
        }
    );
    let panda = catalogue::panda();
    let limits = panda.limits();
    assert_eq!(limits.velocity().as_si_slice()[4], 2.61);
    assert_eq!(limits.effort().as_si_slice()[0], 87.0);
    let zero_velocity = JointLimits::<Panda>::unlimited()
        .with_velocity(kinestat::robot::JointRates::from_si_fn(|i| i as f64));
    assert!(matches!(
        zero_velocity,
        Err(LimitError::NotPositive {
            joint: 0,
            limit: "velocity",
            ..
        })
    ));
    let outside = JointPositions::<Panda>::from_si_array([3.0, 0.0, 0.0, 0.0, 0.0, 4.0, 0.0]);
    let clamped = limits.clamp(&outside);
    assert_eq!(
        clamped.as_si_slice(),
        &[2.8973, 0.0, 0.0, -0.0698, 0.0, 3.7525, 0.0]
    );
    assert!(limits.contains(&clamped) && !limits.contains(&outside));
    assert_eq!(limits.middle().as_si_slice()[3], 0.5 * (-3.0718 - 0.0698));
}

#[cfg(feature = "urdf")]
mod urdf {
    use super::*;
    use kinestat::urdf::UrdfChain;

    const PANDA: &str = include_str!("data/panda.urdf");
    const IIWA: &str = include_str!("data/iiwa14.urdf");
    kinestat::robot!(Iiwa14: kinestat::joint::R7);

    #[test]
    fn limits_come_from_the_files_limit_elements() {
        let panda = UrdfChain::<Panda>::from_urdf_str(PANDA, "panda_link0", "panda_link8").unwrap();
        assert_eq!(panda.limits(), catalogue::panda().limits());
        // A continuous joint has no position limits, and keeps its velocity limit.
        let continuous = PANDA.replacen(r#"type="revolute""#, r#"type="continuous""#, 1);
        let chain =
            UrdfChain::<Panda>::from_urdf_str(&continuous, "panda_link0", "panda_link8").unwrap();
        assert_eq!(chain.limits().lower().as_si_slice()[0], f64::NEG_INFINITY);
        assert_eq!(chain.limits().upper().as_si_slice()[0], f64::INFINITY);
        assert_eq!(chain.limits().velocity().as_si_slice()[0], 2.175);
        let inverted = PANDA.replacen(r#"lower="-2.8973""#, r#"lower="3""#, 1);
        assert_eq!(
            UrdfChain::<Panda>::from_urdf_str(&inverted, "panda_link0", "panda_link8").unwrap_err(),
            kinestat::urdf::UrdfError::BadLimit {
                joint: "panda_joint1".into()
            }
        );
    }

    #[test]
    fn tool_frames_match_the_dh_chain_with_the_same_tool() {
        // panda_link8 is the flange, 0.107 m along z₇; a gripper's centre 0.1034 m further.
        let tcp = Isometry3::translation(0.0, 0.0, 0.1034);
        let urdf = UrdfChain::<Panda>::from_urdf_str(PANDA, "panda_link0", "panda_link8")
            .unwrap()
            .with_tool(tcp)
            .unwrap();
        let dh = catalogue::panda()
            .with_tool(Isometry3::translation(0.0, 0.0, 0.107) * tcp)
            .unwrap();
        let q = JointPositions::<Panda>::from_si_array([0.3, -0.7, 0.5, -1.9, 0.4, 1.6, -0.8]);
        let (dp, da) = pose_errors(&urdf.tool_pose(&q).unwrap(), &dh.tool_pose(&q).unwrap());
        assert!(dp < 1e-12 && da < 1e-12);
        let gap = |a: &kinestat::nalgebra::SMatrix<f64, 6, 7>,
                   b: &kinestat::nalgebra::SMatrix<f64, 6, 7>| (a - b).amax();
        assert!(
            gap(
                urdf.jacobian_tool(&q).unwrap().as_si(),
                dh.jacobian_tool(&q).unwrap().as_si()
            ) < 1e-12
        );
        assert!(
            gap(
                urdf.jacobian_tool_aligned(&q).unwrap().as_si(),
                dh.jacobian_tool_aligned(&q).unwrap().as_si()
            ) < 1e-12
        );
        assert!(urdf
            .with_tool(Isometry3::translation(f64::NAN, 0.0, 0.0))
            .is_err());
    }

    #[test]
    fn urdf_chains_solve_with_the_files_limits() {
        let panda = UrdfChain::<Panda>::from_urdf_str(PANDA, "panda_link0", "panda_link8").unwrap();
        let iiwa = UrdfChain::<Iiwa14>::from_urdf_str(IIWA, "base_link", "flange").unwrap();
        let mut random = Lcg(7);
        fn check<R: Robot>(chain: &UrdfChain<R>, random: &mut Lcg) {
            for _ in 0..100 {
                let (lower, upper) = (
                    chain.limits().lower().as_si_slice().to_vec(),
                    chain.limits().upper().as_si_slice().to_vec(),
                );
                let q = JointPositions::<R>::from_si_fn(|i| {
                    lower[i] + (upper[i] - lower[i]) * random.unit()
                });
                let goal = chain.tool_pose(&q).unwrap();
                let solution = chain
                    .inverse_kinematics(
                        &Target::<Tool<R>>::pose(&goal),
                        &chain.limits().middle(),
                        &deterministic(),
                    )
                    .unwrap();
                let (dp, da) = pose_errors(&chain.tool_pose(&solution.joints).unwrap(), &goal);
                assert!(dp <= 1e-5 && da <= 1e-5);
                assert!(chain.limits().contains(&solution.joints));
            }
        }
        check(&panda, &mut random);
        check(&iiwa, &mut random);
    }
}
