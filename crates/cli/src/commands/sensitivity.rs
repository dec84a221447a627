//! `kandc sensitivity`: the elasticity `(df/f)/(dk/k)` of each handling objective f1...f6 to
//! every bushing stiffness of the vehicle (paper Table 2), most influential first.
//!
//! The elasticities come from the compliance crate's analytic derivatives of the K&C
//! coefficients chained through the handling model (`kandc_study::sensitivity`). Influence =
//! the largest |elasticity| over the six objectives; ties by name; the `--select` most
//! influential are marked `selected` (the optimisation's default variables).
//!
//! CSV (default): `rank,stiffness,axle,bushing,direction,design_value,unit,e_f1,...,e_f6,
//! influence,selected`. JSON: `{"vehicle", "objectives": [f1..f6], "selected": [names],
//! "rows": [{"stiffness", "name", "design_value", "elasticity", "influence"}, ...]}`.

use std::path::PathBuf;

use kandc_study::sensitivity::{DEFAULT_SELECTED, StiffnessSensitivity, sensitivity};
use kandc_study::study::table2_csv;
use kandc_vehicle::chain_of;
use serde::Serialize;

use crate::failure::{CmdResult, Failure};
use crate::limits;
use crate::output::{check_csv, check_file_target, emit, to_json};
use crate::vehicle_source::load_vehicle;

/// Output format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum Format {
    /// CSV, one row per stiffness.
    Csv,
    /// JSON object (see the module doc).
    Json,
}

/// Options of `kandc sensitivity`.
#[derive(Debug, clap::Args)]
#[command(after_help = "Examples:
  kandc sensitivity
  kandc sensitivity --vehicle my_car.toml --select 8 --format json --out sensitivity.json")]
pub(crate) struct Args {
    /// Vehicle file (default: the embedded reference sedan).
    #[arg(long, value_name = "FILE")]
    pub(crate) vehicle: Option<PathBuf>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Csv)]
    pub(crate) format: Format,
    /// How many of the most influential stiffnesses to mark as selected, 1 to 100 (beyond the
    /// vehicle's count, all of them).
    #[arg(long, value_name = "N", value_parser = limits::select, default_value_t = DEFAULT_SELECTED)]
    pub(crate) select: usize,
    /// Write to this file (atomically) instead of standard output.
    #[arg(long, value_name = "FILE")]
    pub(crate) out: Option<PathBuf>,
}

#[derive(Serialize)]
struct Report<'a> {
    vehicle: &'a str,
    objectives: [f64; 6],
    selected: Vec<String>,
    rows: &'a [StiffnessSensitivity],
}

/// Run `kandc sensitivity`.
pub(crate) fn run(args: &Args) -> CmdResult {
    if let Some(out) = &args.out {
        check_file_target(out)?;
    }
    let vehicle = load_vehicle(args.vehicle.as_deref()).map_err(Failure::input)?;
    let resolved = vehicle.resolve().map_err(|e| Failure::vehicle(e.into()))?;
    let chain = chain_of(resolved).map_err(Failure::vehicle)?;
    let table = sensitivity(&chain).map_err(Failure::study)?;
    let selected = table.most_influential(args.select);
    let out = match args.format {
        Format::Csv => {
            let csv = table2_csv(&table, &selected);
            check_csv("sensitivity", &csv)?;
            csv
        }
        Format::Json => {
            let report = Report {
                vehicle: &chain.resolved.vehicle.name,
                objectives: table.objectives,
                selected: selected
                    .iter()
                    .map(kandc_vehicle::StiffnessId::name)
                    .collect(),
                rows: &table.rows,
            };
            to_json("sensitivity", &report)?
        }
    };
    emit(args.out.as_deref(), &out)
}
