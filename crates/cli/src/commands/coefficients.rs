//! `kandc coefficients`: both axles' K&C coefficients at the design state (roll stiffness,
//! roll-centre height, roll steer and camber, lateral-force and aligning-torque compliance
//! steer and camber, longitudinal compliance toe, wheel rate), by `kandc_compliance`.
//! Units and signs are those of `kandc_kinematics::AxleKc`.

use std::fmt::Write as _;
use std::path::PathBuf;

use anyhow::anyhow;

use kandc_compliance::coefficients::axle_coefficients;
use kandc_kinematics::AxleKc;
use kandc_vehicle::Axle;
use kandc_vehicle::suspension::axle_model;

use crate::failure::{CmdResult, Failure};
use crate::output::{check_file_target, csv_records, emit, to_json};

/// Output format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum Format {
    /// A table for people: one coefficient per line, both axles.
    Table,
    /// CSV: one row per axle, one column per coefficient (SI units in the names).
    Csv,
    /// JSON: `{"front": {...}, "rear": {...}}`.
    Json,
}

/// Options of `kandc coefficients`.
#[derive(Debug, clap::Args)]
#[command(after_help = "Examples:
  kandc coefficients
  kandc coefficients --vehicle my_car.toml --format csv --out coefficients.csv")]
pub(crate) struct Args {
    /// Vehicle file (default: the embedded reference sedan).
    #[arg(long, value_name = "FILE")]
    pub(crate) vehicle: Option<PathBuf>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub(crate) format: Format,
    /// Write to this file (atomically) instead of standard output.
    #[arg(long, value_name = "FILE")]
    pub(crate) out: Option<PathBuf>,
}

/// Run `kandc coefficients`.
/// This command's column names (CSV) and keys (JSON), one per coefficient in
/// [`AxleKc::NAMES`] order. They are the command's stable output layout, which other tools
/// read; they spell N m as `nm` and carry `_rad_per_rad` where the library's names do not.
const COLUMNS: [&str; AxleKc::LEN] = [
    "roll_stiffness_nm_per_rad",
    "roll_centre_height_m",
    "roll_steer_rad_per_rad",
    "roll_camber_rad_per_rad",
    "lateral_compliance_steer_rad_per_n",
    "lateral_compliance_camber_rad_per_n",
    "aligning_compliance_steer_rad_per_nm",
    "braking_compliance_toe_rad_per_n",
    "driving_compliance_toe_rad_per_n",
    "wheel_rate_n_per_m",
];

pub(crate) fn run(args: &Args) -> CmdResult {
    if let Some(out) = &args.out {
        check_file_target(out)?;
    }
    let resolved = crate::vehicle_source::load_vehicle(args.vehicle.as_deref())
        .map_err(Failure::input)?
        .resolve()
        .map_err(Failure::input)?;
    let mut all = Vec::new();
    for axle in [Axle::Front, Axle::Rear] {
        let m = axle_model(&resolved, axle).map_err(Failure::vehicle)?;
        let c = axle_coefficients(&m, &m.unit_scales()).map_err(Failure::compute)?;
        // Checked here, by name: a JSON value below would hold `null` for a non-finite number.
        if let Err(path) = crate::finite::check_finite(&c) {
            return Err(Failure::compute(anyhow!(
                "the {} axle's coefficient `{path}` is not finite (not a number or infinite); nothing was written",
                axle.key()
            )));
        }
        all.push((axle, c));
    }
    let mut out = String::new();
    match args.format {
        Format::Json => {
            let map: serde_json::Map<String, serde_json::Value> = all
                .iter()
                .map(|(a, c)| {
                    let fields: serde_json::Map<String, serde_json::Value> = COLUMNS
                        .iter()
                        .zip(c.to_array())
                        .map(|(n, v)| ((*n).to_owned(), serde_json::Value::from(v)))
                        .collect();
                    (a.key().to_owned(), serde_json::Value::Object(fields))
                })
                .collect();
            out = to_json("coefficients", &map)?;
        }
        Format::Csv => {
            let header = std::iter::once("axle".to_owned())
                .chain(COLUMNS.iter().map(|n| (*n).to_owned()))
                .collect::<Vec<_>>();
            let rows = all.iter().map(|(a, c)| {
                std::iter::once(a.key().to_owned())
                    .chain(c.to_array().iter().map(|v| format!("{v:.6e}")))
                    .collect::<Vec<_>>()
            });
            out = csv_records("coefficients", std::iter::once(header).chain(rows))?;
        }
        Format::Table => {
            let _ = writeln!(out, "{:<40} {:>14} {:>14}", "coefficient", "front", "rear");
            let (f, r) = (all[0].1.to_array(), all[1].1.to_array());
            for (i, n) in COLUMNS.iter().enumerate() {
                let _ = writeln!(out, "{n:<40} {:>14.5e} {:>14.5e}", f[i], r[i]);
            }
        }
    }
    emit(args.out.as_deref(), &out)
}
