//! `kandc sweep`: the simulated swept-sine steering test (linear chirp over the file's sweep
//! band) and its H1 frequency-response estimate beside the analytic response.
//!
//! Output: with `--out DIR`, two files are written (each atomically): `sweep_time.csv`
//! (`time_s,steering_wheel_deg,yaw_rate_deg_per_s,roll_deg,sideslip_deg,lat_acc_m_per_s2`) and
//! `sweep_response.csv` (`freq_hz,yaw_rate_gain_per_s,yaw_rate_phase_deg,
//! yaw_rate_gain_analytic_per_s,yaw_rate_phase_analytic_deg,lat_acc_gain_g_per_100deg,
//! lat_acc_phase_deg,lat_acc_gain_analytic_g_per_100deg,lat_acc_phase_analytic_deg,
//! roll_gain_deg_per_g,roll_gain_analytic_deg_per_g,yaw_rate_coherence`). Without `--out`, the
//! section chosen by `--section` (default `response`) goes to standard output as CSV.

use std::path::PathBuf;

use kandc_handling3dof::estimate::{estimate_rows, h1_estimate};
use kandc_handling3dof::sim::{SweepSettings, simulate_sweep};
use kandc_handling3dof::{StateSpace, TransferFunctions};

use super::frf::{VehicleAtSpeed, kc_note};
use crate::failure::{CmdResult, Failure};
use crate::output::{check_folder_target, emit, to_csv, write_folder};

/// Which part of the result goes to standard output.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum Section {
    /// The H1 estimate beside the analytic response.
    Response,
    /// The simulated time history.
    Time,
}

/// Options of `kandc sweep`.
#[derive(Debug, clap::Args)]
#[command(after_help = concat!(kc_note!(), "

Examples:
  kandc sweep --speed 100 --amplitude-deg 20
  kandc sweep --sweep-time 60 --out sweep_results"))]
pub(crate) struct Args {
    /// The vehicle and its test speed.
    #[command(flatten)]
    pub(crate) vehicle: VehicleAtSpeed,
    /// Steering-wheel amplitude, deg (0 < amplitude <= 720 deg).
    #[arg(
        long,
        value_name = "DEG",
        default_value_t = 20.0,
        allow_hyphen_values = true
    )]
    pub(crate) amplitude_deg: f64,
    /// Duration of the chirp, s (10 <= duration <= 3600 s; 41 s of straight running are added
    /// before and after).
    #[arg(
        long,
        value_name = "S",
        default_value_t = 200.0,
        allow_hyphen_values = true
    )]
    pub(crate) sweep_time: f64,
    /// Write `sweep_time.csv` and `sweep_response.csv` into this folder instead (created if
    /// missing; an existing folder's other files are kept; written whole, see `kandc study
    /// --help`).
    #[arg(long, value_name = "DIR")]
    pub(crate) out: Option<PathBuf>,
    /// What to print when no --out is given.
    #[arg(long, value_enum, default_value_t = Section::Response)]
    pub(crate) section: Section,
}

/// Run `kandc sweep`.
pub(crate) fn run(args: &Args) -> CmdResult {
    if !(args.amplitude_deg.is_finite() && args.amplitude_deg > 0.0 && args.amplitude_deg <= 720.0)
    {
        return Err(Failure::out_of_range(
            "--amplitude-deg",
            args.amplitude_deg,
            "0 < amplitude <= 720 deg",
        ));
    }
    if !(args.sweep_time.is_finite() && args.sweep_time >= 10.0 && args.sweep_time <= 3600.0) {
        return Err(Failure::out_of_range(
            "--sweep-time",
            args.sweep_time,
            "10 <= duration <= 3600 s",
        ));
    }
    if let Some(dir) = &args.out {
        check_folder_target(dir)?;
    }
    let setup = args.vehicle.load()?;
    let ss = StateSpace::new(&setup.params).map_err(Failure::compute)?;
    let settings = SweepSettings {
        start_hz: setup.sweep_min_hz,
        end_hz: setup.sweep_max_hz,
        sweep_time_s: args.sweep_time,
        amplitude_rad: args.amplitude_deg.to_radians(),
        ..SweepSettings::default()
    };
    let rec = simulate_sweep(&ss, &settings).map_err(Failure::input)?;
    let est = h1_estimate(
        &rec,
        settings.segment_len,
        settings.start_hz,
        settings.end_hz,
    )
    .map_err(Failure::compute)?;
    let tfs = TransferFunctions::from_state_space(&ss);
    tfs.check_stable().map_err(Failure::compute)?;
    let response = estimate_rows(&est, &tfs).map_err(Failure::compute)?;
    let response_csv = to_csv("sweep_response.csv", &response)?;
    if let Some(dir) = &args.out {
        let time_csv = to_csv("sweep_time.csv", &rec.rows())?;
        write_folder(
            dir,
            &[
                ("sweep_time.csv".to_owned(), time_csv.into_bytes()),
                ("sweep_response.csv".to_owned(), response_csv.into_bytes()),
            ],
        )
    } else {
        let text = match args.section {
            Section::Response => response_csv,
            Section::Time => to_csv("sweep", &rec.rows())?,
        };
        emit(None, &text)
    }
}
