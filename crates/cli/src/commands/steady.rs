//! `kandc steady`: steady-state constant-radius cornering (ISO 4138): steering-wheel angle,
//! roll and sideslip vs lateral acceleration (the paper's Figs 40-41).
//!
//! CSV columns: `lat_acc_g,steering_wheel_deg,roll_deg,sideslip_deg,speed_kmh` (the first
//! three are the stable contract). With `--tyre magic-formula` (default) the curve ends at the
//! first lateral acceleration an axle cannot reach.

use std::path::PathBuf;

use kandc_handling3dof::steady::constant_radius;

use super::frf::{Setup, kc_note};
use crate::failure::{CmdResult, Failure};
use crate::output::{check_file_target, emit, to_csv};
use crate::range::{LAT_ACC, Range};

/// Tyre model for the steady state.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum Tyre {
    /// PAC2002 lateral characteristic from the file's `[tyres]` table, with lateral load transfer.
    MagicFormula,
    /// The linear model (its small-acceleration tangent).
    Linear,
}

/// Options of `kandc steady`.
#[derive(Debug, clap::Args)]
#[command(after_help = concat!(kc_note!(), "

Examples:
  kandc steady --radius 100 --lat-acc 0:1:0.05
  kandc steady --tyre linear --out steady.csv"))]
pub(crate) struct Args {
    /// Vehicle file (default: the embedded reference sedan).
    #[arg(long, value_name = "FILE")]
    pub(crate) vehicle: Option<PathBuf>,
    /// Radius of the circle, m (0 < radius <= 10000 m).
    #[arg(
        long,
        value_name = "M",
        default_value_t = 100.0,
        allow_hyphen_values = true
    )]
    pub(crate) radius: f64,
    /// Lateral accelerations, MIN:MAX:STEP in g (left turn; 0 <= MIN <= MAX <= 5 g, STEP > 0,
    /// at most 100000 values).
    #[arg(
        long,
        value_name = "MIN:MAX:STEP",
        default_value = "0:1.2:0.025",
        allow_hyphen_values = true
    )]
    pub(crate) lat_acc: Range,
    /// Tyre model.
    #[arg(long, value_enum, default_value_t = Tyre::MagicFormula)]
    pub(crate) tyre: Tyre,
    /// Write the CSV to this file (atomically) instead of standard output.
    #[arg(long, value_name = "FILE")]
    pub(crate) out: Option<PathBuf>,
}

/// Run `kandc steady`.
pub(crate) fn run(args: &Args) -> CmdResult {
    if !(args.radius.is_finite() && args.radius > 0.0 && args.radius <= 10_000.0) {
        return Err(Failure::out_of_range(
            "--radius",
            args.radius,
            "a radius in m, 0 < radius <= 10000",
        ));
    }
    let ay = args.lat_acc.values(&LAT_ACC).map_err(Failure::input)?;
    if let Some(out) = &args.out {
        check_file_target(out)?;
    }
    let setup = Setup::load(args.vehicle.as_deref(), None)?;
    let tyres = match args.tyre {
        Tyre::MagicFormula => Some(&setup.tyres),
        Tyre::Linear => None,
    };
    let rows = constant_radius(&setup.params, tyres, args.radius, &ay).map_err(Failure::compute)?;
    let text = to_csv("steady", &rows)?;
    emit(args.out.as_deref(), &text)
}
