//! kandc-compliance: the elastokinematic static equilibrium of suspensions with 6-DOF
//! bushings, the compliance curves of a wheel under tyre loads, and the per-axle K&C
//! coefficients (with their derivatives with respect to every bushing stiffness) that the
//! vehicle models need. A solver only: it reads no file format (`kandc-vehicle` builds its
//! inputs from the vehicle file) and holds no figure data.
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
//! built from plain inputs ([`suspension::SuspensionInput`]); a full axle has both sides and the
//! bar. The K&C coefficients ([`coefficients`]) are [`kandc_kinematics::AxleKc`], the
//! workspace's one K&C type.
//!
//! # Units and conventions
//! SI throughout (m, N, N m, rad). ISO 8855 axes (x forward, y left, z up) in the axle frame:
//! origin on the ground below the midpoint of the wheel centres at design ride height; inputs
//! are for the left side and the right side is their mirror image (y -> -y). Toe positive
//! toe-in, camber positive top outboard, steer positive to the left, tyre forces are the
//! ground's on the tyre. Each coefficient's sign convention is written on its field of
//! [`kandc_kinematics::AxleKc`].
//!
//! # Example
//! A body held by one bush at its reference point: a vertical force deflects it by
//! `F / k_radial` (the bush axis is along x, so z is a radial direction).
//! ```
//! use approx::assert_relative_eq;
//! use kandc_bushing::{Bushing6, LocalStiffness};
//! use kandc_compliance::model::{Bushing, Load, Model};
//! use kandc_compliance::solver::{Equilibrium, SolverSettings, solve_equilibrium};
//! use nalgebra::{Point3, Vector3};
//!
//! let (k_axial, k_radial, k_torsion, k_conical) = (3e5, 2e6, 150.0, 450.0);
//! let mut model = Model { length_scale_m: 0.2, ..Model::default() };
//! let arm = model.add_body("arm", Point3::origin());
//! let k = LocalStiffness::from_array([k_axial, k_radial, k_radial, k_torsion, k_conical, k_conical]);
//! let element = Bushing6::from_axis(k, &Vector3::x()).expect("a unit axis");
//! model.bushings.push(Bushing::new("pivot", arm, Point3::origin(), element));
//! let load = Load { body: arm, at: Point3::origin(), force: Vector3::new(0.0, 0.0, 500.0), moment: Vector3::zeros() };
//! let eq = solve_equilibrium(&model, &[load], &Equilibrium::design(&model), &SolverSettings::default())?;
//! // 500 N / 2e6 N/m = 0.25 mm up.
//! assert_relative_eq!(eq.state.translation[arm].z, 500.0 / k_radial, max_relative = 1e-9);
//! # Ok::<(), kandc_compliance::Error>(())
//! ```
//!
//! # What it does not do
//! No dynamics (static equilibrium only; dampers are ignored), no tyre model (loads are given
//! at the contact patch or the wheel centre, the contact patch is a point of the wheel carrier,
//! the wheel does not roll), no steering input (the rack is fixed), no compliance of the body,
//! the arms or the tie rod (rigid bodies and ideal joints). A bushing element takes
//! `kandc_bushing` non-linear tables per direction ([`model::Bushing::element`]). The static bushing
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
pub mod model;
pub mod reduction;
pub mod so3;
pub mod solver;
pub mod suspension;

pub use error::Error;
