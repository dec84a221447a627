//! Curves of the reference car, locked after review.

use kandc_kinematics::sweep::{sweep_parallel, travel_values};
use kandc_kinematics::{Method, Suspension};
use serde::Serialize;

use crate::fixture;

/// Round to `d` decimals, turning −0.0 into 0.0.
fn dec(x: f64, d: i32) -> f64 {
    let f = 10f64.powi(d);
    (x * f).round() / f + 0.0
}

#[derive(Serialize)]
struct KRow {
    travel_mm: f64,
    toe_deg: f64,
    camber_deg: f64,
    caster_deg: f64,
    kingpin_deg: f64,
    wheel_centre_x_mm: f64,
    wheel_centre_y_mm: f64,
    scrub_radius_mm: f64,
    mechanical_trail_mm: f64,
    roll_centre_height_mm: f64,
    spring_length_mm: f64,
}

fn k_rows(s: &Suspension, method: Method) -> Vec<KRow> {
    let travels = travel_values(-0.08, 0.08, 0.01).unwrap();
    sweep_parallel(s, &travels, method)
        .unwrap()
        .iter()
        .map(|k| KRow {
            travel_mm: dec(k.travel_m * 1e3, 3),
            toe_deg: dec(k.toe_rad.to_degrees(), 4),
            camber_deg: dec(k.camber_rad.to_degrees(), 4),
            caster_deg: dec(k.caster_rad.to_degrees(), 4),
            kingpin_deg: dec(k.kingpin_rad.to_degrees(), 4),
            wheel_centre_x_mm: dec(k.wheel_centre_dx_m * 1e3, 3),
            wheel_centre_y_mm: dec(k.wheel_centre_dy_m * 1e3, 3),
            scrub_radius_mm: dec(k.offsets.scrub_radius_m * 1e3, 3),
            mechanical_trail_mm: dec(k.offsets.mechanical_trail_m * 1e3, 3),
            roll_centre_height_mm: dec(k.roll_centre_height_m * 1e3, 2),
            spring_length_mm: dec(k.spring_length_m.unwrap() * 1e3, 3),
        })
        .collect()
}

#[test]
fn sedan_front_parallel_travel() {
    insta::with_settings!({ description => "sedan front double wishbone, left wheel, parallel travel -80..80 mm, closed form" }, {
        insta::assert_csv_snapshot!("sedan_front_parallel", k_rows(&fixture::front(), Method::ClosedForm));
    });
}

#[test]
fn sedan_rear_parallel_travel() {
    insta::with_settings!({ description => "sedan rear multi-link, left wheel, parallel travel -80..80 mm, general solver" }, {
        insta::assert_csv_snapshot!("sedan_rear_parallel", k_rows(&fixture::rear(), Method::General));
    });
}
