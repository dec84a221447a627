//! A second implementation of the PAC2002 steady-state equations, written out plainly from
//! Pacejka (2012) §4.3.2 in the PAC2002 coefficient set with the standard library's `tan`,
//! `sin`, `cos`, `atan` and `exp`, reading the coefficients with its own few-line key reader
//! (every file here is in SI units), compared with the crate on a coarse grid reaching the
//! far ends of the slips and on a dense grid of the working range, for every shipped `.tir`
//! and the reference vehicle's inline tyre.

use std::collections::HashMap;
use std::f64::consts::PI;

use crate::{GENERIC, SEDAN, fixtures, input, parse};

/// The copy of the Sedan file beside the Chrono vehicle files.
const CHRONO_SEDAN: &str = include_str!("../../../../fixtures/chrono/Sedan_Pac02Tire.tir");

/// The reference vehicle's inline tyre as a property file: the lateral coefficients of the
/// `[tyres]` table of `fixtures/vehicles/sedan.toml` (`FNOMIN`, `PKY1`, `PKY2`, `PCY1`,
/// `PDY1`, `PEY1`, `UNLOADED_RADIUS`) and the longitudinal curve the vehicle crate completes
/// it with (`PCX1` … `PKX3` of the Sedan file); no shifts, no camber, no combined-slip or
/// aligning-torque terms, no validity ranges. `LONGVL` plays no part (no `QSY*`).
const INLINE_SEDAN: &str = "[MODEL]\nPROPERTY_FILE_FORMAT = 'PAC2002'\nLONGVL = 1\n\
    [DIMENSION]\nUNLOADED_RADIUS = 0.344\n[VERTICAL]\nFNOMIN = 4850\n\
    [LONGITUDINAL_COEFFICIENTS]\nPCX1 = 1.6411\nPDX1 = 1.1739\nPDX2 = -0.16395\n\
    PEX1 = 0.46403\nPEX2 = 0.25022\nPEX3 = 0.067842\nPKX1 = 22.303\nPKX2 = 0.48896\n\
    PKX3 = 0.21253\n[LATERAL_COEFFICIENTS]\nPCY1 = 1.3507\nPDY1 = 1.0489\nPEY1 = -1.0\n\
    PKY1 = -21.92\nPKY2 = 2.0012\n";

/// `KEY = number` lines of a `.tir` file (comments after `$` or `!`), upper-case keys.
fn keys(text: &str) -> HashMap<String, f64> {
    let mut m = HashMap::new();
    for line in text.lines() {
        let code = line.split(['$', '!']).next().unwrap_or("");
        if let Some((k, v)) = code.split_once('=')
            && let Ok(v) = v.trim().parse::<f64>()
        {
            m.insert(k.trim().to_ascii_uppercase(), v);
        }
    }
    m
}

fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// `(Fx, Fy, Mz, Mx, My)` at load `fz`, slip ratio `k`, slip angle `a`, camber `g` (rad) and
/// speed `vx`, from the file's keys `m`; absent coefficients 0, absent scaling factors 1.
#[allow(clippy::too_many_lines)] // Reason: the equations in one piece, as in the book.
fn pac2002(m: &HashMap<String, f64>, fz: f64, k: f64, a: f64, g: f64, vx: f64) -> [f64; 5] {
    let p = |key: &str| m.get(key).copied().unwrap_or(0.0);
    let l = |key: &str| m.get(key).copied().unwrap_or(1.0);
    let r0 = p("UNLOADED_RADIUS");
    let fz0 = p("FNOMIN");
    let fz0p = l("LFZO") * fz0;
    let dfz = (fz - fz0p) / fz0p;
    let alpha = a.tan();
    let gamma = g.sin();
    let cos_a = a.cos();

    // Pure longitudinal slip (4.E9)-(4.E18); (4.E1)-(4.E4) above.
    let gx = gamma * l("LGAX");
    let shx = (p("PHX1") + p("PHX2") * dfz) * l("LHX");
    let kx = k + shx;
    let cx = p("PCX1") * l("LCX");
    let mux = (p("PDX1") + p("PDX2") * dfz) * (1.0 - p("PDX3") * gx.powi(2)) * l("LMUX");
    let dx = mux * fz;
    let ex = ((p("PEX1") + p("PEX2") * dfz + p("PEX3") * dfz.powi(2))
        * (1.0 - p("PEX4") * sign(kx))
        * l("LEX"))
    .min(1.0);
    let kxk = fz * (p("PKX1") + p("PKX2") * dfz) * (p("PKX3") * dfz).exp() * l("LKX");
    let bx = kxk / (cx * dx);
    let svx = fz * (p("PVX1") + p("PVX2") * dfz) * l("LVX") * l("LMUX");
    let fx0 = dx * (cx * (bx * kx - ex * (bx * kx - (bx * kx).atan())).atan()).sin() + svx;

    // Pure lateral slip (4.E19)-(4.E29).
    let gy = gamma * l("LGAY");
    let kya = p("PKY1")
        * fz0p
        * (2.0 * (fz / (p("PKY2") * fz0p)).atan()).sin()
        * (1.0 - p("PKY3") * gy.abs())
        * l("LKY");
    let shy = (p("PHY1") + p("PHY2") * dfz) * l("LHY") + p("PHY3") * gy;
    let svy = fz
        * ((p("PVY1") + p("PVY2") * dfz) * l("LVY") + (p("PVY3") + p("PVY4") * dfz) * gy)
        * l("LMUY");
    let ay = alpha + shy;
    let cy = p("PCY1") * l("LCY");
    let muy = (p("PDY1") + p("PDY2") * dfz) * (1.0 - p("PDY3") * gy.powi(2)) * l("LMUY");
    let dy = muy * fz;
    let ey = ((p("PEY1") + p("PEY2") * dfz)
        * (1.0 - (p("PEY3") + p("PEY4") * gy) * sign(ay))
        * l("LEY"))
    .min(1.0);
    let by = kya / (cy * dy);
    let fy0 = dy * (cy * (by * ay - ey * (by * ay - (by * ay).atan())).atan()).sin() + svy;

    // Combined slip, Fx (4.E50)-(4.E57).
    let bxa = p("RBX1") * (p("RBX2") * k).atan().cos() * l("LXAL");
    let cxa = p("RCX1");
    let exa = (p("REX1") + p("REX2") * dfz).min(1.0);
    let shxa = p("RHX1");
    let a_s = alpha + shxa;
    let gxa0 = (cxa * (bxa * shxa - exa * (bxa * shxa - (bxa * shxa).atan())).atan()).cos();
    let gxa = (cxa * (bxa * a_s - exa * (bxa * a_s - (bxa * a_s).atan())).atan()).cos() / gxa0;
    let fx = gxa * fx0;

    // Combined slip, Fy (4.E58)-(4.E67).
    let byk = p("RBY1") * (p("RBY2") * (alpha - p("RBY3"))).atan().cos() * l("LYKA");
    let cyk = p("RCY1");
    let eyk = (p("REY1") + p("REY2") * dfz).min(1.0);
    let shyk = p("RHY1") + p("RHY2") * dfz;
    let k_s = k + shyk;
    let gyk0 = (cyk * (byk * shyk - eyk * (byk * shyk - (byk * shyk).atan())).atan()).cos();
    let gyk = (cyk * (byk * k_s - eyk * (byk * k_s - (byk * k_s).atan())).atan()).cos() / gyk0;
    let dvyk = muy
        * fz
        * (p("RVY1") + p("RVY2") * dfz + p("RVY3") * gamma)
        * (p("RVY4") * alpha).atan().cos();
    let svyk = dvyk * (p("RVY5") * (p("RVY6") * k).atan()).sin() * l("LVYKA");
    let fy = gyk * fy0 + svyk;

    // Aligning torque, combined slip (4.E31)-(4.E47), (4.E71)-(4.E78).
    let gz = gamma * l("LGAZ");
    let sht = p("QHZ1") + p("QHZ2") * dfz + (p("QHZ3") + p("QHZ4") * dfz) * gz;
    let at = alpha + sht;
    let ar = alpha + shy + svy / kya;
    let bt = (p("QBZ1") + p("QBZ2") * dfz + p("QBZ3") * dfz.powi(2))
        * (1.0 + p("QBZ4") * gz + p("QBZ5") * gz.abs())
        * l("LKY")
        / l("LMUY");
    let ct = p("QCZ1");
    let dt = fz
        * (r0 / fz0p)
        * (p("QDZ1") + p("QDZ2") * dfz)
        * (1.0 + p("QDZ3") * gz + p("QDZ4") * gz.powi(2))
        * l("LTR");
    let et = ((p("QEZ1") + p("QEZ2") * dfz + p("QEZ3") * dfz.powi(2))
        * (1.0 + (p("QEZ4") + p("QEZ5") * gz) * (2.0 / PI) * (bt * ct * at).atan()))
    .min(1.0);
    let br = p("QBZ9") * l("LKY") / l("LMUY") + p("QBZ10") * by * cy;
    let dr = fz
        * r0
        * ((p("QDZ6") + p("QDZ7") * dfz) * l("LRES") + (p("QDZ8") + p("QDZ9") * dfz) * gz)
        * l("LMUY");
    let at_eq = (at.powi(2) + (kxk / kya).powi(2) * k.powi(2)).sqrt() * sign(at);
    let ar_eq = (ar.powi(2) + (kxk / kya).powi(2) * k.powi(2)).sqrt() * sign(ar);
    let t = dt * (ct * (bt * at_eq - et * (bt * at_eq - (bt * at_eq).atan())).atan()).cos() * cos_a;
    let mzr = dr * (br * ar_eq).atan().cos() * cos_a;
    let s =
        r0 * (p("SSZ1") + p("SSZ2") * fy / fz0p + (p("SSZ3") + p("SSZ4") * dfz) * gamma) * l("LS");
    let mz = -t * (fy - svyk) + mzr + s * fx;

    // Overturning and rolling resistance moments (4.E69)-(4.E70).
    let mx = r0
        * fz
        * l("LMX")
        * (p("QSX1") * l("LVMX") - p("QSX2") * gamma
            + p("QSX3") * fy / fz0
            + p("QSX4")
                * (p("QSX5") * ((p("QSX6") * fz / fz0).powi(2)).atan()).cos()
                * (p("QSX7") * gamma + p("QSX8") * (p("QSX9") * fy / fz0).atan()).sin()
            + p("QSX10") * (p("QSX11") * fz / fz0).atan() * gamma);
    let v = vx / p("LONGVL");
    let my = -sign(vx)
        * r0
        * fz
        * l("LMY")
        * (p("QSY1")
            + p("QSY2") * fx / fz0
            + p("QSY3") * v.abs()
            + p("QSY4") * v.powi(4)
            + (p("QSY5") + p("QSY6") * fz / fz0) * gamma.powi(2))
        * (fz / fz0).powf(p("QSY7"));
    [fx, fy, mz, mx, my]
}

/// Relative 1e-13, with a floor of 1e-9 N (N·m) for values near zero: the two differ only
/// by rounding (the crate's own arctangent, sine, cosine and exponential, `ε` = 1e-12 N in
/// three divisors, identities such as `sin(2 arctan u) = 2u/(1 + u²)`).
fn tolerance(want: f64) -> f64 {
    (1e-13 * want.abs()).max(1e-9)
}

#[test]
fn the_crate_matches_a_plain_transcription_on_a_grid() {
    let names = ["Fx", "Fy", "Mz", "Mx", "My"];
    let mut compared = 0;
    for (name, text) in fixtures() {
        let m = keys(text);
        let t = parse(text).tyre;
        let fz0 = t.nominal_load_n;
        for fz in [0.3 * fz0, fz0, 1.7 * fz0] {
            for g in [-3f64, 0.0, 2.0] {
                for a in [-12f64, -2.0, 0.0, 0.5, 6.0, 30.0] {
                    for k in [-0.4, -0.05, 0.0, 0.02, 0.15, 0.9] {
                        let (a, g) = (a.to_radians(), g.to_radians());
                        let e = t.evaluate(&input(fz, k, a, g)).unwrap();
                        assert!(!e.clamped.any(), "{name}: the grid lies inside the ranges");
                        let f = e.forces;
                        let got = [f.fx_n, f.fy_n, f.mz_n_m, f.mx_n_m, f.my_n_m];
                        let want = pac2002(&m, fz, k, a, g, 16.6);
                        for i in 0..5 {
                            let tol = tolerance(want[i]);
                            assert!(
                                (got[i] - want[i]).abs() <= tol,
                                "{name} {} at Fz {fz} γ {g} α {a} κ {k}: {} vs {}",
                                names[i],
                                got[i],
                                want[i]
                            );
                            compared += 1;
                        }
                    }
                }
            }
        }
    }
    assert_eq!(compared, 2 * 3 * 3 * 6 * 6 * 5);
}

#[test]
fn the_crate_matches_a_plain_transcription_on_a_dense_grid_of_the_working_range() {
    // Fz from 0.3 to 1.8 Fz0 in steps of 0.25 Fz0, γ from -6° to 6° in steps of 2°, α from
    // -20° to 20° in steps of 1°, κ from -0.5 to 0.5 in steps of 0.025: 82 369 points a tyre.
    let names = ["Fx", "Fy", "Mz", "Mx", "My"];
    let tyres = [
        ("fixtures/tyres/Generic_Pac02Tire.tir", GENERIC),
        ("fixtures/tyres/Sedan_Pac02Tire.tir", SEDAN),
        ("fixtures/chrono/Sedan_Pac02Tire.tir", CHRONO_SEDAN),
        ("the inline sedan tyre", INLINE_SEDAN),
    ];
    let mut compared = 0;
    for (name, text) in tyres {
        let m = keys(text);
        let t = parse(text).tyre;
        let fz0 = t.nominal_load_n;
        for i_fz in 0..7 {
            let fz = (0.3 + 0.25 * f64::from(i_fz)) * fz0;
            for i_g in -3..=3 {
                let g = (2.0 * f64::from(i_g)).to_radians();
                for i_a in -20..=20 {
                    let a = f64::from(i_a).to_radians();
                    for i_k in -20..=20 {
                        let k = 0.025 * f64::from(i_k);
                        let e = t.evaluate(&input(fz, k, a, g)).unwrap();
                        assert!(!e.clamped.any(), "{name}: the grid lies inside the ranges");
                        let (planar, _) = t.evaluate_planar(&input(fz, k, a, g)).unwrap();
                        let f = e.forces;
                        assert_eq!(
                            (planar.fx_n, planar.fy_n, planar.mz_n_m),
                            (f.fx_n, f.fy_n, f.mz_n_m),
                            "{name}: evaluate_planar is evaluate's Fx, Fy, Mz"
                        );
                        let got = [f.fx_n, f.fy_n, f.mz_n_m, f.mx_n_m, f.my_n_m];
                        let want = pac2002(&m, fz, k, a, g, 16.6);
                        for i in 0..5 {
                            assert!(
                                (got[i] - want[i]).abs() <= tolerance(want[i]),
                                "{name} {} at Fz {fz} γ {g} α {a} κ {k}: {:.17e} vs {:.17e}",
                                names[i],
                                got[i],
                                want[i]
                            );
                        }
                        compared += 1;
                    }
                }
            }
        }
    }
    assert_eq!(compared, 4 * 7 * 7 * 41 * 41);
}
