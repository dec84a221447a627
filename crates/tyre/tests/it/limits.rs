//! Closed-form limits of the Magic Formula: slopes at zero slip are the stiffnesses, the
//! peaks are `D = μ Fz`, the combined-slip weights are 1 at zero opposite slip, a symmetric
//! tyre gives odd curves, and stiffnesses at the nominal load by hand from the file's numbers.

use crate::{GENERIC, SEDAN, input, parse, symmetric_sedan};

fn close(got: f64, want: f64, rel: f64, what: &str) {
    assert!(
        (got - want).abs() <= rel * want.abs(),
        "{what}: {got:.12e} vs {want:.12e} (rel {rel:e})"
    );
}

#[test]
fn slopes_at_zero_slip_are_the_cornering_and_slip_stiffnesses() {
    let t = symmetric_sedan();
    let h = 1e-6;
    for fz in [2000.0, 4850.0, 8000.0] {
        let fy = |a: f64| t.evaluate(&input(fz, 0.0, a, 0.0)).unwrap().forces.fy_n;
        let fx = |k: f64| t.evaluate(&input(fz, k, 0.0, 0.0)).unwrap().forces.fx_n;
        close(
            (fy(h) - fy(-h)) / (2.0 * h),
            t.cornering_stiffness(fz, 0.0),
            1e-7,
            "dFy/da",
        );
        close(
            (fx(h) - fx(-h)) / (2.0 * h),
            t.longitudinal_slip_stiffness(fz),
            1e-7,
            "dFx/dk",
        );
    }
}

#[test]
fn camber_slope_at_zero_is_the_camber_stiffness() {
    // Keep the camber shifts PHY3, PVY3, PVY4 of the Sedan tyre; no |γ| kink (PKY3 = 0).
    let mut t = symmetric_sedan();
    let orig = parse(SEDAN).tyre.coefficients;
    t.coefficients.phy3 = orig.phy3;
    t.coefficients.pvy3 = orig.pvy3;
    t.coefficients.pvy4 = orig.pvy4;
    t.coefficients.pky3 = 0.0;
    let h = 1e-6;
    for fz in [2500.0, 4850.0, 7000.0] {
        let fy = |g: f64| t.evaluate(&input(fz, 0.0, 0.0, g)).unwrap().forces.fy_n;
        close(
            (fy(h) - fy(-h)) / (2.0 * h),
            t.camber_stiffness(fz),
            1e-6,
            "dFy/dg",
        );
    }
}

/// The maximum of `f` on `[lo, hi]` by golden-section search (a single peak).
fn peak(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let r = (5f64.sqrt() - 1.0) / 2.0;
    while hi - lo > 1e-10 {
        let (a, b) = (hi - r * (hi - lo), lo + r * (hi - lo));
        if f(a) < f(b) {
            lo = a;
        } else {
            hi = b;
        }
    }
    f(0.5 * (lo + hi))
}

#[test]
fn peaks_are_mu_times_load() {
    // C > 1 for both curves of the Sedan tyre, so sin(C atan(..)) reaches 1: the peak is D.
    let t = symmetric_sedan();
    for fz in [2000.0, 4850.0, 9000.0] {
        let (mux, muy) = t.friction_coefficients(fz, 0.0);
        let fy = |a: f64| -t.evaluate(&input(fz, 0.0, a, 0.0)).unwrap().pure_fy_n;
        let fx = |k: f64| t.evaluate(&input(fz, k, 0.0, 0.0)).unwrap().pure_fx_n;
        close(peak(fy, 0.0, 0.6), muy * fz, 1e-9, "Fy peak");
        close(peak(fx, 0.0, 0.6), mux * fz, 1e-9, "Fx peak");
    }
    // μ at the nominal load by hand, Sedan: LFZO 0.81, so dfz = (1 - 0.81)/0.81 at Fz = FNOMIN.
    let (mux, muy) = t.friction_coefficients(4850.0, 0.0);
    let dfz = 0.19 / 0.81;
    close(mux, 1.1739 - 0.16395 * dfz, 1e-12, "mu_x");
    close(muy, 1.0489 - 0.18033 * dfz, 1e-12, "mu_y");
}

#[test]
fn stiffnesses_and_relaxation_lengths_by_hand_at_the_nominal_load() {
    let t = parse(SEDAN).tyre;
    let fz0p: f64 = 0.81 * 4850.0;
    let dfz = (4850.0 - fz0p) / fz0p;
    // Kyα = PKY1 Fz0' sin(2 atan(Fz/(PKY2 Fz0'))), Kxκ = Fz (PKX1 + PKX2 dfz) exp(PKX3 dfz).
    let kya = -21.92 * fz0p * (2.0 * (4850.0 / (2.0012 * fz0p)).atan()).sin();
    close(t.cornering_stiffness(4850.0, 0.0), kya, 1e-12, "Kya");
    let kxk = 4850.0 * (22.303 + 0.48896 * dfz) * (0.21253 * dfz).exp();
    close(t.longitudinal_slip_stiffness(4850.0), kxk, 1e-12, "Kxk");
    // With camber: (1 - PKY3 |sin γ|).
    let g = 3f64.to_radians();
    close(
        t.cornering_stiffness(4850.0, g),
        kya * (1.0 + 0.024778 * g.sin()),
        1e-12,
        "Kya(γ)",
    );
    // Kyγ = Kyα PHY3 + Fz (PVY3 + PVY4 dfz).
    close(
        t.camber_stiffness(4850.0),
        kya * 0.031415 + 4850.0 * (-0.32931 - 0.69553 * dfz),
        1e-12,
        "Kyg",
    );
    // σκ = Fz (PTX1 + PTX2 dfz) exp(-PTX3 dfz) R0/Fz0; σα = PTY1 sin(2 atan(Fz/(PTY2 Fz0'))) R0 LFZO.
    let sk = 4850.0 * (2.3657 + 1.4112 * dfz) * (-0.56626 * dfz).exp() * 0.344 / 4850.0;
    close(
        t.longitudinal_relaxation_length(4850.0),
        sk,
        1e-12,
        "sigma_k",
    );
    let sa = 2.1439 * (2.0 * (4850.0 / (1.9829 * fz0p)).atan()).sin() * 0.344 * 0.81;
    close(
        t.lateral_relaxation_length(4850.0, 0.0),
        sa,
        1e-12,
        "sigma_a",
    );
}

#[test]
fn combined_slip_weights_are_one_at_zero_opposite_slip() {
    // The Generic file has every combined-slip coefficient: Gxα(α = 0) = Gyκ(κ = 0) = 1 and
    // the κ-induced side force vanishes at κ = 0.
    let t = parse(GENERIC).tyre;
    for fz in [10_000.0, 35_000.0, 60_000.0] {
        for g in [0.0, 0.05] {
            for k in [-0.3, -0.02, 0.0, 0.04, 0.6] {
                let e = t.evaluate(&input(fz, k, 0.0, g)).unwrap();
                close(e.forces.fx_n, e.pure_fx_n, 1e-15, "Gxa = 1");
            }
            for a in [-0.3, -0.02, 0.0, 0.04, 0.6] {
                let e = t.evaluate(&input(fz, 0.0, a, g)).unwrap();
                close(e.forces.fy_n, e.pure_fy_n, 1e-15, "Gyk = 1");
            }
        }
    }
    // And combined slip does reduce both: |Fx| < |Fx0| at α ≠ 0, |Fy - SVyκ| < |Fy0| at κ ≠ 0.
    let e = t.evaluate(&input(35_000.0, 0.1, 0.1, 0.0)).unwrap();
    assert!(e.forces.fx_n.abs() < e.pure_fx_n.abs());
    // Without the combined-slip coefficients (Sedan), the weights are 1 everywhere.
    let s = parse(SEDAN).tyre;
    let e = s.evaluate(&input(4850.0, 0.1, 0.1, 0.0)).unwrap();
    close(e.forces.fx_n, e.pure_fx_n, 1e-15, "Sedan Gxa");
    close(e.forces.fy_n, e.pure_fy_n, 1e-15, "Sedan Gyk");
}

#[test]
fn a_symmetric_tyre_gives_odd_forces() {
    let t = symmetric_sedan();
    for fz in [1000.0, 4850.0, 9000.0] {
        for s in [1e-4, 0.01, 0.1, 0.4, 1.2] {
            let p = t.evaluate(&input(fz, s, s, 0.0)).unwrap().forces;
            let m = t.evaluate(&input(fz, -s, -s, 0.0)).unwrap().forces;
            close(-m.fy_n, p.fy_n, 1e-14, "Fy odd in α");
            close(-m.fx_n, p.fx_n, 1e-14, "Fx odd in κ");
            close(-m.mz_n_m, p.mz_n_m, 1e-14, "Mz odd");
        }
    }
}
