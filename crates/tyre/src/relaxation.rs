//! First-order slip relaxation for time-domain use: the slips the tyre force sees lag the
//! kinematic slips by a relaxation length, so that the force builds up over a rolled
//! distance rather than instantly.
//!
//! The single-contact-point transient model (Pacejka, *Tire and Vehicle Dynamics*, 3rd ed.,
//! 2012, ch. 7, the first-order relaxation of the deflection of the contact point, written
//! in slip form as MF-Tyre's non-lagging-with-relaxation mode does):
//!
//! ```text
//! σκ dκ'/dt + |Vx| κ' = |Vx| κ        σα dα'/dt + |Vx| α' = |Vx| α
//! ```
//!
//! with `σκ`, `σα` the relaxation lengths ([`Pac2002::longitudinal_relaxation_length`],
//! [`Pac2002::lateral_relaxation_length`]) and `κ'`, `α'` the slips the steady-state
//! equations are then evaluated at. Over one step `h` with the inputs held, the exact
//! solution is `x' ← x + (x' − x) exp(−|Vx| h / σ)`, stable for any step. A zero relaxation
//! length (a file without `PTX*` or `PTY*`) means no lag: `x' = x`.

use crate::error::Error;
use crate::params::Pac2002;
use crate::steady::SlipInput;

/// The relaxed (lagging) slips `κ'` and `α'`: the state of the transient model.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RelaxedSlip {
    /// Relaxed slip ratio `κ'`, 1.
    pub slip_ratio: f64,
    /// Relaxed slip angle `α'`, rad.
    pub slip_angle_rad: f64,
}

fn rate(speed: f64, sigma: f64, target: f64, state: f64) -> f64 {
    if sigma > 0.0 {
        speed.abs() / sigma * (target - state)
    } else {
        0.0
    }
}

fn relax(speed: f64, sigma: f64, dt: f64, target: f64, state: f64) -> f64 {
    if sigma > 0.0 {
        target + (state - target) * (-speed.abs() * dt / sigma).exp()
    } else {
        target
    }
}

impl RelaxedSlip {
    /// The state at steady state for `input`: the kinematic slips themselves.
    #[must_use]
    pub fn steady(input: &SlipInput) -> Self {
        Self {
            slip_ratio: input.slip_ratio,
            slip_angle_rad: input.slip_angle_rad,
        }
    }

    /// The time derivatives `(dκ'/dt, dα'/dt)`, 1/s and rad/s, for the kinematic slips, load,
    /// camber and speed of `input` (for an integrator of the caller's own). A zero
    /// relaxation length gives a zero rate (the state is then set, not integrated: use
    /// [`Self::step`]).
    #[must_use]
    pub fn derivative(&self, tyre: &Pac2002, input: &SlipInput) -> (f64, f64) {
        let fz = input.fz_n.max(0.0);
        let s_k = tyre.longitudinal_relaxation_length(fz);
        let s_a = tyre.lateral_relaxation_length(fz, input.camber_rad);
        (
            rate(input.speed_m_per_s, s_k, input.slip_ratio, self.slip_ratio),
            rate(
                input.speed_m_per_s,
                s_a,
                input.slip_angle_rad,
                self.slip_angle_rad,
            ),
        )
    }

    /// Advance the state by `dt_s` (s, ≥ 0) with the inputs of `input` held (exact solution of
    /// the linear equations above).
    pub fn step(&mut self, tyre: &Pac2002, input: &SlipInput, dt_s: f64) -> Result<(), Error> {
        if !dt_s.is_finite() {
            return Err(Error::NonFiniteInput { name: "dt_s" });
        }
        if dt_s < 0.0 {
            return Err(Error::InvalidInput {
                name: "dt_s",
                value: dt_s,
                reason: "a time step is zero or more seconds",
            });
        }
        let fz = input.fz_n.max(0.0);
        let s_k = tyre.longitudinal_relaxation_length(fz);
        let s_a = tyre.lateral_relaxation_length(fz, input.camber_rad);
        let v = input.speed_m_per_s;
        self.slip_ratio = relax(v, s_k, dt_s, input.slip_ratio, self.slip_ratio);
        self.slip_angle_rad = relax(v, s_a, dt_s, input.slip_angle_rad, self.slip_angle_rad);
        Ok(())
    }

    /// `input` with its slips replaced by the relaxed ones: what to pass to
    /// [`Pac2002::evaluate`] in a time-domain model.
    #[must_use]
    pub fn relaxed_input(&self, input: &SlipInput) -> SlipInput {
        SlipInput {
            slip_ratio: self.slip_ratio,
            slip_angle_rad: self.slip_angle_rad,
            ..*input
        }
    }
}
