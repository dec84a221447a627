//! The analytic frequency response against second methods: a direct complex solve, the
//! steady-state equations at 0 Hz, brute-force objective evaluation.

use approx::assert_relative_eq;
use kandc_handling3dof::objectives::{PeakLocation, iso7401_values};
use kandc_handling3dof::steady::linear_steady_state;
use kandc_handling3dof::tf::{ModeKind, modes};
use kandc_handling3dof::{StateSpace, TransferFunctions, frequency_response, objectives};

use std::f64::consts::PI;

use crate::common::{direct_response, sedan, sedan_with_kc, solve_at};

const G: f64 = 9.806_65;

#[test]
fn polynomial_transfer_functions_equal_the_direct_solve() {
    let p = sedan_with_kc();
    let tfs = TransferFunctions::from_state_space(&StateSpace::new(&p).unwrap());
    for f in [0.0, 0.05, 0.5, 1.3, 2.2, 3.0, 8.0] {
        let w = 2.0 * std::f64::consts::PI * f;
        let direct = direct_response(&p, f);
        let poly = [
            tfs.yaw_rate.eval_jw(w),
            tfs.roll.eval_jw(w),
            tfs.sideslip.eval_jw(w),
            tfs.lat_acc.eval_jw(w),
        ];
        for (d, q) in direct.iter().zip(poly.iter()) {
            assert!((d - q).norm() <= 1e-9 * d.norm(), "{f} Hz: {d} vs {q}");
        }
    }
}

/// Every field of every row of `frequency_response` against a second method: the direct
/// complex solve per frequency, its phase followed from 0 Hz on a 1e-3 Hz grid (nearest
/// branch at each step; 0 or -180 deg at 0 Hz by the sign of the steady-state gain), and the
/// delays and gain ratios formed from those. Frequencies are visited both on a fine grid
/// and in coarse steps (longer than the 0.1 Hz the unwrapping takes at once), past the point
/// where the sideslip phase passes -180 deg, at three speeds.
#[test]
fn every_row_field_equals_the_direct_solve_with_its_phase_followed_from_zero() {
    let deg = 180.0 / std::f64::consts::PI;
    let step_hz = 1e-3;
    let n_fine: u32 = 5000; // 0 ... 5 Hz
    for p in [sedan(), sedan_with_kc(), sedan_with_kc().at_speed(40.0)] {
        let ss = StateSpace::new(&p).unwrap();
        // Direct values and continuous phases on the fine grid.
        let mut fine = Vec::with_capacity(n_fine as usize + 1);
        let mut phase = solve_at(&ss, 0.0).map(|h| if h.re >= 0.0 { 0.0 } else { -PI });
        for i in 0..=n_fine {
            let h = solve_at(&ss, step_hz * f64::from(i));
            for (ph, v) in phase.iter_mut().zip(h) {
                let a = v.arg();
                *ph = a + 2.0 * PI * ((*ph - a) / (2.0 * PI)).round();
            }
            fine.push((h, phase));
        }
        let dense: Vec<u32> = (0..=250).map(|i| 20 * i).collect();
        let coarse = [0, 350, 1700, 2150, 4000, 5000];
        for idx in [&dense[..], &coarse[..]] {
            let freqs: Vec<f64> = idx.iter().map(|&i| step_hz * f64::from(i)).collect();
            let rows = frequency_response(&p, &freqs).unwrap();
            for (row, &i) in rows.iter().zip(idx) {
                let (h, ph) = fine[i as usize];
                let f = row.freq_hz;
                let close = |got: f64, want: f64, what: &str| {
                    let tol = 1e-9 * want.abs().max(1e-6);
                    assert!((got - want).abs() <= tol, "{f} Hz {what}: {got} vs {want}");
                };
                close(row.yaw_rate_gain_per_s, h[0].norm(), "yaw-rate gain");
                close(row.roll_gain_deg_per_deg, h[1].norm(), "roll gain");
                close(
                    row.roll_gain_deg_per_g,
                    h[1].norm() / h[3].norm() * deg * G,
                    "roll/ay",
                );
                close(row.sideslip_gain_deg_per_deg, h[2].norm(), "sideslip gain");
                close(
                    row.lat_acc_gain_g_per_100deg,
                    h[3].norm() / G * 100.0_f64.to_radians(),
                    "lat-acc gain",
                );
                close(row.yaw_rate_phase_deg, ph[0] * deg, "yaw-rate phase");
                close(row.roll_phase_deg, ph[1] * deg, "roll phase");
                close(row.sideslip_phase_deg, ph[2] * deg, "sideslip phase");
                close(row.lat_acc_phase_deg, ph[3] * deg, "lat-acc phase");
                if f > 0.0 {
                    let tau = |phi: f64| -phi / (2.0 * PI * f);
                    close(row.yaw_rate_delay_s, tau(ph[0]), "yaw-rate delay");
                    close(row.lat_acc_delay_s, tau(ph[3]), "lat-acc delay");
                    let lag = tau(ph[3]) - tau(ph[0]);
                    assert!((row.lat_acc_lag_behind_yaw_rate_s - lag).abs() < 1e-12);
                }
            }
        }
        // The sideslip phase does pass -180 deg in the band here (the unwrapping matters).
        let last = fine[n_fine as usize].1[2];
        assert!(last < -PI, "{}", last * deg);
    }
}

#[test]
fn zero_hertz_equals_the_steady_state_equations() {
    // Steady state at speed V and steering delta_sw = 1 rad: r = V kappa, a_y = V^2 kappa, and
    // linear_steady_state gives delta(a_y, kappa) = L kappa + K a_y; it is linear, so
    // kappa = (delta_sw / i_s) / (delta(V^2, 1) as a function of unit kappa).
    for p in [sedan(), sedan_with_kc()] {
        let v = p.speed_m_per_s;
        let (delta_unit, beta_unit, phi_unit) = linear_steady_state(&p, v * v, 1.0).unwrap();
        let kappa = 1.0 / p.steering_ratio / delta_unit;
        let rows = frequency_response(&p, &[0.0]).unwrap();
        let r = &rows[0];
        assert_relative_eq!(r.yaw_rate_gain_per_s, v * kappa, max_relative = 1e-9);
        assert_relative_eq!(
            r.roll_gain_deg_per_deg,
            (phi_unit * kappa).abs(),
            max_relative = 1e-9
        );
        assert_relative_eq!(
            r.sideslip_gain_deg_per_deg,
            (beta_unit * kappa).abs(),
            max_relative = 1e-9
        );
        let ay_per_rad = v * v * kappa;
        assert_relative_eq!(
            r.lat_acc_gain_g_per_100deg,
            ay_per_rad / G * 100.0_f64.to_radians(),
            max_relative = 1e-9
        );
        // Roll per lateral acceleration at 0 Hz: m_s h_s / (K_phi - m_s g h_s), in deg/g.
        let grad = p.sprung_mass_kg * p.sprung_height_above_roll_axis_m
            / (p.roll_stiffness_n_m_per_rad()
                - p.sprung_mass_kg * G * p.sprung_height_above_roll_axis_m);
        assert_relative_eq!(
            r.roll_gain_deg_per_g,
            grad.to_degrees() * G,
            max_relative = 1e-9
        );
        assert!(r.yaw_rate_phase_deg.abs() < 1e-12 && r.lat_acc_phase_deg.abs() < 1e-12);
    }
}

/// Continuous phase by following the direct solve on a fine grid from 0 Hz.
fn direct_phase(p: &kandc_handling3dof::VehicleParams, out: usize, f_end: f64) -> f64 {
    let n = 5000;
    let mut ph = 0.0_f64;
    for i in 1..=n {
        let f = f_end * f64::from(i) / f64::from(n);
        let a = direct_response(p, f)[out].arg();
        ph = a + 2.0 * std::f64::consts::PI * ((ph - a) / (2.0 * std::f64::consts::PI)).round();
    }
    ph
}

#[test]
fn objectives_equal_brute_force_evaluation() {
    let p = sedan_with_kc();
    let o = objectives(&p).unwrap();
    let at = direct_response(&p, 0.5);
    assert_relative_eq!(o.f1, at[0].norm(), max_relative = 1e-9);
    assert_relative_eq!(
        o.f2,
        at[1].norm() / at[3].norm() * 180.0 / std::f64::consts::PI * G,
        max_relative = 1e-9
    );
    // Peak on a 1e-4 Hz grid over 0-3 Hz.
    let (mut f_best, mut g_best) = (0.0, 0.0);
    for i in 0..=30_000 {
        let f = f64::from(i) * 1e-4;
        let g = direct_response(&p, f)[0].norm();
        if g > g_best {
            f_best = f;
            g_best = g;
        }
    }
    assert_eq!(o.yaw_peak, PeakLocation::Interior);
    assert!((o.f4 - f_best).abs() < 1e-4, "{} vs {f_best}", o.f4);
    assert!(o.f3 >= g_best * (1.0 - 1e-12) && o.f3 - g_best < 1e-7 * g_best);
    let tau = |out| -direct_phase(&p, out, 0.5) / std::f64::consts::PI;
    assert_relative_eq!(o.f6, tau(3), max_relative = 1e-9);
    assert_relative_eq!(o.f5, (tau(3) - tau(0)).abs(), max_relative = 1e-9);
}

#[test]
fn yaw_rate_leads_lateral_acceleration() {
    // In a linear car yaw rate leads, so tau_ay - tau_r > 0 below the resonance.
    let rows = frequency_response(&sedan(), &[0.2, 0.5, 1.0]).unwrap();
    assert!(rows.iter().all(|r| r.lat_acc_lag_behind_yaw_rate_s > 0.0));
}

#[test]
fn eigenvalues_and_frf_peak_are_consistent() {
    // Sanity only: where the yaw mode is a complex pair and the gain has a resonance, the
    // peak lies near the mode's damped natural frequency.
    let mut checked = 0;
    for v in [27.78, 45.0, 60.0] {
        let p = sedan_with_kc().at_speed(v);
        let o = objectives(&p).unwrap();
        let ms = modes(&StateSpace::new(&p).unwrap()).unwrap();
        let yaw: Vec<_> = ms
            .iter()
            .filter(|m| m.kind == ModeKind::YawSideslip)
            .collect();
        if let ([m], PeakLocation::Interior) = (yaw.as_slice(), o.yaw_peak) {
            let wd_hz = m.imag_rad_per_s / (2.0 * std::f64::consts::PI);
            assert!(
                o.f4 > 0.3 * wd_hz && o.f4 < 1.7 * wd_hz,
                "{v}: peak {} Hz, mode {wd_hz} Hz",
                o.f4
            );
            checked += 1;
        }
        let roll = ms.iter().find(|m| m.kind == ModeKind::Roll).unwrap();
        assert!(
            roll.natural_frequency_hz > 1.5 && roll.natural_frequency_hz < 4.0,
            "{roll:?}"
        );
    }
    assert!(checked >= 1);
}

#[test]
fn rigid_example_has_no_yaw_resonance_at_100_kmh() {
    // The rigid example sedan slightly oversteers (rear-heavy, equal tyres) and its yaw mode
    // is overdamped at 100 km/h: the gain falls from 0 Hz, so f3 is the steady-state gain and
    // f4 = 0 (the documented convention).
    let p = sedan();
    let o = objectives(&p).unwrap();
    assert_eq!(o.yaw_peak, PeakLocation::AtZero);
    assert!(o.f4 == 0.0);
    assert_relative_eq!(o.f3, direct_response(&p, 0.0)[0].re, max_relative = 1e-12);
    assert!(direct_response(&p, 0.01)[0].norm() < o.f3);
}

#[test]
fn iso7401_values_follow_the_frequency_response() {
    let p = sedan();
    let v = iso7401_values(&p).unwrap();
    let at1 = direct_response(&p, 1.0);
    let d0 = direct_response(&p, 0.0);
    assert_relative_eq!(v.steady_yaw_rate_gain_per_s, d0[0].re, max_relative = 1e-9);
    // The phases at 1 Hz are within (-180, 0) here, so the principal value is the unwrapped one.
    assert_relative_eq!(
        v.yaw_rate_phase_lag_1hz_deg,
        -at1[0].arg().to_degrees(),
        max_relative = 1e-9
    );
    assert_relative_eq!(
        v.lat_acc_phase_lag_1hz_deg,
        -at1[3].arg().to_degrees(),
        max_relative = 1e-9
    );
    let o = objectives(&p).unwrap();
    assert_relative_eq!(
        v.yaw_rate_peak_to_steady_ratio,
        o.f3 / d0[0].re,
        max_relative = 1e-9
    );
}

#[test]
fn unstable_oversteer_above_critical_speed_is_an_error() {
    // A strongly oversteering car (weak rear tyres) beyond its critical speed.
    let mut p = sedan();
    p.rear.cornering_stiffness_n_per_rad = 20_000.0;
    p.speed_m_per_s = 60.0;
    let e = objectives(&p).unwrap_err();
    assert!(
        matches!(e, kandc_handling3dof::Error::Unstable { .. }),
        "{e}"
    );
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(64))]

    /// For any K&C coefficients in realistic ranges, the 0 Hz yaw-rate gain of the dynamic
    /// model equals the steady-state formula V / (L + K V^2) / i_s with K from the steady-state
    /// equations, and f1 never exceeds the peak f3.
    #[test]
    fn dc_gain_matches_understeer_formula_for_random_kc(
        eps_f in -0.15..0.15_f64, eps_r in -0.15..0.15_f64,
        gam_f in -1.0..0.0_f64, gam_r in -1.0..0.0_f64,
        s_f in -3e-6..1e-6_f64, s_r in -1e-6..1e-6_f64,
        g_f in -6e-6..0.0_f64, ixz in -50.0..50.0_f64, v in 10.0..45.0_f64,
    ) {
        let mut p = sedan().at_speed(v);
        p.front.kc.roll_steer = eps_f;
        p.rear.kc.roll_steer = eps_r;
        p.front.kc.roll_camber = gam_f;
        p.rear.kc.roll_camber = gam_r;
        p.front.kc.lateral_compliance_steer_rad_per_n = s_f;
        p.rear.kc.lateral_compliance_steer_rad_per_n = s_r;
        p.front.kc.lateral_compliance_camber_rad_per_n = g_f;
        p.roll_yaw_product_kg_m2 = ixz;
        // Unstable draws (beyond the critical speed) have no objectives: skipped, not passed;
        // a stable draw must have them.
        let tfs = TransferFunctions::from_state_space(&StateSpace::new(&p).unwrap());
        proptest::prop_assume!(tfs.check_stable().is_ok());
        let o = objectives(&p).unwrap();
        let k = kandc_handling3dof::steady::understeer(&p).unwrap().gradient_rad_per_m_s2;
        let expected = v / (p.wheelbase_m() + k * v * v) / p.steering_ratio;
        let dc = direct_response(&p, 0.0)[0].re;
        proptest::prop_assert!((dc - expected).abs() <= 1e-9 * expected.abs());
        proptest::prop_assert!(o.f1 <= o.f3 * (1.0 + 1e-12));
    }
}

/// Repeated frequencies give repeated rows (the phase trackers stand still), and the 0 Hz delay
/// is the group-delay limit `-arg H(j w) / w` as `w -> 0`, here from the direct solve at 1e-5 Hz.
#[test]
fn repeated_frequencies_and_the_zero_hertz_delay() {
    for p in [sedan(), sedan_with_kc()] {
        let rows = frequency_response(&p, &[0.0, 0.0, 0.5, 0.5]).unwrap();
        let alone = frequency_response(&p, &[0.5]).unwrap();
        assert_eq!(rows[0], rows[1]);
        assert_eq!(rows[2], rows[3]);
        assert_eq!(rows[2], alone[0]);
        let ss = StateSpace::new(&p).unwrap();
        let f = 1e-5;
        let h = solve_at(&ss, f);
        let w = 2.0 * PI * f;
        assert_relative_eq!(
            rows[0].yaw_rate_delay_s,
            -h[0].arg() / w,
            max_relative = 1e-6
        );
        assert_relative_eq!(
            rows[0].lat_acc_delay_s,
            -h[3].arg() / w,
            max_relative = 1e-6
        );
    }
}
