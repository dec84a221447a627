//! The `[UNITS]` section: the factor that turns each of the file's units into SI.
//!
//! The Magic Formula coefficients themselves (`PCX1`, `PKY1`, the scaling factors, …) are
//! dimensionless by definition (slip angle and camber in radians, loads relative to the
//! nominal load), so the units apply only to the dimensioned keys: lengths
//! (`UNLOADED_RADIUS`), forces (`FNOMIN`, `FZMIN`, `FZMAX`), angles (`ALPMIN`, `ALPMAX`,
//! `CAMMIN`, `CAMMAX`) and speeds (`LONGVL`, length/time).

use std::f64::consts::PI;

use crate::error::Error;
use crate::tir::{Entry, Value};

/// SI factors of the file's units: a value `v` in the file is `v * factor` in SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Units {
    /// To m.
    pub(crate) length: f64,
    /// To N.
    pub(crate) force: f64,
    /// To rad.
    pub(crate) angle: f64,
    /// To s.
    pub(crate) time: f64,
}

impl Default for Units {
    fn default() -> Self {
        Self {
            length: 1.0,
            force: 1.0,
            angle: 1.0,
            time: 1.0,
        }
    }
}

type Table = &'static [(&'static [&'static str], f64)];

const LENGTH: Table = &[
    (&["meter", "meters", "metre", "m"], 1.0),
    (&["millimeter", "millimeters", "millimetre", "mm"], 1e-3),
    (&["centimeter", "centimeters", "centimetre", "cm"], 1e-2),
    (&["kilometer", "kilometers", "kilometre", "km"], 1e3),
    (&["inch", "inches", "in"], 0.0254),
    (&["foot", "feet", "ft"], 0.3048),
    (&["mile", "miles"], 1609.344),
];
const FORCE: Table = &[
    (&["newton", "newtons", "n"], 1.0),
    (&["kilonewton", "kilonewtons", "kn"], 1e3),
    (&["pound_force", "lbf"], 4.448_221_615_260_5),
    (&["kpound_force", "klbf"], 4_448.221_615_260_5),
    (&["kilogram_force", "kg_force", "kgf"], 9.806_65),
    (&["ounce_force", "ozf"], 0.278_013_850_953_781_2),
    (&["dyne", "dynes"], 1e-5),
];
const ANGLE: Table = &[
    (&["radian", "radians", "rad"], 1.0),
    (&["degree", "degrees", "deg"], PI / 180.0),
];
const MASS: Table = &[
    (&["kg", "kilogram", "kilograms"], 1.0),
    (&["gram", "grams", "g"], 1e-3),
    (&["tonne", "tonnes", "megagram"], 1e3),
    (&["pound_mass", "lbm"], 0.453_592_37),
    (&["kpound_mass", "klbm"], 453.592_37),
    (&["slug", "slugs"], 14.593_902_937_206_4),
    (&["ounce_mass", "ozm"], 0.028_349_523_125),
];
const TIME: Table = &[
    (&["second", "seconds", "sec", "s"], 1.0),
    (&["millisecond", "milliseconds", "ms"], 1e-3),
    (&["minute", "minutes", "min"], 60.0),
    (&["hour", "hours", "hr", "h"], 3600.0),
];
const PRESSURE: Table = &[
    (&["pascal", "pascals", "pa"], 1.0),
    (&["kilopascal", "kpa"], 1e3),
    (&["megapascal", "mpa"], 1e6),
    (&["bar"], 1e5),
    (&["psi"], 6_894.757_293_168),
    (&["atm", "atmosphere"], 101_325.0),
];

fn lookup(table: Table, unit: &str) -> Option<f64> {
    table
        .iter()
        .find(|(names, _)| names.iter().any(|n| n.eq_ignore_ascii_case(unit)))
        .map(|&(_, f)| f)
}

/// The factors of the `[UNITS]` entries among `entries` (absent units are SI). Every unit key
/// must be a quoted name from the tables above; an unknown unit key in `[UNITS]` is left to
/// the caller's list of unused keys.
pub(crate) fn units(entries: &[Entry<'_>]) -> Result<Units, Error> {
    let mut u = Units::default();
    for e in entries.iter().filter(|e| e.section == "UNITS") {
        let (table, supported): (Table, &'static str) = match &*e.key {
            "LENGTH" => (
                LENGTH,
                "meter, millimeter, centimeter, kilometer, inch, foot, mile",
            ),
            "FORCE" => (
                FORCE,
                "newton, kilonewton, pound_force, kpound_force, kg_force, ounce_force, dyne",
            ),
            "ANGLE" => (ANGLE, "radian, degree"),
            "MASS" => (
                MASS,
                "kg, gram, tonne, pound_mass, kpound_mass, slug, ounce_mass",
            ),
            "TIME" => (TIME, "second, millisecond, minute, hour"),
            "PRESSURE" => (PRESSURE, "pascal, kpa, mpa, bar, psi, atm"),
            _ => continue,
        };
        let Value::Text(unit) = e.value else {
            return Err(Error::WrongType {
                line: e.line,
                key: e.key.clone().into_owned(),
                expected: "a unit name in quotes, e.g. 'meter'",
            });
        };
        let factor = lookup(table, unit).ok_or_else(|| Error::UnknownUnit {
            line: e.line,
            key: e.key.clone().into_owned(),
            unit: unit.to_owned(),
            supported,
        })?;
        match &*e.key {
            "LENGTH" => u.length = factor,
            "FORCE" => u.force = factor,
            "ANGLE" => u.angle = factor,
            "TIME" => u.time = factor,
            _ => {}
        }
    }
    Ok(u)
}

/// The SI factor of a dimensioned key, or `None` for a dimensionless one.
pub(crate) fn dimension_factor(key: &str, u: &Units) -> Option<f64> {
    match key {
        "UNLOADED_RADIUS" => Some(u.length),
        "FNOMIN" | "FZMIN" | "FZMAX" => Some(u.force),
        "ALPMIN" | "ALPMAX" | "CAMMIN" | "CAMMAX" => Some(u.angle),
        "LONGVL" => Some(u.length / u.time),
        _ => None,
    }
}

#[cfg(test)]
// Reason: the values compared are exact (defaults, conversion factors as written).
#[allow(clippy::float_cmp)]
mod tests {
    use super::*;
    use crate::tir::lex;

    #[test]
    fn units_convert_to_si() {
        let l =
            lex("[UNITS]\nLENGTH = 'mm'\nFORCE = 'kilonewton'\nANGLE = 'degree'\nTIME = 'hour'\n")
                .unwrap();
        let u = units(&l.entries).unwrap();
        assert_eq!(u.length, 1e-3);
        assert_eq!(u.force, 1e3);
        assert_eq!(u.angle, PI / 180.0);
        // km/h: 1000 m / 3600 s.
        let kmh = lex("[UNITS]\nLENGTH = 'km'\nTIME = 'hour'\n").unwrap();
        let u = units(&kmh.entries).unwrap();
        assert!((dimension_factor("LONGVL", &u).unwrap() - 1.0 / 3.6).abs() < 1e-15);
    }

    #[test]
    fn an_unknown_unit_names_its_line() {
        let l = lex("[UNITS]\nFORCE = 'stone'\n").unwrap();
        assert!(matches!(
            units(&l.entries),
            Err(Error::UnknownUnit { line: 2, ref key, ref unit, .. }) if key == "FORCE" && unit == "stone"
        ));
    }
}
