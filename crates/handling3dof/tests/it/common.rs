//! Shared parameter sets and helpers.

use kandc_handling3dof::VehicleParams;
use nalgebra::{Complex, Matrix4, Vector4};

/// The documented example sedan (see `kandc_handling3dof::example`).
pub(crate) fn sedan() -> VehicleParams {
    kandc_handling3dof::example::example_sedan()
}

/// The example sedan with every K&C term switched on at realistic magnitudes.
pub(crate) fn sedan_with_kc() -> VehicleParams {
    let mut p = sedan();
    p.front.kc.roll_steer = -0.08;
    p.rear.kc.roll_steer = 0.05;
    p.front.kc.lateral_compliance_steer_rad_per_n = -1.5e-6;
    p.rear.kc.lateral_compliance_steer_rad_per_n = 0.5e-6;
    p.front.kc.lateral_compliance_camber_rad_per_n = -4e-6;
    p.rear.kc.lateral_compliance_camber_rad_per_n = -3e-6;
    p.front.kc.aligning_compliance_steer_rad_per_n_m = 2e-5;
    p.rear.kc.aligning_compliance_steer_rad_per_n_m = 5e-6;
    p.roll_yaw_product_kg_m2 = 30.0;
    p
}

/// `C (j w I - A)^-1 B + D` by complex LU: a second method for the frequency response.
pub(crate) fn direct_response(p: &VehicleParams, freq_hz: f64) -> [Complex<f64>; 4] {
    solve_at(&kandc_handling3dof::StateSpace::new(p).unwrap(), freq_hz)
}

/// [`direct_response`] for an already built model.
pub(crate) fn solve_at(ss: &kandc_handling3dof::StateSpace, freq_hz: f64) -> [Complex<f64>; 4] {
    let w = 2.0 * std::f64::consts::PI * freq_hz;
    let a: Matrix4<Complex<f64>> = ss.a.map(|x| Complex::new(x, 0.0));
    let m = Matrix4::<Complex<f64>>::identity() * Complex::new(0.0, w) - a;
    let b: Vector4<Complex<f64>> = ss.b.map(|x| Complex::new(x, 0.0));
    let x = m.lu().solve(&b).unwrap();
    let c: Matrix4<Complex<f64>> = ss.c.map(|x| Complex::new(x, 0.0));
    let y = c * x + ss.d.map(|x| Complex::new(x, 0.0));
    [y[0], y[1], y[2], y[3]]
}
