//! Integration tests of kandc-compliance (one binary), on hand-built models. The checks on the
//! reference vehicle's axles live in kandc-vehicle's tests, which can read the vehicle file.

mod bush_frame;
mod closed_form;
mod tangent;
