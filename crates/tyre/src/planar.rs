//! The combined-slip forces in the road plane and the aligning moment (`Fx`, `Fy`, `Mz`),
//! Pacejka, *Tire and Vehicle Dynamics*, 3rd ed. (2012), §4.3.2, (4.E1)–(4.E67) and
//! (4.E71)–(4.E78), PAC2002 form (the module docs of `steady` list what is not modelled).
//! [`Pac2002::evaluate`] adds `Mx` and `My` to these; [`Pac2002::evaluate_planar`] stops here,
//! for a vehicle model that needs no more.

use std::f64::consts::FRAC_2_PI;

use wide::f64x8;

use crate::error::Error;
use crate::params::Pac2002;
use crate::steady::{Clamped, SlipInput, guard, sgn};
use crate::trig::{atan, atan2_lanes, atan8, exp, sin_cos, sin_cos2, sin_cos8};

/// `cos(arctan x) = 1/√(1 + x²)`, exactly, without the two transcendental calls.
fn cos_atan(x: f64) -> f64 {
    1.0 / (1.0 + x * x).sqrt()
}

/// Combined-slip `Fx`, `Fy`, `Mz` of the ground on the tyre at the contact centre, TYDEX W
/// axes (crate docs, "Axes and signs"), SI: the first three fields of [`crate::Forces`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PlanarForces {
    /// Longitudinal force `Fx` (4.E50), N.
    pub fx_n: f64,
    /// Lateral force `Fy` (4.E58), N.
    pub fy_n: f64,
    /// Self-aligning moment `Mz` (4.E71), N·m.
    pub mz_n_m: f64,
}

/// The planar equations' results, with the intermediate values `Mx`, `My` and
/// [`crate::Evaluation`] also read.
pub(crate) struct Planar {
    pub(crate) forces: PlanarForces,
    /// Pure-slip `Fx0` (4.E9), N.
    pub(crate) fx0: f64,
    /// Pure-slip `Fy0` (4.E19), N.
    pub(crate) fy0: f64,
    /// `γ* = sin γ` (4.E4).
    pub(crate) gamma: f64,
}

impl Pac2002 {
    /// Combined-slip `Fx`, `Fy`, `Mz` as [`Self::evaluate`] gives them (the same equations,
    /// the same clamping into the validity ranges, the same numbers, bit for bit), without the
    /// overturning and rolling resistance moments (4.E69)–(4.E70). Nearly all of the time of
    /// an evaluation is the arctangents, sines and cosines of the eight Magic Formulas of
    /// `Fx`, `Fy`, `Mz`, so this saves only the few per cent that `Mx` and `My` cost.
    /// A load `Fz ≤ 0` gives zero forces. Allocation-free.
    ///
    /// # Errors
    ///
    /// As [`Self::evaluate`]: a non-finite input, or a slip or inclination angle outside
    /// (−π/2, π/2).
    pub fn evaluate_planar(&self, input: &SlipInput) -> Result<(PlanarForces, Clamped), Error> {
        input.check()?;
        if input.fz_n <= 0.0 {
            return Ok((PlanarForces::default(), Clamped::default()));
        }
        let (used, clamped) = self.clamped(input);
        Ok((self.planar(&used).forces, clamped))
    }

    /// The equations at an input already checked and clamped, `Fz > 0`.
    ///
    /// Nearly all of the time is the Magic Formulas' arctangents, sines and cosines, and the
    /// eight Magic Formulas of `Fx`, `Fy`, `Mz` (`Fx0`, `Fy0`, `Gxα` and its `Gxα0`, `Gyκ`
    /// and its `Gyκ0`, the trail, `SVyκ`) are independent of one another. So the equations
    /// are written in stages: every coefficient first, then the inner arctangents of all of
    /// them at once, then the outer arctangents, then the sines and cosines
    /// ([`crate::trig`]), so that the processor overlaps the chains instead of waiting on each.
    // Reason: one equation per line, in the book's order; and its two callers take it whole,
    // so that the clamped input reaches it in registers rather than through memory.
    #[allow(clippy::too_many_lines, clippy::inline_always)]
    #[inline(always)]
    pub(crate) fn planar(&self, i: &SlipInput) -> Planar {
        let p = &self.coefficients;
        let fz = i.fz_n;
        let kappa = i.slip_ratio;
        let r0 = self.unloaded_radius_m;
        let fz0 = self.nominal_load_n;
        // (4.E1) scaled nominal load, (4.E2a) normalised load change.
        let fz0p = p.lfzo * fz0;
        let dfz = (fz - fz0p) / fz0p;
        // (4.E3) α* = tan α (sgn Vcx = +1), (4.E4) γ* = sin γ, (4.E6) cos'α = Vcx/Vc = cos α.
        let ([sin_a, gamma], [cos_a, _]) = sin_cos2([i.slip_angle_rad, i.camber_rad]);
        let alpha = sin_a / cos_a;

        // Longitudinal force, pure slip (4.E9)-(4.E18); PAC2002: γx = γ* λγx in (4.E13).
        let gx = gamma * p.lgax;
        let shx = (p.phx1 + p.phx2 * dfz) * p.lhx; // (4.E17)
        let kx = kappa + shx; // (4.E10)
        let cx = p.pcx1 * p.lcx; // (4.E11)
        let mux = (p.pdx1 + p.pdx2 * dfz) * (1.0 - p.pdx3 * gx * gx) * p.lmux; // (4.E13)
        let dx = mux * fz; // (4.E12)
        let ex = ((p.pex1 + p.pex2 * dfz + p.pex3 * dfz * dfz) * (1.0 - p.pex4 * sgn(kx)) * p.lex)
            .min(1.0); // (4.E14), Ex ≤ 1
        let kxk = fz * (p.pkx1 + p.pkx2 * dfz) * exp(p.pkx3 * dfz) * p.lkx; // (4.E15)
        let bx = kxk / guard(cx * dx); // (4.E16)
        let svx = fz * (p.pvx1 + p.pvx2 * dfz) * p.lvx * p.lmux; // (4.E18)

        // Lateral force, pure slip (4.E19)-(4.E29); PAC2002: γy = γ* λγy.
        let gy = gamma * p.lgay;
        let lat = self.lateral_pure(fz, dfz, alpha, gy);

        // Longitudinal force, combined slip (4.E50)-(4.E57); PAC2002 has no rBx3 in (4.E54).
        let bxa = p.rbx1 * cos_atan(p.rbx2 * kappa) * p.lxal; // (4.E54)
        let cxa = p.rcx1; // (4.E55)
        let exa = (p.rex1 + p.rex2 * dfz).min(1.0); // (4.E56), Exα ≤ 1
        let shxa = p.rhx1; // (4.E57)
        let alpha_s = alpha + shxa; // (4.E53)

        // Lateral force, combined slip (4.E58)-(4.E67); PAC2002 has no rBy4 in (4.E62).
        let byk = p.rby1 * cos_atan(p.rby2 * (alpha - p.rby3)) * p.lyka; // (4.E62)
        let cyk = p.rcy1; // (4.E63)
        let eyk = (p.rey1 + p.rey2 * dfz).min(1.0); // (4.E64), Eyκ ≤ 1
        let shyk = p.rhy1 + p.rhy2 * dfz; // (4.E65)
        let kappa_s = kappa + shyk; // (4.E61)
        let dvyk =
            lat.muy * fz * (p.rvy1 + p.rvy2 * dfz + p.rvy3 * gamma) * cos_atan(p.rvy4 * alpha); // (4.E67)

        // Aligning torque (4.E31)-(4.E47), combined slip (4.E71)-(4.E78); PAC2002: γz = γ* λγz.
        let gz = gamma * p.lgaz;
        let sht = p.qhz1 + p.qhz2 * dfz + (p.qhz3 + p.qhz4 * dfz) * gz; // (4.E35)
        let alpha_t = alpha + sht; // (4.E34)
        let kya_p = guard(lat.kya); // (4.E39)
        let shf = lat.shy + lat.svy / kya_p; // (4.E38)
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
        // (4.E44) before its arctangent: Et = Et0 + Et1 arctan(Bt Ct αt), so that only a
        // multiplication and an addition wait for that arctangent.
        let et0 = p.qez1 + p.qez2 * dfz + p.qez3 * dfz * dfz;
        let et1 = et0 * (p.qez4 + p.qez5 * gz) * FRAC_2_PI;
        let br = p.qbz9 * p.lky / p.lmuy + p.qbz10 * lat.by * lat.cy; // (4.E45)
        let dr =
            fz * r0 * ((p.qdz6 + p.qdz7 * dfz) * p.lres + (p.qdz8 + p.qdz9 * dfz) * gz) * p.lmuy; // (4.E47), PAC2002 form; Cr = 1 (4.E46)
        // (4.E76) as the part the Magic Formulas do not change and the slope in Fy, so that
        // only a multiplication and an addition wait for Fy.
        let s_fixed = r0 * (p.ssz1 + (p.ssz3 + p.ssz4 * dfz) * gamma) * p.ls;
        let s_per_fy = r0 * p.ssz2 / fz0p * p.ls;
        let k_ratio = kxk / kya_p * kappa;
        let alpha_teq = (alpha_t * alpha_t + k_ratio * k_ratio).sqrt() * sgn(alpha_t); // (4.E77)
        let alpha_req = (alpha_r * alpha_r + k_ratio * k_ratio).sqrt() * sgn(alpha_r); // (4.E78)

        // A tyre without combined-slip weights (Bxα = Byκ = 0), κ-induced lateral force
        // (DVyκ = 0) or trail (Dt = 0), as real PAC2002 files often are: only Fx0 and Fy0 need
        // their Magic Formulas, two lanes instead of eight. The weights are then 1 and SVyκ
        // and t are 0 exactly, so both ways give the same numbers bit for bit (the lanes'
        // functions are the same whatever the width).
        let (fx0, fy0, fx, fy_prime, fy, t) =
            if bxa == 0.0 && byk == 0.0 && dvyk == 0.0 && dt == 0.0 {
                let b_x = [bx * kx, lat.by * lat.ay];
                let inner = atan2_lanes(b_x);
                let e = [ex, lat.ey];
                let outer = atan2_lanes([
                    b_x[0] - e[0] * (b_x[0] - inner[0]),
                    b_x[1] - e[1] * (b_x[1] - inner[1]),
                ]);
                let (sin, _) = sin_cos2([cx * outer[0], lat.cy * outer[1]]);
                let fx0 = dx * sin[0] + svx; // (4.E9)
                let fy0 = lat.dy * sin[1] + lat.svy; // (4.E19)
                // Fy = Fy' + SVyκ with SVyκ = 0, as the eight lanes form it (the same signed zero).
                (fx0, fy0, fx0, fy0, fy0 + 0.0, 0.0)
            } else {
                // The Magic Formulas `D sin|cos[C arctan{B x − E (B x − arctan B x)}]` of
                // Fx0 (4.E9), Fy0 (4.E19), Gxα (4.E51) and Gxα0 (4.E52), Gyκ (4.E59) and
                // Gyκ0 (4.E60), the trail (4.E73), with the arctangents of Et (4.E44) and
                // SVyκ (4.E66), eight at a time.
                let args = [
                    bx * kx,
                    lat.by * lat.ay,
                    bxa * alpha_s,
                    bxa * shxa,
                    byk * kappa_s,
                    byk * shyk,
                    bt * alpha_teq,
                    bt * ct * alpha_t,
                ];
                let b_x = f64x8::new(args);
                let inner = atan8(b_x);
                let et = (et0 + et1 * inner.to_array()[7]).min(1.0); // (4.E44), Et ≤ 1
                // The outer arctangents' arguments `B x − E (B x − arctan B x)`, computed in the
                // vector registers; the eighth lane is the arctangent inside SVyκ, of rVy6 κ:
                // its `B x − arctan B x` is masked to zero, so that it is rVy6 κ exactly.
                let e = f64x8::new([ex, lat.ey, exa, exa, eyk, eyk, et, 0.0]);
                let mut outer_args = args;
                outer_args[7] = p.rvy6 * kappa;
                let keep = f64::from_bits(u64::MAX);
                let first_seven = f64x8::new([keep, keep, keep, keep, keep, keep, keep, 0.0]);
                let outer = atan8(f64x8::new(outer_args) - e * ((b_x - inner) & first_seven));
                let c = f64x8::new([cx, lat.cy, cxa, cxa, cyk, cyk, ct, p.rvy5]);
                let (sin, cos) = sin_cos8(c * outer);

                let fx0 = dx * sin[0] + svx; // (4.E9)
                let fy0 = lat.dy * sin[1] + lat.svy; // (4.E19)
                // (4.E51)-(4.E52) with Bxα = 0 are cos 0 / cos 0 = 1 exactly, likewise (4.E59)-(4.E60).
                let gxa = cos[2] / cos[3]; // (4.E51)
                let fx = gxa * fx0; // (4.E50)
                let gyk = cos[4] / cos[5]; // (4.E59)
                let svyk = if dvyk == 0.0 {
                    0.0
                } else {
                    dvyk * sin[7] * p.lvyka // (4.E66)
                };
                let fy_prime = gyk * fy0; // (4.E74)
                let fy = fy_prime + svyk; // (4.E58)
                let t = if dt == 0.0 {
                    0.0 // (4.E73) with Dt = 0 (no trail coefficients): 0 whatever the cosine
                } else {
                    dt * cos_a * cos[6] // (4.E73)
                };
                (fx0, fy0, fx, fy_prime, fy, t)
            };
        let mzr = dr * cos_atan(br * alpha_req) * cos_a; // (4.E75), Cr = 1
        let s = s_fixed + s_per_fy * fy; // (4.E76)
        let mz = -t * fy_prime + mzr + s * fx; // (4.E71)-(4.E72)

        Planar {
            forces: PlanarForces {
                fx_n: fx,
                fy_n: fy,
                mz_n_m: mz,
            },
            fx0,
            fy0,
            gamma,
        }
    }
}

/// The coefficients of the pure-slip lateral force (4.E19), which later equations reuse.
pub(crate) struct LateralPure {
    /// `Kyα` (4.E25), N/rad.
    pub(crate) kya: f64,
    /// `SHy` (4.E27), rad.
    pub(crate) shy: f64,
    /// `SVy` (4.E28), N.
    pub(crate) svy: f64,
    /// `Cy` (4.E21).
    pub(crate) cy: f64,
    /// `μy` (4.E23).
    pub(crate) muy: f64,
    /// `By` (4.E26), 1/rad.
    pub(crate) by: f64,
    /// `Ey` (4.E24).
    pub(crate) ey: f64,
    /// `Dy` (4.E22), N.
    pub(crate) dy: f64,
    /// `αy` (4.E20), rad.
    pub(crate) ay: f64,
}

impl Pac2002 {
    /// (4.E20)-(4.E29) at load `fz` (> 0), `dfz` (4.E2a), `α*` (4.E3) and `γy = γ* λγy`: the
    /// coefficients of `Fy0` (4.E19), whose Magic Formula the caller evaluates.
    pub(crate) fn lateral_pure(&self, fz: f64, dfz: f64, alpha: f64, gy: f64) -> LateralPure {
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
        let gy = sin_cos(camber_rad).0 * self.coefficients.lgay;
        let l = self.lateral_pure(fz_n, dfz, slip_tan, gy);
        let bx = l.by * l.ay;
        let psi = bx - l.ey * (bx - atan(bx));
        let (sin, cos) = sin_cos(l.cy * atan(psi));
        let fy0 = l.dy * sin + l.svy; // (4.E19)
        let dpsi = l.by - l.ey * (l.by - l.by / (1.0 + bx * bx));
        let slope = l.dy * cos * l.cy * dpsi / (1.0 + psi * psi);
        (fy0, slope)
    }
}

#[cfg(test)]
mod tests {
    use crate::{SlipInput, parse_tir};

    /// A tyre with only the coefficients the curves need: no shifts, no curvature, no
    /// combined-slip weights, no trail or residual torque.
    const BARE: &str = "[MODEL]\nPROPERTY_FILE_FORMAT = 'PAC2002'\nLONGVL = 16.7\n\
        [DIMENSION]\nUNLOADED_RADIUS = 0.3\n[VERTICAL]\nFNOMIN = 4000\n\
        [LONGITUDINAL_COEFFICIENTS]\nPCX1 = 1.6\nPDX1 = 1.1\nPKX1 = 20\n\
        [LATERAL_COEFFICIENTS]\nPCY1 = 1.3\nPDY1 = 0.9\nPKY1 = -15\nPKY2 = 2\n";

    #[test]
    fn bare_tyre_is_the_plain_magic_formula_and_matches_evaluate() {
        let tyre = parse_tir(BARE).unwrap().tyre;
        let (fz, kappa, alpha) = (4000.0_f64, 0.05_f64, 0.03_f64);
        // At Fz = Fz0 (dfz = 0), E = 0, no shifts: F = D sin(C arctan(B x)), B = K/(C D),
        // Gxα = Gyκ = 1 (4.E51, 4.E59 with rBx1 = rBy1 = 0); Mz = 0 (no trail, no residual
        // torque, no Fx arm).
        let (dx, kx) = (1.1 * fz, 20.0 * fz);
        let fx = dx * (1.6 * (kx / (1.6 * dx) * kappa).atan()).sin();
        let (dy, ky) = (0.9 * fz, -15.0 * 4000.0 * (2.0 * 0.5_f64.atan()).sin());
        let fy = dy * (1.3 * (ky / (1.3 * dy) * alpha.tan()).atan()).sin();
        let input = SlipInput {
            fz_n: fz,
            slip_ratio: kappa,
            slip_angle_rad: alpha,
            camber_rad: 0.0,
            speed_m_per_s: 16.7,
        };
        let (p, clamped) = tyre.evaluate_planar(&input).unwrap();
        assert!(!clamped.any());
        assert!((p.fx_n - fx).abs() < 1e-9 * fx.abs(), "{} {fx}", p.fx_n);
        assert!((p.fy_n - fy).abs() < 1e-9 * fy.abs(), "{} {fy}", p.fy_n);
        assert!(p.mz_n_m.abs() < 1e-9, "{}", p.mz_n_m);
        let full = tyre.evaluate(&input).unwrap().forces;
        assert_eq!(
            (p.fx_n, p.fy_n, p.mz_n_m),
            (full.fx_n, full.fy_n, full.mz_n_m)
        );
        let (off, _) = tyre
            .evaluate_planar(&SlipInput {
                fz_n: -1.0,
                ..input
            })
            .unwrap();
        assert_eq!(off, super::PlanarForces::default());
    }
}
