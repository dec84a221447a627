//! The mode labels against an independent criterion: continuation from the decoupled model.
//!
//! With the roll-yaw coupling removed (`h_s = 0`, no `I_xz`, no roll steer or roll camber) the
//! lateral and yaw equations do not contain the roll angle and the roll equation does not
//! contain sideslip or yaw rate, so two eigenvalues are exactly the roots of the roll equation
//! alone, `I_phi s^2 + C_phi s + K_phi = 0`, and the other two are the single-track model's.
//! Scaling the coupling terms by `t` from 0 to 1 moves every eigenvalue continuously (they
//! are continuous functions of the matrix entries); followed in small steps, each eigenvalue
//! of the coupled model is the end of a path that starts at a roll root or at a yaw/sideslip
//! root, and that is its label. The crate's labels come from the eigenvectors' kinetic energy
//! instead; the two must agree.

use kandc_handling3dof::tf::{ModeKind, modes};
use kandc_handling3dof::{StateSpace, VehicleParams};
use nalgebra::Complex;

use crate::common::{sedan, sedan_with_kc};
use crate::independent::reference_vehicle_own_kc;

type C64 = Complex<f64>;

/// The parameters with the roll-yaw coupling terms scaled by `t`.
fn coupling_scaled(p: &VehicleParams, t: f64) -> VehicleParams {
    let mut q = *p;
    q.sprung_height_above_roll_axis_m *= t;
    q.roll_yaw_product_kg_m2 *= t;
    q.front.kc.roll_steer *= t;
    q.rear.kc.roll_steer *= t;
    q.front.kc.roll_camber *= t;
    q.rear.kc.roll_camber *= t;
    q
}

fn eigenvalues(p: &VehicleParams) -> [C64; 4] {
    let e = StateSpace::new(p).unwrap().a.complex_eigenvalues();
    [e[0], e[1], e[2], e[3]]
}

/// The permutation of `new` nearest to `old` (least total distance over all 24).
fn match_nearest(old: &[C64; 4], new: &[C64; 4]) -> [C64; 4] {
    let mut best = (*new, f64::INFINITY);
    for a in 0..4 {
        for b in 0..4 {
            for c in 0..4 {
                for d in 0..4 {
                    let idx = [a, b, c, d];
                    let mut seen = [false; 4];
                    for &i in &idx {
                        seen[i] = true;
                    }
                    if !seen.iter().all(|&s| s) {
                        continue;
                    }
                    let perm = idx.map(|i| new[i]);
                    let cost: f64 = perm.iter().zip(old).map(|(x, y)| (x - y).norm()).sum();
                    if cost < best.1 {
                        best = (perm, cost);
                    }
                }
            }
        }
    }
    best.0
}

/// The eigenvalues of `p`, each labelled by continuation from the decoupled model.
fn labels_by_continuation(p: &VehicleParams) -> [(C64, ModeKind); 4] {
    // Roots of I_phi s^2 + C_phi s + K_phi (h_s = 0: no gravity term).
    let (i, c, k) = (
        p.roll_inertia_kg_m2,
        p.roll_damping_n_m_s_per_rad(),
        p.roll_stiffness_n_m_per_rad(),
    );
    let disc = C64::new(c * c - 4.0 * i * k, 0.0).sqrt();
    let roll_roots = [(-c + disc) / (2.0 * i), (-c - disc) / (2.0 * i)];
    let mut track = eigenvalues(&coupling_scaled(p, 0.0));
    let kinds = track.map(|l| {
        let near = roll_roots.iter().any(|r| (l - r).norm() < 1e-8 * r.norm());
        if near {
            ModeKind::Roll
        } else {
            ModeKind::YawSideslip
        }
    });
    assert_eq!(kinds.iter().filter(|&&k| k == ModeKind::Roll).count(), 2);
    let n = 400;
    for step in 1..=n {
        let next = match_nearest(
            &track,
            &eigenvalues(&coupling_scaled(p, f64::from(step) / f64::from(n))),
        );
        // The step is unambiguous: every eigenvalue moved less than half the distance between
        // the two families.
        let moved = next
            .iter()
            .zip(&track)
            .map(|(x, y)| (x - y).norm())
            .fold(0.0, f64::max);
        let mut gap = f64::INFINITY;
        for a in 0..4 {
            for b in 0..4 {
                if kinds[a] != kinds[b] {
                    gap = gap.min((next[a] - next[b]).norm());
                }
            }
        }
        assert!(moved < 0.5 * gap, "step {step}: moved {moved}, gap {gap}");
        track = next;
    }
    std::array::from_fn(|j| (track[j], kinds[j]))
}

/// The example sedan with a soft, high body: strong roll, and every K&C term on.
fn strong_roll() -> VehicleParams {
    let mut p = sedan_with_kc();
    p.sprung_height_above_roll_axis_m = 0.45;
    p.roll_inertia_kg_m2 += 1067.0 * 0.45 * 0.45;
    p
}

#[test]
fn the_lateral_yaw_mode_is_labelled_yaw_sideslip_at_every_speed() {
    let cases = [
        ("example sedan", sedan()),
        ("strong roll", strong_roll()),
        ("reference vehicle, own K&C", reference_vehicle_own_kc()),
    ];
    for (name, p) in cases {
        for kmh in (40..=160).step_by(10) {
            let q = p.at_speed(f64::from(kmh) / 3.6);
            let truth = labels_by_continuation(&q);
            let ms = modes(&StateSpace::new(&q).unwrap()).unwrap();
            let mut n_roll = 0;
            for m in &ms {
                let lam = C64::new(m.real_per_s, m.imag_rad_per_s);
                let (_, kind) = truth
                    .iter()
                    .min_by(|x, y| (x.0 - lam).norm().total_cmp(&(y.0 - lam).norm()))
                    .copied()
                    .unwrap();
                assert_eq!(m.kind, kind, "{name} {kmh} km/h: {m:?}");
                if m.kind == ModeKind::Roll {
                    n_roll += if m.imag_rad_per_s > 0.0 { 2 } else { 1 };
                }
            }
            assert_eq!(n_roll, 2, "{name} {kmh} km/h: {ms:?}");
        }
    }
}
