//! Engineering constraints on a candidate design: each one a value, a limit and a margin, so
//! that the report can show how far every design is from every limit.
//!
//! # The list
//!
//! Per axle (front, rear), from the K&C the objectives do not see (signs of
//! [`kandc_kinematics::AxleKc`]; limits on magnitudes):
//!
//! - compliance factor `max(A, 1/A) <= A_max` ([`crate::problem`]);
//! - lateral-force camber compliance `|d gamma / d Fy|` (deg/kN), lateral-force toe (steer)
//!   compliance `|d delta / d Fy|` (deg/kN), braking toe compliance `|d toe / d Fx|`
//!   (deg/kN), aligning-torque steer `|d delta / d Mz|` (deg/(kN m));
//! - wheel-centre lateral and longitudinal compliance (mm/kN; the diagonal of the
//!   compliance crate's wheel-centre compliance matrix, the wheel on its spring);
//! - roll-centre height change from the original vehicle `|h - h_0|` (mm), and the roll
//!   centre below the centre of mass `h < h_cg` (a roll centre above it makes the body lean
//!   into the turn and jacks the car up);
//!
//! per bush (the worst of the load cases of [`crate::load_cases`], both sides of the axle):
//!
//! - rubber shear strain (combined, [`crate::load_cases::bush_strain`]) `<=` the compound's
//!   allowed strain;
//! - radial deflection `<=` a travel limit (mm).
//!
//! and, from the non-linear full-vehicle model ([`full_vehicle`]), no worse than the original:
//!
//! - maximum steady lateral acceleration on the ISO 4138 constant radius;
//! - the ISO 3888-2 lane change (cones struck, passed).
//!
//! A constraint kind is one variant of [`ConstraintKind`]; a new kind (e.g. a full-vehicle
//! manoeuvre check) adds a variant and its evaluation, and appears in every list, report
//! and in-loop violation without further change.
//!
//! # Failure
//!
//! A value that cannot be computed (an equilibrium that does not converge, an axle whose
//! compliance feedback diverges) is a violated constraint carrying its reason, never an
//! error of the study.

mod bushes;
pub mod full_vehicle;
mod kc;

use serde::{Deserialize, Serialize};

use kandc_bushing::RubberBush;
use kandc_compliance::coefficients::AxleModel;
use kandc_kinematics::VehicleKc;
use kandc_vehicle::{Chain, ComplianceKc, KcModel};

use crate::load_cases::{LoadCaseSettings, MassData};
use crate::problem::DEFAULT_MAX_COMPLIANCE_FACTOR;

/// Degrees per radian.
const DEG: f64 = 180.0 / std::f64::consts::PI;

/// The axle models a constraint evaluation needs for the bush load cases. The compliance
/// crate's [`ComplianceKc`] has them; a K&C source without suspension geometry (a test model,
/// measured rig data) returns `None`, and the bush constraints are then reported as not
/// computed.
pub trait AxleModels {
    /// The front and rear axle models, if this K&C source has them.
    fn axle_models(&self) -> Option<[&AxleModel; 2]>;
}

impl AxleModels for ComplianceKc {
    fn axle_models(&self) -> Option<[&AxleModel; 2]> {
        let (f, r) = self.axles();
        Some([f, r])
    }
}

/// Limits of the engineering constraints; `inf` turns a limit off.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ConstraintSettings {
    /// Which constraints are checked inside the optimisation (as a constraint violation in
    /// NSGA-II's constraint domination) besides the final Pareto set, where all are.
    pub in_loop: InLoopChecks,
    /// `A_max` of the compliance factor ([`crate::problem`]; > 1, `inf` for no limit). A
    /// study sets the optimisation's own limit (`g_1`) from it
    /// ([`crate::config::StudyConfig::settings`]), and the report checks the same value.
    pub max_compliance_factor: f64,
    /// Largest `|lateral-force camber compliance|`. Unit: deg/kN.
    pub max_camber_compliance_deg_per_kn: f64,
    /// Largest `|lateral-force toe (steer) compliance|`. Unit: deg/kN.
    pub max_toe_compliance_deg_per_kn: f64,
    /// Largest `|braking toe compliance|`. Unit: deg/kN.
    pub max_braking_toe_compliance_deg_per_kn: f64,
    /// Largest `|aligning-torque compliance steer|`. Unit: deg/(kN m).
    pub max_aligning_steer_deg_per_kn_m: f64,
    /// Largest wheel-centre lateral compliance. Unit: mm/kN.
    pub max_lateral_compliance_mm_per_kn: f64,
    /// Largest wheel-centre longitudinal compliance. Unit: mm/kN.
    pub max_longitudinal_compliance_mm_per_kn: f64,
    /// Largest change of an axle's roll-centre height from the original vehicle's. Unit: mm.
    pub max_roll_centre_change_mm: f64,
    /// Require each roll centre below the centre of mass.
    pub roll_centre_below_cg: bool,
    /// Largest combined rubber shear strain of a bush under the load cases (dimensionless).
    pub max_shear_strain: f64,
    /// Largest radial deflection of a bush under the load cases. Unit: mm.
    pub max_radial_deflection_mm: f64,
    /// The design load cases.
    pub load_cases: LoadCaseSettings,
    /// The full-vehicle checks ([`full_vehicle`]).
    pub full_vehicle: full_vehicle::FullVehicleChecks,
}

impl Default for ConstraintSettings {
    /// The defaults and their reasons are in the commented default study file
    /// ([`crate::config::DEFAULT_CONFIG_TOML`]).
    fn default() -> Self {
        Self {
            in_loop: InLoopChecks::Kc,
            max_compliance_factor: DEFAULT_MAX_COMPLIANCE_FACTOR,
            max_camber_compliance_deg_per_kn: 0.5,
            max_toe_compliance_deg_per_kn: 0.3,
            max_braking_toe_compliance_deg_per_kn: 0.5,
            max_aligning_steer_deg_per_kn_m: 4.0,
            max_lateral_compliance_mm_per_kn: 2.5,
            max_longitudinal_compliance_mm_per_kn: 8.0,
            max_roll_centre_change_mm: 50.0,
            roll_centre_below_cg: true,
            max_shear_strain: 1.0,
            max_radial_deflection_mm: 8.0,
            load_cases: LoadCaseSettings::default(),
            full_vehicle: full_vehicle::FullVehicleChecks::default(),
        }
    }
}

/// Which constraints the optimisation itself checks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum InLoopChecks {
    /// None: every constraint on the final Pareto set only.
    None,
    /// The windows on the K&C coefficients and the roll centres (from the K&C solve an
    /// evaluation makes anyway), not the wheel-centre compliance nor the bush load cases.
    #[default]
    Kc,
    /// Every constraint, the bush load cases (non-linear equilibria) included.
    All,
}

/// What a constraint checks (module doc).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ConstraintKind {
    /// The compliance factor of an axle.
    ComplianceFactor,
    /// A K&C coefficient window.
    KcWindow,
    /// Roll-centre height (change, or position under the centre of mass).
    RollCentre,
    /// Rubber shear strain of a bush under the load cases.
    BushStrain,
    /// Radial deflection of a bush under the load cases.
    BushDeflection,
    /// Maximum steady lateral acceleration of the full-vehicle model ([`full_vehicle`]).
    FullVehicleLatAcc,
    /// The full-vehicle model's lane change ([`full_vehicle`]).
    FullVehicleLaneChange,
}

/// One constraint of one design: `value <= limit` (or `>=` when `upper` is false).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ConstraintValue {
    /// What it checks.
    pub kind: ConstraintKind,
    /// E.g. `front camber compliance` or `lca_back shear strain`.
    pub name: String,
    /// Unit of `value`, `limit` and `margin`.
    pub unit: &'static str,
    /// The value; `None` when it could not be computed (see `reason`).
    pub value: Option<f64>,
    /// The limit.
    pub limit: f64,
    /// Whether `limit` is an upper bound.
    pub upper: bool,
    /// `limit - value` for an upper bound, `value - limit` for a lower one; >= 0 satisfied.
    /// `None` when the value is missing.
    pub margin: Option<f64>,
    /// Whether it holds (a missing value does not).
    pub satisfied: bool,
    /// Why the value is missing, or where the worst case is (e.g. `braking, right side`).
    pub note: Option<String>,
}

impl ConstraintValue {
    fn new(
        kind: ConstraintKind,
        name: String,
        unit: &'static str,
        value: Result<f64, String>,
        limit: f64,
        upper: bool,
    ) -> Self {
        let (value, note) = match value {
            Ok(v) if v.is_finite() => (Some(v), None),
            Ok(_) => (None, Some("the value is not finite".to_owned())),
            Err(reason) => (None, Some(reason)),
        };
        let margin = value.map(|v| if upper { limit - v } else { v - limit });
        Self {
            kind,
            name,
            unit,
            value,
            limit,
            upper,
            satisfied: margin.is_some_and(|m| m >= 0.0),
            margin,
            note,
        }
    }

    /// A design that could not be checked at all (e.g. not a valid bush): one violated
    /// constraint carrying the reason.
    #[must_use]
    pub fn missing(reason: String) -> Self {
        Self::new(
            ConstraintKind::KcWindow,
            "design check".to_owned(),
            "-",
            Err(reason),
            0.0,
            true,
        )
    }

    fn with_note(mut self, note: String) -> Self {
        if self.value.is_some() {
            self.note = Some(note);
        }
        self
    }

    /// The violation relative to the limit, `max(0, -margin) / |limit|` (1 for a missing
    /// value; 0 for a satisfied one), the measure NSGA-II's constraint domination sums.
    #[must_use]
    pub fn violation(&self) -> f64 {
        match self.margin {
            None => 1.0,
            Some(m) if m >= 0.0 => 0.0,
            Some(m) => {
                let scale = if self.limit.abs() > 0.0 {
                    self.limit.abs()
                } else {
                    1.0
                };
                -m / scale
            }
        }
    }
}

/// Every constraint of one design.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ConstraintReport {
    /// The constraints in the order of the module doc (enabled ones only).
    pub values: Vec<ConstraintValue>,
}

impl ConstraintReport {
    /// Whether every constraint holds.
    #[must_use]
    pub fn feasible(&self) -> bool {
        self.values.iter().all(|c| c.satisfied)
    }

    /// The summed relative violation ([`ConstraintValue::violation`]).
    #[must_use]
    pub fn total_violation(&self) -> f64 {
        self.values.iter().map(ConstraintValue::violation).sum()
    }

    /// The constraints that do not hold.
    pub fn violated(&self) -> impl Iterator<Item = &ConstraintValue> {
        self.values.iter().filter(|c| !c.satisfied)
    }
}

/// One design to check: its stiffness scale factors (the chain's order) and the rubber bush of
/// each of the vehicle's bushings (front then rear, in the chain's order of bushings; `None`
/// where a bushing is given by its stiffness only).
#[derive(Debug, Clone, PartialEq)]
pub struct Candidate {
    /// Scale factors, one per stiffness of the chain.
    pub scales: Vec<f64>,
    /// `(name, bush)` of every bushing, in the chain's order.
    pub bushes: Vec<(String, Option<RubberBush>)>,
}

/// The vehicle's mass data for the load cases.
#[must_use]
pub fn mass_data<M>(chain: &Chain<M>) -> MassData {
    let r = &chain.resolved;
    let v = &r.vehicle;
    MassData {
        mass_kg: r.total_mass_kg,
        cg_to_front_m: v.body.cg_to_front_axle_m,
        cg_to_rear_m: v.body.cg_to_rear_axle_m,
        cg_height_m: v.body.cg_height_m,
        track_m: [v.front.track_m(), v.rear.track_m()],
    }
}

/// Evaluate every enabled constraint of `candidate` (`original` the original vehicle's K&C,
/// for the roll-centre change; `settings.max_compliance_factor = inf` leaves the compliance
/// factor out).
pub fn evaluate_constraints<M: KcModel + AxleModels>(
    chain: &Chain<M>,
    settings: &ConstraintSettings,
    original: &VehicleKc,
    candidate: &Candidate,
) -> ConstraintReport {
    evaluate_some(chain, settings, original, candidate, true)
}

/// [`evaluate_constraints`] with the wheel-centre compliance and the bush load cases only
/// when `full` (without them, what the K&C solve of an evaluation gives: the windows on
/// [`kandc_kinematics::AxleKc`], the compliance factors and the roll centres).
pub fn evaluate_some<M: KcModel + AxleModels>(
    chain: &Chain<M>,
    settings: &ConstraintSettings,
    original: &VehicleKc,
    candidate: &Candidate,
    full: bool,
) -> ConstraintReport {
    let mut values = Vec::new();
    let kc = chain.model.coefficients(&candidate.scales);
    kc::kc_constraints(
        chain,
        settings,
        original,
        candidate,
        kc.as_ref(),
        full,
        &mut values,
    );
    if full
        && (settings.max_shear_strain.is_finite() || settings.max_radial_deflection_mm.is_finite())
    {
        bushes::bush_constraints(chain, settings, candidate, kc.as_ref().ok(), &mut values);
    }
    ConstraintReport { values }
}

/// The axles' names in constraint names.
const AXLES: [&str; 2] = ["front", "rear"];

/// The chain's scale vector as the two axles' rows `[x, y, z, rx, ry, rz]` per bushing.
pub(crate) fn split_scales<M: KcModel + AxleModels>(
    chain: &Chain<M>,
    scales: &[f64],
) -> (Vec<[f64; 6]>, Vec<[f64; 6]>) {
    let rows: Vec<[f64; 6]> = scales
        .chunks_exact(6)
        .map(|c| std::array::from_fn(|i| c[i]))
        .collect();
    let n_front = chain
        .stiffnesses()
        .iter()
        .filter(|s| s.axle == "front")
        .count()
        / 6;
    let (f, r) = rows.split_at(n_front.min(rows.len()));
    (f.to_vec(), r.to_vec())
}
