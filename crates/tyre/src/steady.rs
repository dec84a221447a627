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

/// `cos(arctan x) = 1/√(1 + x²)`, exactly, without the two transcendental calls.
fn cos_atan(x: f64) -> f64 {
    1.0 / (1.0 + x * x).sqrt()
}

/// The Magic Formula's inner argument `C arctan{B x − E (B x − arctan B x)}`.
fn mf_arg(b: f64, c: f64, e: f64, x: f64) -> f64 {
    let bx = b * x;
    c * (bx - e * (bx - bx.atan())).atan()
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

/// The pure-slip lateral force (4.E19) and the terms of it that later equations reuse.
struct LateralPure {
    /// `Kyα` (4.E25), N/rad.
    kya: f64,
    /// `SHy` (4.E27), rad.
    shy: f64,
    /// `SVy` (4.E28), N.
    svy: f64,
    /// `Cy` (4.E21).
    cy: f64,
    /// `μy` (4.E23).
    muy: f64,
    /// `By` (4.E26), 1/rad.
    by: f64,
    /// `Ey` (4.E24).
    ey: f64,
    /// `Dy` (4.E22), N.
    dy: f64,
    /// `αy` (4.E20), rad.
    ay: f64,
    /// `Fy0` (4.E19), N.
    fy0: f64,
}

impl Pac2002 {
    /// (4.E19)-(4.E29) at load `fz` (> 0), `dfz` (4.E2a), `α*` (4.E3) and `γy = γ* λγy`.
    fn lateral_pure(&self, fz: f64, dfz: f64, alpha: f64, gy: f64) -> LateralPure {
        let p = &self.coefficients;
        let kya = self.cornering_stiffness_at(fz, gy); // (4.E25), PAC2002 form
        let shy = (p.phy1 + p.phy2 * dfz) * p.lhy + p.phy3 * gy; // (4.E27), PAC2002 form
        let svy = fz * ((p.pvy1 + p.pvy2 * dfz) * p.lvy + (p.pvy3 + p.pvy4 * dfz) * gy) * p.lmuy; // (4.E28)-(4.E29), PAC2002 form
        let ay = alpha + shy; // (4.E20)
        let cy = p.pcy1 * p.lcy; // (4.E21)
        let muy = (p.pdy1 + p.pdy2 * dfz) * (1.0 - p.pdy3 * gy * gy) * p.lmuy; // (4.E23)
        let dy = muy * fz; // (4.E22)
        let ey =
            ((p.pey1 + p.pey2 * dfz) * (1.0 - (p.pey3 + p.pey4 * gy) * sgn(ay)) * p.ley).min(1.0); // (4.E24), PAC2002 form, Ey ≤ 1
        let by = kya / guard(cy * dy); // (4.E26)
        let fy0 = dy * mf_arg(by, cy, ey, ay).sin() + svy; // (4.E19)
        LateralPure {
            kya,
            shy,
            svy,
            cy,
            muy,
            by,
            ey,
            dy,
            ay,
            fy0,
        }
    }

    /// Pure-slip lateral force `Fy0` (4.E19) and its slope `∂Fy0/∂α*`, (N, N/rad), at load
    /// `fz_n` (N), lateral slip `α* = tan α` (4.E3; `slip_tan`, 1) and inclination
    /// `camber_rad`, in the tyre's TYDEX W axes as the file describes it. The slope is the
    /// derivative of (4.E19) written out: with `x = αy`, `ψ = By x − Ey (By x − arctan By x)`,
    /// `∂Fy0/∂α* = Dy Cy cos(Cy arctan ψ) ψ'/(1 + ψ²)`, `ψ' = By − Ey (By − By/(1 + (By x)²))`
    /// (`Ey` is constant on each side of `αy = 0`).
    ///
    /// For a vehicle model that works with the lateral slip `α*` itself (a linearised slip
    /// angle) and needs the slope for a Newton solve. Unlike [`Self::evaluate`] it neither
    /// clamps into the validity ranges nor checks its inputs: the caller chooses them. A load
    /// `Fz ≤ 0` gives `(0, 0)`.
    #[must_use]
    pub fn pure_lateral_force(&self, fz_n: f64, slip_tan: f64, camber_rad: f64) -> (f64, f64) {
        if fz_n <= 0.0 {
            return (0.0, 0.0);
        }
        let fz0p = self.coefficients.lfzo * self.nominal_load_n;
        let dfz = (fz_n - fz0p) / fz0p;
        let gy = camber_rad.sin() * self.coefficients.lgay;
        let l = self.lateral_pure(fz_n, dfz, slip_tan, gy);
        let bx = l.by * l.ay;
        let psi = bx - l.ey * (bx - bx.atan());
        let dpsi = l.by - l.ey * (l.by - l.by / (1.0 + bx * bx));
        let slope = l.dy * (l.cy * psi.atan()).cos() * l.cy * dpsi / (1.0 + psi * psi);
        (l.fy0, slope)
    }
}

fn clamp(x: f64, lo: f64, hi: f64, flag: &mut bool) -> f64 {
    if x < lo {
        *flag = true;
        lo
    } else if x > hi {
        *flag = true;
        hi
    } else {
        x
    }
}

impl SlipInput {
    fn check(&self) -> Result<(), Error> {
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
    fn clamped(&self, i: &SlipInput) -> (SlipInput, Clamped) {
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
    #[allow(clippy::too_many_lines)] // Reason: one equation per line, in the book's order.
    fn forces(&self, i: &SlipInput) -> (Forces, f64, f64) {
        let p = &self.coefficients;
        let fz = i.fz_n;
        let kappa = i.slip_ratio;
        let r0 = self.unloaded_radius_m;
        let fz0 = self.nominal_load_n;
        // (4.E1) scaled nominal load, (4.E2a) normalised load change.
        let fz0p = p.lfzo * fz0;
        let dfz = (fz - fz0p) / fz0p;
        // (4.E3) α* = tan α (sgn Vcx = +1), (4.E4) γ* = sin γ, (4.E6) cos'α = Vcx/Vc = cos α.
        let (sin_a, cos_a) = i.slip_angle_rad.sin_cos();
        let alpha = sin_a / cos_a;
        let gamma = i.camber_rad.sin();

        // Longitudinal force, pure slip (4.E9)-(4.E18); PAC2002: γx = γ* λγx in (4.E13).
        let gx = gamma * p.lgax;
        let shx = (p.phx1 + p.phx2 * dfz) * p.lhx; // (4.E17)
        let kx = kappa + shx; // (4.E10)
        let cx = p.pcx1 * p.lcx; // (4.E11)
        let mux = (p.pdx1 + p.pdx2 * dfz) * (1.0 - p.pdx3 * gx * gx) * p.lmux; // (4.E13)
        let dx = mux * fz; // (4.E12)
        let ex = ((p.pex1 + p.pex2 * dfz + p.pex3 * dfz * dfz) * (1.0 - p.pex4 * sgn(kx)) * p.lex)
            .min(1.0); // (4.E14), Ex ≤ 1
        let kxk = fz * (p.pkx1 + p.pkx2 * dfz) * (p.pkx3 * dfz).exp() * p.lkx; // (4.E15)
        let bx = kxk / guard(cx * dx); // (4.E16)
        let svx = fz * (p.pvx1 + p.pvx2 * dfz) * p.lvx * p.lmux; // (4.E18)
        let fx0 = dx * mf_arg(bx, cx, ex, kx).sin() + svx; // (4.E9)

        // Lateral force, pure slip (4.E19)-(4.E29); PAC2002: γy = γ* λγy.
        let gy = gamma * p.lgay;
        let lat = self.lateral_pure(fz, dfz, alpha, gy);
        let (kya, shy, svy, cy, muy, by, fy0) =
            (lat.kya, lat.shy, lat.svy, lat.cy, lat.muy, lat.by, lat.fy0);

        // Longitudinal force, combined slip (4.E50)-(4.E57); PAC2002 has no rBx3 in (4.E54).
        let bxa = p.rbx1 * cos_atan(p.rbx2 * kappa) * p.lxal; // (4.E54)
        let cxa = p.rcx1; // (4.E55)
        let exa = (p.rex1 + p.rex2 * dfz).min(1.0); // (4.E56), Exα ≤ 1
        let shxa = p.rhx1; // (4.E57)
        let alpha_s = alpha + shxa; // (4.E53)
        let gxa = if bxa == 0.0 {
            1.0 // (4.E51)-(4.E52) with Bxα = 0: cos 0 / cos 0
        } else {
            let gxa0 = mf_arg(bxa, cxa, exa, shxa).cos(); // (4.E52)
            mf_arg(bxa, cxa, exa, alpha_s).cos() / gxa0 // (4.E51)
        };
        let fx = gxa * fx0; // (4.E50)

        // Lateral force, combined slip (4.E58)-(4.E67); PAC2002 has no rBy4 in (4.E62).
        let byk = p.rby1 * cos_atan(p.rby2 * (alpha - p.rby3)) * p.lyka; // (4.E62)
        let cyk = p.rcy1; // (4.E63)
        let eyk = (p.rey1 + p.rey2 * dfz).min(1.0); // (4.E64), Eyκ ≤ 1
        let shyk = p.rhy1 + p.rhy2 * dfz; // (4.E65)
        let kappa_s = kappa + shyk; // (4.E61)
        let gyk = if byk == 0.0 {
            1.0 // (4.E59)-(4.E60) with Byκ = 0: cos 0 / cos 0
        } else {
            let gyk0 = mf_arg(byk, cyk, eyk, shyk).cos(); // (4.E60)
            mf_arg(byk, cyk, eyk, kappa_s).cos() / gyk0 // (4.E59)
        };
        let dvyk = muy * fz * (p.rvy1 + p.rvy2 * dfz + p.rvy3 * gamma) * cos_atan(p.rvy4 * alpha); // (4.E67)
        let svyk = if dvyk == 0.0 {
            0.0
        } else {
            dvyk * (p.rvy5 * (p.rvy6 * kappa).atan()).sin() * p.lvyka // (4.E66)
        };
        let fy_prime = gyk * fy0; // (4.E74)
        let fy = fy_prime + svyk; // (4.E58)

        // Aligning torque (4.E31)-(4.E47), combined slip (4.E71)-(4.E78); PAC2002: γz = γ* λγz.
        let gz = gamma * p.lgaz;
        let sht = p.qhz1 + p.qhz2 * dfz + (p.qhz3 + p.qhz4 * dfz) * gz; // (4.E35)
        let alpha_t = alpha + sht; // (4.E34)
        let kya_p = guard(kya); // (4.E39)
        let shf = shy + svy / kya_p; // (4.E38)
        let alpha_r = alpha + shf; // (4.E37)
        let bt = (p.qbz1 + p.qbz2 * dfz + p.qbz3 * dfz * dfz)
            * (1.0 + p.qbz4 * gz + p.qbz5 * gz.abs())
            * p.lky
            / p.lmuy; // (4.E40), PAC2002 form
        let ct = p.qcz1; // (4.E41)
        let dt = fz
            * (r0 / fz0p)
            * (p.qdz1 + p.qdz2 * dfz)
            * (1.0 + p.qdz3 * gz + p.qdz4 * gz * gz)
            * p.ltr; // (4.E42)-(4.E43), PAC2002 form
        let qez45 = p.qez4 + p.qez5 * gz;
        let et_sign = if qez45 == 0.0 {
            1.0
        } else {
            1.0 + qez45 * (bt * ct * alpha_t).atan() / FRAC_PI_2
        };
        let et = ((p.qez1 + p.qez2 * dfz + p.qez3 * dfz * dfz) * et_sign).min(1.0); // (4.E44), Et ≤ 1
        let br = p.qbz9 * p.lky / p.lmuy + p.qbz10 * by * cy; // (4.E45)
        let dr =
            fz * r0 * ((p.qdz6 + p.qdz7 * dfz) * p.lres + (p.qdz8 + p.qdz9 * dfz) * gz) * p.lmuy; // (4.E47), PAC2002 form; Cr = 1 (4.E46)
        let k_ratio = kxk / kya_p * kappa;
        let alpha_teq = (alpha_t * alpha_t + k_ratio * k_ratio).sqrt() * sgn(alpha_t); // (4.E77)
        let alpha_req = (alpha_r * alpha_r + k_ratio * k_ratio).sqrt() * sgn(alpha_r); // (4.E78)
        let t = dt * mf_arg(bt, ct, et, alpha_teq).cos() * cos_a; // (4.E73)
        let mzr = dr * cos_atan(br * alpha_req) * cos_a; // (4.E75), Cr = 1
        let s = r0 * (p.ssz1 + p.ssz2 * fy / fz0p + (p.ssz3 + p.ssz4 * dfz) * gamma) * p.ls; // (4.E76)
        let mz = -t * fy_prime + mzr + s * fx; // (4.E71)-(4.E72)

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
