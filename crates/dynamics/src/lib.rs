//! kandc-dynamics: a non-linear full-vehicle model in the time domain, with the suspension
//! entering as its kinematics and compliance.
//!
//! # The model
//!
//! - the sprung body in 6 DOF (earth-fixed position, ZYX Euler angles, body-frame velocities);
//! - four wheel-hop DOFs: each unsprung mass moves along the path its linkage gives it, as
//!   smooth maps of the wheel centre, contact point, toe and camber vs travel
//!   ([`model::CornerKinematics`]), with springs (preload), dampers (linear or a
//!   force–velocity table), bump and rebound stops and anti-roll bars acting on the travels;
//! - four wheel-spin DOFs with drive and brake torques;
//! - the steering: steering-wheel angle (the driver's input) → torsionally compliant column
//!   → pinion (a DOF) → rack → road-wheel steer through a kinematic steering map
//!   ([`model::SteeringSystem`]);
//! - PAC2002 tyres from `kandc-tyre` (combined slip, first-order relaxation), a vertical tyre
//!   spring, optional aerodynamic drag;
//! - the suspension's compliance: steer, inclination and wheel-centre changes per tyre force
//!   ([`model::ComplianceMap`]), or an exact solve through [`ExactCompliance`].
//!
//! Load transfer, jacking, anti-dive and anti-squat are not prescribed: the tyre forces act
//! at the contact points on wheels that move along their linkage's paths ([`equations`]
//! gives the formulation).
//!
//! # Running it
//!
//! [`initial_state`] finds the static equilibrium and sets the speed; [`simulate()`] runs a
//! [`controls::Driver`] over a fixed-step integration (classical Runge–Kutta, the steering
//! column's linear part exactly by exponential time differencing) with the controls held over
//! each control period (the choice is argued in [`simulate`](mod@simulate)); [`energy`] gives the
//! mechanical energy; [`steady_state`] finds the steering-wheel angle of a steady turn.
//!
//! Plain data in, no IO: `kandc-vehicle` builds a [`VehicleModel`] from the vehicle file.
//!
//! # Manoeuvres
//!
//! The standard tests, each with its standard's definitions ([`manoeuvre`], [`metrics`],
//! drivers in [`driver`]):
//!
//! - ISO 7401:2011 step steer (response times, overshoot, TB factor), continuous sine and
//!   swept-sine steer (frequency response by H1, then f1...f6 as `kandc-handling3dof`
//!   defines them);
//! - ISO 4138:2012 constant radius with the speed slowly raised to the limit (steering,
//!   roll and sideslip against lateral acceleration, understeer gradient, maximum lateral
//!   acceleration);
//! - ISO 3888-2:2011 severe lane change with its cone layout and a preview driver (cone
//!   strikes, peaks, steering effort);
//! - UN R140 / FMVSS 126 slowly increasing steer and sine with dwell (yaw-rate ratios,
//!   lateral displacement, pass or fail).
//!
//! A manoeuvre is data ([`Manoeuvre`]); it builds its runs ([`Manoeuvre::runs`]), each run's
//! driver is simulated ([`simulate()`]) and the manoeuvre reads its metrics from the recorded
//! histories ([`Manoeuvre::metrics`]).
//!
//! # Against the linear model
//!
//! At small amplitude the model reduces to the linear lateral/yaw/roll model of
//! `kandc-handling3dof` once that model's assumptions are imposed on it. Measured on the
//! reference sedan at 0.5 m/s² and 100 km/h (steady yaw gain per pinion angle, full against
//! linear, relaxation off), the effects the linear model leaves out, in the order removed:
//!
//! | effect | share of the gain | share of the roll |
//! |---|---|---|
//! | unsprung masses (595 kg of the sedan's 1662 kg): their lateral inertia acts at the wheel centres, above the roll centres, and rolls the body | 5.6 % | the full model rolls 0.286 deg, the linear 0.158 deg |
//! | tyre vertical stiffness in series with the suspension (the linear roll stiffness is the rig's, wheel centres held) | 0.1 % | 10 % |
//! | the aligning moments acting on the car (the paper's linear model has them only through the compliance steer) | 3.0 % | — |
//! | tyre load sensitivity | second order: the left and right tyres' changes cancel | — |
//! | the wheels' spin momentum `4 I_w V / R` turned at the yaw rate needs the roll moment `4 I_w a_y / R` (Milliken & Milliken, *Race Car Vehicle Dynamics*, 1995, ch. 17); the linear model's wheels do not spin | 0.45 % | 3.0 % |
//! | the roll axis's inclination: the linear model rolls about one axis parallel to the road at its height under the centre of mass, 84.8 mm on the sedan, the full model's axles about their own centres, 71.4 mm front and 96.4 mm rear | 0.02 % (f3: 2.3 points) | 0.1 % |
//!
//! The roll axis's height is not among them: the builder in `kandc-vehicle` sets each
//! contact point's lateral path so that the jacking of its lateral force is the K&C's
//! force-based roll centre, the one the linear model takes. Its inclination is one: a body
//! rolling at the rate `p` moves each contact point sideways by `p (h_ra − h_i)` relative to
//! the linear model's roll axis (`h_ra` the axis's height under the centre of mass, `h_i`
//! the axle's centre; +13.4 mm front, −11.6 mm rear per rad/s), the roll-rate-induced slip
//! that the linear model leaves out by design, and the axle forces roll the body about their
//! own centres, `N (h_r − h_f) / L` more than the linear model's roll moment (`N` the yaw
//! moment of the axle forces, `L` the wheelbase). Both act only while the car yaws and
//! rolls, so they leave a steady turn alone and lower the yaw resonance's peak f3: by
//! 2.3 points on the sedan (the roll-rate slip alone, taken out of the equations as a
//! trial, is 1.1 of them). Steering compliance, pitch and heave, the speed, the roll–yaw
//! product of inertia (zero in the sedan's file) and the tyres' load sensitivity (no static
//! toe or camber for a load change to act on) move the differences in f1, f3 and f4 by less
//! than 0.005 points at small amplitude, measured on the model linearised about the
//! straight run (whose f1, f3, f4 match the swept sine's: the estimator is not in the gap).
//! With these imposed (the spin inertia cut to a tenth, the roll axis made horizontal by
//! the contact paths' slopes) the steady yaw gain agrees to 0.4 % and the roll to 0.5 %
//! (0.01 % in the gain with a compliance of the K&C coefficients alone, the linear model's
//! own; the builder's matrices are the axle's whole tangent along the travel, with the
//! inclination per braking force and the wheel-centre motions the linear model lacks).
//! f1…f6 are compared with the linear model simulated on
//! the same input record and read by the same swept-sine H1 estimate (which on the linear
//! model is within 0.3 % of its analytic response), with the linear model's lateral
//! acceleration taken at the sprung mass centre as this model records it (`a_y − e φ''`,
//! `e` the centre's height above the roll axis: 2.2 % of `a_y` at 0.5 Hz): f1 −0.46 %,
//! f2 +0.41 %, f3 −0.68 %, f4 +0.78 %, f5 +0.60 %, f6 −0.14 % (with the roll axis
//! inclined as built f3 is −2.94 % and f4 +1.45 %). The yaw and roll inertias and the roll
//! damping agree; what is left on f3 is a sum of small terms of both signs (a tenth of the
//! spin inertia, the wheel-centre compliance, the tyres' vertical compliance and the 40 kg
//! of unsprung mass that remain, each a few tenths of a point).
//! Relaxation is one more difference: the tyres' lag (0.5 m of relaxation length at
//! 100 km/h) raises the yaw peak f3 by 34 % and the lag f5 by 8 %; a steady turn is the
//! same with and without it (within 1e-6, a test).
//! Each wheel's compliance deflection and its tyre forces are solved together as a fixed
//! point (a slip that does not lag sees the deflected wheel, a relaxed one the deflected
//! inclination through the first-order camber thrust `Kyγ Δγ`), by secant steps in the
//! lateral force and, where 20 of those have not converged (a very soft axle whose
//! compliance couples the three loads), by up to 40 further steps of Broyden's method; one
//! that does not converge to a millionth of the largest wheel load is
//! [`DynamicsError::ComplianceNotConverged`]. A wheel whose compliance steers it into its
//! force with a linear loop gain above one settles, if at all, only where its tyre's slope
//! has fallen below the inverse compliance: past the peak, the wheel flopped over (a test).
//!
//! # Units and conventions
//!
//! SI; ISO 8855 axes (x forward, y left, z up); corners fl, fr, rl, rr
//! ([`controls::WHEEL_NAMES`]); toe positive toe-in, camber positive top outboard, steer
//! positive to the left, tyre forces the ground's on the tyre.
//!
//! # References
//!
//! - Kane & Levinson, *Dynamics: Theory and Applications*, McGraw-Hill 1985 (Kane's equations).
//! - Pacejka, *Tire and Vehicle Dynamics*, 3rd ed., 2012 (slips §4.3.2; relaxation ch. 7).
//! - Hairer, Nørsett & Wanner, *Solving Ordinary Differential Equations I*, 2nd ed., 1993
//!   (the Runge–Kutta method).
//! - Cox & Matthews, *Exponential time differencing for stiff systems*, J. Comput. Phys. 176,
//!   2002 (ETDRK4, the steering column's integration).
//! - Blundell & Harty, *The Multibody Systems Approach to Vehicle Dynamics*, 2nd ed., 2014
//!   (suspension as K&C, travel stops).

pub mod controls;
pub mod driver;
pub mod equations;
mod error;
mod integrator;
pub mod manoeuvre;
pub mod maps;
pub mod metrics;
pub mod model;
pub mod simulate;
mod small_angle;
mod state;
mod steady;

pub use controls::{Controls, Driver, Observation, Sample, WHEEL_NAMES, WheelSample};
pub use equations::{ExactCompliance, TyreForces};
pub use error::DynamicsError;
pub use manoeuvre::{Manoeuvre, ManoeuvreError, Run, VehicleInfo};
pub use metrics::Metrics;
pub use model::VehicleModel;
pub use simulate::{Hooks, SimulationOptions, energy, initial_state, simulate, simulate_with};
pub use state::{N_STATE, State};
pub use steady::{SteadyOptions, SteadyState, steady_state};
