//! `fig_full_vehicle`: the non-linear full-vehicle model of the vehicle in three standard
//! manoeuvres: the ISO 7401 step's time histories, the ISO 4138 constant radius's steering
//! and roll against lateral acceleration, and the ISO 3888-2 lane change's path among its
//! cones.

use kandc_dynamics::{Manoeuvre, Metrics};

use super::context::FigureContext;
use super::error::FigureError;
use super::model::{Axis, Chart, Figure, Panel, PointClass, Series};
use crate::full_vehicle::{FullVehicle, HistoryRow};
use crate::full_vehicle_set::FullVehicleSettings;

/// Columns of a [`HistoryRow`] drawn from the step: yaw rate, lateral acceleration, sideslip,
/// roll, steering wheel (indices into [`crate::full_vehicle::VEHICLE_COLUMNS`]).
const STEP_COLUMNS: [(usize, &str, &str); 4] = [
    (2, "yaw rate", "deg/s"),
    (3, "lateral acceleration", "m/s²"),
    (5, "roll", "deg"),
    (7, "steering-wheel angle", "deg"),
];

/// The figure (module doc), with the study's settings of the manoeuvres
/// ([`FullVehicleSettings::study`]): a 20 deg step at 100 km/h, a 100 m circle with the
/// speed raised at 0.5 m/s² to the limit, the lane change at 55 km/h
/// ([`crate::full_vehicle_set::STUDY_LANE_CHANGE_KMH`]).
///
/// Units at this edge only: deg, deg/s and m/s² through [`HistoryRow`] (the one
/// conversion), the constant radius's curves as its metrics give them (deg against m/s²),
/// the path in m in the course frame (x along the track from its entry gate, y to the left).
pub fn fig_full_vehicle(ctx: &FigureContext) -> Result<Figure, FigureError> {
    const ID: &str = "fig_full_vehicle";
    let analysis = |stage: &str, e: crate::StudyError| FigureError::Analysis {
        id: ID.to_owned(),
        stage: stage.to_owned(),
        source: Box::new(e),
    };
    let car = FullVehicle::of(ctx.resolved()).map_err(|e| analysis("the model", e))?;
    let set = FullVehicleSettings::study();
    let step = car
        .run(&Manoeuvre::Step(set.step), None)
        .map_err(|e| analysis("the step", e))?;
    let rows: Vec<HistoryRow> = step.histories[0].iter().map(HistoryRow::from).collect();
    let mut panels: Vec<Panel> = STEP_COLUMNS
        .iter()
        .map(|&(k, name, unit)| {
            Panel::Chart(Chart {
                title: format!("Step steer: {name}"),
                x: Axis::new("time", "s"),
                y: Axis::new(name, unit),
                series: vec![Series::line(
                    name,
                    rows.iter().map(|r| (r.values[0], r.values[k])).collect(),
                )],
            })
        })
        .collect();
    let cr = car
        .run(&Manoeuvre::ConstantRadius(set.constant_radius), None)
        .map_err(|e| analysis("the constant radius", e))?;
    if let Metrics::ConstantRadius(m) = &cr.metrics {
        let curve = |f: fn(&kandc_dynamics::metrics::SteadyPoint) -> f64| {
            m.curves
                .iter()
                .map(|p| (p.lat_acc_m_per_s2, f(p)))
                .collect()
        };
        panels.push(Panel::Chart(Chart {
            title: "Constant radius 100 m: steering".to_owned(),
            x: Axis::new("lateral acceleration", "m/s²"),
            y: Axis::new("angle", "deg"),
            series: vec![
                Series::line("steering wheel", curve(|p| p.steering_wheel_deg)),
                Series::line("road wheel", curve(|p| p.road_wheel_deg)),
            ],
        }));
        panels.push(Panel::Chart(Chart {
            title: "Constant radius 100 m: roll and sideslip".to_owned(),
            x: Axis::new("lateral acceleration", "m/s²"),
            y: Axis::new("angle", "deg"),
            series: vec![
                Series::line("roll", curve(|p| p.roll_deg)),
                Series::line("sideslip", curve(|p| p.sideslip_deg)),
            ],
        }));
    }
    let dlc = car
        .run(&Manoeuvre::LaneChange(set.lane_change), None)
        .map_err(|e| analysis("the lane change", e))?;
    if let Metrics::LaneChange(m) = &dlc.metrics {
        let cone = |i: usize| (m.cones[i].x_m, m.cones[i].y_m);
        let (struck, clear): (Vec<usize>, Vec<usize>) =
            (0..m.cones.len()).partition(|i| m.struck.contains(i));
        let mut series = vec![
            Series::line("centre of mass", m.path_m.clone()),
            Series::points(
                "cones",
                PointClass::Highlighted,
                clear.into_iter().map(cone).collect(),
            ),
        ];
        if !struck.is_empty() {
            series.push(Series::points(
                "cones struck",
                PointClass::Chosen,
                struck.into_iter().map(cone).collect(),
            ));
        }
        panels.push(Panel::Chart(Chart {
            title: "ISO 3888-2 lane change at 55 km/h: path".to_owned(),
            x: Axis::new("x", "m"),
            y: Axis::new("y", "m"),
            series,
        }));
    }
    let fig = Figure {
        id: ID.to_owned(),
        title: "Full-vehicle model: step steer, constant radius, lane change".to_owned(),
        panels,
    };
    fig.validate()?;
    Ok(fig)
}
