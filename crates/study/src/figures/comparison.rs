//! Original vs optimised vehicle (paper Figs 34-41): frequency responses at the test speed
//! and steady-state constant-radius cornering, each curve from the handling crate's row
//! functions (the handling rows beside the figures) on the two vehicles' parameters.
//!
//! Figs 40-41 use the non-linear tyres (PAC2002 lateral characteristic of the vehicle file
//! with lateral load transfer) so that the curves bend towards the limit as the paper's do.
//! The file gives one unsprung mass for the whole car; it is split between the axles in
//! proportion to the static axle loads, with its centre at the wheel-centre height.

use kandc_handling3dof::VehicleParams;
use kandc_kinematics::VehicleKc;
use kandc_vehicle::Vehicle;
use kandc_vehicle::params::nonlinear_tyres;

use super::context::FigureContext;
use super::error::FigureError;
use super::handling_data as hf;
use super::model::{Axis, Chart, Figure, Panel, Series};
use crate::study::StudyResult;

fn analysis(id: &str, stage: &str) -> impl FnOnce(kandc_handling3dof::Error) -> FigureError {
    let (id, stage) = (id.to_owned(), stage.to_owned());
    move |e| FigureError::Analysis {
        id,
        stage,
        source: Box::new(e),
    }
}

type Curve = fn(&VehicleParams) -> Result<Vec<(f64, f64)>, kandc_handling3dof::Error>;

fn overlay(
    id: &str,
    title: &str,
    y: Axis,
    x: Axis,
    r: &StudyResult,
    curve: Curve,
) -> Result<Figure, FigureError> {
    let orig = curve(&r.params_original).map_err(analysis(id, "original vehicle"))?;
    let opt = curve(&r.params_optimised).map_err(analysis(id, "optimised vehicle"))?;
    Ok(Figure {
        id: id.to_owned(),
        title: title.to_owned(),
        panels: vec![Panel::Chart(Chart {
            title: format!("{} vs {}", y.quantity, x.quantity),
            x,
            y,
            series: vec![
                Series::line("original vehicle", orig),
                Series::line("optimised vehicle", opt),
            ],
        })],
    })
}

fn freq() -> Axis {
    Axis::new("frequency", "Hz")
}

fn c34(p: &VehicleParams) -> Result<Vec<(f64, f64)>, kandc_handling3dof::Error> {
    Ok(hf::fig34(p)?
        .iter()
        .map(|r| (r.freq_hz, r.yaw_rate_gain_per_s))
        .collect())
}
fn c35(p: &VehicleParams) -> Result<Vec<(f64, f64)>, kandc_handling3dof::Error> {
    Ok(hf::fig35(p)?
        .iter()
        .map(|r| (r.freq_hz, r.lat_acc_lag_behind_yaw_rate_s))
        .collect())
}
fn c36(p: &VehicleParams) -> Result<Vec<(f64, f64)>, kandc_handling3dof::Error> {
    Ok(hf::fig36(p)?
        .iter()
        .map(|r| (r.freq_hz, r.roll_gain_deg_per_g))
        .collect())
}
fn c37(p: &VehicleParams) -> Result<Vec<(f64, f64)>, kandc_handling3dof::Error> {
    Ok(hf::fig37(p)?
        .iter()
        .map(|r| (r.freq_hz, r.roll_gain_deg_per_g))
        .collect())
}
fn c38(p: &VehicleParams) -> Result<Vec<(f64, f64)>, kandc_handling3dof::Error> {
    Ok(hf::fig38(p)?
        .iter()
        .map(|r| (r.freq_hz, r.lat_acc_delay_s))
        .collect())
}
fn c39(p: &VehicleParams) -> Result<Vec<(f64, f64)>, kandc_handling3dof::Error> {
    Ok(hf::fig39(p)?
        .iter()
        .map(|r| (r.freq_hz, r.lat_acc_delay_s))
        .collect())
}

fn steady(
    id: &str,
    title: &str,
    r: &StudyResult,
    v: &Vehicle,
    roll: bool,
) -> Result<Figure, FigureError> {
    let rows =
        |p: &VehicleParams, kc: &VehicleKc, which: &str| -> Result<Vec<(f64, f64)>, FigureError> {
            let tyres = nonlinear_tyres(v, kc).map_err(|e| FigureError::Analysis {
                id: id.to_owned(),
                stage: format!("{which}: the non-linear tyres"),
                source: Box::new(e),
            })?;
            let rows = hf::fig40_41(p, Some(&tyres)).map_err(analysis(id, which))?;
            Ok(rows
                .iter()
                .map(|s| {
                    (
                        s.lat_acc_g,
                        if roll {
                            s.roll_deg
                        } else {
                            s.steering_wheel_deg
                        },
                    )
                })
                .collect())
        };
    let orig = rows(&r.params_original, &r.kc_original, "original vehicle")?;
    let opt = rows(&r.params_optimised, &r.kc_optimised, "optimised vehicle")?;
    let y = if roll {
        Axis::new("roll angle", "deg")
    } else {
        Axis::new("steering-wheel angle", "deg")
    };
    Ok(Figure {
        id: id.to_owned(),
        title: title.to_owned(),
        panels: vec![Panel::Chart(Chart {
            title: format!("{}, constant radius {} m", y.quantity, hf::STEADY_RADIUS_M),
            x: Axis::new("lateral acceleration", "g"),
            y,
            series: vec![
                Series::line("original vehicle", orig),
                Series::line("optimised vehicle", opt),
            ],
        })],
    })
}

/// Figs 34-41 of a study result (`vehicle`: the study's vehicle, for the non-linear tyres).
pub fn comparison_figures(r: &StudyResult, vehicle: &Vehicle) -> Result<Vec<Figure>, FigureError> {
    Ok(vec![
        overlay(
            "fig34",
            "Yaw-rate gain relative to steering-wheel angle",
            Axis::new("yaw-rate gain", "1/s"),
            freq(),
            r,
            c34,
        )?,
        overlay(
            "fig35",
            "Delay of lateral acceleration behind yaw rate",
            Axis::new("lateral-acceleration lag behind yaw rate", "s"),
            freq(),
            r,
            c35,
        )?,
        overlay(
            "fig36",
            "Roll-angle gain relative to lateral acceleration",
            Axis::new("roll gain", "deg/g"),
            freq(),
            r,
            c36,
        )?,
        overlay(
            "fig37",
            "Roll-angle gain relative to lateral acceleration, near 0.5 Hz",
            Axis::new("roll gain", "deg/g"),
            freq(),
            r,
            c37,
        )?,
        overlay(
            "fig38",
            "Delay of lateral acceleration behind steering-wheel angle",
            Axis::new("lateral-acceleration delay", "s"),
            freq(),
            r,
            c38,
        )?,
        overlay(
            "fig39",
            "Delay of lateral acceleration behind steering-wheel angle, near 0.5 Hz",
            Axis::new("lateral-acceleration delay", "s"),
            freq(),
            r,
            c39,
        )?,
        steady(
            "fig40",
            "Steering-wheel angle vs lateral acceleration",
            r,
            vehicle,
            false,
        )?,
        steady(
            "fig41",
            "Roll angle vs lateral acceleration",
            r,
            vehicle,
            true,
        )?,
    ])
}

fn from_ctx(ctx: &FigureContext, id: &str) -> Result<Figure, FigureError> {
    let r = ctx.study(id)?;
    comparison_figures(r, &ctx.resolved().vehicle)?
        .into_iter()
        .find(|f| f.id == id)
        .ok_or_else(|| FigureError::UnknownFigure {
            id: id.to_owned(),
            known: "fig34-fig41".to_owned(),
        })
}

macro_rules! registered {
    ($($name:ident),*) => {$(
        #[doc = concat!("Paper ", stringify!($name), ", original vs optimised vehicle (default study settings).")]
        pub fn $name(ctx: &FigureContext) -> Result<Figure, FigureError> {
            from_ctx(ctx, stringify!($name))
        }
    )*};
}

registered!(fig34, fig35, fig36, fig37, fig38, fig39, fig40, fig41);
