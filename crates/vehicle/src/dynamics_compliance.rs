//! The suspension's compliance along its travel, for the full-vehicle model: each corner's
//! local compliance matrix (steer, inclination and wheel-centre `x`, `y` per the ground's
//! `Fx`, `Fy` on the tyre and `Mz` on the upright; [`kandc_dynamics::model::ComplianceMap`]
//! has the meaning, signs and units) at travel nodes [`COMPLIANCE_NODES_M`], and the
//! measurement of a corner's deflection between two equilibria that the exact mode
//! ([`crate::dynamics_exact`]) shares.
//!
//! # Method
//!
//! Per axle (both sides, the anti-roll bar, the rig's vertical supports at the wheel
//! centres): both supports are moved to the node's travel (`Constraint::Support`'s offset,
//! the wheel centre's rise above design, axle frame) and the unloaded non-linear equilibrium
//! is solved by Newton from the neighbouring node nearer to design (so no step is longer
//! than the nodes' spacing). About that equilibrium the load's response is the linearised
//! equilibrium (Nocedal & Wright, *Numerical Optimization*, 2006, §18.1): with `K` the
//! exact tangent at the state (the preloads' and the multipliers' geometric terms included,
//! `kandc_compliance::assembly::assemble`) and `J` the constraint Jacobian,
//! `K dq + Jᵀ dλ = dF`, `J dq = 0`, one LU for the three load columns `Fx`, `Fy` at the
//! contact patches (force `f`, moment `a × f` with `a` the contact patch's present lever from
//! the wheel centre) and `Mz` on the uprights, applied to both wheels alike (in phase, as the
//! K&C rig loads an axle and as the coefficients of [`kandc_kinematics::AxleKc`] are
//! defined). Each corner's row values follow from its upright's `dq`: steer `δ = −toe` on the
//! left, `+toe` on the right, inclination `γ = +camber` on the left, `−camber` on the right
//! (gradients of toe and camber with respect to the upright's rotation,
//! `kandc_compliance::alignment::toe_camber_gradients`), the wheel centre's translation
//! directly (the upright's reference point is the wheel centre).
//!
//! Every entry is the tangent's, also those that the K&C coefficients do not define and
//! that a matrix built from them alone leaves at zero: inclination per `Fx` and per `Mz`,
//! wheel-centre `x` per `Fy` and `Mz`, `y` per `Fx` and `Mz` (on the sedan's front the
//! inclination per braking force, 6.0 µrad/N at design, is as large as the steer per it).
//!
//! The wheel centres stay on their supports under the load: the travel is the full-vehicle
//! model's own coordinate, and what a tyre force does to it (anti-dive, jacking) comes from
//! the contact point's kinematic path; a compliance with the wheel free to move vertically
//! would count that motion a second time.
//!
//! # Nodes
//!
//! −60, −30, 0, +30, +60 mm: inside the bump and rebound stops' clearances
//! ([`crate::dynamics_input::BUMP_STOP`] +70 mm, [`crate::dynamics_input::REBOUND_STOP`]
//! −80 mm) and the ±80 mm kinematic sweep; beyond ±60 mm the end matrices are held, within
//! 10 mm of the bump stop's contact and 20 mm of the rebound stop's. Between nodes the map
//! interpolates linearly ([`ComplianceMap::at`]); the spacing keeps that within a small
//! fraction of the variation: on the reference sedan the interpolated matrix half-way
//! between nodes differs from the equilibrium's slopes there by at most 1.5 % of the row's
//! largest entry (the front's steer per aligning moment at −45 mm), 0.8 % on the rear
//! (`crates/vehicle/tests/it/travel_compliance.rs` measures it).
//!
//! What varies (the sedan's left front, −60 mm / design / +60 mm): steer per lateral force
//! −7.2 / −5.0 / −3.6 µrad/N, per braking or driving force 10.6 / 6.4 / 3.1 µrad/N, per
//! aligning moment 95 / 54 / 35 µrad/(N m); the rear's steer per longitudinal force changes
//! sign through design (1.7 / 0.2 / −1.0 µrad/N on the left).

use kandc_compliance::alignment::{toe_camber, toe_camber_gradients};
use kandc_compliance::assembly::assemble;
use kandc_compliance::model::{Anchor, Load, State};
use kandc_compliance::solver::{Equilibrium, SolverSettings, kkt_matrix, solve_equilibrium};
use kandc_compliance::suspension::SuspensionModel;
use kandc_dynamics::model::ComplianceMap;
use nalgebra::{DMatrix, Vector3};

use crate::error::Error;

/// Travels of the compliance matrix nodes, m (wheel centre's rise above design; module docs).
pub const COMPLIANCE_NODES_M: [f64; 5] = [-0.06, -0.03, 0.0, 0.03, 0.06];

/// The dead loads on the axle's uprights for each corner's `[Fx, Fy, Mz]` (left, right): the
/// ground's forces on the tyres `Fx`, `Fy` (N, axle axes) at the contact patches and the
/// aligning moment `Mz` (N m) on the uprights.
#[must_use]
pub fn axle_loads(axle: &SuspensionModel, loads: &[[f64; 3]; 2]) -> Vec<Load> {
    axle.corners
        .iter()
        .zip(loads)
        .flat_map(|(c, &[fx, fy, mz])| {
            [
                Load {
                    body: c.knuckle,
                    at: c.contact_patch,
                    force: Vector3::new(fx, fy, 0.0),
                    moment: Vector3::zeros(),
                },
                Load {
                    body: c.knuckle,
                    at: c.wheel_centre,
                    force: Vector3::zeros(),
                    moment: Vector3::new(0.0, 0.0, mz),
                },
            ]
        })
        .collect()
}

/// Steer and inclination of corner `k` at `state`, rad (module docs for the signs).
fn steer_inclination(axle: &SuspensionModel, k: usize, state: &State) -> (f64, f64) {
    let c = &axle.corners[k];
    let (toe, camber) = toe_camber(&(state.rotation[c.knuckle] * c.spin_axis), c.side);
    let sign = c.side.sign();
    (-sign * toe, sign * camber)
}

/// The deflection `[Δδ, Δγ, Δx, Δy]` of corner `k` (0 left, 1 right) from `reference` to
/// `loaded`: the changes of steer and inclination (rad) and of the wheel centre's `x`, `y`
/// (m, axle axes).
#[must_use]
pub fn deflection(axle: &SuspensionModel, k: usize, reference: &State, loaded: &State) -> [f64; 4] {
    let (d0, g0) = steer_inclination(axle, k, reference);
    let (d1, g1) = steer_inclination(axle, k, loaded);
    let b = axle.corners[k].knuckle;
    let d = loaded.translation[b] - reference.translation[b];
    [d1 - d0, g1 - g0, d.x, d.y]
}

/// The unloaded equilibrium of `axle` (its supports already at the wanted travels) by Newton
/// from `start`.
pub fn unloaded(axle: &SuspensionModel, start: &Equilibrium) -> Result<Equilibrium, Error> {
    solve_equilibrium(&axle.model, &[], start, &SolverSettings::default()).map_err(
        Error::compliance(format!("{} axle unloaded at its travel", axle.axle)),
    )
}

/// Each corner's local compliance matrix (left, right; rows `Δδ, Δγ, Δx, Δy`, columns `Fx`,
/// `Fy`, `Mz`, both wheels loaded alike) about the equilibrium `eq` of `axle` (module docs).
pub fn local_matrices(
    axle: &SuspensionModel,
    eq: &Equilibrium,
) -> Result<[[[f64; 3]; 4]; 2], Error> {
    let m = &axle.model;
    let a = assemble(m, &eq.state, &[], Some(&eq.multipliers), true);
    let (kkt, _) = kkt_matrix(&a.tangent, &a.jacobian);
    let n = m.n_dof();
    let mut rhs = DMatrix::zeros(n + m.n_constraints(), 3);
    for c in axle.corners.iter().take(2) {
        let lever = eq.state.lever(m, &Anchor::body(c.knuckle, c.contact_patch));
        let i = 6 * c.knuckle;
        for (col, f) in [Vector3::x(), Vector3::y()].iter().enumerate() {
            let moment = lever.cross(f);
            for j in 0..3 {
                rhs[(i + j, col)] += f[j];
                rhs[(i + 3 + j, col)] += moment[j];
            }
        }
        rhs[(i + 5, 2)] += 1.0;
    }
    let dq = kkt
        .lu()
        .solve(&rhs)
        .ok_or(kandc_compliance::Error::Singular { size: n })
        .map_err(Error::compliance(format!(
            "{} axle local compliance",
            axle.axle
        )))?;
    let mut out = [[[0.0; 3]; 4]; 2];
    for (k, c) in axle.corners.iter().enumerate().take(2) {
        let (g_toe, g_camber) =
            toe_camber_gradients(&(eq.state.rotation[c.knuckle] * c.spin_axis), c.side);
        let sign = c.side.sign();
        let i = 6 * c.knuckle;
        for col in 0..3 {
            let xi = Vector3::new(dq[(i + 3, col)], dq[(i + 4, col)], dq[(i + 5, col)]);
            out[k][0][col] = -sign * g_toe.dot(&xi);
            out[k][1][col] = sign * g_camber.dot(&xi);
            out[k][2][col] = dq[(i, col)];
            out[k][3][col] = dq[(i + 1, col)];
        }
    }
    if out.iter().flatten().flatten().any(|v| !v.is_finite()) {
        return Err(Error::compliance(format!(
            "{} axle local compliance",
            axle.axle
        ))(kandc_compliance::Error::Singular { size: n }));
    }
    Ok(out)
}

/// The unloaded equilibria of `axle` at the travels `travel_m` (both wheels alike, any order),
/// each by Newton from the neighbour nearer to design (the first from the design state).
pub fn unloaded_along(axle: &SuspensionModel, travel_m: &[f64]) -> Result<Vec<Equilibrium>, Error> {
    let mut order: Vec<usize> = (0..travel_m.len()).collect();
    order.sort_by(|&a, &b| travel_m[a].abs().total_cmp(&travel_m[b].abs()));
    let mut out: Vec<Option<Equilibrium>> = vec![None; travel_m.len()];
    let (mut up, mut down) = (axle.design.clone(), axle.design.clone());
    let mut at = axle.clone();
    for i in order {
        let s = travel_m[i];
        at.set_support_travels(&[s, s]);
        let eq = unloaded(&at, if s >= 0.0 { &up } else { &down })?;
        if s >= 0.0 {
            up = eq.clone();
        } else {
            down = eq.clone();
        }
        out[i] = Some(eq);
    }
    Ok(out.into_iter().flatten().collect())
}

/// Both corners' compliance maps of `axle` (left, right) over [`COMPLIANCE_NODES_M`].
pub fn compliance_maps(axle: &SuspensionModel) -> Result<[ComplianceMap; 2], Error> {
    let eqs = unloaded_along(axle, &COMPLIANCE_NODES_M)?;
    let mut at = axle.clone();
    let mut left = Vec::with_capacity(eqs.len());
    let mut right = Vec::with_capacity(eqs.len());
    for (&s, eq) in COMPLIANCE_NODES_M.iter().zip(&eqs) {
        at.set_support_travels(&[s, s]);
        let [l, r] = local_matrices(&at, eq)?;
        left.push(l);
        right.push(r);
    }
    Ok([
        ComplianceMap {
            travel_m: COMPLIANCE_NODES_M.to_vec(),
            matrix: left,
        },
        ComplianceMap {
            travel_m: COMPLIANCE_NODES_M.to_vec(),
            matrix: right,
        },
    ])
}
