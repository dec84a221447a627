//! The ISO 3888-2 lane change on the full-vehicle model of the reference sedan: passed at a
//! speed where the driver's line asks well under the tyres' grip, failed where it asks more
//! than any tyre gives.

use kandc_dynamics::manoeuvre::LaneChange;
use kandc_dynamics::{Manoeuvre, Metrics, SimulationOptions, VehicleInfo, initial_state, simulate};
use kandc_vehicle::dynamics_input::dynamics_model;
use kandc_vehicle::{STANDARD_GRAVITY_M_PER_S2, evaluate};

use crate::common::SEDAN;

/// The sedan's lane-change metrics at `kmh`.
fn lane_change(kmh: f64) -> (kandc_dynamics::metrics::LaneChangeMetrics, f64) {
    let e = evaluate(SEDAN).expect("evaluates");
    let r = &e.resolved;
    let v = &r.vehicle;
    let understeer = kandc_handling3dof::steady::understeer(&e.params)
        .expect("understeer")
        .gradient_rad_per_m_s2;
    // The drivers' view of the car, written here: a body 0.125 m beyond the wider track
    // each side, 0.9 m ahead of the front axle and 1.0 m behind the rear, front-wheel
    // drive, a 540 deg lock.
    let info = VehicleInfo {
        wheelbase_m: r.wheelbase_m,
        steering_ratio: v.steering.ratio,
        mass_kg: r.total_mass_kg,
        wheel_radius_m: v.tyres.loaded_radius_m,
        drive_share: [0.5, 0.5, 0.0, 0.0],
        body_width_m: v.front.track_m().max(v.rear.track_m()) + 0.25,
        body_length_m: r.wheelbase_m + 1.9,
        cg_to_front_m: v.body.cg_to_front_axle_m + 0.9,
        max_steering_wheel_rad: 540_f64.to_radians(),
        understeer_rad_per_m_s2: understeer,
    };
    let m = Manoeuvre::LaneChange(LaneChange {
        speed_m_per_s: kmh / 3.6,
        ..LaneChange::default()
    });
    let model = dynamics_model(r).expect("builds");
    let histories: Vec<_> = m
        .runs(&info)
        .expect("runs")
        .into_iter()
        .map(|mut run| {
            let init = initial_state(&model, run.initial_speed_m_per_s).expect("equilibrium");
            let options = SimulationOptions {
                duration_s: run.duration_s,
                ..SimulationOptions::default()
            };
            simulate(&model, &init, &mut run.driver, &options).expect("simulates")
        })
        .collect();
    let Metrics::LaneChange(out) = m.metrics(&info, &histories).expect("metrics") else {
        panic!("a lane change gives lane-change metrics");
    };
    let k = LaneChange::default()
        .plan(&info)
        .expect("a line")
        .peak_curvature_per_m;
    (out, k)
}

#[test]
fn the_sedan_passes_the_lane_change_at_55_kmh_and_fails_at_100() {
    let g = STANDARD_GRAVITY_M_PER_S2;
    // At 55 km/h (15.3 m/s) the line asks u^2 kappa = 233 kappa, for kappa of 0.03-0.04 /m
    // 7.0-9.3 m/s^2: near the tyres' grip (the sedan holds 8.5-8.9 m/s^2 on the circle);
    // the driver, cutting the line a little inside its corners, passes with a peak below
    // 1 g. (At 60 km/h, 8.3-11.1 m/s^2, it strikes a cone.)
    let (slow, k) = lane_change(55.0);
    assert!(k > 0.03 && k < 0.04, "{k}");
    assert!(
        slow.passed,
        "{} cones struck: {:?}",
        slow.cone_strikes, slow.struck
    );
    assert!(
        slow.peak_lat_acc_m_per_s2 > 0.6 * g && slow.peak_lat_acc_m_per_s2 < g,
        "{}",
        slow.peak_lat_acc_m_per_s2
    );
    // At 100 km/h (27.8 m/s) the line asks 772 kappa > 23 m/s^2, well beyond any tyre:
    // cones fall.
    let (fast, _) = lane_change(100.0);
    assert!(!fast.passed && fast.cone_strikes > 0);
}
