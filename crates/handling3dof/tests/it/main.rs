//! Cross-module tests of kandc-handling3dof: every numeric check compares with something
//! independent of the code under test (closed forms, hand calculations, a second method).

// Reason: test doc comments carry formulas in plain text, as in their textbook sources.
#![allow(clippy::doc_markdown)]
// Reason: sample counts and decimal exponents from small, positive, finite floats.
#![allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]

mod common;
mod frf_checks;
mod independent;
mod kc_understeer;
mod modes;
mod nonlinear;
mod single_track;
mod time_domain;
