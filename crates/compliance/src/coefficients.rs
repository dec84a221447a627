//! Per-axle K&C coefficients, the wheel-centre compliance matrix, and the derivatives of the
//! coefficients with respect to every bushing stiffness.
//!
//! The coefficients are [`kandc_kinematics::AxleKc`], the workspace's one K&C type; its doc
//! states every coefficient's definition and sign. They are derivatives at the design state:
//! each is a linear function of the solution of the linearised equilibrium (the KKT system at
//! the design state, spring and bushing preloads and the supports' multipliers included in its
//! tangent) for a unit right-hand side: a unit force or moment at the contact patches, or a unit
//! prescribed travel of the rig's wheel supports. One LU factorisation serves them all.
//!
//! Derivatives (implicit function theorem): with `A(k) x = b` and a coefficient `c = L^T x`,
//! `dc/dk = -z^T (dA/dk) x` with the adjoint `z = A^-1 L` (`A` is symmetric). The design state
//! does not move with `k` (the bushing preloads are kept, see [`crate::suspension`]), `b` and
//! `L` do not depend on `k`, and `A` is affine in `k`: a bushing's stiffness `k_d` in
//! direction `d` enters as `k_d m_d m_d^T`, `m_d` the rate of its local deflection `d` per
//! generalised coordinate, so `dc/dk_d = -sum over both sides (m_d . z)(m_d . x)`. This is
//! exact; there is no geometric-stiffness term depending on `k`.
//!
//! # How the conventions of [`kandc_kinematics::AxleKc`] are met here
//! Steer is `delta = -toe` on the left wheel and `+toe` on the right; the inclination to the
//! ground is `gamma = camber` on the left and `-camber` on the right. A body roll `phi` is
//! applied as opposite travel of the rig's wheel supports, `z_left = -phi t/2`,
//! `z_right = +phi t/2`: steer is unchanged by the body's roll to first order, and the
//! inclination to the ground is the inclination to the body minus `phi`. Each functional is the
//! average of the two wheels under loads in phase.

use faer::Mat;
use nalgebra::{DMatrix, DVector, Matrix6, SMatrix, Vector3};
use serde::Serialize;

use kandc_bushing::Direction;
use kandc_kinematics::AxleKc;

use crate::alignment::{Side, toe_camber_gradients};
use crate::assembly::{assemble, deflection_rate};
use crate::error::Error;
use crate::solver::kkt_matrix;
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

/// A suspension axle prepared for fast K&C evaluations under bushing stiffness scale factors:
/// the design tangent without the bushings' elastic part is assembled once, and each
/// evaluation adds the bushings' `k m m^T` terms, factorises once and solves.
#[derive(Debug, Clone)]
pub struct AxleModel {
    /// The whole axle (left, right, anti-roll bar, rig supports) at design.
    pub suspension: SuspensionModel,
    fixed_tangent: DMatrix<f64>,
    jacobian: DMatrix<f64>,
    /// Per model bushing: body index and the 6x6 matrix of deflection rates (rows: local
    /// directions; columns: the body's 6 coordinates).
    rates: Vec<(usize, SMatrix<f64, 6, 6>)>,
    /// Per model bushing: the design rates at scale 1 (the linear stiffness, or a table's slope
    /// at zero deflection).
    base_rates: Vec<[f64; 6]>,
}

/// Linear solver for the assembled system.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LinearSolver {
    /// nalgebra's dense LU with partial pivoting.
    #[default]
    Nalgebra,
    /// faer's dense LU with partial pivoting.
    Faer,
}

enum Factor {
    Nalgebra(nalgebra::LU<f64, nalgebra::Dyn, nalgebra::Dyn>),
    Faer(faer::linalg::solvers::PartialPivLu<f64>),
}

impl Factor {
    fn new(a: DMatrix<f64>, which: LinearSolver) -> Result<Self, Error> {
        let size = a.nrows();
        match which {
            LinearSolver::Nalgebra => {
                let lu = a.lu();
                if lu.is_invertible() {
                    Ok(Self::Nalgebra(lu))
                } else {
                    Err(Error::Singular { size })
                }
            }
            LinearSolver::Faer => {
                let m = Mat::from_fn(size, size, |i, j| a[(i, j)]);
                Ok(Self::Faer(m.partial_piv_lu()))
            }
        }
    }

    fn solve(&self, b: &DMatrix<f64>) -> Result<DMatrix<f64>, Error> {
        let out = match self {
            Self::Nalgebra(lu) => lu.solve(b).ok_or(Error::Singular { size: b.nrows() })?,
            Self::Faer(lu) => {
                use faer::linalg::solvers::Solve;
                let rhs = Mat::from_fn(b.nrows(), b.ncols(), |i, j| b[(i, j)]);
                let x = lu.solve(&rhs);
                DMatrix::from_fn(b.nrows(), b.ncols(), |i, j| x[(i, j)])
            }
        };
        if out.iter().all(|v| v.is_finite()) {
            Ok(out)
        } else {
            Err(Error::Singular { size: b.nrows() })
        }
    }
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
        let n = suspension.model.n_dof();
        let rates = suspension
            .model
            .bushings
            .iter()
            .map(|b| {
                let mut m = SMatrix::<f64, 6, 6>::zeros();
                for j in 0..6 {
                    let mut dq = DVector::zeros(n);
                    dq[6 * b.body + j] = 1.0;
                    let x = deflection_rate(&suspension.model.bodies, b, &dq);
                    m.set_column(j, &x);
                }
                (b.body, m)
            })
            .collect();
        let base_rates = suspension
            .model
            .bushings
            .iter()
            .map(|b| {
                let mut unit = b.clone();
                unit.scale = [1.0; 6];
                unit.design_rates()
            })
            .collect();
        Ok(Self {
            suspension,
            base_rates,
            fixed_tangent: a.tangent,
            jacobian: a.jacobian,
            rates,
        })
    }

    fn check_scales(&self, scales: &[[f64; 6]]) -> Result<(), Error> {
        let mut s = self.suspension.clone();
        s.set_scales(scales)
    }

    /// The design tangent with the bushings at `stiffness * scales`.
    fn tangent(&self, scales: &[[f64; 6]]) -> DMatrix<f64> {
        let mut k = self.fixed_tangent.clone();
        let nb = self.suspension.bushing_names.len();
        for (idx, (body, m)) in self.rates.iter().enumerate() {
            let s = scales[idx % nb.max(1)];
            let diag = Matrix6::from_diagonal(&nalgebra::Vector6::from_fn(|i, _| {
                self.base_rates[idx][i] * s[i]
            }));
            let block = m.transpose() * diag * m;
            let o = 6 * body;
            for c in 0..6 {
                for r in 0..6 {
                    k[(o + r, o + c)] += block[(r, c)];
                }
            }
        }
        k
    }

    /// The unit right-hand sides (columns in `RHS_*` order) of the supported KKT system.
    fn rhs(&self, s: f64) -> DMatrix<f64> {
        let sm = &self.suspension;
        let n = sm.model.n_dof();
        let m = sm.model.n_constraints();
        let t = sm.track_m;
        let mut b = DMatrix::zeros(n + m, N_RHS);
        for (ci, c) in sm.corners.iter().enumerate() {
            let row = n + sm.constraint_row(sm.supports[ci]);
            // Roll: z_left = -t/2, z_right = +t/2 per unit phi; travel: +1 both.
            b[(row, RHS_ROLL)] = s * (-c.side.sign() * 0.5 * t);
            b[(row, RHS_TRAVEL)] = s;
            let k = 6 * c.knuckle;
            let a = c.contact_patch - c.wheel_centre;
            let put = |b: &mut DMatrix<f64>, col: usize, f: Vector3<f64>, lever: Vector3<f64>| {
                let mo = lever.cross(&f);
                for j in 0..3 {
                    b[(k + j, col)] += f[j];
                    b[(k + 3 + j, col)] += mo[j];
                }
            };
            put(&mut b, RHS_FY, Vector3::y(), a);
            put(&mut b, RHS_FX_CP, Vector3::x(), a);
            put(&mut b, RHS_FX_WC, Vector3::x(), Vector3::zeros());
            b[(k + 5, RHS_MZ)] += 1.0;
        }
        b
    }

    /// The coefficient functionals (columns in [`AxleKc::NAMES`] order): each
    /// coefficient is `L^T x` for the solution `x` of its right-hand side.
    fn functionals(&self, s: f64) -> DMatrix<f64> {
        let sm = &self.suspension;
        let n = sm.model.n_dof();
        let m = sm.model.n_constraints();
        let t = sm.track_m;
        let mut l = DMatrix::zeros(n + m, AxleKc::LEN);
        for (ci, c) in sm.corners.iter().enumerate() {
            let sign = c.side.sign();
            let (gt, gc) = toe_camber_gradients(&c.spin_axis, c.side);
            let k = 6 * c.knuckle + 3;
            // Support force on the wheel dFz = -s dlambda'.
            let row = n + sm.constraint_row(sm.supports[ci]);
            // 0 roll stiffness: -(t/2)(dFz_l - dFz_r).
            l[(row, 0)] += -(t / 2.0) * sign * (-s);
            // 1 roll centre: t (dFz_r - dFz_l) / 4.
            l[(row, 1)] += t / 4.0 * (-sign) * (-s);
            // 9 wheel rate: mean dFz.
            l[(row, 9)] += 0.5 * (-s);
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
        l
    }

    /// The symmetric supported KKT matrix at `scales` and its row scale.
    fn kkt(&self, scales: &[[f64; 6]]) -> (DMatrix<f64>, f64) {
        let k = self.tangent(scales);
        let (mut a, s) = kkt_matrix(&k, &self.jacobian);
        let t = a.transpose();
        a += t;
        a *= 0.5;
        (a, s)
    }

    /// Scale factors of 1 for every bushing of the axle.
    #[must_use]
    pub fn unit_scales(&self) -> Vec<[f64; 6]> {
        vec![[1.0; 6]; self.suspension.bushing_names.len()]
    }

    /// The K&C coefficients with bushing stiffness scale factors `scales` (one row per bushing
    /// of [`SuspensionModel::bushing_names`], applied to both sides).
    pub fn coefficients(&self, scales: &[[f64; 6]], solver: LinearSolver) -> Result<AxleKc, Error> {
        self.check_scales(scales)?;
        let (a, s) = self.kkt(scales);
        let lu = Factor::new(a, solver)?;
        let x = lu.solve(&self.rhs(s))?;
        let l = self.functionals(s);
        let mut v = [0.0; AxleKc::LEN];
        for (c, val) in v.iter_mut().enumerate() {
            *val = l.column(c).dot(&x.column(COEF_RHS[c]));
        }
        // Inclination to the ground = to the body - phi.
        v[3] -= 1.0;
        Ok(AxleKc::from_array(v))
    }

    /// The coefficients and their derivatives with respect to every bushing stiffness (both
    /// sides together), by the adjoint method (module docs).
    pub fn coefficient_derivatives(
        &self,
        scales: &[[f64; 6]],
        solver: LinearSolver,
    ) -> Result<(AxleKc, Vec<BushingDerivative>), Error> {
        self.check_scales(scales)?;
        let (a, s) = self.kkt(scales);
        let lu = Factor::new(a, solver)?;
        let x = lu.solve(&self.rhs(s))?;
        let l = self.functionals(s);
        let z = lu.solve(&l)?;
        let mut v = [0.0; AxleKc::LEN];
        for (c, val) in v.iter_mut().enumerate() {
            *val = l.column(c).dot(&x.column(COEF_RHS[c]));
        }
        v[3] -= 1.0;
        let nb = self.suspension.bushing_names.len();
        let mut out = Vec::with_capacity(6 * nb);
        for (i, name) in self.suspension.bushing_names.iter().enumerate() {
            for d in Direction::ALL {
                let di = d.index();
                let mut dd = [0.0; AxleKc::LEN];
                for c in &self.suspension.corners {
                    let idx = c.first_bushing + i;
                    let (body, m) = &self.rates[idx];
                    let row = m.row(di);
                    for (ci, val) in dd.iter_mut().enumerate() {
                        let xc = x.column(COEF_RHS[ci]);
                        let zc = z.column(ci);
                        let (mut mx, mut mz) = (0.0, 0.0);
                        for j in 0..6 {
                            mx += row[j] * xc[6 * body + j];
                            mz += row[j] * zc[6 * body + j];
                        }
                        *val -= mx * mz;
                    }
                }
                let k = self.base_rates[i][di] * scales[i][di];
                out.push(BushingDerivative {
                    bushing: name.clone(),
                    direction: d,
                    stiffness: k,
                    d_dk: dd,
                });
            }
        }
        Ok((AxleKc::from_array(v), out))
    }

    /// The wheel-centre compliance matrix of the axle (Adams/Car style): rows the
    /// displacements `[x, y, z]` (m) and rotations `[rx, ry, rz]` (rad) of the left then right
    /// wheel centre, columns the unit forces `[Fx, Fy, Fz]` (N) and moments `[Mx, My, Mz]`
    /// (N m) at the left then right wheel centre; 12x12. The wheel is carried by the spring
    /// (the rig's supports replaced by the design vertical loads as dead loads), the body fixed.
    pub fn wheel_centre_compliance(
        &self,
        scales: &[[f64; 6]],
        solver: LinearSolver,
    ) -> Result<DMatrix<f64>, Error> {
        self.check_scales(scales)?;
        let sm = &self.suspension;
        let (a, _) = self.kkt(scales);
        let n = sm.model.n_dof();
        let drop: Vec<usize> = sm
            .supports
            .iter()
            .map(|&c| n + sm.constraint_row(c))
            .collect();
        let keep: Vec<usize> = (0..a.nrows()).filter(|i| !drop.contains(i)).collect();
        let reduced = DMatrix::from_fn(keep.len(), keep.len(), |i, j| a[(keep[i], keep[j])]);
        let lu = Factor::new(reduced, solver)?;
        let nc = sm.corners.len();
        let mut b = DMatrix::zeros(keep.len(), 6 * nc);
        for (ci, c) in sm.corners.iter().enumerate() {
            for j in 0..6 {
                // The knuckle's reference point is the wheel centre: a unit wrench there is a
                // unit generalised force.
                b[(6 * c.knuckle + j, 6 * ci + j)] = 1.0;
            }
        }
        let x = lu.solve(&b)?;
        let mut c = DMatrix::zeros(6 * nc, 6 * nc);
        for (ri, corner) in sm.corners.iter().enumerate() {
            for j in 0..6 {
                for col in 0..6 * nc {
                    c[(6 * ri + j, col)] = x[(6 * corner.knuckle + j, col)];
                }
            }
        }
        Ok(c)
    }

    /// The left wheel's 6x6 block of [`AxleModel::wheel_centre_compliance`].
    pub fn wheel_compliance_6x6(
        &self,
        scales: &[[f64; 6]],
        solver: LinearSolver,
    ) -> Result<Matrix6<f64>, Error> {
        let c = self.wheel_centre_compliance(scales, solver)?;
        Ok(Matrix6::from_fn(|i, j| c[(i, j)]))
    }

    /// The supported design KKT matrix at `scales` (for benchmarks of the linear solvers).
    #[must_use]
    pub fn design_kkt(&self, scales: &[[f64; 6]]) -> DMatrix<f64> {
        self.kkt(scales).0
    }

    /// Side of corner `i`.
    #[must_use]
    pub fn side(&self, i: usize) -> Side {
        self.suspension.corners[i].side
    }
}

/// The K&C coefficients of `model` with bushing stiffness scale factors `scales` (one row
/// `[x, y, z, rx, ry, rz]` per bushing of the axle, both sides alike).
///
/// Uses faer's LU: at the real size (a 52x52 KKT matrix for the front axle, 6 right-hand
/// sides) it is about 20 % faster than nalgebra's in the criterion bench
/// (`coefficients/both_axles`: 131 us vs 165 us), though nalgebra factorises a single 52x52
/// matrix slightly faster (27 us vs 33 us); Newton's single-right-hand-side steps use nalgebra.
pub fn axle_coefficients(model: &AxleModel, scales: &[[f64; 6]]) -> Result<AxleKc, Error> {
    model.coefficients(scales, LinearSolver::Faer)
}

/// The coefficients and their derivatives with respect to every bushing stiffness.
pub fn coefficient_derivatives(
    model: &AxleModel,
    scales: &[[f64; 6]],
) -> Result<(AxleKc, Vec<BushingDerivative>), Error> {
    model.coefficient_derivatives(scales, LinearSolver::Faer)
}

/// Factorise a dense matrix with `solver` (the LU of Newton and of the K&C system; public for
/// the benchmarks that compare the two back ends at the real size).
pub fn lu_factorise(a: &DMatrix<f64>, solver: LinearSolver) -> Result<(), Error> {
    Factor::new(a.clone(), solver).map(|_| ())
}
