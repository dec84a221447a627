//! Static alignment and the axles' sideslip in a turn (Gao & Wu 2021, Figs 20-21), for the
//! context's vehicle from its own K&C.
//!
//! # What the paper plots
//!
//! - Fig 20 ("The effect of toe angle on wheel's side slip angle") is a qualitative sketch of
//!   the tyre's side force against slip angle at the inner and the outer wheel's load: with a
//!   static toe `delta_0` the outer wheel runs at `alpha + delta_0` and the inner at
//!   `alpha - delta_0` (text before eq 66; the static toe is eq 67's `±alpha_0` term), and
//!   since the outer, more heavily loaded wheel gains more force than the inner loses, toe-in
//!   lowers the axle's slip angle in a turn.
//! - Fig 21 ("Effect of camber on understeer/oversteer characteristic") is a qualitative
//!   sketch of the wheel's side slip angle against centripetal acceleration for positive,
//!   zero and negative camber: positive camber raises it, negative camber lowers it.
//!
//! Neither figure carries numbers or names a vehicle.
//!
//! # What we plot
//!
//! The same effects computed for the vehicle: the axle sideslip angle
//! (`alpha_f = delta - beta - a r / V`, `alpha_r = -beta + b r / V`, positive in a left
//! turn) each axle needs in a steady turn, against the lateral acceleration (0 to the tyre
//! limit in 0.025 g steps), from the handling rows `fig20`, `fig21` of this module's data: the vehicle
//! file's PAC2002 tyres with lateral load transfer ([`super::nonlinear_tyres`]) and the
//! vehicle's own K&C at design (roll steer, roll camber, lateral-force and aligning-torque
//! compliance steer and camber from the compliance crate's solver), so the curves bend
//! towards the limit as the tyres saturate. One panel per axle; one series per static
//! setting of both wheels of that axle. Each setting is the wheels' whole static toe or
//! camber (the reference vehicle's wheel spin axes give zero toe and camber at design, and
//! the handling model takes no static alignment from the file):
//!
//! - `fig20`: toe per wheel [`FIG20_TOE_DEG`] out, zero, and the same in. 0.25 deg per wheel
//!   (0.5 deg total) is the width of a production alignment tolerance band; 0.5 deg per
//!   wheel is a deliberately large setting that makes the effect visible below the limit.
//! - `fig21`: ISO camber per wheel (top outboard positive) [`FIG21_CAMBER_DEG`] negative,
//!   zero, and the same positive: -1 deg is a usual passenger-car setting, -2 deg a sporty
//!   one; the positive settings show the paper's contrast.
//!
//! The axle's slip angle depends only on that axle's own alignment (the force each axle must
//! give in a steady turn is fixed by the mass and the axle positions), so varying one axle
//! and holding the other is the same as varying both axles alike.

use kandc_handling3dof::VehicleParams;
use kandc_handling3dof::tyre::NonlinearTyres;
use kandc_vehicle::KcModel;
use kandc_vehicle::params::nonlinear_tyres;

use super::context::FigureContext;
use super::error::FigureError;
use super::handling_data as hf;
use super::model::{Axis, Chart, Figure, Panel, Series};

/// Static toe magnitudes of `fig20`, per wheel, deg, smallest first; each is drawn as toe-out
/// and as toe-in, beside zero toe.
pub const FIG20_TOE_DEG: [f64; 2] = [0.25, 0.5];

/// Static camber magnitudes of `fig21`, per wheel, deg, smallest first; each is drawn negative
/// and positive, beside zero camber.
pub const FIG21_CAMBER_DEG: [f64; 2] = [1.0, 2.0];

/// The vehicle's handling parameters from its own K&C at design, and its non-linear tyres.
fn vehicle_model(
    ctx: &FigureContext,
    id: &str,
) -> Result<(VehicleParams, NonlinearTyres), FigureError> {
    let analysis = |stage: &str| {
        let (id, stage) = (id.to_owned(), stage.to_owned());
        move |e: kandc_vehicle::Error| FigureError::Analysis {
            id,
            stage,
            source: Box::new(e),
        }
    };
    let chain = ctx.chain();
    let kc = chain
        .model
        .coefficients(&chain.design_scales())
        .map_err(analysis("the K&C coefficients at design"))?;
    let params = chain
        .params_of_kc(&kc)
        .map_err(analysis("the handling parameters"))?;
    let tyres = nonlinear_tyres(&chain.resolved.vehicle, &kc)
        .map_err(|e| analysis("the non-linear tyres")(e.into()))?;
    Ok((params, tyres))
}

/// One static setting's curves: the front and rear axle slip angle, deg, against lateral
/// acceleration, g.
struct Setting {
    name: String,
    front: Vec<(f64, f64)>,
    rear: Vec<(f64, f64)>,
}

/// The three settings (`-m`, zero, `+m`) of one magnitude, each as (name, front, rear); the
/// six columns of a handling-crate row are front `-`, 0, `+`, rear `-`, 0, `+`.
fn settings_of(names: [String; 3], rows: &[(f64, [f64; 6])]) -> [Setting; 3] {
    let column = |c: usize| rows.iter().map(|(g, s)| (*g, s[c])).collect::<Vec<_>>();
    let [minus, zero, plus] = names;
    [
        Setting {
            name: minus,
            front: column(0),
            rear: column(3),
        },
        Setting {
            name: zero,
            front: column(1),
            rear: column(4),
        },
        Setting {
            name: plus,
            front: column(2),
            rear: column(5),
        },
    ]
}

/// Order the settings of every magnitude as `-largest ... -smallest, zero, +smallest ...
/// +largest` (the zero setting from the magnitude whose curve reaches furthest) and draw
/// one panel per axle.
fn effect_figure(id: &str, title: &str, per_magnitude: Vec<[Setting; 3]>) -> Figure {
    let mut minus = Vec::new();
    let mut plus = Vec::new();
    let mut zero: Option<Setting> = None;
    for [m, z, p] in per_magnitude {
        minus.insert(0, m);
        plus.push(p);
        if zero
            .as_ref()
            .is_none_or(|best| z.front.len() > best.front.len())
        {
            zero = Some(z);
        }
    }
    let settings: Vec<Setting> = minus.into_iter().chain(zero).chain(plus).collect();
    let panel = |axle: &str, front: bool| {
        Panel::Chart(Chart {
            title: format!("{axle} axle"),
            x: Axis::new("lateral acceleration", "g"),
            y: Axis::new(&format!("{axle} axle sideslip angle"), "deg"),
            series: settings
                .iter()
                .map(|s| {
                    let points = if front { &s.front } else { &s.rear };
                    Series::line(&s.name, points.clone())
                })
                .collect(),
        })
    };
    Figure {
        id: id.to_owned(),
        title: title.to_owned(),
        panels: vec![panel("front", true), panel("rear", false)],
    }
}

fn handling_error(
    id: &str,
    stage: String,
) -> impl FnOnce(kandc_handling3dof::Error) -> FigureError {
    let id = id.to_owned();
    move |e| FigureError::Analysis {
        id,
        stage,
        source: Box::new(e),
    }
}

/// `fig20`: effect of static toe on the axle sideslip angle vs lateral acceleration (paper
/// Fig 20; module doc for what the paper plots and what we plot). Two panels (front, rear
/// axle), five series: toe-out 0.5 and 0.25 deg, zero toe, toe-in 0.25 and 0.5 deg per wheel
/// ([`FIG20_TOE_DEG`]). Toe-in lowers the slip angle the axle needs, toe-out raises it.
pub fn fig20(ctx: &FigureContext) -> Result<Figure, FigureError> {
    const ID: &str = "fig20";
    let (p, nt) = vehicle_model(ctx, ID)?;
    let mut per_magnitude = Vec::with_capacity(FIG20_TOE_DEG.len());
    for toe_deg in FIG20_TOE_DEG {
        let rows = hf::fig20(&p, &nt, toe_deg.to_radians()).map_err(handling_error(
            ID,
            format!("axle slip with {toe_deg} deg toe"),
        ))?;
        let rows: Vec<(f64, [f64; 6])> = rows
            .iter()
            .map(|r| {
                (
                    r.lat_acc_g,
                    [
                        r.front_slip_toe_out_deg,
                        r.front_slip_zero_toe_deg,
                        r.front_slip_toe_in_deg,
                        r.rear_slip_toe_out_deg,
                        r.rear_slip_zero_toe_deg,
                        r.rear_slip_toe_in_deg,
                    ],
                )
            })
            .collect();
        let names = [
            format!("toe-out {toe_deg} deg per wheel"),
            "zero toe".to_owned(),
            format!("toe-in {toe_deg} deg per wheel"),
        ];
        per_magnitude.push(settings_of(names, &rows));
    }
    Ok(effect_figure(
        ID,
        "Effect of static toe on axle sideslip angle vs lateral acceleration",
        per_magnitude,
    ))
}

/// `fig21`: effect of static camber on the axle sideslip angle vs lateral acceleration
/// (paper Fig 21; module doc for what the paper plots and what we plot). Two panels (front,
/// rear axle), five series: camber -2, -1, 0, +1, +2 deg per wheel ([`FIG21_CAMBER_DEG`],
/// ISO camber, top outboard positive). Negative camber lowers the slip angle the axle
/// needs, positive camber raises it.
pub fn fig21(ctx: &FigureContext) -> Result<Figure, FigureError> {
    const ID: &str = "fig21";
    let (p, nt) = vehicle_model(ctx, ID)?;
    let mut per_magnitude = Vec::with_capacity(FIG21_CAMBER_DEG.len());
    for camber_deg in FIG21_CAMBER_DEG {
        let rows = hf::fig21(&p, &nt, camber_deg.to_radians()).map_err(handling_error(
            ID,
            format!("axle slip with {camber_deg} deg camber"),
        ))?;
        let rows: Vec<(f64, [f64; 6])> = rows
            .iter()
            .map(|r| {
                (
                    r.lat_acc_g,
                    [
                        r.front_slip_camber_neg_deg,
                        r.front_slip_camber_zero_deg,
                        r.front_slip_camber_pos_deg,
                        r.rear_slip_camber_neg_deg,
                        r.rear_slip_camber_zero_deg,
                        r.rear_slip_camber_pos_deg,
                    ],
                )
            })
            .collect();
        let names = [
            format!("camber -{camber_deg} deg"),
            "zero camber".to_owned(),
            format!("camber +{camber_deg} deg"),
        ];
        per_magnitude.push(settings_of(names, &rows));
    }
    Ok(effect_figure(
        ID,
        "Effect of static camber on axle sideslip angle vs lateral acceleration",
        per_magnitude,
    ))
}
