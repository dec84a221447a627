//! What a driver commands and what it observes: the interface between the vehicle model and
//! the manoeuvres (prescribed inputs and closed-loop drivers).
//!
//! Axes: ISO 8855. The earth-fixed frame has x along the vehicle's initial heading, y to its
//! left, z up; the vehicle frame is x forward, y left, z up. Angles are positive
//! anticlockwise seen from above (yaw, steer) or by the right-hand rule about x (roll, right
//! side down for a positive roll) and y (pitch, nose down). SI units throughout.

/// Wheel order of every per-wheel array: front left, front right, rear left, rear right.
pub const WHEEL_NAMES: [&str; 4] = ["fl", "fr", "rl", "rr"];

/// What the driver commands at an instant (held constant until the next control sample).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Controls {
    /// Steering-wheel angle. Unit: rad, positive anticlockwise as the driver sees it (steers
    /// the car to the left).
    pub steering_wheel_rad: f64,
    /// Drive torque at each wheel, in the order of [`WHEEL_NAMES`]. Unit: N m, positive
    /// drives the car forward.
    pub drive_torque_n_m: [f64; 4],
    /// Brake torque at each wheel, in the order of [`WHEEL_NAMES`]. Unit: N m, not negative;
    /// it opposes the wheel's spin.
    pub brake_torque_n_m: [f64; 4],
}

/// What a driver sees of the vehicle at a control sample.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Observation {
    /// Time since the start of the run. Unit: s.
    pub time_s: f64,
    /// Position of the vehicle's centre of mass in the earth-fixed frame. Unit: m.
    pub x_m: f64,
    /// Position of the vehicle's centre of mass in the earth-fixed frame. Unit: m.
    pub y_m: f64,
    /// Heading (yaw angle) from the earth-fixed x axis. Unit: rad.
    pub yaw_rad: f64,
    /// Forward speed of the centre of mass along the vehicle's x axis. Unit: m/s.
    pub speed_m_per_s: f64,
    /// Lateral velocity of the centre of mass along the vehicle's y axis. Unit: m/s.
    pub lateral_velocity_m_per_s: f64,
    /// Yaw rate. Unit: rad/s.
    pub yaw_rate_rad_per_s: f64,
    /// Longitudinal acceleration of the centre of mass in the vehicle frame. Unit: m/s^2.
    pub long_acc_m_per_s2: f64,
    /// Lateral acceleration of the centre of mass in the vehicle frame. Unit: m/s^2.
    pub lat_acc_m_per_s2: f64,
    /// Roll angle of the sprung body. Unit: rad.
    pub roll_rad: f64,
    /// Steering-wheel angle actually reached (after the column's compliance). Unit: rad.
    pub steering_wheel_rad: f64,
}

/// A driver: prescribed inputs (open loop) or a controller (closed loop).
///
/// The simulation calls [`Driver::controls`] once per control sample, in time order, and
/// holds the returned controls until the next sample, so a stateful controller is
/// deterministic.
pub trait Driver {
    /// The controls from this sample on.
    fn controls(&mut self, observation: &Observation) -> Controls;

    /// Whether the run is over at the sample just observed: the manoeuvre has recorded all
    /// that its metrics read (the constant-radius run a while past its limit). The run then
    /// ends with that sample, before its duration. `false` by default: the run lasts its
    /// duration.
    fn finished(&self) -> bool {
        false
    }
}

/// One recorded instant of a run: what the history CSV and the metrics read. SI units.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sample {
    /// The vehicle as the driver saw it.
    pub observation: Observation,
    /// Body sideslip angle at the centre of mass, atan2(v, u). Unit: rad.
    pub sideslip_rad: f64,
    /// Pitch angle of the sprung body, positive nose down. Unit: rad.
    pub pitch_rad: f64,
    /// Per wheel, in the order of [`WHEEL_NAMES`].
    pub wheels: [WheelSample; 4],
}

/// One wheel at a recorded instant. SI units, vehicle-frame sign conventions.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelSample {
    /// Vertical tyre load (ground on tyre, positive up). Unit: N.
    pub fz_n: f64,
    /// Slip angle (ISO 8855: positive when the contact-patch velocity points to the left of
    /// the wheel heading). Unit: rad.
    pub slip_angle_rad: f64,
    /// Longitudinal slip ratio, positive when driving. Dimensionless.
    pub slip_ratio: f64,
    /// Toe angle, positive toe-in. Unit: rad.
    pub toe_rad: f64,
    /// Camber angle, positive top outboard. Unit: rad.
    pub camber_rad: f64,
    /// Wheel travel from design, positive in bump (wheel up relative to body). Unit: m.
    pub travel_m: f64,
}
