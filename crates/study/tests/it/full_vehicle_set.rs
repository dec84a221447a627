//! The full-vehicle set on the reference car: its runs, cut to what their metrics read and
//! run concurrently, give the metrics of the whole runs made one after another, at one
//! thread and at two.

use kandc_dynamics::Manoeuvre;
use kandc_study::full_vehicle::FullVehicle;
use kandc_study::full_vehicle_set::{FullVehicleSettings, Outcome, run_car_with};

fn pool(threads: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("a thread pool")
}

#[test]
fn the_sets_cut_concurrent_runs_give_the_whole_runs_metrics_at_any_thread_count() {
    let car = FullVehicle::of(&crate::reference_ctx().chain().resolved).expect("builds");
    let s = FullVehicleSettings::study();
    let two = pool(2).install(|| run_car_with(&car, &s));
    let one = pool(1).install(|| run_car_with(&car, &s));
    assert_eq!(one, two);
    // The second method: the slowly increasing steer and the sine with dwell simulated whole,
    // one run after another, their histories kept.
    let [sis, dwell] = pool(1)
        .install(|| car.run_sine_dwell(&s.slowly_increasing_steer, &s.sine_dwell, None))
        .expect("runs");
    assert_eq!(two.slowly_increasing_steer, Outcome::Done(sis.metrics));
    assert_eq!(two.sine_dwell, Outcome::Done(dwell.metrics));
    // The cuts were made: the slowly increasing steer reaches 0.375 g within the first
    // quarter of its 20.5 s ramp, every run of the series is 0.2 s shorter than its 4.43 s.
    let sis_m = Manoeuvre::SlowlyIncreasingSteer(s.slowly_increasing_steer);
    let cut = sis_m.metrics_runs(&car.info).expect("runs")[0].duration_s;
    assert!(cut < 0.25 * 20.5, "{cut}");
    assert!(sis_m.record_suffices(0, &sis.histories[0]));
    let cut: Vec<f64> = dwell
        .manoeuvre
        .metrics_runs(&car.info)
        .expect("runs")
        .iter()
        .map(|r| r.duration_s)
        .collect();
    assert_eq!(cut.len(), dwell.histories.len());
    assert!(cut.iter().all(|&d| (d - 4.228_571).abs() < 1e-6), "{cut:?}");
}
