//! Static equilibrium and straight running.

use approx::assert_relative_eq;
use kandc_dynamics::controls::Controls;
use kandc_dynamics::{SimulationOptions, TyreForces, initial_state, simulate};

use crate::common::{
    A_M, B_M, CG_HEIGHT_M, FREE_RADIUS_M, G, Hold, SPRUNG_KG, TYRE_RATE_N_PER_M, UNSPRUNG_KG,
    WHEEL_RADIUS_M, vehicle,
};

#[test]
fn static_wheel_loads_are_those_of_the_moment_balance() {
    // Rear tyres as much stiffer as they carry less, so that all four deflect alike and the
    // body does not pitch (which would move the load by its height times the pitch angle).
    let l = A_M + B_M;
    let front = SPRUNG_KG * G * B_M / l / 2.0 + UNSPRUNG_KG * G;
    let rear = SPRUNG_KG * G * A_M / l / 2.0 + UNSPRUNG_KG * G;
    let mut model = vehicle();
    for c in &mut model.corners[2..] {
        c.wheel.vertical_stiffness_n_per_m = TYRE_RATE_N_PER_M * rear / front;
    }
    let st = initial_state(&model, 0.0).expect("equilibrium");
    let options = SimulationOptions {
        duration_s: 0.01,
        tyres: TyreForces::VerticalOnly,
        relaxation: false,
        ..SimulationOptions::default()
    };
    let s = simulate(&model, &st, &mut Hold(Controls::default()), &options).expect("runs");
    // By hand: each front tyre carries half the sprung mass's share m_s g b / L plus its own
    // unsprung mass; each rear tyre m_s g a / L / 2 plus its unsprung mass.
    let w = &s[0].wheels;
    for (i, want) in [front, front, rear, rear].into_iter().enumerate() {
        assert_relative_eq!(w[i].fz_n, want, max_relative = 1e-9);
    }
    // The springs' preloads carry the sprung load at design: the travels are zero, the body
    // level, and it sits lower by the tyres' deflection Fz / kt - (R0 - r).
    for wheel in w {
        assert!(wheel.travel_m.abs() < 1e-9, "{}", wheel.travel_m);
    }
    assert!(s[0].pitch_rad.abs() < 1e-9, "{}", s[0].pitch_rad);
    let sink = front / TYRE_RATE_N_PER_M - (FREE_RADIUS_M - WHEEL_RADIUS_M);
    assert_relative_eq!(st.x[2], CG_HEIGHT_M - sink, max_relative = 1e-9);
}

#[test]
fn straight_running_at_constant_speed_stays_straight() {
    let model = vehicle();
    let st = initial_state(&model, 25.0).expect("equilibrium");
    let options = SimulationOptions {
        duration_s: 10.0,
        ..SimulationOptions::default()
    };
    let s = simulate(&model, &st, &mut Hold(Controls::default()), &options).expect("runs");
    let last = s.last().expect("samples").observation;
    // A mirror-symmetric car with no input has no reason to turn: lateral motion, yaw and
    // roll stay at round-off.
    for o in s.iter().map(|s| s.observation) {
        assert!(o.y_m.abs() < 1e-9, "y {}", o.y_m);
        assert!(o.yaw_rad.abs() < 1e-12, "yaw {}", o.yaw_rad);
        assert!(o.roll_rad.abs() < 1e-12, "roll {}", o.roll_rad);
    }
    // No drag, no rolling resistance: the speed holds (the tyres' free-rolling slip is zero);
    // the body-frame forward speed is the horizontal speed times the cosine of the static
    // pitch.
    let pitch = s[0].pitch_rad;
    assert_relative_eq!(last.speed_m_per_s, 25.0 * pitch.cos(), max_relative = 1e-9);
    assert_relative_eq!(last.x_m - st.x[0], 250.0, max_relative = 1e-9);
}

/// A wheel whose compliance steer feeds its own lateral force back with a loop gain above
/// one, `C Kα > 1` (left wheel: steer positive left per Fy positive left; `Kα` about
/// 48 kN/rad at 4 kN here, `C` 1e-4 rad/N, a gain of about 5), has no stable deflection in
/// the tyre's linear range: the quasi-static fixed point `Fy = Fy(α0 + C Fy)` is stable only
/// where `C dFy/dα < 1`, i.e. where the tyre's slope has fallen below `1/C` = 10 kN/rad, past
/// its peak. The run either stops with the typed error, or its wheels settle there (flopped
/// over into their own forces), never on an unconverged point.
#[test]
fn a_compliance_loop_gain_above_one_settles_past_the_peak_or_is_a_typed_error() {
    let run = |steer_per_n: f64| {
        let mut model = crate::common::vehicle();
        for c in &mut model.corners {
            c.compliance = kandc_dynamics::model::ComplianceMap::constant([
                [0.0, steer_per_n, 0.0],
                [0.0; 3],
                [0.0; 3],
                [0.0; 3],
            ]);
        }
        let st = kandc_dynamics::initial_state(&model, 20.0).expect("equilibrium");
        let controls = kandc_dynamics::Controls {
            steering_wheel_rad: 0.2,
            ..kandc_dynamics::Controls::default()
        };
        // Without relaxation the spin's time constant at 20 m/s is about 2 ms: a 1 ms step
        // keeps it well inside the method's stability region (`SimulationOptions::step_s`).
        let options = kandc_dynamics::SimulationOptions {
            duration_s: 1.0,
            relaxation: false,
            step_s: 0.001,
            ..kandc_dynamics::SimulationOptions::default()
        };
        kandc_dynamics::simulate(&model, &st, &mut crate::common::Hold(controls), &options)
    };
    // The same compliance turned against the force (a loop gain of about −5) settles.
    let stable = run(-1e-4);
    assert!(stable.is_ok(), "{:?}", stable.as_ref().err());
    let compliance = 1e-4;
    match run(compliance) {
        Err(kandc_dynamics::DynamicsError::ComplianceNotConverged { .. }) => {}
        Err(e) => panic!("another error: {e}"),
        Ok(samples) => {
            let tyre = crate::common::tyre();
            let last = samples.last().expect("samples");
            let fy = |fz_n: f64, slip_angle_rad: f64| {
                tyre.evaluate(&kandc_tyre::SlipInput {
                    fz_n,
                    slip_ratio: 0.0,
                    slip_angle_rad,
                    camber_rad: 0.0,
                    speed_m_per_s: 20.0,
                })
                .expect("evaluates")
                .forces
                .fy_n
            };
            for w in &last.wheels[..2] {
                let (fz, a) = (w.fz_n, w.slip_angle_rad.abs());
                // The slope of the tyre's own curve at the settled slip, by central
                // differences, and at zero slip (the linear loop gain).
                let h = 1e-4;
                let slope = |a: f64| ((fy(fz, a + h) - fy(fz, a - h)) / (2.0 * h)).abs();
                assert!(compliance * slope(0.0) > 2.0, "{}", slope(0.0));
                assert!(compliance * slope(a) < 1.0, "{} at {a}", slope(a));
            }
        }
    }
}
