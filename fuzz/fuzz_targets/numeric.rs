//! The numeric entry points with arbitrary `f64` input (NaN, ±∞, subnormals, 1e±300):
//! never a panic; an answer given for finite input is finite. Linear algebra (`J#`, the
//! damped inverse, the weighted SVD, filters, subspaces, eigen-decompositions), chains, the
//! dynamics of the Panda, the run-time analysis of a DH table and the inverse kinematics.
#![no_main]

use kinestat::analysis::{decouple_set, manipulability, pseudo_inverse_witness, LengthPowers};
use kinestat::chain::{Convention, DhRow, Jacobian, SerialChain};
use kinestat::dimension::{Dimensionless, Mass};
use kinestat::joint::JointKind;
use kinestat::robot::Base;
use kinestat::robot::{JointPositions, Joints};
use kinestat::screw::TwistShape;
use kinestat::units::{m, rad};
use kinestat::{Matrix, Metric, Quantity};
use libfuzzer_sys::fuzz_target;

// Robots of these joint lists, for the typed chains below.
kinestat::robot!(Rrr: kinestat::joint::Rrr);
kinestat::robot!(Rrrp: kinestat::joint::Rrrp);
kinestat::robot!(R6: kinestat::joint::R6);

/// The input read as little-endian `f64`s, repeated to fill `N`.
fn numbers<const N: usize>(data: &[u8], skip: usize) -> [f64; N] {
    let all: Vec<f64> = data
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
        .collect();
    core::array::from_fn(|i| {
        if all.is_empty() {
            0.0
        } else {
            all[(i + skip) % all.len()]
        }
    })
}

fn rows<const R: usize, const C: usize>(x: [f64; 64], offset: usize) -> [[f64; C]; R] {
    core::array::from_fn(|i| core::array::from_fn(|j| x[(offset + i * C + j) % 64]))
}

fuzz_target!(|data: &[u8]| {
    let x: [f64; 64] = numbers(data, 0);
    let finite = x.iter().all(|v| v.is_finite());

    // A Jacobian of an R-R-R-P arm, a twist metric and a joint metric from the numbers.
    let j = Jacobian::<Rrrp, Base<Rrrp>>::from_si_rows(rows::<6, 4>(x, 0));
    let mv = Metric::<Mass, TwistShape<Base<Rrrp>>>::from_si(nalgebra::SMatrix::from_fn(|i, k| {
        x[(24 + 6 * i.min(k) + i.max(k)) % 64]
    }));
    let mq = Metric::<Dimensionless, Joints<Rrrp>>::from_diagonal_si([x[60], x[61], x[62], x[63]]);
    if let (Ok(mv), Ok(mq)) = (&mv, &mq) {
        if let Ok(inverse) = j.weighted_inverse(mv, mq) {
            assert!(inverse.check_finite().is_ok() || !finite);
        }
        let _ = j.kinestatic_filters(mv, mq);
        if let Ok(svd) = j.weighted_svd(mv, mq) {
            let finite_values = svd
                .singular_values_squared
                .iter()
                .all(|s| s.si().is_finite());
            assert!(finite_values || !finite);
            // The product of the σ² is its value or an error; its logarithm a number.
            let w = svd.manipulability_squared();
            assert!(!w.ln().is_nan() || !finite);
            if let Ok(v) = w.value() {
                assert!(v.is_finite() && v >= 0.0);
            }
            for i in 0..5 {
                if let Ok((a, b)) = svd.principal_axis(i, Quantity::<Dimensionless>::from_si(x[5]))
                {
                    assert!(a
                        .as_si()
                        .iter()
                        .chain(b.as_si().iter())
                        .all(|v| v.is_finite()));
                }
            }
        }
        if let Ok(damped) = j.damped_inverse(mv, mq, Quantity::from_si(x[59])) {
            assert!(damped.check_finite().is_ok() || !finite);
        }
    }
    let _ = j.subspaces();
    let _ = j.rank();
    let _ = decouple_set(&j);
    let _ = kinestat::decomposition::decompose(&j);
    let _ = pseudo_inverse_witness(&j);
    let _ = manipulability(&j);
    let _ = LengthPowers::of_det_jtj(&j);
    // A squarable matrix (rows and columns in the same units): eigen-decompositions.
    let a = Matrix::<Dimensionless, Joints<Rrr>, Joints<Rrr>>::from_si_rows(rows::<3, 3>(x, 3));
    // Answers of finite input are finite, and a determinant is 0 or a normal number (never
    // a quiet underflow): the scale-aware kernels of issue 27.
    let normal = |v: f64| v == 0.0 || (v.is_finite() && v.abs() >= f64::MIN_POSITIVE);
    if let Ok(eig) = a.symmetric_eigen() {
        assert!(eig.values.as_si().iter().all(|v| v.is_finite()));
    }
    if let Ok(values) = a.eigenvalues() {
        assert!(values
            .iter()
            .all(|z| z.re.si().is_finite() && z.im.si().is_finite()));
    }
    if let Ok(inverse) = a.try_inverse() {
        assert!(inverse.check_finite().is_ok());
    }
    if let Ok(det) = a.determinant() {
        assert!(normal(det.si()));
    }
    if let Ok(cholesky) = a.transpose_mul_self().cholesky() {
        if let Ok(det) = cholesky.determinant() {
            assert!(normal(det.si()) && det.si() >= 0.0);
        }
    }
    let v =
        kinestat::Vector::<kinestat::dimension::Length, kinestat::UniformShape<3>>::from_si_array(
            [x[3], x[4], x[5]],
        );
    if v.is_finite() {
        // |v| ≤ √3 max|vᵢ| is always an f64: it must be one, and no smaller than max|vᵢ|.
        let norm = v.norm().si();
        let largest = x[3].abs().max(x[4].abs()).max(x[5].abs());
        assert!(norm.is_finite() && norm >= largest * (1.0 - 1e-15));
    }
    let square = Jacobian::<R6, Base<R6>>::from_si_rows(rows::<6, 6>(x, 7));
    let _ = square.try_inverse();
    let _ = square.unit_consistent_inverse();
    let _ = square.determinant();
    let _ = decouple_set(&square);
    let _ = kinestat::decomposition::decompose(&square);
    let _ = pseudo_inverse_witness(&square);

    // A DH table from the numbers; its Jacobian at joint values from the numbers.
    let table: [DhRow; 4] = core::array::from_fn(|i| {
        let kind = if i == 3 {
            JointKind::Prismatic
        } else {
            JointKind::Revolute
        };
        DhRow {
            kind,
            d: x[4 * i] * m,
            a: x[4 * i + 1] * m,
            theta: x[4 * i + 2] * rad,
            alpha: x[4 * i + 3] * rad,
        }
    });
    for convention in [Convention::Standard, Convention::Modified] {
        if let Ok(chain) = SerialChain::<Rrrp>::new(convention, table) {
            let q = JointPositions::<Rrrp>::from_si_array([x[16], x[17], x[18], x[19]]);
            let _ = chain.forward_kinematics(&q);
            let _ = chain.jacobian::<0>(&q);
            let _ = chain.jacobian::<2>(&q);
            let _ = chain.link_jacobian(9, &q);
            let _ = chain.screw_system_class(&q);
            // The run-time analysis of the same table.
            let dh = kinestat::table::DhTable::from(&chain);
            let _ = kinestat::runtime::analyse_table(&dh, &[x[16], x[17], x[18], x[19]]);
            // Inverse kinematics of the arbitrary table towards an arbitrary pose, from an
            // arbitrary seed: an answer is finite, within the limits and within tolerance.
            use kinestat::ik::{IkError, IkOptions, Target};
            use kinestat::nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
            let goal = Isometry3::from_parts(
                Translation3::new(x[20], x[21], x[22]),
                UnitQuaternion::from_scaled_axis(Vector3::new(x[23], x[24], x[25])),
            );
            let options = IkOptions::<Rrrp>::default().budget(None).attempts(3);
            match chain.inverse_kinematics(
                &Target::<kinestat::robot::Tool<Rrrp>>::pose(&goal),
                &q,
                &options,
            ) {
                Ok(s) => {
                    assert!(s.joints.as_si_slice().iter().all(|v| v.is_finite()));
                    assert!(chain.limits().contains(&s.joints));
                    assert!(s.position_error.si() <= 1e-5 && s.orientation_error.si() <= 1e-5);
                }
                Err(IkError::NotReached(best)) => {
                    assert!(best.joints.as_si_slice().iter().all(|v| v.is_finite()));
                }
                Err(_) => {}
            }
        }
    }

    // The Panda's dynamics at joint values, rates, accelerations and torques from the numbers:
    // an answer for finite input is finite (an overflow is an error).
    use kinestat::catalogue::{self, Panda};
    use kinestat::dynamics::{Dynamics, Gravity};
    use kinestat::robot::{JointAccelerations, JointForces, JointRates};
    if let Ok(panda) = Dynamics::new(
        catalogue::panda(),
        &catalogue::panda_bodies(),
        Gravity::standard(),
    ) {
        let q = JointPositions::<Panda>::from_si_array(core::array::from_fn(|i| x[20 + i]));
        let q_dot = JointRates::<Panda>::from_si_array(core::array::from_fn(|i| x[27 + i]));
        let q_ddot =
            JointAccelerations::<Panda>::from_si_array(core::array::from_fn(|i| x[34 + i]));
        let tau = JointForces::<Panda>::from_si_array(core::array::from_fn(|i| x[41 + i]));
        let finite_vector = |v: &[f64]| v.iter().all(|v| v.is_finite());
        if let Ok(t) = panda.inverse_dynamics(&q, &q_dot, &q_ddot) {
            assert!(finite_vector(t.as_si().as_slice()));
        }
        if let Ok(a) = panda.forward_dynamics(&q, &q_dot, &tau) {
            assert!(finite_vector(a.as_si().as_slice()));
        }
        if let Ok(e) = panda.kinetic_energy(&q, &q_dot) {
            assert!(e.si().is_finite());
        }
        if let Ok(inertia) = panda.joint_inertia(&q) {
            assert!(finite_vector(inertia.matrix().as_si().as_slice()));
        }
        if let Ok(j) = panda.kinematics().jacobian_tool(&q) {
            let _ = panda.task_inertia(&q, &j);
        }
        // Without gravity the rates' time unit is rescaled where an answer leaves the range:
        // an answer is finite and, if not 0, a normal number.
        if let Ok(free) = panda.with_gravity(Gravity::none()) {
            let fine = |v: &[f64]| {
                let largest = v.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
                v.iter().all(|x| x.is_finite()) && (largest == 0.0 || largest >= f64::MIN_POSITIVE)
            };
            if let Ok(h) = free.coriolis_forces(&q, &q_dot) {
                assert!(fine(h.as_si().as_slice()));
            }
            if let Ok(a) = free.forward_dynamics(&q, &q_dot, &tau) {
                assert!(fine(a.as_si().as_slice()));
            }
            if let Ok(e) = free.kinetic_energy(&q, &q_dot) {
                assert!(fine(&[e.si()]));
            }
        }
    }
    // Bodies from the numbers: out of the documented range they are refused, in it every
    // answer is finite.
    let body = |k: usize| {
        kinestat::inertia::RigidBody::new(
            Quantity::from_si(x[(48 + k) % 64].abs()),
            [
                Quantity::from_si(x[(50 + k) % 64]),
                Quantity::from_si(x[(51 + k) % 64]),
                Quantity::from_si(0.0),
            ],
            [Quantity::from_si(x[(53 + k) % 64].abs()); 3],
        )
    };
    let bodies: [kinestat::inertia::RigidBody; 7] = core::array::from_fn(body);
    if let Ok(arm) = Dynamics::new(
        catalogue::panda(),
        &kinestat::inertia::Bodies::new(bodies),
        Gravity::standard(),
    ) {
        let q = JointPositions::<Panda>::from_si_array(core::array::from_fn(|i| x[20 + i]));
        let q_dot = JointRates::<Panda>::from_si_array(core::array::from_fn(|i| x[27 + i]));
        if let Ok(t) = arm.bias_forces(&q, &q_dot) {
            assert!(t.as_si().iter().all(|v| v.is_finite()));
        }
        if let Ok(e) = arm.potential_energy(&q) {
            assert!(e.si().is_finite());
        }
    }
});
