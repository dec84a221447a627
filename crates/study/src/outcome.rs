//! The engineering constraints of a run's final front: which points pass, the chosen
//! design's variables beside their bounds, and the plain warnings of the report.

use serde::Serialize;

use kandc_vehicle::{Chain, KcModel, N_OBJECTIVES};

use crate::choice::choice_order_in;
use crate::constraints::full_vehicle::{
    FullVehicleOutcome, FullVehicleValues, first_passing, full_vehicle_constraints, measure_scaled,
};
use crate::constraints::{
    AxleModels, ConstraintKind, ConstraintReport, ConstraintSettings, ConstraintValue,
    evaluate_constraints,
};
use crate::full_vehicle_set::CheckedRuns;
use crate::optimisation::ParetoPoint;
use crate::problem::Selection;
use crate::variables::DesignSpace;

/// One optimisation variable of the chosen design beside its bounds and the original.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VariableRow {
    /// Its name ([`DesignSpace::names`]).
    pub name: String,
    /// Lower bound.
    pub lower: f64,
    /// Upper bound.
    pub upper: f64,
    /// The original vehicle's value.
    pub original: f64,
    /// The chosen design's value.
    pub chosen: f64,
}

impl VariableRow {
    /// `Some("lower")` or `Some("upper")` when the chosen value lies within
    /// [`BOUND_TOLERANCE`] of the range from a bound.
    #[must_use]
    pub fn at_bound(&self) -> Option<&'static str> {
        let tol = BOUND_TOLERANCE * (self.upper - self.lower);
        if self.chosen - self.lower <= tol {
            Some("lower")
        } else if self.upper - self.chosen <= tol {
            Some("upper")
        } else {
            None
        }
    }
}

/// A variable within this fraction of its range from a bound is reported as on the bound.
pub const BOUND_TOLERANCE: f64 = 0.01;

/// A constraint whose margin is at most this fraction of its limit is reported as active.
pub const ACTIVE_TOLERANCE: f64 = 0.05;

/// The engineering constraints of the run: their settings, where they were checked, and
/// the chosen and original designs' values.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ConstraintOutcome {
    /// The limits (and whether they were checked in the loop).
    pub settings: ConstraintSettings,
    /// The original vehicle's constraints.
    pub original: ConstraintReport,
    /// The chosen design's constraints.
    pub chosen: ConstraintReport,
    /// Front points that pass every constraint checked on the whole front (the full-vehicle
    /// check runs on the choice rule's order only: `full_vehicle`).
    pub feasible_points: usize,
    /// Whether the chosen design passes every constraint (false only when no front point
    /// does: it is then the point of least violation; or when none of the designs the
    /// full-vehicle check went through passes it: it is then the choice rule's best).
    pub chosen_feasible: bool,
    /// The full-vehicle check on the final front, when on.
    pub full_vehicle: Option<FullVehicleOutcome>,
    /// The variables of the chosen design.
    pub variables: Vec<VariableRow>,
    /// Plain warnings: no feasible point, a variable on a bound, a constraint active or
    /// violated.
    pub warnings: Vec<String>,
}

/// A run's final front with its constraints: every point's `(x, f, report)`, the front, the
/// indices of the points that pass every constraint checked on the whole front, the chosen
/// point and the full-vehicle check's outcome (when on).
pub(crate) struct FrontCheck {
    /// `(x, f, report)` of every front point; a point the full-vehicle check needed has its
    /// full-vehicle constraints in its report.
    pub checked: Vec<(Vec<f64>, [f64; N_OBJECTIVES], ConstraintReport)>,
    /// The front.
    pub front: Vec<ParetoPoint>,
    /// The points that pass every constraint checked on the whole front.
    pub passing: Vec<usize>,
    /// The chosen point (`None` for an empty front).
    pub chosen: Option<usize>,
    /// The full-vehicle check, when on.
    pub full_vehicle: Option<FullVehicleOutcome>,
}

/// One design's full-vehicle constraints and the runs they come from.
struct FullVehicleCheck {
    constraints: Vec<ConstraintValue>,
    runs: CheckedRuns,
}

impl AsRef<[ConstraintValue]> for FullVehicleCheck {
    fn as_ref(&self) -> &[ConstraintValue] {
        &self.constraints
    }
}

/// The constraints of every front point `(x, f)` and the chosen point: the first, in the
/// order of [`crate::choice`], of those that pass every constraint and the full-vehicle check
/// (when `reference`, the original car's full-vehicle runs, is given:
/// [`crate::constraints::full_vehicle`]); the first in that order when none passes the
/// full-vehicle check; the point of least violation when none passes the others. The
/// full-vehicle outcome keeps the original's and the chosen design's runs.
#[allow(clippy::too_many_arguments)] // Reason: the run's pieces, each used once.
pub(crate) fn check_front<M: KcModel + AxleModels>(
    chain: &Chain<M>,
    space: &DesignSpace,
    constraints: &ConstraintSettings,
    kc_original: &kandc_kinematics::VehicleKc,
    selection: Selection,
    original: &[f64; N_OBJECTIVES],
    points: &[(Vec<f64>, [f64; N_OBJECTIVES])],
    reference: Option<&CheckedRuns>,
) -> FrontCheck {
    use rayon::prelude::*;
    let mut checked: Vec<(Vec<f64>, [f64; N_OBJECTIVES], ConstraintReport)> = points
        .par_iter()
        .map(|(x, f)| {
            let report = match space.candidate(chain, x) {
                Ok(c) => evaluate_constraints(chain, constraints, kc_original, &c),
                Err(e) => ConstraintReport {
                    values: vec![ConstraintValue::missing(e.to_string())],
                },
            };
            (x.clone(), *f, report)
        })
        .collect();
    let passing: Vec<usize> = (0..checked.len())
        .filter(|&k| checked[k].2.feasible())
        .collect();
    // The order the choice goes down: the choice rule over the passing points, or the least
    // violation alone when none passes.
    let order: Vec<usize> = if passing.is_empty() {
        (0..checked.len())
            .min_by(|&a, &b| {
                checked[a]
                    .2
                    .total_violation()
                    .total_cmp(&checked[b].2.total_violation())
            })
            .into_iter()
            .collect()
    } else {
        let fs: Vec<[f64; N_OBJECTIVES]> = passing.iter().map(|&k| checked[k].1).collect();
        choice_order_in(&fs, original, &selection)
            .into_iter()
            .map(|k| passing[k])
            .collect()
    };
    let checks = &constraints.full_vehicle;
    let (chosen, full_vehicle) = match reference.filter(|_| checks.enabled() && !order.is_empty()) {
        None => (order.first().copied(), None),
        Some(reference) => {
            let reference_values = FullVehicleValues::of(reference);
            let eval = |k: usize| match space.candidate(chain, &checked[k].0) {
                Ok(c) => {
                    let runs =
                        measure_scaled(&chain.resolved, chain.stiffnesses(), &c.scales, checks);
                    FullVehicleCheck {
                        constraints: full_vehicle_constraints(
                            &FullVehicleValues::of(&runs),
                            &reference_values,
                            checks,
                        ),
                        runs,
                    }
                }
                Err(e) => FullVehicleCheck {
                    constraints: vec![ConstraintValue::missing(e.to_string())],
                    runs: CheckedRuns::default(),
                },
            };
            let (pos, mut done) = first_passing(&order, checks.max_checked, eval);
            // What the choice needed, independent of the batch size.
            done.truncate(pos.map_or(done.len(), |p| p + 1));
            let n = done.len();
            let chosen = order[pos.unwrap_or(0)];
            let mut chosen_runs = CheckedRuns::default();
            for (k, check) in done {
                checked[k].2.values.extend(check.constraints);
                if k == chosen {
                    chosen_runs = check.runs;
                }
            }
            let outcome = FullVehicleOutcome {
                checks: checks.clone(),
                checked: n,
                candidates: if passing.is_empty() { 0 } else { order.len() },
                passed: pos.is_some(),
                original: reference.clone(),
                chosen: chosen_runs,
            };
            (Some(chosen), Some(outcome))
        }
    };
    let front: Vec<ParetoPoint> = checked
        .iter()
        .map(|(x, f, r)| ParetoPoint {
            x: x.clone(),
            f: *f,
            feasible: r.feasible(),
            violation: r.total_violation(),
        })
        .collect();
    FrontCheck {
        checked,
        front,
        passing,
        chosen,
        full_vehicle,
    }
}

/// The constraint outcome with its warnings (no feasible point, a variable on a bound, a
/// constraint active within [`ACTIVE_TOLERANCE`] of its limit or violated).
pub(crate) fn constraint_outcome(
    settings: ConstraintSettings,
    original: ConstraintReport,
    chosen: ConstraintReport,
    feasible_points: usize,
    variables: Vec<VariableRow>,
    full_vehicle: Option<FullVehicleOutcome>,
) -> ConstraintOutcome {
    let mut warnings = Vec::new();
    let chosen_feasible = chosen.feasible();
    if let Some(w) = full_vehicle
        .as_ref()
        .filter(|fv| !fv.passed && fv.candidates > 0)
        .map(full_vehicle_failure)
    {
        warnings.push(w);
    } else if !chosen_feasible {
        warnings.push(format!(
            "no design of the final front passes every constraint; the chosen design is the \
             one of least violation ({}) and violates {} of them",
            kandc_vehicle::Num(chosen.total_violation()),
            chosen.violated().count()
        ));
    }
    for v in &variables {
        if let Some(b) = v.at_bound() {
            warnings.push(format!(
                "{} = {} sits on its {b} bound [{}, {}]",
                v.name,
                kandc_vehicle::Num(v.chosen),
                kandc_vehicle::Num(v.lower),
                kandc_vehicle::Num(v.upper)
            ));
        }
    }
    for c in &chosen.values {
        match (c.value, c.margin) {
            (Some(value), Some(m)) if m < 0.0 => warnings.push(format!(
                "{} = {} {} violates its limit {} (margin {})",
                c.name,
                kandc_vehicle::Num(value),
                c.unit,
                kandc_vehicle::Num(c.limit),
                kandc_vehicle::Num(m)
            )),
            // The full-vehicle limits are the original's own values: a design at them is
            // as good as the original, not on an engineering limit.
            (Some(value), Some(m))
                if m <= ACTIVE_TOLERANCE * c.limit.abs()
                    && !matches!(
                        c.kind,
                        ConstraintKind::FullVehicleLatAcc | ConstraintKind::FullVehicleLaneChange
                    ) =>
            {
                warnings.push(format!(
                    "{} = {} {} sits on its limit {} (margin {})",
                    c.name,
                    kandc_vehicle::Num(value),
                    c.unit,
                    kandc_vehicle::Num(c.limit),
                    kandc_vehicle::Num(m)
                ));
            }
            (None, _) => warnings.push(format!(
                "{} could not be computed: {}",
                c.name,
                c.note.as_deref().unwrap_or("no reason given")
            )),
            _ => {}
        }
    }
    ConstraintOutcome {
        settings,
        original,
        chosen,
        feasible_points,
        chosen_feasible,
        full_vehicle,
        variables,
        warnings,
    }
}

/// The warning of a full-vehicle check that no design passed.
fn full_vehicle_failure(fv: &FullVehicleOutcome) -> String {
    format!(
        "the chosen design FAILS the full-vehicle check: none of the {} designs checked in the \
         choice order (of {} passing every other constraint) meets the full-vehicle limits \
         (constant radius and lane change no worse than the original car, and any floor); the chosen design is the choice rule's best \
         and is shown with its full-vehicle violations",
        fv.checked, fv.candidates
    )
}

impl ConstraintOutcome {
    /// One line for the user when the chosen design fails the full-vehicle check (`None`
    /// when it passes or the check is off).
    #[must_use]
    pub fn full_vehicle_note(&self) -> Option<String> {
        self.full_vehicle
            .as_ref()
            .filter(|fv| !fv.passed)
            .map(|fv| {
                if fv.candidates > 0 {
                    format!("warning: {}", full_vehicle_failure(fv))
                } else {
                    "warning: no design of the final front passes every constraint, and the \
                     chosen one (of least violation) fails the full-vehicle check too"
                        .to_owned()
                }
            })
    }
}
