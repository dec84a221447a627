//! Shared fixtures: the reference sedan's axles.

use kandc_compliance::coefficients::AxleModel;
use kandc_compliance::suspension::{Joints, Layout, SuspensionInput, SuspensionModel};
use kandc_vehicle::suspension::suspension_input;
use kandc_vehicle::{Axle, ResolvedVehicle, parse_vehicle};

pub(crate) const SEDAN: &str = include_str!("../../../../fixtures/vehicles/sedan.toml");

pub(crate) fn sedan() -> ResolvedVehicle {
    parse_vehicle(SEDAN)
        .expect("sedan parses")
        .resolve()
        .expect("sedan resolves")
}

pub(crate) fn input(axle: Axle) -> SuspensionInput {
    suspension_input(&sedan(), axle)
}

pub(crate) fn model(axle: Axle, layout: Layout) -> SuspensionModel {
    SuspensionModel::build(axle.key(), &input(axle), layout, Joints::Bushings).expect("builds")
}

pub(crate) fn axle_model(axle: Axle) -> AxleModel {
    AxleModel::new(model(axle, Layout::Axle)).expect("axle model")
}
