//! A deterministic closed-loop steering driver: single-point preview with pure-pursuit
//! geometry, curvature to steer by the kinematic bicycle, and integral action on the
//! cross-track error.
//!
//! # The law
//!
//! Positions are in the *course frame*: the pose of the vehicle's centre of mass at the first
//! control sample is the origin, its heading the x axis (so a run need not start at the
//! earth-fixed origin). At each sample:
//!
//! 1. preview distance `l_p = max(u T_p, l_min)` (`u` the forward speed, `T_p` the preview
//!    time);
//! 2. the goal point `G` on the path `l_p` ahead ([`Path::goal`]);
//! 3. `G` in vehicle axes, `(g_x, g_y)`, and the curvature of the circular arc from the
//!    vehicle, tangent to its heading, through `G`: `kappa = 2 g_y / (g_x^2 + g_y^2)` (pure
//!    pursuit: Coulter, "Implementation of the pure pursuit path tracking algorithm",
//!    CMU-RI-TR-92-01, 1992, section 2; the single-point preview driver of `MacAdam`,
//!    "Application of an optimal preview control for simulation of closed-loop automobile
//!    driving", IEEE Trans. SMC 11(6), 1981, with its preview window shrunk to one point);
//! 4. road-wheel angle `delta = atan((L + K u^2) kappa) + k_i integral(e) dt`, the first
//!    term the steady-state steer of a linear single-track car of wheelbase `L` and
//!    understeer gradient `K` for the curvature `kappa` (the driver's internal model of the
//!    car, [`VehicleInfo::understeer_rad_per_m_s2`]; e.g. Gillespie, *Fundamentals of
//!    Vehicle Dynamics*, eq 6-12), the second removing the steady path error a car that
//!    differs from that model leaves (`e` the cross-track error, positive when the path
//!    lies to the vehicle's left, [`Path::cross_track_m`]);
//! 5. steering-wheel angle `i_s delta`, clamped to the lock.
//!
//! 6. optionally ([`PathFollower::with_arms`]) the driver's arms: the angle of step 5
//!    through a first-order lag of time constant `tau` (the neuromuscular lag of the arms
//!    and the steering wheel's inertia; `MacAdam` 1981 and the driver models after it use
//!    0.1-0.2 s), discretised exactly over the control period (`y += (1 - e^{-dt/tau})
//!    (x - y)`), and a rate limit (a human's largest steering-wheel rate, about 1000 deg/s
//!    in emergency manoeuvres).
//!
//! On a circle of radius `R` with the vehicle on it and tangent, step 3 gives exactly
//! `kappa = 1/R` whatever `l_p` (the chord geometry), so the law has no bias on the
//! constant-radius test; the integral removes what the internal model misses (the
//! non-linear part of the understeer).

use serde::{Deserialize, Serialize};

use crate::controls::{Controls, Driver, Observation};
use crate::driver::speed::SpeedController;
use crate::manoeuvre::VehicleInfo;

/// Bound of the integral term, rad of road-wheel angle (anti-windup).
const INTEGRAL_LIMIT_RAD: f64 = 0.2;

/// A path in the course frame (module doc).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "path", rename_all = "kebab-case")]
pub enum Path {
    /// A circle through the origin, tangent to the x axis there: centre `(0, R)` for a left
    /// turn, `(0, -R)` for a right turn.
    Circle {
        /// Radius `R`, m.
        radius_m: f64,
        /// `true` for a left (anticlockwise) turn.
        left: bool,
    },
    /// A centre line `y(x)`, linear between the points (x ascending), constant beyond the
    /// first and the last.
    CentreLine {
        /// `(x, y)` points, m.
        points: Vec<(f64, f64)>,
    },
}

impl Path {
    /// The centre line's `y` at `x`, m.
    fn centre_y(points: &[(f64, f64)], x: f64) -> f64 {
        let (Some(first), Some(last)) = (points.first(), points.last()) else {
            return 0.0;
        };
        if x <= first.0 {
            return first.1;
        }
        if x >= last.0 {
            return last.1;
        }
        let i = points.partition_point(|p| p.0 <= x).max(1);
        let (a, b) = (points[i - 1], points[i]);
        a.1 + (b.1 - a.1) * (x - a.0) / (b.0 - a.0)
    }

    /// The goal point `lookahead_m` ahead of the vehicle at `(x, y)` (course frame, m): on
    /// the circle, the point an arc `lookahead_m` beyond the vehicle's radial projection; on
    /// a centre line, the point at `x + lookahead_m`.
    #[must_use]
    pub fn goal(&self, x_m: f64, y_m: f64, lookahead_m: f64) -> (f64, f64) {
        match self {
            Self::Circle { radius_m, left } => {
                let (cy, turn) = if *left {
                    (*radius_m, 1.0)
                } else {
                    (-*radius_m, -1.0)
                };
                let theta = (y_m - cy).atan2(x_m) + turn * lookahead_m / radius_m;
                (radius_m * theta.cos(), cy + radius_m * theta.sin())
            }
            Self::CentreLine { points } => {
                let x = x_m + lookahead_m;
                (x, Self::centre_y(points, x))
            }
        }
    }

    /// Cross-track error at `(x, y)` (course frame), m: the path's lateral distance from
    /// the vehicle, positive when the path lies to the vehicle's left (for the circle
    /// measured radially, for the centre line along y).
    #[must_use]
    pub fn cross_track_m(&self, x_m: f64, y_m: f64) -> f64 {
        match self {
            Self::Circle { radius_m, left } => {
                let cy = if *left { *radius_m } else { -*radius_m };
                let d = x_m.hypot(y_m - cy);
                if *left { d - radius_m } else { radius_m - d }
            }
            Self::CentreLine { points } => Self::centre_y(points, x_m) - y_m,
        }
    }
}

/// Gains of the preview driver (module doc).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PreviewGains {
    /// Preview time `T_p`, s.
    pub preview_time_s: f64,
    /// Shortest preview distance `l_min`, m.
    pub min_preview_m: f64,
    /// Integral gain `k_i` on the cross-track error, rad of road-wheel angle per m s.
    pub integral_rad_per_m_s: f64,
}

/// A pose in the course frame: position (m) and heading (rad).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Pose {
    /// x, m.
    pub x_m: f64,
    /// y, m.
    pub y_m: f64,
    /// Heading from the x axis, rad.
    pub yaw_rad: f64,
}

impl Pose {
    /// The pose of `o` in the frame whose origin and x axis are `origin`'s.
    #[must_use]
    pub fn relative(origin: &Observation, o: &Observation) -> Self {
        let (s, c) = origin.yaw_rad.sin_cos();
        let (dx, dy) = (o.x_m - origin.x_m, o.y_m - origin.y_m);
        Self {
            x_m: c * dx + s * dy,
            y_m: -s * dx + c * dy,
            yaw_rad: o.yaw_rad - origin.yaw_rad,
        }
    }
}

/// When the path follower releases the throttle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "release", rename_all = "kebab-case")]
pub enum Release {
    /// Never.
    Never,
    /// When the front of the body passes this course-frame x (ISO 3888-2: at the entry
    /// gate), m.
    FrontPasses {
        /// x, m.
        x_m: f64,
    },
    /// When the cross-track error exceeds this magnitude or the steering reaches the lock
    /// (ISO 4138 run to the limit: the car cannot hold the path any more), m.
    PathLost {
        /// Largest cross-track error, m.
        max_error_m: f64,
    },
}

/// Whether a path follower has lost its path: the cross-track error `cross_track_m` (m)
/// beyond `max_error_m` in magnitude, or the steering-wheel angle `steering_wheel_rad` (rad)
/// at or beyond the lock `lock_rad` (ISO 4138's run to the limit: the car cannot hold the
/// path any more). The constant-radius metrics end their record here, the driver that ends
/// the run after the limit ([`PathFollower::ending_after_limit`]) asks the same of the angle
/// observed, and the throttle's release of the angle the driver asks.
#[must_use]
pub fn path_lost(
    cross_track_m: f64,
    steering_wheel_rad: f64,
    max_error_m: f64,
    lock_rad: f64,
) -> bool {
    cross_track_m.abs() > max_error_m || steering_wheel_rad.abs() >= lock_rad
}

/// When a path follower ends its run: `linger_s` after the first sample (past the run's
/// first) at which the path is lost ([`path_lost`] with the error bound `max_error_m`).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Ending {
    max_error_m: f64,
    linger_s: f64,
    /// Time of the first sample at which the path was lost, s.
    lost_at_s: Option<f64>,
}

/// The driver's arms between the steering law and the steering wheel (module doc, step 6).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Neuromuscular {
    /// First-order lag time constant `tau`, s (0: none).
    pub lag_s: f64,
    /// Largest steering-wheel rate, rad/s.
    pub max_rate_rad_per_s: f64,
}

impl Default for Neuromuscular {
    /// `tau = 0.1 s`, 1000 deg/s.
    fn default() -> Self {
        Self {
            lag_s: 0.1,
            max_rate_rad_per_s: 1000_f64.to_radians(),
        }
    }
}

impl Neuromuscular {
    /// The steering-wheel angle after one control period `dt_s` from `last_rad` towards
    /// `wanted_rad` (module doc, step 6), rad.
    #[must_use]
    pub fn step(&self, last_rad: f64, wanted_rad: f64, dt_s: f64) -> f64 {
        let w = if self.lag_s > 0.0 {
            1.0 - (-dt_s / self.lag_s).exp()
        } else {
            1.0
        };
        let lagged = last_rad + w * (wanted_rad - last_rad);
        let d = self.max_rate_rad_per_s * dt_s;
        lagged.clamp(last_rad - d, last_rad + d)
    }
}

/// The closed-loop driver: a preview path follower with a speed controller.
#[derive(Debug, Clone, PartialEq)]
pub struct PathFollower {
    path: Path,
    gains: PreviewGains,
    vehicle: VehicleInfo,
    speed: SpeedController,
    release: Release,
    /// Course-frame x of the vehicle's centre of mass at the first sample, m.
    start_x_m: f64,
    origin: Option<Observation>,
    integral_rad: f64,
    last_time_s: Option<f64>,
    arms: Option<Neuromuscular>,
    /// The steering-wheel angle last commanded, rad.
    last_sw_rad: f64,
    ending: Option<Ending>,
}

impl PathFollower {
    /// A driver following `path` (course frame, with the vehicle's start at `(start_x_m, 0)`
    /// heading along x).
    #[must_use]
    pub fn new(
        path: Path,
        gains: PreviewGains,
        vehicle: VehicleInfo,
        speed: SpeedController,
        release: Release,
        start_x_m: f64,
    ) -> Self {
        Self {
            path,
            gains,
            vehicle,
            speed,
            release,
            start_x_m,
            origin: None,
            integral_rad: 0.0,
            last_time_s: None,
            arms: None,
            last_sw_rad: 0.0,
            ending: None,
        }
    }

    /// The same driver ending its run `linger_s` (s) after the first sample, past the first,
    /// at which the path is lost ([`path_lost`] with `max_error_m`, m, and the observed
    /// steering-wheel angle against the lock): the records of the constant-radius run end
    /// there, and what follows the limit (the car running wide or spinning) is not needed.
    #[must_use]
    pub fn ending_after_limit(mut self, max_error_m: f64, linger_s: f64) -> Self {
        self.ending = Some(Ending {
            max_error_m,
            linger_s,
            lost_at_s: None,
        });
        self
    }

    /// The same driver steering through `arms` (module doc, step 6).
    #[must_use]
    pub fn with_arms(mut self, arms: Neuromuscular) -> Self {
        self.arms = Some(arms);
        self
    }

    /// Whether the throttle has been released.
    #[must_use]
    pub fn is_coasting(&self) -> bool {
        self.speed.is_coasting()
    }
}

impl Driver for PathFollower {
    fn controls(&mut self, o: &Observation) -> Controls {
        let origin = *self.origin.get_or_insert(*o);
        let mut pose = Pose::relative(&origin, o);
        pose.x_m += self.start_x_m;
        let dt = self.last_time_s.map_or(0.0, |t0| (o.time_s - t0).max(0.0));
        self.last_time_s = Some(o.time_s);
        let lookahead = (o.speed_m_per_s * self.gains.preview_time_s).max(self.gains.min_preview_m);
        let (gx, gy) = self.path.goal(pose.x_m, pose.y_m, lookahead);
        let (s, c) = pose.yaw_rad.sin_cos();
        let (dx, dy) = (gx - pose.x_m, gy - pose.y_m);
        let (ax, ay) = (c * dx + s * dy, -s * dx + c * dy);
        let l2 = (ax * ax + ay * ay).max(f64::MIN_POSITIVE);
        let kappa = 2.0 * ay / l2;
        let e = self.path.cross_track_m(pose.x_m, pose.y_m);
        if let Some(end) = self.ending.as_mut()
            && end.lost_at_s.is_none()
            && o.time_s > origin.time_s
            && path_lost(
                e,
                o.steering_wheel_rad,
                end.max_error_m,
                self.vehicle.max_steering_wheel_rad,
            )
        {
            end.lost_at_s = Some(o.time_s);
        }
        self.integral_rad = (self.integral_rad + self.gains.integral_rad_per_m_s * e * dt)
            .clamp(-INTEGRAL_LIMIT_RAD, INTEGRAL_LIMIT_RAD);
        let u = o.speed_m_per_s;
        let steer_length = self.vehicle.wheelbase_m + self.vehicle.understeer_rad_per_m_s2 * u * u;
        let delta = (steer_length * kappa).atan() + self.integral_rad;
        let lock = self.vehicle.max_steering_wheel_rad;
        let wanted = self.vehicle.steering_ratio * delta;
        let mut sw = wanted.clamp(-lock, lock);
        if let Some(arms) = self.arms {
            // The first sample starts from the angle the law asks (straight running: 0).
            if dt > 0.0 {
                sw = arms.step(self.last_sw_rad, sw, dt);
            }
        }
        self.last_sw_rad = sw;
        match self.release {
            Release::Never => {}
            Release::FrontPasses { x_m } => {
                if pose.x_m + self.vehicle.cg_to_front_m * c >= x_m {
                    self.speed.release();
                }
            }
            Release::PathLost { max_error_m } => {
                // On the angle the law asks (the throttle goes as soon as it would pass the
                // lock), where the limit and the run's end take the angle observed.
                if path_lost(e, wanted, max_error_m, lock) {
                    self.speed.release();
                }
            }
        }
        let f = self.speed.force_n(o.time_s, o.speed_m_per_s);
        self.speed.controls(f, sw)
    }

    fn finished(&self) -> bool {
        match (self.ending, self.last_time_s) {
            (
                Some(Ending {
                    linger_s,
                    lost_at_s: Some(t0),
                    ..
                }),
                Some(t),
            ) => lingered(t0, t, linger_s),
            _ => false,
        }
    }
}

/// Whether `linger_s` (s) have passed from `t0_s` to `t_s`, to within 1 ns: sample times are
/// sums of the control period, so their difference can fall an ulp short of a whole number
/// of periods (205 × 0.01 − 5 × 0.01 < 2), and without the margin the run would end one
/// period late.
fn lingered(t0_s: f64, t_s: f64, linger_s: f64) -> bool {
    t_s - t0_s + 1e-9 >= linger_s
}

#[cfg(test)]
mod tests {
    use super::lingered;

    #[test]
    fn two_seconds_of_ten_millisecond_samples_have_passed_despite_rounding() {
        let (t0, t) = (5.0 * 0.01, 205.0 * 0.01);
        assert!(t - t0 < 2.0, "the rounding this guards against");
        assert!(lingered(t0, t, 2.0));
        assert!(!lingered(t0, 204.0 * 0.01, 2.0));
    }
}
