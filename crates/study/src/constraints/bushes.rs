//! The bush constraints of a candidate: rubber shear strain and radial deflection, the worst
//! over the design load cases of [`crate::load_cases`] and both sides of each axle.

use kandc_bushing::{Direction, RubberBush};
use kandc_compliance::coefficients::AxleModel;
use kandc_compliance::model::Load;
use kandc_compliance::solver::{Equilibrium, SolverSettings, solve_equilibrium};
use kandc_kinematics::VehicleKc;
use kandc_vehicle::{Chain, KcModel};

use super::{
    AXLES, AxleModels, Candidate, ConstraintKind, ConstraintSettings, ConstraintValue, mass_data,
    split_scales,
};
use crate::load_cases::{BushStrain, LoadCase, LoadCaseSettings, MassData, bush_strain};

/// The worst response of one bush over the load cases and both sides.
#[derive(Debug, Clone, Copy)]
struct Worst {
    strain: f64,
    strain_at: (LoadCase, usize),
    deflection_m: f64,
    deflection_at: (LoadCase, usize),
}

/// Every model bushing's local deflection (static part included, module doc of
/// [`crate::load_cases`]) at an equilibrium.
fn bushing_deflections(model: &kandc_compliance::model::Model, eq: &Equilibrium) -> Vec<[f64; 6]> {
    model
        .bushings
        .iter()
        .map(|b| {
            let q = kandc_compliance::assembly::bushing_deflection(model, &eq.state, b);
            let rates = b.design_rates();
            std::array::from_fn(|i| {
                if i < 3 && rates[i] > 0.0 {
                    q[i] + b.preload[i] / rates[i]
                } else {
                    q[i]
                }
            })
        })
        .collect()
}

/// The local deflections of every bushing of one axle (both sides, model order) in one load
/// case, or why they could not be found.
fn load_case_deflections(
    axle: &AxleModel,
    scales: &[[f64; 6]],
    mass: &MassData,
    axle_index: usize,
    case: LoadCase,
    s: &LoadCaseSettings,
    wheel_rate_n_per_m: Option<f64>,
) -> Result<Vec<[f64; 6]>, String> {
    let mut sm = axle.suspension.clone();
    sm.set_scales(scales).map_err(|e| e.to_string())?;
    let mut loads = Vec::new();
    let n = match case {
        LoadCase::Cornering => s.cornering_g,
        LoadCase::Braking => s.braking_g,
        LoadCase::Acceleration => s.acceleration_g,
        LoadCase::Vertical => s.vertical_g,
    };
    if let Some(forces) = mass.wheel_forces(axle_index, case, n) {
        for (corner, f) in sm.corners.iter().zip(forces) {
            let fx_at = if f.fx_at_wheel_centre {
                corner.wheel_centre
            } else {
                corner.contact_patch
            };
            for (at, force) in [
                (fx_at, nalgebra::Vector3::new(f.fx_n, 0.0, 0.0)),
                (
                    corner.contact_patch,
                    nalgebra::Vector3::new(0.0, f.fy_n, 0.0),
                ),
            ] {
                if force.norm() > 0.0 {
                    loads.push(Load {
                        body: corner.knuckle,
                        at,
                        force,
                        moment: nalgebra::Vector3::zeros(),
                    });
                }
            }
        }
    } else {
        let rate = wheel_rate_n_per_m.ok_or("the wheel rate is not known")?;
        let travel = mass.vertical_travel_m(axle_index, n, rate, s.max_jounce_mm * 1e-3);
        sm.set_support_travels(&[travel, travel]);
    }
    let eq = solve_equilibrium(&sm.model, &loads, &sm.design, &SolverSettings::default())
        .map_err(|e| format!("the {} equilibrium failed: {e}", case.name()))?;
    Ok(bushing_deflections(&sm.model, &eq))
}

/// The worst strain and radial deflection of every bush of one axle over the load cases
/// and both sides (or why they could not be found).
fn axle_worst(
    axle: &AxleModel,
    axle_scales: &[[f64; 6]],
    bushes: &[(String, Option<RubberBush>)],
    mass: &MassData,
    ai: usize,
    load_cases: &LoadCaseSettings,
    rate: Option<f64>,
) -> Vec<Result<Worst, String>> {
    let nb = axle_scales.len();
    let mut worst: Vec<Result<Worst, String>> = vec![
        Ok(Worst {
            strain: 0.0,
            strain_at: (LoadCase::Cornering, 0),
            deflection_m: 0.0,
            deflection_at: (LoadCase::Cornering, 0),
        });
        nb
    ];
    let n_corner = axle.suspension.corners.len();
    for case in LoadCase::ALL {
        let d = load_case_deflections(axle, axle_scales, mass, ai, case, load_cases, rate);
        for (bi, w) in worst.iter_mut().enumerate() {
            let Ok(wv) = w else { continue };
            let q = match &d {
                Err(e) => {
                    *w = Err(e.clone());
                    continue;
                }
                Ok(q) => q,
            };
            for side in 0..n_corner {
                let qi = q[axle.suspension.corners[side].first_bushing + bi];
                let strain: Option<BushStrain> = bushes
                    .get(bi)
                    .and_then(|b| b.1.as_ref())
                    .map(|b| bush_strain(b, &qi));
                let radial = qi[Direction::Y.index()].hypot(qi[Direction::Z.index()]);
                if let Some(st) = strain
                    && st.combined > wv.strain
                {
                    wv.strain = st.combined;
                    wv.strain_at = (case, side);
                }
                if radial > wv.deflection_m {
                    wv.deflection_m = radial;
                    wv.deflection_at = (case, side);
                }
            }
        }
    }
    worst
}

pub(super) fn bush_constraints<M: KcModel + AxleModels>(
    chain: &Chain<M>,
    s: &ConstraintSettings,
    candidate: &Candidate,
    kc: Option<&VehicleKc>,
    out: &mut Vec<ConstraintValue>,
) {
    let mass = mass_data(chain);
    let (front, rear) = split_scales(chain, &candidate.scales);
    let models = chain.model.axle_models();
    let mut first = 0;
    for (ai, axle_scales) in [front, rear].iter().enumerate() {
        let nb = axle_scales.len();
        let bushes = &candidate.bushes[first..(first + nb).min(candidate.bushes.len())];
        first += nb;
        let rate = kc.map(|k| {
            if ai == 0 {
                k.front.wheel_rate_n_per_m
            } else {
                k.rear.wheel_rate_n_per_m
            }
        });
        let worst = match models {
            None => vec![Err("this k&c source has no suspension model".to_owned()); nb],
            Some(m) => axle_worst(m[ai], axle_scales, bushes, &mass, ai, &s.load_cases, rate),
        };
        let side_name = |side: usize| if side == 0 { "left" } else { "right" };
        for (bi, w) in worst.iter().enumerate() {
            let name = bushes.get(bi).map_or("?", |b| b.0.as_str());
            let has_rubber = bushes.get(bi).is_some_and(|b| b.1.is_some());
            if s.max_shear_strain.is_finite() && has_rubber {
                let v = w.clone().map(|w| w.strain);
                let mut c = ConstraintValue::new(
                    ConstraintKind::BushStrain,
                    format!("{} {name} rubber shear strain", AXLES[ai]),
                    "-",
                    v,
                    s.max_shear_strain,
                    true,
                );
                if let Ok(w) = w {
                    c = c.with_note(format!(
                        "worst: {}, {} side",
                        w.strain_at.0.name(),
                        side_name(w.strain_at.1)
                    ));
                }
                out.push(c);
            }
            if s.max_radial_deflection_mm.is_finite() {
                let v = w.clone().map(|w| w.deflection_m * 1e3);
                let mut c = ConstraintValue::new(
                    ConstraintKind::BushDeflection,
                    format!("{} {name} radial deflection", AXLES[ai]),
                    "mm",
                    v,
                    s.max_radial_deflection_mm,
                    true,
                );
                if let Ok(w) = w {
                    c = c.with_note(format!(
                        "worst: {}, {} side",
                        w.deflection_at.0.name(),
                        side_name(w.deflection_at.1)
                    ));
                }
                out.push(c);
            }
        }
    }
}
