//! The full-vehicle model built from the reference sedan, against the linear handling model
//! of the same vehicle and against hand calculations.

use approx::assert_relative_eq;
use kandc_dynamics::controls::{Controls, Driver, Observation};
use kandc_dynamics::{SimulationOptions, SteadyOptions, initial_state, simulate, steady_state};
use kandc_vehicle::dynamics_input::dynamics_model;
use kandc_vehicle::{STANDARD_GRAVITY_M_PER_S2, evaluate};

use crate::common::{SEDAN, sedan};

#[test]
fn static_wheel_loads_of_the_sedan_follow_the_moment_balance() {
    let r = sedan();
    let model = dynamics_model(&r).expect("builds");
    let st = initial_state(&model, 0.0).expect("equilibrium");
    let options = SimulationOptions {
        duration_s: 0.01,
        ..SimulationOptions::default()
    };
    let s = simulate(&model, &st, &mut Hold(Controls::default()), &options).expect("runs");
    let b = &r.vehicle.body;
    let m = b.sprung_mass_kg + b.unsprung_mass_kg;
    let l = b.cg_to_front_axle_m + b.cg_to_rear_axle_m;
    // By hand: m g b / L / 2 = 1662 * 9.80665 * 1.2495 / 2.7021 / 2 = 3768.4 N front,
    // m g a / L / 2 = 4380.9 N rear.
    let front = m * STANDARD_GRAVITY_M_PER_S2 * b.cg_to_rear_axle_m / l / 2.0;
    let rear = m * STANDARD_GRAVITY_M_PER_S2 * b.cg_to_front_axle_m / l / 2.0;
    let w = &s[0].wheels;
    for (i, want) in [front, front, rear, rear].into_iter().enumerate() {
        assert_relative_eq!(w[i].fz_n, want, max_relative = 2e-3);
    }
}

struct Hold(Controls);
impl Driver for Hold {
    fn controls(&mut self, _: &Observation) -> Controls {
        self.0
    }
}

/// The sedan with the linear model's assumptions imposed, and its linear model.
///
/// The step-by-step removal of what the linear model leaves out, on the sedan at 0.5 m/s²
/// (steady yaw gain of the full model against the linear one, relaxation off):
///
/// | variant | gain | roll, full / linear |
/// |---|---|---|
/// | the sedan as it is | −9.8 % | 0.286 / 0.158 deg |
/// | unsprung mass 40 kg (the rest moved into the body) | −4.2 % | 0.294 / 0.249 deg |
/// | … and tyres 20× stiffer vertically | −4.1 % | 0.266 / 0.249 deg |
/// | … and the aligning moments in the yaw balance of the linear model | −1.1 % | 0.266 / 0.249 deg |
/// | … and the contact paths set to the K&C's force-based roll centres (the builder's own) | −0.45 % | 0.257 / 0.249 deg |
/// | … and the wheels' spin inertia a tenth (0.095 kg m²), a 0.2 ms step | −0.01 % | 0.250 / 0.249 deg |
///
/// Each step, and why it belongs to the comparison:
/// - Unsprung mass: the linear model has none that moves; the sedan's 595 kg (36 % of the
///   car) at the wheel centres push sideways on the linkage above the roll centres, which
///   rolls the body (0.286 against 0.158 deg). Here 40 kg remain and the rest is sprung, at
///   the same height (the CG stays where it is), with the spring preloads scaled to carry it.
/// - Tyre vertical stiffness: the linear model's roll stiffness is the K&C rig's, wheel
///   centres held; the full model stands on its tyres, in series with the suspension (10 % of
///   the roll here). 20× stiffer tyres, the free radius lowered to keep the static loaded
///   radius.
/// - Aligning moments: the full model's `Mz` act on the car; the paper's linear model
///   (`aligning_moment_in_yaw = false`) has them only through the compliance steer. The
///   linear model's option puts them in its yaw balance (3.0 % of the gain).
/// - Roll axis: nothing imposed; the full model's contact paths carry the K&C's force-based
///   roll centres (`jacking_of_the_full_model_is_the_force_based_roll_centre`).
/// - Wheel spin: the linear model's wheels do not spin. In the full model the four wheels'
///   spin momentum `4 I_w V / R` turned at the yaw rate `r = a_y / V` needs the roll moment
///   `4 I_w a_y / R` (5.9 N m at 0.5 m/s², against the 199 N m of `m_s e a_y`: 3.0 % more
///   roll; Milliken & Milliken, Race Car Vehicle Dynamics, 1995, ch. 17 on gyroscopic
///   moments). A tenth of the spin inertia leaves 0.3 %; less would make the spin modes
///   stiffer than a fine step follows.
///
/// Tyre load sensitivity enters the small-amplitude gain at second order (the left and right
/// tyres' stiffness changes cancel), and the camber thrust and compliance paths agree in sign
/// and size (switching them off in both models moves the difference by 0.1 % and 0.9 %).
/// The step that follows the tenfold faster spin modes of [`sedan_with_linear_assumptions`]
/// (at the default 2 ms the results move by less than 0.02 % with the full spin inertia).
const FINE_STEP_S: f64 = 0.0002;

fn sedan_with_linear_assumptions() -> (
    kandc_dynamics::VehicleModel,
    kandc_handling3dof::VehicleParams,
) {
    let mu = 40.0;
    let ms = 1662.0 - mu;
    let k = ms / 1067.0;
    let text = SEDAN
        .replace("sprung_mass_kg = 1067.0", &format!("sprung_mass_kg = {ms}"))
        .replace(
            "unsprung_mass_kg = 595.0",
            &format!("unsprung_mass_kg = {mu}"),
        )
        .replace(
            "roll_inertia_kg_m2 = 267.0",
            &format!("roll_inertia_kg_m2 = {}", 267.0 * k),
        )
        .replace("preload_n = 4544.0", &format!("preload_n = {}", 4544.0 * k))
        .replace("preload_n = 3956.0", &format!("preload_n = {}", 3956.0 * k));
    assert_ne!(text.matches(&format!("{}", 4544.0 * k)).count(), 0);
    assert_ne!(text.matches(&format!("{}", 3956.0 * k)).count(), 0);
    let e = evaluate(&text).expect("evaluates");
    let mut model = dynamics_model(&e.resolved).expect("builds");
    for c in &mut model.corners {
        let w = &mut c.wheel;
        let rigid = c.kinematics.contact_from_centre_m[2].eval(0.0).0.abs();
        w.free_radius_m = rigid + (w.free_radius_m - rigid) / 20.0;
        w.vertical_stiffness_n_per_m *= 20.0;
        w.spin_inertia_kg_m2 /= 10.0;
    }
    let mut p = e.params;
    p.aligning_moment_in_yaw = true;
    (model, p)
}

/// The jacking of the full model against the K&C rig's force-based roll centre. Static check
/// by virtual work on the model's own maps (left wheel, design travel): a lateral force `Fy`
/// at the contact point `P(s)` and a vertical force `ΔFz` leave the travel in equilibrium
/// when `Fy dPy/ds + ΔFz dPz/ds = 0`; the body then carries the vertical force `−ΔFz` per
/// `Fy`, which for a roll centre at height `h` over a half track `t/2` is `h / (t/2)`
/// (Milliken & Milliken, Race Car Vehicle Dynamics, 1995, ch. 17). The K&C value comes from
/// the compliance crate's rig (`AxleKc::roll_centre_height_m`, bushings deflecting).
#[test]
fn jacking_of_the_full_model_is_the_force_based_roll_centre() {
    let e = evaluate(SEDAN).expect("evaluates");
    let model = dynamics_model(&e.resolved).expect("builds");
    // (py, dPy/ds, dPz/ds) of a corner's contact point at design.
    let contact = |i: usize| {
        let k = &model.corners[i].kinematics;
        let (y, c) = (
            k.wheel_centre_m[1].eval(0.0),
            k.contact_from_centre_m[1].eval(0.0),
        );
        let (z, cz) = (
            k.wheel_centre_m[2].eval(0.0),
            k.contact_from_centre_m[2].eval(0.0),
        );
        (y.0 + c.0, y.1 + c.1, z.1 + cz.1)
    };
    for (left, kc, kinematic_mm) in [(0, &e.kc.front, 68.6), (2, &e.kc.rear, 85.0)] {
        let (py, dpy, dpz) = contact(left);
        let fy = 1000.0;
        let dfz = -fy * dpy / dpz;
        let h = -dfz / fy * py;
        assert!(
            (h - kc.roll_centre_height_m).abs() < 1e-5,
            "jacking {h:.6e} m vs rig {:.6e} m",
            kc.roll_centre_height_m
        );
        // The rig's force-based centres lie above the rigid linkage's kinematic ones (68.6
        // and 85.0 mm): the bushings deflect under the lateral force.
        assert!(kc.roll_centre_height_m > kinematic_mm * 1e-3 + 1e-3);
        // Mirror symmetry: the right wheel jacks about the same centre.
        let (py_r, dpy_r, dpz_r) = contact(left + 1);
        assert!((py_r * dpy_r / dpz_r - h).abs() < 1e-9);
    }
}

#[test]
fn small_amplitude_steady_yaw_gain_agrees_with_the_linear_model() {
    let (model, p) = sedan_with_linear_assumptions();
    let u = p.speed_m_per_s;
    let ay = 0.5;
    // Linear model: the steady state at a_y on the radius u^2 / a_y.
    let kappa = ay / (u * u);
    let (delta, _, phi) =
        kandc_handling3dof::steady::linear_steady_state(&p, ay, kappa).expect("steady");
    let linear_gain = u * kappa / (delta * p.steering_ratio);
    // Relaxation off: the linear model has none (at a steady state the relaxed slips equal
    // the kinematic ones, so it changes nothing but the time to settle).
    let options = SteadyOptions {
        simulation: SimulationOptions {
            relaxation: false,
            step_s: FINE_STEP_S,
            ..SimulationOptions::default()
        },
        ..SteadyOptions::default()
    };
    let st = steady_state(&model, u, ay, &options).expect("steady");
    let gain = st.yaw_rate_rad_per_s / st.pinion_rad;
    // Measured -0.43 % with the compliance matrices along the travel, whose every entry is
    // the axle's tangent (-0.01 % with the former constant matrix of the K&C coefficients,
    // the linear model's own compliances, and zeros elsewhere; see
    // `sedan_with_linear_assumptions` for each step); roll +0.58 % (0.2502 deg against the
    // linear 0.2488 deg).
    assert!(
        (gain / linear_gain - 1.0).abs() < 0.02,
        "full {gain:.6} vs linear {linear_gain:.6}"
    );
    let roll = st.last.observation.roll_rad;
    assert!((roll / phi - 1.0).abs() < 0.02, "{roll} vs {phi}");
}

#[test]
fn small_amplitude_objectives_agree_with_the_linear_model() {
    let (model, p) = sedan_with_linear_assumptions();
    let linear = kandc_handling3dof::objectives::objectives(&p).expect("objectives");
    // 2.7 deg at the steering wheel: about 0.5 m/s^2 of steady lateral acceleration.
    let sweep = kandc_dynamics::manoeuvre::SweptSine {
        speed_m_per_s: p.speed_m_per_s,
        amplitude_rad: 2.7_f64.to_radians(),
        ..kandc_dynamics::manoeuvre::SweptSine::default()
    };
    let r = sedan();
    let info = kandc_dynamics::VehicleInfo {
        wheelbase_m: r.wheelbase_m,
        steering_ratio: r.vehicle.steering.ratio,
        mass_kg: r.total_mass_kg,
        wheel_radius_m: r.vehicle.tyres.loaded_radius_m,
        drive_share: [0.5, 0.5, 0.0, 0.0],
        body_width_m: 1.9,
        body_length_m: 4.6,
        cg_to_front_m: 2.3,
        max_steering_wheel_rad: 540_f64.to_radians(),
        understeer_rad_per_m_s2: 0.0,
    };
    let m = kandc_dynamics::Manoeuvre::Sweep(sweep);
    let mut runs = m.runs(&info).expect("runs");
    let run = &mut runs[0];
    let init = initial_state(&model, run.initial_speed_m_per_s).expect("equilibrium");
    // Relaxation off: the linear model has none; with it the full model's f3 rises by 34 %
    // and f5 by 6 % (the lag of 0.5 m of relaxation length at 100 km/h lowers the yaw
    // mode's damping).
    let options = SimulationOptions {
        duration_s: run.duration_s,
        relaxation: false,
        step_s: FINE_STEP_S,
        ..SimulationOptions::default()
    };
    let h = simulate(&model, &init, &mut run.driver, &options).expect("runs");
    // The linear model through the same estimator: its state space discretised exactly
    // (first-order hold, `kandc_handling3dof::sim::Discrete`) at the full record's step, driven
    // by the full model's own record of the input (the pinion angle, so the column's
    // dynamics are outside both), sampled into a history and read by the same swept-sine
    // metrics (resampling, Welch H1, f1...f6).
    let dt = h[1].observation.time_s - h[0].observation.time_s;
    assert!(
        h.windows(2)
            .all(|w| (w[1].observation.time_s - w[0].observation.time_s - dt).abs() < 1e-9)
    );
    let ss = kandc_handling3dof::StateSpace::new(&p).expect("state space");
    let u: Vec<f64> = h.iter().map(|s| s.observation.steering_wheel_rad).collect();
    let y = kandc_handling3dof::sim::Discrete::new(&ss, dt)
        .expect("discretised")
        .simulate(&ss, &u);
    // The lateral accelerations are not the same quantity: the linear model's `V (β' + r)` is
    // the roll axis point's under the centre of mass, the full model records the sprung mass
    // centre's, `e` above the roll axis, which the roll also moves: `a_y − e φ''` (φ'' by
    // the central second difference of the linear roll record).
    let e = p.sprung_height_above_roll_axis_m;
    let linear_history = |sprung_centre: bool| -> Vec<kandc_dynamics::Sample> {
        (0..h.len())
            .map(|k| {
                let c = k.clamp(1, h.len() - 2);
                let roll_acc = (y[c + 1][1] - 2.0 * y[c][1] + y[c - 1][1]) / (dt * dt);
                kandc_dynamics::Sample {
                    observation: Observation {
                        time_s: h[k].observation.time_s,
                        steering_wheel_rad: u[k],
                        yaw_rate_rad_per_s: y[k][0],
                        roll_rad: y[k][1],
                        lat_acc_m_per_s2: y[k][3] - if sprung_centre { e * roll_acc } else { 0.0 },
                        ..Observation::default()
                    },
                    sideslip_rad: y[k][2],
                    ..kandc_dynamics::Sample::default()
                }
            })
            .collect()
    };
    let objectives_of = |history: Vec<kandc_dynamics::Sample>| {
        let kandc_dynamics::Metrics::Sweep(v) = m.metrics(&info, &[history]).expect("metrics")
        else {
            panic!("a sweep gives sweep metrics");
        };
        v.objectives.as_array()
    };
    let linear_h1 = objectives_of(linear_history(false));
    let linear_h1_sprung = objectives_of(linear_history(true));
    let full = objectives_of(h);
    // (a) The estimator on the linear model (H1 of the swept sine against the analytic
    // response): measured f1...f6 +0.005, +0.003, -0.27, -0.14, -0.22, -0.11 %.
    for (k, (h1, analytic)) in linear_h1.into_iter().zip(linear.as_array()).enumerate() {
        assert!(
            (h1 / analytic - 1.0).abs() < 0.005,
            "f{}: linear H1 {h1:.6} vs analytic {analytic:.6}",
            k + 1
        );
    }
    // (b) The models through the same estimator and the same output (full against linear
    // H1, sprung-centre lateral acceleration): measured f1 -0.59 %, f2 +0.39 %, f3 -2.94 %,
    // f4 +1.45 %, f5 +0.13 %, f6 +1.36 % (with the former constant compliance matrix -0.19,
    // +0.35, -2.83, +1.40, +0.39, +1.78 %, which the next figures were measured with). The
    // sprung centre's `e φ''` is 2.2 % of `a_y` at
    // 0.5 Hz (against the analytic response with the linear model's own `a_y` f2 and f6 move
    // by that much, f5 by 2.7 %). With the full spin inertia: -0.91, +3.07, -4.49, +2.87,
    // -0.56, +3.27 % (the wheels' gyroscopic roll moment, `sedan_with_linear_assumptions`).
    // What is left on the yaw peak f3 (-2.7 % extrapolated to wheels without spin inertia)
    // is not in the yaw inertias (3016.6 kg m² both), the roll inertias (405.9 about the
    // sprung centre, 503.4 about the roll axis: the same by the parallel axes), the roll
    // damping (1257.4 and 1570.2 N m s/rad both), the estimator (a) or the wheel-centre
    // compliance (without it f3 moves by 0.1 %); its bound holds the measured gap.
    let bounds = [0.02, 0.02, 0.035, 0.02, 0.02, 0.02];
    for (k, ((f, l), bound)) in full
        .into_iter()
        .zip(linear_h1_sprung)
        .zip(bounds)
        .enumerate()
    {
        assert!(
            (f / l - 1.0).abs() < bound,
            "f{}: full {f:.6} vs linear {l:.6} (both H1)",
            k + 1
        );
    }
}

/// At a steady state the relaxed slips equal the kinematic ones (`σ dα'/dt = |Vx| (α − α')`
/// at rest in α'), so relaxation must not change a steady turn: the plain sedan at 0.5 m/s²
/// and 100 km/h with relaxation on and off.
#[test]
fn relaxation_does_not_change_a_steady_turn() {
    let e = evaluate(SEDAN).expect("evaluates");
    let model = dynamics_model(&e.resolved).expect("builds");
    let u = e.params.speed_m_per_s;
    let turn = |relaxation: bool| {
        let options = SteadyOptions {
            simulation: SimulationOptions {
                relaxation,
                ..SimulationOptions::default()
            },
            tolerance: 1e-5,
            ..SteadyOptions::default()
        };
        let st = steady_state(&model, u, 0.5, &options).expect("steady");
        (
            st.yaw_rate_rad_per_s / st.pinion_rad,
            st.last.observation.roll_rad,
        )
    };
    let (on, off) = (turn(true), turn(false));
    // Measured 1e-9 relative in both (it was -1.14 % in yaw gain while the inclination
    // deflection of a relaxed wheel followed from forces without its camber increment).
    assert!(
        (on.0 / off.0 - 1.0).abs() < 1e-6,
        "yaw gain {on:?} vs {off:?}"
    );
    assert!((on.1 / off.1 - 1.0).abs() < 1e-6, "roll {on:?} vs {off:?}");
}
