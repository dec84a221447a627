//! Integration tests of `kandc-tyre` on the two PAC2002 files of `fixtures/tyres/` (Project
//! Chrono, BSD-3; `reference` also on the copy in `fixtures/chrono/` and on the reference
//! vehicle's inline tyre): parsing and its errors, closed-form limits of the Magic Formula, a
//! second implementation of the equations written out plainly, and the relaxation state.

// Reason: coefficients are copied from the files digit for digit, as written there; the mirror
// and clamping identities compared exactly are exact (negation, the same input).
#![allow(clippy::unreadable_literal, clippy::float_cmp)]

mod files;
mod lateral;
mod limits;
mod reference;
mod relaxation;

use kandc_tyre::{Pac2002, SlipInput, TirFile, parse_tir};

/// The fixture files, by name.
pub(crate) const SEDAN: &str = include_str!("../../../../fixtures/tyres/Sedan_Pac02Tire.tir");
pub(crate) const GENERIC: &str = include_str!("../../../../fixtures/tyres/Generic_Pac02Tire.tir");

/// Both fixtures, with their names.
pub(crate) fn fixtures() -> [(&'static str, &'static str); 2] {
    [
        ("Sedan_Pac02Tire.tir", SEDAN),
        ("Generic_Pac02Tire.tir", GENERIC),
    ]
}

pub(crate) fn parse(text: &str) -> TirFile {
    parse_tir(text).expect("the fixture parses")
}

pub(crate) fn input(fz: f64, kappa: f64, alpha: f64, gamma: f64) -> SlipInput {
    SlipInput {
        fz_n: fz,
        slip_ratio: kappa,
        slip_angle_rad: alpha,
        camber_rad: gamma,
        speed_m_per_s: 16.6,
    }
}

/// The Sedan tyre with every lateral and longitudinal shift, the camber- and sign-dependent
/// curvature terms (`PEX4`, `PEY3`, `PEY4`, `QEZ4`) and the residual torque zeroed: a tyre symmetric in `α` and `κ`.
pub(crate) fn symmetric_sedan() -> Pac2002 {
    let mut t = parse(SEDAN).tyre;
    let c = &mut t.coefficients;
    for v in [
        &mut c.phx1,
        &mut c.phx2,
        &mut c.pvx1,
        &mut c.pvx2,
        &mut c.pex4,
        &mut c.phy1,
        &mut c.phy2,
        &mut c.phy3,
        &mut c.pvy1,
        &mut c.pvy2,
        &mut c.pvy3,
        &mut c.pvy4,
        &mut c.pey3,
        &mut c.pey4,
        &mut c.qhz1,
        &mut c.qhz2,
        &mut c.qhz3,
        &mut c.qhz4,
        &mut c.qdz6,
        &mut c.qdz7,
        &mut c.qez4,
    ] {
        *v = 0.0;
    }
    t
}
