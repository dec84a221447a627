//! Parsing: the shipped files, units, and the errors of malformed or unsupported files.

use kandc_tyre::{Error, FileVersion, TyreSide, parse_tir};

use crate::{GENERIC, SEDAN, fixtures, input, parse};

#[test]
fn every_shipped_file_parses_and_evaluates_with_the_documented_signs() {
    for (name, text) in fixtures() {
        let f = parse(text);
        let t = f.tyre;
        assert_eq!(t.version, FileVersion::Pac2002, "{name}");
        assert_eq!(t.tyre_side, TyreSide::Left, "{name}");
        let fz = t.nominal_load_n;
        let at = |k: f64, a: f64, g: f64| t.evaluate(&input(fz, k, a, g)).unwrap().forces;
        let free = at(0.0, 0.0, 0.0);
        // Driving slip: forward force. Positive slip angle: force towards -y_W and an
        // aligning (positive) moment. Positive inclination (top towards -y_W): camber thrust
        // towards -y_W.
        assert!(
            at(0.05, 0.0, 0.0).fx_n > 0.0 && at(-0.05, 0.0, 0.0).fx_n < 0.0,
            "{name}"
        );
        let side = at(0.0, 2f64.to_radians(), 0.0);
        assert!(side.fy_n < 0.0 && side.mz_n_m > 0.0, "{name}: {side:?}");
        assert!(at(0.0, 0.0, 2f64.to_radians()).fy_n < free.fy_n, "{name}");
        assert!(t.cornering_stiffness(fz, 0.0) < 0.0, "{name}");
        assert!(t.longitudinal_slip_stiffness(fz) > 0.0, "{name}");
        assert!(t.camber_stiffness(fz) < 0.0, "{name}");
        // A grid over the validity ranges gives finite numbers everywhere.
        for fz in [t.limits.fz_min_n, 0.5 * fz, fz, 2.0 * fz, t.limits.fz_max_n] {
            for k in [-1.5, -0.2, 0.0, 0.1, 1.5] {
                for a in [-1.5, -0.3, 0.0, 0.05, 1.5] {
                    for g in [-0.26, 0.0, 0.1] {
                        let e = t.evaluate(&input(fz, k, a, g)).unwrap().forces;
                        for v in [e.fx_n, e.fy_n, e.mz_n_m, e.mx_n_m, e.my_n_m] {
                            assert!(v.is_finite(), "{name} at {fz} {k} {a} {g}: {e:?}");
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn absent_and_unused_keys_are_reported() {
    let sedan = parse(SEDAN);
    // The Sedan file has no combined-slip, Mx or My terms; the Generic file has all of them.
    for key in ["RBX1", "RBY1", "RVY1", "QSX1", "QSY1", "SSZ1"] {
        assert!(sedan.absent.contains(&key), "{key}");
    }
    assert!(parse(GENERIC).absent.is_empty());
    let unused: Vec<&str> = sedan.unused.iter().map(|u| u.key.as_str()).collect();
    assert!(unused.contains(&"VERTICAL_STIFFNESS") && unused.contains(&"MBELT"));
    let v = sedan
        .unused
        .iter()
        .find(|u| u.key == "VERTICAL_STIFFNESS")
        .unwrap();
    assert_eq!(
        (v.section, v.value.as_str(), v.line),
        ("VERTICAL", "280835.2941", 37)
    );
    assert_eq!(sedan.tables.len(), 1);
    assert_eq!(sedan.tables[0].rows.len(), 4);
    // Absent coefficients take the policy's defaults: 0, and 1 for a scaling factor.
    let g = parse(GENERIC).tyre.coefficients;
    assert!((g.lfzo - 0.580_904_846).abs() < 1e-15 && (g.rbx1 - 11.13).abs() < 1e-15);
    let s = sedan.tyre.coefficients;
    assert!(s.rbx1.abs() < f64::MIN_POSITIVE && (s.lxal - 1.0).abs() < f64::MIN_POSITIVE);
}

#[test]
fn units_are_converted_to_si() {
    // The Sedan file in mm, kN, degrees and km/h must give the same tyre.
    let text = SEDAN
        .replace("LENGTH                   ='meter'", "LENGTH = 'millimeter'")
        .replace("FORCE                    ='newton'", "FORCE = 'kilonewton'")
        .replace("ANGLE                    ='radian'", "ANGLE = 'degree'")
        .replace("TIME                     ='second'", "TIME = 'hour'")
        .replace("= 0.344  ", "= 344.0  ")
        .replace("= 4850  ", "= 4.85  ")
        .replace("= 225  ", "= 0.225  ")
        .replace("= 10125  ", "= 10.125  ")
        .replace("= 16.6  ", &format!("= {}  ", 16.6 * 3.6e6))
        .replace("= -1.5708  ", "= -90.0  ")
        .replace("= 1.5708  ", "= 90.0  ")
        .replace(
            "= -0.26181  ",
            &format!("= {}  ", (-0.26181f64).to_degrees()),
        )
        .replace("= 0.26181  ", &format!("= {}  ", 0.26181f64.to_degrees()));
    let si = parse(SEDAN).tyre;
    let other = parse(&text).tyre;
    let close = |a: f64, b: f64| assert!((a - b).abs() <= 1e-12 * b.abs(), "{a} vs {b}");
    close(other.unloaded_radius_m, 0.344);
    close(other.nominal_load_n, 4850.0);
    close(other.limits.fz_max_n, 10125.0);
    close(other.measurement_speed_m_per_s, 16.6);
    close(other.limits.slip_angle_max_rad, std::f64::consts::FRAC_PI_2);
    close(other.limits.camber_max_rad, si.limits.camber_max_rad);
    assert_eq!(other.coefficients, si.coefficients);
}

/// `text` with line `n` (1-based) replaced.
fn with_line(text: &str, n: usize, line: &str) -> String {
    text.lines()
        .enumerate()
        .map(|(i, l)| if i + 1 == n { line } else { l })
        .collect::<Vec<_>>()
        .join("\n")
}

fn line_of(text: &str, start: &str) -> usize {
    text.lines().position(|l| l.starts_with(start)).unwrap() + 1
}

#[test]
fn malformed_files_name_the_line_and_key() {
    let n = line_of(SEDAN, "PKY1 ");
    let cases = [
        (with_line(SEDAN, n, "PKY1 -21.92"), "no `=`"),
        (with_line(SEDAN, n, "PKY1 = -21.9x2"), "not a number"),
        (with_line(SEDAN, n, "[LATERAL_STUFF]"), "unknown section"),
        (with_line(SEDAN, n, "PKY1 = 'abc'"), "must be a number"),
        (with_line(SEDAN, n, "PCY1 = 1.2"), "given again"),
    ];
    for (text, what) in cases {
        let msg = parse_tir(&text).unwrap_err().to_string();
        assert!(msg.starts_with(&format!("line {n}: ")), "{msg}");
        assert!(msg.contains(what), "{msg}");
        assert!(
            msg.contains("PKY1") || msg.contains("LATERAL_STUFF") || msg.contains("PCY1"),
            "{msg}"
        );
    }
    // A truncated file: cut inside the PKY1 line, after its `=`, and inside a quote.
    let start = SEDAN.find("PKY1 ").unwrap();
    let cut = start + SEDAN[start..].find('=').unwrap() + 1;
    assert_eq!(
        parse_tir(&SEDAN[..cut]).unwrap_err(),
        Error::MissingValue {
            line: n,
            key: "PKY1".into()
        }
    );
    let cut = SEDAN.find("'LEFT'").unwrap() + 3;
    assert!(matches!(
        parse_tir(&SEDAN[..cut]).unwrap_err(),
        Error::UnterminatedString { ref key, .. } if key == "TYRESIDE"
    ));
    // A file cut before the lateral coefficients lacks a coefficient the curves need.
    let cut = SEDAN.find("[LATERAL_COEFFICIENTS]").unwrap();
    assert!(matches!(
        parse_tir(&SEDAN[..cut]).unwrap_err(),
        Error::RequiredKeyAbsent { key: "PCY1", .. }
    ));
}

#[test]
fn unsupported_versions_are_refused_with_the_supported_ones() {
    let n = line_of(SEDAN, "PROPERTY_FILE_FORMAT");
    for (line, key) in [
        ("PROPERTY_FILE_FORMAT     ='PAC94'", "PROPERTY_FILE_FORMAT"),
        ("FITTYP = 61", "FITTYP"),
        ("PROPERTY_FILE_FORMAT = 'MF-TYRE'", "PROPERTY_FILE_FORMAT"),
    ] {
        let msg = parse_tir(&with_line(SEDAN, n, line))
            .unwrap_err()
            .to_string();
        if key == "FITTYP" {
            // No PROPERTY_FILE_FORMAT left, FITTYP 61 (MF-Tyre 6.1).
            assert!(msg.contains("FITTYP = 61 is not supported"), "{msg}");
        } else {
            assert!(msg.starts_with(&format!("line {n}: {key}")), "{msg}");
        }
        assert!(
            msg.contains("PAC2002") && msg.contains("FITTYP = 6"),
            "{msg}"
        );
    }
    // MF-Tyre 5.2 by FITTYP is accepted.
    let mf52 = with_line(SEDAN, n, "PROPERTY_FILE_FORMAT = 'MF-TYRE'\nFITTYP = 6");
    assert_eq!(parse(&mf52).tyre.version, FileVersion::MfTyre52);
    // No version at all.
    assert!(matches!(
        parse_tir(&with_line(SEDAN, n, "")).unwrap_err(),
        Error::MissingVersion { .. }
    ));
}

#[test]
fn inputs_outside_the_ranges_are_clamped_and_reported() {
    let t = parse(SEDAN).tyre;
    let at_max = t.evaluate(&input(10_125.0, 0.1, 0.1, 0.0)).unwrap();
    let over = t.evaluate(&input(20_000.0, 0.1, 0.1, 0.0)).unwrap();
    assert!(!at_max.clamped.any());
    assert!(over.clamped.fz && !over.clamped.slip_ratio && !over.clamped.camber);
    assert_eq!(over.forces, at_max.forces);
    let cam = t.evaluate(&input(4850.0, 0.0, 0.0, 0.5)).unwrap();
    assert!(cam.clamped.camber && (cam.used.camber_rad - 0.26181).abs() < 1e-15);
    let slip = t.evaluate(&input(4850.0, 3.0, 0.0, 0.0)).unwrap();
    assert!(slip.clamped.slip_ratio && (slip.used.slip_ratio - 1.5).abs() < 1e-15);
    // Below the ranges (the file's FZMIN = 225, KPUMIN = -1.5, CAMMIN = -0.26181): the lower
    // bound, flagged; on a bound: unchanged, not flagged.
    let low = t.evaluate(&input(100.0, -2.0, 0.0, -0.4)).unwrap();
    assert_eq!(
        (low.used.fz_n, low.used.slip_ratio, low.used.camber_rad),
        (225.0, -1.5, -0.26181)
    );
    assert!(low.clamped.fz && low.clamped.slip_ratio && low.clamped.camber);
    assert!(!low.clamped.slip_angle);
    let on = t.evaluate(&input(225.0, -1.5, 0.0, -0.26181)).unwrap();
    assert!(!on.clamped.any());
    assert_eq!(
        on.forces,
        t.evaluate(&input(100.0, -1.5, 0.0, -0.26181))
            .unwrap()
            .forces
    );
    // Off the ground: no force; not a number: an error naming the input.
    assert_eq!(
        t.evaluate(&input(-1.0, 0.1, 0.1, 0.0)).unwrap().forces.fy_n,
        0.0
    );
    assert_eq!(
        t.evaluate(&input(4850.0, f64::NAN, 0.0, 0.0)).unwrap_err(),
        Error::NonFiniteInput { name: "slip_ratio" }
    );
    assert!(t.evaluate(&input(4850.0, 0.0, 1.6, 0.0)).is_err());
}

#[test]
fn the_other_side_is_the_mirror_image() {
    let t = parse(GENERIC).tyre;
    let i = input(30_000.0, 0.07, 0.04, 0.03);
    let mirror = input(30_000.0, 0.07, -0.04, -0.03);
    let right = t.evaluate_mounted(TyreSide::Right, &i).unwrap().forces;
    let left = t.evaluate(&mirror).unwrap().forces;
    assert_eq!(right.fx_n, left.fx_n);
    assert_eq!(right.my_n_m, left.my_n_m);
    assert_eq!(right.fy_n, -left.fy_n);
    assert_eq!(right.mz_n_m, -left.mz_n_m);
    assert_eq!(right.mx_n_m, -left.mx_n_m);
    assert_eq!(
        t.evaluate_mounted(TyreSide::Left, &i).unwrap(),
        t.evaluate(&i).unwrap()
    );
}
