//! End to end: `kandc tyre` on the PAC2002 fixture against values computed by hand from the
//! file's coefficients, and its refusal of bad files and options (exit 2, line and key named).

use crate::{kandc, kandc_ok};

fn fixture(name: &str) -> String {
    format!("{}/../../fixtures/tyres/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn rows(out: &std::process::Output) -> Vec<serde_json::Value> {
    serde_json::from_slice::<Vec<serde_json::Value>>(&out.stdout).unwrap()
}

fn close(got: f64, want: f64, rel: f64) {
    assert!((got - want).abs() <= rel * want.abs(), "{got} vs {want}");
}

// Reason: the coefficients are copied from the file digit for digit, as written there.
#[allow(clippy::unreadable_literal)]
#[test]
fn lateral_force_at_two_degrees_matches_the_hand_computed_magic_formula() {
    let sedan = fixture("Sedan_Pac02Tire.tir");
    let out = kandc_ok(&[
        "tyre",
        "--tir",
        &sedan,
        "--slip-angle-deg",
        "2",
        "--format",
        "json",
    ]);
    let r = rows(&out);
    assert_eq!(r.len(), 1);
    // Sedan file, Fz = FNOMIN = 4850 N, LFZO = 0.81, κ = γ = 0 (pure side slip, no combined
    // terms in the file): Fy = Dy sin(Cy atan(By αy - Ey (By αy - atan(By αy)))) + SVy with
    // αy = tan 2° + SHy, written out from the file's numbers.
    let fz: f64 = 4850.0;
    let fz0 = 0.81 * fz;
    let dfz = (fz - fz0) / fz0;
    let kya = -21.92 * fz0 * (2.0 * (fz / (2.0012 * fz0)).atan()).sin();
    let shy = 0.0026747 + 8.9094e-5 * dfz;
    let svy = fz * (0.037318 - 0.010049 * dfz);
    let ay = 2f64.to_radians().tan() + shy;
    let cy = 1.3507;
    let dy = (1.0489 - 0.18033 * dfz) * fz;
    let ey = (-0.0074722 - 0.0063208 * dfz) * (1.0 - (-9.9935) * ay.signum());
    let by = kya / (cy * dy);
    let fy = dy * (cy * (by * ay - ey * (by * ay - (by * ay).atan())).atan()).sin() + svy;
    close(r[0]["fy_n"].as_f64().unwrap(), fy, 1e-9);
    assert_eq!(r[0]["fz_n"].as_f64(), Some(4850.0));
    // The file has no QSX/QSY terms: Mx = My = 0; and it lacks them, said once on stderr.
    assert_eq!(r[0]["mx_nm"].as_f64(), Some(0.0));
    assert_eq!(r[0]["my_nm"].as_f64(), Some(0.0));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.matches("keys absent").count(), 1, "{err}");
    assert!(
        err.contains("RBX1") && err.contains("VERTICAL_STIFFNESS"),
        "{err}"
    );
}

#[test]
fn the_summary_gives_the_cornering_stiffness_by_hand() {
    let sedan = fixture("Sedan_Pac02Tire.tir");
    let out = kandc_ok(&["tyre", "--tir", &sedan, "--summary", "--format", "json"]);
    let r = rows(&out);
    assert_eq!(r.len(), 3);
    for (row, f) in r.iter().zip([0.5, 1.0, 1.5]) {
        let fz: f64 = f * 4850.0;
        let fz0 = 0.81 * 4850.0;
        // Kyα = PKY1 Fz0' sin(2 atan(Fz / (PKY2 Fz0'))).
        let kya = -21.92 * fz0 * (2.0 * (fz / (2.0012 * fz0)).atan()).sin();
        close(
            row["cornering_stiffness_n_per_rad"].as_f64().unwrap(),
            kya,
            1e-12,
        );
        close(row["fz_n"].as_f64().unwrap(), fz, 1e-15);
        for key in [
            "longitudinal_slip_stiffness_n",
            "mu_x",
            "mu_y",
            "sigma_alpha_m",
            "sigma_kappa_m",
        ] {
            assert!(row[key].as_f64().unwrap() > 0.0, "{key}");
        }
    }
}

#[test]
fn two_ranges_give_the_combined_slip_grid_in_csv() {
    let generic = fixture("Generic_Pac02Tire.tir");
    let out = kandc_ok(&[
        "tyre",
        "--tir",
        &generic,
        "--slip-angle-deg",
        "-4:4:2",
        "--slip-ratio",
        "0:0.1:0.05",
    ]);
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(
        lines[0],
        "slip_angle_deg,slip_ratio,fz_n,camber_deg,fx_n,fy_n,mz_nm,mx_nm,my_nm"
    );
    assert_eq!(lines.len(), 1 + 5 * 3);
    assert!(
        lines[1].starts_with("-4.000000,0.000000,35000.000000,0.000000,"),
        "{}",
        lines[1]
    );
    // A load above FZMAX is clamped and said once.
    let out = kandc_ok(&[
        "tyre",
        "--tir",
        &generic,
        "--fz",
        "1e6",
        "--slip-ratio",
        "0:0.1:0.05",
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.matches("clamped").count(), 1, "{err}");
    assert!(err.contains("FZMAX"), "{err}");
}

#[test]
fn bad_files_and_options_exit_2_naming_line_and_key() {
    let dir = tempfile::tempdir().unwrap();
    let sedan = std::fs::read_to_string(fixture("Sedan_Pac02Tire.tir")).unwrap();
    let n = sedan.lines().position(|l| l.starts_with("PKY1 ")).unwrap() + 1;
    let edit = |line: &str| {
        sedan
            .lines()
            .enumerate()
            .map(|(i, l)| if i + 1 == n { line } else { l })
            .collect::<Vec<_>>()
            .join("\n")
    };
    for (name, text, want) in [
        (
            "no-equals.tir",
            edit("PKY1 -21.92"),
            format!("line {n}: `PKY1 -21.92`"),
        ),
        (
            "not-a-number.tir",
            edit("PKY1 = abc"),
            format!("line {n}: key PKY1"),
        ),
        (
            "unknown-section.tir",
            edit("[LATERAL]"),
            format!("line {n}: unknown section [LATERAL]"),
        ),
        (
            "truncated.tir",
            edit("PKY1 ="),
            format!("line {n}: key PKY1 has no value"),
        ),
        (
            "mf61.tir",
            sedan.replace("PROPERTY_FILE_FORMAT     ='PAC2002'", "FITTYP = 61"),
            "FITTYP = 61 is not supported".to_owned(),
        ),
    ] {
        let path = dir.path().join(name);
        std::fs::write(&path, text).unwrap();
        let out = kandc(&["tyre", "--tir", path.to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(2), "{name}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(&want), "{name}: {err}");
        assert!(out.stdout.is_empty(), "{name}");
    }
    let sedan_path = fixture("Sedan_Pac02Tire.tir");
    for args in [
        vec!["--slip-angle-deg", "5:1:1"],
        vec!["--slip-angle-deg", "95"],
        vec!["--slip-ratio", "x"],
        vec!["--fz", "-10"],
        vec!["--camber-deg", "nan"],
    ] {
        let mut all = vec!["tyre", "--tir", &sedan_path];
        all.extend(args.iter());
        let out = kandc(&all);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(args[0]), "{args:?}: {err}");
    }
    let out = kandc(&["tyre", "--tir", "/nonexistent/x.tir"]);
    assert_eq!(out.status.code(), Some(2));
}
