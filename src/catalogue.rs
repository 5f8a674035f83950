//! The manipulators of the seed's appendix A and three real arms, as typed serial chains.
//!
//! Link parameters are arguments (`Quantity<Length>`, so they may be given in any unit); the
//! seed's worked examples fix some of them, and the real arms carry their published values.
//! All seed tables use the standard Denavit–Hartenberg convention (`docs/design.md`, on reading the seed). Joint
//! variables that a table writes as `θᵢ` or `dᵢ` are zero offsets here.
//!
//! Each arm is a robot type of its own ([`Scara`], [`Rrrp2`], [`Panda`], …), so the SCARA's
//! `Link<Scara, 2>` is not the RRRP-2's `Link<Rrrp2, 2>` although both have the joints
//! `Rrrp`. Two arms of one model get their own types with
//! [`SerialChain::as_robot`](crate::chain::SerialChain::as_robot).

use core::f64::consts::FRAC_PI_2;

use crate::chain::{ChainError, Convention, DhRow, SerialChain};
use crate::dimension::{Angle, Length, Mass, MomentOfInertia, Quantity};
use crate::inertia::{Bodies, RigidBody};
use crate::joint::{Prismatic, Prp, Revolute, Rr, Rrr, Rrrp, R5, R6, R7};
use crate::limits::JointLimits;
use crate::robot::{JointForces, JointPositions, JointRates};

const ZERO: Quantity<Length> = Quantity::from_si(0.0);
const fn angle(rad: f64) -> Quantity<Angle> {
    Quantity::from_si(rad)
}
const NO_TURN: Quantity<Angle> = angle(0.0);

fn r(d: Quantity<Length>, a: Quantity<Length>, alpha: f64) -> DhRow {
    DhRow::revolute(d, a, NO_TURN, angle(alpha))
}
fn p(theta: f64, a: Quantity<Length>, alpha: f64) -> DhRow {
    DhRow::prismatic(ZERO, a, angle(theta), angle(alpha))
}

// Each arm is a robot of its own: its frames and joint space are not another arm's.
crate::robot!(
    /// The PR virtual manipulator (Table A.1).
    pub PrVirtual: (Prismatic, Revolute)
);
crate::robot!(
    /// The RR manipulator of Table A.2.
    pub RrArm: Rr
);
crate::robot!(
    /// The general RRR manipulator (Table A.3).
    pub GeneralRrr: Rrr
);
crate::robot!(
    /// The planar RRR manipulator (Table A.4).
    pub PlanarRrr: Rrr
);
crate::robot!(
    /// The spherical RRR manipulator (Table A.5).
    pub SphericalRrr: Rrr
);
crate::robot!(
    /// The non-planar RRR manipulator (Table A.6).
    pub NonplanarRrr: Rrr
);
crate::robot!(
    /// The PPP orthogonal manipulator (Table A.7).
    pub Ppp: (Prismatic, Prismatic, Prismatic)
);
crate::robot!(
    /// The PRP Small Assembly Robot (Table A.8).
    pub Sar: Prp
);
crate::robot!(
    /// The RPR manipulator (Table A.9).
    pub Rpr: (Revolute, Prismatic, Revolute)
);
crate::robot!(
    /// The RRRP-1 SCARA (Table A.10).
    pub Scara: Rrrp
);
crate::robot!(
    /// The RRRP-2 manipulator (Table A.11).
    pub Rrrp2: Rrrp
);
crate::robot!(
    /// The RRRP-3 manipulator (Table A.12).
    pub Rrrp3: Rrrp
);
crate::robot!(
    /// The 5R GE P50 (Tables 3.1, A.13).
    pub GeP50: R5
);
crate::robot!(
    /// The 7R redundant anthropomorphic arm (Table A.14).
    pub Anthropomorphic7r: R7
);
crate::robot!(
    /// The 7R CESAR research manipulator (Table A.15).
    pub Cesar: R7
);
crate::robot!(
    /// The 7R K-1207 robot research arm (Table A.16).
    pub K1207: R7
);
crate::robot!(
    /// The 7R PUMA-260+1 spherical-wrist manipulator (Table A.17).
    pub Puma260Plus1: R7
);
crate::robot!(
    /// The 3P-4R redundant spherical-wrist robot (Table A.18).
    pub Wrist3p4r: P3R4
);
crate::robot!(
    /// The 2R-P-4R GP66+1 manipulator (Table A.19).
    pub Gp66Plus1: R2PR4
);
crate::robot!(
    /// The PUMA 560.
    pub Puma560: R6
);
crate::robot!(
    /// The UR5.
    pub Ur5: R6
);
crate::robot!(
    /// The Franka Emika Panda.
    pub Panda: R7
);

/// Table A.1, the PR virtual manipulator: a prismatic joint and a revolute joint with
/// link offset `d₂`.
pub fn pr_virtual(d2: Quantity<Length>) -> Result<SerialChain<PrVirtual>, ChainError> {
    SerialChain::new(Convention::Standard, [p(0.0, ZERO, 0.0), r(d2, ZERO, 0.0)])
}

/// Table A.2, an RR manipulator with link twist `α₁` between its intersecting axes.
pub fn rr(alpha1: Quantity<Angle>) -> Result<SerialChain<RrArm>, ChainError> {
    SerialChain::new(
        Convention::Standard,
        [r(ZERO, ZERO, alpha1.si()), r(ZERO, ZERO, 0.0)],
    )
}

/// The parameters of the general RRR manipulator of Table A.3 (`dᵢ`, `aᵢ`, `αᵢ`).
#[derive(Clone, Copy, Debug)]
pub struct GeneralRrrParameters {
    /// `d₁, d₂, d₃`.
    pub d: [Quantity<Length>; 3],
    /// `a₁, a₂, a₃`.
    pub a: [Quantity<Length>; 3],
    /// `α₁, α₂, α₃`.
    pub alpha: [Quantity<Angle>; 3],
}

/// Table A.3, the general RRR manipulator.
pub fn general_rrr(k: GeneralRrrParameters) -> Result<SerialChain<GeneralRrr>, ChainError> {
    let GeneralRrrParameters {
        d: [d1, d2, d3],
        a: [a1, a2, a3],
        alpha: [alpha1, alpha2, alpha3],
    } = k;
    SerialChain::new(
        Convention::Standard,
        [
            DhRow::revolute(d1, a1, NO_TURN, alpha1),
            DhRow::revolute(d2, a2, NO_TURN, alpha2),
            DhRow::revolute(d3, a3, NO_TURN, alpha3),
        ],
    )
}

/// Table A.4, the planar RRR manipulator with link lengths `a₁`, `a₂`.
pub fn planar_rrr(
    a1: Quantity<Length>,
    a2: Quantity<Length>,
) -> Result<SerialChain<PlanarRrr>, ChainError> {
    SerialChain::new(
        Convention::Standard,
        [r(ZERO, a1, 0.0), r(ZERO, a2, 0.0), r(ZERO, ZERO, 0.0)],
    )
}

/// Table A.5, the spherical RRR manipulator (three intersecting axes).
pub fn spherical_rrr() -> Result<SerialChain<SphericalRrr>, ChainError> {
    SerialChain::new(
        Convention::Standard,
        [
            r(ZERO, ZERO, FRAC_PI_2),
            r(ZERO, ZERO, FRAC_PI_2),
            r(ZERO, ZERO, 0.0),
        ],
    )
}

/// Table A.6, the non-planar RRR manipulator.
pub fn nonplanar_rrr(
    a1: Quantity<Length>,
    a2: Quantity<Length>,
    d2: Quantity<Length>,
) -> Result<SerialChain<NonplanarRrr>, ChainError> {
    SerialChain::new(
        Convention::Standard,
        [
            r(ZERO, a1, FRAC_PI_2),
            r(d2, a2, FRAC_PI_2),
            r(ZERO, ZERO, 0.0),
        ],
    )
}

/// Table A.7, the PPP orthogonal manipulator.
pub fn ppp() -> Result<SerialChain<Ppp>, ChainError> {
    SerialChain::new(
        Convention::Standard,
        [
            p(0.0, ZERO, -FRAC_PI_2),
            p(FRAC_PI_2, ZERO, FRAC_PI_2),
            p(0.0, ZERO, 0.0),
        ],
    )
}

/// Table A.8, the PRP Small Assembly Robot (SAR).
pub fn sar() -> Result<SerialChain<Sar>, ChainError> {
    SerialChain::new(
        Convention::Standard,
        [
            p(0.0, ZERO, 0.0),
            r(ZERO, ZERO, FRAC_PI_2),
            p(0.0, ZERO, 0.0),
        ],
    )
}

/// Table A.9, the RPR manipulator.
pub fn rpr() -> Result<SerialChain<Rpr>, ChainError> {
    SerialChain::new(
        Convention::Standard,
        [
            r(ZERO, ZERO, FRAC_PI_2),
            p(FRAC_PI_2, ZERO, FRAC_PI_2),
            r(ZERO, ZERO, 0.0),
        ],
    )
}

/// Table A.10, the RRRP-1 SCARA manipulator with link lengths `a₁`, `a₂`.
pub fn scara(a1: Quantity<Length>, a2: Quantity<Length>) -> Result<SerialChain<Scara>, ChainError> {
    SerialChain::new(
        Convention::Standard,
        [
            r(ZERO, a1, 0.0),
            r(ZERO, a2, 0.0),
            r(ZERO, ZERO, 0.0),
            p(0.0, ZERO, 0.0),
        ],
    )
}

/// Table A.11, the RRRP-2 manipulator with link lengths `a₁`, `a₂` (the worked example of
/// eq. 4.42–4.43 uses `a₁ = 0.3 m`, `a₂ = 1 m`).
pub fn rrrp2(a1: Quantity<Length>, a2: Quantity<Length>) -> Result<SerialChain<Rrrp2>, ChainError> {
    SerialChain::new(
        Convention::Standard,
        [
            r(ZERO, a1, FRAC_PI_2),
            r(ZERO, a2, 0.0),
            r(ZERO, ZERO, FRAC_PI_2),
            p(0.0, ZERO, 0.0),
        ],
    )
}

/// Table A.12, the RRRP-3 manipulator with link lengths `a₂`, `a₃`.
pub fn rrrp3(a2: Quantity<Length>, a3: Quantity<Length>) -> Result<SerialChain<Rrrp3>, ChainError> {
    SerialChain::new(
        Convention::Standard,
        [
            r(ZERO, ZERO, FRAC_PI_2),
            r(ZERO, a2, FRAC_PI_2),
            r(ZERO, a3, FRAC_PI_2),
            p(0.0, ZERO, 0.0),
        ],
    )
}

/// Tables 3.1 and A.13, the 5R GE P50, with `a₂`, `a₃` as link lengths (`docs/design.md`: the
/// printed tables put them in the `d` column).
pub fn ge_p50(
    a2: Quantity<Length>,
    a3: Quantity<Length>,
) -> Result<SerialChain<GeP50>, ChainError> {
    SerialChain::new(
        Convention::Standard,
        [
            r(ZERO, ZERO, FRAC_PI_2),
            r(ZERO, a2, 0.0),
            r(ZERO, a3, 0.0),
            r(ZERO, ZERO, FRAC_PI_2),
            r(ZERO, ZERO, 0.0),
        ],
    )
}

/// Table A.14, the 7R redundant anthropomorphic arm (three intersecting shoulder axes, an
/// elbow, three intersecting wrist axes) with link lengths `a₃`, `a₅`.
pub fn anthropomorphic_7r(
    a3: Quantity<Length>,
    a5: Quantity<Length>,
) -> Result<SerialChain<Anthropomorphic7r>, ChainError> {
    SerialChain::new(
        Convention::Standard,
        [
            r(ZERO, ZERO, FRAC_PI_2),
            r(ZERO, ZERO, FRAC_PI_2),
            r(ZERO, a3, FRAC_PI_2),
            r(ZERO, ZERO, FRAC_PI_2),
            r(ZERO, a5, FRAC_PI_2),
            r(ZERO, ZERO, FRAC_PI_2),
            r(ZERO, ZERO, 0.0),
        ],
    )
}

/// The parameters of the CESAR arm of Table A.15.
#[derive(Clone, Copy, Debug)]
pub struct CesarParameters {
    /// `d₂`.
    pub d2: Quantity<Length>,
    /// `d₃` (the table's row 3 has `d = −d₃`).
    pub d3: Quantity<Length>,
    /// `a₃`.
    pub a3: Quantity<Length>,
    /// `a₄`.
    pub a4: Quantity<Length>,
    /// `d₇`.
    pub d7: Quantity<Length>,
}

/// Illustrative values (the seed gives none for CESAR): d₂ = 0.2 m, d₃ = 0.1 m,
/// a₃ = a₄ = 0.5 m, d₇ = 0.15 m — the values the report and the tests use.
impl Default for CesarParameters {
    fn default() -> Self {
        let m = Quantity::<Length>::from_si;
        CesarParameters {
            d2: m(0.2),
            d3: m(0.1),
            a3: m(0.5),
            a4: m(0.5),
            d7: m(0.15),
        }
    }
}

/// Table A.15, the 7R CESAR research manipulator.
pub fn cesar(k: CesarParameters) -> Result<SerialChain<Cesar>, ChainError> {
    SerialChain::new(
        Convention::Standard,
        [
            r(ZERO, ZERO, FRAC_PI_2),
            r(k.d2, ZERO, -FRAC_PI_2),
            r(-k.d3, k.a3, FRAC_PI_2),
            r(ZERO, k.a4, 0.0),
            r(ZERO, ZERO, -FRAC_PI_2),
            r(ZERO, ZERO, FRAC_PI_2),
            r(k.d7, ZERO, 0.0),
        ],
    )
}

/// Table A.16, the 7R K-1207 robot research arm with link lengths `a₁ … a₆` and offsets
/// `d₃`, `d₅` (alternating link twists; `docs/design.md`: the printed A.42 belongs to Table A.14).
pub fn k1207(
    a: [Quantity<Length>; 6],
    d3: Quantity<Length>,
    d5: Quantity<Length>,
) -> Result<SerialChain<K1207>, ChainError> {
    SerialChain::new(
        Convention::Standard,
        [
            r(ZERO, a[0], -FRAC_PI_2),
            r(ZERO, a[1], FRAC_PI_2),
            r(d3, a[2], -FRAC_PI_2),
            r(ZERO, a[3], FRAC_PI_2),
            r(d5, a[4], -FRAC_PI_2),
            r(ZERO, a[5], FRAC_PI_2),
            r(ZERO, ZERO, 0.0),
        ],
    )
}

/// Table A.17, the 7R PUMA-260+1 spherical-wrist manipulator with `a₂`, `d₃`, `d₄`.
pub fn puma260_plus_1(
    a2: Quantity<Length>,
    d3: Quantity<Length>,
    d4: Quantity<Length>,
) -> Result<SerialChain<Puma260Plus1>, ChainError> {
    SerialChain::new(
        Convention::Standard,
        [
            r(ZERO, ZERO, FRAC_PI_2),
            r(ZERO, a2, 0.0),
            r(d3, ZERO, FRAC_PI_2),
            r(d4, ZERO, FRAC_PI_2),
            r(ZERO, ZERO, FRAC_PI_2),
            r(ZERO, ZERO, FRAC_PI_2),
            r(ZERO, ZERO, 0.0),
        ],
    )
}

/// Three prismatic joints and four revolute ones (Table A.18).
pub type P3R4 = (
    Prismatic,
    Prismatic,
    Prismatic,
    Revolute,
    Revolute,
    Revolute,
    Revolute,
);

/// Table A.18, the 3P-4R redundant spherical-wrist robot.
pub fn p3r4_spherical_wrist() -> Result<SerialChain<Wrist3p4r>, ChainError> {
    SerialChain::new(
        Convention::Standard,
        [
            p(0.0, ZERO, FRAC_PI_2),
            p(FRAC_PI_2, ZERO, FRAC_PI_2),
            p(0.0, ZERO, 0.0),
            r(ZERO, ZERO, FRAC_PI_2),
            r(ZERO, ZERO, FRAC_PI_2),
            r(ZERO, ZERO, FRAC_PI_2),
            r(ZERO, ZERO, 0.0),
        ],
    )
}

/// Two revolute joints, a prismatic one and four revolute ones (Table A.19).
pub type R2PR4 = (
    Revolute,
    Revolute,
    Prismatic,
    Revolute,
    Revolute,
    Revolute,
    Revolute,
);

/// Table A.19, the 2R-P-4R GP66+1 manipulator with `a₂` and `d₅`.
pub fn gp66_plus_1(
    a2: Quantity<Length>,
    d5: Quantity<Length>,
) -> Result<SerialChain<Gp66Plus1>, ChainError> {
    SerialChain::new(
        Convention::Standard,
        [
            r(ZERO, ZERO, FRAC_PI_2),
            r(ZERO, a2, FRAC_PI_2),
            p(0.0, ZERO, 0.0),
            r(ZERO, ZERO, FRAC_PI_2),
            r(d5, ZERO, FRAC_PI_2),
            r(ZERO, ZERO, FRAC_PI_2),
            r(ZERO, ZERO, 0.0),
        ],
    )
}

/// The PUMA 560 in standard DH parameters (Corke & Armstrong-Hélouvry's values, as in the
/// Robotics Toolbox): `a₂ = 0.4318 m`, `a₃ = 0.0203 m`, `d₃ = 0.15005 m`, `d₄ = 0.4318 m`.
pub fn puma560() -> SerialChain<Puma560> {
    let m = |v: f64| Quantity::<Length>::from_si(v);
    let rows = [
        r(ZERO, ZERO, FRAC_PI_2),
        r(ZERO, m(0.4318), 0.0),
        r(m(0.15005), m(0.0203), -FRAC_PI_2),
        r(m(0.4318), ZERO, FRAC_PI_2),
        r(ZERO, ZERO, -FRAC_PI_2),
        r(ZERO, ZERO, 0.0),
    ];
    let deg = core::f64::consts::PI / 180.0;
    finite(SerialChain::new(Convention::Standard, rows)).with_limits(limits(
        [-160.0, -45.0, -225.0, -110.0, -100.0, -266.0].map(|v| v * deg),
        [160.0, 225.0, 45.0, 170.0, 100.0, 266.0].map(|v| v * deg),
        None,
    ))
}

/// The UR5 in standard DH parameters (the ROS-Industrial `ur_description` values):
/// `d₁ = 0.089159`, `a₂ = −0.425`, `a₃ = −0.39225`, `d₄ = 0.10915`, `d₅ = 0.09465`,
/// `d₆ = 0.0823` m.
pub fn ur5() -> SerialChain<Ur5> {
    let m = |v: f64| Quantity::<Length>::from_si(v);
    let rows = [
        r(m(0.089159), ZERO, FRAC_PI_2),
        r(ZERO, m(-0.425), 0.0),
        r(ZERO, m(-0.39225), 0.0),
        r(m(0.10915), ZERO, FRAC_PI_2),
        r(m(0.09465), ZERO, -FRAC_PI_2),
        r(m(0.0823), ZERO, 0.0),
    ];
    let tau = core::f64::consts::TAU;
    let pi = core::f64::consts::PI;
    finite(SerialChain::new(Convention::Standard, rows)).with_limits(limits(
        [-tau, -tau, -pi, -tau, -tau, -tau],
        [tau, tau, pi, tau, tau, tau],
        Some((
            [3.15, 3.15, 3.15, 3.2, 3.2, 3.2],
            [150.0, 150.0, 150.0, 28.0, 28.0, 28.0],
        )),
    ))
}

/// The Franka Emika Panda in modified DH parameters (the manufacturer's values): rows
/// `(a_{i−1}, d_i, α_{i−1})` = (0, 0.333, 0), (0, 0, −π/2), (0, 0.316, π/2),
/// (0.0825, 0, π/2), (−0.0825, 0.384, −π/2), (0, 0, π/2), (0.088, 0, π/2). The flange
/// (`d = 0.107 m` beyond frame 7) is not a joint and is not part of the chain.
pub fn panda() -> SerialChain<Panda> {
    let m = |v: f64| Quantity::<Length>::from_si(v);
    let rows = [
        r(m(0.333), ZERO, 0.0),
        r(ZERO, ZERO, -FRAC_PI_2),
        r(m(0.316), ZERO, FRAC_PI_2),
        r(ZERO, m(0.0825), FRAC_PI_2),
        r(m(0.384), m(-0.0825), -FRAC_PI_2),
        r(ZERO, ZERO, FRAC_PI_2),
        r(ZERO, m(0.088), FRAC_PI_2),
    ];
    finite(SerialChain::new(Convention::Modified, rows)).with_limits(limits(
        [
            -2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973,
        ],
        [2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973],
        Some((
            [2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61],
            [87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0],
        )),
    ))
}

/// The limits of a built-in arm, in SI: positions, then velocities and efforts if published.
fn limits<R: crate::robot::Robot, const N: usize>(
    lower: [f64; N],
    upper: [f64; N],
    rates: Option<([f64; N], [f64; N])>,
) -> JointLimits<R> {
    let at = |v: &[f64; N]| {
        let v = *v;
        move |i: usize| v.get(i).copied().unwrap_or(f64::NAN)
    };
    let positions = JointLimits::new(
        JointPositions::from_si_fn(at(&lower)),
        JointPositions::from_si_fn(at(&upper)),
    );
    let limits = match rates {
        None => positions,
        Some((velocity, effort)) => positions
            .and_then(|l| l.with_velocity(JointRates::from_si_fn(at(&velocity))))
            .and_then(|l| l.with_effort(JointForces::<R>::from_si_fn(at(&effort)))),
    };
    // The tables above are ordered and positive (every built-in arm is built in the tests).
    limits.unwrap_or_else(|_| JointLimits::unlimited())
}

/// The built-in real arms have finite constant tables, so construction cannot fail; this
/// keeps that fact in one place.
#[allow(clippy::unreachable)] // Tested: every built-in arm is constructed in tests/jacobians.rs.
fn finite<R: crate::robot::Robot>(chain: Result<SerialChain<R>, ChainError>) -> SerialChain<R> {
    match chain {
        Ok(c) => c,
        // Unreachable: the tables above are finite constants of the declared joint kinds.
        Err(e) => unreachable!("built-in table is invalid: {e}"),
    }
}

/// `(mass kg, centre of mass m, [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] kg·m² about it)`, in the frame
/// the parameters are published in.
type Inertial = (f64, [f64; 3], [f64; 6]);

fn body((mass, c, [ixx, iyy, izz, ixy, ixz, iyz]): Inertial) -> RigidBody {
    let i = |v: f64| Quantity::<MomentOfInertia>::from_si(v);
    RigidBody::from_inertia_tensor(
        Quantity::<Mass>::from_si(mass),
        c.map(Quantity::<Length>::from_si),
        [
            [i(ixx), i(ixy), i(ixz)],
            [i(ixy), i(iyy), i(iyz)],
            [i(ixz), i(iyz), i(izz)],
        ],
    )
}

/// The links of the [`puma560`] as Corke's Robotics Toolbox gives them (`mdl_puma560`,
/// after Armstrong, Khatib & Burdick 1986): masses 0, 17.4, 4.8, 0.82, 0.34, 0.09 kg, centres
/// of mass and inertia tensors in the standard DH link frames. Link 1 is massless with
/// `I_yy = 0.35 kg·m²`, its inertia about the first joint's axis. Motor inertias, gear ratios
/// and friction, which the toolbox adds in its own `rne`, are not rigid-body parameters and
/// are left out.
pub fn puma560_bodies() -> Bodies<Puma560> {
    Bodies::new(puma560_body_array())
}

fn puma560_body_array() -> [RigidBody; 6] {
    [
        (0.0, [0.0, 0.0, 0.0], [0.0, 0.35, 0.0, 0.0, 0.0, 0.0]),
        (
            17.4,
            [-0.3638, 0.006, 0.2275],
            [0.13, 0.524, 0.539, 0.0, 0.0, 0.0],
        ),
        (
            4.8,
            [-0.0203, -0.0141, 0.070],
            [0.066, 0.086, 0.0125, 0.0, 0.0, 0.0],
        ),
        (
            0.82,
            [0.0, 0.019, 0.0],
            [1.8e-3, 1.3e-3, 1.8e-3, 0.0, 0.0, 0.0],
        ),
        (
            0.34,
            [0.0, 0.0, 0.0],
            [0.3e-3, 0.4e-3, 0.3e-3, 0.0, 0.0, 0.0],
        ),
        (
            0.09,
            [0.0, 0.0, 0.032],
            [0.15e-3, 0.15e-3, 0.04e-3, 0.0, 0.0, 0.0],
        ),
    ]
    .map(body)
}

/// The links 1–7 of the [`panda`] without its hand, from the `<inertial>` elements of
/// `panda_description/urdf/panda.urdf` in example-robot-data 6.0 (Franka's kinematics with
/// identified inertial parameters). Franka's URDF link frames are the modified DH frames of
/// [`panda`], so the values are the URDF's, unchanged. A hand or a payload is one more body
/// on link 7.
pub fn panda_bodies() -> Bodies<Panda> {
    Bodies::new(panda_body_array())
}

fn panda_body_array() -> [RigidBody; 7] {
    [
        (
            4.970684,
            [0.003875, 0.002081, -0.04762],
            [0.70337, 0.70661, 0.009117, -0.000139, 0.006772, 0.019169],
        ),
        (
            0.646926,
            [-0.003141, -0.02872, 0.003495],
            [0.007962, 0.02811, 0.025995, -0.003925, 0.010254, 0.000704],
        ),
        (
            3.228604,
            [0.027518, 0.039252, -0.066502],
            [0.037242, 0.036155, 0.01083, -0.004761, -0.011396, -0.012805],
        ),
        (
            3.587895,
            [-0.05317, 0.104419, 0.027454],
            [0.025853, 0.019552, 0.028323, 0.007796, -0.001332, 0.008641],
        ),
        (
            1.225946,
            [-0.011953, 0.041065, -0.038437],
            [0.035549, 0.029474, 0.008627, -0.002117, -0.004037, 0.000229],
        ),
        (
            1.666555,
            [0.060149, -0.014117, -0.010517],
            [0.001964, 0.004354, 0.005433, 0.000109, -0.001158, 0.000341],
        ),
        (
            0.735522,
            [0.010517, -0.004252, 0.061597],
            [
                0.012516, 0.010027, 0.004815, -0.000428, -0.001196, -0.000741,
            ],
        ),
    ]
    .map(body)
}

/// The links of the [`ur5`] from the `<inertial>` elements of ROS-Industrial's
/// `ur_description/urdf/ur5_robot.urdf` (as example-robot-data 6.0 ships it): masses 3.7,
/// 8.393, 2.275, 1.219, 1.219, 0.1879 kg. That URDF's link frames are not the DH frames of
/// [`ur5`]; each body is moved from its URDF link frame into DH frame `k` by the constant pose
/// of the one in the other (found by `tests/data/scripts/dynamics_reference.py` and checked
/// constant over random configurations; the URDF's `base_link` is the DH base turned by π
/// about `z`, which gravity along `z` does not see).
pub fn ur5_bodies() -> Bodies<Ur5> {
    Bodies::new(ur5_body_array())
}

fn ur5_body_array() -> [RigidBody; 6] {
    use core::f64::consts::PI;
    let urdf: [(Inertial, [f64; 3], [f64; 3]); 6] = [
        (
            (
                3.7,
                [0.0, 0.0, 0.0],
                [0.010267495893, 0.010267495893, 0.00666, 0.0, 0.0, 0.0],
            ),
            [0.0, 0.0, 0.0],
            [FRAC_PI_2, 0.0, -PI],
        ),
        (
            (
                8.393,
                [0.0, 0.0, 0.28],
                [0.22689067591, 0.22689067591, 0.0151074, 0.0, 0.0, 0.0],
            ),
            [0.425, 0.0, 0.13585],
            [FRAC_PI_2, 0.0, -FRAC_PI_2],
        ),
        (
            (
                2.275,
                [0.0, 0.0, 0.25],
                [0.049443313556, 0.049443313556, 0.004095, 0.0, 0.0, 0.0],
            ),
            [0.39225, 0.0, 0.01615],
            [FRAC_PI_2, 0.0, -FRAC_PI_2],
        ),
        (
            (
                1.219,
                [0.0, 0.0, 0.0],
                [0.111172755531, 0.111172755531, 0.21942, 0.0, 0.0, 0.0],
            ),
            [0.0, -0.093, 0.0],
            [0.0, 0.0, 0.0],
        ),
        (
            (
                1.219,
                [0.0, 0.0, 0.0],
                [0.111172755531, 0.111172755531, 0.21942, 0.0, 0.0, 0.0],
            ),
            [0.0, 0.09465, 0.0],
            [FRAC_PI_2, 0.0, 0.0],
        ),
        (
            (
                0.1879,
                [0.0, 0.0, 0.0],
                [0.0171364731454, 0.0171364731454, 0.033822, 0.0, 0.0, 0.0],
            ),
            [0.0, 0.0, -0.0823],
            [FRAC_PI_2, 0.0, 0.0],
        ),
    ];
    urdf.map(|(inertial, [x, y, z], [roll, pitch, yaw])| {
        body(inertial).moved(&nalgebra::Isometry3::from_parts(
            nalgebra::Translation3::new(x, y, z),
            nalgebra::UnitQuaternion::from_euler_angles(roll, pitch, yaw),
        ))
    })
}
