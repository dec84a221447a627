//! Sensitivity of the six objectives to every bushing stiffness (paper Table 2).
//!
//! # The quantity
//!
//! The normalised sensitivity (elasticity) of objective `f_i` to stiffness `k_j`,
//!
//! ```text
//! E_ij = (df_i / f_i) / (dk_j / k_j) = (k_j / f_i) df_i/dk_j,
//! ```
//!
//! at the design (every stiffness as the vehicle file gives it). A value of 0.5 means a 1 %
//! stiffer bushing changes the objective by +0.5 %. The paper reports such a table for its
//! five most sensitive stiffnesses (Table 2) without saying how it normalises; the elasticity
//! is the standard dimensionless choice (Saltelli et al. 2008, *Global Sensitivity Analysis*,
//! section 1.2.1, "sigma-normalised derivatives" use the same scaling with standard
//! deviations in place of values).
//!
//! # How it is computed
//!
//! By the chain rule, `k_j df_i/dk_j = sum_c (df_i/dc) (k_j dc/dk_j)`. The K&C source gives the
//! logarithmic derivatives `d_j = k_j dc/dk_j` of all fourteen coefficients analytically
//! ([`KcModel::coefficient_derivatives`]: the compliance crate differentiates through the
//! converged equilibrium). The handling model is then differentiated along each `d_j` by a
//! central difference of the (cheap, smooth) objectives:
//!
//! ```text
//! k_j df_i/dk_j ~ [f_i(c + h d_j) - f_i(c - h d_j)] / (2 h),   h = 1e-3,
//! ```
//!
//! a directional derivative, two handling evaluations per stiffness and no per-coefficient
//! step size to choose (the step is 0.1 % of the stiffness in the linearised coefficients). The
//! truncation error is `O(h^2)`: against `h = 1e-2` the elasticities of f1, f2, f3, f5, f6
//! change by at most 2e-5 of their value, so at `h = 1e-3` it is about 2e-7; round-off stays
//! near 1e-12 absolute, so even elasticities of 1e-10 keep two or three digits.
//!
//! f4, the yaw-rate resonance frequency, is the exact stationary point of the gain (a root
//! found to machine precision, see `kandc_handling3dof::objectives`), so it is differenced
//! like the others with the same step. A test compares every
//! elasticity with central finite differences of the whole chain (each stiffness scaled by
//! `1 +- h`, every coefficient recomputed by the solver), and f4's at `h = 1e-3` with
//! `h = 1e-4`.
//!
//! # Ranking and choice (the rule)
//!
//! The influence of stiffness `k_j` is `max_i |E_ij|` over the six objectives. Stiffnesses are
//! sorted by decreasing influence; equal influences are ordered by name. The `n` most
//! influential are the optimisation variables (five by default, as in the paper).

use serde::Serialize;

use crate::error::StudyError;
use kandc_vehicle::{Chain, N_OBJECTIVES};
use kandc_vehicle::{KcModel, StiffnessId};

/// Step in `ln k` of the directional central difference of the handling model.
pub const SENSITIVITY_STEP: f64 = 1e-3;

/// Number of stiffnesses chosen for the optimisation by default (paper: five).
pub const DEFAULT_SELECTED: usize = 5;

/// One stiffness's elasticities.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StiffnessSensitivity {
    /// Which stiffness.
    pub stiffness: StiffnessId,
    /// Its name, `bushing.direction`.
    pub name: String,
    /// Its design value (N/m or N m/rad).
    pub design_value: f64,
    /// `E_ij` for f1...f6.
    pub elasticity: [f64; N_OBJECTIVES],
    /// `max_i |E_ij|`.
    pub influence: f64,
}

/// Every stiffness's elasticities, sorted by influence (the ranking rule in the module doc).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SensitivityTable {
    /// The design's f1...f6.
    pub objectives: [f64; N_OBJECTIVES],
    /// One row per stiffness, most influential first.
    pub rows: Vec<StiffnessSensitivity>,
}

impl SensitivityTable {
    /// The `n` most influential stiffnesses (fewer if the vehicle has fewer).
    #[must_use]
    pub fn most_influential(&self, n: usize) -> Vec<StiffnessId> {
        self.rows
            .iter()
            .take(n)
            .map(|r| r.stiffness.clone())
            .collect()
    }
}

/// Sort rows by decreasing influence, ties by name (the documented rule).
pub fn rank(rows: &mut [StiffnessSensitivity]) {
    rows.sort_by(|a, b| {
        b.influence
            .total_cmp(&a.influence)
            .then_with(|| a.name.cmp(&b.name))
    });
}

fn elasticities(
    derivative: &[f64; N_OBJECTIVES],
    f: &[f64; N_OBJECTIVES],
) -> Result<[f64; N_OBJECTIVES], StudyError> {
    let mut e = [0.0; N_OBJECTIVES];
    for i in 0..N_OBJECTIVES {
        if f[i] == 0.0 || !f[i].is_finite() {
            return Err(StudyError::DegenerateObjective {
                index: i + 1,
                value: f[i],
                what: "an elasticity",
            });
        }
        e[i] = derivative[i] / f[i];
    }
    Ok(e)
}

fn row(
    stiffness: &StiffnessId,
    design_value: f64,
    derivative: &[f64; N_OBJECTIVES],
    f: &[f64; N_OBJECTIVES],
) -> Result<StiffnessSensitivity, StudyError> {
    let elasticity = elasticities(derivative, f)?;
    let influence = elasticity.iter().fold(0.0_f64, |m, e| m.max(e.abs()));
    Ok(StiffnessSensitivity {
        stiffness: stiffness.clone(),
        name: stiffness.name(),
        design_value,
        elasticity,
        influence,
    })
}

/// The sensitivity table of a chain: analytic coefficient derivatives through the handling
/// model (module doc).
pub fn sensitivity<M: KcModel>(chain: &Chain<M>) -> Result<SensitivityTable, StudyError> {
    let (kc0, derivatives) = chain.model.coefficient_derivatives()?;
    let design_values = chain.model.design_values();
    let f0 = chain.objectives_of_kc(&kc0)?;
    let h = SENSITIVITY_STEP;
    let mut rows = Vec::with_capacity(derivatives.len());
    for (j, (stiffness, d)) in chain.stiffnesses().iter().zip(&derivatives).enumerate() {
        let central = |h: f64| -> Result<[f64; N_OBJECTIVES], StudyError> {
            let fp = chain.objectives_of_kc(&kc0.plus_scaled(d, h))?;
            let fm = chain.objectives_of_kc(&kc0.plus_scaled(d, -h))?;
            Ok(std::array::from_fn(|i| (fp[i] - fm[i]) / (2.0 * h)))
        };
        let df = central(h)?;
        rows.push(row(
            stiffness,
            design_values.get(j).copied().unwrap_or(f64::NAN),
            &df,
            &f0,
        )?);
    }
    rank(&mut rows);
    Ok(SensitivityTable {
        objectives: f0,
        rows,
    })
}

/// The elasticities of f1...f6 to stiffness `j` by central finite differences of the whole
/// chain: the stiffness scaled by `1 + h` and `1 - h`, every coefficient recomputed. The
/// independent check of [`sensitivity`] (and a fallback for a K&C source without
/// derivatives); `h` of 1e-3 to 1e-2 suits the solver's tolerances.
pub fn finite_difference_elasticities<M: KcModel>(
    chain: &Chain<M>,
    j: usize,
    h: f64,
) -> Result<[f64; N_OBJECTIVES], StudyError> {
    let mut s = chain.design_scales();
    let f0 = chain.objectives(&s)?;
    s[j] = 1.0 + h;
    let fp = chain.objectives(&s)?;
    s[j] = 1.0 - h;
    let fm = chain.objectives(&s)?;
    // d f / d ln k = [f(k(1+h)) - f(k(1-h))] / (2h) to O(h^2) (d ln k = dk / k).
    let df: [f64; N_OBJECTIVES] = std::array::from_fn(|i| (fp[i] - fm[i]) / (2.0 * h));
    elasticities(&df, &f0)
}

#[cfg(test)]
// Reason: the hand-made values are exact in binary.
#[allow(clippy::float_cmp)]
mod tests {
    use super::*;
    use kandc_bushing::Direction;

    fn r(name: &str, influence: f64) -> StiffnessSensitivity {
        StiffnessSensitivity {
            stiffness: StiffnessId {
                axle: "front".into(),
                bushing: name.into(),
                direction: Direction::X,
            },
            name: format!("{name}.x"),
            design_value: 1.0,
            elasticity: [influence, 0.0, 0.0, 0.0, 0.0, 0.0],
            influence,
        }
    }

    #[test]
    fn ranking_is_by_influence_then_name() {
        let mut rows = vec![r("b", 0.1), r("c", 0.5), r("a", 0.5), r("d", 0.05)];
        rank(&mut rows);
        let names: Vec<_> = rows.iter().map(|r| r.name.as_str()).collect();
        assert_eq!(names, ["a.x", "c.x", "b.x", "d.x"]);
    }

    #[test]
    fn elasticity_is_the_log_derivative_over_the_value() {
        // f = 2 k^0.5 at k = 4 is 4; k df/dk = 0.5 f = 2, so E = 0.5 (hand calculation).
        let e = elasticities(
            &[2.0, -1.0, 0.0, 0.0, 0.0, 0.0],
            &[4.0, 2.0, 1.0, 1.0, 1.0, 1.0],
        )
        .unwrap();
        assert_eq!(e[0], 0.5);
        assert_eq!(e[1], -0.5);
        let err = elasticities(&[1.0; 6], &[1.0, 0.0, 1.0, 1.0, 1.0, 1.0]).unwrap_err();
        assert!(matches!(
            err,
            StudyError::DegenerateObjective { index: 2, .. }
        ));
    }
}
