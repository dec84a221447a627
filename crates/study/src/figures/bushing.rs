//! Figures of the bushing layer: `fig04`, force–deflection of the vehicle's bushes (Gao & Wu
//! 2021, Fig. 4).

use kandc_bushing::{Direction, force_deflection_curve};
use kandc_vehicle::ResolvedBushing;

use super::context::FigureContext;
use super::error::FigureError;
use super::model::{Axis, Chart, Figure, Panel, Series};

/// Largest deflection drawn in `fig04`'s radial and axial panels, mm (either way). 2 mm is the
/// order of a control-arm bush's deflection under a 0.5 g cornering or braking load.
pub const FIG04_DEFLECTION_MAX_MM: f64 = 2.0;

/// Largest angle drawn in `fig04`'s torsion and tilt panels, degrees (either way). Control-arm
/// bushes twist about their axis by about ±10° over the wheel travel; tilts are smaller.
pub const FIG04_ANGLE_MAX_DEG: f64 = 10.0;

/// The legend name of a bushing: axle and name, e.g. `front lca_back`.
fn bushing_label(b: &ResolvedBushing) -> String {
    format!("{} {}", b.axle.key(), b.name)
}

/// `fig04`: force–deflection of every bush of the vehicle (left side; the right mirrors it),
/// as in the paper's Fig. 4. Four panels, one series per bush:
///
/// - radial: force (kN) vs deflection (mm) along the bush's local y (radial);
/// - axial: force (kN) vs deflection (mm) along the bush axis (local x);
/// - torsion: moment (N·m) vs angle (deg) about the bush axis;
/// - tilt: moment (N·m) vs angle (deg) about the local y (conical).
///
/// Each from `kandc_bushing::force_deflection_curve` on the bush's 6-DOF element, sampled at
/// `ctx.budget.curve_points` deflections from −max to +max ([`FIG04_DEFLECTION_MAX_MM`],
/// [`FIG04_ANGLE_MAX_DEG`]). With the linear bushes of the reference vehicle each curve is a
/// line through the origin whose slope is the bush's stiffness in that direction.
pub fn fig04(ctx: &FigureContext) -> Result<Figure, FigureError> {
    const ID: &str = "fig04";
    let vehicle = ctx.resolved();
    let n = ctx.budget.curve_points;
    let max_m = FIG04_DEFLECTION_MAX_MM * 1e-3;
    let max_rad = FIG04_ANGLE_MAX_DEG.to_radians();
    // (panel title, direction, max deflection in SI, x scale to display, y scale to display,
    // x axis, y axis).
    let panels = [
        (
            "Radial",
            Direction::Y,
            max_m,
            1e3,
            1e-3,
            Axis::new("deflection", "mm"),
            Axis::new("force", "kN"),
        ),
        (
            "Axial",
            Direction::X,
            max_m,
            1e3,
            1e-3,
            Axis::new("deflection", "mm"),
            Axis::new("force", "kN"),
        ),
        (
            "Torsion",
            Direction::Rx,
            max_rad,
            1f64.to_degrees(),
            1.0,
            Axis::new("angle", "deg"),
            Axis::new("moment", "N·m"),
        ),
        (
            "Tilt",
            Direction::Ry,
            max_rad,
            1f64.to_degrees(),
            1.0,
            Axis::new("angle", "deg"),
            Axis::new("moment", "N·m"),
        ),
    ];
    let panels = panels
        .into_iter()
        .map(|(title, direction, max, x_scale, y_scale, x, y)| {
            let series = vehicle
                .bushings
                .iter()
                .map(|b| {
                    let points = force_deflection_curve(&b.element(), direction, max, n)
                        .into_iter()
                        .map(|(q, f)| (q * x_scale, f * y_scale))
                        .collect();
                    Series::line(&bushing_label(b), points)
                })
                .collect();
            Panel::Chart(Chart {
                title: title.to_owned(),
                x,
                y,
                series,
            })
        })
        .collect();
    Ok(Figure {
        id: ID.to_owned(),
        title: "Force-deflection of the vehicle's rubber bushes (left side)".to_owned(),
        panels,
    })
}
