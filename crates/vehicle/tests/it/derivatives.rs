//! Analytic (adjoint) derivatives of every K&C coefficient with respect to every bushing
//! stiffness against central finite differences of the coefficients.

use approx::assert_relative_eq;
use kandc_kinematics::AxleKc;
use kandc_vehicle::Axle;

use super::common::axle_model;

#[test]
fn adjoint_derivatives_match_central_differences() {
    for axle in [Axle::Front, Axle::Rear] {
        let m = axle_model(axle);
        let base = m.unit_scales();
        let (c0, d) = m.coefficient_derivatives(&base).unwrap();
        assert_eq!(c0, m.coefficients(&base).unwrap());
        assert_eq!(d.len(), 6 * base.len());
        let h = 1e-4;
        for (idx, der) in d.iter().enumerate() {
            let (b, dir) = (idx / 6, idx % 6);
            let eval = |f: f64| {
                let mut s = base.clone();
                s[b][dir] = f;
                m.coefficients(&s).unwrap().to_array()
            };
            let (p, q) = (eval(1.0 + h), eval(1.0 - h));
            for c in 0..AxleKc::LEN {
                // d c / d ln k = k dc/dk, against the central difference in the scale factor.
                let fd = (p[c] - q[c]) / (2.0 * h);
                let an = der.d_dk[c] * der.stiffness;
                let scale = c0.to_array()[c].abs();
                assert_relative_eq!(
                    an,
                    fd,
                    epsilon = 1e-9 * scale.max(1e-12),
                    max_relative = 1e-4
                );
            }
        }
    }
}
