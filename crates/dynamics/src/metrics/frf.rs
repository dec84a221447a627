//! Frequency response to steering-wheel angle read from a recorded history (ISO 7401:2011,
//! clauses 12 and 14), and the objectives f1...f6 from it exactly as
//! `kandc_handling3dof::objectives` defines them from the linear model.
//!
//! - Swept sine: the record is resampled onto a uniform grid (linear interpolation at
//!   `analysis_rate_hz`) and handed to `kandc_handling3dof::estimate::h1_estimate`, the H1
//!   estimator `S_uy / S_uu` over Hann-windowed Welch segments with 75 % overlap (Bendat &
//!   Piersol, *Random Data*, 4th ed., sections 9.2 and 11.5). The phase of each output is
//!   continued from the lowest bin (its principal value there) to each next bin by the
//!   branch nearest the previous one.
//! - Continuous sine: one complex Fourier coefficient of input and outputs at the excitation
//!   frequency over the record's last whole periods, `H = Y(f) / U(f)` (the same estimator
//!   with one rectangular-window segment and one bin); the phase is the principal value.
//!
//! From the sampled response, f1...f6 (`kandc_handling3dof::objectives` module doc): gains
//! and continuous phases are interpolated linearly in frequency at the evaluation frequency
//! (0.5 Hz): f1 the yaw-rate gain, f2 the roll gain per lateral acceleration (deg/g), f6 the
//! lateral-acceleration delay `tau_ay = -phi_ay / (2 pi f)`, f5 `|tau_ay - tau_r|`. f3 is the
//! largest yaw-rate gain among the bins up to the band's edge (3 Hz), refined by the parabola
//! through it and its neighbours, f4 its frequency; a largest gain at the lowest bin is read
//! as the gain falling from 0 Hz (f4 = 0, [`PeakLocation::AtZero`], f3 the lowest bin's
//! gain), one at the highest bin below the edge as [`PeakLocation::AtBandEdge`].

use std::f64::consts::PI;

use kandc_handling3dof::FrfRow;
use kandc_handling3dof::estimate::h1_estimate;
use kandc_handling3dof::frf::phase_delay_s;
use kandc_handling3dof::objectives::{ObjectiveSettings, Objectives, PeakLocation};
use kandc_handling3dof::params::GRAVITY_M_PER_S2;
use kandc_handling3dof::sim::SweepRecord;
use num_complex::Complex;
use serde::{Deserialize, Serialize};

use super::signal::{check, interpolate, times};
use crate::controls::Sample;
use crate::manoeuvre::ManoeuvreError;

/// Outputs in the order of the H1 estimate: yaw rate (rad/s), roll (rad), sideslip (rad),
/// lateral acceleration (m/s^2).
fn outputs(s: &Sample) -> [f64; 4] {
    let o = &s.observation;
    [
        o.yaw_rate_rad_per_s,
        o.roll_rad,
        s.sideslip_rad,
        o.lat_acc_m_per_s2,
    ]
}

/// The record resampled at `rate_hz` from its first sample to its last (linear
/// interpolation), as the H1 estimator takes it.
pub fn uniform_record(samples: &[Sample], rate_hz: f64) -> Result<SweepRecord, ManoeuvreError> {
    check("sweep", samples, 2)?;
    let rate_hz = crate::manoeuvre::error::positive("analysis_rate_hz", rate_hz)?;
    let t = times(samples);
    let (t0, t1) = (t[0], t[t.len() - 1]);
    // Validated record: t1 > t0, rate finite and positive.
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let n = ((t1 - t0) * rate_hz).floor() as usize + 1;
    let chans: Vec<Vec<f64>> = (0..5)
        .map(|c| {
            samples
                .iter()
                .map(|s| {
                    if c == 0 {
                        s.observation.steering_wheel_rad
                    } else {
                        outputs(s)[c - 1]
                    }
                })
                .collect()
        })
        .collect();
    let at = |c: usize, k: usize| interpolate(&t, &chans[c], t0 + k as f64 / rate_hz);
    Ok(SweepRecord {
        sample_rate_hz: rate_hz,
        input_rad: (0..n).map(|k| at(0, k)).collect(),
        outputs: (0..n)
            .map(|k| [at(1, k), at(2, k), at(3, k), at(4, k)])
            .collect(),
    })
}

/// One frequency's row from the complex responses `[r, phi, beta, a_y]` per rad of
/// steering-wheel angle and their continuous phases (rad), in `FrfRow`'s units.
#[must_use]
pub fn frf_row(freq_hz: f64, h: [Complex<f64>; 4], phase_rad: [f64; 4]) -> FrfRow {
    let deg = 180.0 / PI;
    let delay = |p: f64| {
        if freq_hz > 0.0 {
            -p / (2.0 * PI * freq_hz)
        } else {
            0.0
        }
    };
    let (r, phi, beta, ay) = (h[0].norm(), h[1].norm(), h[2].norm(), h[3].norm());
    let tau_r = delay(phase_rad[0]);
    let tau_ay = delay(phase_rad[3]);
    FrfRow {
        freq_hz,
        yaw_rate_gain_per_s: r,
        yaw_rate_phase_deg: phase_rad[0] * deg,
        yaw_rate_delay_s: tau_r,
        roll_gain_deg_per_g: if ay > 0.0 {
            phi / ay * deg * GRAVITY_M_PER_S2
        } else {
            0.0
        },
        roll_gain_deg_per_deg: phi,
        roll_phase_deg: phase_rad[1] * deg,
        sideslip_gain_deg_per_deg: beta,
        sideslip_phase_deg: phase_rad[2] * deg,
        lat_acc_gain_g_per_100deg: ay / GRAVITY_M_PER_S2 * 100.0 / deg,
        lat_acc_phase_deg: phase_rad[3] * deg,
        lat_acc_delay_s: tau_ay,
        lat_acc_lag_behind_yaw_rate_s: tau_ay - tau_r,
    }
}

/// The frequency response estimated from a swept-sine record, with the yaw-rate coherence.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EstimatedFrf {
    /// One row per FFT bin in the band.
    pub rows: Vec<FrfRow>,
    /// Coherence `gamma^2` of the yaw-rate estimate at each row, in [0, 1].
    pub yaw_rate_coherence: Vec<f64>,
}

/// H1 estimate of the response of a swept-sine record (module doc) with Welch segments of
/// `segment_len` samples at `rate_hz`, bins in `[min_hz, max_hz]`.
pub fn h1_frf(
    samples: &[Sample],
    rate_hz: f64,
    segment_len: usize,
    min_hz: f64,
    max_hz: f64,
) -> Result<EstimatedFrf, ManoeuvreError> {
    let rec = uniform_record(samples, rate_hz)?;
    let est = h1_estimate(&rec, segment_len, min_hz, max_hz)?;
    let mut phases = [0.0; 4];
    let mut rows = Vec::with_capacity(est.freqs_hz.len());
    let mut coherence = Vec::with_capacity(est.freqs_hz.len());
    for (i, &f) in est.freqs_hz.iter().enumerate() {
        let h: [Complex<f64>; 4] =
            std::array::from_fn(|o| Complex::new(est.outputs[o][i].re, est.outputs[o][i].im));
        for o in 0..4 {
            let principal = h[o].arg();
            phases[o] = if i == 0 {
                principal
            } else {
                principal + 2.0 * PI * ((phases[o] - principal) / (2.0 * PI)).round()
            };
        }
        rows.push(frf_row(f, h, phases));
        coherence.push(est.outputs[0][i].coherence);
    }
    if rows.is_empty() {
        return Err(ManoeuvreError::NotReached {
            manoeuvre: "sweep",
            what: "a frequency bin inside the band, Hz",
            reached: max_hz,
        });
    }
    Ok(EstimatedFrf {
        rows,
        yaw_rate_coherence: coherence,
    })
}

/// The response at one excitation frequency from the record's samples with
/// `from_s <= t <= to_s` (a whole number of periods; module doc).
pub fn single_frequency_frf(
    samples: &[Sample],
    freq_hz: f64,
    from_s: f64,
    to_s: f64,
) -> Result<FrfRow, ManoeuvreError> {
    check("sine", samples, 8)?;
    let w = 2.0 * PI * freq_hz;
    let mut acc = [Complex::new(0.0, 0.0); 5];
    // The window's samples, with its ends interpolated, so the sum covers whole periods.
    let t = times(samples);
    let chans: Vec<Vec<f64>> = (0..5)
        .map(|c| samples.iter().map(|s| values(s)[c]).collect())
        .collect();
    let at =
        |x: f64| -> (f64, [f64; 5]) { (x, std::array::from_fn(|c| interpolate(&t, &chans[c], x))) };
    let mut window = vec![at(from_s)];
    window.extend(
        samples
            .iter()
            .filter(|s| s.observation.time_s > from_s && s.observation.time_s < to_s)
            .map(|s| (s.observation.time_s, values(s))),
    );
    window.push(at(to_s));
    // Trapezoidal rule over possibly uneven samples.
    for pair in window.windows(2) {
        let ((ta, va), (tb, vb)) = (pair[0], pair[1]);
        let ea = Complex::from_polar(1.0, -w * ta);
        let eb = Complex::from_polar(1.0, -w * tb);
        for c in 0..5 {
            acc[c] += 0.5 * (tb - ta) * (ea * va[c] + eb * vb[c]);
        }
    }
    if acc[0].norm() == 0.0 {
        return Err(ManoeuvreError::NotReached {
            manoeuvre: "sine",
            what: "a steering input at the excitation frequency within the window, rad s",
            reached: 0.0,
        });
    }
    let h: [Complex<f64>; 4] = std::array::from_fn(|o| acc[o + 1] / acc[0]);
    let phases = h.map(Complex::arg);
    Ok(frf_row(freq_hz, h, phases))
}

fn values(s: &Sample) -> [f64; 5] {
    let y = outputs(s);
    [s.observation.steering_wheel_rad, y[0], y[1], y[2], y[3]]
}

/// f1...f6 from a sampled frequency response (module doc). The rows must be ascending in
/// frequency and span the evaluation frequency.
pub fn objectives_from_frf(
    rows: &[FrfRow],
    settings: &ObjectiveSettings,
) -> Result<Objectives, ManoeuvreError> {
    let fe = settings.eval_freq_hz;
    let (Some(first), Some(last)) = (rows.first(), rows.last()) else {
        return Err(ManoeuvreError::NotReached {
            manoeuvre: "sweep",
            what: "a frequency-response row",
            reached: 0.0,
        });
    };
    if !(fe >= first.freq_hz && fe <= last.freq_hz) {
        return Err(ManoeuvreError::InvalidSetting {
            name: "eval_freq_hz",
            value: fe,
            allowed: "must lie inside the estimated band",
        });
    }
    let f: Vec<f64> = rows.iter().map(|r| r.freq_hz).collect();
    let at = |g: fn(&FrfRow) -> f64| {
        let y: Vec<f64> = rows.iter().map(g).collect();
        interpolate(&f, &y, fe)
    };
    let f1 = at(|r| r.yaw_rate_gain_per_s);
    let f2 = at(|r| r.roll_gain_deg_per_g);
    let tau_r = phase_delay_s(at(|r| r.yaw_rate_phase_deg).to_radians(), fe);
    let tau_ay = phase_delay_s(at(|r| r.lat_acc_phase_deg).to_radians(), fe);
    let band: Vec<&FrfRow> = rows
        .iter()
        .filter(|r| r.freq_hz <= settings.peak_band_max_hz)
        .collect();
    if band.is_empty() {
        return Err(ManoeuvreError::InvalidSetting {
            name: "peak_band_max_hz",
            value: settings.peak_band_max_hz,
            allowed: "must reach the lowest estimated frequency",
        });
    }
    let mut k = 0;
    for (i, r) in band.iter().enumerate() {
        if r.yaw_rate_gain_per_s > band[k].yaw_rate_gain_per_s {
            k = i;
        }
    }
    let (f4, f3, yaw_peak) = if k == 0 {
        (0.0, band[0].yaw_rate_gain_per_s, PeakLocation::AtZero)
    } else if k + 1 == band.len() {
        (
            settings.peak_band_max_hz,
            band[k].yaw_rate_gain_per_s,
            PeakLocation::AtBandEdge,
        )
    } else {
        let ts = [band[k - 1].freq_hz, band[k].freq_hz, band[k + 1].freq_hz];
        let ys = [
            band[k - 1].yaw_rate_gain_per_s,
            band[k].yaw_rate_gain_per_s,
            band[k + 1].yaw_rate_gain_per_s,
        ];
        let (fp, gp) =
            super::signal::first_peak(&ts, &ys, f64::NEG_INFINITY, ts[0]).unwrap_or((ts[1], ys[1]));
        (fp, gp, PeakLocation::Interior)
    };
    Ok(Objectives::from_response(
        f1,
        f2,
        (f3, f4, yaw_peak),
        tau_r,
        tau_ay,
    ))
}
