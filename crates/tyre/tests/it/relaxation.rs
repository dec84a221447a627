//! The first-order slip relaxation: the exact exponential response of `σ dx'/dt + |V| x' =
//! |V| x` to a step in slip, written out in the test.

use kandc_tyre::RelaxedSlip;

use crate::{SEDAN, input, parse};

#[test]
fn a_step_in_slip_relaxes_over_the_relaxation_length() {
    let t = parse(SEDAN).tyre;
    let i = input(4850.0, 0.05, 0.03, 0.0);
    let (s_k, s_a) = (
        t.longitudinal_relaxation_length(4850.0),
        t.lateral_relaxation_length(4850.0, 0.0),
    );
    // After rolling one relaxation length the lag is 1/e of the step: x' = x (1 - e^-1).
    for (sigma, pick) in [
        (
            s_k,
            (|r: &RelaxedSlip| r.slip_ratio) as fn(&RelaxedSlip) -> f64,
        ),
        (s_a, |r: &RelaxedSlip| r.slip_angle_rad),
    ] {
        let mut r = RelaxedSlip::default();
        let dt = sigma / i.speed_m_per_s / 1000.0;
        for _ in 0..1000 {
            r.step(&t, &i, dt).unwrap();
        }
        let target = if (sigma - s_k).abs() < 1e-15 {
            0.05
        } else {
            0.03
        };
        let want = target * (1.0 - (-1.0f64).exp());
        assert!(
            (pick(&r) - want).abs() < 1e-12 * want,
            "{} vs {want}",
            pick(&r)
        );
    }
    // The derivative is |V|/σ (x - x').
    let r = RelaxedSlip::default();
    let (dk, da) = r.derivative(&t, &i);
    assert!((dk - 16.6 / s_k * 0.05).abs() < 1e-12 * dk);
    assert!((da - 16.6 / s_a * 0.03).abs() < 1e-12 * da);
    // At steady state the relaxed input is the kinematic one; a negative step is refused.
    let mut s = RelaxedSlip::steady(&i);
    s.step(&t, &i, 0.1).unwrap();
    assert_eq!(s.relaxed_input(&i), i);
    assert!(s.step(&t, &i, -1.0).is_err());
}
