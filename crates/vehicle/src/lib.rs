//! kandc-vehicle: the vehicle, from its file to every model's inputs.
//!
//! One TOML file describes the whole vehicle (masses, inertias, tyres, steering, test speed,
//! each axle's suspension, a double wishbone or a multi-link, with its hardpoints, spring,
//! damper, anti-roll bar and every bushing). This crate is the only place that reads it: the schema ([`Vehicle`] and the
//! types it holds), parsing ([`parse_vehicle`]), validation with field paths
//! ([`VehicleError`]), the derived values ([`ResolvedVehicle`]), the one builder of the
//! suspension models ([`suspension`]), and the chain from the file to the K&C coefficients
//! ([`kandc_kinematics::AxleKc`], computed by `kandc-compliance`), the handling model's
//! parameters ([`params`]) and the objectives f1...f6 ([`Chain`]); and the virtual K&C rig
//! ([`rig`]: the standard bounce, roll, steering and compliance tests of each axle).
//!
//! The reference file is `fixtures/vehicles/sedan.toml`; its comments give the source of every
//! number. Its tables map one to one onto [`Vehicle`] and the types it holds; unknown keys are
//! refused everywhere.
//!
//! # Units and conventions
//!
//! SI units (m, kg, N, N/m, N m/rad, Pa, kg m^2, s) unless a key says otherwise (`speed_kmh`).
//! ISO 8855 axes: x forward, y left, z up. Points are for the **left** side, in their axle's
//! frame (origin on the ground below the midpoint of the two wheel centres, design ride
//! height); the right side is the mirror image (y -> -y). A bushing's `axis` is its local x,
//! in the same frame. The K&C coefficients' signs are those of [`kandc_kinematics::AxleKc`].
//!
//! # Errors
//!
//! [`parse_vehicle`] checks TOML syntax, structure and then [`Vehicle::validate`]; every
//! [`VehicleError`] names the field's path in the file (e.g.
//! `front.bushings[2].rubber.outer_radius_m`), the value found and what is allowed; every number
//! must lie within its plausibility limit ([`limits`], each with its unit and reason). The chain's
//! failures (an equilibrium that does not converge, an unstable handling model) are the other
//! variants of [`Error`]. No input makes it panic. [`check`] runs every stage the analyses
//! need (design equilibrium, K&C, a stable handling model with finite objectives, the rigid
//! kinematics at design) and returns the first failure.
//!
//! # Example
//!
//! From the text of a vehicle file to its K&C coefficients, handling parameters and objectives
//! in one call ([`evaluate`]):
//!
//! ```
//! use approx::assert_relative_eq;
//! use kandc_vehicle::evaluate;
//!
//! let text = include_str!("../../../fixtures/vehicles/sedan.toml");
//! let e = evaluate(text)?;
//! // Front tyre static load m g b / (2 L), by hand: 1662 * 9.80665 * 1.2495 / 2.7021 / 2.
//! assert_relative_eq!(e.resolved.front_tyre.static_load_n, 3768.396, max_relative = 1e-6);
//! // A wheel fixed to the body would lean fully with it (-1); the wishbones recover part.
//! assert!(e.kc.front.roll_camber > -1.0 && e.kc.front.roll_camber < 0.0);
//! // The handling model carries the very same coefficients.
//! assert_eq!(e.params.front.kc, e.kc.front);
//! // f1 is the yaw-rate gain at 0.5 Hz: the frequency response of the same parameters.
//! let rows = kandc_handling3dof::frequency_response(&e.params, &[0.5])?;
//! assert_relative_eq!(e.objectives[0], rows[0].yaw_rate_gain_per_s, max_relative = 1e-12);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! # What this crate does not do
//!
//! It does no IO (the caller reads the file) and solves nothing itself: closure of the linkages
//! is `kandc_kinematics`' job, equilibrium and K&C `kandc_compliance`'s, the handling model
//! `kandc_handling3dof`'s. Its bushings are linear (the file carries no non-linear tables).
//!
//! # References
//!
//! - Gao & Wu, Adv. Mech. Eng. 13(5), 2021, Table 1 (the reference vehicle's mass data).
//! - Pacejka, *Tire and Vehicle Dynamics*, 3rd ed., Butterworth-Heinemann 2012, eq. 4.E25
//!   (PAC2002 cornering stiffness).
//! - ISO 8855:2011, road vehicles, vehicle dynamics vocabulary (axes).

mod chain;
mod check;
mod compliance_kc;
pub mod dynamics_compliance;
pub mod dynamics_exact;
pub mod dynamics_input;
mod error;
mod file_error;
pub mod import;
mod kc;
mod kinematics;
pub mod limits;
pub mod params;
mod parse;
mod points;
mod resolve;
pub mod rig;
mod schema;
pub mod suspension;
mod validate;

pub use chain::{Chain, Evaluation, N_OBJECTIVES, evaluate, evaluate_resolved};
pub use check::{CheckReport, check, check_resolved};
pub use compliance_kc::{ComplianceKc, chain_of, resolve_vehicle, vehicle_chain};
pub use error::Error;
pub use file_error::{Num, VehicleError};
pub use kc::{KcModel, StiffnessId};
pub use parse::{parse_vehicle, parse_vehicle_with_tyres};
pub use resolve::{ResolvedBushing, ResolvedTyre, ResolvedVehicle, STANDARD_GRAVITY_M_PER_S2};
pub use schema::{
    AntiRollBar, Axle, AxleSuspension, Body, BushingSpec, Damper, DoubleWishboneAxle,
    DoubleWishboneKind, MemberDamper, MemberSpring, MultiLinkAxle, MultiLinkKind, SCHEMA_VERSION,
    Spring, Steering, SuspensionKind, TestConditions, TirFiles, Tyres, Vehicle, VehicleOf,
};
pub use validate::{LENGTH_TOLERANCE_M, MIN_POINT_SEPARATION_M};
