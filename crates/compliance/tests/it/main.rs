//! Integration tests of kandc-compliance (one binary).

mod bush_frame;
mod checks;
mod closed_form;
mod common;
mod derivatives;
mod figures;
mod null_space;
mod tangent;
