//! Generic code as a downstream user writes it: one function for any units spaces, with the
//! short set of bounds the README lists (`Dimension` for scales, `Shape` for shapes, `Robot`
//! and `Frame` for arms) — no equality bounds, no `kinestat::typelevel`.

use kinestat::catalogue::{self, Panda, Scara};
use kinestat::chain::{Jacobian, JacobianDamping};
use kinestat::dimension::{
    Conductance, Dimensionless, Frequency, Mass, MomentOfInertia, Resistance,
};
use kinestat::dimension::{Quantity, Time};
use kinestat::frame::Frame;
use kinestat::robot::{Base, JointPositions, JointRates, Joints, Robot};
use kinestat::screw::{Twist, TwistShape};
use kinestat::units::{m, mA, ms, s, A, V};
use kinestat::Dimension;
use kinestat::{
    shape, Coordinates, Inv, LinalgError, Matrix, Metric, Prod, Shape, UniformShape, Vector,
};

/// Issue 11, item 8: an Euler step for any arm. `JointList` carries `rate × time = position`.
fn euler_step<R: Robot>(
    q: JointPositions<R>,
    q_dot: JointRates<R>,
    dt: Quantity<Time>,
) -> JointPositions<R> {
    q + q_dot * dt
}

/// Issue 11, item 9: the damped resolved-rate step `(JᵀM_vJ + λM_q)⁻¹JᵀM_vV` for any arm in any
/// frame, with the damping's dimension named once by `Damping`.
fn damped_resolved_rate_step<R: Robot, F: Frame, Kv: Dimension, Kq: Dimension>(
    j: &Jacobian<R, F>,
    desired: &Twist<F>,
    m_v: &Metric<Kv, TwistShape<F>>,
    m_q: &Metric<Kq, Joints<R>>,
    lambda: Quantity<JacobianDamping<R, Kv, Kq>>,
) -> Result<JointRates<R>, LinalgError> {
    Ok(j.damped_inverse(m_v, m_q, lambda)? * *desired)
}

/// Issue 11, item 9: weighted least squares `(AᵀWA)⁻¹AᵀWb` over any shapes.
fn weighted_least_squares<K, S, R, C, Kw>(
    a: &Matrix<K, R, C>,
    b: &Vector<S, R>,
    w: &Metric<Kw, R>,
) -> Result<Vector<Prod<Inv<K>, S>, C>, LinalgError>
where
    K: Dimension,
    S: Dimension,
    R: Shape,
    C: Shape,
    Kw: Dimension,
{
    Ok(a.weighted_left_inverse(w)? * *b)
}

/// Issue 11, item 9: a diagonal metric for a generic shape, without the storage machinery.
fn unit_diagonal<K: Dimension, U: Shape>() -> Result<Metric<K, U>, LinalgError> {
    Metric::from_diagonal_si_fn(|i| 1.0 + i as f64)
}

/// Issue 11, item 7: the sum of any number of twists of one frame.
fn total<F: Frame>(twists: &[Twist<F>]) -> Twist<F> {
    twists.iter().sum()
}

/// `x = A# u`, the least-`M_u`-squares, least-`M_x`-norm solution of `u = A x`, for any
/// units spaces.
fn weighted_solve<K, S, R, C, Ku, Kx>(
    a: &Matrix<K, R, C>,
    u: &Vector<S, R>,
    mu: &Metric<Ku, R>,
    mx: &Metric<Kx, C>,
) -> Result<Vector<Prod<Inv<K>, S>, C>, LinalgError>
where
    K: Dimension,
    S: Dimension,
    R: Shape,
    C: Shape,
    Ku: Dimension,
    Kx: Dimension,
{
    Ok(a.weighted_inverse(mu, mx)? * *u)
}

/// The residual `|u − A x|²_M` of a candidate solution, for any units spaces.
fn residual<K, S, R, C, Ku>(
    a: &Matrix<K, R, C>,
    x: &Vector<S, C>,
    u: &Vector<Prod<K, S>, R>,
    mu: &Metric<Ku, R>,
) -> f64
where
    K: Dimension,
    S: Dimension,
    R: Shape,
    C: Shape,
    Ku: Dimension,
{
    mu.norm_squared(&(*u - *a * *x)).si()
}

#[test]
fn generic_solve_for_the_polynomial_fit() {
    type Coefficients = shape![Dimensionless, Frequency, Prod<Frequency, Frequency>];
    let f = Matrix::<Dimensionless, UniformShape<3>, Coefficients>::from_si_rows([
        [1.0, 0.0, 0.0],
        [1.0, 1.0, 1.0],
        [1.0, 2.0, 4.0],
    ]);
    let y = Coordinates::from_components((3.0 * m, 4.0 * m, 5.0 * m));
    let mu = Metric::<Dimensionless, UniformShape<3>>::identity();
    let mx = Metric::<Mass, Coefficients>::from_diagonal_si([1.0, 1.0, 1.0]).unwrap();
    let x = weighted_solve(&f, &y, &mu, &mx).unwrap();
    assert!((x.get::<1>().value_in(m / s) - 1.0).abs() < 1e-12);
    assert!(residual(&f, &x, &y, &mu) < 1e-24);
}

#[test]
fn generic_solve_for_the_two_port() {
    type Inputs = shape![Dimensionless, Resistance];
    type Outputs = shape![Dimensionless, Conductance];
    let h = Matrix::<Resistance, Outputs, Inputs>::from_si_rows([[1e3, 2.5e-4], [50.0, 25e-6]]);
    let u = Coordinates::from_components((11.25e-3 * V, 0.625e-3 * A));
    let mu = Metric::<Resistance, Outputs>::from_diagonal_si([1.0, 1e6]).unwrap();
    let mx = Metric::<MomentOfInertia, Inputs>::from_diagonal_si([1.0, 1.0]).unwrap();
    let x = weighted_solve(&h, &u, &mu, &mx).unwrap();
    assert!((x.get::<0>().value_in(mA) - 0.01).abs() < 1e-12);
    assert!((x.get::<1>().value_in(V) - 5.0).abs() < 1e-9);
}

#[test]
fn a_generic_euler_step_integrates_joint_rates() {
    let q = JointPositions::<Scara>::from_si_array([0.1, 0.2, 0.3, 0.05]);
    let q_dot = JointRates::<Scara>::from_si_array([1.0, -2.0, 0.5, 0.1]);
    let next = euler_step(q, q_dot, 10.0 * ms);
    let expected = [0.11, 0.18, 0.305, 0.051];
    for (x, e) in next.to_si_array().iter().zip(expected) {
        assert!((x - e).abs() < 1e-15, "{x} vs {e}");
    }
}

#[test]
fn a_generic_damped_step_tends_to_the_weighted_inverse_and_shortens_the_step() {
    // The Panda (redundant: JᵀM_vJ is singular, so λ = 0 is refused and λ > 0 is not). With
    // a mass metric on twists (kg) and a moment-of-inertia metric on joint rates (kg·m²), the
    // damping of a Jacobian of scale m is dimensionless: m² · kg / (kg·m²).
    let arm = catalogue::panda();
    let q = JointPositions::<Panda>::from_si_array([0.3, -0.7, 0.5, -1.9, 0.4, 1.6, -0.8]);
    let j = arm.jacobian::<0>(&q).unwrap();
    let m_v = Metric::<kinestat::dimension::Mass, TwistShape<Base<Panda>>>::from_diagonal_si([
        2.0, 2.0, 2.0, 0.1, 0.1, 0.1,
    ])
    .unwrap();
    let m_q: Metric<MomentOfInertia, Joints<Panda>> = unit_diagonal().unwrap();
    let v = Twist::<Base<Panda>>::from_si_array([0.1, -0.05, 0.2, 0.0, 0.3, -0.1]);
    assert!(damped_resolved_rate_step(&j, &v, &m_v, &m_q, Quantity::from_si(0.0)).is_err());
    let exact = j.weighted_inverse(&m_v, &m_q).unwrap() * v;
    let mut previous = f64::INFINITY;
    for lambda in [1e-1, 1e-3, 1e-6, 1e-9] {
        let step =
            damped_resolved_rate_step(&j, &v, &m_v, &m_q, Quantity::from_si(lambda)).unwrap();
        let gap = (step - exact).as_si().norm() / exact.as_si().norm();
        // Tikhonov: the damped step is shorter in M_q and converges to J# V as λ → 0.
        assert!(m_q.norm_squared(&step) <= m_q.norm_squared(&exact));
        assert!(gap < previous, "λ = {lambda}: {gap} !< {previous}");
        previous = gap;
    }
    assert!(previous < 1e-6, "{previous}");
    // A negative damping is an error, not a panic.
    assert!(damped_resolved_rate_step(&j, &v, &m_v, &m_q, Quantity::from_si(-1.0)).is_err());
}

#[test]
fn generic_weighted_least_squares_fits_a_line_in_any_units() {
    // y = 3 m + 1 m/s · t, sampled with noise-free data at t = 0, 1, 2 s: F x = y.
    type Coefficients = shape![Dimensionless, Frequency];
    let f = Matrix::<Dimensionless, UniformShape<3>, Coefficients>::from_si_rows([
        [1.0, 0.0],
        [1.0, 1.0],
        [1.0, 2.0],
    ]);
    let y = Coordinates::from_components((3.0 * m, 4.0 * m, 5.0 * m));
    let w: Metric<Dimensionless, UniformShape<3>> = unit_diagonal().unwrap();
    let x = weighted_least_squares(&f, &y, &w).unwrap();
    assert!((x.get::<0>().value_in(m) - 3.0).abs() < 1e-12);
    assert!((x.get::<1>().value_in(m / s) - 1.0).abs() < 1e-12);
}

#[test]
fn twists_sum() {
    let a = Twist::<Base<Scara>>::from_si_array([1.0, 0.0, 0.0, 0.0, 0.0, 0.5]);
    let b = Twist::<Base<Scara>>::from_si_array([0.0, 2.0, 0.0, 0.1, 0.0, 0.0]);
    let sum: Twist<Base<Scara>> = vec![a, b, a].into_iter().sum();
    assert_eq!(sum.to_si_array(), [2.0, 2.0, 0.0, 0.1, 0.0, 1.0]);
    assert_eq!(total(&[a, b]), a + b);
    assert_eq!(total::<Base<Scara>>(&[]), Twist::zeros());
}

// ---------------------------------------------------------------------------------------------
// Issue 26: controllers generic over the robot, written as the physics reads. Products whose
// dimensions cancel (a gain in Hz times a rate error, `M q̈`, `Jᵀ J̄ᵀ`, `|q̇|²_M`) reduce to
// the joint quantity they are, because the joint list states that algebra once
// (`JointList`'s associated scales and their bounds) and `1 × D` is `D`.

use kinestat::chain::SerialChain;
use kinestat::dimension::{AngularAcceleration, Energy};
use kinestat::dynamics::{Dynamics, Gravity};
use kinestat::inertia::{Bodies, JointInertia, JointInertiaMatrix, RigidBody};
use kinestat::robot::{JointAccelerations, JointForces};
use kinestat::units::{kg, rad};

/// Computed torque, `τ = M (q̈_d + k_d (q̇_d − q̇) + k_p (q_d − q)) + h`, with scalar gains
/// in 1/s and 1/s².
#[allow(clippy::too_many_arguments)]
fn computed_torque<R: Robot>(
    inertia: &JointInertiaMatrix<R>,
    h: &JointForces<R>,
    (q, q_dot): (&JointPositions<R>, &JointRates<R>),
    (q_d, q_dot_d, q_ddot_d): (&JointPositions<R>, &JointRates<R>, &JointAccelerations<R>),
    k_p: Quantity<AngularAcceleration>,
    k_d: Quantity<Frequency>,
) -> JointForces<R> {
    // A gain on either side of the error.
    let a: JointAccelerations<R> = *q_ddot_d + (*q_dot_d - *q_dot) * k_d + k_p * (*q_d - *q);
    *inertia * a + *h
}

/// The posture torque `τ₀` projected into the null space of the task, `(I − Jᵀ J̄ᵀ) τ₀`, with
/// `J̄ = M⁻¹ Jᵀ (J M⁻¹ Jᵀ)⁻¹` the dynamically consistent inverse (Khatib).
fn null_space_torque<R: Robot, F: Frame>(
    j: &Jacobian<R, F>,
    inertia: &JointInertia<R>,
    tau_0: &JointForces<R>,
) -> Result<JointForces<R>, LinalgError> {
    let j_bar = j.weighted_right_inverse(inertia)?;
    let projector = Matrix::identity() - j.transpose() * j_bar.transpose();
    Ok(projector * *tau_0)
}

/// The kinetic energy `½ |q̇|²_M`.
fn kinetic_energy<R: Robot>(inertia: &JointInertia<R>, q_dot: &JointRates<R>) -> Quantity<Energy> {
    inertia.norm_squared(q_dot) * 0.5
}

/// Bodies of 1–2 kg with their centres of mass off the joint axes, for any arm.
fn bodies<R: Robot>() -> Bodies<R> {
    Bodies::from_fn(|k| {
        let k = k as f64;
        RigidBody::new(
            (1.0 + 0.2 * k) * kg,
            [0.05 * m, (0.02 * k) * m, 0.1 * m],
            [0.02, 0.03, 0.01 + 0.002 * k].map(|i| i * kg * m * m),
        )
    })
}

/// The computed torque and the kinetic energy of the generic programs against the dynamics'
/// own algorithms: RNEA at the commanded acceleration (against CRBA + bias forces) and the
/// kinetic energy summed over the links.
fn check_generic_dynamics<R: Robot>(dynamics: &Dynamics<R, SerialChain<R>>) {
    let n = kinestat::robot::joint_count::<R>();
    let q = JointPositions::<R>::from_si_fn(|i| 0.3 - 0.2 * i as f64);
    let q_dot = JointRates::<R>::from_si_fn(|i| 0.5 + 0.1 * i as f64);
    let q_d = JointPositions::<R>::from_si_fn(|i| 0.35 - 0.15 * i as f64);
    let q_dot_d = JointRates::<R>::from_si_fn(|i| 0.2 * i as f64);
    let q_ddot_d = JointAccelerations::<R>::from_si_fn(|i| 1.0 - 0.3 * i as f64);
    let (k_p, k_d) = (100.0 * rad / (s * s), 20.0 * rad / s);
    let m_q = dynamics.joint_inertia_matrix(&q).unwrap();
    let h = dynamics.bias_forces(&q, &q_dot).unwrap();
    let tau = computed_torque(
        &m_q,
        &h,
        (&q, &q_dot),
        (&q_d, &q_dot_d, &q_ddot_d),
        k_p,
        k_d,
    );
    // The commanded acceleration in SI numbers, by hand.
    let a = JointAccelerations::<R>::from_si_fn(|i| {
        let si = |x: &[f64]| x[i];
        si(q_ddot_d.as_si_slice())
            + 20.0 * (si(q_dot_d.as_si_slice()) - si(q_dot.as_si_slice()))
            + 100.0 * (si(q_d.as_si_slice()) - si(q.as_si_slice()))
    });
    let expected = dynamics.inverse_dynamics(&q, &q_dot, &a).unwrap();
    let size = norm(expected.as_si_slice());
    let error = norm(&difference(tau.as_si_slice(), expected.as_si_slice()));
    assert!(
        error <= 1e-12 * size,
        "{}: computed torque {tau} against RNEA {expected}",
        R::NAME
    );
    let metric = dynamics.joint_inertia(&q).unwrap();
    let energy = kinetic_energy(&metric, &q_dot);
    let expected = dynamics.kinetic_energy(&q, &q_dot).unwrap();
    assert!(
        (energy - expected).abs().si() <= 1e-12 * expected.si(),
        "{}",
        R::NAME
    );
    assert!(n >= 3 && energy.si() > 0.0);
}

#[test]
fn generic_computed_torque_and_kinetic_energy_on_three_kinds_of_arm() {
    // All revolute (7R), revolute first with a prismatic joint (R-P-R), prismatic first (P-R).
    let panda = Dynamics::new(
        catalogue::panda(),
        &catalogue::panda_bodies(),
        Gravity::standard(),
    );
    check_generic_dynamics(&panda.unwrap());
    let rpr = Dynamics::new(catalogue::rpr().unwrap(), &bodies(), Gravity::standard());
    check_generic_dynamics(&rpr.unwrap());
    let sar = Dynamics::new(catalogue::sar().unwrap(), &bodies(), Gravity::standard());
    check_generic_dynamics(&sar.unwrap());
}

/// The null-space torque gives the task no acceleration: `J M⁻¹ (I − Jᵀ J̄ᵀ) τ₀ = 0`, and the
/// projector is one: applied twice, it changes nothing.
#[test]
fn generic_null_space_torque_does_not_accelerate_the_task() {
    let dynamics = Dynamics::new(
        catalogue::panda(),
        &catalogue::panda_bodies(),
        Gravity::none(),
    )
    .unwrap();
    let q = JointPositions::<Panda>::from_si_fn(|i| 0.4 - 0.25 * i as f64);
    let j = catalogue::panda().jacobian::<0>(&q).unwrap();
    let metric = dynamics.joint_inertia(&q).unwrap();
    let tau_0 = JointForces::<Panda>::from_si_fn(|i| 2.0 - 0.7 * i as f64);
    let projected = null_space_torque(&j, &metric, &tau_0).unwrap();
    let task = |tau: &JointForces<Panda>| {
        let q_ddot = dynamics
            .forward_dynamics(&q, &JointRates::zeros(), tau)
            .unwrap();
        (j * q_ddot).to_si_array()
    };
    assert!(
        norm(&task(&tau_0)) > 1.0,
        "the posture torque alone moves the tool"
    );
    assert!(norm(&task(&projected)) <= 1e-10 * norm(&task(&tau_0)));
    let twice = null_space_torque(&j, &metric, &projected).unwrap();
    let change = norm(&difference(twice.as_si_slice(), projected.as_si_slice()));
    assert!(change <= 1e-10 * norm(projected.as_si_slice()));
}

// Task-space control generic over the robot: the congruences `Jᵀ Λ J`, `J̄ᵀ M J̄` and
// `J M⁻¹ Jᵀ` (eq. 1.84) are the joint inertia, the task inertia and its inverse, because the
// joint list states `k² · kg` = the joint inertia's scale for its Jacobian scale `k`.

use kinestat::screw::{Wrench, WrenchShape};

/// Khatib's task inertia `Λ = J̄ᵀ M J̄`, with `J̄` the dynamically consistent inverse.
fn task_inertia<R: Robot, F: Frame>(
    j: &Jacobian<R, F>,
    inertia: &JointInertia<R>,
) -> Result<Metric<Mass, TwistShape<F>>, LinalgError> {
    inertia.congruence(&j.weighted_right_inverse(inertia)?)
}

/// The task mobility `Λ⁻¹ = J M⁻¹ Jᵀ`, a metric on wrenches.
fn task_mobility<R: Robot, F: Frame>(
    j: &Jacobian<R, F>,
    inertia: &JointInertia<R>,
) -> Result<Metric<Inv<Mass>, WrenchShape<F>>, LinalgError> {
    inertia.inverse().congruence(&j.transpose())
}

/// The joint inertia the task sees, `Jᵀ Λ J`.
fn reflected_inertia<R: Robot, F: Frame>(
    j: &Jacobian<R, F>,
    lambda: &Metric<Mass, TwistShape<F>>,
) -> Result<JointInertia<R>, LinalgError> {
    lambda.congruence(j)
}

/// Operational-space torques `τ = Jᵀ Λ a` for a task acceleration `a`, and the task's
/// kinetic energy `½ |J q̇|²_Λ`.
fn operational_space<R: Robot, F: Frame>(
    j: &Jacobian<R, F>,
    lambda: &Metric<Mass, TwistShape<F>>,
    a: &Twist<F, kinestat::dimension::Acceleration>,
    q_dot: &JointRates<R>,
) -> (JointForces<R>, Quantity<Energy>) {
    let force: Wrench<F> = *lambda.matrix() * *a;
    (
        j.transpose() * force,
        lambda.norm_squared(&(*j * *q_dot)) * 0.5,
    )
}

/// Checks the generic task-space programs against `Dynamics::task_inertia` and the laws they
/// obey: `Λ Λ⁻¹ = I`; `Jᵀ Λ J = M` for a square Jacobian; for any arm, the task's energy is
/// at most the arm's (`Λ` is the least energy that moves the task, Khatib 1987), with
/// equality when the arm is not redundant; `τ = Jᵀ Λ a` gives the task acceleration `a` from
/// rest without gravity.
fn check_task_space<R: Robot>(dynamics: &Dynamics<R, SerialChain<R>>) {
    let n = kinestat::robot::joint_count::<R>();
    let q = JointPositions::<R>::from_si_fn(|i| 0.5 - 0.3 * i as f64);
    let q_dot = JointRates::<R>::from_si_fn(|i| 0.4 + 0.1 * i as f64);
    let j = dynamics.kinematics().jacobian::<0>(&q).unwrap();
    let inertia = dynamics.joint_inertia(&q).unwrap();
    let lambda = task_inertia(&j, &inertia).unwrap();
    let expected = dynamics.task_inertia(&q, &j).unwrap();
    let entries = |metric: &Metric<Mass, TwistShape<Base<R>>>| -> Vec<f64> {
        (0..36)
            .map(|k| metric.matrix().get_si(k / 6, k % 6).unwrap())
            .collect()
    };
    let size = norm(&entries(&expected));
    let error = norm(&difference(&entries(&lambda), &entries(&expected)));
    assert!(
        error <= 1e-9 * size,
        "{}: Λ off by {error:e} of {size:e}",
        R::NAME
    );
    let mobility = task_mobility(&j, &inertia).unwrap();
    let product = *mobility.matrix() * *lambda.matrix();
    for r in 0..6 {
        for c in 0..6 {
            let want = if r == c { 1.0 } else { 0.0 };
            let got = product.get_si(r, c).unwrap();
            assert!(
                (got - want).abs() <= 1e-8,
                "{}: (Λ⁻¹Λ)[{r}][{c}] = {got}",
                R::NAME
            );
        }
    }
    let reflected = reflected_inertia(&j, &lambda);
    if n > 6 {
        // A redundant arm's task sees no inertia in its null space: `Jᵀ Λ J` has rank 6.
        // Whether the Cholesky test of a matrix singular in exact arithmetic fails is
        // round-off's call (for the GP66+1 its last pivot is 2.4e-14 of its diagonal entry,
        // above the n ε the test allows), so either it is refused or its rank, decided
        // unit-invariantly, is 6.
        match reflected {
            Err(LinalgError::NotPositiveDefinite { .. }) => {}
            Ok(metric) => assert_eq!(metric.matrix().rank().unwrap(), 6, "{}", R::NAME),
            Err(e) => panic!("{}: {e}", R::NAME),
        }
    } else {
        let reflected = reflected.unwrap();
        for r in 0..n {
            for c in 0..n {
                let (a, b) = (
                    reflected.matrix().get_si(r, c).unwrap(),
                    inertia.matrix().get_si(r, c).unwrap(),
                );
                assert!(
                    (a - b).abs() <= 1e-9 * size.max(1.0),
                    "{}: JᵀΛJ ≠ M",
                    R::NAME
                );
            }
        }
    }
    let a = Twist::<Base<R>, kinestat::dimension::Acceleration>::from_si_array([
        0.3, -0.2, 0.1, 0.5, 0.4, -0.6,
    ]);
    let (tau, task_energy) = operational_space(&j, &lambda, &a, &q_dot);
    let arm_energy = kinetic_energy(&inertia, &q_dot);
    if n == 6 {
        assert!(
            (task_energy - arm_energy).abs().si() <= 1e-9 * arm_energy.si(),
            "{}",
            R::NAME
        );
    } else {
        assert!(
            task_energy.si() < arm_energy.si() * (1.0 - 1e-6),
            "{}: redundant",
            R::NAME
        );
    }
    let q_ddot = dynamics
        .forward_dynamics(&q, &JointRates::zeros(), &tau)
        .unwrap();
    let reached = (j * q_ddot).to_si_array();
    let error = norm(&difference(&reached, &a.to_si_array()));
    assert!(
        error <= 1e-8 * norm(&a.to_si_array()),
        "{}: J q̈ = {reached:?}",
        R::NAME
    );
}

#[test]
fn generic_task_space_inertia_and_torques_on_three_kinds_of_arm() {
    // 7R (redundant), 6R, and a redundant arm with a prismatic joint.
    let panda = Dynamics::new(
        catalogue::panda(),
        &catalogue::panda_bodies(),
        Gravity::none(),
    );
    check_task_space(&panda.unwrap());
    let puma = Dynamics::new(
        catalogue::puma560(),
        &catalogue::puma560_bodies(),
        Gravity::none(),
    );
    check_task_space(&puma.unwrap());
    let gp = catalogue::gp66_plus_1(0.7 * m, 0.45 * m).unwrap();
    check_task_space(&Dynamics::new(gp, &bodies(), Gravity::none()).unwrap());
}

fn norm(x: &[f64]) -> f64 {
    x.iter().map(|x| x * x).sum::<f64>().sqrt()
}

fn difference(a: &[f64], b: &[f64]) -> Vec<f64> {
    a.iter().zip(b).map(|(a, b)| a - b).collect()
}
