//! The model's plain parameters: masses, inertias, axle positions, tyres and the per-axle K&C
//! coefficients, with every unit and sign stated.
//!
//! # Sign conventions (ISO 8855)
//!
//! x forward, y left, z up. Sideslip `beta` and yaw rate `r` positive to the left (about +z).
//! Roll `phi` positive about +x, i.e. **right side down** (the sign a left turn produces).
//! Road-wheel steer `delta` positive to the left (about +z); steering-wheel angle
//! `delta_sw = steering_ratio * delta`. Lateral tyre forces are the ground's forces on the tyre,
//! positive along +y. A wheel's *inclination* `gamma` (used for camber thrust) is its lean to the
//! ground, positive when the top of the wheel leans towards +y (left): for the left wheel this
//! is ISO camber, for the right wheel it is minus ISO camber. A positive camber stiffness then
//! gives a lateral force towards +y for positive inclination.

use serde::{Deserialize, Serialize};

use crate::error::{Error, finite, non_negative, positive};

/// Standard gravity, m/s^2.
pub const GRAVITY_M_PER_S2: f64 = 9.806_65;

/// One axle's tyre and K&C data (both wheels alike; the coefficients are the average of the
/// left and right wheel under in-phase cornering loads, which for a mirror-symmetric axle equals
/// one wheel under its own load).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AxleParams {
    /// Cornering stiffness of **one** tyre, `dFy/dalpha` at zero slip and the static load.
    /// Unit: N/rad, > 0. Typical 40 000-120 000 for passenger tyres.
    pub cornering_stiffness_n_per_rad: f64,
    /// Camber stiffness of **one** tyre, `dFy/dgamma` (gamma = inclination towards +y).
    /// Unit: N/rad, >= 0. Typical 0.05-0.1 of the cornering stiffness (Pacejka, *Tire and
    /// Vehicle Dynamics*, 3rd ed., section 3.2).
    pub camber_stiffness_n_per_rad: f64,
    /// Pneumatic trail: the lateral force acts this far behind the contact centre, so the
    /// aligning moment is `Mz = -t Fy`. Unit: m, >= 0. Typical 0.02-0.04.
    pub pneumatic_trail_m: f64,
    /// Roll steer `epsilon = d delta / d phi` (paper eq 67's `Delta alpha(phi)`): road-wheel steer
    /// (positive left) per roll angle (positive right side down). Unit: rad/rad. Positive at the
    /// front steers into a left turn (oversteer); positive at the rear understeers.
    pub roll_steer: f64,
    /// Roll camber `Gamma = d gamma / d phi` (paper eq 68's `Delta theta(phi)`): wheel inclination
    /// to the ground (positive top towards +y) per roll angle. Unit: rad/rad. A wheel fixed to
    /// the body has `-1` (it leans with the body, out of the turn); double wishbones typically
    /// `-0.6 ... -0.9`.
    pub roll_camber: f64,
    /// Lateral-force compliance steer `d delta / d Fy` of one wheel under a lateral force at its
    /// own contact patch (paper eq 67's `Delta alpha(Fy)`). Unit: rad/N. Negative (steer out of
    /// the turn) is compliance understeer at the front; typically -1e-6 ... 0 at the front.
    pub lateral_compliance_steer_rad_per_n: f64,
    /// Lateral-force compliance camber `d gamma / d Fy` of one wheel (inclination towards +y per
    /// lateral force; paper eq 68's `Delta theta(Fy)`). Unit: rad/N. Usually negative (the
    /// force at the ground tips the wheel top away from it).
    pub lateral_compliance_camber_rad_per_n: f64,
    /// Aligning-torque compliance steer `d delta / d Mz` of one wheel (paper eq 67's
    /// `Delta alpha(T)`). Unit: rad/(N m), usually >= 0 (the moment turns the wheel along it).
    /// With `Mz = -t Fy` it adds `-t d delta / d Mz` to the lateral compliance steer.
    pub aligning_compliance_steer_rad_per_n_m: f64,
    /// Roll stiffness of the axle's suspension (springs, anti-roll bar) about the roll axis.
    /// Unit: N m/rad, >= 0 (the sum of both axles must exceed `m_s g h_s`).
    pub roll_stiffness_n_m_per_rad: f64,
    /// Roll damping of the axle's suspension. Unit: N m s/rad, >= 0.
    pub roll_damping_n_m_s_per_rad: f64,
}

impl AxleParams {
    /// An axle with rigid bushings, no roll steer, no roll camber and no camber stiffness: only
    /// the tyres' cornering stiffness and the roll stiffness and damping. Every other K&C term
    /// is zero; set the fields to add them.
    #[must_use]
    pub fn rigid(
        cornering_stiffness_n_per_rad: f64,
        roll_stiffness_n_m_per_rad: f64,
        roll_damping_n_m_s_per_rad: f64,
    ) -> Self {
        Self {
            cornering_stiffness_n_per_rad,
            camber_stiffness_n_per_rad: 0.0,
            pneumatic_trail_m: 0.0,
            roll_steer: 0.0,
            roll_camber: 0.0,
            lateral_compliance_steer_rad_per_n: 0.0,
            lateral_compliance_camber_rad_per_n: 0.0,
            aligning_compliance_steer_rad_per_n_m: 0.0,
            roll_stiffness_n_m_per_rad,
            roll_damping_n_m_s_per_rad,
        }
    }

    /// The compliance steer of one wheel per its own lateral force,
    /// `s = d delta/d Fy - t d delta/d Mz` (rad/N): the steer per lateral force once the
    /// aligning moment `Mz = -t Fy` that comes with it is counted.
    #[must_use]
    pub fn compliance_steer_rad_per_n(&self) -> f64 {
        self.lateral_compliance_steer_rad_per_n
            - self.pneumatic_trail_m * self.aligning_compliance_steer_rad_per_n_m
    }

    /// `1 - C s - C_gamma g`: the factor by which compliance divides the tyre's stiffnesses.
    #[must_use]
    pub fn compliance_denominator(&self) -> f64 {
        1.0 - self.cornering_stiffness_n_per_rad * self.compliance_steer_rad_per_n()
            - self.camber_stiffness_n_per_rad * self.lateral_compliance_camber_rad_per_n
    }

    /// Effective stiffnesses of the whole axle (two tyres) with compliance.
    ///
    /// One wheel's force `Fy = C (alpha + s Fy) + C_gamma (Gamma phi + g Fy)` solves to
    /// `Fy = (C alpha + C_gamma Gamma phi) / (1 - C s - C_gamma g)` (paper eqs 69-71 with the
    /// toe and camber of eqs 67-68 linearised; the K&C-coupling page of the repository's docs/).
    pub fn effective(&self, axle: &'static str) -> Result<EffectiveAxle, Error> {
        let den = self.compliance_denominator();
        if !(den.is_finite() && den > 0.0) {
            return Err(Error::ComplianceTooLarge {
                axle,
                denominator: den,
            });
        }
        Ok(EffectiveAxle {
            cornering_n_per_rad: 2.0 * self.cornering_stiffness_n_per_rad / den,
            camber_n_per_rad: 2.0 * self.camber_stiffness_n_per_rad / den,
        })
    }

    fn validate(&self, axle: &'static str) -> Result<(), Error> {
        let _ = axle;
        positive(
            "cornering_stiffness_n_per_rad",
            self.cornering_stiffness_n_per_rad,
        )?;
        non_negative(
            "camber_stiffness_n_per_rad",
            self.camber_stiffness_n_per_rad,
        )?;
        non_negative("pneumatic_trail_m", self.pneumatic_trail_m)?;
        finite("roll_steer", self.roll_steer)?;
        finite("roll_camber", self.roll_camber)?;
        finite(
            "lateral_compliance_steer_rad_per_n",
            self.lateral_compliance_steer_rad_per_n,
        )?;
        finite(
            "lateral_compliance_camber_rad_per_n",
            self.lateral_compliance_camber_rad_per_n,
        )?;
        finite(
            "aligning_compliance_steer_rad_per_n_m",
            self.aligning_compliance_steer_rad_per_n_m,
        )?;
        non_negative(
            "roll_stiffness_n_m_per_rad",
            self.roll_stiffness_n_m_per_rad,
        )?;
        non_negative(
            "roll_damping_n_m_s_per_rad",
            self.roll_damping_n_m_s_per_rad,
        )?;
        Ok(())
    }
}

/// An axle's effective stiffnesses (both tyres, compliance included).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EffectiveAxle {
    /// Axle lateral force per axle slip angle, N/rad.
    pub cornering_n_per_rad: f64,
    /// Axle lateral force per wheel inclination (towards +y), N/rad.
    pub camber_n_per_rad: f64,
}

/// The parameters of the lateral/yaw/roll model (paper eq 72, Segel 1956).
///
/// Every field is SI; see the module doc for the signs. Build one directly, then optionally
/// derive `h_s` and the roll-axis inertia from CG and roll-centre heights with
/// [`VehicleParams::with_roll_centres`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct VehicleParams {
    /// Total vehicle mass `m` (sprung + unsprung). Unit: kg, > 0.
    pub mass_kg: f64,
    /// Sprung mass `m_s` (the rolling body), `0 <= m_s <= m`. Unit: kg.
    pub sprung_mass_kg: f64,
    /// Yaw inertia `I_z` of the whole vehicle about the vertical axis through its CG.
    /// Unit: kg m^2, > 0.
    pub yaw_inertia_kg_m2: f64,
    /// Roll inertia `I_phi` of the sprung mass **about the roll axis** (paper eq 72's `I_phi`):
    /// the inertia about the sprung CG plus `m_s h_s^2`. Unit: kg m^2, > 0.
    pub roll_inertia_kg_m2: f64,
    /// Roll-yaw product of inertia `I_xz = integral of x z dm` of the sprung mass (zero for a
    /// body symmetric fore-aft about its CG). Unit: kg m^2.
    pub roll_yaw_product_kg_m2: f64,
    /// Height `h_s` of the sprung-mass CG above the roll axis. Unit: m, >= 0.
    pub sprung_height_above_roll_axis_m: f64,
    /// Distance `a` from the CG forward to the front axle. Unit: m, > 0.
    pub cg_to_front_axle_m: f64,
    /// Distance `b` from the CG back to the rear axle. Unit: m, > 0.
    pub cg_to_rear_axle_m: f64,
    /// Front axle.
    pub front: AxleParams,
    /// Rear axle.
    pub rear: AxleParams,
    /// Overall steering ratio `i_s` = steering-wheel angle / road-wheel angle. Unit: 1, > 0.
    pub steering_ratio: f64,
    /// Forward speed `V`. Unit: m/s, > 0.
    pub speed_m_per_s: f64,
    /// Whether the tyres' aligning moments `Mz = -t Fy` enter the yaw equation (the lateral
    /// forces then act at `a - t_f` and `-(b + t_r)`). The paper's eq 72 and Segel leave them
    /// out (`false`); they always enter through the aligning-torque compliance steer.
    #[serde(default)]
    pub aligning_moment_in_yaw: bool,
}

impl VehicleParams {
    /// Wheelbase `L = a + b`, m.
    #[must_use]
    pub fn wheelbase_m(&self) -> f64 {
        self.cg_to_front_axle_m + self.cg_to_rear_axle_m
    }

    /// Total roll stiffness `K_phi`, N m/rad.
    #[must_use]
    pub fn roll_stiffness_n_m_per_rad(&self) -> f64 {
        self.front.roll_stiffness_n_m_per_rad + self.rear.roll_stiffness_n_m_per_rad
    }

    /// Total roll damping `C_phi`, N m s/rad.
    #[must_use]
    pub fn roll_damping_n_m_s_per_rad(&self) -> f64 {
        self.front.roll_damping_n_m_s_per_rad + self.rear.roll_damping_n_m_s_per_rad
    }

    /// The gravity term `m_s g h_s` of the roll equation, N m/rad (destabilising).
    #[must_use]
    pub fn roll_gravity_term_n_m_per_rad(&self) -> f64 {
        self.sprung_mass_kg * GRAVITY_M_PER_S2 * self.sprung_height_above_roll_axis_m
    }

    /// Set `h_s` and the roll-axis inertia from heights above the ground.
    ///
    /// The roll axis joins the front and rear roll centres; below the CG (a behind the front
    /// axle) its height is `h_ra = (b h_rf + a h_rr) / L`, so `h_s = h_cg - h_ra` (Gillespie,
    /// *Fundamentals of Vehicle Dynamics*, ch. 7, with the sprung CG taken at the vehicle CG's
    /// longitudinal position). The roll inertia about the roll axis is
    /// `I_phi = I_xx,cg + m_s h_s^2` (parallel axes).
    ///
    /// `sprung_cg_height_m`: height of the sprung-mass CG above the ground; the roll-centre
    /// heights are above the ground; `roll_inertia_about_cg_kg_m2` is the sprung mass's roll
    /// inertia about the longitudinal axis through its own CG.
    pub fn with_roll_centres(
        mut self,
        sprung_cg_height_m: f64,
        roll_centre_height_front_m: f64,
        roll_centre_height_rear_m: f64,
        roll_inertia_about_cg_kg_m2: f64,
    ) -> Result<Self, Error> {
        finite("sprung_cg_height_m", sprung_cg_height_m)?;
        finite("roll_centre_height_front_m", roll_centre_height_front_m)?;
        finite("roll_centre_height_rear_m", roll_centre_height_rear_m)?;
        positive("roll_inertia_about_cg_kg_m2", roll_inertia_about_cg_kg_m2)?;
        let l = positive("cg_to_front_axle_m + cg_to_rear_axle_m", self.wheelbase_m())?;
        let h_ra = (self.cg_to_rear_axle_m * roll_centre_height_front_m
            + self.cg_to_front_axle_m * roll_centre_height_rear_m)
            / l;
        let h_s = sprung_cg_height_m - h_ra;
        if h_s < 0.0 {
            return Err(Error::InvalidParameter {
                name: "sprung_cg_height_m",
                value: sprung_cg_height_m,
                allowed: "must not lie below the roll axis",
            });
        }
        self.sprung_height_above_roll_axis_m = h_s;
        self.roll_inertia_kg_m2 = roll_inertia_about_cg_kg_m2 + self.sprung_mass_kg * h_s * h_s;
        Ok(self)
    }

    /// Check every field, and that gravity does not overturn the body.
    pub fn validate(&self) -> Result<(), Error> {
        let m = positive("mass_kg", self.mass_kg)?;
        let ms = non_negative("sprung_mass_kg", self.sprung_mass_kg)?;
        if ms > m {
            return Err(Error::InvalidParameter {
                name: "sprung_mass_kg",
                value: ms,
                allowed: "must not exceed mass_kg",
            });
        }
        positive("yaw_inertia_kg_m2", self.yaw_inertia_kg_m2)?;
        positive("roll_inertia_kg_m2", self.roll_inertia_kg_m2)?;
        finite("roll_yaw_product_kg_m2", self.roll_yaw_product_kg_m2)?;
        non_negative(
            "sprung_height_above_roll_axis_m",
            self.sprung_height_above_roll_axis_m,
        )?;
        positive("cg_to_front_axle_m", self.cg_to_front_axle_m)?;
        positive("cg_to_rear_axle_m", self.cg_to_rear_axle_m)?;
        positive("steering_ratio", self.steering_ratio)?;
        positive("speed_m_per_s", self.speed_m_per_s)?;
        self.front.validate("front")?;
        self.rear.validate("rear")?;
        let k = self.roll_stiffness_n_m_per_rad();
        let g = self.roll_gravity_term_n_m_per_rad();
        if k <= g {
            return Err(Error::RollDivergence {
                roll_stiffness_n_m_per_rad: k,
                gravity_term_n_m_per_rad: g,
            });
        }
        // The mass matrix's determinant must be positive (inertia of the coupled body).
        let ms_hs = ms * self.sprung_height_above_roll_axis_m;
        let ixz = self.roll_yaw_product_kg_m2;
        let v = self.speed_m_per_s;
        let det = m * v * (self.yaw_inertia_kg_m2 * self.roll_inertia_kg_m2 - ixz * ixz)
            - ms_hs * ms_hs * v * self.yaw_inertia_kg_m2;
        if det.is_nan() || det <= 0.0 {
            return Err(Error::InvalidParameter {
                name: "roll_inertia_kg_m2",
                value: self.roll_inertia_kg_m2,
                allowed: "the mass matrix must be positive definite: need I_phi > m_s^2 h_s^2 / m + I_xz^2 / I_z",
            });
        }
        self.front.effective("front")?;
        self.rear.effective("rear")?;
        Ok(())
    }

    /// A copy at another speed.
    #[must_use]
    pub fn at_speed(&self, speed_m_per_s: f64) -> Self {
        Self {
            speed_m_per_s,
            ..*self
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn base() -> VehicleParams {
        VehicleParams {
            mass_kg: 1500.0,
            sprung_mass_kg: 1300.0,
            yaw_inertia_kg_m2: 2500.0,
            roll_inertia_kg_m2: 500.0,
            roll_yaw_product_kg_m2: 0.0,
            sprung_height_above_roll_axis_m: 0.5,
            cg_to_front_axle_m: 1.2,
            cg_to_rear_axle_m: 1.5,
            front: AxleParams::rigid(60_000.0, 40_000.0, 2_000.0),
            rear: AxleParams::rigid(70_000.0, 30_000.0, 2_000.0),
            steering_ratio: 16.0,
            speed_m_per_s: 25.0,
            aligning_moment_in_yaw: false,
        }
    }

    #[test]
    fn roll_axis_height_by_hand() {
        // h_ra = (1.5 * 0.05 + 1.2 * 0.11) / 2.7 = 0.2070 / 2.7 = 0.076667 m.
        let p = base().with_roll_centres(0.55, 0.05, 0.11, 400.0).unwrap();
        assert_relative_eq!(
            p.sprung_height_above_roll_axis_m,
            0.55 - 0.207 / 2.7,
            epsilon = 1e-12
        );
        let hs = p.sprung_height_above_roll_axis_m;
        assert_relative_eq!(
            p.roll_inertia_kg_m2,
            400.0 + 1300.0 * hs * hs,
            epsilon = 1e-9
        );
    }

    #[test]
    fn effective_stiffness_by_hand() {
        let mut a = AxleParams::rigid(60_000.0, 0.0, 0.0);
        a.lateral_compliance_steer_rad_per_n = -2e-6;
        a.pneumatic_trail_m = 0.03;
        a.aligning_compliance_steer_rad_per_n_m = 1e-5;
        a.camber_stiffness_n_per_rad = 3000.0;
        a.lateral_compliance_camber_rad_per_n = -5e-6;
        // s = -2e-6 - 0.03 * 1e-5 = -2.3e-6; den = 1 + 0.138 + 0.015 = 1.153.
        let e = a.effective("front").unwrap();
        assert_relative_eq!(e.cornering_n_per_rad, 120_000.0 / 1.153, epsilon = 1e-6);
        assert_relative_eq!(e.camber_n_per_rad, 6_000.0 / 1.153, epsilon = 1e-9);
    }

    #[test]
    fn bad_values_are_typed_errors() {
        let mut p = base();
        p.speed_m_per_s = f64::NAN;
        assert!(matches!(
            p.validate(),
            Err(Error::InvalidParameter {
                name: "speed_m_per_s",
                ..
            })
        ));
        let mut p = base();
        p.front.roll_stiffness_n_m_per_rad = 1000.0;
        p.rear.roll_stiffness_n_m_per_rad = 1000.0;
        // m_s g h_s = 1300 * 9.80665 * 0.5 = 6374 > 2000.
        assert!(matches!(p.validate(), Err(Error::RollDivergence { .. })));
        let mut p = base();
        p.front.lateral_compliance_steer_rad_per_n = 1e-4;
        assert!(matches!(
            p.validate(),
            Err(Error::ComplianceTooLarge { axle: "front", .. })
        ));
        assert!(base().validate().is_ok());
    }
}
