//! The crate's error type.

/// Everything that can go wrong in the handling model: bad parameters, a model that is
/// unstable (so that its frequency response means nothing), or a steady state beyond the tyres'
/// limit.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A parameter is out of its allowed range (or not finite).
    #[error("parameter `{name}` = {value} is invalid: {allowed}")]
    InvalidParameter {
        /// The parameter's name (as in [`crate::VehicleParams`] or a settings struct).
        name: &'static str,
        /// The value given.
        value: f64,
        /// What is allowed.
        allowed: &'static str,
    },

    /// Gravity overturns the sprung mass: the roll stiffness does not exceed `m_s g h_s`.
    #[error(
        "total roll stiffness {roll_stiffness_n_m_per_rad:.6e} N m/rad does not exceed the gravity \
         term m_s g h_s = {gravity_term_n_m_per_rad:.6e} N m/rad"
    )]
    RollDivergence {
        /// Front plus rear roll stiffness, N m/rad.
        roll_stiffness_n_m_per_rad: f64,
        /// `m_s g h_s`, N m/rad.
        gravity_term_n_m_per_rad: f64,
    },

    /// The compliance is so large that the effective axle cornering stiffness is not positive:
    /// `1 - C s - C_gamma g <= 0` (see [`crate::AxleParams::effective`]).
    #[error(
        "{axle} axle: compliance leaves no effective cornering stiffness (1 - C s - C_gamma g = {denominator:.6e})"
    )]
    ComplianceTooLarge {
        /// `"front"` or `"rear"`.
        axle: &'static str,
        /// The value of `1 - C s - C_gamma g`.
        denominator: f64,
    },

    /// The linear model is unstable at this speed (an eigenvalue with a non-negative real
    /// part, e.g. above the critical speed of an oversteering car).
    #[error(
        "the model is unstable at {speed_m_per_s:.6e} m/s (eigenvalue {real:.6e} {imag:+.6e}i 1/s)"
    )]
    Unstable {
        /// The speed, m/s.
        speed_m_per_s: f64,
        /// Real part of the offending eigenvalue, 1/s.
        real: f64,
        /// Imaginary part of the offending eigenvalue, rad/s.
        imag: f64,
    },

    /// A steady-state manoeuvre asks for more lateral force than an axle's tyres can give.
    #[error(
        "{axle} axle cannot reach lateral acceleration {lat_acc_m_per_s2:.3} m/s^2 (tyre limit)"
    )]
    BeyondTyreLimit {
        /// `"front"` or `"rear"`.
        axle: &'static str,
        /// The lateral acceleration asked for, m/s^2.
        lat_acc_m_per_s2: f64,
    },

    /// An iterative method did not reach its tolerance within its bound on iterations.
    #[error("{method} did not converge in {iterations} iterations (residual {residual:.3e})")]
    NoConvergence {
        /// Which method.
        method: &'static str,
        /// The bound that was reached.
        iterations: usize,
        /// The last residual (in the method's own unit), or the last step.
        residual: f64,
    },

    /// The inner wheel of an axle leaves the ground (vertical load not positive).
    #[error(
        "{axle} inner wheel lifts at lateral acceleration {lat_acc_m_per_s2:.6e} m/s^2 (load {load_n:.6e} N)"
    )]
    WheelLift {
        /// `"front"` or `"rear"`.
        axle: &'static str,
        /// The lateral acceleration, m/s^2.
        lat_acc_m_per_s2: f64,
        /// The inner wheel's vertical load, N.
        load_n: f64,
    },
}

/// Check that `value` is finite and strictly positive.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, Error> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(Error::InvalidParameter {
            name,
            value,
            allowed: "must be finite and > 0",
        })
    }
}

/// Check that `value` is finite and not negative.
pub(crate) fn non_negative(name: &'static str, value: f64) -> Result<f64, Error> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(Error::InvalidParameter {
            name,
            value,
            allowed: "must be finite and >= 0",
        })
    }
}

/// Check that `value` is finite.
pub(crate) fn finite(name: &'static str, value: f64) -> Result<f64, Error> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::InvalidParameter {
            name,
            value,
            allowed: "must be finite",
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn error_is_send_sync_static() {
        fn check<T: Send + Sync + 'static + std::error::Error>() {}
        check::<Error>();
    }

    #[test]
    fn messages_are_lowercase_and_carry_numbers() {
        let e = positive("speed_m_per_s", -3.0).unwrap_err();
        let msg = e.to_string();
        assert!(msg.contains("-3"));
        assert!(msg.starts_with("parameter"));
        assert!(!msg.ends_with('.'));
    }
}
