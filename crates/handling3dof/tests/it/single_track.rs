//! With roll removed the model is the linear single-track model (Abe, *Vehicle Handling
//! Dynamics*, 2nd ed., ch. 3; Mitschke & Wallentowitz, *Dynamik der Kraftfahrzeuge*, ch. 25).

use approx::assert_relative_eq;
use kandc_handling3dof::tf::{ModeKind, modes};
use kandc_handling3dof::{StateSpace, TransferFunctions, VehicleParams};
use nalgebra::Complex;

use crate::common::{direct_response, sedan};

/// The sedan with `h_s = 0`: the body cannot roll under lateral acceleration.
fn no_roll() -> VehicleParams {
    let mut p = sedan();
    p.sprung_height_above_roll_axis_m = 0.0;
    p.front.kc.roll_camber = 0.0;
    p.rear.kc.roll_camber = 0.0;
    p
}

/// Closed-form single-track values: (axle C_f, C_r, m, I, a, b, L, V, i_s).
struct Bicycle {
    cf: f64,
    cr: f64,
    m: f64,
    iz: f64,
    a: f64,
    b: f64,
    v: f64,
    is: f64,
}

impl Bicycle {
    fn of(p: &VehicleParams) -> Self {
        Self {
            cf: 2.0 * p.front.cornering_stiffness_n_per_rad,
            cr: 2.0 * p.rear.cornering_stiffness_n_per_rad,
            m: p.mass_kg,
            iz: p.yaw_inertia_kg_m2,
            a: p.cg_to_front_axle_m,
            b: p.cg_to_rear_axle_m,
            v: p.speed_m_per_s,
            is: p.steering_ratio,
        }
    }
    fn l(&self) -> f64 {
        self.a + self.b
    }
    /// Understeer gradient K = m/L (b/C_f - a/C_r), rad/(m/s^2) (Gillespie eq 6-15).
    fn k(&self) -> f64 {
        self.m / self.l() * (self.b / self.cf - self.a / self.cr)
    }
    /// omega_n^2 = C_f C_r L^2 / (m I V^2) + (b C_r - a C_f) / I (Abe eq 3.64).
    fn wn2(&self) -> f64 {
        self.cf * self.cr * self.l().powi(2) / (self.m * self.iz * self.v * self.v)
            + (self.b * self.cr - self.a * self.cf) / self.iz
    }
    /// 2 zeta omega_n = (C_f + C_r)/(m V) + (a^2 C_f + b^2 C_r)/(I V) (Abe eq 3.63).
    fn two_zeta_wn(&self) -> f64 {
        (self.cf + self.cr) / (self.m * self.v)
            + (self.a.powi(2) * self.cf + self.b.powi(2) * self.cr) / (self.iz * self.v)
    }
    /// r / delta_sw (s) = (a C_f / I s + C_f C_r L / (m I V)) / (s^2 + 2 zeta w s + w^2) / i_s.
    fn yaw_tf(&self, s: Complex<f64>) -> Complex<f64> {
        let num = s * (self.a * self.cf / self.iz)
            + self.cf * self.cr * self.l() / (self.m * self.iz * self.v);
        num / (s * s + s * self.two_zeta_wn() + self.wn2()) / self.is
    }
}

#[test]
fn steady_yaw_rate_gain_is_v_over_l_one_plus_k_v2() {
    let p = no_roll();
    let bike = Bicycle::of(&p);
    let tfs = TransferFunctions::from_state_space(&StateSpace::new(&p).unwrap());
    // V / (L (1 + K V^2 / L)) / i_s, i.e. V / (L + K V^2) / i_s.
    let expected = bike.v / (bike.l() + bike.k() * bike.v * bike.v) / bike.is;
    assert_relative_eq!(tfs.yaw_rate.dc_gain(), expected, max_relative = 1e-9);
}

#[test]
fn yaw_mode_frequency_and_damping_in_closed_form() {
    // The yaw eigenvalues are the roots of s^2 + 2 zeta w_n s + w_n^2: their sum is
    // -2 zeta w_n and their product w_n^2, whether they are a complex pair or (at low speed,
    // heavily damped) two real roots.
    // An understeering variant (softer front tyres) has a complex pair at speed.
    let mut base = no_roll();
    base.front.cornering_stiffness_n_per_rad = 50_000.0;
    let mut n_complex = 0;
    for v in [10.0, 27.78, 45.0, 70.0] {
        let p = base.at_speed(v);
        let bike = Bicycle::of(&p);
        let ms = modes(&StateSpace::new(&p).unwrap()).unwrap();
        let yaw: Vec<_> = ms
            .iter()
            .filter(|m| m.kind == ModeKind::YawSideslip)
            .collect();
        let roots: Vec<Complex<f64>> = match yaw.as_slice() {
            [m] => vec![
                Complex::new(m.real_per_s, m.imag_rad_per_s),
                Complex::new(m.real_per_s, -m.imag_rad_per_s),
            ],
            [m1, m2] => vec![
                Complex::new(m1.real_per_s, 0.0),
                Complex::new(m2.real_per_s, 0.0),
            ],
            other => panic!("{other:?}"),
        };
        let sum = roots[0] + roots[1];
        let prod = roots[0] * roots[1];
        assert_relative_eq!(sum.re, -bike.two_zeta_wn(), max_relative = 1e-9);
        assert_relative_eq!(prod.re, bike.wn2(), max_relative = 1e-9);
        if let [m] = yaw.as_slice() {
            n_complex += 1;
            let wn = bike.wn2().sqrt();
            assert_relative_eq!(
                m.natural_frequency_hz,
                wn / (2.0 * std::f64::consts::PI),
                max_relative = 1e-9
            );
            assert_relative_eq!(
                m.damping_ratio,
                bike.two_zeta_wn() / (2.0 * wn),
                max_relative = 1e-9
            );
        }
    }
    assert!(n_complex >= 2, "expected complex yaw modes at speed");
}

#[test]
fn yaw_rate_frequency_response_is_the_single_track_one() {
    let p = no_roll();
    let bike = Bicycle::of(&p);
    let rows = kandc_handling3dof::frequency_response(&p, &[0.0, 0.3, 0.5, 1.0, 2.0, 3.0]).unwrap();
    for r in &rows {
        let h = bike.yaw_tf(Complex::new(0.0, 2.0 * std::f64::consts::PI * r.freq_hz));
        assert_relative_eq!(r.yaw_rate_gain_per_s, h.norm(), max_relative = 1e-9);
        assert_relative_eq!(r.yaw_rate_phase_deg.to_radians(), h.arg(), epsilon = 1e-9);
    }
}

#[test]
fn very_stiff_roll_approaches_the_single_track_model() {
    // With h_s > 0 but K_phi -> infinity the roll vanishes: the yaw response converges to the
    // single-track one (continuity of the model in the roll stiffness).
    let mut p = sedan();
    p.front.kc.roll_camber = 0.0;
    p.rear.kc.roll_camber = 0.0;
    let bike = Bicycle::of(&p);
    let mut last = f64::INFINITY;
    for k in [1e6, 1e8, 1e10] {
        p.front.kc.roll_stiffness_n_m_per_rad = k;
        p.rear.kc.roll_stiffness_n_m_per_rad = k;
        p.front.roll_damping_n_m_s_per_rad = 0.05 * k.sqrt() * 10.0;
        let r = direct_response(&p, 0.5)[0];
        let h = bike.yaw_tf(Complex::new(0.0, std::f64::consts::PI));
        let err = ((r - h) / h).norm();
        assert!(err < last, "{k}: {err} not below {last}");
        last = err;
    }
    assert!(last < 1e-6, "{last}");
}

/// The single-track yaw-rate gain's resonance in closed form, generic over the number type so
/// that it can be differentiated by complex step. With
/// `r/delta (s) = (b1 s + b0) / (s^2 + a1 s + a0)`, `|H|^2 = (b0^2 + b1^2 x) / ((a0 - x)^2 + a1^2 x)`
/// in `x = omega^2`, whose derivative's numerator, expanded by hand, is
/// `-b1^2 x^2 - 2 b0^2 x + c` with `c = b1^2 a0^2 + b0^2 (2 a0 - a1^2)`: the resonance is its
/// positive root `x = (-b0^2 + sqrt(b0^4 + b1^2 c)) / b1^2` (an interior peak exactly when
/// `c > 0`). Returns (`c`, the resonance frequency in Hz).
fn single_track_resonance(cf: Complex<f64>, bike: &Bicycle) -> (Complex<f64>, Complex<f64>) {
    let (cr, m, iz, a, b, v) = (bike.cr, bike.m, bike.iz, bike.a, bike.b, bike.v);
    let l = a + b;
    let a0 = cf * cr * l * l / (m * iz * v * v) + (cf * (-a) + b * cr) / iz;
    let a1 = (cf + cr) / (m * v) + (cf * a * a + b * b * cr) / (iz * v);
    let b1 = cf * a / iz;
    let b0 = cf * cr * l / (m * iz * v);
    let c = b1 * b1 * a0 * a0 + b0 * b0 * (a0 * 2.0 - a1 * a1);
    let x = (-(b0 * b0) + (b0 * b0 * b0 * b0 + b1 * b1 * c).sqrt()) / (b1 * b1);
    (c, x.sqrt() / (2.0 * std::f64::consts::PI))
}

/// An understeering single-track variant whose yaw-rate gain has an interior resonance.
fn resonant_single_track() -> VehicleParams {
    let mut p = no_roll();
    p.front.cornering_stiffness_n_per_rad = 50_000.0;
    p
}

#[test]
fn yaw_rate_resonance_is_the_single_track_closed_form() {
    let mut n_interior = 0;
    for kmh in [60.0, 100.0, 140.0, 180.0] {
        let p = resonant_single_track().at_speed(kmh / 3.6);
        let bike = Bicycle::of(&p);
        let (c, f_exact) = single_track_resonance(Complex::new(bike.cf, 0.0), &bike);
        let o = kandc_handling3dof::objectives(&p).unwrap();
        if c.re > 0.0 {
            n_interior += 1;
            assert_eq!(
                o.yaw_peak,
                kandc_handling3dof::objectives::PeakLocation::Interior
            );
            assert_relative_eq!(o.f4, f_exact.re, max_relative = 1e-12);
            let h = bike.yaw_tf(Complex::new(0.0, 2.0 * std::f64::consts::PI * f_exact.re));
            assert_relative_eq!(o.f3, h.norm(), max_relative = 1e-12);
        } else {
            assert!(o.f4 == 0.0, "{kmh} km/h: {}", o.f4);
        }
    }
    assert!(n_interior >= 3, "{n_interior}");
}

/// f4 is a smooth function of the parameters: central differences with relative steps 1e-3
/// and 1e-4 agree with each other and with the closed form's derivative by complex step
/// (`d f / d x = Im f(x + i h) / h`, exact to rounding for tiny `h`; Squire & Trapp, SIAM
/// Review 40(1), 1998). A peak search with a frequency tolerance `tol` would add an error of
/// order `tol / (h f4)` to these differences.
#[test]
fn f4_has_a_smooth_derivative() {
    let p = resonant_single_track();
    let bike = Bicycle::of(&p);
    let cf = p.front.cornering_stiffness_n_per_rad;
    let f4_at = |scale: f64| {
        let mut q = p;
        q.front.cornering_stiffness_n_per_rad = cf * scale;
        kandc_handling3dof::objectives(&q).unwrap().f4
    };
    // Elasticity d ln f4 / d ln C_f. The closed form's C_f is the axle's, twice the tyre's,
    // so the relative derivative is the same.
    let hc = 1e-20 * bike.cf;
    let (_, f) = single_track_resonance(Complex::new(bike.cf, hc), &bike);
    let exact = f.im / hc * bike.cf / f.re;
    let f0 = f4_at(1.0);
    let central = |h: f64| (f4_at(1.0 + h) - f4_at(1.0 - h)) / (2.0 * h) / f0;
    let (e3, e4) = (central(1e-3), central(1e-4));
    // Only the truncation error O(h^2) remains (7e-6 of the value at h = 1e-3, 7e-8 at
    // 1e-4): the two errors are in the ratio 100 of h^2, no noise added to either.
    assert_relative_eq!(e4, exact, max_relative = 2e-7);
    assert_relative_eq!(e3, exact, max_relative = 2e-5);
    assert_relative_eq!(e3, e4, max_relative = 2e-5);
    let ratio = (e3 - exact) / (e4 - exact);
    assert!((90.0..110.0).contains(&ratio), "{ratio}");
    assert!(exact.abs() > 0.05, "{exact}");
}
