//! `kandc study`: the whole study on a vehicle, written into a folder: kinematics and
//! compliance (the K&C coefficients), the objectives, the sensitivity of every bushing
//! stiffness, the NSGA-II optimisation and the original-vs-optimised comparison.
//!
//! Files: every registered figure (`<id>.svg`, `<id>.csv`; Figs 22-41 and `fig_sensitivity`
//! from this run's budget and seed), `vehicle.json` (the resolved vehicle), `table2.csv`,
//! `table3.csv`, `pareto.csv`, `history.csv`, `study.json`, `study.toml` (the study file
//! that reruns the study exactly) and `report.html` (self-contained:
//! a title block with the version, date, command line and the vehicle file's SHA-256
//! (`crate::run_info`; `SOURCE_DATE_EPOCH` fixes the date), figures inline with captions,
//! both tables, the constraints and warnings, the K&C coefficients before and after, the
//! vehicle's data, the settings, results, warnings and the study file).
//!
//! The study is described by a study file (`--config FILE`, default the study crate's
//! default, which `kandc study config-default` prints with its comments). The options
//! override it: `--pop` sets `algorithm.population`, `--gens` `algorithm.generations`,
//! `--seed` `seed`, `--max-compliance-factor` `constraints.max_compliance_factor`, and
//! `--bounds LO:HI` switches the variables to scale factors (`variables.kind = "scale"`)
//! with `variables.scale_bounds = [LO, HI]`.
//!
//! Whole or not at all: everything is computed first, then written as one set
//! (`crate::output`: a new folder appears complete in one rename; an existing folder is
//! swapped for the new set in one atomic exchange, its other files kept). `--out` naming an
//! existing file (not a folder) is bad input (exit 2). Ctrl-C stops the optimisation after
//! the current generation: everything is written from the generations finished, `study.json`
//! starts with `"complete": false` and the stop reason, and the exit code is 130.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use kandc_study::config::{DEFAULT_CONFIG_TOML, StudyConfig, VariableKind};
use kandc_study::figures::{FigureContext, FigureError};
use kandc_study::render::OutputFile;
use kandc_study::study::{StudySettings, full_study_files, run_study};

use super::optimize::{progress_callback, stop_reason};
use crate::bounds::Bounds;
use crate::failure::{CmdResult, Failure};
use crate::limits;
use crate::output::{OutFile, check_folder_target, emit, write_folder};
use crate::vehicle_source::{load_vehicle, vehicle_text};

/// Options of `kandc study`.
#[derive(Debug, clap::Args)]
#[command(
    after_help = "Output: --out DIR gets every figure (SVG and CSV), vehicle.json, table2.csv, \
table3.csv, pareto.csv, history.csv, study.json and report.html, written whole: a new folder \
appears complete in one rename; in an existing one the old set is swapped for the new in one \
atomic exchange, other files kept. Temporary folders of killed runs (.kandc-tmp-<pid>-...) are \
removed by the next run. Ctrl-C stops after the current generation, writes the results of the \
finished generations marked \"complete\": false in study.json, and exits 130.

The study file (--config) describes variables, objectives, constraints, algorithm, budget and \
seed; `kandc study config-default` prints the commented default. --pop, --gens, --seed and \
--max-compliance-factor override its keys; --bounds switches to scale-factor variables with \
those bounds.

Examples:
  kandc study --out results
  kandc study config-default > study.toml
  kandc study --config study.toml --out results
  kandc study --vehicle my_car.toml --pop 40 --gens 20 --seed 3 --out results",
    args_conflicts_with_subcommands = true,
    subcommand_negates_reqs = true
)]
pub(crate) struct Args {
    /// Print the commented default study file instead of running a study.
    #[command(subcommand)]
    pub(crate) action: Option<Action>,
    /// Vehicle file (TOML); default: the embedded reference vehicle.
    #[arg(long, value_name = "FILE")]
    pub(crate) vehicle: Option<PathBuf>,
    /// Folder to write into (created if missing; an existing folder's other files are kept).
    #[arg(long, value_name = "DIR", required = true)]
    pub(crate) out: Option<PathBuf>,
    /// Study file (TOML; `kandc study config-default` prints the default).
    #[arg(long, value_name = "FILE")]
    pub(crate) config: Option<PathBuf>,
    /// Population size, 4 to 10000 (overrides `algorithm.population`; --pop x --gens at
    /// most 10000000 evaluations) [default: 100].
    #[arg(long, value_name = "N", value_parser = limits::study_population)]
    pub(crate) pop: Option<usize>,
    /// Generations, 1 to 100000, the initial population counting as the first (overrides
    /// `algorithm.generations`) [default: 100].
    #[arg(long, value_name = "N", value_parser = limits::generations)]
    pub(crate) gens: Option<usize>,
    /// Seed of the optimisation's random generator, 0 to 2^64-1 (overrides `seed`)
    /// [default: 1].
    #[arg(long, value_name = "N")]
    pub(crate) seed: Option<u64>,
    /// Scale-factor variables with every factor in `LO:HI`, 0 < LO < HI, finite (sets
    /// `variables.kind = "scale"` and `variables.scale_bounds`; without it the study file's
    /// variables, by default bush geometry) [default: 0.08:2.5].
    #[arg(long, value_name = "LO:HI", allow_hyphen_values = true)]
    pub(crate) bounds: Option<Bounds>,
    /// Largest factor A by which compliance may change an axle's effective cornering
    /// stiffness, either way (> 1; `inf` for no limit; overrides
    /// `constraints.max_compliance_factor`) [default: 2].
    #[arg(long, value_name = "F", allow_hyphen_values = true)]
    pub(crate) max_compliance_factor: Option<f64>,
}

/// What `kandc study` does instead of a study.
#[derive(Debug, clap::Subcommand)]
pub(crate) enum Action {
    /// Print the commented default study file (TOML) to standard output.
    ConfigDefault,
}

/// The study file with the options' overrides (module doc), checked.
fn study_config(args: &Args) -> Result<StudyConfig, Failure> {
    let mut config = match &args.config {
        None => StudyConfig::default(),
        Some(path) => {
            let text = std::fs::read_to_string(path).map_err(|e| {
                Failure::input(anyhow::anyhow!(
                    "cannot read the study file {}: {e}",
                    path.display()
                ))
            })?;
            StudyConfig::parse(&text).map_err(|e| {
                Failure::input(anyhow::Error::new(e).context(format!("{}", path.display())))
            })?
        }
    };
    if let Some(p) = args.pop {
        config.algorithm.population = p;
    }
    if let Some(g) = args.gens {
        config.algorithm.generations = g;
    }
    if let Some(s) = args.seed {
        config.seed = s;
    }
    if let Some(b) = args.bounds {
        config.variables.kind = VariableKind::Scale;
        config.variables.scale_bounds = [b.lower, b.upper];
    }
    if let Some(f) = args.max_compliance_factor {
        config.constraints.max_compliance_factor = f;
    }
    limits::check_budget(config.algorithm.population, config.algorithm.generations)?;
    Ok(config)
}

/// Run `kandc study`.
pub(crate) fn run(args: &Args) -> CmdResult {
    if let Some(Action::ConfigDefault) = args.action {
        return emit(None, DEFAULT_CONFIG_TOML);
    }
    let Some(out) = args.out.as_deref() else {
        return Err(Failure::input(anyhow::anyhow!("--out DIR is required")));
    };
    check_folder_target(out)?;
    let config = study_config(args)?;
    let settings: StudySettings = config.settings().map_err(Failure::study)?;
    let text = vehicle_text(args.vehicle.as_deref()).map_err(Failure::input)?;
    let vehicle = load_vehicle(args.vehicle.as_deref()).map_err(Failure::input)?;
    let resolved = vehicle.resolve().map_err(|e| Failure::vehicle(e.into()))?;
    let figure_failure = |e: FigureError| match e {
        FigureError::Vehicle { .. } => Failure::input(e),
        other => Failure::compute(other),
    };
    let ctx = FigureContext::from_resolved(&text, resolved).map_err(figure_failure)?;
    let generations = settings.optimisation.generations;
    let mut progress = progress_callback(generations);
    let mut result = run_study(ctx.chain(), &settings, &mut progress).map_err(Failure::study)?;
    kandc_study::full_vehicle_set::attach(&mut result, ctx.chain(), &ctx.chain().resolved)
        .map_err(Failure::study)?;
    let o = &result.optimisation;
    if let Some(note) = o.constraints.full_vehicle_note() {
        eprintln!("{note}");
    }
    if let Some(note) = o
        .compliance_factors
        .original_note(o.settings.max_compliance_factor)
    {
        eprintln!("{note}");
    }
    let stopped_early = result.optimisation.stopped_early;
    let (generations_run, ctx) = (result.optimisation.generations_run, ctx.with_study(result));
    let run = crate::run_info::run_info(args.vehicle.as_deref())?;
    let files = full_study_files(&ctx, &run).map_err(figure_failure)?;
    write_files(out, &files, stopped_early)?;
    if stopped_early {
        return Err(Failure::Interrupted(format!(
            "stopped after {} of {} generations; wrote the study of them to {}, marked \"complete\": false in study.json",
            generations_run,
            generations,
            out.display()
        )));
    }
    Ok(())
}

/// `study.json` with `"complete"` and `"stop_reason"` first (the rest as the study crate
/// writes it: a pretty-printed object, two-space indent).
fn mark_completion(json: &str, stopped_early: bool) -> String {
    let head = format!(
        "{{\n  \"complete\": {},\n  \"stop_reason\": {},\n",
        !stopped_early,
        serde_json::Value::from(stop_reason(stopped_early))
    );
    match json.strip_prefix("{\n") {
        Some(rest) => head + rest,
        None => json.to_owned(),
    }
}

/// Write `files` into `dir` whole or not at all (module doc), then list them.
fn write_files(dir: &Path, files: &[OutputFile], stopped_early: bool) -> CmdResult {
    let set: Vec<OutFile> = files
        .iter()
        .map(|f| {
            let contents = if f.name == "study.json" {
                mark_completion(&f.contents, stopped_early)
            } else {
                f.contents.clone()
            };
            (f.name.clone(), contents.into_bytes())
        })
        .collect();
    write_folder(dir, &set)?;
    let mut listing = String::new();
    for (name, contents) in &set {
        // Writing into a String cannot fail.
        let _ = writeln!(
            listing,
            "wrote {} ({} bytes)",
            dir.join(name).display(),
            contents.len()
        );
    }
    emit(None, &listing)
}
