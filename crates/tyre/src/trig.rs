//! The arctangent, sine and cosine of the Magic Formula, eight at a time.
//!
//! An evaluation's eight Magic Formulas (`Fx0`, `Fy0`, `Gxα`, `Gxα0`, `Gyκ`, `Gyκ0`, the trail,
//! `SVyκ`) are independent, so they go through each stage (inner arctangent, outer arctangent,
//! sine or cosine) side by side: [`atan8`] and [`sin_cos8`] take the eight arguments as one
//! `wide::f64x8`, which on the baseline x86-64 target is four SSE2 registers whose operations
//! are issued interleaved, and the processor overlaps them. The approximations have no calls
//! and no branches on the argument (the sine's rare fallback aside). The system library's
//! functions are opaque calls evaluated one after another (and its arctangent saves and
//! restores the rounding mode); the `libm` crate's are not inlined across crates and branch on
//! the argument, and measured no faster in the tyre.
//!
//! The approximations are those of fdlibm, the freely distributable C mathematical library of
//! Sun Microsystems (Copyright (C) 1993 by Sun Microsystems, Inc. "Permission to use, copy,
//! modify, and distribute this software is freely granted, provided that this notice is
//! preserved."), with its published coefficients:
//!
//! - arctangent: `s_atan.c`'s odd polynomial for `|y| ≤ 7/16`,
//!   `atan y ≈ y − y³ (a₀ + a₁ y² + … + a₁₀ y²⁰)`; the argument `a = |x|` is brought into that
//!   interval by `atan a = π/4 + atan((a − 1)/(a + 1))` for `7/16 < a ≤ 39/16` and
//!   `atan a = π/2 + atan(−1/a)` above (two of `s_atan.c`'s four reductions, so that one
//!   division serves every lane), with `π/4` and `π/2` in two parts.
//! - sine and cosine: the kernels `k_sin.c`, `k_cos.c` on `|y| ≤ π/4` (degree 13 and 14, with
//!   the tail of the reduced argument), after the Cody–Waite reduction of `e_rem_pio2.c`'s
//!   medium case, `y = x − n π/2` with `π/2` in a 33-bit and a 53-bit part (85 bits).
//!
//! Range and accuracy (the tests sweep both against `f64::atan`, `f64::sin`, `f64::cos`): the
//! arctangent takes any `x`, with relative error below 2 units in the last place (`4.5e-16`),
//! `atan(±∞) = ±π/2`, `atan(±0) = ±0`, NaN for NaN. The sine and cosine reduce
//! `|x| < 2²⁰ π/2`, with the same error bound; a lane they cannot reduce to 85 bits (larger,
//! within `2⁻¹⁶ |x|` of a nonzero multiple of `π/2` where the reduction cancels, infinite or
//! NaN) is handed to `f64::sin_cos`, a branch the tyre's angles (below `C π/2` for a shape
//! factor `C`) do not take in practice.

// Reason: the coefficients are fdlibm's published decimal values, digit for digit.
#![allow(clippy::excessive_precision)]
// Reason: every function here must dissolve into its caller's straight-line code (a call
// would serialise the lanes and spill them); LLVM declines to inline the larger ones.
#![allow(clippy::inline_always)]

use std::ops::{Add, BitAnd, BitOr, BitXor, Mul, Not, Shl, Sub};

use wide::{f64x2, f64x8, u64x2, u64x8};

/// The lane operations the approximations use, for the `wide` vectors of two and eight
/// lanes (masks are all-ones or all-zeros lanes, as `wide`'s comparisons give them).
trait Lanes:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + std::ops::Div<Output = Self>
    + BitAnd<Output = Self>
    + BitOr<Output = Self>
    + BitXor<Output = Self>
    + Not<Output = Self>
{
    /// The lanes' bits as unsigned integers.
    type Bits: Copy
        + Add<Output = Self::Bits>
        + Sub<Output = Self::Bits>
        + BitAnd<Output = Self::Bits>
        + Shl<u32, Output = Self::Bits>;
    fn splat(x: f64) -> Self;
    fn splat_bits(x: u64) -> Self::Bits;
    fn abs(self) -> Self;
    fn gt(self, other: Self) -> Self;
    fn ge(self, other: Self) -> Self;
    fn lt(self, other: Self) -> Self;
    /// `if self { yes } else { no }` lane by lane, `self` a mask.
    fn pick(self, yes: Self, no: Self) -> Self;
    fn to_bits(self) -> Self::Bits;
    fn from_bits(bits: Self::Bits) -> Self;
}

macro_rules! lanes {
    ($f:ty, $u:ty) => {
        impl Lanes for $f {
            type Bits = $u;
            #[inline(always)]
            fn splat(x: f64) -> Self {
                <$f>::splat(x)
            }
            #[inline(always)]
            fn splat_bits(x: u64) -> $u {
                <$u>::splat(x)
            }
            #[inline(always)]
            fn abs(self) -> Self {
                <$f>::abs(self)
            }
            #[inline(always)]
            fn gt(self, other: Self) -> Self {
                self.simd_gt(other)
            }
            #[inline(always)]
            fn ge(self, other: Self) -> Self {
                self.simd_ge(other)
            }
            #[inline(always)]
            fn lt(self, other: Self) -> Self {
                self.simd_lt(other)
            }
            #[inline(always)]
            fn pick(self, yes: Self, no: Self) -> Self {
                self.select(yes, no)
            }
            #[inline(always)]
            fn to_bits(self) -> $u {
                <$f>::to_bits(self)
            }
            #[inline(always)]
            fn from_bits(bits: $u) -> Self {
                <$f>::from_bits(bits)
            }
        }
    };
}
lanes!(f64x2, u64x2);
lanes!(f64x8, u64x8);

/// `s_atan.c`'s `aT[0..=10]`.
const AT: [f64; 11] = [
    3.333_333_333_333_293_180_27e-1,
    -1.999_999_999_987_648_324_76e-1,
    1.428_571_427_250_346_637_11e-1,
    -1.111_111_040_546_235_578_80e-1,
    9.090_887_133_436_506_561_96e-2,
    -7.691_876_205_044_829_994_95e-2,
    6.661_073_137_387_531_206_69e-2,
    -5.833_570_133_790_573_486_45e-2,
    4.976_877_994_615_932_360_17e-2,
    -3.653_157_274_421_691_552_70e-2,
    1.628_582_011_536_578_236_23e-2,
];
/// `π/4` in two parts (`s_atan.c`'s `atanhi[1]`, the double nearest `π/4`, and `atanlo[1]`);
/// `π/2` is twice each, exactly.
const PIO4_HI: f64 = std::f64::consts::FRAC_PI_4;
const PIO4_LO: f64 = 3.061_616_997_868_383_017_93e-17;

/// `atan x` (radians, in `[−π/2, π/2]`) of every lane.
#[inline(always)]
fn atan_lanes<L: Lanes>(x: L) -> L {
    let k = L::splat;
    let one = k(1.0);
    let a = x.abs();
    let mid = a.gt(k(0.4375)); // 7/16
    let far = a.gt(k(2.4375)); // 39/16
    // y = n/d: a/1, (a − 1)/(a + 1) or −1/a, as n = (a, or 0 where far) − c, d = s + c a
    // with c = 1 past 7/16, s = 0 past 39/16 (masking rather than multiplying keeps a = ∞).
    let c = mid & one;
    let s = !far & one;
    let y = ((!far & a) - c) / (s + c * a);
    // The offset is 0, π/4 or π/2: (c + [far]) π/4.
    let quarters = c + (far & one);
    // Estrin's scheme for a₀ + a₁ z + … + a₁₀ z¹⁰ (z = y²): fewer dependent steps than Horner.
    let z = y * y;
    let z2 = z * z;
    let z4 = z2 * z2;
    let z8 = z4 * z4;
    let t = |i: usize| k(AT[i]);
    let p03 = (t(0) + z * t(1)) + z2 * (t(2) + z * t(3));
    let p47 = (t(4) + z * t(5)) + z2 * (t(6) + z * t(7));
    let p8a = (t(8) + z * t(9)) + z2 * t(10);
    let p = (p03 + z4 * p47) + z8 * p8a;
    let r = quarters * k(PIO4_HI) - ((y * z * p - quarters * k(PIO4_LO)) - y);
    // r ≥ 0 (or NaN): give it the sign of x.
    r ^ (x & k(-0.0))
}

/// `k_sin.c`'s `S1..=S6`.
const S: [f64; 6] = [
    -1.666_666_666_666_663_243_48e-1,
    8.333_333_333_322_489_461_24e-3,
    -1.984_126_982_985_794_931_34e-4,
    2.755_731_370_707_006_767_89e-6,
    -2.505_076_025_340_686_341_95e-8,
    1.589_690_995_211_550_102_21e-10,
];
/// `k_cos.c`'s `C1..=C6`.
const C: [f64; 6] = [
    4.166_666_666_666_660_190_37e-2,
    -1.388_888_888_887_410_957_49e-3,
    2.480_158_728_947_672_941_78e-5,
    -2.755_731_435_139_066_330_35e-7,
    2.087_572_321_298_174_827_90e-9,
    -1.135_964_755_778_819_482_65e-11,
];
/// `2/π` (`e_rem_pio2.c`'s `invpio2`, the double nearest), and `π/2` as a 33-bit part and the
/// 53-bit rest (`pio2_1`, `pio2_1t`).
const INV_PIO2: f64 = std::f64::consts::FRAC_2_PI;
const PIO2_1: f64 = 1.570_796_326_734_125_614_17e0;
const PIO2_1T: f64 = 6.077_100_506_506_192_249_32e-11;
/// `1.5 · 2⁵²`: adding it rounds to an integer held in the low bits.
const TO_INT: f64 = 6_755_399_441_055_744.0;
/// `2²⁰ π/2`: below it `n · PIO2_1` is exact.
const REDUCE_MAX: f64 = 1_048_576.0 * std::f64::consts::FRAC_PI_2;

/// `(sin x, cos x, exact)` of every lane: `exact` is a mask, clear where the reduction is not
/// good to 85 bits (module docs) and the caller must take `f64::sin_cos`.
#[inline(always)]
fn sin_cos_lanes<L: Lanes>(x: L) -> (L, L, L) {
    let k = L::splat;
    let shifted = x * k(INV_PIO2) + k(TO_INT);
    let n = shifted - k(TO_INT);
    let r = x - n * k(PIO2_1);
    let w = n * k(PIO2_1T);
    let y = r - w;
    let tail = (r - y) - w;
    // `k_sin.c`: sin(y + tail) for |y| ≤ π/4, |tail| ≤ ulp(y)/2.
    let z = y * y;
    let z2 = z * z;
    let t = |i: usize| k(S[i]);
    let rs = t(1) + z * (t(2) + z * t(3)) + z * z2 * (t(4) + z * t(5));
    let v = z * y;
    let sin = y - ((z * (k(0.5) * tail - v * rs) - tail) - v * t(0));
    // `k_cos.c`: cos(y + tail).
    let t = |i: usize| k(C[i]);
    let rc = z * (t(0) + z * (t(1) + z * t(2))) + z2 * z2 * (t(3) + z * (t(4) + z * t(5)));
    let hz = k(0.5) * z;
    let one_minus = k(1.0) - hz;
    let cos = one_minus + (((k(1.0) - one_minus) - hz) + (z * rc - y * tail));
    // The low bits of `shifted` are n in two's complement: bit 0 swaps sine and cosine,
    // bit 1 negates the sine, bit 1 of n + 1 the cosine.
    let q = shifted.to_bits();
    let one = L::splat_bits(1);
    let two = L::splat_bits(2);
    let swap = L::from_bits(L::splat_bits(0) - (q & one));
    let sin_x = swap.pick(cos, sin) ^ L::from_bits((q & two) << 62);
    let cos_x = swap.pick(sin, cos) ^ L::from_bits(((q + one) & two) << 62);
    // |y| ≥ 2⁻¹⁶ |x| holds at n = 0 (y = x) and fails for NaN.
    let ax = x.abs();
    let exact = ax.lt(k(REDUCE_MAX)) & y.abs().ge(ax * k(1.0 / 65_536.0));
    (sin_x, cos_x, exact)
}

/// `atan x` of each of the eight lanes.
#[inline(always)]
pub(crate) fn atan8(x: f64x8) -> f64x8 {
    atan_lanes(x)
}

/// `atan x` of both.
#[inline(always)]
pub(crate) fn atan2_lanes(x: [f64; 2]) -> [f64; 2] {
    atan_lanes(f64x2::new(x)).to_array()
}

/// `atan x`.
#[inline(always)]
pub(crate) fn atan(x: f64) -> f64 {
    atan_lanes(f64x2::splat(x)).to_array()[0]
}

/// `(sin x, cos x)` of each of the eight lanes, as arrays: returned in vector registers
/// instead, the evaluation measured twice as slow with the tyre on the benchmark's stack (as
/// fast with it on the heap).
#[inline(always)]
pub(crate) fn sin_cos8(x: f64x8) -> ([f64; 8], [f64; 8]) {
    let (s, c, exact) = sin_cos_lanes(x);
    reduced_or_library(
        x.to_array(),
        exact.all(),
        [s, c, exact].map(f64x8::to_array),
    )
}

/// `(sin x, cos x)` of both.
#[inline(always)]
pub(crate) fn sin_cos2(x: [f64; 2]) -> ([f64; 2], [f64; 2]) {
    let (s, c, exact) = sin_cos_lanes(f64x2::new(x));
    reduced_or_library(x, exact.all(), [s, c, exact].map(f64x2::to_array))
}

/// The lanes' sines and cosines `[sin, cos, exact]` as the reduction gave them where
/// `all_exact`, else with the lanes it could not take from [`sin_cos_fallback`].
#[inline(always)]
fn reduced_or_library<const N: usize>(
    x: [f64; N],
    all_exact: bool,
    [sin, cos, exact]: [[f64; N]; 3],
) -> ([f64; N], [f64; N]) {
    if all_exact {
        (sin, cos)
    } else {
        sin_cos_fallback(x, sin, cos, exact)
    }
}

/// `(sin x, cos x)`.
#[inline(always)]
pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
    let ([s, _], [c, _]) = sin_cos2([x, x]);
    (s, c)
}

/// `e_exp.c`'s `P1..=P5`, `ln 2` as a 32-bit part and the rest (`ln2_hi`, `ln2_lo`), and
/// `1/ln 2` (`invln2`, the double nearest).
const P: [f64; 5] = [
    1.666_666_666_666_660_190_37e-1,
    -2.777_777_777_701_559_338_42e-3,
    6.613_756_321_437_934_361_17e-5,
    -1.653_390_220_546_525_153_90e-6,
    4.138_136_797_057_238_460_39e-8,
];
const LN2_HI: f64 = 6.931_471_803_691_238_164_90e-1;
const LN2_LO: f64 = 1.908_214_929_270_587_700_02e-10;
const INV_LN2: f64 = std::f64::consts::LOG2_E;
/// Below this `|x|`, `2ᵏ` for `k = round(x/ln 2)` is a normal number.
const EXP_MAX: f64 = 708.0;

/// `exp x`: `e_exp.c`, `x = k ln 2 + r` with `|r| ≤ ln 2 / 2` and
/// `exp r = 1 + r + r c/(2 − c)`, `c = r − r² (P1 + P2 r² + … + P5 r⁸)`, times `2ᵏ`. Relative
/// error below one unit in the last place for `|x| < 708`; beyond (and for NaN) it is
/// `f64::exp`.
#[inline(always)]
pub(crate) fn exp(x: f64) -> f64 {
    if x.is_nan() || x.abs() >= EXP_MAX {
        return x.exp();
    }
    let k = (x * INV_LN2 + TO_INT) - TO_INT;
    let hi = x - k * LN2_HI;
    let lo = k * LN2_LO;
    let r = hi - lo;
    let rr = r * r;
    let c = r - rr * (P[0] + rr * (P[1] + rr * (P[2] + rr * (P[3] + rr * P[4]))));
    let y = 1.0 + (r * c / (2.0 - c) - lo + hi);
    // 2ᵏ from its exponent bits; |k| ≤ 1022 here.
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let scale = f64::from_bits(((k as i64 + 1023) as u64) << 52);
    y * scale
}

/// `f64::sin_cos` in the lanes the reduction could not take (module docs): out of line, as
/// the tyre never needs it in practice.
#[cold]
#[inline(never)]
fn sin_cos_fallback<const N: usize>(
    x: [f64; N],
    mut sin: [f64; N],
    mut cos: [f64; N],
    exact: [f64; N],
) -> ([f64; N], [f64; N]) {
    for k in 0..N {
        if exact[k].to_bits() == 0 {
            (sin[k], cos[k]) = x[k].sin_cos();
        }
    }
    (sin, cos)
}

#[cfg(test)]
#[allow(clippy::float_cmp)] // Reason: the special values are exact.
mod tests {
    use super::{atan, atan8, exp, sin_cos, sin_cos2, sin_cos8};
    use wide::f64x8;

    /// Two units in the last place, relative.
    const TWO_ULP: f64 = 2.0 * f64::EPSILON;

    /// `|got − want| / |want|` (0 where both are 0).
    fn rel(got: f64, want: f64) -> f64 {
        if got == want {
            0.0
        } else {
            (got - want).abs() / want.abs()
        }
    }

    /// Asserts that every `(x, got, want)` agrees within [`TWO_ULP`], naming the worst `x`.
    fn assert_within_two_ulp(cases: impl IntoIterator<Item = (f64, f64, f64)>) {
        let (mut worst, mut at) = (0.0, 0.0);
        for (x, got, want) in cases {
            let e = rel(got, want);
            if e > worst {
                (worst, at) = (e, x);
            }
        }
        assert!(worst <= TWO_ULP, "relative error {worst:e} at x = {at:e}");
    }

    /// Arguments from 1e-300 to 1e300 in geometric steps, both signs, with dense linear
    /// sweeps through the intervals the approximations switch between.
    fn arguments(dense_to: f64) -> Vec<f64> {
        let mut xs = Vec::new();
        let mut x = 1e-300_f64;
        while x < 1e300 {
            xs.push(x);
            x *= 1.001_7;
        }
        let n = 400_000;
        for i in 0..=n {
            xs.push(dense_to * f64::from(i) / f64::from(n));
        }
        for edge in [0.4375_f64, 2.4375, std::f64::consts::FRAC_PI_4, 1.0] {
            let mut y = edge;
            for _ in 0..200 {
                xs.push(y);
                y = y.next_up();
            }
            let mut y = edge;
            for _ in 0..200 {
                y = y.next_down();
                xs.push(y);
            }
        }
        let negative: Vec<f64> = xs.iter().map(|x| -x).collect();
        xs.extend(negative);
        xs
    }

    #[test]
    fn atan_is_within_two_ulp_of_the_standard_library_everywhere() {
        assert_within_two_ulp(arguments(10.0).into_iter().map(|x| (x, atan(x), x.atan())));
        assert_eq!(atan(0.0).to_bits(), 0.0_f64.to_bits());
        assert_eq!(atan(-0.0).to_bits(), (-0.0_f64).to_bits());
        assert_eq!(atan(f64::INFINITY), std::f64::consts::FRAC_PI_2);
        assert_eq!(atan(f64::NEG_INFINITY), -std::f64::consts::FRAC_PI_2);
        assert_eq!(atan(f64::MAX), std::f64::consts::FRAC_PI_2);
        assert_eq!(atan(1e-310), 1e-310);
        assert!(atan(f64::NAN).is_nan());
    }

    #[test]
    fn sine_and_cosine_are_within_two_ulp_of_the_standard_library() {
        let mut xs = arguments(20.0);
        // Beyond the reduction's range, and next to multiples of π/2 (the fallback).
        xs.retain(|x| x.abs() < 1e7);
        for k in 1..=64 {
            let m = f64::from(k) * std::f64::consts::FRAC_PI_2;
            let mut y = m;
            for _ in 0..50 {
                xs.extend([y, -y]);
                y = y.next_up();
            }
            xs.extend([m * (1.0 + 1e-6), m * (1.0 - 3e-5), m + 1e-12]);
        }
        assert_within_two_ulp(xs.into_iter().flat_map(|x| {
            let (s, c) = sin_cos(x);
            [(x, s, x.sin()), (x, c, x.cos())]
        }));
        assert_eq!(sin_cos(-0.0).0.to_bits(), (-0.0_f64).to_bits());
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let (s, c) = sin_cos(x);
            assert!(s.is_nan() && c.is_nan());
        }
    }

    #[test]
    fn exp_is_within_two_ulp_of_the_standard_library() {
        let n = 200_000;
        let sweep = (0..=n).map(|i| -720.0 + 1440.0 * f64::from(i) / f64::from(n));
        let small = [0.0, -0.0, 1e-300, -1e-20, 1e-9];
        assert_within_two_ulp(sweep.chain(small).map(|x| (x, exp(x), x.exp())));
        assert_eq!(exp(f64::INFINITY), f64::INFINITY);
        assert_eq!(exp(f64::NEG_INFINITY), 0.0);
        assert!(exp(f64::NAN).is_nan());
    }

    #[test]
    fn each_lane_is_the_single_argument_function() {
        let x = [0.3, -2.0, 1e-9, 4.0, -0.45, 2.44, 1e6, -f64::INFINITY];
        let a = atan8(f64x8::new(x)).to_array();
        let (s, c) = sin_cos8(f64x8::new(x));
        for k in 0..8 {
            assert_eq!(a[k].to_bits(), atan(x[k]).to_bits());
            let (sk, ck) = sin_cos(x[k]);
            assert_eq!(
                (s[k].to_bits(), c[k].to_bits()),
                (sk.to_bits(), ck.to_bits())
            );
        }
        // One lane needing the fallback leaves its neighbour's value alone.
        let ([s0, s1], [c0, c1]) = sin_cos2([0.7, std::f64::consts::PI]);
        assert_eq!((s0, c0), sin_cos(0.7));
        assert_eq!((s1, c1), std::f64::consts::PI.sin_cos());
    }
}
