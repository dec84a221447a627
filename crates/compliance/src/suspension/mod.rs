//! Suspension instances built from the vehicle description: one side ("corner") or a whole
//! axle (left, mirrored right, anti-roll bar), at the design state.
//!
//! The design state is the given geometry: the vehicle's hardpoints are at design ride height
//! with the loaded tyre, so at design every spring carries its preload and every bushing the
//! static load it takes there. Those static bushing loads are not in the vehicle file (the
//! redundant reactions of two bushings on one arm are statically indeterminate): they are found
//! once by distributing the static reactions over the bushings in proportion to their
//! stiffness (one linear solve of the bushing-only stiffness with the joints and the rig's
//! supports), and then kept as bushing preloads, so that the design geometry is an exact
//! equilibrium. A bushing variant (stiffness scale factors) changes the stiffness but not these
//! preloads: the car still stands at its design ride height under the same loads, which keeps
//! the design state, and hence every K&C coefficient's derivative, exact.

pub mod build;
pub mod input;

use nalgebra::{DMatrix, DVector, Point3};

use crate::alignment::Side;
use crate::assembly::assemble;
use crate::error::Error;
use crate::model::{Attachment, Model, State};
use crate::solver::{Equilibrium, kkt_matrix};
pub use build::{Corner, Joints};
pub use input::{
    BarInput, BushingInput, DoubleWishboneInput, MultiLinkInput, SpringInput, SuspensionInput,
};

/// One side, or both sides with the anti-roll bar.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Layout {
    /// The left side only; the anti-roll bar's other end is held at design (the right wheel
    /// held at its design height), i.e. fixed to the chassis.
    Corner,
    /// Left and right sides and the anti-roll bar between them.
    Axle,
}

/// A suspension model at its design state, ready for load cases and K&C coefficients.
#[derive(Debug, Clone, PartialEq)]
pub struct SuspensionModel {
    /// `front` or `rear`.
    pub axle: String,
    /// The static model (with the rig's vertical supports at the wheel centres).
    pub model: Model,
    /// The sides (left first).
    pub corners: Vec<Corner>,
    /// Constraint index of each corner's vertical support (same order as `corners`).
    pub supports: Vec<usize>,
    /// Names of the axle's bushings (left side), in the vehicle file's order.
    pub bushing_names: Vec<String>,
    /// The design equilibrium (design geometry, with its multipliers).
    pub design: Equilibrium,
    /// Distance between the wheel centres (twice the left wheel-centre y). Unit: m.
    pub track_m: f64,
}

impl SuspensionModel {
    /// Build a model of `input` with `layout` and `joints`, and find its design equilibrium.
    pub fn build(
        axle: &str,
        input: &SuspensionInput,
        layout: Layout,
        joints: Joints,
    ) -> Result<Self, Error> {
        let mut model = Model {
            length_scale_m: 0.3,
            ..Model::default()
        };
        let mut corners = Vec::new();
        let sides: &[Side] = match layout {
            Layout::Corner => &[Side::Left],
            Layout::Axle => &[Side::Left, Side::Right],
        };
        for &side in sides {
            let corner = match input {
                SuspensionInput::DoubleWishbone(d) => {
                    build::add_double_wishbone_side(&mut model, d, side, joints)?
                }
                SuspensionInput::MultiLink(m) => {
                    build::add_multi_link_side(&mut model, m, side, joints)?
                }
            };
            corners.push(corner);
        }
        let bar_rate = match input {
            SuspensionInput::DoubleWishbone(d) => d.bar.rate_n_per_m,
            SuspensionInput::MultiLink(m) => m.bar.rate_n_per_m,
        };
        build::add_bar(&mut model, &corners[0], corners.get(1), bar_rate);
        let supports = corners
            .iter()
            .map(|c| build::add_support(&mut model, c))
            .collect();
        let track_m = 2.0 * corners[0].wheel_centre.y;
        let bushing_names = if joints == Joints::Bushings {
            input.bushings().iter().map(|b| b.name.clone()).collect()
        } else {
            Vec::new()
        };
        let mut this = Self {
            axle: axle.to_owned(),
            design: Equilibrium::design(&model),
            model,
            corners,
            supports,
            bushing_names,
            track_m,
        };
        this.balance_design()?;
        Ok(this)
    }

    /// First row (in the multiplier vector) of constraint `index`.
    #[must_use]
    pub fn constraint_row(&self, index: usize) -> usize {
        self.model.constraints[..index]
            .iter()
            .map(crate::model::Constraint::rows)
            .sum()
    }

    /// Move the rig's vertical supports: corner `i`'s wheel centre to the travel
    /// `travel_m[i]` (m, its rise above design along the support's direction, the
    /// [`crate::model::Constraint::Support`] offset); corners beyond the slice keep theirs.
    pub fn set_support_travels(&mut self, travel_m: &[f64]) {
        for (&c, &t) in self.supports.iter().zip(travel_m) {
            if let crate::model::Constraint::Support { offset_m, .. } =
                &mut self.model.constraints[c]
            {
                *offset_m = t;
            }
        }
    }

    /// The vertical support force on each corner's wheel (upward positive) at `eq`. Unit: N.
    #[must_use]
    pub fn support_forces(&self, eq: &Equilibrium) -> Vec<f64> {
        // The constraint force on the wheel is -J^T lambda; J = +z at the wheel centre.
        self.supports
            .iter()
            .map(|&c| -eq.multipliers[self.constraint_row(c)])
            .collect()
    }

    /// Distribute the static reactions over the bushings (see the module docs) and set the
    /// design equilibrium's multipliers.
    fn balance_design(&mut self) -> Result<(), Error> {
        let state = State::design(&self.model);
        let n = self.model.n_dof();
        let m = self.model.n_constraints();
        let full = assemble(&self.model, &state, &[], None, true);
        if self.model.bushings.is_empty() {
            // Rigid linkage: only the multipliers. Solve the KKT with the full tangent.
            let (kkt, s) = kkt_matrix(&full.tangent, &full.jacobian);
            let mut rhs = DVector::zeros(n + m);
            for i in 0..n {
                rhs[i] = -full.residual[i];
            }
            let sol = kkt
                .lu()
                .solve(&rhs)
                .ok_or(Error::Singular { size: n + m })?;
            if (0..n).any(|i| sol[i].abs() > 1e-12) {
                // Not an exact equilibrium at design: let Newton finish it.
                let start = Equilibrium {
                    state,
                    multipliers: DVector::from_fn(m, |i, _| s * sol[n + i]),
                    iterations: 0,
                    force_residual: 0.0,
                };
                self.design = crate::solver::solve_equilibrium(
                    &self.model,
                    &[],
                    &start,
                    &crate::solver::SolverSettings::default(),
                )?;
            } else {
                self.design.multipliers = DVector::from_fn(m, |i, _| s * sol[n + i]);
            }
            return Ok(());
        }
        let mut bushings_only = self.model.clone();
        bushings_only.springs.clear();
        bushings_only.bars.clear();
        let kb = assemble(&bushings_only, &state, &[], None, true);
        let (kkt, s) = kkt_matrix(&kb.tangent, &kb.jacobian);
        let mut rhs = DVector::zeros(n + m);
        for i in 0..n {
            rhs[i] = -full.residual[i];
        }
        let sol = kkt
            .lu()
            .solve(&rhs)
            .ok_or(Error::Singular { size: n + m })?;
        let dq = sol.rows(0, n).into_owned();
        for b in &mut self.model.bushings {
            let x = crate::assembly::deflection_rate(&self.model.bodies, b, &dq);
            let k = b.design_rates();
            for i in 0..6 {
                b.preload[i] = k[i] * x[i];
            }
        }
        self.design = Equilibrium {
            state,
            multipliers: DVector::from_fn(m, |i, _| s * sol[n + i]),
            iterations: 0,
            force_residual: 0.0,
        };
        Ok(())
    }

    /// Set the stiffness scale factors of the axle's bushings: `scales[i]` for the `i`-th
    /// bushing of [`SuspensionModel::bushing_names`], on both sides, directions
    /// `[x, y, z, rx, ry, rz]`.
    pub fn set_scales(&mut self, scales: &[[f64; 6]]) -> Result<(), Error> {
        self.check_scales(scales)?;
        for c in &self.corners {
            for (i, row) in scales.iter().enumerate() {
                self.model.bushings[c.first_bushing + i].scale = *row;
            }
        }
        Ok(())
    }

    /// Check stiffness scale factors for [`SuspensionModel::set_scales`]: one row per bushing
    /// of [`SuspensionModel::bushing_names`], every factor finite and greater than zero.
    pub fn check_scales(&self, scales: &[[f64; 6]]) -> Result<(), Error> {
        let n = self.bushing_names.len();
        if scales.len() != n {
            return Err(Error::ScaleCount {
                given: scales.len(),
                expected: n,
            });
        }
        for (i, row) in scales.iter().enumerate() {
            for (d, v) in row.iter().enumerate() {
                if !(v.is_finite() && *v > 0.0) {
                    return Err(Error::BadScale {
                        bushing: self.bushing_names[i].clone(),
                        direction: kandc_bushing::Direction::ALL[d].short_name().to_owned(),
                        value: *v,
                    });
                }
            }
        }
        Ok(())
    }

    /// Current position of a design point of corner `corner`'s knuckle.
    #[must_use]
    pub fn knuckle_point(&self, state: &State, corner: usize, p: &Point3<f64>) -> Point3<f64> {
        let c = &self.corners[corner];
        state.position(
            &self.model,
            &crate::model::Anchor {
                on: Attachment::Body(c.knuckle),
                design: *p,
            },
        )
    }

    /// The KKT matrix of the linearised problem at the design state (supports included),
    /// symmetrised (it is symmetric at an equilibrium up to round-off), and its row scale.
    #[must_use]
    pub fn design_kkt(&self) -> (DMatrix<f64>, f64) {
        let a = assemble(
            &self.model,
            &self.design.state,
            &[],
            Some(&self.design.multipliers),
            true,
        );
        let (mut kkt, s) = kkt_matrix(&a.tangent, &a.jacobian);
        let t = kkt.transpose();
        kkt += t;
        kkt *= 0.5;
        (kkt, s)
    }
}
