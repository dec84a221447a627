//! `Pac2002::pure_lateral_force`, the vehicle models' entry to the lateral characteristic:
//! against the combined-slip evaluation at zero slip ratio, a central difference of itself
//! for the slope, and the cornering stiffness at zero slip.

use crate::{GENERIC, SEDAN, input, parse};

#[test]
fn equals_the_pure_force_of_evaluate_at_tan_alpha() {
    for text in [SEDAN, GENERIC] {
        let t = parse(text).tyre;
        for &fz in &[2000.0, 4000.0, 6500.0] {
            for &gamma in &[0.0, 0.03] {
                for &alpha in &[-0.15, -0.02, 0.0, 0.01, 0.08, 0.2] {
                    let e = t.evaluate(&input(fz, 0.0, alpha, gamma)).unwrap();
                    let (fy, _) = t.pure_lateral_force(fz, f64::tan(alpha), gamma);
                    assert!(
                        (fy - e.pure_fy_n).abs() <= 1e-9 * e.pure_fy_n.abs().max(1.0),
                        "{fz} {gamma} {alpha}: {fy} vs {}",
                        e.pure_fy_n
                    );
                }
            }
        }
    }
}

#[test]
fn slope_is_the_central_difference_and_kya_at_zero_slip() {
    let t = parse(SEDAN).tyre;
    let fz = 4000.0;
    for &x in &[-0.1, -0.01, 0.03, 0.12] {
        let h = 1e-6;
        let fd = (t.pure_lateral_force(fz, x + h, 0.0).0 - t.pure_lateral_force(fz, x - h, 0.0).0)
            / (2.0 * h);
        let an = t.pure_lateral_force(fz, x, 0.0).1;
        assert!(
            (fd - an).abs() < 1e-5 * an.abs().max(1.0),
            "{x}: {fd} vs {an}"
        );
    }
    // A tyre without horizontal shift (PHY1 = PHY2 = 0): the slope at αy = 0 is Kyα, i.e.
    // (4.E25) PKY1 Fz0' sin(2 atan(Fz/(PKY2 Fz0'))) λKy, Fz0' = LFZO FNOMIN (4.E1), written
    // out with the file's numbers.
    let mut c = t;
    c.coefficients.phy1 = 0.0;
    c.coefficients.phy2 = 0.0;
    let p = &c.coefficients;
    let fz0p = p.lfzo * c.nominal_load_n;
    let by_hand = p.pky1 * fz0p * (2.0 * (fz / (p.pky2 * fz0p)).atan()).sin() * p.lky;
    let slope = c.pure_lateral_force(fz, 0.0, 0.0).1;
    assert!(
        (slope - by_hand).abs() < 1e-9 * by_hand.abs(),
        "{slope} vs {by_hand}"
    );
    assert_eq!(c.pure_lateral_force(0.0, 0.1, 0.0), (0.0, 0.0));
}
