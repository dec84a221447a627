//! # kandc-handling3dof
//!
//! The K&C-aware linear lateral/yaw/roll vehicle model of Gao & Wu (2021), eq 72 (Segel's
//! yaw-roll model), with roll steer, roll camber, lateral-force and aligning-torque compliance
//! steer and compliance camber entering through the effective axle characteristics (paper
//! eqs 66-71). From it:
//!
//! - transfer functions and frequency response of yaw rate, roll angle, sideslip and lateral
//!   acceleration to steering-wheel angle: gain, unwrapped phase, delay (eqs 73-78), natural
//!   frequencies and damping ratios from the eigenvalues ([`frf`], [`tf`]);
//! - the six optimisation objectives f1...f6 (eq 79 read with Tables 2-3) and ISO 7401's
//!   characteristic values ([`objectives`](mod@objectives));
//! - a time-domain swept-sine steering simulation and its H1 frequency-response estimate, and
//!   the ISO 7401 step-steer test ([`sim`], [`estimate`]);
//! - steady-state constant-radius cornering (ISO 4138) with the linear model or with Magic
//!   Formula tyres and lateral load transfer ([`steady`], [`tyre`]).
//!
//! ## Units and conventions
//!
//! SI inside (m, kg, N, rad, s; frequencies in Hz at the API, rad/s inside); degrees and g
//! only in row types whose field names say so (`roll_gain_deg_per_g`). Axes ISO 8855: x
//! forward, y left, z up; yaw rate and sideslip positive to the left; **roll positive about +x,
//! right side down**; road-wheel and steering-wheel angles positive to the left. Each K&C
//! coefficient's sign is documented on [`AxleKc`] (`kandc_kinematics::AxleKc`, the workspace's one
//! K&C type, re-exported here). Delay `tau = -phi / (2 pi f)` with `phi`
//! the unwrapped phase.
//!
//! Where the paper's text is wrong or garbled we say what we do instead: the roll equation's
//! gravity term is destabilising, `-(K_phi - m_s g h_s) phi` (eq 73; eq 72's sign is a slip,
//! see [`model`]); the objectives follow Tables 2-3, not eq 79's disagreeing definitions (see
//! [`objectives`](mod@objectives)); no "theta +/- 180 degrees" shift (eq 78), because every
//! signal keeps its own sign (see [`frf`]).
//!
//! ## Example
//!
//! ```
//! use approx::assert_relative_eq;
//! use kandc_handling3dof::{example::example_sedan, objectives, frequency_response};
//!
//! let p = example_sedan(); // the reference sedan, rigid bushings, 100 km/h
//! let o = objectives(&p)?;
//! // f1 is the yaw-rate gain at 0.5 Hz, the same number as the frequency response gives.
//! let rows = frequency_response(&p, &[0.5])?;
//! assert_relative_eq!(o.f1, rows[0].yaw_rate_gain_per_s, max_relative = 1e-12);
//! // The rigid example has no yaw resonance at 100 km/h: its gain falls from 0 Hz, f4 = 0.
//! assert_eq!(o.yaw_peak, kandc_handling3dof::objectives::PeakLocation::AtZero);
//! assert!(o.f6 > 0.0); // lateral acceleration lags the steering at 0.5 Hz, s
//!
//! // The steady-state yaw-rate gain is V / (L + K V^2) / i_s (K: understeer gradient).
//! let k = kandc_handling3dof::steady::understeer(&p)?.gradient_rad_per_m_s2;
//! let v = p.speed_m_per_s;
//! let dc = frequency_response(&p, &[0.0])?[0].yaw_rate_gain_per_s;
//! assert_relative_eq!(dc, v / (p.wheelbase_m() + k * v * v) / p.steering_ratio, max_relative = 1e-9);
//! # Ok::<(), kandc_handling3dof::Error>(())
//! ```
//!
//! ## What this crate does not do
//!
//! It does not compute K&C coefficients (that is `kandc-compliance`; `kandc-vehicle` builds
//! [`VehicleParams`] from a vehicle file), and depends on no other kandc crate except
//! `kandc-kinematics`, for the plain K&C type alone. The dynamic model is linear:
//! no tyre relaxation, no roll-rate-induced slip, no unsprung-mass roll, no longitudinal
//! dynamics, no non-linear tyre in the transient tests (the Magic Formula option serves only
//! steady-state cornering). It does no IO.
//!
//! ## References
//!
//! - Gao, Wu, "Analysis and optimization of the vehicle handling stability with considering
//!   suspension kinematics and compliance characteristics", Adv. Mech. Eng. 13(5), 2021,
//!   eqs 66-79, Figs 20-21, 34-41.
//! - Segel, "Theoretical prediction and experimental substantiation of the response of the
//!   automobile to steering control", Proc. `IMechE` Automobile Division, 1956.
//! - Abe, *Vehicle Handling Dynamics*, 2nd ed., Butterworth-Heinemann 2015, ch. 3 and 7.
//! - Gillespie, *Fundamentals of Vehicle Dynamics*, SAE 1992, ch. 6-7.
//! - Milliken & Milliken, *Race Car Vehicle Dynamics*, SAE 1995, ch. 5 and 18.
//! - Pacejka, *Tire and Vehicle Dynamics*, 3rd ed., Butterworth-Heinemann 2012, ch. 1, 3, 4.
//! - Bendat & Piersol, *Random Data*, 4th ed., Wiley 2010, ch. 9 and 11 (H1, Welch).
//! - Van Loan, "Computing integrals involving the matrix exponential", IEEE TAC 23(3), 1978.
//! - ISO 7401:2011 (lateral transient response), ISO 4138:2021 (steady-state circular driving),
//!   ISO 8855:2011 (axes and vocabulary).

pub mod error;
pub mod estimate;
pub mod example;
pub mod frf;
pub mod model;
pub mod objectives;
pub mod params;
mod peak;
pub mod sim;
pub mod steady;
pub mod tf;
pub mod tyre;

pub use error::Error;
pub use frf::{FrfRow, frequency_response};
pub use kandc_kinematics::AxleKc;
pub use model::StateSpace;
pub use objectives::{ObjectiveSettings, Objectives, objectives};
pub use params::{AxleParams, VehicleParams};
pub use tf::{TransferFunction, TransferFunctions};
