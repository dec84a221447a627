//! Compliance curves at the left wheel: toe, camber and every bushing's force and moment under
//! a lateral force, a longitudinal force or an aligning torque, swept over a range (paper
//! Figs 11-12 and 14-19).
//!
//! Each point is a full non-linear equilibrium (Newton from the neighbouring point of the
//! sweep), the wheel centres held at design height by the rig's vertical supports. Loads are
//! the ground's forces on the tyre, in vehicle axes: a lateral force `Fy` and a braking force
//! (`Fx < 0`) at the contact patch, a driving force (`Fx > 0`) at the wheel centre (the drive
//! torque is reacted by the drive shaft, not the knuckle), an aligning torque `Mz` about +z.
//! In parallel loading both wheels get the same force in vehicle axes; in opposite loading the
//! right wheel gets the opposite one.

use nalgebra::Vector3;
use serde::Serialize;

use crate::alignment::toe_camber;
use crate::assembly::bushing_wrench;
use crate::error::Error;
use crate::model::Load;
use crate::solver::{Equilibrium, SolverSettings, solve_equilibrium};
use crate::suspension::SuspensionModel;

/// What is applied at the tyre.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum LoadKind {
    /// Lateral force `Fy` at the contact patch. Unit: N.
    Lateral,
    /// Longitudinal force `Fx`: braking (negative) at the contact patch, driving (positive) at
    /// the wheel centre. Unit: N.
    Longitudinal,
    /// Aligning torque `Mz` about +z. Unit: N m.
    Aligning,
}

/// How the right wheel is loaded relative to the left.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum LoadMode {
    /// The same load on both wheels, in vehicle axes.
    Parallel,
    /// The opposite load on the right wheel.
    Opposite,
}

/// One point of a compliance curve (left wheel).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CurvePoint {
    /// The load on the left wheel (N, or N m for the aligning torque).
    pub load: f64,
    /// Toe of the left wheel (positive toe-in). Unit: rad.
    pub toe_rad: f64,
    /// Camber of the left wheel (positive top outboard). Unit: rad.
    pub camber_rad: f64,
    /// Every left bushing's `[fx, fy, fz, mx, my, mz]` in its own frame: the force and moment
    /// the arm exerts on the chassis through the bush, static preload included. Unit: N, N m.
    pub bushings: Vec<[f64; 6]>,
    /// Newton iterations used.
    pub iterations: usize,
}

/// The dead loads of one load case (`value` on the left wheel).
#[must_use]
pub fn load_case(model: &SuspensionModel, kind: LoadKind, mode: LoadMode, value: f64) -> Vec<Load> {
    model
        .corners
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let v = if i > 0 && mode == LoadMode::Opposite {
                -value
            } else {
                value
            };
            let (at, force, moment) = match kind {
                LoadKind::Lateral => (c.contact_patch, Vector3::new(0.0, v, 0.0), Vector3::zeros()),
                LoadKind::Longitudinal if value < 0.0 => {
                    (c.contact_patch, Vector3::new(v, 0.0, 0.0), Vector3::zeros())
                }
                LoadKind::Longitudinal => {
                    (c.wheel_centre, Vector3::new(v, 0.0, 0.0), Vector3::zeros())
                }
                LoadKind::Aligning => (c.wheel_centre, Vector3::zeros(), Vector3::new(0.0, 0.0, v)),
            };
            Load {
                body: c.knuckle,
                at,
                force,
                moment,
            }
        })
        .collect()
}

/// Solve one load case from `start`.
pub fn solve_load_case(
    model: &SuspensionModel,
    kind: LoadKind,
    mode: LoadMode,
    value: f64,
    start: &Equilibrium,
    settings: &SolverSettings,
) -> Result<Equilibrium, Error> {
    if !value.is_finite() {
        return Err(Error::NotFinite {
            what: "load".to_owned(),
            value,
        });
    }
    solve_equilibrium(
        &model.model,
        &load_case(model, kind, mode, value),
        start,
        settings,
    )
}

/// The curve point of a converged equilibrium.
#[must_use]
pub fn curve_point(model: &SuspensionModel, eq: &Equilibrium, load: f64) -> CurvePoint {
    let c = &model.corners[0];
    let spin = eq.state.rotation[c.knuckle] * c.spin_axis;
    let (toe_rad, camber_rad) = toe_camber(&spin, c.side);
    let n = model.bushing_names.len();
    let bushings = model.model.bushings[c.first_bushing..c.first_bushing + n]
        .iter()
        .map(|b| {
            let w = bushing_wrench(&model.model, &eq.state, b);
            [w[0], w[1], w[2], w[3], w[4], w[5]]
        })
        .collect();
    CurvePoint {
        load,
        toe_rad,
        camber_rad,
        bushings,
        iterations: eq.iterations,
    }
}

/// The values `min, min + step, ..., max` (the last within 1e-9 of a step of `max`).
pub fn range_values(min: f64, max: f64, step: f64) -> Result<Vec<f64>, Error> {
    let bad = |reason: &str| Error::BadRange {
        min,
        max,
        step,
        reason: reason.to_owned(),
    };
    if !(min.is_finite() && max.is_finite() && step.is_finite()) {
        return Err(bad("every value must be finite"));
    }
    if step <= 0.0 {
        return Err(bad("the step must be greater than zero"));
    }
    if max < min {
        return Err(bad("max must not be less than min"));
    }
    let n = ((max - min) / step + 1e-9).floor();
    if n > 100_000.0 {
        return Err(bad("more than 100000 points"));
    }
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let n = n as usize;
    Ok((0..=n).map(|i| min + step * i as f64).collect())
}

/// Sweep a load over `values` (any order); each point starts from the converged neighbour
/// nearer to zero load, the first ones from the design state.
pub fn sweep(
    model: &SuspensionModel,
    kind: LoadKind,
    mode: LoadMode,
    values: &[f64],
    settings: &SolverSettings,
) -> Result<Vec<CurvePoint>, Error> {
    let mut order: Vec<usize> = (0..values.len()).collect();
    order.sort_by(|&a, &b| values[a].abs().total_cmp(&values[b].abs()));
    let mut out: Vec<Option<CurvePoint>> = vec![None; values.len()];
    let mut last_pos = model.design.clone();
    let mut last_neg = model.design.clone();
    for i in order {
        let v = values[i];
        let start = if v >= 0.0 { &last_pos } else { &last_neg };
        let eq = solve_load_case(model, kind, mode, v, start, settings)?;
        out[i] = Some(curve_point(model, &eq, v));
        if v >= 0.0 {
            last_pos = eq;
        } else {
            last_neg = eq;
        }
    }
    Ok(out.into_iter().flatten().collect())
}
