//! The NSGA-II run of the bushing optimisation, its history, the chosen solution and Table 3.
//!
//! Reproducibility: the optimiser draws every random number on the calling thread from one
//! seeded generator and evaluates in parallel into fixed rows (`kandc_moea`), and each
//! evaluation of the chain is a pure function of the scale factors, so a run is bit-for-bit
//! the same for any number of threads (tested).

use kandc_moea::{
    Config, Control, MAX_EVALUATIONS, MAX_GENERATIONS, MAX_POPULATION_SIZE, Snapshot, StopReason,
    Termination, optimize_observed,
};
use serde::Serialize;

use crate::choice::{Comparison, choose_solution};
use crate::error::StudyError;
use crate::problem::{
    BushingProblem, DEFAULT_LOWER_BOUND, DEFAULT_MAX_COMPLIANCE_FACTOR, DEFAULT_UPPER_BOUND,
    SENSES, compliance_factors,
};
use kandc_vehicle::{Chain, N_OBJECTIVES};
use kandc_vehicle::{KcModel, StiffnessId};

/// Smallest population [`OptimisationSettings::validate`] accepts.
pub const MIN_POPULATION: usize = 4;

/// A setting's number for a message, in the one message format ([`kandc_vehicle::Num`]).
fn show(v: f64) -> String {
    kandc_vehicle::Num(v).to_string()
}

/// Settings of an optimisation run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OptimisationSettings {
    /// Population size ([`MIN_POPULATION`] to [`kandc_moea::MAX_POPULATION_SIZE`]).
    pub population: usize,
    /// Generations, the initial population counting as the first (1 to
    /// [`kandc_moea::MAX_GENERATIONS`], and population x generations at most
    /// [`kandc_moea::MAX_EVALUATIONS`]).
    pub generations: usize,
    /// Seed of the optimiser's random generator.
    pub seed: u64,
    /// Lower bound of every scale factor (> 0; see [`crate::problem`]).
    pub lower_bound: f64,
    /// Upper bound of every scale factor.
    pub upper_bound: f64,
    /// Largest factor by which compliance may change an axle's effective cornering stiffness,
    /// either way (`A_max` of [`crate::problem`]; > 1, `f64::INFINITY` for no limit, which
    /// JSON writes as `null`).
    pub max_compliance_factor: f64,
    /// Evaluate populations in parallel (the result does not depend on it).
    pub parallel: bool,
    /// At most this many "general" points (members of the populations over the run) are kept
    /// for the Pareto-projection figures: the populations of every `s`-th generation, `s` the
    /// smallest stride that fits.
    pub max_general_points: usize,
}

impl Default for OptimisationSettings {
    /// The study's budget: population 100, 100 generations (10 000 evaluations), seed 1,
    /// bounds [0.001, 2.5], compliance factor within [1/2, 2].
    fn default() -> Self {
        Self {
            population: 100,
            generations: 100,
            seed: 1,
            lower_bound: DEFAULT_LOWER_BOUND,
            upper_bound: DEFAULT_UPPER_BOUND,
            max_compliance_factor: DEFAULT_MAX_COMPLIANCE_FACTOR,
            parallel: true,
            max_general_points: 2000,
        }
    }
}

impl OptimisationSettings {
    /// A small budget for quick runs (a first look at a vehicle file, downstream tests):
    /// population 40, 20 generations, seed 1, at most 200 general points (the populations of
    /// every fourth generation).
    #[must_use]
    pub fn small() -> Self {
        Self {
            population: 40,
            generations: 20,
            max_general_points: 200,
            ..Self::default()
        }
    }

    /// Check every field.
    pub fn validate(&self) -> Result<(), StudyError> {
        let bad = |name: &'static str, value: String, allowed: &str| StudyError::InvalidSetting {
            name,
            value,
            allowed: allowed.to_owned(),
        };
        if !(MIN_POPULATION..=MAX_POPULATION_SIZE).contains(&self.population) {
            return Err(bad(
                "population",
                self.population.to_string(),
                &format!("{MIN_POPULATION} to {MAX_POPULATION_SIZE}"),
            ));
        }
        if !(1..=MAX_GENERATIONS).contains(&self.generations) {
            return Err(bad(
                "generations",
                self.generations.to_string(),
                &format!("1 to {MAX_GENERATIONS}"),
            ));
        }
        let evaluations = self.population.saturating_mul(self.generations);
        if evaluations > MAX_EVALUATIONS {
            return Err(bad(
                "generations",
                self.generations.to_string(),
                &format!(
                    "population x generations at most {MAX_EVALUATIONS} evaluations (here {evaluations})"
                ),
            ));
        }
        if !(self.lower_bound.is_finite() && self.lower_bound > 0.0) {
            return Err(bad(
                "lower_bound",
                show(self.lower_bound),
                "a finite value > 0 (a zero stiffness makes a mechanism)",
            ));
        }
        if !(self.upper_bound.is_finite() && self.upper_bound > self.lower_bound) {
            return Err(bad(
                "upper_bound",
                show(self.upper_bound),
                "a finite value above lower_bound",
            ));
        }
        if self.max_compliance_factor.is_nan() || self.max_compliance_factor <= 1.0 {
            return Err(bad(
                "max_compliance_factor",
                show(self.max_compliance_factor),
                "a value > 1 (1 would leave only A = 1 exactly; inf: no limit)",
            ));
        }
        Ok(())
    }
}

/// Statistics of one generation's population over its feasible members.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GenerationStats {
    /// Generation index (0 = initial population).
    pub generation: usize,
    /// Evaluations so far.
    pub evaluations: usize,
    /// Feasible members of the population.
    pub feasible: usize,
    /// Size of the feasible non-dominated front.
    pub front_size: usize,
    /// Best value of each objective in its own sense (f4 the largest); NaN if none feasible.
    pub best: [f64; N_OBJECTIVES],
    /// Mean of each objective over the feasible members; NaN if none feasible.
    pub mean: [f64; N_OBJECTIVES],
}

/// One point of the final Pareto front.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ParetoPoint {
    /// Scale factors of the optimisation variables.
    pub x: Vec<f64>,
    /// f1...f6.
    pub f: [f64; N_OBJECTIVES],
}

/// Each axle's effective cornering stiffness over its tyres' own, `[front, rear]`
/// ([`crate::problem`]'s `A`), before and after the optimisation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ComplianceFactors {
    /// The vehicle as given.
    pub original: [f64; 2],
    /// The chosen solution.
    pub chosen: [f64; 2],
}

impl ComplianceFactors {
    /// Whether both of the original vehicle's factors lie in `[1/max_factor, max_factor]`,
    /// i.e. whether the vehicle as given is feasible under that limit.
    #[must_use]
    pub fn original_within(&self, max_factor: f64) -> bool {
        self.original
            .iter()
            .all(|a| (1.0 / max_factor..=max_factor).contains(a))
    }

    /// A note for the user when the original vehicle is outside the limit (Table 3 still
    /// compares against it); `None` when it is inside.
    #[must_use]
    pub fn original_note(&self, max_factor: f64) -> Option<String> {
        (!self.original_within(max_factor)).then(|| {
            format!(
                "note: the original vehicle's compliance factors (front {:.3}, rear {:.3}) lie \
                 outside [1/{max_factor}, {max_factor}]: it is itself infeasible under this \
                 limit, and Table 3 compares against it all the same",
                self.original[0], self.original[1]
            )
        })
    }
}

/// What a run gives.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OptimisationResult {
    /// The settings.
    pub settings: OptimisationSettings,
    /// The scaled stiffnesses (variable `x_i` scales `vars[i]`).
    pub vars: Vec<StiffnessId>,
    /// Their names, `bushing.direction`.
    pub var_names: Vec<String>,
    /// The original vehicle's f1...f6.
    pub original: [f64; N_OBJECTIVES],
    /// The final feasible non-dominated front.
    pub front: Vec<ParetoPoint>,
    /// Feasible population members over the run ("general solutions"), objectives only.
    pub general: Vec<[f64; N_OBJECTIVES]>,
    /// One entry per generation.
    pub history: Vec<GenerationStats>,
    /// Index into `front` of the chosen solution ([`crate::choice`]).
    pub chosen: usize,
    /// Table 3.
    pub comparison: Comparison,
    /// Compliance factors `A` (front, rear) of the original and the chosen vehicle
    /// ([`crate::problem::compliance_factors`]).
    pub compliance_factors: ComplianceFactors,
    /// Generations run (the initial population included).
    pub generations_run: usize,
    /// Evaluations made.
    pub evaluations: usize,
    /// Whether the run was stopped before its budget (by the progress callback).
    pub stopped_early: bool,
}

impl OptimisationResult {
    /// The chosen Pareto point.
    #[must_use]
    pub fn chosen_point(&self) -> &ParetoPoint {
        &self.front[self.chosen]
    }
}

/// What the progress callback sees after each generation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Progress {
    /// Generation just finished (0 = initial population).
    pub generation: usize,
    /// Generations of the budget.
    pub generations: usize,
    /// Evaluations so far.
    pub evaluations: usize,
    /// Size of the current feasible front.
    pub front_size: usize,
}

fn stats(s: &Snapshot<'_>) -> GenerationStats {
    let pop = s.population;
    let mut best = [f64::NAN; N_OBJECTIVES];
    let mut sum = [0.0; N_OBJECTIVES];
    let mut feasible = 0;
    for i in (0..pop.len()).filter(|&i| pop.is_feasible(i)) {
        feasible += 1;
        let f = pop.objectives(i);
        for k in 0..N_OBJECTIVES {
            sum[k] += f[k];
            let better = best[k].is_nan() || SENSES[k].sign() * f[k] < SENSES[k].sign() * best[k];
            if better {
                best[k] = f[k];
            }
        }
    }
    let mean = sum.map(|v| {
        if feasible > 0 {
            v / feasible as f64
        } else {
            f64::NAN
        }
    });
    GenerationStats {
        generation: s.generation,
        evaluations: s.evaluations,
        feasible,
        front_size: s.front.len(),
        best,
        mean,
    }
}

fn objectives_of(f: &[f64]) -> [f64; N_OBJECTIVES] {
    std::array::from_fn(|k| f[k])
}

/// Run NSGA-II on the scale factors of stiffnesses `vars` (indices into
/// `chain.stiffnesses()`), calling `progress` after every generation; it returns
/// [`Control::Stop`] to end the run after that generation (Ctrl-C), keeping what is finished.
pub fn optimise<M: KcModel>(
    chain: &Chain<M>,
    vars: &[usize],
    settings: &OptimisationSettings,
    progress: &mut dyn FnMut(&Progress) -> Control,
) -> Result<OptimisationResult, StudyError> {
    settings.validate()?;
    if vars.is_empty() {
        return Err(StudyError::InvalidSetting {
            name: "vars",
            value: "[]".to_owned(),
            allowed: "at least one stiffness".to_owned(),
        });
    }
    let original = chain.objectives(&chain.design_scales())?;
    let problem = BushingProblem::new(
        chain,
        vars.to_vec(),
        settings.lower_bound,
        settings.upper_bound,
        original,
    )
    .with_max_compliance_factor(settings.max_compliance_factor);
    let config = Config {
        population_size: settings.population,
        termination: Termination {
            max_generations: Some(settings.generations),
            ..Termination::default()
        },
        seed: settings.seed,
        parallel: settings.parallel,
        ..Config::default()
    };
    let stride = (settings.population * settings.generations)
        .div_ceil(settings.max_general_points.max(1))
        .max(1);
    let mut history = Vec::with_capacity(settings.generations);
    let mut general = Vec::new();
    let mut observer = |s: &Snapshot<'_>| -> Control {
        history.push(stats(s));
        if s.generation.is_multiple_of(stride) {
            let pop = s.population;
            general.extend(
                (0..pop.len())
                    .filter(|&i| pop.is_feasible(i))
                    .map(|i| objectives_of(pop.objectives(i))),
            );
        }
        progress(&Progress {
            generation: s.generation,
            generations: settings.generations,
            evaluations: s.evaluations,
            front_size: s.front.len(),
        })
    };
    let outcome = optimize_observed(&problem, &config, &mut observer)
        .map_err(|source| StudyError::Optimiser { source })?;
    let pop = &outcome.population;
    let front: Vec<ParetoPoint> = outcome
        .front
        .iter()
        .map(|&i| ParetoPoint {
            x: pop.x(i).to_vec(),
            f: objectives_of(pop.objectives(i)),
        })
        .collect();
    let fronts: Vec<[f64; N_OBJECTIVES]> = front.iter().map(|p| p.f).collect();
    let chosen = choose_solution(&fronts, &original).ok_or(StudyError::NoFeasibleSolution {
        evaluations: outcome.evaluations,
    })?;
    let var_ids: Vec<StiffnessId> = vars
        .iter()
        .map(|&j| chain.stiffnesses()[j].clone())
        .collect();
    let var_names: Vec<String> = var_ids.iter().map(StiffnessId::name).collect();
    let factors_at = |scales: &[f64]| -> Result<[f64; 2], StudyError> {
        compliance_factors(&chain.params(scales)?)
    };
    let compliance_factors = ComplianceFactors {
        original: factors_at(&chain.design_scales())?,
        chosen: factors_at(&chain.scales_with(vars, &front[chosen].x))?,
    };
    let comparison = Comparison::new(&original, &front[chosen].f, &var_names, &front[chosen].x)
        .with_compliance_factors(compliance_factors.original, compliance_factors.chosen);
    Ok(OptimisationResult {
        settings: settings.clone(),
        vars: var_ids,
        var_names,
        original,
        front,
        general,
        history,
        chosen,
        comparison,
        compliance_factors,
        generations_run: outcome.generation + 1,
        evaluations: outcome.evaluations,
        stopped_early: outcome.stop_reason == StopReason::Observer,
    })
}

/// The front as CSV: `x1..xn` (with the stiffness names in a comment-free header
/// `x_<name>`), then `f1..f6`, then `chosen` (1 for the chosen point).
#[must_use]
pub fn pareto_csv(r: &OptimisationResult) -> String {
    use crate::figures::{csv_text, format_number};
    let mut head: Vec<String> = r.var_names.iter().map(|n| format!("x_{n}")).collect();
    head.extend(
        [
            "f1_per_s",
            "f2_deg_per_g",
            "f3_per_s",
            "f4_hz",
            "f5_s",
            "f6_s",
            "chosen",
        ]
        .map(str::to_owned),
    );
    let rows = r.front.iter().enumerate().map(|(k, p)| {
        let mut row: Vec<String> = p.x.iter().map(|&v| format_number(v)).collect();
        row.extend(p.f.iter().map(|&v| format_number(v)));
        row.push(u8::from(k == r.chosen).to_string());
        row
    });
    csv_text(std::iter::once(head).chain(rows))
}

/// The history as CSV: `generation,evaluations,feasible,front_size`, then `best_f1..best_f6`
/// and `mean_f1..mean_f6` (empty when no member was feasible).
#[must_use]
pub fn history_csv(r: &OptimisationResult) -> String {
    use crate::figures::{csv_text, format_number};
    let num = |v: f64| {
        if v.is_finite() {
            format_number(v)
        } else {
            String::new()
        }
    };
    let mut head: Vec<String> = ["generation", "evaluations", "feasible", "front_size"]
        .map(str::to_owned)
        .to_vec();
    head.extend((1..=N_OBJECTIVES).map(|k| format!("best_f{k}")));
    head.extend((1..=N_OBJECTIVES).map(|k| format!("mean_f{k}")));
    let rows = r.history.iter().map(|h| {
        let mut row = vec![
            h.generation.to_string(),
            h.evaluations.to_string(),
            h.feasible.to_string(),
            h.front_size.to_string(),
        ];
        row.extend(h.best.iter().map(|&v| num(v)));
        row.extend(h.mean.iter().map(|&v| num(v)));
        row
    });
    csv_text(std::iter::once(head).chain(rows))
}
