//! Property tests of the dynamics' algebraic laws over random states and bodies:
//! `FD(ID(q̈)) = q̈`, `M(q)` symmetric positive definite and `ID` affine in `q̈` with it,
//! `q̇ᵀ M q̇ = 2 T` (the kinetic energy summed over links), and the spatial inertia's
//! congruence `I' (G V) = A (I V)` under any change of frame (eq. 1.84).

use kinestat::catalogue::{self, Panda};
use kinestat::dynamics::{Dynamics, Gravity};
use kinestat::frame::TwistTransform;
use kinestat::inertia::RigidBody;
use kinestat::robot::{JointAccelerations, JointForces, JointPositions, JointRates};
use kinestat::screw::Twist;
use kinestat::units::{kg, m, J};
use nalgebra::{Isometry3, Rotation3, Vector3};
use proptest::prelude::*;

kinestat::frame!(Body);
kinestat::frame!(Elsewhere);

fn state() -> impl Strategy<Value = ([f64; 7], [f64; 7], [f64; 7])> {
    (
        prop::array::uniform7(-3.0..3.0f64),
        prop::array::uniform7(-2.0..2.0f64),
        prop::array::uniform7(-5.0..5.0f64),
    )
}

fn body() -> impl Strategy<Value = RigidBody> {
    (
        0.1..20.0f64,
        prop::array::uniform3(-0.5..0.5f64),
        prop::array::uniform3(0.001..0.5f64),
        prop::array::uniform3(-3.2..3.2f64),
    )
        .prop_map(|(mass, c, principal, angles)| {
            RigidBody::new(mass * kg, [0.0 * m; 3], principal.map(|i| i * kg * m * m))
                .moved(&Isometry3::new(Vector3::from(c), Vector3::from(angles)))
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn forward_dynamics_inverts_inverse_dynamics((q, v, a) in state(), bodies in prop::array::uniform7(body())) {
        let arm = Dynamics::new(catalogue::panda(), &kinestat::inertia::Bodies::new(bodies), Gravity::standard()).unwrap();
        let q = JointPositions::<Panda>::from_si_array(q);
        let v = JointRates::<Panda>::from_si_array(v);
        let a = JointAccelerations::<Panda>::from_si_array(a);
        let tau = arm.inverse_dynamics(&q, &v, &a).unwrap();
        let back = arm.forward_dynamics(&q, &v, &tau).unwrap();
        let mass = arm.joint_inertia(&q).unwrap();
        // The error of solving with M is bounded by its condition number.
        let kappa = {
            let e = mass.matrix().as_si().symmetric_eigenvalues();
            e.max() / e.min()
        };
        prop_assert!((back - a).as_si().norm() <= 1e-13 * kappa * (1.0 + a.as_si().norm()));
        // M is symmetric, and ID is affine in q̈ with coefficient M.
        let mm = mass.matrix().as_si();
        prop_assert!((mm - mm.transpose()).norm() <= 1e-14 * mm.norm());
        let bias = arm.bias_forces(&q, &v).unwrap();
        let m_a: JointForces<Panda> = *mass.matrix() * a;
        prop_assert!((tau - bias - m_a).as_si().norm() <= 1e-10 * (1.0 + tau.as_si().norm()));
        // q̇ᵀ M q̇ is twice the kinetic energy summed over the links.
        let two_t = mass.norm_squared(&v).value_in(J);
        let t = arm.kinetic_energy(&q, &v).unwrap().value_in(J);
        prop_assert!((two_t - 2.0 * t).abs() <= 1e-11 * (1.0 + two_t));
    }

    #[test]
    fn spatial_inertia_moves_by_congruence(b in body(), angles in prop::array::uniform3(-3.2..3.2f64),
                                           offset in prop::array::uniform3(-2.0..2.0f64),
                                           twist in prop::array::uniform6(-1.0..1.0f64)) {
        let inertia = b.spatial_inertia::<Body>();
        let g = TwistTransform::<Body, Elsewhere>::new(
            Rotation3::from_euler_angles(angles[0], angles[1], angles[2]),
            Vector3::from(offset),
        );
        let moved = inertia.expressed_in(&g);
        let v = Twist::<Body>::from_si_array(twist);
        // Momentum is a force screw: it moves by A = G⁻ᵀ.
        let lhs = moved * (g * v);
        let rhs = g.wrench_transform() * (inertia * v);
        prop_assert!((lhs - rhs).as_si().norm() <= 1e-12 * (1.0 + rhs.as_si().norm()));
        // Kinetic energy is a scalar: the same in both frames.
        let t1 = inertia.kinetic_energy(&v).value_in(J);
        let t2 = moved.kinetic_energy(&(g * v)).value_in(J);
        prop_assert!((t1 - t2).abs() <= 1e-12 * (1.0 + t1.abs()));
        // And the composite of a body with itself is twice it.
        let double = inertia + inertia;
        prop_assert!(((double * v) - (inertia * v) * 2.0).as_si().norm() <= 1e-12 * (1.0 + rhs.as_si().norm()));
    }
}
