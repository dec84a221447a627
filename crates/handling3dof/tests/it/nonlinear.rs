//! The non-linear steady-state option: the linear model is its small-acceleration tangent,
//! toe and camber act as the paper's Figs 20-21 describe, with a hand-computed first-order
//! effect of load transfer.

use approx::assert_relative_eq;
use kandc_handling3dof::example::example_sedan_tyres;
use kandc_handling3dof::steady::{constant_radius, understeer};
use kandc_handling3dof::tyre::{
    Axle, NonlinearTyres, StaticAlignment, axle_slip_angle, roll_gradient,
};

use crate::common::{sedan, sedan_with_kc};

const G: f64 = 9.806_65;

#[test]
fn linear_model_is_the_tangent_of_the_nonlinear_one() {
    for p0 in [sedan(), sedan_with_kc()] {
        let nt = example_sedan_tyres();
        let p = nt.tangent_params(&p0);
        let r = 100.0;
        let g = 1e-4;
        let nl = constant_radius(&p, Some(&nt), r, &[0.0, g]).unwrap();
        let lin = constant_radius(&p, None, r, &[0.0, g]).unwrap();
        assert_relative_eq!(
            nl[0].steering_wheel_deg,
            lin[0].steering_wheel_deg,
            max_relative = 1e-9
        );
        let slope_nl = (nl[1].steering_wheel_deg - nl[0].steering_wheel_deg) / g;
        let slope_lin = understeer(&p).unwrap().steering_wheel_gradient_deg_per_g;
        assert_relative_eq!(slope_nl, slope_lin, max_relative = 1e-4);
        assert_relative_eq!(nl[1].roll_deg, lin[1].roll_deg, max_relative = 1e-12);
    }
}

#[test]
fn curves_bend_towards_the_limit() {
    let p = sedan();
    let nt = example_sedan_tyres();
    let grid: Vec<f64> = (0..=40).map(|i| f64::from(i) * 0.025).collect();
    let rows = constant_radius(&p, Some(&nt), 100.0, &grid).unwrap();
    // The curve ends below mu = 1.0489 g, and the steering gradient's magnitude grows towards
    // the end (this rear-heavy example saturates its rear axle first: the curve bends down,
    // towards oversteer; an understeering car's bends up).
    let last = rows.last().unwrap();
    assert!(
        last.lat_acc_g < 1.0489 && last.lat_acc_g > 0.6,
        "{}",
        last.lat_acc_g
    );
    let slope = |i: usize| (rows[i + 1].steering_wheel_deg - rows[i].steering_wheel_deg) / 0.025;
    let (start, end) = (slope(1), slope(rows.len() - 2));
    assert!(end.abs() > 5.0 * start.abs().max(1.0), "{end} vs {start}");
    // The linear tangent's gradient is the small-acceleration slope.
    let k = understeer(&p).unwrap().steering_wheel_gradient_deg_per_g;
    assert!(
        (slope(0) - k).abs() < 0.05 * k.abs().max(1.0),
        "{} vs {k}",
        slope(0)
    );
}

/// d(BCD)/dFz of the Magic Formula, by hand:
/// |pky1| Fz0 cos(2 atan(x)) 2 / (1 + x^2) / (pky2 Fz0) with x = Fz / (pky2 Fz0).
/// The example tyre's `FNOMIN`, `PKY1`, `PKY2` (sedan.toml `[tyres]`).
const FZ0: f64 = 4850.0;
const PKY1: f64 = -21.92;
const PKY2: f64 = 2.0012;

fn dc_dfz(fz: f64) -> f64 {
    let x = fz / (PKY2 * FZ0);
    PKY1.abs() * FZ0 * (2.0 * x.atan()).cos() * 2.0 / (1.0 + x * x) / (PKY2 * FZ0)
}

/// `|PKY1| Fz0 sin(2 atan(Fz / (PKY2 Fz0)))`, by hand.
fn c_alpha(fz: f64) -> f64 {
    PKY1.abs() * FZ0 * (2.0 * (fz / (PKY2 * FZ0)).atan()).sin()
}

#[test]
fn toe_in_reduces_axle_slip_by_the_load_transfer_term() {
    // Outer wheel alpha + toe at Fz + dFz, inner alpha - toe at Fz - dFz: to first order the
    // axle slip drops by C'(Fz) dFz toe / C(Fz) (paper text before eq 66, Fig 20).
    let mut p = sedan();
    p.front.kc.roll_camber = 0.0;
    let nt = example_sedan_tyres();
    let p = nt.tangent_params(&p);
    let ay = 0.02 * G;
    let toe = 0.01_f64.to_radians();
    let zero = axle_slip_angle(&p, &nt, Axle::Front, ay, StaticAlignment::default()).unwrap();
    let toe_in = axle_slip_angle(
        &p,
        &nt,
        Axle::Front,
        ay,
        StaticAlignment {
            toe_in_rad: toe,
            camber_rad: 0.0,
        },
    )
    .unwrap();
    let lt = &nt.load_transfer;
    let l = p.wheelbase_m();
    let phi = roll_gradient(&p) * ay;
    let dfz = (p.front.kc.roll_stiffness_n_m_per_rad * phi
        + p.sprung_mass_kg * p.cg_to_rear_axle_m / l * lt.roll_centre_height_front_m * ay
        + lt.unsprung_mass_front_kg * lt.unsprung_cg_height_m * ay)
        / lt.track_front_m;
    let fz = NonlinearTyres::static_load_n(&p, Axle::Front);
    let expected = -dc_dfz(fz) * dfz * toe / c_alpha(fz);
    assert!(toe_in < zero);
    assert_relative_eq!(toe_in - zero, expected, max_relative = 0.02);
}

#[test]
fn positive_camber_increases_axle_slip() {
    // Paper, Fig 21: "when the camber is positive, the side slip angle is greater".
    let p = sedan();
    let nt = example_sedan_tyres();
    for axle in [Axle::Front, Axle::Rear] {
        for g in [0.2, 0.5] {
            let ay = g * G;
            let c = 1.0_f64.to_radians();
            let zero = axle_slip_angle(&p, &nt, axle, ay, StaticAlignment::default()).unwrap();
            let pos = axle_slip_angle(
                &p,
                &nt,
                axle,
                ay,
                StaticAlignment {
                    toe_in_rad: 0.0,
                    camber_rad: c,
                },
            )
            .unwrap();
            let neg = axle_slip_angle(
                &p,
                &nt,
                axle,
                ay,
                StaticAlignment {
                    toe_in_rad: 0.0,
                    camber_rad: -c,
                },
            )
            .unwrap();
            assert!(pos > zero && zero > neg, "{axle:?} {g}: {neg} {zero} {pos}");
        }
    }
}

#[test]
fn beyond_the_limit_is_a_typed_error() {
    let p = sedan();
    let nt = example_sedan_tyres();
    let e = axle_slip_angle(&p, &nt, Axle::Front, 1.2 * G, StaticAlignment::default()).unwrap_err();
    assert!(matches!(
        e,
        kandc_handling3dof::Error::BeyondTyreLimit { .. }
            | kandc_handling3dof::Error::WheelLift { .. }
    ));
}
