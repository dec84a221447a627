//! Frequency response to steering-wheel angle: gains, continuous phases and delays
//! (paper eqs 74-78), one row per frequency.
//!
//! Delay `tau = -phi / (2 pi f)` with `phi` the unwrapped phase in radians (our reading of
//! eq 78; docs/objectives.md in the repository): positive for a lagging response, and
//! `tau -> ` the group delay `-d phi / d omega` as `f -> 0`. The paper's eq 78 writes the delay
//! with a phase "theta +/- 180 degrees", which is only right for a sign-inverted signal; we
//! measure every response with its own sign (ISO 8855), so the steady-state yaw-rate and
//! lateral-acceleration gains are positive and no 180-degree shift is needed.

use serde::{Deserialize, Serialize};

use crate::error::Error;
use crate::model::StateSpace;
use crate::params::{GRAVITY_M_PER_S2, VehicleParams};
use crate::tf::{TransferFunction, TransferFunctions};

/// Frequency at which a 0 Hz row's delays are evaluated (the limit `tau -> ` group delay),
/// Hz. The error of `-phi(f)/(2 pi f)` against the group delay is O(f^2).
const DELAY_LIMIT_FREQ_HZ: f64 = 1e-5;

/// One frequency of the response to steering-wheel angle. Gains are magnitudes; phases are
/// continuous from 0 Hz (negative: lag).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FrfRow {
    /// Frequency, Hz.
    pub freq_hz: f64,
    /// Yaw-rate gain `|r / delta_sw|`, (rad/s)/rad = 1/s (also (deg/s)/deg).
    pub yaw_rate_gain_per_s: f64,
    /// Yaw-rate phase, deg.
    pub yaw_rate_phase_deg: f64,
    /// Yaw-rate delay behind the steering-wheel angle, s.
    pub yaw_rate_delay_s: f64,
    /// Roll-angle gain relative to lateral acceleration `|phi / a_y|`, deg/g (g = 9.80665 m/s^2).
    pub roll_gain_deg_per_g: f64,
    /// Roll-angle gain relative to steering-wheel angle `|phi / delta_sw|`, deg/deg.
    pub roll_gain_deg_per_deg: f64,
    /// Roll-angle phase relative to steering-wheel angle, deg.
    pub roll_phase_deg: f64,
    /// Sideslip gain `|beta / delta_sw|`, deg/deg.
    pub sideslip_gain_deg_per_deg: f64,
    /// Sideslip phase, deg (starts at -180 when the steady-state sideslip is negative, i.e.
    /// above the speed where it changes sign).
    pub sideslip_phase_deg: f64,
    /// Lateral-acceleration gain `|a_y / delta_sw|`, g per 100 deg of steering-wheel angle.
    pub lat_acc_gain_g_per_100deg: f64,
    /// Lateral-acceleration phase, deg.
    pub lat_acc_phase_deg: f64,
    /// Lateral-acceleration delay behind the steering-wheel angle, s (f6 at 0.5 Hz).
    pub lat_acc_delay_s: f64,
    /// How far lateral acceleration lags behind yaw rate, `tau_ay - tau_r`, s (positive when
    /// yaw rate leads, as it does in a linear car; f5 is its magnitude at 0.5 Hz).
    pub lat_acc_lag_behind_yaw_rate_s: f64,
}

/// Delay `tau = -phi / (2 pi f)` (s) of a response with continuous phase `phi` (rad) at `f`;
/// at `f = 0` the limit, evaluated at [`DELAY_LIMIT_FREQ_HZ`].
pub(crate) fn delay_s(tf: &TransferFunction, freq_hz: f64, phase_rad: f64) -> Result<f64, Error> {
    if freq_hz > 0.0 {
        Ok(phase_delay_s(phase_rad, freq_hz))
    } else {
        let ph = tf.phase_at(DELAY_LIMIT_FREQ_HZ)?;
        Ok(phase_delay_s(ph, DELAY_LIMIT_FREQ_HZ))
    }
}

/// Phase delay `tau = -phi / (2 pi f)` (s) of a response of phase `phi` (rad, continuous,
/// negative when lagging) at `f > 0` (Hz): positive for a lag, the group delay as `f -> 0`.
#[must_use]
pub fn phase_delay_s(phase_rad: f64, freq_hz: f64) -> f64 {
    -phase_rad / (2.0 * std::f64::consts::PI * freq_hz)
}

/// The frequency response of the model at each of `freqs_hz` (ascending, >= 0).
///
/// Errors: invalid parameters, an unstable model, or frequencies not ascending.
pub fn frequency_response(p: &VehicleParams, freqs_hz: &[f64]) -> Result<Vec<FrfRow>, Error> {
    let ss = StateSpace::new(p)?;
    let tfs = TransferFunctions::from_state_space(&ss);
    tfs.check_stable()?;
    frequency_response_tf(&tfs, freqs_hz)
}

/// [`frequency_response`] from already computed transfer functions.
///
/// One pass over the frequencies: the rows are built as the responses are evaluated, with the
/// output vector as the only allocation.
pub fn frequency_response_tf(
    tfs: &TransferFunctions,
    freqs_hz: &[f64],
) -> Result<Vec<FrfRow>, Error> {
    let deg = 180.0 / std::f64::consts::PI;
    let mut rows = Vec::with_capacity(freqs_hz.len());
    tfs.for_each_response(freqs_hz, |f, [r, phi, beta, ay]| {
        let tau_r = delay_s(&tfs.yaw_rate, f, r.1)?;
        let tau_ay = delay_s(&tfs.lat_acc, f, ay.1)?;
        let ay_gain = ay.0.norm_sqr().sqrt();
        let roll_gain = phi.0.norm_sqr().sqrt();
        let roll_per_ay = if ay_gain > 0.0 {
            roll_gain / ay_gain
        } else {
            0.0
        };
        rows.push(FrfRow {
            freq_hz: f,
            yaw_rate_gain_per_s: r.0.norm_sqr().sqrt(),
            yaw_rate_phase_deg: r.1 * deg,
            yaw_rate_delay_s: tau_r,
            roll_gain_deg_per_g: roll_per_ay * deg * GRAVITY_M_PER_S2,
            roll_gain_deg_per_deg: roll_gain,
            roll_phase_deg: phi.1 * deg,
            sideslip_gain_deg_per_deg: beta.0.norm_sqr().sqrt(),
            sideslip_phase_deg: beta.1 * deg,
            // (m/s^2)/rad -> g per 100 deg: / g * (100 deg in rad).
            lat_acc_gain_g_per_100deg: ay_gain / GRAVITY_M_PER_S2 * 100.0 / deg,
            lat_acc_phase_deg: ay.1 * deg,
            lat_acc_delay_s: tau_ay,
            lat_acc_lag_behind_yaw_rate_s: tau_ay - tau_r,
        });
        Ok(())
    })?;
    Ok(rows)
}

/// `n` evenly spaced frequencies from `min_hz` to `max_hz` inclusive.
#[must_use]
pub fn linspace(min_hz: f64, max_hz: f64, n: usize) -> Vec<f64> {
    match n {
        0 => Vec::new(),
        1 => vec![min_hz],
        _ => (0..n)
            .map(|i| min_hz + (max_hz - min_hz) * (i as f64) / ((n - 1) as f64))
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linspace_ends() {
        let f = linspace(0.1, 3.0, 30);
        assert_eq!(f.len(), 30);
        assert!((f[0] - 0.1).abs() < 1e-15 && (f[29] - 3.0).abs() < 1e-15);
    }
}
