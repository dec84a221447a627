//! `MIN:MAX:STEP`: the one range type of every sweep option (`--freq`, `--lat-acc`,
//! `--travel`, `--range`, and `kandc tyre`'s `--slip-angle-deg`, `--slip-ratio`, which also
//! take one value: [`ValueOrRange`]).
//!
//! Parsing happens in two steps, both bad input (exit 2) naming the option:
//!
//! 1. clap turns the text into a [`Range`] (three finite numbers, negative ones included: the
//!    options take hyphen values, so `--freq -1:2:0.1` reaches this check instead of being read
//!    as an unknown flag `-1`);
//! 2. [`Range::values`] checks it against the option's [`RangeSpec`] (its unit, lowest and
//!    highest value) and the common rules: `STEP > 0`, `MAX >= MIN`, at most [`MAX_POINTS`]
//!    values; every message speaks the option's own unit (`--travel` in mm).

use std::fmt;
use std::str::FromStr;

use crate::failure::show;

/// Most values a range may hold (`(MAX - MIN) / STEP + 1`), the same for every option: each
/// value is one solve (a frequency point, an equilibrium, a loop closure), so 100 000 of them
/// stay within seconds to a minute and a few megabytes of output.
pub(crate) const MAX_POINTS: usize = 100_000;

/// What one range option accepts.
#[derive(Debug, Clone, Copy)]
pub(crate) struct RangeSpec {
    /// The option as typed, e.g. `--freq`.
    pub(crate) flag: &'static str,
    /// Unit of the numbers the user types, e.g. `Hz`.
    pub(crate) unit: &'static str,
    /// Lowest value allowed for MIN, in `unit`.
    pub(crate) lowest: f64,
    /// Highest value allowed for MAX, in `unit`.
    pub(crate) highest: f64,
    /// Factor from `unit` to the SI value the computation takes (1e-3 for mm, 1 otherwise).
    pub(crate) to_si: f64,
}

/// `kandc frf --freq`: 0 to 1000 Hz (the handling model's frequency-response limit).
pub(crate) const FREQ: RangeSpec = RangeSpec {
    flag: "--freq",
    unit: "Hz",
    lowest: 0.0,
    // The handling model's highest frequency of a response (`kandc_handling3dof::tf` refuses
    // frequencies above it, naming its own `freq_hz`; the option refuses them first).
    highest: 1_000.0,
    to_si: 1.0,
};

/// `kandc steady --lat-acc`: 0 to 5 g (left turn; no tyre holds 5 g).
pub(crate) const LAT_ACC: RangeSpec = RangeSpec {
    flag: "--lat-acc",
    unit: "g",
    lowest: 0.0,
    highest: 5.0,
    to_si: 1.0,
};

/// `kandc kinematics --travel`: -500 to 500 mm of wheel travel (positive in bump; a road
/// wheel's travel is about +-100 mm, the linkage's reach is checked by the solver).
pub(crate) const TRAVEL: RangeSpec = RangeSpec {
    flag: "--travel",
    unit: "mm",
    lowest: -500.0,
    highest: 500.0,
    to_si: 1e-3,
};

/// `kandc compliance --range` for a force: -50 000 to 50 000 N at the tyre (about five times
/// a heavy car's wheel load).
pub(crate) const LOAD_FORCE: RangeSpec = RangeSpec {
    flag: "--range",
    unit: "N",
    lowest: -50_000.0,
    highest: 50_000.0,
    to_si: 1.0,
};

/// `kandc compliance --range` for the aligning torque: -5000 to 5000 N m.
pub(crate) const LOAD_TORQUE: RangeSpec = RangeSpec {
    flag: "--range",
    unit: "N m",
    lowest: -5_000.0,
    highest: 5_000.0,
    to_si: 1.0,
};

/// `kandc tyre --slip-angle-deg`: -90 to 90 degrees (the Magic Formula's `tan α` is
/// unbounded at ±90°; the command refuses exactly ±90 itself).
pub(crate) const SLIP_ANGLE: RangeSpec = RangeSpec {
    flag: "--slip-angle-deg",
    unit: "deg",
    lowest: -90.0,
    highest: 90.0,
    to_si: 1.0,
};

/// `kandc tyre --slip-ratio`: any finite slip ratio (dimensionless; the tyre file's own
/// validity range clamps it, and the command says so).
pub(crate) const SLIP_RATIO: RangeSpec = RangeSpec {
    flag: "--slip-ratio",
    unit: "",
    lowest: f64::NEG_INFINITY,
    highest: f64::INFINITY,
    to_si: 1.0,
};

/// A sweep option that also takes one value: `A` or `MIN:MAX:STEP`; one value `A` is the
/// range `A:A:1` (checked by [`Range::values`] like any other, and named `A` in messages).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ValueOrRange {
    range: Range,
    single: bool,
}

impl ValueOrRange {
    /// The values, checked against `spec` and in SI, as [`Range::values`].
    pub(crate) fn values(&self, spec: &RangeSpec) -> Result<Vec<f64>, RangeError> {
        self.range.values(spec).map_err(|e| match e {
            RangeError::Refused { flag, reason, .. } if self.single => RangeError::Refused {
                flag,
                range: self.to_string() + if spec.unit.is_empty() { "" } else { " " } + spec.unit,
                reason,
            },
            other => other,
        })
    }
}

impl fmt::Display for ValueOrRange {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.single {
            f.write_str(&show(self.range.min))
        } else {
            self.range.fmt(f)
        }
    }
}

impl FromStr for ValueOrRange {
    type Err = RangeError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        if s.contains(':') {
            return s.parse().map(|range| Self {
                range,
                single: false,
            });
        }
        let v: f64 = s
            .trim()
            .parse()
            .map_err(|_| RangeError::NotValue { text: s.to_owned() })?;
        if !v.is_finite() {
            return Err(RangeError::NotFinite {
                text: s.to_owned(),
                what: "the value",
            });
        }
        Ok(Self {
            range: Range {
                min: v,
                max: v,
                step: 1.0,
            },
            single: true,
        })
    }
}

/// A parsed `MIN:MAX:STEP`, in the option's unit (not yet checked against its [`RangeSpec`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Range {
    /// First value.
    pub(crate) min: f64,
    /// Last value (inclusive within 1e-9 of a step).
    pub(crate) max: f64,
    /// Spacing.
    pub(crate) step: f64,
}

/// Why a range was refused.
#[derive(Debug, thiserror::Error)]
pub(crate) enum RangeError {
    /// Not three numbers separated by `:`.
    #[error("`{text}` is not MIN:MAX:STEP (three numbers, e.g. -80:80:5)")]
    Syntax {
        /// The text given.
        text: String,
    },
    /// Neither one number nor `MIN:MAX:STEP` (an option that takes either).
    #[error("`{text}` is neither a number nor MIN:MAX:STEP (e.g. 2.5 or -10:10:0.5)")]
    NotValue {
        /// The text given.
        text: String,
    },
    /// A number is infinite or not a number.
    #[error("`{text}`: {what} is not finite")]
    NotFinite {
        /// The text given.
        text: String,
        /// `MIN`, `MAX` or `STEP`.
        what: &'static str,
    },
    /// Outside what the option accepts, or not a usable range.
    #[error("{flag} {range} is not allowed: {reason}")]
    Refused {
        /// The option.
        flag: &'static str,
        /// The range as given, in the option's unit.
        range: String,
        /// Why, in the option's unit.
        reason: String,
    },
}

impl FromStr for Range {
    type Err = RangeError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let syntax = || RangeError::Syntax { text: s.to_owned() };
        let parts: Vec<&str> = s.split(':').collect();
        let [min, max, step] = parts.as_slice() else {
            return Err(syntax());
        };
        let num = |what: &'static str, p: &str| -> Result<f64, RangeError> {
            let v: f64 = p.trim().parse().map_err(|_| syntax())?;
            if v.is_finite() {
                Ok(v)
            } else {
                Err(RangeError::NotFinite {
                    text: s.to_owned(),
                    what,
                })
            }
        };
        Ok(Self {
            min: num("MIN", min)?,
            max: num("MAX", max)?,
            step: num("STEP", step)?,
        })
    }
}

impl fmt::Display for Range {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}:{}:{}",
            show(self.min),
            show(self.max),
            show(self.step)
        )
    }
}

impl Range {
    /// `min, min + step, ...` up to `max` (inclusive within 1e-9 of a step), checked against
    /// `spec` and converted to SI (`spec.to_si`).
    pub(crate) fn values(&self, spec: &RangeSpec) -> Result<Vec<f64>, RangeError> {
        // A value with the option's unit, `-1 Hz`; a dimensionless option has none, `-1`.
        let u = |v: f64| {
            if spec.unit.is_empty() {
                show(v)
            } else {
                format!("{} {}", show(v), spec.unit)
            }
        };
        let refuse = |reason: String| RangeError::Refused {
            flag: spec.flag,
            range: if spec.unit.is_empty() {
                self.to_string()
            } else {
                format!("{self} {}", spec.unit)
            },
            reason,
        };
        if self.min < spec.lowest {
            return Err(refuse(format!(
                "MIN {} is below the lowest allowed, {}",
                u(self.min),
                u(spec.lowest)
            )));
        }
        if self.max > spec.highest {
            return Err(refuse(format!(
                "MAX {} is above the highest allowed, {}",
                u(self.max),
                u(spec.highest)
            )));
        }
        if self.step <= 0.0 {
            return Err(refuse(format!(
                "STEP {} must be greater than {}",
                u(self.step),
                u(0.0)
            )));
        }
        if self.max < self.min {
            return Err(refuse(format!(
                "MAX {} is below MIN {}",
                u(self.max),
                u(self.min)
            )));
        }
        let n = ((self.max - self.min) / self.step + 1e-9).floor();
        // Reason: a bound check on a float count; MAX_POINTS is far below 2^53.
        #[allow(clippy::cast_precision_loss)]
        if n + 1.0 > MAX_POINTS as f64 {
            return Err(refuse(format!(
                "{} values, at most {MAX_POINTS} (a larger STEP or a shorter range)",
                show(n + 1.0)
            )));
        }
        // Reason: n is a non-negative whole number below MAX_POINTS (checked above).
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let n = n as usize;
        Ok((0..=n)
            .map(|i| (self.min + self.step * i as f64) * spec.to_si)
            .collect())
    }
}

#[cfg(test)]
// Reason: the values compared are exact binary fractions or the decimal literals themselves.
#[allow(clippy::float_cmp)]
mod tests {
    use super::*;

    fn values(text: &str, spec: &RangeSpec) -> Result<Vec<f64>, String> {
        text.parse::<Range>()
            .map_err(|e| e.to_string())?
            .values(spec)
            .map_err(|e| e.to_string())
    }

    #[test]
    fn values_are_min_plus_whole_steps_in_si() {
        assert_eq!(
            values("0:1:0.25", &FREQ).unwrap(),
            vec![0.0, 0.25, 0.5, 0.75, 1.0]
        );
        // -80:80:5 mm: 33 travels, -0.08 m to 0.08 m.
        let t = values("-80:80:5", &TRAVEL).unwrap();
        assert_eq!(t.len(), 33);
        assert!((t[0] + 0.08).abs() < 1e-15 && (t[32] - 0.08).abs() < 1e-12);
        // A last value that misses MAX by rounding only is kept (0.1 * 3 = 0.30000000000000004).
        assert_eq!(values("0:0.3:0.1", &LAT_ACC).unwrap().len(), 4);
    }

    #[test]
    fn refusals_name_the_option_in_its_own_unit() {
        for (text, spec, words) in [
            (
                "-1:2:0.1",
                &FREQ,
                "--freq -1:2:0.1 Hz is not allowed: MIN -1 Hz is below",
            ),
            (
                "0:1001:1",
                &FREQ,
                "MAX 1001 Hz is above the highest allowed, 1000 Hz",
            ),
            ("-1.2:1:0.1", &LAT_ACC, "--lat-acc"),
            (
                "-800:80:5",
                &TRAVEL,
                "MIN -800 mm is below the lowest allowed, -500 mm",
            ),
            ("-80:80:0", &TRAVEL, "STEP 0 mm must be greater than 0 mm"),
            ("80:-80:5", &TRAVEL, "MAX -80 mm is below MIN 80 mm"),
            ("0:1000:0.001", &FREQ, "1.000001e6 values, at most 100000"),
            ("-150:150:10", &LOAD_FORCE, ""),
            ("-6000:0:10", &LOAD_TORQUE, "MIN -6000 N m"),
            (
                "-95:0:1",
                &SLIP_ANGLE,
                "--slip-angle-deg -95:0:1 deg is not allowed: MIN -95 deg is below",
            ),
            (
                "0.3:-0.3:0.1",
                &SLIP_RATIO,
                "--slip-ratio 0.3:-0.3:0.1 is not allowed: MAX -0.3 is below MIN 0.3",
            ),
            ("-1e9:1e9:1", &SLIP_RATIO, "2.000000e9 values"),
        ] {
            let got = values(text, spec);
            if words.is_empty() {
                assert!(got.is_ok(), "{text}: {got:?}");
            } else {
                let e = got.unwrap_err();
                assert!(e.contains(words), "{text}: {e}");
            }
        }
    }

    #[test]
    fn one_value_is_a_range_of_one() {
        let one = |t: &str, spec| t.parse::<ValueOrRange>().map(|v| v.values(spec));
        assert_eq!(one("2.5", &SLIP_RATIO).unwrap().unwrap(), vec![2.5]);
        assert_eq!(one(" -4 ", &SLIP_ANGLE).unwrap().unwrap(), vec![-4.0]);
        assert_eq!(one("-10:10:5", &SLIP_ANGLE).unwrap().unwrap().len(), 5);
        let e = one("95", &SLIP_ANGLE).unwrap().unwrap_err().to_string();
        assert!(
            e.contains("MAX 95 deg is above the highest allowed, 90 deg"),
            "{e}"
        );
        for bad in ["", "a", "1e"] {
            let e = bad.parse::<ValueOrRange>().unwrap_err().to_string();
            assert!(
                e.contains("neither a number nor MIN:MAX:STEP"),
                "{bad}: {e}"
            );
        }
        let e = "inf".parse::<ValueOrRange>().unwrap_err().to_string();
        assert!(e.ends_with("the value is not finite"), "{e}");
        assert!("1:2".parse::<ValueOrRange>().is_err());
    }

    #[test]
    fn syntax_and_non_finite_values_are_refused_without_nan_in_the_message() {
        for bad in ["0:1", "1:2:3:4", "a:1:1", "", "0:1:x"] {
            let e = bad.parse::<Range>().unwrap_err().to_string();
            assert!(e.contains("is not MIN:MAX:STEP"), "{bad}: {e}");
        }
        for (bad, what) in [("NaN:1:1", "MIN"), ("0:inf:1", "MAX"), ("0:1:-inf", "STEP")] {
            let e = bad.parse::<Range>().unwrap_err().to_string();
            assert!(e.ends_with(&format!("{what} is not finite")), "{bad}: {e}");
        }
        // A huge number is shown in exponent form, not as 300 digits.
        let e = values("0:1e300:1", &FREQ).unwrap_err();
        assert!(e.contains("MAX 1.000000e300 Hz"), "{e}");
    }
}
