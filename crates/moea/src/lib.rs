//! Multi-objective evolutionary optimisation: NSGA-II and NSGA-III with hypervolume and IGD
//! indicators and the ZDT and DTLZ2 test problems.
//!
//! # Purpose
//!
//! The optimiser behind the bushing study of Gao & Wu (2021, eqs 80-85): NSGA-II as Deb et al.
//! (2002) define it (fast non-dominated sorting, crowding distance, binary tournament on rank and
//! crowding, SBX crossover and polynomial mutation with variable bounds, elitist (mu + lambda)
//! survival, constraint domination after Deb 2000), and NSGA-III (Deb & Jain 2014) on the same
//! operators for many objectives. Populations are evaluated in parallel with rayon; a run is
//! bit-for-bit reproducible for a seed whatever the number of threads.
//!
//! # Conventions
//!
//! - Objectives are minimised or maximised per [`Sense`]; every result ([`Population::objectives`],
//!   [`Outcome::front_objectives`]) is in the objective's own sense. Internally maximised
//!   objectives are negated ([`Population::min_objectives`]); the indicators
//!   ([`hypervolume()`], [`igd`]) take minimised objectives.
//! - Constraints: `g_j(x) <= 0` is feasible; the violation is `sum_j max(0, g_j)`.
//! - Storage is flat and row-major (`x[i * n_vars + k]`). The crate is unit-free: it sees numbers.
//! - Generation 0 is the initial population, which counts as the first generation of the budget.
//!
//! # Example
//!
//! A two-objective problem in a few lines (Schaffer's problem, front `f2 = (sqrt(f1) - 2)^2` for
//! `x` in [0, 2]), with the second objective maximised after negation for the sake of the example:
//!
//! ```
//! use kandc_moea::{optimize, Config, Problem, Sense, Termination};
//!
//! struct Schaffer;
//! impl Problem for Schaffer {
//!     fn n_vars(&self) -> usize { 1 }
//!     fn n_objectives(&self) -> usize { 2 }
//!     fn bounds(&self) -> Vec<(f64, f64)> { vec![(-5.0, 5.0)] }
//!     fn senses(&self) -> Vec<Sense> { vec![Sense::Minimize, Sense::Maximize] }
//!     fn evaluate(&self, x: &[f64], f: &mut [f64], _g: &mut [f64]) {
//!         f[0] = x[0] * x[0];
//!         f[1] = -(x[0] - 2.0) * (x[0] - 2.0); // maximised: reported as this (negative) value
//!     }
//! }
//!
//! let config = Config {
//!     population_size: 40,
//!     termination: Termination { max_generations: Some(60), ..Termination::default() },
//!     seed: 1,
//!     ..Config::default()
//! };
//! let outcome = optimize(&Schaffer, &config).unwrap();
//! assert_eq!(outcome.evaluations, 40 * 60);
//! for &i in &outcome.front {
//!     let (x, f) = (outcome.population.x(i)[0], outcome.population.objectives(i));
//!     assert!((-0.01..=2.01).contains(&x)); // the Pareto set is [0, 2]
//!     // For x in [0, 2] this holds to rounding; a member just below 0 (which a finite
//!     // population may keep for want of x = 0) lies (|x| + 2)^2 - (|x| - 2)^2 = 8|x| off it.
//!     let off = 8.0 * (-x).max(0.0);
//!     approx::assert_abs_diff_eq!(f[1], -(f[0].sqrt() - 2.0).powi(2), epsilon = 1e-9 + off);
//! }
//! ```
//!
//! # What it does not do
//!
//! No IO and no printing (the `kandc moea` command writes the CSV files); no integer or
//! permutation variables; no equality constraints (write `|h(x)| - eps <= 0`); no surrogate
//! models; no asynchronous evaluation (a generation is evaluated as a batch). Results depend on the
//! problem's `evaluate` being a pure function of `x`.
//!
//! # References
//!
//! - K. Deb, A. Pratap, S. Agarwal, T. Meyarivan (2002). A fast and elitist multiobjective genetic
//!   algorithm: NSGA-II. IEEE Trans. Evol. Comput. 6(2), 182-197.
//! - K. Deb (2000). An efficient constraint handling method for genetic algorithms. Comput.
//!   Methods Appl. Mech. Eng. 186, 311-338.
//! - K. Deb, R. B. Agrawal (1995). Simulated binary crossover for continuous search space.
//!   Complex Systems 9, 115-148.
//! - K. Deb, M. Goyal (1996). A combined genetic adaptive search (`GeneAS`) for engineering design.
//!   Computer Science and Informatics 26(4), 30-45 (polynomial mutation).
//! - K. Deb, H. Jain (2014). An evolutionary many-objective optimization algorithm using
//!   reference-point-based nondominated sorting approach, part I. IEEE Trans. Evol. Comput. 18(4),
//!   577-601; H. Jain, K. Deb (2014), part II (constraints), 602-622.
//! - I. Das, J. E. Dennis (1998). Normal-boundary intersection. SIAM J. Optim. 8(3), 631-657.
//! - M. T. Jensen (2003). Reducing the run-time complexity of multiobjective EAs: the NSGA-II and
//!   other algorithms. IEEE Trans. Evol. Comput. 7(5), 503-515.
//! - X. Zhang, Y. Tian, R. Cheng, Y. Jin (2015). An efficient approach to nondominated sorting for
//!   evolutionary multiobjective optimization (ENS). IEEE Trans. Evol. Comput. 19(2), 201-213.
//! - J. Moreno, D. Rodriguez, A. J. Nebro, J. A. Lozano (2021). Merge nondominated sorting
//!   algorithm for many-objective optimization. IEEE Trans. Cybern. 51(12), 6154-6164
//!   (arXiv:1809.06106, 2018; bit-set dominance sets).
//! - S. Kukkonen, K. Deb (2006). Improved pruning of non-dominated solutions based on crowding
//!   distance for bi-objective optimization problems. IEEE CEC 2006, 1179-1186 (iterative
//!   truncation).
//! - K. Deb, NSGA-II C code, revision 1.1.6 (Kanpur Genetic Algorithms Laboratory): the bounded
//!   SBX and polynomial mutation.
//! - L. Devroye (1986). Non-Uniform Random Variate Generation. Springer, section X.2 (geometric
//!   variates by inversion: the mutation's skipping).
//! - L. While, L. Bradstreet, L. Barone (2012). A fast way of calculating exact hypervolumes
//!   (WFG). IEEE Trans. Evol. Comput. 16(1), 86-95.
//! - E. Zitzler, K. Deb, L. Thiele (2000). Comparison of multiobjective evolutionary algorithms:
//!   empirical results (ZDT). Evol. Comput. 8(2), 173-195.
//! - K. Deb, L. Thiele, M. Laumanns, E. Zitzler (2005). Scalable test problems for evolutionary
//!   multiobjective optimization (DTLZ). In: Evolutionary Multiobjective Optimization, Springer.
//! - J. Blank, K. Deb (2020). pymoo: multi-objective optimization in Python. IEEE Access 8.
//! - Gao, Wu (2021). Handling stability optimisation with K&C characteristics, eqs 80-85.

mod config;
mod crowding;
mod error;
pub mod hypervolume;
mod igd;
mod keysort;
mod nsga3;
mod observer;
pub mod operators;
mod population;
mod problem;
pub mod problems;
pub mod reference_directions;
mod run;
pub mod sort;
mod stall;
mod truncation;

pub use config::{
    Algorithm, Config, MAX_EVALUATIONS, MAX_GENERATIONS, MAX_POPULATION_SIZE, Nsga2Options,
    Nsga3Options, Stall, Termination, Truncation,
};
pub use crowding::{CrowdingDistance, crowding_distance};
pub use error::Error;
pub use hypervolume::{
    HypervolumeEstimate, hypervolume, hypervolume_auto, hypervolume_monte_carlo,
};
pub use igd::igd;
pub use observer::{Control, Generation, NoObserver, Observer, Outcome, Snapshot, StopReason};
pub use operators::{MutationBounding, PolynomialMutation, Sbx};
pub use population::Population;
pub use problem::{Problem, Sense};
pub use run::{optimize, optimize_observed};
pub use sort::{Fronts, NonDominatedSorter, non_dominated_sort};
