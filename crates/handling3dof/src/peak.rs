//! The maximum of a transfer function's gain over a frequency band, located exactly: at a
//! stationary point of `|H(j omega)|^2`, a root of the derivative of a rational function of
//! `omega^2`, found by a bracketed root finder to machine precision.
//!
//! # The gain as a rational function
//!
//! For `H(s) = N(s) / D(s)` with real coefficients, split each polynomial into its even and
//! odd parts, `N(j omega) = E(-omega^2) + j omega O(-omega^2)`. Then
//! `|N(j omega)|^2 = E(-x)^2 + x O(-x)^2 =: P(x)` is a polynomial in `x = omega^2` with real
//! coefficients, likewise `|D(j omega)|^2 = Q(x)`, and the squared gain is `G(x) = P(x) / Q(x)`.
//! Because `d G / d omega = 2 omega G'(x)`, the stationary points at `omega > 0` are the roots
//! of `R(x) = P'(x) Q(x) - P(x) Q'(x)` with `x > 0` (`Q > 0` on the real axis for a stable `D`);
//! `omega = 0` is always stationary, as `G` is even in `omega`, and is treated as an end of
//! the band. With `N` and `D` of degree at most 4, `P` and `Q` have degree at most 4 and `R`
//! at most 7.
//!
//! # The real roots of `R` in the band
//!
//! In the scaled variable `t = x / x_max` (`x_max` the band's upper edge squared), `R` is
//! isolated on `[0, 1]` by the chain of its derivatives: between two consecutive real roots
//! of `R^(k+1)` the polynomial `R^(k)` is monotone (Rolle's theorem), so it has at most one root
//! there, bracketed by a change of sign. Starting from the linear `R^(deg - 1)`, each level's
//! roots are the brackets of the level below; every real root of `R` in `[0, 1]` is found,
//! none twice (Collins & Loos, "Real zeros of polynomials", in *Computer Algebra: Symbolic and
//! Algebraic Computation*, Springer 1983, the derivative-sequence method). Each bracketed root
//! is found by Newton's method safeguarded by bisection (Press et al., *Numerical Recipes*,
//! 3rd ed., 2007, section 9.4, `rtsafe`): a Newton step that would leave the bracket or
//! shrink the last step by less than half is replaced by a bisection, so the bracket always
//! holds the root and the convergence is quadratic near it. It stops when the step falls to
//! two units in the last place of the root; a count bounds it ([`MAX_ROOT_ITERATIONS`]).
//!
//! A general-purpose crate would do the same with more machinery: the stationary points are
//! at most six, the polynomial is on the stack, and the search runs in the optimisation's
//! inner loop without allocating.
//!
//! # The maximum
//!
//! A continuous function's maximum over `[0, omega_max]` is at an end or at an interior
//! stationary point: the gain is evaluated at `0`, at each root and at the upper edge, and the
//! largest wins (the lowest frequency on a tie).

use crate::error::Error;
use crate::tf::TransferFunction;

/// Bound on the iterations of one bracketed root search. Bisection alone halves a bracket of
/// width 1 to two ulps of a root above [`ROOT_FLOOR`] in about 120 steps.
pub(crate) const MAX_ROOT_ITERATIONS: usize = 200;

/// Below this value of the scaled variable `t = (omega / omega_max)^2` a root is resolved
/// absolutely rather than relatively (a frequency below `1e-10` of the band's edge).
const ROOT_FLOOR: f64 = 1e-20;

/// Polynomials of degree at most 7, ascending coefficients.
const LEN: usize = 8;
type Poly = [f64; LEN];

/// Where the gain's maximum over the band lies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum PeakAt {
    /// At 0 Hz: the steady-state gain is the largest.
    Zero,
    /// At an interior stationary point (a resonance).
    Interior,
    /// At the band's upper edge: the gain still rises there.
    BandEdge,
}

/// The maximum of `|H(j 2 pi f)|` over `0 <= f <= band_hz`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Peak {
    /// Frequency of the maximum, Hz.
    pub(crate) freq_hz: f64,
    /// The gain there, `|H|`.
    pub(crate) gain: f64,
    /// Which kind of point it is.
    pub(crate) at: PeakAt,
}

/// `|c(j omega)|^2` as a polynomial in `x = omega^2` (module doc): `E(-x)^2 + x O(-x)^2`.
fn squared_magnitude(c: &[f64; 5]) -> [f64; 5] {
    // E(-x) = e0 + e1 x + e2 x^2, O(-x) = o0 + o1 x.
    let (e0, e1, e2) = (c[0], -c[2], c[4]);
    let (o0, o1) = (c[1], -c[3]);
    [
        e0 * e0,
        2.0 * e0 * e1 + o0 * o0,
        e1 * e1 + 2.0 * e0 * e2 + 2.0 * o0 * o1,
        2.0 * e1 * e2 + o1 * o1,
        e2 * e2,
    ]
}

/// `p(x_max t)`: the coefficient of `t^k` is `p_k x_max^k`.
fn scaled(p: [f64; 5], x_max: f64) -> [f64; 5] {
    let mut s = 1.0;
    p.map(|c| {
        let v = c * s;
        s *= x_max;
        v
    })
}

/// `P' Q - P Q'` for polynomials of degree at most 4.
fn wronskian(p: &[f64; 5], q: &[f64; 5]) -> Poly {
    let mut r = [0.0; LEN];
    for i in 1..5 {
        for j in 0..5 {
            // d/dt (t^i) t^j - t^j d/dt (t^i) with the roles of P and Q.
            let k = i - 1 + j;
            let fi = i as f64;
            r[k] += fi * (p[i] * q[j] - q[i] * p[j]);
        }
    }
    r
}

/// Degree of `p` (the highest non-zero coefficient), `None` for the zero polynomial.
fn degree(p: &Poly) -> Option<usize> {
    p.iter().rposition(|&c| c != 0.0)
}

/// `p(t)` and `p'(t)` by Horner's rule.
fn eval_with_derivative(p: &Poly, deg: usize, t: f64) -> (f64, f64) {
    let mut v = p[deg];
    let mut d = 0.0;
    for &c in p[..deg].iter().rev() {
        d = d * t + v;
        v = v * t + c;
    }
    (v, d)
}

fn derivative(p: &Poly) -> Poly {
    let mut d = [0.0; LEN];
    for k in 1..LEN {
        d[k - 1] = k as f64 * p[k];
    }
    d
}

/// Roots in `[0, 1]`, ascending, with their count.
#[derive(Clone, Copy)]
struct Roots {
    t: [f64; LEN],
    n: usize,
}

impl Roots {
    fn as_slice(&self) -> &[f64] {
        &self.t[..self.n]
    }
}

/// The root of `p` in `[a, b]`, where `p(a)` and `p(b)` have opposite signs (neither zero):
/// Newton's method safeguarded by bisection (module doc).
fn bracketed_root(
    p: &Poly,
    deg: usize,
    mut a: f64,
    mut b: f64,
    negative_at_a: bool,
) -> Result<f64, Error> {
    let mut x = 0.5 * (a + b);
    let mut last_step = b - a;
    for _ in 0..MAX_ROOT_ITERATIONS {
        let (f, df) = eval_with_derivative(p, deg, x);
        if f == 0.0 {
            return Ok(x);
        }
        if (f < 0.0) == negative_at_a {
            a = x;
        } else {
            b = x;
        }
        let newton = x - f / df;
        let next = if newton > a && newton < b && (newton - x).abs() < 0.5 * last_step.abs() {
            newton
        } else {
            0.5 * (a + b)
        };
        last_step = next - x;
        let tol = 2.0 * f64::EPSILON * next.abs().max(ROOT_FLOOR);
        if last_step.abs() <= tol || b - a <= tol {
            return Ok(next);
        }
        x = next;
    }
    Err(Error::NoConvergence {
        method: "stationary point of the gain (bracketed Newton)",
        iterations: MAX_ROOT_ITERATIONS,
        residual: eval_with_derivative(p, deg, x).0,
    })
}

/// Every real root of `p` in `[0, 1]` (module doc: the derivative chain).
fn roots_in_unit_interval(p: &Poly) -> Result<Roots, Error> {
    let none = Roots {
        t: [0.0; LEN],
        n: 0,
    };
    let Some(deg) = degree(p) else {
        // The zero polynomial: no isolated roots.
        return Ok(none);
    };
    if deg == 0 {
        return Ok(none);
    }
    // chain[k] = p^(k), k = 0 ... deg - 1.
    let mut chain = [[0.0; LEN]; LEN];
    chain[0] = *p;
    for k in 1..deg {
        chain[k] = derivative(&chain[k - 1]);
    }
    // Level deg - 1 is linear: its roots seed the brackets of the level below.
    let mut below = none;
    for k in (0..deg).rev() {
        let q = &chain[k];
        let dq = deg - k;
        let mut found = none;
        let mut ends = [0.0; LEN + 1];
        ends[0] = 0.0;
        ends[1..=below.n].copy_from_slice(below.as_slice());
        ends[below.n + 1] = 1.0;
        let ends = &ends[..below.n + 2];
        let push = |t: f64, found: &mut Roots| {
            if found.n == 0 || found.t[found.n - 1] < t {
                found.t[found.n] = t;
                found.n += 1;
            }
        };
        for w in ends.windows(2) {
            let (a, b) = (w[0], w[1]);
            let fa = eval_with_derivative(q, dq, a).0;
            let fb = eval_with_derivative(q, dq, b).0;
            if fa == 0.0 {
                push(a, &mut found);
            }
            if fa != 0.0 && fb != 0.0 && (fa < 0.0) != (fb < 0.0) {
                push(bracketed_root(q, dq, a, b, fa < 0.0)?, &mut found);
            }
        }
        let last = ends[ends.len() - 1];
        if eval_with_derivative(q, dq, last).0 == 0.0 {
            push(last, &mut found);
        }
        below = found;
    }
    Ok(below)
}

/// The maximum of `|tf(j 2 pi f)|` over `[0, band_hz]` (module doc).
pub(crate) fn peak(tf: &TransferFunction, band_hz: f64) -> Result<Peak, Error> {
    let w_max = 2.0 * std::f64::consts::PI * band_hz;
    let x_max = w_max * w_max;
    let p = scaled(squared_magnitude(&tf.num), x_max);
    let q = scaled(squared_magnitude(&tf.den), x_max);
    let mut r = wronskian(&p, &q);
    // Scale to unit size: the roots are unchanged and no level of the chain can overflow.
    let size = r.iter().fold(0.0_f64, |m, c| m.max(c.abs()));
    if size > 0.0 && size.is_finite() {
        for c in &mut r {
            *c /= size;
        }
    }
    let roots = roots_in_unit_interval(&r)?;
    let gain2 = |t: f64| -> f64 { tf.eval_jw(w_max * t.sqrt()).norm_sqr() };
    let mut best = Peak {
        freq_hz: 0.0,
        gain: gain2(0.0),
        at: PeakAt::Zero,
    };
    let mut consider = |t: f64, at: PeakAt| {
        let g = gain2(t);
        if g > best.gain {
            best = Peak {
                freq_hz: band_hz * t.sqrt(),
                gain: g,
                at,
            };
        }
    };
    for &t in roots.as_slice() {
        if t > 0.0 && t < 1.0 {
            consider(t, PeakAt::Interior);
        }
    }
    consider(1.0, PeakAt::BandEdge);
    if best.at == PeakAt::BandEdge {
        best.freq_hz = band_hz;
    }
    best.gain = best.gain.sqrt();
    Ok(best)
}

/// `|tf(j omega)|^2` from the polynomials of the module doc, for the tests.
#[cfg(test)]
fn gain2_from_polynomials(tf: &TransferFunction, omega: f64) -> f64 {
    let p = squared_magnitude(&tf.num);
    let q = squared_magnitude(&tf.den);
    let x = omega * omega;
    let ev = |c: &[f64; 5]| c.iter().rev().fold(0.0, |v, &ci| v * x + ci);
    ev(&p) / ev(&q)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn second_order(f_n_hz: f64, zeta: f64) -> TransferFunction {
        let wn = 2.0 * std::f64::consts::PI * f_n_hz;
        TransferFunction {
            num: [wn * wn, 0.0, 0.0, 0.0, 0.0],
            den: [wn * wn, 2.0 * zeta * wn, 1.0, 0.0, 0.0],
        }
    }

    #[test]
    fn squared_magnitude_is_the_modulus_squared() {
        // A degree-4 polynomial at j omega, expanded by hand with j^2 = -1, j^3 = -j, j^4 = 1.
        let c = [1.5, -2.0, 0.7, 3.0, -0.25];
        let w: f64 = 1.3;
        let re = c[0] - c[2] * w * w + c[4] * w.powi(4);
        let im = c[1] * w - c[3] * w.powi(3);
        let p = squared_magnitude(&c);
        let x = w * w;
        let value = p.iter().rev().fold(0.0, |v, &ck| v * x + ck);
        assert!((value - (re * re + im * im)).abs() < 1e-12 * (re * re + im * im));
    }

    #[test]
    fn second_order_resonance_is_exact() {
        // w_n^2 / (s^2 + 2 zeta w_n s + w_n^2): resonance at w_n sqrt(1 - 2 zeta^2), gain
        // 1 / (2 zeta sqrt(1 - zeta^2)) (e.g. Ogata, Modern Control Engineering, sec. 7-2).
        for (fn_hz, z) in [(1.2, 0.3), (0.4, 0.05), (2.9, 0.7), (1.0, 0.01)] {
            let pk = peak(&second_order(fn_hz, z), 3.0).unwrap();
            assert_eq!(pk.at, PeakAt::Interior);
            let f_exact = fn_hz * (1.0 - 2.0 * z * z).sqrt();
            // 1e-14: at zeta = 0.7 the closed form's own 1 - 2 zeta^2 = 0.02 loses three digits
            // to cancellation.
            assert!(
                (pk.freq_hz - f_exact).abs() <= 1e-14 * f_exact,
                "{fn_hz} {z}: {} vs {f_exact}",
                pk.freq_hz
            );
            let g_exact = 1.0 / (2.0 * z * (1.0 - z * z).sqrt());
            assert!((pk.gain - g_exact).abs() <= 1e-13 * g_exact);
        }
    }

    #[test]
    fn overdamped_and_band_edge_cases() {
        // zeta = 0.8 > 1/sqrt(2): no resonance, the maximum is the steady-state gain 1.
        let pk = peak(&second_order(1.0, 0.8), 3.0).unwrap();
        assert_eq!(pk.at, PeakAt::Zero);
        assert!(pk.freq_hz == 0.0 && (pk.gain - 1.0).abs() < 1e-15);
        // Resonance at 4 Hz sqrt(1 - 2 0.09) = 3.62 Hz, above a 3 Hz band: the gain rises to
        // the edge, where it is |H(j 2 pi 3)|.
        let tf = second_order(4.0, 0.3);
        let pk = peak(&tf, 3.0).unwrap();
        assert_eq!(pk.at, PeakAt::BandEdge);
        assert!((pk.freq_hz - 3.0).abs() < f64::EPSILON);
        let r = 3.0_f64 / 4.0;
        let g = 1.0 / ((1.0 - r * r).powi(2) + (2.0 * 0.3 * r).powi(2)).sqrt();
        assert!((pk.gain - g).abs() < 1e-13 * g);
    }

    #[test]
    fn the_global_maximum_wins_among_several_stationary_points() {
        // Two resonances in series, 0.5 Hz with zeta 0.2 (a local maximum of about 2.7) and
        // 2 Hz with zeta 0.005 (about 100 times the first factor's 0.067 there): the second is
        // the higher. Its frequency against a brute-force scan of the gain over the band on a
        // 1e-5 Hz grid, the polynomial form against the complex value.
        let a = second_order(0.5, 0.2);
        let b = second_order(2.0, 0.005);
        let mul = |x: &[f64; 5], y: &[f64; 5]| {
            let mut z = [0.0; 5];
            for i in 0..3 {
                for j in 0..3 {
                    z[i + j] += x[i] * y[j];
                }
            }
            z
        };
        let tf = TransferFunction {
            num: mul(&a.num, &b.num),
            den: mul(&a.den, &b.den),
        };
        let pk = peak(&tf, 3.0).unwrap();
        assert_eq!(pk.at, PeakAt::Interior);
        let g = |f: f64| tf.eval_jw(2.0 * std::f64::consts::PI * f).norm();
        let (mut f_best, mut g_best) = (0.0, 0.0);
        for i in 0..=300_000 {
            let f = 1e-5 * f64::from(i);
            if g(f) > g_best {
                (f_best, g_best) = (f, g(f));
            }
        }
        assert!(
            (pk.freq_hz - f_best).abs() <= 5e-6,
            "{} vs {f_best}",
            pk.freq_hz
        );
        // The grid misses the peak by up to 5e-6 Hz on a half-width of zeta f = 0.01 Hz: a
        // gain error of order (5e-6 / 0.01)^2.
        assert!(pk.gain >= g_best && pk.gain - g_best < 1e-6 * g_best);
        let w = 2.0 * std::f64::consts::PI * pk.freq_hz;
        assert!(
            (gain2_from_polynomials(&tf, w) - g(pk.freq_hz).powi(2)).abs()
                < 1e-12 * g_best * g_best
        );
    }

    #[test]
    fn every_root_of_a_polynomial_with_known_roots_is_found() {
        // (t - 0.1)(t - 0.1 - 1e-6)(t - 0.5)(t - 0.9)(t + 2)(t - 3): four roots in [0, 1], two
        // of them 1e-6 apart, two outside. A root pair 1e-6 apart is resolved to about
        // EPSILON / 1e-6 (its sensitivity to rounding), an isolated root to a few ulps.
        let roots = [0.1, 0.1 + 1e-6, 0.5, 0.9, -2.0, 3.0];
        let mut p = [0.0; LEN];
        p[0] = 1.0;
        for r in roots {
            let mut next = [0.0; LEN];
            for k in 0..LEN - 1 {
                next[k + 1] += p[k];
                next[k] -= r * p[k];
            }
            p = next;
        }
        let found = roots_in_unit_interval(&p).unwrap();
        assert_eq!(found.n, 4, "{:?}", found.as_slice());
        for (f, (want, tol)) in found.as_slice().iter().zip([
            (0.1, 1e-9),
            (0.1 + 1e-6, 1e-9),
            (0.5, 1e-15),
            (0.9, 1e-15),
        ]) {
            assert!((f - want).abs() < tol, "{f} vs {want}");
        }
    }
}
