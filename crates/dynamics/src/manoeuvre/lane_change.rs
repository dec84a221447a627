//! ISO 3888-2:2011 severe lane change (obstacle avoidance): the track as data, the
//! entry speed, and the preview driver on the track's centre line.
//!
//! # The track (ISO 3888-2:2011, Table 1 and Figure 1)
//!
//! Five sections, 61 m in all, with the vehicle width `W` (m):
//!
//! | section | length | lane width |
//! |---|---|---|
//! | 1 (entry lane) | 12 m | `1.1 W + 0.25` |
//! | 2 (lane change) | 13.5 m | - |
//! | 3 (side lane) | 11 m | `W + 1` |
//! | 4 (lane change) | 12.5 m | - |
//! | 5 (exit lane) | 12 m | `1.3 W + 0.25`, at least 3 m |
//!
//! Lane 3 lies to the left: its right limit is 1 m left of lane 1's left limit. Lanes 1 and
//! 5 share their right limit. Course frame here: x from the entry gate (the start of
//! section 1) along the track, y to the left, lane 1 centred on y = 0.
//!
//! The lane limits are marked by cones whose base circles are tangent to them (ISO 3888-2
//! clause 4.2): each cone's centre lies a base radius outside the limit. We place
//! `cones_per_limit` cones evenly along each limit of each lane, its ends included (5 by
//! default: 3 m apart on lanes 1 and 5, 2.75 m on lane 3).
//!
//! # The run
//!
//! The vehicle starts `run_up_m` before the entry gate, at the entry speed, centred in
//! lane 1; the speed controller holds the entry speed until the front of the body passes
//! the gate, then releases the throttle (ISO 3888-2:2011 annex A: the accelerator is released
//! at the entry of the track and the car coasts through it).
//!
//! # The driver's line ([`Track::plan`])
//!
//! A test driver walks the course and picks a line before driving it. Here the line is a
//! level in each lane joined by two quintic smooth steps
//! `y_a + (y_b - y_a)(10 s^3 - 15 s^4 + 6 s^5)`, `s` the fraction of the step (zero slope
//! and curvature at both ends, so the steering starts and ends without a jump; a cosine
//! step, of lower peak curvature for its length, turns the body more steeply at mid-step
//! and must be shorter to clear the cones: its lines come out more curved). Its peak
//! curvature is `(10 / sqrt 3) |y_b - y_a| / D^2` for a step of length `D`, so the peak
//! lateral acceleration it asks at speed `u` is `u^2` times that: the planner picks, among
//! a grid of levels (each lane's free width, lane width less body width less two margins,
//! in quarters) and of step windows (starts and ends every 0.5 m around each lane change,
//! the steps kept apart by lane 3), the line of least peak curvature along which the body
//! outline, carried with its heading along the line's tangent, clears every cone by the
//! margin ([`PLAN_MARGIN_M`]). The line depends on the track and the body only, not on the
//! car's grip or speed: a car too fast for it strikes cones, as the test means.
//!
//! The lanes are narrow: for a 1.76 m wide saloon the least peak curvature any line of the
//! centre of mass can have (the line sampled every 0.25 m, its heading along the tangent,
//! the body's sides at each cone's station within the lane limits to first order in the
//! heading: a linear programme in the samples) is about 0.020 /m, so at 80 km/h even that
//! ideal, bang-bang line asks about 10 m/s^2; the quintic lines of the planner ask
//! 0.033-0.036 /m. A saloon on tyres of friction about 1 passes this driver's run near
//! 55-60 km/h.

use serde::{Deserialize, Serialize};

use super::error::{ManoeuvreError, non_negative, positive};
use super::step::speed;
use super::{Run, VehicleInfo};
use crate::driver::{
    ManoeuvreDriver, Neuromuscular, Path, PathFollower, PreviewGains, Release, SpeedController,
    SpeedGains, SpeedPlan,
};

/// Section lengths of ISO 3888-2:2011 Table 1, m.
pub const SECTION_LENGTHS_M: [f64; 5] = [12.0, 13.5, 11.0, 12.5, 12.0];
/// Lateral offset between lane 1's left limit and lane 3's right limit, m.
pub const LANE_OFFSET_M: f64 = 1.0;

/// Spacing of the reference line's points, m.
pub const REFERENCE_STEP_M: f64 = 0.25;
/// The driver's margin: its line keeps the body this far from every cone's base, and this
/// far inside each lane's limits, m.
pub const PLAN_MARGIN_M: f64 = 0.05;
/// Grid of the planner's step windows, m.
pub const PLAN_GRID_M: f64 = 0.5;
/// How many of the latest failing (station, cone) pairs the planner tries first on the
/// next window (on the reference saloon's track, 94 % of the windows fail at one of four).
pub const HINTS_KEPT: usize = 4;
/// Peak of the quintic smooth step's second derivative in `s`, `10 / sqrt 3` (at
/// `s = (3 -/+ sqrt 3) / 6`).
pub const STEP_PEAK_CURVATURE: f64 = 5.773_502_691_896_258;

/// The quintic smooth step `10 s^3 - 15 s^4 + 6 s^5` on `s` clamped to `[0, 1]`, and its
/// derivative in `s`.
fn smooth_step(s: f64) -> (f64, f64) {
    let s = s.clamp(0.0, 1.0);
    (
        s * s * s * (10.0 - 15.0 * s + 6.0 * s * s),
        30.0 * s * s * (1.0 - s) * (1.0 - s),
    )
}

/// The body outline: a rectangle around the centre of mass (lengths in m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Body {
    /// Width, m.
    pub width_m: f64,
    /// Length, m.
    pub length_m: f64,
    /// From the centre of mass forward to the front, m.
    pub cg_to_front_m: f64,
}

impl Body {
    /// The outline of `v`.
    #[must_use]
    pub fn of(v: &VehicleInfo) -> Self {
        Self {
            width_m: v.body_width_m,
            length_m: v.body_length_m,
            cg_to_front_m: v.cg_to_front_m,
        }
    }

    /// Distance from point `(px, py)` to the body with its centre of mass at `(x, y)` and
    /// heading `yaw` (course frame, m, rad), 0 inside.
    #[must_use]
    pub fn distance_m(&self, x: f64, y: f64, yaw: f64, px: f64, py: f64) -> f64 {
        let (s, c) = yaw.sin_cos();
        let (dx, dy) = (px - x, py - y);
        let (lx, ly) = (c * dx + s * dy, -s * dx + c * dy);
        let rear = self.cg_to_front_m - self.length_m;
        let ex = (rear - lx).max(lx - self.cg_to_front_m).max(0.0);
        let ey = (ly.abs() - 0.5 * self.width_m).max(0.0);
        ex.hypot(ey)
    }
}

/// The driver's line through the track ([`Track::plan`]): a level per lane and a quintic
/// step window between consecutive lanes (course frame, m).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Plan {
    /// The centre of mass's y in lanes 1, 3 and 5, m.
    pub levels_m: [f64; 3],
    /// `(start, end)` x of the steps from lane 1 to 3 and from lane 3 to 5, m.
    pub windows_m: [(f64, f64); 2],
    /// The line's peak curvature, 1/m.
    pub peak_curvature_per_m: f64,
}

impl Plan {
    /// The line's y and heading (rad) at `x`.
    #[must_use]
    pub fn at(&self, x: f64) -> (f64, f64) {
        let mut y = self.levels_m[0];
        let mut slope = 0.0;
        for (i, &(xa, xb)) in self.windows_m.iter().enumerate() {
            let h = self.levels_m[i + 1] - self.levels_m[i];
            let (f, df) = smooth_step((x - xa) / (xb - xa));
            y += h * f;
            slope += h * df / (xb - xa);
        }
        (y, slope.atan())
    }

    /// The line as a [`Path`], sampled every [`REFERENCE_STEP_M`] from `x0` to `x1`.
    #[must_use]
    pub fn path(&self, x0: f64, x1: f64) -> Path {
        // Bounded: a track of tens of m in 0.25 m steps.
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let n = ((x1 - x0) / REFERENCE_STEP_M).ceil().max(1.0) as usize;
        let points = (0..=n)
            .map(|i| {
                let x = x0 + (x1 - x0) * i as f64 / n as f64;
                (x, self.at(x).0)
            })
            .collect();
        Path::CentreLine { points }
    }
}

/// One coned lane: its x range and its right and left limits (course frame), m.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Lane {
    /// Start, m.
    pub x_start_m: f64,
    /// End, m.
    pub x_end_m: f64,
    /// Right limit (the lower y), m.
    pub y_right_m: f64,
    /// Left limit, m.
    pub y_left_m: f64,
}

impl Lane {
    /// The lane's width, m.
    #[must_use]
    pub fn width_m(&self) -> f64 {
        self.y_left_m - self.y_right_m
    }

    /// The lane's centre, m.
    #[must_use]
    pub fn centre_m(&self) -> f64 {
        0.5 * (self.y_left_m + self.y_right_m)
    }
}

/// A cone: centre and base radius, m (course frame).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Cone {
    /// x, m.
    pub x_m: f64,
    /// y, m.
    pub y_m: f64,
    /// Base radius, m.
    pub radius_m: f64,
}

/// The ISO 3888-2 track for a vehicle width (module doc).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Track {
    /// Lanes 1, 3 and 5.
    pub lanes: [Lane; 3],
    /// Every cone.
    pub cones: Vec<Cone>,
}

impl Track {
    /// The track for vehicle width `width_m` (module doc), with `cones_per_limit` cones of
    /// base radius `cone_radius_m` on each limit of each lane.
    pub fn iso3888_2(
        width_m: f64,
        cones_per_limit: usize,
        cone_radius_m: f64,
    ) -> Result<Self, ManoeuvreError> {
        let w = positive("body_width_m", width_m)?;
        let r = non_negative("cone_radius_m", cone_radius_m)?;
        if cones_per_limit < 2 {
            return Err(ManoeuvreError::InvalidSetting {
                name: "cones_per_limit",
                value: cones_per_limit as f64,
                allowed: "must be at least 2 (each lane's ends)",
            });
        }
        let [l1, l2, l3, l4, l5] = SECTION_LENGTHS_M;
        let w1 = 1.1 * w + 0.25;
        let w3 = w + 1.0;
        let w5 = (1.3 * w + 0.25).max(3.0);
        let lane1 = Lane {
            x_start_m: 0.0,
            x_end_m: l1,
            y_right_m: -0.5 * w1,
            y_left_m: 0.5 * w1,
        };
        let x3 = l1 + l2;
        let lane3 = Lane {
            x_start_m: x3,
            x_end_m: x3 + l3,
            y_right_m: lane1.y_left_m + LANE_OFFSET_M,
            y_left_m: lane1.y_left_m + LANE_OFFSET_M + w3,
        };
        let x5 = x3 + l3 + l4;
        let lane5 = Lane {
            x_start_m: x5,
            x_end_m: x5 + l5,
            y_right_m: lane1.y_right_m,
            y_left_m: lane1.y_right_m + w5,
        };
        let lanes = [lane1, lane3, lane5];
        let mut cones = Vec::new();
        for lane in &lanes {
            for i in 0..cones_per_limit {
                let x = lane.x_start_m
                    + (lane.x_end_m - lane.x_start_m) * i as f64 / (cones_per_limit - 1) as f64;
                cones.push(Cone {
                    x_m: x,
                    y_m: lane.y_right_m - r,
                    radius_m: r,
                });
                cones.push(Cone {
                    x_m: x,
                    y_m: lane.y_left_m + r,
                    radius_m: r,
                });
            }
        }
        Ok(Self { lanes, cones })
    }

    /// The end of the track (the end of lane 5), m.
    #[must_use]
    pub fn end_m(&self) -> f64 {
        self.lanes[2].x_end_m
    }

    /// Whether the body clears the cones' bases by `margin` (m) while its centre of mass
    /// follows one quintic step from `(xa, ya)` to `(xb, yb)` (heading along the tangent),
    /// sampled every [`REFERENCE_STEP_M`] from a body length before to a body length after:
    /// the clearance at every sample from every cone within a body length is at least
    /// `margin`.
    ///
    /// The answer is known at the first (station, cone) pair closer than `margin`, and most
    /// windows of the planner's grid fail where one of the windows just before them failed
    /// (the same cone, the same station): `hints` holds the latest [`HINTS_KEPT`] failing
    /// pairs, `(x, cone index)`, most recent first. They are tried first, each at this
    /// window's station nearest its `x`, then every pair in order; a failure moves its pair
    /// to the front. Every pair tried is one of the scan's, so the answer is the scan's.
    fn step_clears(
        &self,
        body: &Body,
        from: (f64, f64),
        to: (f64, f64),
        margin: f64,
        hints: &mut Vec<(f64, usize)>,
    ) -> bool {
        let ((xa, ya), (xb, yb)) = (from, to);
        let (d, h) = (xb - xa, yb - ya);
        // Bounded: a few hundred stations.
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let n = ((d + 2.0 * body.length_m) / REFERENCE_STEP_M).max(0.0) as usize + 2;
        let mut xs = Vec::with_capacity(n);
        let mut x = xa - body.length_m;
        while x <= xb + body.length_m {
            xs.push(x);
            x += REFERENCE_STEP_M;
        }
        if xs.is_empty() {
            return true;
        }
        // The station nearest x (the stations' spacing is REFERENCE_STEP_M to rounding).
        let station = |x: f64| {
            let k = ((x - xs[0]) / REFERENCE_STEP_M).round().max(0.0);
            // Bounded: a station of the few hundred of one step.
            #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
            let k = k as usize;
            k.min(xs.len() - 1)
        };
        // The centre of mass's y and heading at station x.
        let pose = |x: f64| {
            let (f, df) = smooth_step((x - xa) / d);
            (ya + h * f, (h * df / d).atan())
        };
        let fails = |x: f64, (y, yaw): (f64, f64), c: &Cone| {
            (c.x_m - x).abs() <= body.length_m + c.radius_m
                && body.distance_m(x, y, yaw, c.x_m, c.y_m) - c.radius_m < margin
        };
        for k in 0..hints.len() {
            let (hx, hc) = hints[k];
            if let Some(&x) = xs.get(station(hx))
                && fails(x, pose(x), &self.cones[hc])
            {
                hints[..=k].rotate_right(1);
                return false;
            }
        }
        for &x in &xs {
            let p = pose(x);
            if let Some(i) = self.cones.iter().position(|c| fails(x, p, c)) {
                if hints.len() == HINTS_KEPT {
                    hints.pop();
                }
                hints.insert(0, (x, i));
                return false;
            }
        }
        true
    }

    /// The step from level `ya` to level `yb` of least peak curvature, its start in
    /// `starts` and its end in `ends` (m), that clears the cones by `margin` (module doc):
    /// `(start, end)` and its peak curvature, or `None` when no window of the grid clears
    /// them.
    fn best_step(
        &self,
        body: &Body,
        (ya, yb): (f64, f64),
        starts: (f64, f64),
        ends: (f64, f64),
        margin: f64,
    ) -> Option<((f64, f64), f64)> {
        let (starts, ends) = (grid(starts.0, starts.1), grid(ends.0, ends.1));
        let mut windows: Vec<(f64, f64)> = starts
            .iter()
            .flat_map(|&xa| ends.iter().map(move |&xb| (xa, xb)))
            .filter(|&(xa, xb)| xb > xa + PLAN_GRID_M)
            .collect();
        // Longest first: the first that clears has the least peak curvature; ties keep the
        // grid's order (deterministic).
        windows.sort_by(|p, q| (q.1 - q.0).total_cmp(&(p.1 - p.0)));
        let mut hints = Vec::with_capacity(HINTS_KEPT);
        windows
            .into_iter()
            .find(|&(xa, xb)| self.step_clears(body, (xa, ya), (xb, yb), margin, &mut hints))
            .map(|(xa, xb)| {
                let d = xb - xa;
                ((xa, xb), STEP_PEAK_CURVATURE * (yb - ya).abs() / (d * d))
            })
    }

    /// The least clearance (m) of the body from the cones' bases along the whole line
    /// `plan` (heading along the tangent), sampled every [`REFERENCE_STEP_M`].
    #[must_use]
    pub fn clearance_m(&self, body: &Body, plan: &Plan) -> f64 {
        let mut least = f64::INFINITY;
        let mut x = self.lanes[0].x_start_m - body.length_m;
        while x <= self.end_m() + body.length_m {
            let (y, yaw) = plan.at(x);
            for c in &self.cones {
                if (c.x_m - x).abs() <= body.length_m + c.radius_m {
                    least = least.min(body.distance_m(x, y, yaw, c.x_m, c.y_m) - c.radius_m);
                }
            }
            x += REFERENCE_STEP_M;
        }
        least
    }

    /// The driver's line for `body` (module doc), `None` when no line of the grid clears
    /// the cones by [`PLAN_MARGIN_M`].
    ///
    /// The search: for each level in lane 3, the first step (from a level of lane 1) starts
    /// between 8 m before and 5.5 m past lane 1's end and ends between 5.5 m before lane 3
    /// and its middle; the second (to a level of lane 5) starts between lane 3's middle and
    /// 5.5 m past its end and ends between 5.5 m before and 8 m into lane 5. Each step is
    /// the least curved that clears the cones alone; the line of least peak curvature whose
    /// whole length clears them wins.
    #[must_use]
    pub fn plan(&self, body: &Body) -> Option<Plan> {
        let margin = PLAN_MARGIN_M;
        let (early, late) = (8.0, 5.5);
        // Each lane's levels, from the side that shortens the shifts (left in lanes 1 and 5,
        // right in lane 3) across the free width in quarters.
        let levels = |i: usize| -> [f64; 5] {
            let l = self.lanes[i];
            let free = l.width_m() - body.width_m - 2.0 * margin;
            if free < 0.0 {
                return [l.centre_m(); 5];
            }
            let (near, towards) = if i == 1 {
                (l.y_right_m + 0.5 * body.width_m + margin, 1.0)
            } else {
                (l.y_left_m - 0.5 * body.width_m - margin, -1.0)
            };
            [0.0, 0.25, 0.5, 0.75, 1.0].map(|f| near + towards * f * free)
        };
        let (l1, l3, l5) = (levels(0), levels(1), levels(2));
        let [lane1, lane3, lane5] = self.lanes;
        let mut candidates = Vec::new();
        let mid = 0.5 * (lane3.x_start_m + lane3.x_end_m);
        for &y3 in &l3 {
            let first = l1
                .iter()
                .filter_map(|&y1| {
                    let s = self.best_step(
                        body,
                        (y1, y3),
                        (lane1.x_end_m - early, lane1.x_end_m + late),
                        (lane3.x_start_m - late, mid),
                        margin,
                    )?;
                    Some((y1, s))
                })
                .min_by(|p, q| p.1.1.total_cmp(&q.1.1));
            let second = l5
                .iter()
                .filter_map(|&y5| {
                    let s = self.best_step(
                        body,
                        (y3, y5),
                        (mid, lane3.x_end_m + late),
                        (lane5.x_start_m - late, lane5.x_start_m + early),
                        margin,
                    )?;
                    Some((y5, s))
                })
                .min_by(|p, q| p.1.1.total_cmp(&q.1.1));
            if let (Some((y1, (w1, k1))), Some((y5, (w2, k2)))) = (first, second) {
                candidates.push(Plan {
                    levels_m: [y1, y3, y5],
                    windows_m: [w1, w2],
                    peak_curvature_per_m: k1.max(k2),
                });
            }
        }
        candidates.sort_by(|p, q| p.peak_curvature_per_m.total_cmp(&q.peak_curvature_per_m));
        candidates
            .into_iter()
            .find(|p| self.clearance_m(body, p) >= margin)
    }
}

/// The points from `a` to `b` every [`PLAN_GRID_M`].
fn grid(a: f64, b: f64) -> Vec<f64> {
    // Bounded: a few tens of points.
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let n = ((b - a) / PLAN_GRID_M).round().max(0.0) as usize;
    (0..=n).map(|i| a + PLAN_GRID_M * i as f64).collect()
}

/// The ISO 3888-2 lane change at an entry speed (module doc).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct LaneChange {
    /// Entry speed, m/s.
    pub speed_m_per_s: f64,
    /// Distance from the start to the entry gate, m.
    pub run_up_m: f64,
    /// Distance driven beyond the end of the track, m.
    pub run_out_m: f64,
    /// Cones on each limit of each lane.
    pub cones_per_limit: usize,
    /// Cone base radius, m.
    pub cone_radius_m: f64,
    /// The driver's gains.
    pub driver: PreviewGains,
    /// The driver's arms: steering-rate limit and neuromuscular lag.
    pub arms: Neuromuscular,
}

impl Default for LaneChange {
    /// 80 km/h, 30 m of run-up, 20 m beyond the track, 5 cones per limit of 0.15 m base
    /// radius. The driver: preview time 0.45 s (at least 3 m), no integral action (a
    /// transient manoeuvre: no steady path error to remove), and the arms of
    /// [`Neuromuscular::default`]. The preview time is set by the car's own lag: the
    /// lateral acceleration of a saloon follows the steering by about 0.1-0.15 s at the
    /// frequencies of the lane change (0.5-1 Hz), the arms add 0.1 s, and a pure-pursuit
    /// preview of time `T_p` leads the line by about `T_p / 2` (the chord to a point `u T_p`
    /// ahead has the curvature of the line about halfway there): `T_p / 2` near their sum.
    /// (Shorter previews, 0.25-0.35 s, drive the single-track car of the tests into
    /// steering oscillation at the rate limit; 0.45 s passes it from a lower speed up.)
    fn default() -> Self {
        Self {
            speed_m_per_s: 80.0 / 3.6,
            run_up_m: 30.0,
            run_out_m: 20.0,
            cones_per_limit: 5,
            cone_radius_m: 0.15,
            driver: PreviewGains {
                preview_time_s: 0.45,
                min_preview_m: 3.0,
                integral_rad_per_m_s: 0.0,
            },
            arms: Neuromuscular::default(),
        }
    }
}

impl LaneChange {
    /// The track for `v`.
    pub fn track(&self, v: &VehicleInfo) -> Result<Track, ManoeuvreError> {
        Track::iso3888_2(v.body_width_m, self.cones_per_limit, self.cone_radius_m)
    }

    /// The run's duration at the entry speed, s.
    #[must_use]
    pub fn duration_s(&self) -> f64 {
        let length: f64 = SECTION_LENGTHS_M.iter().sum();
        (self.run_up_m + length + self.run_out_m) / self.speed_m_per_s
    }

    /// Check the settings.
    pub fn validate(&self) -> Result<(), ManoeuvreError> {
        speed("speed_m_per_s", self.speed_m_per_s)?;
        positive("run_up_m", self.run_up_m)?;
        non_negative("run_out_m", self.run_out_m)?;
        non_negative("cone_radius_m", self.cone_radius_m)?;
        non_negative("arms.lag_s", self.arms.lag_s)?;
        positive("arms.max_rate_rad_per_s", self.arms.max_rate_rad_per_s)?;
        positive("driver.preview_time_s", self.driver.preview_time_s)?;
        positive("driver.min_preview_m", self.driver.min_preview_m)?;
        non_negative(
            "driver.integral_rad_per_m_s",
            self.driver.integral_rad_per_m_s,
        )?;
        super::step::duration("speed_m_per_s", self.duration_s())?;
        Ok(())
    }

    /// The driver's line for `v` ([`Track::plan`]).
    pub fn plan(&self, v: &VehicleInfo) -> Result<Plan, ManoeuvreError> {
        self.track(v)?
            .plan(&Body::of(v))
            .ok_or(ManoeuvreError::InvalidSetting {
                name: "body_width_m",
                value: v.body_width_m,
                allowed: "a body that fits the lanes with the driver's margin",
            })
    }

    pub(crate) fn run(&self, v: &VehicleInfo) -> Result<Run, ManoeuvreError> {
        let track = self.track(v)?;
        let plan = self.plan(v)?;
        let speed = SpeedController::new(
            SpeedPlan::Hold {
                speed_m_per_s: self.speed_m_per_s,
            },
            SpeedGains::default(),
            *v,
        );
        Ok(Run {
            initial_speed_m_per_s: self.speed_m_per_s,
            duration_s: self.duration_s(),
            driver: ManoeuvreDriver::PathFollower(
                PathFollower::new(
                    plan.path(-self.run_up_m, track.end_m() + self.run_out_m),
                    self.driver,
                    *v,
                    speed,
                    Release::FrontPasses { x_m: 0.0 },
                    -self.run_up_m,
                )
                .with_arms(self.arms),
            ),
        })
    }
}
