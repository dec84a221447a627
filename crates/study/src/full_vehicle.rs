//! The full-vehicle results: the standard manoeuvres of `kandc-dynamics` run on a resolved
//! vehicle (and on the same vehicle with its bushings scaled), with the one conversion of a
//! recorded sample to the units of the history tables ([`HistoryRow`]).
//!
//! A manoeuvre is run as its crate describes ([`kandc_dynamics::manoeuvre`]): its runs are
//! built from the vehicle's [`VehicleInfo`], each is simulated from straight running at its
//! initial speed, and the metrics are read from the histories. The sine with dwell takes its
//! reference angle `A` from a slowly increasing steer run first (UN R140 / FMVSS 126).
//!
//! # What the manoeuvres need that the vehicle file does not give
//!
//! [`vehicle_info`] builds the drivers' view of the car: wheelbase, steering ratio, mass,
//! the loaded tyre radius and the linear understeer gradient (from `kandc-handling3dof`'s
//! steady state of the same vehicle) come from the file; the body outline does not, and is
//! taken as [`BODY_OVERHANG_M`] beyond the wider track (ISO 3888-2 sizes its lanes by the
//! vehicle width), front and rear overhangs [`FRONT_OVERHANG_M`] and [`REAR_OVERHANG_M`], a
//! front-wheel drive (the reference saloon's) and a steering-wheel lock of
//! [`STEERING_LOCK_DEG`].

use kandc_dynamics::manoeuvre::{SineWithDwell, SlowlyIncreasingSteer};
use kandc_dynamics::{
    Hooks, Manoeuvre, Metrics, Run, Sample, SimulationOptions, SteadyOptions, VehicleInfo,
    VehicleModel, initial_state, simulate_with, steady_state,
};
use kandc_vehicle::{ResolvedVehicle, StiffnessId};
use rayon::prelude::*;
use serde::Serialize;

use crate::error::StudyError;

/// Lateral overhang of the body beyond the wheel centre line of the wider axle, each side, m
/// (half a tyre section plus the wing: a saloon is about 0.25 m wider than its track).
pub const BODY_OVERHANG_M: f64 = 0.125;
/// Body length ahead of the front axle, m.
pub const FRONT_OVERHANG_M: f64 = 0.9;
/// Body length behind the rear axle, m.
pub const REAR_OVERHANG_M: f64 = 1.0;
/// Steering-wheel angle step of the search for the largest steady lateral acceleration, deg.
pub const MAX_SEARCH_STEP_DEG: f64 = 30.0;
/// Steering-wheel lock, deg (one and a half turns each way).
pub const STEERING_LOCK_DEG: f64 = 540.0;

/// The drivers' view of the vehicle `r` (module doc): the understeer gradient
/// `understeer_rad_per_m_s2` (rad per m/s^2, road wheel) of the linear model of the same car.
#[must_use]
pub fn vehicle_info(r: &ResolvedVehicle, understeer_rad_per_m_s2: f64) -> VehicleInfo {
    let v = &r.vehicle;
    let track = v.front.track_m().max(v.rear.track_m());
    VehicleInfo {
        wheelbase_m: r.wheelbase_m,
        steering_ratio: v.steering.ratio,
        mass_kg: r.total_mass_kg,
        wheel_radius_m: v.tyres.loaded_radius_m,
        drive_share: [0.5, 0.5, 0.0, 0.0],
        body_width_m: track + 2.0 * BODY_OVERHANG_M,
        body_length_m: r.wheelbase_m + FRONT_OVERHANG_M + REAR_OVERHANG_M,
        cg_to_front_m: v.body.cg_to_front_axle_m + FRONT_OVERHANG_M,
        max_steering_wheel_rad: STEERING_LOCK_DEG.to_radians(),
        understeer_rad_per_m_s2,
    }
}

/// The vehicle `r` with every stiffness `ids[j]` multiplied by `scales[j]` (both sides of its
/// axle: the file's bushings are the left side's, the right mirrored).
pub fn scaled_vehicle(
    r: &ResolvedVehicle,
    ids: &[StiffnessId],
    scales: &[f64],
) -> Result<ResolvedVehicle, StudyError> {
    if ids.len() != scales.len() {
        return Err(StudyError::InvalidSetting {
            name: "scales",
            value: scales.len().to_string(),
            allowed: format!("one scale per stiffness ({})", ids.len()),
        });
    }
    let mut out = r.clone();
    for (id, &s) in ids.iter().zip(scales) {
        if !(s.is_finite() && s > 0.0) {
            return Err(StudyError::InvalidSetting {
                name: "scales",
                value: kandc_vehicle::Num(s).to_string(),
                allowed: format!("a positive finite scale for {}", id.name()),
            });
        }
        let b = out
            .bushings
            .iter_mut()
            .find(|b| b.axle.key() == id.axle && b.name == id.bushing)
            .ok_or_else(|| StudyError::InvalidSetting {
                name: "scales",
                value: id.name(),
                allowed: "a stiffness of the vehicle's bushings".to_owned(),
            })?;
        let k = b.stiffness.get(id.direction);
        b.stiffness.set(id.direction, k * s);
    }
    Ok(out)
}

/// A vehicle ready for the manoeuvres: its model, its drivers' view and the integration
/// settings.
#[derive(Debug, Clone)]
pub struct FullVehicle {
    /// The full-vehicle model.
    pub model: VehicleModel,
    /// What the manoeuvres see of it.
    pub info: VehicleInfo,
    /// Step, control period and tyre settings (`duration_s` is each run's own).
    pub simulation: SimulationOptions,
}

impl FullVehicle {
    /// The model of `r` (`kandc_vehicle::dynamics_input`) and its drivers' view, the
    /// understeer gradient from the linear model of the same vehicle.
    pub fn of(r: &ResolvedVehicle) -> Result<Self, StudyError> {
        let model = kandc_vehicle::dynamics_input::dynamics_model(r)?;
        let chain = kandc_vehicle::chain_of(r.clone())?;
        let params = chain.params(&chain.design_scales())?;
        let k = kandc_handling3dof::steady::understeer(&params)
            .map_err(|e| StudyError::handling("understeer gradient for the drivers", e))?
            .gradient_rad_per_m_s2;
        Ok(Self {
            model,
            info: vehicle_info(r, k),
            simulation: SimulationOptions::default(),
        })
    }

    /// The steering-wheel angle (rad) that holds the steady lateral acceleration
    /// `lat_acc_m_per_s2` at `speed_m_per_s` ([`kandc_dynamics::steady_state`]). A lateral
    /// acceleration the car cannot hold is refused with the most it reached.
    pub fn amplitude_for_lat_acc(
        &self,
        speed_m_per_s: f64,
        lat_acc_m_per_s2: f64,
    ) -> Result<f64, StudyError> {
        let options = SteadyOptions {
            simulation: self.simulation,
            ..SteadyOptions::default()
        };
        match steady_state(&self.model, speed_m_per_s, lat_acc_m_per_s2, &options) {
            Ok(s) => Ok(s.steering_wheel_rad),
            Err(
                kandc_dynamics::DynamicsError::SteadyStateNotReached { .. }
                | kandc_dynamics::DynamicsError::Diverged { .. },
            ) => {
                let (reached, angle) = self.max_steady_lat_acc(speed_m_per_s);
                Err(StudyError::LateralAccelerationNotReached {
                    asked_m_per_s2: lat_acc_m_per_s2,
                    reached_m_per_s2: reached,
                    steering_wheel_deg: angle.to_degrees(),
                })
            }
            Err(e) => Err(StudyError::dynamics("steady turn for the amplitude", e)),
        }
    }

    /// The largest steady lateral acceleration (m/s^2, magnitude) of ISO 7401 steps to the
    /// left at `speed_m_per_s` with steering-wheel angles of [`MAX_SEARCH_STEP_DEG`],
    /// twice that, ... up to the lock, and its angle (rad); a step whose run diverges (the
    /// car spins) or that does not settle counts as not holding its turn.
    /// The steps are simulated in parallel and compared in the order of their angles.
    #[must_use]
    pub fn max_steady_lat_acc(&self, speed_m_per_s: f64) -> (f64, f64) {
        let mut angles = Vec::new();
        let mut angle = MAX_SEARCH_STEP_DEG.to_radians();
        while angle <= self.info.max_steering_wheel_rad + 1e-9 {
            angles.push(angle);
            angle += MAX_SEARCH_STEP_DEG.to_radians();
        }
        let steady: Vec<Option<f64>> = angles
            .par_iter()
            .map(|&angle| {
                let m = Manoeuvre::Step(kandc_dynamics::manoeuvre::StepSteer {
                    speed_m_per_s,
                    amplitude_rad: angle,
                    ..kandc_dynamics::manoeuvre::StepSteer::default()
                });
                match self.run(&m, None) {
                    Ok(ManoeuvreResult {
                        metrics: Metrics::Step(s),
                        ..
                    }) => Some(s.lat_acc.steady_state),
                    _ => None,
                }
            })
            .collect();
        let mut best = (0.0, 0.0);
        for (&angle, a) in angles.iter().zip(steady) {
            if let Some(a) = a
                && a > best.0
            {
                best = (a, angle);
            }
        }
        best
    }

    /// Simulate every run of `m` and read its metrics. The runs are independent and are
    /// simulated in parallel (each alone and in the manoeuvre's order, so the histories are
    /// the same at any thread count; of several failed runs the first is reported).
    /// `progress` is told the fraction of the whole manoeuvre done (by simulated time):
    /// through a single run as it goes, after each group of as many runs as there are
    /// threads otherwise.
    pub fn run(
        &self,
        m: &Manoeuvre,
        mut progress: Option<&mut dyn FnMut(f64)>,
    ) -> Result<ManoeuvreResult, StudyError> {
        let mut runs = m
            .runs(&self.info)
            .map_err(|e| StudyError::manoeuvre(m.name(), e))?;
        let histories = if runs.len() == 1 {
            let run = runs.remove(0);
            vec![self.simulate_run(m, run, progress)?]
        } else {
            let total: f64 = runs.iter().map(|r| r.duration_s).sum();
            let group = match progress {
                Some(_) => rayon::current_num_threads().max(1),
                None => runs.len(),
            };
            let mut histories = Vec::with_capacity(runs.len());
            let mut done = 0.0;
            let mut runs = runs.into_iter().peekable();
            while runs.peek().is_some() {
                let batch: Vec<Run> = runs.by_ref().take(group).collect();
                done += batch.iter().map(|r| r.duration_s).sum::<f64>();
                let results: Vec<Result<Vec<Sample>, StudyError>> = batch
                    .into_par_iter()
                    .map(|run| self.simulate_run(m, run, None))
                    .collect();
                for h in results {
                    histories.push(h?);
                }
                if let Some(p) = progress.as_deref_mut() {
                    p(done / total);
                }
            }
            histories
        };
        let metrics = m
            .metrics(&self.info, &histories)
            .map_err(|e| StudyError::manoeuvre(m.name(), e))?;
        Ok(ManoeuvreResult {
            manoeuvre: *m,
            histories,
            metrics,
        })
    }

    /// The metrics of `m`, as [`Self::run`] reads them, without keeping the histories: each
    /// run is simulated only as far as its metrics read
    /// ([`Manoeuvre::metrics_runs`]), and again whole where that record does not give the
    /// whole run's metrics ([`Manoeuvre::record_suffices`]). The records that suffice are the
    /// starts of the whole runs' records, bit for bit (the same steps in the same order), so
    /// wherever [`Self::run`] succeeds the metrics are its metrics. The one difference: a run
    /// that diverges or fails after the last instant its metrics read (a spin after the
    /// sine with dwell's 1.75 s, the constant radius past 2 s after its limit) is not
    /// simulated that far, so here its metrics stand where [`Self::run`] reports the failure
    /// (the whole histories of `kandc dynamics` and the figures still show it). The runs are
    /// simulated in parallel, each alone, and read in the manoeuvre's order (of several
    /// failed runs the first is reported).
    pub fn metrics(&self, m: &Manoeuvre) -> Result<Metrics, StudyError> {
        let to_err = |e| StudyError::manoeuvre(m.name(), e);
        let short = m.metrics_runs(&self.info).map_err(to_err)?;
        let results: Vec<Result<Vec<Sample>, StudyError>> = short
            .into_par_iter()
            .enumerate()
            .map(|(i, run)| {
                let h = self.simulate_run(m, run, None)?;
                if m.record_suffices(i, &h) {
                    return Ok(h);
                }
                let whole = m.runs(&self.info).map_err(to_err)?.swap_remove(i);
                self.simulate_run(m, whole, None)
            })
            .collect();
        let histories = results.into_iter().collect::<Result<Vec<_>, _>>()?;
        m.metrics(&self.info, &histories).map_err(to_err)
    }

    /// One run of `m` from straight running at its initial speed, `progress` told the
    /// fraction of the run done.
    fn simulate_run(
        &self,
        m: &Manoeuvre,
        mut run: Run,
        progress: Option<&mut dyn FnMut(f64)>,
    ) -> Result<Vec<Sample>, StudyError> {
        let init = initial_state(&self.model, run.initial_speed_m_per_s)
            .map_err(|e| StudyError::dynamics(m.name(), e))?;
        let options = SimulationOptions {
            duration_s: run.duration_s,
            ..self.simulation
        };
        let hooks = Hooks {
            progress,
            ..Hooks::default()
        };
        simulate_with(&self.model, &init, &mut run.driver, &options, hooks)
            .map_err(|e| StudyError::dynamics(m.name(), e))
    }

    /// The sine with dwell `m` with its reference angle `A` from the slowly increasing steer
    /// `sis` run first on this car; both results, the slowly increasing steer's first.
    pub fn run_sine_dwell(
        &self,
        sis: &SlowlyIncreasingSteer,
        m: &SineWithDwell,
        mut progress: Option<&mut dyn FnMut(f64)>,
    ) -> Result<[ManoeuvreResult; 2], StudyError> {
        let mut first_half = |f: f64| {
            if let Some(p) = progress.as_deref_mut() {
                p(0.5 * f);
            }
        };
        let first = self.run(
            &Manoeuvre::SlowlyIncreasingSteer(*sis),
            Some(&mut first_half),
        )?;
        let dwell = with_reference(&first.metrics, m);
        let mut second_half = |f: f64| {
            if let Some(p) = progress.as_deref_mut() {
                p(0.5 + 0.5 * f);
            }
        };
        let second = self.run(&Manoeuvre::SineDwell(dwell), Some(&mut second_half))?;
        Ok([first, second])
    }

    /// The metrics of the slowly increasing steer `sis` and of the sine with dwell `m` with
    /// its reference angle `A` from it, as [`Self::run_sine_dwell`] gives them, without the
    /// histories ([`Self::metrics`]).
    pub fn sine_dwell_metrics(
        &self,
        sis: &SlowlyIncreasingSteer,
        m: &SineWithDwell,
    ) -> Result<[Metrics; 2], StudyError> {
        let first = self.metrics(&Manoeuvre::SlowlyIncreasingSteer(*sis))?;
        let dwell = with_reference(&first, m);
        let second = self.metrics(&Manoeuvre::SineDwell(dwell))?;
        Ok([first, second])
    }
}

/// The sine with dwell `m` with its reference angle `A` from the slowly increasing steer's
/// metrics `sis`.
fn with_reference(sis: &Metrics, m: &SineWithDwell) -> SineWithDwell {
    let Metrics::SlowlyIncreasingSteer(s) = sis else {
        unreachable!("a slowly increasing steer gives its own metrics")
    };
    SineWithDwell {
        reference_amplitude_rad: s.reference_amplitude_deg.to_radians(),
        ..*m
    }
}

/// One manoeuvre's runs and metrics.
#[derive(Debug, Clone)]
pub struct ManoeuvreResult {
    /// The manoeuvre as run (for the sine with dwell, with its `A`).
    pub manoeuvre: Manoeuvre,
    /// One history per run.
    pub histories: Vec<Vec<Sample>>,
    /// The metrics.
    pub metrics: Metrics,
}

/// Number of columns of a [`HistoryRow`].
pub const HISTORY_COLUMNS: usize = 8 + 4 * 6;

/// One recorded sample in the units of the history tables: degrees, mm, deg/s. The one
/// place a [`Sample`] is converted for output (the CLI's `history.csv`, the figures).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HistoryRow {
    /// The values in the order of [`history_header`].
    pub values: [f64; HISTORY_COLUMNS],
}

/// Per-wheel quantities of a history row, after the wheel's prefix (`fl_` ...).
pub const WHEEL_COLUMNS: [&str; 6] = [
    "fz_n",
    "slip_angle_deg",
    "slip_ratio",
    "toe_deg",
    "camber_deg",
    "travel_mm",
];

/// Vehicle quantities of a history row.
pub const VEHICLE_COLUMNS: [&str; 8] = [
    "time_s",
    "speed_m_per_s",
    "yaw_rate_deg_per_s",
    "lat_acc_m_per_s2",
    "sideslip_deg",
    "roll_deg",
    "pitch_deg",
    "steering_wheel_deg",
];

/// The history columns: [`VEHICLE_COLUMNS`], then [`WHEEL_COLUMNS`] for each wheel of
/// [`kandc_dynamics::WHEEL_NAMES`] with its prefix.
#[must_use]
pub fn history_header() -> Vec<String> {
    let mut h: Vec<String> = VEHICLE_COLUMNS.iter().map(|&s| s.to_owned()).collect();
    for w in kandc_dynamics::WHEEL_NAMES {
        h.extend(WHEEL_COLUMNS.iter().map(|c| format!("{w}_{c}")));
    }
    h
}

impl From<&Sample> for HistoryRow {
    fn from(s: &Sample) -> Self {
        let o = &s.observation;
        let mut values = [0.0; HISTORY_COLUMNS];
        values[..8].copy_from_slice(&[
            o.time_s,
            o.speed_m_per_s,
            o.yaw_rate_rad_per_s.to_degrees(),
            o.lat_acc_m_per_s2,
            s.sideslip_rad.to_degrees(),
            o.roll_rad.to_degrees(),
            s.pitch_rad.to_degrees(),
            o.steering_wheel_rad.to_degrees(),
        ]);
        for (i, w) in s.wheels.iter().enumerate() {
            values[8 + 6 * i..14 + 6 * i].copy_from_slice(&[
                w.fz_n,
                w.slip_angle_rad.to_degrees(),
                w.slip_ratio,
                w.toe_rad.to_degrees(),
                w.camber_rad.to_degrees(),
                w.travel_m * 1e3,
            ]);
        }
        Self { values }
    }
}
