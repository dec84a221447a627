//! Toe and camber of a wheel from its spin axis.
//!
//! Toe positive toe-in; camber positive when the top of the wheel leans outboard (the same rule
//! on both sides; docs/conventions.md in the repository has every sign). The left
//! wheel's spin axis points +y (outboard); a right wheel is mirrored (y -> -y) first, so the
//! same formulas apply. With `s` the left spin axis (unit):
//! `toe = atan2(s_x, s_y)` (the front of the wheel turned inboard, towards -y, makes `s_x > 0`)
//! and `camber = atan2(-s_z, sqrt(s_x^2 + s_y^2))` (top outboard tilts the axis down).
//! These are the ISO 8855 definitions as angles between the wheel plane and the vehicle axes
//! (toe from the axis' projection on the ground plane, camber its inclination), not Euler angles.
//! The angles come from the kinematics crate's [`kandc_kinematics::toe_camber_from_spin_axis`];
//! this module adds their gradients with respect to a rotation of the wheel carrier, which the
//! linear K&C coefficients need.

use nalgebra::Vector3;

pub use kandc_kinematics::Side;

fn to_left(s: &Vector3<f64>, side: Side) -> Vector3<f64> {
    Vector3::new(s.x, side.sign() * s.y, s.z)
}

/// Toe and camber (rad) of a wheel whose spin axis (pointing outboard) is `spin`.
#[must_use]
pub fn toe_camber(spin: &Vector3<f64>, side: Side) -> (f64, f64) {
    kandc_kinematics::toe_camber_from_spin_axis(spin, side)
}

/// Gradients of toe and camber with respect to a small rotation `dxi` (global rotation vector)
/// of the wheel carrier: `d toe = g_toe . dxi`, `d camber = g_camber . dxi`.
///
/// With `ds = dxi x s` and `d angle = grad_s . ds = dxi . (s x grad_s)`.
#[must_use]
pub fn toe_camber_gradients(spin: &Vector3<f64>, side: Side) -> (Vector3<f64>, Vector3<f64>) {
    let s = to_left(spin, side);
    let h2 = s.x * s.x + s.y * s.y;
    let h = h2.sqrt();
    let n2 = h2 + s.z * s.z;
    // Gradients in the mirrored (left) coordinates.
    let g_toe = Vector3::new(s.y / h2, -s.x / h2, 0.0);
    let g_cam = Vector3::new(s.z * s.x / (h * n2), s.z * s.y / (h * n2), -h / n2);
    // Back to the side's own coordinates: ds_left = P ds with P = diag(1, sign, 1).
    let p = |v: Vector3<f64>| Vector3::new(v.x, side.sign() * v.y, v.z);
    let (gt, gc) = (p(g_toe), p(g_cam));
    (spin.cross(&gt), spin.cross(&gc))
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn signs_follow_spec() {
        // Left wheel steered 1 degree to the left (about +z): its front points outboard: toe-out.
        let r = nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), 1f64.to_radians());
        let (toe, camber) = toe_camber(&(r * Vector3::y()), Side::Left);
        assert_relative_eq!(toe, -1f64.to_radians(), epsilon = 1e-12);
        assert_relative_eq!(camber, 0.0, epsilon = 1e-12);
        // The same steer on the right wheel turns its front inboard: toe-in.
        let (toe_r, _) = toe_camber(&(r * -Vector3::y()), Side::Right);
        assert_relative_eq!(toe_r, 1f64.to_radians(), epsilon = 1e-12);
        // Left wheel rotated about -x: its top moves to +y (outboard): positive camber.
        let r = nalgebra::Rotation3::from_axis_angle(&Vector3::x_axis(), -2f64.to_radians());
        let (_, camber) = toe_camber(&(r * Vector3::y()), Side::Left);
        assert_relative_eq!(camber, 2f64.to_radians(), epsilon = 1e-12);
        // Right wheel rotated about +x: its top moves to -y (outboard): positive camber.
        let r = nalgebra::Rotation3::from_axis_angle(&Vector3::x_axis(), 2f64.to_radians());
        let (_, camber) = toe_camber(&(r * -Vector3::y()), Side::Right);
        assert_relative_eq!(camber, 2f64.to_radians(), epsilon = 1e-12);
    }

    #[test]
    fn gradients_agree_with_the_kinematics_crate_rates() {
        let spin = Vector3::new(0.03, 0.99, -0.02).normalize();
        let (gt, gc) = toe_camber_gradients(&spin, Side::Left);
        for k in 0..3 {
            let mut w = Vector3::zeros();
            w[k] = 1.0;
            let (rt, rc) = kandc_kinematics::toe_camber_rates(&spin, &w, Side::Left);
            assert_relative_eq!(gt[k], rt, epsilon = 1e-12);
            assert_relative_eq!(gc[k], rc, epsilon = 1e-12);
        }
    }

    #[test]
    fn gradients_match_central_differences() {
        for (spin, side) in [
            (Vector3::new(0.02, 0.99, -0.03), Side::Left),
            (Vector3::new(-0.04, -0.98, 0.05), Side::Right),
        ] {
            let spin = spin.normalize();
            let (gt, gc) = toe_camber_gradients(&spin, side);
            for k in 0..3 {
                let mut e = Vector3::zeros();
                e[k] = 1e-6;
                let (tp, cp) = toe_camber(&(crate::so3::exp(&e) * spin), side);
                let (tm, cm) = toe_camber(&(crate::so3::exp(&(-e)) * spin), side);
                assert_relative_eq!(gt[k], (tp - tm) / 2e-6, epsilon = 1e-8);
                assert_relative_eq!(gc[k], (cp - cm) / 2e-6, epsilon = 1e-8);
            }
        }
    }
}
