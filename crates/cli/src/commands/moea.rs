//! `kandc moea`: run NSGA-II or NSGA-III on a test problem (ZDT1-3, DTLZ2) and print the final
//! non-dominated front as CSV (`f1,...,fM`, sorted by `f1`), or with `--out DIR` write
//! `front.csv` and the whole history `history.csv` (one row per individual per generation) there.
//!
//! Defaults are the budgets of the reference runs: ZDT (30 variables) and DTLZ2 with up to 3
//! objectives (M + 9 variables): population 100 and 250 generations (25 000 evaluations, the
//! initial population counting as the first generation); DTLZ2 with more objectives: population
//! 200 and 300 generations (60 000 evaluations). The algorithm defaults to NSGA-II up to three
//! objectives and to NSGA-III beyond (NSGA-II's crowding distance loses selection pressure there:
//! on DTLZ2 with 6 objectives its hypervolume is near 0, NSGA-III's 1.53); `--algorithm` chooses
//! either explicitly, and `--truncation` (an NSGA-II option) implies NSGA-II.
//!
//! With `--out DIR` a third file, `run.json`, says whether the run is complete
//! (`{"complete", "stop_reason", "generations", "evaluations"}`): Ctrl-C stops after the
//! current generation, the front and history of the finished generations are written (to
//! the folder or standard output), and the exit code is 130.

use std::path::PathBuf;

use anyhow::anyhow;
use kandc_moea::problems::{Dtlz2, Zdt, ZdtKind};
use kandc_moea::{
    Algorithm, Config, Control, Nsga2Options, Nsga3Options, Outcome, Problem, Snapshot, StopReason,
    Termination, Truncation, optimize_observed,
};
use serde::Serialize;

use crate::failure::{CmdResult, Failure};
use crate::interrupt;
use crate::limits::{self, MAX_HISTORY_VALUES};
use crate::optimisation_args::DEFAULT_SEED;
use crate::output::{check_folder_target, csv_records, emit, to_json, write_folder};

/// Test problem.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum ProblemName {
    /// ZDT1, convex front.
    Zdt1,
    /// ZDT2, concave front.
    Zdt2,
    /// ZDT3, disconnected front.
    Zdt3,
    /// DTLZ2, spherical front, any number of objectives.
    Dtlz2,
}

/// Algorithm.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum AlgorithmName {
    /// NSGA-II (Deb et al. 2002).
    Nsga2,
    /// NSGA-III (Deb & Jain 2014).
    Nsga3,
}

/// NSGA-II truncation of the last front.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum TruncationName {
    /// One-shot crowding distance (Deb et al. 2002).
    Crowding,
    /// Iterative crowding distance (Kukkonen & Deb 2006).
    Iterative,
}

/// Options of `kandc moea`.
#[derive(Debug, clap::Args)]
#[command(
    after_help = "Limits: --pop x --gens (or --evals) at most 10000000 evaluations; with \
--out, the kept history at most 100000000 numbers (evaluations x (variables + objectives)).

Examples:
  kandc moea --problem zdt1 --pop 100 --gens 250
  kandc moea --problem dtlz2 --objectives 6 --seed 3 --out dtlz2_run"
)]
pub(crate) struct Args {
    /// Test problem.
    #[arg(long, value_enum)]
    problem: ProblemName,
    /// Algorithm (default: nsga2 up to three objectives, nsga3 beyond; nsga2 with --truncation).
    #[arg(long, value_enum)]
    algorithm: Option<AlgorithmName>,
    /// Number of objectives, 2 to 10 (DTLZ2 only; default 3; ZDT has 2).
    #[arg(long, value_name = "M", value_parser = limits::objectives)]
    objectives: Option<usize>,
    /// Number of variables, 2 to 1000 (default 30 for ZDT, M + 9 for DTLZ2; DTLZ2 needs at
    /// least M).
    #[arg(long, value_name = "N", value_parser = limits::vars)]
    vars: Option<usize>,
    /// Population size, 2 to 10000 (default 100, or 200 for DTLZ2 with more than 3
    /// objectives).
    #[arg(long, value_name = "N", value_parser = limits::moea_population)]
    pop: Option<usize>,
    /// Number of generations, 1 to 100000, the initial population included (default 250, or
    /// 300 beyond 3 objectives).
    #[arg(long, value_name = "N", value_parser = limits::generations, conflicts_with = "evals")]
    gens: Option<usize>,
    /// Number of evaluations instead of generations, from the population size to 10000000.
    #[arg(long, value_name = "N", value_parser = limits::evaluations)]
    evals: Option<usize>,
    /// Seed of the random generator, 0 to 2^64-1 (the same default in every command).
    #[arg(long, value_name = "N", default_value_t = DEFAULT_SEED)]
    seed: u64,
    /// NSGA-II truncation of the last front (default: the library's).
    #[arg(long, value_enum)]
    truncation: Option<TruncationName>,
    /// Folder for front.csv, history.csv and run.json (created if missing; an existing
    /// folder's other files are kept; written whole) instead of standard output.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
}

/// `run.json`: whether the run is complete.
#[derive(Serialize)]
struct RunInfo {
    complete: bool,
    stop_reason: &'static str,
    generations: usize,
    evaluations: usize,
}

/// Run `kandc moea`.
pub(crate) fn run(args: &Args) -> CmdResult {
    if let Some(dir) = &args.out {
        check_folder_target(dir)?;
    }
    let m = match (args.problem, args.objectives) {
        (ProblemName::Dtlz2, None) => 3,
        (ProblemName::Dtlz2, Some(m)) if m < 2 => {
            return Err(Failure::input(anyhow!(
                "--objectives must be at least 2 (got {m})"
            )));
        }
        (ProblemName::Dtlz2, Some(m)) => m,
        (_, None | Some(2)) => 2,
        (_, Some(m)) => {
            return Err(Failure::input(anyhow!(
                "ZDT problems have 2 objectives (got --objectives {m})"
            )));
        }
    };
    let many = m > 3;
    let config = config(args, many)?;
    let n_vars = match args.problem {
        ProblemName::Dtlz2 => args.vars.unwrap_or(m + 9),
        _ => args.vars.unwrap_or(30),
    };
    if args.out.is_some() {
        let budget = budget(&config);
        let values = budget.saturating_mul(n_vars + m);
        if values > MAX_HISTORY_VALUES {
            return Err(Failure::input(anyhow!(
                "--out keeps the whole history: {budget} evaluations x {} numbers = {values}, more than {MAX_HISTORY_VALUES}; use fewer --gens/--evals or a smaller --pop",
                n_vars + m
            )));
        }
    }
    let outcome = match args.problem {
        ProblemName::Dtlz2 => {
            if n_vars < m {
                return Err(Failure::input(anyhow!(
                    "DTLZ2 with {m} objectives needs at least {m} variables (got --vars {n_vars})"
                )));
            }
            solve(
                &Dtlz2 {
                    n_objectives: m,
                    n_vars,
                },
                &config,
            )?
        }
        zdt => {
            let kind = match zdt {
                ProblemName::Zdt1 => ZdtKind::Zdt1,
                ProblemName::Zdt2 => ZdtKind::Zdt2,
                _ => ZdtKind::Zdt3,
            };
            solve(&Zdt { kind, n_vars }, &config)?
        }
    };
    write_outcome(args, &outcome)
}

/// Write the front (and with `--out` the history and `run.json`); Ctrl-C is reported after.
fn write_outcome(args: &Args, outcome: &Outcome) -> CmdResult {
    let front = front_csv(outcome)?;
    let interrupted = outcome.stop_reason == StopReason::Observer;
    match &args.out {
        None => emit(None, &front)?,
        Some(dir) => {
            let info = RunInfo {
                complete: !interrupted,
                stop_reason: match outcome.stop_reason {
                    StopReason::Observer => {
                        "interrupted (Ctrl-C): the generations finished before it"
                    }
                    StopReason::MaxEvaluations => "the evaluation budget",
                    _ => "the generation budget",
                },
                generations: outcome.generation + 1,
                evaluations: outcome.evaluations,
            };
            let files = [
                ("front.csv".to_owned(), front.into_bytes()),
                ("history.csv".to_owned(), history_csv(outcome)?.into_bytes()),
                (
                    "run.json".to_owned(),
                    to_json("run.json", &info)?.into_bytes(),
                ),
            ];
            write_folder(dir, &files)?;
        }
    }
    if interrupted {
        return Err(Failure::Interrupted(format!(
            "stopped after {} generations ({} evaluations); wrote their final front{}",
            outcome.generation + 1,
            outcome.evaluations,
            if args.out.is_some() {
                ", history and run.json (\"complete\": false)"
            } else {
                ""
            }
        )));
    }
    Ok(())
}

/// The run's evaluation budget: the smaller of generations x population and the evaluations.
fn budget(config: &Config) -> usize {
    let t = &config.termination;
    [
        t.max_generations
            .map(|g| g.saturating_mul(config.population_size)),
        t.max_evaluations,
    ]
    .into_iter()
    .flatten()
    .min()
    .unwrap_or(0)
}

fn config(args: &Args, many: bool) -> Result<Config, Failure> {
    let pop = args.pop.unwrap_or(if many { 200 } else { 100 });
    let termination = match (args.gens, args.evals) {
        (_, Some(e)) => {
            if e < pop {
                return Err(Failure::input(anyhow!(
                    "--evals {e} is smaller than the population {pop}"
                )));
            }
            Termination {
                max_evaluations: Some(e),
                ..Termination::default()
            }
        }
        (g, None) => {
            let g = g.unwrap_or(if many { 300 } else { 250 });
            limits::check_budget(pop, g)?;
            Termination {
                max_generations: Some(g),
                ..Termination::default()
            }
        }
    };
    let chosen = args
        .algorithm
        .unwrap_or(if many && args.truncation.is_none() {
            AlgorithmName::Nsga3
        } else {
            AlgorithmName::Nsga2
        });
    let algorithm = match chosen {
        AlgorithmName::Nsga2 => {
            let truncation = match args.truncation {
                None => Truncation::default(),
                Some(TruncationName::Crowding) => Truncation::Crowding,
                Some(TruncationName::Iterative) => Truncation::IterativeCrowding,
            };
            Algorithm::Nsga2(Nsga2Options { truncation })
        }
        AlgorithmName::Nsga3 => {
            if args.truncation.is_some() {
                return Err(Failure::input(anyhow!(
                    "--truncation applies to nsga2 only"
                )));
            }
            Algorithm::Nsga3(Nsga3Options::default())
        }
    };
    Ok(Config {
        algorithm,
        population_size: pop,
        termination,
        seed: args.seed,
        keep_history: args.out.is_some(),
        // A test problem evaluates in about 0.1 us, far below the cost of handing a batch to
        // rayon's workers (which also spin while they wait): serial evaluation is faster here.
        // The results are identical either way.
        parallel: false,
        ..Config::default()
    })
}

fn solve<P: Problem>(problem: &P, config: &Config) -> Result<Outcome, Failure> {
    interrupt::stop_at_generation();
    let mut observer = |s: &Snapshot<'_>| {
        if interrupt::interrupted_at(s.generation) {
            Control::Stop
        } else {
            Control::Continue
        }
    };
    optimize_observed(problem, config, &mut observer).map_err(|e| match e {
        kandc_moea::Error::NonFiniteObjective { .. }
        | kandc_moea::Error::NonFiniteConstraint { .. } => Failure::compute(e),
        other => Failure::input(other),
    })
}

/// `prefix1, prefix2, ..., prefixN`.
fn header(prefix: &str, n: usize) -> impl Iterator<Item = String> + '_ {
    (1..=n).map(move |k| format!("{prefix}{k}"))
}

/// A number as the CSVs write it: shortest round-trip decimal, no `-0`.
fn num(v: f64) -> String {
    format!("{}", v + 0.0)
}

/// The final front, one row per member, sorted by f1 (then f2, ...).
fn front_csv(outcome: &Outcome) -> Result<String, Failure> {
    let pop = &outcome.population;
    let m = pop.n_objectives();
    let mut idx = outcome.front.clone();
    idx.sort_by(|&a, &b| {
        let (fa, fb) = (pop.objectives(a), pop.objectives(b));
        fa.iter()
            .zip(fb)
            .map(|(x, y)| x.total_cmp(y))
            .find(|o| o.is_ne())
            .unwrap_or(a.cmp(&b))
    });
    let rows = idx.into_iter().map(|i| {
        pop.objectives(i)
            .iter()
            .map(|&v| num(v))
            .collect::<Vec<_>>()
    });
    csv_records(
        "front.csv",
        std::iter::once(header("f", m).collect::<Vec<_>>()).chain(rows),
    )
}

/// Every generation: `generation,evaluations,individual,rank,x1..xn,f1..fM`.
fn history_csv(outcome: &Outcome) -> Result<String, Failure> {
    let pop = &outcome.population;
    let (n, m) = (pop.n_vars(), pop.n_objectives());
    let head: Vec<String> = ["generation", "evaluations", "individual", "rank"]
        .into_iter()
        .map(str::to_owned)
        .chain(header("x", n))
        .chain(header("f", m))
        .collect();
    let rows = outcome.history.iter().flat_map(|g| {
        (0..g.population.len()).map(move |i| {
            [
                g.generation.to_string(),
                g.evaluations.to_string(),
                i.to_string(),
                g.population.rank(i).to_string(),
            ]
            .into_iter()
            .chain(g.population.x(i).iter().map(|&v| num(v)))
            .chain(g.population.objectives(i).iter().map(|&v| num(v)))
            .collect::<Vec<_>>()
        })
    });
    csv_records("history.csv", std::iter::once(head).chain(rows))
}
