//! The ESC tests of UN R140 (annex 3) and FMVSS 126 (49 CFR 571.126, S7): the slowly
//! increasing steer that finds the reference angle `A`, and the sine with dwell at amplitudes
//! that are multiples of `A`.
//!
//! - Slowly increasing steer (S7.6): coasting from 80 km/h, the steering-wheel angle ramps at
//!   13.5 deg/s to 270 deg. `A` is the angle that gives 0.3 g, from a straight line fitted by
//!   least squares to lateral acceleration against steering-wheel angle over the samples
//!   between 0.1 g and 0.375 g of the rising ramp, both channels zeroed by their pre-steer
//!   means (processing in [`crate::metrics::sis_metrics`]).
//! - Sine with dwell (S7.9): coasting from 80 km/h, a 0.7 Hz sine whose second peak is held
//!   for 500 ms ([`crate::driver::SteeringProfile::SineDwell`]), in two series, first steer
//!   to the left and first steer to the right; amplitudes from 1.5 A in steps of 0.5 A up to
//!   the larger of 6.5 A and 270 deg, no amplitude above 300 deg (S7.9.4).
//! - Reference instants (S7.11): beginning of steer (BOS) when the steering-wheel angle first
//!   reaches 5 deg in the first steer's direction; completion of steer (COS) when it returns
//!   to zero after the dwell. The input here is prescribed, so both are read from the
//!   profile exactly.
//! - Criteria (S5.2): the yaw rate 1.0 s after COS at most 35 % of the first yaw-rate peak
//!   after the steering changes sign, 1.75 s after COS at most 20 %; for amplitudes of 5 A
//!   and more, the lateral displacement of the centre of mass 1.07 s after BOS at least
//!   1.83 m (vehicles up to 3500 kg gross mass; 1.52 m above).

use std::f64::consts::PI;

use serde::{Deserialize, Serialize};

use kandc_handling3dof::params::GRAVITY_M_PER_S2;

use super::error::{ManoeuvreError, non_negative, positive};
use super::step::speed;
use super::{Run, VehicleInfo};
use crate::driver::{
    ManoeuvreDriver, OpenLoop, SpeedController, SpeedGains, SpeedPlan, SteeringProfile,
};

/// The steering-wheel angle that defines beginning of steer, rad (5 deg).
pub const BOS_ANGLE_RAD: f64 = 5.0 * PI / 180.0;

/// The second yaw-rate ratio's instant, s after COS (FMVSS 126 S5.2.2: at most 20 % there).
pub const SECOND_RATIO_AFTER_COS_S: f64 = 1.75;

/// The lateral displacement's instant, s after BOS (FMVSS 126 S5.2.3).
pub const DISPLACEMENT_AFTER_BOS_S: f64 = 1.07;

/// The slowly increasing steer test (module doc).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SlowlyIncreasingSteer {
    /// Speed at the start (coasting from there), m/s.
    pub speed_m_per_s: f64,
    /// Steering rate, rad/s.
    pub rate_rad_per_s: f64,
    /// Final angle, rad (positive: to the left).
    pub max_angle_rad: f64,
    /// Start of the ramp, s.
    pub start_s: f64,
    /// The lateral acceleration defining `A`, g.
    pub reference_g: f64,
    /// The fit's range of lateral acceleration, g.
    pub fit_range_g: [f64; 2],
}

impl Default for SlowlyIncreasingSteer {
    /// 80 km/h, 13.5 deg/s to 270 deg from 0.5 s; `A` at 0.3 g, fitted over 0.1-0.375 g.
    fn default() -> Self {
        Self {
            speed_m_per_s: 80.0 / 3.6,
            rate_rad_per_s: 13.5_f64.to_radians(),
            max_angle_rad: 270.0_f64.to_radians(),
            start_s: 0.5,
            reference_g: 0.3,
            fit_range_g: [0.1, 0.375],
        }
    }
}

impl SlowlyIncreasingSteer {
    /// Check the settings.
    pub fn validate(&self) -> Result<(), ManoeuvreError> {
        speed("speed_m_per_s", self.speed_m_per_s)?;
        let rate = positive("rate_rad_per_s", self.rate_rad_per_s)?;
        let a = positive("max_angle_rad", self.max_angle_rad.abs())?;
        non_negative("start_s", self.start_s)?;
        positive("reference_g", self.reference_g)?;
        let lo = non_negative("fit_range_g", self.fit_range_g[0])?;
        let hi = positive("fit_range_g", self.fit_range_g[1])?;
        if hi <= lo {
            return Err(ManoeuvreError::InvalidSetting {
                name: "fit_range_g",
                value: hi,
                allowed: "the upper end must exceed the lower",
            });
        }
        super::step::duration("rate_rad_per_s", self.start_s + a / rate)?;
        Ok(())
    }

    /// The steering input.
    #[must_use]
    pub fn profile(&self) -> SteeringProfile {
        SteeringProfile::Ramp {
            start_s: self.start_s,
            ramp_time_s: self.max_angle_rad.abs() / self.rate_rad_per_s,
            amplitude_rad: self.max_angle_rad,
        }
    }

    pub(crate) fn run(&self, v: &VehicleInfo) -> Run {
        let profile = self.profile();
        Run {
            initial_speed_m_per_s: self.speed_m_per_s,
            duration_s: profile.end_s(),
            driver: coasting(v, profile),
        }
    }

    /// A duration that usually holds everything the metrics read, s: the ramp up to
    /// [`SIS_ANGLE_FACTOR`] times the steering-wheel angle at which the linear car of `v`
    /// reaches the fit range's upper end, and [`SIS_TIME_MARGIN_S`] more, at most the whole
    /// run. The linear car's angle is the steady-state single-track relation
    /// `delta_sw = i_s (L / u^2 + K) a_y` (Gillespie, *Fundamentals of Vehicle Dynamics*,
    /// 1992, eq. 6-15, with `K` the understeer gradient in road-wheel angle per lateral
    /// acceleration, rad/(m/s²), positive understeering: the drivers' model, [`VehicleInfo`])
    /// at the start speed; above an oversteering car's critical speed (`L/u² + K ≤ 0`) its
    /// magnitude is small, the record falls short and the run is simulated whole. Whether a
    /// record of that length does hold it is read from the record
    /// ([`crate::metrics::sine_dwell::sis_record_suffices`]).
    #[must_use]
    pub fn metrics_duration_s(&self, v: &VehicleInfo) -> f64 {
        let a_hi = self.fit_range_g[1] * GRAVITY_M_PER_S2;
        let u = self.speed_m_per_s;
        let angle = v.steering_ratio * (v.wheelbase_m / (u * u) + v.understeer_rad_per_m_s2) * a_hi;
        let end = self.profile().end_s();
        (self.start_s + SIS_ANGLE_FACTOR * angle.abs() / self.rate_rad_per_s + SIS_TIME_MARGIN_S)
            .min(end)
    }
}

/// How many times the linear car's steering-wheel angle at the upper end of the slowly
/// increasing steer's fit range [`SlowlyIncreasingSteer::metrics_duration_s`] allows for: a
/// real car needs more than the linear one as its tyres saturate (the reference saloon 1.14
/// times at 0.375 g).
pub const SIS_ANGLE_FACTOR: f64 = 1.5;
/// Time beyond that angle, s.
pub const SIS_TIME_MARGIN_S: f64 = 0.5;
/// Time recorded past the last instant the sine-with-dwell metrics interpolate, s (five
/// control periods of 10 ms: the interpolation needs a sample beyond the instant).
pub const DWELL_TIME_MARGIN_S: f64 = 0.05;

fn coasting(v: &VehicleInfo, steering: SteeringProfile) -> ManoeuvreDriver {
    ManoeuvreDriver::OpenLoop(OpenLoop {
        steering,
        speed: SpeedController::new(SpeedPlan::Coast, SpeedGains::default(), *v),
    })
}

/// The sine with dwell series (module doc).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SineWithDwell {
    /// Speed at the start (coasting from there), m/s.
    pub speed_m_per_s: f64,
    /// The reference angle `A` from the slowly increasing steer, rad (positive).
    pub reference_amplitude_rad: f64,
    /// Sine frequency, Hz.
    pub freq_hz: f64,
    /// Dwell at the second peak, s.
    pub dwell_s: f64,
    /// Start of the steering, s.
    pub start_s: f64,
    /// Time recorded after COS, s (at least 1.75).
    pub after_cos_s: f64,
    /// Smallest lateral displacement at 1.07 s after BOS for amplitudes of 5 A and more, m.
    pub min_lateral_displacement_m: f64,
    /// Largest yaw-rate ratio 1.0 s after COS.
    pub max_ratio_1s: f64,
    /// Largest yaw-rate ratio 1.75 s after COS.
    pub max_ratio_1p75s: f64,
}

impl Default for SineWithDwell {
    /// 80 km/h, A = 20 deg (to be replaced by the slowly increasing steer's), 0.7 Hz, 0.5 s
    /// dwell from 0.5 s, 2 s after COS, limits 1.83 m, 35 %, 20 %.
    fn default() -> Self {
        Self {
            speed_m_per_s: 80.0 / 3.6,
            reference_amplitude_rad: 20.0_f64.to_radians(),
            freq_hz: 0.7,
            dwell_s: 0.5,
            start_s: 0.5,
            after_cos_s: 2.0,
            min_lateral_displacement_m: 1.83,
            max_ratio_1s: 0.35,
            max_ratio_1p75s: 0.20,
        }
    }
}

/// One run of the series: the amplitude as a multiple of `A` and the first steer's side.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DwellRun {
    /// Amplitude over `A`.
    pub multiple_of_a: f64,
    /// Amplitude, rad (positive).
    pub amplitude_rad: f64,
    /// `true` when the first steer is to the left.
    pub left_first: bool,
}

impl SineWithDwell {
    /// Check the settings.
    pub fn validate(&self) -> Result<(), ManoeuvreError> {
        speed("speed_m_per_s", self.speed_m_per_s)?;
        let a = positive("reference_amplitude_rad", self.reference_amplitude_rad)?;
        if a.to_degrees() * 1.5 > 300.0 {
            return Err(ManoeuvreError::InvalidSetting {
                name: "reference_amplitude_rad",
                value: a,
                allowed: "1.5 A must not exceed 300 deg",
            });
        }
        positive("freq_hz", self.freq_hz)?;
        non_negative("dwell_s", self.dwell_s)?;
        non_negative("start_s", self.start_s)?;
        let after = positive("after_cos_s", self.after_cos_s)?;
        if after < SECOND_RATIO_AFTER_COS_S {
            return Err(ManoeuvreError::InvalidSetting {
                name: "after_cos_s",
                value: after,
                allowed: "must be at least 1.75 s (the second yaw-rate ratio's instant)",
            });
        }
        non_negative(
            "min_lateral_displacement_m",
            self.min_lateral_displacement_m,
        )?;
        positive("max_ratio_1s", self.max_ratio_1s)?;
        positive("max_ratio_1p75s", self.max_ratio_1p75s)?;
        Ok(())
    }

    /// The series: for the left-first and then the right-first series, amplitudes 1.5 A,
    /// 2 A, ... up to the larger of 6.5 A and 270 deg, none above 300 deg (module doc).
    #[must_use]
    pub fn series(&self) -> Vec<DwellRun> {
        let a_deg = self.reference_amplitude_rad.to_degrees();
        let last_deg = if 6.5 * a_deg <= 300.0 {
            (6.5 * a_deg).max(270.0)
        } else {
            300.0
        };
        let mut amplitudes = Vec::new();
        let mut k = 3_u32; // multiples k / 2
        loop {
            let m = f64::from(k) / 2.0;
            if m * a_deg >= last_deg {
                amplitudes.push((last_deg / a_deg, last_deg));
                break;
            }
            amplitudes.push((m, m * a_deg));
            k += 1;
        }
        [true, false]
            .into_iter()
            .flat_map(|left_first| {
                amplitudes.iter().map(move |&(m, deg)| DwellRun {
                    multiple_of_a: m,
                    amplitude_rad: deg.to_radians(),
                    left_first,
                })
            })
            .collect()
    }

    /// The steering input of one run.
    #[must_use]
    pub fn profile(&self, run: &DwellRun) -> SteeringProfile {
        SteeringProfile::SineDwell {
            start_s: self.start_s,
            freq_hz: self.freq_hz,
            amplitude_rad: if run.left_first {
                run.amplitude_rad
            } else {
                -run.amplitude_rad
            },
            dwell_s: self.dwell_s,
        }
    }

    /// Beginning of steer of a run (module doc), s.
    #[must_use]
    pub fn bos_s(&self, run: &DwellRun) -> f64 {
        let x = (BOS_ANGLE_RAD / run.amplitude_rad).min(1.0);
        self.start_s + x.asin() / (2.0 * PI * self.freq_hz)
    }

    /// Completion of steer (module doc), s.
    #[must_use]
    pub fn cos_s(&self) -> f64 {
        self.start_s + 1.0 / self.freq_hz + self.dwell_s
    }

    pub(crate) fn runs(&self, v: &VehicleInfo) -> Vec<Run> {
        self.series()
            .iter()
            .map(|r| Run {
                initial_speed_m_per_s: self.speed_m_per_s,
                duration_s: self.cos_s() + self.after_cos_s,
                driver: coasting(v, self.profile(r)),
            })
            .collect()
    }

    /// The duration that holds everything the metrics of `run` read, s: past 1.75 s after
    /// COS and 1.07 s after BOS by [`DWELL_TIME_MARGIN_S`], at most the run's
    /// `cos_s + after_cos_s`. Whether a record of that length does hold it (the yaw-rate
    /// peak inside) is read from the record
    /// ([`crate::metrics::sine_dwell::dwell_record_suffices`]).
    #[must_use]
    pub fn metrics_duration_s(&self, run: &DwellRun) -> f64 {
        let last = (self.cos_s() + SECOND_RATIO_AFTER_COS_S)
            .max(self.bos_s(run) + DISPLACEMENT_AFTER_BOS_S);
        (last + DWELL_TIME_MARGIN_S).min(self.cos_s() + self.after_cos_s)
    }
}
