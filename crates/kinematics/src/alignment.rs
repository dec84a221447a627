//! Wheel alignment angles and the K outputs derived from a wheel's pose and its steering axis.
//!
//! # Sign conventions (ISO 8855:2011 terms in brackets; docs/conventions.md in the repository)
//!
//! - **Toe** (toe angle): positive **toe-in**, the front of the wheel turned towards the
//!   vehicle's centre plane. Left and right wheels use the same sign rule, so a symmetric
//!   axle has equal toe on both sides; the left wheel's toe-in is a rotation about −z, the
//!   right wheel's about +z.
//! - **Camber** (camber angle, relative to the body here; see [`camber_to_ground`]): positive
//!   when the **top of the wheel leans outboard**. Same rule on both sides.
//! - **Caster** (caster angle): positive when the **top of the steering axis leans rearward**,
//!   measured in the side view (projection onto the vehicle's x–z plane).
//! - **Kingpin inclination** (steering-axis inclination): positive when the **top leans
//!   inboard**, measured in the front view (projection onto the y–z plane).
//! - **Scrub radius** (kingpin offset at ground): positive when the centre of tyre contact lies
//!   **outboard** of the steering axis' intersection with the ground, measured along the
//!   wheel's lateral direction in the ground plane.
//! - **Mechanical trail** (caster trail): positive when the steering axis meets the ground
//!   **ahead** of the centre of tyre contact, measured along the wheel's heading.
//! - **Kingpin offset at the wheel centre**: horizontal distance from the steering axis to the
//!   wheel centre at the wheel centre's height, along the wheel's lateral direction, positive
//!   when the wheel centre is outboard of the axis.
//!
//! Toe and camber are computed from the **spin-axis vector**, not by decomposing the wheel's
//! rotation into Euler angles (ISO 8855 defines them as angles of the wheel plane). The paper's
//! eqs 27–28 do the same with the projected hub vector; its eq 27 reads `π/2 − acos(ê_hubp·ĵ)`,
//! which is `π/2 − toe` with ĵ = y: the extraction lost the unit vector, which must be î (x),
//! giving `asin(ê_hubp·î) = atan2(s_x, s_y)` as here. Caster and kingpin inclination are the
//! side-view and front-view angles of the steering axis in *vehicle* axes (SAE J670,
//! ISO 8855); the paper's eqs 29–31 measure them in the planes of the wheel's heading, which
//! coincides at zero toe and differs by second-order terms otherwise.

use nalgebra::{Point3, Vector2, Vector3};

use crate::geometry::{Line, Side, Twist};

/// Toe and camber (rad) of a wheel from its spin axis in the axle (or ground) frame.
///
/// `spin_axis` may point either way along the axle (it is oriented outboard by `side`) and
/// need not be unit length. Returns `(toe, camber)`: toe positive toe-in, camber positive top
/// outboard (module docs). Paper eqs 27–28 (with the correction noted there).
#[must_use]
pub fn toe_camber_from_spin_axis(spin_axis: &Vector3<f64>, side: Side) -> (f64, f64) {
    let s = outboard(spin_axis, side);
    let toe = s.x.atan2(side.sign() * s.y);
    let camber = (-s.z).atan2(s.x.hypot(s.y));
    (toe, camber)
}

/// Rates of toe and camber (rad per unit of the motion) of a wheel whose spin axis `spin_axis`
/// turns with angular velocity `omega` (the upright's, per unit of the input): the spin axis
/// changes as `ṡ = ω × s`, and the angles of [`toe_camber_from_spin_axis`] are differentiated
/// analytically.
#[must_use]
pub fn toe_camber_rates(spin_axis: &Vector3<f64>, omega: &Vector3<f64>, side: Side) -> (f64, f64) {
    let s = outboard(spin_axis, side).normalize();
    let ds = omega.cross(&s);
    let sy = side.sign() * s.y;
    let dsy = side.sign() * ds.y;
    // d atan2(u, w) = (w du − u dw) / (u² + w²).
    let toe_rate = (sy * ds.x - s.x * dsy) / (s.x * s.x + sy * sy);
    // camber = −asin(s_z) for a unit s.
    let camber_rate = -ds.z / (1.0 - s.z * s.z).sqrt();
    (toe_rate, camber_rate)
}

/// Camber relative to the ground (rad, positive top outboard) of a wheel with body-relative
/// camber `camber_body` when the body is rolled by `roll` (rad, right-handed about +x, so a
/// positive roll lifts the left side): `γ_ground = γ_body − roll` on the left,
/// `γ_body + roll` on the right. Exact for a spin axis with zero toe; in general use
/// [`toe_camber_from_spin_axis`] on the spin axis rotated into the ground frame.
#[must_use]
pub fn camber_to_ground(camber_body: f64, roll: f64, side: Side) -> f64 {
    camber_body - side.sign() * roll
}

/// Caster and kingpin inclination (rad) of a steering axis direction (either orientation).
///
/// Caster `atan2(−k_x, k_z)`: positive top rearward; kingpin inclination
/// `atan2(−side·k_y, k_z)`: positive top inboard, for `k` the axis direction pointing up.
/// Returns `None` for a horizontal axis.
#[must_use]
pub fn caster_kingpin_from_axis(direction: &Vector3<f64>, side: Side) -> Option<(f64, f64)> {
    if direction.z.abs() < 1e-12 * direction.norm() {
        return None;
    }
    let k = if direction.z < 0.0 {
        -direction
    } else {
        *direction
    };
    Some(((-k.x).atan2(k.z), (-side.sign() * k.y).atan2(k.z)))
}

/// The centre of tyre contact of a rigid wheel of radius `radius_m`: the wheel centre moved by
/// the radius along the wheel plane's downward direction (−z projected onto the wheel plane).
#[must_use]
pub fn contact_point(
    wheel_centre: &Point3<f64>,
    spin_axis: &Vector3<f64>,
    radius_m: f64,
) -> Point3<f64> {
    let s = spin_axis.normalize();
    let down = -Vector3::z() + s * s.z;
    wheel_centre + down.normalize() * radius_m
}

/// The steering-axis offsets of a wheel (m): scrub radius, mechanical trail and kingpin offset
/// at the wheel centre, each with the sign of the module docs. The ground plane is the
/// horizontal plane through the centre of tyre contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxisOffsets {
    /// Kingpin offset at ground (m), positive contact patch outboard of the axis.
    pub scrub_radius_m: f64,
    /// Caster trail (m), positive axis meets the ground ahead of the contact patch.
    pub mechanical_trail_m: f64,
    /// Kingpin offset at the wheel centre height (m), positive wheel centre outboard.
    pub kingpin_offset_wheel_centre_m: f64,
}

/// Scrub radius, mechanical trail and kingpin offset at the wheel centre of a wheel with centre
/// `wheel_centre`, spin axis `spin_axis` and centre of tyre contact `contact`, steered about
/// `axis`. `None` when the steering axis is horizontal or the spin axis vertical.
#[must_use]
pub fn axis_offsets(
    axis: &Line,
    wheel_centre: &Point3<f64>,
    spin_axis: &Vector3<f64>,
    contact: &Point3<f64>,
    side: Side,
) -> Option<AxisOffsets> {
    let s = outboard(spin_axis, side);
    let lateral = Vector3::new(s.x, s.y, 0.0);
    if lateral.norm() < 1e-12 {
        return None;
    }
    let lateral = lateral.normalize();
    // Heading: the horizontal direction in the wheel plane, forward. For the left wheel
    // (s = +y) it is s × z = +x; the right wheel's outboard s = −y needs the side sign.
    let heading = lateral.cross(&Vector3::z()) * side.sign();
    let ground = axis.at_height(contact.z)?;
    let at_centre = axis.at_height(wheel_centre.z)?;
    Some(AxisOffsets {
        scrub_radius_m: (contact - ground).dot(&lateral),
        mechanical_trail_m: (ground - contact).dot(&heading),
        kingpin_offset_wheel_centre_m: (wheel_centre - at_centre).dot(&lateral),
    })
}

/// The direction, in the front view (y, z), of the line from the centre of tyre contact
/// through the wheel's front-view instant centre, by the front-view swing arm of a double
/// wishbone.
///
/// Each arm is a plane through its pivot axis and its ball joint; in the front view at
/// `x_section` (the wheel centre's x) the two planes' traces are lines whose intersection is
/// the instant centre of the wheel (the swing-arm pivot; Milliken & Milliken, *Race Car
/// Vehicle Dynamics*, 1995, §17.2). Parallel traces put it at infinity: the line from the
/// contact point is then parallel to them. `None` when an arm plane is degenerate.
#[must_use]
pub fn front_view_swing_arm_direction(
    upper: (&Line, &Point3<f64>),
    lower: (&Line, &Point3<f64>),
    x_section: f64,
    contact: &Point3<f64>,
) -> Option<Vector2<f64>> {
    // Plane n·p = e through the pivot line and the ball joint; its trace at x = x_section is
    // n_y y + n_z z = e − n_x x_section.
    let trace = |(axis, ball): (&Line, &Point3<f64>)| -> Option<(f64, f64, f64)> {
        let n = axis.direction.cross(&(ball - axis.point));
        if n.norm() < 1e-12 {
            return None;
        }
        let e = n.dot(&axis.point.coords) - n.x * x_section;
        Some((n.y, n.z, e))
    };
    let (a1, b1, e1) = trace(upper)?;
    let (a2, b2, e2) = trace(lower)?;
    let det = a1 * b2 - a2 * b1;
    let scale = a1.hypot(b1) * a2.hypot(b2);
    let d = if det.abs() > 1e-9 * scale {
        let iy = (e1 * b2 - e2 * b1) / det;
        let iz = (a1 * e2 - a2 * e1) / det;
        Vector2::new(iy - contact.y, iz - contact.z)
    } else {
        // Parallel traces: the direction (b, −a) of the lower arm's trace.
        Vector2::new(b2, -a2)
    };
    (d.norm() > 1e-12).then_some(d)
}

/// The direction, in the front view (y, z), of the line from the centre of tyre contact
/// through the wheel's front-view instant centre, from that point's velocity `v_contact`:
/// the normal to its front-view projection `(v_y, v_z)`, i.e. `(v_z, −v_y)`. `None` when the
/// point has no front-view velocity.
#[must_use]
pub fn contact_velocity_direction(v_contact: &Vector3<f64>) -> Option<Vector2<f64>> {
    let d = Vector2::new(v_contact.z, -v_contact.y);
    (d.norm() > 1e-12).then_some(d)
}

/// The roll centre `(y, z)` as the intersection of the left and right wheels' lines from
/// their contact points (`(y, z)`) through their front-view instant centres (directions
/// `d_left`, `d_right`). For a symmetric axle in parallel travel this is on y = 0 with
/// height `z_C − y_C d_z / d_y` (Milliken & Milliken §17.2; Reimpell, *The Automotive
/// Chassis*, 2001, §3.5). `None` for parallel lines (the roll centre at infinity).
#[must_use]
pub fn roll_centre_of_lines(
    c_left: Vector2<f64>,
    d_left: Vector2<f64>,
    c_right: Vector2<f64>,
    d_right: Vector2<f64>,
) -> Option<Vector2<f64>> {
    // c_l + s d_l = c_r + u d_r.
    let det = d_left.x * (-d_right.y) - d_left.y * (-d_right.x);
    if det.abs() < 1e-12 * d_left.norm() * d_right.norm() {
        return None;
    }
    let rhs = c_right - c_left;
    let s = (rhs.x * (-d_right.y) - rhs.y * (-d_right.x)) / det;
    Some(c_left + d_left * s)
}

/// Roll-centre height (m, axle frame z) of a symmetric axle in parallel travel, from the left
/// wheel's contact point and front-view instant-centre direction: where that line crosses
/// y = 0. `None` for a vertical line.
#[must_use]
pub fn roll_centre_height_symmetric(
    contact: &Point3<f64>,
    direction: &Vector2<f64>,
) -> Option<f64> {
    (direction.x.abs() > 1e-12).then(|| contact.z - contact.y * direction.y / direction.x)
}

/// Roll-centre height (m) of a symmetric axle from the velocity of the left contact point:
/// `z_rc = z_C + y_C v_y / v_z` (see [`contact_velocity_direction`]).
#[must_use]
pub fn roll_centre_from_contact_velocity(
    contact: &Point3<f64>,
    v_contact: &Vector3<f64>,
) -> Option<f64> {
    roll_centre_height_symmetric(contact, &contact_velocity_direction(v_contact)?)
}

/// Roll-centre height from the wheel's twist: [`roll_centre_from_contact_velocity`] with the
/// velocity of the upright's point at the centre of tyre contact.
#[must_use]
pub fn roll_centre_from_twist(contact: &Point3<f64>, twist: &Twist) -> Option<f64> {
    roll_centre_from_contact_velocity(contact, &twist.velocity_at(contact))
}

fn outboard(v: &Vector3<f64>, side: Side) -> Vector3<f64> {
    if v.y * side.sign() < 0.0 { -v } else { *v }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use nalgebra::{Rotation3, Unit};

    const D: f64 = std::f64::consts::PI / 180.0;

    #[test]
    fn toe_in_by_construction_is_positive_on_both_sides() {
        // Left wheel toed in by 0.5°: its front turns towards −y, a yaw of −0.5° of the spin
        // axis +y, so s = (sin 0.5°, cos 0.5°, 0).
        let s_left = Rotation3::from_axis_angle(&Vector3::z_axis(), -0.5 * D) * Vector3::y();
        assert!(s_left.x > 0.0);
        let (toe, camber) = toe_camber_from_spin_axis(&s_left, Side::Left);
        assert_relative_eq!(toe, 0.5 * D, epsilon = 1e-15);
        assert_relative_eq!(camber, 0.0, epsilon = 1e-15);
        // Right wheel toed in: front towards +y, a yaw of +0.5° of its outboard axis −y.
        let s_right = Rotation3::from_axis_angle(&Vector3::z_axis(), 0.5 * D) * -Vector3::y();
        let (toe, _) = toe_camber_from_spin_axis(&s_right, Side::Right);
        assert_relative_eq!(toe, 0.5 * D, epsilon = 1e-15);
        // The inboard-pointing axis gives the same answer.
        let (toe, _) = toe_camber_from_spin_axis(&-s_right, Side::Right);
        assert_relative_eq!(toe, 0.5 * D, epsilon = 1e-15);
    }

    #[test]
    fn top_outboard_camber_is_positive_on_both_sides() {
        // Left wheel, top leaning to +y by 1°: the wheel turns about +x by −1°, its spin axis
        // (0, cos, −sin).
        let s = Vector3::new(0.0, (1.0 * D).cos(), -(1.0 * D).sin());
        let (_, camber) = toe_camber_from_spin_axis(&s, Side::Left);
        assert_relative_eq!(camber, 1.0 * D, epsilon = 1e-15);
        // Right wheel, top leaning to −y: rotation about +x by +1° of the outboard axis −y
        // gives (0, −cos, −sin).
        let s = Rotation3::from_axis_angle(&Vector3::x_axis(), 1.0 * D) * -Vector3::y();
        let (_, camber) = toe_camber_from_spin_axis(&s, Side::Right);
        assert_relative_eq!(camber, 1.0 * D, epsilon = 1e-15);
    }

    #[test]
    fn caster_and_kingpin_of_a_tilted_axis() {
        // Axis from the lower ball joint to the upper one, the top 6° rearward in side view and
        // 12° inboard in front view (left wheel: inboard is −y).
        let k = Vector3::new(-(6.0 * D).tan(), -(12.0 * D).tan(), 1.0);
        let (caster, kpi) = caster_kingpin_from_axis(&k, Side::Left).unwrap();
        assert_relative_eq!(caster, 6.0 * D, epsilon = 1e-14);
        assert_relative_eq!(kpi, 12.0 * D, epsilon = 1e-14);
        // The mirrored axis on the right side has the same angles; the reversed vector too.
        let k_right = Vector3::new(k.x, -k.y, k.z);
        let (caster, kpi) = caster_kingpin_from_axis(&-k_right, Side::Right).unwrap();
        assert_relative_eq!(caster, 6.0 * D, epsilon = 1e-14);
        assert_relative_eq!(kpi, 12.0 * D, epsilon = 1e-14);
    }

    #[test]
    fn offsets_of_a_hand_built_axis() {
        // Left wheel centre (0, 0.75, 0.3), contact patch (0, 0.75, 0). A steering axis through
        // the ground at (0.02, 0.70, 0) — 20 mm ahead of and 50 mm inboard of the patch —
        // inclined 10° inboard: at the wheel centre height it is 0.3 tan 10° further inboard.
        let g = Point3::new(0.02, 0.70, 0.0);
        let dir = Unit::new_normalize(Vector3::new(0.0, -(10.0 * D).tan(), 1.0));
        let axis = Line {
            point: g,
            direction: dir,
        };
        let wc = Point3::new(0.0, 0.75, 0.3);
        let c = contact_point(&wc, &Vector3::y(), 0.3);
        assert_relative_eq!(
            c.coords,
            Point3::new(0.0, 0.75, 0.0).coords,
            epsilon = 1e-15
        );
        let off = axis_offsets(&axis, &wc, &Vector3::y(), &c, Side::Left).unwrap();
        assert_relative_eq!(off.scrub_radius_m, 0.05, epsilon = 1e-15);
        assert_relative_eq!(off.mechanical_trail_m, 0.02, epsilon = 1e-15);
        assert_relative_eq!(
            off.kingpin_offset_wheel_centre_m,
            0.05 + 0.3 * (10.0 * D).tan(),
            epsilon = 1e-14
        );
        // The mirror image on the right side gives the same signed numbers.
        let m = |p: Point3<f64>| Point3::new(p.x, -p.y, p.z);
        let axis_r = Line {
            point: m(g),
            direction: Unit::new_normalize(Vector3::new(dir.x, -dir.y, dir.z)),
        };
        let off_r = axis_offsets(&axis_r, &m(wc), &-Vector3::y(), &m(c), Side::Right).unwrap();
        assert_relative_eq!(off_r.scrub_radius_m, 0.05, epsilon = 1e-15);
        assert_relative_eq!(off_r.mechanical_trail_m, 0.02, epsilon = 1e-15);
    }

    #[test]
    fn rates_match_finite_differences() {
        let s = Vector3::new(0.03, 0.99, -0.02);
        let w = Vector3::new(0.2, -0.1, 0.4);
        for side in [Side::Left, Side::Right] {
            let s = if side == Side::Left {
                s
            } else {
                Vector3::new(s.x, -s.y, s.z)
            };
            let (dt, dc) = toe_camber_rates(&s, &w, side);
            let h = 1e-6;
            let rot = |a: f64| Rotation3::new(w * a) * s;
            let (tp, cp) = toe_camber_from_spin_axis(&rot(h), side);
            let (tm, cm) = toe_camber_from_spin_axis(&rot(-h), side);
            assert_relative_eq!(dt, (tp - tm) / (2.0 * h), epsilon = 1e-8);
            assert_relative_eq!(dc, (cp - cm) / (2.0 * h), epsilon = 1e-8);
        }
    }

    #[test]
    fn swing_arm_roll_centre_by_similar_triangles() {
        // Arms meeting in the front view at I = (0.2, 0.1) (pivot axes along x); contact at
        // (0.75, 0). The line from C through I crosses y = 0 at z = 0.1 · 0.75 / 0.55.
        let upper = Line {
            point: Point3::new(0.0, 0.2 + 0.3, 0.1 + 0.3),
            direction: Vector3::x_axis(),
        };
        let upper_ball = Point3::new(0.0, 0.2 + 0.45, 0.1 + 0.45);
        let lower = Line {
            point: Point3::new(0.0, 0.2 + 0.2, 0.1 - 0.05),
            direction: Vector3::x_axis(),
        };
        let lower_ball = Point3::new(0.0, 0.2 + 0.5, 0.1 - 0.125);
        let c = Point3::new(0.0, 0.75, 0.0);
        let d =
            front_view_swing_arm_direction((&upper, &upper_ball), (&lower, &lower_ball), 0.0, &c)
                .unwrap();
        let z = roll_centre_height_symmetric(&c, &d).unwrap();
        assert_relative_eq!(z, 0.1 * 0.75 / 0.55, epsilon = 1e-12);
        // Parallel horizontal arms: instant centre at infinity, roll centre on the ground.
        let upper = Line {
            point: Point3::new(0.0, 0.4, 0.5),
            direction: Vector3::x_axis(),
        };
        let lower = Line {
            point: Point3::new(0.0, 0.4, 0.2),
            direction: Vector3::x_axis(),
        };
        let d = front_view_swing_arm_direction(
            (&upper, &Point3::new(0.0, 0.7, 0.5)),
            (&lower, &Point3::new(0.0, 0.7, 0.2)),
            0.0,
            &c,
        )
        .unwrap();
        let z = roll_centre_height_symmetric(&c, &d).unwrap();
        assert_relative_eq!(z, 0.0, epsilon = 1e-12);
    }

    #[test]
    fn contact_velocity_roll_centre_of_a_swing_axle() {
        // A swing axle pivoting about the x axis through (0, 0.1, 0.25): the contact point at
        // (0, 0.75, 0) moves perpendicular to C − P; the roll centre is on the line C–P at y = 0.
        let p = Vector3::new(0.0, 0.1, 0.25);
        let tw = Twist {
            v_origin: Vector3::x().cross(&(-p)),
            omega: Vector3::x(),
        };
        let c = Point3::new(0.0, 0.75, 0.0);
        let z = roll_centre_from_twist(&c, &tw).unwrap();
        assert_relative_eq!(z, 0.25 * 0.75 / 0.65, epsilon = 1e-12);
    }
}
