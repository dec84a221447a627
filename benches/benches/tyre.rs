//! Benchmarks of kandc-tyre: one combined-slip evaluation of the Generic PAC2002 tyre (it has
//! every combined-slip, Mx and My coefficient, so nothing is skipped), in full and of `Fx`,
//! `Fy`, `Mz` only; `Fx`, `Fy`, `Mz` of the reference vehicle's inline tyre (lateral and
//! longitudinal curves only, no combined-slip or aligning-torque terms), the tyre its
//! full-vehicle simulation evaluates; and parsing a `.tir`.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use kandc_tyre::{SlipInput, parse_tir};

const GENERIC: &str = include_str!("../../fixtures/tyres/Generic_Pac02Tire.tir");
const SEDAN: &str = include_str!("../../fixtures/tyres/Sedan_Pac02Tire.tir");
const SEDAN_VEHICLE: &str = include_str!("../../fixtures/vehicles/sedan.toml");

fn bench_evaluate(c: &mut Criterion) {
    let tyre = parse_tir(GENERIC).expect("the fixture parses").tyre;
    let input = SlipInput {
        fz_n: 30_000.0,
        slip_ratio: 0.04,
        slip_angle_rad: 0.05,
        camber_rad: 0.01,
        speed_m_per_s: 16.7,
    };
    c.bench_function("tyre/combined_slip_evaluate", |b| {
        b.iter(|| black_box(black_box(&tyre).evaluate(black_box(&input))));
    });
    c.bench_function("tyre/combined_slip_fx_fy_mz", |b| {
        b.iter(|| black_box(black_box(&tyre).evaluate_planar(black_box(&input))));
    });
    let vehicle = kandc_vehicle::parse_vehicle(SEDAN_VEHICLE).expect("the vehicle parses");
    let lateral = vehicle
        .tyres
        .lateral_tyre(kandc_vehicle::Axle::Front)
        .expect("the inline tyre");
    let inline = kandc_vehicle::dynamics_input::complete_inline_tyre(lateral.tyre);
    let inline_input = SlipInput {
        fz_n: 4000.0,
        ..input
    };
    c.bench_function("tyre/combined_slip_fx_fy_mz_inline_tyre", |b| {
        b.iter(|| black_box(black_box(&inline).evaluate_planar(black_box(&inline_input))));
    });
    c.bench_function("tyre/cornering_stiffness", |b| {
        b.iter(|| black_box(black_box(&tyre).cornering_stiffness(black_box(30_000.0), 0.0)));
    });
}

fn bench_parse(c: &mut Criterion) {
    c.bench_function("tyre/parse_generic_tir", |b| {
        b.iter(|| black_box(parse_tir(black_box(GENERIC))));
    });
    c.bench_function("tyre/parse_sedan_tir", |b| {
        b.iter(|| black_box(parse_tir(black_box(SEDAN))));
    });
}

criterion_group!(benches, bench_evaluate, bench_parse);
criterion_main!(benches);
