//! `kandc vehicle default|show|check`: print, resolve or validate a vehicle file.

use std::path::{Path, PathBuf};

use anyhow::Context;
use kandc_vehicle::ResolvedVehicle;

use crate::failure::{CmdResult, Failure};

/// Subcommands of `kandc vehicle`.
#[derive(Debug, clap::Subcommand)]
pub(crate) enum VehicleCommand {
    /// Print the embedded default vehicle file, ready to edit.
    Default,
    /// Print the resolved vehicle: the file's tables plus the derived values (bushing
    /// stiffnesses and frames, static loads, tyre cornering and camber stiffness), SI units.
    Show(ShowArgs),
    /// Check a vehicle file for every analysis: parse, validate (plausibility limits),
    /// resolve, both axles' design equilibrium and K&C, the handling model at the file's speed
    /// (stable, finite objectives) and the rigid kinematics at design. Prints `ok: <name>`;
    /// a bad file exits with code 2 naming the field, a stage that fails with code 1 naming it.
    Check(CheckArgs),
}

/// Output format of `kandc vehicle show`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum ShowFormat {
    /// TOML: the derived values first, then the vehicle's tables.
    Toml,
    /// JSON: the resolved vehicle (`vehicle` holds the file's structure).
    Json,
}

/// Options of `kandc vehicle show`.
#[derive(Debug, clap::Args)]
#[command(after_help = "Examples:
  kandc vehicle show
  kandc vehicle show --vehicle my_car.toml --format json")]
pub(crate) struct ShowArgs {
    /// Vehicle file (default: the embedded reference sedan).
    #[arg(long, value_name = "FILE")]
    pub(crate) vehicle: Option<PathBuf>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = ShowFormat::Toml)]
    pub(crate) format: ShowFormat,
}

/// Options of `kandc vehicle check`.
#[derive(Debug, clap::Args)]
#[command(after_help = "Examples:
  kandc vehicle default > my_car.toml
  kandc vehicle check my_car.toml")]
pub(crate) struct CheckArgs {
    /// The vehicle file to validate.
    #[arg(value_name = "FILE")]
    pub(crate) file: PathBuf,
}

/// Run `kandc vehicle …`.
pub(crate) fn run(cmd: VehicleCommand) -> CmdResult {
    match cmd {
        VehicleCommand::Default => {
            crate::output::emit(None, crate::vehicle_source::DEFAULT_VEHICLE_TOML)
        }
        VehicleCommand::Show(args) => show(&args),
        VehicleCommand::Check(args) => check(&args.file),
    }
}

/// Read and resolve a vehicle file (or the embedded default); errors are bad input and name
/// the file.
fn load(path: Option<&Path>) -> Result<ResolvedVehicle, Failure> {
    let source = path.map_or_else(
        || "embedded vehicle".to_owned(),
        |p| p.display().to_string(),
    );
    crate::vehicle_source::load_vehicle(path)
        .and_then(|v| v.resolve().map_err(anyhow::Error::from))
        .with_context(|| source)
        .map_err(Failure::input)
}

fn show(args: &ShowArgs) -> CmdResult {
    let resolved = load(args.vehicle.as_deref())?;
    let text = match args.format {
        ShowFormat::Json => crate::output::to_json("vehicle show", &resolved)?,
        ShowFormat::Toml => toml_summary(&resolved).map_err(Failure::compute)?,
    };
    crate::output::emit(None, &text)
}

/// The resolved vehicle as TOML, the derived values first so that a reader sees them at once.
fn toml_summary(r: &ResolvedVehicle) -> anyhow::Result<String> {
    #[derive(serde::Serialize)]
    struct Derived<'a> {
        total_mass_kg: f64,
        wheelbase_m: f64,
        test_speed_m_per_s: f64,
        front_axle_load_n: f64,
        rear_axle_load_n: f64,
        front_tyre: &'a kandc_vehicle::ResolvedTyre,
        rear_tyre: &'a kandc_vehicle::ResolvedTyre,
        bushings: &'a [kandc_vehicle::ResolvedBushing],
    }
    #[derive(serde::Serialize)]
    struct Summary<'a> {
        derived: Derived<'a>,
        vehicle: &'a kandc_vehicle::Vehicle,
    }
    let summary = Summary {
        derived: Derived {
            total_mass_kg: r.total_mass_kg,
            wheelbase_m: r.wheelbase_m,
            test_speed_m_per_s: r.test_speed_m_per_s,
            front_axle_load_n: r.front_axle_load_n,
            rear_axle_load_n: r.rear_axle_load_n,
            front_tyre: &r.front_tyre,
            rear_tyre: &r.rear_tyre,
            bushings: &r.bushings,
        },
        vehicle: &r.vehicle,
    };
    let body = toml::to_string(&summary).context("cannot write the resolved vehicle as TOML")?;
    Ok(format!(
        "# kandc resolved vehicle: {}\n# SI units; [derived] holds the values computed from the file \
         (bushing orientation: rows of the bush-to-vehicle rotation), [vehicle] the file's tables.\n\n{body}",
        r.vehicle.name
    ))
}

/// Everything the analyses need ([`kandc_vehicle::check`]): a bad file is bad input (exit 2,
/// naming the field), a stage that fails on a valid file a failed computation (exit 1, naming
/// the stage).
fn check(path: &Path) -> CmdResult {
    let source = path.display().to_string();
    let vehicle = crate::vehicle_source::load_vehicle(Some(path))
        .with_context(|| source.clone())
        .map_err(Failure::input)?;
    let report = vehicle
        .resolve()
        .map_err(kandc_vehicle::Error::from)
        .and_then(kandc_vehicle::check_resolved)
        .map_err(|e| {
            let bad_input = e.is_bad_input();
            let e = anyhow::Error::new(e).context(source);
            if bad_input {
                Failure::input(e)
            } else {
                Failure::compute(e)
            }
        })?;
    crate::output::emit(
        None,
        &format!("ok: {}\n", report.evaluation.resolved.vehicle.name),
    )
}
