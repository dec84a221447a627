//! Settings of a run.

use crate::Error;
use crate::operators::{PolynomialMutation, Sbx};

/// Which algorithm selects the survivors.
#[derive(Debug, Clone, PartialEq)]
pub enum Algorithm {
    /// NSGA-II (Deb et al. 2002): rank, then crowding distance.
    Nsga2(Nsga2Options),
    /// NSGA-III (Deb & Jain 2014): rank, then niching on reference directions.
    Nsga3(Nsga3Options),
}

impl Default for Algorithm {
    fn default() -> Self {
        Self::Nsga2(Nsga2Options::default())
    }
}

/// How NSGA-II cuts the last front that does not fit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Truncation {
    /// Deb et al. (2002): crowding distance computed once, most isolated kept.
    Crowding,
    /// Kukkonen & Deb (2006): the most crowded member is removed one at a time and its
    /// neighbours' distances recomputed; a more even final front. The default: on the reference
    /// budgets it lifts the median hypervolume of ZDT1 from 0.8696 to 0.8708 and of DTLZ2 with
    /// three objectives from 0.700 to 0.708 (README), at no measurable cost in time. Everything
    /// else is as Deb et al. (2002).
    #[default]
    IterativeCrowding,
}

/// NSGA-II settings.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Nsga2Options {
    /// Truncation of the last front.
    pub truncation: Truncation,
}

/// NSGA-III settings.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Nsga3Options {
    /// Reference directions, row-major (`n_objectives` per direction, on the unit simplex).
    /// `None`: [`crate::reference_directions::default_directions`] for the population size.
    pub reference_directions: Option<Vec<f64>>,
}

/// When to stop. Several criteria may be set; the first reached stops the run. The observer can
/// also stop it ([`crate::Control::Stop`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Termination {
    /// Number of generations, the initial population counting as the first (so
    /// `max_generations = 250` with a population of 100 is 25 000 evaluations).
    pub max_generations: Option<usize>,
    /// Number of evaluations; the last generation is shortened to fit the budget exactly.
    pub max_evaluations: Option<usize>,
    /// Stop when the first front has stopped improving.
    pub stall: Option<Stall>,
}

/// Stalled-improvement criterion: stop when the hypervolume of the feasible first front, in
/// objectives normalised by the ranges of the first population with a feasible point (reference
/// point 1.1 in each normalised objective), has grown by at most `tolerance` (relative) over the
/// last `generations` generations. The hypervolume is exact up to three objectives and, beyond,
/// a Monte Carlo estimate on a fixed sample set (so that successive values are comparable).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stall {
    /// Window length in generations (at least 1).
    pub generations: usize,
    /// Relative improvement below which the run is stalled (e.g. 1e-4).
    pub tolerance: f64,
}

/// Largest population size [`Config::validate`] accepts. One generation's non-dominated sort
/// costs O(M N^2) comparisons (Deb et al. 2002, section III-A): at N = 10 000 that is 10^8 per
/// objective, about a tenth of a second, and the population's arrays stay in megabytes.
pub const MAX_POPULATION_SIZE: usize = 10_000;

/// Largest number of generations [`Config::validate`] accepts (the initial population counts).
pub const MAX_GENERATIONS: usize = 100_000;

/// Largest evaluation budget [`Config::validate`] accepts: the smaller of `max_generations`
/// times the population and `max_evaluations`, whichever are set. Ten million evaluations of a
/// 90 us objective are 15 minutes of one core; a kept history of them (30 variables, 2
/// objectives) 2.5 GB.
pub const MAX_EVALUATIONS: usize = 10_000_000;

/// Settings of a run. `Config::default()` is NSGA-II (with iterative crowding truncation, see
/// [`Truncation`]) with the operators of Deb et al. (2002) as used in the reference runs (SBX eta 15, p 0.9 per pair and 0.5 per variable; polynomial
/// mutation eta 20, 1/n per variable), population 100, 250 generations, seed 0.
#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    /// Algorithm.
    pub algorithm: Algorithm,
    /// Population size N (at least 2; any value, odd included).
    pub population_size: usize,
    /// Crossover.
    pub crossover: Sbx,
    /// Mutation.
    pub mutation: PolynomialMutation,
    /// Stopping rules.
    pub termination: Termination,
    /// Seed of the `ChaCha8` generator that makes every random draw.
    pub seed: u64,
    /// Keep every generation's population in [`crate::Outcome::history`].
    pub keep_history: bool,
    /// Evaluate populations in parallel with rayon (results do not depend on it).
    pub parallel: bool,
    /// Re-mate instead of keeping a child whose variables equal exactly those of a current
    /// parent or of an earlier child of the same generation (as pymoo does): such a child costs
    /// an evaluation and adds nothing. At most `4 N` extra matings per generation, after which
    /// duplicates are accepted.
    pub eliminate_duplicates: bool,
}

impl Default for Config {
    fn default() -> Self {
        Self {
            algorithm: Algorithm::default(),
            population_size: 100,
            crossover: Sbx::default(),
            mutation: PolynomialMutation::default(),
            termination: Termination {
                max_generations: Some(250),
                max_evaluations: None,
                stall: None,
            },
            seed: 0,
            keep_history: false,
            parallel: true,
            eliminate_duplicates: true,
        }
    }
}

/// A count as the `f64` of [`Error::InvalidParameter`] (exact below 2^53, the counts checked).
#[allow(clippy::cast_precision_loss)]
fn count(n: usize) -> f64 {
    n as f64
}

// The messages above spell the limits out; keep them in step.
const _: () = assert!(
    MAX_POPULATION_SIZE == 10_000 && MAX_GENERATIONS == 100_000 && MAX_EVALUATIONS == 10_000_000
);

fn probability(name: &'static str, v: f64) -> Result<(), Error> {
    if (0.0..=1.0).contains(&v) {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name,
            value: v,
            expected: "a probability in [0, 1]",
        })
    }
}

fn eta(name: &'static str, v: f64) -> Result<(), Error> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name,
            value: v,
            expected: "a finite distribution index >= 0",
        })
    }
}

impl Config {
    /// Check the settings (problem-independent part).
    pub fn validate(&self) -> Result<(), Error> {
        if self.population_size < 2 {
            return Err(Error::PopulationTooSmall {
                population_size: self.population_size,
                min: 2,
            });
        }
        if self.population_size > MAX_POPULATION_SIZE {
            return Err(Error::InvalidParameter {
                name: "population_size",
                value: count(self.population_size),
                expected: "at most 10000 (MAX_POPULATION_SIZE)",
            });
        }
        probability("crossover.probability", self.crossover.probability)?;
        probability(
            "crossover.per_variable_probability",
            self.crossover.per_variable_probability,
        )?;
        eta("crossover.eta", self.crossover.eta)?;
        if let Some(p) = self.mutation.per_variable_probability {
            probability("mutation.per_variable_probability", p)?;
        }
        eta("mutation.eta", self.mutation.eta)?;
        let t = &self.termination;
        if t.max_generations.is_none() && t.max_evaluations.is_none() && t.stall.is_none() {
            return Err(Error::NoTermination);
        }
        if let Some(g) = t.max_generations
            && g == 0
        {
            return Err(Error::InvalidParameter {
                name: "termination.max_generations",
                value: 0.0,
                expected: "at least 1 (the initial population)",
            });
        }
        if let Some(g) = t.max_generations
            && g > MAX_GENERATIONS
        {
            return Err(Error::InvalidParameter {
                name: "termination.max_generations",
                value: count(g),
                expected: "at most 100000 (MAX_GENERATIONS)",
            });
        }
        let budget = [
            t.max_generations
                .map(|g| g.saturating_mul(self.population_size)),
            t.max_evaluations,
        ]
        .into_iter()
        .flatten()
        .min();
        if let Some(b) = budget
            && b > MAX_EVALUATIONS
        {
            return Err(Error::InvalidParameter {
                name: "termination",
                value: count(b),
                expected: "an evaluation budget (generations x population, or max_evaluations) of at most 10000000 (MAX_EVALUATIONS)",
            });
        }
        if let Some(e) = t.max_evaluations
            && e < self.population_size
        {
            return Err(Error::BudgetTooSmall {
                max_evaluations: e,
                population_size: self.population_size,
            });
        }
        if let Some(s) = t.stall {
            if s.generations == 0 {
                return Err(Error::InvalidParameter {
                    name: "termination.stall.generations",
                    value: 0.0,
                    expected: "at least 1",
                });
            }
            if !(s.tolerance.is_finite() && s.tolerance >= 0.0) {
                return Err(Error::InvalidParameter {
                    name: "termination.stall.tolerance",
                    value: s.tolerance,
                    expected: "a finite value >= 0",
                });
            }
        }
        Ok(())
    }
}
