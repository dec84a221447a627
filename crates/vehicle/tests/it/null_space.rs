//! The null-space solution of the K&C coefficients against the full KKT system solved plainly
//! here (LU of `[[K, s J^T], [s J, 0]]` assembled for the scaled model), for a bushing variant
//! with factors far from 1.

use approx::assert_relative_eq;
use kandc_compliance::alignment::toe_camber_gradients;
use kandc_compliance::assembly::assemble;
use kandc_compliance::solver::kkt_matrix;
use kandc_vehicle::Axle;
use nalgebra::{DVector, Vector3};

use super::common::axle_model;

/// Factors between 0.002 and 2.4, different for every bushing and direction.
fn variant(nb: usize) -> Vec<[f64; 6]> {
    (0..nb)
        .map(|i| std::array::from_fn(|d| [0.002, 2.4, 0.6, 1.7, 0.05, 1.1][(i + 2 * d) % 6]))
        .collect()
}

#[test]
fn null_space_coefficients_equal_the_full_kkt_solution() {
    for axle in [Axle::Front, Axle::Rear] {
        let am = axle_model(axle);
        let scales = variant(am.unit_scales().len());
        let c = am.coefficients(&scales).unwrap();
        let mut sm = am.suspension.clone();
        sm.set_scales(&scales).unwrap();
        let a = assemble(
            &sm.model,
            &sm.design.state,
            &[],
            Some(&sm.design.multipliers),
            true,
        );
        let (kkt, s) = kkt_matrix(&a.tangent, &a.jacobian);
        let size = kkt.nrows();
        let lu = kkt.lu();
        let n = sm.model.n_dof();
        let t = sm.track_m;
        let rows: Vec<usize> = sm
            .supports
            .iter()
            .map(|&i| n + sm.constraint_row(i))
            .collect();
        // Support forces on the wheels (dFz = -lambda = -s x) and the mean road-wheel steer
        // (left: -toe, right: +toe) of a solution.
        let read = |x: &DVector<f64>| {
            let fz: Vec<f64> = rows.iter().map(|&r| -s * x[r]).collect();
            let mut steer = 0.0;
            for corner in &sm.corners {
                let (gt, _) = toe_camber_gradients(&corner.spin_axis, corner.side);
                let k = 6 * corner.knuckle + 3;
                let toe = gt.dot(&Vector3::new(x[k], x[k + 1], x[k + 2]));
                steer += -corner.side.sign() * toe / 2.0;
            }
            (fz, steer)
        };
        // Roll: the supports move z_left = -t/2, z_right = +t/2 per radian.
        let mut roll = DVector::zeros(size);
        for (corner, &r) in sm.corners.iter().zip(&rows) {
            roll[r] = s * (-corner.side.sign() * t / 2.0);
        }
        let (fz, steer) = read(&lu.solve(&roll).unwrap());
        assert_relative_eq!(
            c.roll_stiffness_n_m_per_rad,
            -(t / 2.0) * (fz[0] - fz[1]),
            max_relative = 1e-10
        );
        assert_relative_eq!(c.roll_steer, steer, max_relative = 1e-9);
        // Parallel travel: the wheel rate is the mean support force.
        let mut travel = DVector::zeros(size);
        for &r in &rows {
            travel[r] = s;
        }
        let (fz, _) = read(&lu.solve(&travel).unwrap());
        assert_relative_eq!(
            c.wheel_rate_n_per_m,
            f64::midpoint(fz[0], fz[1]),
            max_relative = 1e-10
        );
        // A unit lateral force at each contact patch.
        let mut lateral = DVector::zeros(size);
        for corner in &sm.corners {
            let k = 6 * corner.knuckle;
            let moment = (corner.contact_patch - corner.wheel_centre).cross(&Vector3::y());
            lateral[k + 1] = 1.0;
            for j in 0..3 {
                lateral[k + 3 + j] = moment[j];
            }
        }
        let (fz, steer) = read(&lu.solve(&lateral).unwrap());
        assert_relative_eq!(
            c.roll_centre_height_m,
            t * (fz[1] - fz[0]) / 4.0,
            max_relative = 1e-10
        );
        assert_relative_eq!(
            c.lateral_compliance_steer_rad_per_n,
            steer,
            max_relative = 1e-9
        );
    }
}
