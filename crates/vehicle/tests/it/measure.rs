use kandc_vehicle::Axle;
use std::time::Instant;

#[test]
fn measure_numbers() {
    let r = crate::common::sedan();
    for axle in [Axle::Front, Axle::Rear] {
        let am = crate::common::axle_model(axle);
        let c6 = am.wheel_compliance_6x6(&am.unit_scales()).unwrap();
        let radius = r.vehicle.tyres.loaded_radius_m;
        let maps = kandc_vehicle::dynamics_compliance::compliance_maps(&am.suspension).unwrap();
        eprintln!(
            "MEASURE {axle} old x/Fx {:e} y/Fy {:e}",
            c6[(0, 0)] - radius * c6[(0, 4)],
            c6[(1, 1)] + radius * c6[(1, 3)]
        );
        for (s, m) in maps[0].travel_m.iter().zip(&maps[0].matrix) {
            eprintln!("MEASURE {axle} node {s} left {m:?}");
        }
        for (s, m) in maps[1].travel_m.iter().zip(&maps[1].matrix) {
            eprintln!("MEASURE {axle} node {s} right {m:?}");
        }
    }
    let t = Instant::now();
    for _ in 0..5 {
        let _ = kandc_vehicle::dynamics_input::dynamics_model(&r).unwrap();
    }
    eprintln!("MEASURE build {:?} per model", t.elapsed() / 5);
    let t = Instant::now();
    for axle in [Axle::Front, Axle::Rear] {
        let am = crate::common::axle_model(axle);
        for _ in 0..5 {
            let _ = kandc_vehicle::dynamics_compliance::compliance_maps(&am.suspension).unwrap();
        }
    }
    eprintln!("MEASURE maps both axles {:?}", t.elapsed() / 5);
}

#[test]
fn measure_exact_ratio() {
    use kandc_dynamics::ExactCompliance;
    let r = crate::common::sedan();
    let model = kandc_vehicle::dynamics_input::dynamics_model(&r).unwrap();
    let mut exact = kandc_vehicle::dynamics_exact::ExactAxles::new(&r).unwrap();
    for travel in [[0.06, 0.06, -0.03, -0.03], [0.04, -0.04, -0.02, 0.02]] {
        let small = [
            [-40.0, 100.0, 4.0],
            [-40.0, 100.0, 4.0],
            [30.0, 80.0, 3.0],
            [30.0, 80.0, 3.0],
        ];
        let d = exact.deflections(&travel, &small).unwrap();
        let mut worst = 0.0_f64;
        for i in 0..4 {
            let m = model.corners[i].compliance.at(travel[i]);
            for row in 0..4 {
                let want: f64 = (0..3).map(|c| m[row][c] * small[i][c]).sum();
                let size: f64 = (0..3).map(|c| (m[row][c] * small[i][c]).abs()).sum();
                let e = (d[i][row] - want).abs() / size;
                eprintln!("MEASURE ratio {travel:?} {i} {row} {e:.3e}");
                worst = worst.max(e);
            }
        }
        eprintln!("MEASURE worst {travel:?} {worst:.3e}");
    }
}
