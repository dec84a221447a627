//! The linear lateral/yaw/roll model (paper eq 72) in state-space form.
//!
//! # Equations
//!
//! Reconstructed from Segel (1956) and Abe, *Vehicle Handling Dynamics*, 2nd ed., ch. 7 (the
//! paper's eqs 72-77 are garbled by the PDF extraction and have sign slips). State
//! `x = [beta, r, phi, p]` (sideslip, yaw rate, roll angle, roll rate `p = dphi/dt`), input the
//! steering-wheel angle `delta_sw` (road-wheel angle `delta = delta_sw / i_s`):
//!
//! ```text
//! lateral:  m V (beta' + r) - m_s h_s p'                 = Y_f + Y_r
//! yaw:      I_z r' - I_xz p'                             = l_f Y_f - l_r Y_r
//! roll:     I_phi p' - I_xz r' - m_s h_s V (beta' + r)   = -(K_phi - m_s g h_s) phi - C_phi p
//! ```
//!
//! with the axle forces (paper eqs 69-71 with eqs 66-68 linearised: each wheel's force
//! `(C alpha + C_gamma Gamma phi) / (1 - C s - C_gamma g)`, see [`crate::AxleParams::effective`]
//! and the K&C-coupling page of the repository's docs/, section 3)
//!
//! ```text
//! Y_f = C_f,eff (delta + eps_f phi - beta - a r / V) + C_gf,eff Gamma_f phi
//! Y_r = C_r,eff (       eps_r phi - beta + b r / V) + C_gr,eff Gamma_r phi
//! ```
//!
//! `l_f = a`, `l_r = b` (paper, Segel), or `a - t_f`, `b + t_r` when
//! [`crate::VehicleParams::aligning_moment_in_yaw`] is set. The roll equation is taken about the
//! roll axis (hence `I_phi` about that axis) and its gravity term is **destabilising**:
//! `-(K_phi - m_s g h_s) phi`. This follows the paper's eq 73 (and Segel); eq 72 prints
//! `+(K_phi + m_s g h_s)` on the right-hand side, which would make gravity stabilise the roll,
//! contrary to the physics (the weight of a CG displaced sideways by `h_s phi` adds a moment
//! `+m_s g h_s phi` in the direction of the roll).
//!
//! Lateral acceleration is `a_y = V (beta' + r)`, the acceleration of the point of the roll
//! axis below the CG (Segel's and Abe's choice; it equals the whole vehicle's CG acceleration
//! when `h_s = 0`). Neglected, as in the paper: the roll-rate-induced slip at the contact
//! patches, unsprung-mass roll, and tyre relaxation lengths.

#![allow(non_snake_case)]

use nalgebra::{Complex, Matrix4, RowVector4, Vector4};

use crate::error::Error;
use crate::params::{GRAVITY_M_PER_S2, VehicleParams};

/// Index of sideslip `beta` in the state vector.
pub const STATE_SIDESLIP: usize = 0;
/// Index of yaw rate `r` in the state vector.
pub const STATE_YAW_RATE: usize = 1;
/// Index of roll angle `phi` in the state vector.
pub const STATE_ROLL: usize = 2;
/// Index of roll rate `p` in the state vector.
pub const STATE_ROLL_RATE: usize = 3;

/// The model `x' = A x + B u`, `y = C x + D u` with `u` the steering-wheel angle (rad) and
/// `y = [r, phi, beta, a_y]` (rad/s, rad, rad, m/s^2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StateSpace {
    /// System matrix, state `[beta, r, phi, p]`.
    pub a: Matrix4<f64>,
    /// Input vector (per rad of steering-wheel angle).
    pub b: Vector4<f64>,
    /// Output matrix, outputs `[r, phi, beta, a_y]`.
    pub c: Matrix4<f64>,
    /// Feed-through (only `a_y` has one: the front force acts at once).
    pub d: Vector4<f64>,
    /// Speed, m/s (kept for error messages and delays).
    pub speed_m_per_s: f64,
    /// The masses, inertias and roll stiffness that weigh the state in the energy of a motion.
    pub energy: EnergyWeights,
}

/// The weights of the mechanical energy of a motion of the model, by coordinates.
///
/// The motion's velocities are the lateral velocity `v = V beta`, the yaw rate `r` and the
/// roll rate `p`; to second order the kinetic energy is the quadratic form of the equations'
/// (symmetric) mass matrix, and the potential energy that of the roll angle with the net roll
/// stiffness (springs and bars less gravity's `m_s g h_s`):
///
/// ```text
/// T = 1/2 (m v^2 + I_z r^2 + I_phi p^2) - m_s h_s v p - I_xz r p,   U = 1/2 (K_phi - m_s g h_s) phi^2.
/// ```
///
/// For a harmonic motion with complex amplitudes the time averages are a quarter of the
/// squared moduli times the weights (`<T> = 1/4 q'^H M q'`, `<U> = 1/4 q^H K q`; Meirovitch,
/// *Fundamentals of Vibrations*, McGraw-Hill 2001, ch. 2 and 7). The diagonal terms split them
/// by coordinates: the yaw/sideslip coordinates hold `1/4 (m |v|^2 + I_z |r|^2)` (the tyre
/// forces are not conservative: no potential energy), the roll coordinates
/// `1/4 (I_phi |p|^2 + (K_phi - m_s g h_s) |phi|^2)`; the coupling terms belong to neither.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnergyWeights {
    /// Whole-vehicle mass `m`, kg.
    pub mass_kg: f64,
    /// Yaw inertia `I_z`, kg m^2.
    pub yaw_inertia_kg_m2: f64,
    /// Roll inertia about the roll axis `I_phi`, kg m^2.
    pub roll_inertia_kg_m2: f64,
    /// Net roll stiffness `K_phi - m_s g h_s`, N m/rad.
    pub net_roll_stiffness_n_m_per_rad: f64,
}

/// The time-averaged mechanical energy of a harmonic motion split by coordinates
/// ([`EnergyWeights`]), J per unit amplitude squared.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModeEnergy {
    /// `1/4 (m |V beta|^2 + I_z |r|^2)`, J.
    pub yaw_sideslip: f64,
    /// `1/4 (I_phi |p|^2 + (K_phi - m_s g h_s) |phi|^2)`, J.
    pub roll: f64,
}

impl EnergyWeights {
    /// The yaw/sideslip and roll parts of the time-averaged energy of the motion with state
    /// amplitudes `x` (`[beta, r, phi, p]`, rad, rad/s, rad, rad/s) at speed `speed_m_per_s`.
    #[must_use]
    pub fn split(&self, x: &Vector4<Complex<f64>>, speed_m_per_s: f64) -> ModeEnergy {
        let v = x[STATE_SIDESLIP].norm() * speed_m_per_s;
        let r = x[STATE_YAW_RATE].norm();
        let phi = x[STATE_ROLL].norm();
        let p = x[STATE_ROLL_RATE].norm();
        ModeEnergy {
            yaw_sideslip: 0.25 * (self.mass_kg * v * v + self.yaw_inertia_kg_m2 * r * r),
            roll: 0.25
                * (self.roll_inertia_kg_m2 * p * p
                    + self.net_roll_stiffness_n_m_per_rad * phi * phi),
        }
    }
}

/// Output index of yaw rate `r` (rad/s).
pub const OUT_YAW_RATE: usize = 0;
/// Output index of roll angle `phi` (rad).
pub const OUT_ROLL: usize = 1;
/// Output index of sideslip `beta` (rad).
pub const OUT_SIDESLIP: usize = 2;
/// Output index of lateral acceleration `a_y` (m/s^2).
pub const OUT_LAT_ACC: usize = 3;

impl StateSpace {
    /// Build the state-space model from validated parameters.
    pub fn new(p: &VehicleParams) -> Result<Self, Error> {
        p.validate()?;
        let ef = p.front.effective("front")?;
        let er = p.rear.effective("rear")?;
        let (m, ms, v) = (p.mass_kg, p.sprung_mass_kg, p.speed_m_per_s);
        let hs = p.sprung_height_above_roll_axis_m;
        let (a, b) = (p.cg_to_front_axle_m, p.cg_to_rear_axle_m);
        let (iz, iphi, ixz) = (
            p.yaw_inertia_kg_m2,
            p.roll_inertia_kg_m2,
            p.roll_yaw_product_kg_m2,
        );
        let (lf, lr) = if p.aligning_moment_in_yaw {
            (a - p.front.pneumatic_trail_m, b + p.rear.pneumatic_trail_m)
        } else {
            (a, b)
        };
        let (cf, cr) = (ef.cornering_n_per_rad, er.cornering_n_per_rad);
        // Roll derivative of each axle force: roll steer through the cornering stiffness and
        // roll camber through the camber stiffness.
        let yphi_f = cf * p.front.kc.roll_steer + ef.camber_n_per_rad * p.front.kc.roll_camber;
        let yphi_r = cr * p.rear.kc.roll_steer + er.camber_n_per_rad * p.rear.kc.roll_camber;
        // Derivatives of Y = Y_f + Y_r and N = l_f Y_f - l_r Y_r.
        let y_beta = -(cf + cr);
        let y_r = (-a * cf + b * cr) / v;
        let y_phi = yphi_f + yphi_r;
        let y_delta = cf / p.steering_ratio;
        let n_beta = -lf * cf + lr * cr;
        let n_r = (-lf * a * cf - lr * b * cr) / v;
        let n_phi = lf * yphi_f - lr * yphi_r;
        let n_delta = lf * cf / p.steering_ratio;
        let k_eff = p.roll_stiffness_n_m_per_rad() - ms * GRAVITY_M_PER_S2 * hs;
        let c_phi = p.roll_damping_n_m_s_per_rad();
        let mh = ms * hs;

        // M x' = K x + F u.
        #[rustfmt::skip]
        let mass = Matrix4::new(
            m * v,   0.0,  0.0, -mh,
            0.0,     iz,   0.0, -ixz,
            0.0,     0.0,  1.0, 0.0,
            -mh * v, -ixz, 0.0, iphi,
        );
        #[rustfmt::skip]
        let stiff = Matrix4::new(
            y_beta, y_r - m * v, y_phi,  0.0,
            n_beta, n_r,         n_phi,  0.0,
            0.0,    0.0,         0.0,    1.0,
            0.0,    mh * v,      -k_eff, -c_phi,
        );
        let force = Vector4::new(y_delta, n_delta, 0.0, 0.0);
        let lu = mass.lu();
        let a_mat = lu.solve(&stiff).ok_or(Error::InvalidParameter {
            name: "roll_inertia_kg_m2",
            value: iphi,
            allowed: "the mass matrix must be invertible",
        })?;
        let b_vec = lu.solve(&force).ok_or(Error::InvalidParameter {
            name: "roll_inertia_kg_m2",
            value: iphi,
            allowed: "the mass matrix must be invertible",
        })?;
        // a_y = V (beta' + r) = V (A[0,:] x + B[0] u + r).
        let mut ay_row: RowVector4<f64> = a_mat.row(STATE_SIDESLIP) * v;
        ay_row[STATE_YAW_RATE] += v;
        let mut c = Matrix4::zeros();
        c[(OUT_YAW_RATE, STATE_YAW_RATE)] = 1.0;
        c[(OUT_ROLL, STATE_ROLL)] = 1.0;
        c[(OUT_SIDESLIP, STATE_SIDESLIP)] = 1.0;
        c.set_row(OUT_LAT_ACC, &ay_row);
        let d = Vector4::new(0.0, 0.0, 0.0, v * b_vec[STATE_SIDESLIP]);
        Ok(Self {
            a: a_mat,
            b: b_vec,
            c,
            d,
            speed_m_per_s: v,
            energy: EnergyWeights {
                mass_kg: m,
                yaw_inertia_kg_m2: iz,
                roll_inertia_kg_m2: iphi,
                net_roll_stiffness_n_m_per_rad: k_eff,
            },
        })
    }

    /// Steady-state output per rad of steering-wheel angle, `-C A^-1 B + D` (outputs
    /// `[r, phi, beta, a_y]`).
    pub fn dc_gains(&self) -> Result<Vector4<f64>, Error> {
        let x = self.a.lu().solve(&self.b).ok_or(Error::Unstable {
            speed_m_per_s: self.speed_m_per_s,
            real: 0.0,
            imag: 0.0,
        })?;
        Ok(-(self.c * x) + self.d)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::AxleParams;
    use approx::assert_relative_eq;

    fn car() -> VehicleParams {
        VehicleParams {
            mass_kg: 1500.0,
            sprung_mass_kg: 1300.0,
            yaw_inertia_kg_m2: 2500.0,
            roll_inertia_kg_m2: 500.0,
            roll_yaw_product_kg_m2: 40.0,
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

    /// The state derivative from A, B must satisfy the three equations of motion written out
    /// term by term (a second transcription of the equations, not of the matrices).
    #[test]
    fn equations_of_motion_hold_for_a_random_state() {
        let p = car();
        let ss = StateSpace::new(&p).unwrap();
        let x = Vector4::new(0.01, 0.2, 0.03, -0.1);
        let u = 0.5;
        let xd = ss.a * x + ss.b * u;
        let (beta, r, phi, pr) = (x[0], x[1], x[2], x[3]);
        let (bd, rd, _phid, pd) = (xd[0], xd[1], xd[2], xd[3]);
        let v = p.speed_m_per_s;
        let cf = 120_000.0;
        let cr = 140_000.0;
        let yf = cf * (u / 16.0 - beta - 1.2 * r / v);
        let yr = cr * (-beta + 1.5 * r / v);
        let ay = v * (bd + r);
        assert_relative_eq!(
            1500.0 * ay - 1300.0 * 0.5 * pd,
            yf + yr,
            max_relative = 1e-12
        );
        assert_relative_eq!(
            2500.0 * rd - 40.0 * pd,
            1.2 * yf - 1.5 * yr,
            max_relative = 1e-12
        );
        let roll_lhs = 500.0 * pd - 40.0 * rd - 1300.0 * 0.5 * ay;
        let roll_rhs = -(70_000.0 - 1300.0 * GRAVITY_M_PER_S2 * 0.5) * phi - 4_000.0 * pr;
        assert_relative_eq!(roll_lhs, roll_rhs, max_relative = 1e-12);
        // The a_y output row reproduces V (beta' + r).
        let y = ss.c * x + ss.d * u;
        assert_relative_eq!(y[OUT_LAT_ACC], ay, max_relative = 1e-12);
    }
}
