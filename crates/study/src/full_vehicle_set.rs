//! The study's full-vehicle check: every standard manoeuvre on the original and the
//! optimised vehicle ([`run_full_vehicle`]), its rows of Table 3 ([`table3_rows`]) and its
//! section of the report ([`report_fragment`], both in `tables.rs`).
//!
//! # Settings of the study (shortened, each within its standard)
//!
//! The whole study runs in seconds, so the long runs are shortened where the standard
//! leaves room ([`FullVehicleSettings::study`]):
//!
//! - step steer of 20 deg at 100 km/h, a 6 s run (the same angle on both cars, so that the
//!   comparison needs no steady-state search per car);
//! - swept sine over 0.1-3 Hz in 20 s with 1024-sample Welch segments (10.24 s, 0.098 Hz
//!   bins) instead of 60 s and 2048: the bins still resolve f1...f6 at 0.5 Hz;
//! - constant radius 100 m from 30 km/h, the speed raised at 0.5 m/s^2 after 3 s (ISO 4138
//!   asks only for a slow increase; at 0.5 m/s^2 the longitudinal inertia force is 5 % of the
//!   weight) to 1.1 g;
//! - the ISO 3888-2 lane change at 55 km/h, its crate's course and driver otherwise
//!   ([`STUDY_LANE_CHANGE_KMH`]);
//! - the slowly increasing steer and sine with dwell as UN R140 / FMVSS 126 define them, the
//!   series from 1.5 A up to the larger of 6.5 A and 270 deg.
//!
//! # Runs made once
//!
//! The full-vehicle constraint check ([`crate::constraints::full_vehicle`]) runs the set's
//! constant radius and lane change on the original car and on the designs it goes through,
//! the chosen one among them. It runs them here ([`CheckedRuns::run`]), with the set's own
//! definitions, and the set takes those outcomes instead of running the two manoeuvres again
//! ([`run_full_vehicle`]): the model is deterministic, so the same car, manoeuvre and speed
//! give the same outcome bit for bit. A run the check did not make (its check off, or
//! `mode = "off"`) the set makes itself.

use std::fmt::Write as _;

use kandc_dynamics::manoeuvre::{
    ConstantRadius, LaneChange, SineWithDwell, SlowlyIncreasingSteer, StepSteer, SweptSine,
};
use kandc_dynamics::{Manoeuvre, Metrics};
use kandc_vehicle::{ResolvedVehicle, StiffnessId};
use serde::Serialize;

use crate::full_vehicle::{FullVehicle, scaled_vehicle};

mod tables;
pub use tables::{report_fragment, table3_rows};

/// Entry speed of the study's ISO 3888-2 lane change, km/h. The standard leaves the speed to
/// the test; its lanes are narrow (the least curved line whose body clears the cones asks
/// about 1 g at 80 km/h of a 1.76 m wide car), and a comparison is only informative below
/// the original car's limit: the reference sedan passes the crate's driver at 55 km/h and
/// strikes a cone at 60 km/h. At 55 km/h the check "no worse than the original" asks the
/// optimised car to pass where the original passes.
pub const STUDY_LANE_CHANGE_KMH: f64 = 55.0;

/// The manoeuvres the study runs on each car.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FullVehicleSettings {
    /// ISO 7401 step.
    pub step: StepSteer,
    /// Swept sine.
    pub sweep: SweptSine,
    /// ISO 4138 constant radius.
    pub constant_radius: ConstantRadius,
    /// ISO 3888-2 lane change.
    pub lane_change: LaneChange,
    /// The slowly increasing steer that finds `A`.
    pub slowly_increasing_steer: SlowlyIncreasingSteer,
    /// The sine with dwell series (its `A` from the slowly increasing steer).
    pub sine_dwell: SineWithDwell,
}

impl FullVehicleSettings {
    /// The study's shortened settings (module doc).
    #[must_use]
    pub fn study() -> Self {
        Self {
            step: StepSteer::default(),
            sweep: SweptSine {
                sweep_time_s: 20.0,
                segment_len: 1024,
                ..SweptSine::default()
            },
            constant_radius: ConstantRadius {
                accel_m_per_s2: 0.5,
                settle_s: 3.0,
                max_lat_acc_g: 1.1,
                ..ConstantRadius::default()
            },
            lane_change: LaneChange {
                speed_m_per_s: STUDY_LANE_CHANGE_KMH / 3.6,
                ..LaneChange::default()
            },
            slowly_increasing_steer: SlowlyIncreasingSteer::default(),
            sine_dwell: SineWithDwell::default(),
        }
    }
}

/// What one manoeuvre gave on one car: its metrics, or why it failed (a failure is a
/// result: the car could not do it).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// The metrics.
    Done(Metrics),
    /// The message of the failure.
    Failed(String),
}

/// The manoeuvres' outcomes on one car, in the order step, sweep, constant radius, lane
/// change, slowly increasing steer, sine with dwell.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CarResults {
    /// Step steer.
    pub step: Outcome,
    /// Swept sine.
    pub sweep: Outcome,
    /// Constant radius.
    pub constant_radius: Outcome,
    /// Lane change.
    pub lane_change: Outcome,
    /// Slowly increasing steer.
    pub slowly_increasing_steer: Outcome,
    /// Sine with dwell.
    pub sine_dwell: Outcome,
}

/// Both cars' results.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FullVehicleResults {
    /// The settings used.
    pub settings: FullVehicleSettings,
    /// The vehicle as given.
    pub original: CarResults,
    /// The vehicle with the chosen solution's bushing scales.
    pub optimised: CarResults,
}

/// A study error with its sources, on one line (`error: source: source ...`): the message of
/// a failed [`Outcome`].
pub(crate) fn error_message(e: &crate::StudyError) -> String {
    let mut msg = e.to_string();
    let mut src = std::error::Error::source(e);
    while let Some(s) = src {
        let _ = write!(msg, ": {s}");
        src = s.source();
    }
    msg
}

fn outcome<T>(r: Result<T, crate::StudyError>, f: impl FnOnce(T) -> Metrics) -> Outcome {
    match r {
        Ok(v) => Outcome::Done(f(v)),
        Err(e) => Outcome::Failed(error_message(&e)),
    }
}

/// One manoeuvre on `car`: its metrics, or its failure.
fn run_one(car: &FullVehicle, m: &Manoeuvre) -> Outcome {
    outcome(car.metrics(m), |m| m)
}

/// The slowly increasing steer and the sine with dwell it sets `A` of, on `car`: both
/// outcomes, each the same failure when either fails.
fn run_sine_dwell(car: &FullVehicle, s: &FullVehicleSettings) -> (Outcome, Outcome) {
    match car.sine_dwell_metrics(&s.slowly_increasing_steer, &s.sine_dwell) {
        Ok([a, b]) => (Outcome::Done(a), Outcome::Done(b)),
        Err(e) => {
            let o = Outcome::Failed(error_message(&e));
            (o.clone(), o)
        }
    }
}

/// The set's constant radius and lane change on one car as the full-vehicle constraint check
/// made them (module doc, "Runs made once"): each with the definition it was run with, `None`
/// where it was not run.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CheckedRuns {
    /// The ISO 4138 constant radius and its outcome.
    pub constant_radius: Option<(ConstantRadius, Outcome)>,
    /// The ISO 3888-2 lane change and its outcome.
    pub lane_change: Option<(LaneChange, Outcome)>,
}

impl CheckedRuns {
    /// The constant radius and the lane change of `s` on `car`, each when asked for, the two
    /// in parallel.
    #[must_use]
    pub fn run(
        car: &FullVehicle,
        s: &FullVehicleSettings,
        constant_radius: bool,
        lane_change: bool,
    ) -> Self {
        let (constant_radius, lane_change) = rayon::join(
            || {
                constant_radius.then(|| {
                    let m = Manoeuvre::ConstantRadius(s.constant_radius);
                    (s.constant_radius, run_one(car, &m))
                })
            },
            || {
                lane_change.then(|| {
                    let m = Manoeuvre::LaneChange(s.lane_change);
                    (s.lane_change, run_one(car, &m))
                })
            },
        );
        Self {
            constant_radius,
            lane_change,
        }
    }

    /// The constant radius and the lane change of `s`, each when asked for, failed with
    /// `reason` (a car that cannot be built).
    #[must_use]
    pub fn failed(
        s: &FullVehicleSettings,
        reason: &str,
        constant_radius: bool,
        lane_change: bool,
    ) -> Self {
        let failed = || Outcome::Failed(reason.to_owned());
        Self {
            constant_radius: constant_radius.then(|| (s.constant_radius, failed())),
            lane_change: lane_change.then(|| (s.lane_change, failed())),
        }
    }
}

/// The outcome of `known` when it was run with the definition `m`, else `m` run on `car`.
fn reuse_or_run<D: Copy + PartialEq>(
    car: &FullVehicle,
    known: Option<&(D, Outcome)>,
    m: &D,
    manoeuvre: impl FnOnce(D) -> Manoeuvre,
) -> Outcome {
    match known {
        Some((d, o)) if d == m => o.clone(),
        _ => run_one(car, &manoeuvre(*m)),
    }
}

/// Every manoeuvre of `s` on the vehicle `r`, the outcomes in `done` (runs of this car already
/// made) taken where their definitions are those of `s`. A car that cannot be built fails
/// every manoeuvre with the same message.
#[must_use]
pub fn run_car(r: &ResolvedVehicle, s: &FullVehicleSettings, done: &CheckedRuns) -> CarResults {
    match FullVehicle::of(r) {
        Ok(car) => run_car_reusing(&car, s, done),
        Err(e) => {
            let o = outcome::<()>(Err(e), |()| unreachable!("an error"));
            CarResults {
                step: o.clone(),
                sweep: o.clone(),
                constant_radius: o.clone(),
                lane_change: o.clone(),
                slowly_increasing_steer: o.clone(),
                sine_dwell: o,
            }
        }
    }
}

/// Every manoeuvre of `s` on the built vehicle `car` ([`run_car_reusing`]).
#[must_use]
pub fn run_car_with(car: &FullVehicle, s: &FullVehicleSettings) -> CarResults {
    run_car_reusing(car, s, &CheckedRuns::default())
}

/// Every manoeuvre of `s` on the built vehicle `car`, except those whose outcome `done`
/// holds for the same definition (module doc, "Runs made once").
///
/// The manoeuvres are independent but for the sine with dwell, which needs the slowly
/// increasing steer's `A`, and run concurrently on rayon's pool: that chain first (the
/// longest, most of the set's simulated time in its series of short runs), beside it the
/// constant radius, the swept sine, the lane change and the step, longest first, so that
/// the series' runs fill the threads around the single long runs. Each run is simulated
/// alone ([`FullVehicle::metrics`]), so the outcomes are the same at any thread count.
#[must_use]
pub fn run_car_reusing(
    car: &FullVehicle,
    s: &FullVehicleSettings,
    done: &CheckedRuns,
) -> CarResults {
    let ((slowly_increasing_steer, sine_dwell), (constant_radius, (sweep, (lane_change, step)))) =
        rayon::join(
            || run_sine_dwell(car, s),
            || {
                rayon::join(
                    || {
                        reuse_or_run(
                            car,
                            done.constant_radius.as_ref(),
                            &s.constant_radius,
                            Manoeuvre::ConstantRadius,
                        )
                    },
                    || {
                        rayon::join(
                            || run_one(car, &Manoeuvre::Sweep(s.sweep)),
                            || {
                                rayon::join(
                                    || {
                                        reuse_or_run(
                                            car,
                                            done.lane_change.as_ref(),
                                            &s.lane_change,
                                            Manoeuvre::LaneChange,
                                        )
                                    },
                                    || run_one(car, &Manoeuvre::Step(s.step)),
                                )
                            },
                        )
                    },
                )
            },
        );
    CarResults {
        step,
        sweep,
        constant_radius,
        lane_change,
        slowly_increasing_steer,
        sine_dwell,
    }
}

/// The full-vehicle check of the study: every manoeuvre on `r` and on `r` with the
/// stiffnesses `ids` scaled by `scales` (the chosen solution), the two cars in parallel;
/// `done` holds the runs already made on each (original, optimised), reused where their
/// definitions are those of `settings` (module doc, "Runs made once").
pub fn run_full_vehicle(
    r: &ResolvedVehicle,
    ids: &[StiffnessId],
    scales: &[f64],
    settings: &FullVehicleSettings,
    done: [&CheckedRuns; 2],
) -> Result<FullVehicleResults, crate::StudyError> {
    let optimised = scaled_vehicle(r, ids, scales)?;
    let (original, optimised) = rayon::join(
        || run_car(r, settings, done[0]),
        || run_car(&optimised, settings, done[1]),
    );
    Ok(FullVehicleResults {
        settings: *settings,
        original,
        optimised,
    })
}

/// Run the full-vehicle set ([`FullVehicleSettings::study`]) on the original vehicle `r` and
/// on the study's chosen solution, and add it to `result`: the report's section and Table 3's
/// rows after f1...f6 and the scale factors. The runs the full-vehicle constraint check made
/// on the two cars (`result`'s [`crate::constraints::full_vehicle::FullVehicleOutcome`]) are
/// taken, not run again.
///
/// The chosen solution's bushes are its candidate in the study's design space (scale factors,
/// or the stiffnesses of its bushes' rubber geometry), as scales of every stiffness of `chain`.
///
/// # Errors
///
/// A candidate that cannot be built, or a failed simulation.
pub fn attach<M: kandc_vehicle::KcModel>(
    result: &mut crate::study::StudyResult,
    chain: &kandc_vehicle::Chain<M>,
    r: &ResolvedVehicle,
) -> Result<(), crate::StudyError> {
    let o = &result.optimisation;
    let scales = o.space.candidate(chain, &o.chosen_point().x)?.scales;
    let none = CheckedRuns::default();
    let done = o
        .constraints
        .full_vehicle
        .as_ref()
        .map_or([&none, &none], |c| [&c.original, &c.chosen]);
    let fv = run_full_vehicle(
        r,
        chain.stiffnesses(),
        &scales,
        &FullVehicleSettings::study(),
        done,
    )?;
    let rows = table3_rows(&fv);
    let at = result
        .optimisation
        .comparison
        .rows
        .iter()
        .position(|row| row.quantity.starts_with('x'))
        .unwrap_or(result.optimisation.comparison.rows.len());
    result.optimisation.comparison.rows.splice(at..at, rows);
    result.full_vehicle = Some(fv);
    Ok(())
}
