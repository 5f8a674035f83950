//! Kinetic-energy metrics: the twist inertia of a rigid body (eq. 3.3–3.5) and the
//! joint-space inertia matrix `M(q)` of a chain (composite-rigid-body algorithm), which is
//! the kinetic-energy joint metric (eq. 5.16, 5.31): with it, `J#` is the dynamically
//! consistent inverse of operational-space control.

use nalgebra::{Isometry3, Matrix3, Matrix6, SMatrix, Vector3};

use crate::chain::SerialChain;
use crate::dimension::{Length, Mass, MomentOfInertia, Quantity};
use crate::error::LinalgError;
use crate::frame::{Frame, TwistTransform};
use crate::joint::JointList;
use crate::metric::{Congruent, Metric};
use crate::robot::{Base, JointPositions, Joints, Robot};
use crate::screw::TwistShape;
use crate::typelevel::storage::{Length as Len, MatrixStorage};

/// The scale of the kinetic-energy joint metric of robot `R`: kg·m² for a revolute-first
/// arm, kg for a prismatic-first one, so that `|q̇|²_M` is twice a kinetic energy (eq. 5.6–5.7).
pub type JointInertiaScale<R> = Congruent<Mass, <<R as Robot>::Joints as JointList>::JacobianScale>;

/// The kinetic-energy metric of a robot's joint space, `M(q)`.
pub type JointInertia<R> = Metric<JointInertiaScale<R>, Joints<R>>;

/// The length of robot `R`'s joint space, as a type.
type JointCount<R> = <<<R as Robot>::Joints as JointList>::Shape as crate::Shape>::Len;

/// One rigid body per link of robot `R`: `[RigidBody; N]`.
pub type Bodies<R> = <JointCount<R> as Len>::Array<RigidBody>;

/// The twist metric of a rigid body expressed in frame `F`: `|V|²_M = 2 × kinetic energy`.
pub type TwistInertia<F> = Metric<Mass, TwistShape<F>>;

/// The inertial parameters of a rigid body: mass, centre of mass and principal moments.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidBody {
    /// Mass.
    pub mass: Quantity<Mass>,
    /// Principal moments of inertia at the centre of mass.
    pub principal_inertia: [Quantity<MomentOfInertia>; 3],
    /// The principal frame (origin at the centre of mass, axes along the principal axes),
    /// as a pose in the frame the body's twists are expressed in (for a link: its DH frame).
    pub principal_frame: Isometry3<f64>,
}

enum Principal {}
impl crate::space::Tag for Principal {
    fn name() -> String {
        String::from("principal frame")
    }
}
impl Frame for Principal {}

impl RigidBody {
    /// A body with its principal frame at `centre_of_mass` (metres, in the link frame) and
    /// principal axes along the link frame's axes.
    pub fn new(
        mass: Quantity<Mass>,
        centre_of_mass: [Quantity<Length>; 3],
        principal_inertia: [Quantity<MomentOfInertia>; 3],
    ) -> Self {
        let c = Vector3::new(
            centre_of_mass[0].si(),
            centre_of_mass[1].si(),
            centre_of_mass[2].si(),
        );
        RigidBody {
            mass,
            principal_inertia,
            principal_frame: Isometry3::translation(c.x, c.y, c.z),
        }
    }

    /// The twist inertia matrix in frame `F` (eq. 3.5): the principal mass-inertia matrix
    /// `M_KE = diag(m I₃, I_b)` (eq. 3.4) moved by congruence `G_vᵀ M_KE G_v`, where `G_v`
    /// takes twists in `F` to the principal frame. An error if the mass or a moment is not
    /// positive and finite.
    pub fn twist_inertia<F: Frame>(&self) -> Result<TwistInertia<F>, LinalgError> {
        let m = self.mass.si();
        let [a, b, c] = self.principal_inertia.map(Quantity::si);
        let principal =
            Metric::<Mass, TwistShape<Principal>>::from_diagonal_si([m, m, m, a, b, c])?;
        let g = TwistTransform::<F, Principal>::from_pose(&self.principal_frame.inverse());
        principal.congruence(&g)
    }
}

fn skew(b: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -b.z, b.y, b.z, 0.0, -b.x, -b.y, b.x, 0.0)
}

/// The 6×6 twist inertia of a body, expressed in the base frame and referenced to the base
/// origin, from its twist inertia in its link frame and the link's pose `⁰Tₖ`.
fn to_base(m_link: &Matrix6<f64>, pose: &Isometry3<f64>) -> Matrix6<f64> {
    // ᵏV = G ⁰V with G the twist transform base → link; M₀ = Gᵀ M_k G (eq. 1.84).
    let inv = pose.inverse();
    let r = *inv.rotation.to_rotation_matrix().matrix();
    let b = inv.translation.vector;
    let mut g = Matrix6::zeros();
    g.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
    g.fixed_view_mut::<3, 3>(0, 3).copy_from(&(skew(&b) * r));
    g.fixed_view_mut::<3, 3>(3, 3).copy_from(&r);
    g.transpose() * m_link * g
}

impl<R: Robot> SerialChain<R> {
    /// The joint-space inertia matrix `M(q)` by the composite-rigid-body algorithm, from the
    /// bodies carried by links `1..=n` (body `k` moves with DH frame `k`; its principal frame
    /// is given in that frame; one body per joint, checked by the type). An error if a body's
    /// inertia is not positive definite, or if `M(q)` is not (a massless distal chain).
    ///
    /// In the base frame, with `Sⱼ` the unit screw of joint `j` (column `j` of `⁰J`) and
    /// `Iᶜᵢ = Σ_{k ≥ i} Iₖ` the composite inertia of links `i..n`,
    /// `Mᵢⱼ = Sᵢᵀ Iᶜ_{max(i,j)} Sⱼ`.
    #[allow(clippy::indexing_slicing)] // Indices run over 0..n for arrays and matrices of n = the joint count.
    pub fn joint_inertia(
        &self,
        q: &JointPositions<R>,
        bodies: &Bodies<R>,
    ) -> Result<JointInertia<R>, LinalgError> {
        let bodies = bodies.as_ref();
        let n = self.joints();
        let jac = self.jacobian_base(q);
        let s = |j: usize| -> nalgebra::Vector6<f64> {
            nalgebra::Vector6::from_fn(|r, _| jac.get(r, j).unwrap_or(0.0))
        };
        let mut composite = [Matrix6::<f64>::zeros(); 17];
        for k in (0..n.min(16)).rev() {
            let Some(body) = bodies.get(k) else { continue };
            let mk = body.twist_inertia::<Base<R>>()?;
            let pose = self
                .link_pose(k + 1, q)
                .unwrap_or_else(|_| Isometry3::identity());
            let mut local = Matrix6::zeros();
            local.copy_from_slice(mk.matrix().as_si().as_slice());
            composite[k] = composite[k + 1] + to_base(&local, &pose);
        }
        let mut m: SMatrix<f64, 16, 16> = SMatrix::zeros();
        for i in 0..n.min(16) {
            for j in 0..=i {
                let v = (s(i).transpose() * composite[i] * s(j))[(0, 0)];
                m[(i, j)] = v;
                m[(j, i)] = v;
            }
        }
        let storage = MatrixStorage::from_fn(|i, j| m[(i, j)]);
        JointInertia::<R>::from_si(storage)
    }

    /// The base-frame Jacobian as raw storage (a helper for the dynamics).
    fn jacobian_base(&self, q: &JointPositions<R>) -> <JointCount<R> as Len>::Rows<6> {
        match self.jacobian::<0>(q) {
            Ok(j) => j.into_si(),
            Err(_) => MatrixStorage::zeros(),
        }
    }
}
