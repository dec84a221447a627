//! The crate's error type.

/// Everything that can go wrong in a simulation: bad input data, a run that leaves the
/// model's range (a non-finite state, a divergence), a failed exact-compliance solve or a
/// steady state that cannot be reached.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum DynamicsError {
    /// An input is out of its allowed range (or not finite).
    #[error("input `{name}` = {value:.6e} is invalid: {reason}")]
    InvalidInput {
        /// The input's name (a field of the model or the options).
        name: String,
        /// The value given (a count for tables).
        value: f64,
        /// What is allowed.
        reason: &'static str,
    },

    /// A state variable or a derivative became non-finite.
    #[error("the state became non-finite at t = {time_s:.6e} s ({what})")]
    NonFinite {
        /// Time of the step that produced it, s.
        time_s: f64,
        /// Which quantity.
        what: &'static str,
    },

    /// The run left the range the model is meant for (the vehicle rolled over, a wheel left
    /// its travel range by far, the speed ran away).
    #[error("the run diverged at t = {time_s:.6e} s: {what} = {value:.6e} is beyond {limit:.6e}")]
    Diverged {
        /// Time, s.
        time_s: f64,
        /// Which quantity.
        what: &'static str,
        /// Its value (SI).
        value: f64,
        /// The limit it crossed (SI).
        limit: f64,
    },

    /// The exact-compliance solver failed.
    #[error("the exact compliance solve failed at t = {time_s:.6e} s: {message}")]
    Compliance {
        /// Time, s.
        time_s: f64,
        /// The solver's message.
        message: String,
    },

    /// The fixed point of the compliance deflections and the tyre forces did not converge.
    #[error(
        "the compliance fixed point did not converge at t = {time_s:.6e} s: the loads still moved by {change_n:.6e} N after {iterations} iterations"
    )]
    ComplianceNotConverged {
        /// Time, s.
        time_s: f64,
        /// The largest change of a tyre load in the last iteration, N (N m for `Mz`).
        change_n: f64,
        /// Iterations made.
        iterations: usize,
    },

    /// The static equilibrium (the initial state) was not found.
    #[error("no static equilibrium: residual {residual:.6e} after {iterations} Newton iterations")]
    NoEquilibrium {
        /// The largest acceleration left, m/s^2 or rad/s^2.
        residual: f64,
        /// Iterations made.
        iterations: usize,
    },

    /// The steady-state search did not reach the asked lateral acceleration.
    #[error(
        "no steady state at {target_m_per_s2:.6e} m/s^2: reached {reached_m_per_s2:.6e} m/s^2 with a steering-wheel angle of {steering_wheel_rad:.6e} rad"
    )]
    SteadyStateNotReached {
        /// The asked lateral acceleration, m/s^2.
        target_m_per_s2: f64,
        /// The one reached at the last try, m/s^2.
        reached_m_per_s2: f64,
        /// The steering-wheel angle of the last try, rad.
        steering_wheel_rad: f64,
    },
}
