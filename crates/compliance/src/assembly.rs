//! Residual and tangent of the equilibrium: `r(q) + J^T lambda = 0`, `g(q) = 0`.
//!
//! `r` is the gradient of the potential energy (elastic energy minus the work of dead loads)
//! with respect to the generalised coordinates `q = [dt; dxi]` of every body, i.e. minus the
//! generalised applied forces (paper eqs 47-49 and 61-62: the force and moment balance of every
//! body about its reference point). A force `f` at a point with lever `a` from the body's
//! reference point contributes `[f; a x f]`. The tangent `K = dr/dq` includes the geometric
//! terms of forces whose lever turns with the body (`[e]x [a]x`), the spring preload, and the
//! constraint multipliers' second derivatives, so that Newton converges quadratically and the
//! linearised problem at a converged state is exact (and symmetric).

use nalgebra::{DMatrix, DVector, Matrix3, Vector3, Vector6};

use crate::model::{Anchor, Attachment, Bushing, Constraint, Load, Model, State};
use crate::so3::{left_jacobian_inverse, left_jacobian_inverse_transpose_derivative, log, skew};

/// The assembled equilibrium at one state.
#[derive(Debug, Clone)]
pub struct Assembled {
    /// Gradient of the potential, `r(q)` (6 per body). Unit: N, N m.
    pub residual: DVector<f64>,
    /// Tangent `dr/dq` plus `d(J^T lambda)/dq` (when multipliers were given).
    pub tangent: DMatrix<f64>,
    /// Constraint values `g(q)`.
    pub constraints: DVector<f64>,
    /// Constraint Jacobian `dg/dq` (rows: equations, columns: coordinates).
    pub jacobian: DMatrix<f64>,
}

/// Add a point gradient `e` (the derivative of the potential with respect to the point's
/// position) at `anchor` to the residual, and its geometric stiffness `[e]x [a]x` to the tangent.
fn add_point_gradient(
    state: &State,
    model: &Model,
    anchor: &Anchor,
    e: &Vector3<f64>,
    r: &mut DVector<f64>,
    k: Option<&mut DMatrix<f64>>,
) {
    if let Attachment::Body(b) = anchor.on {
        let a = state.lever(model, anchor);
        let i = 6 * b;
        let m = a.cross(e);
        for j in 0..3 {
            r[i + j] += e[j];
            r[i + 3 + j] += m[j];
        }
        if let Some(k) = k {
            let g = skew(e) * skew(&a);
            add_block(k, i + 3, i + 3, &g);
        }
    }
}

/// Add `G_a^T H G_b` for the point Hessian block `H = d e_a / d p_b` between two anchors.
fn add_point_hessian(
    state: &State,
    model: &Model,
    a: &Anchor,
    b: &Anchor,
    h: &Matrix3<f64>,
    k: &mut DMatrix<f64>,
) {
    let (Attachment::Body(ba), Attachment::Body(bb)) = (a.on, b.on) else {
        return;
    };
    let la = skew(&state.lever(model, a));
    let lb = skew(&state.lever(model, b));
    // G = [I, -[l]x]; G_a^T H G_b = [[H, -H lb], [la H, -la H lb]].
    let (i, j) = (6 * ba, 6 * bb);
    let hlb = h * lb;
    add_block(k, i, j, h);
    add_block(k, i, j + 3, &(-hlb));
    add_block(k, i + 3, j, &(la * h));
    add_block(k, i + 3, j + 3, &(-(la * hlb)));
}

fn add_block(k: &mut DMatrix<f64>, i: usize, j: usize, m: &Matrix3<f64>) {
    for c in 0..3 {
        for r in 0..3 {
            k[(i + r, j + c)] += m[(r, c)];
        }
    }
}

/// The deflection `x = [d_l; theta_l]` of a bushing in its own frame.
#[must_use]
pub fn bushing_deflection(model: &Model, state: &State, bushing: &Bushing) -> Vector6<f64> {
    let anchor = Anchor::body(bushing.body, bushing.at);
    let d = state.position(model, &anchor) - bushing.at;
    let theta = log(&state.rotation[bushing.body]);
    let rt = bushing.frame().inverse();
    let dl = rt * d;
    let tl = rt * theta;
    Vector6::new(dl.x, dl.y, dl.z, tl.x, tl.y, tl.z)
}

/// The wrench `[force; moment]` the body exerts on the chassis through the bushing, in the bush
/// frame: `e = K x + w0` (or the tables' forces). Unit: N, N m.
#[must_use]
pub fn bushing_wrench(model: &Model, state: &State, bushing: &Bushing) -> Vector6<f64> {
    let x = bushing_deflection(model, state, bushing);
    Vector6::from_fn(|i, _| bushing.force_and_rate(i, x[i]).0 + bushing.preload[i])
}

fn add_bushing(
    model: &Model,
    state: &State,
    bushing: &Bushing,
    r: &mut DVector<f64>,
    k: Option<&mut DMatrix<f64>>,
) {
    let anchor = Anchor::body(bushing.body, bushing.at);
    let e = bushing_wrench(model, state, bushing);
    let rb = bushing.frame().matrix();
    let et = rb * Vector3::new(e[0], e[1], e[2]);
    let er = rb * Vector3::new(e[3], e[4], e[5]);
    let theta = log(&state.rotation[bushing.body]);
    let jinv = left_jacobian_inverse(&theta);
    // Translational part: a point gradient at the bush centre (with its lever term).
    let i = 6 * bushing.body;
    let m_rot = jinv.transpose() * er;
    for j in 0..3 {
        r[i + 3 + j] += m_rot[j];
    }
    match k {
        None => add_point_gradient(state, model, &anchor, &et, r, None),
        Some(k) => {
            add_point_gradient(state, model, &anchor, &et, r, Some(k));
            let x = bushing_deflection(model, state, bushing);
            let ks: [f64; 6] = std::array::from_fn(|i| bushing.force_and_rate(i, x[i]).1);
            let kt =
                rb * Matrix3::from_diagonal(&Vector3::new(ks[0], ks[1], ks[2])) * rb.transpose();
            let kr =
                rb * Matrix3::from_diagonal(&Vector3::new(ks[3], ks[4], ks[5])) * rb.transpose();
            add_point_hessian(state, model, &anchor, &anchor, &kt, k);
            // Rotational part: d(J^-T e_r)/dxi = [D(theta, e_r) + J^-T K_r] J^-1.
            let rot = (left_jacobian_inverse_transpose_derivative(&theta, &er)
                + jinv.transpose() * kr)
                * jinv;
            add_block(k, i + 3, i + 3, &rot);
        }
    }
}

/// Length, unit direction (from `b` to `a`) and the two anchors' positions of a two-point
/// element.
fn line(model: &Model, state: &State, a: &Anchor, b: &Anchor) -> (f64, Vector3<f64>) {
    let d = state.position(model, a) - state.position(model, b);
    let l = d.norm();
    (l, d / l)
}

/// Add a potential `U(L)` of the distance `L = |p_a - p_b|` with `dU/dL = du` and
/// `d2U/dL2 = ddu`.
#[allow(clippy::too_many_arguments)]
fn add_distance_potential(
    model: &Model,
    state: &State,
    a: &Anchor,
    b: &Anchor,
    du: f64,
    ddu: f64,
    r: &mut DVector<f64>,
    k: Option<&mut DMatrix<f64>>,
) {
    let (l, u) = line(model, state, a, b);
    let ea = du * u;
    match k {
        None => {
            add_point_gradient(state, model, a, &ea, r, None);
            add_point_gradient(state, model, b, &(-ea), r, None);
        }
        Some(k) => {
            add_point_gradient(state, model, a, &ea, r, Some(k));
            add_point_gradient(state, model, b, &(-ea), r, Some(k));
            let uu = u * u.transpose();
            let h = ddu * uu + du / l * (Matrix3::identity() - uu);
            add_point_hessian(state, model, a, a, &h, k);
            add_point_hessian(state, model, b, b, &h, k);
            add_point_hessian(state, model, a, b, &(-h), k);
            add_point_hessian(state, model, b, a, &(-h), k);
        }
    }
}

/// Spring force (compression positive) at the current state. Unit: N.
#[must_use]
pub fn spring_force(model: &Model, state: &State, spring: &crate::model::Spring) -> f64 {
    let (l, _) = line(model, state, &spring.a, &spring.b);
    let l0 = (spring.a.design - spring.b.design).norm();
    spring.preload_n + spring.rate_n_per_m * (l0 - l)
}

/// Elastic energy of every element (without the preload work terms). Unit: J.
#[must_use]
pub fn elastic_energy(model: &Model, state: &State) -> f64 {
    let mut u = 0.0;
    for b in &model.bushings {
        let x = bushing_deflection(model, state, b);
        let k = b.element.stiffness.as_array();
        u += (0..6)
            .map(|i| 0.5 * b.scale[i] * k[i] * x[i] * x[i])
            .sum::<f64>();
    }
    for s in &model.springs {
        let (l, _) = line(model, state, &s.a, &s.b);
        let dl = l - (s.a.design - s.b.design).norm();
        u += 0.5 * s.rate_n_per_m * dl * dl;
    }
    for bar in &model.bars {
        let dz = bar_travel(model, state, bar);
        u += 0.5 * bar.rate_n_per_m * dz * dz;
    }
    u
}

/// `dz_left - dz_right` of an anti-roll bar's attachment points. Unit: m.
#[must_use]
pub fn bar_travel(model: &Model, state: &State, bar: &crate::model::AntiRollBar) -> f64 {
    (state.position(model, &bar.left) - bar.left.design).z
        - (state.position(model, &bar.right) - bar.right.design).z
}

/// Assemble the equilibrium at `state` with dead `loads`; the multipliers `lambda` (physical:
/// N for point constraints) enter the tangent through the constraints' second derivatives.
/// With `with_tangent = false` only the residual and the constraints are computed (the
/// tangent and Jacobian are left empty).
#[must_use]
// Reason: one match arm per element and constraint type reads best in one place.
#[allow(clippy::too_many_lines)]
pub fn assemble(
    model: &Model,
    state: &State,
    loads: &[Load],
    lambda: Option<&DVector<f64>>,
    with_tangent: bool,
) -> Assembled {
    let n = model.n_dof();
    let m = model.n_constraints();
    let mut r = DVector::zeros(n);
    let mut g = DVector::zeros(m);
    let (mut k, mut jac) = if with_tangent {
        (DMatrix::zeros(n, n), DMatrix::zeros(m, n))
    } else {
        (DMatrix::zeros(0, 0), DMatrix::zeros(0, 0))
    };
    for b in &model.bushings {
        add_bushing(model, state, b, &mut r, with_tangent.then_some(&mut k));
    }
    for s in &model.springs {
        // U = -preload (L - L0) + rate (L - L0)^2 / 2: dU/dL = -F (F compression positive).
        let f = spring_force(model, state, s);
        add_distance_potential(
            model,
            state,
            &s.a,
            &s.b,
            -f,
            s.rate_n_per_m,
            &mut r,
            with_tangent.then_some(&mut k),
        );
    }
    for bar in &model.bars {
        let f = bar.rate_n_per_m * bar_travel(model, state, bar);
        let e = Vector3::new(0.0, 0.0, f);
        let kk = with_tangent.then_some(&mut k);
        match kk {
            None => {
                add_point_gradient(state, model, &bar.left, &e, &mut r, None);
                add_point_gradient(state, model, &bar.right, &(-e), &mut r, None);
            }
            Some(k) => {
                add_point_gradient(state, model, &bar.left, &e, &mut r, Some(k));
                add_point_gradient(state, model, &bar.right, &(-e), &mut r, Some(k));
                let mut h = Matrix3::zeros();
                h[(2, 2)] = bar.rate_n_per_m;
                add_point_hessian(state, model, &bar.left, &bar.left, &h, k);
                add_point_hessian(state, model, &bar.right, &bar.right, &h, k);
                add_point_hessian(state, model, &bar.left, &bar.right, &(-h), k);
                add_point_hessian(state, model, &bar.right, &bar.left, &(-h), k);
            }
        }
    }
    for load in loads {
        // Dead load: U = -f . (p - p0) - m . xi; a free couple has no tangent.
        let anchor = Anchor::body(load.body, load.at);
        add_point_gradient(
            state,
            model,
            &anchor,
            &(-load.force),
            &mut r,
            with_tangent.then_some(&mut k),
        );
        for j in 0..3 {
            r[6 * load.body + 3 + j] -= load.moment[j];
        }
    }
    let mut row = 0;
    for c in &model.constraints {
        let lam = |i: usize| lambda.map_or(0.0, |l| l[row + i]);
        match c {
            Constraint::Coincident { a, b } => {
                let d = state.position(model, a) - state.position(model, b);
                for i in 0..3 {
                    g[row + i] = d[i];
                }
                if with_tangent {
                    for i in 0..3 {
                        let mut e = Vector3::zeros();
                        e[i] = 1.0;
                        add_jacobian_row(model, state, a, &e, &mut jac, row + i);
                        add_jacobian_row(model, state, b, &(-e), &mut jac, row + i);
                    }
                    let l = Vector3::new(lam(0), lam(1), lam(2));
                    // d(J^T lambda)/dq: the multiplier acts as a point gradient +lambda at a and -lambda at b.
                    let mut dummy = DVector::zeros(n);
                    add_point_gradient(state, model, a, &l, &mut dummy, Some(&mut k));
                    add_point_gradient(state, model, b, &(-l), &mut dummy, Some(&mut k));
                }
            }
            Constraint::Distance { a, b } => {
                let (l, u) = line(model, state, a, b);
                g[row] = l - (a.design - b.design).norm();
                if with_tangent {
                    add_jacobian_row(model, state, a, &u, &mut jac, row);
                    add_jacobian_row(model, state, b, &(-u), &mut jac, row);
                    let mut dummy = DVector::zeros(n);
                    add_distance_potential(
                        model,
                        state,
                        a,
                        b,
                        lam(0),
                        0.0,
                        &mut dummy,
                        Some(&mut k),
                    );
                }
            }
            Constraint::Perpendicular { a, b } => {
                let va = state.direction(a.0, &a.1);
                let vb = state.direction(b.0, &b.1);
                g[row] = va.dot(&vb) - a.1.dot(&b.1);
                if with_tangent {
                    let l = lam(0);
                    if let Attachment::Body(ba) = a.0 {
                        let jr = va.cross(&vb);
                        for j in 0..3 {
                            jac[(row, 6 * ba + 3 + j)] += jr[j];
                        }
                        add_block(&mut k, 6 * ba + 3, 6 * ba + 3, &(l * skew(&vb) * skew(&va)));
                        if let Attachment::Body(bb) = b.0 {
                            add_block(
                                &mut k,
                                6 * ba + 3,
                                6 * bb + 3,
                                &(-l * skew(&va) * skew(&vb)),
                            );
                        }
                    }
                    if let Attachment::Body(bb) = b.0 {
                        let jr = vb.cross(&va);
                        for j in 0..3 {
                            jac[(row, 6 * bb + 3 + j)] += jr[j];
                        }
                        add_block(&mut k, 6 * bb + 3, 6 * bb + 3, &(l * skew(&va) * skew(&vb)));
                        if let Attachment::Body(ba) = a.0 {
                            add_block(
                                &mut k,
                                6 * bb + 3,
                                6 * ba + 3,
                                &(-l * skew(&vb) * skew(&va)),
                            );
                        }
                    }
                }
            }
            Constraint::Support {
                point,
                direction,
                offset_m,
            } => {
                let d = state.position(model, point) - point.design;
                g[row] = direction.dot(&d) - offset_m;
                if with_tangent {
                    add_jacobian_row(model, state, point, direction, &mut jac, row);
                    let mut dummy = DVector::zeros(n);
                    add_point_gradient(
                        state,
                        model,
                        point,
                        &(lam(0) * direction.into_inner()),
                        &mut dummy,
                        Some(&mut k),
                    );
                }
            }
        }
        row += c.rows();
    }
    Assembled {
        residual: r,
        tangent: k,
        constraints: g,
        jacobian: jac,
    }
}

/// Add `n^T G` (the derivative of `n . p` for a fixed `n`) to row `row` of the Jacobian.
fn add_jacobian_row(
    model: &Model,
    state: &State,
    anchor: &Anchor,
    n: &Vector3<f64>,
    jac: &mut DMatrix<f64>,
    row: usize,
) {
    if let Attachment::Body(b) = anchor.on {
        let a = state.lever(model, anchor);
        let m = a.cross(n);
        for j in 0..3 {
            jac[(row, 6 * b + j)] += n[j];
            jac[(row, 6 * b + 3 + j)] += m[j];
        }
    }
}

/// The rate of change of a bushing's local deflection `[d_l; theta_l]` along the generalised
/// velocity `dq` at the design state (where `theta = 0`, so `J_l^-1 = I`):
/// `dx = [R_b^T (dt + dxi x a); R_b^T dxi]`.
#[must_use]
pub fn deflection_rate(
    bodies: &[crate::model::Body],
    bushing: &Bushing,
    dq: &DVector<f64>,
) -> Vector6<f64> {
    let i = 6 * bushing.body;
    let dt = Vector3::new(dq[i], dq[i + 1], dq[i + 2]);
    let dxi = Vector3::new(dq[i + 3], dq[i + 4], dq[i + 5]);
    let a = bushing.at - bodies[bushing.body].reference;
    let rt = bushing.frame().inverse();
    let d = rt * (dt + dxi.cross(&a));
    let t = rt * dxi;
    Vector6::new(d.x, d.y, d.z, t.x, t.y, t.z)
}
