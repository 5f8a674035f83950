//! The decomposition of twist and wrench spaces (ch. 6.2–6.5): Definitions 3–6, the radical
//! and the defect, against the seed's examples.

use kinestat::catalogue;
use kinestat::catalogue::{Rpr, Sar, Scara};
use kinestat::chain::{Jacobian, SerialChain};
use kinestat::decomposition::{decompose, Decomposition};
use kinestat::frame::{Frame, TwistTransform};
use kinestat::robot::JointPositions;
use kinestat::robot::Robot;
use kinestat::robot::{Base, Link};
use kinestat::screw::{Twist, Wrench};
use kinestat::typelevel::VectorStorage;
use kinestat::units::{m, rad, s};
use nalgebra::{Rotation3, Vector3};

kinestat::frame!(General);

fn general<R: Robot>() -> TwistTransform<Base<R>, General> {
    TwistTransform::new(
        Rotation3::from_euler_angles(0.3, -0.2, 0.5),
        Vector3::new(0.31, -0.47, 0.23),
    )
}

fn close(a: [f64; 6], b: [f64; 6]) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-12)
}

/// Eq. 6.50: two twists of nonfreedom of the SAR in frame 3 whose sum is a twist of freedom
/// and whose difference is again of nonfreedom — `V_nf` is not a subspace (eq. 6.51); and no
/// inaccessible twists exist, since `³W_c` (eq. 6.47) has a wrench that is neither a pure
/// force nor a couple.
#[test]
fn sar_frame_3_twists_of_nonfreedom_are_no_subspace() {
    let sar = catalogue::sar().unwrap();
    let q = JointPositions::<Sar>::from_si_array([0.4, 0.7, 0.3]);
    let d = decompose(&sar.jacobian::<3>(&q).unwrap()).unwrap();
    let zero = 0.0 * m / s;
    let a = Twist::<Link<Sar, 3>>::new(
        [zero, zero, 1.0 * m / s],
        [1.0 * rad / s, 0.0 * rad / s, 0.0 * rad / s],
    );
    let b = Twist::<Link<Sar, 3>>::new([zero; 3], [-1.0 * rad / s, 0.0 * rad / s, 0.0 * rad / s]);
    assert!(!d.is_twist_of_freedom(&a));
    assert!(!d.is_twist_of_freedom(&b));
    assert!(d.is_twist_of_freedom(&(a + b)));
    assert!(!d.is_twist_of_freedom(&(a - b)));
    assert_eq!(d.twists_of_freedom().len(), 3);
    assert_eq!(d.wrenches_of_constraint().len(), 3);
    assert!(d.inaccessible_twists().is_none());
    assert!(d.driving_wrenches().is_none());
    // Eq. 6.47: the wrench [−1/d₃, 0, 0, 0, 1, 0] (a force along x₃ and a couple about y₃,
    // d₃ = 0.3 m) is a wrench of constraint; the force along z₃ is not.
    let w = Wrench::<Link<Sar, 3>>::from_si_array([-1.0 / 0.3, 0.0, 0.0, 0.0, 1.0, 0.0]);
    assert!(d.is_wrench_of_constraint(&w));
    assert!(!d.is_wrench_of_constraint(&Wrench::from_si_array([0.0, 0.0, 1.0, 0.0, 0.0, 0.0])));
}

/// Eq. 6.45–6.46: the SCARA in frame 2 has wrenches of constraint the couples about x₂ and
/// y₂, which read as twists without a clash of units: the inaccessible twists, rotations
/// about x₂ and y₂, and `V = V_f ⊕ V_i` (eq. 6.53). Its twists of freedom split too, so the
/// driving wrenches exist and `W = W_d ⊕ W_c` (eq. 6.58).
#[test]
fn scara_frame_2_inaccessible_twists_are_the_two_tilts() {
    let scara = catalogue::scara(0.7 * m, 0.45 * m).unwrap();
    let q = JointPositions::<Scara>::from_si_array([0.37, -0.81, 1.23, 0.2]);
    let d = decompose(&scara.jacobian::<2>(&q).unwrap()).unwrap();
    let inaccessible = d.inaccessible_twists().expect("W_c = W_c^z in frame 2");
    assert_eq!(inaccessible.len(), 2);
    for v in inaccessible {
        let x = v.to_si_array();
        // A unit rotation about an axis in the x₂y₂ plane, through the origin.
        assert!(
            x[0].abs() + x[1].abs() + x[2].abs() + x[5].abs() < 1e-12,
            "{x:?}"
        );
        assert!((x[3].hypot(x[4]) - 1.0).abs() < 1e-12);
        assert!(!d.is_twist_of_freedom(v));
    }
    let driving = d.driving_wrenches().expect("V_f = V_f^z in frame 2");
    assert_eq!(driving.len() + d.wrenches_of_constraint().len(), 6);
    for w in driving {
        assert!(!d.is_wrench_of_constraint(w));
    }
    // The radical: the couples about x₂ and y₂ are constraints and, in ray coordinates, the
    // translations along x₂ and y₂ that the arm makes; so the defect is not empty.
    assert_eq!(d.radical().len(), 2);
    for r in d.radical() {
        let x = r.to_si_array();
        assert!(
            x[0].abs() + x[1].abs() + x[2].abs() + x[5].abs() < 1e-12,
            "{x:?}"
        );
    }
    assert!(!d.defect_is_empty());
}

/// Eq. 6.73: the SAR's radical in frame 2 is the couple about z₂, and the defect is not
/// empty (eq. 6.74). The radical is the same screw in every frame (see the module docs for
/// eq. 6.75, which differs).
#[test]
fn sar_radical_is_the_couple_about_the_last_axis_in_every_frame() {
    let sar = catalogue::sar().unwrap();
    let q = JointPositions::<Sar>::from_si_array([0.4, 0.7, 0.3]);
    let d2 = decompose(&sar.jacobian::<2>(&q).unwrap()).unwrap();
    let r = d2.radical();
    assert_eq!(r.len(), 1);
    let x = r[0].to_si_array();
    assert!(
        close(x, [0.0, 0.0, 0.0, 0.0, 0.0, 1.0]) || close(x, [0.0, 0.0, 0.0, 0.0, 0.0, -1.0]),
        "{x:?}"
    );
    assert!(!d2.defect_is_empty());
    // In frame 0 the same couple, turned: about ⁰z₂.
    let pose = sar.link_pose(2, &q).unwrap();
    let z2 = pose.rotation * Vector3::z();
    let r0 = decompose(&sar.jacobian::<0>(&q).unwrap())
        .unwrap()
        .radical()[0]
        .to_si_array();
    assert!(r0[..3].iter().all(|f| f.abs() < 1e-12));
    assert!((Vector3::new(r0[3], r0[4], r0[5]).cross(&z2)).norm() < 1e-12);
}

/// Corollary 4 and the frame: at random configurations of every arm, the radical is
/// self-reciprocal (`f_i · n_j + n_i · f_j = 0`), lies in `W_c` and, read in ray coordinates,
/// in `V_f`; its dimension is the same in frames 0, n and a general frame; and where the frame
/// decouples, both `V_i` and `W_d` exist (Theorems 12–15).
#[test]
fn radical_is_self_reciprocal_and_frame_invariant() {
    fn klein(a: [f64; 6], b: [f64; 6]) -> f64 {
        (0..3).map(|k| a[k] * b[k + 3] + a[k + 3] * b[k]).sum()
    }
    fn check<F: Frame>(name: &str, d: &Decomposition<F>) -> usize {
        for a in d.radical() {
            assert!(d.is_wrench_of_constraint(a), "{name}");
            let x = a.to_si_array();
            // As a ray-coordinate twist [ω; v] = [f; n]: a twist [v; ω] = [n; f] (1/(N·s)).
            let as_twist = Twist::<F>::from_si_array([x[3], x[4], x[5], x[0], x[1], x[2]]);
            assert!(d.is_twist_of_freedom(&as_twist), "{name}: {x:?}");
            for b in d.radical() {
                // A zero test against the six numbers' sizes (these arms are about a metre
                // across, so metres and N·m per N are of one size here; a pure couple has
                // round-off force parts, so the sizes of the terms alone would be 0).
                let y = b.to_si_array();
                let norm = |v: &[f64; 6]| v.iter().map(|e| e * e).sum::<f64>().sqrt();
                assert!(
                    klein(x, y).abs() <= 1e-9 * norm(&x) * norm(&y),
                    "{name}: not self-reciprocal"
                );
            }
        }
        d.radical().len()
    }
    fn arm<J: Robot>(name: &str, chain: &SerialChain<J>, decouples_everywhere: bool) {
        let n = chain.joints();
        for seed in 0..4 {
            let q: Vec<f64> = (0..n)
                .map(|k| ((k * 7 + seed * 3) as f64 * 0.61).sin() * 2.0)
                .collect();
            let q = JointPositions::<J>::from_si(VectorStorage::from_slice(&q));
            let j0: Jacobian<J, Base<J>> = chain.jacobian::<0>(&q).unwrap();
            let d0 = decompose(&j0).unwrap();
            let dg = decompose(&j0.expressed_in(&general())).unwrap();
            let dn = decompose(&chain.link_jacobian(3, &q).unwrap()).unwrap();
            let (r0, rg, rn) = (check(name, &d0), check(name, &dg), check(name, &dn));
            assert_eq!(
                (r0, rg),
                (rn, rn),
                "{name}: the radical's dimension changed with the frame"
            );
            if decouples_everywhere {
                assert!(
                    dg.inaccessible_twists().is_some() && dg.driving_wrenches().is_some(),
                    "{name}"
                );
            }
        }
    }
    let (a1, a2) = (0.7 * m, 0.45 * m);
    arm("planar RRR", &catalogue::planar_rrr(a1, a2).unwrap(), true);
    arm("SCARA", &catalogue::scara(a1, a2).unwrap(), true);
    arm("PPP", &catalogue::ppp().unwrap(), true);
    arm("SAR", &catalogue::sar().unwrap(), false);
    arm("RPR", &catalogue::rpr().unwrap(), false);
    arm(
        "non-planar RRR",
        &catalogue::nonplanar_rrr(a1, a2, 0.2 * m).unwrap(),
        false,
    );
    arm("RRRP-2", &catalogue::rrrp2(a1, a2).unwrap(), false);
    arm("P50", &catalogue::ge_p50(a1, a2).unwrap(), false);
    arm("PUMA 560", &catalogue::puma560(), false);
    arm("Panda", &catalogue::panda(), false);
}

/// Where the arm decouples nowhere (the RPR, Table 3.2), neither `V_i` nor `W_d` exists in a
/// general frame: the twists of nonfreedom and the wrenches of nonconstraint are manifolds,
/// not subspaces.
#[test]
fn no_inaccessible_twists_where_nothing_decouples() {
    let rpr = catalogue::rpr().unwrap();
    let q = JointPositions::<Rpr>::from_si_array([0.37, 0.5, 1.23]);
    let d = decompose(&rpr.jacobian::<0>(&q).unwrap().expressed_in(&general())).unwrap();
    assert!(d.inaccessible_twists().is_none());
    assert!(d.driving_wrenches().is_none());
}

/// Why the radical cannot depend on the frame: `Δ G Δ = G⁻ᵀ` for every rigid change of frame
/// (eq. 1.4 and 1.17), so `ΔV_f` is carried exactly as the wrenches of constraint are.
#[test]
fn delta_conjugates_the_twist_transform_into_the_wrench_transform() {
    for (angles, p) in [
        ((0.3, -0.2, 0.5), [0.31, -0.47, 0.23]),
        ((1.2, 0.7, -2.1), [-1.5, 0.02, 3.3]),
    ] {
        let g = TwistTransform::<Base<Rpr>, General>::new(
            Rotation3::from_euler_angles(angles.0, angles.1, angles.2),
            Vector3::from(p),
        );
        let g = nalgebra::Matrix6::from_column_slice(g.as_si().as_slice());
        let delta = nalgebra::Matrix6::from_fn(|i, j| if (i + 3) % 6 == j { 1.0 } else { 0.0 });
        let a = g.try_inverse().unwrap().transpose();
        assert!((delta * g * delta - a).norm() < 1e-12);
    }
}

/// The law behind the balancing length: the decomposition is right in SI whatever the size
/// of the arm. RRRP-2 arms with links from 1 µm to 10 km and 1e-4 to 1e4 apart, checked
/// against the test's own arithmetic (lengths in units of the longer link, an SVD of its
/// own): `V_f` has the rank of `J` and lies in `Range J`; every wrench of constraint does
/// no work on any joint's twist (its power, the same in every unit system, is zero against
/// the sizes of both in that unit); `J q̇` is a twist of freedom and a twist that does work
/// against a wrench of constraint is not.
#[test]
fn decomposition_of_badly_scaled_arms_is_right_in_si() {
    use kinestat::catalogue::Rrrp2;
    use kinestat::robot::JointRates;
    use nalgebra::{DMatrix, DVector};
    let norm3 =
        |x: &[f64], k: usize| (x[k] * x[k] + x[k + 1] * x[k + 1] + x[k + 2] * x[k + 2]).sqrt();
    for (a1, a2) in [
        (1e-4, 1.0),
        (1.0, 1e4),
        (1e-6, 2e-6),
        (1e4, 0.5),
        (3e-3, 1e-7),
        (1e7, 3e6),
    ] {
        let arm = catalogue::rrrp2(a1 * m, a2 * m).unwrap();
        let q = JointPositions::<Rrrp2>::from_si_array([0.4, 0.7, -0.3, 0.6 * a2]);
        let j = arm.jacobian::<0>(&q).unwrap();
        let d = decompose(&j).unwrap();
        let ell = a1.max(a2);
        let balanced = |v: [f64; 6]| {
            DVector::from_iterator(6, (0..6).map(|k| if k < 3 { v[k] / ell } else { v[k] }))
        };
        let column = |k: usize| -> [f64; 6] { core::array::from_fn(|r| j.get_si(r, k).unwrap()) };
        let jb = DMatrix::from_columns(&(0..4).map(|k| balanced(column(k))).collect::<Vec<_>>());
        let svd = jb.clone().svd(true, true);
        let rank = svd
            .singular_values
            .iter()
            .filter(|value| **value > 1e-9 * svd.singular_values.max())
            .count();
        assert_eq!(rank, 4, "a1 = {a1}, a2 = {a2}");
        assert_eq!(d.twists_of_freedom().len(), rank, "a1 = {a1}, a2 = {a2}");
        assert_eq!(
            d.wrenches_of_constraint().len(),
            6 - rank,
            "a1 = {a1}, a2 = {a2}"
        );
        for v in d.twists_of_freedom() {
            let b = balanced(v.to_si_array());
            let x = svd.solve(&b, 1e-12).unwrap();
            assert!(
                (&jb * x - &b).norm() <= 1e-8 * b.norm(),
                "a1 = {a1}, a2 = {a2}: {v:?} is not in Range J"
            );
        }
        for w in d.wrenches_of_constraint() {
            let w = w.to_si_array();
            for k in 0..4 {
                let c = column(k);
                let power: f64 = (0..6).map(|i| w[i] * c[i]).sum();
                // |W| |V| in the test's length unit: (f, n/ℓ) and (v/ℓ, ω) are one size.
                let size = (norm3(&w, 0).powi(2) + (norm3(&w, 3) / ell).powi(2)).sqrt()
                    * ((norm3(&c, 0) / ell).powi(2) + norm3(&c, 3).powi(2)).sqrt();
                // The power in SI is ℓ times that of the numbers in units of ℓ.
                assert!(
                    power.abs() / ell <= 1e-9 * size,
                    "a1 = {a1}, a2 = {a2}: {w:?} works on joint {k}"
                );
            }
            // (f ℓ², n) does work f·f ℓ² + n·n against (f, n): a twist of nonfreedom.
            let off = Twist::<Base<Rrrp2>>::from_si_array([
                w[0] * ell * ell,
                w[1] * ell * ell,
                w[2] * ell * ell,
                w[3],
                w[4],
                w[5],
            ]);
            assert!(!d.is_twist_of_freedom(&off), "a1 = {a1}, a2 = {a2}");
        }
        let rates = JointRates::<Rrrp2>::from_si_array([0.3, -0.2, 0.5, 0.1 * a2]);
        assert!(d.is_twist_of_freedom(&(j * rates)), "a1 = {a1}, a2 = {a2}");
        for v in d.twists_of_freedom() {
            assert!(d.is_twist_of_freedom(v));
        }
    }
}

/// Scaling an arm's lengths by `s` is a similarity: its screw system has the same structure,
/// so the decomposition's dimensions and which splits exist do not depend on `s` — from
/// nanometres to 10 000 km, where the SI numbers of the twists' linear parts are 1e-9 or 1e7
/// times their angular ones and only the balancing length keeps the rank decisions right.
#[test]
fn decomposition_dimensions_do_not_depend_on_the_size_of_the_arm() {
    use kinestat::catalogue::Rrrp2;
    let counts = |scale: f64| {
        let arm = catalogue::rrrp2(0.3 * scale * m, 1.0 * scale * m).unwrap();
        let q = JointPositions::<Rrrp2>::from_si_array([0.4, 0.7, -0.3, 0.6 * scale]);
        let d = decompose(&arm.jacobian::<0>(&q).unwrap()).unwrap();
        (
            d.twists_of_freedom().len(),
            d.wrenches_of_constraint().len(),
            d.inaccessible_twists().map(<[_]>::len),
            d.driving_wrenches().map(<[_]>::len),
            d.radical().len(),
        )
    };
    let reference = counts(1.0);
    assert_eq!(reference.0, 4);
    for scale in [1e-9, 1e-6, 1e-3, 1e3, 1e7] {
        assert_eq!(counts(scale), reference, "lengths scaled by {scale}");
    }
}

/// The radical's dimension is a property of the arm, not of its unit of length (Theorem 2 and
/// eq. 6.68 hold in any unit): the RRRP-2 at four configurations, in frames 0 and 3, with its
/// lengths (and its prismatic joint) in eight units. With lengths doubled or tripled, frame 3
/// found a third wrench of constraint and a radical of 1: the balancing had kept a round-off
/// entry of 8e-17 as a value, beside a smaller one.
#[test]
fn the_radical_does_not_change_with_the_unit_of_length() {
    use kinestat::catalogue::Rrrp2;
    for c in [1.0, 2.0, 0.5, 3.0, 1e-3, 1e3, 7.0, 0.3] {
        let chain = catalogue::rrrp2(0.7 * c * m, 0.45 * c * m).unwrap();
        for seed in 0..4usize {
            let q: Vec<f64> = (0..4)
                .map(|k| ((k * 7 + seed * 3) as f64 * 0.61).sin() * 2.0)
                .collect();
            let q = JointPositions::<Rrrp2>::from_si_array([q[0], q[1], q[2], q[3] * c]);
            let d0 = decompose(&chain.jacobian::<0>(&q).unwrap()).unwrap();
            let d3 = decompose(&chain.jacobian::<3>(&q).unwrap()).unwrap();
            for d in [d0.radical().len(), d3.radical().len()] {
                assert_eq!(d, 2, "lengths × {c}, configuration {seed}");
            }
            assert_eq!(
                d3.wrenches_of_constraint().len(),
                2,
                "lengths × {c}, {seed}"
            );
        }
    }
}
