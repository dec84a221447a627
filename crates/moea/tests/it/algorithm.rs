//! Whole runs: quality on ZDT, reproducibility across thread counts, constraints, senses,
//! termination and observers.

use kandc_moea::problems::{Dtlz2, Zdt, ZdtKind};
use kandc_moea::{
    Algorithm, Config, Control, Error, Nsga3Options, Outcome, Problem, Sense, Snapshot, Stall,
    StopReason, Termination, hypervolume, optimize, optimize_observed,
};

fn config(pop: usize, gens: usize, seed: u64) -> Config {
    Config {
        population_size: pop,
        termination: Termination {
            max_generations: Some(gens),
            ..Termination::default()
        },
        seed,
        ..Config::default()
    }
}

fn hv2(out: &Outcome) -> f64 {
    hypervolume(&out.front_min_objectives(), 2, &[1.1, 1.1]).unwrap()
}

/// Hypervolume of the true front with reference (1.1, 1.1), from the closed form of the front
/// `f2 = h(f1)`: HV = `int_0^1` (1.1 - f2(f1)) df1 + 0.1 * 1.1 (the strip f1 in [1, 1.1]).
/// ZDT1: int (0.1 + sqrt f1) = 0.1 + 2/3; ZDT2: int (0.1 + f1^2) = 0.1 + 1/3.
const ZDT1_TRUE_HV: f64 = 0.1 + 2.0 / 3.0 + 0.11;
const ZDT2_TRUE_HV: f64 = 0.1 + 1.0 / 3.0 + 0.11;

#[test]
fn zdt1_reaches_the_true_front_hypervolume_at_the_reference_budget() {
    // Pop 100 x 250 generations (25 000 evaluations). A front of 100 points cannot reach the
    // continuous front's value; the best 100-point set is within about 0.5 % of it.
    let out = optimize(&Zdt::new(ZdtKind::Zdt1), &config(100, 250, 1)).unwrap();
    let hv = hv2(&out);
    assert!(
        hv > 0.99 * ZDT1_TRUE_HV && hv < ZDT1_TRUE_HV,
        "hv {hv} vs {ZDT1_TRUE_HV}"
    );
    assert_eq!(out.evaluations, 25_000);
    assert_eq!(out.front.len(), 100);
}

#[test]
fn zdt2_at_the_reference_budget_is_within_two_per_cent() {
    let out = optimize(&Zdt::new(ZdtKind::Zdt2), &config(100, 250, 3)).unwrap();
    let hv = hv2(&out);
    assert!(
        hv > 0.98 * ZDT2_TRUE_HV && hv < ZDT2_TRUE_HV,
        "hv {hv} vs {ZDT2_TRUE_HV}"
    );
}

#[test]
fn nsga3_converges_to_the_dtlz2_sphere() {
    let cfg = Config {
        algorithm: Algorithm::Nsga3(Nsga3Options::default()),
        ..config(92, 250, 2)
    };
    let out = optimize(&Dtlz2::new(3), &cfg).unwrap();
    assert_eq!(out.reference_directions.len() / 3, 91); // p = 12
    // On the front sum f_i^2 = 1 (radius 1 + g >= 1).
    let radii: Vec<f64> = out
        .front
        .iter()
        .map(|&i| {
            out.population
                .objectives(i)
                .iter()
                .map(|v| v * v)
                .sum::<f64>()
                .sqrt()
        })
        .collect();
    let mean = radii.iter().sum::<f64>() / radii.len() as f64;
    assert!(
        radii.iter().all(|&r| (1.0 - 1e-12..1.1).contains(&r)),
        "{radii:?}"
    );
    assert!(mean < 1.01, "mean radius {mean}");
    // Analytic HV of the octant of the unit sphere, ref 1.1: 1.1^3 - pi/6 = 0.8074.
    let hv = hypervolume(&out.front_min_objectives(), 3, &[1.1; 3]).unwrap();
    let exact = 1.331 - std::f64::consts::PI / 6.0;
    assert!(hv > 0.85 * exact && hv < exact, "hv {hv} vs {exact}");
}

fn run_in_pool(threads: usize, problem: &impl Problem, cfg: &Config) -> String {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| format!("{:?}", optimize(problem, cfg).unwrap()))
}

#[test]
fn results_are_bit_identical_for_one_and_four_threads() {
    let cfg = Config {
        keep_history: true,
        ..config(40, 20, 7)
    };
    let zdt = Zdt::new(ZdtKind::Zdt3);
    assert_eq!(run_in_pool(1, &zdt, &cfg), run_in_pool(4, &zdt, &cfg));
    let cfg3 = Config {
        algorithm: Algorithm::Nsga3(Nsga3Options::default()),
        ..config(56, 20, 7)
    };
    let d = Dtlz2::new(4);
    assert_eq!(run_in_pool(1, &d, &cfg3), run_in_pool(4, &d, &cfg3));
    // A different seed gives a different run (the comparison above is not vacuous).
    assert_ne!(
        run_in_pool(1, &zdt, &cfg),
        run_in_pool(
            1,
            &zdt,
            &Config {
                seed: 8,
                ..cfg.clone()
            }
        )
    );
}

/// Minimise f1 = x, maximise f2 = 1 + y... written so that the answer is known: f2 = 2 - y is
/// maximised (y small), subject to x + y >= 1 (g = 1 - x - y <= 0). Pareto set: y = 1 - x, so
/// f2 = 1 + x = 1 + f1 on the front, reported in its own (maximised) sense.
struct Constrained;

impl Problem for Constrained {
    fn n_vars(&self) -> usize {
        2
    }
    fn n_objectives(&self) -> usize {
        2
    }
    fn n_constraints(&self) -> usize {
        1
    }
    fn bounds(&self) -> Vec<(f64, f64)> {
        vec![(0.0, 1.0), (0.0, 1.0)]
    }
    fn senses(&self) -> Vec<Sense> {
        vec![Sense::Minimize, Sense::Maximize]
    }
    fn evaluate(&self, x: &[f64], f: &mut [f64], g: &mut [f64]) {
        f[0] = x[0];
        f[1] = 2.0 - x[1];
        g[0] = 1.0 - x[0] - x[1];
    }
}

#[test]
fn constrained_front_with_a_maximised_objective() {
    for algorithm in [
        Algorithm::default(),
        Algorithm::Nsga3(Nsga3Options::default()),
    ] {
        let out = optimize(
            &Constrained,
            &Config {
                algorithm,
                ..config(40, 150, 4)
            },
        )
        .unwrap();
        assert!(out.front.len() > 10);
        let (mut worst, mut sum): (f64, f64) = (0.0, 0.0);
        for &i in &out.front {
            let (x, f) = (out.population.x(i), out.population.objectives(i));
            assert!(out.population.is_feasible(i));
            assert!(x[0] + x[1] >= 1.0 - 1e-12);
            worst = worst.max((1.0 + f[0]) - f[1]);
            sum += (1.0 + f[0]) - f[1];
            assert!(out.population.min_objectives(i)[1].to_bits() == (-f[1]).to_bits());
        }
        // Distance below the true front f2 = 1 + f1 (reported in the maximised sense).
        let mean = sum / out.front.len() as f64;
        assert!(
            worst < 0.05 && mean < 0.01,
            "gap: worst {worst}, mean {mean}"
        );
    }
}

#[test]
fn observer_sees_every_generation_and_can_stop() {
    let mut seen = Vec::new();
    let mut obs = |s: &Snapshot<'_>| {
        seen.push((s.generation, s.evaluations, s.front.len()));
        assert!(s.front.iter().all(|&i| s.population.rank(i) == 0));
        if s.generation == 5 {
            Control::Stop
        } else {
            Control::Continue
        }
    };
    let out = optimize_observed(&Zdt::new(ZdtKind::Zdt1), &config(20, 100, 0), &mut obs).unwrap();
    assert_eq!(out.stop_reason, StopReason::Observer);
    assert_eq!(out.generation, 5);
    assert_eq!(out.evaluations, 120);
    assert_eq!(
        seen.iter().map(|s| s.0).collect::<Vec<_>>(),
        vec![0, 1, 2, 3, 4, 5]
    );
    assert_eq!(seen[0].1, 20);
}

#[test]
fn evaluation_budget_is_met_exactly_and_history_is_kept() {
    let cfg = Config {
        termination: Termination {
            max_evaluations: Some(1050),
            ..Termination::default()
        },
        keep_history: true,
        ..config(100, 1, 0)
    };
    let cfg = Config {
        termination: Termination {
            max_generations: None,
            ..cfg.termination
        },
        ..cfg
    };
    let out = optimize(&Zdt::new(ZdtKind::Zdt1), &cfg).unwrap();
    assert_eq!(out.evaluations, 1050);
    assert_eq!(out.stop_reason, StopReason::MaxEvaluations);
    assert_eq!(out.history.len(), 11);
    assert_eq!(out.history[10].evaluations, 1050);
    assert_eq!(out.history.last().unwrap().population, out.population);
}

#[test]
fn stall_criterion_stops_a_converged_run() {
    let cfg = Config {
        termination: Termination {
            max_generations: Some(5000),
            stall: Some(Stall {
                generations: 30,
                tolerance: 1e-4,
            }),
            ..Termination::default()
        },
        ..config(40, 1, 0)
    };
    let out = optimize(&Zdt::new(ZdtKind::Zdt2), &cfg).unwrap();
    assert_eq!(out.stop_reason, StopReason::Stalled);
    assert!(out.generation < 5000);
    // Stalled near the front, not at the start.
    assert!(hv2(&out) > 0.95 * ZDT2_TRUE_HV, "{}", hv2(&out));
}

struct Nan;
impl Problem for Nan {
    fn n_vars(&self) -> usize {
        1
    }
    fn n_objectives(&self) -> usize {
        2
    }
    fn bounds(&self) -> Vec<(f64, f64)> {
        vec![(0.0, 1.0)]
    }
    fn evaluate(&self, x: &[f64], f: &mut [f64], _g: &mut [f64]) {
        f[0] = x[0];
        f[1] = if x[0] > 0.5 { f64::NAN } else { 1.0 - x[0] };
    }
}

#[test]
fn bad_settings_and_values_are_typed_errors() {
    let zdt = Zdt::new(ZdtKind::Zdt1);
    assert!(matches!(
        optimize(&zdt, &config(1, 10, 0)),
        Err(Error::PopulationTooSmall {
            population_size: 1,
            ..
        })
    ));
    let none = Config {
        termination: Termination::default(),
        ..config(10, 1, 0)
    };
    assert_eq!(optimize(&zdt, &none).unwrap_err(), Error::NoTermination);
    let bad_eta = Config {
        crossover: kandc_moea::Sbx {
            eta: -1.0,
            ..Default::default()
        },
        ..config(10, 5, 0)
    };
    assert!(matches!(
        optimize(&zdt, &bad_eta),
        Err(Error::InvalidParameter {
            name: "crossover.eta",
            ..
        })
    ));
    assert!(matches!(
        optimize(&Nan, &config(20, 5, 0)),
        Err(Error::NonFiniteObjective { objective: 1, .. })
    ));
    let one_obj = Config {
        algorithm: Algorithm::Nsga3(Nsga3Options::default()),
        ..config(10, 5, 0)
    };
    let zdt_bad = Zdt {
        kind: ZdtKind::Zdt1,
        n_vars: 0,
    };
    assert_eq!(
        optimize(&zdt_bad, &one_obj).unwrap_err(),
        Error::NoVariables
    );
    // The size limits, refused before anything is allocated: population, generations and
    // the evaluation budget (10 000 x 1 000 = 10^7 is the largest; one generation more is not).
    let refused = |c: &Config| match optimize(&zdt, c) {
        Err(Error::InvalidParameter { name, .. }) => name,
        other => panic!("{other:?}"),
    };
    assert_eq!(
        refused(&config(kandc_moea::MAX_POPULATION_SIZE + 1, 1, 0)),
        "population_size"
    );
    assert_eq!(
        refused(&config(10, kandc_moea::MAX_GENERATIONS + 1, 0)),
        "termination.max_generations"
    );
    assert_eq!(refused(&config(10_000, 1_001, 0)), "termination");
    let evals = Config {
        termination: Termination {
            max_evaluations: Some(kandc_moea::MAX_EVALUATIONS + 1),
            ..Termination::default()
        },
        ..config(10, 1, 0)
    };
    assert_eq!(refused(&evals), "termination");
    assert!(config(10_000, 1_000, 0).validate().is_ok());
}
