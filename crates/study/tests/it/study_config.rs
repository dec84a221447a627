//! The study file: the commented default is the typed default, a file round-trips, and a bad
//! file is an error naming the key.

// Reason: values parsed from the file are exact.
#![allow(clippy::float_cmp)]

use kandc_study::StudyError;
use kandc_study::config::{DEFAULT_CONFIG_TOML, StudyConfig, VariableKind};
use kandc_study::constraints::InLoopChecks;
use kandc_study::constraints::full_vehicle::FullVehicleMode;
use kandc_study::optimisation::{AlgorithmKind, ObjectiveSense};
use kandc_study::study::StudySettings;

#[test]
fn the_commented_default_is_the_typed_default() {
    let parsed = StudyConfig::parse(DEFAULT_CONFIG_TOML).expect("the default parses");
    assert_eq!(parsed, StudyConfig::default());
    // And it gives the study's default settings.
    assert_eq!(parsed.settings().expect("valid"), StudySettings::default());
    // An empty file is the default too (every key optional).
    assert_eq!(
        StudyConfig::parse("").expect("empty parses"),
        StudyConfig::default()
    );
}

#[test]
fn a_study_file_round_trips_through_its_settings_and_toml() {
    let text = r#"
seed = 7
[algorithm]
kind = "nsga3"
population = 40
generations = 12
[objectives]
f2 = "off"
f5 = "max"
[variables]
kind = "geometry"
bushes = ["lca_back", "trailing_link"]
parameters = ["inner_radius", "outer_radius", "shear_modulus"]
min_wall_mm = 6.0
[[variables.envelope]]
bush = "lca_back"
outer_radius_mm = [36.0, 46.0]
[constraints]
in_loop = "all"
max_compliance_factor = 3.0
max_shear_strain = 0.8
[constraints.load_cases]
braking_g = 1.0
[constraints.full_vehicle]
mode = "loop"
lat_acc_tolerance = 0.02
min_lat_acc_g = 0.7
extra_cone_strikes = 1
max_checked = 8
"#;
    let c = StudyConfig::parse(text).expect("valid");
    assert_eq!(c.seed, 7);
    assert_eq!(c.algorithm.kind, AlgorithmKind::Nsga3);
    assert_eq!(c.objectives.f2, ObjectiveSense::Off);
    assert_eq!(c.objectives.f5, ObjectiveSense::Max);
    assert_eq!(c.constraints.in_loop, InLoopChecks::All);
    assert_eq!(c.constraints.load_cases.braking_g, 1.0);
    let fv = &c.constraints.full_vehicle;
    assert_eq!(fv.mode, FullVehicleMode::Loop);
    assert_eq!(
        (
            fv.lat_acc_tolerance,
            fv.min_lat_acc_g,
            fv.extra_cone_strikes
        ),
        (0.02, 0.7, 1)
    );
    assert!(fv.max_lat_acc && fv.lane_change && fv.max_checked == 8);
    assert_eq!(c.variables.envelope[0].outer_radius_mm, Some([36.0, 46.0]));
    // Settings and back: the same file.
    let s = c.settings().expect("valid");
    assert_eq!(s.optimisation.population, 40);
    assert_eq!(s.optimisation.max_compliance_factor, 3.0);
    assert_eq!(StudyConfig::from_settings(&s), c);
    // TOML and back: the same file.
    let written = c.to_toml().expect("writes");
    assert_eq!(StudyConfig::parse(&written).expect("reparses"), c);
}

/// The error's field for a bad file.
fn field_of(text: &str) -> String {
    match StudyConfig::parse(text) {
        Err(StudyError::Config { field, .. }) => field,
        other => panic!("expected a configuration error for {text:?}, got {other:?}"),
    }
}

#[test]
fn bad_files_name_the_field() {
    for (text, field) in [
        ("[algorithm]\npopulaton = 10\n", "algorithm.populaton"),
        ("sed = 1\n", "sed"),
        ("seed = \"one\"\n", "seed"),
        ("[algorithm]\nkind = \"nsga4\"\n", "algorithm.kind"),
        ("[algorithm]\npopulation = 2\n", "algorithm.population"),
        ("[algorithm]\ngenerations = 0\n", "algorithm.generations"),
        ("[objectives]\nf7 = \"min\"\n", "objectives.f7"),
        ("[objectives]\nf1 = \"up\"\n", "objectives.f1"),
        (
            "[objectives]\nf1 = \"off\"\nf2 = \"off\"\nf3 = \"off\"\nf4 = \"off\"\nf5 = \"off\"\nf6 = \"off\"\n",
            "objectives",
        ),
        ("[variables]\nkind = \"shape\"\n", "variables.kind"),
        ("[variables]\nparameters = []\n", "variables.parameters"),
        (
            "[variables]\nparameters = [\"width\"]\n",
            "variables.parameters[0]",
        ),
        (
            "[variables]\nshear_modulus_mpa = [1.5, 0.3]\n",
            "variables.shear_modulus_mpa",
        ),
        ("[variables]\nmin_wall_mm = 0.0\n", "variables.min_wall_mm"),
        (
            "[variables]\nscale_bounds = [0.0, 2.5]\n",
            "variables.scale_bounds",
        ),
        ("[variables]\nn_selected = 0\n", "variables.n_selected"),
        (
            "[constraints]\nmax_compliance_factor = 1.0\n",
            "constraints.max_compliance_factor",
        ),
        (
            "[constraints]\nmax_shear_strain = -1.0\n",
            "constraints.max_shear_strain",
        ),
        (
            "[constraints]\nin_loop = \"sometimes\"\n",
            "constraints.in_loop",
        ),
        (
            "[constraints.load_cases]\nvertical_g = 0.5\n",
            "constraints.load_cases.vertical_g",
        ),
        (
            "[constraints.load_cases]\nlateral_g = 1.0\n",
            "constraints.load_cases.lateral_g",
        ),
        (
            "[constraints.full_vehicle]\nlat_acc_tolerance = -0.01\n",
            "constraints.full_vehicle.lat_acc_tolerance",
        ),
        (
            "[constraints.full_vehicle]\nlat_acc_tolerance = 1.0\n",
            "constraints.full_vehicle.lat_acc_tolerance",
        ),
        (
            "[constraints.full_vehicle]\nmin_lat_acc_g = -0.5\n",
            "constraints.full_vehicle.min_lat_acc_g",
        ),
        (
            "[constraints.full_vehicle]\nmax_checked = 0\n",
            "constraints.full_vehicle.max_checked",
        ),
        (
            "[constraints.full_vehicle]\nmode = \"always\"\n",
            "constraints.full_vehicle.mode",
        ),
        (
            "[constraints.full_vehicle]\nextra_cone_strikes = -1\n",
            "constraints.full_vehicle.extra_cone_strikes",
        ),
    ] {
        assert_eq!(field_of(text), field, "{text:?}");
    }
}

#[test]
fn an_unknown_constraint_key_is_refused_and_named() {
    // The `[constraints]` table holds the compliance-factor limit beside the flattened
    // engineering limits: an unknown key there must still be refused, not ignored.
    let e = StudyConfig::parse("[constraints]\nmax_sheer_strain = 0.5\n").unwrap_err();
    let message = e.to_string();
    assert!(message.contains("max_sheer_strain"), "{message}");
    assert!(e.is_bad_input());
}

#[test]
fn the_scale_kind_keeps_the_named_stiffnesses() {
    let c = StudyConfig::parse(
        "[variables]\nkind = \"scale\"\nstiffnesses = [\"lca_back.z\"]\nscale_bounds = [0.3, 2.0]\n",
    )
    .expect("valid");
    assert_eq!(c.variables.kind, VariableKind::Scale);
    let s = c.settings().expect("valid");
    assert_eq!(s.vars.as_deref(), Some(&["lca_back.z".to_owned()][..]));
    assert_eq!(
        (s.optimisation.lower_bound, s.optimisation.upper_bound),
        (0.3, 2.0)
    );
}
