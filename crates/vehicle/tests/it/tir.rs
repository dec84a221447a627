//! A vehicle whose tyres are PAC2002 property files (`tyres.front_tir`, `tyres.rear_tir`):
//! the caller supplies the text, the derived stiffnesses are the file's, by hand.

use kandc_vehicle::{Axle, VehicleError, parse_vehicle, parse_vehicle_with_tyres};

const SEDAN: &str = include_str!("../../../../fixtures/vehicles/sedan.toml");
const TIR: &str = include_str!("../../../../fixtures/tyres/Sedan_Pac02Tire.tir");

/// The reference vehicle with its inline coefficients replaced by `front_tir`/`rear_tir`.
fn with_tir() -> String {
    let mut out = String::new();
    for line in SEDAN.lines() {
        let key = line.split('=').next().unwrap_or("").trim();
        if [
            "nominal_load_n",
            "pky1",
            "pky2",
            "pcy1",
            "pdy1",
            "pey1",
            "camber_stiffness_per_load",
        ]
        .contains(&key)
        {
            continue;
        }
        out.push_str(line);
        out.push('\n');
        if line.trim() == "[tyres]" {
            out.push_str("front_tir = \"tyres/Sedan_Pac02Tire.tir\"\n");
            out.push_str("rear_tir = \"tyres/Sedan_Pac02Tire.tir\"\n");
        }
    }
    out
}

#[test]
fn stiffnesses_are_the_tir_files_by_hand() {
    let mut asked = Vec::new();
    let v = parse_vehicle_with_tyres(&with_tir(), |p| {
        asked.push(p.to_owned());
        Ok(TIR.to_owned())
    })
    .unwrap();
    assert_eq!(
        asked,
        ["tyres/Sedan_Pac02Tire.tir"],
        "read once for both axles"
    );
    let r = v.resolve().unwrap();
    let fz = r.front_tyre.static_load_n;
    // The file: FNOMIN 4850, LFZO 0.81, PKY1 -21.92, PKY2 2.0012, PHY3 0.031415,
    // PVY3 -0.32931, PVY4 -0.69553, PDY1 1.0489, PDY2 -0.18033 (Pacejka 2012, 4.E1, 4.E2a,
    // 4.E23, 4.E25, 4.E27-4.E28), written out.
    let fz0p = 0.81 * 4850.0;
    let dfz = (fz - fz0p) / fz0p;
    let kya = -21.92 * fz0p * (2.0 * (fz / (2.0012 * fz0p)).atan()).sin();
    let kyg = kya * 0.031_415 + fz * (-0.32931 - 0.69553 * dfz);
    let t = &r.front_tyre;
    assert!((t.cornering_stiffness_n_per_rad + kya).abs() < 1e-9 * kya.abs());
    assert!((t.camber_stiffness_n_per_rad + kyg).abs() < 1e-9 * kyg.abs());
    let peak = (1.0489 - 0.18033 * dfz) * fz;
    assert!((t.peak_lateral_force_n - peak).abs() < 1e-9 * peak);
    assert!(t.cornering_stiffness_n_per_rad > 0.0 && t.camber_stiffness_n_per_rad > 0.0);
}

#[test]
fn tir_errors_name_the_key_and_the_line() {
    let text = with_tir();
    match parse_vehicle_with_tyres(&text, |_| Err("no such file".into())).unwrap_err() {
        VehicleError::TyreFileUnreadable { path, file, .. } => {
            assert_eq!(path, "tyres.front_tir");
            assert_eq!(file, "tyres/Sedan_Pac02Tire.tir");
        }
        other => panic!("{other:?}"),
    }
    let bad = TIR.replacen("PKY1                     = -21.92", "PKY1 = abc", 1);
    let line = bad
        .lines()
        .position(|l| l.starts_with("PKY1 = abc"))
        .unwrap()
        + 1;
    let e = parse_vehicle_with_tyres(&text, |_| Ok(bad.clone())).unwrap_err();
    let msg = e.to_string();
    assert!(matches!(e, VehicleError::TyreFile { .. }), "{e:?}");
    assert!(
        msg.contains("tyres.front_tir") && msg.contains(&format!("line {line}")),
        "{msg}"
    );
    // Without the texts the vehicle does not validate.
    let e = parse_vehicle(&text).unwrap_err();
    assert!(matches!(e, VehicleError::TyreFileNotRead { .. }), "{e:?}");
    // Inline coefficients beside two .tir files are refused; one axle inline needs them.
    let both = text.replacen("[tyres]\n", "[tyres]\npky2 = 2.0\n", 1);
    assert_eq!(parse_vehicle(&both).unwrap_err().path(), "tyres.pky2");
    let front_only = text.replacen("rear_tir = \"tyres/Sedan_Pac02Tire.tir\"\n", "", 1);
    assert!(matches!(
        parse_vehicle(&front_only).unwrap_err(),
        VehicleError::MissingField { .. }
    ));
}

#[test]
fn the_inline_tyre_is_unchanged() {
    // |PKY1| FNOMIN sin(2 atan(Fz/(PKY2 FNOMIN))) and camber_stiffness_per_load Fz, by hand.
    let r = parse_vehicle(SEDAN).unwrap().resolve().unwrap();
    for (t, axle) in [(&r.front_tyre, Axle::Front), (&r.rear_tyre, Axle::Rear)] {
        assert_eq!(t.axle, axle);
        let fz = t.static_load_n;
        let c = 21.92 * 4850.0 * (2.0 * (fz / (2.0012 * 4850.0)).atan()).sin();
        assert!((t.cornering_stiffness_n_per_rad - c).abs() < 1e-12 * c);
        assert!((t.camber_stiffness_n_per_rad - fz).abs() < 1e-12 * fz);
        assert!((t.peak_lateral_force_n - 1.0489 * fz).abs() < 1e-12 * fz);
    }
}
