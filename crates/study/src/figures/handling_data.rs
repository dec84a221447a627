//! Data of the paper's figures, as plain rows (the study crate registers and plots them).
//!
//! - Figs 34-39: frequency response at the test speed, 0.1-3 Hz in 0.05 Hz steps; the
//!   "enlarged views" (Figs 37, 39) 0.4-0.6 Hz in 0.01 Hz steps.
//! - Figs 40-41: constant-radius cornering at 100 m radius (ISO 4138's preferred radius), 0 to
//!   1.2 g in 0.025 g steps (ending at the tyre limit with the non-linear tyres).
//! - Figs 20-21: the paper plots, qualitatively, how static toe and camber change an axle's
//!   sideslip angle in a turn once the load moves to the outer wheel. We compute it: the axle
//!   slip angle vs lateral acceleration with the Magic Formula tyres and load transfer, for
//!   toe-out / zero / toe-in (Fig 20) and negative / zero / positive camber (Fig 21) of both
//!   wheels of the axle.

use serde::{Deserialize, Serialize};

use kandc_handling3dof::Error;
use kandc_handling3dof::frf::{frequency_response, linspace};
use kandc_handling3dof::params::{GRAVITY_M_PER_S2, VehicleParams};
use kandc_handling3dof::steady::{SteadyRow, constant_radius};
use kandc_handling3dof::tyre::{Axle, NonlinearTyres, StaticAlignment, axle_slip_angle};

/// The frequencies of Figs 34, 35, 36 and 38: 0.1-3 Hz in 0.05 Hz steps, Hz.
#[must_use]
pub(crate) fn band_frequencies() -> Vec<f64> {
    linspace(0.1, 3.0, 59)
}

/// The frequencies of the enlarged views (Figs 37, 39): 0.4-0.6 Hz in 0.01 Hz steps, Hz.
#[must_use]
pub(crate) fn zoom_frequencies() -> Vec<f64> {
    linspace(0.4, 0.6, 21)
}

/// Fig 34's row: yaw-rate gain relative to steering-wheel angle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(crate) struct YawRateGainRow {
    /// Frequency, Hz.
    pub freq_hz: f64,
    /// Yaw-rate gain, 1/s.
    pub yaw_rate_gain_per_s: f64,
}

/// Fig 35's row: delay of lateral acceleration behind yaw rate ("delay time of yaw rate
/// relative to the lateral acceleration"); f5 is its magnitude at 0.5 Hz.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(crate) struct YawLatAccLagRow {
    /// Frequency, Hz.
    pub freq_hz: f64,
    /// `tau_ay - tau_r`, s.
    pub lat_acc_lag_behind_yaw_rate_s: f64,
}

/// Figs 36-37's row: roll-angle gain relative to lateral acceleration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(crate) struct RollGainRow {
    /// Frequency, Hz.
    pub freq_hz: f64,
    /// `|phi / a_y|`, deg/g.
    pub roll_gain_deg_per_g: f64,
}

/// Figs 38-39's row: delay of lateral acceleration behind steering-wheel angle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(crate) struct LatAccDelayRow {
    /// Frequency, Hz.
    pub freq_hz: f64,
    /// `tau_ay`, s.
    pub lat_acc_delay_s: f64,
}

/// Fig 34: yaw-rate gain vs frequency.
pub(crate) fn fig34(p: &VehicleParams) -> Result<Vec<YawRateGainRow>, Error> {
    Ok(frequency_response(p, &band_frequencies())?
        .iter()
        .map(|r| YawRateGainRow {
            freq_hz: r.freq_hz,
            yaw_rate_gain_per_s: r.yaw_rate_gain_per_s,
        })
        .collect())
}

/// Fig 35: lag of lateral acceleration behind yaw rate vs frequency.
pub(crate) fn fig35(p: &VehicleParams) -> Result<Vec<YawLatAccLagRow>, Error> {
    Ok(frequency_response(p, &band_frequencies())?
        .iter()
        .map(|r| YawLatAccLagRow {
            freq_hz: r.freq_hz,
            lat_acc_lag_behind_yaw_rate_s: r.lat_acc_lag_behind_yaw_rate_s,
        })
        .collect())
}

fn roll_rows(p: &VehicleParams, f: &[f64]) -> Result<Vec<RollGainRow>, Error> {
    Ok(frequency_response(p, f)?
        .iter()
        .map(|r| RollGainRow {
            freq_hz: r.freq_hz,
            roll_gain_deg_per_g: r.roll_gain_deg_per_g,
        })
        .collect())
}

fn delay_rows(p: &VehicleParams, f: &[f64]) -> Result<Vec<LatAccDelayRow>, Error> {
    Ok(frequency_response(p, f)?
        .iter()
        .map(|r| LatAccDelayRow {
            freq_hz: r.freq_hz,
            lat_acc_delay_s: r.lat_acc_delay_s,
        })
        .collect())
}

/// Fig 36: roll-angle gain relative to lateral acceleration vs frequency.
pub(crate) fn fig36(p: &VehicleParams) -> Result<Vec<RollGainRow>, Error> {
    roll_rows(p, &band_frequencies())
}

/// Fig 37: Fig 36 enlarged around 0.5 Hz.
pub(crate) fn fig37(p: &VehicleParams) -> Result<Vec<RollGainRow>, Error> {
    roll_rows(p, &zoom_frequencies())
}

/// Fig 38: delay of lateral acceleration behind steering-wheel angle vs frequency.
pub(crate) fn fig38(p: &VehicleParams) -> Result<Vec<LatAccDelayRow>, Error> {
    delay_rows(p, &band_frequencies())
}

/// Fig 39: Fig 38 enlarged around 0.5 Hz.
pub(crate) fn fig39(p: &VehicleParams) -> Result<Vec<LatAccDelayRow>, Error> {
    delay_rows(p, &zoom_frequencies())
}

/// The lateral accelerations of Figs 20, 21, 40, 41: 0-1.2 g in 0.025 g steps, g (the
/// non-linear curves end at the tyre limit, below the friction coefficient 1.05).
#[must_use]
pub(crate) fn lat_acc_grid_g() -> Vec<f64> {
    linspace(0.0, 1.2, 49)
}

/// Radius of the constant-radius test of Figs 40-41, m.
pub(crate) const STEADY_RADIUS_M: f64 = 100.0;

/// Figs 40 (steering-wheel angle) and 41 (roll angle) vs lateral acceleration, constant
/// radius 100 m; linear (`None`) or with the non-linear tyres (ends at the limit).
pub(crate) fn fig40_41(
    p: &VehicleParams,
    tyres: Option<&NonlinearTyres>,
) -> Result<Vec<SteadyRow>, Error> {
    constant_radius(p, tyres, STEADY_RADIUS_M, &lat_acc_grid_g())
}

/// Fig 20's row: axle sideslip angle with toe-out, zero toe and toe-in.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(crate) struct ToeEffectRow {
    /// Lateral acceleration, g.
    pub lat_acc_g: f64,
    /// Front axle slip angle with toe-out, deg.
    pub front_slip_toe_out_deg: f64,
    /// Front axle slip angle with zero toe, deg.
    pub front_slip_zero_toe_deg: f64,
    /// Front axle slip angle with toe-in, deg.
    pub front_slip_toe_in_deg: f64,
    /// Rear axle slip angle with toe-out, deg.
    pub rear_slip_toe_out_deg: f64,
    /// Rear axle slip angle with zero toe, deg.
    pub rear_slip_zero_toe_deg: f64,
    /// Rear axle slip angle with toe-in, deg.
    pub rear_slip_toe_in_deg: f64,
}

/// Fig 21's row: axle sideslip angle with negative, zero and positive camber.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(crate) struct CamberEffectRow {
    /// Lateral acceleration, g.
    pub lat_acc_g: f64,
    /// Front axle slip angle with negative camber, deg.
    pub front_slip_camber_neg_deg: f64,
    /// Front axle slip angle with zero camber, deg.
    pub front_slip_camber_zero_deg: f64,
    /// Front axle slip angle with positive camber, deg.
    pub front_slip_camber_pos_deg: f64,
    /// Rear axle slip angle with negative camber, deg.
    pub rear_slip_camber_neg_deg: f64,
    /// Rear axle slip angle with zero camber, deg.
    pub rear_slip_camber_zero_deg: f64,
    /// Rear axle slip angle with positive camber, deg.
    pub rear_slip_camber_pos_deg: f64,
}

/// Six axle slip angles (front -, 0, +; rear -, 0, +) in degrees at `ay`, or `None` past the limit.
fn six_slips(
    p: &VehicleParams,
    nt: &NonlinearTyres,
    ay: f64,
    minus: StaticAlignment,
    plus: StaticAlignment,
) -> Result<Option<[f64; 6]>, Error> {
    let mut out = [0.0; 6];
    let cases = [minus, StaticAlignment::default(), plus];
    for (i, axle) in [Axle::Front, Axle::Rear].into_iter().enumerate() {
        for (j, al) in cases.iter().enumerate() {
            match axle_slip_angle(p, nt, axle, ay, *al) {
                Ok(a) => out[3 * i + j] = a.to_degrees(),
                Err(Error::BeyondTyreLimit { .. } | Error::WheelLift { .. }) => return Ok(None),
                Err(e) => return Err(e),
            }
        }
    }
    Ok(Some(out))
}

/// Fig 20: axle sideslip angle vs lateral acceleration for static toe `-toe_rad`, 0,
/// `+toe_rad` (toe-in positive) on both wheels of the axle, the other axle unchanged.
pub(crate) fn fig20(
    p: &VehicleParams,
    nt: &NonlinearTyres,
    toe_rad: f64,
) -> Result<Vec<ToeEffectRow>, Error> {
    let mut rows = Vec::new();
    for g in lat_acc_grid_g() {
        let minus = StaticAlignment {
            toe_in_rad: -toe_rad,
            camber_rad: 0.0,
        };
        let plus = StaticAlignment {
            toe_in_rad: toe_rad,
            camber_rad: 0.0,
        };
        let Some(s) = six_slips(p, nt, g * GRAVITY_M_PER_S2, minus, plus)? else {
            break;
        };
        rows.push(ToeEffectRow {
            lat_acc_g: g,
            front_slip_toe_out_deg: s[0],
            front_slip_zero_toe_deg: s[1],
            front_slip_toe_in_deg: s[2],
            rear_slip_toe_out_deg: s[3],
            rear_slip_zero_toe_deg: s[4],
            rear_slip_toe_in_deg: s[5],
        });
    }
    Ok(rows)
}

/// Fig 21: axle sideslip angle vs lateral acceleration for static ISO camber `-camber_rad`,
/// 0, `+camber_rad` on both wheels of the axle.
pub(crate) fn fig21(
    p: &VehicleParams,
    nt: &NonlinearTyres,
    camber_rad: f64,
) -> Result<Vec<CamberEffectRow>, Error> {
    let mut rows = Vec::new();
    for g in lat_acc_grid_g() {
        let minus = StaticAlignment {
            toe_in_rad: 0.0,
            camber_rad: -camber_rad,
        };
        let plus = StaticAlignment {
            toe_in_rad: 0.0,
            camber_rad,
        };
        let Some(s) = six_slips(p, nt, g * GRAVITY_M_PER_S2, minus, plus)? else {
            break;
        };
        rows.push(CamberEffectRow {
            lat_acc_g: g,
            front_slip_camber_neg_deg: s[0],
            front_slip_camber_zero_deg: s[1],
            front_slip_camber_pos_deg: s[2],
            rear_slip_camber_neg_deg: s[3],
            rear_slip_camber_zero_deg: s[4],
            rear_slip_camber_pos_deg: s[5],
        });
    }
    Ok(rows)
}
