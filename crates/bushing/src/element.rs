//! The 6-DOF bushing element: local diagonal stiffness, orientation, global stiffness
//! (paper eqs 42–44 and 57–60) and the restoring force and moment.
//!
//! # Frames and the paper's `[R]`
//!
//! `orientation` is the rotation `R` from the bush frame to the global frame: a vector with
//! bush-frame components `v_l` has global components `v_g = R v_l`, and the columns of `R` are
//! the bush axes expressed in the global frame. The global stiffness is then
//! `K_g = R K_l Rᵀ`. The paper's eq 44 writes `[R_S]ᵀ K [R_S]` and calls `[R_S]` the
//! transformation "from the local coordinate system to the global": that product is the
//! same matrix only if its `[R_S]` maps *global components to local ones*, i.e. `[R_S] = Rᵀ`.
//! We take that reading (the other would not be frame-invariant).
//!
//! # Sign
//!
//! `displacement` `d` and small `rotation` vector `θ` are those of the moving body (control
//! arm, link) relative to the chassis at the bush centre, in the global frame: the paper's `Q`
//! of eqs 42 and 57 (deflected state minus the static-load state). The paper's eq 43/58 gives
//! the force *on the bush*, `K Q`; the bush's reaction on the moving body (eq 60) is
//! `[F; M] = −K_g [d; θ]`, which is what [`Bushing6::restoring_wrench`] returns. The moment is
//! about the bush centre.

use nalgebra::{Matrix3, Matrix6, Rotation3, Unit, Vector3, Vector6};

use crate::{Direction, Error, LocalStiffness, NonlinearCurves};

/// The bush frame for a bush whose axis points along `axis` (global components), as the rotation
/// from the bush frame to the global frame.
///
/// Local x is `axis` normalised; local z is global up (`[0, 0, 1]`) made orthogonal to x, or
/// global x made orthogonal to x when the axis is vertical (up's orthogonal part shorter than
/// 1e-9); local y = z × x, so the frame is right-handed. A zero or non-finite axis is an error.
pub fn bush_frame_from_axis(axis: &Vector3<f64>) -> Result<Rotation3<f64>, Error> {
    let invalid = || Error::InvalidAxis {
        x: axis.x,
        y: axis.y,
        z: axis.z,
    };
    let norm = axis.norm();
    if !(norm.is_finite() && norm > 0.0) {
        return Err(invalid());
    }
    let x = axis / norm;
    let orthogonal = |v: Vector3<f64>| v - x * x.dot(&v);
    let mut z = orthogonal(Vector3::z());
    if z.norm() < 1e-9 {
        z = orthogonal(Vector3::x());
    }
    let z = z.normalize();
    let y = z.cross(&x);
    let m = Matrix3::from_columns(&[x, y, z]);
    Ok(Rotation3::from_matrix_unchecked(m))
}

/// A 6-DOF bushing: diagonal stiffness in its own frame, its orientation, and optional
/// non-linear force–deflection tables.
#[derive(Debug, Clone, PartialEq)]
pub struct Bushing6 {
    /// Stiffness in the bush frame: the linear (small-deflection) rates. Where a table is given
    /// in `curves` the table replaces this value in [`Self::restoring_wrench`] and
    /// [`Self::tangent_stiffness`]; [`Self::global_stiffness`] always uses these values.
    pub stiffness: LocalStiffness,
    /// Rotation from the bush frame to the global frame (see the module docs).
    pub orientation: Rotation3<f64>,
    /// Optional per-direction force–deflection tables.
    pub curves: Option<NonlinearCurves>,
}

/// `R e_i` for a 6-vector direction: the global 3-vector of local axis `i mod 3`.
fn axis_column(r: &Rotation3<f64>, d: Direction) -> Vector3<f64> {
    r.matrix().column(d.index() % 3).into_owned()
}

/// `blockdiag(R diag(k[0..3]) Rᵀ, R diag(k[3..6]) Rᵀ)`, computed per 3×3 block.
fn rotate_diagonal(r: &Rotation3<f64>, k: &[f64; 6]) -> Matrix6<f64> {
    let m = r.matrix();
    let kt = m * Matrix3::from_diagonal(&Vector3::new(k[0], k[1], k[2])) * m.transpose();
    let kr = m * Matrix3::from_diagonal(&Vector3::new(k[3], k[4], k[5])) * m.transpose();
    let mut out = Matrix6::zeros();
    out.fixed_view_mut::<3, 3>(0, 0).copy_from(&kt);
    out.fixed_view_mut::<3, 3>(3, 3).copy_from(&kr);
    out
}

impl Bushing6 {
    /// A linear bushing.
    #[must_use]
    pub fn new(stiffness: LocalStiffness, orientation: Rotation3<f64>) -> Self {
        Bushing6 {
            stiffness,
            orientation,
            curves: None,
        }
    }

    /// A bushing with non-linear tables.
    #[must_use]
    pub fn with_curves(mut self, curves: NonlinearCurves) -> Self {
        self.curves = Some(curves);
        self
    }

    /// A linear bushing whose axis is `axis` (global), with the frame of
    /// [`bush_frame_from_axis`].
    pub fn from_axis(stiffness: LocalStiffness, axis: &Vector3<f64>) -> Result<Self, Error> {
        stiffness.validate()?;
        Ok(Self::new(stiffness, bush_frame_from_axis(axis)?))
    }

    /// Local stiffness matrix `diag(k_x, k_y, k_z, k_rx, k_ry, k_rz)` (eq 44's `K_St^l`,
    /// `K_Sr^l` on the diagonal blocks).
    #[must_use]
    pub fn local_stiffness_matrix(&self) -> Matrix6<f64> {
        Matrix6::from_diagonal(&Vector6::from(self.stiffness.as_array()))
    }

    /// Global stiffness `[[R K_t Rᵀ, 0], [0, R K_r Rᵀ]]` about the bush centre (paper eq 44,
    /// whose `[R_S]ᵀ K [R_S]` has `[R_S] = Rᵀ`, see the module docs). Symmetric, and positive
    /// definite for positive stiffnesses.
    #[must_use]
    pub fn global_stiffness(&self) -> Matrix6<f64> {
        rotate_diagonal(&self.orientation, &self.stiffness.as_array())
    }

    /// Local generalised deflection `[Rᵀ d; Rᵀ θ]`.
    fn local_deflection(&self, displacement: &Vector3<f64>, rotation: &Vector3<f64>) -> [f64; 6] {
        let rt = self.orientation.inverse();
        let d = rt * displacement;
        let t = rt * rotation;
        [d.x, d.y, d.z, t.x, t.y, t.z]
    }

    /// Force (N) or moment (N·m) needed to deflect the bush by `q` (m or rad, bush frame) in
    /// direction `dir`, and its tangent (N/m or N·m/rad): from the table if there is one, else
    /// `(k q, k)`. Each direction's force depends on its own deflection only.
    #[must_use]
    pub fn generalised_force(&self, dir: Direction, q: f64) -> (f64, f64) {
        if let Some(table) = self.curves.as_ref().and_then(|c| c.get(dir)) {
            (table.force(q), table.slope(q))
        } else {
            let k = self.stiffness.get(dir);
            (k * q, k)
        }
    }

    /// Force and moment the bush applies to the moving body, in the bush frame (what a K&C
    /// report prints as bushing force and moment): `−f_i(q_i)` per direction, with
    /// `q = [Rᵀ d; Rᵀ θ]`; `−k_i q_i` when linear.
    #[must_use]
    pub fn local_wrench(
        &self,
        displacement: &Vector3<f64>,
        rotation: &Vector3<f64>,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let q = self.local_deflection(displacement, rotation);
        let mut w = [0.0; 6];
        for dir in Direction::ALL {
            w[dir.index()] = -self.generalised_force(dir, q[dir.index()]).0;
        }
        (
            Vector3::new(w[0], w[1], w[2]),
            Vector3::new(w[3], w[4], w[5]),
        )
    }

    /// Force (N) and moment (N·m, about the bush centre) the bush applies to the moving body,
    /// in the global frame, for a displacement `d` (m) and small rotation vector `θ` (rad) of
    /// that body relative to the chassis (global frame): paper eqs 42–43 and 60,
    /// `[F; M] = −K_g [d; θ]` when linear.
    #[must_use]
    pub fn restoring_wrench(
        &self,
        displacement: &Vector3<f64>,
        rotation: &Vector3<f64>,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let (f, m) = self.local_wrench(displacement, rotation);
        (self.orientation * f, self.orientation * m)
    }

    /// Tangent stiffness `∂(−[F; M])/∂[d; θ]` in the global frame at the given deflection:
    /// `T diag(f_i'(q_i)) Tᵀ` with `T = blockdiag(R, R)`. Equals [`Self::global_stiffness`] for
    /// a linear bush. Where a table has a kink exactly at `q_i` the slope of the segment to the
    /// right is used.
    #[must_use]
    pub fn tangent_stiffness(
        &self,
        displacement: &Vector3<f64>,
        rotation: &Vector3<f64>,
    ) -> Matrix6<f64> {
        let q = self.local_deflection(displacement, rotation);
        let mut diag = [0.0; 6];
        for dir in Direction::ALL {
            diag[dir.index()] = self.generalised_force(dir, q[dir.index()]).1;
        }
        rotate_diagonal(&self.orientation, &diag)
    }

    /// `∂K_g/∂k_d` at the linear state, for sensitivities: `T e_d e_dᵀ Tᵀ`, i.e. `r rᵀ` in the
    /// translational (or rotational) block, `r` the global direction of local axis `d`.
    #[must_use]
    pub fn stiffness_derivative(&self, d: Direction) -> Matrix6<f64> {
        let r = axis_column(&self.orientation, d);
        let offset = if d.is_rotational() { 3 } else { 0 };
        let mut out = Matrix6::zeros();
        out.fixed_view_mut::<3, 3>(offset, offset)
            .copy_from(&(r * r.transpose()));
        out
    }

    /// A copy with direction `d` scaled by `factor` (the paper's bushing scale factor): the
    /// linear stiffness and, if present, that direction's table (forces scaled at equal
    /// deflection).
    #[must_use]
    pub fn with_scaled(&self, d: Direction, factor: f64) -> Self {
        let mut out = self.clone();
        out.stiffness.set(d, self.stiffness.get(d) * factor);
        if let Some(curves) = out.curves.as_mut() {
            curves.scale(d, factor);
        }
        out
    }

    /// The bush axis (local x) in the global frame, unit length.
    #[must_use]
    pub fn axis(&self) -> Unit<Vector3<f64>> {
        Unit::new_unchecked(axis_column(&self.orientation, Direction::X))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn k() -> LocalStiffness {
        LocalStiffness {
            x_n_per_m: 4.0e5,
            y_n_per_m: 2.0e6,
            z_n_per_m: 2.5e6,
            rx_nm_per_rad: 120.0,
            ry_nm_per_rad: 650.0,
            rz_nm_per_rad: 700.0,
        }
    }

    #[test]
    fn frame_of_a_fore_aft_axis_is_the_vehicle_frame() {
        let r = bush_frame_from_axis(&Vector3::new(2.0, 0.0, 0.0)).unwrap();
        assert_relative_eq!(*r.matrix(), Matrix3::identity(), epsilon = 1e-15);
        // A lateral axis (ISO y): local x = global y, local z = up, local y = z × x = −x_global.
        let r = bush_frame_from_axis(&Vector3::new(0.0, 3.0, 0.0)).unwrap();
        assert_relative_eq!(r * Vector3::x(), Vector3::y(), epsilon = 1e-15);
        assert_relative_eq!(r * Vector3::z(), Vector3::z(), epsilon = 1e-15);
        assert_relative_eq!(r * Vector3::y(), -Vector3::x(), epsilon = 1e-15);
    }

    #[test]
    fn vertical_axis_uses_global_x_and_bad_axes_are_errors() {
        let r = bush_frame_from_axis(&Vector3::new(0.0, 0.0, -1.0)).unwrap();
        assert_relative_eq!(r * Vector3::x(), -Vector3::z(), epsilon = 1e-15);
        assert_relative_eq!(r * Vector3::z(), Vector3::x(), epsilon = 1e-15);
        assert_relative_eq!(r.matrix().determinant(), 1.0, epsilon = 1e-14);
        for bad in [
            Vector3::zeros(),
            Vector3::new(f64::NAN, 0.0, 1.0),
            Vector3::new(f64::INFINITY, 0.0, 0.0),
        ] {
            assert!(matches!(
                bush_frame_from_axis(&bad),
                Err(Error::InvalidAxis { .. })
            ));
        }
    }

    #[test]
    fn aligned_bush_gives_minus_k_times_deflection() {
        // Hand calculation: identity orientation, d = (1, 2, 3) mm, θ = (1, −2, 3) mrad.
        let b = Bushing6::new(k(), Rotation3::identity());
        let (f, m) = b.restoring_wrench(
            &Vector3::new(1e-3, 2e-3, 3e-3),
            &Vector3::new(1e-3, -2e-3, 3e-3),
        );
        assert_relative_eq!(f, Vector3::new(-400.0, -4000.0, -7500.0), epsilon = 1e-9);
        assert_relative_eq!(m, Vector3::new(-0.12, 1.3, -2.1), epsilon = 1e-12);
    }

    #[test]
    fn rotated_bush_about_z_by_90_degrees_swaps_x_and_y() {
        // Axis along global y: global y displacement is axial (k_x), global x is local −y.
        let b = Bushing6::from_axis(k(), &Vector3::y()).unwrap();
        let (f, _) = b.restoring_wrench(&Vector3::new(1e-3, 1e-3, 0.0), &Vector3::zeros());
        assert_relative_eq!(f, Vector3::new(-2000.0, -400.0, 0.0), epsilon = 1e-9);
        let (fl, _) = b.local_wrench(&Vector3::new(1e-3, 1e-3, 0.0), &Vector3::zeros());
        assert_relative_eq!(fl, Vector3::new(-400.0, 2000.0, 0.0), epsilon = 1e-9);
    }

    #[test]
    fn stiffness_derivative_matches_finite_difference_in_k() {
        let axis = Vector3::new(0.4, -0.05, -0.005);
        let b = Bushing6::from_axis(k(), &axis).unwrap();
        for d in Direction::ALL {
            let h = 1e-4 * b.stiffness.get(d);
            let plus = b.with_scaled(d, 1.0 + 1e-4).global_stiffness();
            let minus = b.with_scaled(d, 1.0 - 1e-4).global_stiffness();
            let fd = (plus - minus) / (2.0 * h);
            assert_relative_eq!(b.stiffness_derivative(d), fd, epsilon = 1e-9);
        }
    }
}
