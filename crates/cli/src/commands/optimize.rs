//! `kandc optimize`: NSGA-II on scale factors of the most influential bushing stiffnesses
//! (paper eqs 80-81), written into a folder:
//!
//! - `pareto.csv`: the final feasible non-dominated front, `x_<stiffness>...,f1_per_s,...,
//!   f6_s,chosen` (1 on the chosen solution);
//! - `history.csv`: per generation the feasible count, front size, best and mean of f1...f6;
//! - `chosen.json`: the chosen solution (variables, scale factors, objectives, settings);
//! - `table3.csv`: original vs optimised f1...f6 and scale factors, change in per cent.
//!
//! Variables: `--vars a.z,b.tz,...` (`bushing.direction`, as `kandc sensitivity` prints
//! them), or the `--select` most influential stiffnesses, each scale factor within `--bounds
//! LO:HI` (default 0.001:2.5). Each file is written atomically (a
//! temporary file, then renamed), after the run. A progress bar goes to standard error on a
//! terminal; nothing when it is not one. Ctrl-C stops after the current generation and the
//! files hold what is finished.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use kandc_moea::Control;
use kandc_study::optimisation::{
    ComplianceFactors, OptimisationResult, OptimisationSettings, Progress, history_csv, optimise,
    pareto_csv,
};
use kandc_study::sensitivity::{DEFAULT_SELECTED, sensitivity};
use kandc_study::study::{StudySettings, select_vars};
use kandc_vehicle::vehicle_chain;
use serde::Serialize;

use crate::failure::{CmdResult, Failure};
use crate::optimisation_args::OptimisationArgs;
use crate::output::write_files;
use crate::vehicle_source::vehicle_text;

/// Options of `kandc optimize`.
#[derive(Debug, clap::Args)]
pub(crate) struct Args {
    /// Vehicle file (default: the embedded reference sedan).
    #[arg(long, value_name = "FILE")]
    pub(crate) vehicle: Option<PathBuf>,
    /// Stiffnesses to scale, comma-separated `bushing.direction` (default: the most
    /// influential ones by the sensitivity analysis).
    #[arg(long, value_name = "LIST", value_delimiter = ',')]
    pub(crate) vars: Option<Vec<String>>,
    /// How many of the most influential stiffnesses to scale when `--vars` is not given.
    #[arg(long, value_name = "N", default_value_t = DEFAULT_SELECTED)]
    pub(crate) select: usize,
    /// Budget, seed, bounds and compliance limit of the optimisation.
    #[command(flatten)]
    pub(crate) optimisation: OptimisationArgs,
    /// Folder to write into (created if missing).
    #[arg(long, value_name = "DIR")]
    pub(crate) out: PathBuf,
}

/// The chosen solution as `chosen.json` writes it.
#[derive(Serialize)]
pub(crate) struct Chosen<'a> {
    vehicle: &'a str,
    variables: &'a [String],
    scale_factors: &'a [f64],
    objectives: [f64; 6],
    original_objectives: [f64; 6],
    compliance_factors: ComplianceFactors,
    rule: &'static str,
    settings: &'a OptimisationSettings,
    generations_run: usize,
    evaluations: usize,
    stopped_early: bool,
}

impl<'a> Chosen<'a> {
    pub(crate) fn new(vehicle: &'a str, r: &'a OptimisationResult) -> Self {
        let c = r.chosen_point();
        Self {
            vehicle,
            variables: &r.var_names,
            scale_factors: &c.x,
            objectives: c.f,
            original_objectives: r.original,
            compliance_factors: r.compliance_factors,
            rule: "nearest to the ideal point after min-max normalisation of the front (f4 maximised)",
            settings: &r.settings,
            generations_run: r.generations_run,
            evaluations: r.evaluations,
            stopped_early: r.stopped_early,
        }
    }
}

/// A Ctrl-C flag, set by the handler (installed once per process).
pub(crate) fn interrupt_flag() -> Arc<AtomicBool> {
    let flag = Arc::new(AtomicBool::new(false));
    let f = flag.clone();
    // If a handler is already installed (cannot happen in one command run), Ctrl-C keeps its
    // default behaviour, which is still safe: files are only written after the run.
    let _ = ctrlc::set_handler(move || f.store(true, Ordering::SeqCst));
    flag
}

/// A progress callback: an indicatif bar on a terminal (standard error), nothing otherwise;
/// stops the run when `stop` is set.
pub(crate) fn progress_callback(
    generations: usize,
    stop: Arc<AtomicBool>,
) -> impl FnMut(&Progress) -> Control {
    let bar = std::io::stderr().is_terminal().then(|| {
        let b = indicatif::ProgressBar::new(generations as u64);
        if let Ok(style) = indicatif::ProgressStyle::with_template(
            "{elapsed_precise} [{bar:40}] generation {pos}/{len} {msg}",
        ) {
            b.set_style(style);
        }
        b
    });
    move |p: &Progress| {
        if let Some(b) = &bar {
            b.set_position(p.generation as u64 + 1);
            b.set_message(format!(
                "front {} evaluations {}",
                p.front_size, p.evaluations
            ));
            if p.generation + 1 >= p.generations {
                b.finish_and_clear();
            }
        }
        if stop.load(Ordering::SeqCst) {
            if let Some(b) = &bar {
                b.abandon_with_message("interrupted: keeping the finished generations");
            }
            Control::Stop
        } else {
            Control::Continue
        }
    }
}

fn write_all(dir: &Path, vehicle: &str, r: &OptimisationResult) -> anyhow::Result<()> {
    let mut chosen = serde_json::to_string_pretty(&Chosen::new(vehicle, r))?;
    chosen.push('\n');
    let (pareto, history, table3) = (pareto_csv(r), history_csv(r), r.comparison.to_csv());
    write_files(
        dir,
        &[
            ("pareto.csv", pareto.as_bytes()),
            ("history.csv", history.as_bytes()),
            ("chosen.json", chosen.as_bytes()),
            ("table3.csv", table3.as_bytes()),
        ],
    )
}

/// Run `kandc optimize`.
pub(crate) fn run(args: &Args) -> CmdResult {
    let text = vehicle_text(args.vehicle.as_deref()).map_err(Failure::input)?;
    let settings = StudySettings {
        optimisation: args.optimisation.settings(),
        n_selected: args.select,
        vars: args.vars.clone(),
    };
    settings.optimisation.validate().map_err(Failure::input)?;
    let chain = vehicle_chain(&text).map_err(Failure::vehicle)?;
    let table = sensitivity(&chain).map_err(Failure::study)?;
    let vars = select_vars(chain.stiffnesses(), &table, &settings).map_err(Failure::study)?;
    let stop = interrupt_flag();
    let mut progress = progress_callback(args.optimisation.gens, stop);
    let r =
        optimise(&chain, &vars, &settings.optimisation, &mut progress).map_err(Failure::study)?;
    write_all(&args.out, &chain.resolved.vehicle.name, &r).map_err(Failure::compute)?;
    if let Some(note) = r
        .compliance_factors
        .original_note(r.settings.max_compliance_factor)
    {
        eprintln!("{note}");
    }
    if r.stopped_early {
        eprintln!(
            "interrupted after generation {}: wrote the finished generations to {}",
            r.generations_run,
            args.out.display()
        );
    }
    Ok(())
}
