//! The exact-compliance mode of the full-vehicle model: at every evaluation the wheels'
//! deflections come from the compliance crate's non-linear static equilibrium of each axle
//! at the present travels and under the present tyre loads, in place of the compliance
//! matrices of [`crate::dynamics_input`].
//!
//! Each axle (both sides, the anti-roll bar, the rig's vertical supports at the wheel
//! centres) has its supports moved to the corners' present travels (left and right apart: in
//! roll the bar is wound up), and two equilibria are solved by Newton: the unloaded one at
//! that travel, from the previous unloaded one (solved again only when the travels change;
//! the fixed point of the deflections and the tyre forces calls several times per
//! evaluation at one travel), and the loaded one, from the previous loaded one, with the
//! ground's forces on the tyres `Fx`, `Fy` at the contact patches and `Mz` on the upright.
//! The deflections are the changes of steer, inclination and wheel-centre position from the
//! unloaded to the loaded equilibrium ([`crate::dynamics_compliance::deflection`]): the
//! travel's own pose change, and the bushings' deflection in roll under the spring and bar
//! forces, stay the kinematic maps'.
//!
//! Cost: per evaluation one loaded solve per axle and step of the fixed point, and one
//! unloaded solve per axle at each new travel (every Runge–Kutta stage); 1.3–2× the former
//! mode, which held the wheels at design height with one solve per axle and evaluation, and
//! some 150–400× the maps (the `kandc-benches` `dynamics` bench, 0.5 s of a 0.5 Hz sine steer
//! at 100 km/h; the README's benchmark table has the measurement).

use kandc_compliance::solver::{Equilibrium, SolverSettings, solve_equilibrium};
use kandc_compliance::suspension::{Joints, Layout, SuspensionModel};
use kandc_dynamics::ExactCompliance;

use crate::dynamics_compliance::{axle_loads, deflection, unloaded};
use crate::error::Error;
use crate::suspension::suspension_model;
use crate::{Axle, ResolvedVehicle};

/// One axle's model with its last equilibria.
#[derive(Debug, Clone)]
struct ExactAxle {
    model: SuspensionModel,
    /// The travels (left, right; m) of `unloaded`, `None` before the first evaluation.
    travel_m: Option<[f64; 2]>,
    /// The unloaded equilibrium at `travel_m`.
    unloaded: Equilibrium,
    /// The last loaded equilibrium.
    loaded: Equilibrium,
}

/// Both axles' suspension models with their last equilibria.
#[derive(Debug, Clone)]
pub struct ExactAxles {
    axles: [ExactAxle; 2],
    settings: SolverSettings,
}

impl ExactAxles {
    /// The two axles of `r` with elastic bushings, at their design equilibria.
    pub fn new(r: &ResolvedVehicle) -> Result<Self, Error> {
        let axle = |a| -> Result<ExactAxle, Error> {
            let model = suspension_model(r, a, Layout::Axle, Joints::Bushings)?;
            Ok(ExactAxle {
                unloaded: model.design.clone(),
                loaded: model.design.clone(),
                travel_m: None,
                model,
            })
        };
        Ok(Self {
            axles: [axle(Axle::Front)?, axle(Axle::Rear)?],
            settings: SolverSettings::default(),
        })
    }
}

impl ExactCompliance for ExactAxles {
    fn deflections(
        &mut self,
        travel_m: &[f64; 4],
        loads: &[[f64; 3]; 4],
    ) -> Result<[[f64; 4]; 4], String> {
        let mut out = [[0.0; 4]; 4];
        for (a, axle) in self.axles.iter_mut().enumerate() {
            let travel = [travel_m[2 * a], travel_m[2 * a + 1]];
            if axle.travel_m != Some(travel) {
                axle.model.set_support_travels(&travel);
                axle.unloaded = unloaded(&axle.model, &axle.unloaded).map_err(|e| e.to_string())?;
                axle.travel_m = Some(travel);
            }
            let m = &axle.model;
            let applied = axle_loads(m, &[loads[2 * a], loads[2 * a + 1]]);
            let eq = solve_equilibrium(&m.model, &applied, &axle.loaded, &self.settings)
                .map_err(|e| format!("{} axle: {e}", m.axle))?;
            for k in 0..2 {
                out[2 * a + k] = deflection(m, k, &axle.unloaded.state, &eq.state);
            }
            axle.loaded = eq;
        }
        Ok(out)
    }
}
