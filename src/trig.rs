//! `sin` and `cos` of one angle together, for the chain walks (one per joint and call).
//!
//! `f64::sin_cos` is two calls into the platform's `libm` (glibc's `sin` and `cos`, 7–8 ns
//! each here), which were half of a six-joint Jacobian. The angle is reduced once and both
//! polynomials are evaluated inline: fdlibm's `__rem_pio2` (its medium case, Cody–Waite in
//! three steps, good to 151 bits), `__kernel_sin` and `__kernel_cos` (Sun Microsystems, 1993,
//! as musl and the `libm` crate carry them), whose error is below one ulp. Angles beyond
//! `2²⁰ π/2` and NaN or ±∞ take `libm::sincos`, the same algorithm with the large-argument
//! reduction.
//!
//! The constants are fdlibm's decimal strings, which parse to its hexadecimal doubles (hence
//! more digits than an `f64` holds).
#![allow(clippy::excessive_precision)]

/// `2⁵² + 2⁵¹`: added to a float below 2⁵¹ it rounds it to an integer, in the sum's low bits.
const TO_INT: f64 = 1.5 / f64::EPSILON;
const INV_PIO2: f64 = core::f64::consts::FRAC_2_PI;
// π/2 in pieces of 33 bits (`PIO2_k`, whose products with n < 2²⁰ are exact) and tails (`_T`).
const PIO2_1: f64 = 1.570_796_326_734_125_614_17;
const PIO2_1T: f64 = 6.077_100_506_506_192_249_32e-11;
const PIO2_2: f64 = 6.077_100_506_303_965_976_60e-11;
const PIO2_2T: f64 = 2.022_266_248_795_950_631_54e-21;
const PIO2_3: f64 = 2.022_266_248_711_166_455_80e-21;
const PIO2_3T: f64 = 8.478_427_660_368_899_569_97e-32;

/// `(sin x, cos x)`, each within one ulp.
#[inline(always)]
pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
    if !(x.abs() < MEDIUM) {
        return far(x);
    }
    // One angle: fdlibm's own reduction, whose second and third steps are branches that a
    // joint angle almost never takes (cheaper than the lanes' three steps always).
    let (n, y0, y1) = reduce_one(x);
    let (s, c) = (kernel_sin(y0, y1), kernel_cos(y0, y1));
    match n & 3 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

/// [`reduce`] as fdlibm writes it: the second and third steps only where the first cancelled.
#[inline(always)]
fn reduce_one(x: f64) -> (u64, f64, f64) {
    let exponent = |v: f64| ((v.to_bits() >> 52) & 0x7ff) as i64;
    let biased = x * INV_PIO2 + TO_INT;
    let n = biased.to_bits() & 3;
    let f = biased - TO_INT;
    let mut r = x - f * PIO2_1;
    let mut w = f * PIO2_1T;
    let mut y0 = r - w;
    let ex = exponent(x);
    // The next piece of π/2 and its tail, with the subtraction's rounding error carried.
    let refine = |r: f64, piece: f64, tail: f64| {
        let p = f * piece;
        let next = r - p;
        let w = f * tail - ((r - next) - p);
        (next, w, next - w)
    };
    if ex - exponent(y0) > 16 {
        (r, w, y0) = refine(r, PIO2_2, PIO2_2T);
        if ex - exponent(y0) > 49 {
            (r, w, y0) = refine(r, PIO2_3, PIO2_3T);
        }
    }
    (n, y0, (r - y0) - w)
}

/// Angles up to 2¹⁹ π/2 take the reduction below; beyond, `libm::sincos`.
const MEDIUM: f64 = 8.2e5;

/// `sin x` and `cos x` of every angle into `sines` and `cosines`, each within one ulp. The
/// angles of a chain are known together, so they go four at a time through straight-line code
/// with no branch (the reduction's three steps always taken, the quadrant chosen by selects and
/// sign bits), which the compiler runs in the lanes of vector registers; angles beyond
/// [`MEDIUM`] are patched afterwards. Two arrays rather than pairs: the callers read one value
/// at a time, and a pair read back whole from two scalar stores stalls the load.
#[inline(always)]
pub(crate) fn sin_cos_all(angles: &[f64], sines: &mut [f64], cosines: &mut [f64]) {
    const LANES: usize = 4;
    for ((xs, ss), cs) in angles
        .chunks(LANES)
        .zip(sines.chunks_mut(LANES))
        .zip(cosines.chunks_mut(LANES))
    {
        let mut x = [0.0; LANES];
        for (l, v) in x.iter_mut().zip(xs) {
            *l = *v;
        }
        let (s, c) = lanes(x);
        for (o, v) in ss.iter_mut().zip(s) {
            *o = v;
        }
        for (o, v) in cs.iter_mut().zip(c) {
            *o = v;
        }
    }
    for ((x, s), c) in angles.iter().zip(sines.iter_mut()).zip(cosines.iter_mut()) {
        if !(x.abs() < MEDIUM) {
            (*s, *c) = far(*x);
        }
    }
}

/// Beyond the medium range, NaN and ±∞: out of line, so that its large reduction does not
/// crowd the callers' loops.
#[cold]
#[inline(never)]
fn far(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

/// [`sin_cos`] of `L` angles, lane by lane in every operation.
#[inline(always)]
fn lanes<const L: usize>(x: [f64; L]) -> ([f64; L], [f64; L]) {
    let (mut sine, mut cosine) = ([0.0; L], [0.0; L]);
    for ((x, sine), cosine) in x.iter().zip(sine.iter_mut()).zip(cosine.iter_mut()) {
        let (n, y0, y1) = reduce(*x);
        let (s, c) = (kernel_sin(y0, y1), kernel_cos(y0, y1));
        // Quadrant n: (s, c), (c, −s), (−s, −c), (−c, s).
        let (a, b) = if n & 1 == 0 { (s, c) } else { (c, s) };
        *sine = f64::from_bits(a.to_bits() ^ ((n & 2) << 62));
        *cosine = f64::from_bits(b.to_bits() ^ ((n.wrapping_add(1) & 2) << 62));
    }
    (sine, cosine)
}

/// `x = n π/2 + (y₀ + y₁)` with `|y₀ + y₁| ≤ π/4` and `n` modulo 4 (fdlibm's `__rem_pio2`,
/// medium case, its three steps always taken).
#[inline(always)]
fn reduce(x: f64) -> (u64, f64, f64) {
    // Round to the nearest integer by the float adder (no `round` in `core`): the integer
    // sits in the low bits of the sum, whose lowest two are n modulo 4.
    let biased = x * INV_PIO2 + TO_INT;
    let n = biased.to_bits() & 3;
    let f = biased - TO_INT;
    // x − f π/2 in three pieces, each difference's rounding error (δ) carried into the tail:
    // fdlibm takes the second and third only where the first cancelled, and there the
    // differences are exact.
    let r1 = x - f * PIO2_1;
    let p2 = f * PIO2_2;
    let r2 = r1 - p2;
    let d2 = (r1 - r2) - p2;
    let p3 = f * PIO2_3;
    let r = r2 - p3;
    let d3 = (r2 - r) - p3;
    let w = f * PIO2_3T - d3 - d2;
    let y0 = r - w;
    (n, y0, (r - y0) - w)
}

/// `sin(x + y)` for `|x + y| ≤ π/4`, `y` the tail of the reduced angle (fdlibm's
/// `__kernel_sin`).
#[inline(always)]
fn kernel_sin(x: f64, y: f64) -> f64 {
    const S1: f64 = -1.666_666_666_666_663_243_48e-1;
    const S2: f64 = 8.333_333_333_322_489_461_24e-3;
    const S3: f64 = -1.984_126_982_985_794_931_34e-4;
    const S4: f64 = 2.755_731_370_707_006_767_89e-6;
    const S5: f64 = -2.505_076_025_340_686_341_95e-8;
    const S6: f64 = 1.589_690_995_211_550_102_21e-10;
    let z = x * x;
    let w = z * z;
    let r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
    let v = z * x;
    x - ((z * (0.5 * y - v * r) - y) - v * S1)
}

/// `cos(x + y)` for `|x + y| ≤ π/4` (fdlibm's `__kernel_cos`).
#[inline(always)]
fn kernel_cos(x: f64, y: f64) -> f64 {
    const C1: f64 = 4.166_666_666_666_660_190_37e-2;
    const C2: f64 = -1.388_888_888_887_410_957_49e-3;
    const C3: f64 = 2.480_158_728_947_672_941_78e-5;
    const C4: f64 = -2.755_731_435_139_066_330_35e-7;
    const C5: f64 = 2.087_572_321_298_174_827_90e-9;
    const C6: f64 = -1.135_964_755_778_819_482_65e-11;
    let z = x * x;
    let w = z * z;
    let r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    w + (((1.0 - w) - hz) + (z * r - x * y))
}

#[cfg(test)]
mod tests {
    use super::sin_cos;

    /// Distance in units in the last place between two finite values of one sign.
    fn ulps(a: f64, b: f64) -> u64 {
        if a == b {
            return 0;
        }
        let key = |v: f64| {
            let bits = v.to_bits() as i64;
            if bits < 0 {
                i64::MIN - bits
            } else {
                bits
            }
        };
        key(a).abs_diff(key(b))
    }

    /// Within one ulp of the platform's `sin` and `cos` (glibc's, correctly rounded in
    /// practice), on a dense sweep of joint angles, near every multiple of π/4 up to 1e4
    /// (where the reduction cancels), far out, and at the special values.
    #[test]
    fn within_one_ulp_of_the_platform() {
        let mut worst = 0;
        let mut check = |x: f64| {
            let (s, c) = sin_cos(x);
            let d = ulps(s, x.sin()).max(ulps(c, x.cos()));
            assert!(
                d <= 1,
                "x = {x:e}: ({s:e}, {c:e}) against ({:e}, {:e})",
                x.sin(),
                x.cos()
            );
            worst = worst.max(d);
        };
        for k in -2_000_000..=2_000_000 {
            check(k as f64 * 1.7e-5);
        }
        for k in 1..=40_000 {
            let m = k as f64 * core::f64::consts::FRAC_PI_4;
            for x in [
                m,
                f64::from_bits(m.to_bits() + 1),
                f64::from_bits(m.to_bits() - 1),
                -m,
            ] {
                check(x);
            }
        }
        // Both paths: the one-angle reduction and the lanes' (groups of seven, as a Panda's).
        let mut all = |x: f64| {
            check(x);
            let angles = [x, -x, 0.5 * x, x + 1.0, x - 1.0, 2.0 * x, 0.1];
            let (mut s, mut c) = ([0.0; 7], [0.0; 7]);
            super::sin_cos_all(&angles, &mut s, &mut c);
            for (a, (s, c)) in angles.iter().zip(s.iter().zip(&c)) {
                assert!(
                    ulps(*s, a.sin()) <= 1 && ulps(*c, a.cos()) <= 1,
                    "lanes at {a:e}"
                );
            }
        };
        for k in (-200_000..=200_000).step_by(7) {
            all(k as f64 * 1.7e-4);
        }
        for k in (1..=40_000).step_by(3) {
            all(k as f64 * core::f64::consts::FRAC_PI_4);
        }
        for x in [
            1e5,
            123_456.789,
            1.6e6,
            1.7e6,
            1e10,
            1e300,
            5e-324,
            1e-300,
            2.0f64.powi(-28),
        ] {
            // Both paths far out too: the lanes hand these to the large reduction.
            all(x);
            all(-x);
        }
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        assert!(sin_cos(-0.0).0.is_sign_negative());
        let (s, c) = sin_cos(f64::NAN);
        assert!(s.is_nan() && c.is_nan());
        let (s, c) = sin_cos(f64::INFINITY);
        assert!(s.is_nan() && c.is_nan());
        assert!(worst <= 1);
    }
}
