//! Convergence of the fixed-step integration on the hand-built vehicle: the ISO 7401 step
//! steer's metrics at the default step against a run at a step eight times finer, and the
//! order of the method (classical Runge–Kutta, the column by ETDRK4: both of order four) as
//! the independent check that the fine run is converged. A method of order p converges with a
//! global error of order h^p for a smooth right-hand side (Hairer, Nørsett & Wanner, *Solving
//! Ordinary Differential Equations I*, 2nd ed., 1993, §II.3; Cox & Matthews 2002 §2.3 for
//! ETDRK4), so halving the step divides it by 2^4 = 16, and a run at `h/8` carries 1/4096 of
//! the error at `h`. Within each control period the controls are held, so the right-hand side
//! is smooth there and the order holds at the recorded samples.

use kandc_dynamics::manoeuvre::StepSteer;
use kandc_dynamics::metrics::StepMetrics;
use kandc_dynamics::{
    Manoeuvre, Metrics, Sample, SimulationOptions, VehicleInfo, initial_state, simulate,
};

use crate::common::{A_M, B_M, HALF_TRACK_M, RATIO, SPRUNG_KG, UNSPRUNG_KG, WHEEL_RADIUS_M};

/// The drivers' view of the hand-built vehicle (its outline as a saloon's).
pub(crate) fn info() -> VehicleInfo {
    VehicleInfo {
        wheelbase_m: A_M + B_M,
        steering_ratio: RATIO,
        mass_kg: SPRUNG_KG + 4.0 * UNSPRUNG_KG,
        wheel_radius_m: WHEEL_RADIUS_M,
        drive_share: [0.5, 0.5, 0.0, 0.0],
        body_width_m: 2.0 * HALF_TRACK_M + 0.25,
        body_length_m: A_M + B_M + 1.9,
        cg_to_front_m: A_M + 0.9,
        max_steering_wheel_rad: 540_f64.to_radians(),
        understeer_rad_per_m_s2: 0.002,
    }
}

/// The step steer `m` simulated at step `step_s`: its history and metrics.
fn step_at(m: StepSteer, step_s: f64) -> (Vec<Sample>, StepMetrics) {
    let model = crate::common::vehicle();
    let manoeuvre = Manoeuvre::Step(m);
    let mut runs = manoeuvre.runs(&info()).unwrap();
    let mut run = runs.remove(0);
    let init = initial_state(&model, run.initial_speed_m_per_s).unwrap();
    let options = SimulationOptions {
        duration_s: run.duration_s,
        step_s,
        ..SimulationOptions::default()
    };
    let h = simulate(&model, &init, &mut run.driver, &options).unwrap();
    let Metrics::Step(s) = manoeuvre
        .metrics(&info(), std::slice::from_ref(&h))
        .unwrap()
    else {
        panic!("a step gives step metrics");
    };
    (h, s)
}

/// The yaw rate (rad/s) of `h` at the sample nearest `t` (s).
fn yaw_rate_at(h: &[Sample], t: f64) -> f64 {
    let s = h
        .iter()
        .min_by(|a, b| {
            (a.observation.time_s - t)
                .abs()
                .total_cmp(&(b.observation.time_s - t).abs())
        })
        .unwrap();
    s.observation.yaw_rate_rad_per_s
}

#[test]
fn step_steer_metrics_at_the_default_step_agree_with_a_fine_reference() {
    // Steering-wheel steps of 20 deg at 100 km/h, 10 deg at 180 km/h (where the relaxation
    // rate |Vx|/σ is the highest) and 60 deg at 30 km/h (the lowest speed a manoeuvre
    // starts from). The default step's metrics are within 0.1 % of the run at h/8, whose
    // own error is 1/4096 of theirs (the order test below).
    let h = SimulationOptions::default().step_s;
    for (kmh, deg) in [(100.0, 20.0), (180.0, 10.0), (30.0, 60.0)] {
        let m = StepSteer {
            speed_m_per_s: kmh / 3.6,
            amplitude_rad: f64::to_radians(deg),
            ..StepSteer::default()
        };
        let (_, s) = step_at(m, h);
        let (_, r) = step_at(m, h / 8.0);
        let rel = |a: f64, b: f64| (a / b - 1.0).abs();
        for (what, a, b) in [
            (
                "yaw-rate steady state",
                s.yaw_rate.steady_state,
                r.yaw_rate.steady_state,
            ),
            (
                "yaw-rate response time",
                s.yaw_rate.response_time_s,
                r.yaw_rate.response_time_s,
            ),
            (
                "lateral-acceleration steady state",
                s.lat_acc.steady_state,
                r.lat_acc.steady_state,
            ),
            (
                "lateral-acceleration response time",
                s.lat_acc.response_time_s,
                r.lat_acc.response_time_s,
            ),
        ] {
            assert!(rel(a, b) < 1e-3, "{kmh} km/h, {what}: {a} at {h} s vs {b}");
        }
    }
}

#[test]
fn halving_the_step_divides_the_error_as_a_fourth_order_method_does() {
    // The yaw rate 0.2 s after the end of the ramp (mid-transient) of the 100 km/h step, at
    // steps of 10, 5 and 2.5 ms against 0.25 ms (whose own error is at most 1/10^4 of the
    // 2.5 ms run's). A method of order four divides the error by a ratio that tends to
    // 2^4 = 16 per halving, from above or below as the next order's term grows or shrinks
    // it; measured 29 and 39 (errors 5.0e-7, 1.7e-8 and 4.4e-10 rad/s of a 0.2 rad/s yaw
    // rate: the steps are not yet in the asymptotic range, the fifth-order term still
    // counts). The bounds ask for an observed order between 3.5 (ratio 2^3.5 ≈ 11.3: a
    // third-order method, ratio 8, fails) and 6 (ratio 64: beyond, the error would be the
    // reference's rounding).
    let m = StepSteer::default();
    let t = m.start_s + m.ramp_time_s + 0.2;
    let reference = yaw_rate_at(&step_at(m, 0.25e-3).0, t);
    let error = |step: f64| (yaw_rate_at(&step_at(m, step).0, t) - reference).abs();
    let (e10, e5, e2) = (error(10e-3), error(5e-3), error(2.5e-3));
    for (coarse, fine, what) in [(e10, e5, "10 to 5 ms"), (e5, e2, "5 to 2.5 ms")] {
        let ratio = coarse / fine;
        assert!(
            (2f64.powf(3.5)..64.0).contains(&ratio),
            "error ratio {ratio} from {what} ({coarse:e} to {fine:e} rad/s)"
        );
    }
}
