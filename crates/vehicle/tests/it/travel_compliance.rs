//! The compliance matrices along the travel (`kandc_vehicle::dynamics_compliance`): at design
//! the design K&C, along the travel the slopes of the non-linear equilibrium, and the exact
//! mode at a travel against them.

use approx::assert_relative_eq;
use kandc_compliance::alignment::toe_camber_gradients;
use kandc_compliance::solver::{Equilibrium, SolverSettings, solve_equilibrium};
use kandc_compliance::suspension::{Layout, SuspensionModel};
use kandc_dynamics::ExactCompliance;
use kandc_vehicle::Axle;
use kandc_vehicle::dynamics_compliance::{
    COMPLIANCE_NODES_M, axle_loads, compliance_maps, deflection, unloaded_along,
};
use kandc_vehicle::dynamics_exact::ExactAxles;
use kandc_vehicle::dynamics_input::dynamics_model;
use nalgebra::{DMatrix, DVector, Matrix2, Vector3};

use crate::common::{axle_model, model, sedan};

/// Index of the design node.
fn design_node() -> usize {
    COMPLIANCE_NODES_M
        .iter()
        .position(|&s| s == 0.0)
        .expect("a node at design")
}

/// The largest magnitude of each row of a corner's matrix.
fn row_scales(m: &[[f64; 3]; 4]) -> [f64; 4] {
    m.map(|r| r.iter().fold(0.0_f64, |a, v| a.max(v.abs())))
}

#[test]
fn at_design_the_matrices_are_the_design_kc() {
    for axle in [Axle::Front, Axle::Rear] {
        let am = axle_model(axle);
        let scales = am.unit_scales();
        let kc = am.coefficients(&scales).expect("coefficients");
        let maps = compliance_maps(&am.suspension).expect("maps");
        let design = [0, 1].map(|k| maps[k].matrix[design_node()]);
        // The K&C coefficients (the reduced-stiffness linear solve; each the mean of both
        // wheels loaded in phase, which mirror symmetry makes each wheel's own): steer and
        // inclination per lateral force, steer per aligning moment, the braking toe as steer
        // `-toe` on the left and `+toe` on the right.
        for (k, m) in design.iter().enumerate() {
            let side = if k == 0 { 1.0 } else { -1.0 };
            let pairs = [
                (m[0][0], -side * kc.braking_compliance_toe_rad_per_n),
                (m[0][1], kc.lateral_compliance_steer_rad_per_n),
                (m[0][2], kc.aligning_compliance_steer_rad_per_n_m),
                (m[1][1], kc.lateral_compliance_camber_rad_per_n),
            ];
            for (got, want) in pairs {
                assert_relative_eq!(got, want, max_relative = 1e-8);
            }
        }
        // All twelve entries by a second linear method: the wheel-centre compliance
        // (wheels free, carried by the springs), conditioned on no vertical motion of either
        // wheel centre (the rig's supports: the Schur complement
        // `C − C[:, z] C[z, z]⁻¹ C[z, :]`), under the wrenches of unit loads on both
        // wheels; steer and inclination from the uprights' rotations.
        let c = am.wheel_centre_compliance(&scales).expect("compliance");
        let z = [2, 8];
        let czz = Matrix2::from_fn(|i, j| c[(z[i], z[j])]);
        let inv = czz.try_inverse().expect("vertical compliance");
        let held = DMatrix::from_fn(12, 12, |i, j| {
            c[(i, j)]
                - (0..2)
                    .flat_map(|a| (0..2).map(move |b| (a, b)))
                    .map(|(a, b)| c[(i, z[a])] * inv[(a, b)] * c[(z[b], j)])
                    .sum::<f64>()
        });
        let sm = &am.suspension;
        for col in 0..3 {
            let mut w = DVector::zeros(12);
            for (k, corner) in sm.corners.iter().enumerate() {
                let lever = corner.contact_patch - corner.wheel_centre;
                match col {
                    0 | 1 => {
                        let f = if col == 0 { Vector3::x() } else { Vector3::y() };
                        let m = lever.cross(&f);
                        for j in 0..3 {
                            w[6 * k + j] = f[j];
                            w[6 * k + 3 + j] = m[j];
                        }
                    }
                    _ => w[6 * k + 5] = 1.0,
                }
            }
            let d = &held * w;
            for (k, corner) in sm.corners.iter().enumerate() {
                let (gt, gc) = toe_camber_gradients(&corner.spin_axis, corner.side);
                let xi = Vector3::new(d[6 * k + 3], d[6 * k + 4], d[6 * k + 5]);
                let sign = corner.side.sign();
                let want = [
                    -sign * gt.dot(&xi),
                    sign * gc.dot(&xi),
                    d[6 * k],
                    d[6 * k + 1],
                ];
                let scale = row_scales(&design[k]);
                for row in 0..4 {
                    assert!(
                        (design[k][row][col] - want[row]).abs() <= 1e-8 * scale[row],
                        "{axle} corner {k} [{row}][{col}]: {} vs {}",
                        design[k][row][col],
                        want[row]
                    );
                }
            }
        }
    }
}

/// Loads on both wheels alike: `h` in column `col` (`Fx`, `Fy` N; `Mz` N m).
fn loads(col: usize, h: f64) -> [[f64; 3]; 2] {
    let mut l = [0.0; 3];
    l[col] = h;
    [l, l]
}

/// The central-difference matrices of both corners about `eq` (the unloaded equilibrium of
/// `at`, its supports at the wanted travel) from non-linear load cases of `±h`.
fn central_differences(at: &SuspensionModel, eq: &Equilibrium) -> [[[f64; 3]; 4]; 2] {
    let settings = SolverSettings::default();
    let steps = [10.0, 10.0, 1.0];
    let mut out = [[[0.0; 3]; 4]; 2];
    for (col, h) in steps.into_iter().enumerate() {
        let solve = |v: f64| {
            solve_equilibrium(&at.model, &axle_loads(at, &loads(col, v)), eq, &settings)
                .expect("load case")
        };
        let (p, m) = (solve(h), solve(-h));
        for (k, corner) in out.iter_mut().enumerate() {
            let dp = deflection(at, k, &eq.state, &p.state);
            let dm = deflection(at, k, &eq.state, &m.state);
            for row in 0..4 {
                corner[row][col] = (dp[row] - dm[row]) / (2.0 * h);
            }
        }
    }
    out
}

#[test]
fn along_the_travel_the_matrices_are_the_slopes_of_the_non_linear_equilibrium() {
    for axle in [Axle::Front, Axle::Rear] {
        let sm = model(axle, Layout::Axle);
        let maps = compliance_maps(&sm).expect("maps");
        // At the nodes: the matrix against central differences of non-linear load cases
        // (10 N, 1 N m) at the node's travel. Between them (half-way): the interpolated
        // matrix against the same, which measures the nodes' spacing.
        let halves: Vec<f64> = COMPLIANCE_NODES_M
            .windows(2)
            .map(|w| 0.5 * (w[0] + w[1]))
            .collect();
        let all: Vec<f64> = COMPLIANCE_NODES_M.iter().chain(&halves).copied().collect();
        let eqs = unloaded_along(&sm, &all).expect("unloaded");
        let mut at = sm.clone();
        for (i, (&s, eq)) in all.iter().zip(&eqs).enumerate() {
            at.set_support_travels(&[s, s]);
            let fd = central_differences(&at, eq);
            let node = i < COMPLIANCE_NODES_M.len();
            for k in 0..2 {
                let m = maps[k].at(s);
                let scale = row_scales(&m);
                for row in 0..4 {
                    for col in 0..3 {
                        let err = (m[row][col] - fd[k][row][col]).abs() / scale[row];
                        // Measured: at most 6e-8 of the row's largest entry at the nodes (the
                        // central differences' own error), 1.5 % half-way (the front's steer
                        // per aligning moment at -45 mm, which falls from 9.5e-5 to 5.4e-5
                        // rad/(N m) between -60 mm and design).
                        let tol = if node { 1e-6 } else { 0.02 };
                        assert!(err <= tol, "{axle} {s} corner {k} [{row}][{col}]: {err:e}");
                    }
                }
            }
        }
    }
}

#[test]
fn the_exact_mode_at_a_travel_is_the_matrix_at_that_travel_for_small_loads() {
    let r = sedan();
    let model = dynamics_model(&r).expect("builds");
    let mut exact = ExactAxles::new(&r).expect("axles");
    // Heave of the front, the rear in rebound; then roll of both.
    for travel in [[0.06, 0.06, -0.03, -0.03], [0.04, -0.04, -0.02, 0.02]] {
        let none = exact.deflections(&travel, &[[0.0; 3]; 4]).expect("solves");
        for d in none.iter().flatten() {
            assert!(d.abs() < 1e-12, "{none:?}");
        }
        let small = [
            [-40.0, 100.0, 4.0],
            [-40.0, 100.0, 4.0],
            [30.0, 80.0, 3.0],
            [30.0, 80.0, 3.0],
        ];
        let d = exact.deflections(&travel, &small).expect("solves");
        for i in 0..4 {
            let m = model.corners[i].compliance.at(travel[i]);
            for row in 0..4 {
                let want: f64 = (0..3).map(|c| m[row][c] * small[i][c]).sum();
                let size: f64 = (0..3).map(|c| (m[row][c] * small[i][c]).abs()).sum();
                // Measured: within 0.7 % of the terms' size in heave and in roll (the
                // loads' own non-linearity and, in roll, the bar wound up between the sides,
                // which the matrices of heave at each wheel's travel do not see).
                assert!(
                    (d[i][row] - want).abs() <= 0.01 * size,
                    "{travel:?} corner {i} row {row}: {} vs {want}",
                    d[i][row]
                );
            }
        }
    }
}
