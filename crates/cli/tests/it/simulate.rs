//! `kandc simulate`: every manoeuvre on the embedded vehicle and on the same vehicle with
//! PAC2002 `.tir` tyres, the history's columns, the metrics' names, and physical checks
//! against kinematic identities of steady cornering.

use std::path::{Path, PathBuf};

use super::{kandc, kandc_ok};

const COLUMNS: &str = "time_s,speed_m_per_s,yaw_rate_deg_per_s,lat_acc_m_per_s2,sideslip_deg,\
roll_deg,pitch_deg,steering_wheel_deg,\
fl_fz_n,fl_slip_angle_deg,fl_slip_ratio,fl_toe_deg,fl_camber_deg,fl_travel_mm,\
fr_fz_n,fr_slip_angle_deg,fr_slip_ratio,fr_toe_deg,fr_camber_deg,fr_travel_mm,\
rl_fz_n,rl_slip_angle_deg,rl_slip_ratio,rl_toe_deg,rl_camber_deg,rl_travel_mm,\
rr_fz_n,rr_slip_angle_deg,rr_slip_ratio,rr_toe_deg,rr_camber_deg,rr_travel_mm";

/// The reference vehicle with the reference `.tir` tyres at both axles (the fixture whose
/// agreement with `sedan.toml` the vehicle crate's tests check).
fn tir_vehicle() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/vehicles/sedan-tir.toml")
}

/// The history's rows as numbers (header checked).
fn history(text: &str) -> Vec<Vec<f64>> {
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some(COLUMNS));
    lines
        .map(|l| {
            l.split(',')
                .map(|v| v.parse::<f64>().expect("a number"))
                .collect::<Vec<f64>>()
        })
        .inspect(|r| {
            assert_eq!(r.len(), 32);
            assert!(r.iter().all(|v| v.is_finite()));
        })
        .collect()
}

fn run(
    manoeuvre: &str,
    extra: &[&str],
    vehicle: Option<&Path>,
) -> (Vec<Vec<f64>>, serde_json::Value) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let mut args = vec![
        "simulate",
        "--manoeuvre",
        manoeuvre,
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let v;
    if let Some(p) = vehicle {
        v = p.to_str().unwrap().to_owned();
        args.extend_from_slice(&["--vehicle", &v]);
    }
    kandc_ok(&args);
    let h = history(&std::fs::read_to_string(out.join("history.csv")).unwrap());
    let m =
        serde_json::from_str(&std::fs::read_to_string(out.join("metrics.json")).unwrap()).unwrap();
    (h, m)
}

/// Every manoeuvre (the long ones shortened by their options) with its metrics' names.
fn every_manoeuvre(vehicle: Option<&Path>) {
    let cases: [(&str, &[&str], &[&str]); 6] = [
        (
            "step",
            &[],
            &[
                "yaw_rate",
                "lat_acc",
                "yaw_rate_gain_per_s",
                "roll_gradient_deg_per_g",
            ],
        ),
        ("sine", &["--cycles", "3"], &["frf"]),
        ("sweep", &["--duration-s", "10"], &["frf", "objectives"]),
        (
            "constant-radius",
            &["--lat-acc-g", "0.5"],
            &[
                "understeer_gradient_deg_per_g",
                "steering_wheel_gradient_deg_per_g",
                "roll_gradient_deg_per_g",
                "max_lat_acc_m_per_s2",
                "curves",
            ],
        ),
        (
            // Below the cars' limit on this course: at the default 80 km/h the sedan with its
            // `.tir` tyres spins, which ends the run as diverged (exit 1).
            "lane-change",
            &["--speed", "55"],
            &[
                "passed",
                "cone_strikes",
                "peak_yaw_rate_deg_per_s",
                "peak_lat_acc_m_per_s2",
            ],
        ),
        ("sine-dwell", &[], &["reference", "series"]),
    ];
    for (m, extra, names) in cases {
        let (h, metrics) = run(m, extra, vehicle);
        assert!(h.len() > 100, "{m}: {} rows", h.len());
        for n in names {
            assert!(
                metrics.get(n).is_some(),
                "{m}: metrics.json lacks {n}: {metrics}"
            );
        }
        if m == "sweep" {
            for f in ["f1", "f2", "f3", "f4", "f5", "f6"] {
                assert!(metrics["objectives"][f].is_number(), "sweep: {f}");
            }
        }
        if m == "sine-dwell" {
            assert!(metrics["reference"]["reference_amplitude_deg"].is_number());
            assert!(metrics["series"]["passed"].is_boolean());
            for f in [
                "yaw_rate_ratio_1s",
                "yaw_rate_ratio_1p75s",
                "lateral_displacement_1p07s_m",
            ] {
                assert!(
                    metrics["series"]["runs"][0][f].is_number(),
                    "sine-dwell: {f}"
                );
            }
        }
    }
}

#[test]
fn every_manoeuvre_runs_on_the_embedded_vehicle() {
    every_manoeuvre(None);
}

#[test]
fn every_manoeuvre_runs_on_a_vehicle_with_tir_tyres() {
    every_manoeuvre(Some(&tir_vehicle()));
}

/// In a steady turn the lateral velocity is constant, so the lateral acceleration of the
/// centre of mass is `a_y = dv/dt + u r = u r` (Gillespie, *Fundamentals of Vehicle
/// Dynamics*, 1992, eq. 6-3 with a constant sideslip). The step's last second is steady.
#[test]
fn step_steady_state_lateral_acceleration_is_speed_times_yaw_rate() {
    let (h, m) = run("step", &["--amplitude-deg", "15", "--speed", "90"], None);
    let last = h.last().unwrap();
    let (u, r_deg, ay) = (last[1], last[2], last[3]);
    let ur = u * r_deg.to_radians();
    assert!((ay - ur).abs() < 0.01 * ur.abs(), "a_y {ay} vs u r {ur}");
    // The steady state of metrics.json is the history's, in SI (rad/s).
    let r_ss = m["yaw_rate"]["steady_state"].as_f64().unwrap();
    assert!((r_ss - r_deg.to_radians()).abs() < 0.01 * r_ss.abs());
    // A left step: yaw rate, lateral acceleration and the steering wheel positive, the body
    // rolls out of the turn (positive roll: right side down), the outer (right) wheels load.
    assert!(r_deg > 0.0 && ay > 0.0 && last[7] > 0.0 && last[5] > 0.0);
    assert!(last[14] > last[8] && last[26] > last[20]);
}

/// On the constant-radius path the centripetal acceleration is `u^2 / R` (the driver holds the
/// circle, so every binned point of the curves lies on it).
#[test]
fn constant_radius_lateral_acceleration_is_speed_squared_over_radius() {
    let (_, m) = run(
        "constant-radius",
        &["--radius-m", "80", "--lat-acc-g", "0.5"],
        None,
    );
    let curves = m["curves"].as_array().unwrap();
    assert!(curves.len() > 10);
    for p in curves {
        let ay = p["lat_acc_m_per_s2"].as_f64().unwrap();
        let u = p["speed_m_per_s"].as_f64().unwrap();
        if ay > 1.0 {
            assert!(
                (ay - u * u / 80.0).abs() < 0.03 * ay,
                "a_y {ay} vs u^2/R {}",
                u * u / 80.0
            );
        }
    }
}

#[test]
fn without_out_the_history_goes_to_standard_output() {
    let out = kandc_ok(&["simulate", "--manoeuvre", "step", "--duration-s", "3"]);
    let h = history(&String::from_utf8(out.stdout).unwrap());
    // 3 s at the 10 ms control period, both ends.
    assert_eq!(h.len(), 301);
    assert!((h[300][0] - 3.0).abs() < 1e-9);
}

#[test]
fn lat_acc_g_finds_the_amplitude_of_that_steady_lateral_acceleration() {
    let (h, _) = run("step", &["--lat-acc-g", "0.3"], None);
    let ay = h.last().unwrap()[3];
    let want = 0.3 * 9.806_65;
    assert!((ay - want).abs() < 0.01 * want, "a_y {ay} vs {want}");
}

#[test]
fn bad_options_are_refused_naming_the_option() {
    for (args, needle) in [
        (vec!["--manoeuvre", "step", "--speed", "-10"], "--speed"),
        (
            vec!["--manoeuvre", "step", "--amplitude-deg", "0"],
            "--amplitude-deg",
        ),
        (
            vec!["--manoeuvre", "lane-change", "--freq-hz", "1"],
            "--freq-hz",
        ),
        (
            vec!["--manoeuvre", "step", "--lat-acc-g", "3"],
            "--lat-acc-g",
        ),
        (vec!["--manoeuvre", "sine", "--cycles", "0"], "--cycles"),
    ] {
        let mut a = vec!["simulate"];
        a.extend(args.iter().copied());
        let out = kandc(&a);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{a:?}: {err}");
        assert!(err.contains(needle), "{a:?}: {err}");
    }
}

#[test]
fn a_lateral_acceleration_beyond_the_car_is_refused_with_its_maximum() {
    let out = kandc(&["simulate", "--manoeuvre", "step", "--lat-acc-g", "1.5"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("--lat-acc-g 1.5") && err.contains("the most held in steady"),
        "{err}"
    );
}
