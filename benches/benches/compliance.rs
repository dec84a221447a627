//! Benchmarks of kandc-compliance: one load case on the double wishbone and on the
//! multi-link, a +-3000 N sweep, all K&C coefficients of both axles, their derivatives, the
//! wheel-centre compliance, and the dense factorisations at the solver's real sizes (the
//! Newton step's KKT matrix, the K&C evaluation's reduced stiffness) with nalgebra and with
//! faer.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use faer::Mat;
use kandc_compliance::coefficients::AxleModel;
use kandc_compliance::curves::{LoadKind, LoadMode, range_values, solve_load_case, sweep};
use kandc_compliance::solver::SolverSettings;
use kandc_compliance::suspension::{Joints, Layout, SuspensionModel};
use kandc_vehicle::suspension::{axle_model, suspension_input};
use kandc_vehicle::{Axle, ResolvedVehicle, parse_vehicle};
use nalgebra::DMatrix;

const SEDAN: &str = include_str!("../../fixtures/vehicles/sedan.toml");

fn sedan() -> ResolvedVehicle {
    parse_vehicle(SEDAN)
        .expect("sedan parses")
        .resolve()
        .expect("sedan resolves")
}

fn bench(c: &mut Criterion) {
    let v = sedan();
    let settings = SolverSettings::default();
    for (axle, name) in [(Axle::Front, "double_wishbone"), (Axle::Rear, "multi_link")] {
        for (layout, lname) in [(Layout::Corner, "corner"), (Layout::Axle, "axle")] {
            let m = SuspensionModel::build(
                axle.key(),
                &suspension_input(&v, axle),
                layout,
                Joints::Bushings,
            )
            .expect("builds");
            c.bench_function(&format!("load_case/{name}/{lname}/lateral_3000n"), |b| {
                b.iter(|| {
                    solve_load_case(
                        black_box(&m),
                        LoadKind::Lateral,
                        LoadMode::Parallel,
                        3000.0,
                        &m.design,
                        &settings,
                    )
                    .expect("converges")
                });
            });
        }
    }
    let values = range_values(-3000.0, 3000.0, 250.0).expect("range");
    let front = SuspensionModel::build(
        "front",
        &suspension_input(&v, Axle::Front),
        Layout::Axle,
        Joints::Bushings,
    )
    .expect("builds");
    c.bench_function("sweep/double_wishbone/axle/25_points", |b| {
        b.iter(|| {
            sweep(
                black_box(&front),
                LoadKind::Lateral,
                LoadMode::Parallel,
                &values,
                &settings,
            )
            .expect("converges")
        });
    });
    let models = [
        axle_model(&v, Axle::Front).expect("front"),
        axle_model(&v, Axle::Rear).expect("rear"),
    ];
    c.bench_function("coefficients/both_axles", |b| {
        b.iter(|| {
            for m in &models {
                black_box(m.coefficients(&m.unit_scales()).expect("coefficients"));
            }
        });
    });
    c.bench_function("coefficient_derivatives/both_axles", |b| {
        b.iter(|| {
            for m in &models {
                black_box(
                    m.coefficient_derivatives(&m.unit_scales())
                        .expect("derivatives"),
                );
            }
        });
    });
    c.bench_function("wheel_centre_compliance/front", |b| {
        b.iter(|| {
            black_box(
                models[0]
                    .wheel_centre_compliance(&models[0].unit_scales())
                    .expect("compliance"),
            )
        });
    });
    linear_solvers(c, &front, &models[0]);
}

/// The dense factorisations the solver could use, at the real sizes: the Newton step's KKT
/// matrix of the front axle (indefinite: LU) and the K&C evaluation's reduced stiffness of
/// the front axle (symmetric positive definite: Cholesky, or LU), by nalgebra and by faer.
fn linear_solvers(c: &mut Criterion, front: &SuspensionModel, model: &AxleModel) {
    let to_faer = |a: &DMatrix<f64>| Mat::from_fn(a.nrows(), a.ncols(), |i, j| a[(i, j)]);
    let (kkt, _) = front.design_kkt();
    let n = kkt.nrows();
    c.bench_function(&format!("lu/nalgebra/n={n}"), |b| {
        b.iter(|| black_box(black_box(&kkt).clone().lu()));
    });
    let kkt_faer = to_faer(&kkt);
    c.bench_function(&format!("lu/faer/n={n}"), |b| {
        b.iter(|| black_box(black_box(&kkt_faer).partial_piv_lu()));
    });
    let h = model
        .reduced_stiffness(&model.unit_scales())
        .expect("reduced stiffness");
    let r = h.nrows();
    c.bench_function(&format!("cholesky/nalgebra/n={r}"), |b| {
        b.iter(|| black_box(black_box(&h).clone().cholesky().expect("positive definite")));
    });
    let h_faer = to_faer(&h);
    c.bench_function(&format!("cholesky/faer/n={r}"), |b| {
        b.iter(|| {
            black_box(
                black_box(&h_faer)
                    .llt(faer::Side::Lower)
                    .expect("positive definite"),
            )
        });
    });
    c.bench_function(&format!("lu/nalgebra/n={r}"), |b| {
        b.iter(|| black_box(black_box(&h).clone().lu()));
    });
    c.bench_function(&format!("lu/faer/n={r}"), |b| {
        b.iter(|| black_box(black_box(&h_faer).partial_piv_lu()));
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
