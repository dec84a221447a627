//! Drivers: what turns an [`Observation`] into [`Controls`] during a run.
//!
//! - [`OpenLoop`]: a prescribed steering-wheel angle ([`SteeringProfile`]) with a speed
//!   controller ([`SpeedController`]) holding, ramping or releasing the throttle;
//! - [`PathFollower`]: a single-point preview path follower (module [`preview`]) with a speed
//!   controller.
//!
//! Both are deterministic: their state changes only at the control samples, in time order.

pub mod preview;
pub mod speed;
pub mod steering;

pub use preview::{Neuromuscular, Path, PathFollower, PreviewGains, Release};
pub use speed::{SpeedController, SpeedGains, SpeedPlan};
pub use steering::SteeringProfile;

use crate::controls::{Controls, Driver, Observation};

/// A prescribed steering-wheel angle with a speed controller.
#[derive(Debug, Clone, PartialEq)]
pub struct OpenLoop {
    /// The steering-wheel angle in time.
    pub steering: SteeringProfile,
    /// The throttle and brake.
    pub speed: SpeedController,
}

impl Driver for OpenLoop {
    fn controls(&mut self, o: &Observation) -> Controls {
        let f = self.speed.force_n(o.time_s, o.speed_m_per_s);
        self.speed.controls(f, self.steering.angle_rad(o.time_s))
    }
}

/// The driver of one run of a manoeuvre.
// Reason: one driver per run, a few per manoeuvre; boxing would buy nothing.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, PartialEq)]
pub enum ManoeuvreDriver {
    /// Open-loop steering.
    OpenLoop(OpenLoop),
    /// Closed-loop path following.
    PathFollower(PathFollower),
}

impl Driver for ManoeuvreDriver {
    fn controls(&mut self, o: &Observation) -> Controls {
        match self {
            Self::OpenLoop(d) => d.controls(o),
            Self::PathFollower(d) => d.controls(o),
        }
    }

    fn finished(&self) -> bool {
        match self {
            Self::OpenLoop(_) => false,
            Self::PathFollower(d) => d.finished(),
        }
    }
}
