//! The study file (`study.toml`): variables, objectives, constraints, algorithm, budget and
//! seed of a study, parsed into a typed [`StudyConfig`] and turned into [`StudySettings`].
//!
//! [`DEFAULT_CONFIG_TOML`] is the commented default (what `kandc study config-default`
//! prints); every key is optional and an absent one takes its default, so a file holds only
//! what it changes. An unknown key, a wrong type or a value out of range is a
//! [`StudyError::Config`] naming the key's path (e.g. `algorithm.population`).

use serde::{Deserialize, Serialize};

use crate::constraints::ConstraintSettings;
use crate::error::StudyError;
use crate::optimisation::{AlgorithmKind, ObjectiveSense, OptimisationSettings};
use crate::problem::{DEFAULT_LOWER_BOUND, DEFAULT_UPPER_BOUND};
use crate::sensitivity::DEFAULT_SELECTED;
use crate::study::StudySettings;
use crate::variables::{
    BushParameter, DEFAULT_ENVELOPE_FRACTION, DEFAULT_MIN_WALL_MM, DEFAULT_SHEAR_MODULUS_MPA,
};

/// The commented default study file. Parsing it gives [`StudyConfig::default`] (tested).
pub const DEFAULT_CONFIG_TOML: &str = include_str!("study_default.toml");

/// A study file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct StudyConfig {
    /// Seed of the optimiser's random generator.
    pub seed: u64,
    /// Algorithm and budget.
    pub algorithm: AlgorithmConfig,
    /// Sense of each objective, or `off`.
    pub objectives: ObjectivesConfig,
    /// The design variables.
    pub variables: VariablesConfig,
    /// The engineering constraints.
    pub constraints: ConstraintSettings,
}

/// `[algorithm]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AlgorithmConfig {
    /// `nsga2` or `nsga3`.
    pub kind: AlgorithmKind,
    /// Population size.
    pub population: usize,
    /// Generations (the initial population counts as the first).
    pub generations: usize,
}

/// `[objectives]`: `min`, `max` or `off` for each of f1...f6.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
#[allow(missing_docs)]
pub struct ObjectivesConfig {
    pub f1: ObjectiveSense,
    pub f2: ObjectiveSense,
    pub f3: ObjectiveSense,
    pub f4: ObjectiveSense,
    pub f5: ObjectiveSense,
    pub f6: ObjectiveSense,
}

/// The kind of design variables.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum VariableKind {
    /// Rubber geometry and compound of whole bushes ([`crate::variables`]).
    #[default]
    Geometry,
    /// Scale factors on single stiffnesses.
    Scale,
}

/// `[variables]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct VariablesConfig {
    /// `geometry` or `scale`.
    pub kind: VariableKind,
    /// How many of the most influential stiffnesses choose the variables when `bushes`
    /// (geometry) or `stiffnesses` (scale) is empty: for geometry, the bushes they belong to.
    pub n_selected: usize,
    /// Geometry: the bushes to redesign (names of the vehicle file); empty: by sensitivity.
    pub bushes: Vec<String>,
    /// Geometry: which parameters vary.
    pub parameters: Vec<BushParameter>,
    /// Geometry: default envelope of each dimension, a fraction of the design value either
    /// way.
    pub envelope_fraction: f64,
    /// Geometry: the compound range. Unit: `MPa`.
    pub shear_modulus_mpa: [f64; 2],
    /// Geometry: minimum rubber wall `r2 − r1`. Unit: mm.
    pub min_wall_mm: f64,
    /// Geometry: envelopes of single bushes, replacing the default ranges they give.
    pub envelope: Vec<EnvelopeConfig>,
    /// Scale: the stiffnesses (`bushing.direction`); empty: by sensitivity.
    pub stiffnesses: Vec<String>,
    /// Scale: the range of every factor.
    pub scale_bounds: [f64; 2],
}

/// `[[variables.envelope]]`: the packaging envelope of one bush, in mm and `MPa`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EnvelopeConfig {
    /// The bush.
    pub bush: String,
    /// Range of `r1`. Unit: mm.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inner_radius_mm: Option<[f64; 2]>,
    /// Range of `r2`. Unit: mm.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub outer_radius_mm: Option<[f64; 2]>,
    /// Range of `L`. Unit: mm.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub length_mm: Option<[f64; 2]>,
    /// Range of `G`. Unit: `MPa`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shear_modulus_mpa: Option<[f64; 2]>,
}

impl Default for AlgorithmConfig {
    fn default() -> Self {
        let o = OptimisationSettings::default();
        Self {
            kind: o.algorithm,
            population: o.population,
            generations: o.generations,
        }
    }
}

impl Default for ObjectivesConfig {
    fn default() -> Self {
        let [f1, f2, f3, f4, f5, f6] = ObjectiveSense::PAPER;
        Self {
            f1,
            f2,
            f3,
            f4,
            f5,
            f6,
        }
    }
}

impl Default for VariablesConfig {
    fn default() -> Self {
        Self {
            kind: VariableKind::Geometry,
            n_selected: DEFAULT_SELECTED,
            bushes: Vec::new(),
            parameters: vec![
                BushParameter::OuterRadius,
                BushParameter::Length,
                BushParameter::ShearModulus,
            ],
            envelope_fraction: DEFAULT_ENVELOPE_FRACTION,
            shear_modulus_mpa: DEFAULT_SHEAR_MODULUS_MPA,
            min_wall_mm: DEFAULT_MIN_WALL_MM,
            envelope: Vec::new(),
            stiffnesses: Vec::new(),
            scale_bounds: [DEFAULT_LOWER_BOUND, DEFAULT_UPPER_BOUND],
        }
    }
}

impl Default for StudyConfig {
    fn default() -> Self {
        Self {
            seed: OptimisationSettings::default().seed,
            algorithm: AlgorithmConfig::default(),
            objectives: ObjectivesConfig::default(),
            variables: VariablesConfig::default(),
            constraints: ConstraintSettings::default(),
        }
    }
}

/// `path.key` (or `key` at the root, or `path` when it already ends in `key`).
fn join(path: &str, key: &str) -> String {
    if path.is_empty() || path == "." {
        key.to_owned()
    } else if path == key || path.ends_with(&format!(".{key}")) {
        path.to_owned()
    } else {
        format!("{path}.{key}")
    }
}

impl StudyConfig {
    /// Parse a study file: TOML syntax, then structure (an unknown key or a wrong type is a
    /// [`StudyError::Config`] naming the key's path), then [`StudyConfig::settings`]'s checks.
    pub fn parse(text: &str) -> Result<Self, StudyError> {
        let deserializer = toml::Deserializer::parse(text).map_err(|e| StudyError::Config {
            field: "(syntax)".to_owned(),
            message: e.message().trim().to_owned(),
        })?;
        let config: Self = serde_path_to_error::deserialize(deserializer).map_err(|e| {
            let path = e.path().to_string();
            let message = e.inner().message().trim().to_owned();
            // An unknown key: name it, not only its table.
            let field = message
                .strip_prefix("unknown field `")
                .and_then(|rest| rest.split('`').next())
                .map_or_else(|| path.clone(), |key| join(&path, key));
            StudyError::Config { field, message }
        })?;
        config.settings()?;
        Ok(config)
    }

    /// The file as TOML (what `study.toml` in the output folder holds: every key, so that
    /// the study reruns exactly).
    pub fn to_toml(&self) -> Result<String, StudyError> {
        toml::to_string(self).map_err(|e| StudyError::Config {
            field: "(whole file)".to_owned(),
            message: format!("cannot be written as toml: {e}"),
        })
    }

    /// The study file of `settings` (the inverse of [`StudyConfig::settings`]): what
    /// `study.toml` beside a study's results holds.
    #[must_use]
    pub fn from_settings(settings: &StudySettings) -> Self {
        let o = &settings.optimisation;
        let [f1, f2, f3, f4, f5, f6] = o.objectives;
        let mut variables = settings.variables.clone();
        variables.n_selected = settings.n_selected;
        variables.stiffnesses = settings.vars.clone().unwrap_or_default();
        variables.scale_bounds = [o.lower_bound, o.upper_bound];
        Self {
            seed: o.seed,
            algorithm: AlgorithmConfig {
                kind: o.algorithm,
                population: o.population,
                generations: o.generations,
            },
            objectives: ObjectivesConfig {
                f1,
                f2,
                f3,
                f4,
                f5,
                f6,
            },
            variables,
            constraints: ConstraintSettings {
                max_compliance_factor: o.max_compliance_factor,
                ..settings.constraints.clone()
            },
        }
    }

    /// The study settings this file gives, checked (each error naming the file's key).
    pub fn settings(&self) -> Result<StudySettings, StudyError> {
        let v = &self.variables;
        let optimisation = OptimisationSettings {
            population: self.algorithm.population,
            generations: self.algorithm.generations,
            seed: self.seed,
            lower_bound: v.scale_bounds[0],
            upper_bound: v.scale_bounds[1],
            max_compliance_factor: self.constraints.max_compliance_factor,
            objectives: [
                self.objectives.f1,
                self.objectives.f2,
                self.objectives.f3,
                self.objectives.f4,
                self.objectives.f5,
                self.objectives.f6,
            ],
            algorithm: self.algorithm.kind,
            ..OptimisationSettings::default()
        };
        optimisation.validate().map_err(|e| match e {
            StudyError::InvalidSetting {
                name,
                value,
                allowed,
            } => StudyError::Config {
                field: match name {
                    "population" | "generations" => format!("algorithm.{name}"),
                    "lower_bound" | "upper_bound" => "variables.scale_bounds".to_owned(),
                    "max_compliance_factor" => "constraints.max_compliance_factor".to_owned(),
                    other => other.to_owned(),
                },
                message: format!("{value} is invalid: {allowed}"),
            },
            other => other,
        })?;
        let bad = |field: &str, message: String| StudyError::Config {
            field: field.to_owned(),
            message,
        };
        if v.n_selected == 0 {
            return Err(bad("variables.n_selected", "0: at least 1".to_owned()));
        }
        if v.kind == VariableKind::Geometry && v.parameters.is_empty() {
            return Err(bad(
                "variables.parameters",
                "empty: at least one of inner_radius, outer_radius, length, shear_modulus"
                    .to_owned(),
            ));
        }
        if !(v.envelope_fraction.is_finite() && (0.0..1.0).contains(&v.envelope_fraction)) {
            return Err(bad(
                "variables.envelope_fraction",
                format!(
                    "{}: a fraction in [0, 1)",
                    kandc_vehicle::Num(v.envelope_fraction)
                ),
            ));
        }
        let [g_lo, g_hi] = v.shear_modulus_mpa;
        if !(g_lo.is_finite() && g_hi.is_finite() && g_lo > 0.0 && g_hi >= g_lo) {
            return Err(bad(
                "variables.shear_modulus_mpa",
                format!(
                    "[{}, {}]: a range 0 < lower <= upper, finite",
                    kandc_vehicle::Num(g_lo),
                    kandc_vehicle::Num(g_hi)
                ),
            ));
        }
        if !(v.min_wall_mm.is_finite() && v.min_wall_mm > 0.0) {
            return Err(bad(
                "variables.min_wall_mm",
                format!("{}: a finite value > 0", kandc_vehicle::Num(v.min_wall_mm)),
            ));
        }
        check_limits(&self.constraints)?;
        self.constraints.full_vehicle.validate()?;
        Ok(StudySettings {
            optimisation,
            n_selected: v.n_selected,
            vars: (!v.stiffnesses.is_empty()).then(|| v.stiffnesses.clone()),
            variables: v.clone(),
            constraints: self.constraints.clone(),
        })
    }
}

/// Every limit positive (or `inf`, off) and every load case positive.
fn check_limits(c: &ConstraintSettings) -> Result<(), StudyError> {
    let limits = [
        (
            "max_camber_compliance_deg_per_kn",
            c.max_camber_compliance_deg_per_kn,
        ),
        (
            "max_toe_compliance_deg_per_kn",
            c.max_toe_compliance_deg_per_kn,
        ),
        (
            "max_braking_toe_compliance_deg_per_kn",
            c.max_braking_toe_compliance_deg_per_kn,
        ),
        (
            "max_aligning_steer_deg_per_kn_m",
            c.max_aligning_steer_deg_per_kn_m,
        ),
        (
            "max_lateral_compliance_mm_per_kn",
            c.max_lateral_compliance_mm_per_kn,
        ),
        (
            "max_longitudinal_compliance_mm_per_kn",
            c.max_longitudinal_compliance_mm_per_kn,
        ),
        ("max_roll_centre_change_mm", c.max_roll_centre_change_mm),
        ("max_shear_strain", c.max_shear_strain),
        ("max_radial_deflection_mm", c.max_radial_deflection_mm),
    ];
    for (name, v) in limits {
        if v.is_nan() || v <= 0.0 {
            return Err(StudyError::Config {
                field: format!("constraints.{name}"),
                message: format!("{}: a limit > 0 (inf: off)", kandc_vehicle::Num(v)),
            });
        }
    }
    let l = &c.load_cases;
    for (name, v, min) in [
        ("cornering_g", l.cornering_g, 0.0),
        ("braking_g", l.braking_g, 0.0),
        ("acceleration_g", l.acceleration_g, 0.0),
        ("vertical_g", l.vertical_g, 1.0),
        ("max_jounce_mm", l.max_jounce_mm, 0.0),
    ] {
        if !(v.is_finite() && v > min) {
            return Err(StudyError::Config {
                field: format!("constraints.load_cases.{name}"),
                message: format!(
                    "{}: a finite value > {}",
                    kandc_vehicle::Num(v),
                    kandc_vehicle::Num(min)
                ),
            });
        }
    }
    Ok(())
}
