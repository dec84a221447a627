//! The analytic tangent and constraint Jacobian against central finite differences of the
//! residual, on a model that uses every element and constraint type at a general state.

use approx::assert_relative_eq;
use kandc_bushing::{Bushing6, CurveTable, Direction, LocalStiffness};
use kandc_compliance::assembly::assemble;
use kandc_compliance::model::{Anchor, AntiRollBar, Bushing, Load, Model, Spring, State};
use kandc_compliance::so3::exp;
use nalgebra::{DVector, Point3, Unit, Vector3};

fn all_elements_model() -> Model {
    let mut m = Model {
        length_scale_m: 0.3,
        ..Model::default()
    };
    let a = m.add_body("a", Point3::new(0.1, 0.5, 0.2));
    let b = m.add_body("b", Point3::new(0.0, 0.7, 0.3));
    let c = m.add_body("c", Point3::new(0.0, -0.6, 0.25));
    let ka = LocalStiffness::from_array([1e6, 5e6, 6e6, 300.0, 2000.0, 2500.0]);
    // A progressive table in y and rz (non-linear element), linear elsewhere.
    let curves = kandc_bushing::NonlinearCurves::new()
        .with(
            Direction::Y,
            CurveTable::progressive(Direction::Y, 5e6, 0.004, 0.08, 40).unwrap(),
        )
        .with(
            Direction::Rz,
            CurveTable::progressive(Direction::Rz, 2500.0, 0.05, 1.0, 40).unwrap(),
        );
    let element = Bushing6::from_axis(ka, &Vector3::new(0.4, -0.05, 0.01))
        .unwrap()
        .with_curves(curves);
    m.bushings.push(Bushing {
        scale: [1.0, 1.2, 0.8, 1.0, 1.5, 1.0],
        preload: [120.0, -300.0, 50.0, 4.0, -7.0, 2.0],
        ..Bushing::new("ba", a, Point3::new(0.3, 0.4, 0.2), element)
    });
    let kc = LocalStiffness::from_array([2e6, 3e6, 4e6, 500.0, 800.0, 900.0]);
    m.bushings.push(Bushing::new(
        "bc",
        c,
        Point3::new(0.1, -0.4, 0.2),
        Bushing6::from_axis(kc, &Vector3::new(0.0, 0.0, 1.0)).unwrap(),
    ));
    m.springs.push(Spring {
        name: "s".into(),
        a: Anchor::chassis(Point3::new(0.0, 0.5, 0.7)),
        b: Anchor::body(a, Point3::new(0.05, 0.55, 0.2)),
        rate_n_per_m: 70_000.0,
        preload_n: 4000.0,
    });
    m.springs.push(Spring {
        name: "s2".into(),
        a: Anchor::body(a, Point3::new(0.0, 0.6, 0.25)),
        b: Anchor::body(b, Point3::new(0.0, 0.65, 0.4)),
        rate_n_per_m: 30_000.0,
        preload_n: -800.0,
    });
    m.bars.push(AntiRollBar {
        left: Anchor::body(a, Point3::new(0.02, 0.6, 0.17)),
        right: Anchor::body(c, Point3::new(0.02, -0.6, 0.17)),
        rate_n_per_m: 15_000.0,
    });
    m.add_spherical(
        Anchor::body(b, Point3::new(0.0, 0.72, 0.13)),
        Anchor::body(a, Point3::new(0.0, 0.72, 0.13)),
    );
    m.constraints
        .push(kandc_compliance::model::Constraint::Distance {
            a: Anchor::body(b, Point3::new(-0.15, 0.72, 0.33)),
            b: Anchor::chassis(Point3::new(-0.2, 0.37, 0.33)),
        });
    m.add_revolute(
        Anchor::body(c, Point3::new(0.0, -0.5, 0.2)),
        Anchor::chassis(Point3::new(0.0, -0.5, 0.2)),
        &Vector3::new(1.0, 0.1, 0.0),
    );
    m.add_universal(
        Anchor::body(b, Point3::new(0.0, 0.7, 0.5)),
        Anchor::body(c, Point3::new(0.0, 0.7, 0.5)),
        &Vector3::x(),
        &Vector3::y(),
    );
    m.add_rigid(
        Anchor::body(a, Point3::new(0.1, 0.1, 0.1)),
        Anchor::body(c, Point3::new(0.1, 0.1, 0.1)),
    );
    m.constraints
        .push(kandc_compliance::model::Constraint::Support {
            point: Anchor::body(b, Point3::new(0.0, 0.75, 0.33)),
            direction: Unit::new_normalize(Vector3::z()),
            offset_m: 0.01,
        });
    m
}

/// A general (not design) state: every body moved and turned by a few centimetres and tenths
/// of a radian, so that every geometric term is exercised.
fn general_state(m: &Model) -> State {
    let mut s = State::design(m);
    for (i, (t, r)) in s
        .translation
        .iter_mut()
        .zip(s.rotation.iter_mut())
        .enumerate()
    {
        let f = i as f64 + 1.0;
        *t = Vector3::new(0.01 * f, -0.02 + 0.005 * f, 0.015);
        *r = exp(&Vector3::new(0.05 * f, -0.12, 0.2 - 0.03 * f));
    }
    s
}

#[test]
fn tangent_matches_central_differences_of_the_residual() {
    let m = all_elements_model();
    let s0 = general_state(&m);
    let loads = [Load {
        body: 1,
        at: Point3::new(0.0, 0.75, 0.0),
        force: Vector3::new(-1500.0, 3000.0, 2500.0),
        moment: Vector3::new(10.0, -20.0, 150.0),
    }];
    let lambda = DVector::from_fn(m.n_constraints(), |i, _| {
        500.0 * ((i as f64) * 0.7).sin() + 100.0
    });
    let a0 = assemble(&m, &s0, &loads, Some(&lambda), true);
    let n = m.n_dof();
    let h = 1e-6;
    let f = |s: &State| {
        let a = assemble(&m, s, &loads, Some(&lambda), true);
        (
            &a.residual + a.jacobian.transpose() * &lambda,
            a.constraints,
        )
    };
    let scale = a0.tangent.amax();
    for j in 0..n {
        let mut step = vec![0.0; n];
        step[j] = h;
        let mut sp = s0.clone();
        sp.apply_step(&step);
        step[j] = -h;
        let mut sm = s0.clone();
        sm.apply_step(&step);
        let (fp, gp) = f(&sp);
        let (fm, gm) = f(&sm);
        for i in 0..n {
            let fd = (fp[i] - fm[i]) / (2.0 * h);
            assert_relative_eq!(
                a0.tangent[(i, j)],
                fd,
                epsilon = 1e-6 * scale,
                max_relative = 1e-6
            );
        }
        for i in 0..m.n_constraints() {
            let fd = (gp[i] - gm[i]) / (2.0 * h);
            assert_relative_eq!(a0.jacobian[(i, j)], fd, epsilon = 1e-8, max_relative = 1e-6);
        }
    }
}
