//! Running the model: the initial (static-equilibrium) state, the fixed-step integrator with
//! its control sampling, the recorded samples and the energy.
//!
//! # Integrator
//!
//! A fixed step, the controls held over each control period (a whole number of steps): the
//! classical fourth-order Runge–Kutta method for every state but the pinion's, whose
//! column is integrated exactly by exponential time differencing (the `integrator` module's
//! doc has the method and its sources). The modes the step must resolve are then the wheel hop
//! (7–12 Hz), the tyres' relaxation (`|Vx|/σ` ≈ 60–100 1/s at 100 km/h) and, with
//! relaxation, the spin with the relaxed slip ratio: from `Iw Ω̇ = −R Kxκ κ'` and the
//! relaxation `σκ κ̇' = R Ω − V (1 + κ')` (Pacejka, *Tire and Vehicle Dynamics*, 3rd ed.,
//! 2012, ch. 7), at constant `V` the wheel speed `Ω` and the relaxed slip `κ'` oscillate at
//! `ω² = Kxκ R² / (Iw σκ)` (damped by `V/σκ`), about 120 rad/s at the sedan's front static
//! load (`Kxκ` ≈ 80 kN, `σκ` ≈ 0.62 m, `R` ≈ 0.33 m, `Iw` = 0.95 kg m²). At the default
//! 5 ms `|λ h|` is then about 0.6 for the spin, 0.3–0.5 for the relaxation and 0.4 for the
//! hop, against the method's 2.8 on the real axis. The column
//! (about 60 Hz, damping ratio 0.25, with the vehicle crate's defaults) would be `|λ h|` =
//! 1.9 at 5 ms, and with the column in the Runge–Kutta stages its accuracy, not its
//! stability, had held the step at 2 ms.
//!
//! The step, measured on the reference sedan of the vehicle crate's fixtures against runs at
//! 0.25 ms, over the five standard manoeuvres with the study's settings (step steer, swept-sine
//! f1…f6, constant radius, lane change, slowly increasing steer and the 32 runs of the
//! sine-with-dwell series; every reported number, the sine-with-dwell ratios and the paths in
//! absolute terms, the rest relative): the largest deviation is 3.5e-5 at 2 ms, 1.9e-5 at
//! 2.5 ms, 7.2e-5 at 5 ms (a sine-with-dwell ratio at 1.75 s; f5 5.9e-5, the step's yaw-rate
//! response time 4.7e-5) and 1.6e-3 at 10 ms (f5 and the yaw-rate response time). With the
//! column in the Runge–Kutta stages it was 6e-4 at 2 ms and 5.5e-3 at 5 ms. 5 ms, the largest
//! divisor of the 10 ms control period that keeps every metric within 0.1 % of the fine runs
//! (by a factor of 14), is the default; the ISO 7401 steps at 30 and 180 km/h (the lowest
//! speed a manoeuvre starts from and the highest relaxation rate) are checked in the crate's
//! tests.
//!
//! Without relaxation the spin's time constant `Iw V / (Kxκ R²)` is 3.0 ms at 100 km/h and
//! 0.9 ms at 30 km/h: `|λ h|` = 5.5 at 5 ms, outside the method's stability region, so runs
//! with `relaxation: false` at low speed need a step of 2 ms or less.

use nalgebra::Vector3;

use crate::controls::{Controls, Driver, Observation, Sample, WheelSample};
use crate::equations::{Evaluated, ExactCompliance, Settings, TyreForces, derivative};
use crate::error::DynamicsError;
use crate::integrator::ColumnStep;
use crate::model::VehicleModel;
use crate::state::{N_STATE, State, ix};

/// How a run is made.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimulationOptions {
    /// Length of the run, s (positive): the longest, as the driver may end it earlier
    /// ([`Driver::finished`]).
    pub duration_s: f64,
    /// Integration step, s (positive). The default 5 ms holds for the slips that lag (module
    /// doc, "Integrator"); a slip that does not, with `relaxation: false` or a tyre whose
    /// relaxation length is zero (a `.tir` without `PTX1`/`PTY1`, or `LSGKP`/`LSGAL` = 0), has
    /// the wheel spin's time constant `Iw V / (Kxκ R²)`, 0.9 ms at 30 km/h on the sedan, and
    /// needs `step_s` ≤ 2.8 times it (2 ms or less at low speed): a larger step ends the run
    /// as [`DynamicsError::Diverged`].
    pub step_s: f64,
    /// Control period: the driver is asked and a sample recorded every this many seconds;
    /// a whole multiple of `step_s`.
    pub control_period_s: f64,
    /// What the tyres do.
    pub tyres: TyreForces,
    /// Slip relaxation on (the relaxed slips are states) or off (the kinematic slips).
    pub relaxation: bool,
}

impl Default for SimulationOptions {
    fn default() -> Self {
        Self {
            duration_s: 10.0,
            step_s: 0.005,
            control_period_s: 0.01,
            tyres: TyreForces::Full,
            relaxation: true,
        }
    }
}

impl SimulationOptions {
    fn substeps(&self) -> Result<usize, DynamicsError> {
        crate::maps::positive("duration_s", self.duration_s)?;
        crate::maps::positive("step_s", self.step_s)?;
        crate::maps::positive("control_period_s", self.control_period_s)?;
        let n = (self.control_period_s / self.step_s).round();
        if n < 1.0 || (n * self.step_s - self.control_period_s).abs() > 1e-9 * self.control_period_s
        {
            return Err(DynamicsError::InvalidInput {
                name: "control_period_s".to_owned(),
                value: self.control_period_s,
                reason: "must be a whole multiple of step_s",
            });
        }
        if self.duration_s / self.control_period_s > 1e7 {
            return Err(DynamicsError::InvalidInput {
                name: "duration_s".to_owned(),
                value: self.duration_s,
                reason: "at most 1e7 control periods",
            });
        }
        // Reason: n is a small positive integer-valued float, checked above.
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        Ok(n as usize)
    }
}

/// A callback with the time (s) and the state.
pub type StateHook<'a> = &'a mut dyn FnMut(f64, &State);

/// Optional hooks of a run.
#[derive(Default)]
pub struct Hooks<'a> {
    /// Called after every control period with the fraction of the run done (0 to 1).
    pub progress: Option<&'a mut dyn FnMut(f64)>,
    /// Solve the compliance exactly instead of through the corners' compliance maps.
    pub exact: Option<&'a mut dyn ExactCompliance>,
    /// Called with the time (s) and the state at the start and after every control period.
    pub state: Option<StateHook<'a>>,
}

/// Limits beyond which a run counts as diverged.
const LIMITS: [(&str, f64); 4] = [
    ("roll or pitch angle (rad)", 1.2),
    ("wheel travel (m)", 0.5),
    ("speed (m/s)", 200.0),
    ("wheel spin (rad/s)", 2.0e3),
];

fn check(state: &State, time_s: f64) -> Result<(), DynamicsError> {
    if state.x.iter().any(|v| !v.is_finite()) {
        return Err(DynamicsError::NonFinite {
            time_s,
            what: "state",
        });
    }
    let (phi, theta, _) = state.angles_rad();
    let vals = [
        phi.abs().max(theta.abs()),
        (0..4).map(|i| state.travel_m(i).abs()).fold(0.0, f64::max),
        state.velocity_m_per_s().norm(),
        (0..4)
            .map(|i| state.spin_rad_per_s(i).abs())
            .fold(0.0, f64::max),
    ];
    for ((what, limit), value) in LIMITS.iter().zip(vals) {
        if value > *limit {
            return Err(DynamicsError::Diverged {
                time_s,
                what,
                value,
                limit: *limit,
            });
        }
    }
    Ok(())
}

/// The static equilibrium at rest on a flat road, steering centred: heave, roll, pitch and
/// the four travels such that every acceleration vanishes (Newton with a forward-difference
/// Jacobian, the tyres' vertical forces only), then the forward speed `speed_m_per_s` with
/// the wheels rolling freely (`ωw = u / re`) and the relaxed slips zero.
pub fn initial_state(model: &VehicleModel, speed_m_per_s: f64) -> Result<State, DynamicsError> {
    model.validate()?;
    if !speed_m_per_s.is_finite() {
        return Err(DynamicsError::InvalidInput {
            name: "speed_m_per_s".to_owned(),
            value: speed_m_per_s,
            reason: "must be finite",
        });
    }
    let mut st = State {
        x: nalgebra::SVector::<f64, N_STATE>::zeros(),
    };
    // Start with the front-left contact point on the road.
    let k = &model.corners[0].kinematics;
    st.x[ix::POS + 2] = -(k.wheel_centre_m[2].eval(0.0).0 + k.contact_from_centre_m[2].eval(0.0).0);
    let unknowns = [
        ix::POS + 2,
        ix::ANGLES,
        ix::ANGLES + 1,
        ix::TRAVEL,
        ix::TRAVEL + 1,
        ix::TRAVEL + 2,
        ix::TRAVEL + 3,
    ];
    let residual_rows = [
        ix::VEL + 2,
        ix::OMEGA,
        ix::OMEGA + 1,
        ix::TRAVEL_RATE,
        ix::TRAVEL_RATE + 1,
        ix::TRAVEL_RATE + 2,
        ix::TRAVEL_RATE + 3,
    ];
    let controls = Controls::default();
    let mut settings = Settings::new(model, TyreForces::VerticalOnly, false, None);
    let mut res = |s: &State| -> Result<nalgebra::SVector<f64, 7>, DynamicsError> {
        let e = derivative(model, s, &controls, 0.0, 0.0, &mut settings)?;
        Ok(nalgebra::SVector::<f64, 7>::from_fn(|k, _| {
            e.dx[residual_rows[k]]
        }))
    };
    let mut r = res(&st)?;
    let mut iterations = 0;
    while r.amax() > 1e-10 {
        if iterations == 50 {
            return Err(DynamicsError::NoEquilibrium {
                residual: r.amax(),
                iterations,
            });
        }
        iterations += 1;
        let mut jac = nalgebra::SMatrix::<f64, 7, 7>::zeros();
        for (k, &u) in unknowns.iter().enumerate() {
            let h = 1e-7;
            let mut p = st;
            p.x[u] += h;
            jac.set_column(k, &((res(&p)? - r) / h));
        }
        let step = jac.lu().solve(&(-r)).ok_or(DynamicsError::NoEquilibrium {
            residual: r.amax(),
            iterations,
        })?;
        for (k, &u) in unknowns.iter().enumerate() {
            st.x[u] += step[k];
        }
        r = res(&st)?;
        check(&st, 0.0)?;
    }
    // Horizontal motion at `speed_m_per_s` along the heading: the body frame is pitched.
    let rot = st.rotation();
    let v_body = rot.inverse() * Vector3::new(speed_m_per_s, 0.0, 0.0);
    st.x.fixed_rows_mut::<3>(ix::VEL).copy_from(&v_body);
    for i in 0..4 {
        let wc = model.corners[i]
            .kinematics
            .wheel_centre_m
            .each_ref()
            .map(|m| m.eval(st.travel_m(i)).0);
        let height = st.x[ix::POS + 2] + (rot * Vector3::from(wc)).z;
        st.x[ix::SPIN + i] = speed_m_per_s / height.max(1e-3);
    }
    Ok(st)
}

fn observation(state: &State, e: &Evaluated, time_s: f64) -> Observation {
    let (_, _, yaw) = state.angles_rad();
    let v = state.velocity_m_per_s();
    let p = state.position_m();
    Observation {
        time_s,
        x_m: p.x,
        y_m: p.y,
        yaw_rad: yaw,
        speed_m_per_s: v.x,
        lateral_velocity_m_per_s: v.y,
        yaw_rate_rad_per_s: state.angular_velocity_rad_per_s().z,
        long_acc_m_per_s2: e.acc.x,
        lat_acc_m_per_s2: e.acc.y,
        roll_rad: state.angles_rad().0,
        steering_wheel_rad: state.pinion_rad(),
    }
}

fn sample(state: &State, e: &Evaluated, obs: Observation) -> Sample {
    let v = state.velocity_m_per_s();
    Sample {
        observation: obs,
        sideslip_rad: v.y.atan2(v.x),
        pitch_rad: state.angles_rad().1,
        wheels: std::array::from_fn(|i| {
            let c = &e.corners[i];
            WheelSample {
                fz_n: c.fz_n,
                slip_angle_rad: c.slip_angle_rad,
                slip_ratio: c.slip_ratio,
                toe_rad: c.toe_rad,
                camber_rad: c.camber_rad,
                travel_m: state.travel_m(i),
            }
        }),
    }
}

/// Run `model` from `initial` under `driver` for `options.duration_s`: one [`Sample`] at the
/// start and one after every control period, until the end or until the driver says the run
/// is over ([`Driver::finished`]).
pub fn simulate(
    model: &VehicleModel,
    initial: &State,
    driver: &mut dyn Driver,
    options: &SimulationOptions,
) -> Result<Vec<Sample>, DynamicsError> {
    simulate_with(model, initial, driver, options, Hooks::default())
}

/// [`simulate`] with hooks: a progress callback and the exact compliance.
pub fn simulate_with(
    model: &VehicleModel,
    initial: &State,
    driver: &mut dyn Driver,
    options: &SimulationOptions,
    hooks: Hooks<'_>,
) -> Result<Vec<Sample>, DynamicsError> {
    model.validate()?;
    let sub = options.substeps()?;
    check(initial, 0.0)?;
    let Hooks {
        mut progress,
        exact,
        state: mut on_state,
    } = hooks;
    let mut settings = Settings::new(model, options.tyres, options.relaxation, exact);
    let h = options.step_s;
    let st = &model.steering;
    let column = ColumnStep::new(
        st.column_stiffness_n_m_per_rad,
        st.column_damping_n_m_s_per_rad,
        st.inertia_kg_m2,
        h,
    );
    // Reason: positive and bounded (checked by substeps).
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let n_periods = (options.duration_s / options.control_period_s).round() as usize;
    let mut out = Vec::with_capacity(n_periods + 1);
    let mut state = *initial;
    let mut previous_sw = initial.pinion_rad();
    let mut held = Controls::default();
    for k in 0..=n_periods {
        let t = k as f64 * options.control_period_s;
        // The accelerations at the sample under the controls held until now.
        let e = derivative(model, &state, &held, 0.0, t, &mut settings)?;
        let obs = observation(&state, &e, t);
        let controls = driver.controls(&obs);
        held = controls;
        out.push(sample(&state, &e, obs));
        if let Some(f) = on_state.as_deref_mut() {
            f(t, &state);
        }
        if k == n_periods {
            break;
        }
        if driver.finished() {
            // The run is over before its duration: done, for the progress callback too.
            if let Some(p) = progress.as_deref_mut() {
                p(1.0);
            }
            break;
        }
        if !controls.steering_wheel_rad.is_finite()
            || controls
                .drive_torque_n_m
                .iter()
                .chain(&controls.brake_torque_n_m)
                .any(|v| !v.is_finite())
        {
            return Err(DynamicsError::NonFinite {
                time_s: t,
                what: "the driver's controls",
            });
        }
        let sw_rate = if k == 0 {
            0.0
        } else {
            (controls.steering_wheel_rad - previous_sw) / options.control_period_s
        };
        previous_sw = controls.steering_wheel_rad;
        for j in 0..sub {
            let ts = t + j as f64 * h;
            state.x = column.step(&state.x, ts, |x, tt| {
                derivative(
                    model,
                    &State { x: *x },
                    &controls,
                    sw_rate,
                    tt,
                    &mut settings,
                )
                .map(|e| e.dx)
            })?;
            check(&state, ts + h)?;
        }
        if let Some(p) = progress.as_deref_mut() {
            p((k + 1) as f64 / n_periods as f64);
        }
    }
    Ok(out)
}

/// Total mechanical energy of the vehicle, J: the kinetic energy of the sprung body, the
/// unsprung point masses and the wheels' spin, plus the potential energy of gravity (zero at
/// the road), the springs, the stops, the anti-roll bars and the tyres' vertical springs.
/// Conserved by the equations when nothing dissipates (no damper, no slip forces, no column
/// damping, no drive or brake torque), with the steering wheel held at `steering_wheel_rad`
/// (rad): the steering's kinetic energy and the column's twist are counted too.
#[must_use]
pub fn energy(model: &VehicleModel, state: &State, steering_wheel_rad: f64) -> f64 {
    let rot = state.rotation();
    let v = state.velocity_m_per_s();
    let w = state.angular_velocity_rad_per_s();
    let z = state.x[ix::POS + 2];
    let g = model.gravity_m_per_s2;
    let inertia = nalgebra::Matrix3::from_fn(|r, c| model.sprung_inertia_kg_m2[r][c]);
    let mut e = 0.5 * model.sprung_mass_kg * v.norm_squared()
        + 0.5 * w.dot(&(inertia * w))
        + model.sprung_mass_kg * g * z;
    let st = &model.steering;
    e += 0.5 * st.inertia_kg_m2 * state.pinion_rate_rad_per_s().powi(2)
        + 0.5 * st.column_stiffness_n_m_per_rad * (steering_wheel_rad - state.pinion_rad()).powi(2);
    let mut link = [0.0; 4];
    for (i, c) in model.corners.iter().enumerate() {
        let k = &c.kinematics;
        let s = state.travel_m(i);
        let eval3 = |m: &[crate::maps::TravelMap; 3]| {
            let a = m.each_ref().map(|m| m.eval(s));
            (
                Vector3::new(a[0].0, a[1].0, a[2].0),
                Vector3::new(a[0].1, a[1].1, a[2].1),
            )
        };
        let (r, jw) = eval3(&k.wheel_centre_m);
        let (d, _) = eval3(&k.contact_from_centre_m);
        let vw = v + w.cross(&r) + jw * state.travel_rate_m_per_s(i);
        e += 0.5 * c.unsprung_mass_kg * vw.norm_squared();
        e += c.unsprung_mass_kg * g * (z + (rot * r).z);
        e += 0.5 * c.wheel.spin_inertia_kg_m2 * state.spin_rad_per_s(i).powi(2);
        let dl = c.spring.length_m.eval(s).0 - c.spring.length_m.eval(0.0).0;
        e += -c.spring.preload_n * dl + 0.5 * c.spring.rate_n_per_m * dl * dl;
        e += 0.5 * c.parallel_rate_n_per_m * s * s;
        e += c.bump_stop.force_and_energy(s).1 + c.rebound_stop.force_and_energy(s).1;
        let r_rigid = k.contact_from_centre_m[2].eval(0.0).0.abs();
        let pen = (c.wheel.free_radius_m - r_rigid) - (z + (rot * (r + d)).z);
        e += 0.5 * c.wheel.vertical_stiffness_n_per_m * pen.max(0.0).powi(2);
        link[i] = s;
    }
    for b in &model.bars {
        let u = [0, 1].map(|j| b.link_m[j].eval(link[b.corners[j]]).0);
        e += 0.5 * b.rate_n_per_m * (u[0] - u[1]).powi(2);
    }
    e
}
