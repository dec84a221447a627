//! The bush frame the solver uses, for bush axes from horizontal to exactly vertical (both
//! signs): the global stiffness in the Newton tangent and in the K&C path's deflection rates
//! against `R^T K R` built here by hand from the documented frame rule, and a loaded
//! equilibrium against the closed form `K_t d = F`.

use approx::assert_relative_eq;
use kandc_bushing::{Bushing6, LocalStiffness};
use kandc_compliance::assembly::{assemble, deflection_rate};
use kandc_compliance::model::{Bushing, Load, Model, State};
use kandc_compliance::solver::{Equilibrium, SolverSettings, solve_equilibrium};
use nalgebra::{DMatrix, DVector, Matrix3, Point3, Vector3};

/// Every direction different, so a frame turned about the axis shows.
const K: [f64; 6] = [1.0e5, 2.0e6, 7.0e6, 50.0, 900.0, 4000.0];

/// The frame rule, written out: local x along the axis; local z global up made orthogonal to
/// the axis, or global x made orthogonal to it when the axis is vertical; local y = z x x.
/// Returned as `R` with the local axes as rows (global to local components).
fn frame_by_hand(axis: &Vector3<f64>) -> Matrix3<f64> {
    let ex = axis / axis.norm();
    let orthogonal = |v: Vector3<f64>| v - ex * ex.dot(&v);
    let up = orthogonal(Vector3::z());
    let ez = if up.norm() < 1e-9 {
        orthogonal(Vector3::x())
    } else {
        up
    }
    .normalize();
    let ey = ez.cross(&ex);
    Matrix3::from_rows(&[ex.transpose(), ey.transpose(), ez.transpose()])
}

/// Unit axes with |z| from 0 to 1, both signs, at several azimuths, and exactly vertical.
fn axes() -> Vec<Vector3<f64>> {
    let mut out = vec![Vector3::z(), -Vector3::z()];
    for z in [
        0.0_f64,
        0.3,
        0.6,
        0.85,
        0.9,
        0.93,
        0.97,
        0.995,
        0.999_999,
        1.0 - 1e-12,
    ] {
        for azimuth_deg in [0.0_f64, 35.0, 90.0, 200.0, 290.0] {
            let (s, c) = azimuth_deg.to_radians().sin_cos();
            let h = (1.0 - z * z).sqrt();
            for sign in [1.0, -1.0] {
                out.push(Vector3::new(h * c, h * s, sign * z));
            }
        }
    }
    out
}

/// One body whose reference point is the bush centre, on one bushing along `axis`.
fn one_bush_model(axis: &Vector3<f64>, scale: [f64; 6]) -> Model {
    let mut m = Model {
        length_scale_m: 0.1,
        ..Model::default()
    };
    let at = Point3::new(0.2, 0.5, 0.3);
    let body = m.add_body("arm", at);
    let element = Bushing6::from_axis(LocalStiffness::from_array(K), axis).unwrap();
    m.bushings.push(Bushing {
        scale,
        ..Bushing::new("bush", body, at, element)
    });
    m
}

/// `blockdiag(R^T diag(k_t) R, R^T diag(k_r) R)` with `k = K * scale`.
fn expected_global(axis: &Vector3<f64>, scale: [f64; 6]) -> DMatrix<f64> {
    let r = frame_by_hand(axis);
    let k: [f64; 6] = std::array::from_fn(|i| K[i] * scale[i]);
    let kt = r.transpose() * Matrix3::from_diagonal(&Vector3::new(k[0], k[1], k[2])) * r;
    let kr = r.transpose() * Matrix3::from_diagonal(&Vector3::new(k[3], k[4], k[5])) * r;
    let mut out = DMatrix::zeros(6, 6);
    out.view_mut((0, 0), (3, 3)).copy_from(&kt);
    out.view_mut((3, 3), (3, 3)).copy_from(&kr);
    out
}

fn assert_blocks_eq(got: &DMatrix<f64>, want: &DMatrix<f64>, what: &str) {
    for (block, scale) in [(0, want[(0, 0)].abs()), (3, want[(3, 3)].abs())] {
        let peak = (0..3)
            .flat_map(|i| (0..3).map(move |j| (i, j)))
            .map(|(i, j)| want[(block + i, block + j)].abs())
            .fold(scale, f64::max);
        for i in 0..3 {
            for j in 0..3 {
                let (g, w) = (got[(block + i, block + j)], want[(block + i, block + j)]);
                assert!(
                    (g - w).abs() <= 1e-12 * peak,
                    "{what}: entry ({}, {}) = {g:e}, by hand {w:e}",
                    block + i,
                    block + j
                );
            }
        }
    }
    // No coupling between translation and rotation about the bush centre.
    assert!(
        got.view((0, 3), (3, 3)).amax() <= 1e-12 * want.amax(),
        "{what}"
    );
    assert!(
        got.view((3, 0), (3, 3)).amax() <= 1e-12 * want.amax(),
        "{what}"
    );
}

#[test]
fn newton_tangent_of_a_bush_is_rt_k_r_for_every_axis() {
    for scale in [[1.0; 6], [2.0, 0.5, 1.0, 3.0, 1.0, 0.25]] {
        for axis in axes() {
            let m = one_bush_model(&axis, scale);
            let a = assemble(&m, &State::design(&m), &[], None, true);
            let what = format!("axis {axis:?}, scale {scale:?}");
            assert_blocks_eq(&a.tangent, &expected_global(&axis, scale), &what);
        }
    }
}

#[test]
fn kc_deflection_rates_give_the_same_global_stiffness() {
    let scale = [0.7, 1.9, 1.0, 0.4, 2.2, 1.0];
    for axis in axes() {
        let m = one_bush_model(&axis, scale);
        let b = &m.bushings[0];
        // Column j: the bush's local deflection per unit generalised coordinate j.
        let rates = DMatrix::from_fn(6, 6, |i, j| {
            let mut dq = DVector::zeros(6);
            dq[j] = 1.0;
            deflection_rate(&m.bodies, b, &dq)[i]
        });
        let d = DMatrix::from_diagonal(&DVector::from_fn(6, |i, _| K[i] * scale[i]));
        let k = rates.transpose() * d * &rates;
        assert_blocks_eq(
            &k,
            &expected_global(&axis, scale),
            &format!("axis {axis:?}"),
        );
    }
}

/// A force through the bush centre moves the body by `K_t^-1 F` and does not turn it (the
/// lever is zero, so the equilibrium is linear in the translation).
#[test]
fn loaded_bush_moves_by_the_inverse_of_the_hand_stiffness() {
    let f = Vector3::new(30.0, -20.0, 50.0);
    for axis in axes() {
        let m = one_bush_model(&axis, [1.0; 6]);
        let load = Load {
            body: 0,
            at: m.bushings[0].at,
            force: f,
            moment: Vector3::zeros(),
        };
        let eq = solve_equilibrium(
            &m,
            &[load],
            &Equilibrium::design(&m),
            &SolverSettings::default(),
        )
        .unwrap();
        let r = frame_by_hand(&axis);
        // d = R^T diag(1/k) R F.
        let local = r * f;
        let d_local = Vector3::new(local.x / K[0], local.y / K[1], local.z / K[2]);
        let want = r.transpose() * d_local;
        assert_relative_eq!(eq.state.translation[0], want, max_relative = 1e-10);
        let turned = kandc_compliance::so3::log(&eq.state.rotation[0]);
        assert!(turned.amax() < 1e-14, "axis {axis:?}: rotation {turned:?}");
    }
}
