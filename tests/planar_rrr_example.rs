//! The planar RRR example of eq. 6.140–6.144: the pseudo-inverse answer changes when the
//! expressing frame is translated off the plane (`p_z ≠ 0`); the weighted generalized
//! inverse with the metric moved by congruence gives frame 2's answer in every frame.

use core::f64::consts::PI;

use kinestat::catalogue;
use kinestat::catalogue::PlanarRrr;
use kinestat::dimension::{Dimensionless, Mass};
use kinestat::frame::TwistTransform;
use kinestat::robot::Link;
use kinestat::robot::{JointPositions, Joints};
use kinestat::screw::{Twist, TwistShape};
use kinestat::units::m;
use kinestat::Metric;
use nalgebra::{Matrix3, Rotation3, SMatrix, SVector, Vector3};

kinestat::frame!(
    /// A frame translated from frame 2 by `p`.
    Translated
);

fn pinv_solve(j: &SMatrix<f64, 6, 3>, v: &SVector<f64, 6>) -> SVector<f64, 3> {
    let jtj: Matrix3<f64> = j.transpose() * j;
    jtj.try_inverse().unwrap() * j.transpose() * v
}

fn close(a: &[f64], b: &[f64], tol: f64) -> bool {
    a.iter()
        .zip(b)
        .all(|(x, y)| (x - y).abs() <= tol * (1.0 + y.abs()))
}

#[test]
fn pseudo_inverse_drifts_with_p_z_and_the_weighted_inverse_does_not() {
    // Eq. 6.141.
    let chain = catalogue::planar_rrr(1.0 * m, 1.0 * m).unwrap();
    let q = JointPositions::<PlanarRrr>::from_si_array([PI / 4.0, PI / 6.0, PI / 7.0]);
    let j2 = chain.jacobian::<2>(&q).unwrap();
    // Eq. 6.140: ²V = (1, 2, 3 m/s; 4, 5, 6 rad/s).
    let v2 = Twist::<Link<PlanarRrr, 2>>::from_si_array([1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);

    // Eq. 6.142, frame 2.
    let q2 = pinv_solve(j2.as_si(), v2.as_si());
    assert!(close(q2.as_slice(), &[2.0, -1.732, 5.732], 2e-4), "{q2}");
    let v_s2 = j2.as_si() * q2;
    assert!(
        close(v_s2.as_slice(), &[1.0, 2.0, 0.0, 0.0, 0.0, 6.0], 1e-9),
        "{v_s2}"
    );

    for (px, py, pz) in [(0.2, -0.4, 0.3), (-1.0, 0.5, -0.7), (0.0, 0.0, 2.0)] {
        // Eq. 4.21: ᵗJ = [[I, [p×]], [0, I]] ²J, p the position of o₂ seen from t.
        let g = TwistTransform::<Link<PlanarRrr, 2>, Translated>::new(
            Rotation3::identity(),
            Vector3::new(px, py, pz),
        );
        let jt = g * j2;
        let vt = g * v2;
        // Eq. 6.142, frame t: q̇ = q̇₂ + p_z (−10, 22.660, −12.660) per m.
        let qt = pinv_solve(jt.as_si(), vt.as_si());
        let expected = [2.0 - 10.0 * pz, -1.732 + 22.660 * pz, 5.732 - 12.660 * pz];
        assert!(close(qt.as_slice(), &expected, 3e-4), "p_z = {pz}: {qt}");
        // Eq. 6.143 (ERRATA: first entry 1 − 5 p_z): the twist it produces, back in frame 2.
        let v_st = g.inverse().as_si() * (jt.as_si() * qt);
        let expected = [1.0 - 5.0 * pz, 2.0 + 4.0 * pz, 0.0, 0.0, 0.0, 6.0];
        assert!(
            close(v_st.as_slice(), &expected, 1e-9),
            "p_z = {pz}: {v_st}"
        );

        // Eq. 6.144 with ERRATA: for V' = G V the metric is M' = G⁻ᵀ M G⁻¹. Frame 2's
        // pseudo-inverse is the weighted inverse with the identity metric there (eq. 4.26).
        let mv2 =
            Metric::<Mass, TwistShape<Link<PlanarRrr, 2>>>::from_diagonal_si([1.0; 6]).unwrap();
        let mvt = mv2.congruence(&g.inverse()).unwrap();
        let mq = Metric::<Dimensionless, Joints<PlanarRrr>>::identity();
        let q_sharp = jt.weighted_inverse(&mvt, &mq).unwrap() * vt;
        assert!(
            close(&q_sharp.to_si_array(), q2.as_slice(), 1e-10),
            "p_z = {pz}: {q_sharp}"
        );
        let q_left = jt.weighted_left_inverse(&mvt).unwrap() * vt; // eq. 4.8: no M_q needed
        assert!(close(&q_left.to_si_array(), q2.as_slice(), 1e-10));
    }
}
