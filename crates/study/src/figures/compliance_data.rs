//! The data of the paper's compliance figures (Figs 11-12 and 14-19) for a vehicle, as plain
//! tables with named columns (units in the names), left wheel, parallel loading, wheel centres
//! held at design height.
//!
//! - fig11 / fig12: front bushings' force along their x (axis) and moment about x vs lateral
//!   force; fig14 / fig15: the same for the rear bushings.
//! - fig16 / fig18: front / rear toe and camber vs lateral force.
//! - fig17 / fig19: front / rear toe and camber vs longitudinal force (braking at the contact
//!   patch, driving at the wheel centre).
//!
//! Forces from -3000 to 3000 N in 250 N steps.

use serde::Serialize;

use kandc_compliance::Error;
use kandc_compliance::curves::{CurvePoint, LoadKind, LoadMode, range_values, sweep};
use kandc_compliance::solver::SolverSettings;
use kandc_compliance::suspension::{Joints, Layout, SuspensionModel};
use kandc_vehicle::suspension::suspension_input;
use kandc_vehicle::{Axle, ResolvedVehicle};

/// A figure's data: column names (with units) and rows of numbers.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub(crate) struct FigureTable {
    /// Figure id, e.g. `fig11`.
    pub id: &'static str,
    /// Column names, the first is the independent variable.
    pub columns: Vec<String>,
    /// One row per load value.
    pub rows: Vec<Vec<f64>>,
}

fn curve(
    vehicle: &ResolvedVehicle,
    axle: Axle,
    kind: LoadKind,
) -> Result<(SuspensionModel, Vec<CurvePoint>), Error> {
    let model = SuspensionModel::build(
        axle.key(),
        &suspension_input(vehicle, axle),
        Layout::Axle,
        Joints::Bushings,
    )?;
    let values = range_values(-3000.0, 3000.0, 250.0)?;
    let pts = sweep(
        &model,
        kind,
        LoadMode::Parallel,
        &values,
        &SolverSettings::default(),
    )?;
    Ok((model, pts))
}

fn bushing_table(
    id: &'static str,
    vehicle: &ResolvedVehicle,
    axle: Axle,
    component: usize,
    suffix: &str,
) -> Result<FigureTable, Error> {
    let (model, pts) = curve(vehicle, axle, LoadKind::Lateral)?;
    let mut columns = vec!["lateral_force_n".to_owned()];
    columns.extend(model.bushing_names.iter().map(|n| format!("{n}_{suffix}")));
    let rows = pts
        .iter()
        .map(|p| {
            std::iter::once(p.load)
                .chain(p.bushings.iter().map(|b| b[component]))
                .collect()
        })
        .collect();
    Ok(FigureTable { id, columns, rows })
}

fn alignment_table(
    id: &'static str,
    vehicle: &ResolvedVehicle,
    axle: Axle,
    kind: LoadKind,
) -> Result<FigureTable, Error> {
    let (_, pts) = curve(vehicle, axle, kind)?;
    let x = if kind == LoadKind::Lateral {
        "lateral_force_n"
    } else {
        "longitudinal_force_n"
    };
    let columns = vec![x.to_owned(), "toe_deg".to_owned(), "camber_deg".to_owned()];
    let rows = pts
        .iter()
        .map(|p| vec![p.load, p.toe_rad.to_degrees(), p.camber_rad.to_degrees()])
        .collect();
    Ok(FigureTable { id, columns, rows })
}

/// Fig. 11: front bushings' force along their axis (N) vs lateral force.
pub(crate) fn fig11(vehicle: &ResolvedVehicle) -> Result<FigureTable, Error> {
    bushing_table("fig11", vehicle, Axle::Front, 0, "fx_n")
}

/// Fig. 12: front bushings' moment about their axis (N m) vs lateral force.
pub(crate) fn fig12(vehicle: &ResolvedVehicle) -> Result<FigureTable, Error> {
    bushing_table("fig12", vehicle, Axle::Front, 3, "mx_nm")
}

/// Fig. 14: rear bushings' force along their axis (N) vs lateral force.
pub(crate) fn fig14(vehicle: &ResolvedVehicle) -> Result<FigureTable, Error> {
    bushing_table("fig14", vehicle, Axle::Rear, 0, "fx_n")
}

/// Fig. 15: rear bushings' moment about their axis (N m) vs lateral force.
pub(crate) fn fig15(vehicle: &ResolvedVehicle) -> Result<FigureTable, Error> {
    bushing_table("fig15", vehicle, Axle::Rear, 3, "mx_nm")
}

/// Fig. 16: front toe and camber (deg) vs lateral force.
pub(crate) fn fig16(vehicle: &ResolvedVehicle) -> Result<FigureTable, Error> {
    alignment_table("fig16", vehicle, Axle::Front, LoadKind::Lateral)
}

/// Fig. 17: front toe and camber (deg) vs longitudinal force.
pub(crate) fn fig17(vehicle: &ResolvedVehicle) -> Result<FigureTable, Error> {
    alignment_table("fig17", vehicle, Axle::Front, LoadKind::Longitudinal)
}

/// Fig. 18: rear toe and camber (deg) vs lateral force.
pub(crate) fn fig18(vehicle: &ResolvedVehicle) -> Result<FigureTable, Error> {
    alignment_table("fig18", vehicle, Axle::Rear, LoadKind::Lateral)
}

/// Fig. 19: rear toe and camber (deg) vs longitudinal force.
pub(crate) fn fig19(vehicle: &ResolvedVehicle) -> Result<FigureTable, Error> {
    alignment_table("fig19", vehicle, Axle::Rear, LoadKind::Longitudinal)
}
