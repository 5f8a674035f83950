//! Determinants as polynomials in the link parameters, recovered by the library from numeric
//! Jacobians (`fit_polynomial`) and compared with the seed's printed forms.

use kinestat::analysis::{fit_polynomial, LengthPowers};
use kinestat::catalogue;
use kinestat::catalogue::{PlanarRrr, Puma260Plus1, Rrrp2};
use kinestat::robot::JointPositions;
use kinestat::units::m;

fn coefficient(p: &kinestat::analysis::Polynomial, exponents: &[u32]) -> f64 {
    p.terms
        .iter()
        .find(|(e, _)| e == exponents)
        .map_or(0.0, |(_, c)| *c)
}

#[test]
fn planar_rrr_det_is_a1_squared_a2_squared_s2_squared_eq_a9() {
    let q = JointPositions::<PlanarRrr>::from_si_array([0.3, 0.9, -0.4]);
    let p = fit_polynomial(&["a1", "a2"], 4, |x| {
        let chain = catalogue::planar_rrr(x[0] * m, x[1] * m).unwrap();
        let j = chain.jacobian::<2>(&q).unwrap();
        LengthPowers::of_det_jtj(&j).value_in(m)
    })
    .unwrap();
    assert_eq!(p.terms.len(), 1, "{p:?}");
    assert!((coefficient(&p, &[2, 2]) - 0.9f64.sin().powi(2)).abs() < 1e-10);
    assert_eq!(p.monomial(&[2, 2]), "a1^2 a2^2");
}

#[test]
fn rrrp2_frame2_det_eq_a27() {
    let qv = [0.1, 0.2, 0.3, 4.0];
    let q = JointPositions::<Rrrp2>::from_si_array(qv);
    let p = fit_polynomial(&["a1", "a2"], 4, |x| {
        let chain = catalogue::rrrp2(x[0] * m, x[1] * m).unwrap();
        let j = chain.jacobian::<2>(&q).unwrap();
        LengthPowers::of_det_jtj(&j).value_in(m)
    })
    .unwrap();
    let (c2, s3) = (qv[1].cos(), qv[2].sin());
    // a₂²s₃² + a₁²a₂²s₃² + 2a₁a₂³c₂s₃² + a₂⁴c₂²s₃².
    let expected = [
        ([0, 2], s3 * s3),
        ([2, 2], s3 * s3),
        ([1, 3], 2.0 * c2 * s3 * s3),
        ([0, 4], c2 * c2 * s3 * s3),
    ];
    assert_eq!(p.terms.len(), expected.len(), "{p:?}");
    for (e, c) in expected {
        assert!((coefficient(&p, &e) - c).abs() < 1e-9, "{e:?}: {p:?}");
    }
}

#[test]
fn puma_260_plus_1_det_jjt_polynomial_eq_a45() {
    // θᵢ = i rad: Det[J Jᵀ] = a₂²c₃²d₄²(a₂c₂ + d₄s₂₊₃)² w with the errata's wrist factor w.
    let q: [f64; 7] = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0];
    let qs = JointPositions::<Puma260Plus1>::from_si_array(q);
    let p = fit_polynomial(&["a2", "d3", "d4"], 6, |x| {
        let chain = catalogue::puma260_plus_1(x[0] * m, x[1] * m, x[2] * m).unwrap();
        let j = chain.jacobian::<0>(&qs).unwrap();
        LengthPowers::of_det_jjt(&j).value_in(m)
    })
    .unwrap();
    let (c2, c3, s23) = (q[1].cos(), q[2].cos(), (q[1] + q[2]).sin());
    let (s5, c5, s6, c6) = (q[4].sin(), q[4].cos(), q[5].sin(), q[5].cos());
    let w = (1.0 + 2.0 * s5 * s5 + 2.0 * s6 * s6 - c5 * c5 * c6 * c6 - s5 * s5 * s6 * s6
        + s5 * s5 * c6 * c6
        + c5 * c5 * s6 * s6)
        / 2.0;
    let k = c3 * c3 * w;
    let expected = [
        ([4, 0, 2], k * c2 * c2),
        ([3, 0, 3], 2.0 * k * c2 * s23),
        ([2, 0, 4], k * s23 * s23),
    ];
    assert_eq!(p.terms.len(), 3, "{p:?}");
    for (e, c) in expected {
        assert!(
            (coefficient(&p, &e) - c).abs() < 1e-8 * c.abs().max(1.0),
            "{e:?}: {p:?}"
        );
    }
}
