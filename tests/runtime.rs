//! Arms known only at run time (issue 13): the library's run-time analysis gives what the
//! typed analysis of the same arm gives — per frame, the powers of length in `det(JᵀJ)` and
//! whether `J†` is consistent; the decouple set; `J#` — for arms with prismatic joints first,
//! in the middle and last, and redundant ones.
#![cfg(feature = "runtime")]

use kinestat::analysis::{decouple_set, pseudo_inverse_witness, LengthPowers};
use kinestat::catalogue::{self, Gp66Plus1, Rpr, Rrrp2, Sar};
use kinestat::chain::SerialChain;
use kinestat::dimension::{Mass, MomentOfInertia};
use kinestat::joint::{JointKind, JointList};
use kinestat::robot::{Base, JointPositions, Joints, Robot};
use kinestat::runtime::{
    analyse_base_columns, analyse_table, weighted_inverse, FrameName, RuntimeError,
};
use kinestat::screw::TwistShape;
use kinestat::table::DhTable;
use kinestat::Metric;

const Q: [f64; 7] = [0.37, -0.81, 1.23, 0.52, -0.44, 0.9, 0.3];

/// The run-time analysis of the chain's DH table against the typed analysis of the chain.
fn same_as_typed<R: Robot>(name: &str, chain: &SerialChain<R>) {
    let n = chain.joints();
    let q = JointPositions::<R>::from_si_fn(|i| Q[i]);
    let analysis = analyse_table(&DhTable::from(chain), &Q[..n]).unwrap();
    assert_eq!(analysis.kinds, <R::Joints as JointList>::KINDS, "{name}");
    let redundant = n > 6;
    for i in 0..=n {
        let j = chain.link_jacobian(i, &q).unwrap();
        let f = analysis.frame(FrameName::LinkFrame(i)).unwrap();
        let det = if redundant {
            LengthPowers::of_det_jjt(&j).unwrap()
        } else {
            LengthPowers::of_det_jtj(&j).unwrap()
        };
        assert_eq!(f.det_units.to_string(), det.to_string(), "{name} frame {i}");
        // The coefficients too, not only the powers: they carry the geometry (a prismatic
        // joint's offset d + q among it).
        let largest = det.terms.iter().fold(0.0_f64, |m, t| m.max(t.1.abs()));
        assert_eq!(f.det_units.terms.len(), det.terms.len(), "{name} frame {i}");
        for (&(p, c), &(p_typed, c_typed)) in f.det_units.terms.iter().zip(&det.terms) {
            assert_eq!(p, p_typed, "{name} frame {i}");
            assert!(
                (c - c_typed).abs() <= 1e-9 * largest,
                "{name} frame {i}: c_{p} = {c} vs {c_typed}"
            );
        }
        let consistent = pseudo_inverse_witness(&j).is_ok();
        assert_eq!(f.pseudo_inverse_consistent, consistent, "{name} frame {i}");
    }
    let j0 = chain.jacobian::<0>(&q).unwrap();
    assert_eq!(
        analysis.decouple_set.class(),
        decouple_set(&j0).unwrap().class(),
        "{name}"
    );
    assert!(analysis.frame(FrameName::General).is_some());
    // J#: the run-time inverse (rows back in the arm's joint order) is the typed one.
    let m_v = [2.0, 2.0, 2.0, 0.2, 0.2, 0.2];
    let m_q: Vec<f64> = (0..n).map(|k| 1.0 + 0.3 * k as f64).collect();
    let columns: Vec<[f64; 6]> = (0..n)
        .map(|c| core::array::from_fn(|r| j0.get_si(r, c).unwrap()))
        .collect();
    let sharp = weighted_inverse(<R::Joints as JointList>::KINDS, &columns, m_v, &m_q).unwrap();
    let mv = Metric::<Mass, TwistShape<Base<R>>>::from_diagonal_si(m_v).unwrap();
    let mq = Metric::<MomentOfInertia, Joints<R>>::from_diagonal_si_fn(|k| m_q[k]).unwrap();
    let typed = j0.weighted_inverse(&mv, &mq).unwrap();
    for k in 0..n {
        for r in 0..6 {
            let (a, b) = (sharp.si[k][r], typed.get_si(k, r).unwrap());
            assert!(
                (a - b).abs() < 1e-9 * (1.0 + b.abs()),
                "{name} J#[{k}][{r}]: {a} vs {b}"
            );
        }
    }
}

#[test]
fn the_run_time_analysis_is_the_typed_one() {
    same_as_typed(
        "RRRP-2 (prismatic last)",
        &catalogue::rrrp2(0.7 * kinestat::units::m, 0.45 * kinestat::units::m).unwrap(),
    );
    same_as_typed("SAR (prismatic first and last)", &catalogue::sar().unwrap());
    same_as_typed("RPR (prismatic in the middle)", &catalogue::rpr().unwrap());
    same_as_typed(
        "GP66+1 (redundant, mixed)",
        &catalogue::gp66_plus_1(0.7 * kinestat::units::m, 0.45 * kinestat::units::m).unwrap(),
    );
    same_as_typed("Panda (redundant)", &catalogue::panda());
    same_as_typed("PUMA 560", &catalogue::puma560());
    let _ = (Gp66Plus1::NAME, Rpr::NAME, Rrrp2::NAME, Sar::NAME);
}

/// The units of each entry of `J#` (eq. 1.79–1.81): a revolute joint's rate per m/s is 1/m,
/// per rad/s 1; a prismatic joint's 1 and m.
#[test]
fn the_run_time_inverse_says_the_units_of_each_entry() {
    let sar = catalogue::sar().unwrap();
    let q = JointPositions::<Sar>::from_si_array([0.4, 0.7, 0.3]);
    let j = sar.jacobian::<0>(&q).unwrap();
    let columns: Vec<[f64; 6]> = (0..3)
        .map(|c| core::array::from_fn(|r| j.get_si(r, c).unwrap()))
        .collect();
    let kinds = [
        JointKind::Prismatic,
        JointKind::Revolute,
        JointKind::Prismatic,
    ];
    let sharp = weighted_inverse(&kinds, &columns, [1.0; 6], &[1.0; 3]).unwrap();
    assert_eq!(sharp.units[1], ["1/m", "1/m", "1/m", "", "", ""]);
    assert_eq!(sharp.units[0], ["", "", "", "m", "m", "m"]);
}

/// Bad input is a typed error.
#[test]
fn the_run_time_path_refuses_what_it_cannot_analyse() {
    let table = DhTable::from(
        &catalogue::scara(0.4 * kinestat::units::m, 0.3 * kinestat::units::m).unwrap(),
    );
    assert_eq!(
        analyse_table(&table, &[0.1, 0.2]).unwrap_err(),
        RuntimeError::JointValues {
            expected: 4,
            found: 2
        }
    );
    assert!(analyse_table(&table, &[0.1, f64::NAN, 0.0, 0.0]).is_err());
    let kinds = [JointKind::Revolute; 8];
    assert_eq!(
        analyse_base_columns(&kinds, &[[0.0; 6]; 8]).unwrap_err(),
        RuntimeError::TooManyJoints(8)
    );
    let kinds = [JointKind::Revolute; 2];
    assert!(analyse_base_columns(&kinds, &[[f64::INFINITY; 6]; 2]).is_err());
    // Columns and kinds of two arms: a prismatic joint's column that turns.
    let kinds = [JointKind::Revolute, JointKind::Prismatic];
    let revolute = [0.0, 0.3, 0.0, 0.0, 0.0, 1.0];
    assert!(analyse_base_columns(&kinds, &[revolute, [0.0, 0.0, 1.0, 0.0, 0.0, 0.0]]).is_ok());
    assert_eq!(
        analyse_base_columns(&kinds, &[revolute, [0.0, 0.0, 1.0, 0.0, 0.5, 0.0]]).unwrap_err(),
        RuntimeError::TurningPrismaticColumn { joint: 1 }
    );
}

/// A URDF arm read at run time is analysed from its base-frame columns: the Panda of
/// franka_description has the units and decouple set of the catalogue's Panda.
#[cfg(feature = "urdf")]
#[test]
fn a_urdf_arm_read_at_run_time_is_analysed() {
    use kinestat::catalogue::Panda;
    use kinestat::urdf::UrdfArm;
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/panda.urdf"
    ))
    .unwrap();
    let arm = UrdfArm::from_urdf_str(&text, "panda_link0", "panda_link8").unwrap();
    let columns = arm.jacobian_columns(&Q).unwrap();
    let analysis = analyse_base_columns(&arm.kinds(), &columns).unwrap();
    let j = catalogue::panda()
        .jacobian::<0>(&JointPositions::<Panda>::from_si_array(Q))
        .unwrap();
    let base = analysis.frame(FrameName::LinkFrame(0)).unwrap();
    assert_eq!(
        base.det_units.to_string(),
        LengthPowers::of_det_jjt(&j).unwrap().to_string()
    );
    assert_eq!(
        analysis.decouple_set.class(),
        decouple_set(&j).unwrap().class()
    );
}

/// The determinant reported "at the decouple point" is taken there, wherever the point is:
/// for an RRR whose three axes meet at `(0, 0, ℓ)` (Table A.3 with `d₁ = ℓ`, `a = 0`) the
/// decouple set is that point, and `det(JᵀJ)` with the Jacobian referred to it is one power
/// of length (Definition 2: a decouple point is where the determinant is consistent) — at the
/// base origin, or at the mirror point `(0, 0, −ℓ)`, it is not.
#[test]
fn the_determinant_at_an_off_origin_decouple_point_is_consistent() {
    use kinestat::analysis::DecoupleSet;
    use kinestat::catalogue::GeneralRrr;
    use kinestat::units::{m, rad};
    let ell = 0.4;
    let arm = catalogue::general_rrr(catalogue::GeneralRrrParameters {
        d: [ell * m, 0.0 * m, 0.0 * m],
        a: [0.0 * m, 0.0 * m, 0.0 * m],
        alpha: [1.1 * rad, -0.7 * rad, 0.4 * rad],
    })
    .unwrap();
    let analysis = analyse_table(&DhTable::from(&arm), &Q[..3]).unwrap();
    let DecoupleSet::Point(p) = analysis.decouple_set else {
        panic!("{:?}", analysis.decouple_set)
    };
    assert!(
        p[0].abs() < 1e-12 && p[1].abs() < 1e-12 && (p[2] - ell).abs() < 1e-12,
        "{p:?}"
    );
    let det = analysis.det_at_decouple_point.unwrap();
    assert!(det.is_consistent(), "{det}");
    // The same arm's determinant in the base frame mixes powers of length.
    let q = JointPositions::<GeneralRrr>::from_si_array([Q[0], Q[1], Q[2]]);
    let at_origin = LengthPowers::of_det_jtj(&arm.jacobian::<0>(&q).unwrap()).unwrap();
    assert!(!at_origin.is_consistent(), "{at_origin}");
}
