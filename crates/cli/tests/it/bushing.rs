//! End to end: `kandc bushing` against closed-form values and its refusal of bad values.

use crate::kandc;
use std::f64::consts::PI;

fn json(r1: f64, r2: f64, l: f64, g: f64) -> serde_json::Map<String, serde_json::Value> {
    let args = [
        "bushing".to_owned(),
        "--inner-radius".to_owned(),
        r1.to_string(),
        "--outer-radius".to_owned(),
        r2.to_string(),
        "--length".to_owned(),
        l.to_string(),
        "--shear-modulus".to_owned(),
        g.to_string(),
        "--format".to_owned(),
        "json".to_owned(),
    ];
    let out = kandc(&args.iter().map(String::as_str).collect::<Vec<_>>());
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn close(got: f64, want: f64, rel: f64) {
    assert!(
        (got - want).abs() <= rel * want.abs(),
        "{got} vs {want} (rel {rel})"
    );
}

#[test]
fn json_has_the_four_keys_and_the_exact_torsional_stiffness() {
    let (r1, r2, l, g) = (0.012, 0.030, 0.060, 0.9e6);
    let k = json(r1, r2, l, g);
    let mut keys: Vec<&str> = k.keys().map(String::as_str).collect();
    keys.sort_unstable();
    assert_eq!(
        keys,
        [
            "axial_n_per_m",
            "conical_nm_per_rad",
            "radial_n_per_m",
            "torsional_nm_per_rad"
        ]
    );
    // Exact torsion of a bonded bush (Adkins & Gent 1954): 4 pi G L r1^2 r2^2 / (r2^2 - r1^2).
    let k_t = 4.0 * PI * g * l * r1 * r1 * r2 * r2 / (r2 * r2 - r1 * r1);
    close(k["torsional_nm_per_rad"].as_f64().unwrap(), k_t, 1e-12);
    for key in ["radial_n_per_m", "axial_n_per_m", "conical_nm_per_rad"] {
        assert!(k[key].as_f64().unwrap() > 0.0, "{key}");
    }
}

#[test]
fn a_long_bush_reaches_the_plane_strain_limits() {
    // L / r1 = 500: end effects vanish. Long-bush limits (Adkins & Gent 1954; Gent,
    // Engineering with Rubber, ch. 8): axial 2 pi G L / ln(rho), radial
    // 4 pi G L / (ln(rho) - (rho^2 - 1) / (rho^2 + 1)), rho = r2 / r1.
    let (r1, r2, l, g) = (0.012_f64, 0.030_f64, 6.0, 0.9e6);
    let rho = r2 / r1;
    let k = json(r1, r2, l, g);
    close(
        k["axial_n_per_m"].as_f64().unwrap(),
        2.0 * PI * g * l / rho.ln(),
        1e-3,
    );
    let radial = 4.0 * PI * g * l / (rho.ln() - (rho * rho - 1.0) / (rho * rho + 1.0));
    close(k["radial_n_per_m"].as_f64().unwrap(), radial, 1e-2);
}

#[test]
fn text_output_is_a_table() {
    let out = kandc(&[
        "bushing",
        "--inner-radius",
        "0.012",
        "--outer-radius",
        "0.03",
        "--length",
        "0.06",
        "--shear-modulus",
        "0.9e6",
    ]);
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8(out.stdout).unwrap();
    for word in ["radial", "axial", "torsional", "conical", "N/m", "N m/rad"] {
        assert!(text.contains(word), "{word} missing in {text}");
    }
}

#[test]
fn bad_values_exit_2_with_a_clear_message() {
    let cases: [(&[&str; 4], &str); 5] = [
        (
            &["0.012", "0.01", "0.06", "0.9e6"],
            "outer radius 0.01 m must exceed inner radius 0.012 m",
        ),
        (
            &["0.012", "0.03", "-0.06", "0.9e6"],
            "--length -0.06 m is not allowed",
        ),
        (
            &["0", "0.03", "0.06", "0.9e6"],
            "--inner-radius 0 m is not allowed",
        ),
        (
            &["0.012", "0.03", "0.06", "nan"],
            "--shear-modulus not a number Pa is not allowed",
        ),
        (
            &["0.012", "0.012000001", "0.06", "0.9e6"],
            "outer radius 0.012000001 m must exceed inner radius 0.012 m",
        ),
    ];
    for (values, message) in cases {
        let out = kandc(&[
            "bushing",
            "--inner-radius",
            values[0],
            "--outer-radius",
            values[1],
            "--length",
            values[2],
            "--shear-modulus",
            values[3],
        ]);
        let stderr = String::from_utf8(out.stderr).unwrap();
        assert_eq!(out.status.code(), Some(2), "{values:?}: {stderr}");
        assert!(out.stdout.is_empty());
        assert!(stderr.contains(message), "{values:?}: {stderr}");
    }
}
