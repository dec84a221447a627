//! The study's figures of the optimisation: the iteration diagrams (paper Figs 22-27), the
//! Pareto projections (Figs 28-33) and the sensitivity heat map (Table 2 as a figure).
//!
//! Each `figNN_from` builds the figure from a [`StudyResult`]; the registered `figNN` builds
//! it from the study run of a [`FigureContext`] ([`FigureContext::study`]: the study's
//! default settings, those of `kandc study`: population 100 x 100 generations, seed 1,
//! computed once per context), so that the committed figures show the optimised vehicle of
//! the README's Table 3. `kandc study` draws the same functions on its own result.

use super::context::FigureContext;
use super::error::FigureError;
use super::model::{Axis, Chart, Figure, Heatmap, Panel, PointClass, Series};
use crate::study::StudyResult;

/// Labels of f1...f6 on figure axes: (quantity, unit).
pub const OBJECTIVE_AXES: [(&str, &str); 6] = [
    ("f1 yaw-rate gain at 0.5 Hz", "1/s"),
    ("f2 roll gain / lateral acceleration at 0.5 Hz", "deg/g"),
    ("f3 peak yaw-rate gain", "1/s"),
    ("f4 yaw-rate resonance frequency", "Hz"),
    ("f5 yaw rate to lateral acceleration lag at 0.5 Hz", "s"),
    ("f6 lateral-acceleration delay at 0.5 Hz", "s"),
];

fn finite_points(points: impl Iterator<Item = (f64, f64)>) -> Vec<(f64, f64)> {
    points
        .filter(|(x, y)| x.is_finite() && y.is_finite())
        .collect()
}

/// An iteration diagram: objective `k` (0-based) vs generation, the best and the mean of the
/// feasible population, and the original vehicle as a reference line.
#[must_use]
pub fn iteration_figure(id: &str, title: &str, r: &StudyResult, k: usize) -> Figure {
    let h = &r.optimisation.history;
    let g = |s: &crate::optimisation::GenerationStats| s.generation as f64;
    let best = finite_points(h.iter().map(|s| (g(s), s.best[k])));
    let mean = finite_points(h.iter().map(|s| (g(s), s.mean[k])));
    let last = h.last().map_or(0.0, g);
    let original = vec![
        (0.0, r.optimisation.original[k]),
        (last, r.optimisation.original[k]),
    ];
    let (q, u) = OBJECTIVE_AXES[k];
    Figure {
        id: id.to_owned(),
        title: title.to_owned(),
        panels: vec![Panel::Chart(Chart {
            title: format!("{q} over the generations"),
            x: Axis::new("generation", "-"),
            y: Axis::new(q, u),
            series: vec![
                Series::line("original vehicle", original),
                Series::line("population mean", mean),
                Series::line("population best", best),
            ],
        })],
    }
}

/// A Pareto projection: objective `ky` against objective `kx` (0-based) for the general
/// solutions (population members over the run), the final Pareto front and the chosen
/// solution.
#[must_use]
pub fn pareto_figure(id: &str, title: &str, r: &StudyResult, ky: usize, kx: usize) -> Figure {
    let o = &r.optimisation;
    let general = finite_points(o.general.iter().map(|f| (f[kx], f[ky])));
    let front = finite_points(o.front.iter().map(|p| (p.f[kx], p.f[ky])));
    let c = &o.chosen_point().f;
    let (qx, ux) = OBJECTIVE_AXES[kx];
    let (qy, uy) = OBJECTIVE_AXES[ky];
    Figure {
        id: id.to_owned(),
        title: title.to_owned(),
        panels: vec![Panel::Chart(Chart {
            title: format!("f{} vs f{}", ky + 1, kx + 1),
            x: Axis::new(qx, ux),
            y: Axis::new(qy, uy),
            series: vec![
                Series::points("general solutions", PointClass::General, general),
                Series::points("Pareto solutions", PointClass::Highlighted, front),
                Series::points(
                    "original vehicle",
                    PointClass::Chosen,
                    vec![(o.original[kx], o.original[ky])],
                ),
                Series::points("chosen solution", PointClass::Chosen, vec![(c[kx], c[ky])]),
            ],
        })],
    }
}

/// The sensitivity heat map: rows = stiffnesses (most influential first), columns = f1...f6,
/// cells = elasticities.
#[must_use]
pub fn sensitivity_figure(r: &StudyResult) -> Figure {
    let t = &r.sensitivity;
    Figure {
        id: "fig_sensitivity".to_owned(),
        title: "Elasticity of each objective to each bushing stiffness".to_owned(),
        panels: vec![Panel::Heatmap(Heatmap {
            title: "(df/f)/(dk/k), most influential stiffness first".to_owned(),
            rows: t
                .rows
                .iter()
                .map(|row| format!("{} {}", row.stiffness.axle, row.name))
                .collect(),
            columns: (1..=6).map(|k| format!("f{k}")).collect(),
            value: Axis::new("elasticity", "-"),
            values: t.rows.iter().map(|row| row.elasticity.to_vec()).collect(),
        })],
    }
}

/// Paper Figs 22-27 in the paper's order: (id, title, objective index).
pub const ITERATION_FIGURES: [(&str, &str, usize); 6] = [
    (
        "fig22",
        "Iteration diagram of the peak yaw-rate gain (f3)",
        2,
    ),
    (
        "fig23",
        "Iteration diagram of the yaw-rate gain at 0.5 Hz (f1)",
        0,
    ),
    (
        "fig24",
        "Iteration diagram of the yaw-rate resonance frequency (f4)",
        3,
    ),
    (
        "fig25",
        "Iteration diagram of the roll-angle gain relative to lateral acceleration (f2)",
        1,
    ),
    (
        "fig26",
        "Iteration diagram of the lateral-acceleration delay (f6)",
        5,
    ),
    (
        "fig27",
        "Iteration diagram of the yaw-rate to lateral-acceleration lag (f5)",
        4,
    ),
];

/// Paper Figs 28-33 as the paper pairs them: (id, title, y objective, x objective).
pub const PARETO_FIGURES: [(&str, &str, usize, usize); 6] = [
    (
        "fig28",
        "Pareto solutions: yaw-rate gain at 0.5 Hz vs resonance frequency",
        0,
        3,
    ),
    (
        "fig29",
        "Pareto solutions: roll-angle gain vs yaw-rate gain at 0.5 Hz",
        1,
        0,
    ),
    (
        "fig30",
        "Pareto solutions: lateral-acceleration delay vs yaw-rate gain at 0.5 Hz",
        5,
        0,
    ),
    (
        "fig31",
        "Pareto solutions: lateral-acceleration delay vs resonance frequency",
        5,
        3,
    ),
    (
        "fig32",
        "Pareto solutions: lateral-acceleration delay vs yaw-rate lag",
        5,
        4,
    ),
    (
        "fig33",
        "Pareto solutions: yaw-rate lag vs yaw-rate gain at 0.5 Hz",
        4,
        0,
    ),
];

/// Every optimisation figure of a study result: Figs 22-33 and the sensitivity heat map.
#[must_use]
pub fn optimisation_figures(r: &StudyResult) -> Vec<Figure> {
    let mut v: Vec<Figure> = ITERATION_FIGURES
        .iter()
        .map(|&(id, t, k)| iteration_figure(id, t, r, k))
        .collect();
    v.extend(
        PARETO_FIGURES
            .iter()
            .map(|&(id, t, ky, kx)| pareto_figure(id, t, r, ky, kx)),
    );
    v.push(sensitivity_figure(r));
    v
}

fn from_ctx(ctx: &FigureContext, id: &str) -> Result<Figure, FigureError> {
    let r = ctx.study(id)?;
    let figure = if let Some(&(_, t, k)) = ITERATION_FIGURES.iter().find(|f| f.0 == id) {
        iteration_figure(id, t, r, k)
    } else if let Some(&(_, t, ky, kx)) = PARETO_FIGURES.iter().find(|f| f.0 == id) {
        pareto_figure(id, t, r, ky, kx)
    } else {
        sensitivity_figure(r)
    };
    Ok(figure)
}

macro_rules! registered {
    ($($name:ident),*) => {$(
        #[doc = concat!("Paper ", stringify!($name), " for the figure context's vehicle (default study settings).")]
        pub fn $name(ctx: &FigureContext) -> Result<Figure, FigureError> {
            from_ctx(ctx, stringify!($name))
        }
    )*};
}

registered!(
    fig22,
    fig23,
    fig24,
    fig25,
    fig26,
    fig27,
    fig28,
    fig29,
    fig30,
    fig31,
    fig32,
    fig33,
    fig_sensitivity
);
