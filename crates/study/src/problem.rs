//! The bushing optimisation problem (paper eqs 80-81) as a `kandc_moea::Problem`.
//!
//! Variables `x_i` are scale factors on the chosen stiffnesses (1 = the vehicle as given),
//! within `[lower, upper]`. The paper's bounds are `[0, 2.5]` (eq 81); a zero stiffness turns
//! a bushing into a free joint, so that the linkage becomes a mechanism and the equilibrium has
//! no unique solution. We use [`DEFAULT_LOWER_BOUND`] = 0.08 instead: the softest a real
//! bush reaches inside the default geometry envelope of [`crate::variables`] (each dimension
//! within 20 % of the design bush, the softest compound of 0.3 `MPa`), relative to its design
//! bush: over the reference car's bushes and directions the softest such stiffness is 0.073
//! of its design value (tested), rounded up to two digits. The paper's Table 3 goes to 0.001 (on `K_A3^tz`), a stiffness no
//! rubber bush of that size has; `--bounds 0.001:2.5` still gives it.
//!
//! Objectives are f1...f6 in their own units, f4 maximised, the others minimised (eq 80).
//!
//! # Constraints (`g_j <= 0` feasible; Deb 2000 constraint domination)
//!
//! `g_0` carries failure: an evaluation whose chain fails (an equilibrium that does not
//! converge, an unstable or roll-divergent handling model, a non-finite objective) returns
//! `g_0 = FAILED_VIOLATION` and the original vehicle's objectives as finite stand-ins;
//! constraint domination ranks it behind every feasible point, and behind every point that
//! only violates `g_1`, whatever those values are, and the run goes on. A successful
//! evaluation returns `g_0 = 0`.
//!
//! `g_1` keeps the K&C inside the range where the linear compliance model means something.
//! One wheel's lateral force with compliance is `Fy = C alpha / (1 - C s - C_gamma g)`
//! (`kandc_handling3dof::AxleParams::effective`, paper eqs 69-71): the suspension multiplies
//! the tyre's cornering stiffness by the *compliance factor* `A = 1 / (1 - C s - C_gamma g)`.
//! `A > 1` is positive feedback (compliance steer towards the force: oversteer at the front,
//! in-phase understeer at the rear), `A < 1` is negative feedback. Without camber terms the
//! compliance steer is `delta_c = s Fy = (A - 1) alpha`: at `A = 2` the wheel already steers
//! itself by as much as its kinematic slip angle, and as `1 - C s - C_gamma g` falls towards 0
//! the linear model predicts an axle many times stiffer than its tyres (yaw modes of tens of
//! hertz, a yaw-rate gain still rising at 3 Hz, lateral acceleration ahead of the steering),
//! which no bushing gives within its linear range. Scaling bushings to a few thousandths of
//! their stiffness reaches exactly such designs, and the optimiser rewards them (f4 at the
//! band edge, negative f6). So
//!
//! ```text
//! g_1 = max over both axles of |ln A| - ln A_max <= 0,
//! ```
//!
//! that is `1/A_max <= A <= A_max`: compliance may change an axle's effective cornering
//! stiffness at most by the factor `A_max` either way ([`DEFAULT_MAX_COMPLIANCE_FACTOR`] = 2;
//! the reference sedan has `A` = 0.67 at the front, its compliance understeer, and 1.32 at the
//! rear). With `A_max = 2` the range is exactly `|A - 1| <= min(1, A)`: the compliance steer
//! `(A - 1) alpha` (camber compliance counted as its steer equivalent) is never larger than the
//! kinematic slip `alpha` (the bound at `A = 2`) nor than the tyre's own slip `A alpha` (the
//! bound at `A = 1/2`, where compliance cancels half the kinematic slip). The value 2 is a
//! judgement, not the point where the model breaks: on an earlier reference car, a scale-factor
//! study without the limit had points with `A` between 2 and 3 that behaved normally, and the
//! artefacts above appeared from about `A` = 2 at the front with `A` >= 3.3 at the rear. On the
//! current reference sedan the default study does not reach the limit (`A_max = inf` returns
//! the same design), and a scale-factor study down to 0.001 without it, the K&C windows in the
//! loop, has no f4 at the band edge and no negative f6 in its Pareto set. In `ln A` the
//! violation is graded and symmetric, so selection is pushed back towards the range from either
//! side; it is capped at
//! `FAILED_VIOLATION / 2` (an `A` that overflows), so failures still rank last. The limit is
//! ours, not the paper's (the paper bounds the scale factors only); `A_max = inf` turns it off.
//!
//! `g_2` (only when the engineering constraints are checked in the loop, [`InLoop`]) is the
//! summed relative violation of [`crate::constraints`] at the candidate, 0 when all hold; in
//! the full-vehicle loop mode it includes the full-vehicle constraints (two manoeuvres in the
//! non-linear model per evaluation).

use kandc_handling3dof::{AxleParams, VehicleParams};
use kandc_moea::{Problem, Sense};

use kandc_vehicle::KcModel;
use kandc_vehicle::{Chain, N_OBJECTIVES};

use crate::constraints::AxleModels;
use crate::variables::DesignSpace;

/// Default lower bound of a scale factor (see the module doc).
pub const DEFAULT_LOWER_BOUND: f64 = 0.08;
/// Upper bound of a scale factor (paper eq 81).
pub const DEFAULT_UPPER_BOUND: f64 = 2.5;

/// Default largest factor by which compliance may change an axle's effective cornering
/// stiffness, either way (the module doc's `A_max`).
pub const DEFAULT_MAX_COMPLIANCE_FACTOR: f64 = 2.0;

/// `g_0` of a failed evaluation: larger than any `g_1` (`|ln A|` of a finite positive `A` is
/// below 745), so that failures rank behind every point that merely leaves the K&C range.
pub const FAILED_VIOLATION: f64 = 1e6;

/// The compliance factors `A = 1 / (1 - C s - C_gamma g)` (dimensionless) of the front and rear
/// axle (module doc): each axle's effective cornering stiffness over its two tyres' own. The handling
/// model's error (`ComplianceTooLarge`) when an axle's denominator is not positive.
pub fn compliance_factors(p: &VehicleParams) -> Result<[f64; 2], crate::StudyError> {
    let factor = |axle: &AxleParams, name| {
        axle.effective(name)
            .map(|e| e.cornering_n_per_rad / (2.0 * axle.cornering_stiffness_n_per_rad))
            .map_err(|e| crate::StudyError::handling("the compliance factors", e))
    };
    Ok([factor(&p.front, "front")?, factor(&p.rear, "rear")?])
}

/// Sense of f1...f6 (paper eq 80: f4 maximised).
pub const SENSES: [Sense; N_OBJECTIVES] = [
    Sense::Minimize,
    Sense::Minimize,
    Sense::Minimize,
    Sense::Maximize,
    Sense::Minimize,
    Sense::Minimize,
];

/// Sense of each objective, `None` for one the optimiser does not see (a subset of f1...f6).
pub type Selection = [Option<Sense>; N_OBJECTIVES];

/// All six objectives in the paper's senses ([`SENSES`]).
pub const ALL_OBJECTIVES: Selection = [
    Some(Sense::Minimize),
    Some(Sense::Minimize),
    Some(Sense::Minimize),
    Some(Sense::Maximize),
    Some(Sense::Minimize),
    Some(Sense::Minimize),
];

/// The engineering constraints checked inside the loop (`g_2`, the summed relative violation
/// of [`crate::constraints`]), with the original vehicle's K&C they compare with.
#[derive(Debug, Clone)]
pub struct InLoop {
    /// The limits.
    pub settings: crate::constraints::ConstraintSettings,
    /// The original vehicle's K&C.
    pub original: kandc_kinematics::VehicleKc,
    /// The original car's full-vehicle values when the full-vehicle constraints are checked
    /// in the loop ([`crate::constraints::full_vehicle::FullVehicleMode::Loop`]).
    pub full_vehicle: Option<crate::constraints::full_vehicle::FullVehicleValues>,
}

/// The bushing optimisation problem of one chain.
#[derive(Debug)]
pub struct BushingProblem<'a, M> {
    chain: &'a Chain<M>,
    space: DesignSpace,
    original: [f64; N_OBJECTIVES],
    max_compliance_factor: f64,
    selection: Selection,
    in_loop: Option<InLoop>,
}

impl<'a, M: KcModel + AxleModels> BushingProblem<'a, M> {
    /// Scale factors on stiffnesses `vars` (indices into `chain.stiffnesses()`) within
    /// `[lower, upper]`; `original` are the vehicle's own objectives (the stand-ins of a failed
    /// evaluation); the compliance factor is limited to [`DEFAULT_MAX_COMPLIANCE_FACTOR`].
    pub fn new(
        chain: &'a Chain<M>,
        vars: Vec<usize>,
        lower: f64,
        upper: f64,
        original: [f64; N_OBJECTIVES],
    ) -> Self {
        Self::with_space(chain, DesignSpace::Scale { vars, lower, upper }, original)
    }

    /// The problem on any design space ([`crate::variables`]).
    pub fn with_space(
        chain: &'a Chain<M>,
        space: DesignSpace,
        original: [f64; N_OBJECTIVES],
    ) -> Self {
        Self {
            chain,
            space,
            original,
            max_compliance_factor: DEFAULT_MAX_COMPLIANCE_FACTOR,
            selection: ALL_OBJECTIVES,
            in_loop: None,
        }
    }

    /// The same problem with `A_max = max_factor` (> 1, which
    /// [`crate::optimisation::OptimisationSettings::validate`] checks; `f64::INFINITY` drops
    /// `g_1`).
    #[must_use]
    pub fn with_max_compliance_factor(mut self, max_factor: f64) -> Self {
        self.max_compliance_factor = max_factor;
        self
    }

    /// The same problem seeing only the objectives `selection` holds, in its senses (at
    /// least one).
    #[must_use]
    pub fn with_selection(mut self, selection: Selection) -> Self {
        self.selection = selection;
        self
    }

    /// The same problem with the engineering constraints inside the loop (`g_2`).
    #[must_use]
    pub fn with_in_loop(mut self, in_loop: Option<InLoop>) -> Self {
        self.in_loop = in_loop;
        self
    }

    /// The design space.
    #[must_use]
    pub fn space(&self) -> &DesignSpace {
        &self.space
    }

    /// The stiffness indices the variables change.
    #[must_use]
    pub fn vars(&self) -> Vec<usize> {
        self.space.changed_stiffnesses()
    }

    /// The scale factors of every stiffness at `x`.
    pub fn scales(&self, x: &[f64]) -> Result<Vec<f64>, crate::StudyError> {
        Ok(self.space.candidate(self.chain, x)?.scales)
    }

    /// Evaluate `x`: `Ok(objectives)` or the failure.
    pub fn objectives(&self, x: &[f64]) -> Result<[f64; N_OBJECTIVES], crate::StudyError> {
        Ok(self.chain.objectives(&self.scales(x)?)?)
    }

    /// Evaluate `x`: the objectives and the compliance-range violation `g_1` (module doc).
    pub fn evaluation(&self, x: &[f64]) -> Result<([f64; N_OBJECTIVES], f64), crate::StudyError> {
        let p = self.chain.params(&self.scales(x)?)?;
        let f = self.chain.objectives_of_params(&p)?;
        let factors = compliance_factors(&p)?;
        let worst = factors.iter().map(|a| a.ln().abs()).fold(0.0, f64::max);
        Ok((
            f,
            (worst - self.max_compliance_factor.ln()).min(FAILED_VIOLATION / 2.0),
        ))
    }

    /// `g_2` at `x`: the summed relative violation of the engineering constraints (0 when
    /// they are not checked in the loop), capped below [`FAILED_VIOLATION`].
    pub fn in_loop_violation(&self, x: &[f64]) -> Result<f64, crate::StudyError> {
        let Some(l) = &self.in_loop else {
            return Ok(0.0);
        };
        let c = self.space.candidate(self.chain, x)?;
        // The compliance factor is g_1 already.
        let settings = crate::constraints::ConstraintSettings {
            max_compliance_factor: f64::INFINITY,
            ..l.settings.clone()
        };
        let mut report = if l.settings.in_loop == crate::constraints::InLoopChecks::None {
            crate::constraints::ConstraintReport { values: Vec::new() }
        } else {
            crate::constraints::evaluate_some(
                self.chain,
                &settings,
                &l.original,
                &c,
                l.settings.in_loop == crate::constraints::InLoopChecks::All,
            )
        };
        if let Some(reference) = &l.full_vehicle {
            use crate::constraints::full_vehicle::{
                FullVehicleValues, full_vehicle_constraints, measure_scaled,
            };
            let fv = &l.settings.full_vehicle;
            report.values.extend(full_vehicle_constraints(
                &FullVehicleValues::of(&measure_scaled(
                    &self.chain.resolved,
                    self.chain.stiffnesses(),
                    &c.scales,
                    fv,
                )),
                reference,
                fv,
            ));
        }
        Ok(report.total_violation().min(FAILED_VIOLATION / 2.0))
    }
}

impl<M: KcModel + AxleModels> Problem for BushingProblem<'_, M> {
    fn n_vars(&self) -> usize {
        self.space.n_vars()
    }

    fn n_objectives(&self) -> usize {
        self.selection.iter().flatten().count()
    }

    fn n_constraints(&self) -> usize {
        if self.in_loop.is_some() { 3 } else { 2 }
    }

    fn bounds(&self) -> Vec<(f64, f64)> {
        self.space.bounds()
    }

    fn senses(&self) -> Vec<Sense> {
        self.selection.iter().flatten().copied().collect()
    }

    fn evaluate(&self, x: &[f64], objectives: &mut [f64], constraints: &mut [f64]) {
        let (f, g0, g1, g2) = match self.evaluation(x) {
            Ok((f, g1)) => match self.in_loop_violation(x) {
                Ok(g2) => (f, 0.0, g1, g2),
                Err(_) => (self.original, FAILED_VIOLATION, 0.0, 0.0),
            },
            Err(_) => (self.original, FAILED_VIOLATION, 0.0, 0.0),
        };
        let mut k = 0;
        for (i, s) in self.selection.iter().enumerate() {
            if s.is_some() {
                objectives[k] = f[i];
                k += 1;
            }
        }
        constraints[0] = g0;
        constraints[1] = g1;
        if let Some(g) = constraints.get_mut(2) {
            *g = g2;
        }
    }
}
