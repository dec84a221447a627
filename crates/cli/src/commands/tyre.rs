//! `kandc tyre`: a PAC2002 (MF-Tyre 5.2) `.tir` file evaluated by `kandc_tyre`, as the file
//! describes the tyre (its TYDEX W axes, `TYRESIDE` as given, not mirrored), so that the
//! numbers compare with MF-Tyre's and `MFeval`'s: one row per slip point, or (`--summary`)
//! the stiffnesses, friction coefficients and relaxation lengths at three loads.
//!
//! Keys the file lacks (taken as 0, scaling factors as 1), keys the model does not read and
//! inputs clamped into the file's validity ranges are each reported once on standard error.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::Context;
use kandc_tyre::{Clamped, Pac2002, SlipInput, TirFile};
use serde::Serialize;

use crate::failure::{CmdResult, Failure};
use crate::range::{SLIP_ANGLE, SLIP_RATIO, ValueOrRange};

/// Output format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum Format {
    /// CSV with a header row.
    Csv,
    /// JSON: an array of row objects with the CSV's keys.
    Json,
}

/// Options of `kandc tyre`.
#[derive(Debug, clap::Args)]
#[command(allow_negative_numbers = true)]
pub(crate) struct Args {
    /// Tyre property file (PAC2002 or MF-Tyre 5.2 `.tir`).
    #[arg(long, value_name = "FILE")]
    pub(crate) tir: PathBuf,
    /// Vertical load, N (default: the file's FNOMIN).
    #[arg(long, value_name = "N")]
    pub(crate) fz: Option<f64>,
    /// Inclination (camber) angle, degrees, TYDEX W (positive: top of the wheel towards -y).
    #[arg(long, value_name = "DEG", default_value_t = 0.0)]
    pub(crate) camber_deg: f64,
    /// Slip angle, degrees: one value or MIN:MAX:STEP (positive: contact centre moving to +y).
    #[arg(
        long,
        value_name = "A|MIN:MAX:STEP",
        default_value = "0",
        allow_hyphen_values = true
    )]
    pub(crate) slip_angle_deg: ValueOrRange,
    /// Longitudinal slip ratio: one value or MIN:MAX:STEP (positive: driving).
    #[arg(
        long,
        value_name = "K|MIN:MAX:STEP",
        default_value = "0",
        allow_hyphen_values = true
    )]
    pub(crate) slip_ratio: ValueOrRange,
    /// Forward speed, m/s (default: the file's LONGVL); only the rolling resistance uses it.
    #[arg(long, value_name = "V")]
    pub(crate) speed_m_per_s: Option<f64>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Csv)]
    pub(crate) format: Format,
    /// Print the stiffnesses, friction coefficients and relaxation lengths at 0.5, 1 and 1.5
    /// times FNOMIN instead of a slip sweep.
    #[arg(long)]
    pub(crate) summary: bool,
    /// Write to this file (atomically) instead of standard output.
    #[arg(long, value_name = "FILE")]
    pub(crate) out: Option<PathBuf>,
}

/// The most points a sweep may have (the product of both slip ranges; each range alone holds
/// at most [`crate::range::MAX_POINTS`]).
const MAX_POINTS: usize = 1_000_000;

/// One output row of a sweep (the inputs as requested, before any clamping).
#[derive(Debug, Serialize)]
struct Row {
    slip_angle_deg: f64,
    slip_ratio: f64,
    fz_n: f64,
    camber_deg: f64,
    fx_n: f64,
    fy_n: f64,
    mz_nm: f64,
    mx_nm: f64,
    my_nm: f64,
}

const HEADER: &str = "slip_angle_deg,slip_ratio,fz_n,camber_deg,fx_n,fy_n,mz_nm,mx_nm,my_nm";

/// One row of `--summary`.
#[derive(Debug, Serialize)]
struct SummaryRow {
    fz_n: f64,
    camber_deg: f64,
    cornering_stiffness_n_per_rad: f64,
    longitudinal_slip_stiffness_n: f64,
    camber_stiffness_n_per_rad: f64,
    mu_x: f64,
    mu_y: f64,
    sigma_alpha_m: f64,
    sigma_kappa_m: f64,
}

const SUMMARY_HEADER: &str = "fz_n,camber_deg,cornering_stiffness_n_per_rad,longitudinal_slip_stiffness_n,\
camber_stiffness_n_per_rad,mu_x,mu_y,sigma_alpha_m,sigma_kappa_m";

/// A number for CSV: 6 decimals, no negative zero.
fn num(x: f64) -> String {
    let s = format!("{:.6}", x + 0.0);
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        "0.000000".into()
    } else {
        s
    }
}

fn read(path: &Path) -> Result<TirFile, Failure> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("cannot read tyre property file {}", path.display()))
        .map_err(Failure::input)?;
    kandc_tyre::parse_tir(&text)
        .map_err(|e| {
            anyhow::Error::new(e).context(format!("bad tyre property file {}", path.display()))
        })
        .map_err(Failure::input)
}

/// The absent and unused keys, once, on standard error.
fn report_keys(path: &Path, file: &TirFile) {
    if !file.absent.is_empty() {
        eprintln!(
            "note: {}: {} keys absent, taken as 0 (scaling factors L* as 1, ranges unbounded, TYRESIDE as LEFT): {}",
            path.display(),
            file.absent.len(),
            file.absent.join(", ")
        );
    }
    if !file.unused.is_empty() {
        let keys: Vec<&str> = file.unused.iter().map(|u| u.key.as_str()).collect();
        eprintln!(
            "note: {}: {} keys not used by the PAC2002 model: {}",
            path.display(),
            keys.len(),
            keys.join(", ")
        );
    }
}

/// The clamped inputs, once, on standard error.
fn report_clamped(t: &Pac2002, c: Clamped) {
    let l = &t.limits;
    let mut parts = Vec::new();
    if c.fz {
        parts.push(format!(
            "Fz to [FZMIN, FZMAX] = [{}, {}] N",
            l.fz_min_n, l.fz_max_n
        ));
    }
    if c.slip_ratio {
        parts.push(format!(
            "slip ratio to [KPUMIN, KPUMAX] = [{}, {}]",
            l.slip_ratio_min, l.slip_ratio_max
        ));
    }
    if c.slip_angle {
        parts.push(format!(
            "slip angle to [ALPMIN, ALPMAX] = [{:.4}, {:.4}] deg",
            l.slip_angle_min_rad.to_degrees(),
            l.slip_angle_max_rad.to_degrees()
        ));
    }
    if c.camber {
        parts.push(format!(
            "camber to [CAMMIN, CAMMAX] = [{:.4}, {:.4}] deg",
            l.camber_min_rad.to_degrees(),
            l.camber_max_rad.to_degrees()
        ));
    }
    if !parts.is_empty() {
        eprintln!(
            "note: inputs outside the file's validity ranges were clamped (rows show the inputs as requested): {}",
            parts.join("; ")
        );
    }
}

/// Bad input: `option` is not a finite number (named without printing the value).
fn not_finite(option: &str) -> Failure {
    Failure::input(anyhow::anyhow!(
        "{option} is not allowed: it must be a finite number"
    ))
}

fn check_angle(option: &str, deg: f64) -> Result<(), Failure> {
    if !deg.is_finite() {
        return Err(not_finite(option));
    }
    if deg.abs() < 90.0 {
        Ok(())
    } else {
        Err(Failure::out_of_range(
            option,
            deg,
            "an angle in (-90, 90) degrees",
        ))
    }
}

fn summary(t: &Pac2002, camber_deg: f64) -> Vec<SummaryRow> {
    let g = camber_deg.to_radians();
    [0.5, 1.0, 1.5]
        .iter()
        .map(|f| {
            let fz = f * t.nominal_load_n;
            let (mu_x, mu_y) = t.friction_coefficients(fz, g);
            SummaryRow {
                fz_n: fz,
                camber_deg,
                cornering_stiffness_n_per_rad: t.cornering_stiffness(fz, g),
                longitudinal_slip_stiffness_n: t.longitudinal_slip_stiffness(fz),
                camber_stiffness_n_per_rad: t.camber_stiffness(fz),
                mu_x,
                mu_y,
                sigma_alpha_m: t.lateral_relaxation_length(fz, g),
                sigma_kappa_m: t.longitudinal_relaxation_length(fz),
            }
        })
        .collect()
}

fn json<T: Serialize>(rows: &[T]) -> Result<String, Failure> {
    let mut s = serde_json::to_string_pretty(rows).map_err(Failure::compute)?;
    s.push('\n');
    Ok(s)
}

fn sweep(t: &Pac2002, args: &Args, fz: f64, speed: f64) -> Result<Vec<Row>, Failure> {
    let alphas = args
        .slip_angle_deg
        .values(&SLIP_ANGLE)
        .map_err(Failure::input)?;
    let kappas = args
        .slip_ratio
        .values(&SLIP_RATIO)
        .map_err(Failure::input)?;
    for &a in &alphas {
        check_angle("--slip-angle-deg", a)?;
    }
    if alphas.len() * kappas.len() > MAX_POINTS {
        return Err(Failure::input(anyhow::anyhow!(
            "--slip-angle-deg {} deg and --slip-ratio {} make {} points: at most {MAX_POINTS} are allowed",
            args.slip_angle_deg,
            args.slip_ratio,
            alphas.len() * kappas.len()
        )));
    }
    let mut rows = Vec::with_capacity(alphas.len() * kappas.len());
    let mut clamped = Clamped::default();
    for &a in &alphas {
        for &k in &kappas {
            let e = t
                .evaluate(&SlipInput {
                    fz_n: fz,
                    slip_ratio: k,
                    slip_angle_rad: a.to_radians(),
                    camber_rad: args.camber_deg.to_radians(),
                    speed_m_per_s: speed,
                })
                .map_err(Failure::input)?;
            clamped = clamped.union(e.clamped);
            let f = e.forces;
            if ![f.fx_n, f.fy_n, f.mz_n_m, f.mx_n_m, f.my_n_m]
                .iter()
                .all(|v| v.is_finite())
            {
                return Err(Failure::compute(anyhow::anyhow!(
                    "the tyre gives a non-finite force at slip angle {a} deg, slip ratio {k}"
                )));
            }
            rows.push(Row {
                slip_angle_deg: a,
                slip_ratio: k,
                fz_n: fz,
                camber_deg: args.camber_deg,
                fx_n: f.fx_n,
                fy_n: f.fy_n,
                mz_nm: f.mz_n_m,
                mx_nm: f.mx_n_m,
                my_nm: f.my_n_m,
            });
        }
    }
    report_clamped(t, clamped);
    Ok(rows)
}

/// Run `kandc tyre`.
pub(crate) fn run(args: &Args) -> CmdResult {
    check_angle("--camber-deg", args.camber_deg)?;
    if let Some(fz) = args.fz {
        if !fz.is_finite() {
            return Err(not_finite("--fz"));
        }
        if fz <= 0.0 {
            return Err(Failure::out_of_range("--fz", fz, "a load above 0 N"));
        }
    }
    if let Some(v) = args.speed_m_per_s
        && !v.is_finite()
    {
        return Err(not_finite("--speed-m-per-s"));
    }
    let file = read(&args.tir)?;
    report_keys(&args.tir, &file);
    let t = &file.tyre;
    let text = if args.summary {
        let rows = summary(t, args.camber_deg);
        match args.format {
            Format::Json => json(&rows)?,
            Format::Csv => {
                let mut out = format!("{SUMMARY_HEADER}\n");
                for r in &rows {
                    let cells = [
                        num(r.fz_n),
                        num(r.camber_deg),
                        num(r.cornering_stiffness_n_per_rad),
                        num(r.longitudinal_slip_stiffness_n),
                        num(r.camber_stiffness_n_per_rad),
                        num(r.mu_x),
                        num(r.mu_y),
                        num(r.sigma_alpha_m),
                        num(r.sigma_kappa_m),
                    ];
                    let _ = writeln!(out, "{}", cells.join(","));
                }
                out
            }
        }
    } else {
        let fz = args.fz.unwrap_or(t.nominal_load_n);
        let speed = args.speed_m_per_s.unwrap_or(t.measurement_speed_m_per_s);
        let rows = sweep(t, args, fz, speed)?;
        match args.format {
            Format::Json => json(&rows)?,
            Format::Csv => {
                let mut out = format!("{HEADER}\n");
                for r in &rows {
                    let cells = [
                        num(r.slip_angle_deg),
                        num(r.slip_ratio),
                        num(r.fz_n),
                        num(r.camber_deg),
                        num(r.fx_n),
                        num(r.fy_n),
                        num(r.mz_nm),
                        num(r.mx_nm),
                        num(r.my_nm),
                    ];
                    let _ = writeln!(out, "{}", cells.join(","));
                }
                out
            }
        }
    };
    crate::output::emit(args.out.as_deref(), &text)
}
