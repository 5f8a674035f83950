//! Layer 5: serial chains from Denavit–Hartenberg tables, forward kinematics and Jacobians
//! in any link frame.
//!
//! Conventions (see the seed's errata): in the **standard** (distal) convention
//! `ⁱ⁻¹Tᵢ = Rot_z(θᵢ) Trans_z(dᵢ) Trans_x(aᵢ) Rot_x(αᵢ)` and joint `i` moves about or along
//! `z_{i−1}` through `o_{i−1}`; in the **modified** (Craig) convention
//! `ⁱ⁻¹Tᵢ = Rot_x(α_{i−1}) Trans_x(a_{i−1}) Rot_z(θᵢ) Trans_z(dᵢ)` and joint `i` moves about
//! `zᵢ` through `oᵢ` (a row then holds `α_{i−1}, a_{i−1}, dᵢ, θᵢ`). The joint variable is added
//! to the row's θ (revolute) or d (prismatic), which are therefore the joint offsets.
//!
//! The Jacobian `ⁱJ` ([`SerialChain::jacobian`]) is the seed's midframe Jacobian: column `j`
//! is joint `j`'s unit screw referenced to the origin of frame `i` and expressed in frame-`i`
//! axes — `[z × (oᵢ − o); z]` for a revolute joint, `[z; 0]` for a prismatic one.

use core::fmt;
use core::marker::PhantomData;
#[cfg(not(any(feature = "std", test)))]
use num_traits::Float as _;

use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3};

use crate::dimension::{Angle, Length, Quantity};
use crate::frame::Frame;
use crate::frame::TwistTransform;
use crate::joint::{JointKind, JointList};
use crate::limits::JointLimits;
use crate::matrix::Matrix;
use crate::robot::{Base, JointPositions, Joints, Link, Robot, Tool, ToolAligned};
use crate::screw::TwistShape;
use crate::space::Shape;
use crate::typelevel::storage::{MatrixStorage, Size as Len, VectorStorage};

/// The Jacobian of robot `R`, expressed in frame `F`: it maps
/// [`JointRates<R>`](crate::robot::JointRates) to [`Twist<F>`](crate::screw::Twist), and its
/// transpose maps [`Wrench<F>`](crate::screw::Wrench) to
/// [`JointForces<R>`](crate::robot::JointForces) (eq. 1.14).
pub type Jacobian<R, F> =
    Matrix<<<R as Robot>::Joints as JointList>::JacobianScale, TwistShape<F>, Joints<R>>;

/// The dimension of the damping `λ` of a damped resolved-rate step
/// ([`Matrix::damped_inverse`](crate::Matrix::damped_inverse)) of robot `R` with a twist metric
/// of scale `Kv` and a joint metric of scale `Kq`: dimensionless for a revolute arm with a
/// mass metric on twists and a moment-of-inertia metric on joint rates (m² · kg / (kg·m²)).
pub type JacobianDamping<R, Kv, Kq> =
    crate::inverse::Damping<crate::robot::JacobianScale<R>, Kv, Kq>;

/// `ᶠJ = G ⁰J` for a frame `F` whose pose in the base frame is `pose_in_base` (eq. 1.4): the
/// Jacobian in any frame, for every kind of chain.
pub(crate) fn expressed_at<R: Robot, F: Frame>(
    base: &Jacobian<R, Base<R>>,
    pose_in_base: &Isometry3<f64>,
) -> Jacobian<R, F> {
    base.expressed_in(&TwistTransform::<Base<R>, F>::from_pose(
        &pose_in_base.inverse(),
    ))
}

/// A pose's origin with the base's axes: where [`ToolAligned`] sits.
pub(crate) fn with_base_axes(pose: &Isometry3<f64>) -> Isometry3<f64> {
    Isometry3::from_parts(pose.translation, UnitQuaternion::identity())
}

/// The Denavit–Hartenberg convention of a table.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum Convention {
    /// Standard (distal) parameters, as in the seed.
    Standard,
    /// Modified (proximal, Craig) parameters, as in Franka Emika's documentation.
    Modified,
}

/// One row of a Denavit–Hartenberg table.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct DhRow {
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Link offset `d` (for a prismatic joint: the offset added to the joint variable).
    pub d: Quantity<Length>,
    /// Link length `a` (`a_{i−1}` in the modified convention).
    pub a: Quantity<Length>,
    /// Joint angle `θ` (for a revolute joint: the offset added to the joint variable).
    pub theta: Quantity<Angle>,
    /// Link twist `α` (`α_{i−1}` in the modified convention).
    pub alpha: Quantity<Angle>,
}

impl DhRow {
    /// A revolute joint with parameters `d`, `a`, joint offset `θ₀`, and `α`.
    pub const fn revolute(
        d: Quantity<Length>,
        a: Quantity<Length>,
        theta_offset: Quantity<Angle>,
        alpha: Quantity<Angle>,
    ) -> Self {
        DhRow {
            kind: JointKind::Revolute,
            d,
            a,
            theta: theta_offset,
            alpha,
        }
    }
    /// A prismatic joint with joint offset `d₀`, and parameters `a`, `θ`, `α`.
    pub const fn prismatic(
        d_offset: Quantity<Length>,
        a: Quantity<Length>,
        theta: Quantity<Angle>,
        alpha: Quantity<Angle>,
    ) -> Self {
        DhRow {
            kind: JointKind::Prismatic,
            d: d_offset,
            a,
            theta,
            alpha,
        }
    }
}

/// `sin` and `cos` of design angles such as π/2 come out as 6e-17 instead of 0; such
/// round-off would later pose as a physical entry of the Jacobian (and distort the
/// unit-invariant balancing of [`crate::analysis`]), so it is set to zero here.
#[inline(always)]
fn snap(x: f64) -> f64 {
    if x.abs() < 1e-15 {
        0.0
    } else {
        x
    }
}

/// A rigid transform as a rotation matrix and a translation: cheaper to compose than an
/// isometry with a quaternion, which is what the hot paths need.
#[derive(Clone, Copy, Debug)]
struct Pose {
    r: Matrix3<f64>,
    p: Vector3<f64>,
}

impl Pose {
    const IDENTITY: Pose = Pose {
        r: Matrix3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
        p: Vector3::new(0.0, 0.0, 0.0),
    };

    /// `self · T(q)` for DH row `row`'s link transform `T(q)`, given `(sin α, cos α)` and
    /// `(sin θ, cos θ)` ([`SerialChain::joint_trig`]), without forming `T`: the
    /// rotation's columns are combinations of this pose's columns two at a time (48
    /// operations against the 69 of the product with the closed-form `T`, in four
    /// independent pairs rather than a chain through the matrix).
    #[inline(always)]
    fn then_dh(
        &self,
        row: &DhRow,
        kind: JointKind,
        convention: Convention,
        q: f64,
        (sa, ca): (f64, f64),
        (st, ct): (f64, f64),
    ) -> Pose {
        let d = match kind {
            JointKind::Revolute => row.d.si(),
            JointKind::Prismatic => row.d.si() + q,
        };
        let a = row.a.si();
        let (c0, c1, c2) = (
            self.r.column(0).into_owned(),
            self.r.column(1).into_owned(),
            self.r.column(2).into_owned(),
        );
        let (x, y, z, p) = match convention {
            // Rot_z(θ) Trans_z(d) Trans_x(a) Rot_x(α): x = R Rz e_x, the x-y plane turned by
            // θ, then y and z turned about the new x by α.
            Convention::Standard => {
                let x = c0 * ct + c1 * st;
                let y_turned = c1 * ct - c0 * st;
                let p = self.p + c2 * d + x * a;
                (x, y_turned * ca + c2 * sa, c2 * ca - y_turned * sa, p)
            }
            // Rot_x(α) Trans_x(a) Rot_z(θ) Trans_z(d): y and z turned by α first, then x
            // and y by θ.
            Convention::Modified => {
                let y_twisted = c1 * ca + c2 * sa;
                let z = c2 * ca - c1 * sa;
                let p = self.p + c0 * a + z * d;
                (c0 * ct + y_twisted * st, y_twisted * ct - c0 * st, z, p)
            }
        };
        Pose {
            r: Matrix3::from_columns(&[x, y, z]),
            p,
        }
    }

    #[inline(always)]
    fn then(&self, next: &Pose) -> Pose {
        Pose {
            r: self.r * next.r,
            p: self.p + self.r * next.p,
        }
    }

    fn isometry(&self) -> Isometry3<f64> {
        let rotation =
            UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(self.r));
        Isometry3::from_parts(Translation3::from(self.p), rotation)
    }
}

/// What is wrong with a chain description or a request on it.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum ChainError {
    /// Row `joint` of the table is of another kind than the joint list declares.
    JointMismatch {
        /// Index of the joint (0-based).
        joint: usize,
        /// The kind the joint list declares.
        declared: JointKind,
        /// The kind the table gives.
        found: JointKind,
    },
    /// A parameter or joint value is NaN or infinite.
    NotFinite {
        /// Index of the joint (0-based).
        joint: usize,
        /// Which parameter.
        parameter: &'static str,
        /// Its value in SI.
        value: f64,
    },
    /// A table has another number of joints than the joint list.
    JointCount {
        /// Joints in the joint list.
        declared: usize,
        /// Rows in the table.
        found: usize,
    },
    /// A Jacobian was asked in link frame `frame`, but the chain has only `links` links.
    FrameOutOfRange {
        /// The frame asked for.
        frame: usize,
        /// The number of links (frames `0..=links` exist).
        links: usize,
    },
}

impl fmt::Display for ChainError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ChainError::JointMismatch {
                joint,
                declared,
                found,
            } => write!(
                f,
                "joint {} is declared {declared:?} but the table gives a {found:?} joint",
                joint + 1
            ),
            ChainError::NotFinite {
                joint,
                parameter,
                value,
            } => {
                write!(
                    f,
                    "joint {}: {parameter} is not finite ({value})",
                    joint + 1
                )
            }
            ChainError::JointCount { declared, found } => write!(
                f,
                "the joint list has {declared} joints but the table has {found} rows"
            ),
            ChainError::FrameOutOfRange { frame, links } => write!(
                f,
                "frame {frame} does not exist: the chain has frames 0 to {links}"
            ),
        }
    }
}

impl core::error::Error for ChainError {}

/// An error naming the first joint value that is NaN or infinite.
#[inline(always)]
fn check_joint_values<R: Robot>(q: &JointPositions<R>) -> Result<(), ChainError> {
    // The common case in one branch-free pass; the culprit is looked for only on failure.
    if crate::kernels::all_finite(q.as_si().as_slice()) {
        return Ok(());
    }
    match q
        .as_si()
        .as_slice()
        .iter()
        .enumerate()
        .find(|(_, x)| !x.is_finite())
    {
        None => Ok(()),
        Some((joint, &value)) => Err(ChainError::NotFinite {
            joint,
            parameter: "joint value",
            value,
        }),
    }
}

/// The length of robot `R`'s joint space, as a type.
type JointCount<R> = <<<R as Robot>::Joints as JointList>::Shape as Shape>::Len;
/// The rows of a table for robot `R`: `[DhRow; N]`.
pub type Rows<R> = <JointCount<R> as Len>::Array<DhRow>;

/// A serial chain of robot `R`, from a Denavit–Hartenberg table.
pub struct SerialChain<R: Robot> {
    convention: Convention,
    rows: Rows<R>,
    /// `(sin α, cos α)` of each row, computed once.
    twist_trig: Trig<R>,
    /// The pose of the tool frame in the last link frame.
    tool: Pose,
    limits: JointLimits<R>,
    robot: PhantomData<fn() -> R>,
}

pub(crate) use state::LinkState;

// `pub` in a private module: the sealed `Kinematics` trait hands link states over in its
// signature, which must not name a crate-private type (E0446 on newer toolchains), yet no
// user can name or build one.
mod state {
    use nalgebra::{Matrix3, Vector3};

    /// Where link `k` is and how joint `k` moves it, in the base frame: the pose of link frame
    /// `k` and joint `k`'s unit screw `[v; ω]` at the base origin (a column of `⁰J`). What the
    /// dynamics needs of a chain.
    #[derive(Clone, Copy, Debug)]
    pub struct LinkState {
        pub(crate) rotation: Matrix3<f64>,
        pub(crate) origin: Vector3<f64>,
        pub(crate) screw: (Vector3<f64>, Vector3<f64>),
    }
}
/// The links of a chain at a configuration, outward: a [`LinkState`] per link, each from
/// the last by one closed-form DH transform.
pub(crate) struct Walk<'a, R: Robot> {
    chain: &'a SerialChain<R>,
    values: &'a [f64],
    k: usize,
    pose: Pose,
}

impl<R: Robot> Iterator for Walk<'_, R> {
    type Item = LinkState;

    #[inline(always)]
    fn next(&mut self) -> Option<LinkState> {
        let k = self.k;
        let row = self.chain.rows.as_ref().get(k)?;
        let trig = self.chain.twist_trig.as_ref().get(k)?;
        let qk = self.values.get(k).copied().unwrap_or(0.0);
        let before = self.pose;
        let kind = SerialChain::<R>::kind(k, row);
        // One joint at a time here: the dynamics' pass reads the states as it goes, and an
        // array of every joint's sines made at the start measured slower there (the Panda's
        // RNEA 400 → 540 ns).
        let angle = match kind {
            JointKind::Revolute => row.theta.si() + qk,
            JointKind::Prismatic => row.theta.si(),
        };
        let (st, ct) = crate::trig::sin_cos(angle);
        let joint = (snap(st), snap(ct));
        self.pose = before.then_dh(row, kind, self.chain.convention, qk, *trig, joint);
        self.k += 1;
        // Standard DH: joint k turns about z of frame k − 1; modified: about its own z.
        let axis = match self.chain.convention {
            Convention::Standard => before,
            Convention::Modified => self.pose,
        };
        let z = axis.r.column(2).into_owned();
        let screw = match kind {
            JointKind::Revolute => (axis.p.cross(&z), z),
            JointKind::Prismatic => (z, Vector3::zeros()),
        };
        Some(LinkState {
            rotation: self.pose.r,
            origin: self.pose.p,
            screw,
        })
    }
}

/// `[(sin α, cos α); N]`.
type Trig<R> = <JointCount<R> as Len>::Array<(f64, f64)>;

/// Each joint's `sin θ` and `cos θ` at a configuration ([`SerialChain::joint_trig`]).
pub(crate) struct JointTrig<R: Robot> {
    sines: <JointCount<R> as Len>::Array<f64>,
    cosines: <JointCount<R> as Len>::Array<f64>,
}

impl<R: Robot> JointTrig<R> {
    /// Joint `k`'s `(sin θ, cos θ)`.
    #[inline(always)]
    fn get(&self, k: usize) -> (f64, f64) {
        (
            self.sines.as_ref().get(k).copied().unwrap_or(0.0),
            self.cosines.as_ref().get(k).copied().unwrap_or(1.0),
        )
    }
}
/// The poses of link frames `1..=N`.
type Frames<R> = <JointCount<R> as Len>::Array<Pose>;

impl<R: Robot> Clone for SerialChain<R> {
    fn clone(&self) -> Self {
        self.as_robot()
    }
}

impl<R: Robot> fmt::Debug for SerialChain<R> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("SerialChain")
            .field("robot", &R::NAME)
            .field("convention", &self.convention)
            .field("rows", &self.rows.as_ref())
            .field("tool", &self.tool_transform())
            .field("limits", &self.limits)
            .finish()
    }
}

impl<R: Robot> SerialChain<R> {
    /// A chain from its table; an error if a row's joint kind differs from the joint list's
    /// or a parameter is not finite.
    pub fn new(convention: Convention, rows: Rows<R>) -> Result<Self, ChainError> {
        for (i, row) in rows.as_ref().iter().enumerate() {
            let declared = <R::Joints as JointList>::KINDS
                .get(i)
                .copied()
                .unwrap_or(row.kind);
            if declared != row.kind {
                return Err(ChainError::JointMismatch {
                    joint: i,
                    declared,
                    found: row.kind,
                });
            }
            for (parameter, value) in [
                ("d", row.d.si()),
                ("a", row.a.si()),
                ("theta", row.theta.si()),
                ("alpha", row.alpha.si()),
            ] {
                if !value.is_finite() {
                    return Err(ChainError::NotFinite {
                        joint: i,
                        parameter,
                        value,
                    });
                }
            }
        }
        let table = rows.as_ref();
        let twist_trig = <JointCount<R> as Len>::array_from_fn(|k| {
            table
                .get(k)
                .map_or((0.0, 1.0), |row| row.alpha.si().sin_cos())
        });
        Ok(SerialChain {
            convention,
            rows,
            twist_trig,
            tool: Pose::IDENTITY,
            limits: JointLimits::unlimited(),
            robot: PhantomData,
        })
    }

    /// The same chain as another robot with the same joints: how two arms of one model (two
    /// SCARAs in a cell) get frames and joint spaces of their own.
    ///
    /// ```
    /// use kinestat::{catalogue, joint::Rrrp, units::m};
    /// kinestat::robot!(pub Left: Rrrp);
    /// let left = catalogue::scara(0.4 * m, 0.3 * m).unwrap().as_robot::<Left>();
    /// assert_eq!(left.joints(), 4);
    /// ```
    pub fn as_robot<R2: Robot<Joints = R::Joints>>(&self) -> SerialChain<R2> {
        SerialChain {
            convention: self.convention,
            rows: self.rows,
            twist_trig: self.twist_trig,
            tool: self.tool,
            limits: self.limits.as_robot(),
            robot: PhantomData,
        }
    }

    /// The chain with joint limits (a chain from [`SerialChain::new`] has none).
    ///
    /// ```
    /// use kinestat::{catalogue, limits::JointLimits, Coordinates};
    /// use kinestat::units::{m, rad};
    /// let scara = catalogue::scara(0.4 * m, 0.3 * m).unwrap().with_limits(JointLimits::new(
    ///     Coordinates::from_components((-2.0 * rad, -2.5 * rad, -3.0 * rad, 0.0 * m)).tagged(),
    ///     Coordinates::from_components((2.0 * rad, 2.5 * rad, 3.0 * rad, 0.2 * m)).tagged(),
    /// ).unwrap());
    /// assert_eq!(scara.limits().lower().as_si()[1], -2.5);
    /// ```
    pub fn with_limits(mut self, limits: JointLimits<R>) -> Self {
        self.limits = limits;
        self
    }

    /// The joint limits.
    pub fn limits(&self) -> &JointLimits<R> {
        &self.limits
    }

    /// The chain with a tool: the pose of [`Tool<R>`] (a flange, a gripper's centre point) in
    /// the last link frame `Link<R, n>`. An error if the pose is not finite.
    ///
    /// ```
    /// use kinestat::{catalogue::{self, Panda}, robot::JointPositions};
    /// use kinestat::nalgebra::{Isometry3, Vector3};
    /// // The Panda's flange, 0.107 m along z₇.
    /// let panda = catalogue::panda().with_tool(Isometry3::translation(0.0, 0.0, 0.107)).unwrap();
    /// let q = JointPositions::<Panda>::zeros();
    /// let tip = panda.tool_pose(&q).unwrap().translation.vector;
    /// let link7 = panda.link_pose(7, &q).unwrap();
    /// assert!((tip - (link7 * kinestat::nalgebra::Point3::new(0.0, 0.0, 0.107)).coords).norm() < 1e-15);
    /// ```
    pub fn with_tool(mut self, pose_in_last_link: Isometry3<f64>) -> Result<Self, ChainError> {
        let r = *pose_in_last_link.rotation.to_rotation_matrix().matrix();
        let p = pose_in_last_link.translation.vector;
        if let Some(value) = r.iter().chain(p.iter()).copied().find(|v| !v.is_finite()) {
            return Err(ChainError::NotFinite {
                joint: self.joints(),
                parameter: "tool pose",
                value,
            });
        }
        self.tool = Pose { r, p };
        Ok(self)
    }

    /// The tool's rotation and translation in the last link frame.
    pub(crate) fn tool_parts(&self) -> (Matrix3<f64>, Vector3<f64>) {
        (self.tool.r, self.tool.p)
    }

    /// The pose of the tool frame in the last link frame (the identity unless set).
    pub fn tool_transform(&self) -> Isometry3<f64> {
        self.tool.isometry()
    }

    /// The pose `⁰T_tool` of the tool frame in the base frame; an error if a joint value is
    /// NaN or infinite.
    pub fn tool_pose(&self, q: &JointPositions<R>) -> Result<Isometry3<f64>, ChainError> {
        check_joint_values(q)?;
        let frames = self.frames(q);
        Ok(Self::frame(&frames, self.joints())
            .then(&self.tool)
            .isometry())
    }

    /// The Jacobian expressed in the tool frame and referenced to its origin (Pinocchio's
    /// `LOCAL`): `ᵗJ = G ⁰J` with `G` from the base to the tool (eq. 1.4).
    pub fn jacobian_tool(&self, q: &JointPositions<R>) -> Result<Jacobian<R, Tool<R>>, ChainError> {
        let pose = self.tool_pose(q)?;
        self.jacobian_in(q, &pose)
    }

    /// The Jacobian referenced to the tool point, in the base's axes (Pinocchio's
    /// `LOCAL_WORLD_ALIGNED`): its twists are the tool point's velocity and the angular
    /// velocity, both in base coordinates.
    pub fn jacobian_tool_aligned(
        &self,
        q: &JointPositions<R>,
    ) -> Result<Jacobian<R, ToolAligned<R>>, ChainError> {
        self.jacobian_in(q, &with_base_axes(&self.tool_pose(q)?))
    }

    /// The Jacobian expressed in any frame `F` whose pose in the base frame is `pose_in_base`
    /// (its axes, and its origin as the reference point): `ᶠJ = G ⁰J` with
    /// `G = TwistTransform::<Base<R>, F>::from_pose(pose_in_base⁻¹)` (eq. 1.4). Use it for a
    /// point of the arm's last link known only at run time, or a camera that watches it.
    pub fn jacobian_in<F: Frame>(
        &self,
        q: &JointPositions<R>,
        pose_in_base: &Isometry3<f64>,
    ) -> Result<Jacobian<R, F>, ChainError> {
        Ok(expressed_at(&self.jacobian::<0>(q)?, pose_in_base))
    }

    /// The number of joints.
    pub fn joints(&self) -> usize {
        self.rows.as_ref().len()
    }

    /// The convention of the table.
    pub fn convention(&self) -> Convention {
        self.convention
    }

    /// The table.
    pub fn rows(&self) -> &[DhRow] {
        self.rows.as_ref()
    }

    /// Each row's `(sin α, cos α)`.
    pub(crate) fn twist_trig(&self) -> &[(f64, f64)] {
        self.twist_trig.as_ref()
    }

    /// Joint `k`'s kind from the joint list, a constant of the robot's type, so that the
    /// compiler drops the other kind's branch (the table agrees: checked by
    /// [`SerialChain::new`]).
    #[inline(always)]
    fn kind(k: usize, row: &DhRow) -> JointKind {
        <R::Joints as JointList>::KINDS
            .get(k)
            .copied()
            .unwrap_or(row.kind)
    }

    /// Each joint's `sin θ` and `cos θ` at joint values `q`, all at once (one pass the
    /// compiler can run in vector lanes, [`crate::trig::sin_cos_all`]), snapped as [`snap`]
    /// says.
    #[inline(always)]
    pub(crate) fn joint_trig(&self, q: &[f64]) -> JointTrig<R> {
        let mut angles = <JointCount<R> as Len>::array_filled(0.0);
        for (k, (angle, row)) in angles
            .as_mut()
            .iter_mut()
            .zip(self.rows.as_ref())
            .enumerate()
        {
            *angle = match Self::kind(k, row) {
                JointKind::Revolute => row.theta.si() + q.get(k).copied().unwrap_or(0.0),
                JointKind::Prismatic => row.theta.si(),
            };
        }
        let mut trig = JointTrig::<R> {
            sines: <JointCount<R> as Len>::array_filled(0.0),
            cosines: <JointCount<R> as Len>::array_filled(1.0),
        };
        crate::trig::sin_cos_all(angles.as_ref(), trig.sines.as_mut(), trig.cosines.as_mut());
        for x in trig.sines.as_mut().iter_mut().chain(trig.cosines.as_mut()) {
            *x = snap(*x);
        }
        trig
    }

    /// The poses `⁰Tₖ` of the link frames `k = 1..=n` (no allocation).
    #[inline]
    fn frames(&self, q: &JointPositions<R>) -> Frames<R> {
        let values = q.as_si().as_slice();
        let (rows, trig) = (self.rows.as_ref(), self.twist_trig.as_ref());
        let joints = self.joint_trig(values);
        let mut pose = Pose::IDENTITY;
        <JointCount<R> as Len>::array_from_fn(|k| {
            if let (Some(row), Some(t)) = (rows.get(k), trig.get(k)) {
                let qk = values.get(k).copied().unwrap_or(0.0);
                pose = pose.then_dh(
                    row,
                    Self::kind(k, row),
                    self.convention,
                    qk,
                    *t,
                    joints.get(k),
                );
            }
            pose
        })
    }

    /// The pose of each link frame and its joint's screw, in the base frame, link 1 first,
    /// computed as they are asked for (unchecked).
    #[inline(always)]
    pub(crate) fn walk<'a>(&'a self, q: &'a JointPositions<R>) -> Walk<'a, R> {
        Walk {
            chain: self,
            values: q.as_si().as_slice(),
            k: 0,
            pose: Pose::IDENTITY,
        }
    }

    /// Link frame `k` (0 is the base) among the computed frames.
    #[inline(always)]
    fn frame(frames: &Frames<R>, k: usize) -> Pose {
        match k.checked_sub(1) {
            None => Pose::IDENTITY,
            Some(i) => frames.as_ref().get(i).copied().unwrap_or(Pose::IDENTITY),
        }
    }

    /// Forward kinematics: the pose `⁰Tᵢ` of link frame `i` in the base frame, or an error
    /// if there is no frame `i` or a joint value is NaN or infinite.
    pub fn link_pose(&self, i: usize, q: &JointPositions<R>) -> Result<Isometry3<f64>, ChainError> {
        let n = self.joints();
        if i > n {
            return Err(ChainError::FrameOutOfRange { frame: i, links: n });
        }
        check_joint_values(q)?;
        Ok(Self::frame(&self.frames(q), i).isometry())
    }

    /// Forward kinematics of the last link frame, `⁰Tₙ`. Joint values are not checked (a
    /// NaN gives a NaN pose); [`SerialChain::link_pose`] is the checked form.
    pub fn forward_kinematics(&self, q: &JointPositions<R>) -> Isometry3<f64> {
        Self::frame(&self.frames(q), self.joints()).isometry()
    }

    /// Forward kinematics of the last link frame as a rotation matrix and a translation
    /// (no quaternion conversion: the fast form for control loops).
    #[inline]
    pub fn forward_kinematics_matrix(&self, q: &JointPositions<R>) -> (Matrix3<f64>, Vector3<f64>) {
        let values = q.as_si().as_slice();
        let joints = self.joint_trig(values);
        let mut pose = Pose::IDENTITY;
        for (k, ((row, t), qk)) in self
            .rows
            .as_ref()
            .iter()
            .zip(self.twist_trig.as_ref())
            .zip(values)
            .enumerate()
        {
            pose = pose.then_dh(
                row,
                Self::kind(k, row),
                self.convention,
                *qk,
                *t,
                joints.get(k),
            );
        }
        (pose.r, pose.p)
    }

    /// The Jacobian `ⁱJ` expressed in link frame `I` (`Link<R, 0>` is the base, `Link<R, n>`
    /// the last link), referenced to that frame's origin; an error if a joint value is NaN or
    /// infinite. A frame beyond the arm does not compile:
    ///
    /// ```compile_fail
    /// use kinestat::{catalogue, robot::JointPositions, units::m};
    /// let scara = catalogue::scara(0.4 * m, 0.3 * m).unwrap();
    /// let _ = scara.jacobian::<5>(&JointPositions::zeros()); // four joints: frames 0 to 4
    /// ```
    ///
    /// The table's parameters are finite (checked by [`SerialChain::new`]); lengths beyond
    /// about 1e150 m overflow the cross products and give infinite entries, which every
    /// inverse and analysis then refuses with [`crate::LinalgError::NotFinite`].
    #[inline]
    pub fn jacobian<const I: usize>(
        &self,
        q: &JointPositions<R>,
    ) -> Result<Jacobian<R, Link<R, I>>, ChainError>
    where
        R: crate::robot::HasLink<I>,
    {
        check_joint_values(q)?;
        Ok(self.jacobian_at_frame(I, q))
    }

    /// The Jacobian in link frame `i` chosen at run time (a loop over an arm's frames), typed
    /// in [`AnyLink<R>`](crate::robot::AnyLink): its twists meet no typed link frame's.
    /// [`ChainError::FrameOutOfRange`] beyond the arm; otherwise as
    /// [`SerialChain::jacobian`].
    ///
    /// ```
    /// use kinestat::catalogue;
    /// use kinestat::robot::JointPositions;
    /// let scara = catalogue::scara(kinestat::units::m * 0.4, kinestat::units::m * 0.3).unwrap();
    /// let q = JointPositions::from_si_array([0.1, 0.2, 0.3, 0.05]);
    /// assert_eq!((0..=4).filter(|&i| scara.link_jacobian(i, &q).is_ok()).count(), 5);
    /// assert!(scara.link_jacobian(5, &q).is_err());
    /// ```
    pub fn link_jacobian(
        &self,
        i: usize,
        q: &JointPositions<R>,
    ) -> Result<Jacobian<R, crate::robot::AnyLink<R>>, ChainError> {
        self.jacobian_in_link(i, q)
    }

    /// The Jacobian in link frame `i`, typed in the frame `F` the caller names for it.
    pub(crate) fn jacobian_in_link<F: Frame>(
        &self,
        i: usize,
        q: &JointPositions<R>,
    ) -> Result<Jacobian<R, F>, ChainError> {
        let n = self.joints();
        if i > n {
            return Err(ChainError::FrameOutOfRange { frame: i, links: n });
        }
        check_joint_values(q)?;
        Ok(self.jacobian_at_frame(i, q))
    }

    /// The Jacobian expressed and referenced at link frame `i`, for any frame type `F` that
    /// the caller identifies with it.
    #[inline(always)]
    fn jacobian_at_frame<F: Frame>(&self, i: usize, q: &JointPositions<R>) -> Jacobian<R, F> {
        let mut storage =
            <crate::matrix::MatrixSi<TwistShape<F>, Joints<R>> as MatrixStorage<_, _>>::zeros();
        // Column-major 6 × n: column j is joint j's screw, written in place (building the
        // columns first and copying them made the AVX builds twice as slow: small scalar
        // stores read back by wide loads).
        let columns = storage.as_mut_slice().chunks_exact_mut(6);
        if i == 0 {
            // In the base frame the columns are the screws of one outward walk, its pose a
            // local (through the `Walk` iterator it lived in memory, and each step's wide
            // loads of the last one's scalar stores stalled: a fifth of the call).
            let values = q.as_si().as_slice();
            let joints = self.joint_trig(values);
            let mut pose = Pose::IDENTITY;
            let rows = self.rows.as_ref().iter().zip(self.twist_trig.as_ref());
            for (k, (column, (row, trig))) in columns.zip(rows).enumerate() {
                let before = pose;
                let kind = Self::kind(k, row);
                let qk = values.get(k).copied().unwrap_or(0.0);
                pose = before.then_dh(row, kind, self.convention, qk, *trig, joints.get(k));
                let axis = match self.convention {
                    Convention::Standard => before,
                    Convention::Modified => pose,
                };
                let z = axis.r.column(2).into_owned();
                let (v, w) = match kind {
                    JointKind::Revolute => (axis.p.cross(&z), z),
                    JointKind::Prismatic => (z, Vector3::zeros()),
                };
                column.copy_from_slice(&[v.x, v.y, v.z, w.x, w.y, w.z]);
            }
            return Jacobian::<R, F>::from_si(storage);
        }
        let frames = self.frames(q);
        let target = Self::frame(&frames, i);
        let (r_t, o_i) = (target.r.transpose(), target.p);
        let rows = self.rows.as_ref();
        for (j, column) in columns.enumerate() {
            let axis = match self.convention {
                Convention::Standard => Self::frame(&frames, j),
                Convention::Modified => Self::frame(&frames, j + 1),
            };
            let z = axis.r.column(2).into_owned();
            let (v, w) = match rows.get(j).map(|row| Self::kind(j, row)) {
                Some(JointKind::Revolute) => (z.cross(&(o_i - axis.p)), z),
                _ => (z, Vector3::zeros()),
            };
            let (v, w) = (r_t * v, r_t * w);
            column.copy_from_slice(&[v.x, v.y, v.z, w.x, w.y, w.z]);
        }
        Jacobian::<R, F>::from_si(storage)
    }
}
