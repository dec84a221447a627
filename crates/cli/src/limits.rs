//! Upper (and lower) limits of every count option, the same in every command that shares the
//! option, as clap value parsers (a value outside is bad input, exit 2, naming the option).
//!
//! The optimiser's limits are the library's own ([`kandc_moea::MAX_POPULATION_SIZE`],
//! [`kandc_moea::MAX_GENERATIONS`], [`kandc_moea::MAX_EVALUATIONS`]); the others belong to the
//! command line. Chosen so that a run stays within minutes and a few GB on a small machine.

use kandc_moea::{MAX_EVALUATIONS, MAX_GENERATIONS, MAX_POPULATION_SIZE};
use kandc_study::optimisation::MIN_POPULATION;

/// `kandc moea --objectives`: 2 to 10 (NSGA-III's reference directions, and the
/// many-objective test problems, are meant for up to about 10).
pub(crate) const MAX_OBJECTIVES: usize = 10;

/// `kandc moea --vars`: at most 1000 decision variables.
pub(crate) const MAX_VARS: usize = 1_000;

/// `--select` of `kandc sensitivity` and `kandc optimize`: 1 to 100 stiffnesses (beyond the
/// vehicle's own count, all of them are selected).
pub(crate) const MAX_SELECT: usize = 100;

/// `kandc moea --out`: at most this many numbers in the kept history (evaluations times
/// variables plus objectives): 800 MB in memory, about 2 GB of `history.csv`.
pub(crate) const MAX_HISTORY_VALUES: usize = 100_000_000;

/// A whole number `lo <= n <= hi`.
fn count(s: &str, lo: usize, hi: usize) -> Result<usize, String> {
    let n: usize = s
        .trim()
        .parse()
        .map_err(|_| format!("`{s}` is not a whole number from {lo} to {hi}"))?;
    if n < lo {
        return Err(format!("{n} is below the smallest allowed, {lo}"));
    }
    if n > hi {
        return Err(format!("{n} is above the largest allowed, {hi}"));
    }
    Ok(n)
}

/// `--pop` of `optimize` and `study`.
pub(crate) fn study_population(s: &str) -> Result<usize, String> {
    count(s, MIN_POPULATION, MAX_POPULATION_SIZE)
}

/// `--pop` of `moea`.
pub(crate) fn moea_population(s: &str) -> Result<usize, String> {
    count(s, 2, MAX_POPULATION_SIZE)
}

/// `--gens` of `optimize`, `study` and `moea`.
pub(crate) fn generations(s: &str) -> Result<usize, String> {
    count(s, 1, MAX_GENERATIONS)
}

/// `--evals` of `moea`.
pub(crate) fn evaluations(s: &str) -> Result<usize, String> {
    count(s, 2, MAX_EVALUATIONS)
}

/// `--objectives` of `moea`.
pub(crate) fn objectives(s: &str) -> Result<usize, String> {
    count(s, 2, MAX_OBJECTIVES)
}

/// `--vars` of `moea`.
pub(crate) fn vars(s: &str) -> Result<usize, String> {
    count(s, 2, MAX_VARS)
}

/// `--select` of `sensitivity` and `optimize`.
pub(crate) fn select(s: &str) -> Result<usize, String> {
    count(s, 1, MAX_SELECT)
}

/// The evaluation budget `--pop` x `--gens` must stay within [`MAX_EVALUATIONS`].
pub(crate) fn check_budget(pop: usize, gens: usize) -> Result<(), crate::failure::Failure> {
    let n = pop.saturating_mul(gens);
    if n > MAX_EVALUATIONS {
        return Err(crate::failure::Failure::input(anyhow::anyhow!(
            "--pop {pop} x --gens {gens} = {n} evaluations is not allowed: at most {MAX_EVALUATIONS}"
        )));
    }
    Ok(())
}

// The help texts spell the limits out; keep them in step.
const _: () = assert!(
    MAX_POPULATION_SIZE == 10_000
        && MAX_GENERATIONS == 100_000
        && MAX_EVALUATIONS == 10_000_000
        && MIN_POPULATION == 4
        && MAX_OBJECTIVES == 10
        && MAX_VARS == 1_000
        && MAX_SELECT == 100
);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_are_refused_outside_their_limits() {
        assert_eq!(study_population("10000"), Ok(10_000));
        assert!(
            study_population("10000000")
                .unwrap_err()
                .contains("largest allowed, 10000")
        );
        assert!(
            study_population("3")
                .unwrap_err()
                .contains("smallest allowed, 4")
        );
        assert_eq!(moea_population("2"), Ok(2));
        assert!(generations("100000000").is_err());
        assert!(generations("0").is_err());
        assert!(select("0").unwrap_err().contains("smallest allowed, 1"));
        assert!(
            evaluations("-5")
                .unwrap_err()
                .contains("not a whole number")
        );
        assert!(check_budget(10_000, 1_000).is_ok());
        assert!(check_budget(10_000, 1_001).is_err());
    }
}
