//! Rigid bodies: their inertial parameters ([`RigidBody`]: mass, centre of mass, inertia
//! tensor, typed), their [`SpatialInertia<F>`] from twists to momenta (eq. 3.3–3.5), and the
//! twist-inertia [`Metric`] whose squared norm is twice the kinetic energy. The joint-space
//! inertia `M(q)` of a chain, the kinetic-energy joint metric (eq. 5.16, 5.31) with which `J#`
//! is the dynamically consistent inverse, is computed in [`crate::dynamics`].

use core::fmt;
use core::marker::PhantomData;

use nalgebra::{Isometry3, Matrix3, Matrix6, Vector3};

use crate::dimension::{Energy, Length, Mass, MomentOfInertia, Prod, Quantity};
use crate::error::LinalgError;
use crate::frame::{Frame, TwistTransform};
use crate::joint::JointList;
use crate::metric::Metric;
use crate::robot::{Joints, Robot};
use crate::screw::{CoScrew, Twist, TwistShape};
use crate::space::TypedVector;
use crate::typelevel::storage::Size as Len;

/// The scale of the kinetic-energy joint metric of robot `R`: kg·m² for a revolute-first
/// arm, kg for a prismatic-first one, so that `|q̇|²_M` is twice a kinetic energy (eq. 5.6–5.7).
pub type JointInertiaScale<R> = <R as Robot>::Inertia;

/// `M(q)` as a plain typed matrix from joint rates to joint momenta (no factor kept).
pub type JointInertiaMatrix<R> =
    crate::Matrix<JointInertiaScale<R>, crate::space::Dual<Joints<R>>, Joints<R>>;

/// The kinetic-energy metric of a robot's joint space, `M(q)`.
pub type JointInertia<R> = Metric<JointInertiaScale<R>, Joints<R>>;

/// The length of robot `R`'s joint space, as a type.
type JointCount<R> = <<<R as Robot>::Joints as JointList>::Shape as crate::Shape>::Len;

/// One rigid body per link of robot `R`, body `k` carried by link `k + 1` and given in its
/// link frame — the frames of the kinematics `L`: DH frames ([`DhFrames`], a
/// [`SerialChain`](crate::chain::SerialChain)'s) by default, or a URDF chain's link frames
/// ([`UrdfFrames`]). Bodies belong to a robot's link frames as twists do, so the bodies of one
/// arm do not fit the dynamics of another of the same joint count, nor a URDF chain's bodies
/// a DH chain's dynamics:
///
/// ```compile_fail
/// use kinestat::catalogue;
/// use kinestat::dynamics::{Dynamics, Gravity};
/// // A PUMA 560's bodies on a UR5 (six revolute joints each).
/// let _ = Dynamics::new(catalogue::ur5(), &catalogue::puma560_bodies(), Gravity::standard());
/// ```
///
/// It reads as a slice of bodies (`bodies[k]`, `bodies.iter()`).
pub struct Bodies<R: Robot, L = DhFrames> {
    bodies: <JointCount<R> as Len>::Array<RigidBody>,
    frames: PhantomData<fn() -> L>,
}

/// The link frames of a Denavit–Hartenberg chain, in which its [`Bodies`] are given.
pub enum DhFrames {}
/// The link frames of a URDF chain (each link's own frame), in which its [`Bodies`] are given.
pub enum UrdfFrames {}

impl<R: Robot, L> Bodies<R, L> {
    /// The bodies of links `1..=n`, in order.
    ///
    /// ```
    /// use kinestat::catalogue::Scara;
    /// use kinestat::inertia::{Bodies, RigidBody};
    /// use kinestat::units::{kg, m};
    /// let link = RigidBody::new(1.0 * kg, [0.1 * m, 0.0 * m, 0.0 * m], [0.01 * kg * m * m; 3]);
    /// let bodies = Bodies::<Scara>::new([link; 4]);
    /// assert_eq!(bodies.len(), 4);
    /// ```
    pub fn new(bodies: <JointCount<R> as Len>::Array<RigidBody>) -> Self {
        Bodies {
            bodies,
            frames: PhantomData,
        }
    }

    /// Body `k` (of link `k + 1`) from `f(k)`, for any arm (generic code).
    pub fn from_fn(f: impl FnMut(usize) -> RigidBody) -> Self {
        Bodies::new(<JointCount<R> as Len>::array_from_fn(f))
    }

    /// The same bodies on another robot of the same joints — a second arm of the same
    /// model, as [`SerialChain::as_robot`](crate::chain::SerialChain::as_robot) makes its
    /// chain.
    ///
    /// ```
    /// use kinestat::catalogue;
    /// use kinestat::dynamics::{Dynamics, Gravity};
    /// kinestat::robot!(pub Left: kinestat::joint::R7);
    /// let left = Dynamics::new(
    ///     catalogue::panda().as_robot::<Left>(),
    ///     &catalogue::panda_bodies().as_robot::<Left>(),
    ///     Gravity::standard(),
    /// );
    /// assert!(left.is_ok());
    /// ```
    pub fn as_robot<R2: Robot<Joints = R::Joints>>(&self) -> Bodies<R2, L> {
        Bodies::from_fn(|k| {
            self.bodies
                .as_ref()
                .get(k)
                .copied()
                .unwrap_or(RigidBody::MASSLESS)
        })
    }

    /// The bodies as an array.
    pub(crate) fn array(&self) -> <JointCount<R> as Len>::Array<RigidBody> {
        self.bodies
    }

    /// The same bodies with `f` applied to each (scaled, say; replace one with
    /// `bodies[k] = …`).
    pub fn map(&self, mut f: impl FnMut(&RigidBody) -> RigidBody) -> Self {
        let list = self.bodies.as_ref();
        Bodies::from_fn(|k| list.get(k).map_or(RigidBody::MASSLESS, &mut f))
    }
}

impl<R: Robot, L> core::ops::Deref for Bodies<R, L> {
    type Target = [RigidBody];
    fn deref(&self) -> &[RigidBody] {
        self.bodies.as_ref()
    }
}

impl<R: Robot, L> core::ops::DerefMut for Bodies<R, L> {
    fn deref_mut(&mut self) -> &mut [RigidBody] {
        self.bodies.as_mut()
    }
}

impl<R: Robot, L> Clone for Bodies<R, L> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<R: Robot, L> Copy for Bodies<R, L> {}

impl<R: Robot, L> PartialEq for Bodies<R, L> {
    fn eq(&self, other: &Self) -> bool {
        self.bodies.as_ref() == other.bodies.as_ref()
    }
}

impl<R: Robot, L> fmt::Debug for Bodies<R, L> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_list().entries(self.bodies.as_ref()).finish()
    }
}

/// The twist metric of a rigid body expressed in frame `F`: `|V|²_M = 2 × kinetic energy`.
pub type TwistInertia<F> = Metric<Mass, TwistShape<F>>;

/// The inertial parameters of a rigid body: mass, centre of mass and the inertia tensor
/// about the centre of mass, all in the frame of the link that carries it (for a
/// Denavit–Hartenberg chain: DH frame `k` for the body moved by joint `k`).
///
/// ```
/// use kinestat::inertia::RigidBody;
/// use kinestat::units::{kg, m};
/// // A 2 kg rod of 0.5 m along x, its centre of mass 0.25 m from the joint.
/// let rod = RigidBody::new(2.0 * kg, [0.25 * m, 0.0 * m, 0.0 * m],
///                          [0.0, 2.0 * 0.25 / 12.0, 2.0 * 0.25 / 12.0].map(|i| i * kg * m * m));
/// assert!(rod.check().is_ok());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidBody {
    mass: f64,
    centre_of_mass: Vector3<f64>,
    /// About the centre of mass, in the link frame's axes.
    inertia: Matrix3<f64>,
}

/// What is wrong with a body's inertial parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum InertiaError {
    /// A parameter is NaN or infinite.
    NotFinite,
    /// The mass is negative (its value in kg).
    NegativeMass(f64),
    /// The inertia tensor is not symmetric.
    NotSymmetric,
    /// The inertia tensor has a negative principal moment (its value in kg·m²): no
    /// distribution of mass has it.
    NegativeMoment(f64),
}

impl fmt::Display for InertiaError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            InertiaError::NotFinite => write!(f, "an inertial parameter is not finite"),
            InertiaError::NegativeMass(m) => write!(f, "the mass is negative ({m} kg)"),
            InertiaError::NotSymmetric => write!(f, "the inertia tensor is not symmetric"),
            InertiaError::NegativeMoment(i) => {
                write!(
                    f,
                    "the inertia tensor has a negative principal moment ({i} kg·m²)"
                )
            }
        }
    }
}

impl core::error::Error for InertiaError {}

enum Principal {}
impl crate::space::Tag for Principal {
    fn write_name(out: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        out.write_str("principal frame")
    }
}
impl Frame for Principal {}

fn vector(p: &[Quantity<Length>; 3]) -> Vector3<f64> {
    Vector3::new(p[0].si(), p[1].si(), p[2].si())
}

impl RigidBody {
    /// A body without mass or inertia (a link a file leaves out, the start of a sum).
    pub const MASSLESS: RigidBody = RigidBody {
        mass: 0.0,
        centre_of_mass: Vector3::new(0.0, 0.0, 0.0),
        inertia: Matrix3::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    };

    /// A body with its centre of mass at `centre_of_mass` (in the link frame) and principal
    /// axes along the link frame's axes.
    pub fn new(
        mass: Quantity<Mass>,
        centre_of_mass: [Quantity<Length>; 3],
        principal_inertia: [Quantity<MomentOfInertia>; 3],
    ) -> Self {
        let [a, b, c] = principal_inertia.map(Quantity::si);
        RigidBody {
            mass: mass.si(),
            centre_of_mass: vector(&centre_of_mass),
            inertia: Matrix3::from_diagonal(&Vector3::new(a, b, c)),
        }
    }

    /// A body from its full inertia tensor about the centre of mass, in the link frame's
    /// axes (`[[Ixx, Ixy, Ixz], [Ixy, Iyy, Iyz], [Ixz, Iyz, Izz]]`, the products of inertia
    /// with the sign of URDF and of the tensor, `Ixy = −∫ x y dm`).
    pub fn from_inertia_tensor(
        mass: Quantity<Mass>,
        centre_of_mass: [Quantity<Length>; 3],
        tensor: [[Quantity<MomentOfInertia>; 3]; 3],
    ) -> Self {
        RigidBody {
            mass: mass.si(),
            centre_of_mass: vector(&centre_of_mass),
            inertia: Matrix3::from_row_iterator(tensor.iter().flatten().map(|x| x.si())),
        }
    }

    /// A body given in a frame of its own — its principal frame, or a URDF `<inertial>`
    /// frame — whose pose in the link frame is `frame`: the centre of mass and the tensor are
    /// moved into the link frame (`c' = R c + p`, `I' = R I Rᵀ`).
    ///
    /// ```
    /// use kinestat::inertia::RigidBody;
    /// use kinestat::units::{kg, m};
    /// use kinestat::nalgebra::{Isometry3, Vector3};
    /// // URDF: <origin xyz="0 0 0.28"/> <mass value="8.393"/> <inertia ixx="0.2269" iyy="0.2269" izz="0.0151"/>
    /// let origin = Isometry3::translation(0.0, 0.0, 0.28);
    /// let zero = 0.0 * kg * m * m;
    /// let body = RigidBody::from_inertia_tensor(8.393 * kg, [0.0 * m; 3],
    ///     [[0.2269 * kg * m * m, zero, zero], [zero, 0.2269 * kg * m * m, zero], [zero, zero, 0.0151 * kg * m * m]])
    ///     .moved(&origin);
    /// assert!((body.centre_of_mass()[2].value_in(m) - 0.28).abs() < 1e-15);
    /// ```
    pub fn moved(&self, frame: &Isometry3<f64>) -> Self {
        let r = *frame.rotation.to_rotation_matrix().matrix();
        RigidBody {
            mass: self.mass,
            centre_of_mass: r * self.centre_of_mass + frame.translation.vector,
            inertia: r * self.inertia * r.transpose(),
        }
    }

    /// The mass.
    pub fn mass(&self) -> Quantity<Mass> {
        Quantity::from_si(self.mass)
    }

    /// The two bodies, given in one link frame, as one body: a hand or a payload fixed to
    /// the last link. The centre of mass is the mass-weighted mean; the tensor is moved to it
    /// by parallel axes (eq. 3.5). Two massless bodies give a massless body with the sum of
    /// their tensors.
    ///
    /// ```
    /// use kinestat::inertia::RigidBody;
    /// use kinestat::units::{kg, m};
    /// let point = |x: f64| RigidBody::new(1.0 * kg, [x * m, 0.0 * m, 0.0 * m], [0.0 * kg * m * m; 3]);
    /// let dumbbell = point(-0.5).combined(&point(0.5));
    /// assert_eq!(dumbbell.centre_of_mass()[0].value_in(m), 0.0);
    /// // I_zz = 2 · 1 kg · (0.5 m)²
    /// assert!((dumbbell.inertia_tensor()[2][2].si() - 0.5).abs() < 1e-15);
    /// ```
    pub fn combined(&self, other: &RigidBody) -> RigidBody {
        let sum = RawInertia::of(self).add(&RawInertia::of(other));
        let c = if sum.mass > 0.0 {
            sum.first_moment / sum.mass
        } else {
            Vector3::zeros()
        };
        RigidBody {
            mass: sum.mass,
            centre_of_mass: c,
            inertia: sum.rotational - shift(&c, &c) * (0.5 * sum.mass),
        }
    }

    /// The centre of mass in the link frame.
    pub fn centre_of_mass(&self) -> [Quantity<Length>; 3] {
        let c = self.centre_of_mass;
        [c.x, c.y, c.z].map(Quantity::from_si)
    }

    /// The inertia tensor about the centre of mass, in the link frame's axes.
    pub fn inertia_tensor(&self) -> [[Quantity<MomentOfInertia>; 3]; 3] {
        let i = &self.inertia;
        [
            [i.m11, i.m12, i.m13],
            [i.m21, i.m22, i.m23],
            [i.m31, i.m32, i.m33],
        ]
        .map(|row| row.map(Quantity::from_si))
    }

    /// Whether the parameters are those of some distribution of mass: finite, a mass of at
    /// least zero, a symmetric tensor with no negative principal moment. A massless body
    /// with rotational inertia passes (Corke's PUMA 560 link 1 is one: a rotor's inertia
    /// about a fixed axis); the triangle inequality of the principal moments is not asked,
    /// for the same reason.
    pub fn check(&self) -> Result<(), InertiaError> {
        let all = self
            .inertia
            .iter()
            .chain(self.centre_of_mass.iter())
            .chain(core::iter::once(&self.mass));
        if all.clone().any(|x| !x.is_finite()) {
            return Err(InertiaError::NotFinite);
        }
        if self.mass < 0.0 {
            return Err(InertiaError::NegativeMass(self.mass));
        }
        let scale = self.inertia.amax().max(f64::MIN_POSITIVE);
        if (self.inertia - self.inertia.transpose()).amax() > 1e-12 * scale {
            return Err(InertiaError::NotSymmetric);
        }
        let smallest = self.inertia.symmetric_eigenvalues().min();
        if smallest < -1e-12 * scale {
            return Err(InertiaError::NegativeMoment(smallest));
        }
        Ok(())
    }

    /// The wrench `I A + V ×* (I V)` (Newton–Euler, eq. 5.16) that gives this body, whose link
    /// frame has rotation `r` and origin `p` in frame `F`, the twist `V` and the spatial
    /// acceleration `A` in `F`. Computed about the centre of mass, where it is cheapest:
    /// `f = m a_c` with `a_c = a + α × c + ω × (v + ω × c)` the acceleration of the centre of
    /// mass, `n_c = I_c α + ω × (I_c ω)` in the link's axes, and the moment moved to `F`'s
    /// origin, `n = n_c + c × f` — the same wrench as the spatial form, in half the operations
    /// and without turning the tensor into `F`.
    #[inline(always)]
    pub(crate) fn wrench_for<F: Frame>(
        &self,
        r: &Matrix3<f64>,
        p: &Vector3<f64>,
        twist: &Twist<F>,
        acceleration: &crate::screw::SpatialAcceleration<F>,
    ) -> crate::screw::Wrench<F> {
        let (v, w) = crate::screw::halves(twist.as_si());
        let (a, alpha) = crate::screw::halves(acceleration.as_si());
        let c = r * self.centre_of_mass + p;
        let v_c = v + w.cross(&c);
        let a_c = a + alpha.cross(&c) + w.cross(&v_c);
        let f = a_c * self.mass;
        let (w_l, alpha_l) = (r.tr_mul(&w), r.tr_mul(&alpha));
        let n_l = self.inertia * alpha_l + w_l.cross(&(self.inertia * w_l));
        let n = r * n_l + c.cross(&f);
        crate::screw::Wrench::from_si(crate::screw::joined(&f, &n))
    }

    /// The spatial inertia of the body, in the link frame `F` it is given in.
    pub fn spatial_inertia<F: Frame>(&self) -> SpatialInertia<F> {
        SpatialInertia::from_raw(RawInertia::of(self))
    }

    /// The twist inertia matrix in frame `F` (eq. 3.5): the principal mass-inertia matrix
    /// `M_KE = diag(m I₃, I_b)` (eq. 3.4) moved by congruence `G_vᵀ M_KE G_v`, where `G_v`
    /// takes twists in `F` to the principal frame. An error if the mass or a principal moment
    /// is not positive and finite (a [`Metric`] is positive definite; a massless body's
    /// [`SpatialInertia`] is only semidefinite).
    pub fn twist_inertia<F: Frame>(&self) -> Result<TwistInertia<F>, LinalgError> {
        let eigen = nalgebra::SymmetricEigen::new(self.inertia);
        let (a, b, c) = (
            eigen.eigenvalues.x,
            eigen.eigenvalues.y,
            eigen.eigenvalues.z,
        );
        let mut axes = eigen.eigenvectors;
        if axes.determinant() < 0.0 {
            axes.column_mut(2).neg_mut();
        }
        let m = self.mass;
        let principal =
            Metric::<Mass, TwistShape<Principal>>::from_diagonal_si([m, m, m, a, b, c])?;
        let pose = Isometry3::from_parts(
            nalgebra::Translation3::from(self.centre_of_mass),
            nalgebra::UnitQuaternion::from_rotation_matrix(
                &nalgebra::Rotation3::from_matrix_unchecked(axes),
            ),
        );
        let g = TwistTransform::<F, Principal>::from_pose(&pose.inverse());
        principal.congruence(&g)
    }
}

/// The spatial inertia of a body (or of several: they add) in frame `F`: the linear map
/// from the body's [`Twist<F>`] to its momentum, a force screw in `F` (eq. 3.3–3.5),
///
/// `I V = [m v − h × ω; Iₒ ω + h × v]`, with `h = m c` the first moment of mass and `Iₒ`
/// the rotational inertia about the frame's origin.
///
/// A twist goes in and a force screw comes out, so it is not a metric on wrenches, and
/// `I * wrench` does not compile. Applied to a [`SpatialAcceleration<F>`](crate::screw::SpatialAcceleration) it gives a
/// [`Wrench<F>`](crate::screw::Wrench): `I A + V ×* (I V)` is the wrench a body needs (Newton–Euler, eq. 5.16).
///
/// ```
/// use kinestat::inertia::RigidBody;
/// use kinestat::screw::Twist;
/// use kinestat::units::{kg, m, s, rad, J};
/// kinestat::frame!(Body);
/// let body = RigidBody::new(2.0 * kg, [0.5 * m, 0.0 * m, 0.0 * m], [0.1, 0.2, 0.3].map(|i| i * kg * m * m));
/// let inertia = body.spatial_inertia::<Body>();
/// let spin = Twist::<Body>::new([0.0 * m / s; 3], [0.0 * rad / s, 0.0 * rad / s, 1.0 * rad / s]);
/// // ½ (m |ω × c|² + I_zz ω²) = ½ (2 · 0.25 + 0.3)
/// assert!((inertia.kinetic_energy(&spin).value_in(J) - 0.4).abs() < 1e-15);
/// let _momentum = inertia * spin; // N·s and N·m·s, in Body
/// ```
///
/// ```compile_fail
/// use kinestat::inertia::RigidBody;
/// use kinestat::screw::Wrench;
/// use kinestat::units::{kg, m};
/// kinestat::frame!(Body);
/// let inertia = RigidBody::new(2.0 * kg, [0.0 * m; 3], [0.1 * kg * m * m; 3]).spatial_inertia::<Body>();
/// let _ = inertia * Wrench::<Body>::zeros(); // an inertia takes twists, not wrenches
/// ```
pub struct SpatialInertia<F> {
    raw: RawInertia,
    frame: PhantomData<fn() -> F>,
}

/// A spatial inertia on bare numbers: mass, first moment `h = m c`, rotational inertia
/// about the origin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct RawInertia {
    pub(crate) mass: f64,
    pub(crate) first_moment: Vector3<f64>,
    pub(crate) rotational: Matrix3<f64>,
}

/// `[a×]ᵀ[b×] + [b×]ᵀ[a×] = 2 (a·b) I − a bᵀ − b aᵀ`: the cross term of a parallel-axis shift.
#[inline(always)]
fn shift(a: &Vector3<f64>, b: &Vector3<f64>) -> Matrix3<f64> {
    let ab = a.dot(b);
    let mut out = a * b.transpose();
    out += out.transpose();
    Matrix3::from_diagonal_element(2.0 * ab) - out
}

impl RawInertia {
    pub(crate) const ZERO: RawInertia = RawInertia {
        mass: 0.0,
        first_moment: Vector3::new(0.0, 0.0, 0.0),
        rotational: Matrix3::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    };

    fn of(body: &RigidBody) -> Self {
        let (m, c) = (body.mass, body.centre_of_mass);
        // Parallel axes (eq. 3.5): Iₒ = I_c + m [c×]ᵀ[c×].
        RawInertia {
            mass: m,
            first_moment: m * c,
            rotational: body.inertia + shift(&c, &c) * (0.5 * m),
        }
    }

    /// The inertia of the same body in a frame where this frame's origin is at `p` and its
    /// axes are turned by `r`.
    #[inline(always)]
    pub(crate) fn moved(&self, r: &Matrix3<f64>, p: &Vector3<f64>) -> Self {
        let h = r * self.first_moment;
        RawInertia {
            mass: self.mass,
            first_moment: h + p * self.mass,
            rotational: r * self.rotational * r.transpose()
                + shift(p, p) * (0.5 * self.mass)
                + shift(&h, p),
        }
    }

    /// `I X` for a screw `X = [x; x_ω]`: `[m x − h × x_ω; Iₒ x_ω + h × x]`.
    #[inline(always)]
    pub(crate) fn apply(
        &self,
        x: &Vector3<f64>,
        xw: &Vector3<f64>,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let h = &self.first_moment;
        (
            x * self.mass - h.cross(xw),
            self.rotational * xw + h.cross(x),
        )
    }

    #[inline(always)]
    pub(crate) fn add(&self, other: &RawInertia) -> RawInertia {
        RawInertia {
            mass: self.mass + other.mass,
            first_moment: self.first_moment + other.first_moment,
            rotational: self.rotational + other.rotational,
        }
    }

    fn matrix(&self) -> Matrix6<f64> {
        let hx = skew(&self.first_moment);
        let mut m = Matrix6::zeros();
        m.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&Matrix3::from_diagonal_element(self.mass));
        m.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-hx));
        m.fixed_view_mut::<3, 3>(3, 0).copy_from(&hx);
        m.fixed_view_mut::<3, 3>(3, 3).copy_from(&self.rotational);
        m
    }
}

impl<F> Clone for SpatialInertia<F> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<F> Copy for SpatialInertia<F> {}
impl<F> PartialEq for SpatialInertia<F> {
    fn eq(&self, other: &Self) -> bool {
        self.raw == other.raw
    }
}
impl<F: Frame> fmt::Debug for SpatialInertia<F> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("SpatialInertia")
            .field(
                "frame",
                &format_args!("{}", crate::space::TagName::of::<F>()),
            )
            .field("mass", &self.raw.mass)
            .field("first_moment", &self.raw.first_moment)
            .field("rotational", &self.raw.rotational)
            .finish()
    }
}

impl<F: Frame> SpatialInertia<F> {
    #[inline(always)]
    pub(crate) fn from_raw(raw: RawInertia) -> Self {
        SpatialInertia {
            raw,
            frame: PhantomData,
        }
    }

    #[inline(always)]
    pub(crate) fn raw(&self) -> &RawInertia {
        &self.raw
    }

    /// The inertia of nothing (the start of a sum).
    pub fn zero() -> Self {
        Self::from_raw(RawInertia::ZERO)
    }

    /// The mass.
    pub fn mass(&self) -> Quantity<Mass> {
        Quantity::from_si(self.raw.mass)
    }

    /// The centre of mass in `F`; `None` for a massless body.
    pub fn centre_of_mass(&self) -> Option<[Quantity<Length>; 3]> {
        (self.raw.mass > 0.0).then(|| {
            let c = self.raw.first_moment / self.raw.mass;
            [c.x, c.y, c.z].map(Quantity::from_si)
        })
    }

    /// The kinetic energy `½ Vᵀ I V` of the body moving with twist `V` (eq. 3.3).
    pub fn kinetic_energy(&self, twist: &Twist<F>) -> Quantity<Energy> {
        (*self * *twist).pair(twist) * 0.5
    }

    /// The same inertia expressed in frame `To`, by the twist transformation `G` from `F` to
    /// `To`: `I' = Aᵀ… = G⁻ᵀ I G⁻¹` (a congruence, eq. 1.84), so that `I' (G V) = A (I V)`.
    pub fn expressed_in<To: Frame>(&self, g: &TwistTransform<F, To>) -> SpatialInertia<To> {
        let g = g.as_si();
        let r = g.fixed_view::<3, 3>(0, 0).into_owned();
        // Top-right block [b×] R: b from its skew part.
        let bx = g.fixed_view::<3, 3>(0, 3) * r.transpose();
        let b = Vector3::new(bx.m32, bx.m13, bx.m21);
        SpatialInertia::from_raw(self.raw.moved(&r, &b))
    }

    /// The twist inertia as a [`Metric`] on twists (eq. 3.5): an error if it is not positive
    /// definite (a massless body, or one with a zero principal moment).
    pub fn metric(&self) -> Result<TwistInertia<F>, LinalgError> {
        TwistInertia::<F>::from_si(self.raw.matrix())
    }
}

impl<F: Frame> core::ops::Add for SpatialInertia<F> {
    type Output = SpatialInertia<F>;
    /// Bodies in one frame add: the inertia of the composite body.
    fn add(self, other: Self) -> Self {
        Self::from_raw(self.raw.add(&other.raw))
    }
}

impl<V: TypedVector, F: Frame> core::ops::Mul<V> for SpatialInertia<F>
where
    V::Shape: crate::gates::MotionOf<TwistShape<F>>,
{
    type Output = CoScrew<Prod<Mass, V::Scale>, F>;
    /// `I X`: of a twist, the momentum; of a spatial acceleration, a wrench. (Generic over the
    /// operand's shape so that a wrench is refused with a message, not a type mismatch.)
    #[inline(always)]
    fn mul(self, x: V) -> Self::Output {
        let a = x.as_si().as_slice();
        let at = |i: usize| a.get(i).copied().unwrap_or(0.0);
        let (f, n) = self.raw.apply(
            &Vector3::new(at(0), at(1), at(2)),
            &Vector3::new(at(3), at(4), at(5)),
        );
        CoScrew::from_si(crate::screw::joined(&f, &n))
    }
}

fn skew(b: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -b.z, b.y, b.z, 0.0, -b.x, -b.y, b.x, 0.0)
}
