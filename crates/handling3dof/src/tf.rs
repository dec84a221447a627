//! Transfer functions of the model (paper eqs 73-76) as polynomials in `s`, their frequency
//! response with continuous (unwrapped) phase, and the modes from the eigenvalues.
//!
//! The paper writes the transfer functions as ratios of 3x3 determinants (Cramer's rule on the
//! Laplace-transformed eq 72). We obtain the same rational functions from the state-space form:
//! `G(s) = C adj(sI - A) B / det(sI - A) + D`, with `det` and `adj` from the Faddeev-LeVerrier
//! recursion (Gantmacher, *The Theory of Matrices*, vol. 1, ch. 4.5), which for a 4x4 matrix is
//! exact up to rounding and costs a few dozen flops. Evaluating the polynomials at `s = j omega`
//! then costs a handful of complex multiplications per frequency: the four responses share
//! the denominator `D`, so each is `N conj(D) / |D|^2` with one real division per frequency,
//! and each phase is one four-quadrant arctangent continued from the previous frequency.

#![allow(non_snake_case)]

use nalgebra::{Complex, Matrix4, Schur, Vector4};
use serde::{Deserialize, Serialize};

use crate::error::Error;
use crate::model::StateSpace;

/// Largest frequency step used when following the phase from 0 Hz, Hz.
const UNWRAP_MAX_STEP_HZ: f64 = 0.1;

/// Highest frequency accepted: the phase is followed from 0 Hz in steps of at most
/// [`UNWRAP_MAX_STEP_HZ`], so a frequency far beyond any vehicle mode (handling is below
/// 5 Hz) would cost millions of steps instead of an error.
pub(crate) const MAX_FREQ_HZ: f64 = 1_000.0;
// The `freq_hz` and `peak_band_max_hz` error messages state this limit in words.
const _: () = assert!(MAX_FREQ_HZ == 1_000.0);
/// A step is accepted when the phase changes by less than this (rad); otherwise it is halved.
const UNWRAP_MAX_CHANGE_RAD: f64 = std::f64::consts::FRAC_PI_4;
/// Bound on the evaluations of one phase-following call. Up to [`MAX_FREQ_HZ`] in steps of
/// [`UNWRAP_MAX_STEP_HZ`] takes 10 000; each halving of a step adds one.
const MAX_PHASE_EVALUATIONS: usize = 100_000;

/// The angle equal to `principal` modulo 2 pi nearest to `reference` (the number of turns
/// rounded half away from zero).
fn nearest_branch(principal: f64, reference: f64) -> f64 {
    let turns = (reference - principal) * (0.5 * std::f64::consts::FRAC_1_PI);
    principal + 2.0 * std::f64::consts::PI * turns.round()
}

/// A complex value and its continuous phase (rad).
pub type ValuePhase = (Complex<f64>, f64);

/// A rational transfer function `num(s) / den(s)`; coefficients in ascending powers of `s`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TransferFunction {
    /// Numerator coefficients `n0 + n1 s + ... + n4 s^4`.
    pub num: [f64; 5],
    /// Denominator coefficients `d0 + ... + d4 s^4` (`d4 = 1`, the characteristic polynomial).
    pub den: [f64; 5],
}

impl TransferFunction {
    /// Value at `s = j omega` (`omega` in rad/s).
    #[must_use]
    pub fn eval_jw(&self, omega: f64) -> Complex<f64> {
        horner_jw(&self.num, omega) / horner_jw(&self.den, omega)
    }

    /// Value at 0 (the steady-state gain).
    #[must_use]
    pub fn dc_gain(&self) -> f64 {
        self.num[0] / self.den[0]
    }

    /// Phase (rad) at each of `freqs_hz` (ascending, >= 0), continuous from 0 Hz.
    ///
    /// At 0 Hz the phase is 0 for a positive steady-state gain and `-pi` for a negative one (a
    /// sign inversion counted as a lag, the reading under eq 78's "theta +/- 180"). From there
    /// the phase is followed in steps of at most 0.1 Hz, each halved until the phase changes by
    /// less than pi/4, each step taking the branch nearest the previous value.
    pub fn unwrapped_phase(&self, freqs_hz: &[f64]) -> Result<Vec<f64>, Error> {
        let mut out = Vec::with_capacity(freqs_hz.len());
        let mut tracker = PhaseTracker::new(self);
        for &f in freqs_hz {
            out.push(tracker.advance(self, f)?);
        }
        Ok(out)
    }

    /// Continuous phase (rad) at one frequency, followed from 0 Hz.
    pub fn phase_at(&self, freq_hz: f64) -> Result<f64, Error> {
        let mut tracker = PhaseTracker::new(self);
        tracker.advance(self, freq_hz)
    }
}

/// Follows the continuous phase of a transfer function in ascending frequency.
struct PhaseTracker {
    freq_hz: f64,
    phase: f64,
    value: Complex<f64>,
}

impl PhaseTracker {
    fn new(tf: &TransferFunction) -> Self {
        let dc = tf.dc_gain();
        let phase = if dc >= 0.0 {
            0.0
        } else {
            -std::f64::consts::PI
        };
        Self {
            freq_hz: 0.0,
            phase,
            value: Complex::new(dc, 0.0),
        }
    }

    fn advance(&mut self, tf: &TransferFunction, freq_hz: f64) -> Result<f64, Error> {
        self.advance_with(tf, freq_hz, None)
    }

    /// [`Self::advance`], with the value at `freq_hz` when the caller has it already.
    fn advance_with(
        &mut self,
        tf: &TransferFunction,
        freq_hz: f64,
        value_at_target: Option<Complex<f64>>,
    ) -> Result<f64, Error> {
        if !(freq_hz.is_finite() && freq_hz >= self.freq_hz && freq_hz <= MAX_FREQ_HZ) {
            return Err(Error::InvalidParameter {
                name: "freq_hz",
                value: freq_hz,
                allowed: "frequencies must be finite, >= 0, ascending and <= 1000 Hz",
            });
        }
        let mut evaluations = 0;
        while self.freq_hz < freq_hz {
            let mut step = (freq_hz - self.freq_hz).min(UNWRAP_MAX_STEP_HZ);
            loop {
                evaluations += 1;
                if evaluations > MAX_PHASE_EVALUATIONS {
                    return Err(Error::NoConvergence {
                        method: "phase following from 0 Hz",
                        iterations: MAX_PHASE_EVALUATIONS,
                        residual: freq_hz - self.freq_hz,
                    });
                }
                let at_target = step >= freq_hz - self.freq_hz;
                let f = if at_target {
                    freq_hz
                } else {
                    self.freq_hz + step
                };
                let h = match value_at_target {
                    Some(v) if at_target => v,
                    _ => tf.eval_jw(2.0 * std::f64::consts::PI * f),
                };
                let cand = if h.norm_sqr() > 0.0 {
                    nearest_branch(h.arg(), self.phase)
                } else {
                    self.phase
                };
                if (cand - self.phase).abs() < UNWRAP_MAX_CHANGE_RAD || step < 1e-9 {
                    self.phase = cand;
                    self.value = h;
                    self.freq_hz = f;
                    break;
                }
                step *= 0.5;
            }
        }
        Ok(self.phase)
    }
}

/// Evaluate `c0 + c1 s + ...` at `s = j omega`.
fn horner_jw(c: &[f64; 5], omega: f64) -> Complex<f64> {
    // Split into even and odd parts: p(j w) = E(-w^2) + j w O(-w^2).
    let w2 = -omega * omega;
    let even = c[0] + w2 * (c[2] + w2 * c[4]);
    let odd = c[1] + w2 * c[3];
    Complex::new(even, omega * odd)
}

/// The four transfer functions from steering-wheel angle (rad) to yaw rate (rad/s), roll
/// angle (rad), sideslip (rad) and lateral acceleration (m/s^2) (paper eqs 74-76 and the
/// lateral acceleration `V (s beta + r)`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TransferFunctions {
    /// Yaw rate per steering-wheel angle, 1/s.
    pub yaw_rate: TransferFunction,
    /// Roll angle per steering-wheel angle, rad/rad.
    pub roll: TransferFunction,
    /// Sideslip per steering-wheel angle, rad/rad.
    pub sideslip: TransferFunction,
    /// Lateral acceleration per steering-wheel angle, (m/s^2)/rad.
    pub lat_acc: TransferFunction,
    /// Speed, m/s.
    pub speed_m_per_s: f64,
}

impl TransferFunctions {
    /// Transfer functions of a state-space model (Faddeev-LeVerrier).
    #[must_use]
    pub fn from_state_space(ss: &StateSpace) -> Self {
        let a = ss.a;
        // det(sI - A) = s^4 + c1 s^3 + c2 s^2 + c3 s + c4,
        // adj(sI - A) = M0 s^3 + M1 s^2 + M2 s + M3, M0 = I, M_k = A M_{k-1} + c_k I,
        // c_k = -tr(A M_{k-1}) / k.
        let mut ms = [Matrix4::<f64>::identity(); 4];
        let mut c = [1.0_f64; 5];
        for k in 1..=4 {
            let am = a * ms[k - 1];
            c[k] = -am.trace() / (k as f64);
            if k < 4 {
                ms[k] = am + Matrix4::identity() * c[k];
            }
        }
        // Ascending coefficients of the denominator.
        let den = [c[4], c[3], c[2], c[1], 1.0];
        // Column vectors adj_k B; power of s for M_k is 3 - k.
        let mb: [Vector4<f64>; 4] = [ms[0] * ss.b, ms[1] * ss.b, ms[2] * ss.b, ms[3] * ss.b];
        let make = |out: usize| -> TransferFunction {
            let row = ss.c.row(out);
            let mut num = [0.0; 5];
            for (k, v) in mb.iter().enumerate() {
                num[3 - k] += (row * v)[0];
            }
            for (n, d) in num.iter_mut().zip(den.iter()) {
                *n += ss.d[out] * d;
            }
            TransferFunction { num, den }
        };
        Self {
            yaw_rate: make(crate::model::OUT_YAW_RATE),
            roll: make(crate::model::OUT_ROLL),
            sideslip: make(crate::model::OUT_SIDESLIP),
            lat_acc: make(crate::model::OUT_LAT_ACC),
            speed_m_per_s: ss.speed_m_per_s,
        }
    }

    /// Calls `visit(f, [yaw rate, roll, sideslip, lateral acceleration])`, each a value and
    /// its continuous phase, for each `f` of `freqs_hz` (ascending, >= 0) in order, without
    /// allocating; stops at the first error. Per frequency: `D(j omega)` and the four
    /// numerators by Horner, `1 / D = conj(D) / |D|^2` with one real division, and each phase
    /// continued from the previous frequency (a single arctangent when the frequency step is
    /// at most 0.1 Hz and the phase moves by less than pi/4, as on any usual grid).
    pub(crate) fn for_each_response(
        &self,
        freqs_hz: &[f64],
        mut visit: impl FnMut(f64, [ValuePhase; 4]) -> Result<(), Error>,
    ) -> Result<(), Error> {
        let tfs = [&self.yaw_rate, &self.roll, &self.sideslip, &self.lat_acc];
        // The one division per frequency below uses the yaw rate's denominator for all four:
        // true of every set built from a model (one characteristic polynomial), checked for a
        // hand-built one.
        // Reason: the same polynomial means the same coefficients, bit for bit.
        #[allow(clippy::float_cmp)]
        let other = tfs.iter().find(|t| t.den != self.yaw_rate.den);
        if let Some(t) = other {
            return Err(Error::InvalidParameter {
                name: "den",
                value: t.den[0],
                allowed: "the four responses share one characteristic polynomial",
            });
        }
        let mut trackers = tfs.map(PhaseTracker::new);
        for &f in freqs_hz {
            let w = 2.0 * std::f64::consts::PI * f;
            let d = horner_jw(&self.yaw_rate.den, w);
            let inv_d = d.conj() * (1.0 / d.norm_sqr());
            let mut out = [(Complex::new(0.0, 0.0), 0.0); 4];
            for ((t, tf), o) in trackers.iter_mut().zip(tfs).zip(&mut out) {
                t.advance_with(tf, f, Some(horner_jw(&tf.num, w) * inv_d))?;
                *o = (t.value, t.phase);
            }
            visit(f, out)?;
        }
        Ok(())
    }

    /// Check the characteristic polynomial with the Routh-Hurwitz conditions for a quartic
    /// (all coefficients positive, `d3 d2 > d1` and `d3 d2 d1 > d1^2 + d3^2 d0` for monic
    /// `s^4 + d3 s^3 + d2 s^2 + d1 s + d0`; Gantmacher vol. 2, ch. 15).
    pub fn check_stable(&self) -> Result<(), Error> {
        let d = self.yaw_rate.den;
        let (a0, a1, a2, a3) = (d[0], d[1], d[2], d[3]);
        let stable = a0 > 0.0
            && a1 > 0.0
            && a2 > 0.0
            && a3 > 0.0
            && a3 * a2 > a1
            && a3 * a2 * a1 > a1 * a1 + a3 * a3 * a0;
        if stable {
            Ok(())
        } else {
            // Name the offending eigenvalue.
            let roots = quartic_roots(&d)?;
            let worst = roots
                .iter()
                .copied()
                .max_by(|x, y| x.re.total_cmp(&y.re))
                .unwrap_or(Complex::new(0.0, 0.0));
            Err(Error::Unstable {
                speed_m_per_s: self.speed_m_per_s,
                real: worst.re,
                imag: worst.im,
            })
        }
    }
}

/// Bound on the QR sweeps of one eigenvalue computation (LAPACK's `dlahqr` allows
/// `30 max(10, n)`).
const MAX_SCHUR_ITERATIONS: usize = 300;

/// Eigenvalues of a 4x4 matrix by the real Schur form, bounded by [`MAX_SCHUR_ITERATIONS`].
fn eigenvalues(m: Matrix4<f64>) -> Result<Vector4<Complex<f64>>, Error> {
    Schur::try_new(m, f64::EPSILON, MAX_SCHUR_ITERATIONS)
        .map(|s| s.complex_eigenvalues())
        .ok_or(Error::NoConvergence {
            method: "eigenvalues (real Schur form)",
            iterations: MAX_SCHUR_ITERATIONS,
            residual: m.norm(),
        })
}

/// Roots of a polynomial with ascending coefficients `d` and `d[4] = 1` (companion matrix).
fn quartic_roots(d: &[f64; 5]) -> Result<Vector4<Complex<f64>>, Error> {
    #[rustfmt::skip]
    let comp = Matrix4::new(
        -d[3], -d[2], -d[1], -d[0],
        1.0,   0.0,   0.0,   0.0,
        0.0,   1.0,   0.0,   0.0,
        0.0,   0.0,   1.0,   0.0,
    );
    eigenvalues(comp)
}

/// Which motion a mode mainly is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
#[non_exhaustive]
pub enum ModeKind {
    /// Mainly yaw and sideslip (the single-track model's mode).
    YawSideslip,
    /// Mainly roll of the sprung mass.
    Roll,
}

/// One eigenvalue of the model (complex pairs reported once, with positive imaginary part).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Mode {
    /// Real part of the eigenvalue, 1/s (negative: stable).
    pub real_per_s: f64,
    /// Imaginary part, rad/s (>= 0).
    pub imag_rad_per_s: f64,
    /// Undamped natural frequency `|lambda| / (2 pi)`, Hz.
    pub natural_frequency_hz: f64,
    /// Damping ratio `-Re(lambda) / |lambda|` (1 or more for a real eigenvalue: reported as
    /// `-sign(Re lambda)`, i.e. 1 for a stable real mode).
    pub damping_ratio: f64,
    /// Yaw/sideslip or roll: which coordinates hold the larger part of the mode's energy
    /// ([`crate::model::EnergyWeights`]).
    pub kind: ModeKind,
}

/// The modes of the model from the eigenvalues of `A`, sorted by natural frequency.
///
/// Each is classified by the time-averaged mechanical energy of its eigenvector's motion
/// ([`crate::model::EnergyWeights`]): a mode is [`ModeKind::Roll`] when the roll coordinates'
/// part, `1/4 (I_phi |p|^2 + (K_phi - m_s g h_s) |phi|^2)`, exceeds the yaw/sideslip
/// coordinates' part, `1/4 (m |V beta|^2 + I_z |r|^2)`. Energies do not depend on the units
/// of the states, and with the roll-yaw coupling removed (`h_s = 0`, no `I_xz`, no roll steer
/// or camber) one part of each eigenvector's energy is exactly zero.
///
/// Errors: the eigenvalue iteration did not converge within its bound.
pub fn modes(ss: &StateSpace) -> Result<Vec<Mode>, Error> {
    let eig = eigenvalues(ss.a)?;
    let mut out = Vec::new();
    for lam in eig.iter().copied() {
        if lam.im < -1e-12 * lam.norm().max(1.0) {
            continue;
        }
        let wn = lam.norm();
        let zeta = if lam.im.abs() <= 1e-12 * wn.max(1.0) {
            -lam.re.signum()
        } else {
            -lam.re / wn
        };
        out.push(Mode {
            real_per_s: lam.re,
            imag_rad_per_s: lam.im.max(0.0),
            natural_frequency_hz: wn / (2.0 * std::f64::consts::PI),
            damping_ratio: zeta,
            kind: classify(ss, lam),
        });
    }
    out.sort_by(|x, y| x.natural_frequency_hz.total_cmp(&y.natural_frequency_hz));
    Ok(out)
}

/// Classify a mode by its eigenvector, found by one inverse-iteration solve of
/// `(A - (lambda + eps) I) x = 1`.
fn classify(ss: &StateSpace, lam: Complex<f64>) -> ModeKind {
    let a: Matrix4<Complex<f64>> = ss.a.map(|x| Complex::new(x, 0.0));
    let shift = lam + Complex::new(1e-7 * lam.norm().max(1.0), 0.0);
    let m = a - Matrix4::identity() * shift;
    let rhs = Vector4::from_element(Complex::new(1.0, 0.0));
    let Some(x) = m.lu().solve(&rhs) else {
        return ModeKind::YawSideslip;
    };
    let e = ss.energy.split(&x, ss.speed_m_per_s);
    if e.roll > e.yaw_sideslip {
        ModeKind::Roll
    } else {
        ModeKind::YawSideslip
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn far_frequencies_and_unshared_denominators_are_typed_errors() {
        let ss = StateSpace::new(&crate::example::example_sedan()).unwrap();
        let tfs = TransferFunctions::from_state_space(&ss);
        let refused =
            |tfs: &TransferFunctions, f: &[f64]| match tfs.for_each_response(f, |_, _| Ok(())) {
                Err(Error::InvalidParameter { name, .. }) => Some(name),
                _ => None,
            };
        assert!(
            tfs.for_each_response(&[0.0, 2.0, MAX_FREQ_HZ], |_, _| Ok(()))
                .is_ok()
        );
        assert_eq!(refused(&tfs, &[0.0, 2.0 * MAX_FREQ_HZ]), Some("freq_hz"));
        assert_eq!(refused(&tfs, &[1e9]), Some("freq_hz"));
        let mut other = tfs;
        other.roll.den[0] *= 2.0;
        assert_eq!(refused(&other, &[0.5]), Some("den"));
    }

    #[test]
    fn horner_matches_direct_evaluation() {
        let c = [1.0, -2.0, 0.5, 3.0, -0.25];
        let w = 1.7;
        let s = Complex::new(0.0, w);
        let direct = c[0] + c[1] * s + c[2] * s * s + c[3] * s * s * s + c[4] * s * s * s * s;
        let h = horner_jw(&c, w);
        assert!((h - direct).norm() < 1e-12);
    }

    #[test]
    fn first_order_lag_phase_unwraps_past_minus_pi() {
        // 1 / (s + 1)^4: phase -4 atan(omega), reaching about -5.6 rad at 10 rad/s.
        let tf = TransferFunction {
            num: [1.0, 0.0, 0.0, 0.0, 0.0],
            den: [1.0, 4.0, 6.0, 4.0, 1.0],
        };
        let f = 10.0 / (2.0 * std::f64::consts::PI);
        let ph = tf.phase_at(f).unwrap();
        assert!((ph + 4.0 * 10.0_f64.atan()).abs() < 1e-12);
    }

    #[test]
    fn negative_dc_gain_starts_at_minus_pi() {
        // -1 / (s + 1): phase -pi - atan(omega).
        let tf = TransferFunction {
            num: [-1.0, 0.0, 0.0, 0.0, 0.0],
            den: [1.0, 1.0, 0.0, 0.0, 0.0],
        };
        let ph = tf.phase_at(1.0 / (2.0 * std::f64::consts::PI)).unwrap();
        assert!((ph + std::f64::consts::PI + 1.0_f64.atan()).abs() < 1e-12);
    }
}
