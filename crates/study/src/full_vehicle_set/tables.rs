//! The full-vehicle set's part of Table 3 ([`table3_rows`]) and of the report
//! ([`report_fragment`]): the main metrics of each manoeuvre for both cars.

use std::fmt::Write as _;

use kandc_dynamics::Metrics;
use kandc_vehicle::STANDARD_GRAVITY_M_PER_S2;

use super::{CarResults, FullVehicleResults, Outcome};
use crate::choice::{ComparisonRow, percent_change};
use crate::report::escape;

/// One full-vehicle quantity of each car, `None` where its manoeuvre failed.
struct Quantity {
    id: &'static str,
    description: &'static str,
    unit: &'static str,
    value: fn(&CarResults) -> Option<f64>,
}

fn worst_ratio(
    c: &CarResults,
    f: fn(&kandc_dynamics::metrics::DwellMetrics) -> f64,
) -> Option<f64> {
    match &c.sine_dwell {
        Outcome::Done(Metrics::SineDwell(d)) => d.runs.iter().map(f).reduce(f64::max),
        _ => None,
    }
}

const QUANTITIES: [Quantity; 6] = [
    Quantity {
        id: "ay_max",
        description: "max_lat_acc (ISO 4138 constant radius)",
        unit: "g",
        value: |c| match &c.constant_radius {
            Outcome::Done(Metrics::ConstantRadius(m)) => {
                Some(m.max_lat_acc_m_per_s2 / STANDARD_GRAVITY_M_PER_S2)
            }
            _ => None,
        },
    },
    Quantity {
        id: "K_us",
        description: "understeer_gradient (road wheel, ISO 4138)",
        unit: "deg/g",
        value: |c| match &c.constant_radius {
            Outcome::Done(Metrics::ConstantRadius(m)) => Some(m.understeer_gradient_deg_per_g),
            _ => None,
        },
    },
    Quantity {
        id: "dlc_passed",
        description: "lane change passed (ISO 3888-2; 1 yes, 0 no)",
        unit: "1",
        value: |c| match &c.lane_change {
            Outcome::Done(Metrics::LaneChange(m)) => Some(if m.passed { 1.0 } else { 0.0 }),
            _ => Some(0.0),
        },
    },
    Quantity {
        id: "dlc_cones",
        description: "cones struck in the lane change",
        unit: "1",
        value: |c| match &c.lane_change {
            Outcome::Done(Metrics::LaneChange(m)) => Some(m.cone_strikes as f64),
            _ => None,
        },
    },
    Quantity {
        id: "sid_r1",
        description: "largest yaw_rate_ratio_1s (sine with dwell)",
        unit: "1",
        value: |c| worst_ratio(c, |d| d.yaw_rate_ratio_1s),
    },
    Quantity {
        id: "sid_r1p75",
        description: "largest yaw_rate_ratio_1p75s (sine with dwell)",
        unit: "1",
        value: |c| worst_ratio(c, |d| d.yaw_rate_ratio_1p75s),
    },
];

/// Table 3's full-vehicle rows, after f1...f6: maximum lateral acceleration, understeer
/// gradient, lane-change result and the sine-with-dwell ratios of both cars. A quantity
/// whose manoeuvre failed on either car is left out (the report says why).
#[must_use]
pub fn table3_rows(r: &FullVehicleResults) -> Vec<ComparisonRow> {
    QUANTITIES
        .iter()
        .filter_map(|q| {
            let (a, b) = ((q.value)(&r.original)?, (q.value)(&r.optimised)?);
            Some(ComparisonRow {
                quantity: q.id.to_owned(),
                description: q.description.to_owned(),
                unit: q.unit.to_owned(),
                original: a,
                optimised: b,
                change_percent: percent_change(a, b),
            })
        })
        .collect()
}

fn cell(o: &Outcome, f: impl Fn(&Metrics) -> Option<String>) -> String {
    match o {
        Outcome::Done(m) => f(m).unwrap_or_default(),
        Outcome::Failed(e) => format!("failed: {}", escape(e)),
    }
}

/// One row of the report's table: manoeuvre, metric, the cell of a car.
type ReportRow = (&'static str, &'static str, fn(&CarResults) -> String);

const REPORT_ROWS: [ReportRow; 9] = [
    (
        "step",
        "yaw-rate gain [1/s], response time [s], overshoot",
        |c| {
            cell(&c.step, |m| match m {
                Metrics::Step(s) => Some(format!(
                    "{:.4}, {:.3}, {:.3}",
                    s.yaw_rate_gain_per_s, s.yaw_rate.response_time_s, s.yaw_rate.overshoot
                )),
                _ => None,
            })
        },
    ),
    ("step", "roll gradient [deg/g]", |c| {
        cell(&c.step, |m| match m {
            Metrics::Step(s) => Some(format!("{:.3}", s.roll_gradient_deg_per_g)),
            _ => None,
        })
    }),
    ("sweep", "f1 ... f6", |c| {
        cell(&c.sweep, |m| match m {
            Metrics::Sweep(s) => Some(
                s.objectives
                    .as_array()
                    .iter()
                    .map(|v| format!("{v:.4}"))
                    .collect::<Vec<_>>()
                    .join(", "),
            ),
            _ => None,
        })
    }),
    ("constant radius", "max lateral acceleration [g]", |c| {
        cell(&c.constant_radius, |m| match m {
            Metrics::ConstantRadius(s) => Some(format!(
                "{:.3}",
                s.max_lat_acc_m_per_s2 / STANDARD_GRAVITY_M_PER_S2
            )),
            _ => None,
        })
    }),
    (
        "constant radius",
        "understeer / steering-wheel / roll gradient [deg/g]",
        |c| {
            cell(&c.constant_radius, |m| match m {
                Metrics::ConstantRadius(s) => Some(format!(
                    "{:.3}, {:.2}, {:.3}",
                    s.understeer_gradient_deg_per_g,
                    s.steering_wheel_gradient_deg_per_g,
                    s.roll_gradient_deg_per_g
                )),
                _ => None,
            })
        },
    ),
    ("lane change", "passed, cones struck", |c| {
        cell(&c.lane_change, |m| match m {
            Metrics::LaneChange(s) => Some(format!(
                "{}, {}",
                if s.passed { "yes" } else { "no" },
                s.cone_strikes
            )),
            _ => None,
        })
    }),
    (
        "lane change",
        "peak yaw rate [deg/s], peak lateral acceleration [m/s2]",
        |c| {
            cell(&c.lane_change, |m| match m {
                Metrics::LaneChange(s) => Some(format!(
                    "{:.2}, {:.2}",
                    s.peak_yaw_rate_deg_per_s, s.peak_lat_acc_m_per_s2
                )),
                _ => None,
            })
        },
    ),
    ("slowly increasing steer", "A [deg]", |c| {
        cell(&c.slowly_increasing_steer, |m| match m {
            Metrics::SlowlyIncreasingSteer(s) => Some(format!("{:.2}", s.reference_amplitude_deg)),
            _ => None,
        })
    }),
    (
        "sine with dwell",
        "passed; largest ratio at 1 s, 1.75 s",
        |c| {
            cell(&c.sine_dwell, |m| match m {
                Metrics::SineDwell(s) => {
                    let max = |f: fn(&kandc_dynamics::metrics::DwellMetrics) -> f64| {
                        s.runs.iter().map(f).fold(0.0, f64::max)
                    };
                    Some(format!(
                        "{}; {:.3}, {:.3}",
                        if s.passed { "yes" } else { "no" },
                        max(|d| d.yaw_rate_ratio_1s),
                        max(|d| d.yaw_rate_ratio_1p75s)
                    ))
                }
                _ => None,
            })
        },
    ),
];

/// The report's full-vehicle section: one table of the manoeuvres' main metrics for both
/// cars, failures with their message.
#[must_use]
pub fn report_fragment(r: &FullVehicleResults) -> String {
    let mut h = String::from(
        "<h2>Full-vehicle manoeuvres (non-linear model)</h2>\n<p>Each car in the non-linear \
         full-vehicle model with its K&amp;C maps and PAC2002 tyres: ISO 7401 step at 100 km/h, \
         swept sine 0.1-3 Hz (20 s chirp), ISO 4138 constant radius 100 m (speed raised at \
         0.5 m/s<sup>2</sup>), ISO 3888-2 lane change at 55 km/h, UN R140 / FMVSS 126 slowly \
         increasing steer and sine with dwell.</p>\n<table><tr><th class=l>manoeuvre</th>\
         <th class=l>metric</th><th>original</th><th>optimised</th></tr>\n",
    );
    for (m, what, f) in REPORT_ROWS {
        let _ = writeln!(
            h,
            "<tr><td class=l>{m}</td><td class=l>{}</td><td>{}</td><td>{}</td></tr>",
            escape(what),
            f(&r.original),
            f(&r.optimised)
        );
    }
    h.push_str("</table>\n");
    h
}
