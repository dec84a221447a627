//! The null-space reduction of the linearised equilibrium at the design state, for many
//! bushing-stiffness variants of one model.
//!
//! The linearised equilibrium is the KKT system `K x + J^T lambda = f`, `J x = g`: `K` the
//! tangent stiffness (n x n, symmetric at an equilibrium), `J` the constraint Jacobian
//! (m x n, full row rank), `f` generalised forces, `g` prescribed constraint motions (the rig's
//! wheel supports). `J` does not depend on the bushing stiffnesses, so an orthonormal basis `Z`
//! of its null space (`J Z = 0`, n x (n - m)) and its pseudo-inverse `J^+` are computed once.
//! Every solution is `x = J^+ g + Z y`, and the KKT system reduces to the `n - m` equations
//! `(Z^T K Z) y = Z^T (f - K J^+ g)`; the multipliers follow from the force rows,
//! `lambda = (J^+)^T (f - K x)`. At a stable equilibrium `Z^T K Z` is the (symmetric, positive
//! definite) stiffness of the mechanism's free motions and is factorised by Cholesky.
//!
//! The stiffness is affine in the bushing rates: `K = K_0 + B^T D B`, `D` the diagonal of the
//! local rates (stiffness times scale factor) of every bushing direction and `B` the rows of
//! their local deflection rates per generalised coordinate. With `P = B Z` (one row per bushing
//! direction) the reduced stiffness of a variant is `Z^T K_0 Z + P^T D P`: a sum of
//! `n_bushings x 6` outer products of length `n - m`, with no assembly of `K`.
//!
//! # References
//! - Nocedal & Wright, *Numerical Optimization*, 2nd ed. (2006), section 16.2 (the null-space
//!   method for the KKT system of an equality-constrained quadratic program).
//! - Golub & Van Loan, *Matrix Computations*, 4th ed. (2013), section 2.4 (the SVD, the null
//!   space and the pseudo-inverse it gives, the numerical rank).

use nalgebra::{Cholesky, DMatrix, Dyn, SMatrix, SVD};

use crate::error::Error;

/// An orthonormal basis of the null space of a constraint Jacobian and its pseudo-inverse,
/// from the singular value decomposition.
#[derive(Debug, Clone)]
pub(crate) struct NullSpace {
    /// `Z`: orthonormal columns spanning `{x : J x = 0}`, n x (n - m).
    pub(crate) basis: DMatrix<f64>,
    /// `J^+ = V_1 S^-1 U^T`, n x m: `J J^+ = I`, and `J^+ g` is the shortest `x` with
    /// `J x = g`.
    pub(crate) pseudo_inverse: DMatrix<f64>,
}

impl NullSpace {
    /// The null space of `jacobian` (m x n, m < n). A rank-deficient Jacobian (redundant
    /// constraints: the smallest of its m singular values at most `n eps` times the largest)
    /// or a non-finite one is an error.
    pub(crate) fn new(jacobian: &DMatrix<f64>) -> Result<Self, Error> {
        let (m, n) = jacobian.shape();
        let singular = Error::Singular { size: n + m };
        if m >= n || jacobian.iter().any(|v| !v.is_finite()) {
            return Err(singular);
        }
        // The SVD of J padded with zero rows to n x n gives all n right singular vectors: the
        // first m span the row space, the others the null space.
        let padded = DMatrix::from_fn(n, n, |i, j| if i < m { jacobian[(i, j)] } else { 0.0 });
        let svd = SVD::try_new(padded, true, true, f64::EPSILON, 10_000).ok_or(singular.clone())?;
        let (Some(u), Some(v_t)) = (svd.u, svd.v_t) else {
            return Err(singular);
        };
        let s = &svd.singular_values;
        if !(m == 0 || s[m - 1] > n as f64 * f64::EPSILON * s[0]) {
            return Err(singular);
        }
        let basis = v_t.rows(m, n - m).transpose();
        let v1 = v_t.rows(0, m).transpose();
        let pseudo_inverse = DMatrix::from_fn(n, m, |i, j| {
            (0..m).map(|k| v1[(i, k)] * u[(j, k)] / s[k]).sum::<f64>()
        });
        Ok(Self {
            basis,
            pseudo_inverse,
        })
    }
}

/// One bushing's place in `B`: the body it is on and its 6 x 6 deflection rates (rows: local
/// directions `[x, y, z, rx, ry, rz]`; columns: the body's coordinates `[dt; dxi]`), with its
/// rates at scale 1.
#[derive(Debug, Clone)]
pub(crate) struct BushingRates {
    /// Body index.
    pub(crate) body: usize,
    /// `d x_local / d q_body` at the design state.
    pub(crate) rates: SMatrix<f64, 6, 6>,
    /// Local rates at scale 1 (the linear stiffness, or a table's slope at zero deflection).
    /// Unit: N/m, N m/rad.
    pub(crate) base: [f64; 6],
}

/// `P = B M` for a matrix `M` with one row per generalised coordinate: one row per bushing
/// direction (bushing `i`, direction `d` at row `6 i + d`).
pub(crate) fn bushing_rows(bushings: &[BushingRates], m: &DMatrix<f64>) -> DMatrix<f64> {
    let mut out = DMatrix::zeros(6 * bushings.len(), m.ncols());
    for (i, b) in bushings.iter().enumerate() {
        let block = b.rates * m.rows(6 * b.body, 6);
        out.rows_mut(6 * i, 6).copy_from(&block);
    }
    out
}

/// The reduced stiffness `Z^T K Z = Z^T K_0 Z + P^T D P` of every variant of one model.
#[derive(Debug, Clone)]
pub(crate) struct ReducedStiffness {
    /// `Z^T K_0 Z`, symmetrised. Unit: that of `K` in the basis's (dimensionless) coordinates.
    fixed: DMatrix<f64>,
    /// `P = B Z`: bushing direction rows, reduced-coordinate columns.
    pub(crate) rows: DMatrix<f64>,
    /// `P^T`, kept so that every product is a plain (blocked) matrix product.
    rows_t: DMatrix<f64>,
}

impl ReducedStiffness {
    /// Reduce the fixed tangent `k0` (the tangent with every bushing's rate at zero) and the
    /// bushings' rates to the null space `z`.
    pub(crate) fn new(k0: &DMatrix<f64>, z: &DMatrix<f64>, bushings: &[BushingRates]) -> Self {
        let mut fixed = z.tr_mul(&(k0 * z));
        // K_0 is symmetric at an equilibrium up to round-off; keep the reduced form exactly so.
        let t = fixed.transpose();
        fixed += t;
        fixed *= 0.5;
        let rows = bushing_rows(bushings, z);
        Self {
            fixed,
            rows_t: rows.transpose(),
            rows,
        }
    }

    /// `P^T D` for the bushing direction rates `rates` (stiffness times scale, in `P`'s row
    /// order): the left factor of every product with the bushings' part.
    pub(crate) fn weighted_transpose(&self, rates: &[f64]) -> DMatrix<f64> {
        let mut ptd = self.rows_t.clone();
        for (mut column, k) in ptd.column_iter_mut().zip(rates) {
            column *= *k;
        }
        ptd
    }

    /// The reduced stiffness `Z^T K_0 Z + (P^T D) P` from `ptd = P^T D`.
    pub(crate) fn matrix(&self, ptd: &DMatrix<f64>) -> DMatrix<f64> {
        let mut h = ptd * &self.rows;
        h += &self.fixed;
        h
    }

    /// The Cholesky factor of [`ReducedStiffness::matrix`]. A matrix that is not positive
    /// definite (the design state is not a stable equilibrium of the variant, or a free
    /// mechanism is left) is an error.
    pub(crate) fn factor(&self, ptd: &DMatrix<f64>) -> Result<Cholesky<f64, Dyn>, Error> {
        let h = self.matrix(ptd);
        let size = h.nrows();
        Cholesky::new(h).ok_or(Error::Singular { size })
    }
}
