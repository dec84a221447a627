//! Newton's method on the equilibrium with Lagrange multipliers (the KKT system).
//!
//! Unknowns: the generalised coordinates of every body and the constraint multipliers. Each
//! iteration solves
//! `[[K_T, J^T], [J, 0]] [dq; dlambda] = -[r + J^T lambda; g]`
//! with nalgebra's dense LU (partial pivoting), then updates `t += dt`, `R <- exp([dxi]x) R`,
//! `lambda += dlambda`. The constraint rows are scaled by a typical stiffness so that both
//! blocks have comparable magnitudes (`J' = s J`, `lambda' = lambda / s`), which the pivoting
//! needs. Convergence: the force residual (moments divided by the model's length scale) below
//! `force_tolerance` times the force scale of the problem, and the constraints below
//! `constraint_tolerance_m`.
//!
//! The KKT matrix changes at every iteration (its Jacobian with the state), so the K&C path's
//! null-space reduction ([`crate::reduction`]) does not pay here; the one LU per step is
//! nalgebra's. Measured at the reference front axle's size (52 x 52, criterion, load average
//! 3.5 on 2 cores, two runs): nalgebra 11.8-13.0 us, faer 13.6-14.6 us.
//!
//! # References
//! Nocedal & Wright, *Numerical Optimization*, 2nd ed. (2006), section 18.1 (Newton's method on
//! the KKT conditions of an equality-constrained problem).

use nalgebra::{DMatrix, DVector};

use crate::assembly::assemble;
use crate::error::Error;
use crate::model::{Load, Model, State};

/// Tolerances and limits of Newton's method.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverSettings {
    /// Maximum Newton iterations.
    pub max_iterations: usize,
    /// Force residual tolerance relative to the force scale of the problem (largest of the
    /// loads, preloads and multipliers); dimensionless.
    pub force_tolerance: f64,
    /// Constraint residual tolerance. Unit: m.
    pub constraint_tolerance_m: f64,
    /// Largest translation of a Newton step; longer steps are shortened. Unit: m.
    pub max_step_m: f64,
    /// Largest rotation of a Newton step. Unit: rad.
    pub max_step_rad: f64,
}

impl Default for SolverSettings {
    fn default() -> Self {
        Self {
            max_iterations: 40,
            force_tolerance: 1e-11,
            constraint_tolerance_m: 1e-12,
            max_step_m: 0.05,
            max_step_rad: 0.2,
        }
    }
}

/// A converged equilibrium.
#[derive(Debug, Clone, PartialEq)]
pub struct Equilibrium {
    /// Pose of every body.
    pub state: State,
    /// Constraint multipliers (physical units: N for point constraints; the support force on
    /// the supported body is `-lambda`).
    pub multipliers: DVector<f64>,
    /// Newton iterations used.
    pub iterations: usize,
    /// Final relative force residual (dimensionless).
    pub force_residual: f64,
}

impl Equilibrium {
    /// The design state with zero multipliers.
    #[must_use]
    pub fn design(model: &Model) -> Self {
        Self {
            state: State::design(model),
            multipliers: DVector::zeros(model.n_constraints()),
            iterations: 0,
            force_residual: 0.0,
        }
    }
}

/// The force scale of a problem: the largest load, preload or multiplier, at least 1 N.
fn force_scale(model: &Model, loads: &[Load], lambda: &DVector<f64>) -> f64 {
    let mut s: f64 = 1.0;
    for l in loads {
        s = s
            .max(l.force.amax())
            .max(l.moment.amax() / model.length_scale_m);
    }
    for sp in &model.springs {
        s = s.max(sp.preload_n.abs());
    }
    for b in &model.bushings {
        for i in 0..3 {
            s = s
                .max(b.preload[i].abs())
                .max(b.preload[i + 3].abs() / model.length_scale_m);
        }
    }
    s.max(lambda.amax())
}

/// The relative force residual of `r + J^T lambda` (moments over the length scale) and the
/// largest constraint violation.
#[must_use]
pub fn residual_norms(
    model: &Model,
    state: &State,
    loads: &[Load],
    lambda: &DVector<f64>,
) -> (f64, f64) {
    let a = assemble(model, state, loads, Some(lambda), true);
    let f = &a.residual + a.jacobian.transpose() * lambda;
    let scale = force_scale(model, loads, lambda);
    let mut worst: f64 = 0.0;
    for b in 0..model.bodies.len() {
        for j in 0..3 {
            worst = worst
                .max(f[6 * b + j].abs())
                .max(f[6 * b + 3 + j].abs() / model.length_scale_m);
        }
    }
    (worst / scale, a.constraints.amax())
}

/// A typical stiffness for the constraint-row scaling: the mean absolute diagonal of `K`.
fn row_scale(k: &DMatrix<f64>) -> f64 {
    let n = k.nrows().max(1);
    let s = (0..k.nrows()).map(|i| k[(i, i)].abs()).sum::<f64>() / n as f64;
    if s > 0.0 { s } else { 1.0 }
}

/// The scaled KKT matrix `[[K, s J^T], [s J, 0]]` and the scale `s`.
#[must_use]
pub fn kkt_matrix(tangent: &DMatrix<f64>, jacobian: &DMatrix<f64>) -> (DMatrix<f64>, f64) {
    let n = tangent.nrows();
    let m = jacobian.nrows();
    let s = row_scale(tangent);
    let mut a = DMatrix::zeros(n + m, n + m);
    a.view_mut((0, 0), (n, n)).copy_from(tangent);
    for i in 0..m {
        for j in 0..n {
            let v = s * jacobian[(i, j)];
            a[(n + i, j)] = v;
            a[(j, n + i)] = v;
        }
    }
    (a, s)
}

/// Solve the static equilibrium of `model` under the dead `loads`, starting from `start`
/// (e.g. the design state, or the previous point of a sweep).
pub fn solve_equilibrium(
    model: &Model,
    loads: &[Load],
    start: &Equilibrium,
    settings: &SolverSettings,
) -> Result<Equilibrium, Error> {
    for l in loads {
        for v in l.force.iter().chain(l.moment.iter()) {
            if !v.is_finite() {
                return Err(Error::NotFinite {
                    what: "load component".to_owned(),
                    value: *v,
                });
            }
        }
    }
    let n = model.n_dof();
    let m = model.n_constraints();
    let mut state = start.state.clone();
    let mut lambda = start.multipliers.clone();
    let mut last_step = f64::INFINITY;
    for iteration in 0..=settings.max_iterations {
        let a = assemble(model, &state, loads, Some(&lambda), true);
        let f = &a.residual + a.jacobian.transpose() * &lambda;
        let scale = force_scale(model, loads, &lambda);
        let mut worst: f64 = 0.0;
        for b in 0..model.bodies.len() {
            for j in 0..3 {
                worst = worst
                    .max(f[6 * b + j].abs())
                    .max(f[6 * b + 3 + j].abs() / model.length_scale_m);
            }
        }
        let force_residual = worst / scale;
        let constraint_residual = a.constraints.amax();
        if !(force_residual.is_finite() && constraint_residual.is_finite()) {
            return Err(Error::NotConverged {
                iterations: iteration,
                force_residual,
                constraint_residual_m: constraint_residual,
                step_m: last_step,
            });
        }
        // Converged, or stalled at round-off (a step of a few ulps) with the residual already
        // below the 1e-9 that any converged state must meet.
        let stalled = last_step <= 1e-13 * model.length_scale_m
            && force_residual <= 1e-9
            && constraint_residual <= 1e-10;
        if (force_residual <= settings.force_tolerance
            && constraint_residual <= settings.constraint_tolerance_m)
            || stalled
        {
            return Ok(Equilibrium {
                state,
                multipliers: lambda,
                iterations: iteration,
                force_residual,
            });
        }
        if iteration == settings.max_iterations {
            return Err(Error::NotConverged {
                iterations: iteration,
                force_residual,
                constraint_residual_m: constraint_residual,
                step_m: last_step,
            });
        }
        let (kkt, s) = kkt_matrix(&a.tangent, &a.jacobian);
        let mut rhs = DVector::zeros(n + m);
        for i in 0..n {
            rhs[i] = -f[i];
        }
        for i in 0..m {
            rhs[n + i] = -s * a.constraints[i];
        }
        let Some(sol) = kkt.lu().solve(&rhs) else {
            return Err(Error::Singular { size: n + m });
        };
        // Shorten a step that is too long (translation or rotation) to keep Newton in range.
        let mut shrink: f64 = 1.0;
        for b in 0..model.bodies.len() {
            for j in 0..3 {
                shrink = shrink.min(settings.max_step_m / sol[6 * b + j].abs().max(1e-300));
                shrink = shrink.min(settings.max_step_rad / sol[6 * b + 3 + j].abs().max(1e-300));
            }
        }
        let shrink = shrink.min(1.0);
        let step: Vec<f64> = (0..n).map(|i| shrink * sol[i]).collect();
        last_step = (0..model.bodies.len())
            .flat_map(|b| (0..3).map(move |j| (b, j)))
            .map(|(b, j)| {
                step[6 * b + j]
                    .abs()
                    .max(step[6 * b + 3 + j].abs() * model.length_scale_m)
            })
            .fold(0.0, f64::max);
        state.apply_step(&step);
        for i in 0..m {
            lambda[i] += shrink * s * sol[n + i];
        }
    }
    unreachable!("the loop returns at max_iterations")
}
