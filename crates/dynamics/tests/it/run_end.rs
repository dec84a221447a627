//! A run that its driver ends early ([`Driver::finished`]): the constant-radius run stops
//! `AFTER_LIMIT_S` after its limit, and what it recorded is the start of the whole run's
//! record, with the same metrics (they read the record up to the limit only).

use kandc_dynamics::controls::{Controls, Driver, Observation};
use kandc_dynamics::manoeuvre::ConstantRadius;
use kandc_dynamics::manoeuvre::constant_radius::AFTER_LIMIT_S;
use kandc_dynamics::{Hooks, Manoeuvre, SimulationOptions, initial_state, simulate, simulate_with};

/// The same driver, never ending its run.
struct Whole<D: Driver>(D);

impl<D: Driver> Driver for Whole<D> {
    fn controls(&mut self, observation: &Observation) -> Controls {
        self.0.controls(observation)
    }
}

#[test]
fn the_constant_radius_run_ends_after_its_limit_with_the_whole_runs_metrics() {
    let model = crate::common::vehicle();
    let info = crate::convergence::info();
    // The study's quicker ramp: 0.5 m/s^2 after 3 s.
    let m = ConstantRadius {
        accel_m_per_s2: 0.5,
        settle_s: 3.0,
        ..ConstantRadius::default()
    };
    let manoeuvre = Manoeuvre::ConstantRadius(m);
    let mut runs = manoeuvre.runs(&info).unwrap();
    let mut run = runs.remove(0);
    let init = initial_state(&model, run.initial_speed_m_per_s).unwrap();
    let options = SimulationOptions {
        duration_s: run.duration_s,
        ..SimulationOptions::default()
    };
    let mut whole_driver = Whole(run.driver.clone());
    // The progress callback hears the end (1.0) when the driver ends the run early.
    let mut last_progress = 0.0;
    let mut progress = |f: f64| last_progress = f;
    let hooks = Hooks {
        progress: Some(&mut progress),
        ..Hooks::default()
    };
    let ended = simulate_with(&model, &init, &mut run.driver, &options, hooks).unwrap();
    assert!(
        (last_progress - 1.0).abs() < f64::EPSILON,
        "{last_progress}"
    );
    let whole = simulate(&model, &init, &mut whole_driver, &options).unwrap();
    let of = |h: &Vec<_>| manoeuvre.metrics(&info, std::slice::from_ref(h)).unwrap();
    let (a, b) = (of(&ended), of(&whole));
    assert_eq!(a, b);
    let kandc_dynamics::Metrics::ConstantRadius(c) = a else {
        panic!("constant-radius metrics");
    };
    let limit = c.limit_time_s.expect("the car reaches its limit");
    // The record ends AFTER_LIMIT_S after the limit (at a control sample: 10 ms), well
    // before the run's duration, and is the start of the whole record, sample for sample.
    let end = ended.last().unwrap().observation.time_s;
    assert!(
        (end - (limit + AFTER_LIMIT_S)).abs() < 1e-9,
        "{end} against {limit}"
    );
    assert!(end < run.duration_s - 1.0, "{end} of {}", run.duration_s);
    assert_eq!(ended[..], whole[..ended.len()]);
}
