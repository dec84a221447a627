//! Figures of the kinematics layer: `fig08` (toe) and `fig09` (camber) vs wheel travel in
//! opposite travel, inner and outer wheel, front and rear (Gao & Wu 2021, Figs 8 and 9).

use kandc_kinematics::{KinematicsError, Suspension};

use super::context::FigureContext;
use super::error::FigureError;
use super::kinematics_data::{AngleRow, Wheel, fig08_toe_rows, fig09_camber_rows};
use super::model::{Axis, Chart, Figure, Panel, Series};

/// Largest wheel travel drawn in `fig08` and `fig09`, mm: the inner wheel rebounds and the
/// outer wheel bumps by up to this much (opposite travel, the body rolling towards the
/// outside). 80 mm is the reference vehicle's travel range each way.
pub const FIG08_TRAVEL_MAX_MM: f64 = 80.0;

/// The rigid-linkage front (double wishbone) and rear (multi-link) suspensions of the
/// context's vehicle, from its hardpoint tables.
fn suspensions(ctx: &FigureContext, id: &str) -> Result<(Suspension, Suspension), FigureError> {
    let vehicle = &ctx.resolved().vehicle;
    let analysis = |stage: &str| {
        let stage = stage.to_owned();
        move |e: KinematicsError| FigureError::Analysis {
            id: id.to_owned(),
            stage,
            source: Box::new(e),
        }
    };
    let front = vehicle
        .front_kinematics()
        .map_err(analysis("front double wishbone from [front.hardpoints]"))?;
    let rear = vehicle.rear_kinematics().map_err(analysis(
        "rear multi-link from [rear.hardpoints] and [rear.members]",
    ))?;
    Ok((front, rear))
}

/// The travel step giving `ctx.budget.curve_points` samples per wheel from 0 to
/// [`FIG08_TRAVEL_MAX_MM`], m.
fn travel_step_m(ctx: &FigureContext) -> f64 {
    // Reason: curve_points is validated to at most 100 000, exact in f64.
    #[allow(clippy::cast_precision_loss)]
    let intervals = (ctx.budget.curve_points.max(2) - 1) as f64;
    FIG08_TRAVEL_MAX_MM * 1e-3 / intervals
}

/// Two panels (front, rear) with one series per wheel (inner, outer): angle vs own travel.
fn angle_figure(id: &str, title: &str, quantity: &str, rows: &[AngleRow]) -> Figure {
    let series = |wheel: Wheel, rear: bool| {
        let points = rows
            .iter()
            .filter(|r| r.wheel == wheel)
            .map(|r| (r.travel_mm, if rear { r.rear_deg } else { r.front_deg }))
            .collect();
        let name = match wheel {
            Wheel::Inner => "inner wheel (rebound)",
            Wheel::Outer => "outer wheel (bump)",
        };
        Series::line(name, points)
    };
    let panel = |axle: &str, rear: bool| {
        Panel::Chart(Chart {
            title: axle.to_owned(),
            x: Axis::new("wheel travel (+ bump)", "mm"),
            y: Axis::new(quantity, "deg"),
            series: vec![series(Wheel::Inner, rear), series(Wheel::Outer, rear)],
        })
    };
    Figure {
        id: id.to_owned(),
        title: title.to_owned(),
        panels: vec![
            panel("Front double wishbone", false),
            panel("Rear multi-link", true),
        ],
    }
}

/// `fig08`: toe angle (deg, toe-in positive) vs wheel travel in opposite travel, as the
/// paper's Fig. 8 ("Variation diagram of toe angle with wheel travel"): the inner wheel of the
/// turn rebounds (negative travel), the outer wheel bumps (positive travel), up to
/// [`FIG08_TRAVEL_MAX_MM`], `ctx.budget.curve_points` samples per wheel. Rigid linkage
/// (the opposite-travel rows of this module's data: closed-form front, general solver rear),
/// angles relative to the body.
pub fn fig08(ctx: &FigureContext) -> Result<Figure, FigureError> {
    const ID: &str = "fig08";
    let (front, rear) = suspensions(ctx, ID)?;
    let rows = fig08_toe_rows(
        &front,
        &rear,
        FIG08_TRAVEL_MAX_MM * 1e-3,
        travel_step_m(ctx),
    )
    .map_err(|e| FigureError::Analysis {
        id: ID.to_owned(),
        stage: "opposite-travel sweep".to_owned(),
        source: Box::new(e),
    })?;
    Ok(angle_figure(
        ID,
        "Toe angle vs wheel travel, opposite travel",
        "toe (+ toe-in)",
        &rows,
    ))
}

/// `fig09`: camber angle to the body (deg, top outboard positive) vs wheel travel in opposite
/// travel, as the paper's Fig. 9 ("Variation diagram of camber angle with wheel travel"); the
/// same sweep as [`fig08`] (the same rows module).
pub fn fig09(ctx: &FigureContext) -> Result<Figure, FigureError> {
    const ID: &str = "fig09";
    let (front, rear) = suspensions(ctx, ID)?;
    let rows = fig09_camber_rows(
        &front,
        &rear,
        FIG08_TRAVEL_MAX_MM * 1e-3,
        travel_step_m(ctx),
    )
    .map_err(|e| FigureError::Analysis {
        id: ID.to_owned(),
        stage: "opposite-travel sweep".to_owned(),
        source: Box::new(e),
    })?;
    Ok(angle_figure(
        ID,
        "Camber angle to the body vs wheel travel, opposite travel",
        "camber to the body (+ top outboard)",
        &rows,
    ))
}
