//! `fig_tyre`: the reference tyre's force curves, checked against the PAC2002 peak and
//! stiffness formulas written out by hand here from the file's coefficients, then locked by a
//! snapshot.

use approx::assert_relative_eq;
use kandc_study::figures::{
    FIG_TYRE_COMBINED_SLIP_ANGLES_DEG, FIG_TYRE_LOAD_FRACTIONS, Figure, Panel, REFERENCE_TYRE_TIR,
    Series, fig_tyre, fig_tyre_samples,
};

/// `fixtures/tyres/Sedan_Pac02Tire.tir`: `FNOMIN` and `LFZO`, so `Fz0' = FNOMIN LFZO`.
const FNOMIN: f64 = 4850.0;
const LFZO: f64 = 0.81;
/// Lateral: `PKY1`, `PKY2`, `PDY1`, `PDY2`, `PVY1`, `PVY2` (`LKY = LMUY = LVY = 1`).
const PKY1: f64 = -21.92;
const PKY2: f64 = 2.0012;
const PDY1: f64 = 1.0489;
const PDY2: f64 = -0.18033;
const PVY1: f64 = 0.037_318;
const PVY2: f64 = -0.010_049;
/// Longitudinal: `PDX1`, `PDX2` (`LMUX = 1`; `PVX1`, `PVX2` ~1e-5 shift nothing visible).
const PDX1: f64 = 1.1739;
const PDX2: f64 = -0.16395;

fn series(fig: &Figure, panel: usize) -> &[Series] {
    let Panel::Chart(chart) = &fig.panels[panel] else {
        panic!("panel {panel} is not a chart")
    };
    &chart.series
}

/// `(Fz0', dfz)` at load `fz` (4.E1-4.E2a).
fn load_terms(fz: f64) -> (f64, f64) {
    let fz0p = FNOMIN * LFZO;
    (fz0p, (fz - fz0p) / fz0p)
}

#[test]
fn pure_slip_slopes_and_peaks_equal_the_formulas() {
    let fig = fig_tyre(crate::reference_ctx()).unwrap();
    let n = fig_tyre_samples(crate::reference_ctx().budget.curve_points);
    let mid = n / 2;
    for (idx, fraction) in FIG_TYRE_LOAD_FRACTIONS.iter().enumerate() {
        let fz = fraction * FNOMIN;
        let (fz0p, dfz) = load_terms(fz);

        // (a) Slope at alpha = 0: fourth-order central difference of the samples (0.5 deg
        // apart), kN/deg -> N/rad, against Kya = PKY1 Fz0' sin(2 atan(Fz / (PKY2 Fz0'))).
        // The horizontal shift SHy ~ 0.0027 rad moves the point of maximum slope off
        // alpha = 0 by an amount that changes the slope by ~0.3 %.
        let p = &series(&fig, 0)[idx].points;
        assert_eq!(p.len(), n);
        assert!(p[mid].0.abs() < 1e-12, "alpha = 0 is a sample");
        let h = (p[mid + 1].0 - p[mid - 1].0) / 2.0;
        let slope = (8.0 * (p[mid + 1].1 - p[mid - 1].1) - (p[mid + 2].1 - p[mid - 2].1))
            / (12.0 * h)
            * 1e3
            * 180.0
            / std::f64::consts::PI;
        let kya = PKY1 * fz0p * (2.0 * (fz / (PKY2 * fz0p)).atan()).sin();
        assert_relative_eq!(slope, kya, max_relative = 0.01);
        // By hand at FNOMIN: Fz0' = 3928.5 N, 4850 / 7861.7 = 0.6169, Kya = -76 980 N/rad.
        if idx == 1 {
            assert_relative_eq!(kya, -76_980.0, max_relative = 1e-3);
        }

        // (a) Peak |Fy| = Dy + |SVy|, Dy = (PDY1 + PDY2 dfz) Fz, SVy = (PVY1 + PVY2 dfz) Fz:
        // SVy > 0 adds to the peak on the alpha < 0 side.
        let dy = (PDY1 + PDY2 * dfz) * fz;
        let svy = (PVY1 + PVY2 * dfz) * fz;
        let peak_fy = p.iter().map(|q| q.1.abs()).fold(0.0, f64::max) * 1e3;
        assert_relative_eq!(peak_fy, dy + svy.abs(), max_relative = 0.01);

        // (b) Peak |Fx| = Dx = (PDX1 + PDX2 dfz) Fz.
        let q = &series(&fig, 1)[idx].points;
        let dx = (PDX1 + PDX2 * dfz) * fz;
        let peak_fx = q.iter().map(|q| q.1.abs()).fold(0.0, f64::max) * 1e3;
        assert_relative_eq!(peak_fx, dx, max_relative = 0.01);
        // Driving slip pushes forward, a positive slip angle pushes to -y_W.
        assert!(q[n - 1].1 > 0.0 && q[0].1 < 0.0);
        assert!(p[n - 1].1 < 0.0 && p[0].1 > 0.0);
    }
}

#[test]
fn combined_slip_without_combined_coefficients_is_pure_slip() {
    // The file has no combined-slip coefficients: Gxa (4.E51) = Gyk (4.E59) = 1 and no
    // kappa-induced side force (4.E66).
    let file = kandc_tyre::parse_tir(REFERENCE_TYRE_TIR).unwrap();
    for key in ["RBX1", "RBX2", "RCX1", "RBY1", "RBY2", "RCY1", "RVY1"] {
        assert!(file.absent.contains(&key), "{key} is in the file");
    }
    let fig = fig_tyre(crate::reference_ctx()).unwrap();
    let combined = series(&fig, 2);
    assert_eq!(combined.len(), FIG_TYRE_COMBINED_SLIP_ANGLES_DEG.len() + 1);
    // The pure Fx(kappa) at FNOMIN, on the same kappa grid.
    let pure_fx = &series(&fig, 1)[1].points;
    for s in &combined[..FIG_TYRE_COMBINED_SLIP_ANGLES_DEG.len()] {
        let fy0 = s.points[0].1;
        assert!(fy0 < 0.0, "{}", s.name);
        for (c, p) in s.points.iter().zip(pure_fx) {
            // Gxa = 1: the combined Fx is the pure Fx at the same slip ratio.
            assert_relative_eq!(c.0, p.1, epsilon = 1e-12, max_relative = 1e-12);
            // Gyk = 1: Fy does not depend on the slip ratio.
            assert_relative_eq!(c.1, fy0, max_relative = 1e-12);
        }
    }
    // The bound drawn beside them: (Fx/Dx)^2 + (Fy/Dy)^2 = 1 with the hand Dx, Dy at FNOMIN.
    let (_, dfz) = load_terms(FNOMIN);
    let dx = (PDX1 + PDX2 * dfz) * FNOMIN * 1e-3;
    let dy = (PDY1 + PDY2 * dfz) * FNOMIN * 1e-3;
    let ellipse = combined.last().unwrap();
    for &(fx, fy) in &ellipse.points {
        assert_relative_eq!(
            (fx / dx).powi(2) + (fy / dy).powi(2),
            1.0,
            max_relative = 1e-9
        );
    }
    // With both weights 1, the 8 deg series at the Fx peak lies outside the ellipse.
    let s8 = &combined[2];
    let worst = s8
        .points
        .iter()
        .map(|&(fx, fy)| (fx / dx).powi(2) + (fy / dy).powi(2))
        .fold(0.0, f64::max);
    assert!(worst > 1.5, "{worst}");
}

#[test]
fn snapshot() {
    let fig = fig_tyre(crate::reference_ctx()).unwrap();
    insta::with_settings!({ description => "fig_tyre: reference PAC2002 tyre, 61 points per curve, 5 significant figures" }, {
        insta::assert_snapshot!("fig_tyre", kandc_study::figures::to_csv(&fig.rounded(5)));
    });
}
