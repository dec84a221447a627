//! ISO 3888-2 lane-change metrics: cone strikes of the body outline, the peaks of the
//! response and the steering effort.
//!
//! The body is the rectangle `body_length_m x body_width_m` around the centre of mass
//! (`cg_to_front_m` ahead of it to the front), turned by the yaw angle. A cone is struck
//! when its base circle and the rectangle overlap at any recorded sample (the distance from
//! the cone's centre to the rectangle is below its base radius); each cone counts once.
//! The run passes when no cone is struck and the centre of mass reaches the end of the
//! track. Peaks are the largest magnitudes over the run; the steering-wheel rate is the
//! central difference of the recorded angle, and the steering effort its root mean square
//! over the time on the track.

use serde::{Deserialize, Serialize};

use super::signal::check;
use crate::controls::Sample;
use crate::driver::preview::Pose;
use crate::manoeuvre::lane_change::{Body, Cone};
use crate::manoeuvre::{LaneChange, ManoeuvreError, VehicleInfo};

/// The lane-change metrics (module doc).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LaneChangeMetrics {
    /// No cone struck and the track's end reached.
    pub passed: bool,
    /// Number of distinct cones struck.
    pub cone_strikes: usize,
    /// Largest yaw-rate magnitude, deg/s.
    pub peak_yaw_rate_deg_per_s: f64,
    /// Largest lateral-acceleration magnitude, m/s^2.
    pub peak_lat_acc_m_per_s2: f64,
    /// Largest steering-wheel angle magnitude, deg.
    pub peak_steering_wheel_deg: f64,
    /// Largest steering-wheel rate magnitude, deg/s.
    pub peak_steering_wheel_rate_deg_per_s: f64,
    /// Steering effort: the root mean square of the steering-wheel rate while the centre of
    /// mass is on the track (entry gate to the end of lane 5), deg/s.
    pub rms_steering_wheel_rate_deg_per_s: f64,
    /// Speed when the front of the body passes the track's end, m/s (`None`: not reached).
    pub exit_speed_m_per_s: Option<f64>,
    /// The centre of mass's path in the course frame, `(x, y)` per sample, m.
    pub path_m: Vec<(f64, f64)>,
    /// The cones (course frame).
    pub cones: Vec<Cone>,
    /// Which cones were struck (indices into `cones`).
    pub struck: Vec<usize>,
}

/// The lane-change metrics of a recorded run of `m` with vehicle `v`.
pub fn lane_change_metrics(
    m: &LaneChange,
    v: &VehicleInfo,
    samples: &[Sample],
) -> Result<LaneChangeMetrics, ManoeuvreError> {
    check("lane-change", samples, 3)?;
    let track = m.track(v)?;
    let body = Body::of(v);
    let origin = samples[0].observation;
    let mut hit = vec![false; track.cones.len()];
    let mut path = Vec::with_capacity(samples.len());
    let mut exit_speed = None;
    let (mut pr, mut pa, mut psw, mut prate) = (0.0_f64, 0.0_f64, 0.0_f64, 0.0_f64);
    let (mut rate2, mut on_track) = (0.0_f64, 0.0_f64);
    for (k, s) in samples.iter().enumerate() {
        let o = &s.observation;
        let mut p = Pose::relative(&origin, o);
        p.x_m -= m.run_up_m;
        path.push((p.x_m, p.y_m));
        for (i, cone) in track.cones.iter().enumerate() {
            // Cheap rejection: the body lies within its half-diagonal of the centre of mass.
            if (cone.x_m - p.x_m).abs() > v.body_length_m + cone.radius_m {
                continue;
            }
            let d = body.distance_m(p.x_m, p.y_m, p.yaw_rad, cone.x_m, cone.y_m);
            if d < cone.radius_m || (cone.radius_m == 0.0 && d == 0.0) {
                hit[i] = true;
            }
        }
        if exit_speed.is_none() && p.x_m + v.cg_to_front_m * p.yaw_rad.cos() >= track.end_m() {
            exit_speed = Some(o.speed_m_per_s);
        }
        pr = pr.max(o.yaw_rate_rad_per_s.abs());
        pa = pa.max(o.lat_acc_m_per_s2.abs());
        psw = psw.max(o.steering_wheel_rad.abs());
        if k > 0 && k + 1 < samples.len() {
            let a = &samples[k - 1].observation;
            let b = &samples[k + 1].observation;
            let rate = (b.steering_wheel_rad - a.steering_wheel_rad) / (b.time_s - a.time_s);
            prate = prate.max(rate.abs());
            if p.x_m >= 0.0 && p.x_m <= track.end_m() {
                let dt = 0.5 * (b.time_s - a.time_s);
                rate2 += rate * rate * dt;
                on_track += dt;
            }
        }
    }
    let struck: Vec<usize> = (0..hit.len()).filter(|&i| hit[i]).collect();
    let reached = path.iter().any(|&(x, _)| x >= track.end_m());
    Ok(LaneChangeMetrics {
        passed: struck.is_empty() && reached,
        cone_strikes: struck.len(),
        peak_yaw_rate_deg_per_s: pr.to_degrees(),
        peak_lat_acc_m_per_s2: pa,
        peak_steering_wheel_deg: psw.to_degrees(),
        peak_steering_wheel_rate_deg_per_s: prate.to_degrees(),
        rms_steering_wheel_rate_deg_per_s: if on_track > 0.0 {
            (rate2 / on_track).sqrt().to_degrees()
        } else {
            0.0
        },
        exit_speed_m_per_s: exit_speed,
        path_m: path,
        cones: track.cones,
        struck,
    })
}
