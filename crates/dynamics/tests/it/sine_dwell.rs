//! Sine with dwell: the series of amplitudes against FMVSS 126 S7.9.4 written out by hand,
//! the metrics on a synthetic history with hand-computed values, and records cut to what the
//! metrics read.

use kandc_dynamics::manoeuvre::sine_dwell::BOS_ANGLE_RAD;
use kandc_dynamics::manoeuvre::{SineWithDwell, SlowlyIncreasingSteer};
use kandc_dynamics::metrics::sine_dwell::{dwell_record_suffices, sis_record_suffices};
use kandc_dynamics::metrics::{sine_dwell_metrics, sis_metrics};
use kandc_dynamics::{Observation, Sample, VehicleInfo};

#[test]
fn the_series_steps_by_half_a_to_the_standards_last_amplitude() {
    // A = 20 deg: 6.5 A = 130 deg < 270 deg, so the series runs 30, 40, ... 270 deg (1.5 A
    // to 13.5 A), for each of the two directions.
    let m = SineWithDwell {
        reference_amplitude_rad: 20_f64.to_radians(),
        ..SineWithDwell::default()
    };
    let s = m.series();
    assert_eq!(s.len(), 2 * 25);
    let degs: Vec<f64> = s[..25]
        .iter()
        .map(|r| r.amplitude_rad.to_degrees())
        .collect();
    for (k, d) in degs.iter().enumerate() {
        assert!((d - (30.0 + 10.0 * k as f64)).abs() < 1e-9, "{k}: {d}");
    }
    assert!(s[..25].iter().all(|r| r.left_first) && s[25..].iter().all(|r| !r.left_first));
    // A = 50 deg: 6.5 A = 325 deg > 300 deg, so the last run is 300 deg: 75, 100, ... 275,
    // 300.
    let m = SineWithDwell {
        reference_amplitude_rad: 50_f64.to_radians(),
        ..SineWithDwell::default()
    };
    let degs: Vec<f64> = m.series()[..10]
        .iter()
        .map(|r| r.amplitude_rad.to_degrees())
        .collect();
    assert_eq!(m.series().len(), 20);
    assert!((degs[0] - 75.0).abs() < 1e-9 && (degs[8] - 275.0).abs() < 1e-9);
    assert!((degs[9] - 300.0).abs() < 1e-9);
    // A = 44 deg: 6.5 A = 286 deg, the larger of it and 270: 66, 88, ... 264, 286.
    let m = SineWithDwell {
        reference_amplitude_rad: 44_f64.to_radians(),
        ..SineWithDwell::default()
    };
    let last = m.series()[m.series().len() / 2 - 1]
        .amplitude_rad
        .to_degrees();
    assert!((last - 286.0).abs() < 1e-9, "{last}");
}

/// The yaw rate of the synthetic histories, rad/s, at `t` (s): a negative half-sine lobe of
/// peak −0.5 rad/s from `start + 0.6/f` to COS (`cos_s`, computed by hand in each test, its
/// peak halfway), then `−0.5 · 0.4 e^{−(t − COS)/0.5}`.
fn synthetic_yaw_rate(m: &SineWithDwell, cos_s: f64, t: f64) -> f64 {
    let (ta, tb) = (m.start_s + 0.6 / m.freq_hz, cos_s);
    if t >= ta && t < tb {
        -0.5 * (std::f64::consts::PI * (t - ta) / (tb - ta)).sin()
    } else if t >= tb {
        -0.5 * 0.4 * (-(t - cos_s) / 0.5).exp()
    } else {
        0.0
    }
}

#[test]
fn ratios_and_displacement_on_a_synthetic_history() {
    // One run, left first, A such that the series' first run is 1.5 A = 60 deg. BOS from
    // the profile: A sin(2 pi f tau) = 5 deg. COS = start + 1/f + dwell.
    let m = SineWithDwell {
        reference_amplitude_rad: 40_f64.to_radians(),
        ..SineWithDwell::default()
    };
    let series = m.series();
    let run = series[0];
    let amp = run.amplitude_rad;
    assert!((amp.to_degrees() - 60.0).abs() < 1e-9);
    let f = m.freq_hz;
    let bos = m.start_s + (BOS_ANGLE_RAD / amp).asin() / (2.0 * std::f64::consts::PI * f);
    let cos = m.start_s + 1.0 / f + m.dwell_s;
    assert!((m.bos_s(&run) - bos).abs() < 1e-12 && (m.cos_s() - cos).abs() < 1e-12);
    // Yaw rate: a negative half-sine lobe of peak -0.5 rad/s from t_a to t_b (its peak
    // halfway), then from COS on -0.5 * 0.4 e^{-(t - COS)/0.5}. Ratios at COS + 1 and
    // COS + 1.75: 0.4 e^{-2} = 0.05413 and 0.4 e^{-3.5} = 0.01208. Lateral position
    // y = 0.3 (t - start)^2 from the start: displacement at BOS + 1.07 is
    // 0.3 ((bos + 1.07 - start)^2 - (bos - start)^2).
    let h: Vec<Sample> = (0..=6000)
        .map(|k| {
            let t = f64::from(k) * 1e-3;
            let r = synthetic_yaw_rate(&m, cos, t);
            let x = (t - m.start_s).max(0.0);
            Sample {
                observation: Observation {
                    time_s: t,
                    y_m: 0.3 * x * x,
                    yaw_rate_rad_per_s: r,
                    ..Observation::default()
                },
                ..Sample::default()
            }
        })
        .collect();
    // The right-first runs see the mirror image.
    let mirror: Vec<Sample> = h
        .iter()
        .map(|s| {
            let mut m = *s;
            m.observation.y_m = -m.observation.y_m;
            m.observation.yaw_rate_rad_per_s = -m.observation.yaw_rate_rad_per_s;
            m
        })
        .collect();
    let histories: Vec<Vec<Sample>> = series
        .iter()
        .map(|r| {
            if r.left_first {
                h.clone()
            } else {
                mirror.clone()
            }
        })
        .collect();
    let out = sine_dwell_metrics(&m, &histories).unwrap();
    let d = out.runs[0];
    assert!((d.peak_yaw_rate_deg_per_s - 0.5_f64.to_degrees()).abs() < 1e-4);
    assert!(
        (d.yaw_rate_ratio_1s - 0.4 * (-2.0_f64).exp()).abs() < 1e-5,
        "{}",
        d.yaw_rate_ratio_1s
    );
    assert!((d.yaw_rate_ratio_1p75s - 0.4 * (-3.5_f64).exp()).abs() < 1e-5);
    let x0 = bos - m.start_s;
    let want = 0.3 * ((x0 + 1.07).powi(2) - x0 * x0);
    assert!(
        (d.lateral_displacement_1p07s_m - want).abs() < 1e-6,
        "{} vs {want}",
        d.lateral_displacement_1p07s_m
    );
    assert!(!d.displacement_required && d.passed);
    // The mirrored run reads the same.
    let right = out.runs[series.len() / 2];
    assert!(!right.run.left_first);
    assert!((right.yaw_rate_ratio_1s - d.yaw_rate_ratio_1s).abs() < 1e-12);
    assert!((right.lateral_displacement_1p07s_m - d.lateral_displacement_1p07s_m).abs() < 1e-12);
    // 5 A and above need 1.83 m of displacement; this history's 0.36 m misses it.
    let big = out
        .runs
        .iter()
        .find(|r| r.run.multiple_of_a >= 5.0)
        .unwrap();
    assert!(big.displacement_required && !big.passed && !out.passed);
    // A history of the wrong yaw direction has no peak against the first steer: an error.
    let wrong: Vec<Vec<Sample>> = series.iter().map(|_| mirror.clone()).collect();
    assert!(sine_dwell_metrics(&m, &wrong).is_err());
    assert!(sine_dwell_metrics(&m, &histories[..3]).is_err());
}

#[test]
fn reference_angle_allows_for_offsets_and_ignores_what_follows_the_limit() {
    // A car whose channels carry offsets at zero steer (a tyre's conicity): before the ramp
    // (t < 0.5 s) a_y = 0.25 m/s^2 and a steering-wheel angle of 0.4 deg. From 0.5 s the
    // wheel turns at 13.5 deg/s on top of its offset and a_y rises by 0.08 m/s^2 per deg of
    // that turn up to 8 m/s^2 at 100 deg, then (past the car's limit) falls back by
    // 0.2 m/s^2 per deg, through the fit range again at steering angles of 120-130 deg.
    // Zeroed by the pre-steer means, the rise is a_y = 0.08 delta: A = 0.3 g / 0.08
    // = 0.3 * 9.80665 / 0.08 = 36.775 deg. Without the zeroing the line would give
    // (2.941995 - 0.25) / 0.08 + 0.4 = 34.05 deg; with the fall included, a slope far off.
    let m = SlowlyIncreasingSteer::default();
    let rate_deg = m.rate_rad_per_s.to_degrees();
    let h: Vec<Sample> = (0..=12_000)
        .map(|k| {
            let t = f64::from(k) * 1e-3;
            let turn = rate_deg * (t - m.start_s).max(0.0);
            let ay = if turn <= 100.0 {
                0.08 * turn
            } else {
                8.0 - 0.2 * (turn - 100.0)
            };
            Sample {
                observation: Observation {
                    time_s: t,
                    speed_m_per_s: m.speed_m_per_s,
                    lat_acc_m_per_s2: 0.25 + ay,
                    steering_wheel_rad: (0.4 + turn).to_radians(),
                    ..Observation::default()
                },
                ..Sample::default()
            }
        })
        .collect();
    let a = sis_metrics(&m, &h).unwrap();
    let want = 0.3 * 9.806_65 / 0.08;
    assert!(
        (a.reference_amplitude_deg - want).abs() < 1e-6,
        "{} vs {want}",
        a.reference_amplitude_deg
    );
    assert!((a.lat_acc_gain_m_per_s2_per_deg - 0.08).abs() < 1e-9);
    // The mirror image (a right-hand ramp, offsets of the other sign) gives the same A.
    let mirror: Vec<Sample> = h
        .iter()
        .map(|s| {
            let mut s = *s;
            s.observation.lat_acc_m_per_s2 = -s.observation.lat_acc_m_per_s2;
            s.observation.steering_wheel_rad = -s.observation.steering_wheel_rad;
            s
        })
        .collect();
    let right = SlowlyIncreasingSteer {
        max_angle_rad: -m.max_angle_rad,
        ..m
    };
    let b = sis_metrics(&right, &mirror).unwrap();
    assert!((b.reference_amplitude_deg - want).abs() < 1e-6);
    // A record that never reaches the fit range's top (0.375 g = 3.68 m/s^2) is an error.
    let low: Vec<Sample> = h
        .iter()
        .map(|s| {
            let mut s = *s;
            s.observation.lat_acc_m_per_s2 *= 0.3;
            s
        })
        .collect();
    assert!(sis_metrics(&m, &low).is_err());
}

/// The synthetic slowly increasing steer of
/// [`reference_angle_allows_for_offsets_and_ignores_what_follows_the_limit`] without the
/// offsets: a_y = 0.08 m/s^2 per deg of steering-wheel angle, the wheel turning at 13.5 deg/s
/// from 0.5 s, sampled every 1 ms up to `end_s`.
fn sis_history(m: &SlowlyIncreasingSteer, end_s: f64) -> Vec<Sample> {
    let rate_deg = m.rate_rad_per_s.to_degrees();
    (0..=30_000)
        .map(|k| f64::from(k) * 1e-3)
        .take_while(|&t| t <= end_s + 1e-12)
        .map(|t| {
            let turn = rate_deg * (t - m.start_s).max(0.0);
            Sample {
                observation: Observation {
                    time_s: t,
                    lat_acc_m_per_s2: 0.08 * turn,
                    steering_wheel_rad: turn.to_radians(),
                    ..Observation::default()
                },
                ..Sample::default()
            }
        })
        .collect()
}

#[test]
fn a_slowly_increasing_steer_stopped_past_the_fit_range_gives_the_whole_runs_a() {
    // a_y = 0.08 deg^-1 delta reaches the fit range's top, 0.375 g = 3.677 m/s^2, at
    // delta = 45.97 deg, 0.5 + 45.97 / 13.5 = 3.905 s. A record stopped at 4 s holds the
    // whole rise and gives A = 0.3 g / 0.08 = 36.775 deg, as the whole 20.5 s record does; one
    // stopped at 3.5 s (0.3 g passed, 0.375 g not) does not suffice.
    let m = SlowlyIncreasingSteer::default();
    let want = 0.3 * 9.806_65 / 0.08;
    let whole = sis_history(&m, m.start_s + m.max_angle_rad / m.rate_rad_per_s);
    let short = sis_history(&m, 4.0);
    assert!(sis_record_suffices(&m, &short));
    let a = sis_metrics(&m, &short).unwrap();
    assert!((a.reference_amplitude_deg - want).abs() < 1e-6);
    assert_eq!(a, sis_metrics(&m, &whole).unwrap());
    assert!(!sis_record_suffices(&m, &sis_history(&m, 3.5)));
}

#[test]
fn the_slowly_increasing_steers_cut_allows_half_as_much_again_as_the_linear_cars_angle() {
    // The linear car: delta_sw = i_s (L / u^2 + K) a_y. At 80 km/h (u = 22.222 m/s) with
    // L = 2.7 m, i_s = 16, K = 0.002 rad/(m/s^2) and a_y = 0.375 g = 3.67749 m/s^2:
    // L / u^2 = 2.7 / 493.827 = 5.4675e-3, so delta_sw = 16 * 7.4675e-3 * 3.67749
    // = 0.439388 rad. 1.5 times that at 13.5 deg/s = 0.235619 rad/s takes 2.79723 s: the
    // cut ends at 0.5 + 2.79723 + 0.5 = 3.79723 s. A car as steep as that needs the whole
    // ramp.
    let m = SlowlyIncreasingSteer::default();
    let mut v = VehicleInfo {
        wheelbase_m: 2.7,
        steering_ratio: 16.0,
        mass_kg: 1500.0,
        wheel_radius_m: 0.3,
        drive_share: [0.5, 0.5, 0.0, 0.0],
        body_width_m: 1.8,
        body_length_m: 4.7,
        cg_to_front_m: 2.1,
        max_steering_wheel_rad: 540_f64.to_radians(),
        understeer_rad_per_m_s2: 0.002,
    };
    let want = 0.5 + 1.5 * 0.439_388 / 0.235_619 + 0.5;
    assert!(
        (m.metrics_duration_s(&v) - want).abs() < 1e-4,
        "{}",
        m.metrics_duration_s(&v)
    );
    v.understeer_rad_per_m_s2 = 1.0;
    assert!((m.metrics_duration_s(&v) - 20.5).abs() < 1e-12);
}

#[test]
fn a_sine_with_dwell_record_stopped_past_its_last_instant_gives_the_whole_runs_metrics() {
    // COS = 0.5 + 1 / 0.7 + 0.5 = 2.428571 s; the ratios read COS + 1.75 = 4.178571 s, the
    // displacement BOS + 1.07 (about 1.6 s): the cut ends 0.05 s past COS + 1.75, at
    // 4.228571 s. The yaw rate of `ratios_and_displacement_on_a_synthetic_history` (its
    // peak in the second lobe at 1.89 s) cut there gives the whole record's metrics; cut at
    // COS + 1.7 it does not cover the ratios' instant, and mirrored (no peak against the
    // first steer) no record suffices.
    let m = SineWithDwell {
        reference_amplitude_rad: 40_f64.to_radians(),
        ..SineWithDwell::default()
    };
    let run = m.series()[0];
    let cos = 0.5 + 1.0 / 0.7 + 0.5;
    assert!((m.metrics_duration_s(&run) - (cos + 1.75 + 0.05)).abs() < 1e-12);
    let history = |end_s: f64, sign: f64| -> Vec<Sample> {
        (0..=30_000)
            .map(|k| f64::from(k) * 1e-3)
            .take_while(|&t| t <= end_s + 1e-12)
            .map(|t| {
                let r = synthetic_yaw_rate(&m, cos, t);
                Sample {
                    observation: Observation {
                        time_s: t,
                        yaw_rate_rad_per_s: sign * r,
                        ..Observation::default()
                    },
                    ..Sample::default()
                }
            })
            .collect()
    };
    let short = history(m.metrics_duration_s(&run), 1.0);
    assert!(dwell_record_suffices(&m, &run, &short));
    // Each run of the series its record (the right-first runs the mirror image), whole and
    // cut.
    let records = |cut: bool| -> Vec<Vec<Sample>> {
        m.series()
            .iter()
            .map(|r| {
                let end = if cut {
                    m.metrics_duration_s(r)
                } else {
                    cos + m.after_cos_s
                };
                history(end, if r.left_first { 1.0 } else { -1.0 })
            })
            .collect()
    };
    let whole = sine_dwell_metrics(&m, &records(false)).unwrap();
    let cut = sine_dwell_metrics(&m, &records(true)).unwrap();
    assert_eq!(cut, whole);
    assert!((cut.runs[0].yaw_rate_ratio_1p75s - 0.4 * (-3.5_f64).exp()).abs() < 1e-5);
    assert!(!dwell_record_suffices(&m, &run, &history(cos + 1.7, 1.0)));
    assert!(!dwell_record_suffices(
        &m,
        &run,
        &history(cos + m.after_cos_s, -1.0)
    ));
}
