//! The vehicle file's K&C from the compliance crate's elastokinematic solver, as a
//! [`KcModel`], and the chain of a vehicle file.
//!
//! The compliance crate computes [`kandc_kinematics::AxleKc`] and the handling model reads the
//! very same type (inside `kandc_handling3dof::AxleParams`), so nothing is converted between
//! them: see [`crate::params`] for the fields the handling model takes from elsewhere.

use kandc_bushing::Direction;
use kandc_compliance::coefficients::AxleModel;
use kandc_kinematics::{AxleKc, VehicleKc};

use crate::error::Error;
use crate::kc::{KcModel, StiffnessId};
use crate::params::roll_damping;
use crate::suspension::axle_model;
use crate::{Axle, ResolvedVehicle, parse_vehicle};

/// Scale factors of one axle's bushings, `[x, y, z, rx, ry, rz]` per bushing.
type AxleScales = Vec<[f64; 6]>;

/// Both axles of a vehicle prepared for fast K&C evaluations under bushing scale factors.
#[derive(Debug, Clone)]
pub struct ComplianceKc {
    front: AxleModel,
    rear: AxleModel,
    ids: Vec<StiffnessId>,
    values: Vec<f64>,
    n_front: usize,
}

impl ComplianceKc {
    /// Build both axles (left, mirrored right, anti-roll bar, bushings) at their design state.
    pub fn new(resolved: &ResolvedVehicle) -> Result<Self, Error> {
        let front = axle_model(resolved, Axle::Front)?;
        let rear = axle_model(resolved, Axle::Rear)?;
        let mut ids = Vec::new();
        let mut values = Vec::new();
        for (axle, model) in [(Axle::Front, &front), (Axle::Rear, &rear)] {
            for name in &model.suspension.bushing_names {
                let Some(b) = resolved
                    .bushings
                    .iter()
                    .find(|b| b.axle == axle && &b.name == name)
                else {
                    return Err(Error::UnknownStiffness {
                        name: name.clone(),
                        known: resolved
                            .bushings
                            .iter()
                            .map(|b| b.name.clone())
                            .collect::<Vec<_>>()
                            .join(", "),
                    });
                };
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

    fn split(&self, scales: &[f64]) -> Result<(AxleScales, AxleScales), Error> {
        if scales.len() != self.ids.len() {
            return Err(Error::ScaleCount {
                given: scales.len(),
                expected: self.ids.len(),
            });
        }
        let rows = |s: &[f64]| {
            s.chunks_exact(6)
                .map(|c| std::array::from_fn(|i| c[i]))
                .collect::<Vec<[f64; 6]>>()
        };
        Ok((rows(&scales[..self.n_front]), rows(&scales[self.n_front..])))
    }

    /// The front and rear axle models.
    #[must_use]
    pub fn axles(&self) -> (&AxleModel, &AxleModel) {
        (&self.front, &self.rear)
    }
}

impl KcModel for ComplianceKc {
    fn stiffnesses(&self) -> &[StiffnessId] {
        &self.ids
    }

    fn design_values(&self) -> Vec<f64> {
        self.values.clone()
    }

    fn coefficients(&self, scales: &[f64]) -> Result<VehicleKc, Error> {
        let (f, r) = self.split(scales)?;
        let front = self
            .front
            .coefficients(&f)
            .map_err(Error::compliance("front axle coefficients"))?;
        let rear = self
            .rear
            .coefficients(&r)
            .map_err(Error::compliance("rear axle coefficients"))?;
        Ok(VehicleKc { front, rear })
    }

    fn coefficient_derivatives(&self) -> Result<(VehicleKc, Vec<VehicleKc>), Error> {
        let unit_f = self.front.unit_scales();
        let unit_r = self.rear.unit_scales();
        let (cf, df) = self
            .front
            .coefficient_derivatives(&unit_f)
            .map_err(Error::compliance("front coefficient derivatives"))?;
        let (cr, dr) = self
            .rear
            .coefficient_derivatives(&unit_r)
            .map_err(Error::compliance("rear coefficient derivatives"))?;
        let mut out = Vec::with_capacity(self.ids.len());
        // The compliance crate lists bushings x directions in the same order as `ids`.
        for d in &df {
            out.push(VehicleKc {
                front: AxleKc::from_array(d.d_dk.map(|v| v * d.stiffness)),
                rear: AxleKc::default(),
            });
        }
        for d in &dr {
            out.push(VehicleKc {
                front: AxleKc::default(),
                rear: AxleKc::from_array(d.d_dk.map(|v| v * d.stiffness)),
            });
        }
        debug_assert_eq!(out.len(), self.ids.len());
        Ok((
            VehicleKc {
                front: cf,
                rear: cr,
            },
            out,
        ))
    }
}

/// Parse and resolve a vehicle file's text.
pub fn resolve_vehicle(vehicle_toml: &str) -> Result<ResolvedVehicle, Error> {
    Ok(parse_vehicle(vehicle_toml)?.resolve()?)
}

/// The whole chain of a vehicle file: resolved vehicle, both axles' K&C model, roll damping.
pub fn vehicle_chain(vehicle_toml: &str) -> Result<crate::Chain<ComplianceKc>, Error> {
    chain_of(resolve_vehicle(vehicle_toml)?)
}

/// [`vehicle_chain`] for a vehicle already resolved.
pub fn chain_of(resolved: ResolvedVehicle) -> Result<crate::Chain<ComplianceKc>, Error> {
    let model = ComplianceKc::new(&resolved)?;
    let damping = roll_damping(&resolved)?;
    Ok(crate::Chain::new(resolved, model, damping))
}
