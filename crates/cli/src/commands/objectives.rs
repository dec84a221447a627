//! `kandc objectives`: the six handling objectives f1...f6 (the paper's eq 79 read with its
//! Tables 2-3, `kandc_handling3dof::objectives`; docs/objectives.md in the repository), with
//! ISO 7401's frequency-response values, the understeer gradient and the modes.
//!
//! JSON (default) shape, stable for other tools:
//! `{"vehicle", "speed_kmh", "objectives": [{"id", "name", "value", "unit", "sense"}, ...],
//! "yaw_peak", "iso7401", "understeer", "modes"}`. `--format csv` prints `id,name,value,unit,sense`.

use std::path::PathBuf;

use kandc_handling3dof::objectives::{Iso7401Values, PeakLocation, iso7401_values};
use kandc_handling3dof::steady::{Understeer, understeer};
use kandc_handling3dof::tf::{Mode, modes};
use kandc_handling3dof::{Objectives, StateSpace, objectives};
use serde::Serialize;

use super::frf::{VehicleAtSpeed, kc_note};
use crate::failure::{CmdResult, Failure};
use crate::output::{check_file_target, emit, to_csv, to_json};

/// Output format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum Format {
    /// JSON object (see the module doc).
    Json,
    /// CSV `id,name,value,unit,sense`, one row per objective.
    Csv,
}

/// Options of `kandc objectives`.
#[derive(Debug, clap::Args)]
#[command(after_help = concat!(kc_note!(), "

Examples:
  kandc objectives
  kandc objectives --vehicle my_car.toml --speed 80 --format csv --out objectives.csv"))]
pub(crate) struct Args {
    /// The vehicle and its test speed.
    #[command(flatten)]
    pub(crate) vehicle: VehicleAtSpeed,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Json)]
    pub(crate) format: Format,
    /// Write to this file (atomically) instead of standard output.
    #[arg(long, value_name = "FILE")]
    pub(crate) out: Option<PathBuf>,
}

#[derive(Serialize)]
struct ObjectiveRow {
    id: String,
    name: &'static str,
    value: f64,
    unit: &'static str,
    sense: &'static str,
}

#[derive(Serialize)]
struct Report {
    speed_kmh: f64,
    objectives: Vec<ObjectiveRow>,
    yaw_peak: PeakLocation,
    iso7401: Iso7401Values,
    understeer: Understeer,
    modes: Vec<Mode>,
}

fn rows(o: &Objectives) -> Vec<ObjectiveRow> {
    o.as_array()
        .iter()
        .enumerate()
        .map(|(i, &value)| ObjectiveRow {
            id: format!("f{}", i + 1),
            name: Objectives::NAMES[i],
            value,
            unit: Objectives::UNITS[i],
            sense: if Objectives::MINIMISE[i] {
                "minimise"
            } else {
                "maximise"
            },
        })
        .collect()
}

/// Run `kandc objectives`.
pub(crate) fn run(args: &Args) -> CmdResult {
    if let Some(out) = &args.out {
        check_file_target(out)?;
    }
    let setup = args.vehicle.load()?;
    let p = &setup.params;
    let o = objectives(p).map_err(Failure::compute)?;
    let text = match args.format {
        Format::Csv => to_csv("objectives", &rows(&o))?,
        Format::Json => {
            let ss = StateSpace::new(p).map_err(Failure::compute)?;
            let report = Report {
                speed_kmh: p.speed_m_per_s * 3.6,
                objectives: rows(&o),
                yaw_peak: o.yaw_peak,
                iso7401: iso7401_values(p).map_err(Failure::compute)?,
                understeer: understeer(p).map_err(Failure::compute)?,
                modes: modes(&ss).map_err(Failure::compute)?,
            };
            to_json("objectives", &report)?
        }
    };
    emit(args.out.as_deref(), &text)
}
