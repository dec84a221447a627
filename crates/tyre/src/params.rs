//! A parsed `.tir` file: the PAC2002 parameter set, the keys it lacks and the keys the model
//! does not read.

use crate::coefficients::{Coefficients, index_of};
use crate::error::Error;
use crate::tir::{Entry, TirTable, Value, lex};
use crate::units::{Units, dimension_factor, units};

/// The file versions this crate evaluates, in words (used in error messages and docs).
pub const SUPPORTED_VERSIONS: &str = "PROPERTY_FILE_FORMAT = 'PAC2002', or FITTYP = 6 (MF-Tyre 5.2, with PROPERTY_FILE_FORMAT 'MF-TYRE' or none); \
MF-Tyre 6.1/6.2 (FITTYP 61, 62) and older formats (PAC89, PAC94, FITTYP 5) are not supported";

/// Which model version the file declares (both are evaluated by the same PAC2002 equations).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FileVersion {
    /// `PROPERTY_FILE_FORMAT = 'PAC2002'` (Adams/Tire, Chrono).
    Pac2002,
    /// `FITTYP = 6`: TNO MF-Tyre 5.2 (the PAC2002 equations).
    MfTyre52,
}

/// The side of the vehicle the tyre was measured on (`TYRESIDE`). The coefficients describe
/// that tyre in its own TYDEX W axes; a tyre mounted on the other side is its mirror image
/// (see [`crate::Pac2002::evaluate_mounted`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TyreSide {
    /// `TYRESIDE = 'LEFT'` (also the value taken when the key is absent).
    Left,
    /// `TYRESIDE = 'RIGHT'`.
    Right,
}

/// Validity ranges of the fit (the `*_RANGE` sections), SI. An absent bound is infinite
/// (no clamping on that side). Inputs outside are clamped into the range before evaluation,
/// as MF-Tyre does, and the evaluation says which ([`crate::Clamped`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// `FZMIN`, N.
    pub fz_min_n: f64,
    /// `FZMAX`, N.
    pub fz_max_n: f64,
    /// `KPUMIN`, 1.
    pub slip_ratio_min: f64,
    /// `KPUMAX`, 1.
    pub slip_ratio_max: f64,
    /// `ALPMIN`, rad.
    pub slip_angle_min_rad: f64,
    /// `ALPMAX`, rad.
    pub slip_angle_max_rad: f64,
    /// `CAMMIN`, rad.
    pub camber_min_rad: f64,
    /// `CAMMAX`, rad.
    pub camber_max_rad: f64,
}

impl Default for Limits {
    /// No limits.
    fn default() -> Self {
        Self {
            fz_min_n: 0.0,
            fz_max_n: f64::INFINITY,
            slip_ratio_min: f64::NEG_INFINITY,
            slip_ratio_max: f64::INFINITY,
            slip_angle_min_rad: f64::NEG_INFINITY,
            slip_angle_max_rad: f64::INFINITY,
            camber_min_rad: f64::NEG_INFINITY,
            camber_max_rad: f64::INFINITY,
        }
    }
}

/// A PAC2002 (MF-Tyre 5.2) tyre: everything the steady-state and relaxation equations read,
/// in SI. Build it with [`parse_tir`]; evaluate it with [`Pac2002::evaluate`] and the
/// stiffness methods.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pac2002 {
    /// The version the file declares.
    pub version: FileVersion,
    /// `TYRESIDE`: the side the coefficients were measured on.
    pub tyre_side: TyreSide,
    /// `FNOMIN`: nominal load `Fz0`, N.
    pub nominal_load_n: f64,
    /// `UNLOADED_RADIUS`: free tyre radius `R0`, m.
    pub unloaded_radius_m: f64,
    /// `LONGVL`: measurement speed `V0`, m/s (reference speed of the rolling resistance).
    pub measurement_speed_m_per_s: f64,
    /// The validity ranges.
    pub limits: Limits,
    /// The Magic Formula coefficients and scaling factors.
    pub coefficients: Coefficients,
}

/// A key of the file the PAC2002 model does not read, kept as written.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnusedEntry {
    /// Its section, upper-case.
    pub section: &'static str,
    /// The key, upper-case.
    pub key: String,
    /// The value as written (no unit conversion).
    pub value: String,
    /// Line number, 1-based.
    pub line: usize,
}

/// The result of [`parse_tir`]: the tyre, and what the file lacks or holds beyond it.
#[derive(Debug, Clone, PartialEq)]
pub struct TirFile {
    /// The tyre.
    pub tyre: Pac2002,
    /// Keys the model reads that the file does not give, in [`Coefficients::KEYS`] order
    /// followed by the absent optional keys (`TYRESIDE`, range bounds). Each took its default
    /// (see the crate docs' missing-coefficient policy).
    pub absent: Vec<&'static str>,
    /// Keys of the file the model does not read (vertical stiffness, dimensions other than
    /// the radius, MF 6.x pressure terms, …), in file order.
    pub unused: Vec<UnusedEntry>,
    /// Table sections (e.g. `[SHAPE]`), which the model does not read either.
    pub tables: Vec<TirTable>,
}

/// The scalar keys outside [`Coefficients`] the model reads: `(SI value, line)` of each.
struct Scalars {
    fnomin: Option<(f64, usize)>,
    radius: Option<(f64, usize)>,
    longvl: Option<(f64, usize)>,
    limits: [Option<(f64, usize)>; 8],
}

const LIMIT_KEYS: [&str; 8] = [
    "FZMIN", "FZMAX", "KPUMIN", "KPUMAX", "ALPMIN", "ALPMAX", "CAMMIN", "CAMMAX",
];

/// The version keys and the tyre side: `(value, line)` of each.
#[derive(Default)]
struct ModelKeys<'a> {
    format: Option<(&'a str, usize)>,
    fittyp: Option<(f64, usize)>,
    side: Option<(TyreSide, usize)>,
}

fn text<'a>(e: &Entry<'a>, expected: &'static str) -> Result<&'a str, Error> {
    match e.value {
        Value::Text(t) => Ok(t),
        Value::Number(_) => Err(Error::WrongType {
            line: e.line,
            key: e.key.clone().into_owned(),
            expected,
        }),
    }
}

fn num(e: &Entry<'_>) -> Result<f64, Error> {
    match e.value {
        Value::Number(v) => Ok(v),
        Value::Text(_) => Err(Error::WrongType {
            line: e.line,
            key: e.key.clone().into_owned(),
            expected: "a number (not in quotes)",
        }),
    }
}

/// Read a `.tir` file's text into a [`Pac2002`] tyre (see the crate docs for the format, the
/// supported versions and the missing-coefficient policy).
pub fn parse_tir(text_in: &str) -> Result<TirFile, Error> {
    let lexed = lex(text_in)?;
    let u = units(&lexed.entries)?;
    let mut values = [0.0; Coefficients::KEYS.len()];
    for (v, (_, default)) in values.iter_mut().zip(Coefficients::KEYS) {
        *v = *default;
    }
    let mut seen = [0_usize; Coefficients::KEYS.len()];
    let mut s = Scalars {
        fnomin: None,
        radius: None,
        longvl: None,
        limits: [None; 8],
    };
    let mut model = ModelKeys::default();
    let mut unused: Vec<UnusedEntry> = Vec::new();
    let mut other_lines: Vec<(&str, usize)> = Vec::new();
    for e in &lexed.entries {
        let key = &*e.key;
        if let Some(slot) = index_of(key) {
            if seen[slot] != 0 {
                return Err(duplicate(e, seen[slot]));
            }
            seen[slot] = e.line;
            values[slot] = num(e)?;
            continue;
        }
        if let Some(&(_, first)) = other_lines.iter().find(|(k, _)| *k == key) {
            return Err(duplicate(e, first));
        }
        other_lines.push((key, e.line));
        read_other(e, &u, &mut s, &mut model, &mut unused)?;
    }
    let version = version(&model)?;
    let mut absent: Vec<&'static str> = Coefficients::KEYS
        .iter()
        .zip(&seen)
        .filter(|(_, line)| **line == 0)
        .map(|((k, _), _)| *k)
        .collect();
    for (key, why) in REQUIRED_COEFFICIENTS {
        if absent.contains(&key) {
            return Err(Error::RequiredKeyAbsent { key, why });
        }
    }
    let tyre_side = model.side.map_or_else(
        || {
            absent.push("TYRESIDE");
            TyreSide::Left
        },
        |(side, _)| side,
    );
    let limits = limits(&s.limits, &mut absent)?;
    let tyre = Pac2002 {
        version,
        tyre_side,
        nominal_load_n: positive(
            s.fnomin,
            "FNOMIN",
            "the nominal load every load is relative to",
        )?,
        unloaded_radius_m: positive(
            s.radius,
            "UNLOADED_RADIUS",
            "the trail, residual torque and relaxation lengths scale with it",
        )?,
        measurement_speed_m_per_s: positive(
            s.longvl,
            "LONGVL",
            "the reference speed of the rolling resistance",
        )?,
        limits,
        coefficients: Coefficients::from_values(&values),
    };
    check_divisors(&tyre.coefficients, &seen)?;
    Ok(TirFile {
        tyre,
        absent,
        unused,
        tables: lexed.tables,
    })
}

/// A key outside [`Coefficients`]: a scalar the model reads, or an unused key.
fn read_other<'a>(
    e: &Entry<'a>,
    u: &Units,
    s: &mut Scalars,
    model: &mut ModelKeys<'a>,
    unused: &mut Vec<UnusedEntry>,
) -> Result<(), Error> {
    let key = &*e.key;
    let si = |v: f64| v * dimension_factor(key, u).unwrap_or(1.0);
    match key {
        "FNOMIN" => s.fnomin = Some((si(num(e)?), e.line)),
        "UNLOADED_RADIUS" => s.radius = Some((si(num(e)?), e.line)),
        "LONGVL" => s.longvl = Some((si(num(e)?), e.line)),
        "PROPERTY_FILE_FORMAT" => {
            model.format = Some((text(e, "a name in quotes, e.g. 'PAC2002'")?, e.line));
        }
        "FITTYP" => model.fittyp = Some((num(e)?, e.line)),
        "TYRESIDE" => {
            let t = text(e, "'LEFT' or 'RIGHT'")?;
            let side = if t.eq_ignore_ascii_case("LEFT") {
                TyreSide::Left
            } else if t.eq_ignore_ascii_case("RIGHT") {
                TyreSide::Right
            } else {
                return Err(Error::WrongType {
                    line: e.line,
                    key: key.to_owned(),
                    expected: "'LEFT' or 'RIGHT'",
                });
            };
            model.side = Some((side, e.line));
        }
        _ => {
            if let Some(i) = LIMIT_KEYS.iter().position(|k| *k == key) {
                s.limits[i] = Some((si(num(e)?), e.line));
            } else if e.section != "UNITS" || !is_unit_key(key) {
                unused.push(UnusedEntry {
                    section: e.section,
                    key: key.to_owned(),
                    value: e.raw.to_owned(),
                    line: e.line,
                });
            }
        }
    }
    Ok(())
}

fn is_unit_key(key: &str) -> bool {
    ["LENGTH", "FORCE", "ANGLE", "MASS", "TIME", "PRESSURE"].contains(&key)
}

fn duplicate(e: &Entry<'_>, first_line: usize) -> Error {
    Error::DuplicateKey {
        line: e.line,
        key: e.key.clone().into_owned(),
        first_line,
    }
}

/// Coefficients without which the Magic Formula has no peak or no slope (the policy's zero
/// would divide by zero or give no force at all): a file lacking one is refused.
const REQUIRED_COEFFICIENTS: [(&str, &str); 7] = [
    ("PCX1", "the shape factor of Fx"),
    ("PDX1", "the friction coefficient of Fx"),
    ("PKX1", "the longitudinal slip stiffness"),
    ("PCY1", "the shape factor of Fy"),
    ("PDY1", "the friction coefficient of Fy"),
    ("PKY1", "the cornering stiffness"),
    ("PKY2", "the load of the cornering-stiffness peak"),
];

fn version(m: &ModelKeys<'_>) -> Result<FileVersion, Error> {
    let unsupported = |key: &'static str, value: String, line: usize| Error::UnsupportedVersion {
        line,
        key,
        value,
        supported: SUPPORTED_VERSIONS,
    };
    let fittyp_is_6 = |f: Option<(f64, usize)>| -> Result<bool, Error> {
        match f {
            None => Ok(false),
            Some((6.0, _)) => Ok(true),
            Some((v, line)) => Err(unsupported("FITTYP", format!("{v}"), line)),
        }
    };
    match m.format {
        Some((f, _)) if f.eq_ignore_ascii_case("PAC2002") => {
            fittyp_is_6(m.fittyp)?;
            Ok(FileVersion::Pac2002)
        }
        Some((f, line))
            if ["MF-TYRE", "MF_TYRE", "MFTYRE"]
                .iter()
                .any(|n| n.eq_ignore_ascii_case(f)) =>
        {
            if fittyp_is_6(m.fittyp)? {
                Ok(FileVersion::MfTyre52)
            } else {
                Err(unsupported(
                    "PROPERTY_FILE_FORMAT",
                    format!("'{f}' without FITTYP"),
                    line,
                ))
            }
        }
        Some((f, line)) => Err(unsupported("PROPERTY_FILE_FORMAT", format!("'{f}'"), line)),
        None if fittyp_is_6(m.fittyp)? => Ok(FileVersion::MfTyre52),
        None => Err(Error::MissingVersion {
            supported: SUPPORTED_VERSIONS,
        }),
    }
}

fn positive(v: Option<(f64, usize)>, key: &'static str, why: &'static str) -> Result<f64, Error> {
    match v {
        None => Err(Error::RequiredKeyAbsent { key, why }),
        Some((v, _)) if v > 0.0 => Ok(v),
        Some((value, line)) => Err(Error::InvalidValue {
            line,
            key,
            value,
            reason: "it must be greater than zero",
        }),
    }
}

fn limits(
    given: &[Option<(f64, usize)>; 8],
    absent: &mut Vec<&'static str>,
) -> Result<Limits, Error> {
    let d = Limits::default();
    let defaults = [
        d.fz_min_n,
        d.fz_max_n,
        d.slip_ratio_min,
        d.slip_ratio_max,
        d.slip_angle_min_rad,
        d.slip_angle_max_rad,
        d.camber_min_rad,
        d.camber_max_rad,
    ];
    let mut v = defaults;
    for (i, g) in given.iter().enumerate() {
        match g {
            Some((x, _)) => v[i] = *x,
            None => absent.push(LIMIT_KEYS[i]),
        }
    }
    if let Some((fz_min, line)) = given[0]
        && fz_min < 0.0
    {
        return Err(Error::InvalidValue {
            line,
            key: "FZMIN",
            value: fz_min,
            reason: "a load range starts at zero or above",
        });
    }
    for pair in 0..4 {
        let (lo, hi) = (v[2 * pair], v[2 * pair + 1]);
        if lo > hi {
            let (value, line) = given[2 * pair + 1].or(given[2 * pair]).unwrap_or((hi, 0));
            return Err(Error::InvalidValue {
                line,
                key: LIMIT_KEYS[2 * pair + 1],
                value,
                reason: "the maximum of a validity range must not be below its minimum",
            });
        }
    }
    Ok(Limits {
        fz_min_n: v[0],
        fz_max_n: v[1],
        slip_ratio_min: v[2],
        slip_ratio_max: v[3],
        slip_angle_min_rad: v[4],
        slip_angle_max_rad: v[5],
        camber_min_rad: v[6],
        camber_max_rad: v[7],
    })
}

/// Coefficients the equations divide by: `LFZO` (every load is relative to `LFZO·FNOMIN`),
/// `PKY2` (4.E25) and `LMUY` (4.E40, 4.E45) must not be zero.
fn check_divisors(c: &Coefficients, seen: &[usize]) -> Result<(), Error> {
    let line_of = |key: &str| {
        Coefficients::KEYS
            .iter()
            .position(|(k, _)| *k == key)
            .map_or(0, |i| seen[i])
    };
    for (key, value, reason) in [
        (
            "LFZO",
            c.lfzo,
            "the scaled nominal load LFZO·FNOMIN must be greater than zero",
        ),
        (
            "PKY2",
            c.pky2,
            "the cornering stiffness divides by it (4.E25)",
        ),
        (
            "LMUY",
            c.lmuy,
            "the trail and residual-torque slopes divide by it (4.E40, 4.E45)",
        ),
    ] {
        let bad = if key == "LFZO" {
            value <= 0.0
        } else {
            value == 0.0
        };
        if bad {
            return Err(Error::InvalidValue {
                line: line_of(key),
                key,
                value,
                reason,
            });
        }
    }
    Ok(())
}
