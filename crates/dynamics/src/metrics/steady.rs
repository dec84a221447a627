//! ISO 4138:2012 constant-radius metrics from a quasi-steady run to the limit.
//!
//! - The valid part of the record: after the manoeuvre's settling time and before the limit,
//!   the first instant the cross-track error from the circle exceeds `limit_path_error_m`
//!   or the steering-wheel angle reaches the lock (the driver's own release rule).
//! - Curves: over the valid part, the samples binned by lateral acceleration (bins of
//!   `curve_bin_m_per_s2`), each bin's mean steering-wheel angle, road-wheel angle, roll,
//!   sideslip and speed.
//! - Gradients (ISO 4138 clause 3 and annex, SAE J266): least-squares slopes over the valid
//!   samples with lateral acceleration between 0 and `linear_limit_g`, against lateral
//!   acceleration in g: `understeer_gradient_deg_per_g` of `delta - L/R` (road-wheel angle
//!   `delta` = steering-wheel angle over the overall steering ratio; `L/R` is constant on
//!   the constant-radius test, so this is `d delta / d a_y`), `steering_wheel_gradient`,
//!   `roll_gradient` (roll positive right side down: positive for a car rolling out of a
//!   left turn).
//! - `max_lat_acc_m_per_s2`: the largest lateral acceleration of the valid part, averaged
//!   over `SMOOTHING_S` (the run's quasi-steady value, not a transient spike).

use kandc_handling3dof::params::GRAVITY_M_PER_S2;
use serde::{Deserialize, Serialize};

use super::signal::{channel, check, line_fit, times};
use crate::controls::Sample;
use crate::driver::preview::Pose;
use crate::manoeuvre::{ConstantRadius, ManoeuvreError, VehicleInfo};

/// Averaging window of the maximum lateral acceleration, s.
pub const SMOOTHING_S: f64 = 1.0;

/// One point of the steady-state curves (mean of a lateral-acceleration bin).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SteadyPoint {
    /// Lateral acceleration, m/s^2.
    pub lat_acc_m_per_s2: f64,
    /// Steering-wheel angle, deg.
    pub steering_wheel_deg: f64,
    /// Road-wheel angle (steering-wheel angle over the steering ratio), deg.
    pub road_wheel_deg: f64,
    /// Roll angle, deg.
    pub roll_deg: f64,
    /// Sideslip at the centre of mass, deg.
    pub sideslip_deg: f64,
    /// Speed, m/s.
    pub speed_m_per_s: f64,
}

/// The constant-radius metrics (module doc).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ConstantRadiusMetrics {
    /// Road-wheel understeer gradient, deg/g.
    pub understeer_gradient_deg_per_g: f64,
    /// Steering-wheel angle gradient, deg/g.
    pub steering_wheel_gradient_deg_per_g: f64,
    /// Roll gradient, deg/g.
    pub roll_gradient_deg_per_g: f64,
    /// Maximum quasi-steady lateral acceleration, m/s^2.
    pub max_lat_acc_m_per_s2: f64,
    /// When the limit was reached (`None`: the run ended on the path), s.
    pub limit_time_s: Option<f64>,
    /// The curves against lateral acceleration.
    pub curves: Vec<SteadyPoint>,
}

/// The constant-radius metrics of a recorded run of `m` with vehicle `v`.
pub fn constant_radius_metrics(
    m: &ConstantRadius,
    v: &VehicleInfo,
    samples: &[Sample],
) -> Result<ConstantRadiusMetrics, ManoeuvreError> {
    check("constant-radius", samples, 8)?;
    let origin = samples[0].observation;
    let path = m.path();
    let t = times(samples);
    let t_start = t[0] + m.settle_s;
    let mut limit = None;
    for s in samples {
        let p = Pose::relative(&origin, &s.observation);
        let e = path.cross_track_m(p.x_m, p.y_m);
        if s.observation.time_s > t[0]
            && crate::driver::preview::path_lost(
                e,
                s.observation.steering_wheel_rad,
                m.limit_path_error_m,
                v.max_steering_wheel_rad,
            )
        {
            limit = Some(s.observation.time_s);
            break;
        }
    }
    let t_end = limit.unwrap_or(f64::INFINITY);
    let valid: Vec<&Sample> = samples
        .iter()
        .filter(|s| s.observation.time_s >= t_start && s.observation.time_s < t_end)
        .collect();
    if valid.len() < 8 {
        return Err(ManoeuvreError::BadRecord {
            manoeuvre: "constant-radius",
            problem: "has too few samples between the settling time and the limit",
            time_s: t_end.min(t[t.len() - 1]),
        });
    }
    // The sign of the turn: lateral acceleration and angles measured positive into it.
    let sign = if m.left { 1.0 } else { -1.0 };
    let ay = |s: &Sample| sign * s.observation.lat_acc_m_per_s2;
    let sw_deg = |s: &Sample| sign * s.observation.steering_wheel_rad.to_degrees();
    let roll_deg = |s: &Sample| sign * s.observation.roll_rad.to_degrees();
    let lin = m.linear_limit_g * GRAVITY_M_PER_S2;
    let fit = |f: &dyn Fn(&Sample) -> f64| -> Result<f64, ManoeuvreError> {
        line_fit(
            valid
                .iter()
                .filter(|s| ay(s) > 0.0 && ay(s) <= lin)
                .map(|s| (ay(s) / GRAVITY_M_PER_S2, f(s))),
        )
        .map(|(_, slope)| slope)
        .ok_or(ManoeuvreError::NotReached {
            manoeuvre: "constant-radius",
            what: "a spread of lateral accelerations inside the linear range, m/s^2",
            reached: valid.iter().map(|s| ay(s)).fold(0.0, f64::max),
        })
    };
    let sw_gradient = fit(&sw_deg)?;
    let roll_gradient = fit(&roll_deg)?;
    // Smoothed maximum.
    let tv = channel(&valid.iter().map(|s| **s).collect::<Vec<_>>(), |s| {
        s.observation.time_s
    });
    let av: Vec<f64> = valid.iter().map(|s| ay(s)).collect();
    let mut max_ay = f64::NEG_INFINITY;
    let mut lo = 0;
    let mut sum = 0.0;
    for hi in 0..av.len() {
        sum += av[hi];
        while tv[hi] - tv[lo] > SMOOTHING_S {
            sum -= av[lo];
            lo += 1;
        }
        if tv[hi] - tv[0] >= SMOOTHING_S {
            max_ay = max_ay.max(sum / (hi - lo + 1) as f64);
        }
    }
    if !max_ay.is_finite() {
        max_ay = av.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    }
    Ok(ConstantRadiusMetrics {
        understeer_gradient_deg_per_g: sw_gradient / v.steering_ratio,
        steering_wheel_gradient_deg_per_g: sw_gradient,
        roll_gradient_deg_per_g: roll_gradient,
        max_lat_acc_m_per_s2: max_ay,
        limit_time_s: limit,
        curves: curves(&valid, m.curve_bin_m_per_s2, v.steering_ratio, sign),
    })
}

/// Bin means of the curves (module doc).
fn curves(valid: &[&Sample], bin: f64, ratio: f64, sign: f64) -> Vec<SteadyPoint> {
    let mut acc: Vec<(usize, [f64; 5])> = Vec::new();
    let mut keys: Vec<i64> = Vec::new();
    for s in valid {
        let a = sign * s.observation.lat_acc_m_per_s2;
        // Bounded: |a| is a finite lateral acceleration, bin >= a validated positive value.
        #[allow(clippy::cast_possible_truncation)]
        let key = (a / bin).floor() as i64;
        let i = match keys.binary_search(&key) {
            Ok(i) => i,
            Err(i) => {
                keys.insert(i, key);
                acc.insert(i, (0, [0.0; 5]));
                i
            }
        };
        let v = [
            a,
            sign * s.observation.steering_wheel_rad.to_degrees(),
            sign * s.observation.roll_rad.to_degrees(),
            sign * s.sideslip_rad.to_degrees(),
            s.observation.speed_m_per_s,
        ];
        acc[i].0 += 1;
        for (x, y) in acc[i].1.iter_mut().zip(v) {
            *x += y;
        }
    }
    acc.into_iter()
        .map(|(n, sums)| {
            let n = n as f64;
            SteadyPoint {
                lat_acc_m_per_s2: sums[0] / n,
                steering_wheel_deg: sums[1] / n,
                road_wheel_deg: sums[1] / n / ratio,
                roll_deg: sums[2] / n,
                sideslip_deg: sums[3] / n,
                speed_m_per_s: sums[4] / n,
            }
        })
        .collect()
}
