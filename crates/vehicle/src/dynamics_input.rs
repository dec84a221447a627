//! From the resolved vehicle to the full-vehicle model of `kandc-dynamics`.
//!
//! # What comes from where
//!
//! | model input | source |
//! |---|---|
//! | sprung mass, inertia | `[body]`: roll inertia, roll–yaw product `I_xz` (tensor entry `−I_xz`), yaw inertia (the whole car's less the unsprung point masses' `m_u (x² + y²)`), pitch inertia (not in the file: below) |
//! | unsprung mass per corner | `[body] unsprung_mass_kg` split between the axles in proportion to the static axle loads (`m_u b / L` front), half to each side, as [`crate::params::nonlinear_tyres`] does |
//! | sprung-mass centre | at the whole car's `x` (the split keeps the unsprung centre there), height [`crate::params::sprung_cg_height_m`] |
//! | wheel centre, contact point, toe, camber, spring and damper length, bar link vs travel | the rigid-linkage sweep of each axle (`kandc-kinematics`, ±80 mm, 5 mm steps), fitted by degree-5 polynomials ([`TravelMap::fit`]); right side mirrored; the slopes of toe, camber and the contact point's lateral path corrected to the K&C's roll steer, roll camber and force-based roll centre ([`dynamics_model`]) |
//! | compliance (steer, inclination, wheel-centre `x`, `y` per `Fx`, `Fy`, `Mz`) | the compliance crate's axle at travel nodes −60 … +60 mm: the local compliance matrix about the unloaded equilibrium with both rig supports at the node's travel, wheel centres held on them ([`crate::dynamics_compliance`]), linear between nodes; at design it is the K&C coefficients of [`kandc_kinematics::AxleKc`]. Against the exact mode ([`crate::dynamics_exact`]) on the ISO 3888-2 lane change: at 55 km/h peak yaw rate 32.57 against 32.50 deg/s (+0.23 %), peak lateral acceleration 7.559 against 7.553 m/s² (+0.08 %), the paths at most 3.5 mm apart, no cone struck by either; at 60 km/h 34.82 against 34.79 deg/s (+0.08 %), 8.545 against 8.548 m/s² (−0.04 %), 7.7 mm, one cone each |
//! | spring rate, preload; bar rate | the axle's suspension input ([`crate::suspension::suspension_input`]) |
//! | damper | `[front.damper]`, `[rear.damper]` (linear) |
//! | steering map | the overall `[steering] ratio` as a linear map (below) |
//! | tyres | the axle's `.tir`, or the inline lateral coefficients completed (below); free radius, vertical stiffness from `[tyres]` |
//!
//! # Values the file does not give (defaults of this builder)
//!
//! - Pitch inertia of the sprung mass: not in the file; assumed [`PITCH_TO_YAW_INERTIA`]
//!   times the sprung yaw inertia (a saloon's pitch inertia is a little below its yaw
//!   inertia). It acts only in pitch (braking, driving, bumps), not in the steering tests.
//! - Wheel spin inertia [`WHEEL_SPIN_INERTIA_KG_M2`]: the tyre's belt mass in the reference
//!   tyre file (`MBELT` 5.4 kg of the 245/40R18 Sedan tyre) at a radius of 0.32 m
//!   (0.55 kg m²) plus the rim and hub (Chrono Sedan axle inertia 0.4 kg m²).
//! - Bump and rebound stops [`BUMP_STOP`], [`REBOUND_STOP`]: no stop data in the file;
//!   engineering defaults, not from a measured part: clearances of +70 / −80 mm (inside the
//!   ±80 mm kinematic sweep), a progressive rate of 50 kN/m rising to 10 kN at 25 mm past
//!   contact.
//! - Steering: with the file's rack (`steering.rack_travel_per_rev_m`) on a double-wishbone
//!   front, the kinematic steering map of the linkage (each road wheel's steer against rack
//!   travel); without it, the overall ratio `i` with a rack of [`RACK_PER_PINION_RAD_M`] (a
//!   c-factor of 50 mm per pinion turn, usual for passenger cars) and the linear map
//!   `δ = x / (c i)` on both wheels. The column stands for a manual column (the model has
//!   no power assist, so the file's torsion-bar stiffness of an assisted column is not
//!   used). Column stiffness [`COLUMN_STIFFNESS_N_M_PER_RAD`], damping and inertia:
//!   defaults below.
//! - Inline tyres carry only the lateral curve: the longitudinal curve and the relaxation
//!   lengths are those of the property file of the same tyre (the Chrono Sedan 245/40R18
//!   PAC2002 file, whose lateral coefficients the inline set repeats):
//!   [`complete_inline_tyre`].

use kandc_compliance::suspension::SuspensionInput;
use kandc_dynamics::VehicleModel;
use kandc_dynamics::maps::{DamperCurve, SteeringMap, TravelMap, TravelStop};
use kandc_dynamics::model::{
    AligningMoment, AntiRollBar, CoilSpring, Corner, CornerKinematics, Damper, Side,
    SteeringSystem, Wheel,
};
use kandc_handling3dof::tyre::CamberStiffness;
use kandc_kinematics::{Method, Suspension};
use kandc_tyre::{Pac2002, TyreSide};

use crate::error::Error;
use crate::{Axle, ResolvedVehicle, STANDARD_GRAVITY_M_PER_S2};

/// Sprung pitch inertia over sprung yaw inertia: an assumption (module docs).
pub const PITCH_TO_YAW_INERTIA: f64 = 0.9;
/// Spin inertia of a wheel with its tyre, kg m^2 (module docs).
pub const WHEEL_SPIN_INERTIA_KG_M2: f64 = 0.95;
/// Rack travel per pinion angle, m/rad: 50 mm per pinion turn.
pub const RACK_PER_PINION_RAD_M: f64 = 0.05 / std::f64::consts::TAU;
/// Steering-column torsional stiffness between steering wheel and pinion, N m/rad: a
/// power-steering column's effective stiffness (torsion bar with the assist acting), about
/// 20 N m/deg.
pub const COLUMN_STIFFNESS_N_M_PER_RAD: f64 = 1150.0;
/// Steering-column damping, N m s/rad (small: a damping ratio of about 0.2 with
/// [`STEERING_INERTIA_KG_M2`]).
pub const COLUMN_DAMPING_N_M_S_PER_RAD: f64 = 1.5;
/// Inertia of pinion, rack and road wheels about their steering axes referred to the pinion,
/// kg m^2: the rack (Chrono Sedan steering link 1.9 kg) times `c²`, plus two wheels of about
/// 1 kg m² about their kingpins over the square of the overall ratio (16).
pub const STEERING_INERTIA_KG_M2: f64 = 0.008;
/// Bump stop (module docs).
pub const BUMP_STOP: TravelStop = TravelStop {
    engage_travel_m: 0.07,
    linear_rate_n_per_m: 50_000.0,
    cubic_rate_n_per_m3: 5.6e8,
};
/// Rebound stop (module docs).
pub const REBOUND_STOP: TravelStop = TravelStop {
    engage_travel_m: -0.08,
    linear_rate_n_per_m: 50_000.0,
    cubic_rate_n_per_m3: 5.6e8,
};
/// Rack travel tabulated by the linear steering map, m (each way).
const MAX_RACK_M: f64 = 0.08;
/// Travel range and step of the kinematic sweep, m.
const SWEEP_M: (f64, f64) = (0.08, 0.005);
/// Degree of the fitted maps.
const DEGREE: usize = 5;

/// The inline tyre's PAC2002 coefficients completed with the longitudinal curve and the
/// relaxation lengths of the reference tyre's property file (Chrono `Sedan_Pac02Tire.tir`,
/// 245/40R18: `PCX1` … `PKX3`, `PTX1` … `PTX3`, `PTY1`, `PTY2`; its shifts are left out so
/// that the tyre stays symmetric like the inline lateral set). A `.tir` tyre is returned as
/// it is.
#[must_use]
pub fn complete_inline_tyre(mut tyre: Pac2002) -> Pac2002 {
    let c = &mut tyre.coefficients;
    if c.pkx1 == 0.0 {
        c.pcx1 = 1.6411;
        c.pdx1 = 1.1739;
        c.pdx2 = -0.16395;
        c.pex1 = 0.46403;
        c.pex2 = 0.25022;
        c.pex3 = 0.067_842;
        c.pkx1 = 22.303;
        c.pkx2 = 0.48896;
        c.pkx3 = 0.21253;
    }
    if c.ptx1 == 0.0 {
        c.ptx1 = 2.3657;
        c.ptx2 = 1.4112;
        c.ptx3 = 0.56626;
    }
    if c.pty1 == 0.0 {
        c.pty1 = 2.1439;
        c.pty2 = 1.9829;
    }
    tyre
}

/// Rack travel per pinion radian and the steering table of the vehicle: with the file's rack
/// (`steering.rack_travel_per_rev_m`) on a double-wishbone front, the kinematic steering map
/// of the linkage (both road wheels' steer against rack travel, the inner tie-rod joints moved
/// along the rack, `kandc_kinematics::steering::steering_map`), tabulated over ±[`MAX_RACK_M`]
/// with the rack's sign chosen so that a positive pinion angle steers left; otherwise the
/// linear map of the overall ratio at [`RACK_PER_PINION_RAD_M`].
fn steering_of(r: &ResolvedVehicle) -> Result<(f64, SteeringMap), Error> {
    const POINTS: usize = 33;
    let v = &r.vehicle;
    let (Some(c), Some(front)) = (v.steering.rack_travel_per_rev_m, v.front.double_wishbone())
    else {
        return Ok((
            RACK_PER_PINION_RAD_M,
            SteeringMap::linear(v.steering.ratio, RACK_PER_PINION_RAD_M, MAX_RACK_M),
        ));
    };
    let dw = kandc_kinematics::DoubleWishbone::new(&front.hardpoints)
        .map_err(Error::kinematics("front double wishbone"))?;
    let gain = kandc_kinematics::steering::steering_gain_rad_per_m(&dw, 1e-4)
        .map_err(Error::kinematics("steering gain"))?;
    let sign = gain.signum();
    let racks: Vec<f64> = (0..POINTS)
        .map(|k| MAX_RACK_M * (2.0 * k as f64 / (POINTS - 1) as f64 - 1.0))
        .collect();
    let linkage: Vec<f64> = racks.iter().map(|x| sign * x).collect();
    let map = kandc_kinematics::steering::steering_map(&dw, &linkage, 0.0)
        .map_err(Error::kinematics("steering map over the rack's travel"))?;
    Ok((
        c / std::f64::consts::TAU,
        SteeringMap {
            rack_travel_m: racks,
            left_steer_rad: map.iter().map(|p| p.left.steer_rad).collect(),
            right_steer_rad: map.iter().map(|p| p.right.steer_rad).collect(),
        },
    ))
}

/// The rigid linkage of an axle.
fn axle_kinematics(r: &ResolvedVehicle, axle: Axle) -> Result<Suspension, Error> {
    match axle {
        Axle::Front => r.vehicle.front_kinematics(),
        Axle::Rear => r.vehicle.rear_kinematics(),
    }
    .map_err(Error::kinematics(format!("{axle} linkage")))
}

/// One axle's maps (left side, axle frame) from the sweep.
struct AxleMaps {
    wheel_centre: [Vec<f64>; 3],
    contact: [Vec<f64>; 3],
    toe: Vec<f64>,
    camber: Vec<f64>,
    spring: Vec<f64>,
    damper: Vec<f64>,
    bar: Vec<f64>,
    travel: Vec<f64>,
    levers: [f64; 2],
}

fn sweep(r: &ResolvedVehicle, axle: Axle) -> Result<AxleMaps, Error> {
    let s = axle_kinematics(r, axle)?;
    let travel = kandc_kinematics::sweep::travel_values(-SWEEP_M.0, SWEEP_M.0, SWEEP_M.1)
        .map_err(Error::kinematics(format!("{axle} sweep")))?;
    let points = kandc_kinematics::sweep::sweep_parallel(&s, &travel, Method::General)
        .map_err(Error::kinematics(format!("{axle} sweep")))?;
    let bar = match suspension_input_of(r, axle) {
        SuspensionInput::DoubleWishbone(d) => (d.bar.member, d.bar.point),
        SuspensionInput::MultiLink(m) => (m.bar.member, m.bar.point),
    };
    let mut out = AxleMaps {
        wheel_centre: Default::default(),
        contact: Default::default(),
        toe: vec![],
        camber: vec![],
        spring: vec![],
        damper: vec![],
        bar: vec![],
        travel: travel.clone(),
        levers: [0.0; 2],
    };
    let missing = |what: &'static str| Error::NotFinite {
        stage: format!("{axle} kinematics"),
        quantity: what,
        value: f64::NAN,
    };
    for k in &points {
        for j in 0..3 {
            out.wheel_centre[j].push(k.wheel_centre[j]);
            out.contact[j].push(k.contact[j] - k.wheel_centre[j]);
        }
        out.toe.push(k.toe_rad);
        out.camber.push(k.camber_rad);
        out.spring
            .push(k.spring_length_m.ok_or_else(|| missing("spring length"))?);
        out.damper
            .push(k.damper_length_m.ok_or_else(|| missing("damper length"))?);
        let member_pose = match &s {
            Suspension::DoubleWishbone { model, .. } => {
                let h = model.hardpoints();
                let arm = if bar.0 == "uca" {
                    (model.upper_arm(), h.uca_outer)
                } else {
                    (model.lower_arm(), h.lca_outer)
                };
                arm.0.pose(arm.0.angle_of(&(k.pose * arm.1)))
            }
            Suspension::MultiLink(m) => m
                .member_pose(&bar.0, &k.pose)
                .map_err(Error::kinematics(format!("{axle} anti-roll bar member")))?,
        };
        out.bar.push((member_pose * bar.1).z - bar.1.z);
        if k.travel_m.abs() < 1e-12 {
            out.levers = [k.offsets.mechanical_trail_m, k.offsets.scrub_radius_m];
        }
    }
    Ok(out)
}

fn suspension_input_of(r: &ResolvedVehicle, axle: Axle) -> SuspensionInput {
    crate::suspension::suspension_input(r, axle)
}

fn fit(travel: &[f64], values: &[f64], what: &str) -> Result<TravelMap, Error> {
    TravelMap::fit(travel, values, DEGREE).map_err(|e| Error::dynamics(what, e))
}

/// The dynamics model of a resolved vehicle (see the module docs for every input's source).
#[allow(clippy::too_many_lines)]
pub fn dynamics_model(r: &ResolvedVehicle) -> Result<VehicleModel, Error> {
    let v = &r.vehicle;
    let b = &v.body;
    let l = r.wheelbase_m;
    let h_s = crate::params::sprung_cg_height_m(r);
    let kc = crate::ComplianceKc::new(r)?;
    let (front_model, rear_model) = kc.axles();
    let mut corners = Vec::with_capacity(4);
    let mut bars = Vec::with_capacity(2);
    let mut unsprung_x2 = 0.0;
    for (axle, model) in [(Axle::Front, front_model), (Axle::Rear, rear_model)] {
        let mut maps = sweep(r, axle)?;
        let half_track = maps.wheel_centre[1][maps.travel.len() / 2];
        let (x_axle, share) = match axle {
            Axle::Front => (b.cg_to_front_axle_m, b.cg_to_rear_axle_m / l),
            Axle::Rear => (-b.cg_to_rear_axle_m, b.cg_to_front_axle_m / l),
        };
        let mu = b.unsprung_mass_kg * share / 2.0;
        unsprung_x2 += 2.0 * mu * (x_axle * x_axle + half_track * half_track);
        let input = suspension_input_of(r, axle);
        let (spring, bar_rate) = match &input {
            SuspensionInput::DoubleWishbone(d) => (d.spring, d.bar.rate_n_per_m),
            SuspensionInput::MultiLink(m) => (m.spring, m.bar.rate_n_per_m),
        };
        let damper_c = match axle {
            Axle::Front => v.front.damper_coefficient_n_s_per_m(),
            Axle::Rear => v.rear.damper_coefficient_n_s_per_m(),
        };
        let akc = model
            .coefficients(&model.unit_scales())
            .map_err(Error::compliance(format!("{axle} axle coefficients")))?;
        let compliance = crate::dynamics_compliance::compliance_maps(&model.suspension)?;
        let lateral = v.tyres.lateral_tyre(axle)?;
        let (tyre, added_camber, aligning) = match lateral.camber {
            CamberStiffness::PerLoad { per_rad } => (
                complete_inline_tyre(lateral.tyre),
                per_rad,
                AligningMoment::PneumaticTrail {
                    trail_m: v.tyres.pneumatic_trail_m,
                },
            ),
            CamberStiffness::FromTyre => (lateral.tyre, 0.0, AligningMoment::FromTyre),
        };
        let link = fit(&maps.travel, &maps.bar, "anti-roll bar link")?;
        // The elastic parts of the K&C that a rigid-linkage sweep does not see: the bushings'
        // share of the wheel rate (in parallel with the spring), and the bushings' deflection
        // under the spring and bar forces in roll, which changes roll steer and roll camber.
        // Both enter as what the compliance crate computes for this axle (`AxleKc`): a
        // parallel rate (`K_w` less what the model's own forces give, below) and linear
        // corrections of the toe and camber maps' slopes so that `ε = toe' t/2` and
        // `Γ = −camber' t/2 − 1` (left wheel, `z = ∓ φ t/2`) are the K&C roll steer and roll
        // camber.
        let toe_map = fit(&maps.travel, &maps.toe, "toe")?;
        let camber_map = fit(&maps.travel, &maps.camber, "camber")?;
        let toe_slope = akc.roll_steer / half_track - toe_map.eval(0.0).1;
        let camber_slope = -(akc.roll_camber + 1.0) / half_track - camber_map.eval(0.0).1;
        let toe: Vec<f64> = maps
            .toe
            .iter()
            .zip(&maps.travel)
            .map(|(t, s)| t + toe_slope * s)
            .collect();
        let camber: Vec<f64> = maps
            .camber
            .iter()
            .zip(&maps.travel)
            .map(|(c, s)| c + camber_slope * s)
            .collect();
        // The jacking of the lateral tyre forces: by virtual work (Kane & Levinson 1985,
        // ch. 6) a lateral force `Fy` at the contact point `P(s)` gives the travel the
        // generalised force `Fy dPy/ds`, which a vertical contact force balances when
        // `ΔFz dPz/ds + Fy dPy/ds = 0`; on a swing arm through the roll centre at height `h`
        // above the ground in the centre plane (left wheel at `y = t/2`) the contact point's
        // path is normal to the line to that centre, so `dPy/dPz = h / (t/2)` and the jacking
        // force per lateral force is `h / (t/2)` (Milliken & Milliken, Race Car Vehicle
        // Dynamics, 1995, ch. 17; Dixon, Suspension Geometry and Computation, 2009, ch. 6).
        // The rigid sweep gives the kinematic centre; the K&C rig's is force-based (the
        // bushings deflect under the lateral force), so the contact point's lateral slope is
        // corrected linearly to `dPy/ds = h_kc (dPz/ds) / (t/2)`, mirror-symmetric.
        let contact_slope = {
            let mid = maps.travel.len() / 2;
            let (wy, cy) = (
                fit(&maps.travel, &maps.wheel_centre[1], "wheel centre")?,
                fit(&maps.travel, &maps.contact[1], "contact point")?,
            );
            let (wz, cz) = (
                fit(&maps.travel, &maps.wheel_centre[2], "wheel centre")?,
                fit(&maps.travel, &maps.contact[2], "contact point")?,
            );
            let half_contact = maps.wheel_centre[1][mid] + maps.contact[1][mid];
            let dz = wz.eval(0.0).1 + cz.eval(0.0).1;
            akc.roll_centre_height_m * dz / half_contact - wy.eval(0.0).1 - cy.eval(0.0).1
        };
        for (c, s) in maps.contact[1].iter_mut().zip(&maps.travel) {
            *c += contact_slope * s;
        }
        let spring_map = fit(&maps.travel, &maps.spring, "spring length")?;
        let (_, mr) = spring_map.eval(0.0);
        // The K&C wheel rate is the rig's whole tangent with the wheel centre held on its
        // vertical support (the travel `s` is the wheel centre's height): the spring's `k L'²`,
        // the bushings, and the geometric stiffness of the preloaded spring, `−P L''` (the
        // tangent of a generalised force `F dL/ds` is `dF/ds L' + F L''`; Kane & Levinson
        // 1985, ch. 6). The model's own spring force `(P + k (L0 − L)) L'` gives that last term
        // again, so the parallel rate is what is left: `K_w − (k L'² − P L'')`. (The model's
        // tyre load acts at the contact point, whose path curves, `Fz d²Pz/ds²`; the rig's
        // support at the wheel centre has no such term: that is a real difference, not a
        // double count.)
        let l2 = spring_map.second_derivative(0.0);
        let own = spring.rate_n_per_m * mr * mr - spring.preload_n * l2;
        let parallel = (akc.wheel_rate_n_per_m - own).max(0.0);
        let first = corners.len();
        for side in [Side::Left, Side::Right] {
            let m = if side == Side::Left { 1.0 } else { -1.0 };
            let offset = [x_axle, 0.0, -h_s];
            let wc: Vec<TravelMap> = (0..3)
                .map(|j| {
                    let y: Vec<f64> = maps.wheel_centre[j]
                        .iter()
                        .map(|&p| if j == 1 { m * p } else { p } + offset[j])
                        .collect();
                    fit(&maps.travel, &y, "wheel centre")
                })
                .collect::<Result<_, _>>()?;
            let cp: Vec<TravelMap> = (0..3)
                .map(|j| {
                    let y: Vec<f64> = maps.contact[j]
                        .iter()
                        .map(|&p| if j == 1 { m * p } else { p })
                        .collect();
                    fit(&maps.travel, &y, "contact point")
                })
                .collect::<Result<_, _>>()?;
            let to3 = |v: Vec<TravelMap>| -> [TravelMap; 3] {
                let mut it = v.into_iter();
                std::array::from_fn(|_| it.next().unwrap_or_else(|| TravelMap::linear(0.0, 0.0)))
            };
            corners.push(Corner {
                side,
                unsprung_mass_kg: mu,
                steered: (axle == Axle::Front).then_some(side),
                kinematics: CornerKinematics {
                    wheel_centre_m: to3(wc),
                    contact_from_centre_m: to3(cp),
                    toe_rad: fit(&maps.travel, &toe, "toe")?,
                    camber_rad: fit(&maps.travel, &camber, "camber")?,
                },
                compliance: compliance[usize::from(side == Side::Right)].clone(),
                spring: CoilSpring {
                    length_m: spring_map.clone(),
                    rate_n_per_m: spring.rate_n_per_m,
                    preload_n: spring.preload_n,
                },
                parallel_rate_n_per_m: parallel,
                damper: Damper {
                    length_m: fit(&maps.travel, &maps.damper, "damper length")?,
                    curve: DamperCurve::Linear {
                        coefficient_n_s_per_m: damper_c,
                    },
                },
                bump_stop: BUMP_STOP,
                rebound_stop: REBOUND_STOP,
                steering_levers_m: maps.levers,
                wheel: Wheel {
                    tyre,
                    mounted: if side == Side::Left {
                        TyreSide::Left
                    } else {
                        TyreSide::Right
                    },
                    aligning,
                    added_camber_stiffness_per_load: added_camber,
                    free_radius_m: v.tyres.unloaded_radius_m,
                    vertical_stiffness_n_per_m: v.tyres.vertical_stiffness_n_per_m,
                    spin_inertia_kg_m2: WHEEL_SPIN_INERTIA_KG_M2,
                },
            });
        }
        bars.push(AntiRollBar {
            corners: [first, first + 1],
            link_m: [link.clone(), link],
            rate_n_per_m: bar_rate,
        });
    }
    let yaw_s = b.yaw_inertia_kg_m2 - unsprung_x2;
    let (rack_per_pinion, steering_table) = steering_of(r)?;
    let mut it = corners.into_iter();
    let corners: [Corner; 4] = std::array::from_fn(|_| it.next().expect("four corners"));
    let model = VehicleModel {
        sprung_mass_kg: b.sprung_mass_kg,
        sprung_inertia_kg_m2: [
            [b.roll_inertia_kg_m2, 0.0, -b.roll_yaw_product_kg_m2],
            [0.0, PITCH_TO_YAW_INERTIA * yaw_s, 0.0],
            [-b.roll_yaw_product_kg_m2, 0.0, yaw_s],
        ],
        gravity_m_per_s2: STANDARD_GRAVITY_M_PER_S2,
        corners,
        bars,
        steering: SteeringSystem {
            rack_per_pinion_rad_m: rack_per_pinion,
            map: steering_table,
            column_stiffness_n_m_per_rad: COLUMN_STIFFNESS_N_M_PER_RAD,
            column_damping_n_m_s_per_rad: COLUMN_DAMPING_N_M_S_PER_RAD,
            inertia_kg_m2: STEERING_INERTIA_KG_M2,
        },
        aero: None,
    };
    model
        .validate()
        .map_err(|e| Error::dynamics("the model built from the vehicle", e))?;
    Ok(model)
}
