//! `kandc study`: the whole study on a vehicle, written into a folder: kinematics and
//! compliance (the K&C coefficients), the objectives, the sensitivity of every bushing
//! stiffness, the NSGA-II optimisation and the original-vs-optimised comparison.
//!
//! Files: every registered figure (`<id>.svg`, `<id>.csv`; Figs 22-41 and `fig_sensitivity`
//! from this run's budget and seed), `vehicle.json` (the resolved vehicle), `table2.csv`,
//! `table3.csv`, `pareto.csv`, `history.csv`, `study.json` and `report.html` (self-contained:
//! figures inline, both tables, the vehicle's data, the settings and seed).
//!
//! Whole or not at all: everything is computed first. A folder that does not exist yet is
//! written as a temporary folder beside it and renamed into place in one step. Into a folder
//! that exists, the files are written one by one, each atomically (a temporary file, then
//! renamed over any old one); other files in it are left alone. Nothing of the user's is ever
//! deleted. `--out` naming an existing file (not a folder) is bad input (exit 2).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::Context;
use kandc_study::figures::{FigureContext, FigureError};
use kandc_study::render::OutputFile;
use kandc_study::study::{StudySettings, full_study_files, run_study};

use super::optimize::{interrupt_flag, progress_callback};
use crate::failure::{CmdResult, Failure};
use crate::optimisation_args::OptimisationArgs;
use crate::output::{emit, write_atomic};
use crate::vehicle_source::vehicle_text;

/// Options of `kandc study`.
#[derive(Debug, clap::Args)]
pub(crate) struct Args {
    /// Vehicle file (TOML); default: the embedded reference vehicle.
    #[arg(long, value_name = "FILE")]
    pub(crate) vehicle: Option<PathBuf>,
    /// Folder to write into (created if missing; files in an existing one are replaced one by
    /// one, whole).
    #[arg(long, value_name = "DIR")]
    pub(crate) out: PathBuf,
    /// Budget, seed, bounds and compliance limit of the optimisation.
    #[command(flatten)]
    pub(crate) optimisation: OptimisationArgs,
}

/// Run `kandc study`.
pub(crate) fn run(args: &Args) -> CmdResult {
    if args.out.exists() && !args.out.is_dir() {
        return Err(Failure::input(anyhow::anyhow!(
            "--out {} exists and is not a folder",
            args.out.display()
        )));
    }
    let text = vehicle_text(args.vehicle.as_deref()).map_err(Failure::input)?;
    let settings = StudySettings {
        optimisation: args.optimisation.settings(),
        ..StudySettings::default()
    };
    settings.optimisation.validate().map_err(Failure::input)?;
    let stop = interrupt_flag();
    let mut progress = progress_callback(args.optimisation.gens, stop);
    let figure_failure = |e: FigureError| match e {
        FigureError::Vehicle { .. } => Failure::input(e),
        other => Failure::compute(other),
    };
    let ctx = FigureContext::new(&text).map_err(figure_failure)?;
    let result = run_study(ctx.chain(), &settings, &mut progress).map_err(Failure::study)?;
    let o = &result.optimisation;
    if let Some(note) = o
        .compliance_factors
        .original_note(o.settings.max_compliance_factor)
    {
        eprintln!("{note}");
    }
    if result.optimisation.stopped_early {
        eprintln!(
            "interrupted after generation {}: writing the finished generations",
            result.optimisation.generations_run
        );
    }
    let ctx = ctx.with_study(result);
    let files = full_study_files(&ctx).map_err(figure_failure)?;
    write_files(&args.out, &files).map_err(Failure::compute)?;
    Ok(())
}

/// Write `files` into `dir` whole or not at all (module doc), then list them.
fn write_files(dir: &Path, files: &[OutputFile]) -> anyhow::Result<()> {
    if dir.is_dir() {
        for file in files {
            write_atomic(&dir.join(&file.name), file.contents.as_bytes())?;
        }
    } else {
        let parent = match dir.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        std::fs::create_dir_all(&parent)
            .with_context(|| format!("cannot create {}", parent.display()))?;
        let tmp = tempfile::Builder::new()
            .prefix(".kandc-study-")
            .tempdir_in(&parent)
            .with_context(|| format!("cannot create a temporary folder in {}", parent.display()))?;
        for file in files {
            let path = tmp.path().join(&file.name);
            std::fs::write(&path, file.contents.as_bytes())
                .with_context(|| format!("cannot write {}", path.display()))?;
        }
        // One rename puts the complete folder in place; on failure the temporary folder (ours)
        // is removed when `tmp` is dropped.
        std::fs::rename(tmp.path(), dir)
            .with_context(|| format!("cannot move the results into {}", dir.display()))?;
        // The folder now lives at `dir`: keep it (do not let `tmp` delete it).
        let _ = tmp.keep();
    }
    let mut listing = String::new();
    for file in files {
        // Writing into a String cannot fail.
        let _ = writeln!(
            listing,
            "wrote {} ({} bytes)",
            dir.join(&file.name).display(),
            file.contents.len()
        );
    }
    emit(None, &listing)
}
