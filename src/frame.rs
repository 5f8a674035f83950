//! Frames as phantom types, and the coordinate transformations of twists and wrenches
//! between them (eq. 1.4, 1.16).
//!
//! A frame belongs to a robot or to the world. A robot's link frames are
//! [`Link<R, I>`](crate::robot::Link) (the Denavit–Hartenberg frame of link `I` of robot `R`;
//! [`Base<R>`](crate::robot::Base) is `Link<R, 0>`), so frame 2 of one arm is not frame 2 of
//! another; frames of the world, a camera or a fixture are declared with
//! [`frame!`](crate::frame!). A [`TwistTransform<From, To>`] (`G`, eq. 1.4)
//! maps twists in `From` to twists in `To`, a [`WrenchTransform<From, To>`] (`A`, eq. 1.16)
//! does the same for wrenches; both are typed matrices, so they compose only when frames
//! chain and a twist in the wrong frame does not multiply:
//!
//! ```
//! use kinestat::frame::TwistTransform;
//! use kinestat::robot::{Base, Link};
//! use kinestat::screw::Twist;
//! use kinestat::units::{m, s, rad};
//! use nalgebra::{Rotation3, Vector3};
//! kinestat::robot!(pub Arm: kinestat::joint::Rr);
//! kinestat::frame!(pub Tool);
//! let g1 = TwistTransform::<Base<Arm>, Link<Arm, 1>>::new(Rotation3::identity(), Vector3::new(0.0, 1.0, 0.0));
//! let g2 = TwistTransform::<Link<Arm, 1>, Tool>::new(Rotation3::from_euler_angles(0.0, 0.0, 0.3), Vector3::zeros());
//! let g = g2 * g1;                                  // Base → Tool
//! let v = Twist::<Base<Arm>>::new([0.0 * m / s; 3], [0.0 * rad / s, 0.0 * rad / s, 1.0 * rad / s]);
//! let _in_tool: Twist<Tool> = g * v;
//! ```
//!
//! ```compile_fail
//! use kinestat::frame::TwistTransform;
//! use kinestat::robot::{Base, Link};
//! use nalgebra::{Rotation3, Vector3};
//! kinestat::robot!(pub Arm: kinestat::joint::Rrr);
//! let g1 = TwistTransform::<Base<Arm>, Link<Arm, 1>>::new(Rotation3::identity(), Vector3::zeros());
//! let g3 = TwistTransform::<Link<Arm, 2>, Link<Arm, 3>>::new(Rotation3::identity(), Vector3::zeros());
//! let _ = g3 * g1; // frames do not chain: Link<Arm, 1> ≠ Link<Arm, 2>
//! ```

use nalgebra::{Isometry3, Matrix3, Matrix6, Rotation3, Vector3};

use crate::dimension::Dimensionless;
use crate::matrix::Matrix;
use crate::screw::{TwistShape, WrenchShape};

pub use crate::space::Frame;

/// Declares a frame of its own (the world, a camera, a fixture): `kinestat::frame!(pub World);`.
/// A robot's link frames come with the robot ([`robot!`](crate::robot!)).
#[macro_export]
macro_rules! frame {
    ($(#[$meta:meta])* $vis:vis $name:ident) => {
        $(#[$meta])*
        #[derive(Debug)]
        $vis enum $name {}
        impl $crate::space::Tag for $name {
            fn write_name(
                out: &mut ::core::fmt::Formatter<'_>,
            ) -> ::core::fmt::Result {
                out.write_str(stringify!($name))
            }
        }
        impl $crate::frame::Frame for $name {}
    };
}

/// The twist transformation `G` from frame `From` to frame `To` (eq. 1.4):
/// `ᵀᵒV = G ᶠʳᵒᵐV` with `G = [[R, [b×]R], [0, R]]`. A dimensionless matrix whose top-right
/// block is in metres.
pub type TwistTransform<From, To> = Matrix<Dimensionless, TwistShape<To>, TwistShape<From>>;

/// The wrench transformation `A` from frame `From` to frame `To` (eq. 1.16):
/// `A = G⁻ᵀ = [[R, 0], [[b×]R, R]]`.
pub type WrenchTransform<From, To> = Matrix<Dimensionless, WrenchShape<To>, WrenchShape<From>>;

#[inline(always)]
fn skew(b: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -b.z, b.y, b.z, 0.0, -b.x, -b.y, b.x, 0.0)
}

#[inline(always)]
fn blocks(tl: Matrix3<f64>, tr: Matrix3<f64>, bl: Matrix3<f64>, br: Matrix3<f64>) -> Matrix6<f64> {
    let mut m = Matrix6::zeros();
    m.fixed_view_mut::<3, 3>(0, 0).copy_from(&tl);
    m.fixed_view_mut::<3, 3>(0, 3).copy_from(&tr);
    m.fixed_view_mut::<3, 3>(3, 0).copy_from(&bl);
    m.fixed_view_mut::<3, 3>(3, 3).copy_from(&br);
    m
}

impl<From: Frame, To: Frame> TwistTransform<From, To> {
    /// `G` from the rotation `R` taking `From`-coordinates to `To`-coordinates and the vector
    /// `b` (in `To` coordinates, metres) from the new reference point (the origin of `To`) to
    /// the old one (the origin of `From`) — the seed's convention (eq. 1.4, 4.21).
    pub fn new(rotation: Rotation3<f64>, b: Vector3<f64>) -> Self {
        let r = *rotation.matrix();
        Self::from_si(blocks(r, skew(&b) * r, Matrix3::zeros(), r))
    }

    /// `G` from the pose of `From` seen in `To` (`ᵀᵒT_From`, an nalgebra isometry).
    pub fn from_pose(pose: &Isometry3<f64>) -> Self {
        Self::new(pose.rotation.to_rotation_matrix(), pose.translation.vector)
    }

    /// `G⁻¹`, in closed form (eq. 1.10): `[[Rᵀ, −Rᵀ[b×]], [0, Rᵀ]]`.
    pub fn inverse(&self) -> TwistTransform<To, From> {
        let g = self.as_si();
        let rt = g.fixed_view::<3, 3>(0, 0).transpose();
        let tr = g.fixed_view::<3, 3>(0, 3).into_owned();
        // tr = [b×] R  ⇒  −Rᵀ[b×] = −Rᵀ tr Rᵀ.
        TwistTransform::<To, From>::from_si(blocks(rt, -rt * tr * rt, Matrix3::zeros(), rt))
    }

    /// The wrench transformation between the same frames, `A = G⁻ᵀ` (eq. 1.17–1.18).
    pub fn wrench_transform(&self) -> WrenchTransform<From, To> {
        let inv = self.inverse();
        WrenchTransform::<From, To>::from_si(inv.as_si().transpose())
    }
}
