//! `kandc bushing`: the radial, axial, torsional and conical stiffness of a bonded cylindrical
//! rubber bush from its geometry and shear modulus (formulas and sources: `kandc_bushing::rubber`).

use kandc_bushing::RubberBush;
use kandc_bushing::rubber::MIN_RELATIVE_WALL;

use crate::failure::{CmdResult, Failure, show};
use crate::output::{emit, to_json};

/// Output format of `kandc bushing`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum Format {
    /// A table for people.
    Text,
    /// JSON: `radial_n_per_m`, `axial_n_per_m`, `torsional_nm_per_rad`, `conical_nm_per_rad`.
    Json,
}

/// Options of `kandc bushing`.
#[derive(Debug, clap::Args)]
#[command(
    allow_negative_numbers = true,
    after_help = "Every length and the modulus must be finite and greater than zero; r2 must exceed \
r1 by more than 0.1 % of r1.

Examples:
  kandc bushing --inner-radius 0.012 --outer-radius 0.030 --length 0.050 --shear-modulus 1e6
  kandc bushing --inner-radius 0.012 --outer-radius 0.030 --length 0.050 --shear-modulus 1e6 --format json"
)]
pub(crate) struct Args {
    /// Inner (sleeve) radius r1, m (> 0).
    #[arg(long, value_name = "M")]
    pub(crate) inner_radius: f64,
    /// Outer (housing) radius r2, m; greater than r1.
    #[arg(long, value_name = "M")]
    pub(crate) outer_radius: f64,
    /// Bonded length L along the axis, m (> 0).
    #[arg(long, value_name = "M")]
    pub(crate) length: f64,
    /// Shear modulus G of the rubber, Pa (> 0).
    #[arg(long, value_name = "PA")]
    pub(crate) shear_modulus: f64,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub(crate) format: Format,
}

// The help text spells the wall limit out (0.1 %); keep them in step.
const _: () = assert!(MIN_RELATIVE_WALL == 1e-3);

/// Check the options, naming them as the user typed them.
fn check(args: &Args) -> anyhow::Result<RubberBush> {
    for (option, value, unit) in [
        ("--inner-radius", args.inner_radius, "m"),
        ("--outer-radius", args.outer_radius, "m"),
        ("--length", args.length, "m"),
        ("--shear-modulus", args.shear_modulus, "Pa"),
    ] {
        if !(value.is_finite() && value > 0.0) {
            anyhow::bail!(
                "{option} {} {unit} is not allowed: it must be a finite number greater than zero",
                show(value)
            );
        }
    }
    if args.outer_radius <= args.inner_radius {
        anyhow::bail!(
            "outer radius {} m must exceed inner radius {} m",
            show(args.outer_radius),
            show(args.inner_radius)
        );
    }
    let min_outer = args.inner_radius * (1.0 + MIN_RELATIVE_WALL);
    if args.outer_radius <= min_outer {
        anyhow::bail!(
            "outer radius {} m must exceed inner radius {} m by more than {MIN_RELATIVE_WALL} of it ({} m): a thinner wall is no real bush",
            show(args.outer_radius),
            show(args.inner_radius),
            show(min_outer)
        );
    }
    Ok(RubberBush {
        inner_radius_m: args.inner_radius,
        outer_radius_m: args.outer_radius,
        length_m: args.length,
        shear_modulus_pa: args.shear_modulus,
    })
}

/// Run `kandc bushing`.
pub(crate) fn run(args: &Args) -> CmdResult {
    let bush = check(args).map_err(Failure::input)?;
    let k = bush.stiffness().map_err(Failure::input)?;
    let json = to_json("bushing", &k)?;
    let text = match args.format {
        Format::Json => json,
        Format::Text => format!(
            "bonded rubber bush: r1 = {} m, r2 = {} m, L = {} m, G = {} Pa\n\
             radial     {:>12.6e} N/m\n\
             axial      {:>12.6e} N/m\n\
             torsional  {:>12.6e} N m/rad\n\
             conical    {:>12.6e} N m/rad\n",
            show(bush.inner_radius_m),
            show(bush.outer_radius_m),
            show(bush.length_m),
            show(bush.shear_modulus_pa),
            k.radial_n_per_m,
            k.axial_n_per_m,
            k.torsional_nm_per_rad,
            k.conical_nm_per_rad,
        ),
    };
    emit(None, &text)
}
