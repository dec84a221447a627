//! The study's full-vehicle check: every standard manoeuvre on the original and the
//! optimised vehicle ([`run_full_vehicle`]), its rows of Table 3 ([`table3_rows`]) and its
//! section of the report ([`report_fragment`]).
//!
//! # Settings of the study (shortened, each within its standard)
//!
//! The whole study runs in seconds, so the long runs are shortened where the standard
//! leaves room ([`FullVehicleSettings::study`]):
//!
//! - step steer of 20 deg at 100 km/h, a 6 s run (the same angle on both cars, so that the
//!   comparison needs no steady-state search per car);
//! - swept sine over 0.1-3 Hz in 20 s with 1024-sample Welch segments (10.24 s, 0.098 Hz
//!   bins) instead of 60 s and 2048: the bins still resolve f1...f6 at 0.5 Hz;
//! - constant radius 100 m from 30 km/h, the speed raised at 0.5 m/s^2 after 3 s (ISO 4138
//!   asks only for a slow increase; at 0.5 m/s^2 the longitudinal inertia force is 5 % of the
//!   weight) to 1.1 g;
//! - the ISO 3888-2 lane change at 55 km/h, its crate's course and driver otherwise
//!   ([`STUDY_LANE_CHANGE_KMH`]);
//! - the slowly increasing steer and sine with dwell as UN R140 / FMVSS 126 define them, the
//!   series from 1.5 A up to the larger of 6.5 A and 270 deg.

use std::fmt::Write as _;

use kandc_dynamics::Metrics;
use kandc_dynamics::manoeuvre::{
    ConstantRadius, LaneChange, SineWithDwell, SlowlyIncreasingSteer, StepSteer, SweptSine,
};
use kandc_vehicle::{ResolvedVehicle, STANDARD_GRAVITY_M_PER_S2, StiffnessId};
use serde::Serialize;

use crate::choice::{ComparisonRow, percent_change};
use crate::full_vehicle::{FullVehicle, scaled_vehicle};
use crate::report::escape;

/// Entry speed of the study's ISO 3888-2 lane change, km/h. The standard leaves the speed to
/// the test; its lanes are narrow (the least curved line whose body clears the cones asks
/// about 1 g at 80 km/h of a 1.76 m wide car), and a comparison is only informative below
/// the original car's limit: the reference sedan passes the crate's driver at 55 km/h and
/// strikes a cone at 60 km/h. At 55 km/h the check "no worse than the original" asks the
/// optimised car to pass where the original passes.
pub const STUDY_LANE_CHANGE_KMH: f64 = 55.0;

/// The manoeuvres the study runs on each car.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FullVehicleSettings {
    /// ISO 7401 step.
    pub step: StepSteer,
    /// Swept sine.
    pub sweep: SweptSine,
    /// ISO 4138 constant radius.
    pub constant_radius: ConstantRadius,
    /// ISO 3888-2 lane change.
    pub lane_change: LaneChange,
    /// The slowly increasing steer that finds `A`.
    pub slowly_increasing_steer: SlowlyIncreasingSteer,
    /// The sine with dwell series (its `A` from the slowly increasing steer).
    pub sine_dwell: SineWithDwell,
}

impl FullVehicleSettings {
    /// The study's shortened settings (module doc).
    #[must_use]
    pub fn study() -> Self {
        Self {
            step: StepSteer::default(),
            sweep: SweptSine {
                sweep_time_s: 20.0,
                segment_len: 1024,
                ..SweptSine::default()
            },
            constant_radius: ConstantRadius {
                accel_m_per_s2: 0.5,
                settle_s: 3.0,
                max_lat_acc_g: 1.1,
                ..ConstantRadius::default()
            },
            lane_change: LaneChange {
                speed_m_per_s: STUDY_LANE_CHANGE_KMH / 3.6,
                ..LaneChange::default()
            },
            slowly_increasing_steer: SlowlyIncreasingSteer::default(),
            sine_dwell: SineWithDwell::default(),
        }
    }
}

/// What one manoeuvre gave on one car: its metrics, or why it failed (a failure is a
/// result: the car could not do it).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// The metrics.
    Done(Metrics),
    /// The message of the failure.
    Failed(String),
}

/// The manoeuvres' outcomes on one car, in the order step, sweep, constant radius, lane
/// change, slowly increasing steer, sine with dwell.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CarResults {
    /// Step steer.
    pub step: Outcome,
    /// Swept sine.
    pub sweep: Outcome,
    /// Constant radius.
    pub constant_radius: Outcome,
    /// Lane change.
    pub lane_change: Outcome,
    /// Slowly increasing steer.
    pub slowly_increasing_steer: Outcome,
    /// Sine with dwell.
    pub sine_dwell: Outcome,
}

/// Both cars' results.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FullVehicleResults {
    /// The settings used.
    pub settings: FullVehicleSettings,
    /// The vehicle as given.
    pub original: CarResults,
    /// The vehicle with the chosen solution's bushing scales.
    pub optimised: CarResults,
}

fn outcome<T>(r: Result<T, crate::StudyError>, f: impl FnOnce(T) -> Metrics) -> Outcome {
    match r {
        Ok(v) => Outcome::Done(f(v)),
        Err(e) => {
            let mut msg = e.to_string();
            let mut src = std::error::Error::source(&e);
            while let Some(s) = src {
                let _ = write!(msg, ": {s}");
                src = s.source();
            }
            Outcome::Failed(msg)
        }
    }
}

/// Every manoeuvre of `s` on the vehicle `r`. A car that cannot be built fails every
/// manoeuvre with the same message.
#[must_use]
pub fn run_car(r: &ResolvedVehicle, s: &FullVehicleSettings) -> CarResults {
    match FullVehicle::of(r) {
        Ok(car) => run_car_with(&car, s),
        Err(e) => {
            let o = outcome::<()>(Err(e), |()| unreachable!("an error"));
            CarResults {
                step: o.clone(),
                sweep: o.clone(),
                constant_radius: o.clone(),
                lane_change: o.clone(),
                slowly_increasing_steer: o.clone(),
                sine_dwell: o,
            }
        }
    }
}

/// Every manoeuvre of `s` on the built vehicle `car`, one after another.
#[must_use]
pub fn run_car_with(car: &FullVehicle, s: &FullVehicleSettings) -> CarResults {
    let run = |m: kandc_dynamics::Manoeuvre| outcome(car.run(&m, None), |r| r.metrics);
    let (sis, dwell) = match car.run_sine_dwell(&s.slowly_increasing_steer, &s.sine_dwell, None) {
        Ok([a, b]) => (Outcome::Done(a.metrics), Outcome::Done(b.metrics)),
        Err(e) => {
            let o = outcome::<()>(Err(e), |()| unreachable!("an error"));
            (o.clone(), o)
        }
    };
    CarResults {
        step: run(kandc_dynamics::Manoeuvre::Step(s.step)),
        sweep: run(kandc_dynamics::Manoeuvre::Sweep(s.sweep)),
        constant_radius: run(kandc_dynamics::Manoeuvre::ConstantRadius(s.constant_radius)),
        lane_change: run(kandc_dynamics::Manoeuvre::LaneChange(s.lane_change)),
        slowly_increasing_steer: sis,
        sine_dwell: dwell,
    }
}

/// The full-vehicle check of the study: every manoeuvre on `r` and on `r` with the
/// stiffnesses `ids` scaled by `scales` (the chosen solution), the two cars in parallel.
pub fn run_full_vehicle(
    r: &ResolvedVehicle,
    ids: &[StiffnessId],
    scales: &[f64],
    settings: &FullVehicleSettings,
) -> Result<FullVehicleResults, crate::StudyError> {
    let optimised = scaled_vehicle(r, ids, scales)?;
    let (original, optimised) =
        rayon::join(|| run_car(r, settings), || run_car(&optimised, settings));
    Ok(FullVehicleResults {
        settings: *settings,
        original,
        optimised,
    })
}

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

/// Run the full-vehicle set ([`FullVehicleSettings::study`]) on the original vehicle `r` and
/// on the study's chosen solution, and add it to `result`: the report's section and Table 3's
/// rows after f1...f6 and the scale factors.
///
/// The chosen solution's bushes are its candidate in the study's design space (scale factors,
/// or the stiffnesses of its bushes' rubber geometry), as scales of every stiffness of `chain`.
///
/// # Errors
///
/// A candidate that cannot be built, or a failed simulation.
pub fn attach<M: kandc_vehicle::KcModel>(
    result: &mut crate::study::StudyResult,
    chain: &kandc_vehicle::Chain<M>,
    r: &ResolvedVehicle,
) -> Result<(), crate::StudyError> {
    let o = &result.optimisation;
    let scales = o.space.candidate(chain, &o.chosen_point().x)?.scales;
    let fv = run_full_vehicle(
        r,
        chain.stiffnesses(),
        &scales,
        &FullVehicleSettings::study(),
    )?;
    let rows = table3_rows(&fv);
    let at = result
        .optimisation
        .comparison
        .rows
        .iter()
        .position(|row| row.quantity.starts_with('x'))
        .unwrap_or(result.optimisation.comparison.rows.len());
    result.optimisation.comparison.rows.splice(at..at, rows);
    result.full_vehicle = Some(fv);
    Ok(())
}
