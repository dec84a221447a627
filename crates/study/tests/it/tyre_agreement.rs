//! The PAC2002 lateral characteristic lives once, in `kandc-tyre`; the vehicle file's resolver
//! (`kandc_vehicle::ResolvedTyre`, the linear handling model's cornering stiffness) and the
//! non-linear tyre of steady-state cornering (`kandc_handling3dof::tyre::LateralTyre`) both
//! read it. The study is the first layer that sees both, so it checks here that they agree,
//! and both against a hand calculation of Pacejka (2012) eq. 4.E25.

use approx::assert_relative_eq;
use kandc_kinematics::VehicleKc;
use kandc_tyre::TyreSide;
use kandc_vehicle::params::nonlinear_tyres;
use kandc_vehicle::{Axle, ResolvedTyre};
use kandc_vehicle::{KcModel, vehicle_chain};

use crate::study_support::resolved;

#[test]
fn resolver_and_nonlinear_tyre_give_the_same_cornering_stiffness() {
    let r = resolved();
    let ctx = crate::reference_ctx();
    let chain = vehicle_chain(ctx.vehicle_toml()).unwrap();
    let kc: VehicleKc = chain.model.coefficients(&chain.design_scales()).unwrap();
    let mf = nonlinear_tyres(&r.vehicle, &kc).unwrap().front;
    let t = &r.vehicle.tyres;
    let (fz0, pky1, pky2) = (t.nominal_load_n.unwrap(), t.pky1.unwrap(), t.pky2.unwrap());
    let trail = t.pneumatic_trail_m;
    for fz in [1_000.0, 2_500.0, fz0, 5_000.0, 8_000.0] {
        let resolver =
            ResolvedTyre::at_load(&mf, Axle::Front, fz, trail).cornering_stiffness_n_per_rad;
        let handling = mf.cornering_stiffness(fz);
        assert_relative_eq!(resolver, handling, max_relative = 1e-12);
        // The tangent of the force at zero slip, by central difference of the force itself.
        let h = 1e-6;
        let f = |a: f64| mf.force_and_slope(TyreSide::Left, a, fz).0;
        let slope = (f(h) - f(-h)) / (2.0 * h);
        assert_relative_eq!(slope, handling, max_relative = 1e-6);
    }
    // At the nominal load, eq. 4.E25 reduces to |PKY1| Fz0 sin(2 atan(1 / PKY2)).
    let by_hand = pky1.abs() * fz0 * (2.0 * (1.0 / pky2).atan()).sin();
    assert_relative_eq!(mf.cornering_stiffness(fz0), by_hand, max_relative = 1e-12);
    // The resolved front tyre is the one at half the static front axle load.
    assert_relative_eq!(
        r.front_tyre.cornering_stiffness_n_per_rad,
        mf.cornering_stiffness(0.5 * r.front_axle_load_n),
        max_relative = 1e-12
    );
}
