//! An independent implementation of the K&C-aware lateral/yaw/roll model and of the objectives
//! f1...f6, written from the textbooks and docs/objectives.md without the crate's model code,
//! and the crate's objectives checked against it: given the same coefficients the two agree
//! to rounding (1e-9 relative; f4 to 1e-6, the tolerance of the peak search).
//!
//! Of the crate, only the public parameter types (`VehicleParams`, `AxleParams`: names, units,
//! signs; `at_speed`), the documented example parameters (`example::example_sedan`) and the
//! result under test (`objectives`, `PeakLocation`) are used. Nothing here calls the crate's
//! model, effective-stiffness helpers, transfer functions, frequency response or phase
//! unwrapping.
//!
//! # The model (derived here)
//!
//! Segel (1956) yaw-roll model as written by Abe, *Vehicle Handling Dynamics*, 2nd ed., ch. 7,
//! in ISO 8855 axes (x forward, y left, z up). States: sideslip `beta` and yaw rate `r`
//! (positive left), roll `phi` about the roll axis (positive about +x: right side down, the sign
//! a left turn produces). The sprung mass `m_s` has its CG `h_s` above the roll axis; the roll
//! axis point below the CG moves with `v = V beta`, so its lateral acceleration is
//! `a_y = V (beta' + r)` and the sprung CG's is `a_y - h_s phi''` (small angles: a point at
//! height `h` above the axis moves to `y = -h sin phi`). Newton-Euler:
//!
//! ```text
//! lateral: m V (beta' + r) - m_s h_s phi''                  = Y_f + Y_r
//! yaw:     I_z r' - I_xz phi''                               = l_f Y_f - l_r Y_r
//! roll:    I_phi phi'' - I_xz r' - m_s h_s V (beta' + r)     = -(K_phi - m_s g h_s) phi - C_phi phi'
//! ```
//!
//! `I_xz = integral x z dm` enters as in Euler's equations with a product of inertia
//! (`N = I_z r' - I_xz p'`, `L = I_x p' - I_xz r'`), so the mass matrix on `(v', r', phi'')`,
//! `[[m, 0, -m_s h_s], [0, I_z, -I_xz], [-m_s h_s, -I_xz, I_phi]]`, is symmetric. The roll
//! equation's `m_s h_s a_y` term is the moment about the roll axis of the d'Alembert force of
//! the accelerating axis point: a left turn (`a_y > 0`) drives `phi > 0`. Gravity acting on the
//! displaced sprung CG (`y = -h_s phi`) gives `+m_s g h_s phi`: it destabilises roll (paper
//! eq 73's sign; eq 72's `+m_s g h_s` is a slip). `I_phi` is about the roll axis (the crate's
//! field doc). The lever arms are `l_f = a`, `l_r = b`, or `a - t_f` and `b + t_r` when the
//! tyres' aligning moments `M_z = -t F_y` are put into the yaw equation. `a_y` is the
//! acceleration of the roll-axis point below the CG (Segel's and Abe's output), not that of a
//! body-fixed accelerometer (which would add `-h phi''` and `g phi`).
//!
//! # The tyre forces with K&C (Milliken RCVD ch. 5 and 18; Pacejka ch. 1; docs/, K&C coupling)
//!
//! Per wheel: slip angle `alpha = delta_w - beta - x r / V` with `x = a` (front) or `-b` (rear)
//! and the wheel's steer `delta_w = delta + epsilon phi + s F_y` (road-wheel steer `delta` at
//! the front only, roll steer `epsilon`, compliance steer `s = d delta/d F_y - t d delta/d M_z`
//! since `M_z = -t F_y`); inclination `gamma = Gamma phi + g F_y`. With
//! `F_y = C alpha + C_gamma gamma`, solving for `F_y`:
//!
//! ```text
//! F_y = [C (delta + epsilon phi - beta - x r / V) + C_gamma Gamma phi] / (1 - C s - C_gamma g)
//! ```
//!
//! and the axle force is twice that. This is Milliken's effective axle cornering stiffness:
//! compliance steer out of the turn (`s < 0` at the front) lowers the front's effective
//! stiffness, `C_eff = C / (1 + C |s|)`.
//!
//! # The objectives (docs/objectives.md)
//!
//! Input: steering-wheel angle, `delta = delta_sw / i_s`. At 0.5 Hz: f1 `|r / delta_sw|`;
//! f2 `|phi / a_y|` in deg/g; f5 `|tau_ay - tau_r|`; f6 `tau_ay`; delays `tau = -phase / (2 pi
//! f)` with the phase unwrapped from 0 Hz. f3, f4: the peak of `|r / delta_sw|` over 0-3 Hz and
//! its frequency (0 Hz when the gain falls from 0 Hz, 3 Hz when it still rises at 3 Hz), found
//! on a 5 mHz grid and refined by golden-section search (not the crate's method, which solves
//! for the stationary point).
//!
//! Each frequency is one complex 3 x 3 linear solve (Cramer's rule, by hand) of the equations
//! above with `d/dt -> j omega`: no state space, no transfer-function polynomials.

use kandc_handling3dof::objectives::PeakLocation;
use kandc_handling3dof::{AxleKc, AxleParams, VehicleParams, objectives};
use nalgebra::Complex;

use crate::common::sedan;

type C64 = Complex<f64>;

/// Standard gravity (CGPM 1901), m/s^2.
const G: f64 = 9.806_65;
/// Frequency of f1, f2, f5, f6 (the paper's typical steering frequency), Hz.
const EVAL_HZ: f64 = 0.5;
/// Upper edge of the yaw-rate peak search (the paper's sweep), Hz.
const BAND_HZ: f64 = 3.0;

/// One axle's force as a linear function, `Y = Y_beta beta + Y_r r + Y_phi phi + Y_delta delta`:
/// the field `beta` holds `Y_beta`, and so on.
#[derive(Clone, Copy)]
struct AxleForce {
    beta: f64,
    r: f64,
    phi: f64,
    delta: f64,
}

/// Axle lateral force (both tyres) from the K&C relations of the module doc; `x` is the axle's
/// signed distance ahead of the CG, `steered` whether the road-wheel steer acts on it.
fn axle_force(ax: &AxleParams, x: f64, v: f64, steered: bool) -> AxleForce {
    let c = ax.cornering_stiffness_n_per_rad;
    let cg = ax.camber_stiffness_n_per_rad;
    let s = ax.kc.lateral_compliance_steer_rad_per_n
        - ax.pneumatic_trail_m * ax.kc.aligning_compliance_steer_rad_per_n_m;
    let g = ax.kc.lateral_compliance_camber_rad_per_n;
    let k = 2.0 / (1.0 - c * s - cg * g);
    AxleForce {
        beta: -k * c,
        r: -k * c * x / v,
        phi: k * (c * ax.kc.roll_steer + cg * ax.kc.roll_camber),
        delta: if steered { k * c } else { 0.0 },
    }
}

/// The independent model: the coefficients of the three equations of motion.
struct Model {
    m: f64,
    ms_hs: f64,
    iz: f64,
    iphi: f64,
    ixz: f64,
    k_net: f64,
    c_phi: f64,
    v: f64,
    ratio: f64,
    lf: f64,
    lr: f64,
    front: AxleForce,
    rear: AxleForce,
}

/// Frequency response per unit steering-wheel angle.
#[derive(Clone, Copy)]
struct Response {
    yaw_rate: C64,
    roll: C64,
    lat_acc: C64,
}

impl Model {
    fn new(p: &VehicleParams) -> Self {
        let v = p.speed_m_per_s;
        let (a, b) = (p.cg_to_front_axle_m, p.cg_to_rear_axle_m);
        let (lf, lr) = if p.aligning_moment_in_yaw {
            (a - p.front.pneumatic_trail_m, b + p.rear.pneumatic_trail_m)
        } else {
            (a, b)
        };
        let ms_hs = p.sprung_mass_kg * p.sprung_height_above_roll_axis_m;
        Self {
            m: p.mass_kg,
            ms_hs,
            iz: p.yaw_inertia_kg_m2,
            iphi: p.roll_inertia_kg_m2,
            ixz: p.roll_yaw_product_kg_m2,
            k_net: p.front.kc.roll_stiffness_n_m_per_rad + p.rear.kc.roll_stiffness_n_m_per_rad
                - ms_hs * G,
            c_phi: p.front.roll_damping_n_m_s_per_rad + p.rear.roll_damping_n_m_s_per_rad,
            v,
            ratio: p.steering_ratio,
            lf,
            lr,
            front: axle_force(&p.front, a, v, true),
            rear: axle_force(&p.rear, -b, v, false),
        }
    }

    /// Solve the equations of motion at `freq_hz` for a unit steering-wheel angle.
    fn response(&self, freq_hz: f64) -> Response {
        let s = C64::new(0.0, 2.0 * std::f64::consts::PI * freq_hz);
        let s2 = s * s;
        let (f, r) = (self.front, self.rear);
        let mv = self.m * self.v;
        let delta = 1.0 / self.ratio;
        // Rows: lateral, yaw, roll; columns: beta, r, phi; everything moved to the left.
        let sum = |g: fn(&AxleForce) -> f64| g(&f) + g(&r);
        let mom = |g: fn(&AxleForce) -> f64| self.lf * g(&f) - self.lr * g(&r);
        let a = [
            [
                s * mv - sum(|x| x.beta),
                C64::from(mv - sum(|x| x.r)),
                -s2 * self.ms_hs - sum(|x| x.phi),
            ],
            [
                C64::from(-mom(|x| x.beta)),
                s * self.iz - mom(|x| x.r),
                -s2 * self.ixz - mom(|x| x.phi),
            ],
            [
                -s * self.ms_hs * self.v,
                -s * self.ixz - self.ms_hs * self.v,
                s2 * self.iphi + s * self.c_phi + self.k_net,
            ],
        ];
        let rhs = [
            C64::from(f.delta * delta),
            C64::from(self.lf * f.delta * delta),
            C64::from(0.0),
        ];
        let [beta, yaw_rate, roll] = cramer3(&a, &rhs);
        Response {
            yaw_rate,
            roll,
            lat_acc: (s * beta + yaw_rate) * self.v,
        }
    }
}

fn det3(a: &[[C64; 3]; 3]) -> C64 {
    a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
        - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
        + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0])
}

/// Cramer's rule for a complex 3 x 3 system.
fn cramer3(a: &[[C64; 3]; 3], b: &[C64; 3]) -> [C64; 3] {
    let d = det3(a);
    let mut x = [C64::from(0.0); 3];
    for (col, xc) in x.iter_mut().enumerate() {
        let mut ac = *a;
        for row in 0..3 {
            ac[row][col] = b[row];
        }
        *xc = det3(&ac) / d;
    }
    x
}

/// The phase of `h` at `freq_hz`, unwrapped along a grid from 0 Hz (steps <= 2 mHz).
fn unwrapped_phase(h: impl Fn(f64) -> C64, freq_hz: f64) -> f64 {
    let n = ((freq_hz / 0.002).ceil() as usize).max(1);
    let mut prev = h(0.0).arg();
    let mut acc = prev;
    for i in 1..=n {
        let ph = h(freq_hz * i as f64 / n as f64).arg();
        let mut d = ph - prev;
        while d > std::f64::consts::PI {
            d -= 2.0 * std::f64::consts::PI;
        }
        while d < -std::f64::consts::PI {
            d += 2.0 * std::f64::consts::PI;
        }
        acc += d;
        prev = ph;
    }
    acc
}

/// Delay `tau = -phase / (2 pi f)` with the phase unwrapped from 0 Hz (lag positive), s.
fn delay(h: impl Fn(f64) -> C64, freq_hz: f64) -> f64 {
    -unwrapped_phase(h, freq_hz) / (2.0 * std::f64::consts::PI * freq_hz)
}

/// The yaw-rate gain's maximum over [0, `BAND_HZ`]: (gain, frequency).
fn yaw_peak(m: &Model) -> (f64, f64) {
    let gain = |f: f64| m.response(f).yaw_rate.norm();
    let n = 600;
    let df = BAND_HZ / f64::from(n);
    let (mut i_max, mut g_max) = (0, gain(0.0));
    for i in 1..=n {
        let g = gain(df * f64::from(i));
        if g > g_max {
            (i_max, g_max) = (i, g);
        }
    }
    if i_max == 0 {
        return (g_max, 0.0);
    }
    if i_max == n {
        return (g_max, BAND_HZ);
    }
    // Golden-section search on the bracket around the grid maximum.
    let inv_phi = (5f64.sqrt() - 1.0) / 2.0;
    let (mut lo, mut hi) = (df * f64::from(i_max - 1), df * f64::from(i_max + 1));
    let mut x1 = hi - inv_phi * (hi - lo);
    let mut x2 = lo + inv_phi * (hi - lo);
    let (mut g1, mut g2) = (gain(x1), gain(x2));
    while hi - lo > 1e-9 {
        if g1 > g2 {
            hi = x2;
            (x2, g2) = (x1, g1);
            x1 = hi - inv_phi * (hi - lo);
            g1 = gain(x1);
        } else {
            lo = x1;
            (x1, g1) = (x2, g2);
            x2 = lo + inv_phi * (hi - lo);
            g2 = gain(x2);
        }
    }
    let f = 0.5 * (lo + hi);
    (gain(f), f)
}

/// f1...f6 (as defined in the module doc) from the independent model.
fn independent_objectives(p: &VehicleParams) -> [f64; 6] {
    let m = Model::new(p);
    let h = m.response(EVAL_HZ);
    let f1 = h.yaw_rate.norm();
    let f2 = h.roll.norm() / h.lat_acc.norm() * G * 180.0 / std::f64::consts::PI;
    let (f3, f4) = yaw_peak(&m);
    let tau_r = delay(|f| m.response(f).yaw_rate, EVAL_HZ);
    let tau_ay = delay(|f| m.response(f).lat_acc, EVAL_HZ);
    [f1, f2, f3, f4, (tau_ay - tau_r).abs(), tau_ay]
}

/// The textbook steady-state understeer gradient (rad per m/s^2) of the parameters: tyres,
/// compliance (through the effective stiffnesses), roll steer and roll camber thrust
/// (Gillespie ch. 6; Milliken RCVD ch. 5), with `dphi/da_y = m_s h_s / (K_phi - m_s g h_s)`.
fn textbook_understeer(p: &VehicleParams) -> f64 {
    let eff = |ax: &AxleParams| {
        let s = ax.kc.lateral_compliance_steer_rad_per_n
            - ax.pneumatic_trail_m * ax.kc.aligning_compliance_steer_rad_per_n_m;
        let den = 1.0
            - ax.cornering_stiffness_n_per_rad * s
            - ax.camber_stiffness_n_per_rad * ax.kc.lateral_compliance_camber_rad_per_n;
        2.0 * ax.cornering_stiffness_n_per_rad / den
    };
    let (a, b) = (p.cg_to_front_axle_m, p.cg_to_rear_axle_m);
    let l = a + b;
    let (cf, cr) = (eff(&p.front), eff(&p.rear));
    let tyres = p.mass_kg * (b / cf - a / cr) / l;
    let ms_hs = p.sprung_mass_kg * p.sprung_height_above_roll_axis_m;
    let roll_gain = ms_hs
        / (p.front.kc.roll_stiffness_n_m_per_rad + p.rear.kc.roll_stiffness_n_m_per_rad
            - ms_hs * G);
    // An axle's lateral force per roll angle, as an equivalent steer: epsilon + C_g Gamma / C.
    let steer = |ax: &AxleParams| {
        ax.kc.roll_steer
            + ax.camber_stiffness_n_per_rad * ax.kc.roll_camber / ax.cornering_stiffness_n_per_rad
    };
    tyres + (steer(&p.rear) - steer(&p.front)) * roll_gain
}

/// The example sedan with large K&C terms: roll steer, compliance steer and camber, I_xz.
fn sedan_large_kc() -> VehicleParams {
    let mut p = sedan();
    p.front.kc.roll_steer = -0.15;
    p.rear.kc.roll_steer = 0.10;
    p.front.kc.lateral_compliance_steer_rad_per_n = -3e-6;
    p.rear.kc.lateral_compliance_steer_rad_per_n = 1e-6;
    p.front.kc.lateral_compliance_camber_rad_per_n = -6e-6;
    p.rear.kc.lateral_compliance_camber_rad_per_n = -4e-6;
    p.front.kc.aligning_compliance_steer_rad_per_n_m = 3e-5;
    p.rear.kc.aligning_compliance_steer_rad_per_n_m = 1e-5;
    p.roll_yaw_product_kg_m2 = 60.0;
    p
}

/// The example sedan made oversteering by roll steer and rear compliance steer (its yaw-rate
/// gain peaks at 0 Hz and grows steeply towards the critical speed at 140 km/h).
fn sedan_oversteering() -> VehicleParams {
    let mut p = sedan();
    p.front.kc.roll_steer = 0.10;
    p.rear.kc.roll_steer = -0.05;
    p.rear.kc.lateral_compliance_steer_rad_per_n = -2e-6;
    p.roll_yaw_product_kg_m2 = -40.0;
    p
}

/// The reference vehicle with its own K&C: the values of
/// `kandc_study::compliance_kc::handling_params` for `fixtures/vehicles/sedan.toml` (computed
/// by the compliance crate at the design state, 100 km/h), copied here because handling3dof
/// may not depend on compliance or study (the workspace's layer order). The check does not
/// need them to stay current: both implementations are given the same coefficients.
pub(crate) fn reference_vehicle_own_kc() -> VehicleParams {
    VehicleParams {
        mass_kg: 1662.0,
        sprung_mass_kg: 1067.0,
        yaw_inertia_kg_m2: 3016.6,
        roll_inertia_kg_m2: 320.962_030_507_315_83,
        roll_yaw_product_kg_m2: 0.0,
        sprung_height_above_roll_axis_m: 0.224_885_747_326_973_7,
        cg_to_front_axle_m: 1.4526,
        cg_to_rear_axle_m: 1.2495,
        front: AxleParams {
            cornering_stiffness_n_per_rad: 71_739.236_449_478_63,
            camber_stiffness_n_per_rad: 3_768.396_071_361_164,
            pneumatic_trail_m: 0.03,
            kc: AxleKc {
                roll_steer: -0.056_458_483_328_230_31,
                roll_camber: -0.693_302_217_888_241_4,
                lateral_compliance_steer_rad_per_n: 8.882_458_434_432_523e-7,
                lateral_compliance_camber_rad_per_n: -2.085_153_560_607_127e-6,
                aligning_compliance_steer_rad_per_n_m: 2.081_409_686_923_667_3e-5,
                roll_stiffness_n_m_per_rad: 42_509.249_088_880_58,
                ..AxleKc::default()
            },
            roll_damping_n_m_s_per_rad: 4_605.228_859_369_916,
        },
        rear: AxleParams {
            cornering_stiffness_n_per_rad: 79_728.768_455_895_86,
            camber_stiffness_n_per_rad: 4_380.930_078_638_837,
            pneumatic_trail_m: 0.03,
            kc: AxleKc {
                roll_steer: 0.001_196_435_136_205_829_4,
                roll_camber: -0.560_705_021_187_709_6,
                lateral_compliance_steer_rad_per_n: 5.133_371_260_306_823e-6,
                lateral_compliance_camber_rad_per_n: -7.087_137_658_485_92e-6,
                aligning_compliance_steer_rad_per_n_m: 1.600_209_395_895_046_3e-5,
                roll_stiffness_n_m_per_rad: 35_207.650_946_073_47,
                ..AxleKc::default()
            },
            roll_damping_n_m_s_per_rad: 9_521.440_540_088_512,
        },
        steering_ratio: 16.0,
        speed_m_per_s: 100.0 / 3.6,
        aligning_moment_in_yaw: false,
    }
}

/// Relative difference, with an absolute floor for values that are (near) zero.
fn rel(ours: f64, theirs: f64, floor: f64) -> f64 {
    (ours - theirs).abs() / theirs.abs().max(floor)
}

/// Floors per objective (f1, f3: 1/s; f2: deg/g; f4: Hz; f5, f6: s) below which a value counts
/// as zero: 0.5 % of these is far below anything an engineer reads.
const FLOORS: [f64; 6] = [0.01, 0.1, 0.01, 0.2, 0.005, 0.005];

fn assert_agrees(name: &str, p: &VehicleParams) {
    let ours = independent_objectives(p);
    let theirs = objectives(p).unwrap().as_array();
    for k in 0..6 {
        let e = rel(ours[k], theirs[k], FLOORS[k]);
        // 1 % would be enough for an engineer; the two agree to rounding, f4 to the resolution
        // of the golden-section search here, which cannot place a flat maximum closer than
        // about sqrt(EPSILON) of its frequency.
        let tol = if k == 3 { 1e-6 } else { 1e-9 };
        assert!(
            e < tol,
            "{name}: f{} independent {} vs crate {} (relative difference {e:.2e})",
            k + 1,
            ours[k],
            theirs[k]
        );
    }
}

#[test]
fn independent_model_has_the_single_track_limit() {
    // Roll removed (h_s = 0, no roll steer/camber, no I_xz): the 2-DOF single-track model,
    // r/delta = C_f (a m V s + L C_r) / D(s) with
    // D = (m V s + C_f + C_r)(I_z s + (a^2 C_f + b^2 C_r)/V) - (a C_f - b C_r)(m V + (a C_f - b C_r)/V)
    // (Cramer on the two equations of Abe ch. 3), and its DC value V / (L (1 + K V^2)).
    let mut p = sedan();
    p.sprung_height_above_roll_axis_m = 0.0;
    p.front.kc.roll_camber = 0.0;
    p.rear.kc.roll_camber = 0.0;
    let m = Model::new(&p);
    let (a, b) = (p.cg_to_front_axle_m, p.cg_to_rear_axle_m);
    let l = a + b;
    let cf = 2.0 * p.front.cornering_stiffness_n_per_rad;
    let cr = 2.0 * p.rear.cornering_stiffness_n_per_rad;
    let (mass, iz, v) = (p.mass_kg, p.yaw_inertia_kg_m2, p.speed_m_per_s);
    for f in [0.0, 0.3, 0.5, 1.0, 2.0, 3.0] {
        let s = C64::new(0.0, 2.0 * std::f64::consts::PI * f);
        let d = (s * mass * v + cf + cr) * (s * iz + (a * a * cf + b * b * cr) / v)
            - (a * cf - b * cr) * (mass * v + (a * cf - b * cr) / v);
        let closed = (s * a * mass * v + l * cr) * cf / d / p.steering_ratio;
        let ours = m.response(f).yaw_rate;
        assert!((ours - closed).norm() < 1e-9 * closed.norm(), "{f} Hz");
    }
    let k_stab = -mass * (a * cf - b * cr) / (l * l * cf * cr);
    let dc = v / (l * (1.0 + k_stab * v * v)) / p.steering_ratio;
    let ours = m.response(0.0).yaw_rate.re;
    assert!((ours - dc).abs() < 1e-12 * dc, "{ours} vs {dc}");
}

#[test]
fn independent_model_steady_state_has_the_textbook_understeer() {
    // With roll, K&C and compliance: r/delta_sw at 0 Hz = V / (L + K_us V^2) / i_s, K_us the
    // sum of the tyre, roll-steer and roll-camber-thrust terms with the compliance-reduced axle
    // stiffnesses (Gillespie ch. 6). A check of the derivation above, not of the crate.
    for p in [
        sedan(),
        sedan_large_kc(),
        sedan_oversteering(),
        reference_vehicle_own_kc(),
    ] {
        for kmh in [60.0, 100.0, 140.0] {
            let p = p.at_speed(kmh / 3.6);
            let v = p.speed_m_per_s;
            let l = p.cg_to_front_axle_m + p.cg_to_rear_axle_m;
            let want = v / (l + textbook_understeer(&p) * v * v) / p.steering_ratio;
            let h = Model::new(&p).response(0.0);
            assert!((h.yaw_rate.re - want).abs() < 1e-9 * want, "{kmh} km/h");
            // Steady state: the roll equation alone, phi = m_s h_s a_y / (K_phi - m_s g h_s).
            let ms_hs = p.sprung_mass_kg * p.sprung_height_above_roll_axis_m;
            let k_phi =
                p.front.kc.roll_stiffness_n_m_per_rad + p.rear.kc.roll_stiffness_n_m_per_rad;
            let roll = h.lat_acc * ms_hs / (k_phi - ms_hs * G);
            assert!((h.roll - roll).norm() < 1e-9 * roll.norm(), "{kmh} km/h");
        }
    }
    // Each K&C term moves the understeer the textbook way: rear roll steer positive (steer
    // with the body roll into the turn) and front roll steer negative add understeer.
    let base = textbook_understeer(&sedan());
    let mut p = sedan();
    p.front.kc.roll_steer = -0.1;
    assert!(textbook_understeer(&p) > base);
    let mut p = sedan();
    p.front.kc.lateral_compliance_steer_rad_per_n = -2e-6;
    assert!(textbook_understeer(&p) > base);
}

#[test]
fn crate_objectives_agree_with_the_independent_model() {
    let cases: [(&str, VehicleParams); 4] = [
        ("example sedan", sedan()),
        ("large K&C", sedan_large_kc()),
        ("oversteering", sedan_oversteering()),
        ("reference vehicle, own K&C", reference_vehicle_own_kc()),
    ];
    for (name, p) in cases {
        for kmh in [60.0, 100.0, 140.0] {
            let q = p.at_speed(kmh / 3.6);
            assert_agrees(&format!("{name} {kmh} km/h"), &q);
            let mut q = q;
            q.aligning_moment_in_yaw = true;
            assert_agrees(&format!("{name} {kmh} km/h, aligning moments in yaw"), &q);
        }
    }
}

#[test]
fn the_peak_comparison_includes_interior_resonances() {
    // f4 compared as a number, not only as "no resonance" (f4 = 0): the reference vehicle with
    // its own K&C and the large-K&C variant have an interior yaw-rate peak at 100 km/h.
    for p in [reference_vehicle_own_kc(), sedan_large_kc()] {
        let (_, f4) = yaw_peak(&Model::new(&p));
        let o = objectives(&p).unwrap();
        assert!(f4 > 0.3 && f4 < 1.5, "{f4}");
        assert_eq!(o.yaw_peak, PeakLocation::Interior);
    }
    // And the rigid example sedan has none: its yaw-rate gain falls from 0 Hz.
    let (_, f4) = yaw_peak(&Model::new(&sedan()));
    assert!(f4.abs() < f64::EPSILON);
}

#[test]
fn roll_gain_per_lat_acc_has_its_closed_form() {
    // With I_xz = 0 the roll equation alone gives
    // phi / a_y = m_s h_s / (I_phi s^2 + C_phi s + K_phi - m_s g h_s),
    // independent of speed, tyres and steer K&C: f2 in closed form (deg/g).
    for p in [sedan(), sedan_large_kc(), reference_vehicle_own_kc()] {
        let mut p = p;
        p.roll_yaw_product_kg_m2 = 0.0;
        let ms_hs = p.sprung_mass_kg * p.sprung_height_above_roll_axis_m;
        let k = p.front.kc.roll_stiffness_n_m_per_rad + p.rear.kc.roll_stiffness_n_m_per_rad;
        let c = p.front.roll_damping_n_m_s_per_rad + p.rear.roll_damping_n_m_s_per_rad;
        let s = C64::new(0.0, 2.0 * std::f64::consts::PI * EVAL_HZ);
        let den = s * s * p.roll_inertia_kg_m2 + s * c + (k - ms_hs * G);
        let f2 = (ms_hs / den).norm() * G * 180.0 / std::f64::consts::PI;
        for kmh in [60.0, 100.0, 140.0] {
            let q = p.at_speed(kmh / 3.6);
            let ours = independent_objectives(&q)[1];
            assert!((ours - f2).abs() < 1e-9 * f2, "{ours} vs {f2}");
            let theirs = objectives(&q).unwrap().f2;
            assert!((theirs - f2).abs() < 1e-9 * f2, "{theirs} vs {f2}");
        }
    }
}
