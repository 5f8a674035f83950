//! Numerical accuracy of the weighted generalized inverse and of the decouple analysis
//! (issue 7, item 4), at every catalogue arm, random configurations, and unit systems from
//! micrometres to kilometres.
//!
//! **The accuracy statement.** For `X = J#` (eq. 1.79–1.81) computed by `weighted_inverse`,
//! with `κ` the ratio of the largest to the smallest weighted singular value (the
//! unit-invariant condition number, from `weighted_svd`) and `ε` = 2.2e-16:
//!
//! - the four Penrose conditions hold to `c κ ε` relative, measured in the metrics' own
//!   coordinates `J̄ = D_v J D_q⁻¹`, `X̄ = D_q X D_v⁻¹` (`D = diag(√mᵢᵢ)` of the diagonal
//!   metrics): `‖J̄X̄J̄ − J̄‖ ≤ c κ ε ‖J̄‖`, `‖X̄J̄X̄ − X̄‖ ≤ c κ ε ‖X̄‖`, and `J̄X̄`, `X̄J̄`
//!   symmetric to `c κ ε` (conditions 3–4 in weighted form: `M_v J X`, `M_q X J` symmetric);
//! - the answer does not depend on the unit system: `J#` computed from the numbers of `J` and
//!   the metrics in µm, mm, cm or km is `J#` in those units, to `c κ ε` in the same norm;
//!
//! with `c = 32`. These norms are dimensionless and the same in every unit system (a plain
//! Frobenius norm of a twist Jacobian adds metres to radians). Measured worst case over 20
//! arms × 20 configurations × 2 frames × 5 unit systems: 5.6 κε (Panda, PUMA 560), and on
//! the singular sweeps 12.3 κε up to κ = 1.2e10, with metric weights from 1e-8 to 1e8
//! 0.16 κε. Before the Newton–Schulz step of the fast
//! path (`src/inverse.rs`), the normal equations of eq. 4.7/4.8 gave up to 389 κε (≈ 0.8 κ²ε,
//! P50 at κ = 5e3): this test found it.

use kinestat::catalogue::{self, CesarParameters, GeneralRrrParameters};
use kinestat::catalogue::{Puma560, Scara};
use kinestat::chain::{Jacobian, SerialChain};
use kinestat::dimension::{Mass, MomentOfInertia};
use kinestat::frame::{Frame, TwistTransform};
use kinestat::robot::Base;
use kinestat::robot::Robot;
use kinestat::robot::{JointPositions, Joints};
use kinestat::screw::TwistShape;
use kinestat::typelevel::{Size, VectorStorage};
use kinestat::units::{m, rad, UnitSystem};
use kinestat::{Metric, Shape};
use nalgebra::{DMatrix, Rotation3, Vector3};

/// The constant `c` of the accuracy statement.
const C: f64 = 32.0;

/// Length units from 1 µm to 1 km.
const LENGTH_UNITS: [f64; 5] = [1e-6, 1e-3, 1e-2, 1.0, 1e3];

/// A reproducible stream of numbers in [−1, 1) (xorshift64*).
struct Random(u64);

impl Random {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let bits = self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11;
        bits as f64 / (1u64 << 52) as f64 - 1.0
    }
}

fn dmatrix<K: kinestat::Dimension, R: Shape, C2: Shape>(
    a: &kinestat::Matrix<K, R, C2>,
) -> DMatrix<f64> {
    DMatrix::from_fn(R::LEN, C2::LEN, |i, j| a.get_si(i, j).unwrap_or(f64::NAN))
}

/// The numbers of `a` in the unit system `sys`.
fn numbers_in<K: kinestat::Dimension, R: Shape, C2: Shape>(
    a: &kinestat::Matrix<K, R, C2>,
    sys: &UnitSystem,
) -> DMatrix<f64> {
    dmatrix(&kinestat::Matrix::<K, R, C2>::from_si(a.numbers_in(sys)))
}

/// `D = diag(√m_ii)` of a diagonal metric: `D x` is dimensionless.
fn weights(metric: &DMatrix<f64>) -> DMatrix<f64> {
    DMatrix::from_diagonal(&metric.diagonal().map(f64::sqrt))
}

fn inverse(d: &DMatrix<f64>) -> DMatrix<f64> {
    DMatrix::from_diagonal(&d.diagonal().map(f64::recip))
}

/// The relative residuals of the four Penrose conditions of `X = A#` with diagonal metrics
/// `M_v`, `M_q`, in the weighted (dimensionless, unit-invariant) coordinates
/// `Ā = D_v A D_q⁻¹`, `X̄ = D_q X D_v⁻¹` (Frobenius norms).
fn penrose(a: &DMatrix<f64>, x: &DMatrix<f64>, mv: &DMatrix<f64>, mq: &DMatrix<f64>) -> [f64; 4] {
    let (dv, dq) = (weights(mv), weights(mq));
    let a = &dv * a * inverse(&dq);
    let x = &dq * x * inverse(&dv);
    let (ax, xa) = (&a * &x, &x * &a);
    [
        (&ax * &a - &a).norm() / a.norm(),
        (&xa * &x - &x).norm() / x.norm(),
        (&ax - ax.transpose()).norm() / ax.norm().max(1.0),
        (&xa - xa.transpose()).norm() / xa.norm().max(1.0),
    ]
}

/// The largest residual over the Penrose conditions and the unit systems, in units of `κ ε`,
/// for one Jacobian with random diagonal metrics (asserted `≤ c`), and `κ`.
fn check<J: Robot, F: Frame>(name: &str, j: &Jacobian<J, F>, random: &mut Random) -> (f64, f64) {
    check_with_spread(name, j, random, 1.0)
}

/// [`check`] with metric weights `10^(spread · r)`, `r` uniform in [−1, 1).
fn check_with_spread<J: Robot, F: Frame>(
    name: &str,
    j: &Jacobian<J, F>,
    random: &mut Random,
    spread: f64,
) -> (f64, f64) {
    let n = <Joints<J> as Shape>::LEN;
    let weight = |r: &mut Random| 10f64.powf(spread * r.next());
    let mv =
        Metric::<Mass, TwistShape<F>>::from_diagonal_si(core::array::from_fn(|_| weight(random)))
            .unwrap();
    let mq = Metric::<MomentOfInertia, Joints<J>>::from_diagonal_si(
        <<Joints<J> as Shape>::Len as Size>::array_from_fn(|_| weight(random)),
    )
    .unwrap();
    let x = j.weighted_inverse(&mv, &mq).unwrap();
    let sigma2 = j.weighted_svd(&mv, &mq).unwrap().singular_values_squared;
    let rank = sigma2.len().min(n).min(6);
    let kappa = (sigma2[0].si() / sigma2[rank - 1].si()).sqrt();
    let tolerance = kappa * f64::EPSILON;

    let (a, xs) = (dmatrix(j), dmatrix(&x));
    let (mvs, mqs) = (dmatrix(mv.matrix()), dmatrix(mq.matrix()));
    let penrose = penrose(&a, &xs, &mvs, &mqs).map(|p| p / tolerance);
    let mut worst = penrose.into_iter().fold(0.0, f64::max);

    // The same physical problem with its numbers in other units.
    for length in LENGTH_UNITS {
        let sys = UnitSystem::from_base_factors([length, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0]);
        let j2 = Jacobian::<J, F>::from_si(j.numbers_in(&sys));
        let mv2 = Metric::<Mass, TwistShape<F>>::from_si(mv.matrix().numbers_in(&sys)).unwrap();
        let mq2 =
            Metric::<MomentOfInertia, Joints<J>>::from_si(mq.matrix().numbers_in(&sys)).unwrap();
        let x2 = dmatrix(&j2.weighted_inverse(&mv2, &mq2).unwrap());
        let expected = numbers_in(&x, &sys);
        let (dv, dq) = (
            weights(&dmatrix(mv2.matrix())),
            weights(&dmatrix(mq2.matrix())),
        );
        let weighted = |x: &DMatrix<f64>| (&dq * x * inverse(&dv)).norm();
        let drift = weighted(&(&x2 - &expected)) / weighted(&expected) / tolerance;
        worst = worst.max(drift);
    }
    assert!(
        worst <= C,
        "{name}: residual {worst:.1} κε (Penrose 1–4: {penrose:.1?}; κ = {kappa:.3e}) exceeds {C} κε"
    );
    (worst, kappa)
}

/// Random configurations of one arm; returns the largest ratio seen.
fn arm<J: Robot>(name: &str, chain: &SerialChain<J>, random: &mut Random) -> f64 {
    let n = <Joints<J> as Shape>::LEN;
    let mut worst: f64 = 0.0;
    for _ in 0..20 {
        let q: Vec<f64> = (0..n).map(|_| 3.0 * random.next()).collect();
        let q = JointPositions::<J>::from_si(VectorStorage::from_slice(&q));
        let j0 = chain.jacobian::<0>(&q).unwrap();
        worst = worst.max(check(name, &j0, random).0);
        // And in a general frame (translated and turned): G changes κ's numbers, not its value.
        let g = TwistTransform::<Base<J>, General>::new(
            Rotation3::from_euler_angles(0.3, -0.2, 0.5),
            Vector3::new(0.31, -0.47, 0.23),
        );
        worst = worst.max(check(name, &j0.expressed_in(&g), random).0);
    }
    worst
}

kinestat::frame!(
    /// A frame in general position.
    General
);

#[test]
fn weighted_inverse_meets_its_accuracy_statement_at_every_catalogue_arm() {
    let mut random = Random(0x5eed_1995);
    let (a1, a2) = (0.7 * m, 0.45 * m);
    let mut report = Vec::new();
    macro_rules! arms {
        ($($name:literal => $chain:expr),* $(,)?) => {
            $(report.push(($name, arm($name, &$chain, &mut random)));)*
        };
    }
    arms! {
        "PR virtual" => catalogue::pr_virtual(0.3 * m).unwrap(),
        "planar RRR" => catalogue::planar_rrr(a1, a2).unwrap(),
        "non-planar RRR" => catalogue::nonplanar_rrr(a1, a2, 0.2 * m).unwrap(),
        "general RRR" => catalogue::general_rrr(GeneralRrrParameters {
            d: [0.1 * m, 0.25 * m, 0.05 * m],
            a: [0.3 * m, a2, 0.2 * m],
            alpha: [0.6 * rad, 1.1 * rad, -0.4 * rad],
        }).unwrap(),
        "PPP" => catalogue::ppp().unwrap(),
        "SAR" => catalogue::sar().unwrap(),
        "RPR" => catalogue::rpr().unwrap(),
        "SCARA" => catalogue::scara(a1, a2).unwrap(),
        "RRRP-2" => catalogue::rrrp2(a1, a2).unwrap(),
        "RRRP-3" => catalogue::rrrp3(a1, a2).unwrap(),
        "P50" => catalogue::ge_p50(a1, a2).unwrap(),
        "PUMA 560" => catalogue::puma560(),
        "UR5" => catalogue::ur5(),
        "7R anthropomorphic" => catalogue::anthropomorphic_7r(a1, a2).unwrap(),
        "PUMA-260+1" => catalogue::puma260_plus_1(a1, 0.12 * m, a2).unwrap(),
        "CESAR" => catalogue::cesar(CesarParameters::default()).unwrap(),
        "K-1207" => catalogue::k1207([0.1 * m; 6], 0.3 * m, 0.3 * m).unwrap(),
        "3P-4R" => catalogue::p3r4_spherical_wrist().unwrap(),
        "GP66+1" => catalogue::gp66_plus_1(a1, a2).unwrap(),
        "Panda" => catalogue::panda(),
    }
    for (name, worst) in &report {
        println!("{name:>20}: worst residual {worst:.2} κε");
    }
}

/// Towards singular configurations — the PUMA 560's wrist (θ₅ = δ → 0) and the SCARA's
/// elbow (θ₂ = δ → 0) — κ grows like 1/δ and the statement holds with the same `c` up to
/// κ ≈ 1e10, across the fast path and the SVD path (which takes over when the equilibrated
/// Gram matrix's condition exceeds 1e8). At κ ≳ 1e10 the rank tolerance (1e-10) truncates:
/// that is the singular case of `tests/robustness.rs`.
#[test]
fn accuracy_holds_approaching_singular_configurations() {
    let mut random = Random(0x0123_4567);
    let puma = catalogue::puma560();
    let scara = catalogue::scara(0.7 * m, 0.45 * m).unwrap();
    let (mut largest_kappa, mut worst): (f64, f64) = (0.0, 0.0);
    for k in 1..=9 {
        let delta = 10f64.powi(-k);
        let wrist = JointPositions::<Puma560>::from_si_array([0.3, -0.6, 0.4, 0.8, delta, 0.2]);
        let elbow = JointPositions::<Scara>::from_si_array([0.3, delta, 0.4, 0.1]);
        for (w, kappa) in [
            check(
                "PUMA wrist",
                &puma.jacobian::<0>(&wrist).unwrap(),
                &mut random,
            ),
            check(
                "SCARA elbow",
                &scara.jacobian::<0>(&elbow).unwrap(),
                &mut random,
            ),
        ] {
            worst = worst.max(w);
            largest_kappa = largest_kappa.max(kappa);
        }
    }
    println!("singular sweeps: worst residual {worst:.2} κε up to κ = {largest_kappa:.2e}");
    assert!(
        largest_kappa > 1e8,
        "the sweep reached only κ = {largest_kappa:.2e}"
    );
}

/// The decouple analysis across unit systems (µm to km): the arm's numbers in each unit
/// give the same class of decouple set, its geometry in that unit to 1e-9 relative (of the
/// arm's size), and the `J†` witness the same verdict, in frame 0 and in a general frame —
/// at 3 random configurations of each of the 21 catalogue arms.
#[test]
fn decouple_analysis_is_the_same_in_every_unit_system() {
    use kinestat::analysis::{decouple_set, pseudo_inverse_witness, DecoupleSet};
    fn geometry(set: &DecoupleSet) -> Vec<f64> {
        match *set {
            DecoupleSet::Everywhere | DecoupleSet::Nowhere => vec![],
            DecoupleSet::Point(p) => p.to_vec(),
            DecoupleSet::Line { point, direction } => [point, direction].concat(),
            DecoupleSet::Plane { point, normal } => [point, normal].concat(),
        }
    }
    fn same_set(a: &DecoupleSet, b: &DecoupleSet, length: f64, size: f64) -> bool {
        if a.class() != b.class() {
            return false;
        }
        // A line's or plane's point is any point of it: compare memberships instead.
        match (*a, *b) {
            (DecoupleSet::Point(p), DecoupleSet::Point(q)) => {
                (0..3).all(|i| (p[i] / length - q[i]).abs() <= 1e-9 * size / length)
            }
            (DecoupleSet::Line { point, direction }, _)
            | (
                DecoupleSet::Plane {
                    point,
                    normal: direction,
                },
                _,
            ) => {
                let scaled = |x: [f64; 3]| x.map(|v| v / length);
                let g = geometry(b);
                let d = [g[3], g[4], g[5]];
                let parallel =
                    (direction[0] * d[0] + direction[1] * d[1] + direction[2] * d[2]).abs();
                b.contains(scaled(point), 1e-9 * size / length) && (parallel - 1.0).abs() < 1e-9
            }
            _ => true,
        }
    }
    fn arm<J: Robot>(name: &str, chain: &SerialChain<J>, random: &mut Random) {
        let n = <Joints<J> as Shape>::LEN;
        for _ in 0..3 {
            let values: Vec<f64> = (0..n).map(|_| 3.0 * random.next()).collect();
            let q = JointPositions::<J>::from_si(VectorStorage::from_slice(&values));
            let j0 = chain.jacobian::<0>(&q).unwrap();
            let g = TwistTransform::<Base<J>, General>::new(
                Rotation3::from_euler_angles(0.3, -0.2, 0.5),
                Vector3::new(0.31, -0.47, 0.23),
            );
            let jg = j0.expressed_in(&g);
            let size = chain
                .rows()
                .iter()
                .map(|r| r.a.si().abs() + r.d.si().abs())
                .sum::<f64>();
            let reference = (
                decouple_set(&j0).unwrap(),
                pseudo_inverse_witness(&jg).is_ok(),
            );
            for length in LENGTH_UNITS {
                let sys = UnitSystem::from_base_factors([length, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0]);
                let j0s = Jacobian::<J, Base<J>>::from_si(j0.numbers_in(&sys));
                let jgs = Jacobian::<J, General>::from_si(jg.numbers_in(&sys));
                let set = decouple_set(&j0s).unwrap();
                assert!(
                    same_set(&reference.0, &set, length, size),
                    "{name} at {values:?}, lengths in {length} m: {set} against {} in m",
                    reference.0
                );
                assert_eq!(
                    pseudo_inverse_witness(&jgs).is_ok(),
                    reference.1,
                    "{name}, lengths in {length} m: the J† witness changed"
                );
            }
        }
    }
    let mut random = Random(0xdec0_0e1e);
    let (a1, a2) = (0.7 * m, 0.45 * m);
    arm(
        "PR virtual",
        &catalogue::pr_virtual(0.3 * m).unwrap(),
        &mut random,
    );
    arm(
        "planar RRR",
        &catalogue::planar_rrr(a1, a2).unwrap(),
        &mut random,
    );
    arm(
        "non-planar RRR",
        &catalogue::nonplanar_rrr(a1, a2, 0.2 * m).unwrap(),
        &mut random,
    );
    arm("SAR", &catalogue::sar().unwrap(), &mut random);
    arm("RPR", &catalogue::rpr().unwrap(), &mut random);
    arm("SCARA", &catalogue::scara(a1, a2).unwrap(), &mut random);
    arm("RRRP-2", &catalogue::rrrp2(a1, a2).unwrap(), &mut random);
    arm("P50", &catalogue::ge_p50(a1, a2).unwrap(), &mut random);
    arm("PUMA 560", &catalogue::puma560(), &mut random);
    arm("Panda", &catalogue::panda(), &mut random);
    arm(
        "CESAR",
        &catalogue::cesar(CesarParameters::default()).unwrap(),
        &mut random,
    );
    arm(
        "general RRR",
        &catalogue::general_rrr(GeneralRrrParameters {
            d: [0.1 * m, 0.25 * m, 0.05 * m],
            a: [0.3 * m, a2, 0.2 * m],
            alpha: [0.6 * rad, 1.1 * rad, -0.4 * rad],
        })
        .unwrap(),
        &mut random,
    );
    arm("PPP", &catalogue::ppp().unwrap(), &mut random);
    arm("RRRP-3", &catalogue::rrrp3(a1, a2).unwrap(), &mut random);
    arm("UR5", &catalogue::ur5(), &mut random);
    arm(
        "7R anthropomorphic",
        &catalogue::anthropomorphic_7r(a1, a2).unwrap(),
        &mut random,
    );
    arm(
        "PUMA-260+1",
        &catalogue::puma260_plus_1(a1, 0.12 * m, a2).unwrap(),
        &mut random,
    );
    arm(
        "K-1207",
        &catalogue::k1207([0.1 * m; 6], 0.3 * m, 0.3 * m).unwrap(),
        &mut random,
    );
    arm(
        "3P-4R",
        &catalogue::p3r4_spherical_wrist().unwrap(),
        &mut random,
    );
    arm(
        "GP66+1",
        &catalogue::gp66_plus_1(a1, a2).unwrap(),
        &mut random,
    );
    arm(
        "spherical RRR",
        &catalogue::spherical_rrr().unwrap(),
        &mut random,
    );
}

/// Badly scaled metrics: weights from 1e-8 to 1e8 (a 1 g link next to a 100 t one, or
/// rotations weighted 1e16 times the translations). The statement holds with the same `c`,
/// `κ` now counting the weights; at the Panda and the PUMA 560, 20 configurations each.
#[test]
fn accuracy_holds_with_badly_scaled_metrics() {
    let mut random = Random(0xbad5_ca1e);
    let (puma, panda) = (catalogue::puma560(), catalogue::panda());
    let mut worst: f64 = 0.0;
    for _ in 0..20 {
        let q6: Vec<f64> = (0..6).map(|_| 3.0 * random.next()).collect();
        let q7: Vec<f64> = (0..7).map(|_| 3.0 * random.next()).collect();
        let j6 = puma
            .jacobian::<0>(&JointPositions::from_si(VectorStorage::from_slice(&q6)))
            .unwrap();
        let j7 = panda
            .jacobian::<0>(&JointPositions::from_si(VectorStorage::from_slice(&q7)))
            .unwrap();
        worst = worst.max(check_with_spread("PUMA 560", &j6, &mut random, 8.0).0);
        worst = worst.max(check_with_spread("Panda", &j7, &mut random, 8.0).0);
    }
    println!("badly scaled metrics: worst residual {worst:.2} κε");
}
