//! Layer 4: screws — twists, wrenches and their reciprocal product.
//!
//! A [`Twist<F>`] in axis coordinates `[v; ω]` (eq. 1.3) has components in m/s and rad/s;
//! a [`Wrench<F>`] in ray coordinates `[f; n]` has components in N and N·m. Their shapes
//! are each other's duals, so the only product of a twist with a wrench is the pairing, the
//! power `Vᵀ W` (eq. 1.35), and `twist + wrench` or `|twist|` do not compile. Both carry the
//! frame `F` they are expressed in (a phantom type, [`crate::frame`](mod@crate::frame)).
//!
//! ```
//! use kinestat::screw::{Twist, Wrench};
//! use kinestat::units::{deg, mm, s, N, m, W};
//! kinestat::frame!(World);
//! let v = Twist::<World>::new([100.0 * mm / s, 0.0 * mm / s, 0.0 * mm / s],
//!                            [0.0 * deg / s, 0.0 * deg / s, 90.0 * deg / s]);
//! let w = Wrench::<World>::new([2.0 * N, 0.0 * N, 0.0 * N], [0.0 * N * m, 0.0 * N * m, 1.0 * N * m]);
//! let power = v.pair(&w);                      // 0.1 m/s · 2 N + π/2 rad/s · 1 N·m
//! assert!((power.value_in(W) - (0.2 + core::f64::consts::FRAC_PI_2)).abs() < 1e-12);
//! ```
//!
//! ```compile_fail
//! use kinestat::screw::Twist;
//! kinestat::frame!(World);
//! let v = Twist::<World>::zeros();
//! let _ = v.norm(); // a twist has no Euclidean norm: m/s and rad/s do not add
//! ```

use nalgebra::Vector3;
#[cfg(not(any(feature = "std", test)))]
use num_traits::Float as _;

use crate::dimension::{
    Acceleration, AngularVelocity, Dimension, Dimensionless, Force, InverseLength, Length, Prod,
    Quantity, Quot, Time, Torque, Velocity,
};
use crate::shape;
use crate::space::Dual;
use crate::space::TypedVector;
use crate::space::{tagged_space, Frame, Tag};
use crate::vector::Coordinates;

/// The shape of twists in axis coordinates `[v; ω]`: `(1, 1, 1, 1/m, 1/m, 1/m)`.
pub type AxisShape = shape![
    Dimensionless,
    Dimensionless,
    Dimensionless,
    InverseLength,
    InverseLength,
    InverseLength
];
/// The shape of wrenches in ray coordinates `[f; n]`: `(1, 1, 1, m, m, m)`, the dual of
/// [`AxisShape`].
pub type RayShape = Dual<AxisShape>;

tagged_space!(
    /// The shape of twists expressed in frame `F`: the units of [`AxisShape`] in `F`.
    /// Never constructed.
    TwistShape<F: Tag>,
    units AxisShape,
    dual WrenchShape<F>,
    vectors Twist
);
tagged_space!(
    /// The shape of wrenches in frame `F`: the units of [`RayShape`] in `F`, the dual of
    /// [`TwistShape<F>`]. Never constructed.
    WrenchShape<F: Tag>,
    units RayShape,
    dual TwistShape<F>,
    vectors Wrench
);

/// A twist `[v; ω]` in frame `F` (eq. 1.3): linear velocity of the point at the frame's
/// origin in m/s, angular velocity in rad/s. Its scale `S` is velocity unless said
/// otherwise: `Twist<F, Acceleration>` is a [`SpatialAcceleration<F>`], `Twist<F, S>` any
/// [`Screw<S, F>`] — every vector of the shape [`TwistShape<F>`] is a `Twist`.
#[repr(transparent)]
pub struct Twist<F: Tag, S: Dimension = Velocity>(Coordinates<S, TwistShape<F>>);
crate::vector::vector_kind!(Twist<F: Tag, S: Dimension>, scale S, shape TwistShape<F>);

/// A wrench `[f; n]` in frame `F`: force in N, moment about the frame's origin in N·m. Its
/// scale `S` is force unless said otherwise: `Wrench<F, Momentum>` is a momentum, and every
/// vector of the shape [`WrenchShape<F>`] is a `Wrench` ([`CoScrew<S, F>`]).
#[repr(transparent)]
pub struct Wrench<F: Tag, S: Dimension = Force>(Coordinates<S, WrenchShape<F>>);
crate::vector::vector_kind!(Wrench<F: Tag, S: Dimension>, scale S, shape WrenchShape<F>);

/// A screw displacement or a twist of any scale `S` (e.g. a unit twist of scale 1/s).
pub type Screw<S, F> = Twist<F, S>;
/// The spatial acceleration `[a; α]` in frame `F`, the time derivative of a [`Twist<F>`]
/// (eq. 5.19): m/s² and rad/s². Like a twist it is referenced to the frame's origin, so
/// `a` is the derivative of the velocity of the body point passing through it, not the
/// acceleration of a material point (Featherstone's spatial acceleration).
pub type SpatialAcceleration<F> = Screw<Acceleration, F>;
/// A screw of forces of any scale `S` in frame `F`: a momentum (scale N·s), a wrench per
/// unit of something, a [`Wrench<F>`] when `S` is force.
pub type CoScrew<S, F> = Wrench<F, S>;

impl<F: Frame> Twist<F> {
    /// The motion cross product `V × X` (Featherstone's `crm`): the rate of change of a
    /// screw `X` carried by a body moving with twist `V`, `[ω × x + v × x_ω; ω × x_ω]`.
    /// For `X` a joint screw it is the screw's derivative; for `X = V` it is zero.
    #[inline]
    pub fn cross_motion<S: Dimension>(&self, x: &Screw<S, F>) -> Screw<Quot<S, Time>, F> {
        let (v, w) = halves(self.as_si());
        let (xv, xw) = halves(x.as_si());
        TypedVector::from_si(joined(&(w.cross(&xv) + v.cross(&xw)), &w.cross(&xw)))
    }

    /// The force cross product `V ×* H` (Featherstone's `crf`): the rate of change of a
    /// force screw `H` carried by a body moving with twist `V`, `[ω × f; ω × n + v × f]` —
    /// for `H` the body's momentum, the wrench it takes to keep the momentum constant in
    /// direction (the gyroscopic and Coriolis terms of eq. 5.16).
    #[inline]
    pub fn cross_force<S: Dimension>(&self, h: &CoScrew<S, F>) -> CoScrew<Quot<S, Time>, F> {
        let (v, w) = halves(self.as_si());
        let (f, n) = halves(h.as_si());
        TypedVector::from_si(joined(&w.cross(&f), &(w.cross(&n) + v.cross(&f))))
    }
}

/// The two halves of a screw's numbers, read in place. (Copying the six numbers to an array
/// first and reading them back cost ten times the arithmetic of a Klein product: the copy
/// and the narrower loads after it do not forward.)
#[inline(always)]
pub(crate) fn halves(a: &nalgebra::Vector6<f64>) -> (Vector3<f64>, Vector3<f64>) {
    (
        a.fixed_rows::<3>(0).into_owned(),
        a.fixed_rows::<3>(3).into_owned(),
    )
}

/// A screw's numbers from its halves, built in place.
#[inline(always)]
pub(crate) fn joined(a: &Vector3<f64>, b: &Vector3<f64>) -> nalgebra::Vector6<f64> {
    nalgebra::Vector6::new(a.x, a.y, a.z, b.x, b.y, b.z)
}

impl<F: Frame> Twist<F> {
    /// A twist from its linear and angular parts, in any named units.
    #[inline]
    pub fn new(v: [Quantity<Velocity>; 3], omega: [Quantity<AngularVelocity>; 3]) -> Self {
        Self::from_si_array([
            v[0].si(),
            v[1].si(),
            v[2].si(),
            omega[0].si(),
            omega[1].si(),
            omega[2].si(),
        ])
    }
}

impl<F: Frame> Wrench<F> {
    /// A wrench from its force and moment, in any named units.
    #[inline]
    pub fn new(f: [Quantity<Force>; 3], n: [Quantity<Torque>; 3]) -> Self {
        Self::from_si_array([
            f[0].si(),
            f[1].si(),
            f[2].si(),
            n[0].si(),
            n[1].si(),
            n[2].si(),
        ])
    }
}

impl<S: Dimension, F: Frame> Screw<S, F> {
    /// The linear part `v` (scale `S`).
    #[inline]
    pub fn linear(&self) -> [Quantity<S>; 3] {
        let a = self.to_si_array();
        [a[0], a[1], a[2]].map(Quantity::from_si)
    }
    /// The angular part `ω` (scale `S / m`).
    #[inline]
    pub fn angular(&self) -> [Quantity<Prod<S, InverseLength>>; 3] {
        let a = self.to_si_array();
        [a[3], a[4], a[5]].map(Quantity::from_si)
    }

    /// The reciprocal (Klein) product of two twists `V₁ ∘ V₂ = V₁ᵀ Δ V₂ = v₁·ω₂ + ω₁·v₂`
    /// (eq. 1.33), invariant under a change of frame (Theorem 1).
    #[inline(always)]
    pub fn reciprocal<S2: Dimension>(
        &self,
        other: &Screw<S2, F>,
    ) -> Quantity<Prod<Prod<S, S2>, InverseLength>> {
        // On the stored vectors' halves, as one writes it by hand (no copies to arrays).
        let (a, b) = (self.as_si(), other.as_si());
        Quantity::from_si(
            a.fixed_rows::<3>(0).dot(&b.fixed_rows::<3>(3))
                + a.fixed_rows::<3>(3).dot(&b.fixed_rows::<3>(0)),
        )
    }

    /// The pitch `h = (ω · v) / (ω · ω)` (eq. 1.26), in metres; `None` for an infinite pitch
    /// (a pure translation, `ω = 0`).
    pub fn pitch(&self) -> Option<Quantity<Length>> {
        let (v, w) = self.parts_si();
        let ww = w.norm_squared();
        (ww > 0.0).then(|| Quantity::from_si(w.dot(&v) / ww))
    }

    /// The screw axis (eq. 1.27–1.28): the point of the axis closest to the frame's origin,
    /// `r = ω × v / |ω|²`, and the unit direction `ω / |ω|`; `None` for an infinite pitch,
    /// whose axis is only a direction ([`Screw::direction`]).
    pub fn axis(&self) -> Option<([Quantity<Length>; 3], [f64; 3])> {
        let (v, w) = self.parts_si();
        let ww = w.norm_squared();
        (ww > 0.0).then(|| {
            let r = w.cross(&v) / ww;
            let d = w / ww.sqrt();
            ([r.x, r.y, r.z].map(Quantity::from_si), [d.x, d.y, d.z])
        })
    }

    /// The direction of the screw: `ω / |ω|`, or `v / |v|` for an infinite pitch; `None`
    /// for the zero screw.
    pub fn direction(&self) -> Option<[f64; 3]> {
        let (v, w) = self.parts_si();
        let d = if w.norm_squared() > 0.0 { w } else { v };
        let n = d.norm();
        (n > 0.0).then(|| [d.x / n, d.y / n, d.z / n])
    }

    fn parts_si(&self) -> (Vector3<f64>, Vector3<f64>) {
        let a = self.to_si_array();
        (
            Vector3::new(a[0], a[1], a[2]),
            Vector3::new(a[3], a[4], a[5]),
        )
    }
}

/// The change-of-units matrix of twists `S_v = diag(α_v I₃, α_ω I₃)` (eq. 4.26): SI numbers
/// of a twist times `S_v` are its numbers in `units` (`α_v` for m/s, `α_ω` for rad/s).
pub fn twist_scaling(units: &crate::units::UnitSystem) -> nalgebra::Matrix6<f64> {
    let alpha_v = 1.0 / units.factor([1, 0, -1, 0, 0, 0, 0]);
    let alpha_w = 1.0 / units.factor([0, 0, -1, 0, 0, 0, 0]);
    nalgebra::Matrix6::from_diagonal(&nalgebra::Vector6::new(
        alpha_v, alpha_v, alpha_v, alpha_w, alpha_w, alpha_w,
    ))
}

/// The wrench of a pure force `f` acting along a line through the point `p` (eq. 1.21–1.22:
/// the ray coordinates of a line scaled by the force): `[f; p × f]`.
pub fn force_along_line<F: Frame>(f: [Quantity<Force>; 3], p: [Quantity<Length>; 3]) -> Wrench<F> {
    let fv = Vector3::new(f[0].si(), f[1].si(), f[2].si());
    let pv = Vector3::new(p[0].si(), p[1].si(), p[2].si());
    let n = pv.cross(&fv);
    Wrench::<F>::from_si_array([fv.x, fv.y, fv.z, n.x, n.y, n.z])
}

/// The unit twist of a revolute joint about the unit axis `z` through the point `p`
/// (eq. 1.42–1.45): `[p × z … ]` written as `[-z × p; z] = [p × z; z]`, of scale m (per rad).
pub fn revolute_screw<F: Frame>(z: [f64; 3], p: [Quantity<Length>; 3]) -> Screw<Length, F> {
    let zv = Vector3::new(z[0], z[1], z[2]);
    let pv = Vector3::new(p[0].si(), p[1].si(), p[2].si());
    let v = pv.cross(&zv);
    Screw::<Length, F>::from_si_array([v.x, v.y, v.z, zv.x, zv.y, zv.z])
}

/// The unit twist of a prismatic joint along the unit axis `z` (eq. 1.47–1.48): `[z; 0]`.
pub fn prismatic_screw<F: Frame>(z: [f64; 3]) -> Screw<Dimensionless, F> {
    Screw::<Dimensionless, F>::from_si_array([z[0], z[1], z[2], 0.0, 0.0, 0.0])
}

/// The shape of twists in ray coordinates `[ω; v]` (eq. 1.29) in frame `F`: rad/s and m/s,
/// the same units pattern as a wrench — which is why ray-coordinate twists and wrenches are
/// so easily confused.
pub type RayTwistShape<F> = WrenchShape<F>;

/// The ray ↔ axis exchange `Δ = [[0, I], [I, 0]]` (eq. 1.30–1.32) from axis coordinates
/// `[v; ω]` to ray coordinates `[ω; v]`; of scale 1/m.
pub type Delta<F> = crate::matrix::Matrix<InverseLength, RayTwistShape<F>, TwistShape<F>>;

/// `Δ`, so that `Δ V = [ω; v]` and the reciprocal product is `V₁ᵀ Δ V₂` (eq. 1.33).
#[allow(clippy::indexing_slicing)] // i < 3 in a 6 × 6 matrix.
pub fn delta<F: Frame>() -> Delta<F> {
    let mut d = nalgebra::Matrix6::zeros();
    for i in 0..3 {
        d[(i, i + 3)] = 1.0;
        d[(i + 3, i)] = 1.0;
    }
    Delta::<F>::from_si(d)
}

/// A directed line in frame `F` (eq. 1.21–1.22): unit direction `d` and moment `m = p × d`
/// about the frame's origin for any point `p` on it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Line<F> {
    direction: Vector3<f64>,
    moment: Vector3<f64>,
    frame: core::marker::PhantomData<fn() -> F>,
}

impl<F: Frame> Line<F> {
    /// The line through `p` along `direction`; `None` if `direction` is zero or not finite.
    pub fn through(p: [Quantity<Length>; 3], direction: [f64; 3]) -> Option<Self> {
        let d = Vector3::from(direction);
        let n = d.norm();
        if !(n > 0.0) || !n.is_finite() {
            return None;
        }
        let d = d / n;
        let p = Vector3::new(p[0].si(), p[1].si(), p[2].si());
        Some(Line {
            direction: d,
            moment: p.cross(&d),
            frame: core::marker::PhantomData,
        })
    }

    /// The unit direction.
    pub fn direction(&self) -> [f64; 3] {
        self.direction.into()
    }

    /// The point of the line closest to the origin, `d × m` (eq. 1.22).
    pub fn closest_point(&self) -> [Quantity<Length>; 3] {
        let p = self.direction.cross(&self.moment);
        [p.x, p.y, p.z].map(Quantity::from_si)
    }

    /// Ray coordinates `[d; m]` (eq. 1.21): the wrench of a unit pure force along the line,
    /// of scale 1 (per newton).
    pub fn ray(&self) -> Wrench<F, Dimensionless> {
        let (d, m) = (self.direction, self.moment);
        Wrench::from_si_array([d.x, d.y, d.z, m.x, m.y, m.z])
    }

    /// Axis coordinates `[m; d]`: the unit twist of a pure rotation about the line, of scale
    /// m (per radian) — the screw of a revolute joint on this axis (eq. 1.42–1.45).
    pub fn axis(&self) -> Screw<Length, F> {
        let (d, m) = (self.direction, self.moment);
        Screw::<Length, F>::from_si_array([m.x, m.y, m.z, d.x, d.y, d.z])
    }
}

/// The Klein form `aᵀ Δ b` on bare numbers (eq. 1.33): the first three of each against the
/// last three of the other — the same for axis and for ray coordinates.
#[cfg(feature = "alloc")]
#[inline(always)]
pub(crate) fn klein_si(a: &[f64; 6], b: &[f64; 6]) -> f64 {
    a[0] * b[3] + a[1] * b[4] + a[2] * b[5] + a[3] * b[0] + a[4] * b[1] + a[5] * b[2]
}
