//! The K&C coefficients of an axle: the numbers that carry a suspension's kinematics and
//! compliance into a vehicle model.
//!
//! This is the one K&C type of the workspace. It lives here, at the lowest layer that both the
//! suspension solvers and the vehicle models see: `kandc-compliance` computes it (every field,
//! from the elastokinematic equilibrium at the design state), `kandc-handling3dof` reads it
//! (inside its `AxleParams`), and `kandc-vehicle` passes it from one to the other unchanged. It
//! is plain data: no solver, no file format.
//!
//! # Sign conventions (ISO 8855)
//!
//! Axes x forward, y left, z up. Body roll `phi` positive about +x, i.e. the right side down
//! (the roll of a left turn); in a K&C rig the body is held and the wheels move instead,
//! `z_left = -phi t/2`, `z_right = +phi t/2`. Road-wheel steer `delta` positive to the left
//! (about +z): on the left wheel `delta = -toe`, on the right `delta = +toe` (toe positive
//! toe-in). A wheel's *inclination* `gamma` is its lean to the ground, positive when the top of
//! the wheel leans towards +y: `gamma = camber` on the left wheel, `-camber` on the right
//! (camber positive top outboard). Tyre forces are the ground's forces on the tyre: lateral
//! force along +y, longitudinal along +x (braking is `Fx < 0`), aligning moment about +z.
//!
//! Every coefficient is the average of the axle's left and right wheel under loads in phase
//! (both lateral forces towards +y, as in cornering), which for a mirror-symmetric axle equals
//! one wheel under its own load.

use serde::{Deserialize, Serialize};

/// One axle's K&C coefficients at its design state.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct AxleKc {
    /// Roll stiffness at the wheels (springs, anti-roll bar and bushings in series): the roll
    /// moment of the vertical wheel forces per body roll angle,
    /// `K_phi = -(t/2) d(Fz_left - Fz_right)/d phi`. Unit: N m/rad, > 0.
    pub roll_stiffness_n_m_per_rad: f64,
    /// Force-based roll-centre height above the ground: the height at which the axle's lateral
    /// force produces no roll moment, `h = t (dFz_right - dFz_left) / (4 Fy)` for unit lateral
    /// forces `Fy` at both contact patches with the wheel centres held. Unit: m.
    pub roll_centre_height_m: f64,
    /// Roll steer `epsilon = d delta / d phi` (Gao & Wu 2021, eq 67's `Delta alpha(phi)`).
    /// Unit: rad/rad. Positive at the front steers into a left turn (oversteer); positive at
    /// the rear understeers.
    pub roll_steer: f64,
    /// Roll camber `Gamma = d gamma / d phi`, inclination to the ground per body roll (eq 68's
    /// `Delta theta(phi)`). Unit: rad/rad. A wheel fixed to the body has -1 (it leans with the
    /// body, out of the turn); double wishbones typically -0.6 to -0.9.
    pub roll_camber: f64,
    /// Lateral-force compliance steer `d delta / d Fy` of one wheel under a lateral force at its
    /// own contact patch (eq 67's `Delta alpha(Fy)`). Unit: rad/N. Negative (steer out of the
    /// turn) is compliance understeer at the front; at the rear positive understeers.
    pub lateral_compliance_steer_rad_per_n: f64,
    /// Lateral-force compliance camber `d gamma / d Fy` (eq 68's `Delta theta(Fy)`): usually
    /// negative, the force at the ground tips the wheel top away from it. Unit: rad/N.
    pub lateral_compliance_camber_rad_per_n: f64,
    /// Aligning-torque compliance steer `d delta / d Mz` (eq 67's `Delta alpha(T)`), usually
    /// >= 0: the moment turns the wheel along it. Unit: rad/(N m).
    pub aligning_compliance_steer_rad_per_n_m: f64,
    /// Longitudinal compliance steer as toe, `d toe / d Fx` (toe-in positive, the same on both
    /// wheels), for a longitudinal force at the contact patch (braking). Unit: rad/N.
    pub braking_compliance_toe_rad_per_n: f64,
    /// `d toe / d Fx` for a longitudinal force at the wheel centre (driving). Unit: rad/N.
    pub driving_compliance_toe_rad_per_n: f64,
    /// Wheel rate: vertical force at the wheel centre per parallel wheel travel (springs and
    /// bushings; the anti-roll bar does not act in parallel travel). Unit: N/m.
    pub wheel_rate_n_per_m: f64,
}

impl AxleKc {
    /// Number of coefficients of one axle.
    pub const LEN: usize = 10;

    /// Field names, in [`AxleKc::to_array`] order.
    pub const NAMES: [&'static str; Self::LEN] = [
        "roll_stiffness_n_m_per_rad",
        "roll_centre_height_m",
        "roll_steer",
        "roll_camber",
        "lateral_compliance_steer_rad_per_n",
        "lateral_compliance_camber_rad_per_n",
        "aligning_compliance_steer_rad_per_n_m",
        "braking_compliance_toe_rad_per_n",
        "driving_compliance_toe_rad_per_n",
        "wheel_rate_n_per_m",
    ];

    /// The coefficients as an array, in [`AxleKc::NAMES`] order.
    #[must_use]
    pub fn to_array(&self) -> [f64; Self::LEN] {
        [
            self.roll_stiffness_n_m_per_rad,
            self.roll_centre_height_m,
            self.roll_steer,
            self.roll_camber,
            self.lateral_compliance_steer_rad_per_n,
            self.lateral_compliance_camber_rad_per_n,
            self.aligning_compliance_steer_rad_per_n_m,
            self.braking_compliance_toe_rad_per_n,
            self.driving_compliance_toe_rad_per_n,
            self.wheel_rate_n_per_m,
        ]
    }

    /// From an array in [`AxleKc::NAMES`] order.
    #[must_use]
    pub fn from_array(a: [f64; Self::LEN]) -> Self {
        Self {
            roll_stiffness_n_m_per_rad: a[0],
            roll_centre_height_m: a[1],
            roll_steer: a[2],
            roll_camber: a[3],
            lateral_compliance_steer_rad_per_n: a[4],
            lateral_compliance_camber_rad_per_n: a[5],
            aligning_compliance_steer_rad_per_n_m: a[6],
            braking_compliance_toe_rad_per_n: a[7],
            driving_compliance_toe_rad_per_n: a[8],
            wheel_rate_n_per_m: a[9],
        }
    }

    /// `self + t d`, coefficient by coefficient (a step along a direction of change).
    #[must_use]
    pub fn plus_scaled(&self, d: &AxleKc, t: f64) -> Self {
        let (a, b) = (self.to_array(), d.to_array());
        Self::from_array(std::array::from_fn(|i| a[i] + t * b[i]))
    }
}

/// Both axles' K&C coefficients.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct VehicleKc {
    /// Front axle.
    pub front: AxleKc,
    /// Rear axle.
    pub rear: AxleKc,
}

impl VehicleKc {
    /// `self + t d` on both axles.
    #[must_use]
    pub fn plus_scaled(&self, d: &VehicleKc, t: f64) -> Self {
        Self {
            front: self.front.plus_scaled(&d.front, t),
            rear: self.rear.plus_scaled(&d.rear, t),
        }
    }
}

#[cfg(test)]
// Reason: arrays round-trip copies of exact values, so exact equality is the test.
#[allow(clippy::float_cmp)]
mod tests {
    use super::*;

    #[test]
    fn arrays_round_trip_in_name_order_and_names_are_the_serde_keys() {
        let a = AxleKc::from_array(std::array::from_fn(|i| (i + 1) as f64));
        assert_eq!(a.roll_stiffness_n_m_per_rad, 1.0);
        assert_eq!(a.wheel_rate_n_per_m, 10.0);
        assert_eq!(AxleKc::from_array(a.to_array()), a);
        // The serialised keys are the NAMES (serde_json sorts them).
        let json = serde_json::to_value(a).expect("serialises");
        let keys: Vec<&str> = json
            .as_object()
            .expect("an object")
            .keys()
            .map(String::as_str)
            .collect();
        let mut names = AxleKc::NAMES.to_vec();
        names.sort_unstable();
        assert_eq!(keys, names);
        // 7 + 0.5 * 7 = 10.5 on the seventh coefficient.
        let v = VehicleKc { front: a, rear: a }.plus_scaled(&VehicleKc { front: a, rear: a }, 0.5);
        assert_eq!(v.rear.aligning_compliance_steer_rad_per_n_m, 10.5);
    }
}
