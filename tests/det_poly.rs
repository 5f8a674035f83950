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
        LengthPowers::of_det_jtj(&j).unwrap().value_in(m)
    })
    .unwrap();
    assert_eq!(p.terms.len(), 1, "{p:?}");
    assert!((coefficient(&p, &[2, 2]) - 0.9f64.sin().powi(2)).abs() < 1e-10);
    assert_eq!(p.monomial(&[2, 2]), "a1^2 a2^2");
}

/// Table 3.2: the planar RRR's `det(JᵀJ)` in link frame 2 is one power of length (m⁴,
/// `a₁²a₂²s₂²`), so it is physically consistent: `is_consistent`, and its number in mm is its
/// number in m times 1000⁴. The RRRP-2's (eq. A.27) mixes m², m⁴ and m⁶ and is not: its
/// number in mm is no single power of 1000 times its number in m.
#[test]
fn table_3_2_consistency_is_one_power_of_length() {
    use kinestat::units::mm;
    let q = JointPositions::<PlanarRrr>::from_si_array([0.3, 0.9, -0.4]);
    let chain = catalogue::planar_rrr(0.7 * m, 0.45 * m).unwrap();
    let det = LengthPowers::of_det_jtj(&chain.jacobian::<2>(&q).unwrap()).unwrap();
    assert!(det.is_consistent(), "{det:?}");
    assert_eq!(det.powers(), vec![4]);
    let ratio = det.value_in(mm) / det.value_in(m);
    assert!((ratio / 1e12 - 1.0).abs() < 1e-9, "{ratio}");

    let q = JointPositions::<Rrrp2>::from_si_array([0.1, 0.2, 0.3, 4.0]);
    let chain = catalogue::rrrp2(0.7 * m, 0.45 * m).unwrap();
    let det = LengthPowers::of_det_jtj(&chain.jacobian::<2>(&q).unwrap()).unwrap();
    assert!(!det.is_consistent(), "{det:?}");
    let ratio = det.value_in(mm) / det.value_in(m);
    for p in [0, 2, 4, 6] {
        assert!(
            (ratio / 1000f64.powi(p) - 1.0).abs() > 1e-3,
            "{ratio} = 1000^{p}"
        );
    }
}

#[test]
fn rrrp2_frame2_det_eq_a27() {
    let qv = [0.1, 0.2, 0.3, 4.0];
    let q = JointPositions::<Rrrp2>::from_si_array(qv);
    let p = fit_polynomial(&["a1", "a2"], 4, |x| {
        let chain = catalogue::rrrp2(x[0] * m, x[1] * m).unwrap();
        let j = chain.jacobian::<2>(&q).unwrap();
        LengthPowers::of_det_jtj(&j).unwrap().value_in(m)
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
        LengthPowers::of_det_jjt(&j).unwrap().value_in(m)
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

/// The 2 × 2 minor of rows `r`, `s` of a 3 × 2 matrix.
fn minor(a: &[[f64; 2]; 3], r: usize, s: usize) -> f64 {
    a[r][0] * a[s][1] - a[r][1] * a[s][0]
}

/// A 3 × 2 matrix whose rows carry `L⁻¹`, `1` and `L` (a shape starts dimensionless; the
/// matrix's own dimension `L⁻¹` scales every entry).
type MixedRows = kinestat::Matrix<
    kinestat::dimension::InverseLength,
    kinestat::shape![
        kinestat::dimension::Dimensionless,
        kinestat::dimension::Length,
        kinestat::dimension::Area
    ],
    kinestat::shape![
        kinestat::dimension::Dimensionless,
        kinestat::dimension::Dimensionless
    ],
>;

/// `det(NᵀN)` of the numbers of `a` in the length unit `unit`, by Cauchy–Binet (the sum of
/// the squared 2 × 2 minors), which keeps its accuracy when the rows differ by 1e12.
fn det_in(a: &MixedRows, unit: kinestat::Quantity<kinestat::dimension::Length>) -> f64 {
    let n = a.numbers_in(&kinestat::units::UnitSystem::si().with_length(unit));
    let rows: [[f64; 2]; 3] = core::array::from_fn(|i| core::array::from_fn(|j| n[(i, j)]));
    minor(&rows, 0, 1).powi(2) + minor(&rows, 0, 2).powi(2) + minor(&rows, 1, 2).powi(2)
}

/// `det(AᵀA)` of a 3 × 2 matrix whose rows carry `L⁻¹`, `1`, `L`: by Cauchy–Binet it is the
/// sum of the squared 2 × 2 minors, so its length powers are −2 (rows 0, 1), 0 (rows 0, 2)
/// and 2 (rows 1, 2), each with its minor squared as coefficient — negative powers, which
/// the transform must fold back from the top of its bins. And in every length unit, the
/// determinant of the numbers in that unit is `Σ c_p / uᵖ` (the law `value_in` states).
#[test]
fn det_with_negative_powers_of_length_cauchy_binet() {
    use kinestat::units::{km, mm, um};
    let numbers = [[0.7, -1.3], [0.4, 2.1], [1.9, 0.6]];
    let a = MixedRows::from_si_rows(numbers);
    let powers = LengthPowers::of_det_jtj(&a).unwrap();
    assert_eq!(powers.powers(), vec![-2, 0, 2], "{powers}");
    for ((p, c), (rows, expected)) in
        powers
            .terms
            .iter()
            .zip([((0, 1), -2), ((0, 2), 0), ((1, 2), 2)])
    {
        assert_eq!(*p, expected);
        let exact = minor(&numbers, rows.0, rows.1).powi(2);
        assert!(
            (c - exact).abs() <= 1e-12 * exact,
            "c_{p} = {c}, Cauchy–Binet {exact}"
        );
    }
    assert!(!powers.is_consistent());
    for unit in [um, mm, m, km] {
        let det = det_in(&a, unit);
        let value = powers.value_in(unit);
        assert!(
            (value - det).abs() <= 1e-9 * det.abs(),
            "in {unit:?}: {value} against {det}"
        );
    }
}

/// A genuine term far below the others but above round-off is kept: with the rows 1, 2
/// nearly dependent the `L²` coefficient is 1e-7 of the largest, and in micrometres it is
/// the whole determinant. Dropping it (a threshold on the wrong side) would make the
/// determinant in µm wrong by twelve orders of magnitude.
#[test]
fn det_keeps_a_small_genuine_term_near_the_threshold() {
    use kinestat::units::um;
    // Rows 1 and 2 parallel but for 4e-4: minor(1, 2) = 4e-4, squared 1.6e-7, 2e-8 of the
    // largest term (minor(0, 1)² ≈ 7.7).
    let numbers = [[0.7, -1.3], [1.0, 2.1], [1.0, 2.1 + 4e-4]];
    let a = MixedRows::from_si_rows(numbers);
    let powers = LengthPowers::of_det_jtj(&a).unwrap();
    assert_eq!(powers.powers(), vec![-2, 0, 2], "{powers}");
    let largest = powers
        .terms
        .iter()
        .map(|(_, c)| c.abs())
        .fold(0.0, f64::max);
    let small = minor(&numbers, 1, 2).powi(2);
    assert!(small < 1e-6 * largest && small > 1e-9 * largest);
    let det = det_in(&a, um);
    assert!((powers.value_in(um) - det).abs() <= 1e-6 * det.abs());
}

/// The smallest fits: a line in one variable (two unknowns) and a plane in two (three), given
/// exactly by their coefficients — the fit must have at least as many samples as unknowns
/// however few those are.
#[test]
fn fit_polynomial_recovers_a_line_and_a_plane() {
    let line = fit_polynomial(&["x"], 1, |x| 2.0 + 3.0 * x[0]).unwrap();
    assert!((coefficient(&line, &[0]) - 2.0).abs() < 1e-12);
    assert!((coefficient(&line, &[1]) - 3.0).abs() < 1e-12);
    let plane = fit_polynomial(&["x", "y"], 1, |x| -1.0 + 0.5 * x[0] + 4.0 * x[1]).unwrap();
    assert!((coefficient(&plane, &[0, 0]) + 1.0).abs() < 1e-12);
    assert!((coefficient(&plane, &[1, 0]) - 0.5).abs() < 1e-12);
    assert!((coefficient(&plane, &[0, 1]) - 4.0).abs() < 1e-12);
}

/// A function that is not a polynomial of the degree asked for is refused, not fitted:
/// `exp` is no quadratic, and a cubic is no quadratic either.
#[test]
fn fit_polynomial_refuses_what_is_not_a_polynomial_of_that_degree() {
    assert!(fit_polynomial(&["x"], 2, |x| x[0].exp()).is_err());
    assert!(fit_polynomial(&["x", "y"], 2, |x| x[0] * x[0] * x[1]).is_err());
    assert!(fit_polynomial(&["x", "y"], 3, |x| x[0] * x[0] * x[1]).is_ok());
}

/// Whether `f` is a polynomial does not depend on its size: a cubic scaled by 1e-6 or 1e6 is
/// fitted, its coefficients scaled alike, and `exp` scaled either way is still refused (the
/// residual is judged relative to the samples).
#[test]
fn fit_polynomial_verdict_does_not_depend_on_the_size_of_the_function() {
    for scale in [1e-6, 1.0, 1e6] {
        let cubic = fit_polynomial(&["x"], 3, |x| scale * (1.0 - 2.0 * x[0] + x[0].powi(3)))
            .unwrap_or_else(|e| panic!("scale {scale}: {e}"));
        for (e, c) in [([0], 1.0), ([1], -2.0), ([2], 0.0), ([3], 1.0)] {
            assert!(
                (coefficient(&cubic, &e) - scale * c).abs() < 1e-9 * scale,
                "scale {scale}: {cubic:?}"
            );
        }
        assert!(
            fit_polynomial(&["x"], 3, |x| scale * x[0].exp()).is_err(),
            "exp at scale {scale} fitted as a cubic"
        );
    }
}
