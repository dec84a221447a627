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
/// | … and the wheels' spin inertia a tenth (0.095 kg m²), a 0.2 ms step | −0.01 % | 0.2503 / 0.2488 deg |
/// | … and a horizontal roll axis: both contact paths jacking about the axis's height under the centre of mass, 84.8 mm (71.4 front, 96.4 mm rear as built) | +0.01 % | 0.2500 / 0.2488 deg |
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
/// - Roll axis height: nothing imposed; the full model's contact paths carry the K&C's
///   force-based roll centres (`jacking_of_the_full_model_is_the_force_based_roll_centre`),
///   whose height under the centre of mass `h_ra = (b h_f + a h_r) / L` the linear model takes.
/// - Wheel spin: the linear model's wheels do not spin. In the full model the four wheels'
///   spin momentum `4 I_w V / R` turned at the yaw rate `r = a_y / V` needs the roll moment
///   `4 I_w a_y / R` (5.9 N m at 0.5 m/s², against the 199 N m of `m_s e a_y`: 3.0 % more
///   roll; Milliken & Milliken, Race Car Vehicle Dynamics, 1995, ch. 17 on gyroscopic
///   moments). A tenth of the spin inertia leaves 0.3 %; less would make the spin modes
///   stiffer than a fine step follows.
/// - Roll axis inclination: the linear model has one roll axis parallel to the road at
///   `h_ra` and takes both axles' slips from that axis's lateral velocity (`v + x r`); the
///   full model's contact points move with their own axle's centre, 25 mm apart in height
///   (the axis rises 0.53 deg to the rear). That gives two terms the linear model leaves out
///   (its roll-rate-induced slip at the contact patches): each contact point's lateral
///   velocity `p (h_ra − h_i)` at roll rate `p` (+13.4 mm front, −11.6 mm rear per rad/s),
///   and the roll moment of the axle forces `F_i` acting at their own centres, which about
///   the sprung centre (height `H`) exceeds the linear model's `(F_f + F_r)(H − h_ra)` by
///   `Σ F_i (h_ra − h_i) = N (h_r − h_f) / L` (by hand: with `F = F_f + F_r` and
///   `N = F_f a − F_r b` the axle forces' yaw moment about the centre of mass,
///   `F_f = (F b + N) / L` and `F_r = (F a − N) / L`, and the shares of `F` cancel because
///   `h_ra` is their weighted mean). Both act only while the car yaws and rolls: the steady
///   gain moves by 0.02 % but the yaw peak f3 by 2.3 points, from −2.83 % to −0.57 % (the
///   roll-rate slip alone, switched off in the equations as a trial, is 1.1 of them).
///   Imposed as the builder imposes the K&C centres: each contact path's lateral slope
///   corrected linearly so that its jacking height is `h_ra`. The linear model is unchanged
///   (its `h_s` and roll inertia depend on `h_ra` only).
///
/// Tyre load sensitivity enters the small-amplitude gain at second order (the left and right
/// tyres' stiffness changes cancel; the sedan has no static toe or camber that a load change
/// would turn into a first-order force), and the camber thrust and compliance paths agree in
/// sign and size (switching them off in both models moves the difference by 0.1 % and 0.9 %).
/// The step that follows the tenfold faster spin modes of [`sedan_with_linear_assumptions`]
/// (at a 2 ms step the results move by less than 0.02 % with the full spin inertia).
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
    let p = &e.params;
    // The roll axis's height under the centre of mass, `(b h_f + a h_r) / L` (the linear
    // model's, `VehicleParams::with_roll_centres`): 84.8 mm between 71.4 and 96.4 mm.
    let (h_f, h_r) = (
        e.kc.front.roll_centre_height_m,
        e.kc.rear.roll_centre_height_m,
    );
    let h_ra = (p.cg_to_rear_axle_m * h_f + p.cg_to_front_axle_m * h_r) / p.wheelbase_m();
    for c in &mut model.corners {
        let w = &mut c.wheel;
        let rigid = c.kinematics.contact_from_centre_m[2].eval(0.0).0.abs();
        w.free_radius_m = rigid + (w.free_radius_m - rigid) / 20.0;
        w.vertical_stiffness_n_per_m *= 20.0;
        w.spin_inertia_kg_m2 /= 10.0;
        // A horizontal roll axis: the contact point's lateral slope corrected linearly, as the
        // builder corrects it to the K&C's centre, so that its jacking height
        // `Py (dPy/ds) / (dPz/ds)` is `h_ra` on both axles.
        let (py, dpz) = contact_point(c);
        let h_axle = py.0 * py.1 / dpz.1;
        let map = &mut c.kinematics.contact_from_centre_m[1];
        map.coefficients[1] += (h_ra - h_axle) * dpz.1 / py.0 * map.scale_m;
        let (py, dpz) = contact_point(c);
        assert!((py.0 * py.1 / dpz.1 - h_ra).abs() < 1e-9);
    }
    let mut p = e.params;
    p.aligning_moment_in_yaw = true;
    (model, p)
}

/// A corner's contact point at design: `(Py, dPy/ds)` and `(Pz, dPz/ds)`, body frame (m).
fn contact_point(c: &kandc_dynamics::model::Corner) -> ((f64, f64), (f64, f64)) {
    let k = &c.kinematics;
    let add = |a: (f64, f64), b: (f64, f64)| (a.0 + b.0, a.1 + b.1);
    (
        add(
            k.wheel_centre_m[1].eval(0.0),
            k.contact_from_centre_m[1].eval(0.0),
        ),
        add(
            k.wheel_centre_m[2].eval(0.0),
            k.contact_from_centre_m[2].eval(0.0),
        ),
    )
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
        let (y, z) = contact_point(&model.corners[i]);
        (y.0, y.1, z.1)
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
    // Measured -0.42 %, roll +0.46 % (+0.01 % and +0.47 % with the former constant matrix
    // of the K&C coefficients alone, the linear model's own compliances; the builder's
    // matrices along the travel are the axle's whole tangent; see
    // `sedan_with_linear_assumptions` for each step).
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
    // and f5 by 8 % (the lag of 0.5 m of relaxation length at 100 km/h lowers the yaw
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
    // H1, sprung-centre lateral acceleration): measured f1 -0.46 %, f2 +0.41 %, f3 -0.68 %,
    // f4 +0.78 %, f5 +0.60 %, f6 -0.14 % with the compliance matrices along the travel. With
    // the roll axis inclined as built (the last step of `sedan_with_linear_assumptions` left
    // out): -0.59, +0.39, -2.94, +1.45, +0.13, +1.36 %. The rest of this comment was
    // measured with the former constant matrix of the K&C coefficients (f1...f6 -0.06,
    // +0.37, -0.57, +0.73, +0.87, +0.27 % with the axis horizontal, -0.19, +0.35, -2.83,
    // +1.40, +0.39, +1.78 % inclined). With the full spin inertia (roll axis horizontal):
    // -0.78, +3.08, -2.23, +2.16, -0.05, +1.72 % (the wheels' gyroscopic roll moment). The sprung centre's `e φ''` is
    // 2.2 % of `a_y` at 0.5 Hz (against the analytic response with the linear model's own
    // `a_y` f2 and f6 move by that much, f5 by 2.7 %).
    // Neither the estimator nor the amplitude is in these differences: the full model
    // linearised about the straight run (central differences of its state derivative) and
    // solved at each frequency gives f1, f3, f4 -0.19, -2.83, +1.45 % against the linear
    // model's analytic response with the roll axis as built, the same as the swept sines.
    // Left on f3 (-0.57 %) are small terms of both signs, each switched on its own on the
    // linearised models: the tenth of the spin inertia (-0.38 % without it), the wheel-centre
    // compliance the linear model lacks (-0.45 % without it), the tyres' vertical compliance
    // (-0.76 % with tyres 5x stiffer still) and the 40 kg of unsprung mass (-0.99 % with 8 kg),
    // against -0.56 % linearised as the test stands.
    for (k, (f, l)) in full.into_iter().zip(linear_h1_sprung).enumerate() {
        assert!(
            (f / l - 1.0).abs() < 0.02,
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
