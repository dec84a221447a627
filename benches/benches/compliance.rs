//! Benchmarks of kandc-compliance: one load case on the double wishbone and on the
//! multi-link, a +-3000 N sweep, all K&C coefficients of both axles, their derivatives, and the
//! dense LU of the design KKT matrix with nalgebra and with faer.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use kandc_compliance::coefficients::{LinearSolver, lu_factorise};
use kandc_compliance::curves::{LoadKind, LoadMode, range_values, solve_load_case, sweep};
use kandc_compliance::solver::SolverSettings;
use kandc_compliance::suspension::{Joints, Layout, SuspensionModel};
use kandc_vehicle::suspension::{axle_model, suspension_input};
use kandc_vehicle::{Axle, ResolvedVehicle, parse_vehicle};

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
    for (solver, sname) in [
        (LinearSolver::Nalgebra, "nalgebra"),
        (LinearSolver::Faer, "faer"),
    ] {
        c.bench_function(&format!("coefficients/both_axles/{sname}"), |b| {
            b.iter(|| {
                for m in &models {
                    black_box(
                        m.coefficients(&m.unit_scales(), solver)
                            .expect("coefficients"),
                    );
                }
            });
        });
        c.bench_function(
            &format!("coefficient_derivatives/both_axles/{sname}"),
            |b| {
                b.iter(|| {
                    for m in &models {
                        black_box(
                            m.coefficient_derivatives(&m.unit_scales(), solver)
                                .expect("derivatives"),
                        );
                    }
                });
            },
        );
    }
    let kkt = models[0].design_kkt(&models[0].unit_scales());
    let n = kkt.nrows();
    for (solver, sname) in [
        (LinearSolver::Nalgebra, "nalgebra"),
        (LinearSolver::Faer, "faer"),
    ] {
        c.bench_function(&format!("lu/{sname}/n={n}"), |b| {
            b.iter(|| lu_factorise(black_box(&kkt), solver).expect("regular"));
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
