//! The K&C coefficients as a function of the bushing stiffnesses ([`KcModel`]) and the names of
//! those stiffnesses ([`StiffnessId`]).
//!
//! The coefficients themselves are [`kandc_kinematics::VehicleKc`] (both axles of
//! [`kandc_kinematics::AxleKc`]), the workspace's one K&C type, whose doc states every sign.

use kandc_bushing::Direction;
use serde::{Deserialize, Serialize};

use kandc_kinematics::VehicleKc;

use crate::error::Error;

/// One bushing stiffness the study varies: a bushing (by its unique name) and a direction of
/// its bush frame. Both wheels of the axle change together (the axle stays symmetric).
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct StiffnessId {
    /// `"front"` or `"rear"`.
    pub axle: String,
    /// The bushing's name in the vehicle file (unique across the vehicle).
    pub bushing: String,
    /// The direction in the bush frame.
    pub direction: Direction,
}

impl StiffnessId {
    /// `bushing.direction`, e.g. `lca_back.z` or `trailing_link.tz`: the name the command
    /// line takes (`--vars`) and prints. Directions use the paper's short names (`x` ... `tz`).
    #[must_use]
    pub fn name(&self) -> String {
        format!("{}.{}", self.bushing, self.direction.short_name())
    }

    /// Parse `bushing.direction` against a list of known stiffnesses.
    pub fn find<'a>(name: &str, known: &'a [StiffnessId]) -> Result<&'a StiffnessId, Error> {
        known
            .iter()
            .find(|s| s.name() == name)
            .ok_or_else(|| Error::UnknownStiffness {
                name: name.to_owned(),
                known: known
                    .iter()
                    .map(StiffnessId::name)
                    .collect::<Vec<_>>()
                    .join(", "),
            })
    }
}

/// The K&C coefficients as a function of the bushing stiffnesses.
///
/// `scales[j]` multiplies stiffness `stiffnesses()[j]` of the vehicle's design value (1 = the
/// vehicle as given). The implementation for the vehicle file's suspensions is
/// the compliance crate's elastokinematic solver; another source of
/// K&C (measured rig data, a different solver) plugs in here.
///
/// `Sync` because the optimiser evaluates populations in parallel; each call must be a pure
/// function of `scales` for the study to be reproducible.
pub trait KcModel: Sync {
    /// Every stiffness that can be scaled, in a fixed order.
    fn stiffnesses(&self) -> &[StiffnessId];

    /// The design value of each stiffness (N/m or N m/rad), in [`KcModel::stiffnesses`] order.
    fn design_values(&self) -> Vec<f64>;

    /// Both axles' coefficients with every stiffness scaled by `scales`
    /// (`scales.len() == stiffnesses().len()`, every scale > 0).
    fn coefficients(&self, scales: &[f64]) -> Result<VehicleKc, Error>;

    /// The coefficients at the design (all scales 1) and their logarithmic derivatives
    /// `k dc/dk` with respect to each stiffness, in [`KcModel::stiffnesses`] order.
    fn coefficient_derivatives(&self) -> Result<(VehicleKc, Vec<VehicleKc>), Error>;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stiffness_names_use_the_paper_directions() {
        let s = StiffnessId {
            axle: "rear".into(),
            bushing: "trailing_link".into(),
            direction: Direction::Rz,
        };
        assert_eq!(s.name(), "trailing_link.tz");
        let known = vec![s.clone()];
        assert_eq!(StiffnessId::find("trailing_link.tz", &known).unwrap(), &s);
        let err = StiffnessId::find("trailing_link.q", &known).unwrap_err();
        assert!(err.to_string().contains("known: trailing_link.tz"), "{err}");
    }
}
