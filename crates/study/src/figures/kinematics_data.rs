//! Data sets of the paper's Figs 8 and 9: toe and camber vs wheel travel in opposite travel,
//! inner and outer wheel, front and rear. Plain rows; the study crate draws them.
//!
//! In opposite travel with amplitude `a`, the outer wheel of the turn bumps by `a` and the
//! inner wheel rebounds by `a` (the body rolls towards the outside). Each row gives one wheel's
//! own travel: negative for the inner wheel, positive for the outer one, as in the paper's
//! figures, whose text reads "during the wheel travel downward, the toe angle of the front
//! suspension wheel (the inner wheel when turning) …". Angles relative to the body, toe-in
//! positive, camber top-outboard positive.

use serde::Serialize;

use kandc_kinematics::sweep::{sweep_opposite, travel_values};
use kandc_kinematics::{KinematicsError, Method, Suspension, WheelKinematics};

/// Which wheel of the axle in a turn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub(crate) enum Wheel {
    /// The wheel on the inside of the turn (rebound in roll).
    Inner,
    /// The wheel on the outside of the turn (bump in roll).
    Outer,
}

/// One row of Fig. 8 (toe) or Fig. 9 (camber).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub(crate) struct AngleRow {
    /// Which wheel.
    pub wheel: Wheel,
    /// That wheel's travel (mm, positive in bump).
    pub travel_mm: f64,
    /// Front axle's angle (deg).
    pub front_deg: f64,
    /// Rear axle's angle (deg).
    pub rear_deg: f64,
}

fn rows(
    front: &Suspension,
    rear: &Suspension,
    max_travel_m: f64,
    step_m: f64,
    angle: impl Fn(&WheelKinematics) -> f64,
) -> Result<Vec<AngleRow>, KinematicsError> {
    let amps = travel_values(0.0, max_travel_m, step_m)?;
    let f = sweep_opposite(front, &amps, Method::ClosedForm)?;
    let r = sweep_opposite(rear, &amps, Method::General)?;
    let mut out = Vec::with_capacity(2 * amps.len());
    // Inner wheels, from the largest rebound up to the design position.
    for (pf, pr) in f.iter().zip(&r).rev() {
        out.push(AngleRow {
            wheel: Wheel::Inner,
            travel_mm: pf.right.travel_m * 1e3,
            front_deg: angle(&pf.right).to_degrees(),
            rear_deg: angle(&pr.right).to_degrees(),
        });
    }
    for (pf, pr) in f.iter().zip(&r) {
        out.push(AngleRow {
            wheel: Wheel::Outer,
            travel_mm: pf.left.travel_m * 1e3,
            front_deg: angle(&pf.left).to_degrees(),
            rear_deg: angle(&pr.left).to_degrees(),
        });
    }
    Ok(out)
}

/// Fig. 8: toe (deg, positive toe-in) of the inner and outer wheels vs their travel in opposite
/// travel up to `max_travel_m`, front and rear.
pub(crate) fn fig08_toe_rows(
    front: &Suspension,
    rear: &Suspension,
    max_travel_m: f64,
    step_m: f64,
) -> Result<Vec<AngleRow>, KinematicsError> {
    rows(front, rear, max_travel_m, step_m, |k| k.toe_rad)
}

/// Fig. 9: camber to the body (deg, positive top outboard) of the inner and outer wheels vs
/// their travel in opposite travel up to `max_travel_m`, front and rear.
pub(crate) fn fig09_camber_rows(
    front: &Suspension,
    rear: &Suspension,
    max_travel_m: f64,
    step_m: f64,
) -> Result<Vec<AngleRow>, KinematicsError> {
    rows(front, rear, max_travel_m, step_m, |k| k.camber_rad)
}
