//! kandc-compliance: the elastokinematic static equilibrium of suspensions with 6-DOF
//! bushings, the compliance curves of a wheel under tyre loads, and the per-axle K&C
//! coefficients (with their derivatives with respect to every bushing stiffness) that the
//! handling model needs; also the vehicle description (`vehicle`).
//!
//! # The solver
//! One general static solver ([`solver::solve_equilibrium`]) for any [`model::Model`]: rigid
//! bodies with 6 DOF each (orientation updated multiplicatively, [`so3`]), 6-DOF bushings to the
//! chassis (paper eqs 42-44, 57-59, with a conservative rotation-vector potential for finite
//! rotations), coil springs with preload and their geometric stiffness (eqs 51-52, 63-64), an
//! anti-roll bar coupling left and right, dead loads, and ideal joints (spherical, revolute,
//! universal, rigid, distance, the K&C rig's vertical wheel support) by Lagrange multipliers.
//! Newton on the KKT system `[[K_T, J^T], [J, 0]] [dq; dlambda] = -[r + J^T lambda; g]` with a
//! dense LU; the tangent is exact (constraint second derivatives included), so Newton converges
//! in about three iterations. The double wishbone (paper eq 54) and the multi-link (eq 65) are
//! instances built from the vehicle description ([`suspension`]); a full axle has both sides
//! and the bar.
//!
//! # Units and conventions
//! SI inside (m, N, N m, rad); degrees only in [`figure_data`] columns named `_deg`. ISO 8855
//! axes (x forward, y left, z up), axle frame of the vehicle file. Toe positive toe-in, camber
//! positive top outboard, steer positive to the left, tyre forces are the ground's on the tyre.
//! Each coefficient's sign convention is written on its field of
//! [`coefficients::AxleCoefficients`].
//!
//! # Example
//! ```
//! use approx::assert_relative_eq;
//! use kandc_compliance::coefficients::{axle_coefficients, axle_model};
//! use kandc_compliance::vehicle::{parse_vehicle, Axle};
//!
//! let text = include_str!("../../../fixtures/vehicles/sedan.toml");
//! let vehicle = parse_vehicle(text).unwrap().resolve().unwrap();
//! let front = axle_model(&vehicle, Axle::Front).unwrap();
//! let c = axle_coefficients(&front, &front.unit_scales()).unwrap();
//! // A wheel fixed to the body would lean fully with it (-1); the wishbones recover part.
//! assert!(c.roll_camber_rad_per_rad > -1.0 && c.roll_camber_rad_per_rad < 0.0);
//! // Bushings twice as stiff in every direction: less lateral-force compliance camber.
//! let stiff = axle_coefficients(&front, &vec![[2.0; 6]; 4]).unwrap();
//! assert!(stiff.lateral_compliance_camber_rad_per_n.abs() < c.lateral_compliance_camber_rad_per_n.abs());
//! assert_relative_eq!(stiff.roll_centre_height_m, c.roll_centre_height_m, max_relative = 0.05);
//! ```
//!
//! # What it does not do
//! No dynamics (static equilibrium only; dampers are ignored), no tyre model (loads are given
//! at the contact patch or the wheel centre, the contact patch is a point of the wheel carrier,
//! the wheel does not roll), no steering input (the rack is fixed), no compliance of the body,
//! the arms or the tie rod (rigid bodies and ideal joints). A bushing element takes
//! `kandc_bushing` non-linear tables per direction ([`model::Bushing::element`]), but the vehicle
//! file has none, so the vehicle's bushings are linear. The static bushing
//! loads at design are distributed by stiffness once and kept under stiffness variants (see
//! [`suspension`]).
//!
//! # References
//! - Gao & Wu, "Analysis and optimization of the vehicle handling stability with considering
//!   suspension kinematics and compliance characteristics", Adv. Mech. Eng. 13(5), 2021:
//!   eqs 33-65, Figs 10-19 (formulas reconstructed from the garbled extraction).
//! - Barfoot, *State Estimation for Robotics*, 2017, section 7.1 (SO(3) Jacobians).
//! - Nocedal & Wright, *Numerical Optimization*, 2nd ed., 2006, ch. 18 (Newton on KKT).
//! - Blundell & Harty, *The Multibody Systems Approach to Vehicle Dynamics*, 2nd ed., 2014,
//!   ch. 4 (K&C rig tests, the wheel-centre compliance matrix).

pub mod alignment;
pub mod assembly;
pub mod coefficients;
pub mod curves;
pub mod error;
pub mod figure_data;
pub mod model;
pub mod reduction;
pub mod so3;
pub mod solver;
pub mod suspension;
pub mod vehicle;

pub use error::Error;
