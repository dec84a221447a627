//! The six handling objectives f1...f6 (paper eq 79, read with its Tables 2-3) and ISO 7401's
//! frequency-response characteristic values.
//!
//! # Definitions (all at the test speed, response to steering-wheel angle)
//!
//! | | quantity | unit | sense |
//! |---|---|---|---|
//! | f1 | yaw-rate gain `|r/delta_sw|` at 0.5 Hz | 1/s | minimise |
//! | f2 | roll-angle gain relative to lateral acceleration `|phi/a_y|` at 0.5 Hz | deg/g | minimise |
//! | f3 | peak yaw-rate gain `max_f |r/delta_sw|` over 0...3 Hz | 1/s | minimise |
//! | f4 | frequency of that peak (yaw-rate resonance) | Hz | maximise |
//! | f5 | time lag between yaw rate and lateral acceleration at 0.5 Hz, `|tau_ay - tau_r|` | s | minimise |
//! | f6 | delay of lateral acceleration behind steering-wheel angle at 0.5 Hz, `tau_ay` | s | minimise |
//!
//! with `tau = -phi/(2 pi f)`, `phi` the unwrapped phase (rad). The paper's definitions
//! disagree between eq 79, Tables 2-3 and its text (eq 79 writes f2 and f3 as the roll and
//! sideslip gains to steering at 0.5 Hz, and f5/f6 as the delays of yaw rate and roll angle
//! behind the steering); we take the quantities named in Tables 2-3 and plotted in Figs 22-27
//! and 34-39 (docs/objectives.md in the repository compares the readings one by one).
//!
//! f3/f4: the maximum of the yaw-rate gain over the band `[0, peak_band_max_hz]` and its
//! frequency, located exactly: `|H(j omega)|^2` is a rational function of `omega^2`, its
//! interior stationary points are the real roots of a polynomial (the derivative's
//! numerator), found to machine precision by a bracketed root finder, and the maximum is the
//! largest gain among them and the band's two ends (the private module `peak` has the
//! derivation). f4 is therefore a smooth function of the parameters wherever the peak is an
//! interior resonance, and can be differenced with any small step. When the gain has no
//! interior peak because it falls from 0 Hz (a heavily damped yaw mode), the maximum is the
//! steady-state gain, f4 = 0 Hz, and [`PeakLocation::AtZero`] says so; this is the continuous
//! limit of a resonance peak that moves to 0 Hz as the damping grows. A gain still rising at
//! the band's upper edge is reported as [`PeakLocation::AtBandEdge`] with f4 the band edge.

use serde::{Deserialize, Serialize};

use crate::error::{Error, positive};
use crate::frf::delay_s;
use crate::model::StateSpace;
use crate::params::{GRAVITY_M_PER_S2, VehicleParams};
use crate::peak::{PeakAt, peak};
use crate::tf::{MAX_FREQ_HZ, TransferFunction, TransferFunctions};

/// Where the yaw-rate gain peak was found.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
#[non_exhaustive]
pub enum PeakLocation {
    /// An interior maximum: a resonance.
    Interior,
    /// The gain falls from 0 Hz: no resonance, f4 = 0.
    AtZero,
    /// The gain still rises at the band's upper edge: f4 = the edge.
    AtBandEdge,
}

/// The six objectives, each defined in the module doc.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Objectives {
    /// f1: yaw-rate gain at the evaluation frequency (0.5 Hz), 1/s.
    pub f1: f64,
    /// f2: roll-angle gain relative to lateral acceleration at 0.5 Hz, deg/g.
    pub f2: f64,
    /// f3: peak yaw-rate gain over the band, 1/s.
    pub f3: f64,
    /// f4: frequency of the peak yaw-rate gain, Hz.
    pub f4: f64,
    /// f5: time lag between yaw rate and lateral acceleration at 0.5 Hz, s.
    pub f5: f64,
    /// f6: delay of lateral acceleration behind steering-wheel angle at 0.5 Hz, s.
    pub f6: f64,
    /// Where the yaw-rate peak was (interior, at 0 Hz, at the band edge).
    pub yaw_peak: PeakLocation,
}

impl Objectives {
    /// The objectives from what a frequency response gives (module doc): f1 the yaw-rate gain
    /// (1/s) and f2 the roll gain per lateral acceleration (deg/g) at the evaluation frequency;
    /// the yaw-rate peak `(gain 1/s, frequency Hz, location)` as f3, f4; the delays (s) of yaw
    /// rate and lateral acceleration behind the steering at the evaluation frequency, from
    /// which f5 `= |tau_ay - tau_r|` and f6 `= tau_ay`.
    #[must_use]
    pub fn from_response(
        f1: f64,
        f2: f64,
        (f3, f4, yaw_peak): (f64, f64, PeakLocation),
        yaw_rate_delay_s: f64,
        lat_acc_delay_s: f64,
    ) -> Self {
        Self {
            f1,
            f2,
            f3,
            f4,
            f5: (lat_acc_delay_s - yaw_rate_delay_s).abs(),
            f6: lat_acc_delay_s,
            yaw_peak,
        }
    }

    /// Short names of f1...f6.
    pub const NAMES: [&'static str; 6] = [
        "yaw_rate_gain_0p5hz",
        "roll_gain_per_lat_acc_0p5hz",
        "peak_yaw_rate_gain",
        "yaw_rate_resonance_frequency",
        "yaw_rate_to_lat_acc_lag_0p5hz",
        "lat_acc_delay_0p5hz",
    ];
    /// Units of f1...f6.
    pub const UNITS: [&'static str; 6] = ["1/s", "deg/g", "1/s", "Hz", "s", "s"];
    /// Whether each objective is to be minimised (`true`) or maximised (`false`, only f4).
    pub const MINIMISE: [bool; 6] = [true, true, true, false, true, true];

    /// `[f1, ..., f6]`.
    #[must_use]
    pub fn as_array(&self) -> [f64; 6] {
        [self.f1, self.f2, self.f3, self.f4, self.f5, self.f6]
    }
}

/// Where and how the objectives are evaluated.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ObjectiveSettings {
    /// Frequency of f1, f2, f5, f6, Hz (0.5 in the paper).
    pub eval_freq_hz: f64,
    /// Upper end of the band searched for the yaw-rate peak (f3, f4), Hz; the lower end is
    /// 0 Hz. 3 Hz, the top of the paper's sweep.
    pub peak_band_max_hz: f64,
}

impl Default for ObjectiveSettings {
    fn default() -> Self {
        Self {
            eval_freq_hz: 0.5,
            peak_band_max_hz: 3.0,
        }
    }
}

/// The six objectives with the default settings (0.5 Hz, peak search 0-3 Hz).
///
/// Allocation-free: builds the model, its transfer functions and evaluates them directly.
pub fn objectives(p: &VehicleParams) -> Result<Objectives, Error> {
    objectives_with(p, &ObjectiveSettings::default())
}

/// The six objectives with explicit settings.
pub fn objectives_with(p: &VehicleParams, s: &ObjectiveSettings) -> Result<Objectives, Error> {
    let ss = StateSpace::new(p)?;
    let tfs = TransferFunctions::from_state_space(&ss);
    tfs.check_stable()?;
    objectives_tf(&tfs, s)
}

/// The six objectives from already computed transfer functions (must be stable).
pub fn objectives_tf(tfs: &TransferFunctions, s: &ObjectiveSettings) -> Result<Objectives, Error> {
    let fe = positive("eval_freq_hz", s.eval_freq_hz)?;
    let band = positive("peak_band_max_hz", s.peak_band_max_hz)?;
    if band > MAX_FREQ_HZ {
        return Err(Error::InvalidParameter {
            name: "peak_band_max_hz",
            value: band,
            allowed: "must be at most 1000 Hz",
        });
    }
    let w = 2.0 * std::f64::consts::PI * fe;
    let r = tfs.yaw_rate.eval_jw(w);
    let ay = tfs.lat_acc.eval_jw(w);
    let phi = tfs.roll.eval_jw(w);
    let f1 = r.norm();
    let deg = 180.0 / std::f64::consts::PI;
    let f2 = if ay.norm() > 0.0 {
        phi.norm() / ay.norm() * deg * GRAVITY_M_PER_S2
    } else {
        0.0
    };
    let (f4, f3, yaw_peak) = yaw_peak(&tfs.yaw_rate, band)?;
    let tau_r = delay_s(&tfs.yaw_rate, fe, tfs.yaw_rate.phase_at(fe)?)?;
    let tau_ay = delay_s(&tfs.lat_acc, fe, tfs.lat_acc.phase_at(fe)?)?;
    Ok(Objectives::from_response(
        f1,
        f2,
        (f3, f4, yaw_peak),
        tau_r,
        tau_ay,
    ))
}

/// Peak of `|tf(j 2 pi f)|` over `[0, band]`: (frequency, gain, location).
fn yaw_peak(tf: &TransferFunction, band: f64) -> Result<(f64, f64, PeakLocation), Error> {
    let pk = peak(tf, band)?;
    let at = match pk.at {
        PeakAt::Zero => PeakLocation::AtZero,
        PeakAt::Interior => PeakLocation::Interior,
        PeakAt::BandEdge => PeakLocation::AtBandEdge,
    };
    Ok((pk.freq_hz, pk.gain, at))
}

/// ISO 7401 (lateral transient response, frequency-response method) characteristic values.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Iso7401Values {
    /// Steady-state yaw-rate gain `r/delta_sw` at 0 Hz, 1/s.
    pub steady_yaw_rate_gain_per_s: f64,
    /// Steady-state lateral-acceleration gain at 0 Hz, g per 100 deg of steering-wheel angle.
    pub steady_lat_acc_gain_g_per_100deg: f64,
    /// Peak yaw-rate gain over the steady-state gain (ISO 7401's "resonance ratio").
    pub yaw_rate_peak_to_steady_ratio: f64,
    /// Frequency of the yaw-rate gain peak, Hz (0 when the gain has no interior peak).
    pub yaw_rate_peak_frequency_hz: f64,
    /// Yaw-rate phase lag behind steering-wheel angle at 1 Hz, deg (positive: lag).
    pub yaw_rate_phase_lag_1hz_deg: f64,
    /// Lateral-acceleration phase lag behind steering-wheel angle at 1 Hz, deg.
    pub lat_acc_phase_lag_1hz_deg: f64,
}

/// ISO 7401's frequency-response characteristic values (peak searched over 0-3 Hz).
pub fn iso7401_values(p: &VehicleParams) -> Result<Iso7401Values, Error> {
    let ss = StateSpace::new(p)?;
    let tfs = TransferFunctions::from_state_space(&ss);
    tfs.check_stable()?;
    let steady = tfs.yaw_rate.dc_gain();
    let (f_peak, g_peak, _) =
        yaw_peak(&tfs.yaw_rate, ObjectiveSettings::default().peak_band_max_hz)?;
    let deg = 180.0 / std::f64::consts::PI;
    Ok(Iso7401Values {
        steady_yaw_rate_gain_per_s: steady,
        steady_lat_acc_gain_g_per_100deg: tfs.lat_acc.dc_gain() / GRAVITY_M_PER_S2 * 100.0 / deg,
        yaw_rate_peak_to_steady_ratio: g_peak / steady.abs(),
        yaw_rate_peak_frequency_hz: f_peak,
        yaw_rate_phase_lag_1hz_deg: -tfs.yaw_rate.phase_at(1.0)? * deg,
        lat_acc_phase_lag_1hz_deg: -tfs.lat_acc.phase_at(1.0)? * deg,
    })
}
