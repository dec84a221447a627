//! The full-vehicle constraints: a hand-built front whose best design by the choice rule
//! cannot reach the original's lateral acceleration, so that the next one is chosen, and the
//! same choice with one thread and with two; the full-vehicle set taking the check's runs.

use kandc_dynamics::manoeuvre::LaneChange;
use kandc_study::choice::choice_order_in;
use kandc_study::constraints::ConstraintKind;
use kandc_study::constraints::full_vehicle::{
    FullVehicleChecks, FullVehicleValues, first_passing, full_vehicle_constraints, measure_scaled,
};
use kandc_study::full_vehicle::FullVehicle;
use kandc_study::full_vehicle_set::{CheckedRuns, FullVehicleSettings, Outcome, run_car_reusing};
use kandc_study::problem::ALL_OBJECTIVES;

/// Objectives `[f1, f2, f3, f4, f5, f6]` trading f1 (minimised) against f4 (maximised).
fn p(f1: f64, f4: f64) -> [f64; 6] {
    [f1, 0.5, 4.0, f4, 0.2, 0.1]
}

#[test]
fn the_first_design_in_the_choice_order_that_passes_is_chosen_whatever_the_threads() {
    let chain = crate::reference_ctx().chain();
    let ids = chain.stiffnesses();
    let checks = FullVehicleChecks::default();
    // Design 0: every front bush at 2 % of its stiffness. The front wheels then steer and
    // camber under cornering force so far that the front axle saturates early: with the
    // original's tyres and load, the car cannot hold the original's lateral acceleration.
    // Design 1: the original bushes. Their objectives are made by hand so that design 0 is
    // the choice rule's first: over the front, design 0 has z = (0, 0), design 1 z = (1, 1).
    let soft: Vec<f64> = ids
        .iter()
        .map(|i| if i.axle == "front" { 0.02 } else { 1.0 })
        .collect();
    let designs = [soft, chain.design_scales()];
    let front = [p(0.40, 0.80), p(0.44, 0.60)];
    let order = choice_order_in(&front, &p(0.45, 0.55), &ALL_OBJECTIVES);
    assert_eq!(order, vec![0, 1]);
    let reference =
        FullVehicleValues::of(&measure_scaled(&chain.resolved, ids, &designs[1], &checks));
    let ay0 = match &reference.max_lat_acc_m_per_s2 {
        Some(Ok(a)) => *a,
        other => panic!("the original reaches a lateral acceleration: {other:?}"),
    };
    // A saloon on road tyres reaches 0.75-0.95 g on a constant radius.
    assert!((0.75 * 9.81..0.95 * 9.81).contains(&ay0), "{ay0}");
    let eval = |k: usize| {
        full_vehicle_constraints(
            &FullVehicleValues::of(&measure_scaled(&chain.resolved, ids, &designs[k], &checks)),
            &reference,
            &checks,
        )
    };
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("a pool")
            .install(|| first_passing(&order, checks.max_checked, eval))
    };
    let (one, two) = (run(1), run(2));
    // One thread: design 0 fails, design 1 is simulated next and passes. Two threads: both
    // in one batch, the same answer.
    assert_eq!(one.0, Some(1));
    assert_eq!(two.0, Some(1));
    assert_eq!(one.1, two.1);
    let soft_values = &one.1[0].1;
    let ay = soft_values
        .iter()
        .find(|c| c.kind == ConstraintKind::FullVehicleLatAcc)
        .expect("checked");
    // The limit is the original's value less 1 %, a lower bound.
    assert!((ay.limit - 0.99 * ay0).abs() < 1e-12 && !ay.upper);
    // The soft front (its compliance steer and inclination fifty times the original's) loses
    // about a quarter of the grip (measured 6.34 against 8.60 m/s^2; 6.53 against 8.52 with
    // the compliance of the K&C coefficients alone): far below the limit. It needs the
    // Broyden steps of the wheels' compliance fixed point: with the axle's whole tangent
    // (inclination per braking force, wheel-centre motions) the secant steps alone stop
    // converging on the way to the limit (at 28.8 s of the speed ramp).
    let v = ay
        .value
        .unwrap_or_else(|| panic!("the soft car runs: {ay:?}"));
    assert!(v < 0.9 * ay0 && !ay.satisfied, "{v} vs {ay0}");
    // The original against itself passes every full-vehicle constraint.
    assert!(one.1[1].1.iter().all(|c| c.satisfied), "{:?}", one.1[1].1);
}

#[test]
fn first_passing_takes_the_order_not_the_finish() {
    use kandc_study::constraints::ConstraintValue;
    // Pass/fail by hand: indices 5 and 2 pass; in the order [4, 0, 5, 3, 2] the first that
    // passes is 5 at position 2, for any batch size (1, 2 or 3 threads).
    let order = [4, 0, 5, 3, 2];
    let eval = |k: usize| {
        let mut c = ConstraintValue::missing(format!("design {k}"));
        c.satisfied = k == 5 || k == 2;
        vec![c]
    };
    for threads in 1..=3 {
        let (pos, done) = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("a pool")
            .install(|| first_passing(&order, 20, eval));
        assert_eq!(pos, Some(2), "{threads} threads");
        let seen: Vec<usize> = done.iter().map(|d| d.0).collect();
        assert_eq!(&seen[..3], &[4, 0, 5]);
    }
    // None passes within the budget: `None`, every design of the budget simulated.
    let (pos, done) = first_passing(&order, 2, eval);
    assert_eq!((pos, done.len()), (None, 2));
}

/// The values of a car whose runs completed: its maximum lateral acceleration (m/s^2) and
/// its lane change.
fn ran(lat_acc_m_per_s2: f64, passed: bool, cone_strikes: usize) -> FullVehicleValues {
    FullVehicleValues {
        max_lat_acc_m_per_s2: Some(Ok(lat_acc_m_per_s2)),
        lane_change: Some(Ok(
            kandc_study::constraints::full_vehicle::LaneChangeResult {
                passed,
                cone_strikes,
            },
        )),
    }
}

#[test]
fn an_original_that_cannot_be_run_leaves_no_limit_and_the_check_fails_with_its_reason() {
    let checks = FullVehicleChecks::default();
    let failed = FullVehicleValues {
        max_lat_acc_m_per_s2: Some(Err("diverged at 3 s".to_owned())),
        lane_change: Some(Err("diverged at 3 s".to_owned())),
    };
    let fine = ran(8.0, true, 0);
    let values = full_vehicle_constraints(&fine, &failed, &checks);
    assert_eq!(values.len(), 3);
    for c in &values {
        assert!(!c.satisfied && c.value.is_none());
        assert!(
            c.note.as_deref().unwrap().contains("diverged at 3 s"),
            "{c:?}"
        );
    }
    // A candidate that fails its run against a good original: violated with its reason.
    let values = full_vehicle_constraints(&failed, &fine, &checks);
    assert!(values.iter().all(|c| !c.satisfied));
    // With a floor of 0.7 g the lateral acceleration has a limit of its own: 0.7 * 9.80665.
    let floor = FullVehicleChecks {
        min_lat_acc_g: 0.7,
        ..checks
    };
    let values = full_vehicle_constraints(&fine, &failed, &floor);
    assert!((values[0].limit - 0.7 * 9.806_65).abs() < 1e-12);
    assert!(values[0].satisfied && (values[0].margin.unwrap() - (8.0 - 6.864_655)).abs() < 1e-9);
    // The lane change: 1 cone struck against the original's 0, and not passed when it did.
    let one_cone = ran(7.95, false, 1);
    let values = full_vehicle_constraints(&one_cone, &fine, &FullVehicleChecks::default());
    // 7.95 >= 0.99 * 8 = 7.92 holds; cones 1 > 0 and not passed do not.
    assert!(values[0].satisfied && !values[1].satisfied && !values[2].satisfied);
    assert!((values[1].margin.unwrap() + 1.0).abs() < 1e-12);
}

#[test]
fn the_default_study_chooses_a_design_that_passes_the_full_vehicle_check() {
    let r = crate::reference_ctx()
        .study("fv")
        .expect("the default study runs");
    let c = &r.optimisation.constraints;
    let fv = c.full_vehicle.as_ref().expect("on by default");
    assert!(fv.passed && c.chosen_feasible);
    // The choice needed `checked` designs, at most all those passing the other constraints.
    assert!((1..=fv.candidates).contains(&fv.checked));
    assert_eq!(fv.candidates, c.feasible_points);
    let lat = |rep: &kandc_study::constraints::ConstraintReport| {
        rep.values
            .iter()
            .find(|v| v.kind == ConstraintKind::FullVehicleLatAcc)
            .cloned()
            .expect("in the report")
    };
    let (o, ch) = (lat(&c.original), lat(&c.chosen));
    // Both against the same limit, 99 % of the original's own value.
    let ay0 = o.value.expect("the original runs");
    assert!((o.limit - 0.99 * ay0).abs() < 1e-12 && (ch.limit - o.limit).abs() < 1e-12);
    assert!(ch.value.expect("the chosen runs") >= 0.99 * ay0);
    // The chosen design is the first in the choice order: with no full-vehicle failure before
    // it, it is the choice rule's own pick among the passing points.
    if fv.checked == 1 {
        let passing: Vec<usize> = (0..r.optimisation.front.len())
            .filter(|&k| r.optimisation.front[k].feasible)
            .collect();
        let fs: Vec<[f64; 6]> = passing.iter().map(|&k| r.optimisation.front[k].f).collect();
        let first = choice_order_in(
            &fs,
            &r.optimisation.original,
            &r.optimisation.settings.selection(),
        )[0];
        assert_eq!(passing[first], r.optimisation.chosen);
    }
}

/// The full-vehicle set takes a run the check made when its definition is the set's and
/// makes every other run itself. On a car whose every simulation fails at once (a negative
/// integration step), a taken run keeps the outcome it was given, a run made again fails.
#[test]
fn the_set_takes_the_checks_runs_of_its_own_definitions_only() {
    let mut car = FullVehicle::of(&crate::reference_ctx().chain().resolved).expect("builds");
    car.simulation.step_s = -1.0;
    let s = FullVehicleSettings::study();
    let given = |what: &str| Outcome::Failed(what.to_owned());
    let faster = LaneChange {
        speed_m_per_s: s.lane_change.speed_m_per_s + 1.0,
        ..s.lane_change
    };
    let done = CheckedRuns {
        constant_radius: Some((s.constant_radius, given("the check's constant radius"))),
        lane_change: Some((faster, given("a faster lane change"))),
    };
    let made_again = |o: &Outcome| matches!(o, Outcome::Failed(e) if e.contains("step_s"));
    let r = run_car_reusing(&car, &s, &done);
    assert_eq!(r.constant_radius, given("the check's constant radius"));
    assert!(made_again(&r.lane_change), "{:?}", r.lane_change);
    assert!(made_again(&r.step), "{:?}", r.step);
    // Nothing from a check (`mode = "off"`): the set makes every run.
    let r = run_car_reusing(&car, &s, &CheckedRuns::default());
    assert!(made_again(&r.constant_radius), "{:?}", r.constant_radius);
    assert!(made_again(&r.lane_change), "{:?}", r.lane_change);
}
