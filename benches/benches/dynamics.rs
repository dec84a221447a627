//! The full-vehicle model: a 10 s run of the reference sedan (K&C maps, PAC2002 tyres with
//! relaxation, 5 ms steps, 10 ms control period) under a 0.5 Hz sine steer at 100 km/h;
//! the same with the exact compliance; and the set of the five standard manoeuvres (step,
//! swept sine, constant radius, lane change, slowly increasing steer with the sine-with-dwell
//! series) on one vehicle, with the study's settings
//! (`kandc_study::full_vehicle_set::FullVehicleSettings::study`): the manoeuvres and the
//! series' runs concurrently on rayon's pool, each run only as long as its metrics read
//! (`kandc_study::full_vehicle::FullVehicle::metrics`; `RAYON_NUM_THREADS=1` for one thread).

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use kandc_dynamics::controls::{Controls, Driver, Observation};
use kandc_dynamics::{SimulationOptions, initial_state, simulate};

struct Sine;
impl Driver for Sine {
    fn controls(&mut self, o: &Observation) -> Controls {
        Controls {
            steering_wheel_rad: 0.05 * (std::f64::consts::PI * o.time_s).sin(),
            ..Controls::default()
        }
    }
}

fn bench(c: &mut Criterion) {
    let text = include_str!("../../fixtures/vehicles/sedan.toml");
    let r = kandc_vehicle::resolve_vehicle(text).expect("sedan resolves");
    let model = kandc_vehicle::dynamics_input::dynamics_model(&r).expect("model");
    let st = initial_state(&model, r.test_speed_m_per_s).expect("equilibrium");
    let options = SimulationOptions::default();
    c.bench_function("dynamics 10 s sine steer", |b| {
        b.iter(|| simulate(black_box(&model), &st, &mut Sine, &options).expect("runs"));
    });
    let short = SimulationOptions {
        duration_s: 0.5,
        ..options
    };
    c.bench_function("dynamics 0.5 s sine steer, exact compliance", |b| {
        b.iter(|| {
            let mut exact = kandc_vehicle::dynamics_exact::ExactAxles::new(&r).expect("axles");
            let hooks = kandc_dynamics::Hooks {
                exact: Some(&mut exact),
                ..kandc_dynamics::Hooks::default()
            };
            kandc_dynamics::simulate_with(black_box(&model), &st, &mut Sine, &short, hooks)
                .expect("runs")
        });
    });
    let car = kandc_study::full_vehicle::FullVehicle::of(&r).expect("car");
    let set = kandc_study::full_vehicle_set::FullVehicleSettings::study();
    c.bench_function("dynamics five manoeuvres, study settings", |b| {
        b.iter(|| kandc_study::full_vehicle_set::run_car_with(black_box(&car), &set));
    });
    c.bench_function("dynamics model build", |b| {
        b.iter(|| kandc_vehicle::dynamics_input::dynamics_model(black_box(&r)).expect("model"));
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = bench
}
criterion_main!(benches);
