//! The ISO 3888-2 lane change on the full-vehicle model of the reference sedan: passed at a
//! speed where the driver's line asks well under the tyres' grip, failed where it asks more
//! than any tyre gives; and the compliance maps against the exact compliance solve on it.

use kandc_dynamics::controls::Sample;
use kandc_dynamics::manoeuvre::LaneChange;
use kandc_dynamics::metrics::LaneChangeMetrics;
use kandc_dynamics::{
    Hooks, Manoeuvre, Metrics, SimulationOptions, VehicleInfo, initial_state, simulate_with,
};
use kandc_vehicle::dynamics_exact::ExactAxles;
use kandc_vehicle::dynamics_input::dynamics_model;
use kandc_vehicle::{STANDARD_GRAVITY_M_PER_S2, evaluate};

use crate::common::SEDAN;

/// The sedan's lane-change metrics at `kmh`, the line's peak curvature (1/m) and the time
/// history; with `exact`, the compliance solved exactly at every evaluation.
fn lane_change_run(kmh: f64, exact: bool) -> (LaneChangeMetrics, f64, Vec<Sample>) {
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
            let mut solver = exact.then(|| ExactAxles::new(r).expect("axles"));
            let hooks = Hooks {
                exact: solver
                    .as_mut()
                    .map(|s| s as &mut dyn kandc_dynamics::ExactCompliance),
                ..Hooks::default()
            };
            simulate_with(&model, &init, &mut run.driver, &options, hooks).expect("simulates")
        })
        .collect();
    let Metrics::LaneChange(out) = m.metrics(&info, &histories).expect("metrics") else {
        panic!("a lane change gives lane-change metrics");
    };
    let k = LaneChange::default()
        .plan(&info)
        .expect("a line")
        .peak_curvature_per_m;
    let history = histories.into_iter().next().expect("one run");
    (out, k, history)
}

/// The sedan's lane-change metrics at `kmh` and the line's peak curvature (1/m).
fn lane_change(kmh: f64) -> (LaneChangeMetrics, f64) {
    let (out, k, _) = lane_change_run(kmh, false);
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

/// The differences of the exact compliance from the maps on the lane change at `kmh`: peak yaw
/// rate (deg/s) and peak lateral acceleration (m/s²) of both, the largest lateral distance
/// between the two paths at equal times (m), and the cones struck by each.
pub(crate) fn maps_against_exact(kmh: f64) -> ([f64; 2], [f64; 2], f64, [usize; 2]) {
    let (maps, _, hm) = lane_change_run(kmh, false);
    let (exact, _, he) = lane_change_run(kmh, true);
    let dy = hm
        .iter()
        .zip(&he)
        .map(|(a, b)| (a.observation.y_m - b.observation.y_m).abs())
        .fold(0.0, f64::max);
    (
        [maps.peak_yaw_rate_deg_per_s, exact.peak_yaw_rate_deg_per_s],
        [maps.peak_lat_acc_m_per_s2, exact.peak_lat_acc_m_per_s2],
        dy,
        [maps.cone_strikes, exact.cone_strikes],
    )
}

#[test]
fn the_compliance_maps_and_the_exact_solve_agree_on_the_lane_change() {
    // The study's speed (55 km/h) and the one where the sedan starts to strike cones.
    for kmh in [55.0, 60.0] {
        let (yaw, ay, dy, cones) = maps_against_exact(kmh);
        // Measured (maps, exact): at 55 km/h peak yaw rate 32.57, 32.50 deg/s (+0.23 %),
        // peak lateral acceleration 7.559, 7.553 m/s^2 (+0.08 %), paths at most 3.5 mm
        // apart, no cone; at 60 km/h 34.82, 34.79 deg/s (+0.08 %), 8.545, 8.548 m/s^2
        // (-0.04 %), 7.7 mm, one cone each. The maps are the tangent at each node's
        // unloaded equilibrium in heave; the exact solve follows the loads' non-linearity,
        // the bar wound up in roll and the load on the other wheel of the axle.
        assert!((yaw[0] / yaw[1] - 1.0).abs() < 0.005, "{kmh}: {yaw:?}");
        assert!((ay[0] / ay[1] - 1.0).abs() < 0.005, "{kmh}: {ay:?}");
        assert!(dy < 0.02, "{kmh}: {dy}");
        assert_eq!(cones[0], cones[1], "{kmh}");
    }
}
