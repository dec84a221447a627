//! The crate's error type.

/// Everything that can go wrong in `kandc-compliance`.
///
/// Every variant carries the numbers a caller needs to see what failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// Newton's method on the equilibrium did not reach the tolerances.
    #[error(
        "equilibrium did not converge after {iterations} iterations (relative force residual \
         {force_residual:.3e}, constraint residual {constraint_residual_m:.3e} m, last step \
         {step_m:.3e} m)"
    )]
    NotConverged {
        /// Newton iterations done.
        iterations: usize,
        /// Largest generalised force residual over the force scale of the problem (moments
        /// divided by the model's length scale); dimensionless.
        force_residual: f64,
        /// Largest constraint violation. Unit: m (or rad for orientation constraints).
        constraint_residual_m: f64,
        /// Largest component of the last Newton step (translations in m, rotations in rad
        /// times the length scale).
        step_m: f64,
    },

    /// The linearised equilibrium (KKT) matrix is singular: a mechanism is left free (a body
    /// held by nothing in some direction) or constraints are redundant.
    #[error(
        "the equilibrium matrix ({size}x{size}) is singular: a body is free or constraints are redundant"
    )]
    Singular {
        /// Order of the matrix.
        size: usize,
    },

    /// A load or stiffness that must be finite is not.
    #[error("{what} = {value} is not allowed: it must be a finite number")]
    NotFinite {
        /// What the number is.
        what: String,
        /// The value given.
        value: f64,
    },

    /// A stiffness scale factor that must be a finite number greater than zero is not.
    #[error(
        "stiffness scale factor of bushing `{bushing}` in direction {direction} = {value} is not allowed: it must be finite and greater than zero"
    )]
    BadScale {
        /// Bushing name.
        bushing: String,
        /// Direction (x, y, z, tx, ty, tz).
        direction: String,
        /// The value given.
        value: f64,
    },

    /// The scale-factor table does not have one row per bushing of the axle.
    #[error("{given} rows of bushing scale factors given, the axle has {expected} bushings")]
    ScaleCount {
        /// Rows given.
        given: usize,
        /// Bushings of the axle.
        expected: usize,
    },

    /// The suspension description is not one this crate can build.
    #[error("suspension `{axle}` cannot be built: {reason}")]
    Build {
        /// Axle (front, rear).
        axle: String,
        /// What is wrong.
        reason: String,
    },

    /// A sweep range that is empty, reversed or not finite.
    #[error("load range {min}:{max}:{step} is not allowed: {reason}")]
    BadRange {
        /// First value.
        min: f64,
        /// Last value.
        max: f64,
        /// Step.
        step: f64,
        /// What is wrong.
        reason: String,
    },
}

#[cfg(test)]
mod tests {
    #[test]
    fn error_is_send_sync_static() {
        fn check<T: Send + Sync + 'static>() {}
        check::<super::Error>();
    }
}
