//! Per-axle K&C coefficients, the wheel-centre compliance matrix, and the derivatives of the
//! coefficients with respect to every bushing stiffness.
//!
//! K&C coefficients are derivatives at the design state (K&C coupling in the repository's docs/):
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
//! # Sign conventions (vehicle axes ISO 8855; docs/conventions.md in the repository)
//! - Road-wheel steer `delta` positive to the left (about +z): `delta = -toe` on the left wheel,
//!   `+toe` on the right (toe positive toe-in). Inclination to the ground `gamma` positive with
//!   the wheel top towards +y: `gamma = camber` on the left, `-camber` on the right (camber
//!   positive top outboard). The axle value is the average of the two wheels under loads in
//!   phase (both lateral forces towards +y, as in cornering), which by symmetry equals one wheel
//!   under its own load.
//! - Roll angle `phi` of the body positive about +x (right side down, as in a left turn). In the
//!   rig the body is fixed and the wheels move instead: `z_left = -phi t/2`, `z_right = +phi t/2`.
//!   Steer is unchanged by the body's roll to first order; the inclination to the ground is the
//!   inclination to the body minus `phi`.

use faer::Mat;
use nalgebra::{DMatrix, DVector, Matrix6, SMatrix, Vector3};
use serde::Serialize;

use kandc_bushing::Direction;

use crate::alignment::{Side, toe_camber_gradients};
use crate::assembly::{assemble, deflection_rate};
use crate::error::Error;
use crate::solver::kkt_matrix;
use crate::suspension::SuspensionModel;

/// The K&C coefficients of one axle at its design state.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AxleCoefficients {
    /// Roll stiffness at the wheels (springs, anti-roll bar, bushings): roll moment of the
    /// vertical wheel forces per body roll angle, `K_phi = -(t/2) d(Fz_left - Fz_right)/d phi`.
    /// Unit: N m/rad, positive.
    pub roll_stiffness_nm_per_rad: f64,
    /// Force-based roll-centre height: with the wheel centres held, unit lateral forces at both
    /// contact patches change the vertical support forces by `dFz`; the height above the ground
    /// at which the axle's lateral force produces no roll moment is
    /// `h = t (dFz_right - dFz_left) / (4 Fy)` (Fy per wheel). Unit: m, positive above ground.
    pub roll_centre_height_m: f64,
    /// Roll steer `epsilon = d delta / d phi`. Unit: rad/rad.
    pub roll_steer_rad_per_rad: f64,
    /// Roll camber `Gamma = d gamma / d phi`, inclination to the ground (top towards +y). A
    /// wheel fixed to the body has -1. Unit: rad/rad.
    pub roll_camber_rad_per_rad: f64,
    /// Lateral-force compliance steer `d delta / d Fy`, force at the contact patch. Unit: rad/N.
    pub lateral_compliance_steer_rad_per_n: f64,
    /// Lateral-force compliance camber `d gamma / d Fy`, force at the contact patch. Unit: rad/N.
    pub lateral_compliance_camber_rad_per_n: f64,
    /// Aligning-torque compliance steer `d delta / d Mz`, moment about +z. Unit: rad/(N m).
    pub aligning_compliance_steer_rad_per_nm: f64,
    /// Longitudinal compliance steer as toe: `d toe / d Fx` (toe-in positive, the same on both
    /// wheels) for a longitudinal force at the contact patch (braking is `Fx < 0`). Unit: rad/N.
    pub braking_compliance_toe_rad_per_n: f64,
    /// `d toe / d Fx` for a longitudinal force at the wheel centre (driving, `Fx > 0`).
    /// Unit: rad/N.
    pub driving_compliance_toe_rad_per_n: f64,
    /// Wheel rate: vertical force at the wheel centre per parallel wheel travel (springs and
    /// bushings; the bar does not act in parallel travel). Unit: N/m.
    pub wheel_rate_n_per_m: f64,
}

impl AxleCoefficients {
    /// Number of coefficients.
    pub const COUNT: usize = 10;

    /// Field names, in [`AxleCoefficients::values`] order.
    pub const NAMES: [&'static str; Self::COUNT] = [
        "roll_stiffness_nm_per_rad",
        "roll_centre_height_m",
        "roll_steer_rad_per_rad",
        "roll_camber_rad_per_rad",
        "lateral_compliance_steer_rad_per_n",
        "lateral_compliance_camber_rad_per_n",
        "aligning_compliance_steer_rad_per_nm",
        "braking_compliance_toe_rad_per_n",
        "driving_compliance_toe_rad_per_n",
        "wheel_rate_n_per_m",
    ];

    /// The coefficients as an array, in [`AxleCoefficients::NAMES`] order.
    #[must_use]
    pub fn values(&self) -> [f64; Self::COUNT] {
        [
            self.roll_stiffness_nm_per_rad,
            self.roll_centre_height_m,
            self.roll_steer_rad_per_rad,
            self.roll_camber_rad_per_rad,
            self.lateral_compliance_steer_rad_per_n,
            self.lateral_compliance_camber_rad_per_n,
            self.aligning_compliance_steer_rad_per_nm,
            self.braking_compliance_toe_rad_per_n,
            self.driving_compliance_toe_rad_per_n,
            self.wheel_rate_n_per_m,
        ]
    }

    fn from_values(v: &[f64; Self::COUNT]) -> Self {
        Self {
            roll_stiffness_nm_per_rad: v[0],
            roll_centre_height_m: v[1],
            roll_steer_rad_per_rad: v[2],
            roll_camber_rad_per_rad: v[3],
            lateral_compliance_steer_rad_per_n: v[4],
            lateral_compliance_camber_rad_per_n: v[5],
            aligning_compliance_steer_rad_per_nm: v[6],
            braking_compliance_toe_rad_per_n: v[7],
            driving_compliance_toe_rad_per_n: v[8],
            wheel_rate_n_per_m: v[9],
        }
    }
}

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
    /// `d coefficient / d k`, in [`AxleCoefficients::NAMES`] order. Unit: the coefficient's
    /// unit per N/m (or per N m/rad).
    pub d_dk: [f64; AxleCoefficients::COUNT],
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
const COEF_RHS: [usize; AxleCoefficients::COUNT] = [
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

    /// The coefficient functionals (columns in [`AxleCoefficients::NAMES`] order): each
    /// coefficient is `L^T x` for the solution `x` of its right-hand side.
    fn functionals(&self, s: f64) -> DMatrix<f64> {
        let sm = &self.suspension;
        let n = sm.model.n_dof();
        let m = sm.model.n_constraints();
        let t = sm.track_m;
        let mut l = DMatrix::zeros(n + m, AxleCoefficients::COUNT);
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
    pub fn coefficients(
        &self,
        scales: &[[f64; 6]],
        solver: LinearSolver,
    ) -> Result<AxleCoefficients, Error> {
        self.check_scales(scales)?;
        let (a, s) = self.kkt(scales);
        let lu = Factor::new(a, solver)?;
        let x = lu.solve(&self.rhs(s))?;
        let l = self.functionals(s);
        let mut v = [0.0; AxleCoefficients::COUNT];
        for (c, val) in v.iter_mut().enumerate() {
            *val = l.column(c).dot(&x.column(COEF_RHS[c]));
        }
        // Inclination to the ground = to the body - phi.
        v[3] -= 1.0;
        Ok(AxleCoefficients::from_values(&v))
    }

    /// The coefficients and their derivatives with respect to every bushing stiffness (both
    /// sides together), by the adjoint method (module docs).
    pub fn coefficient_derivatives(
        &self,
        scales: &[[f64; 6]],
        solver: LinearSolver,
    ) -> Result<(AxleCoefficients, Vec<BushingDerivative>), Error> {
        self.check_scales(scales)?;
        let (a, s) = self.kkt(scales);
        let lu = Factor::new(a, solver)?;
        let x = lu.solve(&self.rhs(s))?;
        let l = self.functionals(s);
        let z = lu.solve(&l)?;
        let mut v = [0.0; AxleCoefficients::COUNT];
        for (c, val) in v.iter_mut().enumerate() {
            *val = l.column(c).dot(&x.column(COEF_RHS[c]));
        }
        v[3] -= 1.0;
        let nb = self.suspension.bushing_names.len();
        let mut out = Vec::with_capacity(6 * nb);
        for (i, name) in self.suspension.bushing_names.iter().enumerate() {
            for d in Direction::ALL {
                let di = d.index();
                let mut dd = [0.0; AxleCoefficients::COUNT];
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
        Ok((AxleCoefficients::from_values(&v), out))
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

/// The axle model of one axle of a resolved vehicle (both sides, anti-roll bar, rig supports).
pub fn axle_model(
    vehicle: &crate::vehicle::ResolvedVehicle,
    axle: crate::vehicle::Axle,
) -> Result<AxleModel, Error> {
    let input = crate::suspension::from_vehicle::suspension_input(vehicle, axle);
    let s = SuspensionModel::build(
        axle.key(),
        &input,
        crate::suspension::Layout::Axle,
        crate::suspension::Joints::Bushings,
    )?;
    AxleModel::new(s)
}

/// The K&C coefficients of `model` with bushing stiffness scale factors `scales` (one row
/// `[x, y, z, rx, ry, rz]` per bushing of the axle, both sides alike).
///
/// Uses faer's LU: at the real size (a 52x52 KKT matrix for the front axle, 6 right-hand
/// sides) it is about 20 % faster than nalgebra's in the criterion bench
/// (`coefficients/both_axles`: 131 us vs 165 us), though nalgebra factorises a single 52x52
/// matrix slightly faster (27 us vs 33 us); Newton's single-right-hand-side steps use nalgebra.
pub fn axle_coefficients(
    model: &AxleModel,
    scales: &[[f64; 6]],
) -> Result<AxleCoefficients, Error> {
    model.coefficients(scales, LinearSolver::Faer)
}

/// The coefficients and their derivatives with respect to every bushing stiffness.
pub fn coefficient_derivatives(
    model: &AxleModel,
    scales: &[[f64; 6]],
) -> Result<(AxleCoefficients, Vec<BushingDerivative>), Error> {
    model.coefficient_derivatives(scales, LinearSolver::Faer)
}

/// Factorise a dense matrix with `solver` (the LU of Newton and of the K&C system; public for
/// the benchmarks that compare the two back ends at the real size).
pub fn lu_factorise(a: &DMatrix<f64>, solver: LinearSolver) -> Result<(), Error> {
    Factor::new(a.clone(), solver).map(|_| ())
}
