//! Steady-state cornering (ISO 4138 constant radius): steering-wheel angle, roll and
//! sideslip vs lateral acceleration, the understeer gradient and the characteristic or
//! critical speed; linear, or with the non-linear tyres of [`crate::tyre`].
//!
//! In a steady turn of radius `R` (curvature `kappa = 1/R`) at lateral acceleration `a_y`, the
//! model's equations with all derivatives zero give (paper eq 72 with `d/dt = 0`):
//! `Y_f = m a_y l_r / (l_f + l_r)`, `Y_r = m a_y l_f / (l_f + l_r)`,
//! `phi = m_s h_s a_y / (K_phi - m_s g h_s)`, the axle slips
//! `alpha_f = delta - beta - a kappa`, `alpha_r = -beta + b kappa` from the axle
//! characteristics, hence `beta = b kappa - alpha_r` and
//! `delta = L kappa + alpha_f - alpha_r` (Gillespie, *Fundamentals of Vehicle Dynamics*, eq 6-15).
//! In the linear model `alpha_f - alpha_r = K a_y` with `K` the understeer gradient: it
//! collects the tyre, roll-steer, roll-camber and compliance terms of Gillespie's ch. 6.

use serde::{Deserialize, Serialize};

use crate::error::{Error, positive};
use crate::params::{GRAVITY_M_PER_S2, VehicleParams};
use crate::tyre::{Axle, NonlinearTyres, StaticAlignment, axle_slip_angle, levers, roll_gradient};

/// Linear steady-state characteristics.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Understeer {
    /// Understeer gradient `K = d(delta - L/R)/d a_y` of the road-wheel angle, rad/(m/s^2)
    /// (positive: understeer).
    pub gradient_rad_per_m_s2: f64,
    /// The same for the steering-wheel angle, deg/g (`i_s K` in display units).
    pub steering_wheel_gradient_deg_per_g: f64,
    /// Roll gradient `d phi / d a_y`, deg/g.
    pub roll_gradient_deg_per_g: f64,
    /// Sideslip gradient at infinite radius `d beta / d a_y`, deg/g.
    pub sideslip_gradient_deg_per_g: f64,
    /// Characteristic speed `sqrt(L / K)` (understeer), m/s.
    pub characteristic_speed_m_per_s: Option<f64>,
    /// Critical speed `sqrt(-L / K)` (oversteer), m/s.
    pub critical_speed_m_per_s: Option<f64>,
}

/// Linear steady state at lateral acceleration `ay` (m/s^2) and curvature `kappa` (1/m):
/// `(delta, beta, phi)` in rad.
pub fn linear_steady_state(
    p: &VehicleParams,
    ay: f64,
    kappa: f64,
) -> Result<(f64, f64, f64), Error> {
    p.validate()?;
    let ef = p.front.effective("front")?;
    let er = p.rear.effective("rear")?;
    let (lf, lr) = levers(p);
    let yf = p.mass_kg * ay * lr / (lf + lr);
    let yr = p.mass_kg * ay * lf / (lf + lr);
    let phi = roll_gradient(p) * ay;
    let alpha_f = (yf - ef.camber_n_per_rad * p.front.kc.roll_camber * phi)
        / ef.cornering_n_per_rad
        - p.front.kc.roll_steer * phi;
    let alpha_r = (yr - er.camber_n_per_rad * p.rear.kc.roll_camber * phi) / er.cornering_n_per_rad
        - p.rear.kc.roll_steer * phi;
    let beta = p.cg_to_rear_axle_m * kappa - alpha_r;
    let delta = p.wheelbase_m() * kappa + alpha_f - alpha_r;
    Ok((delta, beta, phi))
}

/// The understeer gradient and related steady-state values of the linear model.
pub fn understeer(p: &VehicleParams) -> Result<Understeer, Error> {
    let (k, beta, phi) = linear_steady_state(p, 1.0, 0.0)?;
    let deg_per_g = 180.0 / std::f64::consts::PI * GRAVITY_M_PER_S2;
    let l = p.wheelbase_m();
    Ok(Understeer {
        gradient_rad_per_m_s2: k,
        steering_wheel_gradient_deg_per_g: p.steering_ratio * k * deg_per_g,
        roll_gradient_deg_per_g: phi * deg_per_g,
        sideslip_gradient_deg_per_g: beta * deg_per_g,
        characteristic_speed_m_per_s: (k > 0.0).then(|| (l / k).sqrt()),
        critical_speed_m_per_s: (k < 0.0).then(|| (-l / k).sqrt()),
    })
}

/// One point of a constant-radius test (ISO 4138). The first three columns are the CLI's
/// contract (`lat_acc_g,steering_wheel_deg,roll_deg`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SteadyRow {
    /// Lateral acceleration, g.
    pub lat_acc_g: f64,
    /// Steering-wheel angle, deg.
    pub steering_wheel_deg: f64,
    /// Roll angle, deg (positive right side down, i.e. out of a left turn).
    pub roll_deg: f64,
    /// Sideslip angle at the CG, deg.
    pub sideslip_deg: f64,
    /// Speed, km/h.
    pub speed_kmh: f64,
}

/// The constant-radius test at radius `radius_m` for each lateral acceleration in
/// `lat_acc_g` (>= 0, ascending; a left turn), with the linear model (`tyres = None`) or the
/// non-linear tyres. With the non-linear tyres the curve ends at the first acceleration an
/// axle cannot reach (tyre limit or wheel lift): the rows before it are returned.
pub fn constant_radius(
    p: &VehicleParams,
    tyres: Option<&NonlinearTyres>,
    radius_m: f64,
    lat_acc_g: &[f64],
) -> Result<Vec<SteadyRow>, Error> {
    let r = positive("radius_m", radius_m)?;
    p.validate()?;
    let kappa = 1.0 / r;
    let deg = 180.0 / std::f64::consts::PI;
    let mut rows = Vec::with_capacity(lat_acc_g.len());
    for &g in lat_acc_g {
        if !(g.is_finite() && g >= 0.0) {
            return Err(Error::InvalidParameter {
                name: "lat_acc_g",
                value: g,
                allowed: "must be finite and >= 0",
            });
        }
        let ay = g * GRAVITY_M_PER_S2;
        let (delta, beta, phi) = match tyres {
            None => linear_steady_state(p, ay, kappa)?,
            Some(nt) => {
                let none = StaticAlignment::default();
                let af = axle_slip_angle(p, nt, Axle::Front, ay, none);
                let ar = axle_slip_angle(p, nt, Axle::Rear, ay, none);
                match (af, ar) {
                    (Ok(af), Ok(ar)) => {
                        let beta = p.cg_to_rear_axle_m * kappa - ar;
                        (
                            p.wheelbase_m() * kappa + af - ar,
                            beta,
                            roll_gradient(p) * ay,
                        )
                    }
                    (Err(Error::BeyondTyreLimit { .. } | Error::WheelLift { .. }), _)
                    | (_, Err(Error::BeyondTyreLimit { .. } | Error::WheelLift { .. })) => break,
                    (Err(e), _) | (_, Err(e)) => return Err(e),
                }
            }
        };
        rows.push(SteadyRow {
            lat_acc_g: g,
            steering_wheel_deg: p.steering_ratio * delta * deg,
            roll_deg: phi * deg,
            sideslip_deg: beta * deg,
            speed_kmh: (ay * r).sqrt() * 3.6,
        });
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::AxleParams;

    #[test]
    fn rigid_car_gradient_is_the_bicycle_formula() {
        let p = VehicleParams {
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
        };
        // K = m/L (b / C_f - a / C_r) with axle stiffnesses 120 and 140 kN/rad.
        let k = 1500.0 / 2.7 * (1.5 / 120_000.0 - 1.2 / 140_000.0);
        let u = understeer(&p).unwrap();
        assert!((u.gradient_rad_per_m_s2 - k).abs() < 1e-15);
        assert!((u.characteristic_speed_m_per_s.unwrap() - (2.7 / k).sqrt()).abs() < 1e-9);
    }
}
