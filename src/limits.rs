//! Layer 5: joint limits as typed data of a robot — positions in rad (revolute) and m
//! (prismatic), rates in rad/s and m/s, efforts in N·m and N.
//!
//! A chain carries its limits: [`SerialChain::with_limits`](crate::chain::SerialChain::with_limits)
//! sets them on a Denavit–Hartenberg chain (the catalogue's real arms come with the makers'),
//! and a URDF chain reads them from each joint's `<limit>` (a `continuous` joint has no
//! position limits). An unlimited bound is `±∞`; the inverse kinematics
//! ([`crate::ik`]) never leaves the position limits.
//!
//! ```
//! use kinestat::catalogue::{self, Panda};
//! use kinestat::robot::JointPositions;
//! let panda = catalogue::panda();
//! let limits = panda.limits();
//! // Joint 4 (the elbow) of the Panda never straightens: −3.0718 … −0.0698 rad.
//! assert_eq!(limits.upper().as_si()[3], -0.0698);
//! assert!(!limits.contains(&JointPositions::<Panda>::zeros()));
//! ```

use core::fmt;

use crate::robot::{JointForces, JointPositions, JointRates, Robot};
use crate::typelevel::storage::VectorStorage;

/// The limits of robot `R`'s joints: the position range of each joint, and the largest speed
/// and effort it may be driven at. Unlimited bounds are infinite.
pub struct JointLimits<R: Robot> {
    lower: JointPositions<R>,
    upper: JointPositions<R>,
    velocity: JointRates<R>,
    effort: JointForces<R>,
}

/// What is wrong with a set of joint limits.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum LimitError {
    /// A joint's lower position limit is above its upper one, or one of them is NaN.
    Inverted {
        /// Index of the joint (0-based).
        joint: usize,
        /// The lower limit, in SI (rad or m).
        lower: f64,
        /// The upper limit, in SI.
        upper: f64,
    },
    /// A velocity or effort limit is negative, zero or NaN.
    NotPositive {
        /// Index of the joint (0-based).
        joint: usize,
        /// `"velocity"` or `"effort"`.
        limit: &'static str,
        /// The value, in SI.
        value: f64,
    },
}

impl fmt::Display for LimitError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LimitError::Inverted {
                joint,
                lower,
                upper,
            } => write!(
                f,
                "joint {}: the lower limit {lower} is not at or below the upper limit {upper}",
                joint + 1
            ),
            LimitError::NotPositive {
                joint,
                limit,
                value,
            } => write!(
                f,
                "joint {}: the {limit} limit {value} is not positive",
                joint + 1
            ),
        }
    }
}

impl core::error::Error for LimitError {}

impl<R: Robot> JointLimits<R> {
    /// No limits at all: every bound infinite.
    pub fn unlimited() -> Self {
        JointLimits {
            lower: JointPositions::from_si_fn(|_| f64::NEG_INFINITY),
            upper: JointPositions::from_si_fn(|_| f64::INFINITY),
            velocity: JointRates::from_si_fn(|_| f64::INFINITY),
            effort: JointForces::<R>::from_si_fn(|_| f64::INFINITY),
        }
    }

    /// Position limits `lower ≤ q ≤ upper` (infinite for a joint without them), with no
    /// velocity or effort limits; an error naming the first joint whose range is empty or NaN.
    ///
    /// ```
    /// use kinestat::{catalogue::Scara, limits::JointLimits, Coordinates};
    /// use kinestat::units::{m, rad};
    /// let limits = JointLimits::<Scara>::new(
    ///     Coordinates::from_components((-2.0 * rad, -2.5 * rad, -3.0 * rad, 0.0 * m)).tagged(),
    ///     Coordinates::from_components((2.0 * rad, 2.5 * rad, 3.0 * rad, 0.2 * m)).tagged(),
    /// ).unwrap();
    /// assert_eq!(limits.upper().as_si()[3], 0.2);
    /// ```
    pub fn new(lower: JointPositions<R>, upper: JointPositions<R>) -> Result<Self, LimitError> {
        let pairs = lower
            .as_si()
            .as_slice()
            .iter()
            .zip(upper.as_si().as_slice());
        for (joint, (&lower, &upper)) in pairs.enumerate() {
            if !(lower <= upper) || lower == f64::INFINITY || upper == f64::NEG_INFINITY {
                return Err(LimitError::Inverted {
                    joint,
                    lower,
                    upper,
                });
            }
        }
        Ok(JointLimits {
            lower,
            upper,
            ..Self::unlimited()
        })
    }

    /// The same position limits with velocity limits `|q̇ᵢ| ≤ vᵢ` (positive, infinite for none).
    pub fn with_velocity(mut self, velocity: JointRates<R>) -> Result<Self, LimitError> {
        positive(velocity.as_si().as_slice(), "velocity")?;
        self.velocity = velocity;
        Ok(self)
    }

    /// The same limits with effort limits `|τᵢ| ≤ τ_maxᵢ` (positive, infinite for none).
    pub fn with_effort(mut self, effort: JointForces<R>) -> Result<Self, LimitError> {
        positive(effort.as_si().as_slice(), "effort")?;
        self.effort = effort;
        Ok(self)
    }

    /// The lower position limits.
    pub fn lower(&self) -> &JointPositions<R> {
        &self.lower
    }

    /// The upper position limits.
    pub fn upper(&self) -> &JointPositions<R> {
        &self.upper
    }

    /// The velocity limits.
    pub fn velocity(&self) -> &JointRates<R> {
        &self.velocity
    }

    /// The effort limits.
    pub fn effort(&self) -> &JointForces<R> {
        &self.effort
    }

    /// Whether every joint value of `q` is within its position limits (false for NaN).
    pub fn contains(&self, q: &JointPositions<R>) -> bool {
        let (lower, upper) = (self.lower.as_si().as_slice(), self.upper.as_si().as_slice());
        q.as_si()
            .as_slice()
            .iter()
            .zip(lower.iter().zip(upper))
            .all(|(q, (lower, upper))| lower <= q && q <= upper)
    }

    /// `q` with each joint value moved to the nearest value within its limits.
    pub fn clamp(&self, q: &JointPositions<R>) -> JointPositions<R> {
        let (q, lower, upper) = (
            q.as_si().as_slice(),
            self.lower.as_si().as_slice(),
            self.upper.as_si().as_slice(),
        );
        JointPositions::from_si_fn(|i| match (q.get(i), lower.get(i), upper.get(i)) {
            (Some(x), Some(l), Some(u)) => x.max(*l).min(*u),
            _ => f64::NAN,
        })
    }

    /// The middle of each joint's range (TRAC-IK's seed); a joint without finite limits on both
    /// sides gets its finite limit, or 0.
    pub fn middle(&self) -> JointPositions<R> {
        let (lower, upper) = (self.lower.as_si().as_slice(), self.upper.as_si().as_slice());
        JointPositions::from_si_fn(|i| {
            let (l, u) = (lower.get(i).copied(), upper.get(i).copied());
            let (l, u) = (l.unwrap_or(f64::NAN), u.unwrap_or(f64::NAN));
            match (l.is_finite(), u.is_finite()) {
                (true, true) => 0.5 * (l + u),
                (true, false) => l.max(0.0),
                (false, true) => u.min(0.0),
                (false, false) => 0.0,
            }
        })
    }
}

impl<R: Robot> JointLimits<R> {
    /// The same limits for another robot of the same joints.
    pub(crate) fn as_robot<R2: Robot<Joints = R::Joints>>(&self) -> JointLimits<R2> {
        fn same(v: &[f64]) -> impl Fn(usize) -> f64 + '_ {
            move |i| v.get(i).copied().unwrap_or(f64::NAN)
        }
        JointLimits {
            lower: JointPositions::from_si_fn(same(self.lower.as_si().as_slice())),
            upper: JointPositions::from_si_fn(same(self.upper.as_si().as_slice())),
            velocity: JointRates::from_si_fn(same(self.velocity.as_si().as_slice())),
            effort: JointForces::<R2>::from_si_fn(same(self.effort.as_si().as_slice())),
        }
    }
}

fn positive(values: &[f64], limit: &'static str) -> Result<(), LimitError> {
    match values.iter().position(|v| !(*v > 0.0)) {
        None => Ok(()),
        Some(joint) => Err(LimitError::NotPositive {
            joint,
            limit,
            value: values.get(joint).copied().unwrap_or(f64::NAN),
        }),
    }
}

impl<R: Robot> Clone for JointLimits<R> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<R: Robot> Copy for JointLimits<R> {}

impl<R: Robot> PartialEq for JointLimits<R> {
    fn eq(&self, other: &Self) -> bool {
        self.lower == other.lower
            && self.upper == other.upper
            && self.velocity == other.velocity
            && self.effort == other.effort
    }
}

impl<R: Robot> fmt::Debug for JointLimits<R> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("JointLimits")
            .field("lower", &self.lower.as_si().as_slice())
            .field("upper", &self.upper.as_si().as_slice())
            .field("velocity", &self.velocity.as_si().as_slice())
            .field("effort", &self.effort.as_si().as_slice())
            .finish()
    }
}
