//! Benchmarks of kandc-handling3dof: the frequency response on 300 frequencies, the six
//! objectives (the study's inner loop), one swept-sine simulation with its H1 estimate.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use kandc_handling3dof::estimate::h1_estimate;
use kandc_handling3dof::example::example_sedan;
use kandc_handling3dof::frf::linspace;
use kandc_handling3dof::sim::{SweepSettings, simulate_sweep};
use kandc_handling3dof::{StateSpace, frequency_response, objectives};

fn bench(c: &mut Criterion) {
    let mut p = example_sedan();
    // Realistic K&C so that the yaw-rate peak is interior (the stationary-point search runs).
    p.front.kc.lateral_compliance_steer_rad_per_n = -1.5e-6;
    p.front.kc.roll_steer = -0.08;
    p.rear.kc.roll_steer = 0.05;
    let freqs = linspace(0.01, 3.0, 300);
    c.bench_function("handling/frf/n_freq=300", |b| {
        b.iter(|| frequency_response(black_box(&p), black_box(&freqs)).unwrap());
    });
    c.bench_function("handling/objectives", |b| {
        b.iter(|| objectives(black_box(&p)).unwrap());
    });
    let ss = StateSpace::new(&p).unwrap();
    let s = SweepSettings::default();
    c.bench_function("handling/sweep/simulate+h1/n_samples=28201", |b| {
        b.iter(|| {
            let rec = simulate_sweep(black_box(&ss), &s).unwrap();
            h1_estimate(&rec, s.segment_len, 0.1, 3.0).unwrap()
        });
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
