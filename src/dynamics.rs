//! Rigid-body dynamics in the typed screw algebra: inverse dynamics by the recursive
//! Newton–Euler algorithm, the joint-space inertia `M(q)` by the composite-rigid-body
//! algorithm, forward dynamics, and the operational-space inertia.
//!
//! The equation of motion is eq. 5.16, `τ = M(q) q̈ + h(q, q̇) + g(q)`. Every step is one of
//! the seed's objects: link twists add joint twists outward (`Vₖ = Vₖ₋₁ + Sₖ q̇ₖ`, all in
//! the base frame, eq. 1.42–1.48), each link's [`SpatialInertia`] maps its twist to its
//! momentum and its [`SpatialAcceleration`] to a [`Wrench`] (eq. 3.3–3.5), wrenches add
//! inward, and joint `k`'s force is the pairing of joint `k`'s screw with the wrench it
//! carries — a torque in N·m for a revolute joint, a force in N for a prismatic one, typed
//! [`JointForces<R>`].
//!
//! ```
//! use kinestat::catalogue::{self, Puma560};
//! use kinestat::dynamics::{Dynamics, Gravity};
//! use kinestat::robot::{JointAccelerations, JointPositions, JointRates};
//! use kinestat::units::{m, s, N};
//!
//! let puma = Dynamics::new(catalogue::puma560(), &catalogue::puma560_bodies(), Gravity::down(9.81 * m / s / s)).unwrap();
//! let q = JointPositions::<Puma560>::from_si_array([0.0, -0.5, 0.3, 0.0, 0.4, 0.0]);
//! let q_dot = JointRates::<Puma560>::from_si_array([0.2, -0.1, 0.3, 0.0, 0.1, 0.5]);
//! let q_ddot = JointAccelerations::<Puma560>::from_si_array([1.0, 0.0, -1.0, 0.5, 0.0, 0.0]);
//! let tau = puma.inverse_dynamics(&q, &q_dot, &q_ddot).unwrap();   // N·m at each joint
//! let back = puma.forward_dynamics(&q, &q_dot, &tau).unwrap();     // FD(ID(q̈)) = q̈
//! let worst = (0..6).map(|k| (back.as_si()[k] - q_ddot.as_si()[k]).abs()).fold(0.0, f64::max);
//! assert!(worst < 1e-9);
//! // The power the joints put in, in watts: q̇ᵀτ.
//! let _power = q_dot.pair(&tau);
//! # let _ = N;
//! ```
//!
//! Forward dynamics is `M(q)⁻¹ (τ − h − g)` by the composite-rigid-body algorithm and a
//! Cholesky factor rather than the articulated-body algorithm: for arms of up to a dozen
//! joints the `O(n²)` CRBA and an `n × n` Cholesky cost less than ABA's `O(n)` passes with
//! 6 × 6 articulated inertias (Featherstone, *Rigid Body Dynamics Algorithms*, §6.3 and §7.4),
//! and `M(q)` is what operational-space control needs anyway.
//!
//! The operational-space inertia `Λ = (J M⁻¹ Jᵀ)⁻¹` ([`Dynamics::task_inertia`]) is the
//! kinetic-energy metric of the tool's twists, a [`Metric`] on twists; it equals the dynamic
//! manipulability form `(J#)ᵀ M J#` of eq. 5.31 with Khatib's dynamically consistent inverse
//! `J# = J.weighted_right_inverse(&M)`. A metric is consistent; its Euclidean eigensystem is
//! not (the seed, after eq. 5.31), and does not compile:
//!
//! ```compile_fail
//! use kinestat::catalogue::{self, Panda};
//! use kinestat::dynamics::{Dynamics, Gravity};
//! use kinestat::robot::JointPositions;
//! let panda = Dynamics::new(catalogue::panda(), &catalogue::panda_bodies(), Gravity::standard()).unwrap();
//! let q = JointPositions::<Panda>::from_si_array([0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.8]);
//! let j = panda.kinematics().jacobian_tool(&q).unwrap();
//! let lambda = panda.task_inertia(&q, &j).unwrap();
//! let _ = lambda.matrix().symmetric_eigen(); // kg, kg·m and kg·m² entries: no eigensystem
//! ```

use core::fmt;
use core::marker::PhantomData;

use nalgebra::{Matrix3, Vector3};
#[cfg(not(any(feature = "std", test)))]
use num_traits::Float as _;

use crate::chain::{ChainError, Jacobian, LinkState, SerialChain};
use crate::dimension::{Acceleration, Energy, Mass, Quantity};
use crate::error::LinalgError;
use crate::frame::{Frame, TwistTransform};
use crate::inertia::{
    Bodies, InertiaError, JointInertia, JointInertiaMatrix, RawInertia, SpatialInertia,
};
use crate::joint::{JointKind, JointList};
use crate::joint_frames::{self, Body};
use crate::matrix::MatrixSi;
use crate::metric::Metric;
use crate::robot::{
    Base, JointAccelerations, JointForces, JointPositions, JointRates, Joints, Robot,
};
use crate::screw::{SpatialAcceleration, Twist, TwistShape, Wrench, WrenchShape};
use crate::space::Shape;
use crate::typelevel::storage::{MatrixStorage, Size as Len, VectorStorage};
use crate::vector::VectorSi;

/// The length of robot `R`'s joint space, as a type.
type JointCount<R> = <<<R as Robot>::Joints as JointList>::Shape as Shape>::Len;

/// One wrench per link of robot `R`, in the base frame about its origin: the wrenches the
/// environment exerts on links `1..=n` (a contact, a payload's weight, a hand on the arm).
/// A wrench known in a link frame comes here through that frame's `A = G⁻ᵀ` (eq. 1.16).
pub type LinkWrenches<R> = <JointCount<R> as Len>::Array<Wrench<Base<R>>>;

/// The acceleration of gravity, expressed in frame `F` (m/s²).
pub struct Gravity<F> {
    acceleration: Vector3<f64>,
    frame: PhantomData<fn() -> F>,
}

impl<F> Clone for Gravity<F> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<F> Copy for Gravity<F> {}
impl<F: Frame> fmt::Debug for Gravity<F> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "Gravity<{}>({:?} m/s²)",
            crate::space::TagName::of::<F>(),
            self.acceleration
        )
    }
}

impl<F: Frame> Gravity<F> {
    /// Standard gravity, 9.806 65 m/s² (CGPM 1901), along `−z`.
    pub fn standard() -> Self {
        Self::down(Quantity::from_si(9.806_65))
    }

    /// Gravity of magnitude `g` along `−z` of `F`.
    pub fn down(g: Quantity<Acceleration>) -> Self {
        Self::new([Quantity::from_si(0.0), Quantity::from_si(0.0), -g])
    }

    /// Gravity along any direction of `F`.
    pub fn new(acceleration: [Quantity<Acceleration>; 3]) -> Self {
        Gravity {
            acceleration: Vector3::new(
                acceleration[0].si(),
                acceleration[1].si(),
                acceleration[2].si(),
            ),
            frame: PhantomData,
        }
    }

    /// No gravity (space, or a horizontal planar arm).
    pub fn none() -> Self {
        Self::new([Quantity::from_si(0.0); 3])
    }

    /// Whether there is no gravity (every component zero).
    pub fn is_none(&self) -> bool {
        self.acceleration == Vector3::zeros()
    }

    /// The acceleration of gravity in `F`.
    pub fn acceleration(&self) -> [Quantity<Acceleration>; 3] {
        let a = self.acceleration;
        [a.x, a.y, a.z].map(Quantity::from_si)
    }

    /// The same gravity in frame `To` (only the rotation of `G` acts on a free vector).
    pub fn expressed_in<To: Frame>(&self, g: &TwistTransform<F, To>) -> Gravity<To> {
        let r = g.as_si().fixed_view::<3, 3>(0, 0).into_owned();
        Gravity {
            acceleration: r * self.acceleration,
            frame: PhantomData,
        }
    }
}

/// What went wrong in a dynamics computation.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum DynamicsError {
    /// The inertial parameters of link `link` (1-based) are not those of a body.
    Body {
        /// The link.
        link: usize,
        /// What is wrong.
        error: InertiaError,
    },
    /// Gravity is not finite.
    Gravity,
    /// A joint value, rate, acceleration or force is NaN or infinite.
    NotFinite {
        /// Which input.
        input: &'static str,
        /// The joint (0-based).
        joint: usize,
        /// Its value in SI.
        value: f64,
    },
    /// An external wrench is NaN or infinite. (Not `Wrench`: a variant of that name would
    /// make rustc print the type `Wrench<F>` with its path in every compile error.)
    ExternalWrench {
        /// The link (1-based).
        link: usize,
    },
    /// `M(q)` is not positive definite: a joint moves no mass (a massless distal chain)
    /// and its acceleration is undetermined.
    SingularInertia,
    /// The Jacobian given to [`Dynamics::task_inertia`] does not have full row rank (fewer
    /// than six joints, or a singular configuration), so `J M⁻¹ Jᵀ` has no inverse.
    TaskRank {
        /// The Jacobian's numerical rank.
        rank: usize,
        /// The rank `Λ` needs: the number of the Jacobian's rows.
        required: usize,
    },
    /// A result is beyond the range of `f64` although every input is finite (joint rates of
    /// 1e155 rad/s make forces of 1e310): an error, never an infinite or NaN answer.
    Overflow {
        /// What overflowed: `"joint forces"`, `"joint-space inertia"`, `"bias forces"`,
        /// `"kinetic energy"`, `"potential energy"`.
        output: &'static str,
    },
    /// A body's or the arm's scale is outside the range the dynamics computes in: masses
    /// (nonzero) from 1e-100 to 1e100 kg, lengths (centres of mass, radii of gyration, the
    /// link offsets at zero, gravity in m/s²) from 1e-50 to 1e50. Within it no product the
    /// algorithms form leaves the normal range of `f64`.
    OutOfRange {
        /// Which parameter: `"mass"`, `"centre of mass"`, `"radius of gyration"`,
        /// `"link offset"`, `"gravity"`.
        parameter: &'static str,
        /// The link (1-based; 0 for gravity).
        link: usize,
        /// Its value in SI.
        value: f64,
    },
    /// A linear-algebra failure.
    Linalg(LinalgError),
    /// The chain refused the request.
    Chain(ChainError),
    /// A table without the inertial columns was asked for its dynamics.
    NoBodies,
}

impl fmt::Display for DynamicsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DynamicsError::Body { link, error } => write!(f, "link {link}: {error}"),
            DynamicsError::Gravity => write!(f, "gravity is not finite"),
            DynamicsError::NotFinite {
                input,
                joint,
                value,
            } => write!(
                f,
                "joint {}: the {input} is not finite ({value})",
                joint + 1
            ),
            DynamicsError::ExternalWrench { link } => {
                write!(f, "the external wrench on link {link} is not finite")
            }
            DynamicsError::SingularInertia => write!(
                f,
                "the joint-space inertia is not positive definite: a joint moves no mass"
            ),
            DynamicsError::TaskRank { rank, required } => write!(
                f,
                "the Jacobian has rank {rank}, not full row rank {required}: no task-space inertia (fewer than six joints, or a singular configuration)"
            ),
            DynamicsError::Overflow { output } => write!(
                f,
                "{output} beyond the range of f64, though every input is finite"
            ),
            DynamicsError::OutOfRange {
                parameter,
                link,
                value,
            } => {
                if *link > 0 {
                    write!(f, "link {link}: ")?;
                }
                write!(
                    f,
                    "{parameter} {value:e} (SI) is outside the range the dynamics computes in (masses 1e-100 to 1e100 kg, lengths 1e-50 to 1e50 m)"
                )
            }
            DynamicsError::Linalg(e) => write!(f, "{e}"),
            DynamicsError::Chain(e) => write!(f, "{e}"),
            DynamicsError::NoBodies => write!(
                f,
                "the table has no inertial columns (mass, cx, cy, cz, ixx, iyy, izz, ixy, ixz, iyz)"
            ),
        }
    }
}

impl core::error::Error for DynamicsError {}

impl From<LinalgError> for DynamicsError {
    fn from(e: LinalgError) -> Self {
        DynamicsError::Linalg(e)
    }
}
impl From<ChainError> for DynamicsError {
    fn from(e: ChainError) -> Self {
        DynamicsError::Chain(e)
    }
}

// The trait that hands link states over is sealed: it lives in a module no user can name, so
// no user sees the states or implements it.
pub(crate) mod sealed {
    /// Where the dynamics gets its link poses and joint screws from.
    pub trait States<R: crate::robot::Robot> {
        /// Link 1 to n, outward.
        fn walk<'a>(
            &'a self,
            q: &'a crate::robot::JointPositions<R>,
        ) -> impl Iterator<Item = crate::chain::LinkState> + 'a;
        /// The tool frame's pose in the last link state's frame.
        fn tool(&self) -> (nalgebra::Matrix3<f64>, nalgebra::Vector3<f64>);
        /// The joint limits.
        fn limits(&self) -> &crate::limits::JointLimits<R>;
        /// The DH table — convention, rows and each row's `(sin α, cos α)` — when the chain
        /// has one: `M(q)` then runs in its joint frames ([`crate::joint_frames`]).
        fn table(&self) -> Option<Table<'_>> {
            None
        }
    }

    /// A DH chain's convention, rows and each row's `(sin α, cos α)`.
    pub type Table<'a> = (
        crate::chain::Convention,
        &'a [crate::chain::DhRow],
        &'a [(f64, f64)],
    );
}

/// A chain the dynamics can run on: [`SerialChain<R>`], and `UrdfChain<R>` with the `urdf`
/// feature. Sealed.
pub trait Kinematics<R: Robot>: sealed::States<R> {
    /// The link frames its bodies are given in ([`crate::inertia::DhFrames`] or
    /// [`crate::inertia::UrdfFrames`]).
    type LinkFrames;
}

impl<R: Robot> sealed::States<R> for SerialChain<R> {
    #[inline(always)]
    fn walk<'a>(&'a self, q: &'a JointPositions<R>) -> impl Iterator<Item = LinkState> + 'a {
        SerialChain::walk(self, q)
    }
    fn tool(&self) -> (nalgebra::Matrix3<f64>, nalgebra::Vector3<f64>) {
        self.tool_parts()
    }
    fn limits(&self) -> &crate::limits::JointLimits<R> {
        SerialChain::limits(self)
    }
    #[inline(always)]
    fn table(&self) -> Option<sealed::Table<'_>> {
        Some((self.convention(), self.rows(), self.twist_trig()))
    }
}
impl<R: Robot> Kinematics<R> for SerialChain<R> {
    type LinkFrames = crate::inertia::DhFrames;
}

/// Joint forces and `M(q)` on bare numbers.
type Sweep<R> = (VectorSi<Joints<R>>, MatrixSi<Joints<R>, Joints<R>>);

/// The body of each link in its own link frame, on bare numbers.
type LinkInertias<R> = <JointCount<R> as Len>::Array<RawInertia>;

/// The dynamics of robot `R`: its kinematics (a [`SerialChain<R>`] unless said otherwise),
/// the rigid body each link carries, and gravity in its base frame.
pub struct Dynamics<R: Robot, K = SerialChain<R>> {
    kinematics: K,
    bodies: <JointCount<R> as Len>::Array<crate::inertia::RigidBody>,
    inertias: LinkInertias<R>,
    /// Each link's body in its joint frame, for a chain with a DH table.
    joint_bodies: <JointCount<R> as Len>::Array<Body>,
    gravity: Gravity<Base<R>>,
}

impl<R: Robot, K: Clone> Clone for Dynamics<R, K> {
    fn clone(&self) -> Self {
        Dynamics {
            kinematics: self.kinematics.clone(),
            bodies: self.bodies,
            inertias: self.inertias,
            joint_bodies: self.joint_bodies,
            gravity: self.gravity,
        }
    }
}

impl<R: Robot, K> fmt::Debug for Dynamics<R, K> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Dynamics")
            .field("robot", &R::NAME)
            .field("bodies", &self.bodies.as_ref())
            .field("gravity", &self.gravity)
            .finish()
    }
}

/// An error naming the first value that is NaN or infinite.
#[inline(always)]
fn check(values: &[f64], input: &'static str) -> Result<(), DynamicsError> {
    // The common case in one branch-free pass; the culprit is looked for only on failure.
    if crate::kernels::all_finite(values) {
        return Ok(());
    }
    match values.iter().enumerate().find(|(_, x)| !x.is_finite()) {
        None => Ok(()),
        Some((joint, &value)) => Err(DynamicsError::NotFinite {
            input,
            joint,
            value,
        }),
    }
}

/// An output of finite inputs that is not finite is an overflow.
#[inline(always)]
fn finite_output(values: &[f64], output: &'static str) -> Result<(), DynamicsError> {
    if crate::kernels::all_finite(values) {
        Ok(())
    } else {
        Err(DynamicsError::Overflow { output })
    }
}

/// An output must also be a normal number: a nonzero answer below 2⁻⁹⁶⁹ (53 bits above the
/// subnormal range) has lost digits to underflow, so it is an error, not a quiet wrong number.
#[inline(always)]
fn output_in_range(values: &[f64], output: &'static str) -> Result<(), DynamicsError> {
    finite_output(values, output)?;
    of_full_size(crate::kernels::largest_magnitude(values), output)
}

/// The size test of [`output_in_range`] on an answer's largest entry.
#[inline(always)]
fn of_full_size(largest: f64, output: &'static str) -> Result<(), DynamicsError> {
    if largest == 0.0 || largest >= SMALLEST_OUTPUT {
        Ok(())
    } else {
        Err(DynamicsError::Overflow { output })
    }
}

/// [`output_in_range`] for `M(q)`: its largest entry is on the diagonal (`|Mᵢⱼ| ≤ √(Mᵢᵢ Mⱼⱼ)`
/// for a positive semi-definite matrix), so only the diagonal is searched — the 49 entries of
/// the Panda's cost the CRBA a tenth of its time.
#[inline(always)]
fn inertia_in_range<R: Robot>(m: &MatrixSi<Joints<R>, Joints<R>>) -> Result<(), DynamicsError> {
    let output = "joint-space inertia";
    finite_output(m.as_slice(), output)?;
    let n = <JointCount<R> as Len>::N;
    let largest = (0..n).fold(0.0_f64, |a, i| a.max(m.get(i, i).map_or(0.0, f64::abs)));
    of_full_size(largest, output)
}

/// 2⁻⁹⁶⁹: below it an answer no longer has all its digits ([`output_in_range`]).
const SMALLEST_OUTPUT: f64 = f64::MIN_POSITIVE * (1u64 << 53) as f64;

/// Whether an output calls for the time-unit rescaling ([`time_exponent`]): beyond f64, or
/// below the normal numbers (zero included, which a product of small rates can underflow to).
#[inline(always)]
fn out_of_range(values: &[f64]) -> bool {
    let largest = crate::kernels::largest_magnitude(values);
    !crate::kernels::all_finite(values) || largest < SMALLEST_OUTPUT
}

/// The masses (kg) and lengths (m) the dynamics accepts (nonzero values; zero is always
/// allowed): within them, products of up to two lengths, a mass and squared rates brought
/// near 1 stay far inside the normal range.
const MASSES: (f64, f64) = (1e-100, 1e100);
const LENGTHS: (f64, f64) = (1e-50, 1e50);

fn in_range(
    parameter: &'static str,
    link: usize,
    value: f64,
    (low, high): (f64, f64),
) -> Result<(), DynamicsError> {
    let size = value.abs();
    if size == 0.0 || (low..=high).contains(&size) {
        Ok(())
    } else {
        Err(DynamicsError::OutOfRange {
            parameter,
            link,
            value,
        })
    }
}

/// The arm's scales against [`MASSES`] and [`LENGTHS`]: every body's mass, centre of mass
/// and radius of gyration `√(tr I / m)`, the link origins at zero joint values, gravity.
fn check_scales<R: Robot, K: Kinematics<R>>(
    kinematics: &K,
    bodies: &[crate::inertia::RigidBody],
    gravity: &Gravity<Base<R>>,
) -> Result<(), DynamicsError> {
    for (k, body) in bodies.iter().enumerate() {
        let mass = body.mass().si();
        in_range("mass", k + 1, mass, MASSES)?;
        for c in body.centre_of_mass() {
            in_range("centre of mass", k + 1, c.si(), LENGTHS)?;
        }
        let tensor = body.inertia_tensor();
        let trace = tensor[0][0].si() + tensor[1][1].si() + tensor[2][2].si();
        if mass > 0.0 {
            in_range("radius of gyration", k + 1, (trace / mass).sqrt(), LENGTHS)?;
        }
    }
    let zero = JointPositions::<R>::zeros();
    for (k, state) in kinematics.walk(&zero).enumerate() {
        for x in state.origin.iter() {
            in_range("link offset", k + 1, *x, LENGTHS)?;
        }
    }
    in_range("gravity", 0, gravity.acceleration.norm(), LENGTHS)
}

/// The exponent `e` of the time unit `2⁻ᵉ s` in which the largest of `|q̇ᵢ|` and `√|q̈ᵢ|` is
/// near 1. A change of time unit is exact in powers of two and scales rates by `2ᵉ`,
/// accelerations and forces by `2²ᵉ`: `τ(q, 2ᵉq̇, 2²ᵉq̈) = 2²ᵉ τ(q, q̇, q̈)` without gravity or
/// external wrenches. Where an answer leaves the range of `f64` from rates alone, it is
/// computed in that unit and scaled back, so that it is right where it is an `f64` and an
/// error where it is not.
fn time_exponent(rates: &[f64], accelerations: &[f64]) -> i32 {
    let rate = crate::kernels::largest_magnitude(rates);
    let acceleration = crate::kernels::largest_magnitude(accelerations).sqrt();
    let largest = rate.max(acceleration);
    if largest > 0.0 && largest.is_finite() {
        crate::kernels::normalising_exponent(&[largest])
    } else {
        0
    }
}

/// An answer computed in another time unit, scaled back by `2ⁿ` in place: an error where it
/// leaves the range on the way (a nonzero answer must stay a normal number).
fn scale_back(values: &mut [f64], n: i32, output: &'static str) -> Result<(), DynamicsError> {
    let nonzero = crate::kernels::largest_magnitude(values) > 0.0;
    crate::kernels::scale_by_power_of_two(values, n);
    if nonzero && crate::kernels::largest_magnitude(values) < SMALLEST_OUTPUT {
        return Err(DynamicsError::Overflow { output });
    }
    output_in_range(values, output)
}

/// `values · 2ⁿ`, a copy of a joint vector.
fn scaled<U: crate::space::Shape>(values: &VectorSi<U>, n: i32) -> VectorSi<U> {
    let mut out = *values;
    crate::kernels::scale_by_power_of_two(out.as_mut_slice(), n);
    out
}

/// `S x` for a joint screw `S` and a joint variable's rate or acceleration `x` on bare
/// numbers. The units are right for either kind: a revolute screw is in m (per rad) and its
/// rate in rad/s, a prismatic screw is dimensionless and its rate in m/s; both make m/s and
/// rad/s (and m/s², rad/s² for accelerations).
#[inline(always)]
fn times((v, w): &(Vector3<f64>, Vector3<f64>), x: f64) -> [f64; 6] {
    [v.x * x, v.y * x, v.z * x, w.x * x, w.y * x, w.z * x]
}

/// `Sᵀ W` on bare numbers: the pairing of a joint screw with a wrench, N·m or N.
#[inline(always)]
fn pair((v, w): &(Vector3<f64>, Vector3<f64>), f: &[f64; 6]) -> f64 {
    v.x * f[0] + v.y * f[1] + v.z * f[2] + w.x * f[3] + w.y * f[4] + w.z * f[5]
}

impl<R: Robot, K: Kinematics<R>> Dynamics<R, K> {
    /// The dynamics of a chain whose link `k` carries `bodies[k − 1]` (given in link frame
    /// `k`), under `gravity` in the base frame. An error names a body whose parameters are
    /// not those of a distribution of mass ([`RigidBody::check`](crate::inertia::RigidBody::check)),
    /// or gravity that is not finite.
    ///
    /// **Range.** Masses (nonzero) from 1e-100 to 1e100 kg and lengths — centres of mass,
    /// radii of gyration, the link offsets at zero joint values, gravity in m/s² — from 1e-50
    /// to 1e50 are accepted ([`DynamicsError::OutOfRange`] otherwise). Within them every call
    /// answers right to rounding or with [`DynamicsError::Overflow`] where the answer is not a
    /// normal `f64`; answers that leave the range through the rates alone (no gravity, no
    /// external wrenches) are computed again in a time unit that brings the rates near 1, so
    /// they are right wherever they fit (`tests/range.rs`).
    pub fn new(
        kinematics: K,
        bodies: &Bodies<R, K::LinkFrames>,
        gravity: Gravity<Base<R>>,
    ) -> Result<Self, DynamicsError> {
        for (k, body) in bodies.as_ref().iter().enumerate() {
            body.check()
                .map_err(|error| DynamicsError::Body { link: k + 1, error })?;
        }
        if !gravity.acceleration.iter().all(|a| a.is_finite()) {
            return Err(DynamicsError::Gravity);
        }
        check_scales(&kinematics, bodies.as_ref(), &gravity)?;
        let list = bodies.as_ref();
        let inertias = <JointCount<R> as Len>::array_from_fn(|k| {
            list.get(k)
                .map_or(RawInertia::ZERO, |b| *b.spatial_inertia::<Base<R>>().raw())
        });
        let joint_bodies = <JointCount<R> as Len>::array_from_fn(|k| {
            let raw = inertias
                .as_ref()
                .get(k)
                .copied()
                .unwrap_or(RawInertia::ZERO);
            let body = Body::new(raw.mass, raw.first_moment.into(), &raw.rotational);
            match kinematics.table() {
                Some((convention, rows, trig)) => match (rows.get(k), trig.get(k)) {
                    (Some(row), Some(t)) => body.in_joint_frame(convention, row, *t),
                    _ => body,
                },
                None => body,
            }
        });
        Ok(Dynamics {
            kinematics,
            bodies: bodies.array(),
            inertias,
            joint_bodies,
            gravity,
        })
    }

    /// The chain.
    pub fn kinematics(&self) -> &K {
        &self.kinematics
    }

    /// The bodies, link 1 first.
    pub fn bodies(&self) -> &[crate::inertia::RigidBody] {
        self.bodies.as_ref()
    }

    /// Gravity in the base frame.
    pub fn gravity(&self) -> Gravity<Base<R>> {
        self.gravity
    }

    /// The same arm under other gravity (a base mounted on a wall, the Moon).
    pub fn with_gravity(mut self, gravity: Gravity<Base<R>>) -> Result<Self, DynamicsError> {
        if !gravity.acceleration.iter().all(|a| a.is_finite()) {
            return Err(DynamicsError::Gravity);
        }
        in_range("gravity", 0, gravity.acceleration.norm(), LENGTHS)?;
        self.gravity = gravity;
        Ok(self)
    }

    /// Inverse dynamics, eq. 5.16: the joint forces `τ = M(q) q̈ + h(q, q̇) + g(q)` that give
    /// the accelerations `q̈` at `(q, q̇)`, by the recursive Newton–Euler algorithm. An error
    /// if an input is NaN or infinite.
    pub fn inverse_dynamics(
        &self,
        q: &JointPositions<R>,
        q_dot: &JointRates<R>,
        q_ddot: &JointAccelerations<R>,
    ) -> Result<JointForces<R>, DynamicsError> {
        self.forces(q, Some(q_dot), Some(q_ddot), true, None)
    }

    /// Inverse dynamics with wrenches the environment exerts on the links
    /// ([`LinkWrenches<R>`]): the joint forces that give `q̈` while the links are pushed.
    pub fn inverse_dynamics_with(
        &self,
        q: &JointPositions<R>,
        q_dot: &JointRates<R>,
        q_ddot: &JointAccelerations<R>,
        external: &LinkWrenches<R>,
    ) -> Result<JointForces<R>, DynamicsError> {
        self.forces(q, Some(q_dot), Some(q_ddot), true, Some(external))
    }

    /// The gravity forces `g(q)`: what the joints must exert to hold the arm still.
    pub fn gravity_forces(&self, q: &JointPositions<R>) -> Result<JointForces<R>, DynamicsError> {
        self.forces(q, None, None, true, None)
    }

    /// The Coriolis and centrifugal forces `h(q, q̇)` (no gravity), which are quadratic in
    /// `q̇`.
    pub fn coriolis_forces(
        &self,
        q: &JointPositions<R>,
        q_dot: &JointRates<R>,
    ) -> Result<JointForces<R>, DynamicsError> {
        self.forces(q, Some(q_dot), None, false, None)
    }

    /// The bias forces `h(q, q̇) + g(q)`: inverse dynamics at `q̈ = 0`.
    pub fn bias_forces(
        &self,
        q: &JointPositions<R>,
        q_dot: &JointRates<R>,
    ) -> Result<JointForces<R>, DynamicsError> {
        self.forces(q, Some(q_dot), None, true, None)
    }

    /// The joint forces of a motion, its inputs checked: the one entry to the RNEA of the
    /// methods above (a missing rate or acceleration is zero).
    #[inline(always)]
    fn forces(
        &self,
        q: &JointPositions<R>,
        q_dot: Option<&JointRates<R>>,
        q_ddot: Option<&JointAccelerations<R>>,
        gravity: bool,
        external: Option<&LinkWrenches<R>>,
    ) -> Result<JointForces<R>, DynamicsError> {
        check(q.as_si().as_slice(), "joint value")?;
        let zero = VectorSi::<Joints<R>>::zeros();
        let rates = match q_dot {
            Some(v) => {
                check(v.as_si().as_slice(), "joint rate")?;
                v.as_si().as_slice()
            }
            None => zero.as_slice(),
        };
        if let Some(a) = q_ddot {
            check(a.as_si().as_slice(), "joint acceleration")?;
        }
        if let Some(w) = external {
            check_wrenches::<R>(w)?;
        }
        let mut tau = self.newton_euler(
            q,
            rates,
            q_ddot.map(|a| a.as_si().as_slice()),
            gravity,
            external,
        );
        // Out of range from the rates alone: again in the time unit that brings them near 1.
        if external.is_none()
            && (!gravity || self.gravity.is_none())
            && out_of_range(tau.as_slice())
        {
            let accelerations = q_ddot.map_or(zero, |a| *a.as_si());
            let e = time_exponent(rates, accelerations.as_slice());
            if e != 0 {
                let mut r = zero;
                r.as_mut_slice().copy_from_slice(rates);
                let a = scaled::<Joints<R>>(&accelerations, 2 * e);
                tau = self.newton_euler(
                    q,
                    scaled::<Joints<R>>(&r, e).as_slice(),
                    Some(a.as_slice()),
                    gravity,
                    None,
                );
                scale_back(tau.as_mut_slice(), -2 * e, "joint forces")?;
            }
        }
        output_in_range(tau.as_slice(), "joint forces")?;
        Ok(JointForces::from_si(tau))
    }

    /// The joint-space inertia `M(q)`, the kinetic-energy metric of the joint space
    /// (eq. 5.16, 5.31), by the composite-rigid-body algorithm: with `Sᵢ` joint `i`'s screw
    /// and `Iᶜₖ` the inertia of links `k..n` together, both in the base frame,
    /// `Mᵢₖ = Sᵢᵀ Iᶜₖ Sₖ` for `i ≤ k`. An error if it is not positive definite (a joint that
    /// moves no mass).
    pub fn joint_inertia(&self, q: &JointPositions<R>) -> Result<JointInertia<R>, DynamicsError> {
        check(q.as_si().as_slice(), "joint value")?;
        let m = self.composite(q);
        inertia_in_range::<R>(&m)?;
        JointInertia::<R>::from_si(m).map_err(|e| match e {
            LinalgError::NotPositiveDefinite { .. } => DynamicsError::SingularInertia,
            e => DynamicsError::Linalg(e),
        })
    }

    /// `M(q)` as a typed matrix only, without the Cholesky factor and inverse that a
    /// [`Metric`] keeps (and without its positive-definiteness check): what `M q̈` needs.
    pub fn joint_inertia_matrix(
        &self,
        q: &JointPositions<R>,
    ) -> Result<JointInertiaMatrix<R>, DynamicsError> {
        check(q.as_si().as_slice(), "joint value")?;
        let m = self.composite(q);
        inertia_in_range::<R>(&m)?;
        Ok(crate::Matrix::from_si(m))
    }

    /// Forward dynamics: the accelerations `q̈ = M(q)⁻¹ (τ − h(q, q̇) − g(q))` the joint
    /// forces `τ` give at `(q, q̇)`. An error if an input is not finite or `M(q)` is not
    /// positive definite.
    pub fn forward_dynamics(
        &self,
        q: &JointPositions<R>,
        q_dot: &JointRates<R>,
        tau: &JointForces<R>,
    ) -> Result<JointAccelerations<R>, DynamicsError> {
        self.forward(q, q_dot, tau, None)
    }

    /// Forward dynamics with wrenches the environment exerts on the links.
    pub fn forward_dynamics_with(
        &self,
        q: &JointPositions<R>,
        q_dot: &JointRates<R>,
        tau: &JointForces<R>,
        external: &LinkWrenches<R>,
    ) -> Result<JointAccelerations<R>, DynamicsError> {
        check_wrenches::<R>(external)?;
        self.forward(q, q_dot, tau, Some(external))
    }

    /// The kinetic energy `½ q̇ᵀ M(q) q̇`, summed over the links as `½ Vₖᵀ Iₖ Vₖ`.
    pub fn kinetic_energy(
        &self,
        q: &JointPositions<R>,
        q_dot: &JointRates<R>,
    ) -> Result<Quantity<Energy>, DynamicsError> {
        self.check_inputs(q, q_dot)?;
        let mut twist = Twist::<Base<R>>::zeros();
        let mut energy = Quantity::from_si(0.0);
        for ((state, inertia), rate) in self
            .kinematics
            .walk(q)
            .zip(self.inertias.as_ref())
            .zip(q_dot.as_si().as_slice())
        {
            twist += Twist::<Base<R>>::from_si_array(times(&state.screw, *rate));
            energy += self
                .placed(inertia, &state.rotation, &state.origin)
                .kinetic_energy(&twist);
        }
        // ½ q̇ᵀ M q̇ is homogeneous of degree 2 in the rates: out of range, it is computed
        // again with the rates near 1 and scaled back.
        if out_of_range(&[energy.si()]) {
            let e = time_exponent(q_dot.as_si().as_slice(), &[]);
            if e != 0 {
                let rates = JointRates::<R>::from_si(scaled::<Joints<R>>(q_dot.as_si(), e));
                let mut inner = [self.kinetic_energy(q, &rates)?.si()];
                scale_back(&mut inner, -2 * e, "kinetic energy")?;
                energy = Quantity::from_si(inner[0]);
            }
        }
        output_in_range(&[energy.si()], "kinetic energy")?;
        Ok(energy)
    }

    /// The potential energy of gravity, `U = −Σ mₖ gᵀ cₖ` (zero with every centre of mass at
    /// the base origin's height), so that `g(q) = ∂U/∂q`.
    pub fn potential_energy(
        &self,
        q: &JointPositions<R>,
    ) -> Result<Quantity<Energy>, DynamicsError> {
        check(q.as_si().as_slice(), "joint value")?;
        let u: f64 = self
            .kinematics
            .walk(q)
            .zip(self.inertias.as_ref())
            .map(|(state, inertia)| {
                let placed = inertia.moved(&state.rotation, &state.origin);
                -self.gravity.acceleration.dot(&placed.first_moment)
            })
            .sum();
        output_in_range(&[u], "potential energy")?;
        Ok(Quantity::from_si(u))
    }

    /// The operational-space inertia `Λ = (J M⁻¹ Jᵀ)⁻¹` at `q` for a Jacobian `J` of the arm
    /// in frame `F` (the tool frame, usually): the kinetic-energy metric of the twists of
    /// `F`, so that `|V|²_Λ` is twice the least kinetic energy of the arm moving `F` with
    /// twist `V` (Khatib 1987). It equals `(J#)ᵀ M J#` for Khatib's dynamically consistent
    /// inverse `J# = J.weighted_right_inverse(&M)` (eq. 5.31). [`DynamicsError::TaskRank`] if
    /// `J` does not have full row rank (fewer than six joints, or a singular configuration).
    pub fn task_inertia<F: Frame>(
        &self,
        q: &JointPositions<R>,
        jacobian: &Jacobian<R, F>,
    ) -> Result<Metric<Mass, TwistShape<F>>, DynamicsError> {
        jacobian.check_finite()?;
        let m = self.joint_inertia(q)?;
        // J M⁻¹ Jᵀ = (L⁻¹ Jᵀ)ᵀ (L⁻¹ Jᵀ) with M = L Lᵀ.
        let jt = jacobian.as_si().transpose();
        let y = <JointCount<R> as Len>::solve_lower(m.cholesky_si(), &jt);
        let mobility =
            Metric::<crate::dimension::Inv<Mass>, WrenchShape<F>>::from_si(y.tr_mul_matrix(&y))
                .map_err(|e| match e {
                    // Positive semi-definite by construction: not definite means J loses rank.
                    LinalgError::NotPositiveDefinite { .. } => DynamicsError::TaskRank {
                        rank: jacobian.rank().unwrap_or(0),
                        required: 6,
                    },
                    e => DynamicsError::Linalg(e),
                })?;
        Ok(mobility.inverse())
    }

    fn check_inputs(
        &self,
        q: &JointPositions<R>,
        q_dot: &JointRates<R>,
    ) -> Result<(), DynamicsError> {
        check(q.as_si().as_slice(), "joint value")?;
        check(q_dot.as_si().as_slice(), "joint rate")
    }

    /// A link's inertia, placed in the base frame by its link frame's pose.
    #[inline(always)]
    fn placed(
        &self,
        inertia: &RawInertia,
        rotation: &Matrix3<f64>,
        origin: &Vector3<f64>,
    ) -> SpatialInertia<Base<R>> {
        SpatialInertia::from_raw(inertia.moved(rotation, origin))
    }

    /// The recursive Newton–Euler algorithm in the base frame (Featherstone, *Rigid Body
    /// Dynamics Algorithms*, §5.3, with every vector in base coordinates): joint forces for
    /// rates `q̇`, accelerations `q̈` (zero if `None`), with or without gravity.
    #[inline(always)]
    fn newton_euler(
        &self,
        q: &JointPositions<R>,
        q_dot: &[f64],
        q_ddot: Option<&[f64]>,
        gravity: bool,
        external: Option<&LinkWrenches<R>>,
    ) -> VectorSi<Joints<R>> {
        self.sweep(q, q_dot, q_ddot, gravity, external, false).0
    }

    /// `M(q)` on bare numbers by the composite-rigid-body algorithm.
    #[inline(always)]
    fn composite(&self, q: &JointPositions<R>) -> MatrixSi<Joints<R>, Joints<R>> {
        let Some((convention, rows, trig)) = self.kinematics.table() else {
            return self.sweep(q, &[], None, false, None, true).1;
        };
        let kinds = <R::Joints as JointList>::KINDS;
        let values = q.as_si().as_slice();
        // Step 0 (to the base) is never taken: M(q) does not depend on the first joint.
        // One joint at a time: the lanes of `trig::sin_cos_all` measured slower here (the
        // Panda's 290 → 330 ns), the recursion overlapping the scalar ones better.
        let mut steps = <JointCount<R> as Len>::array_filled(joint_frames::Step::default());
        for (k, (step, (kind, value))) in steps
            .as_mut()
            .iter_mut()
            .zip(kinds.iter().zip(values))
            .enumerate()
            .skip(1)
        {
            let angle = rows.get(k).map_or(0.0, |row| match kind {
                JointKind::Prismatic => row.theta.si(),
                JointKind::Revolute => row.theta.si() + value,
            });
            let joint = crate::trig::sin_cos(angle);
            *step = joint_frames::step(convention, rows, trig, k, *kind, *value, joint);
        }
        let mut m = <MatrixSi<Joints<R>, Joints<R>> as MatrixStorage<_, _>>::zeros();
        joint_frames::joint_space_inertia(
            steps.as_ref(),
            self.joint_bodies.as_ref(),
            kinds,
            m.as_mut_slice(),
        );
        m
    }

    /// One pass outward and one inward over the links, for the joint forces of a motion
    /// (RNEA) and, if `inertia`, `M(q)` (CRBA) from the same link poses.
    ///
    /// Outward, link `k` adds its joint's twist `Sₖ q̇ₖ` to its parent's twist, and its
    /// acceleration `Sₖ q̈ₖ + Vₖ × Sₖ q̇ₖ` (eq. 5.19: the joint screw turns with the parent);
    /// gravity enters as an upward acceleration of the base, which every link then feels. Each
    /// link needs the wrench `Iₖ Aₖ + Vₖ ×* (Iₖ Vₖ)` less what the environment exerts on it.
    /// Inward, link `k` carries the wrenches of links `k..n` and joint `k` exerts its
    /// pairing with `Sₖ`; the composite inertia `Iᶜₖ` of links `k..n` gives
    /// `Mᵢₖ = Sᵢᵀ Iᶜₖ Sₖ` (`i ≤ k`).
    #[inline(always)]
    fn sweep(
        &self,
        q: &JointPositions<R>,
        q_dot: &[f64],
        q_ddot: Option<&[f64]>,
        gravity: bool,
        external: Option<&LinkWrenches<R>>,
        inertia: bool,
    ) -> Sweep<R> {
        let g = if gravity {
            -self.gravity.acceleration
        } else {
            Vector3::zeros()
        };
        let motion = !q_dot.is_empty();
        let mut twist = Twist::<Base<R>>::zeros();
        let mut acceleration =
            SpatialAcceleration::<Base<R>>::from_si_array([g.x, g.y, g.z, 0.0, 0.0, 0.0]);
        let (bodies, inertias) = (self.bodies.as_ref(), self.inertias.as_ref());
        // What the inward pass needs of each link, on bare numbers (the arrays must not
        // depend on the robot's frame type): its screw, the wrench it needs, its inertia.
        let mut screws = <JointCount<R> as Len>::array_filled((Vector3::zeros(), Vector3::zeros()));
        let mut wrenches = <JointCount<R> as Len>::array_filled([0.0; 6]);
        let mut placed = <JointCount<R> as Len>::array_filled(RawInertia::ZERO);
        let mut walk = self.kinematics.walk(q);
        for (k, ((screw, wrench), (body, local))) in screws
            .as_mut()
            .iter_mut()
            .zip(wrenches.as_mut())
            .zip(bodies.iter().zip(inertias))
            .enumerate()
        {
            let Some(state) = walk.next() else { break };
            *screw = state.screw;
            if motion {
                let rate = q_dot.get(k).copied().unwrap_or(0.0);
                let joint_twist = Twist::<Base<R>>::from_si_array(times(&state.screw, rate));
                twist += joint_twist;
                acceleration += twist.cross_motion(&joint_twist);
                if let Some(q_ddot) = q_ddot {
                    let a = q_ddot.get(k).copied().unwrap_or(0.0);
                    acceleration += SpatialAcceleration::from_si_array(times(&state.screw, a));
                }
                let needed = body.wrench_for(&state.rotation, &state.origin, &twist, &acceleration);
                *wrench = match external.and_then(|w| w.as_ref().get(k)) {
                    Some(pushed) => needed - *pushed,
                    None => needed,
                }
                .to_si_array();
            }
            if inertia {
                if let Some(p) = placed.as_mut().get_mut(k) {
                    *p = local.moved(&state.rotation, &state.origin);
                }
            }
        }
        let mut tau = VectorSi::<Joints<R>>::zeros();
        let mut m = <MatrixSi<Joints<R>, Joints<R>> as MatrixStorage<_, _>>::zeros();
        let mut carried = Wrench::<Base<R>>::zeros();
        let mut composite = RawInertia::ZERO;
        let screws = screws.as_ref();
        let n = screws.len();
        for (k, ((tau_k, screw), (wrench, inertia_k))) in tau
            .as_mut_slice()
            .iter_mut()
            .zip(screws)
            .zip(wrenches.as_ref().iter().zip(placed.as_ref()))
            .enumerate()
            .rev()
        {
            if motion {
                carried += Wrench::<Base<R>>::from_si_array(*wrench);
                let (f, n) = crate::screw::halves(carried.as_si());
                *tau_k = screw.0.dot(&f) + screw.1.dot(&n);
            }
            if inertia {
                composite = composite.add(inertia_k);
                let (f, t) = composite.apply(&screw.0, &screw.1);
                let column = [f.x, f.y, f.z, t.x, t.y, t.z];
                let entries = m.as_mut_slice();
                for (i, other) in screws.iter().enumerate().take(k + 1) {
                    let v = pair(other, &column);
                    // Column-major n × n.
                    if let Some(e) = entries.get_mut(k * n + i) {
                        *e = v;
                    }
                    if let Some(e) = entries.get_mut(i * n + k) {
                        *e = v;
                    }
                }
            }
        }
        (tau, m)
    }

    fn forward(
        &self,
        q: &JointPositions<R>,
        q_dot: &JointRates<R>,
        tau: &JointForces<R>,
        external: Option<&LinkWrenches<R>>,
    ) -> Result<JointAccelerations<R>, DynamicsError> {
        self.check_inputs(q, q_dot)?;
        check(tau.as_si().as_slice(), "joint force")?;
        // With a DH table M(q) is cheaper in the joint frames than in the fused base-frame pass.
        let (bias, m) = if self.kinematics.table().is_some() {
            let bias = self.sweep(q, q_dot.as_si().as_slice(), None, true, external, false);
            (bias.0, self.composite(q))
        } else {
            self.sweep(q, q_dot.as_si().as_slice(), None, true, external, true)
        };
        finite_output(m.as_slice(), "joint-space inertia")?;
        // Without gravity or external wrenches q̈(q, 2ᵉq̇, 2²ᵉτ) = 2²ᵉ q̈(q, q̇, τ): where the
        // bias forces or the answer leave the range from the rates and forces alone, solved
        // again in the time unit that brings them near 1 and scaled back.
        if external.is_none() && self.gravity.is_none() {
            let e = time_exponent(q_dot.as_si().as_slice(), tau.as_si().as_slice());
            if e != 0 && (out_of_range(bias.as_slice()) || out_of_range(tau.as_si().as_slice())) {
                let rates = JointRates::<R>::from_si(scaled::<Joints<R>>(q_dot.as_si(), e));
                let forces = JointForces::<R>::from_si(scaled::<Joints<R>>(tau.as_si(), 2 * e));
                let inner = self.forward(q, &rates, &forces, None)?;
                let mut x = *inner.as_si();
                scale_back(x.as_mut_slice(), -2 * e, "joint accelerations")?;
                return Ok(JointAccelerations::from_si(x));
            }
        }
        finite_output(bias.as_slice(), "bias forces")?;
        let l = <JointCount<R> as Len>::cholesky(&m).ok_or(DynamicsError::SingularInertia)?;
        let mut rhs = *tau.as_si();
        for (r, b) in rhs.as_mut_slice().iter_mut().zip(bias.as_slice()) {
            *r -= b;
        }
        finite_output(rhs.as_slice(), "joint forces less the bias forces")?;
        let y = <JointCount<R> as Len>::solve_lower_vector(&l, &rhs);
        let x = <JointCount<R> as Len>::solve_lower_transpose_vector(&l, &y);
        if !x.as_slice().iter().all(|v| v.is_finite()) {
            return Err(DynamicsError::SingularInertia);
        }
        output_in_range(x.as_slice(), "joint accelerations")?;
        Ok(JointAccelerations::from_si(x))
    }
}

fn check_wrenches<R: Robot>(external: &LinkWrenches<R>) -> Result<(), DynamicsError> {
    match external.as_ref().iter().position(|w| !w.is_finite()) {
        None => Ok(()),
        Some(k) => Err(DynamicsError::ExternalWrench { link: k + 1 }),
    }
}

impl<R: Robot> SerialChain<R> {
    /// The joint-space inertia matrix `M(q)` for the bodies carried by links `1..=n` (body
    /// `k` moves with DH frame `k` and is given in it): [`Dynamics::joint_inertia`] without
    /// keeping the dynamics. An error if a body is not one, or if `M(q)` is not positive
    /// definite (a massless distal chain).
    pub fn joint_inertia(
        &self,
        q: &JointPositions<R>,
        bodies: &Bodies<R>,
    ) -> Result<JointInertia<R>, DynamicsError> {
        Dynamics::new(self.as_robot::<R>(), bodies, Gravity::none())?.joint_inertia(q)
    }
}
