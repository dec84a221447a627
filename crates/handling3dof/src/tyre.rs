//! Non-linear axle characteristics for steady-state cornering: a Magic Formula lateral tyre
//! (PAC2002, pure side slip, zero camber in the slip term) with lateral load transfer, static
//! toe and camber, and the same K&C terms as the linear model, per wheel.
//!
//! # Tyre
//!
//! Each axle's tyre is a [`kandc_tyre::Pac2002`] ([`LateralTyre`]): the pure-slip lateral force
//! `Fy0` (Pacejka, *Tire and Vehicle Dynamics*, 3rd ed., eq 4.E19 with 4.E20-4.E29, evaluated by
//! [`kandc_tyre::Pac2002::pure_lateral_force`] at zero camber) plus a linear camber thrust
//! `C_gamma(Fz) gamma`. With only `FNOMIN`, `PKY1`, `PKY2`, `PCY1`, `PDY1`, `PEY1` given
//! ([`LateralCoefficients`]) this is `Fy = D sin(C atan(B alpha - E (B alpha - atan(B alpha))))`,
//! `C = pcy1`, `D = pdy1 Fz`, `B C D = |pky1| Fz0 sin(2 atan(Fz / (pky2 Fz0)))`, `E = pey1`.
//!
//! ## Axes
//!
//! This model counts a wheel's slip `alpha` positive when it gives a force towards vehicle +y
//! (`alpha = delta - beta - a r / V` at the front, a linearised slip: the lateral slip
//! `tan alpha`), its inclination positive towards +y, and its cornering and camber stiffness
//! positive. The tyre's TYDEX W axes (`x_W` forward, `y_W` left, `z_W` up, the vehicle's axes
//! turned by the steer angle) count the slip angle the other way (`tan alpha_W = Vcy / Vcx`)
//! and the inclination positive with the top towards `-y_W`. So, per wheel:
//! `tan alpha_W = -alpha`, `gamma_W = -gamma`, `Fy = Fy_W` (the same force along +y),
//! cornering stiffness `C_alpha = -Kyα`, camber stiffness `C_gamma = -Kyγ`. A wheel on the side
//! the file's `TYRESIDE` names carries the tyre as the file describes it; a wheel on the other
//! side its mirror image ([`kandc_tyre::Pac2002::evaluate_mounted`]); for a tyre without
//! asymmetry (no `PHY*`, `PVY*`), the same force.
//!
//! # Load transfer (left turn, `a_y > 0`, the right wheels are outside)
//!
//! Per axle (Gillespie, *Fundamentals of Vehicle Dynamics*, eq 7-6; Milliken & Milliken,
//! *Race Car Vehicle Dynamics*, section 18.4):
//! `dFz_i = [K_phi,i phi + m_s,i h_rc,i a_y + m_u,i h_u a_y] / t_i`, with the sprung mass split
//! `m_s,f = m_s b / L`, `m_s,r = m_s a / L`, and `phi` the steady roll angle
//! `phi = m_s h_s a_y / (K_phi - m_s g h_s)`.
//!
//! # Per wheel
//!
//! Each wheel's force solves
//! `F = Fy(alpha + delta_static + eps phi + s F, Fz) + C_gamma(Fz) (gamma_static + Gamma phi + g F)`
//! (Newton), with the coefficients of
//! [`crate::AxleParams`]; the axle's slip angle is then found so that the two wheels give the
//! axle force the manoeuvre needs. Static toe-in steers the left wheel to the right and the
//! right wheel to the left; static (ISO) camber inclines the left wheel towards +y and the right
//! wheel towards -y. In a turn the outer wheel thus sees `alpha + toe` and the inner
//! `alpha - toe` (paper, text before eq 66).

use kandc_tyre::{Coefficients, FileVersion, Limits, Pac2002, TyreSide};
use serde::{Deserialize, Serialize};

use crate::error::{Error, finite, non_negative, positive};
use crate::params::{AxleParams, GRAVITY_M_PER_S2, VehicleParams};

/// A PAC2002 tyre given by its pure lateral coefficients alone (the inline `[tyres]` of a
/// vehicle file): every other coefficient 0 and every scaling factor 1, the tyre crate's
/// policy for absent coefficients.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LateralCoefficients {
    /// Nominal load `Fz0` (FNOMIN), N.
    pub nominal_load_n: f64,
    /// PKY1: maximum of the cornering stiffness over `Fz0` (negative in TYDEX W axes), 1.
    pub pky1: f64,
    /// PKY2: load at which the cornering stiffness peaks, over `Fz0`, 1.
    pub pky2: f64,
    /// PCY1: shape factor `C`, 1.
    pub pcy1: f64,
    /// PDY1: friction coefficient `mu`, 1.
    pub pdy1: f64,
    /// PEY1: curvature factor `E` (<= 1), 1.
    pub pey1: f64,
    /// `UNLOADED_RADIUS` `R0`, m (the aligning-torque terms scale with it; the lateral force
    /// does not read it).
    pub unloaded_radius_m: f64,
}

impl LateralCoefficients {
    /// The [`Pac2002`] tyre these coefficients describe: `TYRESIDE` left, no validity limits,
    /// the reference speed of the rolling resistance `LONGVL` 1 m/s (without `QSY*`
    /// coefficients the rolling resistance is zero at any speed, so it plays no part).
    #[must_use]
    pub fn tyre(&self) -> Pac2002 {
        Pac2002 {
            version: FileVersion::Pac2002,
            tyre_side: TyreSide::Left,
            nominal_load_n: self.nominal_load_n,
            unloaded_radius_m: self.unloaded_radius_m,
            measurement_speed_m_per_s: 1.0,
            limits: Limits::default(),
            coefficients: Coefficients {
                pky1: self.pky1,
                pky2: self.pky2,
                pcy1: self.pcy1,
                pdy1: self.pdy1,
                pey1: self.pey1,
                ..Coefficients::default()
            },
        }
    }
}

/// Where an axle's camber stiffness comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CamberStiffness {
    /// Proportional to the load: `C_gamma = k Fz`, with `k` in 1/rad (>= 0). The inline tyre
    /// of a vehicle file, whose coefficients have no camber terms.
    PerLoad {
        /// `k = C_gamma / Fz`, 1/rad.
        per_rad: f64,
    },
    /// The tyre's own `-Kyγ(Fz)` ([`kandc_tyre::Pac2002::camber_stiffness`]).
    FromTyre,
}

/// One axle's tyre for the handling model: a PAC2002 tyre and its camber stiffness (module doc,
/// "Axes", for the signs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LateralTyre {
    /// The tyre, in its TYDEX W axes as its file describes it.
    pub tyre: Pac2002,
    /// The camber stiffness.
    pub camber: CamberStiffness,
}

impl LateralTyre {
    /// Cornering stiffness `C_alpha = -Kyα(Fz, 0)` at load `fz` (N), N/rad (positive for an
    /// ordinary tyre); 0 at `fz <= 0`.
    #[must_use]
    pub fn cornering_stiffness(&self, fz: f64) -> f64 {
        if fz <= 0.0 {
            return 0.0;
        }
        -self.tyre.cornering_stiffness(fz, 0.0)
    }

    /// Camber stiffness `C_gamma` at load `fz` (N), N/rad (positive for an ordinary tyre).
    #[must_use]
    pub fn camber_stiffness(&self, fz: f64) -> f64 {
        match self.camber {
            CamberStiffness::PerLoad { per_rad } => per_rad * fz,
            CamberStiffness::FromTyre => -self.tyre.camber_stiffness(fz),
        }
    }

    /// Lateral force (N, along vehicle +y) and its slope `dFy/dalpha` (N/rad) at zero camber,
    /// slip `alpha` (rad, this model's sign) and load `fz` (N), of the tyre mounted on `side`.
    #[must_use]
    pub fn force_and_slope(&self, side: TyreSide, alpha: f64, fz: f64) -> (f64, f64) {
        if side == self.tyre.tyre_side {
            let (fy, slope) = self.tyre.pure_lateral_force(fz, -alpha, 0.0);
            (fy, -slope)
        } else {
            // The mirror image: Fy(tan alpha_W) = -Fy_file(-tan alpha_W), tan alpha_W = -alpha.
            let (fy, slope) = self.tyre.pure_lateral_force(fz, alpha, 0.0);
            (-fy, -slope)
        }
    }

    pub(crate) fn validate(&self, axle: &'static str) -> Result<(), Error> {
        let fz0 = self.tyre.nominal_load_n;
        positive(axle, fz0)?;
        let c = self.cornering_stiffness(fz0);
        if !(c.is_finite() && c > 0.0) {
            return Err(Error::InvalidParameter {
                name: axle,
                value: c,
                allowed: "a tyre whose cornering stiffness at FNOMIN is finite and positive",
            });
        }
        if let CamberStiffness::PerLoad { per_rad } = self.camber {
            non_negative("camber_stiffness_per_load_per_rad", per_rad)?;
        }
        Ok(())
    }
}

/// Geometry and masses for the lateral load transfer.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LoadTransfer {
    /// Front track, m.
    pub track_front_m: f64,
    /// Rear track, m.
    pub track_rear_m: f64,
    /// Front roll-centre height above the ground, m.
    pub roll_centre_height_front_m: f64,
    /// Rear roll-centre height above the ground, m.
    pub roll_centre_height_rear_m: f64,
    /// Front unsprung mass (both wheels), kg.
    pub unsprung_mass_front_kg: f64,
    /// Rear unsprung mass (both wheels), kg.
    pub unsprung_mass_rear_kg: f64,
    /// Height of the unsprung masses' CG (about the wheel-centre height), m.
    pub unsprung_cg_height_m: f64,
}

/// The non-linear tyre option: a Magic Formula tyre per axle and the load transfer.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NonlinearTyres {
    /// The front tyre (both front wheels).
    pub front: LateralTyre,
    /// The rear tyre (both rear wheels).
    pub rear: LateralTyre,
    /// Load-transfer geometry.
    pub load_transfer: LoadTransfer,
}

/// Static alignment of an axle's two wheels (mirror-symmetric).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct StaticAlignment {
    /// Toe of each wheel, rad, positive toe-in.
    pub toe_in_rad: f64,
    /// ISO camber of each wheel, rad, positive top outboard.
    pub camber_rad: f64,
}

/// An axle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Axle {
    /// The front axle.
    Front,
    /// The rear axle.
    Rear,
}

impl Axle {
    /// `"front"` or `"rear"`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Front => "front",
            Self::Rear => "rear",
        }
    }
}

impl NonlinearTyres {
    /// Static vertical load of one tyre on `axle`, N (`m g b / (2 L)` front, `m g a / (2 L)` rear).
    #[must_use]
    pub fn static_load_n(p: &VehicleParams, axle: Axle) -> f64 {
        let l = p.wheelbase_m();
        let share = match axle {
            Axle::Front => p.cg_to_rear_axle_m,
            Axle::Rear => p.cg_to_front_axle_m,
        };
        p.mass_kg * GRAVITY_M_PER_S2 * share / (2.0 * l)
    }

    /// `p` with each axle's per-tyre cornering and camber stiffness replaced by the tyre's at
    /// its static load: the linear model that is this option's small-acceleration tangent.
    #[must_use]
    pub fn tangent_params(&self, p: &VehicleParams) -> VehicleParams {
        let mut q = *p;
        for (axle, ap) in [(Axle::Front, &mut q.front), (Axle::Rear, &mut q.rear)] {
            let fz = Self::static_load_n(p, axle);
            let tyre = self.tyre(axle);
            ap.cornering_stiffness_n_per_rad = tyre.cornering_stiffness(fz);
            ap.camber_stiffness_n_per_rad = tyre.camber_stiffness(fz);
        }
        q
    }

    /// The tyre of `axle`.
    #[must_use]
    pub fn tyre(&self, axle: Axle) -> &LateralTyre {
        match axle {
            Axle::Front => &self.front,
            Axle::Rear => &self.rear,
        }
    }

    pub(crate) fn validate(&self) -> Result<(), Error> {
        self.front.validate("front tyre")?;
        self.rear.validate("rear tyre")?;
        let lt = &self.load_transfer;
        positive("track_front_m", lt.track_front_m)?;
        positive("track_rear_m", lt.track_rear_m)?;
        finite("roll_centre_height_front_m", lt.roll_centre_height_front_m)?;
        finite("roll_centre_height_rear_m", lt.roll_centre_height_rear_m)?;
        non_negative("unsprung_mass_front_kg", lt.unsprung_mass_front_kg)?;
        non_negative("unsprung_mass_rear_kg", lt.unsprung_mass_rear_kg)?;
        non_negative("unsprung_cg_height_m", lt.unsprung_cg_height_m)?;
        Ok(())
    }
}

/// Steady roll angle per lateral acceleration, `m_s h_s / (K_phi - m_s g h_s)`, rad/(m/s^2).
#[must_use]
pub fn roll_gradient(p: &VehicleParams) -> f64 {
    p.sprung_mass_kg * p.sprung_height_above_roll_axis_m
        / (p.roll_stiffness_n_m_per_rad() - p.roll_gravity_term_n_m_per_rad())
}

/// The lever arms of the axle forces in the yaw balance (as in the model).
pub(crate) fn levers(p: &VehicleParams) -> (f64, f64) {
    if p.aligning_moment_in_yaw {
        (
            p.cg_to_front_axle_m - p.front.pneumatic_trail_m,
            p.cg_to_rear_axle_m + p.rear.pneumatic_trail_m,
        )
    } else {
        (p.cg_to_front_axle_m, p.cg_to_rear_axle_m)
    }
}

/// Bound on the Newton iterations of one wheel's compliance loop.
const MAX_WHEEL_ITERATIONS: usize = 50;
/// Bisections of the axle slip angle: from the 0.005 rad scan bracket to below 1e-13 rad
/// takes 36.
const MAX_BISECTIONS: usize = 60;

/// Force of one wheel, solving the compliance loop by Newton.
fn wheel_force(
    tyre: &LateralTyre,
    side: TyreSide,
    ap: &AxleParams,
    slip_rad: f64,
    incl_rad: f64,
    fz: f64,
) -> Result<f64, Error> {
    let s = ap.compliance_steer_rad_per_n();
    let g = ap.kc.lateral_compliance_camber_rad_per_n;
    let cg = tyre.camber_stiffness(fz);
    let mut f = tyre.force_and_slope(side, slip_rad, fz).0 + cg * incl_rad;
    let mut res = f64::INFINITY;
    for _ in 0..MAX_WHEEL_ITERATIONS {
        let (fy, slope) = tyre.force_and_slope(side, slip_rad + s * f, fz);
        res = f - fy - cg * (incl_rad + g * f);
        let der = 1.0 - slope * s - cg * g;
        if der.abs() < 1e-12 {
            break;
        }
        let step = res / der;
        f -= step;
        if step.abs() < 1e-10 * (1.0 + f.abs()) {
            return Ok(f);
        }
    }
    Err(Error::NoConvergence {
        method: "wheel force with compliance (Newton)",
        iterations: MAX_WHEEL_ITERATIONS,
        residual: res,
    })
}

/// The axle slip angle `alpha` (rad; `delta - beta - a r/V` front, `-beta + b r/V` rear) at
/// which `axle` produces the force a steady turn at `lat_acc` (m/s^2, >= 0: left turn) needs.
#[allow(clippy::too_many_lines)] // One bracketing-and-bisection solve, clearest in one piece.
pub fn axle_slip_angle(
    p: &VehicleParams,
    nt: &NonlinearTyres,
    axle: Axle,
    lat_acc: f64,
    align: StaticAlignment,
) -> Result<f64, Error> {
    p.validate()?;
    nt.validate()?;
    let ay = non_negative("lat_acc_m_per_s2", lat_acc)?;
    if ay == 0.0 {
        // Mirror symmetry: with no load transfer the two wheels' forces cancel at alpha = 0.
        return Ok(0.0);
    }
    let (lf, lr) = levers(p);
    let phi = roll_gradient(p) * ay;
    let lt = &nt.load_transfer;
    let l = p.wheelbase_m();
    let (ap, share_force, ms_share, h_rc, m_u, track) = match axle {
        Axle::Front => (
            &p.front,
            lr / (lf + lr),
            p.cg_to_rear_axle_m / l,
            lt.roll_centre_height_front_m,
            lt.unsprung_mass_front_kg,
            lt.track_front_m,
        ),
        Axle::Rear => (
            &p.rear,
            lf / (lf + lr),
            p.cg_to_front_axle_m / l,
            lt.roll_centre_height_rear_m,
            lt.unsprung_mass_rear_kg,
            lt.track_rear_m,
        ),
    };
    let f_req = p.mass_kg * ay * share_force;
    let dfz = (ap.kc.roll_stiffness_n_m_per_rad * phi
        + p.sprung_mass_kg * ms_share * h_rc * ay
        + m_u * lt.unsprung_cg_height_m * ay)
        / track;
    let fz0 = NonlinearTyres::static_load_n(p, axle);
    let (fz_out, fz_in) = (fz0 + dfz, fz0 - dfz);
    if fz_in <= 0.0 {
        return Err(Error::WheelLift {
            axle: axle.name(),
            lat_acc_m_per_s2: ay,
            load_n: fz_in,
        });
    }
    let tyre = nt.tyre(axle);
    let eps_phi = ap.kc.roll_steer * phi;
    let gam_phi = ap.kc.roll_camber * phi;
    // Outer = right wheel: toe-in steers it left (+), ISO camber inclines it towards -y.
    let total = |alpha: f64| -> Result<f64, Error> {
        let right = wheel_force(
            tyre,
            TyreSide::Right,
            ap,
            alpha + align.toe_in_rad + eps_phi,
            -align.camber_rad + gam_phi,
            fz_out,
        )?;
        let left = wheel_force(
            tyre,
            TyreSide::Left,
            ap,
            alpha - align.toe_in_rad + eps_phi,
            align.camber_rad + gam_phi,
            fz_in,
        )?;
        Ok(right + left)
    };
    // Bracket the first crossing on a scan of -0.2 ... 0.6 rad in 0.005 rad steps (160),
    // then bisect.
    let mut lo = -0.2;
    if total(lo)? - f_req > 0.0 {
        return Err(Error::BeyondTyreLimit {
            axle: axle.name(),
            lat_acc_m_per_s2: ay,
        });
    }
    let mut hi = f64::NAN;
    let mut a = lo;
    while a < 0.6 {
        let next = a + 0.005;
        if total(next)? - f_req >= 0.0 {
            lo = a;
            hi = next;
            break;
        }
        a = next;
    }
    if hi.is_nan() {
        return Err(Error::BeyondTyreLimit {
            axle: axle.name(),
            lat_acc_m_per_s2: ay,
        });
    }
    for _ in 0..MAX_BISECTIONS {
        let mid = 0.5 * (lo + hi);
        if total(mid)? - f_req >= 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
        if hi - lo < 1e-13 {
            return Ok(0.5 * (lo + hi));
        }
    }
    Err(Error::NoConvergence {
        method: "axle slip angle (bisection)",
        iterations: MAX_BISECTIONS,
        residual: hi - lo,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The example sedan's tyre (its coefficients are the reference vehicle file's).
    fn tyre() -> LateralTyre {
        crate::example::example_sedan_tyres().front
    }

    #[test]
    fn cornering_stiffness_by_hand() {
        // 21.92 * 4850 * sin(2 atan(3770 / (2.0012 * 4850))).
        let t = tyre();
        let by_hand = 21.92 * 4850.0 * (2.0 * (3770.0_f64 / (2.0012 * 4850.0)).atan()).sin();
        assert!((t.cornering_stiffness(3770.0) - by_hand).abs() < 1e-12 * by_hand);
        // About 71.7 kN/rad, the vehicle file's comment.
        assert!((by_hand - 71_700.0).abs() < 300.0);
        assert!((t.camber_stiffness(3770.0) - 3770.0).abs() < 1e-12 * 3770.0);
    }

    /// The Magic Formula written out plainly (Pacejka 2012, eq 4.E19 with zero shifts), in this
    /// model's signs: `D sin(C atan(B a - E (B a - atan(B a))))`, `B = C_alpha / (C D)`.
    fn by_hand(alpha: f64, fz: f64) -> f64 {
        let (c, d, e) = (1.3507, 1.0489 * fz, -1.0);
        let b = 21.92 * 4850.0 * (2.0 * (fz / (2.0012 * 4850.0)).atan()).sin() / (c * d);
        let ba = b * alpha;
        d * (c * (ba - e * (ba - ba.atan())).atan()).sin()
    }

    #[test]
    fn force_is_the_magic_formula_on_both_sides_and_slope_its_derivative() {
        let t = tyre();
        for &a in &[-0.1, 0.0, 0.02, 0.08, 0.2] {
            for side in [TyreSide::Left, TyreSide::Right] {
                let (fy, slope) = t.force_and_slope(side, a, 4000.0);
                let want = by_hand(a, 4000.0);
                assert!(
                    (fy - want).abs() < 1e-9 * want.abs().max(1.0),
                    "{a}: {fy} vs {want}"
                );
                let h = 1e-6;
                let fd = (by_hand(a + h, 4000.0) - by_hand(a - h, 4000.0)) / (2.0 * h);
                assert!(
                    (fd - slope).abs() < 1e-5 * slope.abs().max(1.0),
                    "{a}: {fd} vs {slope}"
                );
            }
        }
        let peak = (0..2000)
            .map(|i| {
                t.force_and_slope(TyreSide::Left, f64::from(i) * 1e-3, 4000.0)
                    .0
            })
            .fold(0.0, f64::max);
        assert!((peak - 1.0489 * 4000.0).abs() < 1e-3 * 4000.0);
    }
}
