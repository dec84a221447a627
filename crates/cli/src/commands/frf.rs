//! `kandc frf`: frequency response of the lateral/yaw/roll model to steering-wheel angle.
//!
//! Also home of the handling commands' shared pieces (`frf`, `objectives`, `steady`, `sweep`,
//! `step`): the vehicle's handling parameters and the option parsers.
//!
//! # Where the parameters come from
//!
//! Everything comes from the vehicle file through the study crate's chain
//! ([`kandc_vehicle::vehicle_chain`]): the masses, inertias, axle positions, steering ratio, test
//! speed and tyres from its `[body]`, `[steering]`, `[test]` and `[tyres]` tables, and the
//! suspension's own K&C at design (roll-centre heights, roll steer and camber, lateral and
//! aligning-moment compliance steer and camber, roll stiffness with the anti-roll bar) from the
//! compliance solver on the hardpoints and bushings, with the roll damping from the dampers
//! (the mapping of every field is in `kandc_vehicle::params`). The non-linear tyre option
//! (`kandc steady --tyre magic-formula`) is the file's PAC2002 lateral characteristic with
//! lateral load transfer through the same roll-centre heights
//! ([`kandc_vehicle::params::nonlinear_tyres`]).

use std::path::PathBuf;

use kandc_handling3dof::tyre::NonlinearTyres;
use kandc_handling3dof::{VehicleParams, frequency_response};
use kandc_vehicle::KcModel;

use crate::failure::{CmdResult, Failure};
use crate::output::{check_file_target, emit, to_csv};
use crate::range::{FREQ, Range};

/// Help text shared by the handling commands about the K&C values they use (a macro, so that
/// each command can append its examples with `concat!`).
macro_rules! kc_note {
    () => {
        "K&C: the vehicle's own, from the compliance solver on its hardpoints and bushings at \
design: roll-centre heights, roll steer and camber, lateral and aligning-moment compliance steer \
and camber, roll stiffness (with the anti-roll bar); roll damping from the dampers."
    };
}
pub(crate) use kc_note;

/// Options of `kandc frf`.
#[derive(Debug, clap::Args)]
#[command(after_help = concat!(kc_note!(), "

Examples:
  kandc frf --speed 100 --freq 0:3:0.01
  kandc frf --vehicle my_car.toml --out frf.csv"))]
pub(crate) struct Args {
    /// The vehicle and its test speed.
    #[command(flatten)]
    pub(crate) vehicle: VehicleAtSpeed,
    /// Frequencies, MIN:MAX:STEP in Hz (0 <= MIN <= MAX <= 1000 Hz, STEP > 0, at most 100000
    /// values; default: the file's sweep band in 0.01 Hz steps).
    #[arg(long, value_name = "MIN:MAX:STEP", allow_hyphen_values = true)]
    pub(crate) freq: Option<Range>,
    /// Write the CSV to this file (atomically) instead of standard output.
    #[arg(long, value_name = "FILE")]
    pub(crate) out: Option<PathBuf>,
}

/// Run `kandc frf`.
pub(crate) fn run(args: &Args) -> CmdResult {
    if let Some(out) = &args.out {
        check_file_target(out)?;
    }
    let freqs = match &args.freq {
        Some(range) => Some(range.values(&FREQ).map_err(Failure::input)?),
        None => None,
    };
    let setup = args.vehicle.load()?;
    let freqs = match freqs {
        Some(f) => f,
        None => Range {
            min: setup.sweep_min_hz,
            max: setup.sweep_max_hz,
            step: 0.01,
        }
        .values(&FREQ)
        .map_err(|e| {
            Failure::input(anyhow::anyhow!(
                "the vehicle file's sweep band ([test] sweep_min_hz to sweep_max_hz in 0.01 Hz steps, the default of --freq): {e}"
            ))
        })?,
    };
    let rows = frequency_response(&setup.params, &freqs).map_err(Failure::compute)?;
    let text = to_csv("frf", &rows)?;
    emit(args.out.as_deref(), &text)
}

/// `--vehicle FILE` and `--speed KMH` of the handling commands.
#[derive(Debug, clap::Args)]
pub(crate) struct VehicleAtSpeed {
    /// Vehicle file (default: the embedded reference sedan).
    #[arg(long, value_name = "FILE")]
    pub(crate) vehicle: Option<PathBuf>,
    /// Speed in km/h, 0 < speed <= 500 (default: the vehicle file's `[test] speed_kmh`).
    #[arg(long, value_name = "KMH", allow_hyphen_values = true)]
    pub(crate) speed: Option<f64>,
}

impl VehicleAtSpeed {
    /// The vehicle's handling setup at the requested speed ([`Setup::load`]).
    pub(crate) fn load(&self) -> Result<Setup, Failure> {
        Setup::load(self.vehicle.as_deref(), self.speed)
    }
}

/// The handling parameters of a vehicle file and its test data.
pub(crate) struct Setup {
    /// The linear model's parameters (at the requested speed).
    pub(crate) params: VehicleParams,
    /// The non-linear tyre option's data.
    pub(crate) tyres: NonlinearTyres,
    /// The file's sweep band, Hz.
    pub(crate) sweep_min_hz: f64,
    /// The file's sweep band, Hz.
    pub(crate) sweep_max_hz: f64,
}

impl Setup {
    /// Read the vehicle (`--vehicle` or the embedded default) and apply `--speed` (km/h).
    pub(crate) fn load(
        path: Option<&std::path::Path>,
        speed_kmh: Option<f64>,
    ) -> Result<Self, Failure> {
        let vehicle = crate::vehicle_source::load_vehicle(path).map_err(Failure::input)?;
        let mut s = handling_setup_of(&vehicle).map_err(Failure::vehicle)?;
        if let Some(v) = speed_kmh {
            if !(v.is_finite() && v > 0.0 && v <= 500.0) {
                return Err(Failure::out_of_range(
                    "--speed",
                    v,
                    "a speed in km/h, 0 < speed <= 500",
                ));
            }
            s.params.speed_m_per_s = v / 3.6;
        }
        s.params.validate().map_err(Failure::input)?;
        Ok(s)
    }
}

/// The handling parameters and non-linear tyres of the vehicle file's text, with the
/// suspension's own K&C at design (see the module doc).
#[cfg(test)]
pub(crate) fn handling_setup(text: &str) -> Result<Setup, kandc_vehicle::Error> {
    handling_setup_of(&kandc_vehicle::parse_vehicle(text)?)
}

/// The handling setup of a parsed vehicle (its `.tir` files read).
pub(crate) fn handling_setup_of(
    vehicle: &kandc_vehicle::Vehicle,
) -> Result<Setup, kandc_vehicle::Error> {
    let chain = kandc_vehicle::chain_of(vehicle.resolve()?)?;
    let kc = chain.model.coefficients(&chain.design_scales())?;
    let params = chain.params_of_kc(&kc)?;
    let v = &chain.resolved.vehicle;
    Ok(Setup {
        params,
        tyres: kandc_vehicle::params::nonlinear_tyres(v, &kc)?,
        sweep_min_hz: v.test.sweep_min_hz,
        sweep_max_hz: v.test.sweep_max_hz,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_nonlinear_tyres_tangent_is_the_linear_model() {
        // Two routes to the per-tyre cornering and camber stiffness at the static load: the
        // vehicle resolver's (in the linear parameters) and the handling crate's PAC2002
        // characteristic at m g b / (2 L) (front), m g a / (2 L) (rear).
        let s = handling_setup(crate::vehicle_source::DEFAULT_VEHICLE_TOML).unwrap();
        let t = s.tyres.tangent_params(&s.params);
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * b.abs();
        for (lin, tan) in [(&s.params.front, &t.front), (&s.params.rear, &t.rear)] {
            assert!(close(
                tan.cornering_stiffness_n_per_rad,
                lin.cornering_stiffness_n_per_rad
            ));
            assert!(close(
                tan.camber_stiffness_n_per_rad,
                lin.camber_stiffness_n_per_rad
            ));
        }
        // The sedan's front tyre by hand (Pacejka 2012 eq 4.E25): 21.92 Fz0 sin(2 atan(Fz /
        // (2.0012 Fz0))), Fz0 = 4850 N, Fz about 3770 N: about 71.7 kN/rad.
        let c = s.params.front.cornering_stiffness_n_per_rad;
        assert!((c - 71_700.0).abs() < 1_500.0, "{c}");
    }

    #[test]
    fn a_broken_vehicle_file_is_bad_input() {
        let e = handling_setup("schema_version = 1").err().unwrap();
        assert!(e.is_bad_input(), "{e}");
    }
}
