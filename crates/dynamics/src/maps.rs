//! Smooth one-variable maps of the suspension (a quantity vs wheel travel), the damper's
//! force–velocity characteristic, the travel stops and the steering map.

use serde::{Deserialize, Serialize};

use crate::error::DynamicsError;

/// A smooth map `y(s)` of wheel travel `s` (m, positive in bump): a polynomial in the scaled
/// travel `ξ = s / scale_m` on `[min_m, max_m]`, continued as its tangent line outside, so
/// that the map and its derivative are continuous everywhere and bounded in slope.
///
/// The polynomial is the least-squares fit of a sweep (e.g. toe vs travel from the
/// kinematics' loop closure); [`TravelMap::fit`] solves the fit by nalgebra's SVD of the
/// Vandermonde matrix in `ξ` (Golub & Van Loan, *Matrix Computations*, 4th ed., §5.5:
/// least squares by the SVD), well conditioned because `|ξ| ≤ 1` on the sweep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TravelMap {
    /// Coefficients `c_k` of `y = Σ c_k ξ^k`, lowest order first. Unit: that of `y`.
    pub coefficients: Vec<f64>,
    /// Travel scale. Unit: m (positive).
    pub scale_m: f64,
    /// Lower end of the polynomial's range. Unit: m.
    pub min_m: f64,
    /// Upper end of the polynomial's range. Unit: m.
    pub max_m: f64,
}

impl TravelMap {
    /// The map `y = y0 + slope s` (exact everywhere).
    #[must_use]
    pub fn linear(y0: f64, slope: f64) -> Self {
        Self {
            coefficients: vec![y0, slope],
            scale_m: 1.0,
            min_m: -1.0,
            max_m: 1.0,
        }
    }

    /// The least-squares polynomial of `degree` through the points `(travel_m[i], value[i])`.
    /// The travels must be finite, span a positive range and number more than `degree`.
    pub fn fit(travel_m: &[f64], value: &[f64], degree: usize) -> Result<Self, DynamicsError> {
        let bad = |reason: &'static str| DynamicsError::InvalidInput {
            name: "travel map".to_owned(),
            value: travel_m.len() as f64,
            reason,
        };
        if travel_m.len() != value.len() || travel_m.len() <= degree {
            return Err(bad("needs as many values as travels, more than the degree"));
        }
        if travel_m.iter().chain(value).any(|v| !v.is_finite()) {
            return Err(bad("every travel and value must be finite"));
        }
        let min_m = travel_m.iter().copied().fold(f64::INFINITY, f64::min);
        let max_m = travel_m.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let scale_m = min_m.abs().max(max_m.abs());
        if max_m <= min_m || scale_m <= 0.0 {
            return Err(bad("the travels must span a positive range"));
        }
        let a = nalgebra::DMatrix::from_fn(travel_m.len(), degree + 1, |i, k| {
            (travel_m[i] / scale_m).powi(i32::try_from(k).unwrap_or(i32::MAX))
        });
        let b = nalgebra::DVector::from_column_slice(value);
        let c = a
            .svd(true, true)
            .solve(&b, 1e-14)
            .map_err(|_| bad("the least-squares fit failed"))?;
        Ok(Self {
            coefficients: c.iter().copied().collect(),
            scale_m,
            min_m,
            max_m,
        })
    }

    /// The polynomial and its derivative with respect to `ξ` (Horner).
    fn poly(&self, xi: f64) -> (f64, f64) {
        let mut y = 0.0;
        let mut dy = 0.0;
        for &c in self.coefficients.iter().rev() {
            dy = dy * xi + y;
            y = y * xi + c;
        }
        (y, dy)
    }

    /// `(y(s), dy/ds(s))` at travel `s` (m).
    #[must_use]
    pub fn eval(&self, s: f64) -> (f64, f64) {
        let end = s.clamp(self.min_m, self.max_m);
        let (y, dy_dxi) = self.poly(end / self.scale_m);
        continued(s, end, y, dy_dxi, self.scale_m)
    }

    /// `d²y/ds²` at travel `s` (zero on the tangent continuations).
    #[must_use]
    pub fn second_derivative(&self, s: f64) -> f64 {
        self.eval_with_second_derivative(s).2
    }

    /// `(y(s), dy/ds(s), d²y/ds²(s))` at travel `s` (m) in one Horner pass: the values of
    /// [`TravelMap::eval`] and [`TravelMap::second_derivative`] together.
    #[must_use]
    pub fn eval_with_second_derivative(&self, s: f64) -> (f64, f64, f64) {
        let end = s.clamp(self.min_m, self.max_m);
        let xi = end / self.scale_m;
        let mut y = 0.0;
        let mut dy = 0.0;
        let mut d2 = 0.0;
        for &c in self.coefficients.iter().rev() {
            d2 = d2 * xi + 2.0 * dy;
            dy = dy * xi + y;
            y = y * xi + c;
        }
        let (value, slope) = continued(s, end, y, dy, self.scale_m);
        let curvature = curvature(s, self.min_m, self.max_m, d2, self.scale_m * self.scale_m);
        (value, slope, curvature)
    }
}

/// A map's value and slope at travel `s` from its polynomial's value `y` and `ξ`-derivative
/// `dy_dxi` at `end`, `s` clamped into the range: the tangent continuation outside it.
#[inline]
fn continued(s: f64, end: f64, y: f64, dy_dxi: f64, scale_m: f64) -> (f64, f64) {
    let slope = dy_dxi / scale_m;
    (y + slope * (s - end), slope)
}

/// A map's `d²y/ds²` at travel `s` from its polynomial's second `ξ`-derivative `d2`: zero on
/// the tangent continuations outside `[min_m, max_m]`.
#[inline]
fn curvature(s: f64, min_m: f64, max_m: f64, d2: f64, scale_sq: f64) -> f64 {
    if s < min_m || s > max_m {
        0.0
    } else {
        d2 / scale_sq
    }
}

/// Most coefficients of a map in a [`TravelMapSet`] (polynomials of degree 5 and below).
const SET_ROWS: usize = 6;

/// `N` travel maps over one range (the same `scale_m`, `min_m`, `max_m`: maps fitted to one
/// sweep) evaluated together at one travel: the scaled travel once, and the Horner
/// recurrences of all maps side by side over coefficient rows padded with zeros at the high
/// end (a leading zero leaves Horner's recurrence exactly as it was), so that the values are
/// bit for bit those of [`TravelMap::eval`] and [`TravelMap::eval_with_second_derivative`]
/// on each map, in fixed-size loops the compiler unrolls (no loop over a `Vec`).
#[derive(Debug, Clone)]
pub(crate) struct TravelMapSet<const N: usize> {
    /// Coefficient rows, highest order first: `rows[j][m]` of map `m`.
    rows: [[f64; N]; SET_ROWS],
    scale_m: f64,
    min_m: f64,
    max_m: f64,
}

impl<const N: usize> TravelMapSet<N> {
    /// The set of `maps`, or `None` where they do not share one range or one has more than
    /// [`SET_ROWS`] coefficients.
    pub(crate) fn new(maps: [&TravelMap; N]) -> Option<Self> {
        let first = maps.first()?;
        let fits = |m: &&TravelMap| {
            m.scale_m.to_bits() == first.scale_m.to_bits()
                && m.min_m.to_bits() == first.min_m.to_bits()
                && m.max_m.to_bits() == first.max_m.to_bits()
                && m.coefficients.len() <= SET_ROWS
        };
        if !maps.iter().all(fits) {
            return None;
        }
        Some(Self {
            rows: std::array::from_fn(|j| {
                std::array::from_fn(|m| {
                    maps[m]
                        .coefficients
                        .get(SET_ROWS - 1 - j)
                        .copied()
                        .unwrap_or(0.0)
                })
            }),
            scale_m: first.scale_m,
            min_m: first.min_m,
            max_m: first.max_m,
        })
    }

    /// `[(y(s), dy/ds(s))]` of each map at travel `s` (m).
    // Reason: out of line, the values go through memory on their way to the caller.
    #[allow(clippy::inline_always)]
    #[inline(always)]
    pub(crate) fn eval(&self, s: f64) -> [(f64, f64); N] {
        let end = s.clamp(self.min_m, self.max_m);
        let xi = end / self.scale_m;
        let mut y = [0.0; N];
        let mut dy = [0.0; N];
        for row in &self.rows {
            for m in 0..N {
                dy[m] = dy[m] * xi + y[m];
                y[m] = y[m] * xi + row[m];
            }
        }
        std::array::from_fn(|m| continued(s, end, y[m], dy[m], self.scale_m))
    }

    /// `[(y(s), dy/ds(s), d²y/ds²(s))]` of each map at travel `s` (m).
    // Reason: as for `eval`.
    #[allow(clippy::inline_always)]
    #[inline(always)]
    pub(crate) fn eval_with_second_derivative(&self, s: f64) -> [(f64, f64, f64); N] {
        let end = s.clamp(self.min_m, self.max_m);
        let xi = end / self.scale_m;
        let mut y = [0.0; N];
        let mut dy = [0.0; N];
        let mut d2 = [0.0; N];
        for row in &self.rows {
            for m in 0..N {
                d2[m] = d2[m] * xi + 2.0 * dy[m];
                dy[m] = dy[m] * xi + y[m];
                y[m] = y[m] * xi + row[m];
            }
        }
        let scale_sq = self.scale_m * self.scale_m;
        std::array::from_fn(|m| {
            let (value, slope) = continued(s, end, y[m], dy[m], self.scale_m);
            let curvature = curvature(s, self.min_m, self.max_m, d2[m], scale_sq);
            (value, slope, curvature)
        })
    }
}

/// The damper's force along its axis vs its rate of extension.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum DamperCurve {
    /// `F = c v`. Unit of `c`: N s/m (≥ 0).
    Linear {
        /// Damping coefficient, N s/m.
        coefficient_n_s_per_m: f64,
    },
    /// A measured force–velocity table (extension positive, force resisting the motion,
    /// positive in extension): piecewise-linear interpolation, the end segments' slopes
    /// continued outside. Velocities strictly increasing, at least two points, and the curve
    /// through the origin's quadrants (`F v ≥ 0`) so that the damper only dissipates.
    Table {
        /// Rates of extension, m/s, increasing.
        velocity_m_per_s: Vec<f64>,
        /// Forces, N.
        force_n: Vec<f64>,
    },
}

impl DamperCurve {
    /// Check the table's shape (see [`DamperCurve::Table`]).
    pub fn validate(&self) -> Result<(), DynamicsError> {
        match self {
            Self::Linear {
                coefficient_n_s_per_m: c,
            } => non_negative("damper coefficient_n_s_per_m", *c),
            Self::Table {
                velocity_m_per_s: v,
                force_n: f,
            } => {
                let bad = |reason| DynamicsError::InvalidInput {
                    name: "damper table".to_owned(),
                    value: v.len() as f64,
                    reason,
                };
                if v.len() < 2 || v.len() != f.len() {
                    return Err(bad("needs at least two velocities and one force each"));
                }
                if v.iter().chain(f).any(|x| !x.is_finite()) {
                    return Err(bad("every velocity and force must be finite"));
                }
                if v.windows(2).any(|w| w[1] <= w[0]) {
                    return Err(bad("the velocities must increase strictly"));
                }
                if v.iter().zip(f).any(|(v, f)| v * f < 0.0) {
                    return Err(bad("a force must resist the motion (F v >= 0)"));
                }
                Ok(())
            }
        }
    }

    /// The force (N, positive in extension) at rate of extension `v` (m/s).
    #[must_use]
    pub fn force(&self, v: f64) -> f64 {
        match self {
            Self::Linear {
                coefficient_n_s_per_m: c,
            } => c * v,
            Self::Table {
                velocity_m_per_s: vs,
                force_n: fs,
            } => {
                let n = vs.len();
                let i = vs.partition_point(|&x| x < v).clamp(1, n - 1);
                let (v0, v1, f0, f1) = (vs[i - 1], vs[i], fs[i - 1], fs[i]);
                f0 + (f1 - f0) * (v - v0) / (v1 - v0)
            }
        }
    }
}

/// A travel stop (bump or rebound): a progressive spring that acts beyond a travel limit,
/// `F = k1 δ + k3 δ³` with `δ` the travel past the limit (Blundell & Harty, *The Multibody
/// Systems Approach to Vehicle Dynamics*, 2nd ed., 2014, §4.5: jounce and rebound stops as
/// non-linear springs engaging after a clearance).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TravelStop {
    /// Wheel travel at which the stop engages: positive (bump) for a bump stop, negative for
    /// a rebound stop. Unit: m.
    pub engage_travel_m: f64,
    /// Linear rate `k1` at the wheel. Unit: N/m (≥ 0).
    pub linear_rate_n_per_m: f64,
    /// Cubic rate `k3` at the wheel. Unit: N/m³ (≥ 0).
    pub cubic_rate_n_per_m3: f64,
}

impl TravelStop {
    /// `(generalised force on the travel coordinate (N), potential energy (J))` at travel `s`:
    /// the bump stop pushes down (negative) beyond a positive limit, the rebound stop up.
    #[must_use]
    pub fn force_and_energy(&self, s: f64) -> (f64, f64) {
        let d = s - self.engage_travel_m;
        let past = if self.engage_travel_m >= 0.0 {
            d.max(0.0)
        } else {
            d.min(0.0)
        };
        let (k1, k3) = (self.linear_rate_n_per_m, self.cubic_rate_n_per_m3);
        (
            -(k1 * past + k3 * past.powi(3)),
            0.5 * k1 * past * past + 0.25 * k3 * past.powi(4),
        )
    }
}

/// The kinematic steering map: road-wheel steer of the left and right front wheels vs rack
/// travel, a table (piecewise linear, end slopes continued). Steer positive to the left
/// (about +z); rack travel positive where it steers left.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SteeringMap {
    /// Rack travel, m, strictly increasing.
    pub rack_travel_m: Vec<f64>,
    /// Left road-wheel steer at each rack travel, rad.
    pub left_steer_rad: Vec<f64>,
    /// Right road-wheel steer at each rack travel, rad.
    pub right_steer_rad: Vec<f64>,
}

impl SteeringMap {
    /// The linear map of an overall ratio: `δ = θ_sw / ratio` on both wheels, with
    /// `θ_sw = x / c` for a rack of `c` m per pinion radian, tabulated at the two ends
    /// `±max_rack_m`.
    #[must_use]
    pub fn linear(ratio: f64, rack_per_pinion_rad_m: f64, max_rack_m: f64) -> Self {
        let steer = max_rack_m / rack_per_pinion_rad_m / ratio;
        Self {
            rack_travel_m: vec![-max_rack_m, max_rack_m],
            left_steer_rad: vec![-steer, steer],
            right_steer_rad: vec![-steer, steer],
        }
    }

    /// Check the table's shape.
    pub fn validate(&self) -> Result<(), DynamicsError> {
        let x = &self.rack_travel_m;
        let bad = |reason| DynamicsError::InvalidInput {
            name: "steering map".to_owned(),
            value: x.len() as f64,
            reason,
        };
        if x.len() < 2
            || self.left_steer_rad.len() != x.len()
            || self.right_steer_rad.len() != x.len()
        {
            return Err(bad(
                "needs at least two rack travels and a steer of each wheel at each",
            ));
        }
        if x.iter()
            .chain(&self.left_steer_rad)
            .chain(&self.right_steer_rad)
            .any(|v| !v.is_finite())
        {
            return Err(bad("every rack travel and steer must be finite"));
        }
        if x.windows(2).any(|w| w[1] <= w[0]) {
            return Err(bad("the rack travels must increase strictly"));
        }
        Ok(())
    }

    /// `([δ_left, δ_right], [dδ_left/dx, dδ_right/dx])` at rack travel `x` (m).
    #[must_use]
    pub fn steer(&self, x: f64) -> ([f64; 2], [f64; 2]) {
        let xs = &self.rack_travel_m;
        let n = xs.len();
        let i = xs.partition_point(|&v| v < x).clamp(1, n - 1);
        let w = (x - xs[i - 1]) / (xs[i] - xs[i - 1]);
        let one = |ys: &[f64]| {
            let slope = (ys[i] - ys[i - 1]) / (xs[i] - xs[i - 1]);
            (ys[i - 1] + w * (ys[i] - ys[i - 1]), slope)
        };
        let (l, dl) = one(&self.left_steer_rad);
        let (r, dr) = one(&self.right_steer_rad);
        ([l, r], [dl, dr])
    }
}

/// `Ok` when `value` is finite and not negative, else an error naming it.
pub(crate) fn non_negative(name: &str, value: f64) -> Result<(), DynamicsError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(DynamicsError::InvalidInput {
            name: name.to_owned(),
            value,
            reason: "must be finite and not negative",
        })
    }
}

/// `Ok` when `value` is finite and positive, else an error naming it.
pub(crate) fn positive(name: &str, value: f64) -> Result<(), DynamicsError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(DynamicsError::InvalidInput {
            name: name.to_owned(),
            value,
            reason: "must be finite and positive",
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A set gives each map's own values bit for bit, inside the range and on the tangent
    /// continuations, and refuses maps of different ranges.
    #[test]
    fn a_set_of_maps_is_each_map_bit_for_bit() {
        let travel: Vec<f64> = (-16..=16).map(|k| f64::from(k) * 5.0e-3).collect();
        let fit = |f: &dyn Fn(f64) -> f64, degree| {
            let values: Vec<f64> = travel.iter().map(|&s| f(s)).collect();
            TravelMap::fit(&travel, &values, degree).expect("fits")
        };
        let maps = [
            fit(&|s| 0.3 + 0.1 * s - 2.0 * s * s + 7.0 * s.powi(5), 5),
            fit(&|s| (3.0 * s).sin(), 4),
            fit(&|s| -0.02 * s, 1),
        ];
        let set = TravelMapSet::new([&maps[0], &maps[1], &maps[2]]).expect("one range");
        for s in (-120..=120).map(|k| f64::from(k) * 1.0e-3) {
            let with = set.eval_with_second_derivative(s);
            let without = set.eval(s);
            for (m, map) in maps.iter().enumerate() {
                let (y, dy, d2) = map.eval_with_second_derivative(s);
                let (y1, dy1) = map.eval(s);
                assert_eq!(with[m].0.to_bits(), y.to_bits(), "value {m} at {s}");
                assert_eq!(with[m].1.to_bits(), dy.to_bits(), "slope {m} at {s}");
                assert_eq!(with[m].2.to_bits(), d2.to_bits(), "curvature {m} at {s}");
                assert_eq!(without[m].0.to_bits(), y1.to_bits(), "value {m} at {s}");
                assert_eq!(without[m].1.to_bits(), dy1.to_bits(), "slope {m} at {s}");
            }
        }
        let other = TravelMap::linear(0.0, 1.0);
        assert!(TravelMapSet::new([&maps[0], &other]).is_none());
    }
}
