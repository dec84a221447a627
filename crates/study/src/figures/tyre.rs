//! Figures of the tyre layer: `fig_tyre`, the steady-state force curves of the reference
//! PAC2002 tyre file.

use kandc_tyre::{Pac2002, SlipInput, parse_tir};

use super::context::FigureContext;
use super::error::FigureError;
use super::model::{Axis, Chart, Figure, Panel, Series};

/// The reference tyre file (`fixtures/tyres/Sedan_Pac02Tire.tir`, a 245/40 R 18 PAC2002
/// file, `TYRESIDE = 'LEFT'`), embedded: the tyre `fig_tyre` draws.
pub const REFERENCE_TYRE_TIR: &str = include_str!("../../../../fixtures/tyres/Sedan_Pac02Tire.tir");

/// Largest slip angle drawn in `fig_tyre`'s lateral panel, degrees (either way): past the
/// peak of the lateral force (near 9° at the nominal load) into the sliding range.
pub const FIG_TYRE_SLIP_ANGLE_MAX_DEG: f64 = 15.0;

/// Largest slip ratio drawn in `fig_tyre`'s longitudinal and combined-slip panels (either
/// way): past the peak of the longitudinal force (near 0.15).
pub const FIG_TYRE_SLIP_RATIO_MAX: f64 = 0.3;

/// The loads of the pure-slip panels, as fractions of the file's nominal load `FNOMIN`.
pub const FIG_TYRE_LOAD_FRACTIONS: [f64; 3] = [0.5, 1.0, 1.5];

/// The slip angles of the combined-slip panel, degrees.
pub const FIG_TYRE_COMBINED_SLIP_ANGLES_DEG: [f64; 3] = [2.0, 4.0, 8.0];

/// The number of samples of each `fig_tyre` curve for a budget of `curve_points`:
/// `3 (max(curve_points, 21) − 1) + 1` (61 by default), odd so that zero slip is a sample.
#[must_use]
pub fn fig_tyre_samples(curve_points: usize) -> usize {
    3 * (curve_points.max(21) - 1) + 1
}

/// `n` values evenly spaced from `−max` to `max`.
fn symmetric_grid(max: f64, n: usize) -> impl Iterator<Item = f64> {
    #[allow(clippy::cast_precision_loss)] // Reason: sample counts are far below 2^52.
    let step = 2.0 * max / (n - 1) as f64;
    #[allow(clippy::cast_precision_loss)]
    (0..n).map(move |i| -max + step * i as f64)
}

/// `fig_tyre`: steady-state forces of the reference tyre ([`REFERENCE_TYRE_TIR`]) from
/// `kandc_tyre::Pac2002::evaluate_planar` (PAC2002 Magic Formula, Pacejka 2012 §4.3.2), at
/// zero inclination. Three panels:
///
/// - (a) lateral force `Fy` (kN) vs slip angle `α` (deg, ±[`FIG_TYRE_SLIP_ANGLE_MAX_DEG`]) at
///   `κ = 0` and `Fz` = 0.5, 1, 1.5 `FNOMIN` ([`FIG_TYRE_LOAD_FRACTIONS`]). Read: the slope
///   at the origin (cornering stiffness `Kyα`) grows less than in proportion to the load,
///   the peak `|Fy|` too (friction falls with load, `pDy2 < 0`); the file's horizontal and
///   vertical shifts (ply-steer, conicity) nearly cancel at `α = 0` (`|Fy| < 40 N`).
/// - (b) longitudinal force `Fx` (kN) vs slip ratio `κ` (±[`FIG_TYRE_SLIP_RATIO_MAX`]) at
///   `α = 0`, the same loads. Read: slip stiffness and peak `Fx` (about 0.15 slip), then the
///   fall into sliding; the horizontal shift leaves `Fx` of 0.05–0.3 kN at `κ = 0`.
/// - (c) combined slip at `Fz = FNOMIN`: `Fy` vs `Fx` (kN) with `κ` swept over
///   ±[`FIG_TYRE_SLIP_RATIO_MAX`], one series per slip angle
///   ([`FIG_TYRE_COMBINED_SLIP_ANGLES_DEG`]), and the friction ellipse of the pure-slip peaks
///   (`(Fx/Dx)² + (Fy/Dy)² = 1`, `Dx = μx Fz`, `Dy = μy Fz`, (4.E12), (4.E22)). Read: this
///   file has none of the combined-slip coefficients (`RBX*`, `RCX1`, `RBY*`, `RCY1`, `RVY*`
///   …), so the weights `Gxα` (4.E51) and `Gyκ` (4.E59) are 1: `Fx` is the pure-slip `Fx(κ)`
///   and `Fy` the pure-slip `Fy(α)` whatever the other slip, each series is a horizontal
///   line, and the resultant leaves the ellipse; a vehicle model driven hard in combined slip
///   with this file overestimates the grip.
///
/// Axes and signs: the file's TYDEX W axes (`x_W` forward along the wheel heading, `y_W` to
/// the left, `z_W` up), the forces of the road on the tyre, for the tyre as the file
/// describes it (`TYRESIDE = 'LEFT'`, unmirrored). A positive slip angle (contact centre
/// moving towards `+y_W`) gives a negative `Fy`; a positive (driving) slip ratio gives a
/// positive `Fx`.
///
/// Each curve has [`fig_tyre_samples`]`(ctx.budget.curve_points)` points.
pub fn fig_tyre(ctx: &FigureContext) -> Result<Figure, FigureError> {
    const ID: &str = "fig_tyre";
    let analysis = |stage: &str, e: kandc_tyre::Error| FigureError::Analysis {
        id: ID.to_owned(),
        stage: stage.to_owned(),
        source: Box::new(e),
    };
    let tyre = parse_tir(REFERENCE_TYRE_TIR)
        .map_err(|e| analysis("parsing the reference tyre file", e))?
        .tyre;
    let n = fig_tyre_samples(ctx.budget.curve_points);
    let fz_nom = tyre.nominal_load_n;
    let eval = |fz_n: f64, slip_ratio: f64, slip_angle_rad: f64| {
        let input = SlipInput {
            fz_n,
            slip_ratio,
            slip_angle_rad,
            camber_rad: 0.0,
            speed_m_per_s: tyre.measurement_speed_m_per_s,
        };
        tyre.evaluate_planar(&input)
            .map(|(f, _)| (f.fx_n * 1e-3, f.fy_n * 1e-3))
            .map_err(|e| analysis("the tyre force evaluation", e))
    };

    let mut lateral = Vec::new();
    let mut longitudinal = Vec::new();
    for fraction in FIG_TYRE_LOAD_FRACTIONS {
        let fz = fraction * fz_nom;
        let name = format!("Fz = {:.2} kN ({fraction} FNOMIN)", fz * 1e-3);
        let fy = symmetric_grid(FIG_TYRE_SLIP_ANGLE_MAX_DEG, n)
            .map(|a_deg| Ok((a_deg, eval(fz, 0.0, a_deg.to_radians())?.1)))
            .collect::<Result<_, FigureError>>()?;
        lateral.push(Series::line(&name, fy));
        let fx = symmetric_grid(FIG_TYRE_SLIP_RATIO_MAX, n)
            .map(|k| Ok((k, eval(fz, k, 0.0)?.0)))
            .collect::<Result<_, FigureError>>()?;
        longitudinal.push(Series::line(&name, fx));
    }

    let mut combined = FIG_TYRE_COMBINED_SLIP_ANGLES_DEG
        .iter()
        .map(|&a_deg| {
            let points = symmetric_grid(FIG_TYRE_SLIP_RATIO_MAX, n)
                .map(|k| eval(fz_nom, k, a_deg.to_radians()))
                .collect::<Result<_, FigureError>>()?;
            Ok(Series::line(&format!("α = {a_deg} deg"), points))
        })
        .collect::<Result<Vec<_>, FigureError>>()?;
    combined.push(Series::line(
        "friction ellipse (pure-slip peaks)",
        friction_ellipse(&tyre, fz_nom, n),
    ));

    let chart = |title: &str, x: Axis, y: Axis, series| {
        Panel::Chart(Chart {
            title: title.to_owned(),
            x,
            y,
            series,
        })
    };
    Ok(Figure {
        id: ID.to_owned(),
        title: "Steady-state forces of the reference PAC2002 tyre (TYDEX W axes, zero camber)"
            .to_owned(),
        panels: vec![
            chart(
                "(a) Lateral force, pure slip",
                Axis::new("slip angle", "deg"),
                Axis::new("Fy", "kN"),
                lateral,
            ),
            chart(
                "(b) Longitudinal force, pure slip",
                Axis::new("slip ratio", "-"),
                Axis::new("Fx", "kN"),
                longitudinal,
            ),
            chart(
                "(c) Combined slip at FNOMIN",
                Axis::new("Fx", "kN"),
                Axis::new("Fy", "kN"),
                combined,
            ),
        ],
    })
}

/// The ellipse `(Fx/Dx)² + (Fy/Dy)² = 1` of the pure-slip peaks at load `fz_n`, in kN, `n`
/// points from angle −π round to π; the rounding residue of `sin π` (1e-16) is written as 0.
fn friction_ellipse(tyre: &Pac2002, fz_n: f64, n: usize) -> Vec<(f64, f64)> {
    let (mu_x, mu_y) = tyre.friction_coefficients(fz_n, 0.0);
    let (dx, dy) = (mu_x * fz_n * 1e-3, mu_y * fz_n * 1e-3);
    let clean = |v: f64| if v.abs() < 1e-12 { 0.0 } else { v };
    symmetric_grid(std::f64::consts::PI, n)
        .map(|t| (clean(dx * t.cos()), clean(dy * t.sin())))
        .collect()
}
