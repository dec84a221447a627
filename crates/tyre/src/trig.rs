//! The arctangent, sine and cosine of the Magic Formula, written so that the compiler inlines
//! them and the processor overlaps independent ones: no calls, no branches on the argument, and
//! [`atan_n`], [`sin_cos_n`] take several arguments at once, so that the independent Magic
//! Formulas of one evaluation go through each stage side by side (the compiler may pair the
//! lanes in SSE2 registers). The system library's functions are opaque calls, evaluated one
//! after another; the `libm` crate's are not inlined across crates and branch on the argument,
//! and measured no faster in the tyre.
//!
//! The approximations are those of fdlibm, the freely distributable C mathematical library of
//! Sun Microsystems (Copyright (C) 1993 by Sun Microsystems, Inc. "Permission to use, copy,
//! modify, and distribute this software is freely granted, provided that this notice is
//! preserved."), with its published coefficients:
//!
//! - `atan`: `s_atan.c`'s odd polynomial for `|y| ≤ 7/16`,
//!   `atan y ≈ y − y³ (a₀ + a₁ y² + … + a₁₀ y²⁰)`; the argument is brought into that interval
//!   by `atan x = π/4 + atan((x − 1)/(x + 1))` for `7/16 < x ≤ 39/16` and
//!   `atan x = π/2 + atan(−1/x)` above (two of `s_atan.c`'s four reductions, so that one
//!   division serves every lane), with `π/4`, `π/2` in two parts.
//! - `sin`, `cos`: the kernels `k_sin.c`, `k_cos.c` on `|y| ≤ π/4` (degree 13 and 14, with the
//!   tail of the reduced argument), after the Cody–Waite reduction of `e_rem_pio2.c`'s medium
//!   case, `y = x − n π/2` with `π/2` in a 33-bit and a 53-bit part (85 bits).
//!
//! Accuracy (the tests sweep it against `f64::atan`, `f64::sin`, `f64::cos`): relative error
//! below 2 units in the last place (`4.5e-16`) for every finite argument; `atan(±∞) = ±π/2`,
//! `atan(±0) = ±0`, NaN gives NaN. The sine and cosine hand the arguments they cannot reduce
//! to 85 bits, `|x| ≥ 2²⁰ π/2` and those within `2⁻¹⁶ |x|` of a nonzero multiple of `π/2`
//! (where the reduction cancels), and infinities and NaN, to `f64::sin_cos`: a branch the tyre
//! never takes in practice.

use wide::{f64x2, u64x2};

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
/// `π/4` in two parts (`s_atan.c`'s `atanhi[1]`, `atanlo[1]`).
const PIO4_HI: f64 = 7.853_981_633_974_482_789_99e-1;
const PIO4_LO: f64 = 3.061_616_997_868_383_017_93e-17;
/// `π/2` in two parts (`atanhi[3]`, `atanlo[3]`).
const PIO2_HI: f64 = 1.570_796_326_794_896_558_00e0;
const PIO2_LO: f64 = 6.123_233_995_736_766_035_87e-17;
/// Above this `atan x` is `π/2` to the last bit; capping `|x|` here keeps `0 · |x|` finite.
const ATAN_CAP: f64 = 1e20;

fn splat(x: f64) -> f64x2 {
    f64x2::splat(x)
}

/// `atan x` (radians, in `[−π/2, π/2]`) of both lanes, for any `x`.
#[inline(always)]
fn atan_x2(x: f64x2) -> f64x2 {
    let one = splat(1.0);
    let a = x.abs();
    let a = a.simd_gt(splat(ATAN_CAP)).select(splat(ATAN_CAP), a); // keeps NaN
    let mid = a.simd_gt(splat(0.4375)); // 7/16
    let far = a.simd_gt(splat(2.4375)); // 39/16
    // y = n/d: a/1, (a − 1)/(a + 1) or −1/a, as n = s a − c, d = s + c a.
    let c = mid & one;
    let s = !far & one;
    let y = (s * a - c) / (s + c * a);
    let hi = far.select(splat(PIO2_HI), splat(PIO4_HI)) & mid;
    let lo = far.select(splat(PIO2_LO), splat(PIO4_LO)) & mid;
    // Estrin's scheme for a₀ + a₁ z + … + a₁₀ z¹⁰ (z = y²): fewer dependent steps than Horner.
    let z = y * y;
    let z2 = z * z;
    let z4 = z2 * z2;
    let z8 = z4 * z4;
    let k = |i: usize| splat(AT[i]);
    let p03 = (k(0) + z * k(1)) + z2 * (k(2) + z * k(3));
    let p47 = (k(4) + z * k(5)) + z2 * (k(6) + z * k(7));
    let p8a = (k(8) + z * k(9)) + z2 * k(10);
    let p = (p03 + z4 * p47) + z8 * p8a;
    (hi - ((y * z * p - lo) - y)).copysign(x)
}

/// `atan x`.
#[inline(always)]
pub(crate) fn atan(x: f64) -> f64 {
    atan_x2(splat(x)).to_array()[0]
}

/// [`atan`] of every lane, two at a time.
#[inline(always)]
pub(crate) fn atan_n<const N: usize>(x: [f64; N]) -> [f64; N] {
    let mut out = [0.0; N];
    let mut k = 0;
    while k < N {
        let pair = f64x2::new([x[k], x[(k + 1).min(N - 1)]]);
        let [a, b] = atan_x2(pair).to_array();
        out[k] = a;
        if k + 1 < N {
            out[k + 1] = b;
        }
        k += 2;
    }
    out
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
/// `2/π`, and `π/2` as a 33-bit part and the 53-bit rest (`e_rem_pio2.c`'s `invpio2`,
/// `pio2_1`, `pio2_1t`).
const INV_PIO2: f64 = 6.366_197_723_675_813_824_33e-1;
const PIO2_1: f64 = 1.570_796_326_734_125_614_17e0;
const PIO2_1T: f64 = 6.077_100_506_506_192_249_32e-11;
/// `1.5 · 2⁵²`: adding it rounds to an integer held in the low bits.
const TO_INT: f64 = 6_755_399_441_055_744.0;
/// `2²⁰ π/2`: below it `n · PIO2_1` is exact.
const REDUCE_MAX: f64 = 1_048_576.0 * std::f64::consts::FRAC_PI_2;

/// `sin(y + t)` for `|y| ≤ π/4` and a tail `|t| ≤ ulp(y)/2` (`k_sin.c`).
#[inline(always)]
fn kernel_sin(y: f64x2, t: f64x2) -> f64x2 {
    let k = |i: usize| splat(S[i]);
    let z = y * y;
    let w = z * z;
    let r = k(1) + z * (k(2) + z * k(3)) + z * w * (k(4) + z * k(5));
    let v = z * y;
    y - ((z * (splat(0.5) * t - v * r) - t) - v * k(0))
}

/// `cos(y + t)` for `|y| ≤ π/4` and a tail `|t| ≤ ulp(y)/2` (`k_cos.c`).
#[inline(always)]
fn kernel_cos(y: f64x2, t: f64x2) -> f64x2 {
    let k = |i: usize| splat(C[i]);
    let one = splat(1.0);
    let z = y * y;
    let w = z * z;
    let r = z * (k(0) + z * (k(1) + z * k(2))) + w * w * (k(3) + z * (k(4) + z * k(5)));
    let hz = splat(0.5) * z;
    let one_minus = one - hz;
    one_minus + (((one - one_minus) - hz) + (z * r - y * t))
}

/// `(sin x, cos x, exact)` of both lanes: `exact` is false (a zero lane) where the reduction
/// is not good to 85 bits (module docs), and there the caller takes `f64::sin_cos`.
#[inline(always)]
fn sin_cos_x2(x: f64x2) -> (f64x2, f64x2, f64x2) {
    let shifted = x * splat(INV_PIO2) + splat(TO_INT);
    let n = shifted - splat(TO_INT);
    // The low bits of `shifted` are n in two's complement: bit 0 swaps sine and cosine,
    // bit 1 negates the sine, bit 1 of n + 1 the cosine.
    let q = shifted.to_bits();
    let r = x - n * splat(PIO2_1);
    let w = n * splat(PIO2_1T);
    let y = r - w;
    let t = (r - y) - w;
    let s = kernel_sin(y, t);
    let c = kernel_cos(y, t);
    let one = u64x2::splat(1);
    let two = u64x2::splat(2);
    let swap = f64x2::from_bits(u64x2::ZERO - (q & one));
    let sin = swap.select(c, s) ^ f64x2::from_bits((q & two) << 62);
    let cos = swap.select(s, c) ^ f64x2::from_bits(((q + one) & two) << 62);
    let ax = x.abs();
    let exact = ax.simd_lt(splat(REDUCE_MAX))
        & (n.simd_eq(splat(0.0)) | y.abs().simd_ge(ax * splat(1.0 / 65_536.0)));
    (sin, cos, exact)
}

/// `(sin x, cos x)` of every lane, two at a time.
#[inline(always)]
pub(crate) fn sin_cos_n<const N: usize>(x: [f64; N]) -> ([f64; N], [f64; N]) {
    let mut sin = [0.0; N];
    let mut cos = [0.0; N];
    let mut exact = true;
    let mut k = 0;
    while k < N {
        let pair = f64x2::new([x[k], x[(k + 1).min(N - 1)]]);
        let (s, c, e) = sin_cos_x2(pair);
        let ([s0, s1], [c0, c1]) = (s.to_array(), c.to_array());
        exact &= e.all();
        sin[k] = s0;
        cos[k] = c0;
        if k + 1 < N {
            sin[k + 1] = s1;
            cos[k + 1] = c1;
        }
        k += 2;
    }
    if !exact {
        for (k, &v) in x.iter().enumerate() {
            if !sin_cos_x2(splat(v)).2.all() {
                (sin[k], cos[k]) = v.sin_cos();
            }
        }
    }
    (sin, cos)
}

/// `(sin x, cos x)`.
#[inline(always)]
pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
    let ([s], [c]) = sin_cos_n([x]);
    (s, c)
}
