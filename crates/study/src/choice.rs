//! Choosing one Pareto solution to compare with the original vehicle, and the comparison
//! (paper Table 3).
//!
//! # The rule
//!
//! The paper picks its "relatively optimal solution" (the green points of Figs 28-33) without
//! saying how. We take the point of the final front nearest to the ideal point after min-max
//! normalisation over the front (a compromise-programming choice; Miettinen, *Nonlinear
//! Multiobjective Optimization*, 1999, section 3.1 on the ideal point and 2.4 on
//! normalisation):
//!
//! 1. turn every objective into one to minimise (f4 negated);
//! 2. over the front, `z_i = (f_i - min_i) / (max_i - min_i)`, and `z_i = 0` for an objective
//!    with `max_i = min_i` (it does not discriminate);
//! 3. choose the point with the smallest Euclidean norm `|z|` (the distance to the ideal point
//!    `z = 0`); equal distances go to the earlier point of the front.
//!
//! [`choose_solution`] applies this rule to the front points that are no worse than the
//! original vehicle in any objective, when there are such points (the paper compares "in
//! order to ensure that the handling stability of the vehicle is optimized and improved"), and
//! to the whole front otherwise; the normalisation is over the set the rule is applied to.
//!
//! [`choice_order_in`] ranks the whole front by the same rule, for a check that goes down the
//! list until a design passes (the full-vehicle check, [`crate::constraints::full_vehicle`]):
//! the points no worse than the original by their distance, then the others by theirs over
//! the whole front; its first index is [`choose_solution_in`]'s.

use serde::Serialize;

use crate::problem::{ALL_OBJECTIVES, Selection};
use kandc_vehicle::N_OBJECTIVES;

/// Whether `a` is no worse than `b` in every objective (senses of [`crate::problem::SENSES`]).
#[must_use]
pub fn no_worse(a: &[f64; N_OBJECTIVES], b: &[f64; N_OBJECTIVES]) -> bool {
    no_worse_in(a, b, &ALL_OBJECTIVES)
}

/// Whether `a` is no worse than `b` in every objective `selection` holds, in its sense.
#[must_use]
pub fn no_worse_in(
    a: &[f64; N_OBJECTIVES],
    b: &[f64; N_OBJECTIVES],
    selection: &Selection,
) -> bool {
    (0..N_OBJECTIVES).all(|i| selection[i].is_none_or(|s| s.sign() * a[i] <= s.sign() * b[i]))
}

/// Index (into `front`) of the chosen solution: the point nearest to the ideal point among
/// those no worse than `original` in any objective, or among all if none is (module doc).
#[must_use]
pub fn choose_solution(
    front: &[[f64; N_OBJECTIVES]],
    original: &[f64; N_OBJECTIVES],
) -> Option<usize> {
    choose_solution_in(front, original, &ALL_OBJECTIVES)
}

/// [`choose_solution`] over the objectives `selection` holds, in its senses.
#[must_use]
pub fn choose_solution_in(
    front: &[[f64; N_OBJECTIVES]],
    original: &[f64; N_OBJECTIVES],
    selection: &Selection,
) -> Option<usize> {
    let better: Vec<usize> = (0..front.len())
        .filter(|&k| no_worse_in(&front[k], original, selection))
        .collect();
    if better.is_empty() {
        return nearest_to_ideal_in(front, selection);
    }
    let subset: Vec<[f64; N_OBJECTIVES]> = better.iter().map(|&k| front[k]).collect();
    nearest_to_ideal_in(&subset, selection).map(|k| better[k])
}

/// Every index of `front` in the order of the choice rule (module doc): the points no worse
/// than `original` in the objectives of `selection` by their distance to the ideal point of
/// that subset, then the others by their distance over the whole front; equal distances keep
/// the front's order. Its first element is [`choose_solution_in`]'s choice.
#[must_use]
pub fn choice_order_in(
    front: &[[f64; N_OBJECTIVES]],
    original: &[f64; N_OBJECTIVES],
    selection: &Selection,
) -> Vec<usize> {
    let (better, worse): (Vec<usize>, Vec<usize>) =
        (0..front.len()).partition(|&k| no_worse_in(&front[k], original, selection));
    let by_distance = |set: &[usize], over: &[[f64; N_OBJECTIVES]]| -> Vec<usize> {
        let d = ideal_distances_in(over, *selection);
        let mut v: Vec<usize> = set.to_vec();
        v.sort_by(|&a, &b| d[a].total_cmp(&d[b]).then(a.cmp(&b)));
        v
    };
    let subset: Vec<[f64; N_OBJECTIVES]> = better.iter().map(|&k| front[k]).collect();
    let mut order: Vec<usize> = by_distance(&(0..better.len()).collect::<Vec<_>>(), &subset)
        .into_iter()
        .map(|k| better[k])
        .collect();
    order.extend(by_distance(&worse, front));
    order
}

/// Squared normalised distance of every point of `front` to its ideal point (steps 1-3 of
/// the module doc).
fn ideal_distances_in(front: &[[f64; N_OBJECTIVES]], selection: Selection) -> Vec<f64> {
    let signs: [f64; N_OBJECTIVES] =
        std::array::from_fn(|i| selection[i].map_or(0.0, kandc_moea::Sense::sign));
    let min_form = |f: &[f64; N_OBJECTIVES]| -> [f64; N_OBJECTIVES] {
        std::array::from_fn(|i| signs[i] * f[i])
    };
    let mut lo = [f64::INFINITY; N_OBJECTIVES];
    let mut hi = [f64::NEG_INFINITY; N_OBJECTIVES];
    for f in front {
        let m = min_form(f);
        for i in 0..N_OBJECTIVES {
            lo[i] = lo[i].min(m[i]);
            hi[i] = hi[i].max(m[i]);
        }
    }
    front
        .iter()
        .map(|f| {
            let m = min_form(f);
            (0..N_OBJECTIVES)
                .map(|i| {
                    let range = hi[i] - lo[i];
                    let z = if range > 0.0 {
                        (m[i] - lo[i]) / range
                    } else {
                        0.0
                    };
                    z * z
                })
                .sum()
        })
        .collect()
}

/// Index (into `front`) of the point nearest to the ideal point (the rule in the module doc).
/// `front` holds objectives in their own sense; `None` if it is empty.
#[must_use]
pub fn choose_nearest_to_ideal(front: &[[f64; N_OBJECTIVES]]) -> Option<usize> {
    nearest_to_ideal_in(front, &ALL_OBJECTIVES)
}

/// [`choose_nearest_to_ideal`] over the objectives `selection` holds (the others do not
/// count).
#[must_use]
pub fn nearest_to_ideal_in(front: &[[f64; N_OBJECTIVES]], selection: &Selection) -> Option<usize> {
    let d = ideal_distances_in(front, *selection);
    let mut best: Option<(usize, f64)> = None;
    for (k, &d2) in d.iter().enumerate() {
        if best.is_none_or(|(_, b)| d2 < b) {
            best = Some((k, d2));
        }
    }
    best.map(|(k, _)| k)
}

/// Change from `original` to `optimised` in per cent of `|original|` (0 when both are 0).
#[must_use]
pub fn percent_change(original: f64, optimised: f64) -> f64 {
    if original == 0.0 {
        if optimised == 0.0 {
            0.0
        } else {
            f64::INFINITY.copysign(optimised)
        }
    } else {
        (optimised - original) / original.abs() * 100.0
    }
}

/// One row of Table 3: a quantity of the original and the optimised vehicle.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ComparisonRow {
    /// `f1` ... `f6`, `x1` ... (the scaled stiffnesses) or `A_front`/`A_rear`.
    pub quantity: String,
    /// What it is (objective name or stiffness `bushing.direction`).
    pub description: String,
    /// Unit (`1/s`, `deg/g`, `Hz`, `s`, or `1` for a scale factor).
    pub unit: String,
    /// Original vehicle.
    pub original: f64,
    /// Optimised vehicle.
    pub optimised: f64,
    /// `100 (optimised - original) / |original|`.
    pub change_percent: f64,
}

/// Table 3: f1...f6, the scale factors and the compliance factors, original vs optimised.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Comparison {
    /// Objectives, then scale factors, then the compliance factors when added.
    pub rows: Vec<ComparisonRow>,
}

impl Comparison {
    /// Build the table. `names` are the design variables' names (a scaled stiffness, `lca_back.z`,
    /// or a bush's rubber parameter, `lca_back.outer_radius_m`) and `units` their units
    /// ([`crate::variables::DesignSpace::units`]), `design_x` their values on the original
    /// vehicle (1 for a scale factor) and `x` the chosen solution's.
    #[must_use]
    pub fn new(
        original: &[f64; N_OBJECTIVES],
        optimised: &[f64; N_OBJECTIVES],
        (names, units): (&[String], &[&str]),
        design_x: &[f64],
        x: &[f64],
    ) -> Self {
        use kandc_handling3dof::Objectives;
        let mut rows: Vec<ComparisonRow> = (0..N_OBJECTIVES)
            .map(|i| ComparisonRow {
                quantity: format!("f{}", i + 1),
                description: Objectives::NAMES[i].to_owned(),
                unit: Objectives::UNITS[i].to_owned(),
                original: original[i],
                optimised: optimised[i],
                change_percent: percent_change(original[i], optimised[i]),
            })
            .collect();
        rows.extend(
            names
                .iter()
                .zip(units)
                .zip(design_x.iter().zip(x))
                .enumerate()
                .map(|(k, ((name, unit), (&v0, &v)))| ComparisonRow {
                    quantity: format!("x{}", k + 1),
                    description: name.clone(),
                    unit: (*unit).to_owned(),
                    original: v0,
                    optimised: v,
                    change_percent: percent_change(v0, v),
                }),
        );
        Self { rows }
    }

    /// The table with two more rows, `A_front` and `A_rear`: each axle's compliance factor
    /// (effective cornering stiffness over its tyres', [`crate::problem`]) of the original and
    /// the optimised vehicle, `[front, rear]`.
    #[must_use]
    pub fn with_compliance_factors(mut self, original: [f64; 2], optimised: [f64; 2]) -> Self {
        for (k, axle) in ["front", "rear"].iter().enumerate() {
            self.rows.push(ComparisonRow {
                quantity: format!("A_{axle}"),
                description: format!("compliance_factor_{axle}"),
                unit: "1".to_owned(),
                original: original[k],
                optimised: optimised[k],
                change_percent: percent_change(original[k], optimised[k]),
            });
        }
        self
    }

    /// The table as CSV: `quantity,description,unit,original,optimised,change_percent`.
    #[must_use]
    pub fn to_csv(&self) -> String {
        use crate::figures::{csv_text, format_number};
        let head = [
            "quantity",
            "description",
            "unit",
            "original",
            "optimised",
            "change_percent",
        ]
        .map(str::to_owned);
        let rows = self.rows.iter().map(|r| {
            [
                r.quantity.clone(),
                r.description.clone(),
                r.unit.clone(),
                format_number(r.original),
                format_number(r.optimised),
                format_number(r.change_percent),
            ]
        });
        csv_text(std::iter::once(head).chain(rows))
    }
}

#[cfg(test)]
// Reason: the hand-made cases are exact in binary (0, 1, small indices).
#[allow(clippy::float_cmp)]
mod tests {
    use super::*;

    #[test]
    fn nearest_to_ideal_on_a_hand_made_front() {
        // Three points trading f1 against f4 (maximised); the others equal.
        // A: f1 0.40, f4 0.60  -> z = (0, 1)      |z|^2 = 1
        // B: f1 0.44, f4 0.80  -> z = (0.5, 0.25) |z|^2 = 0.3125
        // C: f1 0.48, f4 0.84  -> z = (1, 0)      |z|^2 = 1
        let p = |f1: f64, f4: f64| [f1, 0.5, 4.0, f4, 0.2, 0.1];
        let front = [p(0.40, 0.60), p(0.44, 0.80), p(0.48, 0.84)];
        assert_eq!(choose_nearest_to_ideal(&front), Some(1));
        // Equal distances: the earlier point wins.
        let front = [p(0.40, 0.60), p(0.48, 0.84)];
        assert_eq!(choose_nearest_to_ideal(&front), Some(0));
        assert_eq!(choose_nearest_to_ideal(&[]), None);
        assert_eq!(choose_nearest_to_ideal(&[p(1.0, 1.0)]), Some(0));
    }

    #[test]
    fn points_no_worse_than_the_original_are_preferred() {
        let p = |f1: f64, f4: f64| [f1, 0.5, 4.0, f4, 0.2, 0.1];
        // Original f1 0.45, f4 0.70: only C (0.44, 0.80) and D (0.42, 0.75) are no worse in
        // both. Over {C, D}: C z = (1, 0), D z = (0, 1): equal, the earlier (C, index 2) wins.
        let front = [p(0.40, 0.60), p(0.48, 0.84), p(0.44, 0.80), p(0.42, 0.75)];
        let original = p(0.45, 0.70);
        assert!(no_worse(&front[2], &original) && !no_worse(&front[1], &original));
        assert_eq!(choose_solution(&front, &original), Some(2));
        // Nobody is better than a very good original: the rule falls back to the whole front,
        // with f1 over [0.40, 0.48] and -f4 over [-0.84, -0.60]: A z = (0, 1), B (1, 0),
        // C (0.5, 0.04/0.24), D (0.25, 0.09/0.24): |z|^2 = 1, 1, 0.2778, 0.2031 -> D.
        let original = p(0.30, 0.90);
        assert_eq!(choose_solution(&front, &original), Some(3));
    }

    #[test]
    fn choice_order_by_hand() {
        let p = |f1: f64, f4: f64| [f1, 0.5, 4.0, f4, 0.2, 0.1];
        // The front of the test above, original f1 0.45, f4 0.70: {C (2), D (3)} no worse,
        // equal distances over {C, D}, so C then D; then A (0) and B (1) over the whole front:
        // A z = (0, 1), B z = (1, 0), equal: A then B.
        let front = [p(0.40, 0.60), p(0.48, 0.84), p(0.44, 0.80), p(0.42, 0.75)];
        let order = choice_order_in(&front, &p(0.45, 0.70), &ALL_OBJECTIVES);
        assert_eq!(order, vec![2, 3, 0, 1]);
        // A very good original: the whole front by distance, |z|^2 = 1, 1, 0.2778, 0.2031.
        let order = choice_order_in(&front, &p(0.30, 0.90), &ALL_OBJECTIVES);
        assert_eq!(order, vec![3, 2, 0, 1]);
        assert_eq!(
            order[0],
            choose_solution_in(&front, &p(0.30, 0.90), &ALL_OBJECTIVES).unwrap()
        );
    }

    #[test]
    fn table3_percentages_by_hand() {
        // The paper's f1 0.47 -> 0.44 is -6.38 %, f4 0.63 -> 0.83 is +31.75 %, x 1 -> 0.001 is
        // -99.9 %, 1 -> 1.31 is +31 %.
        let orig = [0.47, 0.46, 4.40, 0.63, 0.20, 0.14];
        let opt = [0.44, 0.42, 4.52, 0.83, 0.17, 0.14];
        let t = Comparison::new(
            &orig,
            &opt,
            (&["a.z".into(), "b.tz".into()], &["1", "1"]),
            &[1.0, 1.0],
            &[1.31, 0.001],
        );
        let pc: Vec<f64> = t.rows.iter().map(|r| r.change_percent).collect();
        let expect = [
            -3.0 / 47.0 * 100.0,
            -4.0 / 46.0 * 100.0,
            12.0 / 440.0 * 100.0,
            20.0 / 63.0 * 100.0,
            -15.0,
            0.0,
            31.0,
            -99.9,
        ];
        for (got, want) in pc.iter().zip(expect) {
            assert!((got - want).abs() < 1e-9, "{got} vs {want}");
        }
        assert!((pc[0] + 6.383).abs() < 1e-3 && (pc[3] - 31.746).abs() < 1e-3);
        let csv = t.to_csv();
        assert!(csv.starts_with("quantity,description,unit,original,optimised,change_percent\nf1,yaw_rate_gain_0p5hz,1/s,0.47,0.44,-6.38298\n"), "{csv}");
        assert!(csv.contains("x2,b.tz,1,1,0.001,-99.9\n"), "{csv}");
        assert_eq!(percent_change(0.0, 0.0), 0.0);
        // The compliance factors follow the scale factors: 1 -> 0.5 is -50 %, 1.5 -> 2 is
        // +33.3 %.
        let csv = t.with_compliance_factors([1.0, 1.5], [0.5, 2.0]).to_csv();
        assert!(
            csv.ends_with(
                "x2,b.tz,1,1,0.001,-99.9\nA_front,compliance_factor_front,1,1,0.5,-50\n\
                 A_rear,compliance_factor_rear,1,1.5,2,33.3333\n"
            ),
            "{csv}"
        );
    }
}
