//! Arms whose joints are known only at run time: a program that reads whatever DH table or
//! URDF file it is given cannot name the joint list as a type, yet wants the analysis of
//! [`crate::analysis`] — the powers of length in `det(JᵀJ)` per frame (Tables 3.2–3.3),
//! whether `J†` is consistent there, the decouple set, the decompositions of ch. 6 — and
//! `J#`. [`analyse_table`] and [`analyse_base_columns`] give them as typed results;
//! [`weighted_inverse`] gives `J#` with the units of each entry. Once the arm is known, name
//! its robot and take the typed road: [`DhTable::chain`], `UrdfArm::typed`.
//!
//! How, with every joint list a type: at given joint values the link frames of a table are
//! those of its *revolute equivalent* (each prismatic value folded into `d`), whose typed
//! all-revolute chain gives the columns, a prismatic joint's column being `[z; 0]` with `z`
//! the revolute column's angular part. The results do not change when columns are permuted
//! (`(JP)† = Pᵀ J†`, and the same for `J#` with the permuted joint metric), so the columns
//! are ordered revolute first and analysed with one of the `n + 1` typed joint lists of each
//! length `n ≤ 7` (35 in all), instead of one per arrangement (254).
//!
//! ```
//! use kinestat::runtime::{analyse_table, FrameName};
//! use kinestat::table::DhTable;
//! // The RRRP-2 (Table A.11) as a file a program reads.
//! let table: DhTable = "kind, d [m], a [m], theta [deg], alpha [deg]
//!     R, 0, 0.7,  0, 90
//!     R, 0, 0.45, 0, 0
//!     R, 0, 0,    0, 90
//!     P, 0, 0,    0, 0".parse().unwrap();
//! let analysis = analyse_table(&table, &[0.37, -0.81, 1.23, 0.52]).unwrap();
//! let frame0 = analysis.frame(FrameName::LinkFrame(0)).unwrap();
//! assert_eq!(frame0.det_units.to_string(), "L^2");      // Table 3.2, frame 0
//! assert!(frame0.pseudo_inverse_consistent);           // a decouple frame (eq. 4.39)
//! let frame2 = analysis.frame(FrameName::LinkFrame(2)).unwrap();
//! assert_eq!(frame2.det_units.to_string(), "L^2 + L^4");
//! assert!(!frame2.pseudo_inverse_consistent);          // eq. 4.40
//! assert_eq!(analysis.decouple_set.class(), "plane");
//! ```

use alloc::string::String;
use alloc::string::ToString;
use alloc::vec;
use alloc::vec::Vec;
use core::fmt;
use core::marker::PhantomData;

use crate::analysis::{decouple_set, pseudo_inverse_witness, DecoupleSet, LengthPowers};
use crate::chain::{ChainError, DhRow, Jacobian};
use crate::decomposition::decompose;
use crate::dimension::{Dimension, Mass, MomentOfInertia, Quantity};
use crate::error::LinalgError;
use crate::frame::{Frame, TwistTransform};
use crate::joint::{JointKind, JointList, Prismatic, Revolute};
use crate::metric::Metric;
use crate::robot::{JointPositions, Joints, Robot};
use crate::screw::TwistShape;
use crate::space::Shape;
use crate::table::DhTable;
use crate::typelevel::storage::{MatrixStorage, VectorStorage};

/// The frames the analysis is done in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FrameName {
    /// Link frame `i` of the table (0 is the base).
    LinkFrame(usize),
    /// A frame translated and turned from the base (the "general" rows of Tables 3.2–3.3):
    /// turned by the Euler angles (0.3, −0.2, 0.5) rad and translated by (0.31, −0.47, 0.23)
    /// times the arm's size, the power of two `2ˢ` m nearest its largest length — so that it
    /// is the same frame of the arm in whatever unit the arm is given.
    General,
}

impl fmt::Display for FrameName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FrameName::LinkFrame(i) => write!(f, "{i}"),
            FrameName::General => write!(f, "general"),
        }
    }
}

/// What the analysis finds in one frame.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameAnalysis {
    /// The frame.
    pub frame: FrameName,
    /// The powers of length in `det(JᵀJ)` (six joints or fewer) or `det(J Jᵀ)` (more).
    pub det_units: LengthPowers,
    /// Whether `J†` is physically consistent in this frame (a decouple frame, Definition 1).
    pub pseudo_inverse_consistent: bool,
}

/// Which decompositions of ch. 6.2–6.5 exist, in the base frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Decompositions {
    /// `V = V_f ⊕ V_i` (Definition 4): the inaccessible twists form a subspace.
    pub inaccessible_twists: bool,
    /// `W = W_d ⊕ W_c` (Definition 6): the driving wrenches form a subspace.
    pub driving_wrenches: bool,
    /// The dimension of the radical `ΔV_f ∩ W_c` (eq. 6.68); the defect is empty exactly when
    /// it is 0.
    pub radical_dimension: usize,
}

/// The analysis of an arm at one configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmAnalysis {
    /// The joint kinds, base to tip.
    pub kinds: Vec<JointKind>,
    /// Per frame: link frames `0..=n` (only the base for a URDF arm) and a general frame.
    pub frames: Vec<FrameAnalysis>,
    /// The decouple set (ch. 6–7), in base coordinates.
    pub decouple_set: DecoupleSet,
    /// The decompositions of ch. 6 in the base frame.
    pub decompositions: Decompositions,
    /// `det(JᵀJ)` (or `det(J Jᵀ)`) at a point of the decouple set, with the base's axes,
    /// where it is consistent: `None` if the arm decouples nowhere.
    pub det_at_decouple_point: Option<LengthPowers>,
}

impl ArmAnalysis {
    /// The analysis in frame `frame`, if it was analysed.
    pub fn frame(&self, frame: FrameName) -> Option<&FrameAnalysis> {
        self.frames.iter().find(|f| f.frame == frame)
    }
}

/// Why an arm cannot be analysed.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum RuntimeError {
    /// More than 7 joints (the typed joint lists the analysis dispatches to end there).
    TooManyJoints(usize),
    /// Joint values of another number than the arm's joints.
    JointValues {
        /// The arm's joints.
        expected: usize,
        /// The values given.
        found: usize,
    },
    /// The chain refused its values (a non-finite joint value or parameter).
    Chain(ChainError),
    /// A Jacobian entry is not finite (the numbers overflow).
    NotFinite,
    /// The linear algebra failed (a metric not positive definite, no convergence).
    Linalg(LinalgError),
    /// The column of a prismatic joint turns (`ω ≠ 0`): a prismatic joint's screw is
    /// `[axis; 0]`, so the columns and the joint kinds do not describe one arm.
    TurningPrismaticColumn {
        /// The joint, from 0.
        joint: usize,
    },
}

impl fmt::Display for RuntimeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RuntimeError::TooManyJoints(n) => {
                write!(
                    f,
                    "arms of up to 7 joints are analysed at run time; this one has {n}"
                )
            }
            RuntimeError::JointValues { expected, found } => {
                write!(f, "{found} joint values for an arm of {expected} joints")
            }
            RuntimeError::Chain(e) => write!(f, "{e}"),
            RuntimeError::NotFinite => {
                write!(
                    f,
                    "the Jacobian is not finite at these values (the numbers overflow)"
                )
            }
            RuntimeError::Linalg(e) => write!(f, "{e}"),
            RuntimeError::TurningPrismaticColumn { joint } => write!(
                f,
                "joint {joint} is prismatic but its column turns (ω ≠ 0): a prismatic joint's column is [axis; 0]"
            ),
        }
    }
}

impl core::error::Error for RuntimeError {}

impl From<ChainError> for RuntimeError {
    fn from(e: ChainError) -> Self {
        RuntimeError::Chain(e)
    }
}

impl From<LinalgError> for RuntimeError {
    fn from(e: LinalgError) -> Self {
        RuntimeError::Linalg(e)
    }
}

/// The robot of an arm read at run time, for the joint list `J` its kinds dispatch to.
struct AtRunTime<J>(PhantomData<J>);
impl<J: JointList> Robot for AtRunTime<J> {
    type Joints = J;
    crate::robot_scales!(J);
    const NAME: &'static str = "arm read at run time";
    // Generic over the joint list, so the two joint spaces are kept apart even when they
    // have equal units: nothing run-time takes a Euclidean norm of joint rates.
    type ForcesSide = crate::robot::Forces;
    type OtherSide = crate::robot::Rates;
}

/// The frame a set of columns is expressed in, whichever it is.
enum Expressing {}
impl crate::space::Tag for Expressing {
    fn write_name(out: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        out.write_str("frame of a run-time analysis")
    }
}
impl Frame for Expressing {}

/// The frame translated and turned from the base, as the tests and the report use it.
enum General {}
impl crate::space::Tag for General {
    fn write_name(out: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        out.write_str("general frame")
    }
}
impl Frame for General {}

/// Its translation is in the arm's working unit (see [`FrameName::General`]), so that it sits
/// at the same place relative to the arm whatever unit the arm came in.
fn general() -> TwistTransform<Expressing, General> {
    TwistTransform::new(
        nalgebra::Rotation3::from_euler_angles(0.3, -0.2, 0.5),
        nalgebra::Vector3::new(0.31, -0.47, 0.23),
    )
}

/// A typed Jacobian from its columns (SI, `[v; ω]`).
fn typed<R: Robot, F: Frame>(columns: &[[f64; 6]]) -> Jacobian<R, F> {
    Jacobian::from_si(MatrixStorage::from_fn(|r, c| {
        columns
            .get(c)
            .and_then(|col| col.get(r))
            .copied()
            .unwrap_or(f64::NAN)
    }))
}

fn columns_of<K: Dimension, F: Frame, C: Shape>(
    j: &crate::Matrix<K, TwistShape<F>, C>,
) -> Vec<[f64; 6]> {
    (0..C::LEN)
        .map(|c| core::array::from_fn(|r| j.get_si(r, c).unwrap_or(f64::NAN)))
        .collect()
}

/// Calls `$f::<AtRunTime<list>>($args…)` for the joint list of `$r` revolute joints followed by
/// `$p` prismatic ones (n ≤ 7).
macro_rules! sorted {
    ($r:expr, $p:expr, $f:ident($($args:expr),*)) => {{
        type R = Revolute;
        type P = Prismatic;
        match ($r, $p) {
            (1, 0) => $f::<AtRunTime<(R,)>>($($args),*),
            (0, 1) => $f::<AtRunTime<(P,)>>($($args),*),
            (2, 0) => $f::<AtRunTime<(R, R)>>($($args),*),
            (1, 1) => $f::<AtRunTime<(R, P)>>($($args),*),
            (0, 2) => $f::<AtRunTime<(P, P)>>($($args),*),
            (3, 0) => $f::<AtRunTime<(R, R, R)>>($($args),*),
            (2, 1) => $f::<AtRunTime<(R, R, P)>>($($args),*),
            (1, 2) => $f::<AtRunTime<(R, P, P)>>($($args),*),
            (0, 3) => $f::<AtRunTime<(P, P, P)>>($($args),*),
            (4, 0) => $f::<AtRunTime<(R, R, R, R)>>($($args),*),
            (3, 1) => $f::<AtRunTime<(R, R, R, P)>>($($args),*),
            (2, 2) => $f::<AtRunTime<(R, R, P, P)>>($($args),*),
            (1, 3) => $f::<AtRunTime<(R, P, P, P)>>($($args),*),
            (0, 4) => $f::<AtRunTime<(P, P, P, P)>>($($args),*),
            (5, 0) => $f::<AtRunTime<(R, R, R, R, R)>>($($args),*),
            (4, 1) => $f::<AtRunTime<(R, R, R, R, P)>>($($args),*),
            (3, 2) => $f::<AtRunTime<(R, R, R, P, P)>>($($args),*),
            (2, 3) => $f::<AtRunTime<(R, R, P, P, P)>>($($args),*),
            (1, 4) => $f::<AtRunTime<(R, P, P, P, P)>>($($args),*),
            (0, 5) => $f::<AtRunTime<(P, P, P, P, P)>>($($args),*),
            (6, 0) => $f::<AtRunTime<(R, R, R, R, R, R)>>($($args),*),
            (5, 1) => $f::<AtRunTime<(R, R, R, R, R, P)>>($($args),*),
            (4, 2) => $f::<AtRunTime<(R, R, R, R, P, P)>>($($args),*),
            (3, 3) => $f::<AtRunTime<(R, R, R, P, P, P)>>($($args),*),
            (2, 4) => $f::<AtRunTime<(R, R, P, P, P, P)>>($($args),*),
            (1, 5) => $f::<AtRunTime<(R, P, P, P, P, P)>>($($args),*),
            (0, 6) => $f::<AtRunTime<(P, P, P, P, P, P)>>($($args),*),
            (7, 0) => $f::<AtRunTime<(R, R, R, R, R, R, R)>>($($args),*),
            (6, 1) => $f::<AtRunTime<(R, R, R, R, R, R, P)>>($($args),*),
            (5, 2) => $f::<AtRunTime<(R, R, R, R, R, P, P)>>($($args),*),
            (4, 3) => $f::<AtRunTime<(R, R, R, R, P, P, P)>>($($args),*),
            (3, 4) => $f::<AtRunTime<(R, R, R, P, P, P, P)>>($($args),*),
            (2, 5) => $f::<AtRunTime<(R, R, P, P, P, P, P)>>($($args),*),
            (1, 6) => $f::<AtRunTime<(R, P, P, P, P, P, P)>>($($args),*),
            _ => $f::<AtRunTime<(P, P, P, P, P, P, P)>>($($args),*),
        }
    }};
}

/// A frame and the Jacobian's columns (SI, `[v; ω]`) in it.
type FrameColumns = (FrameName, Vec<[f64; 6]>);

/// The order that puts revolute columns first, and the counts.
fn order(kinds: &[JointKind]) -> (Vec<usize>, usize, usize) {
    let mut order: Vec<usize> = (0..kinds.len()).collect();
    order.sort_by_key(|&k| kinds.get(k) == Some(&JointKind::Prismatic));
    let revolute = kinds.iter().filter(|k| **k == JointKind::Revolute).count();
    (order, revolute, kinds.len() - revolute)
}

/// Checks an arm of `n` joints against what the dispatch handles (n ≤ 7) and the number of
/// per-joint values given with it.
fn check_counts(n: usize, found: usize) -> Result<(), RuntimeError> {
    if n > 7 {
        return Err(RuntimeError::TooManyJoints(n));
    }
    if found != n {
        return Err(RuntimeError::JointValues { expected: n, found });
    }
    Ok(())
}

/// The analysis of an arm from a Denavit–Hartenberg table at joint values `q` (SI: rad for
/// revolute joints, m for prismatic ones): every link frame and a general one.
pub fn analyse_table(table: &DhTable, q: &[f64]) -> Result<ArmAnalysis, RuntimeError> {
    let kinds: Vec<JointKind> = table.rows().iter().map(|r| r.kind).collect();
    let n = kinds.len();
    check_counts(n, q.len())?;
    // The analysis runs in the length unit 2ˢ m nearest the arm's own largest length, so that
    // its decisions see the same numbers whatever unit the table came in (an arm of 1e-40 m
    // or of 1e60 m is analysed as the arm of about 1 m it is); the change is exact.
    let s = table_exponent(table, q);
    let length = |x: f64| Quantity::<crate::dimension::Length>::from_si(working(x, s));
    let equivalent: Vec<DhRow> = table
        .rows()
        .iter()
        .zip(q)
        .map(|(row, qk)| {
            let (d, a) = (length(row.d.si()), length(row.a.si()));
            match row.kind {
                JointKind::Revolute => DhRow { d, a, ..*row },
                JointKind::Prismatic => DhRow::revolute(d + length(*qk), a, row.theta, row.alpha),
            }
        })
        .collect();
    let angles: Vec<f64> = kinds
        .iter()
        .zip(q)
        .map(|(k, qk)| if *k == JointKind::Revolute { *qk } else { 0.0 })
        .collect();
    let equivalent =
        DhTable::new(table.convention(), equivalent).map_err(|_| RuntimeError::NotFinite)?;
    let frames = sorted!(n, 0, revolute_frames(&equivalent, &angles))?;
    let frames = frames
        .into_iter()
        .map(|(frame, columns)| {
            // A prismatic joint moves along the revolute column's axis: [z; 0].
            let columns = columns
                .iter()
                .zip(&kinds)
                .map(|(c, kind)| match kind {
                    JointKind::Prismatic => [c[3], c[4], c[5], 0.0, 0.0, 0.0],
                    JointKind::Revolute => *c,
                })
                .collect();
            (frame, columns)
        })
        .collect();
    analyse_frames(&kinds, frames, s)
}

/// The analysis of an arm from the columns of its base-frame Jacobian (SI, `[v; ω]`,
/// referenced to the base origin — `UrdfArm::jacobian_columns`): the base frame and a general
/// frame, the decouple set and the decompositions.
///
/// As [`analyse_table`], it runs in the length unit 2ˢ m nearest the arm's size, here the
/// largest distance of a revolute axis from the base origin, `|v|/|ω|`.
pub fn analyse_base_columns(
    kinds: &[JointKind],
    columns: &[[f64; 6]],
) -> Result<ArmAnalysis, RuntimeError> {
    check_counts(kinds.len(), columns.len())?;
    if let Some(joint) = kinds
        .iter()
        .zip(columns)
        .position(|(kind, c)| *kind == JointKind::Prismatic && c[3..].iter().any(|x| *x != 0.0))
    {
        return Err(RuntimeError::TurningPrismaticColumn { joint });
    }
    let norm = |x: &[f64]| x.iter().map(|x| x * x).sum::<f64>().sqrt();
    let arm = kinds
        .iter()
        .zip(columns)
        .filter(|(kind, _)| **kind == JointKind::Revolute)
        .map(|(_, c)| norm(&c[..3]) / norm(&c[3..]))
        .fold(0.0, f64::max);
    let s = exponent_of(arm);
    let columns = kinds
        .iter()
        .zip(columns)
        .map(|(kind, c)| {
            // Entry of length power e reads x 2^{−s e}: the linear rows of a revolute column
            // are m/s per rad/s, the angular rows of a prismatic one rad/s per m/s.
            let e: [i32; 6] = match kind {
                JointKind::Revolute => [1, 1, 1, 0, 0, 0],
                JointKind::Prismatic => [0, 0, 0, -1, -1, -1],
            };
            let mut column = *c;
            for (x, e) in column.iter_mut().zip(e) {
                *x = crate::kernels::times_power_of_two(*x, -s * e);
            }
            column
        })
        .collect();
    analyse_frames(kinds, vec![(FrameName::LinkFrame(0), columns)], s)
}

/// `x` metres in the unit `2ˢ` m, exactly.
fn working(x: f64, s: i32) -> f64 {
    crate::kernels::times_power_of_two(x, -s)
}

/// The exponent of the power of two nearest `length` (0 for 0 or a length that is not
/// finite).
fn exponent_of(length: f64) -> i32 {
    if length > 0.0 && length.is_finite() {
        length.log2().round() as i32
    } else {
        0
    }
}

/// The working unit of a table: the power of two nearest its largest length (`d`, `a`, or a
/// prismatic joint's `d + q`).
fn table_exponent(table: &DhTable, q: &[f64]) -> i32 {
    let largest = table
        .rows()
        .iter()
        .zip(q)
        .flat_map(|(row, qk)| {
            let travel = match row.kind {
                JointKind::Prismatic => row.d.si() + qk,
                JointKind::Revolute => 0.0,
            };
            [row.d.si(), row.a.si(), travel]
        })
        .fold(0.0, |m: f64, x| m.max(x.abs()));
    exponent_of(largest)
}

/// The link-frame columns of an all-revolute chain (the revolute equivalent), and the
/// general frame's.
fn revolute_frames<R: Robot>(
    table: &DhTable,
    angles: &[f64],
) -> Result<Vec<FrameColumns>, RuntimeError> {
    let chain = table.chain::<R>()?;
    let q = JointPositions::<R>::from_si(VectorStorage::from_slice(angles));
    (0..=chain.joints())
        .map(|i| {
            let j = chain.jacobian_in_link::<Expressing>(i, &q)?;
            Ok((FrameName::LinkFrame(i), columns_of(&j)))
        })
        .collect()
}

/// The analysis of columns given per frame (the first is the base frame's), in the order of
/// `kinds`.
/// `frames` are in the length unit `2ˢ` m; the results come back in metres.
fn analyse_frames(
    kinds: &[JointKind],
    frames: Vec<FrameColumns>,
    s: i32,
) -> Result<ArmAnalysis, RuntimeError> {
    if frames
        .iter()
        .any(|(_, columns)| columns.iter().flatten().any(|x| !x.is_finite()))
    {
        return Err(RuntimeError::NotFinite);
    }
    let (order, revolute, prismatic) = order(kinds);
    let sorted: Vec<FrameColumns> = frames
        .into_iter()
        .map(|(frame, columns)| {
            let sorted = order
                .iter()
                .filter_map(|&k| columns.get(k).copied())
                .collect();
            (frame, sorted)
        })
        .collect();
    let mut analysis = sorted!(revolute, prismatic, analyse_sorted(&sorted))?;
    analysis.kinds = kinds.to_vec();
    in_metres(analysis, s)
}

/// An analysis done in the length unit `2ˢ` m, in metres: the decouple set's points times
/// `2ˢ`, a determinant's term of length power `p` times `2^{s p}`, exactly — or
/// [`LinalgError::Overflow`] if such a term leaves the range of `f64` in metres.
fn in_metres(mut analysis: ArmAnalysis, s: i32) -> Result<ArmAnalysis, RuntimeError> {
    analysis.decouple_set = analysis
        .decouple_set
        .map_points(|p| p.map(|x| crate::kernels::times_power_of_two(x, s)));
    for frame in &mut analysis.frames {
        frame.det_units = frame.det_units.in_metres_from(s)?;
    }
    analysis.det_at_decouple_point = analysis
        .det_at_decouple_point
        .map(|d| d.in_metres_from(s))
        .transpose()?;
    Ok(analysis)
}

/// The analysis with the joint list `S` (revolute joints first).
fn analyse_sorted<S: Robot>(frames: &[FrameColumns]) -> Result<ArmAnalysis, RuntimeError> {
    let redundant = crate::robot::joint_count::<S>() > 6;
    let det = |j: &Jacobian<S, Expressing>| {
        if redundant {
            LengthPowers::of_det_jjt(j)
        } else {
            LengthPowers::of_det_jtj(j)
        }
    };
    let mut out: Vec<FrameAnalysis> = frames
        .iter()
        .map(|(frame, columns)| {
            let j = typed::<S, Expressing>(columns);
            Ok(FrameAnalysis {
                frame: *frame,
                det_units: det(&j)?,
                pseudo_inverse_consistent: pseudo_inverse_witness(&j).is_ok(),
            })
        })
        .collect::<Result<_, LinalgError>>()?;
    // One frame type for every matrix below, although they are in three frames (the base, the
    // general frame, the one at the decouple point): the analysis is instantiated once per
    // joint list (35 lists), and each further frame type would instantiate it again, so here
    // the values, not the types, tell the frames apart. Nothing leaves this function typed.
    let base = frames.first().map(|(_, c)| c.as_slice()).unwrap_or(&[]);
    let j0 = typed::<S, Expressing>(base);
    let jg = typed::<S, Expressing>(&columns_of(&j0.expressed_in(&general())));
    out.push(FrameAnalysis {
        frame: FrameName::General,
        det_units: det(&jg)?,
        pseudo_inverse_consistent: pseudo_inverse_witness(&jg).is_ok(),
    });
    let set = decouple_set(&j0)?;
    let d = decompose(&j0)?;
    let decompositions = Decompositions {
        inaccessible_twists: d.inaccessible_twists().is_some(),
        driving_wrenches: d.driving_wrenches().is_some(),
        radical_dimension: d.radical().len(),
    };
    let point = set.point();
    let det_at_decouple_point = point
        .map(|p| {
            let g = TwistTransform::<Expressing, Expressing>::new(
                nalgebra::Rotation3::identity(),
                -nalgebra::Vector3::from(p),
            );
            det(&j0.expressed_in(&g))
        })
        .transpose()?;
    Ok(ArmAnalysis {
        kinds: Vec::new(),
        frames: out,
        decouple_set: set,
        decompositions,
        det_at_decouple_point,
    })
}

/// `J#` of an arm known at run time, from its base-frame columns (SI, `[v; ω]`), with
/// diagonal metrics given in SI: `m_v` on twists (kg on the linear rows, kg·m² on the angular
/// ones, a kinetic-energy metric's units) and `m_q` on joint rates (kg·m² for revolute joints,
/// kg for prismatic ones). Row `k` of the result is joint `k`'s; the units of each entry come
/// with it, as `J#` maps twists to joint rates (eq. 1.79–1.81).
pub fn weighted_inverse(
    kinds: &[JointKind],
    columns: &[[f64; 6]],
    m_v: [f64; 6],
    m_q: &[f64],
) -> Result<RuntimeInverse, RuntimeError> {
    let n = kinds.len();
    // The columns and the joint metric's diagonal, each one per joint.
    check_counts(n, columns.len())?;
    check_counts(n, m_q.len())?;
    if columns.iter().flatten().any(|x| !x.is_finite()) {
        return Err(RuntimeError::NotFinite);
    }
    let (order, revolute, prismatic) = order(kinds);
    let sorted: Vec<[f64; 6]> = order
        .iter()
        .filter_map(|&k| columns.get(k).copied())
        .collect();
    let weights: Vec<f64> = order.iter().filter_map(|&k| m_q.get(k).copied()).collect();
    let rows = sorted!(revolute, prismatic, sharp_sorted(&sorted, m_v, &weights))?;
    // Back to the arm's order: row `order[i]` of J# is row `i` of (J P)#.
    let mut si = vec![[0.0; 6]; n];
    for (i, &k) in order.iter().enumerate() {
        if let (Some(slot), Some(row)) = (si.get_mut(k), rows.get(i)) {
            *slot = *row;
        }
    }
    let units = kinds
        .iter()
        .map(|kind| {
            // (rad/s or m/s) per (m/s, m/s, m/s, rad/s, rad/s, rad/s).
            let per_metre_second: [i8; 7] = [-1, 0, 0, 0, 0, 0, 0];
            let per_radian_second: [i8; 7] = [0; 7];
            let (linear, angular) = match kind {
                JointKind::Revolute => (per_metre_second, per_radian_second),
                JointKind::Prismatic => ([0; 7], [1, 0, 0, 0, 0, 0, 0]),
            };
            core::array::from_fn(|r| {
                crate::units::symbol(if r < 3 { linear } else { angular }).to_string()
            })
        })
        .collect();
    Ok(RuntimeInverse { si, units })
}

/// `J#` of an arm known at run time: entry `(k, r)` maps twist component `r` to joint `k`'s
/// rate.
#[derive(Clone, Debug, PartialEq)]
pub struct RuntimeInverse {
    /// The entries in SI, one row per joint.
    pub si: Vec<[f64; 6]>,
    /// The units of each entry (`1/m` for a revolute joint against a velocity, `""` against
    /// an angular velocity; `""` and `m` for a prismatic joint).
    pub units: Vec<[String; 6]>,
}

fn sharp_sorted<S: Robot>(
    columns: &[[f64; 6]],
    m_v: [f64; 6],
    m_q: &[f64],
) -> Result<Vec<[f64; 6]>, RuntimeError> {
    let j = typed::<S, Expressing>(columns);
    let mv = Metric::<Mass, TwistShape<Expressing>>::from_diagonal_si(m_v)?;
    let mq = Metric::<MomentOfInertia, Joints<S>>::from_diagonal_si_fn(|k| {
        m_q.get(k).copied().unwrap_or(f64::NAN)
    })?;
    let x = j.weighted_inverse(&mv, &mq)?;
    Ok((0..columns.len())
        .map(|k| core::array::from_fn(|r| x.get_si(k, r).unwrap_or(f64::NAN)))
        .collect())
}
