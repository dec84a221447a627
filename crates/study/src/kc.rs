//! The K&C coefficients the handling model needs, as plain numbers, and the source of them
//! as a function of the bushing stiffnesses ([`KcModel`]).
//!
//! # Sign conventions (ISO 8855; the same as `kandc_handling3dof::AxleParams`)
//!
//! Roll `phi` positive about +x (right side down, the roll of a left turn). Road-wheel steer
//! `delta` positive to the left (about +z). A wheel's *inclination* `gamma` is its lean to the
//! ground, positive when the top of the wheel leans towards +y. Lateral forces are the
//! ground's force on the tyre, positive along +y; the aligning moment `Mz` is about +z.
//! Every coefficient is the average of the left and the right wheel of the axle under
//! in-phase (cornering) loads, both lateral forces towards +y, so that a mirror-symmetric
//! axle gives the same number from either side.
//!
//! The compliance crate states its own conventions (toe-in positive, camber top outboard,
//! left wheel); [`crate::params`] converts them and says how.

use kandc_bushing::Direction;
use serde::{Deserialize, Serialize};

use crate::error::StudyError;

/// One axle's K&C coefficients, every one a function of the bushing stiffnesses.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct AxleKc {
    /// Roll stiffness of the axle's suspension at the wheels (springs and anti-roll bar, with
    /// the bushings' compliance in series). Unit: N m/rad, > 0.
    pub roll_stiffness_n_m_per_rad: f64,
    /// Roll-centre height above the ground. Unit: m.
    pub roll_centre_height_m: f64,
    /// Roll steer `d delta / d phi` (paper eq 67). Unit: rad/rad. Positive at the front
    /// oversteers, positive at the rear understeers.
    pub roll_steer: f64,
    /// Roll camber `d gamma / d phi` (inclination to the ground per roll; paper eq 68).
    /// Unit: rad/rad; a wheel fixed to the body has -1.
    pub roll_camber: f64,
    /// Lateral-force compliance steer `d delta / d Fy` of one wheel under a force at its own
    /// contact patch (paper eq 67). Unit: rad/N; negative is compliance understeer at the
    /// front.
    pub lateral_compliance_steer_rad_per_n: f64,
    /// Lateral-force compliance camber `d gamma / d Fy` (paper eq 68). Unit: rad/N.
    pub lateral_compliance_camber_rad_per_n: f64,
    /// Aligning-torque compliance steer `d delta / d Mz` (paper eq 67). Unit: rad/(N m).
    pub aligning_compliance_steer_rad_per_n_m: f64,
}

impl AxleKc {
    /// Number of coefficients of one axle.
    pub const LEN: usize = 7;
    /// Names of the coefficients, in [`AxleKc::to_array`] order.
    pub const NAMES: [&'static str; Self::LEN] = [
        "roll_stiffness_n_m_per_rad",
        "roll_centre_height_m",
        "roll_steer",
        "roll_camber",
        "lateral_compliance_steer_rad_per_n",
        "lateral_compliance_camber_rad_per_n",
        "aligning_compliance_steer_rad_per_n_m",
    ];

    /// The coefficients as an array (order of [`AxleKc::NAMES`]).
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
        }
    }
}

/// Both axles' K&C coefficients.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
pub struct VehicleKc {
    /// Front axle.
    pub front: AxleKc,
    /// Rear axle.
    pub rear: AxleKc,
}

impl VehicleKc {
    /// Number of coefficients of the vehicle.
    pub const LEN: usize = 2 * AxleKc::LEN;

    /// Front then rear, as one array.
    #[must_use]
    pub fn to_array(&self) -> [f64; Self::LEN] {
        let f = self.front.to_array();
        let r = self.rear.to_array();
        std::array::from_fn(|i| {
            if i < AxleKc::LEN {
                f[i]
            } else {
                r[i - AxleKc::LEN]
            }
        })
    }

    /// From one array, front then rear.
    #[must_use]
    pub fn from_array(a: [f64; Self::LEN]) -> Self {
        Self {
            front: AxleKc::from_array(std::array::from_fn(|i| a[i])),
            rear: AxleKc::from_array(std::array::from_fn(|i| a[i + AxleKc::LEN])),
        }
    }

    /// `self + t * d`, coefficient by coefficient (a step along a direction of change).
    #[must_use]
    pub fn plus_scaled(&self, d: &VehicleKc, t: f64) -> Self {
        let a = self.to_array();
        let b = d.to_array();
        Self::from_array(std::array::from_fn(|i| a[i] + t * b[i]))
    }
}

/// One bushing stiffness the study varies: a bushing (by its unique name) and a direction of
/// its bush frame. Both wheels of the axle change together (the axle stays symmetric).
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct StiffnessId {
    /// `"front"` or `"rear"`.
    pub axle: String,
    /// The bushing's name in the vehicle file (unique across the vehicle).
    pub bushing: String,
    /// The direction in the bush frame.
    pub direction: Direction,
}

impl StiffnessId {
    /// `bushing.direction`, e.g. `lca_back.z` or `trailing_link.tz`: the name the command
    /// line takes (`--vars`) and prints. Directions use the paper's short names (`x` ... `tz`).
    #[must_use]
    pub fn name(&self) -> String {
        format!("{}.{}", self.bushing, self.direction.short_name())
    }

    /// Parse `bushing.direction` against a list of known stiffnesses.
    pub fn find<'a>(name: &str, known: &'a [StiffnessId]) -> Result<&'a StiffnessId, StudyError> {
        known
            .iter()
            .find(|s| s.name() == name)
            .ok_or_else(|| StudyError::UnknownStiffness {
                name: name.to_owned(),
                known: known
                    .iter()
                    .map(StiffnessId::name)
                    .collect::<Vec<_>>()
                    .join(", "),
            })
    }
}

/// The K&C coefficients as a function of the bushing stiffnesses.
///
/// `scales[j]` multiplies stiffness `stiffnesses()[j]` of the vehicle's design value (1 = the
/// vehicle as given). The implementation for the vehicle file's suspensions is
/// the compliance crate's elastokinematic solver; another source of
/// K&C (measured rig data, a different solver) plugs in here.
///
/// `Sync` because the optimiser evaluates populations in parallel; each call must be a pure
/// function of `scales` for the study to be reproducible.
pub trait KcModel: Sync {
    /// Every stiffness that can be scaled, in a fixed order.
    fn stiffnesses(&self) -> &[StiffnessId];

    /// The design value of each stiffness (N/m or N m/rad), in [`KcModel::stiffnesses`] order.
    fn design_values(&self) -> Vec<f64>;

    /// Both axles' coefficients with every stiffness scaled by `scales`
    /// (`scales.len() == stiffnesses().len()`, every scale > 0).
    fn coefficients(&self, scales: &[f64]) -> Result<VehicleKc, StudyError>;

    /// The coefficients at the design (all scales 1) and their logarithmic derivatives
    /// `k dc/dk` with respect to each stiffness, in [`KcModel::stiffnesses`] order.
    fn coefficient_derivatives(&self) -> Result<(VehicleKc, Vec<VehicleKc>), StudyError>;
}

#[cfg(test)]
// Reason: arrays round-trip copies of exact values, so exact equality is the test.
#[allow(clippy::float_cmp)]
mod tests {
    use super::*;

    #[test]
    fn arrays_round_trip_in_name_order() {
        let a = AxleKc {
            roll_stiffness_n_m_per_rad: 1.0,
            roll_centre_height_m: 2.0,
            roll_steer: 3.0,
            roll_camber: 4.0,
            lateral_compliance_steer_rad_per_n: 5.0,
            lateral_compliance_camber_rad_per_n: 6.0,
            aligning_compliance_steer_rad_per_n_m: 7.0,
        };
        assert_eq!(a.to_array(), [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]);
        let v = VehicleKc {
            front: a,
            rear: AxleKc::from_array([8.0; 7]),
        };
        let arr = v.to_array();
        assert_eq!(arr[6], 7.0);
        assert_eq!(arr[7], 8.0);
        assert_eq!(VehicleKc::from_array(arr), v);
        // 8 + 0.5 * 8 = 12 in the rear, 7 + 0.5 * 7 = 10.5 in the front's last entry.
        let w = v.plus_scaled(&v, 0.5);
        assert_eq!(w.rear.roll_steer, 12.0);
        assert_eq!(w.front.aligning_compliance_steer_rad_per_n_m, 10.5);
    }

    #[test]
    fn stiffness_names_use_the_paper_directions() {
        let s = StiffnessId {
            axle: "rear".into(),
            bushing: "trailing_link".into(),
            direction: Direction::Rz,
        };
        assert_eq!(s.name(), "trailing_link.tz");
        let known = vec![s.clone()];
        assert_eq!(StiffnessId::find("trailing_link.tz", &known).unwrap(), &s);
        let err = StiffnessId::find("trailing_link.q", &known).unwrap_err();
        assert!(err.to_string().contains("known: trailing_link.tz"), "{err}");
    }
}
