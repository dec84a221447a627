//! Sweeps: parallel wheel travel, opposite wheel travel and body roll; per-axle roll steer
//! and roll camber.
//!
//! The axle is left/right symmetric (the vehicle file gives the left side; the right is its
//! mirror image), so the right wheel at travel `z` has the same signed alignment values as the
//! left wheel at `z` and mirrored positions: a sweep solves the left model only.
//!
//! # Roll
//!
//! Body roll φ is right-handed about +x (ISO 8855), so φ > 0 lifts the left side: the roll of a
//! left-hand turn. With the wheels on the ground the left wheel then droops and the right one
//! bumps relative to the body: we take `z_left = −(t/2) sin φ`, `z_right = +(t/2) sin φ` with
//! `t/2` the design wheel centre's y (the body turning about the axle's centre line; lateral
//! shifts of the tyre contact are neglected, as in a K&C rig's roll test at constant axle
//! load). Toe and camber to the ground are the angles of the spin axes turned by the body roll,
//! `s_ground = R_x(φ) s_body`.
//!
//! Per-axle coefficients (the kinematic part of what the handling model uses; how the K&C
//! reach it is the K&C-coupling page of the repository's docs/):
//!
//! - **roll steer** `ε = dδ/dφ` (rad/rad), δ the axle's mean road-wheel steer angle, positive to
//!   the left (about +z): `δ = (−toe_left + toe_right)/2` (toe-in on the left steers right).
//!   Front ε < 0 (steering out of the turn) is roll understeer; rear ε > 0 too.
//! - **roll camber** `Γ = dγ/dφ` (rad/rad), γ the axle's mean inclination of the wheels to the
//!   ground, positive leaning towards +y (the direction of camber thrust):
//!   `γ = (camber_ground_left − camber_ground_right)/2` with camber positive top outboard on
//!   both sides. A wheel that keeps its camber to the body has Γ = −1 (it leans with the body,
//!   to −y).
//!
//! Both are computed analytically from the upright's twist per travel (the implicit-function
//! derivative of the loop closure) and tested against finite differences of the sweep.

use nalgebra::{Rotation3, Vector2, Vector3};

use crate::alignment;
use crate::error::KinematicsError;
use crate::geometry::{Pose, Side};
use crate::suspension::{Method, Suspension, WheelKinematics};

/// The values `min, min + step, …, max` (inclusive within 1e-9 of a step).
pub fn travel_values(min: f64, max: f64, step: f64) -> Result<Vec<f64>, KinematicsError> {
    let bad = |reason: &str| KinematicsError::InvalidSweep {
        min,
        max,
        step,
        reason: reason.into(),
    };
    if !(min.is_finite() && max.is_finite() && step.is_finite()) {
        return Err(bad("the values must be finite"));
    }
    if step <= 0.0 {
        return Err(bad("the step must be positive"));
    }
    if max < min {
        return Err(bad("the maximum is below the minimum"));
    }
    let n = ((max - min) / step + 1e-9).floor();
    if n > 100_000.0 {
        return Err(bad("more than 100 000 points"));
    }
    // Reason: n is a small non-negative integer-valued float, checked above.
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let n = n as usize;
    Ok((0..=n).map(|i| min + step * i as f64).collect())
}

/// Parallel wheel travel: the left wheel's K outputs at each travel (both wheels move together).
/// Each point is warm-started from the previous one.
pub fn sweep_parallel(
    s: &Suspension,
    travels_m: &[f64],
    method: Method,
) -> Result<Vec<WheelKinematics>, KinematicsError> {
    let mut out = Vec::with_capacity(travels_m.len());
    let mut warm = (Pose::identity(), 0.0);
    for &z in travels_m {
        let pose = s.solve_pose(z, (&warm.0, warm.1), method)?;
        out.push(s.evaluate(z, &pose)?);
        warm = (pose, z);
    }
    Ok(out)
}

/// One point of an opposite-travel (roll) sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OppositePoint {
    /// The left wheel at travel `+z`.
    pub left: WheelKinematics,
    /// The right wheel at travel `−z`, given as the left model at `−z`: its signed alignment
    /// values are the right wheel's; its positions are the mirror images (y → −y).
    pub right: WheelKinematics,
    /// The roll centre `(y, z)` (m): the intersection of both wheels' contact-to-instant-centre
    /// lines in the front view.
    pub roll_centre: Option<Vector2<f64>>,
}

/// Opposite wheel travel: the left wheel at `+z`, the right at `−z`, for each `z`.
pub fn sweep_opposite(
    s: &Suspension,
    travels_m: &[f64],
    method: Method,
) -> Result<Vec<OppositePoint>, KinematicsError> {
    let mut mirrored: Vec<f64> = travels_m.iter().map(|z| -z).collect();
    mirrored.reverse();
    let left = sweep_parallel(s, travels_m, method)?;
    let mut right = sweep_parallel(s, &mirrored, method)?;
    right.reverse();
    Ok(left
        .into_iter()
        .zip(right)
        .map(|(l, r)| {
            let cl = Vector2::new(l.contact.y, l.contact.z);
            let cr = Vector2::new(-r.contact.y, r.contact.z);
            let dl = l.instant_centre_direction;
            let dr = Vector2::new(-r.instant_centre_direction.x, r.instant_centre_direction.y);
            OppositePoint {
                left: l,
                right: r,
                roll_centre: alignment::roll_centre_of_lines(cl, dl, cr, dr),
            }
        })
        .collect())
}

/// One point of a body-roll sweep (module docs for the definitions and signs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RollPoint {
    /// Body roll (rad, positive left side up).
    pub roll_rad: f64,
    /// Left wheel travel `−(t/2) sin φ` (m).
    pub left_travel_m: f64,
    /// Toe of the left and right wheels to the ground (rad, positive toe-in).
    pub toe_rad: [f64; 2],
    /// Camber of the left and right wheels to the ground (rad, positive top outboard).
    pub camber_ground_rad: [f64; 2],
    /// Axle steer δ (rad, positive left).
    pub axle_steer_rad: f64,
    /// Axle inclination γ (rad, positive leaning to +y).
    pub axle_inclination_rad: f64,
    /// Roll steer dδ/dφ at this roll (rad/rad).
    pub roll_steer: f64,
    /// Roll camber dγ/dφ at this roll (rad/rad).
    pub roll_camber: f64,
}

/// Mirror a pseudo-vector (angular velocity) from the left side to the right: a reflection
/// y → −y turns ω into `(−ω_x, ω_y, −ω_z)`.
fn mirror_omega(w: &Vector3<f64>) -> Vector3<f64> {
    Vector3::new(-w.x, w.y, -w.z)
}

fn mirror(v: &Vector3<f64>) -> Vector3<f64> {
    Vector3::new(v.x, -v.y, v.z)
}

/// The roll state from the left model at the left wheel's and right wheel's travels.
fn roll_point(
    roll: f64,
    half_track: f64,
    left: &WheelKinematics,
    right: &WheelKinematics,
) -> RollPoint {
    let rx = Rotation3::from_axis_angle(&Vector3::x_axis(), roll);
    let dz_left = -half_track * roll.cos();
    let s_l = rx * left.spin_axis.into_inner();
    let s_r = rx * mirror(&right.spin_axis.into_inner());
    let (toe_l, cam_l) = alignment::toe_camber_from_spin_axis(&s_l, Side::Left);
    let (toe_r, cam_r) = alignment::toe_camber_from_spin_axis(&s_r, Side::Right);
    // Angular velocity of each spin axis per radian of roll, ground frame.
    let w_l = Vector3::x() + rx * left.twist_per_travel.omega * dz_left;
    let w_r = Vector3::x() + rx * mirror_omega(&right.twist_per_travel.omega) * (-dz_left);
    let (dtoe_l, dcam_l) = alignment::toe_camber_rates(&s_l, &w_l, Side::Left);
    let (dtoe_r, dcam_r) = alignment::toe_camber_rates(&s_r, &w_r, Side::Right);
    RollPoint {
        roll_rad: roll,
        left_travel_m: left.travel_m,
        toe_rad: [toe_l, toe_r],
        camber_ground_rad: [cam_l, cam_r],
        axle_steer_rad: 0.5 * (-toe_l + toe_r),
        axle_inclination_rad: 0.5 * (cam_l - cam_r),
        roll_steer: 0.5 * (-dtoe_l + dtoe_r),
        roll_camber: 0.5 * (dcam_l - dcam_r),
    }
}

/// Body-roll sweep at the given roll angles (rad).
pub fn sweep_roll(
    s: &Suspension,
    rolls_rad: &[f64],
    method: Method,
) -> Result<Vec<RollPoint>, KinematicsError> {
    let half_track = s.design_wheel_centre().y;
    let zl: Vec<f64> = rolls_rad.iter().map(|r| -half_track * r.sin()).collect();
    let zr: Vec<f64> = zl.iter().map(|z| -z).collect();
    let left = sweep_parallel(s, &zl, method)?;
    let right = sweep_parallel(s, &zr, method)?;
    Ok(rolls_rad
        .iter()
        .zip(left.iter().zip(&right))
        .map(|(&r, (l, rt))| roll_point(r, half_track, l, rt))
        .collect())
}

/// The rigid linkage's kinematic coefficients at design ride height (K only: no stiffness, no
/// compliance; the K&C coefficients of an elastic suspension are [`crate::AxleKc`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KinematicCoefficients {
    /// Roll steer dδ/dφ (rad/rad, δ positive left, φ positive left side up).
    pub roll_steer: f64,
    /// Roll camber dγ/dφ (rad/rad, γ the mean wheel inclination to the ground towards +y).
    pub roll_camber: f64,
    /// Bump steer d toe / d travel (rad/m, positive toe-in in bump).
    pub bump_steer_rad_per_m: f64,
    /// Camber gain d camber / d travel (rad/m).
    pub camber_gain_rad_per_m: f64,
    /// Roll-centre height (m).
    pub roll_centre_height_m: f64,
}

/// The axle's coefficients at design ride height (zero roll, zero travel).
pub fn axle_coefficients(
    s: &Suspension,
    method: Method,
) -> Result<KinematicCoefficients, KinematicsError> {
    let k = s.at_travel(0.0, method)?;
    let r = roll_point(0.0, s.design_wheel_centre().y, &k, &k);
    Ok(KinematicCoefficients {
        roll_steer: r.roll_steer,
        roll_camber: r.roll_camber,
        bump_steer_rad_per_m: k.bump_steer_rad_per_m,
        camber_gain_rad_per_m: k.camber_gain_rad_per_m,
        roll_centre_height_m: k.roll_centre_height_m,
    })
}
