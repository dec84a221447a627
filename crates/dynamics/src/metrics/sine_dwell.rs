//! UN R140 / FMVSS 126 metrics: the reference angle `A` from a slowly increasing steer, and
//! per sine-with-dwell run the yaw-rate ratios and the lateral displacement, with the
//! standard's pass criteria (definitions in [`crate::manoeuvre::sine_dwell`]).
//!
//! - `A`: the least-squares line (slope and intercept) of lateral acceleration against
//!   steering-wheel angle, solved for the reference level. Both channels are first zeroed
//!   by their means over the straight running before the steer starts (FMVSS 126 S7.11 and
//!   UN R140 annex 3 data processing: each channel is zeroed to remove its offset using
//!   the data before the test input; here the offset is the car's own, e.g. a tyre's
//!   ply-steer and conicity forces at zero slip). The fit takes the samples of the rising
//!   ramp only: those with lateral acceleration in the fit range *before* it first reaches
//!   the range's upper end. The regulation's slowly increasing steer is run only until about
//!   0.5 g (FMVSS 126 S7.6.1) and regresses the data of that rise; what a car does after its
//!   limit (a spin, a lateral acceleration falling back through the range at a large
//!   steering angle) is not part of it and would turn the fitted slope negative.
//! - Yaw-rate peak: the first local extremum of the yaw rate against the first steer's
//!   direction after the steering changes sign (at half a period after the start).
//! - Ratios: the yaw rate at COS + 1.0 s and COS + 1.75 s over that peak (positive while the
//!   car still yaws the peak's way).
//! - Lateral displacement: the centre of mass's displacement from its position at BOS,
//!   perpendicular to the heading at the start, at BOS + 1.07 s, positive towards the first
//!   steer.

use kandc_handling3dof::params::GRAVITY_M_PER_S2;
use serde::{Deserialize, Serialize};

use super::signal::{channel, check, first_peak, interpolate, line_fit, times};
use crate::controls::Sample;
use crate::driver::preview::Pose;
use crate::manoeuvre::sine_dwell::{DISPLACEMENT_AFTER_BOS_S, DwellRun, SECOND_RATIO_AFTER_COS_S};
use crate::manoeuvre::{ManoeuvreError, SineWithDwell, SlowlyIncreasingSteer};

/// The slowly increasing steer's result.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SisMetrics {
    /// `A`: the steering-wheel angle giving the reference lateral acceleration, deg.
    pub reference_amplitude_deg: f64,
    /// Slope of the fitted line, (m/s^2)/deg.
    pub lat_acc_gain_m_per_s2_per_deg: f64,
}

/// The slowly increasing steer metrics of a recorded run of `m`.
pub fn sis_metrics(
    m: &SlowlyIncreasingSteer,
    samples: &[Sample],
) -> Result<SisMetrics, ManoeuvreError> {
    check("slowly-increasing-steer", samples, 8)?;
    let sign = m.max_angle_rad.signum();
    let [lo, hi] = m.fit_range_g.map(|g| g * GRAVITY_M_PER_S2);
    // Zeroing (module doc): the means over the samples before the steer starts.
    let pre: Vec<&Sample> = samples
        .iter()
        .filter(|s| s.observation.time_s < m.start_s)
        .collect();
    let (ay0, sw0) = if pre.is_empty() {
        (0.0, 0.0)
    } else {
        let n = pre.len() as f64;
        (
            pre.iter()
                .map(|s| s.observation.lat_acc_m_per_s2)
                .sum::<f64>()
                / n,
            pre.iter()
                .map(|s| s.observation.steering_wheel_rad)
                .sum::<f64>()
                / n,
        )
    };
    let zeroed: Vec<(f64, f64)> = samples
        .iter()
        .map(|s| {
            (
                sign * (s.observation.steering_wheel_rad - sw0).to_degrees(),
                sign * (s.observation.lat_acc_m_per_s2 - ay0),
            )
        })
        .collect();
    // The rise: up to the first sample at or above the fit range's upper end.
    let rise = zeroed
        .iter()
        .position(|&(_, a)| a >= hi)
        .map_or(zeroed.len(), |k| k + 1);
    let fit = line_fit(
        zeroed[..rise]
            .iter()
            .copied()
            .filter(|&(_, a)| a >= lo && a <= hi),
    );
    let reached = zeroed
        .iter()
        .map(|&(_, a)| a)
        .fold(f64::NEG_INFINITY, f64::max);
    match fit {
        Some((c0, c1)) if c1 > 0.0 && reached >= hi => Ok(SisMetrics {
            reference_amplitude_deg: (m.reference_g * GRAVITY_M_PER_S2 - c0) / c1,
            lat_acc_gain_m_per_s2_per_deg: c1,
        }),
        _ => Err(ManoeuvreError::NotReached {
            manoeuvre: "slowly-increasing-steer",
            what: "the upper end of the fit range of lateral acceleration, m/s^2",
            reached,
        }),
    }
}

/// Whether `samples`, the record of a slowly increasing steer `m` from its start, possibly
/// stopped before the end of the ramp, gives the metrics any longer record of the same run
/// gives ([`sis_metrics`]): it does when its metrics are found. They then reached the fit
/// range's upper end, the zeroing reads only the samples before the steer starts and the fit
/// only those of the rise up to the first sample at that end, all inside the record; the
/// samples after it enter only through the test that the end was reached (and the record's
/// check that every sample is finite, which a run's simulation keeps). A record whose metrics
/// fail may fail differently when longer (its largest lateral acceleration grows).
#[must_use]
pub fn sis_record_suffices(m: &SlowlyIncreasingSteer, samples: &[Sample]) -> bool {
    sis_metrics(m, samples).is_ok()
}

/// Whether `samples`, the record of the sine-with-dwell run `run` of `m` from its start,
/// possibly stopped before the end of the run, gives the metrics any longer record of the
/// same run gives ([`sine_dwell_metrics`]): it does when it extends past 1.75 s after COS
/// and past 1.07 s after BOS (the instants interpolated) and holds the yaw-rate peak after
/// the steering changes sign (a local maximum is found from its neighbours, all inside the
/// record). Without that peak the metrics take the largest yaw rate of the whole record
/// instead (a spin), which a longer record may change.
#[must_use]
pub fn dwell_record_suffices(m: &SineWithDwell, run: &DwellRun, samples: &[Sample]) -> bool {
    let Some(last) = samples.last() else {
        return false;
    };
    let end = last.observation.time_s;
    if !(end > m.cos_s() + SECOND_RATIO_AFTER_COS_S
        && end > m.bos_s(run) + DISPLACEMENT_AFTER_BOS_S)
        || dwell_run(m, run, samples).is_err()
    {
        return false;
    }
    second_lobe(m, run, samples).1.is_some()
}

/// The yaw rate of a run against the first steer's direction (its second-lobe peak is
/// positive), rad/s, and that peak (module doc): the first local maximum above zero after the
/// steering changes sign, half a period after the start (time s, value rad/s).
fn second_lobe(
    m: &SineWithDwell,
    run: &DwellRun,
    samples: &[Sample],
) -> (Vec<f64>, Option<(f64, f64)>) {
    let dir = if run.left_first { 1.0 } else { -1.0 };
    let r_against: Vec<f64> = channel(samples, |s| -dir * s.observation.yaw_rate_rad_per_s);
    let sign_change = m.start_s + 0.5 / m.freq_hz;
    let peak = first_peak(&times(samples), &r_against, 0.0, sign_change);
    (r_against, peak)
}

/// One sine-with-dwell run's metrics.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DwellMetrics {
    /// The run.
    pub run: DwellRun,
    /// Steering-wheel amplitude, deg.
    pub amplitude_deg: f64,
    /// The first yaw-rate peak after the steering changes sign, deg/s (its magnitude).
    pub peak_yaw_rate_deg_per_s: f64,
    /// Yaw rate 1.0 s after COS over the peak.
    pub yaw_rate_ratio_1s: f64,
    /// Yaw rate 1.75 s after COS over the peak.
    pub yaw_rate_ratio_1p75s: f64,
    /// Lateral displacement 1.07 s after BOS, m.
    pub lateral_displacement_1p07s_m: f64,
    /// Whether the displacement criterion applies (amplitude of 5 A or more).
    pub displacement_required: bool,
    /// All criteria that apply are met.
    pub passed: bool,
}

/// The sine-with-dwell series' metrics.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SineDwellMetrics {
    /// Every run passed.
    pub passed: bool,
    /// Per run, in the order of [`SineWithDwell::series`].
    pub runs: Vec<DwellMetrics>,
}

/// The metrics of the sine-with-dwell series `m`, one history per run of its series.
pub fn sine_dwell_metrics(
    m: &SineWithDwell,
    histories: &[Vec<Sample>],
) -> Result<SineDwellMetrics, ManoeuvreError> {
    let series = m.series();
    if histories.len() != series.len() {
        return Err(ManoeuvreError::RunCount {
            manoeuvre: "sine-dwell",
            expected: series.len(),
            got: histories.len(),
        });
    }
    let runs = series
        .iter()
        .zip(histories)
        .map(|(run, h)| dwell_run(m, run, h))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(SineDwellMetrics {
        passed: runs.iter().all(|r| r.passed),
        runs,
    })
}

fn dwell_run(
    m: &SineWithDwell,
    run: &DwellRun,
    samples: &[Sample],
) -> Result<DwellMetrics, ManoeuvreError> {
    check("sine-dwell", samples, 8)?;
    let t = times(samples);
    let cos = m.cos_s();
    let bos = m.bos_s(run);
    let end = t[t.len() - 1];
    if end < cos + SECOND_RATIO_AFTER_COS_S || t[0] > bos {
        return Err(ManoeuvreError::BadRecord {
            manoeuvre: "sine-dwell",
            problem: "does not cover beginning of steer to 1.75 s after completion of steer",
            time_s: end,
        });
    }
    let dir = if run.left_first { 1.0 } else { -1.0 };
    let (r_against, first) = second_lobe(m, run, samples);
    // A car that spins has no peak: its yaw rate grows to the end of the record. Its largest
    // yaw rate against the first steer then stands for the peak, so the ratios come out near
    // or above 1 and the run fails, as the standard means a spin to fail.
    let largest = r_against.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let peak = match first {
        Some((_, p)) => p,
        None if largest > 0.0 => largest,
        None => {
            return Err(ManoeuvreError::NotReached {
                manoeuvre: "sine-dwell",
                what: "a yaw-rate peak after the steering changes sign, rad/s",
                reached: largest,
            });
        }
    };
    let ratio = |dt: f64| interpolate(&t, &r_against, cos + dt) / peak;
    let origin = samples[0].observation;
    let y: Vec<f64> = samples
        .iter()
        .map(|s| Pose::relative(&origin, &s.observation).y_m)
        .collect();
    let displacement =
        dir * (interpolate(&t, &y, bos + DISPLACEMENT_AFTER_BOS_S) - interpolate(&t, &y, bos));
    let a = m.reference_amplitude_rad;
    let displacement_required = run.amplitude_rad >= 5.0 * a * (1.0 - 1e-12);
    let r1 = ratio(1.0);
    let r175 = ratio(SECOND_RATIO_AFTER_COS_S);
    let passed = r1 <= m.max_ratio_1s
        && r175 <= m.max_ratio_1p75s
        && (!displacement_required || displacement >= m.min_lateral_displacement_m);
    Ok(DwellMetrics {
        run: *run,
        amplitude_deg: run.amplitude_rad.to_degrees(),
        peak_yaw_rate_deg_per_s: peak.to_degrees(),
        yaw_rate_ratio_1s: r1,
        yaw_rate_ratio_1p75s: r175,
        lateral_displacement_1p07s_m: displacement,
        displacement_required,
        passed,
    })
}
