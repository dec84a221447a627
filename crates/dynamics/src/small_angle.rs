//! Sines, cosines, arctangents and arcsines of the small angles the derivative meets (the
//! wheels' steer and lean, the body's roll and pitch, slip angles, inclinations, compliance
//! deflections) by their Taylor series, the library's functions beyond the series' range:
//! to rounding the library's values, at a fraction of a call's cost (the derivative made 35
//! library `sin_cos` calls per evaluation before).

/// Largest magnitude of an angle (rad) whose sine and cosine [`sin_cos`] takes from their
/// Taylor series.
const SERIES_ANGLE_RAD: f64 = 0.1;

/// `(sin x, cos x)` of an angle `x` (rad). Below [`SERIES_ANGLE_RAD`] in magnitude from the
/// Taylor series (Abramowitz & Stegun, *Handbook of Mathematical Functions*, 1964, 4.3.65 and
/// 4.3.66) to the terms in `x⁹` and `x¹⁰`, whose remainders (below `x¹¹/11!` and `x¹²/12!`:
/// 3e-19 and 2e-21 at 0.1 rad) lie far under a unit in the last place, so that the result
/// is the library's to rounding; above it the library's `sin_cos`. The wheels' steer and
/// lean and the body's roll and pitch are such small angles: the series costs a fifth of the
/// library's call.
#[must_use]
pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
    if x.abs() > SERIES_ANGLE_RAD {
        return x.sin_cos();
    }
    let x2 = x * x;
    let sin = x + x
        * x2
        * (-1.0 / 6.0 + x2 * (1.0 / 120.0 + x2 * (-1.0 / 5040.0 + x2 * (1.0 / 362_880.0))));
    let cos = 1.0
        + x2 * (-0.5
            + x2 * (1.0 / 24.0
                + x2 * (-1.0 / 720.0 + x2 * (1.0 / 40320.0 + x2 * (-1.0 / 3_628_800.0)))));
    (sin, cos)
}

/// Largest magnitude of an increment (rad) whose sine and cosine [`sin_cos_added`] takes
/// from the shorter series.
const SHORT_SERIES_ANGLE_RAD: f64 = 0.01;

/// `(sin(a + d), cos(a + d))` from `(sin a, cos a)` and a small increment `d` (rad) by the
/// angle-addition formulas (Abramowitz & Stegun 1964, 4.3.16 and 4.3.17): a compliance
/// deflection (mrad) of a steered wheel costs no library call whatever its steer. The
/// increment's sine and cosine below [`SHORT_SERIES_ANGLE_RAD`] from the series to `d⁷` and
/// `d⁶` (remainders below `d⁹/9!` and `d⁸/8!`: 3e-24 and 3e-21 at 0.01 rad), else
/// [`sin_cos`].
#[must_use]
pub(crate) fn sin_cos_added(a: (f64, f64), d: f64) -> (f64, f64) {
    let (sa, ca) = a;
    let (sd, cd) = if d.abs() > SHORT_SERIES_ANGLE_RAD {
        sin_cos(d)
    } else {
        let d2 = d * d;
        (
            d + d * d2 * (-1.0 / 6.0 + d2 * (1.0 / 120.0 + d2 * (-1.0 / 5040.0))),
            1.0 + d2 * (-0.5 + d2 * (1.0 / 24.0 + d2 * (-1.0 / 720.0))),
        )
    };
    (sa * cd + ca * sd, ca * cd - sa * sd)
}

/// `atan x`. Below [`SERIES_ANGLE_RAD`] in magnitude from its Taylor series (Abramowitz &
/// Stegun 1964, 4.4.42) to the term in `x¹⁷`, whose remainder (below `x¹⁹/19`: 5e-21 at
/// 0.1) lies far under a unit in the last place; above it the library's. A wheel's slip
/// angle is such a small argument outside the limit.
#[must_use]
pub(crate) fn atan(x: f64) -> f64 {
    if x.abs() > SERIES_ANGLE_RAD {
        return x.atan();
    }
    let x2 = x * x;
    let tail = -1.0 / 3.0
        + x2 * (1.0 / 5.0
            + x2 * (-1.0 / 7.0
                + x2 * (1.0 / 9.0
                    + x2 * (-1.0 / 11.0
                        + x2 * (1.0 / 13.0 + x2 * (-1.0 / 15.0 + x2 * (1.0 / 17.0)))))));
    x + x * x2 * tail
}

/// `asin x`. Below [`SERIES_ANGLE_RAD`] in magnitude from its Taylor series (Abramowitz &
/// Stegun 1964, 4.4.40) to the term in `x¹⁵`, whose remainder (below `0.012 x¹⁷`: 1.2e-19
/// at 0.1) lies far under a unit in the last place; above it the library's. A wheel's
/// inclination is such a small argument.
#[must_use]
pub(crate) fn asin(x: f64) -> f64 {
    if x.abs() > SERIES_ANGLE_RAD {
        return x.asin();
    }
    let x2 = x * x;
    let tail = 1.0 / 6.0
        + x2 * (3.0 / 40.0
            + x2 * (5.0 / 112.0
                + x2 * (35.0 / 1152.0
                    + x2 * (63.0 / 2816.0 + x2 * (231.0 / 13312.0 + x2 * (143.0 / 10240.0))))));
    x + x * x2 * tail
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Angles inside and beyond the series' range, rad.
    fn angles() -> impl Iterator<Item = f64> {
        (-300..=300)
            .map(|k| f64::from(k) * 1.0e-3)
            .chain([0.5, -1.3, 2.9, 1.0e-9])
    }

    /// The series agree with the library's functions to rounding (two units in the last
    /// place of a value of order one, or of the argument for the odd functions).
    #[test]
    fn small_angle_series_agree_with_the_library() {
        for x in angles() {
            let (s, c) = sin_cos(x);
            let scale = x.abs().max(f64::MIN_POSITIVE);
            assert!((s - x.sin()).abs() <= 2.0 * f64::EPSILON * scale, "sin {x}");
            assert!((c - x.cos()).abs() <= 2.0 * f64::EPSILON, "cos {x}");
            let t = x.clamp(-1.0, 1.0);
            assert!(
                (asin(t) - t.asin()).abs() <= 2.0 * f64::EPSILON * scale,
                "asin {x}"
            );
            assert!(
                (atan(x) - x.atan()).abs() <= 2.0 * f64::EPSILON * scale,
                "atan {x}"
            );
        }
    }

    /// The angle-addition form agrees with the library's sine and cosine of the sum, for
    /// increments in both series' ranges and beyond.
    #[test]
    fn added_increment_agrees_with_the_library() {
        for a in [0.0_f64, 0.04, -0.3, 1.2, -2.5] {
            for d in angles() {
                let (s, c) = sin_cos_added(a.sin_cos(), d);
                assert!(
                    (s - (a + d).sin()).abs() <= 4.0 * f64::EPSILON,
                    "sin {a} + {d}"
                );
                assert!(
                    (c - (a + d).cos()).abs() <= 4.0 * f64::EPSILON,
                    "cos {a} + {d}"
                );
            }
        }
    }
}
