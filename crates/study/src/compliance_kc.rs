//! The vehicle file's K&C from the compliance crate's elastokinematic solver, as a
//! [`KcModel`], and the mapping of its coefficients into the handling model's inputs.
//!
//! # Sign conventions on both sides
//!
//! `kandc_compliance::coefficients::AxleCoefficients` (its module doc): road-wheel steer
//! `delta` positive to the left (`delta = -toe` on the left wheel, `+toe` on the right),
//! inclination to the ground `gamma` positive with the wheel top towards +y (`gamma = camber`
//! on the left, `-camber` on the right), body roll `phi` positive about +x (right side down),
//! lateral forces at the contact patches along +y, aligning moment about +z; every value the
//! average of the two wheels under loads in phase. Roll stiffness in N m/rad at the wheels;
//! roll-centre height above the ground.
//!
//! `kandc_handling3dof::AxleParams` (its module doc) uses exactly these definitions for
//! `roll_steer`, `roll_camber`, `lateral_compliance_steer_rad_per_n`,
//! `lateral_compliance_camber_rad_per_n`, `aligning_compliance_steer_rad_per_n_m` and
//! `roll_stiffness_n_m_per_rad`, and so does this crate's [`AxleKc`]. The mapping is therefore
//! one to one, with no sign change; a test checks it on a hand-made case. The longitudinal
//! compliance steer and the wheel rate of `AxleCoefficients` have no place in the lateral/yaw/
//! roll model and are not used.

use kandc_bushing::Direction;
use kandc_compliance::coefficients::{AxleCoefficients, AxleModel};
use kandc_compliance::suspension::from_vehicle::suspension_input;
use kandc_compliance::suspension::{Joints, Layout, SuspensionModel};
use kandc_compliance::vehicle::{Axle, ResolvedVehicle, parse_vehicle};
use kandc_handling3dof::VehicleParams;

use crate::error::StudyError;
use crate::kc::{AxleKc, KcModel, StiffnessId, VehicleKc};
use crate::params::{handling_params_from_kc, roll_damping};

/// Scale factors of one axle's bushings, `[x, y, z, rx, ry, rz]` per bushing.
type AxleScales = Vec<[f64; 6]>;

/// This crate's coefficients from the compliance crate's (same conventions; module doc).
#[must_use]
pub fn axle_kc(c: &AxleCoefficients) -> AxleKc {
    AxleKc {
        roll_stiffness_n_m_per_rad: c.roll_stiffness_nm_per_rad,
        roll_centre_height_m: c.roll_centre_height_m,
        roll_steer: c.roll_steer_rad_per_rad,
        roll_camber: c.roll_camber_rad_per_rad,
        lateral_compliance_steer_rad_per_n: c.lateral_compliance_steer_rad_per_n,
        lateral_compliance_camber_rad_per_n: c.lateral_compliance_camber_rad_per_n,
        aligning_compliance_steer_rad_per_n_m: c.aligning_compliance_steer_rad_per_nm,
    }
}

/// The first [`AxleKc::LEN`] entries of `AxleCoefficients::NAMES` are this crate's
/// coefficients in [`AxleKc::NAMES`] order (checked in a test).
fn axle_kc_of_values(v: &[f64]) -> AxleKc {
    AxleKc::from_array(std::array::from_fn(|i| v[i]))
}

fn compliance_error(
    stage: impl Into<String>,
) -> impl FnOnce(kandc_compliance::Error) -> StudyError {
    let stage = stage.into();
    move |e| StudyError::Compliance {
        stage,
        source: Box::new(e),
    }
}

/// Both axles of a vehicle prepared for fast K&C evaluations under bushing scale factors.
#[derive(Debug, Clone)]
pub struct ComplianceKc {
    front: AxleModel,
    rear: AxleModel,
    ids: Vec<StiffnessId>,
    values: Vec<f64>,
    n_front: usize,
}

fn axle_model(resolved: &ResolvedVehicle, axle: Axle) -> Result<AxleModel, StudyError> {
    let input = suspension_input(resolved, axle);
    let stage = format!("{} axle model", axle.key());
    let sm = SuspensionModel::build(axle.key(), &input, Layout::Axle, Joints::Bushings)
        .map_err(compliance_error(stage.clone()))?;
    AxleModel::new(sm).map_err(compliance_error(stage))
}

impl ComplianceKc {
    /// Build both axles (left, mirrored right, anti-roll bar, bushings) at their design state.
    pub fn new(resolved: &ResolvedVehicle) -> Result<Self, StudyError> {
        let front = axle_model(resolved, Axle::Front)?;
        let rear = axle_model(resolved, Axle::Rear)?;
        let mut ids = Vec::new();
        let mut values = Vec::new();
        for (axle, model) in [(Axle::Front, &front), (Axle::Rear, &rear)] {
            for name in &model.suspension.bushing_names {
                let b = resolved
                    .bushings
                    .iter()
                    .find(|b| b.axle == axle && &b.name == name)
                    .expect("the axle model's bushings are the vehicle's");
                for d in Direction::ALL {
                    ids.push(StiffnessId {
                        axle: axle.key().to_owned(),
                        bushing: name.clone(),
                        direction: d,
                    });
                    values.push(b.stiffness.get(d));
                }
            }
        }
        let n_front = 6 * front.suspension.bushing_names.len();
        Ok(Self {
            front,
            rear,
            ids,
            values,
            n_front,
        })
    }

    fn split(&self, scales: &[f64]) -> Result<(AxleScales, AxleScales), StudyError> {
        if scales.len() != self.ids.len() {
            return Err(StudyError::InvalidSetting {
                name: "scales",
                value: scales.len().to_string(),
                allowed: format!("one per stiffness ({})", self.ids.len()),
            });
        }
        let rows = |s: &[f64]| {
            s.chunks_exact(6)
                .map(|c| std::array::from_fn(|i| c[i]))
                .collect::<Vec<[f64; 6]>>()
        };
        Ok((rows(&scales[..self.n_front]), rows(&scales[self.n_front..])))
    }

    /// The compliance crate's full coefficients of both axles at `scales`.
    pub fn axle_coefficients(
        &self,
        scales: &[f64],
    ) -> Result<(AxleCoefficients, AxleCoefficients), StudyError> {
        let (f, r) = self.split(scales)?;
        let cf = self
            .front
            .coefficients(&f)
            .map_err(compliance_error("front axle coefficients"))?;
        let cr = self
            .rear
            .coefficients(&r)
            .map_err(compliance_error("rear axle coefficients"))?;
        Ok((cf, cr))
    }
}

impl KcModel for ComplianceKc {
    fn stiffnesses(&self) -> &[StiffnessId] {
        &self.ids
    }

    fn design_values(&self) -> Vec<f64> {
        self.values.clone()
    }

    fn coefficients(&self, scales: &[f64]) -> Result<VehicleKc, StudyError> {
        let (cf, cr) = self.axle_coefficients(scales)?;
        Ok(VehicleKc {
            front: axle_kc(&cf),
            rear: axle_kc(&cr),
        })
    }

    fn coefficient_derivatives(&self) -> Result<(VehicleKc, Vec<VehicleKc>), StudyError> {
        let unit_f = self.front.unit_scales();
        let unit_r = self.rear.unit_scales();
        let (cf, df) = self
            .front
            .coefficient_derivatives(&unit_f)
            .map_err(compliance_error("front coefficient derivatives"))?;
        let (cr, dr) = self
            .rear
            .coefficient_derivatives(&unit_r)
            .map_err(compliance_error("rear coefficient derivatives"))?;
        let mut out = Vec::with_capacity(self.ids.len());
        // The compliance crate lists bushings x directions in the same order as `ids`.
        for d in &df {
            let log: Vec<f64> = d.d_dk.iter().map(|v| v * d.stiffness).collect();
            out.push(VehicleKc {
                front: axle_kc_of_values(&log),
                rear: AxleKc::default(),
            });
        }
        for d in &dr {
            let log: Vec<f64> = d.d_dk.iter().map(|v| v * d.stiffness).collect();
            out.push(VehicleKc {
                front: AxleKc::default(),
                rear: axle_kc_of_values(&log),
            });
        }
        debug_assert_eq!(out.len(), self.ids.len());
        Ok((
            VehicleKc {
                front: axle_kc(&cf),
                rear: axle_kc(&cr),
            },
            out,
        ))
    }
}

/// The handling model's parameters from a resolved vehicle and its two axles' K&C
/// coefficients (the compliance crate's), with the roll damping from the dampers
/// ([`crate::params::roll_damping`]). The mapping of every field is in [`crate::params`].
pub fn handling_params_from(
    resolved: &ResolvedVehicle,
    front: &AxleCoefficients,
    rear: &AxleCoefficients,
) -> Result<VehicleParams, StudyError> {
    let kc = VehicleKc {
        front: axle_kc(front),
        rear: axle_kc(rear),
    };
    handling_params_from_kc(resolved, &kc, &roll_damping(resolved)?)
}

/// Parse and resolve a vehicle file's text.
pub fn resolve_vehicle(vehicle_toml: &str) -> Result<ResolvedVehicle, StudyError> {
    let v = parse_vehicle(vehicle_toml).map_err(|e| StudyError::Vehicle {
        source: Box::new(e),
    })?;
    v.resolve().map_err(|e| StudyError::Vehicle {
        source: Box::new(e),
    })
}

/// The whole chain of a vehicle file: resolved vehicle, both axles' K&C model, roll damping.
pub fn vehicle_chain(vehicle_toml: &str) -> Result<crate::Chain<ComplianceKc>, StudyError> {
    chain_of(resolve_vehicle(vehicle_toml)?)
}

/// [`vehicle_chain`] for a vehicle already resolved.
pub fn chain_of(resolved: ResolvedVehicle) -> Result<crate::Chain<ComplianceKc>, StudyError> {
    let model = ComplianceKc::new(&resolved)?;
    let damping = roll_damping(&resolved)?;
    Ok(crate::Chain::new(resolved, model, damping))
}

/// The handling model's parameters of a vehicle file (its own K&C at design): what
/// `kandc frf`, `kandc objectives` and the other handling commands run on.
pub fn handling_params(vehicle_toml: &str) -> Result<VehicleParams, StudyError> {
    let chain = vehicle_chain(vehicle_toml)?;
    chain.params(&chain.design_scales())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_first_coefficients_are_this_crates_in_order() {
        let ours = AxleKc::NAMES.map(|n| n.replace("_n_m_", "_nm_").replace("_n_m", "_nm"));
        let theirs = &AxleCoefficients::NAMES[..AxleKc::LEN];
        // Names differ only in how N m is spelt and in the `_rad_per_rad` suffix.
        for (a, b) in ours.iter().zip(theirs) {
            let b = b.replace("_rad_per_rad", "");
            assert_eq!(a, &b);
        }
    }
}
