//! The equations of motion: the state's time derivative for given controls.
//!
//! # Multibody formulation
//!
//! Generalised speeds: the sprung body's velocity `v` and angular velocity `ω` (body frame)
//! and the four travel rates `ṡi`. Each unsprung mass is a point mass at its wheel centre
//! `ri(si)` (body frame, from the kinematic maps), so its velocity is
//! `v + ω × ri + Ji ṡi` with `Ji = dri/dsi`. Kane's equations (Kane & Levinson, *Dynamics:
//! Theory and Applications*, 1985, ch. 6) with these partial velocities give the symmetric
//! 10×10 mass matrix
//!
//! ```text
//! M_vv = m I,  M_vω = −Σ mu [ri]×,  M_vs = mu Ji,
//! M_ωω = I_s − Σ mu [ri]×²,  M_ωs = mu ri × Ji,  M_ss = mu Ji·Ji
//! ```
//!
//! and the right-hand side `f = Q − (velocity-dependent inertia)` with
//! `ai,vel = ω×v + ω×(ω×ri) + 2 ω×(Ji ṡi) + Ji' ṡi²`. The generalised forces `Q` take every
//! force at the point it acts: a tyre force `F` at the contact point `Pi(si)` contributes `F`,
//! `Pi × F` and `F·dPi/dsi` to the travel's equation. So the share of a tyre force that the
//! spring carries is its component along the contact point's path `dPi/dsi`, and the rest
//! goes into the body through the linkage: jacking forces, anti-dive and anti-squat follow
//! from the geometry, with no coefficient of their own. Springs, dampers, stops and bars act
//! on the travel coordinates only (internal forces along their own axes); gravity on every
//! mass.
//!
//! Wheel spin: `Iw ω̇w = Td − Tb ω/√(ω² + ε²) − Fx re` (the brake torque smoothed over
//! `ε` = 0.1 rad/s so that the equations have no events), the rolling radius `re` the wheel
//! centre's height. The drive torque is reacted by the body, the brake torque by the upright,
//! so that a driving force acts on the linkage at the wheel centre and a braking force at the
//! contact patch (the virtual work of `Td` on the upright's rotation per travel). The wheels'
//! angular momentum `Iw ωw a` enters the body's moment equation (its rate and the gyroscopic
//! term `ω × Iw ωw a`); the upright's own rotational inertia is neglected.
//!
//! # Tyres
//!
//! The tyre's vertical force is `Fz = kt max(0, (R0 − r) − Pz)` with `Pz` the contact
//! point's height above the road and `r` the rigid wheel radius of the kinematic maps, acting
//! vertically at the contact point (a conservative spring). Slips from the contact point's
//! velocity in the wheel's road-plane axes (Pacejka 2012, §4.3.2 (4.E3), (4.E5)):
//! `tan α = Vcy/Vcx`, `κ = (ωw re − Vcx)/|Vcx|` (with `|Vcx|` floored at 0.5 m/s), relaxed by
//! [`kandc_tyre::RelaxedSlip`]. Compliance: the forces at the relaxed slips give the
//! deflections `C(s) (Fx, Fy, Mz)`; the steer deflection turns the wheel (and so the
//! kinematic slips the relaxation follows), the inclination deflection corrects the lateral
//! force by the camber stiffness once (a first-order step of the fixed point, whose
//! remainder is of order `(Kyγ Cγ)²` ≈ 1e-5 for a passenger car). A slip that does not lag
//! (relaxation off) sees the deflected wheel at once: deflection and forces are then solved
//! together, by secant steps to a fixed point, continued by Broyden's method where they do not
//! converge (one plain step would leave an error of the
//! order of the compliance factor `C s`, 0.3 on the sedan's front axle).

use kandc_tyre::{Pac2002, SlipInput};
use nalgebra::{Matrix3, Rotation3, SMatrix, SVector, Vector3};

use crate::controls::Controls;
use crate::error::DynamicsError;
use crate::maps::TravelMapSet;
use crate::model::{AligningMoment, Corner, Side, VehicleModel};
use crate::small_angle::{asin, atan, sin_cos, sin_cos_added};
use crate::state::{N_STATE, State, ix};

/// Floor of `|Vcx|` in the slip definitions, m/s.
const SLIP_SPEED_FLOOR_M_PER_S: f64 = 0.5;
/// Smoothing rate of the brake torque's sign, rad/s.
const BRAKE_SMOOTHING_RAD_PER_S: f64 = 0.1;
/// Most secant steps of the fixed point of the compliance deflections and the tyre forces.
const COMPLIANCE_ITERATIONS: usize = 20;
/// Most further steps by Broyden's method where the secant steps have not converged.
const BROYDEN_ITERATIONS: usize = 40;
/// A corner's state in Broyden's steps of the compliance fixed point: the inverse Jacobian
/// estimate of the residual `g(F) − F`, the last loads `F` and the last residual.
type BroydenStep = (Matrix3<f64>, Vector3<f64>, Vector3<f64>);
/// Largest change of a tyre load (N or N m) at which the compliance fixed point stops, as a
/// fraction of the largest wheel load plus 1 N: a millionth of the forces acting.
const COMPLIANCE_TOLERANCE: f64 = 1e-6;

/// What the tyres do.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TyreForces {
    /// Vertical force and the combined-slip Magic Formula.
    #[default]
    Full,
    /// Vertical force only (no slip forces): for static equilibrium and energy checks.
    VerticalOnly,
}

/// The exact compliance: the wheel deflections from a solve of the suspension's static
/// equilibrium under the present loads, in place of the [`crate::model::ComplianceMap`].
pub trait ExactCompliance {
    /// The deflections `[Δδ, Δγ, Δx, Δy]` of each corner (see
    /// [`crate::model::ComplianceMap`] for their meaning and units) for the corners' travels
    /// (m) and tyre loads `[Fx, Fy, Mz]` (N, N m; body axes, at the contact points).
    fn deflections(
        &mut self,
        travel_m: &[f64; 4],
        loads: &[[f64; 3]; 4],
    ) -> Result<[[f64; 4]; 4], String>;
}

/// One corner's evaluated quantities (for the samples).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct CornerOut {
    pub(crate) fz_n: f64,
    pub(crate) slip_angle_rad: f64,
    pub(crate) slip_ratio: f64,
    pub(crate) toe_rad: f64,
    pub(crate) camber_rad: f64,
}

/// The derivative and what the samples read.
pub(crate) struct Evaluated {
    pub(crate) dx: SVector<f64, N_STATE>,
    pub(crate) corners: [CornerOut; 4],
    /// Body-frame acceleration of the sprung mass's centre, m/s^2.
    pub(crate) acc: Vector3<f64>,
}

/// How the derivative is evaluated.
pub(crate) struct Settings<'a> {
    pub(crate) tyres: TyreForces,
    pub(crate) relaxation: bool,
    pub(crate) exact: Option<&'a mut dyn ExactCompliance>,
    /// The model's quantities that no state changes, looked up once per run.
    constants: Constants,
}

impl<'a> Settings<'a> {
    pub(crate) fn new(
        model: &VehicleModel,
        tyres: TyreForces,
        relaxation: bool,
        exact: Option<&'a mut dyn ExactCompliance>,
    ) -> Self {
        Self {
            tyres,
            relaxation,
            exact,
            constants: Constants::of(model),
        }
    }
}

/// Per-corner values of the model at zero travel, the same for every evaluation.
struct Constants {
    /// The rigid wheel radius of the kinematic maps (the contact point's depth below the
    /// wheel centre at zero travel), m.
    rigid_radius_m: [f64; 4],
    /// The spring's length at zero travel, m.
    spring_length_m: [f64; 4],
    /// Each corner's travel maps as two sets (the wheel centre's, whose curvature the
    /// equations read, and the others) where they share a range (see [`corner_maps`]).
    maps: [Option<CornerMapSets>; 4],
    /// The sprung mass's inertia tensor, kg m^2.
    inertia: Matrix3<f64>,
    /// The total mass, kg.
    total_mass_kg: f64,
}

impl Constants {
    fn of(model: &VehicleModel) -> Self {
        let c = &model.corners;
        Self {
            rigid_radius_m: std::array::from_fn(|i| {
                c[i].kinematics.contact_from_centre_m[2].eval(0.0).0.abs()
            }),
            spring_length_m: std::array::from_fn(|i| c[i].spring.length_m.eval(0.0).0),
            maps: std::array::from_fn(|i| {
                let [wx, wy, wz, rest @ ..] = corner_maps(&c[i]);
                Some(CornerMapSets {
                    wheel_centre: TravelMapSet::new([wx, wy, wz])?,
                    rest: TravelMapSet::new(rest)?,
                })
            }),
            inertia: Matrix3::from_fn(|r, k| model.sprung_inertia_kg_m2[r][k]),
            total_mass_kg: model.total_mass_kg(),
        }
    }
}

/// Number of travel maps of a corner that [`geometry`] reads.
const CORNER_MAPS: usize = 10;

/// A corner's travel maps as sets: the wheel centre's three and the other seven of
/// [`corner_maps`].
struct CornerMapSets {
    wheel_centre: TravelMapSet<3>,
    rest: TravelMapSet<7>,
}

/// A corner's travel maps in the order [`geometry`] reads them: wheel centre `x, y, z`,
/// contact point from the wheel centre `x, y, z`, toe, camber, spring length, damper length.
fn corner_maps(c: &Corner) -> [&crate::maps::TravelMap; CORNER_MAPS] {
    let k = &c.kinematics;
    [
        &k.wheel_centre_m[0],
        &k.wheel_centre_m[1],
        &k.wheel_centre_m[2],
        &k.contact_from_centre_m[0],
        &k.contact_from_centre_m[1],
        &k.contact_from_centre_m[2],
        &k.toe_rad,
        &k.camber_rad,
        &c.spring.length_m,
        &c.damper.length_m,
    ]
}

fn skew(r: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -r.z, r.y, r.z, 0.0, -r.x, -r.y, r.x, 0.0)
}

/// Geometry of one corner at its travel (body frame).
struct Geometry {
    r: Vector3<f64>,
    jw: Vector3<f64>,
    jw2: Vector3<f64>,
    d: Vector3<f64>,
    dd: Vector3<f64>,
    steer_kin: f64,
    dsteer_ds: f64,
    lean_kin: f64,
    dlean_ds: f64,
    /// The spring's length (m) and its slope.
    spring: (f64, f64),
    /// The damper length's slope.
    damper_slope: f64,
}

/// The corner's geometry at travel `s`, from the set of its maps where they share a range
/// (bit for bit the maps' own values), else map by map.
fn geometry(c: &Corner, s: f64, sets: Option<&CornerMapSets>) -> Geometry {
    let ([wx, wy, wz], rest) = sets.map_or_else(
        || {
            let maps = corner_maps(c);
            (
                std::array::from_fn(|m| maps[m].eval_with_second_derivative(s)),
                std::array::from_fn(|m| maps[3 + m].eval(s)),
            )
        },
        |sets| {
            (
                sets.wheel_centre.eval_with_second_derivative(s),
                sets.rest.eval(s),
            )
        },
    );
    let [dx, dy, dz, (toe, dtoe), (camber, dcamber), spring, damper] = rest;
    // Steer positive left: −toe on the left wheel, +toe on the right; lean towards +y:
    // +camber on the left, −camber on the right.
    let sign = match c.side {
        Side::Left => 1.0,
        Side::Right => -1.0,
    };
    Geometry {
        r: Vector3::new(wx.0, wy.0, wz.0),
        jw: Vector3::new(wx.1, wy.1, wz.1),
        jw2: Vector3::new(wx.2, wy.2, wz.2),
        d: Vector3::new(dx.0, dy.0, dz.0),
        dd: Vector3::new(dx.1, dy.1, dz.1),
        steer_kin: -sign * toe,
        dsteer_ds: -sign * dtoe,
        lean_kin: sign * camber,
        dlean_ds: sign * dcamber,
        spring,
        damper_slope: damper.1,
    }
}

/// Spin axis in the body frame for road-wheel steer `δ` (about +z) and lean `γ` (top
/// towards +y), from their sines and cosines: `Rz(δ) Rx(−γ) ŷ`.
fn spin_axis((sd, cd): (f64, f64), (sg, cg): (f64, f64)) -> Vector3<f64> {
    Vector3::new(-sd * cg, cd * cg, -sg)
}

/// The tyre's forces in its road-plane axes `(Fx, Fy, Mz)` at load `fz`, slips and TYDEX
/// inclination `gamma_t`.
fn tyre_forces(
    wheel: &crate::model::Wheel,
    fz: f64,
    kappa: f64,
    alpha: f64,
    gamma_t: f64,
    speed: f64,
) -> Result<(f64, f64, f64), kandc_tyre::Error> {
    if fz <= 0.0 {
        return Ok((0.0, 0.0, 0.0));
    }
    let tyre: &Pac2002 = &wheel.tyre;
    let mirror = wheel.mounted != tyre.tyre_side;
    let m = if mirror { -1.0 } else { 1.0 };
    let input = SlipInput {
        fz_n: fz,
        slip_ratio: kappa,
        slip_angle_rad: m * alpha,
        camber_rad: m * gamma_t,
        speed_m_per_s: speed,
    };
    let (f, _) = tyre.evaluate_planar(&input)?;
    let fy = m * f.fy_n - wheel.added_camber_stiffness_per_load * fz * gamma_t;
    let mz = match wheel.aligning {
        AligningMoment::FromTyre => m * f.mz_n_m,
        AligningMoment::PneumaticTrail { trail_m } => -trail_m * fy,
    };
    Ok((f.fx_n, fy, mz))
}

/// A wheel's axes at its present steer and lean: the spin axis (body frame), the road-plane
/// heading `h` and lateral `l` directions (earth frame) and the TYDEX inclination.
#[derive(Clone, Copy)]
struct WheelAxes {
    axis: Vector3<f64>,
    h: Vector3<f64>,
    l: Vector3<f64>,
    gamma_t: f64,
}

/// The contact point's forward speed `Vcx` along a wheel's heading `h` and its lateral speed
/// `Vcy` along `l`, m/s.
#[derive(Clone, Copy)]
struct ContactSpeeds {
    vcx: f64,
    vcy: f64,
}

impl WheelAxes {
    /// The axes of a wheel whose steer and lean have the sines and cosines `steer` and
    /// `lean`.
    // Reason: called in the fixed point's inner loop, where out of line its axes go through
    // memory.
    #[allow(clippy::inline_always)]
    #[inline(always)]
    fn new(rot: &Rotation3<f64>, steer: (f64, f64), lean: (f64, f64)) -> Self {
        let axis = spin_axis(steer, lean);
        let a_e = rot * axis;
        let h = Vector3::new(a_e.y, -a_e.x, 0.0).normalize();
        let l = Vector3::new(-h.y, h.x, 0.0);
        Self {
            axis,
            h,
            l,
            gamma_t: asin(a_e.z.clamp(-1.0, 1.0)),
        }
    }

    /// Body-frame `x, y` of the road-plane force `Fx h + Fy l` (N) under the body-to-earth
    /// rotation `rot` (the road plane's normal has no share in them).
    fn body_xy(&self, rot: &Rotation3<f64>, fx: f64, fy: f64) -> (f64, f64) {
        let e = self.h * fx + self.l * fy;
        let m = rot.matrix();
        (
            m[(0, 0)] * e.x + m[(1, 0)] * e.y,
            m[(0, 1)] * e.x + m[(1, 1)] * e.y,
        )
    }

    /// The speeds along these axes of a contact point moving at `v_p_earth` (m/s, earth
    /// frame).
    fn speeds(&self, v_p_earth: &Vector3<f64>) -> ContactSpeeds {
        ContactSpeeds {
            vcx: v_p_earth.dot(&self.h),
            vcy: v_p_earth.dot(&self.l),
        }
    }
}

impl ContactSpeeds {
    /// `|Vcx|` floored, the slips' denominator, m/s.
    fn slip_speed(&self) -> f64 {
        self.vcx.abs().max(SLIP_SPEED_FLOOR_M_PER_S)
    }

    /// The kinematic slip angle `atan(Vcy / |Vcx|)`, rad.
    fn alpha(&self) -> f64 {
        atan(self.vcy / self.slip_speed())
    }

    /// The kinematic slip ratio `(ωw re − Vcx) / |Vcx|` at spin rate `spin` (rad/s).
    fn kappa(&self, pp: &Pass, spin: f64) -> f64 {
        (spin * pp.re - self.vcx) / self.slip_speed()
    }
}

/// A deflected wheel as the compliance fixed point last evaluated it: its axes, the slips
/// the tyre saw (`κ`, `α`, rad) and the forces `(Fx, Fy, Mz)` (N, N m; road-plane axes).
#[derive(Clone, Copy)]
struct Deflected {
    axes: WheelAxes,
    kappa: f64,
    alpha: f64,
    forces: (f64, f64, f64),
}

/// Per-corner intermediate values between the two passes.
#[derive(Clone, Copy, Default)]
struct Pass {
    fz: f64,
    v_p_earth: Vector3<f64>,
    re: f64,
    kappa: f64,
    alpha: f64,
    gamma_t: f64,
    forces: (f64, f64, f64),
    delta: f64,
    lean: f64,
    /// `(sin, cos)` of `delta` and of `lean`.
    steer_sin_cos: (f64, f64),
    lean_sin_cos: (f64, f64),
    /// Relaxation lengths `(σκ, σα)`, m.
    sigma: (f64, f64),
    /// Whether `(κ, α)` lag (are states).
    lag: (bool, bool),
}

/// The accelerations `a` of `M a = f` for the mass matrix of the module doc given in blocks:
/// the body's 6×6 `M_bb`, each travel's coupling column `b_i` (rows `M_vs`, `M_ωs`) and its
/// diagonal entry `d_i = M_ss,ii` (the travels couple to the body only, so `M_ss` is
/// diagonal). Block elimination of the travels: the body's accelerations from the Schur
/// complement `S = M_bb − Σ b_i b_iᵀ / d_i` with `S a_b = f_b − Σ b_i f_i / d_i` (Cholesky),
/// then `a_i = (f_i − b_i·a_b) / d_i`. `M` is positive definite exactly when every `d_i` is
/// positive and so is `S` (Golub & Van Loan, *Matrix Computations*, 4th ed., 2013, ch. 4:
/// the Schur complement of a positive definite matrix); `None` otherwise.
fn solve_mass(
    body: &SMatrix<f64, 6, 6>,
    coupling: &[SVector<f64, 6>; 4],
    diagonal: &[f64; 4],
    f: &SVector<f64, 10>,
) -> Option<SVector<f64, 10>> {
    if !diagonal.iter().all(|&d| d > 0.0) {
        return None;
    }
    let mut schur = *body;
    let mut rhs = f.fixed_rows::<6>(0).into_owned();
    for ((b, &d), fi) in coupling
        .iter()
        .zip(diagonal)
        .zip(f.fixed_rows::<4>(6).iter())
    {
        // The lower triangle only: the Cholesky factorisation reads no other.
        for c in 0..6 {
            let bc = b[c] / d;
            for r in c..6 {
                schur[(r, c)] -= b[r] * bc;
            }
        }
        rhs -= b * (fi / d);
    }
    let a_b = schur.cholesky()?.solve(&rhs);
    let mut a = SVector::<f64, 10>::zeros();
    a.fixed_rows_mut::<6>(0).copy_from(&a_b);
    for (i, (b, &d)) in coupling.iter().zip(diagonal).enumerate() {
        a[6 + i] = (f[6 + i] - b.dot(&a_b)) / d;
    }
    Some(a)
}

/// The time derivative of `state` under `controls`, the steering-wheel rate `sw_rate`
/// (rad/s) and the evaluation settings.
#[allow(clippy::too_many_lines)]
pub(crate) fn derivative(
    model: &VehicleModel,
    state: &State,
    controls: &Controls,
    sw_rate: f64,
    time_s: f64,
    settings: &mut Settings<'_>,
) -> Result<Evaluated, DynamicsError> {
    let x = &state.x;
    let attitude = state.attitude();
    let rot = attitude.rotation;
    let rt = rot.inverse();
    let v = state.velocity_m_per_s();
    let w = state.angular_velocity_rad_per_s();
    let z_cg = x[ix::POS + 2];
    let g_b = rt * Vector3::new(0.0, 0.0, -model.gravity_m_per_s2);
    let steer = &model.steering;
    let (rack_steer, rack_slope) = steer
        .map
        .steer(steer.rack_per_pinion_rad_m * state.pinion_rad());

    // Written out, not `array::from_fn`: each corner's geometry is then built in its place
    // in the array (through `from_fn` every one was copied three times, 4 % of the
    // instructions of an evaluation).
    let sets = &settings.constants.maps;
    let at = |i: usize| geometry(&model.corners[i], state.travel_m(i), sets[i].as_ref());
    let geo: [Geometry; 4] = [at(0), at(1), at(2), at(3)];
    // A wheel whose contact point moves backwards relative to its heading (a slip angle
    // beyond ±π/2) belongs to a car that has spun: the run has left the model's range.
    let tyre_err = |e: kandc_tyre::Error| match e {
        kandc_tyre::Error::InvalidInput {
            name: "slip_angle_rad",
            value,
            ..
        } => DynamicsError::Diverged {
            time_s,
            what: "a wheel's slip angle, the vehicle spun (rad)",
            value,
            limit: std::f64::consts::FRAC_PI_2,
        },
        e => DynamicsError::InvalidInput {
            name: format!("tyre input at t = {time_s:.6e} s: {e}"),
            value: time_s,
            reason: "a tyre's operating point must be valid",
        },
    };

    // Pass 1: loads, kinematic slips without compliance, forces at the slips the tyre sees.
    let mut pass = [Pass::default(); 4];
    for (i, c) in model.corners.iter().enumerate() {
        let g = &geo[i];
        let sd = state.travel_rate_m_per_s(i);
        let p = g.r + g.d;
        let jp = g.jw + g.dd;
        let v_p = v + w.cross(&p) + jp * sd;
        // The third row of `R p` (and of `R r` below) only.
        let r3 = rot.matrix().row(2);
        let p_z = z_cg + (r3[0] * p.x + r3[1] * p.y + r3[2] * p.z);
        let r_rigid = settings.constants.rigid_radius_m[i];
        let pen = (c.wheel.free_radius_m - r_rigid) - p_z;
        let fz = c.wheel.vertical_stiffness_n_per_m * pen.max(0.0);
        let re = (z_cg + (r3[0] * g.r.x + r3[1] * g.r.y + r3[2] * g.r.z)).max(1e-3);
        let delta = g.steer_kin
            + match c.steered {
                Some(Side::Left) => rack_steer[0],
                Some(Side::Right) => rack_steer[1],
                None => 0.0,
            };
        pass[i] = Pass {
            fz,
            v_p_earth: rot * v_p,
            re,
            delta,
            lean: g.lean_kin,
            steer_sin_cos: sin_cos(delta),
            lean_sin_cos: sin_cos(g.lean_kin),
            ..Pass::default()
        };
    }
    // The undeflected wheel's axes.
    let wheel_axes = |pp: &Pass| WheelAxes::new(&rot, pp.steer_sin_cos, pp.lean_sin_cos);
    let full = settings.tyres == TyreForces::Full;
    let mut loads = [[0.0; 3]; 4];
    if full {
        for (i, c) in model.corners.iter().enumerate() {
            let pp = &mut pass[i];
            let ax = wheel_axes(pp);
            let gamma_t = ax.gamma_t;
            // A slip lags when relaxation is on and the tyre has a relaxation length for it;
            // otherwise the kinematic slip acts at once.
            let tyre = &c.wheel.tyre;
            pp.sigma = (
                tyre.longitudinal_relaxation_length(pp.fz),
                tyre.lateral_relaxation_length(pp.fz, gamma_t),
            );
            pp.lag = (
                settings.relaxation && pp.sigma.0 > 0.0,
                settings.relaxation && pp.sigma.1 > 0.0,
            );
            // The kinematic slips only where they act at once (no relaxation).
            let spin = state.spin_rad_per_s(i);
            let vc = ax.speeds(&pp.v_p_earth);
            let kappa = if pp.lag.0 {
                x[ix::KAPPA + i]
            } else {
                vc.kappa(pp, spin)
            };
            let alpha = if pp.lag.1 {
                x[ix::ALPHA + i]
            } else {
                vc.alpha()
            };
            pp.kappa = kappa;
            pp.alpha = alpha;
            pp.gamma_t = gamma_t;
            let f =
                tyre_forces(&c.wheel, pp.fz, kappa, alpha, gamma_t, vc.vcx).map_err(tyre_err)?;
            pp.forces = f;
            let (fbx, fby) = ax.body_xy(&rot, f.0, f.1);
            loads[i] = [fbx, fby, f.2];
        }
    }
    // Compliance deflections, with each corner's compliance matrix at its travel looked up
    // once per evaluation (the fixed point below applies it several times).
    // (Filled in place: through `array::from_fn` the 384 bytes were copied once more.)
    let mut compliance = [[[0.0; 3]; 4]; 4];
    if full && settings.exact.is_none() {
        for (i, (m, c)) in compliance.iter_mut().zip(&model.corners).enumerate() {
            *m = c.compliance.at(state.travel_m(i));
        }
    }
    let mut deflect = |loads: &[[f64; 3]; 4]| -> Result<[[f64; 4]; 4], DynamicsError> {
        if !full {
            Ok([[0.0; 4]; 4])
        } else if let Some(exact) = settings.exact.as_deref_mut() {
            let travel = std::array::from_fn(|i| state.travel_m(i));
            exact
                .deflections(&travel, loads)
                .map_err(|message| DynamicsError::Compliance { time_s, message })
        } else {
            Ok(std::array::from_fn(|i| {
                let m = &compliance[i];
                std::array::from_fn(|r| (0..3).map(|k| m[r][k] * loads[i][k]).sum())
            }))
        }
    };
    let mut deflections = deflect(&loads)?;
    // A slip that does not lag sees the deflected wheel, whose deflection follows from the
    // forces at that slip: the fixed point `F = g(F)`. Solved per corner by the secant method
    // on `F − g(F) = 0` in the lateral force (Burden & Faires, *Numerical Analysis*, §2.3):
    // the loads moved by `(g(F) − F)/(1 − c)`, `c` the secant slope of `g`, all three loads
    // alike; exact in two steps when tyre and compliance are linear. One plain step
    // (`F = g(F)`) would leave an error of the order of the compliance factor `C s` (0.3 on the
    // sedan's front axle).
    // A relaxed slip is a state, but the inclination deflection still changes the force at
    // that slip (camber thrust), so relaxed wheels take part too: otherwise the deflection
    // would follow from forces without the camber increment and a steady turn would differ
    // with and without relaxation (by 1.1 % in yaw gain on the sedan).
    // At a relaxed (lagging) pair of slips the inclination is the only path, and its effect
    // is taken to first order, `ΔFy = Kyγ Δγ` (N, with Δγ the TYDEX inclination change, rad)
    // with the camber stiffness at the present load (`Pac2002::camber_stiffness`, from the
    // camber parts of Pacejka 2012 eqs. 4.E27-4.E28) less the inline tyre's added camber
    // thrust, so that the fixed point costs no tyre evaluation there.
    let camber_stiffness: [f64; 4] = std::array::from_fn(|i| {
        let (c, pp) = (&model.corners[i], &pass[i]);
        if full && pp.fz > 0.0 {
            c.wheel.tyre.camber_stiffness(pp.fz) - c.wheel.added_camber_stiffness_per_load * pp.fz
        } else {
            0.0
        }
    });
    let camber_increment = |i: usize, pp: &Pass, gamma_t: f64| -> (f64, f64, f64) {
        let (fx, fy, mz) = pp.forces;
        let dfy = camber_stiffness[i] * (gamma_t - pp.gamma_t);
        let mz = match model.corners[i].wheel.aligning {
            AligningMoment::PneumaticTrail { trail_m } => mz - trail_m * dfy,
            AligningMoment::FromTyre => mz,
        };
        (fx, fy + dfy, mz)
    };
    // The fixed point's last step: the deflected wheels' axes, the slips they give and the
    // forces there, at the deflections of the accepted loads. Pass 2 takes them as they are
    // (the forces at the deflections the geometry uses), with no further deflection update
    // or tyre evaluation.
    let mut last: [Option<Deflected>; 4] = [None; 4];
    if full {
        let mut previous: [Option<(f64, f64)>; 4] = [None; 4];
        // Broyden's method's state per corner (after the secant steps): the inverse Jacobian
        // estimate of the residual `g(F) − F`, and the last loads and residual.
        let mut broyden: [Option<BroydenStep>; 4] = [None; 4];
        let mut change = f64::INFINITY;
        let tolerance =
            COMPLIANCE_TOLERANCE * (1.0 + pass.iter().map(|p| p.fz).fold(0.0, f64::max));
        for iteration in 0..COMPLIANCE_ITERATIONS + BROYDEN_ITERATIONS {
            if iteration > 0 {
                deflections = deflect(&loads)?;
            }
            change = 0.0_f64;
            for (i, c) in model.corners.iter().enumerate() {
                let pp = &pass[i];
                // The deflected wheel's steer and lean: the undeflected ones' sines and
                // cosines turned by the deflections.
                let ax = WheelAxes::new(
                    &rot,
                    sin_cos_added(pp.steer_sin_cos, deflections[i][0]),
                    sin_cos_added(pp.lean_sin_cos, deflections[i][1]),
                );
                // Relaxed slips need no contact speeds here (pass 2 takes them once).
                let (kappa, alpha, f) = if pp.lag.0 && pp.lag.1 {
                    let (kappa, alpha) = (x[ix::KAPPA + i], x[ix::ALPHA + i]);
                    (kappa, alpha, camber_increment(i, pp, ax.gamma_t))
                } else {
                    let vc = ax.speeds(&pp.v_p_earth);
                    let kappa = if pp.lag.0 {
                        x[ix::KAPPA + i]
                    } else {
                        vc.kappa(pp, state.spin_rad_per_s(i))
                    };
                    let alpha = if pp.lag.1 {
                        x[ix::ALPHA + i]
                    } else {
                        vc.alpha()
                    };
                    let f = tyre_forces(&c.wheel, pp.fz, kappa, alpha, ax.gamma_t, vc.vcx)
                        .map_err(tyre_err)?;
                    (kappa, alpha, f)
                };
                let (fbx, fby) = ax.body_xy(&rot, f.0, f.1);
                let g = [fbx, fby, f.2];
                last[i] = Some(Deflected {
                    axes: ax,
                    kappa,
                    alpha,
                    forces: f,
                });
                let now = loads[i];
                let slope = match previous[i] {
                    Some((f_old, g_old)) if (now[1] - f_old).abs() > 1e-9 => {
                        ((g[1] - g_old) / (now[1] - f_old)).clamp(-10.0, 0.9)
                    }
                    _ => 0.0,
                };
                previous[i] = Some((now[1], g[1]));
                let next: [f64; 3] = if iteration < COMPLIANCE_ITERATIONS {
                    std::array::from_fn(|k| now[k] + (g[k] - now[k]) / (1.0 - slope))
                } else {
                    // The secant steps move all three loads by the lateral force's slope; where
                    // the compliance couples them otherwise (a soft axle's inclination per
                    // braking force, say) they may not contract. Broyden's method (Burden &
                    // Faires, *Numerical Analysis*, §10.3; the inverse update by the
                    // Sherman–Morrison formula) learns the 3×3 coupling from the steps,
                    // starting from the secant's last estimate `−I / (1 − c)`.
                    let (f, r) = (Vector3::from(now), Vector3::from(g) - Vector3::from(now));
                    let h = match broyden[i] {
                        Some((h, f_old, r_old)) => {
                            let (step, dr) = (f - f_old, r - r_old);
                            let hy = h * dr;
                            let denominator = step.dot(&hy);
                            if denominator.abs() > 1e-300 && denominator.is_finite() {
                                h + (step - hy) * (step.transpose() * h) / denominator
                            } else {
                                h
                            }
                        }
                        None => -Matrix3::identity() / (1.0 - slope),
                    };
                    broyden[i] = Some((h, f, r));
                    let next = f - h * r;
                    [next.x, next.y, next.z]
                };
                change = change.max((0..3).map(|k| (next[k] - now[k]).abs()).fold(0.0, f64::max));
                loads[i] = next;
            }
            if change <= tolerance {
                break;
            }
        }
        if change > tolerance {
            return Err(DynamicsError::ComplianceNotConverged {
                time_s,
                change_n: change,
                iterations: COMPLIANCE_ITERATIONS + BROYDEN_ITERATIONS,
            });
        }
    }

    // Pass 2: the deflected wheels, final forces, generalised forces.
    // The mass matrix in blocks: the body's 6×6, each travel's coupling column and its
    // diagonal entry (the travels couple to the body only).
    let mut body = SMatrix::<f64, 6, 6>::zeros();
    let mut coupling = [SVector::<f64, 6>::zeros(); 4];
    let mut diagonal = [0.0; 4];
    let mut f = SVector::<f64, 10>::zeros();
    // The result built in place (its 432 bytes are then moved once, not assembled from
    // copies).
    let mut out = Evaluated {
        dx: SVector::<f64, N_STATE>::zeros(),
        corners: [CornerOut::default(); 4],
        acc: Vector3::zeros(),
    };
    let Evaluated {
        dx, corners: outs, ..
    } = &mut out;
    let m_total = settings.constants.total_mass_kg;
    let inertia = settings.constants.inertia;
    body.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&(Matrix3::identity() * m_total));
    body.fixed_view_mut::<3, 3>(3, 3).copy_from(&inertia);
    // The body's transport acceleration `ω × v`, shared by every mass.
    let wxv = w.cross(&v);
    let mut fv = g_b * m_total - wxv * model.sprung_mass_kg;
    let mut fw = -w.cross(&(inertia * w));
    if let Some(a) = &model.aero {
        fv.x -= 0.5 * a.air_density_kg_per_m3 * a.drag_area_m2 * v.x * v.x.abs();
    }
    let mut rack_torque = 0.0;
    for (i, c) in model.corners.iter().enumerate() {
        let g = &geo[i];
        let mu = c.unsprung_mass_kg;
        let s = state.travel_m(i);
        let sd = state.travel_rate_m_per_s(i);
        let spin = state.spin_rad_per_s(i);
        let dfl = deflections[i];
        let pp = &mut pass[i];
        pp.delta += dfl[0];
        pp.lean += dfl[1];
        // The deflected wheel's axes and forces: the fixed point's last step (the relaxed
        // slips' first-order camber increment, or the tyre at the slips that do not lag);
        // without slip forces the undeflected wheel.
        let (ax, (fx_w, fy_w, mz)) = match last[i] {
            Some(d) => {
                pp.kappa = d.kappa;
                pp.alpha = d.alpha;
                (d.axes, d.forces)
            }
            // (The deflections are zero here: the angles' sines and cosines are those of
            // pass 1.)
            None => (wheel_axes(pp), pp.forces),
        };
        // The kinematic slips the relaxed ones follow.
        let vc = ax.speeds(&pp.v_p_earth);
        let (alpha_k, kappa_k) = (vc.alpha(), vc.kappa(pp, spin));
        let (vcx, h, l) = (vc.vcx, ax.h, ax.l);
        // First-order relaxation (Pacejka 2012, ch. 7; the rate form of
        // `kandc_tyre::RelaxedSlip`): σ dκ'/dt = |Vx| (κ − κ').
        if pp.lag.0 {
            dx[ix::KAPPA + i] = vcx.abs() / pp.sigma.0 * (kappa_k - x[ix::KAPPA + i]);
        }
        if pp.lag.1 {
            dx[ix::ALPHA + i] = vcx.abs() / pp.sigma.1 * (alpha_k - x[ix::ALPHA + i]);
        }
        let p = g.r + g.d + Vector3::new(dfl[2], dfl[3], 0.0);
        let jp = g.jw + g.dd;
        let f_e = h * fx_w + l * fy_w + Vector3::new(0.0, 0.0, pp.fz);
        let f_b = rt * f_e;
        let m_b = rt * Vector3::new(0.0, 0.0, mz);
        // Upright rotation per travel: about z the steer rate, about x minus the lean rate,
        // about the spin axis from the contact point's motion around the wheel centre.
        let omega_s = Vector3::new(
            -g.dlean_ds,
            g.d.cross(&g.dd).y / g.d.norm_squared(),
            g.dsteer_ds,
        );
        let axis = ax.axis;
        let td = controls.drive_torque_n_m[i];
        let tb = controls.brake_torque_n_m[i].max(0.0);
        let spin_acc = (td
            - tb * spin / (spin * spin + BRAKE_SMOOTHING_RAD_PER_S.powi(2)).sqrt()
            - fx_w * pp.re)
            / c.wheel.spin_inertia_kg_m2;
        dx[ix::SPIN + i] = spin_acc;
        let h_w = axis * (c.wheel.spin_inertia_kg_m2 * spin);
        // Suspension forces on the travel coordinate.
        let mut q = 0.0;
        let (len, dlen) = g.spring;
        let len0 = settings.constants.spring_length_m[i];
        q += (c.spring.preload_n + c.spring.rate_n_per_m * (len0 - len)) * dlen;
        q -= c.parallel_rate_n_per_m * s;
        let dl_d = g.damper_slope;
        q -= c.damper.curve.force(dl_d * sd) * dl_d;
        q += c.bump_stop.force_and_energy(s).0 + c.rebound_stop.force_and_energy(s).0;
        q += f_b.dot(&jp) + m_b.dot(&omega_s) + td * axis.dot(&omega_s);
        q += mu * g_b.dot(&g.jw);
        let a_vel = wxv + w.cross(&w.cross(&g.r)) + 2.0 * w.cross(&(g.jw * sd)) + g.jw2 * sd * sd;
        q -= mu * g.jw.dot(&a_vel);
        fv += f_b - a_vel * mu;
        fw += p.cross(&f_b) + m_b + g.r.cross(&(g_b * mu))
            - g.r.cross(&a_vel) * mu
            - axis * (c.wheel.spin_inertia_kg_m2 * spin_acc)
            - w.cross(&h_w);
        f[6 + i] = q;
        // Mass matrix.
        let sr = skew(&g.r);
        let mvw = -sr * mu;
        let mut block = body.fixed_view_mut::<3, 3>(0, 3);
        block += mvw;
        let mut block = body.fixed_view_mut::<3, 3>(3, 0);
        block -= mvw;
        // `[r]×² = r rᵀ − |r|² I`, entry for entry as the product `[r]× [r]×` sums it.
        let (rx, ry, rz) = (g.r.x, g.r.y, g.r.z);
        let sr2 = Matrix3::new(
            -(rz * rz + ry * ry),
            ry * rx,
            rz * rx,
            rx * ry,
            -(rz * rz + rx * rx),
            rz * ry,
            rx * rz,
            ry * rz,
            -(ry * ry + rx * rx),
        );
        let mut block = body.fixed_view_mut::<3, 3>(3, 3);
        block -= sr2 * mu;
        let rj = g.r.cross(&g.jw) * mu;
        for k in 0..3 {
            coupling[i][k] = mu * g.jw[k];
            coupling[i][3 + k] = rj[k];
        }
        diagonal[i] = mu * g.jw.norm_squared();
        // Steering: moment about the steering axis, referred to the pinion.
        if let Some(side) = c.steered {
            let [trail, scrub] = c.steering_levers_m;
            let sign = if side == Side::Left { 1.0 } else { -1.0 };
            let mk = mz - trail * fy_w - sign * scrub * fx_w;
            let slope = if side == Side::Left {
                rack_slope[0]
            } else {
                rack_slope[1]
            };
            rack_torque += mk * slope * steer.rack_per_pinion_rad_m;
        }
        let sign = if c.side == Side::Left { 1.0 } else { -1.0 };
        outs[i] = CornerOut {
            fz_n: pp.fz,
            slip_angle_rad: pp.alpha,
            slip_ratio: pp.kappa,
            toe_rad: -sign * pp.delta,
            camber_rad: sign * pp.lean,
        };
    }
    for b in &model.bars {
        let [ca, cb] = b.corners;
        let (ua, dua) = b.link_m[0].eval(state.travel_m(ca));
        let (ub, dub) = b.link_m[1].eval(state.travel_m(cb));
        let force = b.rate_n_per_m * (ua - ub);
        f[6 + ca] -= force * dua;
        f[6 + cb] += force * dub;
    }
    f.fixed_rows_mut::<3>(0).copy_from(&fv);
    f.fixed_rows_mut::<3>(3).copy_from(&fw);
    let acc = solve_mass(&body, &coupling, &diagonal, &f).ok_or(DynamicsError::NonFinite {
        time_s,
        what: "the mass matrix is not positive definite",
    })?;
    let vdot = acc.fixed_rows::<3>(0).into_owned();
    let wdot = acc.fixed_rows::<3>(3).into_owned();
    // Kinematics: earth-frame position rate and ZYX Euler-angle rates (Kane & Levinson 1985,
    // ch. 2: body-three 1-2-3 angular velocity relations written for ψ-θ-φ).
    let (sphi, cphi) = attitude.roll_sin_cos;
    let (stheta, ctheta) = attitude.pitch_sin_cos;
    dx.fixed_rows_mut::<3>(ix::POS).copy_from(&(rot * v));
    dx[ix::ANGLES] = w.x + (w.y * sphi + w.z * cphi) * stheta / ctheta;
    dx[ix::ANGLES + 1] = w.y * cphi - w.z * sphi;
    dx[ix::ANGLES + 2] = (w.y * sphi + w.z * cphi) / ctheta;
    dx.fixed_rows_mut::<3>(ix::VEL).copy_from(&vdot);
    dx.fixed_rows_mut::<3>(ix::OMEGA).copy_from(&wdot);
    for i in 0..4 {
        dx[ix::TRAVEL + i] = state.travel_rate_m_per_s(i);
        dx[ix::TRAVEL_RATE + i] = acc[6 + i];
    }
    let th = state.pinion_rad();
    let thd = state.pinion_rate_rad_per_s();
    dx[ix::PINION] = thd;
    dx[ix::PINION_RATE] = (steer.column_stiffness_n_m_per_rad * (controls.steering_wheel_rad - th)
        + steer.column_damping_n_m_s_per_rad * (sw_rate - thd)
        + rack_torque)
        / steer.inertia_kg_m2;
    out.acc = vdot + wxv;
    Ok(out)
}
