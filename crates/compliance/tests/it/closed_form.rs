//! A hand-solvable case: one rigid bar on two bushings, against its closed form.

use approx::assert_relative_eq;
use kandc_bushing::{Bushing6, LocalStiffness};
use kandc_compliance::model::{Bushing, Load, Model};
use kandc_compliance::solver::{Equilibrium, SolverSettings, solve_equilibrium};
use nalgebra::{Point3, Vector3};

/// A bar along x from `x = -a` to `x = +a`, a bushing at each end with the bush axis along x
/// (local y = global y, local z = global z), radial rate `k_r`, axial `k_a`, conical `k_c`,
/// torsional `k_t`. A force `F_z` at the middle and a moment `M_y`: by symmetry the bar
/// translates `w = F_z / (2 k_r)` and pitches `theta = M_y / (2 k_r a^2 + 2 k_c)` (each end
/// moves `theta a` vertically against `k_r` and both bushes tilt against `k_c`). A force `F_x`
/// gives `u = F_x / (2 k_a)`, a torque `M_x` gives `phi = M_x / (2 k_t)`.
#[test]
fn bar_on_two_bushings_matches_its_closed_form() {
    let (a, k_a, k_r, k_t, k_c) = (0.2, 3e5, 2e6, 150.0, 450.0);
    let mut m = Model {
        length_scale_m: a,
        ..Model::default()
    };
    let bar = m.add_body("bar", Point3::origin());
    for x in [-a, a] {
        let k = LocalStiffness::from_array([k_a, k_r, k_r, k_t, k_c, k_c]);
        m.bushings.push(Bushing::new(
            &format!("b{x}"),
            bar,
            Point3::new(x, 0.0, 0.0),
            Bushing6::from_axis(k, &Vector3::x()).unwrap(),
        ));
    }
    let (fz, my, fx, mx) = (2.0, 0.05, 1.5, 0.01);
    let loads = [Load {
        body: bar,
        at: Point3::origin(),
        force: Vector3::new(fx, 0.0, fz),
        moment: Vector3::new(mx, my, 0.0),
    }];
    let eq = solve_equilibrium(
        &m,
        &loads,
        &Equilibrium::design(&m),
        &SolverSettings::default(),
    )
    .unwrap();
    let t = eq.state.translation[bar];
    let r = kandc_compliance::so3::log(&eq.state.rotation[bar]);
    // Small loads: the closed form is the linear one (relative error of order the rotation).
    assert_relative_eq!(t.z, fz / (2.0 * k_r), max_relative = 1e-4);
    assert_relative_eq!(t.x, fx / (2.0 * k_a), max_relative = 1e-4);
    assert_relative_eq!(
        r.y,
        my / (2.0 * k_r * a * a + 2.0 * k_c),
        max_relative = 1e-4
    );
    assert_relative_eq!(r.x, mx / (2.0 * k_t), max_relative = 1e-4);
    assert!(t.y.abs() < 1e-12 && r.z.abs() < 1e-9);
}
