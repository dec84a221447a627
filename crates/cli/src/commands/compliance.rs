//! `kandc compliance`: toe, camber and every bushing's force and moment of the left wheel vs a
//! load at the tyre (lateral force, longitudinal force or aligning torque), by the
//! elastokinematic equilibrium of `kandc_compliance`; `--matrix` prints the axle's
//! wheel-centre compliance matrix instead.

use std::path::PathBuf;

use kandc_compliance::curves::{LoadKind, LoadMode, sweep};
use kandc_compliance::solver::SolverSettings;
use kandc_compliance::suspension::{Joints, Layout};
use kandc_vehicle::Axle as VehicleAxle;
use kandc_vehicle::suspension::{axle_model, suspension_model};

use crate::failure::{CmdResult, Failure};
use crate::output::{check_file_target, csv_records, emit};
use crate::range::{LOAD_FORCE, LOAD_TORQUE, Range};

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
#[command(after_help = "Examples:
  kandc compliance --axle front --load lateral --range -3000:3000:250
  kandc compliance --axle rear --matrix --out rear_compliance.csv")]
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
    /// Load range, MIN:MAX:STEP in N (-50000 <= MIN <= MAX <= 50000 N), or in N m for the
    /// aligning torque (-5000 <= MIN <= MAX <= 5000 N m); STEP > 0, at most 100000 values.
    /// Default -3000:3000:250 (-150:150:10 for the aligning torque).
    #[arg(long, value_name = "MIN:MAX:STEP", allow_hyphen_values = true)]
    pub(crate) range: Option<Range>,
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

/// Run `kandc compliance`.
pub(crate) fn run(args: &Args) -> CmdResult {
    let (kind, spec, default) = match args.load {
        Load::Lateral => (LoadKind::Lateral, &LOAD_FORCE, (-3000.0, 3000.0, 250.0)),
        Load::Longitudinal => (
            LoadKind::Longitudinal,
            &LOAD_FORCE,
            (-3000.0, 3000.0, 250.0),
        ),
        Load::Aligning => (LoadKind::Aligning, &LOAD_TORQUE, (-150.0, 150.0, 10.0)),
    };
    let (min, max, step) = default;
    let values = args
        .range
        .unwrap_or(Range { min, max, step })
        .values(spec)
        .map_err(Failure::input)?;
    if let Some(out) = &args.out {
        check_file_target(out)?;
    }
    let vehicle =
        crate::vehicle_source::load_vehicle(args.vehicle.as_deref()).map_err(Failure::input)?;
    let resolved = vehicle.resolve().map_err(Failure::input)?;
    let axle = match args.axle {
        Axle::Front => VehicleAxle::Front,
        Axle::Rear => VehicleAxle::Rear,
    };
    let mut records: Vec<Vec<String>> = Vec::new();
    if args.matrix {
        let m = axle_model(&resolved, axle).map_err(Failure::vehicle)?;
        let c = m
            .wheel_centre_compliance(&m.unit_scales())
            .map_err(Failure::compute)?;
        let sides = ["left", "right"];
        let load = ["fx_n", "fy_n", "fz_n", "mx_nm", "my_nm", "mz_nm"];
        let resp = ["x_m", "y_m", "z_m", "rx_rad", "ry_rad", "rz_rad"];
        let mut head = vec!["response".to_owned()];
        for s in sides {
            for l in load {
                head.push(format!("per_{s}_{l}"));
            }
        }
        records.push(head);
        for (si, s) in sides.iter().enumerate() {
            for (ri, r) in resp.iter().enumerate() {
                let mut row = vec![format!("{s}_{r}")];
                row.extend((0..12).map(|j| format!("{:.6e}", c[(6 * si + ri, j)])));
                records.push(row);
            }
        }
    } else {
        let mode = match args.mode {
            Mode::Parallel => LoadMode::Parallel,
            Mode::Opposite => LoadMode::Opposite,
        };
        let model = suspension_model(&resolved, axle, Layout::Axle, Joints::Bushings)
            .map_err(Failure::vehicle)?;
        let pts = sweep(&model, kind, mode, &values, &SolverSettings::default())
            .map_err(Failure::compute)?;
        let load_column = if kind == LoadKind::Aligning {
            "load_nm"
        } else {
            "load_n"
        };
        let mut head = vec![
            load_column.to_owned(),
            "toe_deg".to_owned(),
            "camber_deg".to_owned(),
        ];
        for b in &model.bushing_names {
            for c in ["fx_n", "fy_n", "fz_n", "mx_nm", "my_nm", "mz_nm"] {
                head.push(format!("{b}_{c}"));
            }
        }
        records.push(head);
        for p in &pts {
            let mut row = vec![
                format!("{}", p.load),
                format!("{:.6}", p.toe_rad.to_degrees() + 0.0),
                format!("{:.6}", p.camber_rad.to_degrees() + 0.0),
            ];
            for b in &p.bushings {
                row.extend(b.iter().map(|v| format!("{:.3}", v + 0.0)));
            }
            records.push(row);
        }
    }
    let out = csv_records("compliance", &records)?;
    emit(args.out.as_deref(), &out)
}
