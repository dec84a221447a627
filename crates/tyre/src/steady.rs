//! Steady-state PAC2002: pure and combined slip forces and moments, Pacejka, *Tire and
//! Vehicle Dynamics*, 3rd ed. (2012), §4.3.2, equations (4.E1)–(4.E78), in the PAC2002
//! (MF-Tyre 5.2) coefficient set. Where the book's printed form (MF-Tyre 6.1) carries terms
//! PAC2002 has no coefficients for, those terms are absent here, and the PAC2002 camber terms
//! (with the scaling factors `λγx`, `λγy`, `λγz`) stand in their place; each such equation
//! says so. Inflation-pressure terms are absent (PAC2002 has none), turn slip is zero (every
//! `ζ` = 1), the friction scaling factors are not speed-dependent (`λμ* = λμ' = λμ`), and the
//! wheel rolls forwards (`sgn Vcx = +1`).

use std::f64::consts::FRAC_PI_2;

use crate::error::Error;
use crate::params::{Pac2002, TyreSide};
use crate::planar::{Planar, PlanarForces};

/// The `ε` of (4.E16), (4.E26) and (4.E39) that keeps a divisor away from zero, in N or
/// N/rad: far below any real `Cx Dx`, `Cy Dy` or `Kyα`, so it changes no result at a load a
/// tyre carries, yet keeps zero load or a zeroed coefficient from dividing by zero.
pub(crate) const EPSILON: f64 = 1e-12;

/// `sgn x`: +1, −1, or 0 at 0 (as the book's `sgn`; Rust's `signum` gives +1 at +0).
pub(crate) fn sgn(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// `x + ε sgn x` with `sgn 0 = +1`: a divisor kept away from zero on its own side.
pub(crate) fn guard(x: f64) -> f64 {
    x + EPSILON.copysign(x)
}

/// One wheel's operating point, SI, in the tyre's TYDEX W axes (crate docs, "Axes and signs").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlipInput {
    /// Vertical load `Fz`, N (> 0 in contact; ≤ 0 means the tyre is off the ground).
    pub fz_n: f64,
    /// Longitudinal slip ratio `κ`, 1 (> 0 driving).
    pub slip_ratio: f64,
    /// Slip angle `α`, rad, in (−π/2, π/2) (> 0 when the contact centre moves towards `+y_W`).
    pub slip_angle_rad: f64,
    /// Inclination (camber) angle `γ`, rad (> 0 top of the wheel towards `−y_W`).
    pub camber_rad: f64,
    /// Forward speed of the wheel centre `Vx`, m/s (only the rolling resistance moment uses
    /// it).
    pub speed_m_per_s: f64,
}

/// Forces and moments of the ground on the tyre at the contact centre, TYDEX W axes, SI.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Forces {
    /// Longitudinal force `Fx`, N.
    pub fx_n: f64,
    /// Lateral force `Fy`, N.
    pub fy_n: f64,
    /// Self-aligning moment `Mz`, N·m.
    pub mz_n_m: f64,
    /// Overturning moment `Mx`, N·m.
    pub mx_n_m: f64,
    /// Rolling resistance moment `My`, N·m.
    pub my_n_m: f64,
}

/// Which inputs were outside the file's validity ranges and clamped into them.
#[allow(clippy::struct_excessive_bools)] // Reason: one flag per range, read by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Clamped {
    /// `Fz` outside `[FZMIN, FZMAX]`.
    pub fz: bool,
    /// `κ` outside `[KPUMIN, KPUMAX]`.
    pub slip_ratio: bool,
    /// `α` outside `[ALPMIN, ALPMAX]`.
    pub slip_angle: bool,
    /// `γ` outside `[CAMMIN, CAMMAX]`.
    pub camber: bool,
}

impl Clamped {
    /// Whether any input was clamped.
    #[must_use]
    pub fn any(&self) -> bool {
        self.fz || self.slip_ratio || self.slip_angle || self.camber
    }

    /// The union of two sets of flags (to report a sweep once).
    #[must_use]
    pub fn union(self, other: Self) -> Self {
        Self {
            fz: self.fz || other.fz,
            slip_ratio: self.slip_ratio || other.slip_ratio,
            slip_angle: self.slip_angle || other.slip_angle,
            camber: self.camber || other.camber,
        }
    }
}

/// The result of [`Pac2002::evaluate`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Evaluation {
    /// Combined-slip forces and moments.
    pub forces: Forces,
    /// Pure-slip longitudinal force `Fx0(κ)` (4.E9), N.
    pub pure_fx_n: f64,
    /// Pure-slip lateral force `Fy0(α)` (4.E19), N.
    pub pure_fy_n: f64,
    /// The inputs the equations used (after clamping).
    pub used: SlipInput,
    /// Which inputs were clamped.
    pub clamped: Clamped,
}

/// `x` clamped into `[lo, hi]`, and whether it was: `x` is finite ([`SlipInput::check`]) and
/// the parser rejects `lo > hi` (for such a range this gives `lo`). Written as a minimum and a
/// maximum, with the flag from the result: the form with comparisons and a branch
/// (`x < lo || x > hi`) made the whole combined-slip evaluation 15 % slower.
#[allow(clippy::float_cmp)] // Reason: exactly whether the clamping changed the value.
fn clamp(x: f64, lo: f64, hi: f64, flag: &mut bool) -> f64 {
    let y = x.min(hi).max(lo);
    *flag = y != x;
    y
}

impl SlipInput {
    /// The inputs are finite and the angles in (−π/2, π/2); else the error naming the first
    /// that is not.
    #[inline]
    pub(crate) fn check(&self) -> Result<(), Error> {
        let finite =
            self.fz_n.is_finite() & self.slip_ratio.is_finite() & self.speed_m_per_s.is_finite();
        if finite & (self.slip_angle_rad.abs() < FRAC_PI_2) & (self.camber_rad.abs() < FRAC_PI_2) {
            Ok(())
        } else {
            self.error()
        }
    }

    /// The error [`Self::check`] reports (the finiteness of every input first, in field order,
    /// then the angles' range).
    #[cold]
    fn error(&self) -> Result<(), Error> {
        for (name, v) in [
            ("fz_n", self.fz_n),
            ("slip_ratio", self.slip_ratio),
            ("slip_angle_rad", self.slip_angle_rad),
            ("camber_rad", self.camber_rad),
            ("speed_m_per_s", self.speed_m_per_s),
        ] {
            if !v.is_finite() {
                return Err(Error::NonFiniteInput { name });
            }
        }
        if self.slip_angle_rad.abs() >= FRAC_PI_2 {
            return Err(Error::InvalidInput {
                name: "slip_angle_rad",
                value: self.slip_angle_rad,
                reason: "a slip angle lies in (-pi/2, pi/2)",
            });
        }
        if self.camber_rad.abs() >= FRAC_PI_2 {
            return Err(Error::InvalidInput {
                name: "camber_rad",
                value: self.camber_rad,
                reason: "an inclination angle lies in (-pi/2, pi/2)",
            });
        }
        Ok(())
    }
}

impl Pac2002 {
    /// Clamp the input into the validity ranges ([`crate::Limits`]), as MF-Tyre does.
    pub(crate) fn clamped(&self, i: &SlipInput) -> (SlipInput, Clamped) {
        let l = &self.limits;
        let mut c = Clamped::default();
        let used = SlipInput {
            fz_n: clamp(i.fz_n, l.fz_min_n, l.fz_max_n, &mut c.fz),
            slip_ratio: clamp(
                i.slip_ratio,
                l.slip_ratio_min,
                l.slip_ratio_max,
                &mut c.slip_ratio,
            ),
            slip_angle_rad: clamp(
                i.slip_angle_rad,
                l.slip_angle_min_rad,
                l.slip_angle_max_rad,
                &mut c.slip_angle,
            ),
            camber_rad: clamp(
                i.camber_rad,
                l.camber_min_rad,
                l.camber_max_rad,
                &mut c.camber,
            ),
            speed_m_per_s: i.speed_m_per_s,
        };
        (used, c)
    }

    /// Combined-slip forces and moments (MF-Tyre's use mode 4) of the tyre as the file
    /// describes it (its own TYDEX W axes and `TYRESIDE`). A load `Fz ≤ 0` gives zero forces
    /// (the tyre is off the ground); otherwise every input is first clamped into the validity
    /// ranges. Allocation-free.
    pub fn evaluate(&self, input: &SlipInput) -> Result<Evaluation, Error> {
        input.check()?;
        if input.fz_n <= 0.0 {
            return Ok(Evaluation {
                forces: Forces::default(),
                pure_fx_n: 0.0,
                pure_fy_n: 0.0,
                used: *input,
                clamped: Clamped::default(),
            });
        }
        let (used, clamped) = self.clamped(input);
        let (forces, pure_fx_n, pure_fy_n) = self.forces(&used);
        Ok(Evaluation {
            forces,
            pure_fx_n,
            pure_fy_n,
            used,
            clamped,
        })
    }

    /// [`Self::evaluate`] for the tyre mounted on `side`: the file's tyre when `side` is its
    /// `TYRESIDE`, else its mirror image in the wheel's x–z plane, i.e. `α` and `γ` enter
    /// negated and `Fy`, `Mz`, `Mx` come out negated (`Fx`, `My` unchanged). `used` reports
    /// the inputs as given on `side` (clamped).
    pub fn evaluate_mounted(&self, side: TyreSide, input: &SlipInput) -> Result<Evaluation, Error> {
        if side == self.tyre_side {
            return self.evaluate(input);
        }
        let mirrored = SlipInput {
            slip_angle_rad: -input.slip_angle_rad,
            camber_rad: -input.camber_rad,
            ..*input
        };
        let mut e = self.evaluate(&mirrored)?;
        e.forces.fy_n = -e.forces.fy_n;
        e.forces.mz_n_m = -e.forces.mz_n_m;
        e.forces.mx_n_m = -e.forces.mx_n_m;
        e.pure_fy_n = -e.pure_fy_n;
        e.used.slip_angle_rad = -e.used.slip_angle_rad;
        e.used.camber_rad = -e.used.camber_rad;
        Ok(e)
    }

    /// The equations at an input already checked and clamped, `Fz > 0`.
    /// Returns (combined forces, pure `Fx0`, pure `Fy0`).
    fn forces(&self, i: &SlipInput) -> (Forces, f64, f64) {
        let p = &self.coefficients;
        let Planar {
            forces:
                PlanarForces {
                    fx_n: fx,
                    fy_n: fy,
                    mz_n_m: mz,
                },
            fx0,
            fy0,
            gamma,
        } = self.planar(i);
        let fz = i.fz_n;
        let r0 = self.unloaded_radius_m;
        let fz0 = self.nominal_load_n;

        // Overturning couple (4.E69), no pressure term.
        let fz_n = fz / fz0;
        let fy_n = fy / fz0;
        // The trigonometric terms are skipped when their coefficient is zero (they are then 0).
        let lateral_deflection = if p.qsx4 == 0.0 {
            0.0
        } else {
            p.qsx4
                * (p.qsx5 * (p.qsx6 * fz_n).powi(2).atan()).cos()
                * (p.qsx7 * gamma + p.qsx8 * (p.qsx9 * fy_n).atan()).sin()
        };
        let camber_load = if p.qsx10 == 0.0 {
            0.0
        } else {
            p.qsx10 * (p.qsx11 * fz_n).atan() * gamma
        };
        let mx = r0
            * fz
            * p.lmx
            * (p.qsx1 * p.lvmx - p.qsx2 * gamma + p.qsx3 * fy_n + lateral_deflection + camber_load);

        // Rolling resistance moment (4.E70), no pressure term; it resists forward rolling.
        let v = i.speed_m_per_s / self.measurement_speed_m_per_s;
        let load_power = if p.qsy7 == 0.0 {
            1.0
        } else {
            fz_n.powf(p.qsy7)
        };
        let my = -sgn(i.speed_m_per_s)
            * r0
            * fz
            * p.lmy
            * (p.qsy1
                + p.qsy2 * fx / fz0
                + p.qsy3 * v.abs()
                + p.qsy4 * v.powi(4)
                + (p.qsy5 + p.qsy6 * fz_n) * gamma * gamma)
            * load_power;

        (
            Forces {
                fx_n: fx,
                fy_n: fy,
                mz_n_m: mz,
                mx_n_m: mx,
                my_n_m: my,
            },
            fx0,
            fy0,
        )
    }
}
