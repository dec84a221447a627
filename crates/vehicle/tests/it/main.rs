//! Integration tests of kandc-vehicle (one binary): the vehicle file, and the compliance
//! solver's checks on the reference vehicle's axles built from it.

mod checks;
mod common;
mod derivatives;
mod dynamics;
mod fuzz;
mod import;
mod lane_change;
mod null_space;
mod rig;
mod templates;
mod tir;
mod travel_compliance;
mod vehicle;
