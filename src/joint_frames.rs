//! `M(q)` of a Denavit–Hartenberg chain by the composite-rigid-body algorithm in the chain's
//! joint frames, on bare numbers.
//!
//! Joint `k`'s frame `Jₖ` is where its screw is simplest: `z` along the joint axis, the
//! origin on it, so `Sₖ` is `(0, e_z)` for a revolute joint and `(e_z, 0)` for a prismatic one.
//! Standard DH: `Jₖ = ⁰Tₖ₋₁ Rz(θₖ) Tz(dₖ)`, and link `k` is fixed in it (`⁰Tₖ = Jₖ Tx(aₖ)
//! Rx(αₖ)`); modified DH: `Jₖ = ⁰Tₖ`. From `Jₖ` to `Jₖ₋₁` is four elementary motions: the
//! joint's `Tz(dₖ)` and `Rz(θₖ)`, then the fixed `Rx(α)` and `Tx(a)` of a row (standard: row
//! `k − 1`'s, `α` first; modified: row `k`'s, `a` first). Each changes a spatial inertia in a
//! few of its ten numbers and a wrench in four, where the base-frame algorithm places every
//! link by a full rotation `R I Rᵀ` and two parallel-axis shifts after composing its pose.
//!
//! The composite inertia `Iᶜₖ` of links `k..n` goes inward by those steps (Featherstone,
//! *Rigid Body Dynamics Algorithms*, §6.2), and each `Fₖ = Iᶜₖ Sₖ` goes inward to pair with
//! the screws of the joints before it: `Mⱼₖ = Sⱼᵀ (ʲX*ₖ Fₖ)` for `j ≤ k`. No link pose is
//! formed (`M(q)` does not depend on the base frame).

use crate::chain::{Convention, DhRow};
use crate::joint::JointKind;

/// A spatial inertia: mass, first moment `h = m c` and the rotational inertia about the
/// origin, its six entries `xx yy zz xy xz yz`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Body {
    mass: f64,
    h: [f64; 3],
    i: [f64; 6],
}

/// A wrench: force and moment about the origin.
#[derive(Clone, Copy)]
struct Force {
    f: [f64; 3],
    n: [f64; 3],
}

/// The motion from joint frame `Jₖ` to `Jₖ₋₁`: the joint's `Tz(d)`, `Rz(θ)` (its cosine and
/// sine), then the row's fixed part.
#[derive(Clone, Copy, Default)]
pub(crate) struct Step {
    d: f64,
    c: f64,
    s: f64,
    fixed: Fixed,
}

/// `Rx(α)` and `Tx(a)`, in the convention's order.
#[derive(Clone, Copy, Default)]
struct Fixed {
    a: f64,
    ca: f64,
    sa: f64,
    alpha_first: bool,
}

impl Body {
    /// From mass, first moment and the rotational inertia about the origin.
    pub(crate) fn new(mass: f64, h: [f64; 3], i: &nalgebra::Matrix3<f64>) -> Body {
        Body {
            mass,
            h,
            i: [
                i[(0, 0)],
                i[(1, 1)],
                i[(2, 2)],
                i[(0, 1)],
                i[(0, 2)],
                i[(1, 2)],
            ],
        }
    }

    /// Link `k`'s body, given in link frame `k`, in joint frame `Jₖ`.
    pub(crate) fn in_joint_frame(
        mut self,
        convention: Convention,
        row: &DhRow,
        trig: (f64, f64),
    ) -> Body {
        if convention == Convention::Standard {
            let (sa, ca) = trig;
            self.fixed(&Fixed {
                a: row.a.si(),
                ca,
                sa,
                alpha_first: true,
            });
        }
        self
    }

    #[inline(always)]
    fn add(&self, other: &Body) -> Body {
        let mut sum = *self;
        sum.mass += other.mass;
        for (x, y) in sum.h.iter_mut().zip(other.h) {
            *x += y;
        }
        for (x, y) in sum.i.iter_mut().zip(other.i) {
            *x += y;
        }
        sum
    }

    /// `I S` for the joint's screw in its own frame.
    #[inline(always)]
    fn times_screw(&self, kind: JointKind) -> Force {
        let [hx, hy, _] = self.h;
        match kind {
            // [m v − h × ω; I ω + h × v] with v = 0, ω = e_z.
            JointKind::Revolute => Force {
                f: [-hy, hx, 0.0],
                n: [self.i[4], self.i[5], self.i[2]],
            },
            // v = e_z, ω = 0.
            JointKind::Prismatic => Force {
                f: [0.0, 0.0, self.mass],
                n: [hy, -hx, 0.0],
            },
        }
    }

    /// The same body in coordinates turned by `Rz(c, s)`: `h ← R h`, `I ← R I Rᵀ`, whose
    /// `x y` block turns by the double angle.
    #[inline(always)]
    fn rotate_z(&mut self, c: f64, s: f64) {
        let [hx, hy, _] = self.h;
        self.h[0] = c * hx - s * hy;
        self.h[1] = s * hx + c * hy;
        let [xx, yy, _, xy, xz, yz] = self.i;
        let (c2, s2) = (c * c - s * s, 2.0 * c * s);
        let (mean, half) = (0.5 * (xx + yy), 0.5 * (xx - yy));
        self.i[0] = mean + c2 * half - s2 * xy;
        self.i[1] = mean - c2 * half + s2 * xy;
        self.i[3] = s2 * half + c2 * xy;
        self.i[4] = c * xz - s * yz;
        self.i[5] = s * xz + c * yz;
    }

    /// As [`Body::rotate_z`] for `Rx(c, s)`: the `y z` block turns.
    #[inline(always)]
    fn rotate_x(&mut self, c: f64, s: f64) {
        let [_, hy, hz] = self.h;
        self.h[1] = c * hy - s * hz;
        self.h[2] = s * hy + c * hz;
        let [_, yy, zz, xy, xz, yz] = self.i;
        let (c2, s2) = (c * c - s * s, 2.0 * c * s);
        let (mean, half) = (0.5 * (yy + zz), 0.5 * (yy - zz));
        self.i[1] = mean + c2 * half - s2 * yz;
        self.i[2] = mean - c2 * half + s2 * yz;
        self.i[5] = s2 * half + c2 * yz;
        self.i[3] = c * xy - s * xz;
        self.i[4] = s * xy + c * xz;
    }

    /// The same body about an origin `d` back along `z` (coordinates `x + d e_z`): parallel
    /// axes, `I ← I + [u×]ᵀ[r×] + [r×]ᵀ[u×]` with `u = h + ½ m r`, `h ← h + m r` (eq. 3.5).
    #[inline(always)]
    fn shift_z(&mut self, d: f64) {
        let [hx, hy, hz] = self.h;
        let uz = hz + 0.5 * self.mass * d;
        self.i[0] += 2.0 * d * uz;
        self.i[1] += 2.0 * d * uz;
        self.i[4] -= d * hx;
        self.i[5] -= d * hy;
        self.h[2] = hz + self.mass * d;
    }

    /// As [`Body::shift_z`] along `x`.
    #[inline(always)]
    fn shift_x(&mut self, a: f64) {
        let [hx, hy, hz] = self.h;
        let ux = hx + 0.5 * self.mass * a;
        self.i[1] += 2.0 * a * ux;
        self.i[2] += 2.0 * a * ux;
        self.i[3] -= a * hy;
        self.i[4] -= a * hz;
        self.h[0] = hx + self.mass * a;
    }
}

impl Force {
    /// `Sᵀ F` for the joint's screw in its own frame.
    #[inline(always)]
    fn pair(&self, kind: JointKind) -> f64 {
        match kind {
            JointKind::Revolute => self.n[2],
            JointKind::Prismatic => self.f[2],
        }
    }

    #[inline(always)]
    fn rotate_z(&mut self, c: f64, s: f64) {
        for v in [&mut self.f, &mut self.n] {
            let [x, y, _] = *v;
            v[0] = c * x - s * y;
            v[1] = s * x + c * y;
        }
    }

    #[inline(always)]
    fn rotate_x(&mut self, c: f64, s: f64) {
        for v in [&mut self.f, &mut self.n] {
            let [_, y, z] = *v;
            v[1] = c * y - s * z;
            v[2] = s * y + c * z;
        }
    }

    /// About an origin `d` back along `z`: `n ← n + d e_z × f`.
    #[inline(always)]
    fn shift_z(&mut self, d: f64) {
        self.n[0] -= d * self.f[1];
        self.n[1] += d * self.f[0];
    }

    /// About an origin `a` back along `x`: `n ← n + a e_x × f`.
    #[inline(always)]
    fn shift_x(&mut self, a: f64) {
        self.n[1] -= a * self.f[2];
        self.n[2] += a * self.f[1];
    }
}

/// The four elementary motions of a step, on what a step carries (inertias and wrenches).
trait Elementary: Sized {
    fn shift_z(&mut self, d: f64);
    fn rotate_z(&mut self, c: f64, s: f64);
    fn rotate_x(&mut self, c: f64, s: f64);
    fn shift_x(&mut self, a: f64);

    /// `Rx(α)` and `Tx(a)` in the convention's order.
    #[inline(always)]
    fn fixed(&mut self, fixed: &Fixed) {
        if fixed.alpha_first {
            self.rotate_x(fixed.ca, fixed.sa);
        }
        if fixed.a != 0.0 {
            self.shift_x(fixed.a);
        }
        if !fixed.alpha_first {
            self.rotate_x(fixed.ca, fixed.sa);
        }
    }

    /// In the parent joint's frame.
    #[inline(always)]
    fn stepped(mut self, step: &Step) -> Self {
        if step.d != 0.0 {
            self.shift_z(step.d);
        }
        self.rotate_z(step.c, step.s);
        self.fixed(&step.fixed);
        self
    }
}

impl Elementary for Body {
    #[inline(always)]
    fn shift_z(&mut self, d: f64) {
        Body::shift_z(self, d)
    }
    #[inline(always)]
    fn rotate_z(&mut self, c: f64, s: f64) {
        Body::rotate_z(self, c, s)
    }
    #[inline(always)]
    fn rotate_x(&mut self, c: f64, s: f64) {
        Body::rotate_x(self, c, s)
    }
    #[inline(always)]
    fn shift_x(&mut self, a: f64) {
        Body::shift_x(self, a)
    }
}

impl Elementary for Force {
    #[inline(always)]
    fn shift_z(&mut self, d: f64) {
        Force::shift_z(self, d)
    }
    #[inline(always)]
    fn rotate_z(&mut self, c: f64, s: f64) {
        Force::rotate_z(self, c, s)
    }
    #[inline(always)]
    fn rotate_x(&mut self, c: f64, s: f64) {
        Force::rotate_x(self, c, s)
    }
    #[inline(always)]
    fn shift_x(&mut self, a: f64) {
        Force::shift_x(self, a)
    }
}

/// Step `k` (from `Jₖ` to `Jₖ₋₁`, `k ≥ 1`) at joint value `q` whose `(sin θ, cos θ)` is
/// given; `trig` is each row's `(sin α, cos α)`. Step 0 is never taken (there is no joint before the first).
#[inline(always)]
pub(crate) fn step(
    convention: Convention,
    rows: &[DhRow],
    trig: &[(f64, f64)],
    k: usize,
    kind: JointKind,
    q: f64,
    (s, c): (f64, f64),
) -> Step {
    let Some(row) = rows.get(k) else {
        return Step::default();
    };
    let d = match kind {
        JointKind::Revolute => row.d.si(),
        JointKind::Prismatic => row.d.si() + q,
    };
    // The row whose fixed part lies between the two joint frames.
    let (fixed_row, alpha_first) = match convention {
        Convention::Standard => (k.wrapping_sub(1), true),
        Convention::Modified => (k, false),
    };
    let (a, (sa, ca)) = rows
        .get(fixed_row)
        .zip(trig.get(fixed_row))
        .map_or((0.0, (0.0, 1.0)), |(r, t)| (r.a.si(), *t));
    Step {
        d,
        c,
        s,
        fixed: Fixed {
            a,
            ca,
            sa,
            alpha_first,
        },
    }
}

/// `M(q)` into `m` (column-major `n × n`) from the steps between the joint frames and each
/// link's body in its joint frame.
///
/// Inward from the last joint: at joint `k` the composite inertia gives `Fₖ = Iᶜₖ Sₖ`, which
/// is carried inward step by step to pair with each earlier joint's screw; then the composite
/// takes step `k` and gains link `k − 1`'s body. (Carrying all the `Fᵢ` of a step side by side
/// instead, from an array, measured 13 % slower: the array's loads and stores cost more than
/// the independence gained.)
#[inline(always)]
pub(crate) fn joint_space_inertia(
    steps: &[Step],
    bodies: &[Body],
    kinds: &[JointKind],
    m: &mut [f64],
) {
    let n = bodies.len();
    let kind = |k: usize| kinds.get(k).copied().unwrap_or(JointKind::Revolute);
    let Some(mut composite) = bodies.last().copied() else {
        return;
    };
    for k in (0..n).rev() {
        let mut force = composite.times_screw(kind(k));
        if let Some(e) = m.get_mut(k * n + k) {
            *e = force.pair(kind(k));
        }
        for j in (0..k).rev() {
            if let Some(step) = steps.get(j + 1) {
                force = force.stepped(step);
            }
            let v = force.pair(kind(j));
            if let Some(e) = m.get_mut(k * n + j) {
                *e = v;
            }
            if let Some(e) = m.get_mut(j * n + k) {
                *e = v;
            }
        }
        let (Some(step), Some(body)) = (steps.get(k), k.checked_sub(1).and_then(|p| bodies.get(p)))
        else {
            break;
        };
        composite = body.add(&composite.stepped(step));
    }
}
