//! Benchmarks of kandc-study on the reference vehicle: one evaluation of the bushing
//! optimisation objective (both axles' K&C coefficients with five scaled stiffnesses, the
//! handling parameters and f1...f6; target well under 1 ms), the handling part alone, the
//! sensitivity table of all 48 stiffnesses, and one small optimisation run.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use kandc_moea::{Control, Problem};
use kandc_study::optimisation::{OptimisationSettings, optimise};
use kandc_study::problem::{BushingProblem, DEFAULT_LOWER_BOUND, DEFAULT_UPPER_BOUND};
use kandc_study::sensitivity::sensitivity;
use kandc_vehicle::{KcModel, vehicle_chain};

const SEDAN: &str = include_str!("../../fixtures/vehicles/sedan.toml");

fn bench_objective(c: &mut Criterion) {
    let chain = vehicle_chain(SEDAN).expect("reference vehicle");
    let original = chain
        .objectives(&chain.design_scales())
        .expect("objectives");
    let vars = vec![0, 9, 20, 30, 45];
    let problem = BushingProblem::new(
        &chain,
        vars,
        DEFAULT_LOWER_BOUND,
        DEFAULT_UPPER_BOUND,
        original,
    );
    let x = [1.3, 0.5, 0.2, 1.8, 0.9];
    c.bench_function("study/objective_evaluation", |b| {
        let (mut f, mut g) = ([0.0; 6], [0.0; 2]);
        b.iter(|| {
            problem.evaluate(black_box(&x), &mut f, &mut g);
            black_box(f[0])
        });
    });
    let kc = chain
        .model
        .coefficients(&chain.design_scales())
        .expect("coefficients");
    c.bench_function("study/handling_part_of_evaluation", |b| {
        b.iter(|| black_box(chain.objectives_of_kc(black_box(&kc))));
    });
}

fn bench_sensitivity(c: &mut Criterion) {
    let chain = vehicle_chain(SEDAN).expect("reference vehicle");
    let mut group = c.benchmark_group("study");
    group.sample_size(10);
    group.bench_function("sensitivity/n_stiffness=48", |b| {
        b.iter(|| black_box(sensitivity(&chain)));
    });
    let settings = OptimisationSettings::small();
    group.bench_function("optimisation/pop=40,gens=20", |b| {
        b.iter(|| {
            black_box(optimise(
                &chain,
                &[0, 9, 20, 30, 45],
                &settings,
                &mut |_| Control::Continue,
            ))
        });
    });
    group.finish();
}

criterion_group!(benches, bench_objective, bench_sensitivity);
criterion_main!(benches);
