//! Time-domain checks: the swept-sine simulation read back by the H1 estimator matches the
//! analytic response (the paper's "sine swept steering input simulation"), and the exact
//! discretisation agrees with an independent RK4 integration.

use kandc_handling3dof::estimate::{estimate_rows, h1_estimate};
use kandc_handling3dof::sim::{Discrete, StepSettings, SweepSettings, simulate_sweep, step_steer};
use kandc_handling3dof::{StateSpace, TransferFunctions};
use nalgebra::Vector4;

use crate::common::{sedan, sedan_with_kc};

#[test]
fn swept_sine_h1_matches_analytic_within_2_percent_and_2_degrees() {
    for p in [sedan(), sedan_with_kc()] {
        let ss = StateSpace::new(&p).unwrap();
        let s = SweepSettings::default();
        let rec = simulate_sweep(&ss, &s).unwrap();
        let est = h1_estimate(&rec, s.segment_len, 0.2, 2.0).unwrap();
        let rows = estimate_rows(&est, &TransferFunctions::from_state_space(&ss)).unwrap();
        assert!(rows.len() > 30);
        let mut worst_gain = 0.0_f64;
        let mut worst_phase = 0.0_f64;
        for r in &rows {
            worst_gain = worst_gain
                .max((r.yaw_rate_gain_per_s / r.yaw_rate_gain_analytic_per_s - 1.0).abs());
            worst_gain = worst_gain.max(
                (r.lat_acc_gain_g_per_100deg / r.lat_acc_gain_analytic_g_per_100deg - 1.0).abs(),
            );
            worst_gain = worst_gain
                .max((r.roll_gain_deg_per_g / r.roll_gain_analytic_deg_per_g - 1.0).abs());
            worst_phase =
                worst_phase.max((r.yaw_rate_phase_deg - r.yaw_rate_phase_analytic_deg).abs());
            worst_phase =
                worst_phase.max((r.lat_acc_phase_deg - r.lat_acc_phase_analytic_deg).abs());
        }
        assert!(worst_gain < 0.02, "gain error {worst_gain}");
        assert!(worst_phase < 2.0, "phase error {worst_phase} deg");
    }
}

/// Classical RK4 on x' = A x + B u(t) with u linear between samples.
fn rk4(ss: &StateSpace, u: impl Fn(f64) -> f64, t_end: f64, h: f64) -> Vector4<f64> {
    let mut x = Vector4::zeros();
    let f = |t: f64, x: &Vector4<f64>| ss.a * x + ss.b * u(t);
    let n = (t_end / h).round() as usize;
    for i in 0..n {
        let t = i as f64 * h;
        let k1 = f(t, &x);
        let k2 = f(t + h / 2.0, &(x + k1 * (h / 2.0)));
        let k3 = f(t + h / 2.0, &(x + k2 * (h / 2.0)));
        let k4 = f(t + h, &(x + k3 * h));
        x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
    }
    x
}

#[test]
fn exact_discretisation_agrees_with_rk4() {
    let p = sedan_with_kc();
    let ss = StateSpace::new(&p).unwrap();
    // A ramp from 0.5 s to 0.6 s to 0.1 rad, then hold; corners on the 10 ms grid.
    let u = |t: f64| 0.1 * ((t - 0.5) / 0.1).clamp(0.0, 1.0);
    let h = 0.01;
    let samples: Vec<f64> = (0..=200).map(|i| u(f64::from(i) * h)).collect();
    let d = Discrete::new(&ss, h).unwrap();
    let y = d.simulate(&ss, &samples);
    let x_rk = rk4(&ss, u, 2.0, 1e-4);
    let y_rk = ss.c * x_rk + ss.d * u(2.0);
    for k in 0..4 {
        assert!(
            (y[200][k] - y_rk[k]).abs() < 1e-9 * y_rk[k].abs().max(1e-6),
            "{k}: {} vs {}",
            y[200][k],
            y_rk[k]
        );
    }
}

#[test]
fn step_steer_settles_on_the_steady_state_gain() {
    let p = sedan();
    let ss = StateSpace::new(&p).unwrap();
    let s = StepSettings::default();
    let res = step_steer(&ss, &s).unwrap();
    let last = res.rows.last().unwrap();
    let dc = TransferFunctions::from_state_space(&ss).yaw_rate.dc_gain();
    let expected = (dc * s.amplitude_rad).to_degrees();
    assert!(
        (last.yaw_rate_deg_per_s - expected).abs() < 1e-6 * expected,
        "{} vs {expected}",
        last.yaw_rate_deg_per_s
    );
    // Time zero is at 50 % of the steering input.
    let zero = res
        .rows
        .iter()
        .min_by(|a, b| a.time_s.abs().total_cmp(&b.time_s.abs()))
        .unwrap();
    assert!((zero.steering_wheel_deg - 10.0).abs() < 1e-9);
    // Plausible ISO 7401 values for a passenger car at 100 km/h.
    assert!(
        res.yaw_rate.response_time_s > 0.05 && res.yaw_rate.response_time_s < 0.5,
        "{:?}",
        res.yaw_rate
    );
    assert!(res.lat_acc.response_time_s > res.yaw_rate.response_time_s * 0.5);
}

/// The parameter a refusal names.
fn refused<T: std::fmt::Debug>(r: Result<T, kandc_handling3dof::Error>) -> &'static str {
    match r {
        Err(kandc_handling3dof::Error::InvalidParameter { name, .. }) => name,
        other => panic!("{other:?}"),
    }
}

#[test]
fn absurd_simulations_are_refused_by_name_before_they_run() {
    let ss = StateSpace::new(&sedan()).unwrap();
    let sweep = SweepSettings::default();
    let step = StepSettings::default();
    // An hour-long record at 10 kHz is 3.6e7 steps: refused, naming the longest part.
    let long = SweepSettings {
        sweep_time_s: 3600.0,
        sample_rate_hz: 10_000.0,
        ..sweep
    };
    assert_eq!(refused(simulate_sweep(&ss, &long)), "sweep_time_s");
    let forever = SweepSettings {
        quiet_time_s: 1e9,
        ..sweep
    };
    assert_eq!(refused(simulate_sweep(&ss, &forever)), "quiet_time_s");
    let fast = StepSettings {
        sample_rate_hz: 1e9,
        ..step
    };
    assert_eq!(refused(step_steer(&ss, &fast)), "sample_rate_hz");
    let after = StepSettings {
        post_time_s: 1e6,
        ..step
    };
    assert_eq!(refused(step_steer(&ss, &after)), "post_time_s");
    // 3600 km/h: refused by name; the model itself would be built.
    let mut p = sedan_with_kc();
    p.speed_m_per_s = 1000.0;
    let ss_fast = StateSpace::new(&p).unwrap();
    assert_eq!(refused(step_steer(&ss_fast, &step)), "speed_m_per_s");
    assert_eq!(refused(simulate_sweep(&ss_fast, &sweep)), "speed_m_per_s");
    // Above its critical speed an oversteering car diverges: refused as unstable.
    let mut p = sedan();
    p.rear.cornering_stiffness_n_per_rad = 20_000.0;
    p.speed_m_per_s = 60.0;
    let ss_unstable = StateSpace::new(&p).unwrap();
    assert!(matches!(
        step_steer(&ss_unstable, &step),
        Err(kandc_handling3dof::Error::Unstable { .. })
    ));
}
