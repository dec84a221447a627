//! Integration tests of kandc-dynamics: the model on a hand-built vehicle (`common`), and the
//! manoeuvres, drivers and metrics, every numeric check against something independent of the
//! code under test (closed forms, hand calculations, a linear single-track model written
//! plainly in `bicycle`).

// Reason: test doc comments carry formulas in plain text, as in their textbook sources.
#![allow(clippy::doc_markdown)]
// Reason: sample counts from small, positive, finite durations.
#![allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]

mod bicycle;
mod closed_loop;
mod common;
mod convergence;
mod energy;
mod frf;
mod lane_change;
mod maps;
mod profiles;
mod run_end;
mod sine_dwell;
mod statics;
mod steering;
mod step;
