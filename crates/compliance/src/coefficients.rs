//! Per-axle K&C coefficients, the wheel-centre compliance matrix, and the derivatives of the
//! coefficients with respect to every bushing stiffness.
//!
//! K&C coefficients are derivatives at the design state: each is a linear function
//! `c = L^T x + M^T lambda` of the solution of the linearised equilibrium (the KKT system
//! `K x + J^T lambda = F`, `J x = G` at the design state, spring and bushing preloads and the
//! supports' multipliers included in its tangent `K`) for a unit right-hand side: a unit force
//! or moment at the contact patches (`F`), or a unit prescribed travel of the rig's wheel
//! supports (`G`). The system is solved by the null-space method ([`crate::reduction`]): one
//! Cholesky factorisation of the reduced stiffness `Z^T K Z` per evaluation serves every
//! right-hand side and every adjoint.
//!
//! Derivatives (implicit function theorem): with `A(k) u = b` (`A` the symmetric KKT matrix,
//! `u = (x, lambda)`) and `c = l^T u`, `dc/dk = -w^T (dA/dk) u` with the adjoint `w = A^-1 l`.
//! The design state does not move with `k` (the bushing preloads are kept, see
//! [`crate::suspension`]), `b` and `l` do not depend on `k`, and `A` is affine in `k`: a
//! bushing's stiffness `k_d` in direction `d` enters `K` as `k_d m_d m_d^T`, `m_d` the rate of
//! its local deflection `d` per generalised coordinate, so
//! `dc/dk_d = -sum over both sides (m_d . w_x)(m_d . x)`. This is exact; there is no
//! geometric-stiffness term depending on `k`. In the reduced coordinates `x = X_p + Z y`, and
//! the adjoint's displacement part is `w_x = W + Z zeta` with `W = J^+ M` and
//! `(Z^T K Z) zeta = Z^T (L - K W)`; `(m_d . x)` and `(m_d . w_x)` are rows of
//! `B x` and `B w_x` (`B` the stacked `m_d^T`).
//!
//! The coefficients are [`kandc_kinematics::AxleKc`], the workspace's one K&C type; its doc
//! states every coefficient's definition and sign. They are met here as follows: steer is
//! `delta = -toe` on the left wheel and `+toe` on the right; the inclination to the ground is
//! `gamma = camber` on the left and `-camber` on the right. A body roll `phi` is applied as
//! opposite travel of the rig's wheel supports, `z_left = -phi t/2`, `z_right = +phi t/2`:
//! steer is unchanged by the body's roll to first order, and the inclination to the ground is
//! the inclination to the body minus `phi`. Each functional is the average of the two wheels
//! under loads in phase.

use nalgebra::{DMatrix, DVector, Matrix6, SMatrix, Vector3};
use serde::Serialize;

use kandc_bushing::Direction;
use kandc_kinematics::AxleKc;

use crate::alignment::{Side, toe_camber_gradients};
use crate::assembly::{assemble, deflection_rate};
use crate::error::Error;
use crate::reduction::{BushingRates, NullSpace, ReducedStiffness, bushing_rows};
use crate::suspension::SuspensionModel;

/// The derivatives of every coefficient with respect to one bushing stiffness (the same
/// bushing on both sides of the axle).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BushingDerivative {
    /// Bushing name.
    pub bushing: String,
    /// Direction of the stiffness.
    pub direction: Direction,
    /// The stiffness at which the derivative is taken (scale factor included). Unit: N/m or
    /// N m/rad.
    pub stiffness: f64,
    /// `d coefficient / d k`, in [`AxleKc::NAMES`] order. Unit: the coefficient's
    /// unit per N/m (or per N m/rad).
    pub d_dk: [f64; AxleKc::LEN],
}

/// A suspension axle prepared for fast K&C evaluations under bushing stiffness scale factors.
///
/// At construction: the design tangent without the bushings' elastic part `K_0`, the
/// constraint Jacobian `J` (which no stiffness changes), the null-space basis `Z` of `J`, and
/// every right-hand side and coefficient functional reduced to it ([`crate::reduction`]). Each
/// evaluation then forms the `(n - m) x (n - m)` reduced stiffness `Z^T K_0 Z + P^T D P` (20 x 20
/// for the reference front axle, whose full KKT system has 52 unknowns), factorises it once by
/// Cholesky and solves every right-hand side (and, for the derivatives, every adjoint) with
/// that one factor.
///
/// The linear solver is chosen by measurement (criterion, `kandc-benches` `compliance` bench,
/// reference front axle, load average 3.5 on 2 cores): the 20 x 20 reduced stiffness is
/// factorised in 1.15 us by nalgebra's Cholesky, 1.45-1.65 us by faer's, 1.30-1.47 us by
/// nalgebra's LU and 2.8-3.0 us by faer's; the LU of the full 52 x 52 KKT matrix, which the
/// former path factorised per evaluation, takes 12-14 us with either library. Both axles'
/// coefficients took 90 us (nalgebra LU of the KKT system) or 50 us (faer) and take 15 us;
/// with the derivatives, 121 or 60 us before and 30 us now (same session).
#[derive(Debug, Clone)]
pub struct AxleModel {
    /// The whole axle (left, right, anti-roll bar, rig supports) at design.
    pub suspension: SuspensionModel,
    /// `K_0`, symmetrised.
    fixed_tangent: DMatrix<f64>,
    /// `J`, all constraints (the supports included).
    jacobian: DMatrix<f64>,
    /// Per model bushing: body, deflection rates, rates at scale 1.
    bushings: Vec<BushingRates>,
    /// `Z^T K_0 Z` and `P = B Z` for the supported axle.
    reduced: ReducedStiffness,
    /// `Z^T (F - K_0 X_p)`: the reduced right-hand sides without the bushings' part (columns in
    /// `RHS_*` order).
    reduced_rhs: DMatrix<f64>,
    /// `B X_p`: the bushing deflection rates of the particular solutions `X_p = J^+ G`.
    particular_rates: DMatrix<f64>,
    /// `B W`, `W = J^+ M`: the bushing deflection rates of the multiplier functionals' weights.
    weight_rates: DMatrix<f64>,
    /// `Z^T (L - K_0 W)`: the coefficient functionals on the reduced coordinates (columns in
    /// [`AxleKc::NAMES`] order).
    reduced_functionals: DMatrix<f64>,
    /// The part of each coefficient that no stiffness changes:
    /// `(L - K_0 W)^T X_p + W^T F` (and the body roll's -1 in the roll camber).
    constant: [f64; AxleKc::LEN],
}

/// Column order of the unit right-hand sides.
const RHS_ROLL: usize = 0;
const RHS_TRAVEL: usize = 1;
const RHS_FY: usize = 2;
const RHS_MZ: usize = 3;
const RHS_FX_CP: usize = 4;
const RHS_FX_WC: usize = 5;
const N_RHS: usize = 6;

/// Which right-hand side each coefficient reads.
const COEF_RHS: [usize; AxleKc::LEN] = [
    RHS_ROLL, RHS_FY, RHS_ROLL, RHS_ROLL, RHS_FY, RHS_FY, RHS_MZ, RHS_FX_CP, RHS_FX_WC, RHS_TRAVEL,
];

/// The primal and (optionally) adjoint bushing deflection rates of one evaluation.
struct Solved {
    /// Local rates `[x, y, z, rx, ry, rz]` of every model bushing at the variant (stiffness
    /// times scale), in `P`'s row order.
    rates: Vec<f64>,
    coefficients: [f64; AxleKc::LEN],
    /// `E = B x` for every right-hand side: bushing direction rows, `RHS_*` columns.
    deflections: DMatrix<f64>,
    /// `P^T D`.
    weighted_transpose: DMatrix<f64>,
    factor: nalgebra::Cholesky<f64, nalgebra::Dyn>,
}

impl AxleModel {
    /// Prepare an axle model (it must have the [`crate::suspension::Layout::Axle`] layout).
    pub fn new(suspension: SuspensionModel) -> Result<Self, Error> {
        if suspension.corners.len() != 2 {
            return Err(Error::Build {
                axle: suspension.axle.clone(),
                reason: "K&C coefficients need both sides of the axle".to_owned(),
            });
        }
        let mut zeroed = suspension.model.clone();
        for b in &mut zeroed.bushings {
            b.scale = [0.0; 6];
        }
        let a = assemble(
            &zeroed,
            &suspension.design.state,
            &[],
            Some(&suspension.design.multipliers),
            true,
        );
        let mut fixed_tangent = a.tangent;
        let t = fixed_tangent.transpose();
        fixed_tangent += t;
        fixed_tangent *= 0.5;
        let bushings = bushing_rates(&suspension);
        let null = NullSpace::new(&a.jacobian)?;
        let z = &null.basis;
        let (forces, motions) = right_hand_sides(&suspension);
        let (on_x, on_lambda) = functionals(&suspension);
        let particular = &null.pseudo_inverse * motions;
        let weights = &null.pseudo_inverse * on_lambda;
        let on_x_net = on_x - &fixed_tangent * &weights;
        let reduced_rhs = z.tr_mul(&(&forces - &fixed_tangent * &particular));
        let mut constant = [0.0; AxleKc::LEN];
        for (c, v) in constant.iter_mut().enumerate() {
            let r = COEF_RHS[c];
            *v = on_x_net.column(c).dot(&particular.column(r))
                + weights.column(c).dot(&forces.column(r));
        }
        // Inclination to the ground = to the body - phi.
        constant[3] -= 1.0;
        Ok(Self {
            reduced: ReducedStiffness::new(&fixed_tangent, z, &bushings),
            particular_rates: bushing_rows(&bushings, &particular),
            weight_rates: bushing_rows(&bushings, &weights),
            reduced_functionals: z.tr_mul(&on_x_net),
            reduced_rhs,
            constant,
            fixed_tangent,
            jacobian: a.jacobian,
            bushings,
            suspension,
        })
    }

    /// The local rates of every model bushing direction at `scales` (validated).
    fn rates(&self, scales: &[[f64; 6]]) -> Result<Vec<f64>, Error> {
        self.suspension.check_scales(scales)?;
        let nb = scales.len().max(1);
        Ok(self
            .bushings
            .iter()
            .enumerate()
            .flat_map(|(i, b)| (0..6).map(move |d| b.base[d] * scales[i % nb][d]))
            .collect())
    }

    /// Factorise the reduced stiffness at `scales` and solve every right-hand side.
    fn solve(&self, scales: &[[f64; 6]]) -> Result<Solved, Error> {
        let rates = self.rates(scales)?;
        let ptd = self.reduced.weighted_transpose(&rates);
        let factor = self.reduced.factor(&ptd)?;
        let rhs = &self.reduced_rhs - &ptd * &self.particular_rates;
        let y = factor.solve(&rhs);
        let deflections = &self.particular_rates + &self.reduced.rows * &y;
        let mut coefficients = self.constant;
        for (c, v) in coefficients.iter_mut().enumerate() {
            let r = COEF_RHS[c];
            *v += self.reduced_functionals.column(c).dot(&y.column(r));
            for (i, k) in rates.iter().enumerate() {
                *v -= k * self.weight_rates[(i, c)] * deflections[(i, r)];
            }
        }
        if coefficients.iter().any(|v| !v.is_finite()) {
            return Err(Error::Singular {
                size: self.reduced.rows.ncols(),
            });
        }
        Ok(Solved {
            rates,
            coefficients,
            deflections,
            weighted_transpose: ptd,
            factor,
        })
    }

    /// Scale factors of 1 for every bushing of the axle.
    #[must_use]
    pub fn unit_scales(&self) -> Vec<[f64; 6]> {
        vec![[1.0; 6]; self.suspension.bushing_names.len()]
    }

    /// The K&C coefficients with bushing stiffness scale factors `scales` (one row per bushing
    /// of [`SuspensionModel::bushing_names`], applied to both sides).
    pub fn coefficients(&self, scales: &[[f64; 6]]) -> Result<AxleKc, Error> {
        Ok(AxleKc::from_array(self.solve(scales)?.coefficients))
    }

    /// The coefficients and their derivatives with respect to every bushing stiffness (both
    /// sides together), by the adjoint method (module docs), with the same factor.
    pub fn coefficient_derivatives(
        &self,
        scales: &[[f64; 6]],
    ) -> Result<(AxleKc, Vec<BushingDerivative>), Error> {
        let s = self.solve(scales)?;
        // Adjoints: zeta = H^-1 (Z^T (L - K_0 W) - P^T D B W); their bushing deflection rates
        // B (W + Z zeta).
        let adjoint_rhs = &self.reduced_functionals - &s.weighted_transpose * &self.weight_rates;
        let zeta = s.factor.solve(&adjoint_rhs);
        let adjoint = &self.weight_rates + &self.reduced.rows * zeta;
        let nb = self.suspension.bushing_names.len();
        let mut out = Vec::with_capacity(6 * nb);
        for (i, name) in self.suspension.bushing_names.iter().enumerate() {
            for d in Direction::ALL {
                let di = d.index();
                let mut dd = [0.0; AxleKc::LEN];
                for corner in &self.suspension.corners {
                    let row = 6 * (corner.first_bushing + i) + di;
                    for (c, v) in dd.iter_mut().enumerate() {
                        *v -= s.deflections[(row, COEF_RHS[c])] * adjoint[(row, c)];
                    }
                }
                out.push(BushingDerivative {
                    bushing: name.clone(),
                    direction: d,
                    stiffness: s.rates[6 * i + di],
                    d_dk: dd,
                });
            }
        }
        Ok((AxleKc::from_array(s.coefficients), out))
    }

    /// The wheel-centre compliance matrix of the axle (Adams/Car style): rows the
    /// displacements `[x, y, z]` (m) and rotations `[rx, ry, rz]` (rad) of the left then right
    /// wheel centre, columns the unit forces `[Fx, Fy, Fz]` (N) and moments `[Mx, My, Mz]`
    /// (N m) at the left then right wheel centre; 12x12. The wheel is carried by the spring
    /// (the rig's supports replaced by the design vertical loads as dead loads), the body fixed.
    /// Solved by the same null-space reduction as the coefficients, with the null space of the
    /// Jacobian without the supports.
    pub fn wheel_centre_compliance(&self, scales: &[[f64; 6]]) -> Result<DMatrix<f64>, Error> {
        let rates = self.rates(scales)?;
        let sm = &self.suspension;
        let support_rows: Vec<usize> = sm.supports.iter().map(|&c| sm.constraint_row(c)).collect();
        let kept: Vec<usize> = (0..self.jacobian.nrows())
            .filter(|i| !support_rows.contains(i))
            .collect();
        let jacobian = self.jacobian.select_rows(&kept);
        let null = NullSpace::new(&jacobian)?;
        let reduced = ReducedStiffness::new(&self.fixed_tangent, &null.basis, &self.bushings);
        let factor = reduced.factor(&reduced.weighted_transpose(&rates))?;
        let nc = sm.corners.len();
        let mut f = DMatrix::zeros(sm.model.n_dof(), 6 * nc);
        for (ci, c) in sm.corners.iter().enumerate() {
            for j in 0..6 {
                // The knuckle's reference point is the wheel centre: a unit wrench there is a
                // unit generalised force.
                f[(6 * c.knuckle + j, 6 * ci + j)] = 1.0;
            }
        }
        let x = &null.basis * factor.solve(&null.basis.tr_mul(&f));
        let mut c = DMatrix::zeros(6 * nc, 6 * nc);
        for (ri, corner) in sm.corners.iter().enumerate() {
            c.rows_mut(6 * ri, 6)
                .copy_from(&x.rows(6 * corner.knuckle, 6));
        }
        Ok(c)
    }

    /// The left wheel's 6x6 block of [`AxleModel::wheel_centre_compliance`].
    pub fn wheel_compliance_6x6(&self, scales: &[[f64; 6]]) -> Result<Matrix6<f64>, Error> {
        let c = self.wheel_centre_compliance(scales)?;
        Ok(Matrix6::from_fn(|i, j| c[(i, j)]))
    }

    /// The reduced stiffness `Z^T K Z` of the supported axle at `scales`, the matrix every
    /// evaluation factorises (order `n - m`: 20 for the reference front axle). Unit: that of
    /// the tangent (N/m, N, N m/rad blocks) in the orthonormal basis `Z`.
    pub fn reduced_stiffness(&self, scales: &[[f64; 6]]) -> Result<DMatrix<f64>, Error> {
        let rates = self.rates(scales)?;
        Ok(self
            .reduced
            .matrix(&self.reduced.weighted_transpose(&rates)))
    }

    /// Side of corner `i`.
    #[must_use]
    pub fn side(&self, i: usize) -> Side {
        self.suspension.corners[i].side
    }
}

/// Per model bushing: its body, its deflection rates at the design state and its rates at
/// scale 1.
fn bushing_rates(sm: &SuspensionModel) -> Vec<BushingRates> {
    let n = sm.model.n_dof();
    sm.model
        .bushings
        .iter()
        .map(|b| {
            let mut rates = SMatrix::<f64, 6, 6>::zeros();
            for j in 0..6 {
                let mut dq = DVector::zeros(n);
                dq[6 * b.body + j] = 1.0;
                rates.set_column(j, &deflection_rate(&sm.model.bodies, b, &dq));
            }
            let mut unit = b.clone();
            unit.scale = [1.0; 6];
            BushingRates {
                body: b.body,
                rates,
                base: unit.design_rates(),
            }
        })
        .collect()
}

/// The unit right-hand sides (columns in `RHS_*` order) of the supported linearised
/// equilibrium `K x + J^T lambda = F`, `J x = G`: generalised forces `F` (n rows) and
/// prescribed constraint motions `G` (m rows: the supports' travel).
fn right_hand_sides(sm: &SuspensionModel) -> (DMatrix<f64>, DMatrix<f64>) {
    let n = sm.model.n_dof();
    let m = sm.model.n_constraints();
    let t = sm.track_m;
    let mut f = DMatrix::zeros(n, N_RHS);
    let mut g = DMatrix::zeros(m, N_RHS);
    for (ci, c) in sm.corners.iter().enumerate() {
        let row = sm.constraint_row(sm.supports[ci]);
        // Roll: z_left = -t/2, z_right = +t/2 per unit phi; travel: +1 both.
        g[(row, RHS_ROLL)] = -c.side.sign() * 0.5 * t;
        g[(row, RHS_TRAVEL)] = 1.0;
        let k = 6 * c.knuckle;
        let a = c.contact_patch - c.wheel_centre;
        let mut put = |col: usize, force: Vector3<f64>, lever: Vector3<f64>| {
            let moment = lever.cross(&force);
            for j in 0..3 {
                f[(k + j, col)] += force[j];
                f[(k + 3 + j, col)] += moment[j];
            }
        };
        put(RHS_FY, Vector3::y(), a);
        put(RHS_FX_CP, Vector3::x(), a);
        put(RHS_FX_WC, Vector3::x(), Vector3::zeros());
        f[(k + 5, RHS_MZ)] += 1.0;
    }
    (f, g)
}

/// The coefficient functionals (columns in [`AxleKc::NAMES`] order): each
/// coefficient is `L^T x + M^T lambda` for the solution `(x, lambda)` of its right-hand side;
/// `L` reads the knuckles' rotations (n rows), `M` the supports' multipliers (m rows).
fn functionals(sm: &SuspensionModel) -> (DMatrix<f64>, DMatrix<f64>) {
    let n = sm.model.n_dof();
    let m = sm.model.n_constraints();
    let t = sm.track_m;
    let mut l = DMatrix::zeros(n, AxleKc::LEN);
    let mut mu = DMatrix::zeros(m, AxleKc::LEN);
    for (ci, c) in sm.corners.iter().enumerate() {
        let sign = c.side.sign();
        let (gt, gc) = toe_camber_gradients(&c.spin_axis, c.side);
        let k = 6 * c.knuckle + 3;
        // The support force on the wheel is dFz = -dlambda.
        let row = sm.constraint_row(sm.supports[ci]);
        // 0 roll stiffness: -(t/2)(dFz_l - dFz_r).
        mu[(row, 0)] += (t / 2.0) * sign;
        // 1 roll centre: t (dFz_r - dFz_l) / 4.
        mu[(row, 1)] += t / 4.0 * sign;
        // 9 wheel rate: mean dFz.
        mu[(row, 9)] += -0.5;
        for j in 0..3 {
            // steer delta = -sign toe; mean over two wheels.
            let steer = -sign * 0.5 * gt[j];
            // inclination gamma = sign camber.
            let incl = sign * 0.5 * gc[j];
            let toe = 0.5 * gt[j];
            l[(k + j, 2)] += steer;
            l[(k + j, 3)] += incl;
            l[(k + j, 4)] += steer;
            l[(k + j, 5)] += incl;
            l[(k + j, 6)] += steer;
            l[(k + j, 7)] += toe;
            l[(k + j, 8)] += toe;
        }
    }
    (l, mu)
}

/// The K&C coefficients of `model` with bushing stiffness scale factors `scales` (one row
/// `[x, y, z, rx, ry, rz]` per bushing of the axle, both sides alike): [`AxleModel::coefficients`].
pub fn axle_coefficients(model: &AxleModel, scales: &[[f64; 6]]) -> Result<AxleKc, Error> {
    model.coefficients(scales)
}

/// The coefficients and their derivatives with respect to every bushing stiffness:
/// [`AxleModel::coefficient_derivatives`].
pub fn coefficient_derivatives(
    model: &AxleModel,
    scales: &[[f64; 6]],
) -> Result<(AxleKc, Vec<BushingDerivative>), Error> {
    model.coefficient_derivatives(scales)
}
