//! The dynamics of a DH arm written by hand on raw nalgebra: what `benches/dynamics.rs`
//! compares kinestat's typed dynamics with (and what a careful hand-written version does).

use kinestat::chain::{Convention, SerialChain};
use kinestat::inertia::RigidBody;
use kinestat::robot::Robot;
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

/// One link on bare numbers: DH parameters, `(sin α, cos α)`, and its body in its link frame.
#[derive(Clone, Copy)]
struct RawLink {
    d: f64,
    a: f64,
    theta: f64,
    trig: (f64, f64),
    mass: f64,
    centre_of_mass: Vector3<f64>,
    inertia_c: Matrix3<f64>,
    first_moment: Vector3<f64>,
    rotational: Matrix3<f64>,
}

/// The same arm as a kinestat chain and bodies, on bare numbers.
pub struct RawArm<const N: usize> {
    modified: bool,
    links: [RawLink; N],
    gravity: Vector3<f64>,
}

pub fn raw_arm<R: Robot, const N: usize>(
    chain: &SerialChain<R>,
    bodies: &[RigidBody; N],
) -> RawArm<N> {
    let rows = chain.rows();
    let links = core::array::from_fn(|k| {
        let row = rows[k];
        let body = bodies[k];
        let m = body.mass().si();
        let c = Vector3::from(body.centre_of_mass().map(|x| x.si()));
        let i_c = Matrix3::from_fn(|i, j| body.inertia_tensor()[i][j].si());
        RawLink {
            d: row.d.si(),
            a: row.a.si(),
            theta: row.theta.si(),
            trig: row.alpha.si().sin_cos(),
            mass: m,
            centre_of_mass: c,
            inertia_c: i_c,
            first_moment: m * c,
            // Parallel axes: Iₒ = I_c + m (|c|² I − c cᵀ).
            rotational: i_c + (Matrix3::identity() * c.norm_squared() - c * c.transpose()) * m,
        }
    });
    RawArm {
        modified: chain.convention() == Convention::Modified,
        links,
        gravity: Vector3::new(0.0, 0.0, -9.80665),
    }
}

#[inline(always)]
fn snap(x: f64) -> f64 {
    if x.abs() < 1e-15 {
        0.0
    } else {
        x
    }
}

/// Per link: the base-frame rotation and origin of its frame and its joint's axis `(z, p)`.
#[derive(Clone, Copy)]
struct State {
    r: Matrix3<f64>,
    p: Vector3<f64>,
    sv: Vector3<f64>,
    sw: Vector3<f64>,
}

impl<const N: usize> RawArm<N> {
    /// Link `k`'s frame from link `k − 1`'s (`r`, `p`), and joint `k`'s screw.
    #[inline(always)]
    fn step(&self, k: usize, qk: f64, r: &mut Matrix3<f64>, p: &mut Vector3<f64>) -> State {
        let l = &self.links[k];
        let (st, ct) = (l.theta + qk).sin_cos();
        let (st, ct) = (snap(st), snap(ct));
        let (sa, ca) = l.trig;
        let (lr, lp) = if self.modified {
            (
                Matrix3::new(ct, -st, 0.0, st * ca, ct * ca, -sa, st * sa, ct * sa, ca),
                Vector3::new(l.a, -sa * l.d, ca * l.d),
            )
        } else {
            (
                Matrix3::new(ct, -st * ca, st * sa, st, ct * ca, -ct * sa, 0.0, sa, ca),
                Vector3::new(l.a * ct, l.a * st, l.d),
            )
        };
        // Standard: the joint turns about z of the previous frame; modified: of its own.
        let (z_prev, o_prev) = (r.column(2).into_owned(), *p);
        *p += *r * lp;
        *r *= lr;
        let (z, o) = if self.modified {
            (r.column(2).into_owned(), *p)
        } else {
            (z_prev, o_prev)
        };
        State {
            r: *r,
            p: *p,
            sv: o.cross(&z),
            sw: z,
        }
    }

    /// The link's (mass, first moment, rotational inertia) in the base frame.
    #[inline(always)]
    fn placed(&self, k: usize, s: &State) -> (f64, Vector3<f64>, Matrix3<f64>) {
        let l = &self.links[k];
        let h = s.r * l.first_moment;
        let shift = |a: &Vector3<f64>, b: &Vector3<f64>| {
            let mut o = a * b.transpose();
            o += o.transpose();
            Matrix3::from_diagonal_element(2.0 * a.dot(b)) - o
        };
        (
            l.mass,
            h + s.p * l.mass,
            s.r * l.rotational * s.r.transpose()
                + shift(&s.p, &s.p) * (0.5 * l.mass)
                + shift(&h, &s.p),
        )
    }

    /// One pass out (FK, twists, accelerations, link wrenches, placed inertias) and one in
    /// (joint forces, composite inertias, `M`), as the typed code does.
    #[inline(always)]
    fn sweep(
        &self,
        q: &SVector<f64, N>,
        qd: Option<&SVector<f64, N>>,
        qdd: Option<&SVector<f64, N>>,
        inertia: bool,
    ) -> (SVector<f64, N>, SMatrix<f64, N, N>) {
        let (mut r, mut p) = (Matrix3::identity(), Vector3::zeros());
        let (mut v, mut w) = (Vector3::zeros(), Vector3::zeros());
        let (mut av, mut aw) = (-self.gravity, Vector3::zeros());
        let mut out = [(
            State { r, p, sv: p, sw: p },
            [Vector3::zeros(); 2],
            (0.0, p, r),
        ); N];
        for k in 0..N {
            let s = self.step(k, q[k], &mut r, &mut p);
            out[k].0 = s;
            if let Some(qd) = qd {
                let (jv, jw) = (s.sv * qd[k], s.sw * qd[k]);
                v += jv;
                w += jw;
                // V × (S q̇).
                av += w.cross(&jv) + v.cross(&jw);
                aw += w.cross(&jw);
                if let Some(qdd) = qdd {
                    av += s.sv * qdd[k];
                    aw += s.sw * qdd[k];
                }
                // The wrench about the centre of mass, moved to the origin: f = m a_c,
                // n = R (I_c α_l + ω_l × I_c ω_l) + c × f.
                let l = &self.links[k];
                let c = s.r * l.centre_of_mass + s.p;
                let v_c = v + w.cross(&c);
                let a_c = av + aw.cross(&c) + w.cross(&v_c);
                let f = a_c * l.mass;
                let (w_l, alpha_l) = (s.r.tr_mul(&w), s.r.tr_mul(&aw));
                let n_l = l.inertia_c * alpha_l + w_l.cross(&(l.inertia_c * w_l));
                out[k].1 = [f, s.r * n_l + c.cross(&f)];
            }
            if inertia {
                out[k].2 = self.placed(k, &s);
            }
        }
        let mut tau = SVector::<f64, N>::zeros();
        let mut mm = SMatrix::<f64, N, N>::zeros();
        let (mut f, mut n) = (Vector3::zeros(), Vector3::zeros());
        let (mut m, mut h, mut io) = (0.0, Vector3::zeros(), Matrix3::zeros());
        for k in (0..N).rev() {
            let s = &out[k].0;
            if qd.is_some() {
                f += out[k].1[0];
                n += out[k].1[1];
                tau[k] = s.sv.dot(&f) + s.sw.dot(&n);
            }
            if inertia {
                let (mk, hk, ik) = out[k].2;
                m += mk;
                h += hk;
                io += ik;
                let cf = s.sv * m - h.cross(&s.sw);
                let cn = io * s.sw + h.cross(&s.sv);
                for i in 0..=k {
                    let x = out[i].0.sv.dot(&cf) + out[i].0.sw.dot(&cn);
                    mm[(i, k)] = x;
                    mm[(k, i)] = x;
                }
            }
        }
        (tau, mm)
    }

    #[inline(always)]
    pub fn rnea(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        qdd: &SVector<f64, N>,
    ) -> SVector<f64, N> {
        self.sweep(q, Some(qd), Some(qdd), false).0
    }

    #[inline(always)]
    pub fn crba(&self, q: &SVector<f64, N>) -> SMatrix<f64, N, N> {
        self.sweep(q, None, None, true).1
    }

    #[inline(always)]
    pub fn forward(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        tau: &SVector<f64, N>,
    ) -> Option<SVector<f64, N>> {
        let (bias, m) = self.sweep(q, Some(qd), None, true);
        let chol = nalgebra::Cholesky::new(m)?;
        Some(chol.solve(&(tau - bias)))
    }
}
