//! A vehicle whose tyres are PAC2002 property files (`tyres.front_tir`, `tyres.rear_tir`):
//! the fixture `fixtures/vehicles/sedan-tir.toml` is the reference sedan with only its tyres
//! changed (checked here field by field), the caller supplies the `.tir` text, the derived
//! stiffnesses are the file's, by hand.

use std::path::{Path, PathBuf};

use kandc_vehicle::{
    Axle, TirFiles, Tyres, Vehicle, VehicleError, parse_vehicle, parse_vehicle_with_tyres,
};

const SEDAN: &str = include_str!("../../../../fixtures/vehicles/sedan.toml");
const SEDAN_TIR: &str = include_str!("../../../../fixtures/vehicles/sedan-tir.toml");
const TIR: &str = include_str!("../../../../fixtures/tyres/Sedan_Pac02Tire.tir");
/// The `.tir` file as `sedan-tir.toml` names it, relative to its folder.
const TIR_IN_VEHICLE: &str = "../tyres/Sedan_Pac02Tire.tir";

/// The folder of the vehicle fixtures.
fn vehicles() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/vehicles")
}

/// `sedan-tir.toml` read from disk with its `.tir` files read relative to its folder, as
/// `kandc --vehicle` reads them; returns the vehicle and the files asked for.
fn sedan_tir_from_disk() -> (Vehicle, Vec<String>) {
    let folder = vehicles();
    let text = std::fs::read_to_string(folder.join("sedan-tir.toml")).unwrap();
    let mut asked = Vec::new();
    let v = parse_vehicle_with_tyres(&text, |file| {
        asked.push(file.to_owned());
        std::fs::read_to_string(folder.join(file)).map_err(|e| e.to_string())
    })
    .unwrap();
    (v, asked)
}

/// Drift check of the fixture: its `.tir` path resolves beside it to the shipped
/// `fixtures/tyres/Sedan_Pac02Tire.tir` at both axles, it has no inline coefficients, and
/// every other field equals the reference sedan's.
#[test]
fn the_tir_fixture_is_the_reference_sedan_with_only_its_tyres_changed() {
    let (v, asked) = sedan_tir_from_disk();
    assert_eq!(asked, [TIR_IN_VEHICLE], "read once for both axles");
    let sedan = parse_vehicle(SEDAN).unwrap();
    let tir = Box::new(kandc_tyre::parse_tir(TIR).unwrap());
    let expected_tyres = Tyres {
        front_tir: Some(TIR_IN_VEHICLE.into()),
        rear_tir: Some(TIR_IN_VEHICLE.into()),
        nominal_load_n: None,
        pky1: None,
        pky2: None,
        pcy1: None,
        pdy1: None,
        pey1: None,
        camber_stiffness_per_load: None,
        tir_files: TirFiles {
            front: Some(tir.clone()),
            rear: Some(tir),
        },
        ..sedan.tyres.clone()
    };
    assert_eq!(v.tyres, expected_tyres);
    assert_eq!(v.schema_version, sedan.schema_version);
    assert_eq!(v.name, sedan.name);
    assert_eq!(v.body, sedan.body);
    assert_eq!(v.steering, sedan.steering);
    assert_eq!(v.test, sedan.test);
    assert_eq!(v.front, sedan.front, "[front]");
    assert_eq!(v.rear, sedan.rear, "[rear]");
    // Every field, including any a later schema adds.
    let mut rest = v.clone();
    rest.tyres = sedan.tyres.clone();
    assert_eq!(rest, sedan);
    v.resolve().unwrap();
}

#[test]
fn stiffnesses_are_the_tir_files_by_hand() {
    let mut asked = Vec::new();
    let v = parse_vehicle_with_tyres(SEDAN_TIR, |p| {
        asked.push(p.to_owned());
        Ok(TIR.to_owned())
    })
    .unwrap();
    assert_eq!(asked, [TIR_IN_VEHICLE], "read once for both axles");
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
    let text = SEDAN_TIR;
    match parse_vehicle_with_tyres(text, |_| Err("no such file".into())).unwrap_err() {
        VehicleError::TyreFileUnreadable { path, file, .. } => {
            assert_eq!(path, "tyres.front_tir");
            assert_eq!(file, TIR_IN_VEHICLE);
        }
        other => panic!("{other:?}"),
    }
    let bad = TIR.replacen("PKY1                     = -21.92", "PKY1 = abc", 1);
    let line = bad
        .lines()
        .position(|l| l.starts_with("PKY1 = abc"))
        .unwrap()
        + 1;
    let e = parse_vehicle_with_tyres(text, |_| Ok(bad.clone())).unwrap_err();
    let msg = e.to_string();
    assert!(matches!(e, VehicleError::TyreFile { .. }), "{e:?}");
    assert!(
        msg.contains("tyres.front_tir") && msg.contains(&format!("line {line}")),
        "{msg}"
    );
    // Without the texts the vehicle does not validate.
    let e = parse_vehicle(text).unwrap_err();
    assert!(matches!(e, VehicleError::TyreFileNotRead { .. }), "{e:?}");
    // Inline coefficients beside two .tir files are refused; one axle inline needs them.
    let both = text.replacen("[tyres]\n", "[tyres]\npky2 = 2.0\n", 1);
    assert_eq!(parse_vehicle(&both).unwrap_err().path(), "tyres.pky2");
    let front_only = text.replacen(&format!("rear_tir = \"{TIR_IN_VEHICLE}\"\n"), "", 1);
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
