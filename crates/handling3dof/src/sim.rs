//! Time-domain simulation of the model: exact discretisation for piecewise-linear input, the
//! swept-sine (chirp) steering test and the ISO 7401 step-steer test.
//!
//! The input is linear between samples (first-order hold), so the discrete model
//! `x[k+1] = Phi x[k] + Gamma1 u[k] + Gamma2 (u[k+1] - u[k]) / h` is the **exact** solution of
//! `x' = A x + B u` for such an input (Franklin, Powell & Workman, *Digital Control of Dynamic
//! Systems*, 3rd ed., section 6.3.2). `Phi`, `Gamma1` and `Gamma2` are blocks of one matrix
//! exponential of the augmented 6x6 matrix `[[A, B, 0], [0, 0, 1], [0, 0, 0]] h` (Van Loan 1978).
//! A ramp input whose corners fall on samples is therefore simulated without error.

#![allow(non_snake_case)]

use nalgebra::{Matrix4, Matrix6, Vector4};
use serde::{Deserialize, Serialize};

use crate::error::{Error, non_negative, positive};
use crate::model::{OUT_LAT_ACC, OUT_ROLL, OUT_SIDESLIP, OUT_YAW_RATE, StateSpace};
use crate::tf::TransferFunctions;

/// Highest speed a simulation accepts, m/s (720 km/h: beyond any road vehicle).
pub const MAX_SPEED_M_PER_S: f64 = 200.0;
/// Highest sample rate a simulation accepts, Hz.
pub const MAX_SAMPLE_RATE_HZ: f64 = 100_000.0;
/// Longest duration of any part of a simulated test (quiet, sweep, ramp, before, after), s.
pub const MAX_DURATION_S: f64 = 36_000.0;
/// Most samples of one simulated record: the step count of the time integration.
pub const MAX_SAMPLES: f64 = 4.0e6;

/// Refuse a model a simulation cannot serve: an absurd speed, or an unstable model (whose
/// response grows without bound).
fn check_model(ss: &StateSpace) -> Result<(), Error> {
    let v = positive("speed_m_per_s", ss.speed_m_per_s)?;
    if v > MAX_SPEED_M_PER_S {
        return Err(Error::InvalidParameter {
            name: "speed_m_per_s",
            value: v,
            allowed: "a simulation needs a speed of at most 200 m/s",
        });
    }
    TransferFunctions::from_state_space(ss).check_stable()
}

/// Check a sample rate and the parts of a record (name, duration in s): each within its
/// bound, and the whole record at most [`MAX_SAMPLES`] long (the longest part is named).
fn check_record(fs: f64, parts: &[(&'static str, f64)]) -> Result<(), Error> {
    if fs > MAX_SAMPLE_RATE_HZ {
        return Err(Error::InvalidParameter {
            name: "sample_rate_hz",
            value: fs,
            allowed: "must be at most 100 kHz",
        });
    }
    let mut total = 0.0;
    let mut longest = parts[0];
    for &(name, t) in parts {
        if t > MAX_DURATION_S {
            return Err(Error::InvalidParameter {
                name,
                value: t,
                allowed: "a simulated test's parts last at most 36000 s each",
            });
        }
        total += t;
        if t > longest.1 {
            longest = (name, t);
        }
    }
    if total * fs > MAX_SAMPLES {
        return Err(Error::InvalidParameter {
            name: longest.0,
            value: longest.1,
            allowed: "the record (durations times sample_rate_hz) must be at most 4e6 samples",
        });
    }
    Ok(())
}

/// The model discretised at a fixed step for first-order-hold input.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Discrete {
    /// State transition `e^{A h}`.
    pub phi: Matrix4<f64>,
    /// `integral_0^h e^{A s} ds B`.
    pub gamma1: Vector4<f64>,
    /// `integral_0^h e^{A s} (h - s) ds B`.
    pub gamma2: Vector4<f64>,
    /// Step, s.
    pub step_s: f64,
}

impl Discrete {
    /// Discretise `ss` at step `h` (s).
    pub fn new(ss: &StateSpace, h: f64) -> Result<Self, Error> {
        let h = positive("step_s", h)?;
        let mut m = Matrix6::<f64>::zeros();
        m.fixed_view_mut::<4, 4>(0, 0).copy_from(&(ss.a * h));
        m.fixed_view_mut::<4, 1>(0, 4).copy_from(&(ss.b * h));
        m[(4, 5)] = h;
        let e = m.exp();
        let phi = e.fixed_view::<4, 4>(0, 0).into_owned();
        let gamma1 = e.fixed_view::<4, 1>(0, 4).into_owned();
        // The (0,5) block is integral_0^h e^{A s} B (h - s) ds (Van Loan 1978, Theorem 1; checked
        // against the Taylor series in the tests).
        let gamma2 = e.fixed_view::<4, 1>(0, 5).into_owned();
        Ok(Self {
            phi,
            gamma1,
            gamma2,
            step_s: h,
        })
    }

    /// Simulate from rest for input samples `u` (rad of steering-wheel angle at `k h`),
    /// returning the outputs `[r, phi, beta, a_y]` at every sample.
    #[must_use]
    pub fn simulate(&self, ss: &StateSpace, u: &[f64]) -> Vec<[f64; 4]> {
        let mut x = Vector4::zeros();
        let mut out = Vec::with_capacity(u.len());
        for k in 0..u.len() {
            let y = ss.c * x + ss.d * u[k];
            out.push([
                y[OUT_YAW_RATE],
                y[OUT_ROLL],
                y[OUT_SIDESLIP],
                y[OUT_LAT_ACC],
            ]);
            if k + 1 < u.len() {
                let du = (u[k + 1] - u[k]) / self.step_s;
                x = self.phi * x + self.gamma1 * u[k] + self.gamma2 * du;
            }
        }
        out
    }
}

/// One sample of a simulated test. Angles in degrees at this edge, names say so.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TimeRow {
    /// Time, s.
    pub time_s: f64,
    /// Steering-wheel angle, deg.
    pub steering_wheel_deg: f64,
    /// Yaw rate, deg/s.
    pub yaw_rate_deg_per_s: f64,
    /// Roll angle, deg (positive right side down).
    pub roll_deg: f64,
    /// Sideslip angle, deg.
    pub sideslip_deg: f64,
    /// Lateral acceleration, m/s^2.
    pub lat_acc_m_per_s2: f64,
}

/// Settings of the swept-sine steering test (ISO 7401 style linear chirp).
///
/// The record is `quiet_time_s` of straight running, the chirp over `sweep_time_s`, and
/// `quiet_time_s` more while the response dies out. The quiet parts let every Welch segment
/// that sees the chirp be complete, so the 75 %-overlapped Hann windows weight every instant
/// of the chirp equally (their squares sum to a constant), which cancels the first-order
/// window error of a non-stationary input.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SweepSettings {
    /// Start frequency, Hz.
    pub start_hz: f64,
    /// End frequency, Hz.
    pub end_hz: f64,
    /// Duration of the chirp, s.
    pub sweep_time_s: f64,
    /// Zero steering before and after the chirp, s (at least one Welch segment).
    pub quiet_time_s: f64,
    /// Steering-wheel amplitude, rad (the model is linear; this only scales the record).
    pub amplitude_rad: f64,
    /// Sample rate, Hz.
    pub sample_rate_hz: f64,
    /// Welch segment length, samples (a power of two is fastest; 75 % overlap).
    pub segment_len: usize,
}

impl Default for SweepSettings {
    /// 0.1-3 Hz over 200 s, 41 s quiet each side, 20 deg, 100 Hz sampling, 4096-sample
    /// (40.96 s, 0.024 Hz resolution) Hann segments.
    fn default() -> Self {
        Self {
            start_hz: 0.1,
            end_hz: 3.0,
            sweep_time_s: 200.0,
            quiet_time_s: 41.0,
            amplitude_rad: 20.0_f64.to_radians(),
            sample_rate_hz: 100.0,
            segment_len: 4096,
        }
    }
}

impl SweepSettings {
    fn samples(&self, t: f64) -> usize {
        // Validated: finite, positive and bounded, so the cast is exact enough.
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let n = (t * self.sample_rate_hz).round() as usize;
        n
    }

    /// Record length, samples.
    #[must_use]
    pub fn n_samples(&self) -> usize {
        2 * self.samples(self.quiet_time_s) + self.samples(self.sweep_time_s) + 1
    }

    pub(crate) fn validate(&self) -> Result<(), Error> {
        let f0 = non_negative("start_hz", self.start_hz)?;
        let f1 = positive("end_hz", self.end_hz)?;
        let fs = positive("sample_rate_hz", self.sample_rate_hz)?;
        positive("amplitude_rad", self.amplitude_rad)?;
        let ts = positive("sweep_time_s", self.sweep_time_s)?;
        let tq = non_negative("quiet_time_s", self.quiet_time_s)?;
        if f1 <= f0 {
            return Err(Error::InvalidParameter {
                name: "end_hz",
                value: f1,
                allowed: "must exceed start_hz",
            });
        }
        if f1 >= fs / 4.0 {
            return Err(Error::InvalidParameter {
                name: "end_hz",
                value: f1,
                allowed: "must be below a quarter of sample_rate_hz",
            });
        }
        check_record(fs, &[("sweep_time_s", ts), ("quiet_time_s", 2.0 * tq)])?;
        if self.segment_len < 16
            || !self.segment_len.is_multiple_of(4)
            || self.segment_len > self.n_samples()
        {
            return Err(Error::InvalidParameter {
                name: "segment_len",
                value: self.segment_len as f64,
                allowed: "must be a multiple of 4, >= 16 and not longer than the record",
            });
        }
        Ok(())
    }

    /// The steering input, rad: zeros, then the chirp
    /// `A sin(2 pi (f0 t + (f1 - f0) t^2 / (2 T)))` (t from the chirp's start), then zeros.
    #[must_use]
    pub fn input(&self) -> Vec<f64> {
        let nq = self.samples(self.quiet_time_s);
        let ns = self.samples(self.sweep_time_s);
        let k = (self.end_hz - self.start_hz) / self.sweep_time_s;
        (0..self.n_samples())
            .map(|i| {
                if i < nq || i > nq + ns {
                    return 0.0;
                }
                let t = (i - nq) as f64 / self.sample_rate_hz;
                let ph = 2.0 * std::f64::consts::PI * (self.start_hz * t + 0.5 * k * t * t);
                self.amplitude_rad * ph.sin()
            })
            .collect()
    }
}

/// The simulated swept-sine test: input samples and outputs `[r, phi, beta, a_y]`.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepRecord {
    /// Sample rate, Hz.
    pub sample_rate_hz: f64,
    /// Steering-wheel angle, rad.
    pub input_rad: Vec<f64>,
    /// Outputs per sample: yaw rate (rad/s), roll (rad), sideslip (rad), `a_y` (m/s^2).
    pub outputs: Vec<[f64; 4]>,
}

impl SweepRecord {
    /// The record as rows in display units.
    #[must_use]
    pub fn rows(&self) -> Vec<TimeRow> {
        time_rows(self.sample_rate_hz, 0.0, &self.input_rad, &self.outputs)
    }
}

fn time_rows(fs: f64, t0: f64, u: &[f64], y: &[[f64; 4]]) -> Vec<TimeRow> {
    u.iter()
        .zip(y)
        .enumerate()
        .map(|(i, (&u, y))| TimeRow {
            time_s: i as f64 / fs - t0,
            steering_wheel_deg: u.to_degrees(),
            yaw_rate_deg_per_s: y[0].to_degrees(),
            roll_deg: y[1].to_degrees(),
            sideslip_deg: y[2].to_degrees(),
            lat_acc_m_per_s2: y[3],
        })
        .collect()
}

/// Simulate the swept-sine steering test from rest.
///
/// Errors: invalid settings (a record of more than [`MAX_SAMPLES`] samples included), a speed
/// above [`MAX_SPEED_M_PER_S`], an unstable model.
pub fn simulate_sweep(ss: &StateSpace, s: &SweepSettings) -> Result<SweepRecord, Error> {
    s.validate()?;
    check_model(ss)?;
    let d = Discrete::new(ss, 1.0 / s.sample_rate_hz)?;
    let u = s.input();
    let y = d.simulate(ss, &u);
    Ok(SweepRecord {
        sample_rate_hz: s.sample_rate_hz,
        input_rad: u,
        outputs: y,
    })
}

/// Settings of the ISO 7401 step-steer test.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StepSettings {
    /// Final steering-wheel angle, rad.
    pub amplitude_rad: f64,
    /// Duration of the 0-100 % steering ramp, s (ISO 7401: 10-90 % within 0.15 s).
    pub ramp_time_s: f64,
    /// Time before the ramp starts, s.
    pub pre_time_s: f64,
    /// Time after the 50 % point, s.
    pub post_time_s: f64,
    /// Sample rate, Hz.
    pub sample_rate_hz: f64,
}

impl Default for StepSettings {
    /// 20 deg in 0.1 s, 0.5 s before, 5 s after, 1 kHz.
    fn default() -> Self {
        Self {
            amplitude_rad: 20.0_f64.to_radians(),
            ramp_time_s: 0.1,
            pre_time_s: 0.5,
            post_time_s: 5.0,
            sample_rate_hz: 1000.0,
        }
    }
}

/// Response-time values of one signal in a step-steer test (ISO 7401 section 8).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StepResponseValues {
    /// Steady-state value (the model's exact 0 Hz gain times the amplitude), SI.
    pub steady_state: f64,
    /// Time from the 50 % steering point until the signal first reaches 90 % of its steady
    /// state, s.
    pub response_time_s: f64,
    /// Time from the 50 % steering point to the first maximum, s (`None`: no overshoot).
    pub peak_response_time_s: Option<f64>,
    /// Overshoot `(peak - steady) / steady` (0 when the signal never exceeds its steady state).
    pub overshoot: f64,
}

/// The step-steer test: the time history and its characteristic values.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StepResult {
    /// Time history, time zero at 50 % of the steering input.
    pub rows: Vec<TimeRow>,
    /// Yaw rate (rad/s).
    pub yaw_rate: StepResponseValues,
    /// Lateral acceleration (m/s^2).
    pub lat_acc: StepResponseValues,
}

/// Simulate the ISO 7401 step-steer test (a ramp to `amplitude_rad`) and evaluate it.
///
/// Crossing times are interpolated linearly between samples.
///
/// Errors: invalid settings (a record of more than [`MAX_SAMPLES`] samples included), a speed
/// above [`MAX_SPEED_M_PER_S`], an unstable model.
pub fn step_steer(ss: &StateSpace, s: &StepSettings) -> Result<StepResult, Error> {
    let fs = positive("sample_rate_hz", s.sample_rate_hz)?;
    let ramp = positive("ramp_time_s", s.ramp_time_s)?;
    let pre = non_negative("pre_time_s", s.pre_time_s)?;
    let post = positive("post_time_s", s.post_time_s)?;
    check_record(
        fs,
        &[
            ("pre_time_s", pre),
            ("ramp_time_s", ramp),
            ("post_time_s", post),
        ],
    )?;
    check_model(ss)?;
    let amp = crate::error::finite("amplitude_rad", s.amplitude_rad)?;
    if amp == 0.0 {
        return Err(Error::InvalidParameter {
            name: "amplitude_rad",
            value: amp,
            allowed: "must not be 0",
        });
    }
    let total = s.pre_time_s + s.ramp_time_s + s.post_time_s;
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let n = (total * fs).round() as usize + 1;
    let t_half = s.pre_time_s + 0.5 * s.ramp_time_s;
    let u: Vec<f64> = (0..n)
        .map(|i| {
            let t = i as f64 / fs;
            amp * ((t - s.pre_time_s) / s.ramp_time_s).clamp(0.0, 1.0)
        })
        .collect();
    let d = Discrete::new(ss, 1.0 / fs)?;
    let y = d.simulate(ss, &u);
    let dc = ss.dc_gains()?;
    let times: Vec<f64> = (0..n).map(|i| i as f64 / fs - t_half).collect();
    let eval = |idx: usize| {
        let sig: Vec<f64> = y.iter().map(|v| v[idx]).collect();
        response_values(&times, &sig, dc[idx] * amp)
    };
    Ok(StepResult {
        rows: time_rows(fs, t_half, &u, &y),
        yaw_rate: eval(OUT_YAW_RATE),
        lat_acc: eval(OUT_LAT_ACC),
    })
}

/// ISO 7401 response times of a signal (times relative to the 50 % steering point).
fn response_values(t: &[f64], y: &[f64], steady: f64) -> StepResponseValues {
    // Work with the signal normalised by its steady state (handles negative steps).
    let z: Vec<f64> = y.iter().map(|v| v / steady).collect();
    let mut response = f64::NAN;
    for k in 1..z.len() {
        if z[k] >= 0.9 && z[k - 1] < 0.9 {
            response = t[k - 1] + (0.9 - z[k - 1]) / (z[k] - z[k - 1]) * (t[k] - t[k - 1]);
            break;
        }
    }
    if response.is_nan() {
        // Never reached within the record (an extremely slow response): the record's end.
        response = *t.last().unwrap_or(&0.0);
    }
    // First local maximum above the steady state.
    let mut peak = None;
    let mut overshoot = 0.0;
    for k in 1..z.len().saturating_sub(1) {
        if z[k] > 1.0 && z[k] >= z[k - 1] && z[k] > z[k + 1] {
            // Parabolic refinement through three samples.
            let (a, b, c) = (z[k - 1], z[k], z[k + 1]);
            let den = a - 2.0 * b + c;
            let off = if den.abs() > 0.0 {
                0.5 * (a - c) / den
            } else {
                0.0
            };
            let dt = t[k + 1] - t[k];
            peak = Some(t[k] + off * dt);
            overshoot = (b - 0.25 * (a - c) * off) - 1.0;
            break;
        }
    }
    StepResponseValues {
        steady_state: steady,
        response_time_s: response,
        peak_response_time_s: peak,
        overshoot,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The blocks of the augmented exponential against their Taylor series for a small step.
    #[test]
    fn discretisation_blocks_match_series() {
        #[rustfmt::skip]
        let a = Matrix4::new(
            -2.0, 0.5, 0.1, 0.0,
            1.0, -3.0, 0.0, 0.2,
            0.0, 0.0, 0.0, 1.0,
            0.3, 0.1, -50.0, -4.0,
        );
        let b = Vector4::new(1.0, 2.0, 0.0, 0.5);
        let ss = StateSpace {
            a,
            b,
            c: Matrix4::identity(),
            d: Vector4::zeros(),
            speed_m_per_s: 1.0,
            energy: crate::model::EnergyWeights {
                mass_kg: 1.0,
                yaw_inertia_kg_m2: 1.0,
                roll_inertia_kg_m2: 1.0,
                net_roll_stiffness_n_m_per_rad: 1.0,
            },
        };
        let h = 1e-3;
        let d = Discrete::new(&ss, h).unwrap();
        // Gamma1 = sum_k A^k h^(k+1) / (k+1)! B, Gamma2 = sum_k A^k h^(k+2) / (k+2)! B
        // (20 terms: exact to rounding for |A h| ~ 0.05).
        let mut g1 = Vector4::zeros();
        let mut g2 = Vector4::zeros();
        let mut ak = Matrix4::<f64>::identity();
        let mut fact1 = 1.0;
        for k in 0..20 {
            let kf = f64::from(k);
            fact1 *= kf + 1.0;
            let fact2 = fact1 * (kf + 2.0);
            g1 += ak * b * (h.powi(k + 1) / fact1);
            g2 += ak * b * (h.powi(k + 2) / fact2);
            ak *= a;
        }
        assert!((d.gamma1 - g1).norm() < 1e-12 * g1.norm());
        assert!((d.gamma2 - g2).norm() < 1e-10 * g2.norm());
    }

    #[test]
    fn response_values_of_a_first_order_step() {
        // y = 1 - e^{-t/T} from t = 0: 90 % at T ln 10, no overshoot.
        let tc = 0.2;
        let t: Vec<f64> = (0..3000).map(|i| f64::from(i) * 1e-3).collect();
        let y: Vec<f64> = t.iter().map(|&t| 2.0 * (1.0 - (-t / tc).exp())).collect();
        let v = response_values(&t, &y, 2.0);
        assert!((v.response_time_s - tc * 10.0_f64.ln()).abs() < 1e-6);
        assert!(v.peak_response_time_s.is_none() && v.overshoot == 0.0);
    }
}
