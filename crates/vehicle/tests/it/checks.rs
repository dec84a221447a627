//! The independent checks of the issue: rigid limit, linearity and antisymmetry at small
//! loads, Maxwell-Betti symmetry, energy balance, equilibrium residuals, and the linear K&C
//! coefficients against non-linear solves.

use approx::assert_relative_eq;
use kandc_compliance::alignment::toe_camber;
use kandc_compliance::assembly::{assemble, elastic_energy};
use kandc_compliance::curves::{LoadKind, LoadMode, load_case, solve_load_case, sweep};
use kandc_compliance::model::{Constraint, Load};
use kandc_compliance::solver::{
    Equilibrium, SolverSettings, kkt_matrix, residual_norms, solve_equilibrium,
};
use kandc_compliance::suspension::{Joints, Layout, SuspensionModel};
use kandc_kinematics::{DoubleWishbone, Method, MultiLink, Suspension};
use kandc_vehicle::Axle;
use nalgebra::{DMatrix, Vector3};

use super::common::{axle_model, input, model, sedan};

fn left_toe_camber(m: &SuspensionModel, eq: &Equilibrium) -> (f64, f64) {
    let c = &m.corners[0];
    toe_camber(&(eq.state.rotation[c.knuckle] * c.spin_axis), c.side)
}

fn with_travel(m: &SuspensionModel, travel_m: f64) -> SuspensionModel {
    let mut m = m.clone();
    m.set_support_travels(&[travel_m, travel_m]);
    m
}

/// The kinematics crate's rigid loop closure at `travel_m` (toe, camber).
fn kinematics_answer(axle: Axle, travel_m: f64) -> (f64, f64) {
    let v = sedan().vehicle;
    let s = match axle {
        Axle::Front => {
            let hp = &v.front.double_wishbone().unwrap().hardpoints;
            Suspension::double_wishbone(DoubleWishbone::new(hp).unwrap()).unwrap()
        }
        Axle::Rear => {
            let r = v.rear.multi_link().unwrap();
            Suspension::multi_link(MultiLink::new(&r.hardpoints, &r.members, None, None).unwrap())
        }
    };
    let k = s.at_travel(travel_m, Method::General).unwrap();
    (k.toe_rad, k.camber_rad)
}

/// As the bushings stiffen, the elastic solution at 50 mm bump tends to the rigid linkage's,
/// which equals the kinematics crate's loop closure and preserves every link length.
#[test]
fn stiff_bushings_tend_to_the_rigid_kinematics() {
    let travel = 0.05;
    let settings = SolverSettings::default();
    for axle in [Axle::Front, Axle::Rear] {
        let rigid = SuspensionModel::build(axle.key(), &input(axle), Layout::Corner, Joints::Rigid)
            .unwrap();
        let rigid_m = with_travel(&rigid, travel);
        let eq = solve_equilibrium(&rigid_m.model, &[], &rigid_m.design, &settings).unwrap();
        let (toe_r, cam_r) = left_toe_camber(&rigid_m, &eq);
        let (toe_k, cam_k) = kinematics_answer(axle, travel);
        assert_relative_eq!(toe_r, toe_k, epsilon = 1e-8);
        assert_relative_eq!(cam_r, cam_k, epsilon = 1e-8);
        // Exact geometry: every distance constraint and joint holds, so link lengths are kept.
        let (_, g) = residual_norms(&rigid_m.model, &eq.state, &[], &eq.multipliers);
        assert!(g < 1e-11, "{axle}: constraint residual {g:e}");
        for c in &rigid_m.model.constraints {
            if let Constraint::Distance { a, b } = c {
                let l = (eq.state.position(&rigid_m.model, a)
                    - eq.state.position(&rigid_m.model, b))
                .norm();
                assert_relative_eq!(l, (a.design - b.design).norm(), epsilon = 1e-11);
            }
        }
        let mut errors = Vec::new();
        for scale in [1e2, 1e4] {
            let mut m = model(axle, Layout::Corner);
            // Stiffen only what the ideal joint locks: an arm's pivot bush keeps its torsion
            // (the revolute's free rotation), a link's chassis bush (a ball joint) all rotations.
            let scales: Vec<[f64; 6]> = input(axle)
                .bushings()
                .iter()
                .map(|b| {
                    let is_link = b.at.ends_with(".chassis");
                    let r = if is_link { 1.0 } else { scale };
                    [scale, scale, scale, 1.0, r, r]
                })
                .collect();
            m.set_scales(&scales).unwrap();
            let m = with_travel(&m, travel);
            let eq = solve_equilibrium(&m.model, &[], &m.design, &settings).unwrap();
            let (toe, cam) = left_toe_camber(&m, &eq);
            errors.push((toe - toe_k).abs().max((cam - cam_k).abs()));
        }
        // The error falls like 1/k: a hundredfold stiffer bushing, about a hundredfold closer.
        assert!(errors[1] < 2e-6, "{axle}: {errors:?}");
        assert!(errors[1] < errors[0] / 30.0, "{axle}: {errors:?}");
    }
}

/// Small loads: the response is linear (half the load, half the response) and antisymmetric
/// in the load's sign, and equals the linear K&C coefficient.
#[test]
fn small_loads_are_linear_antisymmetric_and_match_the_coefficients() {
    let settings = SolverSettings::default();
    for axle in [Axle::Front, Axle::Rear] {
        let m = model(axle, Layout::Axle);
        let c = axle_model(axle)
            .coefficients(&axle_model(axle).unit_scales())
            .unwrap();
        let toe = |kind, v: f64| {
            let eq =
                solve_load_case(&m, kind, LoadMode::Parallel, v, &m.design, &settings).unwrap();
            left_toe_camber(&m, &eq)
        };
        for (kind, f, steer, camber) in [
            (
                LoadKind::Lateral,
                2.0,
                c.lateral_compliance_steer_rad_per_n,
                Some(c.lateral_compliance_camber_rad_per_n),
            ),
            (
                LoadKind::Aligning,
                0.2,
                c.aligning_compliance_steer_rad_per_n_m,
                None,
            ),
        ] {
            let (tp, cp) = toe(kind, f);
            let (tm, cm) = toe(kind, -f);
            let (th, _) = toe(kind, f / 2.0);
            assert_relative_eq!(tp, -tm, max_relative = 1e-4);
            assert_relative_eq!(cp, -cm, max_relative = 1e-4);
            assert_relative_eq!(th, tp / 2.0, max_relative = 1e-4);
            // Left wheel: steer = -toe, inclination = camber.
            assert_relative_eq!(-(tp - tm) / (2.0 * f), steer, max_relative = 1e-6);
            if let Some(g) = camber {
                assert_relative_eq!((cp - cm) / (2.0 * f), g, max_relative = 1e-6);
            }
        }
        // Longitudinal at the contact patch (braking side, both signs at the contact patch).
        let lp = load_case(&m, LoadKind::Longitudinal, LoadMode::Parallel, -1.0);
        let mut lm = lp.clone();
        for l in &mut lm {
            l.force = -l.force;
        }
        let ep = solve_equilibrium(&m.model, &lm, &m.design, &settings).unwrap();
        let em = solve_equilibrium(&m.model, &lp, &m.design, &settings).unwrap();
        let d = (left_toe_camber(&m, &ep).0 - left_toe_camber(&m, &em).0) / 2.0;
        assert_relative_eq!(d, c.braking_compliance_toe_rad_per_n, max_relative = 1e-6);
        // Roll steer, roll camber, roll stiffness, wheel rate from prescribed support travel.
        let phi = 1e-5;
        let rolled = |p: f64| {
            let mut r = m.clone();
            let travels: Vec<f64> = m
                .corners
                .iter()
                .map(|c| -c.side.sign() * p * m.track_m / 2.0)
                .collect();
            r.set_support_travels(&travels);
            let eq = solve_equilibrium(&r.model, &[], &r.design, &settings).unwrap();
            let fz = r.support_forces(&eq);
            let (toe_l, cam_l) = left_toe_camber(&r, &eq);
            (toe_l, cam_l, fz)
        };
        let (tp, cp, fp) = rolled(phi);
        let (tm, cm, fm) = rolled(-phi);
        assert_relative_eq!(-(tp - tm) / (2.0 * phi), c.roll_steer, max_relative = 1e-5);
        assert_relative_eq!(
            (cp - cm) / (2.0 * phi) - 1.0,
            c.roll_camber,
            max_relative = 1e-5
        );
        let k_phi = -(m.track_m / 2.0) * ((fp[0] - fp[1]) - (fm[0] - fm[1])) / (2.0 * phi);
        assert_relative_eq!(k_phi, c.roll_stiffness_n_m_per_rad, max_relative = 1e-5);
    }
}

/// Maxwell-Betti: the raw assembled KKT matrix at the converged design state is symmetric,
/// and the wheel-centre compliance from non-linear solves under small wrenches is symmetric
/// and equals the linear compliance matrix.
#[test]
fn stiffness_is_symmetric_and_compliance_matches_nonlinear_solves() {
    let settings = SolverSettings::default();
    for axle in [Axle::Front, Axle::Rear] {
        let m = model(axle, Layout::Axle);
        let a = assemble(
            &m.model,
            &m.design.state,
            &[],
            Some(&m.design.multipliers),
            true,
        );
        let (kkt, _) = kkt_matrix(&a.tangent, &a.jacobian);
        let asym = (&kkt - kkt.transpose()).amax();
        assert!(
            asym < 1e-9 * kkt.amax(),
            "{axle}: asymmetry {asym:e} of {:e}",
            kkt.amax()
        );
        let am = axle_model(axle);
        let c = am.wheel_compliance_6x6(&am.unit_scales()).unwrap();
        // The same by non-linear solves: supports removed, design support forces as dead loads.
        let mut free = m.clone();
        let fz = m.support_forces(&m.design);
        let mut idx: Vec<usize> = m.supports.clone();
        idx.sort_unstable();
        for &s in idx.iter().rev() {
            free.model.constraints.remove(s);
        }
        let dead: Vec<Load> = m
            .corners
            .iter()
            .zip(&fz)
            .map(|(c, f)| Load {
                body: c.knuckle,
                at: c.wheel_centre,
                force: Vector3::new(0.0, 0.0, *f),
                moment: Vector3::zeros(),
            })
            .collect();
        let mut start = m.design.clone();
        let rows: Vec<usize> = idx.iter().map(|&s| m.constraint_row(s)).collect();
        start.multipliers = nalgebra::DVector::from_iterator(
            m.model.n_constraints() - rows.len(),
            (0..m.model.n_constraints())
                .filter(|i| !rows.contains(i))
                .map(|i| m.design.multipliers[i]),
        );
        let knuckle = m.corners[0].knuckle;
        let mut fd = DMatrix::zeros(6, 6);
        for j in 0..6 {
            let h = if j < 3 { 1.0 } else { 0.3 };
            let solve = |sign: f64| {
                let mut loads = dead.clone();
                let mut w = [0.0; 6];
                w[j] = sign * h;
                loads[0].force += Vector3::new(w[0], w[1], w[2]);
                loads[0].moment = Vector3::new(w[3], w[4], w[5]);
                let eq = solve_equilibrium(&free.model, &loads, &start, &settings).unwrap();
                let t = eq.state.translation[knuckle];
                let r = kandc_compliance::so3::log(&eq.state.rotation[knuckle]);
                [t.x, t.y, t.z, r.x, r.y, r.z]
            };
            let (p, q) = (solve(1.0), solve(-1.0));
            for i in 0..6 {
                fd[(i, j)] = (p[i] - q[i]) / (2.0 * h);
            }
        }
        for i in 0..6 {
            for j in 0..6 {
                assert_relative_eq!(
                    fd[(i, j)],
                    c[(i, j)],
                    epsilon = 1e-5 * c.amax(),
                    max_relative = 1e-4
                );
                assert_relative_eq!(
                    fd[(i, j)],
                    fd[(j, i)],
                    epsilon = 1e-5 * c.amax(),
                    max_relative = 1e-3
                );
            }
        }
    }
}

/// Virtual work of a small load equals the elastic energy stored (linear case: no preloads,
/// W = F . u / 2 = sum k d^2 / 2). The non-linear solve differs from the linear identity by
/// terms of relative order |u| / L (about 1e-6 for this 1 N load).
#[test]
fn work_of_the_load_equals_stored_energy() {
    let settings = SolverSettings::default();
    for axle in [Axle::Front, Axle::Rear] {
        let mut inp = input(axle);
        match &mut inp {
            kandc_compliance::suspension::SuspensionInput::DoubleWishbone(d) => {
                d.spring.preload_n = 0.0;
            }
            kandc_compliance::suspension::SuspensionInput::MultiLink(ml) => {
                ml.spring.preload_n = 0.0;
            }
        }
        let m = SuspensionModel::build(axle.key(), &inp, Layout::Corner, Joints::Bushings).unwrap();
        assert!(
            m.design.multipliers.amax() < 1e-9,
            "no preload, no static forces"
        );
        let c = &m.corners[0];
        let f = Vector3::new(0.3, 1.0, 0.0);
        let loads = [Load {
            body: c.knuckle,
            at: c.contact_patch,
            force: f,
            moment: Vector3::zeros(),
        }];
        let eq = solve_equilibrium(&m.model, &loads, &m.design, &settings).unwrap();
        let u = eq.state.position(
            &m.model,
            &kandc_compliance::model::Anchor::body(c.knuckle, c.contact_patch),
        ) - c.contact_patch;
        let work = 0.5 * f.dot(&u);
        let energy = elastic_energy(&m.model, &eq.state);
        assert_relative_eq!(work, energy, max_relative = 1e-5);
    }
}

/// Every converged solution of the load sweeps has an equilibrium residual below 1e-9 of the
/// problem's force scale.
#[test]
fn converged_sweeps_have_tiny_residuals() {
    let settings = SolverSettings::default();
    for axle in [Axle::Front, Axle::Rear] {
        let m = model(axle, Layout::Axle);
        for (kind, max) in [
            (LoadKind::Lateral, 3000.0),
            (LoadKind::Longitudinal, 3000.0),
            (LoadKind::Aligning, 150.0),
        ] {
            for mode in [LoadMode::Parallel, LoadMode::Opposite] {
                for v in [-max, -max / 3.0, max / 3.0, max] {
                    let eq = solve_load_case(&m, kind, mode, v, &m.design, &settings).unwrap();
                    let (f, g) = residual_norms(
                        &m.model,
                        &eq.state,
                        &load_case(&m, kind, mode, v),
                        &eq.multipliers,
                    );
                    assert!(
                        f < 1e-9 && g < 1e-9,
                        "{axle} {kind:?} {mode:?} {v}: {f:e} {g:e}"
                    );
                    assert!(eq.iterations <= 8);
                }
            }
        }
        let pts = sweep(
            &m,
            LoadKind::Lateral,
            LoadMode::Parallel,
            &[-3000.0, 0.0, 3000.0],
            &settings,
        )
        .unwrap();
        assert_eq!(pts.len(), 3);
    }
}

/// Mirror symmetry of the full axle: under opposite lateral loads (both outward) the right
/// wheel's toe and camber equal the left wheel's.
#[test]
fn right_side_mirrors_left() {
    let m = model(Axle::Front, Layout::Axle);
    let eq = solve_load_case(
        &m,
        LoadKind::Lateral,
        LoadMode::Opposite,
        2000.0,
        &m.design,
        &SolverSettings::default(),
    )
    .unwrap();
    let l = &m.corners[0];
    let r = &m.corners[1];
    let (tl, cl) = toe_camber(&(eq.state.rotation[l.knuckle] * l.spin_axis), l.side);
    let (tr, cr) = toe_camber(&(eq.state.rotation[r.knuckle] * r.spin_axis), r.side);
    assert_relative_eq!(tl, tr, epsilon = 1e-12);
    assert_relative_eq!(cl, cr, epsilon = 1e-12);
}
