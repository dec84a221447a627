//! The standard manoeuvres as plain data, each building its runs (initial speed, duration,
//! driver) and reading its metrics from the recorded histories.
//!
//! A caller (a test, the CLI, the study) does, for a [`Manoeuvre`] `m` and the vehicle's
//! [`VehicleInfo`] `v`:
//!
//! 1. `m.validate()?`;
//! 2. `let runs = m.runs(&v)?;`
//! 3. for each run, simulate the vehicle from straight running at `run.initial_speed_m_per_s`
//!    for `run.duration_s` with `run.driver` as the [`crate::controls::Driver`], recording
//!    the [`crate::controls::Sample`]s (the model's `simulate`);
//! 4. `let metrics = m.metrics(&v, &histories)?;` (one history per run, in order).
//!
//! Amplitudes are steering-wheel angles in rad ([`Manoeuvre::amplitude_rad`],
//! [`Manoeuvre::with_amplitude_rad`]); a caller asking for a lateral acceleration instead
//! finds the angle first and sets it. The sine with dwell takes the reference angle `A`
//! from a [`SlowlyIncreasingSteer`] run ([`crate::metrics::SisMetrics::reference_amplitude_deg`]).
//!
//! ```
//! use kandc_dynamics::manoeuvre::StepSteer;
//! use kandc_dynamics::{Driver, Manoeuvre, Metrics, Observation, Sample, VehicleInfo};
//!
//! // A stand-in for the vehicle model: the yaw rate follows 0.3 times the steering-wheel
//! // angle through a 0.1 s first-order lag, the lateral acceleration is speed times yaw rate.
//! fn simulate(speed: f64, duration: f64, driver: &mut dyn Driver) -> Vec<Sample> {
//!     let (dt, mut r, mut out) = (1e-3, 0.0, Vec::new());
//!     for k in 0..=(duration / dt).round() as usize {
//!         let mut o = Observation {
//!             time_s: k as f64 * dt,
//!             speed_m_per_s: speed,
//!             yaw_rate_rad_per_s: r,
//!             lat_acc_m_per_s2: speed * r,
//!             ..Observation::default()
//!         };
//!         let c = driver.controls(&o);
//!         o.steering_wheel_rad = c.steering_wheel_rad;
//!         out.push(Sample { observation: o, ..Sample::default() });
//!         r += dt * (0.3 * c.steering_wheel_rad - r) / 0.1;
//!     }
//!     out
//! }
//!
//! let vehicle = VehicleInfo {
//!     wheelbase_m: 2.7,
//!     steering_ratio: 16.0,
//!     mass_kg: 1500.0,
//!     wheel_radius_m: 0.3,
//!     drive_share: [0.5, 0.5, 0.0, 0.0],
//!     body_width_m: 1.8,
//!     body_length_m: 4.7,
//!     cg_to_front_m: 2.1,
//!     max_steering_wheel_rad: 9.4,
//!     understeer_rad_per_m_s2: 0.003,
//! };
//! let m = Manoeuvre::Step(StepSteer::default());
//! let histories: Vec<Vec<Sample>> = m
//!     .runs(&vehicle)?
//!     .into_iter()
//!     .map(|mut run| simulate(run.initial_speed_m_per_s, run.duration_s, &mut run.driver))
//!     .collect();
//! let Metrics::Step(step) = m.metrics(&vehicle, &histories)? else {
//!     unreachable!("a step manoeuvre gives step metrics")
//! };
//! assert!((step.yaw_rate_gain_per_s - 0.3).abs() < 1e-6);
//! // A first-order lag never overshoots.
//! assert!(step.yaw_rate.peak_response_time_s.is_none());
//! # Ok::<(), kandc_dynamics::ManoeuvreError>(())
//! ```

pub mod constant_radius;
pub mod error;
pub mod lane_change;
pub mod sine_dwell;
pub mod step;
pub mod vehicle;

pub use constant_radius::ConstantRadius;
pub use error::ManoeuvreError;
pub use lane_change::{LaneChange, Track};
pub use sine_dwell::{SineWithDwell, SlowlyIncreasingSteer};
pub use step::{SineSteer, StepSteer, SweptSine};
pub use vehicle::VehicleInfo;

use serde::{Deserialize, Serialize};

use crate::controls::Sample;
use crate::driver::ManoeuvreDriver;
use crate::metrics::{self, Metrics};

/// One run of a manoeuvre: what the simulation needs.
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    /// Forward speed at the start, straight running, m/s.
    pub initial_speed_m_per_s: f64,
    /// Duration, s: the longest, as a driver may end the run earlier
    /// ([`crate::controls::Driver::finished`]).
    pub duration_s: f64,
    /// The driver.
    pub driver: ManoeuvreDriver,
}

/// A standard manoeuvre, tagged by `manoeuvre` in its serde form (e.g.
/// `{"manoeuvre": "step", "speed_m_per_s": 27.8, ...}`; absent fields take their defaults).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "manoeuvre", rename_all = "kebab-case")]
#[non_exhaustive]
pub enum Manoeuvre {
    /// ISO 7401 step steer.
    Step(StepSteer),
    /// ISO 7401 continuous sinusoidal steer at one frequency.
    Sine(SineSteer),
    /// Swept-sine steer: frequency response and f1...f6.
    Sweep(SweptSine),
    /// ISO 4138 constant radius, speed slowly increased to the limit.
    ConstantRadius(ConstantRadius),
    /// ISO 3888-2 lane change.
    LaneChange(LaneChange),
    /// UN R140 / FMVSS 126 slowly increasing steer (finds `A`).
    SlowlyIncreasingSteer(SlowlyIncreasingSteer),
    /// UN R140 / FMVSS 126 sine with dwell series.
    SineDwell(SineWithDwell),
}

impl Manoeuvre {
    /// The manoeuvre's name, as in its serde tag.
    #[must_use]
    pub fn name(&self) -> &'static str {
        match self {
            Self::Step(_) => "step",
            Self::Sine(_) => "sine",
            Self::Sweep(_) => "sweep",
            Self::ConstantRadius(_) => "constant-radius",
            Self::LaneChange(_) => "lane-change",
            Self::SlowlyIncreasingSteer(_) => "slowly-increasing-steer",
            Self::SineDwell(_) => "sine-dwell",
        }
    }

    /// Check the settings.
    pub fn validate(&self) -> Result<(), ManoeuvreError> {
        match self {
            Self::Step(m) => m.validate(),
            Self::Sine(m) => m.validate(),
            Self::Sweep(m) => m.validate(),
            Self::ConstantRadius(m) => m.validate(),
            Self::LaneChange(m) => m.validate(),
            Self::SlowlyIncreasingSteer(m) => m.validate(),
            Self::SineDwell(m) => m.validate(),
        }
    }

    /// The steering-wheel amplitude, rad: of the step, sine and sweep, the slowly increasing
    /// steer's final angle, the sine with dwell's reference `A`; `None` for the closed-loop
    /// manoeuvres.
    #[must_use]
    pub fn amplitude_rad(&self) -> Option<f64> {
        match self {
            Self::Step(m) => Some(m.amplitude_rad),
            Self::Sine(m) => Some(m.amplitude_rad),
            Self::Sweep(m) => Some(m.amplitude_rad),
            Self::SlowlyIncreasingSteer(m) => Some(m.max_angle_rad),
            Self::SineDwell(m) => Some(m.reference_amplitude_rad),
            Self::ConstantRadius(_) | Self::LaneChange(_) => None,
        }
    }

    /// The same manoeuvre with the amplitude of [`Self::amplitude_rad`] set (unchanged for
    /// the closed-loop manoeuvres).
    #[must_use]
    pub fn with_amplitude_rad(mut self, amplitude_rad: f64) -> Self {
        match &mut self {
            Self::Step(m) => m.amplitude_rad = amplitude_rad,
            Self::Sine(m) => m.amplitude_rad = amplitude_rad,
            Self::Sweep(m) => m.amplitude_rad = amplitude_rad,
            Self::SlowlyIncreasingSteer(m) => m.max_angle_rad = amplitude_rad,
            Self::SineDwell(m) => m.reference_amplitude_rad = amplitude_rad,
            Self::ConstantRadius(_) | Self::LaneChange(_) => {}
        }
        self
    }

    /// The runs to simulate, in order.
    pub fn runs(&self, vehicle: &VehicleInfo) -> Result<Vec<Run>, ManoeuvreError> {
        self.validate()?;
        vehicle.validate()?;
        Ok(match self {
            Self::Step(m) => vec![m.run(vehicle)],
            Self::Sine(m) => vec![m.run(vehicle)],
            Self::Sweep(m) => vec![m.run(vehicle)],
            Self::ConstantRadius(m) => vec![m.run(vehicle)],
            Self::LaneChange(m) => vec![m.run(vehicle)?],
            Self::SlowlyIncreasingSteer(m) => vec![m.run(vehicle)],
            Self::SineDwell(m) => m.runs(vehicle),
        })
    }

    /// The runs of [`Self::runs`], each cut to a duration that usually holds everything the
    /// metrics read: the slowly increasing steer's
    /// ([`SlowlyIncreasingSteer::metrics_duration_s`]) and the sine with dwell's
    /// ([`SineWithDwell::metrics_duration_s`]); the other manoeuvres' runs whole. A run's
    /// record is the start of the whole run's record (the simulation is causal and its
    /// driver's inputs depend on time, not on the run's length), and
    /// [`Self::record_suffices`] tells whether it gives the whole run's metrics; a caller
    /// simulates the whole run of those that do not.
    pub fn metrics_runs(&self, vehicle: &VehicleInfo) -> Result<Vec<Run>, ManoeuvreError> {
        let mut runs = self.runs(vehicle)?;
        match self {
            Self::SlowlyIncreasingSteer(m) => {
                runs[0].duration_s = m.metrics_duration_s(vehicle);
            }
            Self::SineDwell(m) => {
                for (run, d) in runs.iter_mut().zip(m.series()) {
                    run.duration_s = m.metrics_duration_s(&d);
                }
            }
            _ => {}
        }
        Ok(runs)
    }

    /// Whether `history`, the record of run `index` of [`Self::metrics_runs`], gives the
    /// metrics the record of the whole run of [`Self::runs`] gives
    /// ([`crate::metrics::sine_dwell::sis_record_suffices`],
    /// [`crate::metrics::sine_dwell::dwell_record_suffices`]); always for the manoeuvres
    /// whose runs are not cut. `false` for an index without a run.
    #[must_use]
    pub fn record_suffices(&self, index: usize, history: &[Sample]) -> bool {
        match self {
            Self::SlowlyIncreasingSteer(m) => {
                index == 0 && metrics::sine_dwell::sis_record_suffices(m, history)
            }
            Self::SineDwell(m) => m
                .series()
                .get(index)
                .is_some_and(|run| metrics::sine_dwell::dwell_record_suffices(m, run, history)),
            _ => index == 0,
        }
    }

    /// The metrics from the recorded histories, one per run of [`Self::runs`], in order.
    pub fn metrics(
        &self,
        vehicle: &VehicleInfo,
        histories: &[Vec<Sample>],
    ) -> Result<Metrics, ManoeuvreError> {
        self.validate()?;
        vehicle.validate()?;
        let expected = match self {
            Self::SineDwell(m) => m.series().len(),
            _ => 1,
        };
        if histories.len() != expected {
            return Err(ManoeuvreError::RunCount {
                manoeuvre: self.name(),
                expected,
                got: histories.len(),
            });
        }
        let h = &histories[0];
        Ok(match self {
            Self::Step(m) => Metrics::Step(metrics::step_metrics(m, h)?),
            Self::Sine(m) => Metrics::Sine(metrics::sine_metrics(m, h)?),
            Self::Sweep(m) => Metrics::Sweep(metrics::sweep_metrics(m, h)?),
            Self::ConstantRadius(m) => {
                Metrics::ConstantRadius(metrics::constant_radius_metrics(m, vehicle, h)?)
            }
            Self::LaneChange(m) => {
                Metrics::LaneChange(metrics::lane_change_metrics(m, vehicle, h)?)
            }
            Self::SlowlyIncreasingSteer(m) => {
                Metrics::SlowlyIncreasingSteer(metrics::sis_metrics(m, h)?)
            }
            Self::SineDwell(m) => Metrics::SineDwell(metrics::sine_dwell_metrics(m, histories)?),
        })
    }
}
