//! Layer 5: inverse kinematics — joint positions, within the joint limits, that put a frame
//! of the robot (its tool, or a link frame) at a target pose in its base.
//!
//! The solver is damped least squares with adaptive (Levenberg–Marquardt) damping and random
//! restarts, built from the library's own consistent parts:
//!
//! - **No mixed norm.** Position and orientation are judged apart, each against its own
//!   tolerance: a [`Quantity<Length>`] and a [`Quantity<Angle>`]. The iteration stops when the
//!   tool point is within the first of its target and the tool's axes within the second — never
//!   on `‖[e_p; e_ω]‖`, which adds metres to radians.
//! - **A typed step.** Each step is the damped weighted inverse of the Jacobian
//!   ([`Matrix::damped_inverse`](crate::Matrix::damped_inverse), eq. 1.79–1.81) applied to the
//!   pose error, a displacement screw `[e_p; e_ω]` (m and rad) at the tool point. Its metrics are
//!   the least-squares cost `|e_p|² + L²|e_ω|²` on displacements and `L²|Δθ|² + |Δd|²` on joint
//!   steps, both in m², with one **characteristic length** `L`: that is the choice the seed says
//!   a weighting of mixed units must make (ch. 4), and it is the user's
//!   ([`IkOptions::characteristic_length`]). Its default is the arm's own at the seed,
//!   `L² = Σ|vᵢ|² / Σ|ωᵢ|²` over the revolute joints' screws at the frame's origin (Angeles'
//!   characteristic length: the one that makes the Jacobian's displacement and turn rows alike),
//!   0.44 m for the Panda at the middle of its ranges; it took a sixth fewer iterations than the ratio of the two
//!   tolerances (1 m for TRAC-IK's 10 µm and 10 µrad), the other natural choice. The
//!   damping is `λ = μ (λ₀ + cost / L²)` (Sugihara's rule, made dimensionless), its factor `μ`
//!   starting at a tenth, raised tenfold on a step that does not lower the cost and lowered
//!   fourfold (to no less than a tenth) on one that does; an attempt ends after four steps in a
//!   row that lower the cost by less than 1 %.
//! - **Limits.** A joint that the step would push past a limit is set at the limit and the
//!   other joints take the error that leaves (one pass of an active set: clamping the whole step
//!   turns it away from the target near the limits, and cost the Panda 0.3 % of TRAC-IK's
//!   targets); every iterate is within the chain's joint limits, so no answer leaves them.
//! - **Objectives.** A posture, or the middle of the ranges, pulls the joints along the motions
//!   the target does not see, `(I − J⁺J) z`, in every iteration until the tolerances are met:
//!   it chooses among the solutions of a redundant arm. It does not go on optimising once one
//!   is found.
//! - **Restarts.** When an attempt stalls (a local minimum, a joint held at a limit), the next
//!   starts from joint positions drawn uniformly within the limits (revolute joints without
//!   limits in `[−π, π]`, prismatic ones within `L` of the seed), from a deterministic
//!   generator seeded by [`IkOptions::random_seed`], until the attempts or the time budget
//!   run out.
//!
//! The answer does not depend on the units the arm is described in: the same arm in
//! millimetres, with `L` and the tolerances in millimetres, takes the same steps.
//!
//! ```
//! use kinestat::catalogue::{self, Panda};
//! use kinestat::ik::{IkOptions, Target};
//! use kinestat::robot::{JointPositions, Tool};
//! use kinestat::units::{m, rad};
//! let panda = catalogue::panda();
//! let goal = panda.tool_pose(&JointPositions::from_si_array([0.3, -0.4, 0.2, -2.0, 0.1, 1.9, 0.5])).unwrap();
//! // Restarts counted, not timed (the default is a 5 ms budget), as in a test.
//! let options = IkOptions::default().budget(None).attempts(100);
//! let solution = panda
//!     .inverse_kinematics(&Target::<Tool<Panda>>::pose(&goal), &panda.limits().middle(), &options)
//!     .unwrap();
//! let reached = panda.tool_pose(&solution.joints).unwrap();
//! assert!((reached.translation.vector - goal.translation.vector).norm() < 1e-5);
//! assert!(solution.position_error <= 1e-5 * m && solution.orientation_error <= 1e-5 * rad);
//! assert!(panda.limits().contains(&solution.joints));
//! ```
//!
//! A target is the pose of one frame of the robot it is solved for; a target of another
//! robot's tool does not compile:
//!
//! ```compile_fail
//! use kinestat::catalogue::{self, Panda, Ur5};
//! use kinestat::ik::{IkOptions, Target};
//! use kinestat::robot::Tool;
//! let panda = catalogue::panda();
//! let target = Target::<Tool<Ur5>>::pose(&kinestat::nalgebra::Isometry3::identity());
//! let _ = panda.inverse_kinematics(&target, &panda.limits().middle(), &IkOptions::default());
//! ```

use core::fmt;
use core::marker::PhantomData;
#[cfg(not(any(feature = "std", test)))]
use num_traits::Float as _;

use nalgebra::{Isometry3, Matrix3, Vector3};

use crate::dimension::{Angle, Dimensionless, Length, Prod, Quantity};
use crate::dynamics::Kinematics;
use crate::frame::Frame;
use crate::joint::{JointKind, JointList};
use crate::limits::JointLimits;
use crate::metric::Metric;
use crate::robot::{JacobianScale, JointPositions, Joints, Link, Robot, Tool};
use crate::screw::TwistShape;
use crate::space::Shape;
use crate::typelevel::storage::{MatrixStorage, Size, VectorStorage};

/// The pose wanted for frame `F` of a robot (its [`Tool`] or a [`Link`] frame), in the robot's
/// base frame, with the directions left free.
///
/// Bounds are per axis of the target frame, as TRAC-IK's: a deviation within a bound costs
/// nothing, an infinite bound frees the direction. [`Target::position`] frees the orientation;
/// [`Target::free_rotation_about_z`] frees the turn about the target's z axis (a pointing task,
/// a symmetric tool).
pub struct Target<F> {
    rotation: Matrix3<f64>,
    position: Vector3<f64>,
    /// Half-widths of the accepted box in the target's axes, in m: 0 exact, ∞ free.
    position_bounds: [f64; 3],
    /// The same for the rotation vector of the remaining turn, in rad.
    orientation_bounds: [f64; 3],
    frame: PhantomData<fn() -> F>,
}

impl<F> Clone for Target<F> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<F> Copy for Target<F> {}

impl<F: Frame> fmt::Debug for Target<F> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Target")
            .field("frame", &crate::space::TagName::of::<F>())
            .field("rotation", &self.rotation)
            .field("position", &self.position)
            .field("position_bounds", &self.position_bounds)
            .field("orientation_bounds", &self.orientation_bounds)
            .finish()
    }
}

impl<R: Robot> Target<Tool<R>> {
    /// The whole pose of robot `R`'s tool in its base frame, the robot inferred from the chain
    /// the target is solved on: `panda.inverse_kinematics(&Target::tool(&pose), …)`.
    ///
    /// ```
    /// use kinestat::{catalogue, ik::{IkOptions, Target}, robot::JointPositions};
    /// let ur5 = catalogue::ur5();
    /// let goal = ur5.tool_pose(&JointPositions::from_si_array([0.4, -1.1, 1.3, -0.5, 1.2, 0.2])).unwrap();
    /// let options = IkOptions::default().budget(None).attempts(100); // counted, not timed
    /// let solution = ur5.inverse_kinematics(&Target::tool(&goal), &ur5.limits().middle(), &options);
    /// assert!(solution.is_ok());
    /// ```
    pub fn tool(pose_in_base: &Isometry3<f64>) -> Self {
        Self::pose(pose_in_base)
    }
}

impl<F: Frame> Target<F> {
    /// The whole pose of frame `F` in the base frame.
    pub fn pose(pose_in_base: &Isometry3<f64>) -> Self {
        Target {
            rotation: *pose_in_base.rotation.to_rotation_matrix().matrix(),
            position: pose_in_base.translation.vector,
            position_bounds: [0.0; 3],
            orientation_bounds: [0.0; 3],
            frame: PhantomData,
        }
    }

    /// The position of frame `F`'s origin only: any orientation will do (a five-joint arm, a
    /// point to touch).
    pub fn position(point: [Quantity<Length>; 3]) -> Self {
        Target {
            rotation: Matrix3::identity(),
            position: Vector3::from(point.map(|x| x.si())),
            position_bounds: [0.0; 3],
            orientation_bounds: [f64::INFINITY; 3],
            frame: PhantomData,
        }
    }

    /// The same target with the turn about its z axis left free: frame `F`'s z axis must point
    /// along the target's, at the target's origin.
    pub fn free_rotation_about_z(mut self) -> Self {
        self.orientation_bounds[2] = f64::INFINITY;
        self
    }

    /// The same target, satisfied anywhere within `±bounds` of its origin along its own axes
    /// (a bound of infinity frees the axis).
    pub fn with_position_bounds(mut self, bounds: [Quantity<Length>; 3]) -> Self {
        self.position_bounds = bounds.map(|b| b.si());
        self
    }

    /// The same target, satisfied by any orientation whose rotation vector from the target,
    /// in the target's axes, is within `±bounds` (a bound of infinity frees the axis). The
    /// components of a rotation vector are exact turns about the target's axes only where the
    /// other components vanish: a freed axis is exact at a solution, a finite box of large
    /// angles on several axes is an approximation of "within these turns".
    pub fn with_orientation_bounds(mut self, bounds: [Quantity<Angle>; 3]) -> Self {
        self.orientation_bounds = bounds.map(|b| b.si());
        self
    }

    /// The target pose in the base frame.
    pub fn pose_in_base(&self) -> Isometry3<f64> {
        Isometry3::from_parts(
            self.position.into(),
            nalgebra::UnitQuaternion::from_rotation_matrix(
                &nalgebra::Rotation3::from_matrix_unchecked(self.rotation),
            ),
        )
    }
}

mod sealed {
    pub trait Sealed {}
}

/// A frame of robot `R` whose pose a chain computes: its [`Tool<R>`] and its link frames
/// [`Link<R, I>`]. Sealed.
#[diagnostic::on_unimplemented(
    message = "`{Self}` is not a frame of robot `{R}`",
    label = "an inverse-kinematics target of `{R}` is the pose of its tool or of one of its link frames",
    note = "a target of another robot, or of a world frame, must first be moved into the robot's base by a typed transform"
)]
pub trait ChainFrame<R: Robot>: Frame + sealed::Sealed {
    /// The link frame, or `None` for the tool.
    #[doc(hidden)]
    const LINK: Option<usize>;
}

impl<R: Robot> sealed::Sealed for Tool<R> {}
// Not listed as "other types that implement" it: the error's note says what a target is.
#[diagnostic::do_not_recommend]
impl<R: Robot> ChainFrame<R> for Tool<R> {
    const LINK: Option<usize> = None;
}
impl<R: Robot, const I: usize> sealed::Sealed for Link<R, I> {}
#[diagnostic::do_not_recommend]
impl<R: Robot, const I: usize> ChainFrame<R> for Link<R, I> {
    const LINK: Option<usize> = Some(I);
}

/// A null-space objective: what the solver does with the joints' freedom that the target
/// leaves (a redundant arm, a free direction), without disturbing the target.
#[non_exhaustive]
pub enum Objective<R: Robot> {
    /// None: the least `L²|Δθ|² + |Δd|²` step each iteration.
    None,
    /// Move towards a posture, a fraction `gain` (0 to 1) of the way each iteration.
    Posture {
        /// The preferred joint positions.
        posture: JointPositions<R>,
        /// The fraction of the way, dimensionless.
        gain: f64,
    },
    /// Move towards the middle of the joint ranges (away from the limits), a fraction `gain`
    /// of the way each iteration.
    CentreOfLimits {
        /// The fraction of the way, dimensionless.
        gain: f64,
    },
}

/// How to solve: tolerances, the characteristic length, the budget, the restarts and a
/// null-space objective. [`IkOptions::default`] is TRAC-IK's protocol: 10 µm and 10 µrad,
/// 5 ms.
pub struct IkOptions<R: Robot> {
    position_tolerance: Quantity<Length>,
    orientation_tolerance: Quantity<Angle>,
    length: Option<Quantity<Length>>,
    iterations: u32,
    attempts: u32,
    #[cfg(feature = "std")]
    budget: Option<core::time::Duration>,
    random_seed: u64,
    damping: f64,
    objective: Objective<R>,
}

impl<R: Robot> Default for IkOptions<R> {
    fn default() -> Self {
        IkOptions {
            position_tolerance: Quantity::from_si(1e-5),
            orientation_tolerance: Quantity::from_si(1e-5),
            length: None,
            iterations: 60,
            attempts: if cfg!(feature = "std") { u32::MAX } else { 100 },
            #[cfg(feature = "std")]
            budget: Some(core::time::Duration::from_millis(5)),
            random_seed: 0x5eed_1995,
            damping: 1e-6,
            objective: Objective::None,
        }
    }
}

impl<R: Robot> IkOptions<R> {
    /// The tolerances: the distance of frame `F`'s origin from the target's, and the angle of
    /// the turn from its axes to the target's (both after the target's bounds).
    pub fn tolerances(mut self, position: Quantity<Length>, orientation: Quantity<Angle>) -> Self {
        self.position_tolerance = position;
        self.orientation_tolerance = orientation;
        self
    }

    /// The characteristic length `L` that weighs a turn against a displacement (a turn of
    /// `1 rad` costs as much as `L` of displacement) and a joint's turn against a joint's
    /// slide. Default: the arm's at the seed (see the [module docs](self)), or, for an arm
    /// without revolute joints, position tolerance / orientation tolerance.
    pub fn characteristic_length(mut self, length: Quantity<Length>) -> Self {
        self.length = Some(length);
        self
    }

    /// Iterations per attempt before a restart (default 60).
    pub fn iterations(mut self, iterations: u32) -> Self {
        self.iterations = iterations;
        self
    }

    /// The number of attempts: the first from the seed, the others from random joint positions
    /// (default unbounded with `std`, where the time budget ends the search; 100 without).
    pub fn attempts(mut self, attempts: u32) -> Self {
        self.attempts = attempts;
        self
    }

    /// The time budget (default 5 ms), or `None` for attempts alone — the search is then
    /// deterministic. Needs the standard library's clock (feature `std`).
    #[cfg(feature = "std")]
    #[cfg_attr(docsrs, doc(cfg(feature = "std")))]
    pub fn budget(mut self, budget: Option<core::time::Duration>) -> Self {
        self.budget = budget;
        self
    }

    /// The seed of the generator of restart positions.
    pub fn random_seed(mut self, seed: u64) -> Self {
        self.random_seed = seed;
        self
    }

    /// The least damping `λ₀` (dimensionless, default 1e-6).
    pub fn damping(mut self, lambda: f64) -> Self {
        self.damping = lambda;
        self
    }

    /// A null-space objective (default none).
    pub fn objective(mut self, objective: Objective<R>) -> Self {
        self.objective = objective;
        self
    }
}

/// An answer: joint positions within the limits, and how close they put the frame.
pub struct Solution<R: Robot> {
    /// The joint positions.
    pub joints: JointPositions<R>,
    /// The distance from the frame's origin to the target's (after the bounds).
    pub position_error: Quantity<Length>,
    /// The angle of the turn from the frame's axes to the target's (after the bounds).
    pub orientation_error: Quantity<Angle>,
    /// Attempts made, the first from the seed.
    pub attempts: u32,
    /// Iterations in all attempts.
    pub iterations: u32,
}

/// Why there is no answer.
#[non_exhaustive]
pub enum IkError<R: Robot> {
    /// The tolerances were not met within the budget or the attempts: the best joint
    /// positions found and their remaining errors.
    NotReached(Solution<R>),
    /// The target or the seed has a NaN or infinite number.
    NotFinite {
        /// `"target"` or `"seed"`.
        input: &'static str,
        /// The value.
        value: f64,
    },
    /// An option or a bound is not usable: a tolerance, length or bound that is not positive
    /// (zero for bounds is allowed), a negative damping, a gain outside 0 to 1.
    InvalidOption {
        /// Which option.
        option: &'static str,
        /// Its value in SI.
        value: f64,
    },
    /// The step failed in the linear algebra (numbers beyond the range of `f64`).
    Linalg(crate::LinalgError),
}

impl<R: Robot> fmt::Display for IkError<R> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            IkError::NotReached(best) => write!(
                f,
                "target not reached in {} attempts ({} iterations): the best joint positions found leave {} m and {} rad",
                best.attempts,
                best.iterations,
                best.position_error.si(),
                best.orientation_error.si()
            ),
            IkError::NotFinite { input, value } => write!(f, "the {input} is not finite ({value})"),
            IkError::InvalidOption { option, value } => {
                write!(f, "the option {option} cannot be {value}")
            }
            IkError::Linalg(e) => write!(f, "{e}"),
        }
    }
}

impl<R: Robot> core::error::Error for IkError<R> {}

// By hand: derives would ask the robot type itself to be `Clone`, `Debug`, ….
macro_rules! copy_and_eq {
    ($($name:ident),*) => {$(
        impl<R: Robot> Clone for $name<R> {
            fn clone(&self) -> Self {
                *self
            }
        }
        impl<R: Robot> Copy for $name<R> {}
    )*};
}
copy_and_eq!(Objective, IkOptions, Solution, IkError);

impl<R: Robot> PartialEq for IkError<R> {
    fn eq(&self, other: &Self) -> bool {
        match (self, other) {
            (IkError::NotReached(a), IkError::NotReached(b)) => a == b,
            (IkError::NotFinite { input, value }, IkError::NotFinite { input: i, value: v }) => {
                (input, value.to_bits()) == (i, v.to_bits())
            }
            (
                IkError::InvalidOption { option, value },
                IkError::InvalidOption {
                    option: o,
                    value: v,
                },
            ) => (option, value.to_bits()) == (o, v.to_bits()),
            (IkError::Linalg(a), IkError::Linalg(b)) => a == b,
            _ => false,
        }
    }
}

impl<R: Robot> fmt::Debug for Objective<R> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Objective::None => f.write_str("None"),
            Objective::Posture { posture, gain } => f
                .debug_struct("Posture")
                .field("posture", posture)
                .field("gain", gain)
                .finish(),
            Objective::CentreOfLimits { gain } => f
                .debug_struct("CentreOfLimits")
                .field("gain", gain)
                .finish(),
        }
    }
}

impl<R: Robot> fmt::Debug for IkOptions<R> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut out = f.debug_struct("IkOptions");
        out.field("position_tolerance", &self.position_tolerance)
            .field("orientation_tolerance", &self.orientation_tolerance)
            .field("characteristic_length", &self.length)
            .field("iterations", &self.iterations)
            .field("attempts", &self.attempts);
        #[cfg(feature = "std")]
        out.field("budget", &self.budget);
        out.field("random_seed", &self.random_seed)
            .field("damping", &self.damping)
            .field("objective", &self.objective)
            .finish()
    }
}

impl<R: Robot> fmt::Debug for Solution<R> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Solution")
            .field("joints", &self.joints)
            .field("position_error", &self.position_error)
            .field("orientation_error", &self.orientation_error)
            .field("attempts", &self.attempts)
            .field("iterations", &self.iterations)
            .finish()
    }
}

impl<R: Robot> fmt::Debug for IkError<R> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            IkError::NotReached(best) => f.debug_tuple("NotReached").field(best).finish(),
            IkError::NotFinite { input, value } => f
                .debug_struct("NotFinite")
                .field("input", input)
                .field("value", value)
                .finish(),
            IkError::InvalidOption { option, value } => f
                .debug_struct("InvalidOption")
                .field("option", option)
                .field("value", value)
                .finish(),
            IkError::Linalg(e) => f.debug_tuple("Linalg").field(e).finish(),
        }
    }
}

impl<R: Robot> PartialEq for Solution<R> {
    fn eq(&self, other: &Self) -> bool {
        (
            self.joints,
            self.position_error,
            self.orientation_error,
            self.attempts,
            self.iterations,
        ) == (
            other.joints,
            other.position_error,
            other.orientation_error,
            other.attempts,
            other.iterations,
        )
    }
}

/// The joint positions that put frame `F` of the chain at `target`, starting from `seed`
/// (clamped to the joint limits); see the [module docs](self) for the method.
///
/// **Range.** The solver's costs are squares of lengths: it is right (the same joints as in
/// any other unit, eq. 4.26) for arms whose lengths and tolerances lie within 1e-150 to 1e150
/// m, and outside that an error ([`IkError::InvalidOption`] for a characteristic length that
/// is no number, or [`IkError::NotReached`]), never a wrong answer (`tests/range.rs`).
pub fn solve<R, K, F>(
    chain: &K,
    target: &Target<F>,
    seed: &JointPositions<R>,
    options: &IkOptions<R>,
) -> Result<Solution<R>, IkError<R>>
where
    R: Robot,
    K: Kinematics<R>,
    F: ChainFrame<R>,
{
    if let Some(&value) = seed.as_si_slice().iter().find(|v| !v.is_finite()) {
        return Err(IkError::NotFinite {
            input: "seed",
            value,
        });
    }
    let problem = Problem::new(chain, target, options, seed)?;
    problem.solve(seed)
}

type Len<R> = <<Joints<R> as Shape>::Len as Size>::Vector;
type Columns<R, F> = crate::matrix::MatrixSi<TwistShape<F>, Joints<R>>;
type JointMetric<R> = Metric<Prod<JacobianScale<R>, JacobianScale<R>>, Joints<R>>;

/// One target on one chain, with its metrics, checked.
struct Problem<'a, R: Robot, K, F: Frame> {
    chain: &'a K,
    target: &'a Target<F>,
    options: &'a IkOptions<R>,
    /// `L²` in m².
    length2: f64,
    twist_metric: Metric<Dimensionless, TwistShape<F>>,
    joint_metric: JointMetric<R>,
    /// Rows of the error the bounds leave free (infinite bound).
    free: [bool; 6],
    bounds: [f64; 6],
    tool: (Matrix3<f64>, Vector3<f64>),
    limits: JointLimits<R>,
}

/// The state of the chain at one configuration: the error in the target's axes after the
/// bounds, and its cost.
struct Error {
    e: [f64; 6],
    position: f64,
    orientation: f64,
    cost: f64,
}

impl<'a, R: Robot, K: Kinematics<R>, F: ChainFrame<R>> Problem<'a, R, K, F> {
    fn new(
        chain: &'a K,
        target: &'a Target<F>,
        options: &'a IkOptions<R>,
        seed: &JointPositions<R>,
    ) -> Result<Self, IkError<R>> {
        let invalid = |option, value| Err(IkError::InvalidOption { option, value });
        let (tp, to) = (
            options.position_tolerance.si(),
            options.orientation_tolerance.si(),
        );
        if !(tp > 0.0 && tp.is_finite()) {
            return invalid("position tolerance", tp);
        }
        if !(to > 0.0 && to.is_finite()) {
            return invalid("orientation tolerance", to);
        }
        let length = match options.length {
            Some(l) => l.si(),
            None => characteristic_length(chain, &chain.limits().clamp(seed), F::LINK)
                .unwrap_or(tp / to),
        };
        let length2 = length * length;
        if !(length > 0.0 && length2.is_finite() && length2 > 0.0) {
            return invalid("characteristic length", length);
        }
        if !(options.damping >= 0.0 && options.damping.is_finite()) {
            return invalid("damping", options.damping);
        }
        match options.objective {
            Objective::Posture { gain, .. } | Objective::CentreOfLimits { gain }
                if !(0.0..=1.0).contains(&gain) =>
            {
                return invalid("objective gain", gain)
            }
            _ => {}
        }
        let mut bounds = [0.0; 6];
        for (b, &v) in bounds.iter_mut().zip(
            target
                .position_bounds
                .iter()
                .chain(&target.orientation_bounds),
        ) {
            if !(v >= 0.0) {
                return invalid("target bound", v);
            }
            *b = v;
        }
        let values = target.rotation.iter().chain(target.position.iter());
        if let Some(&value) = values.into_iter().find(|v| !v.is_finite()) {
            return Err(IkError::NotFinite {
                input: "target",
                value,
            });
        }
        let twist_metric = Metric::from_diagonal_si_fn(|i| if i < 3 { 1.0 } else { length2 })
            .map_err(IkError::Linalg)?;
        let kinds = <R::Joints as JointList>::KINDS;
        let joint_metric = Metric::from_diagonal_si_fn(|i| match kinds.get(i) {
            Some(JointKind::Prismatic) => 1.0,
            _ => length2,
        })
        .map_err(IkError::Linalg)?;
        Ok(Problem {
            chain,
            target,
            options,
            length2,
            twist_metric,
            joint_metric,
            free: bounds.map(|b| b == f64::INFINITY),
            bounds,
            tool: chain.tool(),
            limits: *chain.limits(),
        })
    }

    /// The pose of frame `F` and the Jacobian at its origin in the target's axes, free rows
    /// zeroed, written into `jacobian`.
    fn pose_and_jacobian(
        &self,
        q: &JointPositions<R>,
        jacobian: Option<&mut Columns<R, F>>,
    ) -> (Matrix3<f64>, Vector3<f64>) {
        let link = F::LINK.unwrap_or(usize::MAX);
        let (rotation, origin, screws) = frame_and_screws(self.chain, self.tool, q, F::LINK);
        if let Some(jacobian) = jacobian {
            let rt = self.target.rotation.transpose();
            for (k, (column, (v, w))) in jacobian
                .as_mut_slice()
                .chunks_exact_mut(6)
                .zip(screws.as_ref())
                .enumerate()
            {
                if k >= link {
                    column.fill(0.0);
                    continue;
                }
                // The screw at the frame's origin, in the target's axes.
                let (v, w) = (rt * (v + w.cross(&origin)), rt * w);
                for (i, (x, value)) in column
                    .iter_mut()
                    .zip([v.x, v.y, v.z, w.x, w.y, w.z])
                    .enumerate()
                {
                    *x = if self.free.get(i) == Some(&true) {
                        0.0
                    } else {
                        value
                    };
                }
            }
        }
        (rotation, origin)
    }

    /// The error at a pose: `[e_p; e_ω]` in the target's axes, each component less its bound.
    fn error(&self, (rotation, origin): (Matrix3<f64>, Vector3<f64>)) -> Error {
        let rt = self.target.rotation.transpose();
        let p = rt * (self.target.position - origin);
        // The turn that takes the frame's axes to the target's, in the target's axes:
        // Rₜᵀ log(Rₜ R_Fᵀ) Rₜ = log(R_Fᵀ Rₜ).
        let w = rotation_log(&(rotation.transpose() * self.target.rotation));
        let mut e = [p.x, p.y, p.z, w.x, w.y, w.z];
        for (x, &b) in e.iter_mut().zip(&self.bounds) {
            *x = x.signum() * (x.abs() - b).max(0.0);
        }
        let [a, b, c, d, f, g] = e;
        let position = (a * a + b * b + c * c).sqrt();
        let orientation = (d * d + f * f + g * g).sqrt();
        Error {
            e,
            position,
            orientation,
            cost: position * position + self.length2 * orientation * orientation,
        }
    }

    fn converged(&self, e: &Error) -> bool {
        e.position <= self.options.position_tolerance.si()
            && e.orientation <= self.options.orientation_tolerance.si()
    }

    fn solve(&self, seed: &JointPositions<R>) -> Result<Solution<R>, IkError<R>> {
        #[cfg(feature = "std")]
        let deadline = self
            .options
            .budget
            .and_then(|b| std::time::Instant::now().checked_add(b));
        let mut random = SplitMix64(self.options.random_seed);
        let mut q = self.limits.clamp(seed);
        let mut best: Option<(f64, Solution<R>)> = None;
        let mut iterations = 0u32;
        let mut jacobian = <Columns<R, F> as MatrixStorage<_, _>>::zeros();
        let mut trial_jacobian = jacobian;
        let mut attempts = 0;
        for attempt in 1..=self.options.attempts.max(1) {
            attempts = attempt;
            if attempt > 1 {
                q = self.random_configuration(seed, &mut random);
            }
            let mut error = self.error(self.pose_and_jacobian(&q, Some(&mut jacobian)));
            let mut mu = 0.1;
            let mut stalled = 0;
            for _ in 0..self.options.iterations {
                if self.converged(&error) {
                    break;
                }
                #[cfg(feature = "std")]
                if deadline.is_some_and(|d| std::time::Instant::now() >= d) {
                    break;
                }
                iterations = iterations.saturating_add(1);
                let lambda = mu * (self.options.damping + error.cost / self.length2);
                let step = self.step(&jacobian, &error, &q, lambda, mu)?;
                let trial = self.limits.clamp(&(q + step));
                let trial_error =
                    self.error(self.pose_and_jacobian(&trial, Some(&mut trial_jacobian)));
                if trial_error.cost < error.cost {
                    stalled = if trial_error.cost > 0.99 * error.cost {
                        stalled + 1
                    } else {
                        0
                    };
                    q = trial;
                    error = trial_error;
                    core::mem::swap(&mut jacobian, &mut trial_jacobian);
                    mu = (mu * 0.25).max(0.1);
                } else {
                    mu *= 10.0;
                    stalled += 1;
                }
                // (A growing damping shortens the steps until they stall too.)
                if stalled > 3 {
                    break;
                }
            }
            let solution = Solution {
                joints: q,
                position_error: Quantity::from_si(error.position),
                orientation_error: Quantity::from_si(error.orientation),
                attempts: attempt,
                iterations,
            };
            if self.converged(&error) {
                return Ok(solution);
            }
            if best.as_ref().is_none_or(|(cost, _)| error.cost < *cost) {
                best = Some((error.cost, solution));
            }
            #[cfg(feature = "std")]
            if deadline.is_some_and(|d| std::time::Instant::now() >= d) {
                break;
            }
        }
        let mut best = best.map_or_else(
            || Solution {
                joints: q,
                position_error: Quantity::from_si(f64::INFINITY),
                orientation_error: Quantity::from_si(f64::INFINITY),
                attempts: 0,
                iterations,
            },
            |(_, s)| s,
        );
        best.iterations = iterations;
        best.attempts = attempts;
        Err(IkError::NotReached(best))
    }

    /// The damped weighted step `Δq = (Jᵀ M_v J + λ M_q)⁻¹ Jᵀ M_v e` (the damped inverse of
    /// eq. 1.79–1.81 applied to the error), plus the objective's motion `z` less the part of it
    /// the target sees, `J⁺_λ J z`.
    fn step(
        &self,
        jacobian: &Columns<R, F>,
        error: &Error,
        q: &JointPositions<R>,
        lambda: f64,
        mu: f64,
    ) -> Result<JointPositions<R>, IkError<R>> {
        let overflow = IkError::Linalg(crate::LinalgError::Overflow {
            algorithm: "inverse kinematics step",
        });
        let e: crate::space::VectorSi<TwistShape<F>> = VectorStorage::from_slice(&error.e);
        let j = crate::chain::Jacobian::<R, F>::from_si(*jacobian);
        let mut solver = j
            .damped_solve_si(&self.twist_metric, &self.joint_metric, lambda)
            .map_err(IkError::Linalg)?;
        let mut step: Len<R> = solver.solve(&e).ok_or(overflow)?;
        // Joints the step would push past a limit go to the limit, and the others take the
        // error that leaves (one pass of an active set): clamping the whole step instead
        // turns it away from the target near the limits.
        let (lower, upper) = (
            self.limits.lower().as_si_slice(),
            self.limits.upper().as_si_slice(),
        );
        let x = q.as_si_slice();
        let mut blocked = <<Joints<R> as Shape>::Len as Size>::array_filled(false);
        let mut any = false;
        for (i, (b, s)) in blocked.as_mut().iter_mut().zip(step.as_slice()).enumerate() {
            let to = x.get(i).copied().unwrap_or(0.0) + s;
            *b =
                !(lower.get(i).is_some_and(|l| *l <= to) && upper.get(i).is_some_and(|u| to <= *u));
            any |= *b;
        }
        if any {
            let mut free = *jacobian;
            let mut pinned: Len<R> = VectorStorage::zeros();
            for (i, ((column, p), &b)) in free
                .as_mut_slice()
                .chunks_exact_mut(6)
                .zip(pinned.as_mut_slice())
                .zip(blocked.as_ref())
                .enumerate()
            {
                if b {
                    let to = x.get(i).copied().unwrap_or(0.0)
                        + step.as_slice().get(i).copied().unwrap_or(0.0);
                    let limit = to
                        .max(lower.get(i).copied().unwrap_or(0.0))
                        .min(upper.get(i).copied().unwrap_or(0.0));
                    *p = limit - x.get(i).copied().unwrap_or(0.0);
                    column.fill(0.0);
                }
            }
            let rest = e - jacobian.mul_vector(&pinned);
            solver = crate::chain::Jacobian::<R, F>::from_si(free)
                .damped_solve_si(&self.twist_metric, &self.joint_metric, lambda)
                .map_err(IkError::Linalg)?;
            step = solver.solve(&rest).ok_or(overflow)? + pinned;
        }
        let toward = match self.options.objective {
            Objective::None => None,
            Objective::Posture { posture, gain } => Some((posture, gain)),
            Objective::CentreOfLimits { gain } => Some((self.limits.middle(), gain)),
        };
        if let Some((reference, gain)) = toward {
            // Shortened with the damping, so that a rejected step shortens it too.
            let gain = gain / mu.max(1.0);
            let (r, x) = (reference.as_si_slice(), q.as_si_slice());
            let z: Len<R> =
                VectorStorage::from_array(<Joints<R> as Shape>::Len::array_from_fn(|i| {
                    gain * (r.get(i).copied().unwrap_or(0.0) - x.get(i).copied().unwrap_or(0.0))
                }));
            let seen = solver.solve(&jacobian.mul_vector(&z)).ok_or(overflow)?;
            for ((s, z), seen) in step
                .as_mut_slice()
                .iter_mut()
                .zip(z.as_slice())
                .zip(seen.as_slice())
            {
                *s += z - seen;
            }
        }
        Ok(JointPositions::from_si(step))
    }

    /// Joint positions drawn uniformly within the limits.
    fn random_configuration(
        &self,
        seed: &JointPositions<R>,
        random: &mut SplitMix64,
    ) -> JointPositions<R> {
        let (lower, upper) = (
            self.limits.lower().as_si().as_slice(),
            self.limits.upper().as_si().as_slice(),
        );
        let kinds = <R::Joints as JointList>::KINDS;
        let length = self.length2.sqrt();
        let seed = seed.as_si().as_slice();
        JointPositions::from_si_fn(|i| {
            let (l, u) = (
                lower.get(i).copied().unwrap_or(0.0),
                upper.get(i).copied().unwrap_or(0.0),
            );
            let around = seed.get(i).copied().unwrap_or(0.0);
            let (l, u) = match kinds.get(i) {
                Some(JointKind::Prismatic) => (l.max(around - length), u.min(around + length)),
                _ => (l.max(-core::f64::consts::PI), u.min(core::f64::consts::PI)),
            };
            // A range the window misses (limits far from the seed): the limits' own middle.
            if l <= u {
                l + (u - l) * random.unit()
            } else {
                0.5 * (lower.get(i).copied().unwrap_or(0.0) + upper.get(i).copied().unwrap_or(0.0))
            }
        })
    }
}

/// The joints' screws at the base origin (zero beyond `link`), and the pose of frame `link`
/// (the tool for `None`, `tool` being its pose in the last link) — one walk of the chain.
#[inline]
fn frame_and_screws<R: Robot, K: Kinematics<R>>(
    chain: &K,
    tool: (Matrix3<f64>, Vector3<f64>),
    q: &JointPositions<R>,
    link: Option<usize>,
) -> (Matrix3<f64>, Vector3<f64>, Screws<R>) {
    let mut screws =
        <<Joints<R> as Shape>::Len as Size>::array_filled((Vector3::zeros(), Vector3::zeros()));
    let (mut rotation, mut origin) = (Matrix3::identity(), Vector3::zeros());
    let count = link.unwrap_or(usize::MAX);
    for (state, screw) in chain.walk(q).zip(screws.as_mut()).take(count) {
        *screw = state.screw;
        rotation = state.rotation;
        origin = state.origin;
    }
    if link.is_none() {
        let (r, p) = tool;
        origin += rotation * p;
        rotation *= r;
    }
    (rotation, origin, screws)
}

/// Each joint's screw `(v, ω)` at the base origin.
type Screws<R> = <<Joints<R> as Shape>::Len as Size>::Array<(Vector3<f64>, Vector3<f64>)>;

/// The characteristic length of the arm at `q` for the frame at `link` (the tool for `None`):
/// `L² = Σ|vᵢ|² / Σ|ωᵢ|²` over the revolute joints' screws at the frame's origin — the length
/// that makes the Jacobian's rows of displacement and of turn alike in size (Angeles' notion of
/// a characteristic length), `None` without a revolute joint that moves the frame.
fn characteristic_length<R: Robot, K: Kinematics<R>>(
    chain: &K,
    q: &JointPositions<R>,
    link: Option<usize>,
) -> Option<f64> {
    let count = link.unwrap_or(usize::MAX);
    let (_, origin, screws) = frame_and_screws(chain, chain.tool(), q, link);
    let (mut linear, mut angular) = (0.0, 0.0);
    for (v, w) in screws.as_ref().iter().take(count) {
        let at = v + w.cross(&origin);
        if w.norm_squared() > 0.0 {
            linear += at.norm_squared();
            angular += w.norm_squared();
        }
    }
    let length = (linear / angular).sqrt();
    (length > 0.0 && length.is_finite()).then_some(length)
}

/// The rotation vector `θ a` of a rotation matrix, accurate at every angle: from the
/// skew-symmetric part below π/2 (where `acos` of the trace loses half the digits near 0), from
/// the symmetric part above.
pub(crate) fn rotation_log(r: &Matrix3<f64>) -> Vector3<f64> {
    let v = 0.5 * Vector3::new(r.m32 - r.m23, r.m13 - r.m31, r.m21 - r.m12);
    let s = v.norm();
    let c = 0.5 * (r.trace() - 1.0);
    let angle = s.atan2(c);
    if c > 0.0 {
        return if s > 0.0 { v * (angle / s) } else { v };
    }
    // R + Rᵀ = 2c I + 2(1 − c) a aᵀ: the axis from the largest diagonal of a aᵀ.
    let b = 0.5 * (r + r.transpose()) - Matrix3::identity() * c;
    let diagonal = [b.m11, b.m22, b.m33];
    let k = if diagonal[0] >= diagonal[1].max(diagonal[2]) {
        0
    } else if diagonal[1] >= diagonal[2] {
        1
    } else {
        2
    };
    let column = b.column(k).into_owned();
    let Some(mut axis) = column.try_normalize(0.0) else {
        return Vector3::zeros();
    };
    if axis.dot(&v) < 0.0 {
        axis = -axis;
    }
    axis * angle
}

/// A small deterministic generator (Steele, Lea & Flood's SplitMix64), for restart positions
/// that are the same on every machine.
struct SplitMix64(u64);

impl SplitMix64 {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in `[0, 1)`.
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

impl<R: Robot> crate::chain::SerialChain<R> {
    /// Inverse kinematics: [`solve`] on this chain.
    pub fn inverse_kinematics<F: ChainFrame<R>>(
        &self,
        target: &Target<F>,
        seed: &JointPositions<R>,
        options: &IkOptions<R>,
    ) -> Result<Solution<R>, IkError<R>> {
        solve(self, target, seed, options)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Rotation3, Unit};

    fn log_of(axis: Vector3<f64>, angle: f64) -> Vector3<f64> {
        let r = Rotation3::from_axis_angle(&Unit::new_normalize(axis), angle);
        rotation_log(r.matrix())
    }

    #[test]
    fn the_rotation_log_is_accurate_at_every_angle() {
        for axis in [
            Vector3::new(1.0, 0.0, 0.0),
            Vector3::new(0.0, 0.6, 0.8),
            Vector3::new(0.6, 0.0, 0.8),
            Vector3::new(0.3, -0.5, 0.2),
        ] {
            let axis = axis.normalize();
            // Near 0 the skew part (where acos of the trace keeps half the digits), near π
            // the symmetric part with the largest diagonal (a column of a aᵀ with a zero
            // component would lose the axis).
            for angle in [
                1e-9,
                1e-5,
                0.3,
                1.5,
                2.0,
                3.0,
                3.1,
                core::f64::consts::PI - 1e-9,
            ] {
                let w = log_of(axis, angle);
                let error = (w - axis * angle).norm();
                assert!(
                    error <= 1e-14 * angle.max(1e-3) * 1e3,
                    "{axis:?} {angle}: {error}"
                );
            }
        }
        assert_eq!(rotation_log(&Matrix3::identity()), Vector3::zeros());
    }

    #[test]
    fn restarts_draw_revolute_joints_within_a_turn_and_prismatic_ones_near_the_seed() {
        // A SCARA without limits: restarts in ±π for the three revolute joints, within the
        // characteristic length of the seed for the prismatic one.
        let scara = crate::catalogue::scara(Quantity::from_si(0.4), Quantity::from_si(0.3))
            .unwrap_or_else(|_| unreachable!());
        let target = Target::<Tool<crate::catalogue::Scara>>::pose(&Isometry3::identity());
        let options = IkOptions::default().characteristic_length(Quantity::from_si(0.05));
        let seed = JointPositions::from_si_array([0.0, 0.0, 0.0, 2.0]);
        let problem =
            Problem::new(&scara, &target, &options, &seed).unwrap_or_else(|_| unreachable!());
        let mut random = SplitMix64(7);
        let mut spread = [0.0f64; 4];
        for _ in 0..500 {
            let q = problem.random_configuration(&seed, &mut random);
            for (k, (x, s)) in q.as_si_slice().iter().zip(seed.as_si_slice()).enumerate() {
                spread[k] = spread[k].max((x - s).abs());
            }
        }
        for revolute in &spread[..3] {
            assert!(
                *revolute <= core::f64::consts::PI && *revolute > 3.0,
                "{spread:?}"
            );
        }
        assert!(spread[3] <= 0.05 && spread[3] > 0.045, "{spread:?}");
    }
}
