//! The manoeuvres' drivers in closed loop on the plain single-track car of `bicycle`, with
//! its closed forms.

use kandc_dynamics::driver::preview::Pose;
use kandc_dynamics::manoeuvre::{
    ConstantRadius, LaneChange, SineWithDwell, SlowlyIncreasingSteer, StepSteer, SweptSine,
};
use kandc_dynamics::{Manoeuvre, Metrics};

use crate::bicycle::{Car, G, run_all};

fn metrics(car: &Car, m: Manoeuvre) -> Metrics {
    let h = run_all(car, &m);
    m.metrics(&car.info(), &h).unwrap()
}

#[test]
fn step_steer_steady_values_match_the_linear_closed_form() {
    // 5 deg at 100 km/h: 0.085 g, where the tanh axle force is linear to 0.3 %. Steady yaw
    // gain u / (L + K u^2) / i_s (e.g. Gillespie, Fundamentals of Vehicle Dynamics, eq 6-14),
    // roll gradient m_s h g / k_phi.
    let car = Car::typical();
    let m = StepSteer {
        amplitude_rad: 5_f64.to_radians(),
        ..StepSteer::default()
    };
    let Metrics::Step(v) = metrics(&car, Manoeuvre::Step(m)) else {
        panic!("step");
    };
    let u = m.speed_m_per_s;
    let gain = u / (car.l() + car.understeer_rad_per_m_s2() * u * u) / car.ratio;
    assert!(
        (v.yaw_rate_gain_per_s / gain - 1.0).abs() < 5e-3,
        "{} vs {gain}",
        v.yaw_rate_gain_per_s
    );
    let roll = (car.ms_h * G / car.k_roll).to_degrees();
    assert!(
        (v.roll_gradient_deg_per_g / roll - 1.0).abs() < 1e-3,
        "{} vs {roll}",
        v.roll_gradient_deg_per_g
    );
    assert!(v.yaw_rate.response_time_s > 0.0 && v.yaw_rate.response_time_s < 0.5);
}

#[test]
fn lane_change_line_clears_the_cones_and_its_curvature_follows_the_quintic() {
    let car = Car::typical();
    let info = car.info();
    let m = LaneChange::default();
    let track = m.track(&info).unwrap();
    let plan = m.plan(&info).unwrap();
    // The peak curvature of a quintic step 10 s^3 - 15 s^4 + 6 s^5 of height h over D is
    // h / D^2 times the peak of 60 s - 180 s^2 + 120 s^3 on [0, 1], at s = (3 - sqrt 3)/6:
    // 10 / sqrt 3 = 5.7735. Written here from the levels and windows of the plan.
    let s = (3.0 - 3_f64.sqrt()) / 6.0;
    let peak = 60.0 * s - 180.0 * s * s + 120.0 * s * s * s;
    assert!((peak - 10.0 / 3_f64.sqrt()).abs() < 1e-12);
    let k = (0..2)
        .map(|i| {
            let (xa, xb) = plan.windows_m[i];
            peak * (plan.levels_m[i + 1] - plan.levels_m[i]).abs() / (xb - xa).powi(2)
        })
        .fold(0.0, f64::max);
    assert!((plan.peak_curvature_per_m - k).abs() < 1e-12);
    // The line lies in the lanes: in lane 1 at most (2.23 - 1.8) / 2 = 0.215 m off its
    // centre, in lane 3 between 2.115 + 0.9 and 4.915 - 0.9 m, in lane 5 between
    // -1.115 + 0.9 and 1.885 - 0.9 m.
    let [y1, y3, y5] = plan.levels_m;
    assert!(y1.abs() <= 0.215, "{y1}");
    assert!((3.015..=4.015).contains(&y3), "{y3}");
    assert!((-0.215..=0.985).contains(&y5), "{y5}");
    assert!(
        track.clearance_m(
            &kandc_dynamics::manoeuvre::lane_change::Body::of(&info),
            &plan
        ) >= 0.05
    );
}

#[test]
fn lane_change_passed_slowly_and_failed_where_the_line_needs_more_than_mu_g() {
    // The single-track car with mu = 1: its axles give at most mu g = 9.81 m/s^2. The line's
    // lateral acceleration u^2 kappa is below 0.8 g at 50 km/h (13.9 m/s: 193 kappa) and
    // above 1.2 g at 80 km/h (22.2 m/s: 494 kappa) for the line's peak curvature of
    // 0.03-0.04 /m (checked here), so the car passes the first without a cone and cannot
    // pass the second.
    let car = Car::typical();
    let plan = LaneChange::default().plan(&car.info()).unwrap();
    let k = plan.peak_curvature_per_m;
    assert!(k > 0.03 && k < 0.04, "{k}");
    let run = |kmh: f64| {
        let m = LaneChange {
            speed_m_per_s: kmh / 3.6,
            ..LaneChange::default()
        };
        let Metrics::LaneChange(v) = metrics(&car, Manoeuvre::LaneChange(m)) else {
            panic!("lane change");
        };
        v
    };
    let slow = run(50.0);
    assert!(
        slow.passed,
        "{} cones struck: {:?}",
        slow.cone_strikes, slow.struck
    );
    // The line's peak u^2 kappa, the car a little above it (tracking), below mu g.
    let want = (50.0_f64 / 3.6).powi(2) * k;
    assert!(want < 0.8 * G);
    assert!(
        slow.peak_lat_acc_m_per_s2 > 0.8 * want && slow.peak_lat_acc_m_per_s2 < G,
        "{} vs {want}",
        slow.peak_lat_acc_m_per_s2
    );
    // Coasting from the entry gate: the speed can only fall.
    assert!(slow.exit_speed_m_per_s.unwrap() < 50.0 / 3.6);
    // The arms' limit holds.
    assert!(slow.peak_steering_wheel_rate_deg_per_s <= 1000.0 + 1e-6);
    for kmh in [80.0, 120.0] {
        assert!((kmh / 3.6_f64).powi(2) * k > 1.2 * G);
        let fast = run(kmh);
        assert!(!fast.passed && fast.cone_strikes > 0, "{kmh} km/h");
        assert!(fast.peak_lat_acc_m_per_s2 <= G * 1.001);
    }
}

#[test]
fn the_arms_lag_a_step_by_their_time_constant_and_limit_the_rate() {
    use kandc_dynamics::driver::Neuromuscular;
    // Lag alone (rate unlimited): after n periods dt of a unit step, 1 - e^{-n dt / tau}.
    let arms = Neuromuscular {
        lag_s: 0.1,
        max_rate_rad_per_s: 1e9,
    };
    let (dt, mut y) = (0.01, 0.0);
    for n in 1..=50 {
        y = arms.step(y, 1.0, dt);
        let want = 1.0 - (-f64::from(n) * dt / 0.1).exp();
        assert!((y - want).abs() < 1e-12, "{n}: {y} vs {want}");
    }
    // A large step through the default arms (1000 deg/s): the first periods move by the
    // limit, 1000 deg/s x 0.01 s = 10 deg each.
    let arms = Neuromuscular::default();
    let (mut y, target) = (0.0, 360_f64.to_radians());
    for _ in 0..3 {
        let next = arms.step(y, target, dt);
        assert!(((next - y).to_degrees() - 10.0).abs() < 1e-9);
        y = next;
    }
}

#[test]
fn constant_radius_follows_the_circle_and_gives_the_closed_form_gradients() {
    let car = Car::typical();
    let m = ConstantRadius::default();
    let mm = Manoeuvre::ConstantRadius(m);
    let h = run_all(&car, &mm);
    let Metrics::ConstantRadius(v) = mm.metrics(&car.info(), &h).unwrap() else {
        panic!("constant radius");
    };
    // The circle is held: below 0.6 g, after the start transient, within 0.1 m; the speed
    // follows its plan v0 + a (t - settle) within 0.05 m/s until the limit.
    let path = m.path();
    let origin = h[0][0].observation;
    for s in &h[0] {
        let o = &s.observation;
        if o.time_s < m.settle_s
            || o.lat_acc_m_per_s2 > 0.6 * G
            || o.time_s >= v.limit_time_s.unwrap_or(f64::INFINITY)
        {
            continue;
        }
        let p = Pose::relative(&origin, o);
        let e = path.cross_track_m(p.x_m, p.y_m);
        assert!(e.abs() < 0.1, "{e} m off at {} s", o.time_s);
        let plan = m.initial_speed_m_per_s + m.accel_m_per_s2 * (o.time_s - m.settle_s);
        assert!(
            (o.speed_m_per_s - plan).abs() < 0.05,
            "{} vs {plan}",
            o.speed_m_per_s
        );
    }
    // Linear range: d delta / d a_y = K (deg/g) for the road wheel; the tanh force adds
    // delta = atanh(x_f) mu F_zf / C_f - atanh(x_r) mu F_zr / C_r with x = a_y / (mu g), whose
    // slope grows from K at 0 g by (1 + x^2)-like terms: over 0-0.4 g the least-squares slope
    // of the closed form, computed here on a fine grid, is the reference.
    let (fzf, fzr) = car.fz();
    let delta = |ay: f64| {
        let x = ay / (car.mu * G);
        car.l() / m.radius_m + x.atanh() * car.mu * fzf / car.cf - x.atanh() * car.mu * fzr / car.cr
    };
    let (mut sx, mut sy, mut sxx, mut sxy, mut n) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for i in 1..=400 {
        let ay = 0.4 * G * f64::from(i) / 400.0;
        let (x, y) = (ay / G, delta(ay).to_degrees());
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
        n += 1.0;
    }
    let slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    let k_lin = (car.understeer_rad_per_m_s2() * G).to_degrees();
    assert!(slope > k_lin, "the tanh force only adds understeer");
    assert!(
        (v.understeer_gradient_deg_per_g / slope - 1.0).abs() < 0.05,
        "{} vs {slope} (linear {k_lin})",
        v.understeer_gradient_deg_per_g
    );
    assert!(
        (v.steering_wheel_gradient_deg_per_g / v.understeer_gradient_deg_per_g - car.ratio).abs()
            < 1e-9
    );
    let roll = (car.ms_h * G / car.k_roll).to_degrees();
    assert!(
        (v.roll_gradient_deg_per_g / roll - 1.0).abs() < 0.01,
        "{}",
        v.roll_gradient_deg_per_g
    );
    // The curve at 0.6 g against the steady closed form.
    let p = v
        .curves
        .iter()
        .min_by(|a, b| {
            (a.lat_acc_m_per_s2 - 0.6 * G)
                .abs()
                .total_cmp(&(b.lat_acc_m_per_s2 - 0.6 * G).abs())
        })
        .unwrap();
    let want = delta(p.lat_acc_m_per_s2).to_degrees();
    assert!(
        (p.road_wheel_deg / want - 1.0).abs() < 0.03,
        "{} vs {want}",
        p.road_wheel_deg
    );
    // Both axles saturate at mu g: the limit comes just below it.
    assert!(
        v.max_lat_acc_m_per_s2 > 0.85 * G && v.max_lat_acc_m_per_s2 < car.mu * G,
        "{}",
        v.max_lat_acc_m_per_s2
    );
    assert!(v.limit_time_s.is_some());
}

#[test]
fn slowly_increasing_steer_and_sine_with_dwell() {
    let car = Car::typical();
    let sis = SlowlyIncreasingSteer::default();
    let Metrics::SlowlyIncreasingSteer(a) = metrics(&car, Manoeuvre::SlowlyIncreasingSteer(sis))
    else {
        panic!("sis");
    };
    // Steady state at 80 km/h and 0.3 g: road-wheel angle L a_y / u^2 + the axles' slip
    // difference (the tanh closed form of the constant-radius test, with R = u^2 / a_y).
    let u = sis.speed_m_per_s;
    let (fzf, fzr) = car.fz();
    let ay = 0.3 * G;
    let x = ay / (car.mu * G);
    let delta = car.l() * ay / (u * u) + x.atanh() * car.mu * (fzf / car.cf - fzr / car.cr);
    // The ramp at 13.5 deg/s is not quite steady: a linear system's response to a ramp lags
    // it by the group delay at 0 Hz, T_d = -d phase / d omega (e.g. Ogata, Modern Control
    // Engineering, sec. 5-4, ramp response), so the angle reached at 0.3 g is larger by
    // rate * T_d. T_d of a_y from the analytic single-track response.
    let eps = 1e-4;
    let t_d = -car.lat_acc_response(u, eps).arg() / eps;
    let want = (delta * car.ratio).to_degrees() + sis.rate_rad_per_s.to_degrees() * t_d;
    assert!(
        (a.reference_amplitude_deg / want - 1.0).abs() < 0.03,
        "{} vs {want}",
        a.reference_amplitude_deg
    );
    let swd = SineWithDwell {
        reference_amplitude_rad: a.reference_amplitude_deg.to_radians(),
        ..SineWithDwell::default()
    };
    // A linear car (mu = 10) is a stable linear system: after COS its yaw rate is a free
    // response decaying with the real part of its eigenvalues (several per second here),
    // so every run passes the ratios, and from 5 A on (about 1.4 g at 80 km/h on a linear
    // car) it moves far more than 1.83 m sideways in 1.07 s.
    let linear = Car { mu: 10.0, ..car };
    let Metrics::SineDwell(v) = metrics(&linear, Manoeuvre::SineDwell(swd)) else {
        panic!("sine dwell");
    };
    assert_eq!(v.runs.len(), swd.series().len());
    assert!(v.passed, "{:?}", v.runs.iter().find(|r| !r.passed));
    for r in &v.runs {
        assert!(r.yaw_rate_ratio_1s.abs() < 0.05, "{r:?}");
    }
    // With mu = 1 and no stability control the saturating car still yaws 1 s after COS at
    // the large amplitudes: the series fails, as the test is meant to show; at 1.5 A (about
    // 0.45 g) it is in its linear range and passes.
    let Metrics::SineDwell(v) = metrics(&car, Manoeuvre::SineDwell(swd)) else {
        panic!("sine dwell");
    };
    assert!(v.runs[0].passed, "{:?}", v.runs[0]);
    assert!(!v.passed);
}

#[test]
fn swept_sine_on_the_car_recovers_its_linear_response_and_objectives() {
    // 2 deg of steering-wheel amplitude at 100 km/h: about 0.1 g at the yaw resonance, where
    // the tanh force is linear to 0.3 %. The H1 estimate against the analytic response of
    // the linearised car (bicycle::Car::response); f1, f2, f6 from it at 0.5 Hz.
    let car = Car::typical();
    let m = SweptSine {
        amplitude_rad: 2_f64.to_radians(),
        ..SweptSine::default()
    };
    let Metrics::Sweep(v) = metrics(&car, Manoeuvre::Sweep(m)) else {
        panic!("sweep");
    };
    let u = m.speed_m_per_s;
    let deg_per_g = 180.0 / std::f64::consts::PI * G;
    for row in v.frf.iter().filter(|r| r.freq_hz > 0.2 && r.freq_hz < 2.5) {
        let h = car.response(u, 2.0 * std::f64::consts::PI * row.freq_hz);
        assert!(
            (row.yaw_rate_gain_per_s / h[0].norm() - 1.0).abs() < 0.02,
            "{row:?}"
        );
        assert!(
            (row.yaw_rate_phase_deg - h[0].arg().to_degrees()).abs() < 2.0,
            "{row:?}"
        );
        let roll = h[1].norm() / h[3].norm() * deg_per_g;
        assert!(
            (row.roll_gain_deg_per_g / roll - 1.0).abs() < 0.02,
            "{row:?}"
        );
        let ay = h[3].norm() / G * 100.0_f64.to_radians();
        assert!(
            (row.lat_acc_gain_g_per_100deg / ay - 1.0).abs() < 0.02,
            "{row:?}"
        );
        assert!(
            (row.lat_acc_phase_deg - h[3].arg().to_degrees()).abs() < 2.0,
            "{row:?}"
        );
    }
    let h = car.response(u, std::f64::consts::PI);
    let o = v.objectives;
    assert!(
        (o.f1 / h[0].norm() - 1.0).abs() < 0.01,
        "{} vs {}",
        o.f1,
        h[0].norm()
    );
    let f2 = h[1].norm() / h[3].norm() * deg_per_g;
    assert!((o.f2 / f2 - 1.0).abs() < 0.01, "{} vs {f2}", o.f2);
    let f6 = -h[3].arg() / std::f64::consts::PI;
    assert!((o.f6 - f6).abs() < 0.003, "{} vs {f6}", o.f6);
    let f5 = (f6 + h[0].arg() / std::f64::consts::PI).abs();
    assert!((o.f5 - f5).abs() < 0.003, "{} vs {f5}", o.f5);
}
