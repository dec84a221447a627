//! The full-vehicle constraints: the candidate car in the non-linear full-vehicle model
//! ([`crate::full_vehicle`]) must do the ISO 4138 constant radius and the ISO 3888-2 lane
//! change no worse than the original car.
//!
//! # The checks
//!
//! - maximum steady lateral acceleration on the constant radius (the manoeuvre's
//!   `max_lat_acc_m_per_s2`) `>= max((1 - tolerance) ay_0, floor)`, `ay_0` the original's
//!   value, the tolerance and the floor from [`FullVehicleChecks`]; the tolerance absorbs the
//!   resolution of the manoeuvre's end (the speed ramp's last valid samples), not a loss of
//!   grip;
//! - lane change: cones struck `<=` the original's (plus an allowed number), and passed
//!   (no cone struck, the course's end reached) when the original passed (that constraint
//!   is left out when the original did not pass).
//!
//! A design at these limits is as good as the original, so the report warns of a violated
//! full-vehicle constraint only, not of one at its limit.
//!
//! Both manoeuvres are the full-vehicle set's, with the study's shortened settings
//! ([`FullVehicleSettings::study`]), run by the set's own [`CheckedRuns::run`]; the runs of
//! the original and the chosen design are kept ([`FullVehicleOutcome`]) for the set, which
//! does not run them again. A car that cannot be built or whose run fails (the model
//! diverges, the driver loses the car) has its constraint violated with the failure as its
//! reason; the original's own failure leaves every candidate's check without a limit to
//! compare with, violated with that reason.
//!
//! # Where they are checked
//!
//! [`FullVehicleMode::Pareto`] (default): after the optimisation, on the final front in the
//! order of the choice rule ([`crate::choice::choice_order_in`]) until a design passes
//! ([`first_passing`]); the chosen design is the first in that order that passes. Candidates
//! are simulated in batches of `rayon::current_num_threads()`, and the first passing in the
//! order is taken whatever finished first, so the choice does not depend on the number of
//! threads. [`FullVehicleMode::Loop`] adds the same checks to every evaluation of the
//! optimisation (two manoeuvres, about 60 s of simulated time, about 0.25 s of CPU per
//! evaluation in a release build: README).

use serde::{Deserialize, Serialize};

use kandc_dynamics::Metrics;
use kandc_vehicle::{ResolvedVehicle, STANDARD_GRAVITY_M_PER_S2, StiffnessId};

use super::{ConstraintKind, ConstraintValue};
use crate::error::StudyError;
use crate::full_vehicle::{FullVehicle, scaled_vehicle};
use crate::full_vehicle_set::{CheckedRuns, FullVehicleSettings, Outcome, error_message};

/// Where the full-vehicle constraints are checked (module doc).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FullVehicleMode {
    /// Not checked.
    Off,
    /// On the final front in the choice rule's order, until a design passes.
    #[default]
    Pareto,
    /// In every evaluation of the optimisation, and on the final front as for `Pareto`.
    Loop,
}

/// The full-vehicle constraints' settings (`[constraints.full_vehicle]` of the study file).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FullVehicleChecks {
    /// Where they are checked.
    pub mode: FullVehicleMode,
    /// Check the maximum steady lateral acceleration on the constant radius.
    pub max_lat_acc: bool,
    /// The fraction of the original's maximum lateral acceleration a candidate may lose
    /// (`>= 0`, `< 1`).
    pub lat_acc_tolerance: f64,
    /// An absolute floor on the maximum lateral acceleration (`>= 0`; 0: none). Unit: g.
    pub min_lat_acc_g: f64,
    /// Check the lane change.
    pub lane_change: bool,
    /// Cones a candidate may strike beyond the original's.
    pub extra_cone_strikes: usize,
    /// At most this many designs of the front are simulated in `pareto` mode (`>= 1`); when
    /// none of them passes, the study says so and keeps its best design, failing the check.
    pub max_checked: usize,
}

impl Default for FullVehicleChecks {
    /// The defaults and their reasons are in the commented default study file
    /// ([`crate::config::DEFAULT_CONFIG_TOML`]).
    fn default() -> Self {
        Self {
            mode: FullVehicleMode::Pareto,
            max_lat_acc: true,
            lat_acc_tolerance: 0.01,
            min_lat_acc_g: 0.0,
            lane_change: true,
            extra_cone_strikes: 0,
            max_checked: 20,
        }
    }
}

impl FullVehicleChecks {
    /// Whether any check is on.
    #[must_use]
    pub fn enabled(&self) -> bool {
        self.mode != FullVehicleMode::Off && (self.max_lat_acc || self.lane_change)
    }

    /// Check every field; the error names the study file's key.
    pub fn validate(&self) -> Result<(), StudyError> {
        let bad = |key: &str, message: String| StudyError::Config {
            field: format!("constraints.full_vehicle.{key}"),
            message,
        };
        let t = self.lat_acc_tolerance;
        if !(t.is_finite() && (0.0..1.0).contains(&t)) {
            return Err(bad(
                "lat_acc_tolerance",
                format!("{}: a fraction in [0, 1)", kandc_vehicle::Num(t)),
            ));
        }
        let g = self.min_lat_acc_g;
        if !(g.is_finite() && g >= 0.0) {
            return Err(bad(
                "min_lat_acc_g",
                format!(
                    "{}: a finite value >= 0 (0: no floor)",
                    kandc_vehicle::Num(g)
                ),
            ));
        }
        if self.max_checked == 0 {
            return Err(bad("max_checked", "0: at least 1".to_owned()));
        }
        Ok(())
    }
}

/// The lane change's result on one car.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct LaneChangeResult {
    /// No cone struck and the course's end reached.
    pub passed: bool,
    /// Distinct cones struck.
    pub cone_strikes: usize,
}

/// What the two manoeuvres gave on one car, each value or the reason it is missing.
#[derive(Debug, Clone, PartialEq)]
pub struct FullVehicleValues {
    /// Maximum steady lateral acceleration on the constant radius, m/s^2 (`None` when off).
    pub max_lat_acc_m_per_s2: Option<Result<f64, String>>,
    /// The lane change (`None` when off).
    pub lane_change: Option<Result<LaneChangeResult, String>>,
}

impl FullVehicleValues {
    /// The values of the runs `runs` (`None` where a run was not made; a failed run's
    /// message as the reason).
    #[must_use]
    pub fn of(runs: &CheckedRuns) -> Self {
        Self {
            max_lat_acc_m_per_s2: runs.constant_radius.as_ref().map(|(_, o)| match o {
                Outcome::Done(Metrics::ConstantRadius(m)) => Ok(m.max_lat_acc_m_per_s2),
                Outcome::Done(_) => Err("the constant radius gave other metrics".to_owned()),
                Outcome::Failed(e) => Err(e.clone()),
            }),
            lane_change: runs.lane_change.as_ref().map(|(_, o)| match o {
                Outcome::Done(Metrics::LaneChange(m)) => Ok(LaneChangeResult {
                    passed: m.passed,
                    cone_strikes: m.cone_strikes,
                }),
                Outcome::Done(_) => Err("the lane change gave other metrics".to_owned()),
                Outcome::Failed(e) => Err(e.clone()),
            }),
        }
    }
}

/// Run the manoeuvres `checks` asks for on the vehicle `r` (the two in parallel); the
/// constraints read their values through [`FullVehicleValues::of`].
#[must_use]
pub fn measure(r: &ResolvedVehicle, checks: &FullVehicleChecks) -> CheckedRuns {
    let s = FullVehicleSettings::study();
    match FullVehicle::of(r) {
        Ok(car) => CheckedRuns::run(&car, &s, checks.max_lat_acc, checks.lane_change),
        Err(e) => CheckedRuns::failed(
            &s,
            &format!(
                "the full-vehicle model cannot be built: {}",
                error_message(&e)
            ),
            checks.max_lat_acc,
            checks.lane_change,
        ),
    }
}

/// [`measure`] on the vehicle `r` with every stiffness `ids[j]` scaled by `scales[j]` (a
/// candidate's scales, [`super::Candidate::scales`]).
#[must_use]
pub fn measure_scaled(
    r: &ResolvedVehicle,
    ids: &[StiffnessId],
    scales: &[f64],
    checks: &FullVehicleChecks,
) -> CheckedRuns {
    match scaled_vehicle(r, ids, scales) {
        Ok(v) => measure(&v, checks),
        Err(e) => CheckedRuns::failed(
            &FullVehicleSettings::study(),
            &format!("the candidate car cannot be built: {}", error_message(&e)),
            checks.max_lat_acc,
            checks.lane_change,
        ),
    }
}

/// The full-vehicle constraints of a car with `values`, against the original's
/// `reference` (module doc).
#[must_use]
pub fn full_vehicle_constraints(
    values: &FullVehicleValues,
    reference: &FullVehicleValues,
    checks: &FullVehicleChecks,
) -> Vec<ConstraintValue> {
    let mut out = Vec::new();
    let original_failed =
        |what: &str, e: &str| format!("the original car's {what} has no value to compare: {e}");
    if let (Some(v), Some(r)) = (
        &values.max_lat_acc_m_per_s2,
        &reference.max_lat_acc_m_per_s2,
    ) {
        let floor = checks.min_lat_acc_g * STANDARD_GRAVITY_M_PER_S2;
        let (limit, value) = match r {
            Ok(ay0) => ((1.0 - checks.lat_acc_tolerance) * ay0, v.clone()),
            Err(_) if floor > 0.0 => (floor, v.clone()),
            Err(e) => (0.0, Err(original_failed("constant radius", e))),
        };
        out.push(ConstraintValue::new(
            ConstraintKind::FullVehicleLatAcc,
            "max lateral acceleration (ISO 4138 constant radius)".to_owned(),
            "m/s2",
            value,
            limit.max(floor),
            false,
        ));
    }
    if let (Some(v), Some(r)) = (&values.lane_change, &reference.lane_change) {
        let (cones, passed) = match (v, r) {
            (Ok(v), Ok(r)) => (
                (
                    Ok(v.cone_strikes as f64),
                    (r.cone_strikes + checks.extra_cone_strikes) as f64,
                ),
                (
                    Ok(f64::from(u8::from(v.passed))),
                    f64::from(u8::from(r.passed)),
                ),
            ),
            (Err(e), Ok(r)) => (
                (
                    Err(e.clone()),
                    (r.cone_strikes + checks.extra_cone_strikes) as f64,
                ),
                (Err(e.clone()), f64::from(u8::from(r.passed))),
            ),
            (_, Err(e)) => {
                let reason = original_failed("lane change", e);
                ((Err(reason.clone()), 0.0), (Err(reason), 1.0))
            }
        };
        out.push(ConstraintValue::new(
            ConstraintKind::FullVehicleLaneChange,
            "lane change cones struck (ISO 3888-2)".to_owned(),
            "1",
            cones.0,
            cones.1,
            true,
        ));
        // Passing is required only of a car whose original passed (or could not be run).
        if passed.1 > 0.0 {
            out.push(ConstraintValue::new(
                ConstraintKind::FullVehicleLaneChange,
                "lane change passed (ISO 3888-2; 1 yes, 0 no)".to_owned(),
                "1",
                passed.0,
                passed.1,
                false,
            ));
        }
    }
    out
}

/// The first index of `order` (at most `max_checked` of them) whose constraints `eval`
/// returns all satisfied, evaluating batches of `rayon::current_num_threads()` indices in
/// parallel; the result does not depend on the number of threads (module doc).
///
/// Returns the position in `order` of the first passing index (`None` when none of the
/// first `max_checked` passes) and what `eval` gave (the constraints, with whatever else it
/// keeps) for every index evaluated, in `order`'s order (the batch of the passing one may
/// hold later indices, evaluated but not needed).
pub fn first_passing<T, F>(
    order: &[usize],
    max_checked: usize,
    eval: F,
) -> (Option<usize>, Vec<(usize, T)>)
where
    T: AsRef<[ConstraintValue]> + Send,
    F: Fn(usize) -> T + Sync,
{
    use rayon::prelude::*;
    let order = &order[..order.len().min(max_checked)];
    let batch = rayon::current_num_threads().max(1);
    let mut done: Vec<(usize, T)> = Vec::with_capacity(order.len());
    for chunk in order.chunks(batch) {
        let values: Vec<(usize, T)> = chunk.par_iter().map(|&k| (k, eval(k))).collect();
        let start = done.len();
        done.extend(values);
        if let Some(p) = done[start..]
            .iter()
            .position(|(_, v)| v.as_ref().iter().all(|c| c.satisfied))
        {
            return (Some(start + p), done);
        }
    }
    (None, done)
}

/// The outcome of the full-vehicle check on the final front.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FullVehicleOutcome {
    /// The settings.
    pub checks: FullVehicleChecks,
    /// How many designs of the front, in the choice rule's order, the choice needed: the
    /// chosen one's position plus one, or every design simulated when none passed (the
    /// simulations of the last batch beyond the chosen one are not counted: they depend on
    /// the number of threads).
    pub checked: usize,
    /// The designs the check could go through (those passing every other constraint).
    pub candidates: usize,
    /// Whether the chosen design passes the full-vehicle check.
    pub passed: bool,
    /// The check's runs of the original car (the limits), for the full-vehicle set.
    #[serde(skip)]
    pub original: CheckedRuns,
    /// The check's runs of the chosen design, for the full-vehicle set.
    #[serde(skip)]
    pub chosen: CheckedRuns,
}
