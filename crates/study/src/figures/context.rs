//! What a figure is built from: the vehicle (parsed and resolved once), its chain to the
//! handling model, the computing budgets, and the study run that Figs 22-41 share.

use std::sync::OnceLock;

use kandc_moea::Control;
use kandc_vehicle::{Chain, ComplianceKc, ResolvedVehicle, chain_of, resolve_vehicle};

use super::error::FigureError;
use crate::study::{StudyResult, StudySettings, run_study};

/// The reference vehicle file (`fixtures/vehicles/sedan.toml`), embedded.
pub const REFERENCE_VEHICLE_TOML: &str = include_str!("../../../../fixtures/vehicles/sedan.toml");

/// What figures are built from.
///
/// The vehicle file is parsed and resolved once, when the context is made; every figure reads
/// the resolved vehicle and its chain from here. The study run (sensitivity, optimisation,
/// chosen solution) behind Figs 22-41 and `fig_sensitivity` is computed the first time a
/// figure asks for it, with the default settings of `kandc study`, and then shared by every
/// figure of this context; [`FigureContext::with_study`] gives a context a run made elsewhere
/// (`kandc study` with its own settings).
#[derive(Debug)]
pub struct FigureContext {
    vehicle_toml: String,
    chain: Chain<ComplianceKc>,
    /// How finely curves are sampled.
    pub budget: Budget,
    study: OnceLock<StudyResult>,
}

/// A failure of the vehicle's chain as a figure error: a refused file is
/// [`FigureError::Vehicle`], a K&C model that cannot be built [`FigureError::Analysis`].
fn chain_error(e: kandc_vehicle::Error) -> FigureError {
    if e.is_bad_input() {
        FigureError::Vehicle {
            id: "vehicle".to_owned(),
            source: Box::new(e),
        }
    } else {
        FigureError::Analysis {
            id: "vehicle".to_owned(),
            stage: "the vehicle's K&C model".to_owned(),
            source: Box::new(e),
        }
    }
}

impl FigureContext {
    /// A context for a vehicle file's text, with the default budget. Fails with
    /// [`FigureError::Vehicle`] (the vehicle crate's error names the field) when the file is
    /// refused, with [`FigureError::Analysis`] when its K&C model cannot be built.
    pub fn new(vehicle_toml: &str) -> Result<Self, FigureError> {
        let resolved = resolve_vehicle(vehicle_toml).map_err(chain_error)?;
        Self::from_resolved(vehicle_toml, resolved)
    }

    /// A context for a vehicle the caller has already parsed and resolved (e.g. with its
    /// `.tir` tyres read, `kandc_vehicle::parse_vehicle_with_tyres`); `vehicle_toml` is its
    /// file's text, for the report.
    pub fn from_resolved(
        vehicle_toml: &str,
        resolved: ResolvedVehicle,
    ) -> Result<Self, FigureError> {
        let chain = chain_of(resolved).map_err(chain_error)?;
        Ok(Self {
            vehicle_toml: vehicle_toml.to_owned(),
            chain,
            budget: Budget::default(),
            study: OnceLock::new(),
        })
    }

    /// The embedded reference vehicle with the default budget: what `cargo xtask figures`
    /// and the committed `figures/` use.
    pub fn reference() -> Result<Self, FigureError> {
        Self::new(REFERENCE_VEHICLE_TOML)
    }

    /// This context with a study run already made (its figures then show that run).
    #[must_use]
    pub fn with_study(self, study: StudyResult) -> Self {
        let cell = OnceLock::new();
        // A fresh cell: setting it cannot fail.
        let _ = cell.set(study);
        Self {
            study: cell,
            ..self
        }
    }

    /// The vehicle file's text, as given.
    #[must_use]
    pub fn vehicle_toml(&self) -> &str {
        &self.vehicle_toml
    }

    /// The resolved vehicle.
    #[must_use]
    pub fn resolved(&self) -> &ResolvedVehicle {
        &self.chain.resolved
    }

    /// The vehicle's chain: K&C model, roll damping, objective settings.
    #[must_use]
    pub fn chain(&self) -> &Chain<ComplianceKc> {
        &self.chain
    }

    /// The study run of this context: the one given by [`FigureContext::with_study`], or else
    /// `kandc study`'s default settings on this vehicle, computed on first use. `id` names the
    /// figure that asked, for the error.
    pub fn study(&self, id: &str) -> Result<&StudyResult, FigureError> {
        if let Some(r) = self.study.get() {
            return Ok(r);
        }
        let r = run_study(&self.chain, &StudySettings::default(), &mut |_| {
            Control::Continue
        })
        .map_err(|e| FigureError::Analysis {
            id: id.to_owned(),
            stage: "the bushing study".to_owned(),
            source: Box::new(e),
        })?;
        // Another thread may have finished first with the same (deterministic) result.
        Ok(self.study.get_or_init(|| r))
    }
}

/// Computing budgets of the figures. `#[non_exhaustive]`: build one with `Budget::default()`
/// and set fields.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub struct Budget {
    /// Samples per curve (at least 2). Default 21: a point every 5 % of the range.
    pub curve_points: usize,
}

impl Default for Budget {
    fn default() -> Self {
        Self { curve_points: 21 }
    }
}

impl Budget {
    /// Check every field's range.
    pub fn validate(&self) -> Result<(), FigureError> {
        if !(2..=100_000).contains(&self.curve_points) {
            return Err(FigureError::BadBudget {
                name: "curve_points",
                value: self.curve_points,
                allowed: "2 to 100000",
            });
        }
        Ok(())
    }
}
