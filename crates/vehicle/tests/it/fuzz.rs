//! Fuzzing the whole chain from the vehicle file: numbers of the reference file (all but the
//! `[tyres]` table, whose data has checks of its own) mutated over
//! many decades, sign flips, zeros, huge and tiny values and duplicated bushings, then
//! parse -> check -> coefficients -> objectives -> frequency response -> a short step-steer
//! simulation. No case may panic; each ends in a typed error or in finite outputs; and a file
//! that `check` accepts never fails an analysis as bad input.
//!
//! A few hundred cases with a fixed seed run in the normal test run; a longer campaign is
//! `PROPTEST_CASES=100000 cargo test -p kandc-vehicle --release fuzz` (README, "Fuzzing").

use kandc_handling3dof::frf::linspace;
use kandc_handling3dof::sim::{StepSettings, step_steer};
use kandc_handling3dof::{StateSpace, frequency_response};
use kandc_vehicle::{Error, KcModel, check, vehicle_chain};
use std::sync::atomic::{AtomicUsize, Ordering};

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};

use crate::common::SEDAN;
use crate::vehicle::number_tokens;

/// One edit of the reference file.
#[derive(Debug, Clone)]
enum Edit {
    /// Multiply the number token at a fraction of the token count by `10^exponent`.
    Scale(f64, f64),
    /// Flip the sign of the number token at a fraction of the token count.
    Negate(f64),
    /// Replace the number token at a fraction of the token count.
    Set(f64, &'static str),
    /// Append a copy of the bushing at a fraction of the bushing count, under a new name.
    DuplicateBushing(f64),
}

#[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
fn pick(fraction: f64, len: usize) -> usize {
    ((fraction * len as f64) as usize).min(len.saturating_sub(1))
}

/// The number tokens of `text` outside its `[tyres]` table (the tyre data has checks of its
/// own and is not the subject of this target).
fn tokens_outside_tyres(text: &str) -> Vec<(usize, usize)> {
    let start = text.find("\n[tyres]").unwrap_or(text.len());
    let end = text[start + 1..]
        .find("\n[")
        .map_or(text.len(), |k| start + 1 + k);
    number_tokens(text)
        .into_iter()
        .filter(|&(i, _)| i < start || i >= end)
        .collect()
}

fn replace_token(text: &str, at: f64, f: impl FnOnce(&str) -> String) -> String {
    let tokens = tokens_outside_tyres(text);
    let (i, j) = tokens[pick(at, tokens.len())];
    format!("{}{}{}", &text[..i], f(&text[i..j]), &text[j..])
}

fn apply(text: &str, edit: &Edit) -> String {
    match edit {
        Edit::Scale(at, exponent) => replace_token(text, *at, |t| {
            t.parse::<f64>().map_or_else(
                |_| t.to_owned(),
                |x| format!("{:e}", x * 10f64.powf(*exponent)),
            )
        }),
        Edit::Negate(at) => replace_token(text, *at, |t| {
            t.strip_prefix('-')
                .map_or_else(|| format!("-{t}"), str::to_owned)
        }),
        Edit::Set(at, value) => replace_token(text, *at, |_| (*value).to_owned()),
        Edit::DuplicateBushing(at) => {
            let blocks: Vec<usize> = text
                .match_indices("[[front.bushings]]")
                .chain(text.match_indices("[[rear.bushings]]"))
                .map(|(i, _)| i)
                .collect();
            let start = blocks[pick(*at, blocks.len())];
            let end = text[start + 2..]
                .find("\n[")
                .map_or(text.len(), |k| start + 2 + k);
            let block = text[start..end].replacen("name = \"", "name = \"copy_of_", 1);
            format!("{text}\n{block}\n")
        }
    }
}

fn edit() -> impl Strategy<Value = Edit> {
    let value = prop_oneof![
        Just("0.0"),
        Just("1.0"),
        Just("1e300"),
        Just("-1e300"),
        Just("1e-300"),
        Just("5e-324"),
    ];
    prop_oneof![
        6 => (0.0..1.0_f64, -12.0..12.0_f64).prop_map(|(a, e)| Edit::Scale(a, e)),
        3 => (0.0..1.0_f64, -1.0..1.0_f64).prop_map(|(a, e)| Edit::Scale(a, e)),
        2 => (0.0..1.0_f64).prop_map(Edit::Negate),
        2 => (0.0..1.0_f64, value).prop_map(|(a, v)| Edit::Set(a, v)),
        1 => (0.0..1.0_f64).prop_map(Edit::DuplicateBushing),
    ]
}

/// A typed error's message: non-empty, no "NaN" as a value, no 300-digit number.
fn message_is_clean(e: &Error) -> Result<(), TestCaseError> {
    let mut message = e.to_string();
    let mut source = std::error::Error::source(e);
    while let Some(s) = source {
        message.push_str(": ");
        message.push_str(&s.to_string());
        source = s.source();
    }
    prop_assert!(!message.is_empty());
    prop_assert!(!message.contains("NaN"), "{message}");
    let longest = message
        .split(|c: char| !(c.is_ascii_digit() || c == '.'))
        .map(str::len)
        .max()
        .unwrap_or(0);
    prop_assert!(longest < 40, "a long number in {message}");
    if let Error::File(f) = e {
        prop_assert!(
            matches!(f, kandc_vehicle::VehicleError::Syntax { .. }) || !f.path().is_empty(),
            "{f:?}"
        );
    }
    Ok(())
}

/// The analyses on a file that `check` accepted: none may fail as bad input, and what they
/// return is finite.
fn analyses(text: &str) -> Result<(), TestCaseError> {
    let bad_input = |e: &Error| format!("an analysis failed as bad input after check: {e:?}");
    let chain = match vehicle_chain(text) {
        Ok(c) => c,
        Err(e) => {
            prop_assert!(!e.is_bad_input(), "{}", bad_input(&e));
            return message_is_clean(&e);
        }
    };
    let kc = match chain.model.coefficients(&chain.design_scales()) {
        Ok(kc) => kc,
        Err(e) => {
            prop_assert!(!e.is_bad_input(), "{}", bad_input(&e));
            return message_is_clean(&e);
        }
    };
    prop_assert!(
        kc.front
            .to_array()
            .iter()
            .chain(kc.rear.to_array().iter())
            .all(|v| v.is_finite())
    );
    let params = chain.params_of_kc(&kc);
    let params = match params {
        Ok(p) => p,
        Err(e) => {
            prop_assert!(!e.is_bad_input(), "{}", bad_input(&e));
            return message_is_clean(&e);
        }
    };
    match chain.objectives_of_params(&params) {
        Ok(f) => prop_assert!(f.iter().all(|v| v.is_finite()), "{f:?}"),
        Err(e) => {
            prop_assert!(!e.is_bad_input(), "{}", bad_input(&e));
            return message_is_clean(&e);
        }
    }
    let t = &chain.resolved.vehicle.test;
    // The frequency response over the file's band and a 2 s step steer at the file's speed:
    // the handling model passed `check`, so both must run and stay finite.
    let freqs = linspace(t.sweep_min_hz, t.sweep_max_hz, 20);
    let rows = frequency_response(&params, &freqs);
    prop_assert!(rows.is_ok(), "frequency response: {:?}", rows.err());
    for r in rows.unwrap_or_default() {
        prop_assert!(
            r.yaw_rate_gain_per_s.is_finite() && r.yaw_rate_phase_deg.is_finite(),
            "{r:?}"
        );
    }
    let ss = StateSpace::new(&params);
    prop_assert!(ss.is_ok(), "state space: {:?}", ss.err());
    let settings = StepSettings {
        post_time_s: 2.0,
        ..StepSettings::default()
    };
    let step = ss
        .map_err(|e| TestCaseError::fail(e.to_string()))
        .and_then(|ss| {
            step_steer(&ss, &settings).map_err(|e| TestCaseError::fail(format!("step: {e}")))
        })?;
    for r in &step.rows {
        prop_assert!(
            r.yaw_rate_deg_per_s.is_finite() && r.lat_acc_m_per_s2.is_finite(),
            "{r:?}"
        );
    }
    prop_assert!(
        step.yaw_rate.steady_state.is_finite() && step.yaw_rate.response_time_s.is_finite()
    );
    Ok(())
}

#[test]
fn fuzz_vehicle_file_through_the_whole_chain() {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(300);
    let config = Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    };
    // A fixed seed: the same cases on every run.
    let rng = TestRng::from_seed(RngAlgorithm::ChaCha, &[16; 32]);
    let mut runner = TestRunner::new_with_rng(config, rng);
    let accepted = AtomicUsize::new(0);
    let result = runner.run(&prop::collection::vec(edit(), 1..4), |edits| {
        let mut text = SEDAN.to_owned();
        for e in &edits {
            text = apply(&text, e);
        }
        match check(&text) {
            Ok(report) => {
                accepted.fetch_add(1, Ordering::Relaxed);
                prop_assert!(report.evaluation.objectives.iter().all(|v| v.is_finite()));
                analyses(&text)
            }
            Err(e) => message_is_clean(&e),
        }
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    // Most edits keep the file plausible: the analyses after `check` must really run.
    let accepted = accepted.into_inner();
    eprintln!("fuzz: {accepted} of {cases} mutated files passed check");
    let total = usize::try_from(cases).unwrap_or(usize::MAX);
    assert!(4 * accepted >= total, "only {accepted} of {cases} accepted");
}
