//! # kinestat
//!
//! Physically consistent robot kinematics and statics: the units of every component of a
//! twist, a wrench or a vector of joint rates live in the type, so that Euclidean norms of
//! mixed-unit vectors, SVDs and eigen-decompositions of mixed-unit matrices, inconsistent
//! pseudo-inverses and `twist + wrench` fail to compile — and the consistent replacements
//! (pairings, metric norms, the weighted generalized inverse) cost nothing at run time.
//!
//! The theory is E. M. Schwartz, *Algebraic properties of noncommensurate systems and their
//! applications in robotics* (1995); equation numbers in these docs are that text's.
//!
//! ## A guided tour
//!
//! **Units.** A [`Quantity`] is an SI value with its dimension in the type. Units are
//! quantities too ([`units`]):
//!
//! ```
//! use kinestat::units::{deg, mm, s, rad};
//! let omega = 90.0 * deg / s;
//! assert!((omega.value_in(rad / s) - core::f64::consts::FRAC_PI_2).abs() < 1e-15);
//! let v = 250.0 * mm / s;
//! assert_eq!(v.to_string(), "0.25 m/s");
//! ```
//!
//! **Units spaces.** A vector lives in a units space: a scale dimension and a [`Shape`] in
//! normal form (first entry dimensionless). The shape chooses the vector's kind — a
//! [`screw::Twist`], a [`robot::JointVector`], [`Coordinates`] for a shape written as a list
//! — and generic code names any of them [`Vector<S, U>`]. The space of a vector built from
//! quantities is inferred:
//!
//! ```
//! use kinestat::Coordinates;
//! use kinestat::units::{m, rad, s};
//! let rates = Coordinates::from_components((1.0 * rad / s, 0.5 * m / s)); // joint rates of an R-P arm
//! assert_eq!(rates.to_string(), "[1 rad/s, 0.5 m/s]");
//! ```
//!
//! **Matrices.** A [`Matrix<K, R, C>`] has entries of units `K · Rᵢ / Cⱼ` (eq. 2.6–2.8). It
//! acts on vectors of shape `C`, composes when inner units agree, and its transpose maps the
//! dual spaces (so `Jᵀ` takes wrenches to joint forces).
//!
//! **Metrics and `A#`.** A [`Metric`] is checked positive definite and dimensionally
//! symmetric; with one on each space, [`Matrix::weighted_inverse`] gives the weighted
//! generalized inverse (eq. 1.79–1.81), which is invariant under changes of units and frames.
//!
//! **Screws and arms.** A [`screw::Twist<F>`] and a [`screw::Wrench<F>`] are vectors of dual
//! shapes tagged with a frame `F` ([`frame`](mod@frame)); they only meet in the pairing, which is power.
//! Every frame belongs to a robot or to the world: a robot is a type declared in one line
//! ([`robot!`], [module `robot`](mod@robot)) with its joint list, its link frames are [`robot::Link<R, I>`] and
//! its joint space [`robot::Joints<R>`], so two arms with equal joints never mix their twists,
//! Jacobians or joint rates; they meet through a typed transform to a shared frame. A
//! [`chain::SerialChain<R>`] from a Denavit–Hartenberg table gives the Jacobian `ⁱJ` in any
//! link frame, typed [`chain::Jacobian<R, F>`]; [`catalogue`] holds the seed's manipulators,
//! each a robot of its own.
//!
//! ```
//! use kinestat::catalogue::{self, Rrrp2};
//! use kinestat::dimension::{Mass, MomentOfInertia};
//! use kinestat::robot::{JointPositions, Joints, Link};
//! use kinestat::screw::{Twist, TwistShape};
//! use kinestat::units::{m, rad, s};
//! use kinestat::Metric;
//! let arm = catalogue::rrrp2(0.3 * m, 1.0 * m).unwrap();
//! let q = JointPositions::<Rrrp2>::from_si_array([0.1, 0.2, 0.3, 4.0]);
//! let j2 = arm.jacobian::<2>(&q).unwrap();
//! let mv = Metric::<Mass, TwistShape<Link<Rrrp2, 2>>>::from_diagonal_si([1.0, 1.0, 1.0, 0.1, 0.1, 0.1]).unwrap();
//! let mq = Metric::<MomentOfInertia, Joints<Rrrp2>>::from_diagonal_si([1.0; 4]).unwrap();
//! // The twist of eq. 4.41 in frame 2; J# gives the joint rates that produce it.
//! let v = Twist::<Link<Rrrp2, 2>>::new(
//!     [2.4 * m / s, 0.2 * m / s, -7.0 * m / s],
//!     [0.6 * rad / s, -6.0 * rad / s, 1.0 * rad / s],
//! );
//! let rates = j2.weighted_inverse(&mv, &mq).unwrap() * v;
//! // J J# V: the M_v-orthogonal projection of V on the twists the arm can make (eq. 6.10).
//! let back = j2 * rates;
//! assert!(mv.norm_squared(&back).si() <= mv.norm_squared(&v).si() * (1.0 + 1e-12));
//! ```
//!
//! **Your own arm.** Declare the robot, then build its chain from a Denavit–Hartenberg table —
//! in code, or from a table file with units ([`table`]), or from URDF with the `urdf` feature
//! (module `urdf`) — and give it a tool:
//!
//! ```
//! use kinestat::chain::{Convention, DhRow, SerialChain};
//! use kinestat::joint::{Prismatic, Revolute};
//! use kinestat::robot::JointPositions;
//! use kinestat::table::DhTable;
//! use kinestat::units::{deg, m, mm};
//! kinestat::robot!(pub Gantry: (Revolute, Revolute, Prismatic));
//! let rows = [
//!     DhRow::revolute(0.4 * m, 350.0 * mm, 0.0 * deg, 0.0 * deg),
//!     DhRow::revolute(0.0 * m, 250.0 * mm, 0.0 * deg, 180.0 * deg),
//!     DhRow::prismatic(0.0 * m, 0.0 * m, 0.0 * deg, 0.0 * deg),
//! ];
//! let arm = SerialChain::<Gantry>::new(Convention::Standard, rows).unwrap()
//!     .with_tool(kinestat::nalgebra::Isometry3::translation(0.0, 0.0, 0.12)).unwrap();
//! // The same arm from text, checked against the robot's joints:
//! let text = "kind, d [m], a [mm], theta [deg], alpha [deg]
//!     R, 0.4, 350, 0, 0
//!     R, 0,   250, 0, 180
//!     P, 0,   0,   0, 0";
//! let from_file = text.parse::<DhTable>().unwrap().chain::<Gantry>().unwrap();
//! let q = JointPositions::<Gantry>::from_si_array([0.3, -0.5, 0.1]);
//! assert!((arm.link_pose(3, &q).unwrap().translation.vector
//!     - from_file.link_pose(3, &q).unwrap().translation.vector).norm() < 1e-12);
//! let _j_tool = arm.jacobian_tool_aligned(&q).unwrap(); // at the tool point, base axes
//! ```
//!
//! **Decouple points.** What depends on values is decided at run time and handed back
//! typed. The RRRP-2's Jacobian in frame 0 is a decouple frame (eq. 4.39), so its
//! pseudo-inverse is consistent there and [`analysis::pseudo_inverse_witness`] returns it;
//! in frame 2 it is not (eq. 4.40), and the error names the entries that break it.
//! [`analysis::decouple_set`] finds every such point at once:
//!
//! ```
//! use kinestat::analysis::{decouple_set, pseudo_inverse_witness};
//! use kinestat::catalogue::{self, Rrrp2};
//! use kinestat::robot::JointPositions;
//! use kinestat::units::m;
//! let arm = catalogue::rrrp2(0.7 * m, 0.45 * m).unwrap();
//! let q = JointPositions::<Rrrp2>::from_si_array([0.37, -0.81, 1.23, 0.52]);
//! assert!(pseudo_inverse_witness(&arm.jacobian::<0>(&q).unwrap()).is_ok());
//! assert!(pseudo_inverse_witness(&arm.jacobian::<2>(&q).unwrap()).is_err());
//! let set = decouple_set(&arm.jacobian::<0>(&q).unwrap()).unwrap();
//! assert_eq!(set.class(), "plane");
//! assert!(set.contains([0.0; 3], 1e-9)); // frame 0's origin
//! ```
//!
//! [`decomposition::decompose`] splits the twist and wrench spaces as ch. 6 does: twists of
//! freedom and of nonfreedom (a membership test: the latter are no subspace), inaccessible
//! twists and driving wrenches where they exist, the radical and the defect. Both analyses
//! decide in the length unit that balances the Jacobian's numbers, so an arm in µm and one
//! in km get the same answers (`tests/accuracy.rs`).
//!
//! **At the edges.** Quantities parse from text (`"12.5 mm/s".parse()`, [`parse`]) and print
//! in chosen units ([`Quantity::format_in`]); Denavit–Hartenberg tables read from text files
//! and are checked against a joint list ([`table`]); with the `serde` feature, quantities, vectors,
//! matrices, metrics and DH tables are written with their units and checked on reading; with
//! the `uom` feature they convert to and from `uom` quantities of the same dimension; with
//! the `urdf` feature, serial chains load from URDF; with the `runtime` feature, arms whose
//! joints are known only at run time are analysed (`runtime`).
//!
//! **Without `std`.** The crate is `#![no_std]`. With `default-features = false` it keeps
//! quantities, vectors, matrices, metrics, twists and wrenches, frames, DH chains (forward
//! kinematics, Jacobians), `J#` and the other inverses, filters and the dynamics, none of
//! which allocate; the feature `alloc` adds what returns lists or text (eigenvalues, SVDs,
//! subspaces, the analysis, parsing, DH table files, serde), and `std` (the default) the
//! features that read files or use threads. Items that need a feature say so in these docs.
//!
//! ## What is rejected at compile time
//!
//! Each line is a compile-fail test in `ui-tests/` whose first error line is quoted.
//!
//! | you write | the compiler says | write instead |
//! |---|---|---|
//! | `1.0 * m + 1.0 * s` | cannot combine quantities of different dimensions | |
//! | `(2.0 * m).sqrt()` | `sqrt` needs a quantity whose dimension has only even exponents… | |
//! | `rp_rates + pr_rates`, `scara_rates + rrrp2_rates` | cannot add or subtract vectors of different units spaces (a `Twist` and a `Wrench`, or one quantity in two frames, or in the joint spaces of two robots) | change frames first: `g * v` |
//! | `rates.norm()`, `a.dot(&b)`, `j.svd()`, `j.transpose_mul_self()`, `j.pseudo_inverse_right()` on mixed units | this `Vector` or `Matrix` has components in different units (as a `Twist`, a `Wrench` or mixed `JointRates` do), so this Euclidean operation is not physically consistent | `metric.norm_squared(&x)`, `x.pair(&w)`, `j.weighted_svd(..)`, `j.weighted_inverse(..)` |
//! | `twist.pair(&twist)` | these vectors cannot be paired: the second is not in the dual space of the first | pair a twist with a wrench |
//! | `j * wrong_rates`, `scara_j * rrrp2_rates` | this `Matrix` cannot act on this `Vector`: the vector's units, frame or robot are not those of the matrix's columns | |
//! | `a.dot(&b)` in two frames | cannot take the dot product of vectors in different spaces… | `g * b` first |
//! | `impl Joint for MyJoint` | `MyJoint` is not one of kinestat's joints or joint lists: `Joint` and `JointList` are sealed | `robot!(Name: (Revolute, Prismatic))` |
//! | `a.symmetric_eigen()` on mixed squarable units | `symmetric_eigen` needs a matrix whose rows and columns are all in one unit… | `a.eigenvalues()` |
//! | `j * j` | cannot multiply these matrices: the rows of the right factor are not in the units (or frame) of the columns of the left | compose transforms whose frames chain |
//! | `j.trace()`, `j.eigenvalues()` | this `Matrix` is not squarable… | eigenvalues of squarable matrices only |
//! | `a.cholesky()`, `Metric::new(a)` with `R ≠ C*` | this `Matrix` is not dimensionally symmetric… | |
//! | `twist_metric.norm_squared(&rates)`, a frame-0 metric with a frame-2 Jacobian | this `Metric` is defined on another units space (or frame, or robot) than the one it is used on | `twist_metric.congruence(&g)` first |
//! | `j.mul_self_transpose().symmetric_eigen()` (the manipulability ellipsoid) | this `Matrix` is not squarable… | `j.weighted_svd(&m_v, &m_q)` |
//! | `twist + wrench`, `twist_in_0 + twist_in_2`, the twists of two arms | cannot add or subtract vectors of different units spaces… | `g * twist_in_2` first |
//!
//! ## Where a guarantee stops
//!
//! The types decide what is consistent *for all values*. Value-dependent facts — a matrix
//! being singular, a pseudo-inverse happening to be consistent at a decouple point — are
//! decided at run time and return [`LinalgError`]s or typed results.
//!
//! A robot's identity is its type name: [`robot!`] declares it, and serialized data records
//! it by name (`"Scara"`), so two robot types of one name in different modules are told
//! apart by the compiler but not by a file. A [`robot::Robot`] can also be implemented by hand;
//! it only names a joint list, so it cannot claim other units.
//!
//! ## Escape hatches
//!
//! Values are stored in SI. These, and nothing else, move numbers in or out of the typed
//! world; each says so in its name, and after it nothing is checked:
//!
//! | out of the types | into the types | what is dropped |
//! |---|---|---|
//! | [`Quantity::si`], [`Quantity::value_in`] | [`Quantity::from_si`] | the dimension |
//! | [`Coordinates::as_si`], [`Coordinates::into_si`], [`Coordinates::to_si_array`] | [`Coordinates::from_si`], [`Coordinates::from_si_array`], [`Coordinates::from_si_fn`] | units, frame, robot |
//! | [`Coordinates::numbers_in`] | [`Coordinates::from_numbers_in`] | the same, in a chosen system of units |
//! | [`Matrix::as_si`], [`Matrix::into_si`], [`Matrix::get_si`] | [`Matrix::from_si`], [`Matrix::from_si_rows`] | units, frames, robot |
//! | [`Matrix::numbers_in`] | [`Matrix::from_numbers_in`], [`Metric::from_numbers_in`] | the same, in a chosen system of units |
//! | [`Metric::matrix`] then `as_si` | [`Metric::from_si`], [`Metric::from_diagonal_si`] (checked positive definite) | units, frame |
//! | [`Coordinates::untagged`] | [`Coordinates::tagged`] | the frame or robot only (units are kept and checked) |
//!
//! Converting a quantity to another unit ([`Quantity::value_in`] with a unit, `format_in`) is
//! not an escape: the unit's dimension is checked.
#![no_std]
// docs.rs (and `.ci/run` on nightly) build with `--cfg docsrs`: items of optional features are
// marked with the feature they need.
#![cfg_attr(docsrs, feature(doc_cfg))]
#![forbid(unsafe_code)]
// No panics from the library: each exception is allowed where it occurs, with the reason.
#![cfg_attr(
    not(test),
    deny(
        clippy::unwrap_used,
        clippy::expect_used,
        clippy::panic,
        clippy::indexing_slicing,
        clippy::unreachable,
        clippy::todo,
        clippy::unimplemented
    )
)]
#![warn(missing_docs)]
// `!(x > 0.0)` is deliberate throughout: unlike `x <= 0.0` it also rejects NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

#[cfg(feature = "alloc")]
extern crate alloc;
#[cfg(any(feature = "std", test))]
extern crate std;

#[cfg(feature = "alloc")]
#[cfg_attr(docsrs, doc(cfg(feature = "alloc")))]
pub mod analysis;
#[cfg(feature = "rayon")]
#[cfg_attr(docsrs, doc(cfg(feature = "rayon")))]
pub mod batch;
pub mod catalogue;
pub mod chain;
#[cfg(feature = "alloc")]
#[cfg_attr(docsrs, doc(cfg(feature = "alloc")))]
pub mod decomposition;
pub mod dimension;
pub mod dynamics;
pub mod error;
pub mod filter;
pub mod frame;
pub mod gates;
pub mod ik;
pub mod inertia;
#[cfg(feature = "uom")]
#[cfg_attr(docsrs, doc(cfg(feature = "uom")))]
pub mod interop_uom;
pub mod inverse;
pub mod joint;
mod joint_frames;
mod kernels;
pub mod limits;
pub mod matrix;
pub mod metric;
#[cfg(feature = "alloc")]
#[cfg_attr(docsrs, doc(cfg(feature = "alloc")))]
pub mod parse;
pub mod robot;
#[cfg(feature = "runtime")]
#[cfg_attr(docsrs, doc(cfg(feature = "runtime")))]
pub mod runtime;
pub mod screw;
#[cfg(feature = "serde")]
#[cfg_attr(docsrs, doc(cfg(feature = "serde")))]
pub mod serialize;
pub mod space;
pub mod subspace;
#[cfg(feature = "alloc")]
#[cfg_attr(docsrs, doc(cfg(feature = "alloc")))]
pub mod table;
mod trig;
pub mod typelevel;
pub mod units;
#[cfg(feature = "urdf")]
#[cfg_attr(docsrs, doc(cfg(feature = "urdf")))]
pub mod urdf;
pub mod vector;

/// nalgebra, whose types the public API takes and returns (`Isometry3`, `Rotation3`, `SMatrix`):
/// the version kinestat is built with.
pub use nalgebra;

pub use dimension::{Dimension, Inv, Prod, Quantity, Quot, Sqrt};
pub use error::LinalgError;
pub use matrix::Matrix;
pub use metric::Metric;
pub use space::{Dual, Shape, Uniform, UniformShape};
pub use vector::{Coordinates, TypedVector, Vector};

#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
