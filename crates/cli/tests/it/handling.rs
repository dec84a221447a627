//! End-to-end tests of the handling commands (`kandc objectives`, `kandc frf`, `kandc steady`,
//! `kandc sweep`, `kandc step`) on the reference sedan with its own K&C.

use crate::{kandc, kandc_ok};

use kandc_vehicle::{N_OBJECTIVES, vehicle_chain};

/// The reference vehicle file, read the way a user passes it (`--vehicle FILE`).
const SEDAN: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../fixtures/vehicles/sedan.toml"
);

fn stdout_of(args: &[&str]) -> String {
    String::from_utf8(kandc_ok(args).stdout).unwrap()
}

/// The CSV's rows as numbers under the named columns.
fn columns(csv: &str, names: &[&str]) -> Vec<Vec<f64>> {
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let idx: Vec<usize> = names
        .iter()
        .map(|n| header.iter().position(|h| h == n).unwrap())
        .collect();
    lines
        .map(|l| {
            let cells: Vec<&str> = l.split(',').collect();
            idx.iter().map(|&i| cells[i].parse().unwrap()).collect()
        })
        .collect()
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-12)
}

#[test]
fn objectives_are_the_study_chains_at_design() {
    // The optimisation's "original" row (Table 3) is the study chain's objectives at design
    // scales; the command must print the same numbers for the same file.
    let text = std::fs::read_to_string(SEDAN).unwrap();
    let chain = vehicle_chain(&text).unwrap();
    let expected = chain.objectives(&chain.design_scales()).unwrap();
    for args in [
        &["objectives", "--format", "json"][..],
        &["objectives", "--format", "json", "--vehicle", SEDAN][..],
    ] {
        let v: serde_json::Value = serde_json::from_str(&stdout_of(args)).unwrap();
        let rows = v["objectives"].as_array().unwrap();
        assert_eq!(rows.len(), N_OBJECTIVES);
        for (i, (row, want)) in rows.iter().zip(expected).enumerate() {
            assert_eq!(row["id"], format!("f{}", i + 1));
            let got = row["value"].as_f64().unwrap();
            assert!(close(got, want, 1e-12), "f{}: {got} vs {want}", i + 1);
        }
    }
}

#[test]
fn frf_at_zero_hz_is_the_steady_state_on_a_large_circle() {
    // Two routes to the linear steady-state gains at 100 km/h: the frequency response at
    // 0 Hz and a constant-radius turn with the linear tyres at 0.1 g, on the radius
    // R = V^2 / a_y that makes the speed 100 km/h. Yaw rate r = V / R.
    let v = 100.0 / 3.6;
    let ay = 0.1 * 9.806_65;
    let radius = v * v / ay;
    let frf = stdout_of(&["frf", "--speed", "100", "--freq", "0:0:1"]);
    let f = &columns(
        &frf,
        &[
            "freq_hz",
            "yaw_rate_gain_per_s",
            "roll_gain_deg_per_g",
            "sideslip_gain_deg_per_deg",
        ],
    )[0];
    assert!(f[0].abs() < 1e-12);
    let steady = stdout_of(&[
        "steady",
        "--tyre",
        "linear",
        "--radius",
        &format!("{radius}"),
        "--lat-acc",
        "0.1:0.1:1",
    ]);
    let s = &columns(
        &steady,
        &[
            "lat_acc_g",
            "steering_wheel_deg",
            "roll_deg",
            "sideslip_deg",
            "speed_kmh",
        ],
    )[0];
    assert!(close(s[4], 100.0, 1e-3), "speed {} km/h", s[4]);
    let yaw_rate_gain = (v / radius) / s[1].to_radians();
    assert!(
        close(f[1], yaw_rate_gain, 1e-3),
        "yaw rate gain {} vs {yaw_rate_gain}",
        f[1]
    );
    let roll_per_g = s[2] / s[0];
    assert!(
        close(f[2], roll_per_g, 1e-3),
        "roll {} vs {roll_per_g} deg/g",
        f[2]
    );
    let sideslip_gain = (s[3] / s[1]).abs();
    assert!(
        close(f[3], sideslip_gain, 1e-3),
        "sideslip {} vs {sideslip_gain}",
        f[3]
    );
}

#[test]
fn the_reference_sedan_understeers_on_the_100_m_circle() {
    // Steering-wheel angle rises with lateral acceleration above the Ackermann angle
    // i_s L / R (lateral acceleration 0) and roll grows with it (ISO 4138).
    let text = stdout_of(&["steady", "--radius", "100", "--lat-acc", "0:0.6:0.3"]);
    let rows = columns(&text, &["lat_acc_g", "steering_wheel_deg", "roll_deg"]);
    assert_eq!(rows.len(), 3);
    let v: toml::Value = toml::from_str(&std::fs::read_to_string(SEDAN).unwrap()).unwrap();
    let body = &v["body"];
    let l = body["cg_to_front_axle_m"].as_float().unwrap()
        + body["cg_to_rear_axle_m"].as_float().unwrap();
    let ratio = v["steering"]["ratio"].as_float().unwrap();
    let ackermann_deg = (ratio * l / 100.0).to_degrees();
    assert!(close(rows[0][1], ackermann_deg, 1e-9), "{rows:?}");
    assert!(
        rows[1][1] > rows[0][1] && rows[2][1] > rows[1][1],
        "{rows:?}"
    );
    assert!(rows[0][2].abs() < 1e-12 && rows[2][2] > rows[1][2] && rows[1][2] > 0.0);
}

#[test]
fn a_bad_vehicle_file_is_bad_input_for_every_handling_command() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.toml");
    std::fs::write(&bad, "schema_version = 1\n").unwrap();
    let bad = bad.to_str().unwrap();
    for cmd in ["frf", "objectives", "steady", "sweep", "step"] {
        let out = kandc(&[cmd, "--vehicle", bad]);
        assert_eq!(out.status.code(), Some(2), "kandc {cmd}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("vehicle file is not usable"), "{cmd}: {err}");
    }
}

#[test]
fn the_help_names_the_vehicles_own_kc() {
    for cmd in ["frf", "objectives", "steady", "sweep", "step"] {
        let help = stdout_of(&[cmd, "--help"]);
        assert!(help.contains("compliance solver"), "{cmd}: {help}");
        assert!(!help.contains("rigid"), "{cmd}: {help}");
    }
}

#[test]
fn an_option_value_out_of_range_is_bad_input_naming_option_value_and_range() {
    let dir = tempfile::tempdir().unwrap();
    let out_dir = dir.path().join("out");
    let o = out_dir.to_str().unwrap();
    // (command, option, value, the range the message states)
    for (cmd, option, value, range) in [
        ("frf", "--speed", "0", "0 < speed <= 500"),
        ("objectives", "--speed", "501", "0 < speed <= 500"),
        ("step", "--speed", "NaN", "0 < speed <= 500"),
        ("step", "--amplitude-deg", "0", "0 < |amplitude| <= 720 deg"),
        ("step", "--ramp-time", "-0.1", "0 < ramp time <= 5 s"),
        ("step", "--duration", "0.5", "1 <= duration <= 600 s"),
        (
            "sweep",
            "--amplitude-deg",
            "721",
            "0 < amplitude <= 720 deg",
        ),
        ("sweep", "--sweep-time", "5", "10 <= duration <= 3600 s"),
    ] {
        let out = kandc(&[cmd, option, value, "--out", o]);
        let what = format!("kandc {cmd} {option} {value}");
        assert_eq!(out.status.code(), Some(2), "{what}");
        let err = String::from_utf8_lossy(&out.stderr);
        // A value that is not a number is shown in words, never as "NaN".
        let shown = if value == "NaN" {
            "not a number"
        } else {
            value
        };
        assert!(
            err.contains(&format!("{option} {shown} is not allowed")) && err.contains(range),
            "{what}: {err}"
        );
        assert!(!out_dir.exists(), "{what} wrote {o}");
    }
}
