//! `kandc compliance`: toe, camber and every bushing's force and moment of the left wheel vs a
//! load at the tyre (lateral force, longitudinal force or aligning torque), by the
//! elastokinematic equilibrium of `kandc_compliance`; `--matrix` prints the axle's
//! wheel-centre compliance matrix instead.

use std::fmt::Write as _;
use std::path::PathBuf;

use kandc_compliance::coefficients::axle_model;
use kandc_compliance::curves::{LoadKind, LoadMode, range_values, sweep};
use kandc_compliance::solver::SolverSettings;
use kandc_compliance::suspension::from_vehicle::suspension_input;
use kandc_compliance::suspension::{Joints, Layout, SuspensionModel};
use kandc_compliance::vehicle::{Axle as VehicleAxle, parse_vehicle};

use crate::failure::{CmdResult, Failure};

/// Which axle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum Axle {
    /// The front axle (double wishbone).
    Front,
    /// The rear axle (multi-link).
    Rear,
}

/// The load at the left tyre.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum Load {
    /// Lateral force at the contact patch (N, +y to the left).
    Lateral,
    /// Longitudinal force (N): braking (negative) at the contact patch, driving (positive) at
    /// the wheel centre.
    Longitudinal,
    /// Aligning torque about +z (N m).
    Aligning,
}

/// How the right wheel is loaded.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum Mode {
    /// The same load on both wheels (vehicle axes).
    Parallel,
    /// The opposite load on the right wheel.
    Opposite,
}

/// Options of `kandc compliance`.
#[derive(Debug, clap::Args)]
pub(crate) struct Args {
    /// Which axle.
    #[arg(long, value_enum)]
    pub(crate) axle: Axle,
    /// Which load.
    #[arg(long, value_enum, default_value_t = Load::Lateral)]
    pub(crate) load: Load,
    /// Parallel or opposite loading of the two wheels.
    #[arg(long, value_enum, default_value_t = Mode::Parallel)]
    pub(crate) mode: Mode,
    /// Load range MIN:MAX:STEP (N, or N m for the aligning torque); default -3000:3000:250
    /// (-150:150:10 for the aligning torque).
    #[arg(long, value_name = "MIN:MAX:STEP", allow_hyphen_values = true)]
    pub(crate) range: Option<String>,
    /// Vehicle file (default: the embedded reference sedan).
    #[arg(long, value_name = "FILE")]
    pub(crate) vehicle: Option<PathBuf>,
    /// Print the axle's 12x12 wheel-centre compliance matrix instead of a curve.
    #[arg(long)]
    pub(crate) matrix: bool,
    /// Write to this file (atomically) instead of standard output.
    #[arg(long, value_name = "FILE")]
    pub(crate) out: Option<PathBuf>,
}

fn parse_range(s: &str) -> anyhow::Result<(f64, f64, f64)> {
    let parts: Vec<&str> = s.split(':').collect();
    if parts.len() != 3 {
        anyhow::bail!("--range {s:?} is not allowed: expected MIN:MAX:STEP");
    }
    let num = |p: &str| {
        p.trim()
            .parse::<f64>()
            .map_err(|_| anyhow::anyhow!("--range {s:?} is not allowed: {p:?} is not a number"))
    };
    Ok((num(parts[0])?, num(parts[1])?, num(parts[2])?))
}

/// Run `kandc compliance`.
pub(crate) fn run(args: &Args) -> CmdResult {
    let text =
        crate::vehicle_source::vehicle_text(args.vehicle.as_deref()).map_err(Failure::input)?;
    let vehicle = parse_vehicle(&text).map_err(Failure::input)?;
    let resolved = vehicle.resolve().map_err(Failure::input)?;
    let axle = match args.axle {
        Axle::Front => VehicleAxle::Front,
        Axle::Rear => VehicleAxle::Rear,
    };
    let mut out = String::new();
    if args.matrix {
        let m = axle_model(&resolved, axle).map_err(Failure::compute)?;
        let c = m
            .wheel_centre_compliance(&m.unit_scales())
            .map_err(Failure::compute)?;
        let sides = ["left", "right"];
        let load = ["fx_n", "fy_n", "fz_n", "mx_nm", "my_nm", "mz_nm"];
        let resp = ["x_m", "y_m", "z_m", "rx_rad", "ry_rad", "rz_rad"];
        out.push_str("response");
        for s in sides {
            for l in load {
                let _ = write!(out, ",per_{s}_{l}");
            }
        }
        out.push('\n');
        for (si, s) in sides.iter().enumerate() {
            for (ri, r) in resp.iter().enumerate() {
                let _ = write!(out, "{s}_{r}");
                for j in 0..12 {
                    let _ = write!(out, ",{:.6e}", c[(6 * si + ri, j)]);
                }
                out.push('\n');
            }
        }
    } else {
        let (kind, default) = match args.load {
            Load::Lateral => (LoadKind::Lateral, (-3000.0, 3000.0, 250.0)),
            Load::Longitudinal => (LoadKind::Longitudinal, (-3000.0, 3000.0, 250.0)),
            Load::Aligning => (LoadKind::Aligning, (-150.0, 150.0, 10.0)),
        };
        let (min, max, step) = match &args.range {
            Some(r) => parse_range(r).map_err(Failure::input)?,
            None => default,
        };
        let values = range_values(min, max, step).map_err(Failure::input)?;
        let mode = match args.mode {
            Mode::Parallel => LoadMode::Parallel,
            Mode::Opposite => LoadMode::Opposite,
        };
        let model = SuspensionModel::build(
            axle.key(),
            &suspension_input(&resolved, axle),
            Layout::Axle,
            Joints::Bushings,
        )
        .map_err(Failure::input)?;
        let pts = sweep(&model, kind, mode, &values, &SolverSettings::default())
            .map_err(Failure::compute)?;
        out.push_str(if kind == LoadKind::Aligning {
            "load_nm"
        } else {
            "load_n"
        });
        out.push_str(",toe_deg,camber_deg");
        for b in &model.bushing_names {
            let _ = write!(
                out,
                ",{b}_fx_n,{b}_fy_n,{b}_fz_n,{b}_mx_nm,{b}_my_nm,{b}_mz_nm"
            );
        }
        out.push('\n');
        for p in &pts {
            let _ = write!(
                out,
                "{},{:.6},{:.6}",
                p.load,
                p.toe_rad.to_degrees() + 0.0,
                p.camber_rad.to_degrees() + 0.0
            );
            for b in &p.bushings {
                for v in b {
                    let _ = write!(out, ",{:.3}", v + 0.0);
                }
            }
            out.push('\n');
        }
    }
    crate::output::emit(args.out.as_deref(), &out).map_err(Failure::input)
}
