//! ISO 4138:2012 steady-state circular driving, constant-radius method with the speed
//! increased slowly (quasi-steady state) until the car cannot hold the circle.
//!
//! The vehicle starts at `initial_speed_m_per_s` tangent to the circle (course frame: the
//! circle through the start, centre `R` to the left for a left turn); the preview driver
//! ([`crate::driver::preview`]) holds the path, the speed controller holds the initial speed
//! for `settle_s`, then raises it at `accel_m_per_s2` (0.1 m/s^2 by default: the
//! longitudinal inertia force is 1 % of the weight, the speed changes by 1 % in 2-3 s at
//! 80 km/h, so each instant is close to a steady state). The driver releases the throttle
//! when the cross-track error exceeds `limit_path_error_m` or the steering reaches the lock:
//! that is the limit. The run ends [`AFTER_LIMIT_S`] after the limit, or at the speed giving
//! `max_lat_acc_g` on the circle if the car holds the path that far.

use serde::{Deserialize, Serialize};

use super::error::{ManoeuvreError, positive};
use super::step::{duration, speed};
use super::{Run, VehicleInfo};
use crate::driver::{
    ManoeuvreDriver, Path, PathFollower, PreviewGains, Release, SpeedController, SpeedGains,
    SpeedPlan,
};
use kandc_handling3dof::params::GRAVITY_M_PER_S2;

/// How long the run goes on after the limit, s: the metrics read the record up to the limit
/// only; the history shows what the car does there (running wide, or spinning) without
/// simulating the rest of the ramp.
pub const AFTER_LIMIT_S: f64 = 2.0;

/// Time recorded past the end of the speed ramp, s, for a car that holds the circle to its
/// end (its response to the last increase).
pub const AFTER_RAMP_S: f64 = 2.0;

/// The constant-radius test (module doc).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ConstantRadius {
    /// Path radius `R`, m (ISO 4138's preferred 100 m).
    pub radius_m: f64,
    /// `true` for a left (anticlockwise) circle.
    pub left: bool,
    /// Speed at the start, m/s.
    pub initial_speed_m_per_s: f64,
    /// Rate of the speed increase, m/s^2.
    pub accel_m_per_s2: f64,
    /// Time at the initial speed before the increase, s (lets the start transient die out;
    /// the metrics skip it).
    pub settle_s: f64,
    /// The speed ramp ends at the speed giving this lateral acceleration on the circle, g
    /// (the run ends there, [`AFTER_RAMP_S`] later, unless the car reaches its limit first).
    pub max_lat_acc_g: f64,
    /// Cross-track error at which the path counts as lost, m.
    pub limit_path_error_m: f64,
    /// The linear range the gradients are fitted over ends here, g (0.4 g).
    pub linear_limit_g: f64,
    /// Width of the lateral-acceleration bins of the curves, m/s^2.
    pub curve_bin_m_per_s2: f64,
    /// The driver's gains.
    pub driver: PreviewGains,
}

impl Default for ConstantRadius {
    /// 100 m to the left from 30 km/h, +0.1 m/s^2 after 10 s, to 1.2 g or 1 m of path error;
    /// gradients up to 0.4 g, curves in 0.1 m/s^2 bins; preview 1 s (at least 5 m), integral
    /// gain 0.005 rad/(m s).
    fn default() -> Self {
        Self {
            radius_m: 100.0,
            left: true,
            initial_speed_m_per_s: 30.0 / 3.6,
            accel_m_per_s2: 0.1,
            settle_s: 10.0,
            max_lat_acc_g: 1.2,
            limit_path_error_m: 1.0,
            linear_limit_g: 0.4,
            curve_bin_m_per_s2: 0.1,
            driver: PreviewGains {
                preview_time_s: 1.0,
                min_preview_m: 5.0,
                integral_rad_per_m_s: 0.005,
            },
        }
    }
}

impl ConstantRadius {
    /// The speed at which the run ends, m/s: `sqrt(max_lat_acc_g g R)`.
    #[must_use]
    pub fn final_speed_m_per_s(&self) -> f64 {
        (self.max_lat_acc_g * GRAVITY_M_PER_S2 * self.radius_m).sqrt()
    }

    /// The run's longest duration, s: the settling time, the ramp, and [`AFTER_RAMP_S`] more
    /// (the run ends earlier, [`AFTER_LIMIT_S`] after the limit, when the car reaches it).
    #[must_use]
    pub fn duration_s(&self) -> f64 {
        self.settle_s
            + (self.final_speed_m_per_s() - self.initial_speed_m_per_s) / self.accel_m_per_s2
            + AFTER_RAMP_S
    }

    /// The path.
    #[must_use]
    pub fn path(&self) -> Path {
        Path::Circle {
            radius_m: self.radius_m,
            left: self.left,
        }
    }

    /// Check the settings.
    pub fn validate(&self) -> Result<(), ManoeuvreError> {
        positive("radius_m", self.radius_m)?;
        speed("initial_speed_m_per_s", self.initial_speed_m_per_s)?;
        positive("accel_m_per_s2", self.accel_m_per_s2)?;
        positive("settle_s", self.settle_s)?;
        positive("max_lat_acc_g", self.max_lat_acc_g)?;
        positive("limit_path_error_m", self.limit_path_error_m)?;
        positive("linear_limit_g", self.linear_limit_g)?;
        positive("curve_bin_m_per_s2", self.curve_bin_m_per_s2)?;
        positive("driver.preview_time_s", self.driver.preview_time_s)?;
        positive("driver.min_preview_m", self.driver.min_preview_m)?;
        positive(
            "driver.integral_rad_per_m_s",
            self.driver.integral_rad_per_m_s,
        )?;
        let v_end = speed("max_lat_acc_g", self.final_speed_m_per_s())?;
        if v_end <= self.initial_speed_m_per_s {
            return Err(ManoeuvreError::InvalidSetting {
                name: "max_lat_acc_g",
                value: self.max_lat_acc_g,
                allowed: "must give a final speed above initial_speed_m_per_s on the circle",
            });
        }
        duration("accel_m_per_s2", self.duration_s())?;
        Ok(())
    }

    pub(crate) fn run(&self, v: &VehicleInfo) -> Run {
        let speed = SpeedController::new(
            SpeedPlan::Ramp {
                initial_m_per_s: self.initial_speed_m_per_s,
                accel_m_per_s2: self.accel_m_per_s2,
                start_s: self.settle_s,
                max_speed_m_per_s: self.final_speed_m_per_s(),
            },
            SpeedGains::default(),
            *v,
        );
        Run {
            initial_speed_m_per_s: self.initial_speed_m_per_s,
            duration_s: self.duration_s(),
            driver: ManoeuvreDriver::PathFollower(
                PathFollower::new(
                    self.path(),
                    self.driver,
                    *v,
                    speed,
                    Release::PathLost {
                        max_error_m: self.limit_path_error_m,
                    },
                    0.0,
                )
                .ending_after_limit(self.limit_path_error_m, AFTER_LIMIT_S),
            ),
        }
    }
}
