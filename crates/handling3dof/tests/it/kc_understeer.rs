//! K&C effects move the understeer gradient by their textbook terms (Gillespie,
//! *Fundamentals of Vehicle Dynamics*, ch. 6; Milliken & Milliken, *Race Car Vehicle
//! Dynamics*, ch. 5), and the compliance terms vanish continuously in the rigid limit.

use approx::assert_relative_eq;
use kandc_handling3dof::steady::understeer;
use kandc_handling3dof::{VehicleParams, objectives};

use crate::common::{sedan, sedan_with_kc};

const G: f64 = 9.806_65;

fn k(p: &VehicleParams) -> f64 {
    understeer(p).unwrap().gradient_rad_per_m_s2
}

/// Roll gradient m_s h_s / (K_phi - m_s g h_s), rad/(m/s^2), by hand.
fn roll_gradient(p: &VehicleParams) -> f64 {
    let hs = p.sprung_height_above_roll_axis_m;
    p.sprung_mass_kg * hs / (p.roll_stiffness_n_m_per_rad() - p.sprung_mass_kg * G * hs)
}

#[test]
fn tyre_term_is_the_bicycle_formula() {
    let mut p = sedan();
    p.front.kc.roll_camber = 0.0;
    p.rear.kc.roll_camber = 0.0;
    let (cf, cr) = (
        2.0 * p.front.cornering_stiffness_n_per_rad,
        2.0 * p.rear.cornering_stiffness_n_per_rad,
    );
    let l = p.wheelbase_m();
    let expected = p.mass_kg / l * (p.cg_to_rear_axle_m / cf - p.cg_to_front_axle_m / cr);
    assert_relative_eq!(k(&p), expected, max_relative = 1e-12);
}

#[test]
fn roll_steer_adds_minus_eps_f_minus_eps_r_times_roll_gradient() {
    // Front roll steer eps_f (steer left per roll right-side-down) steers into a left turn:
    // Delta K = -(eps_f - eps_r) dphi/da_y with our signs (Gillespie's (eps_f - eps_r) dphi/da_y
    // with roll steer measured out of the turn).
    let base = sedan();
    let mut p = base;
    p.front.kc.roll_steer = -0.1;
    p.rear.kc.roll_steer = 0.06;
    let expected = -(-0.1 - 0.06) * roll_gradient(&base);
    assert_relative_eq!(k(&p) - k(&base), expected, max_relative = 1e-12);
    assert!(
        expected > 0.0,
        "front roll steer out of the turn and rear into it understeer"
    );
}

#[test]
fn lateral_compliance_steer_changes_the_axle_stiffness() {
    // Per wheel the steer is s F_wheel with F_wheel = m a_y b / (2 L) at the front: the front
    // slip needed grows by -s_f m b / (2 L) per unit a_y (Gillespie's compliance-steer term).
    let mut base = sedan();
    base.front.kc.roll_camber = 0.0;
    base.rear.kc.roll_camber = 0.0;
    let mut p = base;
    let (sf, sr) = (-1.5e-6, 0.4e-6);
    p.front.kc.lateral_compliance_steer_rad_per_n = sf;
    p.rear.kc.lateral_compliance_steer_rad_per_n = sr;
    let l = p.wheelbase_m();
    let wf = p.mass_kg * p.cg_to_rear_axle_m / l / 2.0;
    let wr = p.mass_kg * p.cg_to_front_axle_m / l / 2.0;
    let expected = -sf * wf + sr * wr;
    assert_relative_eq!(k(&p) - k(&base), expected, max_relative = 1e-9);
}

#[test]
fn aligning_torque_compliance_acts_through_the_pneumatic_trail() {
    // M_z = -t F_y, so d delta/d M_z adds -t d delta/d M_z to the lateral compliance steer.
    let mut base = sedan();
    base.front.kc.roll_camber = 0.0;
    base.rear.kc.roll_camber = 0.0;
    let mut p = base;
    p.front.kc.aligning_compliance_steer_rad_per_n_m = 3e-5;
    let mut q = base;
    q.front.kc.lateral_compliance_steer_rad_per_n = -base.front.pneumatic_trail_m * 3e-5;
    assert_relative_eq!(k(&p), k(&q), max_relative = 1e-12);
    assert!(k(&p) > k(&base));
}

#[test]
fn roll_camber_adds_camber_thrust_term() {
    // Y_f = C_f alpha_f + C_gf Gamma_f phi: the slip needed drops by C_gf Gamma_f phi / C_f:
    // Delta K = -(C_gf Gamma_f / C_f - C_gr Gamma_r / C_r) dphi/da_y.
    let mut base = sedan();
    base.front.kc.roll_camber = 0.0;
    base.rear.kc.roll_camber = 0.0;
    let mut p = base;
    p.front.kc.roll_camber = -0.8;
    p.rear.kc.roll_camber = -0.6;
    let ratio = |a: &kandc_handling3dof::AxleParams| {
        a.camber_stiffness_n_per_rad / a.cornering_stiffness_n_per_rad
    };
    let expected = -(ratio(&p.front) * -0.8 - ratio(&p.rear) * -0.6) * roll_gradient(&base);
    assert_relative_eq!(k(&p) - k(&base), expected, max_relative = 1e-12);
}

#[test]
fn compliance_vanishes_continuously_in_the_rigid_limit() {
    // Scale every bushing compliance by e -> 0: the objectives converge to the rigid ones,
    // linearly in e (first-order effect).
    // At 45 m/s both the rigid and the compliant car have a yaw resonance (f4 interior).
    let v = 45.0;
    let rigid = {
        let mut p = sedan_with_kc().at_speed(v);
        for a in [&mut p.front, &mut p.rear] {
            a.kc.lateral_compliance_steer_rad_per_n = 0.0;
            a.kc.lateral_compliance_camber_rad_per_n = 0.0;
            a.kc.aligning_compliance_steer_rad_per_n_m = 0.0;
        }
        p
    };
    let o0 = objectives(&rigid).unwrap();
    assert_eq!(
        o0.yaw_peak,
        kandc_handling3dof::objectives::PeakLocation::Interior
    );
    let f0 = o0.as_array();
    let scaled = |e: f64| {
        let mut p = sedan_with_kc().at_speed(v);
        for a in [&mut p.front, &mut p.rear] {
            a.kc.lateral_compliance_steer_rad_per_n *= e;
            a.kc.lateral_compliance_camber_rad_per_n *= e;
            a.kc.aligning_compliance_steer_rad_per_n_m *= e;
        }
        objectives(&p).unwrap().as_array()
    };
    let d1 = scaled(1e-2);
    let d2 = scaled(1e-3);
    for i in 0..6 {
        let e1 = (d1[i] - f0[i]).abs();
        let e2 = (d2[i] - f0[i]).abs();
        assert!(
            e1 > 0.0,
            "objective f{} does not feel the compliance",
            i + 1
        );
        // Ten times smaller compliance, about ten times smaller change.
        assert!((e1 / e2 - 10.0).abs() < 0.5, "f{}: {e1} vs {e2}", i + 1);
    }
    let full = objectives(&sedan_with_kc()).unwrap().as_array();
    assert!(
        full.iter()
            .zip(f0.iter())
            .any(|(a, b)| (a - b).abs() > 1e-3 * b.abs())
    );
}
