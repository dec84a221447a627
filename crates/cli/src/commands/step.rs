//! `kandc step`: the ISO 7401 step-steer test (a steering ramp) and its characteristic
//! values: response time to 90 %, peak response time and overshoot of yaw rate and lateral
//! acceleration, time zero at 50 % of the steering input.
//!
//! Output: with `--out DIR`, `step_time.csv`
//! (`time_s,steering_wheel_deg,yaw_rate_deg_per_s,roll_deg,sideslip_deg,lat_acc_m_per_s2`) and
//! `step_values.json` (`{"yaw_rate": {steady_state, response_time_s, peak_response_time_s,
//! overshoot}, "lat_acc": {...}}`, SI values). Without `--out`, `--section` chooses which goes
//! to standard output (default `time`).

use std::path::PathBuf;

use kandc_handling3dof::StateSpace;
use kandc_handling3dof::sim::{StepSettings, step_steer};

use serde::Serialize;

use super::frf::{VehicleAtSpeed, kc_note};
use crate::failure::{CmdResult, Failure};
use crate::output::{check_folder_target, emit, to_csv, to_json, write_folder};

/// Which part of the result goes to standard output.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum Section {
    /// The time history (CSV).
    Time,
    /// The characteristic values (JSON).
    Values,
}

/// Options of `kandc step`.
#[derive(Debug, clap::Args)]
#[command(after_help = concat!(kc_note!(), "

Examples:
  kandc step --speed 100 --amplitude-deg 20 --section values
  kandc step --amplitude-deg -30 --duration 10 --out step_results"))]
pub(crate) struct Args {
    /// The vehicle and its test speed.
    #[command(flatten)]
    pub(crate) vehicle: VehicleAtSpeed,
    /// Final steering-wheel angle, deg (positive: left; 0 < |angle| <= 720 deg).
    #[arg(
        long,
        value_name = "DEG",
        default_value_t = 20.0,
        allow_hyphen_values = true
    )]
    pub(crate) amplitude_deg: f64,
    /// Duration of the 0-100 % steering ramp, s (0 < ramp time <= 5 s).
    #[arg(
        long,
        value_name = "S",
        default_value_t = 0.1,
        allow_hyphen_values = true
    )]
    pub(crate) ramp_time: f64,
    /// Time simulated after the 50 % point, s (1 <= duration <= 600 s).
    #[arg(
        long,
        value_name = "S",
        default_value_t = 5.0,
        allow_hyphen_values = true
    )]
    pub(crate) duration: f64,
    /// Write `step_time.csv` and `step_values.json` into this folder instead (created if
    /// missing; an existing folder's other files are kept; written whole, see `kandc study
    /// --help`).
    #[arg(long, value_name = "DIR")]
    pub(crate) out: Option<PathBuf>,
    /// What to print when no --out is given.
    #[arg(long, value_enum, default_value_t = Section::Time)]
    pub(crate) section: Section,
}

/// The characteristic values as they are checked for finiteness.
#[derive(Serialize)]
struct Values<'a, T: Serialize> {
    yaw_rate: &'a T,
    lat_acc: &'a T,
}

/// Run `kandc step`.
pub(crate) fn run(args: &Args) -> CmdResult {
    if !(args.amplitude_deg.is_finite()
        && args.amplitude_deg != 0.0
        && args.amplitude_deg.abs() <= 720.0)
    {
        return Err(Failure::out_of_range(
            "--amplitude-deg",
            args.amplitude_deg,
            "0 < |amplitude| <= 720 deg",
        ));
    }
    if !(args.ramp_time.is_finite() && args.ramp_time > 0.0 && args.ramp_time <= 5.0) {
        return Err(Failure::out_of_range(
            "--ramp-time",
            args.ramp_time,
            "0 < ramp time <= 5 s",
        ));
    }
    if !(args.duration.is_finite() && args.duration >= 1.0 && args.duration <= 600.0) {
        return Err(Failure::out_of_range(
            "--duration",
            args.duration,
            "1 <= duration <= 600 s",
        ));
    }
    if let Some(dir) = &args.out {
        check_folder_target(dir)?;
    }
    let setup = args.vehicle.load()?;
    let ss = StateSpace::new(&setup.params).map_err(Failure::compute)?;
    let settings = StepSettings {
        amplitude_rad: args.amplitude_deg.to_radians(),
        ramp_time_s: args.ramp_time,
        post_time_s: args.duration,
        ..StepSettings::default()
    };
    let res = step_steer(&ss, &settings).map_err(Failure::compute)?;
    // The values are checked as they are (a JSON value would already hold `null` for a
    // non-finite number), then written as before: keys in alphabetical order.
    to_json(
        "step_values.json",
        &Values {
            yaw_rate: &res.yaw_rate,
            lat_acc: &res.lat_acc,
        },
    )?;
    let values_json = to_json(
        "step_values.json",
        &serde_json::json!({ "yaw_rate": res.yaw_rate, "lat_acc": res.lat_acc }),
    )?;
    if let Some(dir) = &args.out {
        let time_csv = to_csv("step_time.csv", &res.rows)?;
        write_folder(
            dir,
            &[
                ("step_time.csv".to_owned(), time_csv.into_bytes()),
                ("step_values.json".to_owned(), values_json.into_bytes()),
            ],
        )
    } else {
        let text = match args.section {
            Section::Time => to_csv("step", &res.rows)?,
            Section::Values => values_json,
        };
        emit(None, &text)
    }
}
