//! The whole chain from bushing stiffness scale factors to the six objectives:
//! scales -> K&C coefficients ([`KcModel`]) -> handling parameters ([`crate::params`]) ->
//! f1...f6 (`kandc_handling3dof::objectives`).

use kandc_handling3dof::VehicleParams;
use kandc_handling3dof::objectives::{ObjectiveSettings, objectives_with};
use kandc_kinematics::VehicleKc;

use crate::ResolvedVehicle;
use crate::error::Error;
use crate::kc::{KcModel, StiffnessId};
use crate::params::{RollDamping, handling_params_from_kc};

/// Number of objectives, f1...f6.
pub const N_OBJECTIVES: usize = 6;

/// The chain of one vehicle: its resolved data, its K&C source and the roll damping.
#[derive(Debug, Clone)]
pub struct Chain<M> {
    /// The vehicle.
    pub resolved: ResolvedVehicle,
    /// Its K&C coefficients as a function of the bushing stiffnesses.
    pub model: M,
    /// Roll damping of both axles (dampers; independent of the bushings).
    pub damping: RollDamping,
    /// Where the objectives are evaluated (0.5 Hz, peak search 0-3 Hz by default).
    pub settings: ObjectiveSettings,
}

impl<M: KcModel> Chain<M> {
    /// A chain with the default objective settings.
    pub fn new(resolved: ResolvedVehicle, model: M, damping: RollDamping) -> Self {
        Self {
            resolved,
            model,
            damping,
            settings: ObjectiveSettings::default(),
        }
    }

    /// The stiffnesses that can be scaled.
    pub fn stiffnesses(&self) -> &[StiffnessId] {
        self.model.stiffnesses()
    }

    /// All scales 1: the vehicle as given.
    pub fn design_scales(&self) -> Vec<f64> {
        vec![1.0; self.stiffnesses().len()]
    }

    /// The handling parameters for given K&C coefficients.
    pub fn params_of_kc(&self, kc: &VehicleKc) -> Result<VehicleParams, Error> {
        handling_params_from_kc(&self.resolved, kc, &self.damping)
    }

    /// f1...f6 (each in its own sense and unit, `Objectives::UNITS`) for given coefficients.
    pub fn objectives_of_kc(&self, kc: &VehicleKc) -> Result<[f64; N_OBJECTIVES], Error> {
        self.objectives_of_params(&self.params_of_kc(kc)?)
    }

    /// f1...f6 of given handling parameters at this chain's objective settings.
    pub fn objectives_of_params(&self, p: &VehicleParams) -> Result<[f64; N_OBJECTIVES], Error> {
        let o = objectives_with(p, &self.settings).map_err(|e| Error::handling("objectives", e))?;
        let f = o.as_array();
        if let Some((i, v)) = f.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(Error::DegenerateObjective {
                index: i + 1,
                value: *v,
                what: "the chain",
            });
        }
        Ok(f)
    }

    /// The handling parameters with every stiffness scaled by `scales`.
    pub fn params(&self, scales: &[f64]) -> Result<VehicleParams, Error> {
        self.params_of_kc(&self.model.coefficients(scales)?)
    }

    /// f1...f6 with every stiffness scaled by `scales`.
    pub fn objectives(&self, scales: &[f64]) -> Result<[f64; N_OBJECTIVES], Error> {
        self.objectives_of_kc(&self.model.coefficients(scales)?)
    }

    /// Scales with `values[i]` on stiffness `vars[i]` and 1 elsewhere.
    pub fn scales_with(&self, vars: &[usize], values: &[f64]) -> Vec<f64> {
        let mut s = self.design_scales();
        for (&j, &v) in vars.iter().zip(values) {
            s[j] = v;
        }
        s
    }
}

/// A vehicle file evaluated at its design: what [`evaluate`] returns.
#[derive(Debug, Clone)]
pub struct Evaluation {
    /// The vehicle with its derived values.
    pub resolved: ResolvedVehicle,
    /// Both axles' K&C coefficients at design (all bushing scale factors 1).
    pub kc: VehicleKc,
    /// The handling model's parameters built from the vehicle and `kc`.
    pub params: VehicleParams,
    /// f1...f6 at the default objective settings (`kandc_handling3dof::objectives`).
    pub objectives: [f64; N_OBJECTIVES],
}

/// From a vehicle file's text to its K&C coefficients, handling parameters and objectives, in
/// one call: parse, validate, resolve, build both axles' models, solve their K&C at design,
/// map them into the handling model and evaluate f1...f6.
pub fn evaluate(vehicle_toml: &str) -> Result<Evaluation, Error> {
    evaluate_resolved(crate::resolve_vehicle(vehicle_toml)?)
}

/// [`evaluate`] for a vehicle already parsed and resolved.
pub fn evaluate_resolved(resolved: ResolvedVehicle) -> Result<Evaluation, Error> {
    let chain = crate::chain_of(resolved)?;
    let kc = chain.model.coefficients(&chain.design_scales())?;
    let params = chain.params_of_kc(&kc)?;
    let objectives = chain.objectives_of_params(&params)?;
    Ok(Evaluation {
        resolved: chain.resolved,
        kc,
        params,
        objectives,
    })
}
