//! Serial chains from URDF (feature `urdf`, parsed by the `urdf-rs` crate), between two
//! named links, into a typed chain whose joint list the caller declares.
//!
//! The chain is the product of exponentials: each movable joint is a screw `Sᵢ` in the base
//! link's frame at the zero configuration, the tip's pose is `e^[S₁]q₁ ⋯ e^[Sₙ]qₙ M`, and
//! column `i` of the Jacobian is `Sᵢ` moved by `e^[S₁]q₁ ⋯ e^[Sᵢ₋₁]qᵢ₋₁` — the twist of joint
//! `i`'s current axis in axis coordinates `[v; ω]` at the base origin (eq. 1.42–1.48), the
//! same reference as [`SerialChain::jacobian::<0>`](crate::chain::SerialChain::jacobian).
//!
//! Fixed joints between the two links carry no variable and are folded into the screws; a
//! continuous joint is a revolute joint without limits and is read as one. A floating, planar
//! or spherical joint, a joint count or kind other than the declared list's, a missing link
//! and a joint whose parent link does not exist are typed [`UrdfError`]s naming the joint or
//! link.
//!
//! ```
//! use kinestat::joint::Revolute;
//! use kinestat::robot::JointPositions;
//! use kinestat::urdf::UrdfChain;
//! kinestat::robot!(pub One: (Revolute,));
//! let text = r#"<robot name="one">
//!   <link name="base"/><link name="arm"/>
//!   <joint name="shoulder" type="revolute">
//!     <parent link="base"/><child link="arm"/>
//!     <origin xyz="0 0 0.5" rpy="0 0 0"/><axis xyz="0 0 1"/>
//!     <limit lower="-3" upper="3" effort="10" velocity="1"/>
//!   </joint></robot>"#;
//! let chain = UrdfChain::<One>::from_urdf_str(text, "base", "arm").unwrap();
//! let j = chain.jacobian(&JointPositions::from_si_array([0.3]));
//! assert_eq!(j.as_si().column(0).as_slice(), &[0.0, 0.0, 0.0, 0.0, 0.0, 1.0]);
//! ```

use alloc::string::String;
use alloc::string::ToString;
use alloc::vec::Vec;
use core::fmt;
use core::marker::PhantomData;

use nalgebra::{Isometry3, Matrix3, Translation3, Unit, UnitQuaternion, Vector3};

use crate::chain::{Jacobian, LinkState};
use crate::dimension::{Mass, MomentOfInertia, Quantity};
use crate::frame::Frame;
use crate::inertia::{Bodies, RigidBody};
use crate::joint::{JointKind, JointList};
use crate::limits::JointLimits;
use crate::robot::{Base, JointForces, JointPositions, JointRates, Robot, Tool, ToolAligned};
use crate::typelevel::storage::{MatrixStorage, Size as Len, VectorStorage};

/// The length of robot `R`'s joint space, as a type.
type JointCount<R> = <<<R as Robot>::Joints as JointList>::Shape as crate::Shape>::Len;

/// What is wrong with a URDF description or its match with the declared joint list.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum UrdfError {
    /// The text is not a URDF document.
    Parse(String),
    /// No link of this name.
    NoLink(String),
    /// `tip` does not descend from `base`.
    NoPath {
        /// The base link.
        base: String,
        /// The tip link.
        tip: String,
    },
    /// The path has another number of movable joints than the joint list.
    JointCount {
        /// Joints in the declared list.
        declared: usize,
        /// Movable joints between the two links.
        found: usize,
    },
    /// A joint of another kind than the joint list declares at its place.
    JointMismatch {
        /// The URDF joint's name.
        joint: String,
        /// The kind the joint list declares.
        declared: JointKind,
        /// The kind the file gives.
        found: JointKind,
    },
    /// A joint type that is not a revolute, prismatic or fixed joint.
    Unsupported {
        /// The URDF joint's name.
        joint: String,
        /// Its type (`floating`, `planar`, `spherical`).
        kind: &'static str,
    },
    /// A joint's axis is zero or its origin is not finite.
    BadGeometry {
        /// The URDF joint's name.
        joint: String,
    },
    /// The joints from `tip` towards the base come back to link `link`: the document's
    /// links form a loop, not a tree.
    Loop {
        /// A link on the loop.
        link: String,
    },
    /// A joint on the path names a parent link that the document does not have.
    NoParent {
        /// The joint.
        joint: String,
        /// The parent link it names.
        parent: String,
    },
    /// Joint values of another number than the chain's joints.
    JointValues {
        /// The chain's joints.
        expected: usize,
        /// The values given.
        found: usize,
    },
    /// A joint value is NaN or infinite.
    NotFinite {
        /// The joint.
        joint: String,
    },
    /// A joint's `<limit>` has its lower limit above its upper one, or a negative or NaN
    /// velocity or effort.
    BadLimit {
        /// The joint.
        joint: String,
    },
    /// A tool pose that is not finite.
    BadTool,
    /// No joint of this name (a joint to lock).
    NoJoint(String),
}

impl fmt::Display for UrdfError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            UrdfError::Parse(e) => write!(f, "not a URDF document: {e}"),
            UrdfError::NoLink(link) => write!(f, "no link named {link:?}"),
            UrdfError::NoPath { base, tip } => {
                write!(f, "link {tip:?} does not descend from link {base:?}")
            }
            UrdfError::JointCount { declared, found } => write!(
                f,
                "the joint list declares {declared} joints, the path has {found} movable joints"
            ),
            UrdfError::JointMismatch {
                joint,
                declared,
                found,
            } => write!(
                f,
                "joint {joint:?} is {found:?} but the joint list declares {declared:?} there"
            ),
            UrdfError::Unsupported { joint, kind } => write!(
                f,
                "joint {joint:?} is {kind}: only revolute, prismatic and fixed joints form a typed chain"
            ),
            UrdfError::JointValues { expected, found } => {
                write!(f, "{found} joint values for a chain of {expected} joints")
            }
            UrdfError::NotFinite { joint } => write!(f, "the value of joint {joint:?} is not finite"),
            UrdfError::NoParent { joint, parent } => {
                write!(f, "joint {joint:?} names the parent link {parent:?}, which the document does not have")
            }
            UrdfError::Loop { link } => {
                write!(f, "the joints through link {link:?} form a loop, not a tree")
            }
            UrdfError::BadLimit { joint } => write!(
                f,
                "joint {joint:?} has a <limit> whose lower limit is above its upper one, or a negative velocity or effort"
            ),
            UrdfError::BadTool => write!(f, "the tool pose is not finite"),
            UrdfError::NoJoint(joint) => write!(f, "no joint named {joint:?}"),
            UrdfError::BadGeometry { joint } => {
                write!(f, "joint {joint:?} has a zero axis or a non-finite origin")
            }
        }
    }
}

impl core::error::Error for UrdfError {}

/// A joint's screw at the zero configuration, in the base link's frame.
#[derive(Clone, Copy, Debug)]
struct Screw {
    kind: JointKind,
    /// Unit axis direction.
    axis: Vector3<f64>,
    /// A point of the axis (revolute joints).
    point: Vector3<f64>,
}

impl Screw {
    /// `e^[S]q` as a rotation matrix and a translation (Rodrigues' formula): the form the
    /// walk composes, without quaternions.
    #[inline(always)]
    fn exp_matrix(&self, q: f64) -> (Matrix3<f64>, Vector3<f64>) {
        match self.kind {
            JointKind::Revolute => {
                let (s, c) = crate::trig::sin_cos(q);
                let k = self.axis.cross_matrix();
                let r = Matrix3::identity() + k * s + k * k * (1.0 - c);
                (r, self.point - r * self.point)
            }
            JointKind::Prismatic => (Matrix3::identity(), self.axis * q),
        }
    }

    /// `e^[S]q`.
    fn exp(&self, q: f64) -> Isometry3<f64> {
        match self.kind {
            JointKind::Revolute => {
                let r = UnitQuaternion::from_axis_angle(&Unit::new_unchecked(self.axis), q);
                // Rotation about the axis through `point`: p + R (x − p).
                Isometry3::from_parts(Translation3::from(self.point - r * self.point), r)
            }
            JointKind::Prismatic => Isometry3::from_parts(
                Translation3::from(self.axis * q),
                UnitQuaternion::identity(),
            ),
        }
    }
}

/// A serial chain read from URDF whose joints are known only at run time (whatever arm the file
/// holds), as a product of exponentials: forward kinematics and the Jacobian on SI numbers,
/// and the typed [`UrdfChain<R>`] once the robot `R` is named ([`UrdfArm::typed`], checked).
///
/// ```
/// use kinestat::joint::JointKind;
/// use kinestat::urdf::UrdfArm;
/// let text = r#"<robot name="two">
///   <link name="base"/><link name="a"/><link name="b"/>
///   <joint name="turn" type="continuous"><parent link="base"/><child link="a"/>
///     <origin xyz="0 0 0.5" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
///   <joint name="slide" type="prismatic"><parent link="a"/><child link="b"/>
///     <origin xyz="0.3 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
///     <limit lower="0" upper="1" effort="1" velocity="1"/></joint></robot>"#;
/// let arm = UrdfArm::from_urdf_str(text, "base", "b").unwrap();
/// assert_eq!(arm.kinds(), [JointKind::Revolute, JointKind::Prismatic]);
/// let tip = arm.forward_kinematics(&[0.0, 0.2]).unwrap().translation.vector;
/// assert!((tip.x - 0.5).abs() < 1e-15 && (tip.z - 0.5).abs() < 1e-15);
/// kinestat::robot!(Rp: (kinestat::joint::Revolute, kinestat::joint::Prismatic));
/// let typed = arm.typed::<Rp>().unwrap();
/// ```
#[derive(Clone, Debug)]
pub struct UrdfArm {
    names: Vec<String>,
    screws: Vec<Screw>,
    /// The tip link's pose at the zero configuration.
    home: Isometry3<f64>,
    /// The pose of each movable joint's child link at the zero configuration.
    links: Vec<Isometry3<f64>>,
    /// The same as rotation matrices and translations, for the walk.
    link_matrices: Vec<(Matrix3<f64>, Vector3<f64>)>,
    /// The body each movable joint moves, in its child link's frame: that link's
    /// `<inertial>` and those of the links fixed to it on the path.
    bodies: Vec<RigidBody>,
    /// Each movable joint's `<limit>` in SI: lower, upper, velocity, effort (infinite where
    /// there is none).
    limits: Vec<[f64; 4]>,
}

/// A link's `<inertial>` as a body in the link's frame (a missing one is massless).
fn inertial(link: Option<&urdf_rs::Link>) -> RigidBody {
    let Some(link) = link else {
        return RigidBody::MASSLESS;
    };
    let i = &link.inertial;
    let t = &i.inertia;
    let moment = |v: f64| Quantity::<MomentOfInertia>::from_si(v);
    let (xyz, rpy) = (*i.origin.xyz, *i.origin.rpy);
    let frame = Isometry3::from_parts(
        Translation3::from(Vector3::from(xyz)),
        UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2]),
    );
    RigidBody::from_inertia_tensor(
        Quantity::<Mass>::from_si(i.mass.value),
        [Quantity::from_si(0.0); 3],
        [
            [moment(t.ixx), moment(t.ixy), moment(t.ixz)],
            [moment(t.ixy), moment(t.iyy), moment(t.iyz)],
            [moment(t.ixz), moment(t.iyz), moment(t.izz)],
        ],
    )
    .moved(&frame)
}

impl UrdfArm {
    /// The chain from URDF text, from link `base` to link `tip`.
    pub fn from_urdf_str(text: &str, base: &str, tip: &str) -> Result<Self, UrdfError> {
        let robot = parse(text)?;
        Self::from_robot(&robot, base, tip)
    }

    /// The chain from a parsed [`urdf_rs::Robot`], from link `base` to link `tip`.
    pub fn from_robot(robot: &urdf_rs::Robot, base: &str, tip: &str) -> Result<Self, UrdfError> {
        Self::from_robot_locked(robot, base, tip, &[])
    }

    /// [`UrdfArm::from_urdf_str`] with joints locked at given values (rad or m), as Pinocchio's
    /// `buildReducedModel`: a locked joint is a fixed one at that value. Locked joints off the
    /// path (a gripper's fingers) carry their links into the body they hang on; locked joints on
    /// it leave the chain. An error if a name is not a joint of the document or a value is not
    /// finite.
    ///
    /// ```
    /// use kinestat::urdf::UrdfArm;
    /// let text = r#"<robot name="gripper">
    ///   <link name="base"/><link name="palm"><inertial><mass value="1"/>
    ///     <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
    ///   <link name="finger"><inertial><mass value="0.5"/>
    ///     <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
    ///   <joint name="wrist" type="continuous"><parent link="base"/><child link="palm"/>
    ///     <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
    ///   <joint name="slide" type="prismatic"><parent link="palm"/><child link="finger"/>
    ///     <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    ///     <limit lower="0" upper="0.1" effort="1" velocity="1"/></joint></robot>"#;
    /// // Locked open at 0.06 m, the finger's 0.5 kg is part of the palm's body, 0.02 m off its axis.
    /// let arm = UrdfArm::from_urdf_str_locked(text, "base", "palm", &[("slide", 0.06)]).unwrap();
    /// let body = arm.bodies()[0];
    /// assert_eq!(body.mass().si(), 1.5);
    /// assert!((body.centre_of_mass()[0].si() - 0.02).abs() < 1e-15);
    /// ```
    pub fn from_urdf_str_locked(
        text: &str,
        base: &str,
        tip: &str,
        locked: &[(&str, f64)],
    ) -> Result<Self, UrdfError> {
        let robot = parse(text)?;
        Self::from_robot_locked(&robot, base, tip, locked)
    }

    /// [`UrdfArm::from_robot`] with joints locked at given values (rad or m), as
    /// [`UrdfArm::from_urdf_str_locked`].
    pub fn from_robot_locked(
        robot: &urdf_rs::Robot,
        base: &str,
        tip: &str,
        locked: &[(&str, f64)],
    ) -> Result<Self, UrdfError> {
        for &(name, value) in locked {
            if !robot.joints.iter().any(|j| j.name == name) {
                return Err(UrdfError::NoJoint(name.into()));
            }
            if !value.is_finite() {
                return Err(UrdfError::NotFinite { joint: name.into() });
            }
        }
        let locked_at = |joint: &urdf_rs::Joint| {
            locked
                .iter()
                .find(|(name, _)| *name == joint.name)
                .map(|&(_, value)| value)
        };
        for link in [base, tip] {
            if !robot.links.iter().any(|l| l.name == link) {
                return Err(UrdfError::NoLink(link.into()));
            }
        }
        // Walk from the tip up to the base through each link's parent joint. A tree's path
        // visits each link once; a document whose joints loop (a joint that is its own
        // link's parent, found by the `urdf` fuzz target) would walk for ever.
        let mut path = Vec::new();
        let mut link = tip;
        while link != base {
            if path.len() > robot.joints.len() {
                return Err(UrdfError::Loop { link: link.into() });
            }
            let joint = robot
                .joints
                .iter()
                .find(|j| j.child.link == link)
                .ok_or_else(|| UrdfError::NoPath {
                    base: base.into(),
                    tip: tip.into(),
                })?;
            if !robot.links.iter().any(|l| l.name == joint.parent.link) {
                return Err(UrdfError::NoParent {
                    joint: joint.name.clone(),
                    parent: joint.parent.link.clone(),
                });
            }
            path.push(joint);
            link = &joint.parent.link;
        }
        path.reverse();
        let on_path: Vec<&str> = path.iter().map(|j| j.name.as_str()).collect();

        let mut names = Vec::new();
        let mut limits = Vec::new();
        let mut screws = Vec::new();
        let mut links = Vec::new();
        let mut bodies: Vec<RigidBody> = Vec::new();
        // The current link's pose in the frame of the last movable joint's child link.
        let mut fixed_to_last = Isometry3::identity();
        let link_named = |name: &str| robot.links.iter().find(|l| l.name == name);
        let mut pose = Isometry3::identity();
        for joint in path {
            let bad = || UrdfError::BadGeometry {
                joint: joint.name.clone(),
            };
            let (xyz, rpy) = (*joint.origin.xyz, *joint.origin.rpy);
            if xyz.iter().chain(&rpy).any(|v| !v.is_finite()) {
                return Err(bad());
            }
            // URDF's rpy: fixed-axis roll, pitch, yaw, i.e. R = Rz(yaw) Ry(pitch) Rx(roll).
            let origin = Isometry3::from_parts(
                Translation3::from(Vector3::from(xyz)),
                UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2]),
            );
            let fixed_at = match joint.joint_type {
                urdf_rs::JointType::Fixed => Some(Isometry3::identity()),
                _ => locked_at(joint)
                    .map(|value| joint_motion(joint, value))
                    .transpose()?,
            };
            let origin = fixed_at.map_or(origin, |motion| origin * motion);
            pose *= origin;
            let child = inertial(link_named(&joint.child.link));
            if fixed_at.is_some() {
                // A link fixed (or locked) to the last moving one moves with it, and so does
                // all that hangs on it (links fixed to the base before the first movable joint
                // do not move).
                fixed_to_last *= origin;
                if let Some(last) = bodies.last_mut() {
                    *last = last.combined(&child.moved(&fixed_to_last));
                    fold(
                        robot,
                        &joint.child.link,
                        &fixed_to_last,
                        &on_path,
                        &locked_at,
                        last,
                        0,
                    )?;
                }
                continue;
            }
            let kind = match joint.joint_type {
                // Taken above, with the locked joints.
                urdf_rs::JointType::Fixed => continue,
                // A continuous joint is a revolute joint without limits.
                urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous => {
                    JointKind::Revolute
                }
                urdf_rs::JointType::Prismatic => JointKind::Prismatic,
                urdf_rs::JointType::Floating => return Err(unsupported(joint, "floating")),
                urdf_rs::JointType::Planar => return Err(unsupported(joint, "planar")),
                urdf_rs::JointType::Spherical => return Err(unsupported(joint, "spherical")),
            };
            let local = Vector3::from(*joint.axis.xyz);
            let axis = (pose.rotation * local)
                .try_normalize(1e-12)
                .filter(|a| a.iter().all(|v| v.is_finite()))
                .ok_or_else(bad)?;
            screws.push(Screw {
                kind,
                axis,
                point: pose.translation.vector,
            });
            names.push(joint.name.clone());
            limits.push(limit_of(joint)?);
            links.push(pose);
            let mut body = child;
            fold(
                robot,
                &joint.child.link,
                &Isometry3::identity(),
                &on_path,
                &locked_at,
                &mut body,
                0,
            )?;
            bodies.push(body);
            fixed_to_last = Isometry3::identity();
        }
        Ok(UrdfArm {
            names,
            screws,
            home: pose,
            link_matrices: links
                .iter()
                .map(|l| {
                    (
                        *l.rotation.to_rotation_matrix().matrix(),
                        l.translation.vector,
                    )
                })
                .collect(),
            links,
            bodies,
            limits,
        })
    }

    /// The frame of each movable joint at the zero configuration, in the base link's frame (a
    /// URDF joint's frame is its child link's), with its axis in that frame, base to tip: the
    /// joint placements a model such as Pinocchio's is built from.
    pub fn joint_frames(&self) -> Vec<(Isometry3<f64>, Vector3<f64>)> {
        self.links
            .iter()
            .zip(&self.screws)
            .map(|(frame, screw)| (*frame, frame.rotation.inverse() * screw.axis))
            .collect()
    }

    /// The tip link's pose at the zero configuration, in the base link's frame.
    pub fn tip_at_zero(&self) -> Isometry3<f64> {
        self.home
    }

    /// The kinds of the movable joints, base to tip.
    pub fn kinds(&self) -> Vec<JointKind> {
        self.screws.iter().map(|s| s.kind).collect()
    }

    /// The names of the movable joints, base to tip.
    pub fn joint_names(&self) -> &[String] {
        &self.names
    }

    /// The number of movable joints.
    pub fn joints(&self) -> usize {
        self.screws.len()
    }

    /// The body each movable joint moves, base to tip, in its child link's frame: that link's
    /// `<inertial>` (origin, mass, inertia) and those of every link that hangs on it through
    /// fixed joints — on the path to the tip or off it (a flange, a hand and its grasp frame
    /// beyond the tip) — and through the joints locked by
    /// [`UrdfArm::from_urdf_str_locked`] (fingers), combined. A link without `<inertial>` is
    /// massless. A subtree behind a movable joint that is not locked moves on its own and is
    /// not part of the chain.
    pub fn bodies(&self) -> &[RigidBody] {
        &self.bodies
    }

    /// The typed chain of robot `R`; an error naming the first joint whose kind differs from
    /// `R`'s joint list, or the counts if they differ.
    pub fn typed<R: Robot>(&self) -> Result<UrdfChain<R>, UrdfError> {
        let declared = <R::Joints as JointList>::KINDS;
        for ((name, screw), &kind) in self.names.iter().zip(&self.screws).zip(declared) {
            if screw.kind != kind {
                return Err(UrdfError::JointMismatch {
                    joint: name.clone(),
                    declared: kind,
                    found: screw.kind,
                });
            }
        }
        if declared.len() != self.screws.len() {
            return Err(UrdfError::JointCount {
                declared: declared.len(),
                found: self.screws.len(),
            });
        }
        let at = |k: usize| {
            move |i: usize| {
                self.limits
                    .get(i)
                    .and_then(|l| l.get(k))
                    .copied()
                    .unwrap_or(f64::NAN)
            }
        };
        let limits = JointLimits::new(
            JointPositions::from_si_fn(at(0)),
            JointPositions::from_si_fn(at(1)),
        )
        .and_then(|l| l.with_velocity(JointRates::from_si_fn(at(2))))
        .and_then(|l| l.with_effort(JointForces::<R>::from_si_fn(at(3))))
        // Checked joint by joint on reading.
        .unwrap_or_else(|_| JointLimits::unlimited());
        // The tip link in the frame of the last movable joint's child link.
        let tip = self
            .links
            .last()
            .map_or(self.home, |last| last.inverse() * self.home);
        Ok(UrdfChain {
            arm: self.clone(),
            tip,
            tool: Isometry3::identity(),
            limits,
            robot: PhantomData,
        })
    }

    /// Checks joint values: one per joint, finite (rad or m in SI).
    fn check(&self, q: &[f64]) -> Result<(), UrdfError> {
        if q.len() != self.screws.len() {
            return Err(UrdfError::JointValues {
                expected: self.screws.len(),
                found: q.len(),
            });
        }
        match q.iter().position(|v| !v.is_finite()) {
            Some(k) => Err(UrdfError::NotFinite {
                joint: self.names.get(k).cloned().unwrap_or_default(),
            }),
            None => Ok(()),
        }
    }

    /// The tip link's pose in the base link's frame, `e^[S₁]q₁ ⋯ e^[Sₙ]qₙ M`, for joint values
    /// in SI (rad, m); an error if their number is not the joint count or one is not finite.
    pub fn forward_kinematics(&self, q: &[f64]) -> Result<Isometry3<f64>, UrdfError> {
        self.check(q)?;
        Ok(self.pose(q))
    }

    fn pose(&self, q: &[f64]) -> Isometry3<f64> {
        let motion = self
            .screws
            .iter()
            .zip(q)
            .fold(Isometry3::identity(), |t, (s, &qi)| t * s.exp(qi));
        motion * self.home
    }

    /// The columns of the Jacobian in the base link's frame, referenced to its origin, in SI
    /// (`[v; ω]`, eq. 1.42–1.48): the run-time form of [`UrdfChain::jacobian`]. Errors as
    /// [`UrdfArm::forward_kinematics`].
    pub fn jacobian_columns(&self, q: &[f64]) -> Result<Vec<[f64; 6]>, UrdfError> {
        self.check(q)?;
        Ok(self.columns(q))
    }

    fn columns(&self, q: &[f64]) -> Vec<[f64; 6]> {
        let mut motion = Isometry3::identity();
        self.screws
            .iter()
            .zip(q)
            .map(|(screw, &qi)| {
                let axis = motion.rotation * screw.axis;
                let (v, w) = match screw.kind {
                    // The velocity of the point at the base origin: ω × (0 − p).
                    JointKind::Revolute => (
                        axis.cross(&-(motion * nalgebra::Point3::from(screw.point)).coords),
                        axis,
                    ),
                    JointKind::Prismatic => (axis, Vector3::zeros()),
                };
                motion *= screw.exp(qi);
                [v.x, v.y, v.z, w.x, w.y, w.z]
            })
            .collect()
    }
}

/// A serial chain of robot `R` read from URDF, as a product of exponentials: a [`UrdfArm`]
/// whose joints are checked against `R`'s.
///
/// Its [`Tool<R>`] frame is the `tip` link it was read to, moved by a tool pose if one is set
/// ([`UrdfChain::with_tool`]); its link frames `Link<R, k>` are the child links of its movable
/// joints; its joint limits are the file's `<limit>`s.
pub struct UrdfChain<R: Robot> {
    arm: UrdfArm,
    /// The tip link in the last movable joint's child link.
    tip: Isometry3<f64>,
    /// The tool in the tip link.
    tool: Isometry3<f64>,
    limits: JointLimits<R>,
    robot: PhantomData<fn() -> R>,
}

impl<R: Robot> Clone for UrdfChain<R> {
    fn clone(&self) -> Self {
        UrdfChain {
            arm: self.arm.clone(),
            tip: self.tip,
            tool: self.tool,
            limits: self.limits,
            robot: PhantomData,
        }
    }
}

impl<R: Robot> fmt::Debug for UrdfChain<R> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("UrdfChain")
            .field("robot", &R::NAME)
            .field("arm", &self.arm)
            .field("tool", &self.tool)
            .field("limits", &self.limits)
            .finish()
    }
}

impl<R: Robot> UrdfChain<R> {
    /// The chain from URDF text, from link `base` to link `tip`, checked against `R`.
    pub fn from_urdf_str(text: &str, base: &str, tip: &str) -> Result<Self, UrdfError> {
        UrdfArm::from_urdf_str(text, base, tip)?.typed()
    }

    /// The chain from a parsed [`urdf_rs::Robot`], from link `base` to link `tip`.
    pub fn from_robot(robot: &urdf_rs::Robot, base: &str, tip: &str) -> Result<Self, UrdfError> {
        UrdfArm::from_robot(robot, base, tip)?.typed()
    }

    /// The chain with joints locked at given values ([`UrdfArm::from_urdf_str_locked`]),
    /// checked against `R`.
    pub fn from_urdf_str_locked(
        text: &str,
        base: &str,
        tip: &str,
        locked: &[(&str, f64)],
    ) -> Result<Self, UrdfError> {
        UrdfArm::from_urdf_str_locked(text, base, tip, locked)?.typed()
    }

    /// The joint limits, from the file's `<limit>`s (none for a continuous joint).
    pub fn limits(&self) -> &JointLimits<R> {
        &self.limits
    }

    /// The chain with other joint limits.
    pub fn with_limits(mut self, limits: JointLimits<R>) -> Self {
        self.limits = limits;
        self
    }

    /// The chain with a tool: the pose of [`Tool<R>`] (a tool centre point) in the tip link's
    /// frame. An error if the pose is not finite.
    ///
    /// ```
    /// use kinestat::robot::JointPositions;
    /// use kinestat::urdf::UrdfChain;
    /// use kinestat::nalgebra::{Isometry3, Point3};
    /// kinestat::robot!(pub One: (kinestat::joint::Revolute,));
    /// let text = r#"<robot name="one"><link name="base"/><link name="arm"/>
    ///   <joint name="shoulder" type="continuous"><parent link="base"/><child link="arm"/>
    ///     <origin xyz="0 0 0.5" rpy="0 0 0"/><axis xyz="0 0 1"/></joint></robot>"#;
    /// let chain = UrdfChain::<One>::from_urdf_str(text, "base", "arm").unwrap()
    ///     .with_tool(Isometry3::translation(0.2, 0.0, 0.0)).unwrap();
    /// let q = JointPositions::from_si_array([std::f64::consts::FRAC_PI_2]);
    /// let tcp = chain.tool_pose(&q).unwrap() * Point3::origin();
    /// assert!((tcp - Point3::new(0.0, 0.2, 0.5)).norm() < 1e-15);
    /// ```
    pub fn with_tool(mut self, pose_in_tip: Isometry3<f64>) -> Result<Self, UrdfError> {
        let finite = pose_in_tip.translation.vector.iter().all(|v| v.is_finite())
            && pose_in_tip.rotation.coords.iter().all(|v| v.is_finite());
        if !finite {
            return Err(UrdfError::BadTool);
        }
        self.tool = pose_in_tip;
        Ok(self)
    }

    /// The pose of the tool frame in the tip link's frame (the identity unless set).
    pub fn tool_transform(&self) -> Isometry3<f64> {
        self.tool
    }

    /// The pose `⁰T_tool` of the tool frame in the base link's frame; an error if a joint
    /// value is NaN or infinite.
    pub fn tool_pose(&self, q: &JointPositions<R>) -> Result<Isometry3<f64>, UrdfError> {
        Ok(self.arm.forward_kinematics(q.as_si().as_slice())? * self.tool)
    }

    /// The Jacobian in the tool frame, referenced to its origin (Pinocchio's `LOCAL`).
    pub fn jacobian_tool(&self, q: &JointPositions<R>) -> Result<Jacobian<R, Tool<R>>, UrdfError> {
        let pose = self.tool_pose(q)?;
        self.jacobian_in(q, &pose)
    }

    /// The Jacobian referenced to the tool point in the base's axes (Pinocchio's
    /// `LOCAL_WORLD_ALIGNED`).
    pub fn jacobian_tool_aligned(
        &self,
        q: &JointPositions<R>,
    ) -> Result<Jacobian<R, ToolAligned<R>>, UrdfError> {
        self.jacobian_in(q, &crate::chain::with_base_axes(&self.tool_pose(q)?))
    }

    /// The Jacobian expressed in any frame `F` whose pose in the base link's frame is
    /// `pose_in_base`, referenced to its origin: `ᶠJ = G ⁰J` (eq. 1.4), as
    /// [`SerialChain::jacobian_in`](crate::chain::SerialChain::jacobian_in).
    pub fn jacobian_in<F: Frame>(
        &self,
        q: &JointPositions<R>,
        pose_in_base: &Isometry3<f64>,
    ) -> Result<Jacobian<R, F>, UrdfError> {
        self.arm.check(q.as_si().as_slice())?;
        Ok(crate::chain::expressed_at(&self.jacobian(q), pose_in_base))
    }

    /// Inverse kinematics: [`crate::ik::solve`] on this chain.
    pub fn inverse_kinematics<F: crate::ik::ChainFrame<R>>(
        &self,
        target: &crate::ik::Target<F>,
        seed: &JointPositions<R>,
        options: &crate::ik::IkOptions<R>,
    ) -> Result<crate::ik::Solution<R>, crate::ik::IkError<R>> {
        crate::ik::solve(self, target, seed, options)
    }

    /// The run-time form.
    pub fn arm(&self) -> &UrdfArm {
        &self.arm
    }

    /// The names of the movable joints, base to tip.
    pub fn joint_names(&self) -> &[String] {
        self.arm.joint_names()
    }

    /// The tip link's pose in the base link's frame: `e^[S₁]q₁ ⋯ e^[Sₙ]qₙ M`.
    pub fn forward_kinematics(&self, q: &JointPositions<R>) -> Isometry3<f64> {
        self.arm.pose(q.as_si().as_slice())
    }

    /// The bodies of the links, as [`Dynamics::new`](crate::dynamics::Dynamics::new) takes
    /// them ([`UrdfArm::bodies`]).
    ///
    /// ```
    /// use kinestat::dynamics::{Dynamics, Gravity};
    /// use kinestat::joint::Revolute;
    /// use kinestat::robot::{JointPositions, JointForces};
    /// use kinestat::urdf::UrdfChain;
    /// kinestat::robot!(pub Pendulum: (Revolute,));
    /// let text = r#"<robot name="pendulum">
    ///   <link name="base"/>
    ///   <link name="rod"><inertial><origin xyz="0.5 0 0" rpy="0 0 0"/><mass value="2"/>
    ///     <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
    ///   <joint name="hinge" type="continuous"><parent link="base"/><child link="rod"/>
    ///     <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/></joint></robot>"#;
    /// let chain = UrdfChain::<Pendulum>::from_urdf_str(text, "base", "rod").unwrap();
    /// let bodies = chain.bodies();
    /// let pendulum = Dynamics::new(chain, &bodies, Gravity::down(kinestat::Quantity::from_si(9.81))).unwrap();
    /// // Held horizontal: 2 kg at 0.5 m, 9.81 N·m about the hinge.
    /// let g = pendulum.gravity_forces(&JointPositions::from_si_array([0.0])).unwrap();
    /// assert!((g.as_si()[0].abs() - 9.81).abs() < 1e-12);
    /// ```
    pub fn bodies(&self) -> Bodies<R, crate::inertia::UrdfFrames> {
        let list = &self.arm.bodies;
        Bodies::new(<JointCount<R> as Len>::array_from_fn(|k| {
            list.get(k).copied().unwrap_or(RigidBody::MASSLESS)
        }))
    }

    /// Each link's pose and joint's screw at `q`, base to tip (unchecked).
    pub(crate) fn walk<'a>(&'a self, q: &'a JointPositions<R>) -> UrdfWalk<'a> {
        UrdfWalk {
            arm: &self.arm,
            values: q.as_si().as_slice(),
            k: 0,
            rotation: Matrix3::identity(),
            translation: Vector3::zeros(),
        }
    }

    /// The Jacobian in the base link's frame, referenced to its origin (the space Jacobian of
    /// the product of exponentials, in axis coordinates `[v; ω]`).
    pub fn jacobian(&self, q: &JointPositions<R>) -> Jacobian<R, Base<R>> {
        let columns = self.arm.columns(q.as_si().as_slice());
        Jacobian::<R, Base<R>>::from_si(MatrixStorage::from_fn(|r, c| {
            columns
                .get(c)
                .and_then(|col| col.get(r))
                .copied()
                .unwrap_or(0.0)
        }))
    }
}

/// The links of a URDF chain at a configuration, outward (for the dynamics and the inverse
/// kinematics), composed as rotation matrices and translations.
pub(crate) struct UrdfWalk<'a> {
    arm: &'a UrdfArm,
    values: &'a [f64],
    k: usize,
    /// `e^[S₁]q₁ ⋯ e^[Sₖ₋₁]qₖ₋₁`.
    rotation: Matrix3<f64>,
    translation: Vector3<f64>,
}

impl Iterator for UrdfWalk<'_> {
    type Item = LinkState;

    #[inline]
    fn next(&mut self) -> Option<LinkState> {
        let screw = self.arm.screws.get(self.k)?;
        let home = self.arm.link_matrices.get(self.k)?;
        let qk = self.values.get(self.k).copied().unwrap_or(0.0);
        let axis = self.rotation * screw.axis;
        let twist = match screw.kind {
            // The velocity of the point at the base origin: ω × (0 − p).
            JointKind::Revolute => (
                axis.cross(&-(self.rotation * screw.point + self.translation)),
                axis,
            ),
            JointKind::Prismatic => (axis, Vector3::zeros()),
        };
        let (r, p) = screw.exp_matrix(qk);
        self.translation += self.rotation * p;
        self.rotation *= r;
        self.k += 1;
        Some(LinkState {
            rotation: self.rotation * home.0,
            origin: self.rotation * home.1 + self.translation,
            screw: twist,
        })
    }
}

/// The motion of a locked joint at `value` (rad or m), in its own frame.
fn joint_motion(joint: &urdf_rs::Joint, value: f64) -> Result<Isometry3<f64>, UrdfError> {
    let axis = Vector3::from(*joint.axis.xyz)
        .try_normalize(1e-12)
        .filter(|a| a.iter().all(|v| v.is_finite()))
        .ok_or_else(|| UrdfError::BadGeometry {
            joint: joint.name.clone(),
        })?;
    match joint.joint_type {
        urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous => {
            Ok(Isometry3::rotation(axis * value))
        }
        urdf_rs::JointType::Prismatic => Ok(Isometry3::translation(
            axis.x * value,
            axis.y * value,
            axis.z * value,
        )),
        urdf_rs::JointType::Fixed => Ok(Isometry3::identity()),
        urdf_rs::JointType::Floating => Err(unsupported(joint, "floating")),
        urdf_rs::JointType::Planar => Err(unsupported(joint, "planar")),
        urdf_rs::JointType::Spherical => Err(unsupported(joint, "spherical")),
    }
}

/// Adds to `body` the links hanging on `link` off the path through fixed or locked joints,
/// `pose` being `link`'s pose in the body's frame; a subtree behind a movable joint that is not
/// locked moves on its own and is left out.
fn fold(
    robot: &urdf_rs::Robot,
    link: &str,
    pose: &Isometry3<f64>,
    on_path: &[&str],
    locked_at: &dyn Fn(&urdf_rs::Joint) -> Option<f64>,
    body: &mut RigidBody,
    depth: usize,
) -> Result<(), UrdfError> {
    if depth > robot.joints.len() {
        return Err(UrdfError::Loop { link: link.into() });
    }
    for joint in robot.joints.iter().filter(|j| j.parent.link == link) {
        if on_path.contains(&joint.name.as_str()) {
            continue;
        }
        let value = match joint.joint_type {
            urdf_rs::JointType::Fixed => 0.0,
            _ => match locked_at(joint) {
                Some(value) => value,
                None => continue,
            },
        };
        let (xyz, rpy) = (*joint.origin.xyz, *joint.origin.rpy);
        if xyz.iter().chain(&rpy).any(|v| !v.is_finite()) {
            return Err(UrdfError::BadGeometry {
                joint: joint.name.clone(),
            });
        }
        let origin = Isometry3::from_parts(
            Translation3::from(Vector3::from(xyz)),
            UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2]),
        );
        let child_pose = pose * origin * joint_motion(joint, value)?;
        let child = robot.links.iter().find(|l| l.name == joint.child.link);
        *body = body.combined(&inertial(child).moved(&child_pose));
        fold(
            robot,
            &joint.child.link,
            &child_pose,
            on_path,
            locked_at,
            body,
            depth + 1,
        )?;
    }
    Ok(())
}

/// The ends of a document's chains: its root links (no parent joint) and its leaf links (no
/// child joint), in document order — the `base` and `tip` to read a chain between when there is
/// one of each.
///
/// ```
/// let text = r#"<robot name="v"><link name="base"/><link name="a"/><link name="b"/>
///   <joint name="ja" type="fixed"><parent link="base"/><child link="a"/></joint>
///   <joint name="jb" type="fixed"><parent link="base"/><child link="b"/></joint></robot>"#;
/// let (roots, leaves) = kinestat::urdf::chain_ends(text).unwrap();
/// assert_eq!((roots, leaves), (vec!["base".to_string()], vec!["a".to_string(), "b".to_string()]));
/// ```
pub fn chain_ends(text: &str) -> Result<(Vec<String>, Vec<String>), UrdfError> {
    let robot = parse(text)?;
    let names = |keep: &dyn Fn(&str) -> bool| -> Vec<String> {
        robot
            .links
            .iter()
            .filter(|l| keep(&l.name))
            .map(|l| l.name.clone())
            .collect()
    };
    let roots = names(&|link| !robot.joints.iter().any(|j| j.child.link == link));
    let leaves = names(&|link| !robot.joints.iter().any(|j| j.parent.link == link));
    Ok((roots, leaves))
}

/// The document, parsed by urdf-rs.
fn parse(text: &str) -> Result<urdf_rs::Robot, UrdfError> {
    // urdf-rs re-writes the document with RustyXML 0.3 before parsing it, and that writer
    // panics on an attribute whose namespace has no prefix (found by the `urdf` fuzz
    // target): a document it cannot read is a parse error here, not a panic. (The panic's
    // message still reaches stderr through the default panic hook.)
    std::panic::catch_unwind(|| urdf_rs::read_from_string(text))
        .map_err(|_| {
            UrdfError::Parse(
                "urdf-rs's XML layer failed on this document (a namespaced attribute)".into(),
            )
        })?
        .map_err(|e| UrdfError::Parse(e.to_string()))
}

/// A movable joint's `<limit>` in SI: `[lower, upper, velocity, effort]`. A continuous joint has
/// no position limits; a velocity or effort of 0 (or none) is read as none. URDF's own default
/// for a missing `lower` or `upper` is 0.
fn limit_of(joint: &urdf_rs::Joint) -> Result<[f64; 4], UrdfError> {
    let l = &joint.limit;
    let none_if_zero = |v: f64| if v > 0.0 { v } else { f64::INFINITY };
    let (lower, upper) = match joint.joint_type {
        urdf_rs::JointType::Continuous => (f64::NEG_INFINITY, f64::INFINITY),
        _ => (l.lower, l.upper),
    };
    let bad = !(lower <= upper) || !(l.velocity >= 0.0) || !(l.effort >= 0.0);
    if bad {
        return Err(UrdfError::BadLimit {
            joint: joint.name.clone(),
        });
    }
    Ok([
        lower,
        upper,
        none_if_zero(l.velocity),
        none_if_zero(l.effort),
    ])
}

fn unsupported(joint: &urdf_rs::Joint, kind: &'static str) -> UrdfError {
    UrdfError::Unsupported {
        joint: joint.name.clone(),
        kind,
    }
}

// The dynamics runs on a URDF chain too; the impls are here because the dynamics comes
// first in the layers.
impl<R: Robot> crate::dynamics::sealed::States<R> for UrdfChain<R> {
    #[inline(always)]
    fn walk<'a>(&'a self, q: &'a JointPositions<R>) -> impl Iterator<Item = LinkState> + 'a {
        UrdfChain::walk(self, q)
    }
    fn tool(&self) -> (nalgebra::Matrix3<f64>, Vector3<f64>) {
        let tool = self.tip * self.tool;
        (
            *tool.rotation.to_rotation_matrix().matrix(),
            tool.translation.vector,
        )
    }
    fn limits(&self) -> &JointLimits<R> {
        &self.limits
    }
}
impl<R: Robot> crate::dynamics::Kinematics<R> for UrdfChain<R> {
    type LinkFrames = crate::inertia::UrdfFrames;
}
