//! Building the static model of a double wishbone or a multi-link, one side or a whole axle.
//!
//! Double wishbone (paper Fig. 10, eq 54): knuckle, upper arm, lower arm; a bushing at each arm
//! pivot that the vehicle names (an arm without bushings pivots on an ideal revolute joint);
//! ball joints knuckle-arms; the tie rod as a distance constraint to the (fixed) rack end; the
//! spring between the chassis and the lower arm. Multi-link (paper Fig. 13, eq 65): the
//! upright, and every member with a bushing at the chassis as a rigid body (an arm: two chassis
//! pivots; a link: one), joined to the upright by a ball (or rigid) joint; a link with ball
//! joints at both ends (the toe link) as a distance constraint. The right side is the mirror
//! image of the left (y -> -y); the anti-roll bar couples the two sides. In a one-side
//! ("corner") model the bar's other end is held at design, i.e. fixed to the chassis.

use nalgebra::{Point3, Unit, Vector3};

use kandc_kinematics::hardpoints::{EndJoint, MemberKind, mirror, mirror_vector};

use crate::alignment::Side;
use crate::error::Error;
use kandc_bushing::{Bushing6, LocalStiffness};

use crate::model::{Anchor, AntiRollBar, Bushing, Constraint, Model, Spring};
use crate::suspension::input::{BushingInput, DoubleWishboneInput, MultiLinkInput};

/// How the bushings are represented.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Joints {
    /// 6-DOF elastic bushings (the real suspension).
    Bushings,
    /// Every bushing replaced by the ideal joint it approximates (an arm's pivot pair by a
    /// revolute about the pivot line, a link's bushing by a ball joint, which turns the link into
    /// a distance constraint): the rigid kinematic linkage.
    Rigid,
}

/// What one side of a suspension model exposes.
#[derive(Debug, Clone, PartialEq)]
pub struct Corner {
    /// Side of the car.
    pub side: Side,
    /// Index of the knuckle / upright body.
    pub knuckle: usize,
    /// Wheel centre at design. Unit: m.
    pub wheel_centre: Point3<f64>,
    /// Unit spin axis at design (outboard).
    pub spin_axis: Vector3<f64>,
    /// Tyre contact patch at design: below the wheel centre by the loaded radius, in the wheel
    /// plane. Unit: m.
    pub contact_patch: Point3<f64>,
    /// Index (in `model.bushings`) of this side's first bushing; the side's bushings follow in
    /// the vehicle file's order.
    pub first_bushing: usize,
    /// Anchor of the anti-roll bar's drop link on this side.
    pub bar_anchor: Anchor,
}

fn pick(p: &Point3<f64>, side: Side) -> Point3<f64> {
    match side {
        Side::Left => *p,
        Side::Right => mirror(p),
    }
}

fn pick_v(v: &Vector3<f64>, side: Side) -> Vector3<f64> {
    match side {
        Side::Left => *v,
        Side::Right => mirror_vector(v),
    }
}

fn build_error(axle: &str, reason: impl Into<String>) -> Error {
    Error::Build {
        axle: axle.to_owned(),
        reason: reason.into(),
    }
}

fn check_point(axle: &str, name: &str, p: &Point3<f64>) -> Result<(), Error> {
    if p.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(build_error(axle, format!("point `{name}` is not finite")))
    }
}

fn push_bushing(
    model: &mut Model,
    axle: &str,
    b: &BushingInput,
    body: usize,
    at: &Point3<f64>,
    side: Side,
) -> Result<(), Error> {
    let axis = pick_v(&b.axis, side);
    let element = Bushing6::from_axis(LocalStiffness::from_array(b.stiffness), &axis)
        .map_err(|e| build_error(axle, format!("bushing `{}`: {e}", b.name)))?;
    model
        .bushings
        .push(Bushing::new(&b.name, body, pick(at, side), element));
    Ok(())
}

/// Refuse two bushings at one point: the multi-link joins a member at each chassis point
/// through the one bushing found there, so a second one would be left out of the model.
fn check_unique_at(axle: &str, bushings: &[BushingInput]) -> Result<(), Error> {
    for (j, b) in bushings.iter().enumerate() {
        if let Some(first) = bushings[..j].iter().find(|a| a.at == b.at) {
            return Err(build_error(
                axle,
                format!(
                    "bushings `{}` and `{}` are both at `{}`: one point takes one bushing",
                    first.name, b.name, b.at
                ),
            ));
        }
    }
    Ok(())
}

fn contact_patch(wc: &Point3<f64>, spin: &Vector3<f64>, radius: f64) -> Point3<f64> {
    // Downward direction in the wheel plane: -z with its component along the spin axis removed.
    let down = -(Vector3::z() - spin * spin.z).normalize();
    wc + radius * down
}

/// Add one side of a double wishbone to `model`.
pub fn add_double_wishbone_side(
    model: &mut Model,
    input: &DoubleWishboneInput,
    side: Side,
    joints: Joints,
) -> Result<Corner, Error> {
    let axle = "front";
    let h = &input.hardpoints;
    let named = [
        ("wheel_centre", h.wheel_centre),
        ("uca_chassis_front", h.uca_chassis_front),
        ("uca_chassis_back", h.uca_chassis_back),
        ("uca_outer", h.uca_outer),
        ("lca_chassis_front", h.lca_chassis_front),
        ("lca_chassis_back", h.lca_chassis_back),
        ("lca_outer", h.lca_outer),
        ("tie_rod_inner", h.tie_rod_inner),
        ("tie_rod_outer", h.tie_rod_outer),
        ("spring_chassis", h.spring_chassis),
        ("spring_arm", h.spring_arm),
    ];
    for (n, p) in &named {
        check_point(axle, n, p)?;
    }
    check_unique_at(axle, &input.bushings)?;
    let spin = pick_v(&h.spin_axis, side).normalize();
    let s = side.sign();
    let tag = if s > 0.0 { "left" } else { "right" };
    let knuckle = model.add_body(&format!("knuckle_{tag}"), pick(&h.wheel_centre, side));
    let uca = model.add_body(&format!("uca_{tag}"), pick(&h.uca_outer, side));
    let lca = model.add_body(&format!("lca_{tag}"), pick(&h.lca_outer, side));
    let first_bushing = model.bushings.len();
    let mut bushed = std::collections::BTreeSet::new();
    if joints == Joints::Bushings {
        for b in &input.bushings {
            let (body, at) = match b.at.as_str() {
                "uca_chassis_front" => (uca, h.uca_chassis_front),
                "uca_chassis_back" => (uca, h.uca_chassis_back),
                "lca_chassis_front" => (lca, h.lca_chassis_front),
                "lca_chassis_back" => (lca, h.lca_chassis_back),
                other => {
                    return Err(build_error(
                        axle,
                        format!(
                            "bushing `{}` is at `{other}`: a double-wishbone bushing must be at an arm's chassis pivot",
                            b.name
                        ),
                    ));
                }
            };
            push_bushing(model, axle, b, body, &at, side)?;
            bushed.insert(if body == uca { "uca" } else { "lca" });
        }
    }
    for (arm, body, front, back) in [
        ("uca", uca, h.uca_chassis_front, h.uca_chassis_back),
        ("lca", lca, h.lca_chassis_front, h.lca_chassis_back),
    ] {
        if !bushed.contains(arm) {
            let (f, b) = (pick(&front, side), pick(&back, side));
            model.add_revolute(Anchor::body(body, f), Anchor::chassis(f), &(f - b));
        }
    }
    model.add_spherical(
        Anchor::body(knuckle, pick(&h.uca_outer, side)),
        Anchor::body(uca, pick(&h.uca_outer, side)),
    );
    model.add_spherical(
        Anchor::body(knuckle, pick(&h.lca_outer, side)),
        Anchor::body(lca, pick(&h.lca_outer, side)),
    );
    model.constraints.push(Constraint::Distance {
        a: Anchor::body(knuckle, pick(&h.tie_rod_outer, side)),
        b: Anchor::chassis(pick(&h.tie_rod_inner, side)),
    });
    model.springs.push(Spring {
        name: format!("spring_{tag}"),
        a: Anchor::chassis(pick(&h.spring_chassis, side)),
        b: Anchor::body(lca, pick(&h.spring_arm, side)),
        rate_n_per_m: input.spring.rate_n_per_m,
        preload_n: input.spring.preload_n,
    });
    let bar_body = match input.bar.member.as_str() {
        "lca" => lca,
        "uca" => uca,
        other => {
            return Err(build_error(
                axle,
                format!("anti-roll bar member `{other}`: it must be `lca` or `uca`"),
            ));
        }
    };
    let wc = pick(&h.wheel_centre, side);
    Ok(Corner {
        side,
        knuckle,
        wheel_centre: wc,
        spin_axis: spin,
        contact_patch: contact_patch(&wc, &spin, input.loaded_radius_m),
        first_bushing,
        bar_anchor: Anchor::body(bar_body, pick(&input.bar.point, side)),
    })
}

/// Add one side of a multi-link to `model`.
// Reason: the member kinds and joints of the vehicle file are handled in one pass.
#[allow(clippy::too_many_lines)]
pub fn add_multi_link_side(
    model: &mut Model,
    input: &MultiLinkInput,
    side: Side,
    joints: Joints,
) -> Result<Corner, Error> {
    let axle = "rear";
    let s = side.sign();
    let tag = if s > 0.0 { "left" } else { "right" };
    check_point(axle, "wheel_centre", &input.upright.wheel_centre)?;
    check_unique_at(axle, &input.bushings)?;
    let spin = pick_v(&input.upright.spin_axis, side).normalize();
    let wc = pick(&input.upright.wheel_centre, side);
    let upright = model.add_body(&format!("upright_{tag}"), wc);
    let first_bushing = model.bushings.len();
    // Which chassis points carry a bushing.
    let bushing_at = |member: &str, point: &str| -> Option<&BushingInput> {
        if joints == Joints::Rigid {
            return None;
        }
        input
            .bushings
            .iter()
            .find(|b| b.at == format!("{member}.{point}"))
    };
    for b in &input.bushings {
        let Some((member, point)) = b.at.split_once('.') else {
            return Err(build_error(
                axle,
                format!(
                    "bushing `{}` is at `{}`: expected `<member>.<point>`",
                    b.name, b.at
                ),
            ));
        };
        let ok = input.members.get(member).is_some_and(|m| match m.kind {
            MemberKind::Link => point == "chassis",
            MemberKind::Arm => point == "chassis_front" || point == "chassis_back",
        });
        if !ok {
            return Err(build_error(
                axle,
                format!(
                    "bushing `{}` is at `{}`, which is not a chassis point of a member",
                    b.name, b.at
                ),
            ));
        }
    }
    let mut member_body = std::collections::BTreeMap::new();
    for (name, m) in &input.members {
        let up = pick(&m.upright, side);
        check_point(axle, &format!("{name}.upright"), &m.upright)?;
        match m.kind {
            MemberKind::Link => {
                let Some(c) = m.chassis else {
                    return Err(build_error(
                        axle,
                        format!("link `{name}` has no `chassis` point"),
                    ));
                };
                check_point(axle, &format!("{name}.chassis"), &c)?;
                let cp = pick(&c, side);
                if let Some(b) = bushing_at(name, "chassis") {
                    let body = model.add_body(&format!("{name}_{tag}"), up);
                    member_body.insert(name.clone(), body);
                    push_bushing(model, axle, b, body, &c, side)?;
                    join_upright(model, body, upright, &up, m.upright_joint);
                } else if m.upright_joint == EndJoint::Rigid {
                    // The link is part of the upright; its chassis end is a ball joint.
                    model.add_spherical(Anchor::body(upright, cp), Anchor::chassis(cp));
                } else {
                    // Ball joints at both ends (e.g. the toe link): a distance constraint.
                    model.constraints.push(Constraint::Distance {
                        a: Anchor::body(upright, up),
                        b: Anchor::chassis(cp),
                    });
                }
            }
            MemberKind::Arm => {
                let (Some(f), Some(bk)) = (m.chassis_front, m.chassis_back) else {
                    return Err(build_error(
                        axle,
                        format!("arm `{name}` needs `chassis_front` and `chassis_back`"),
                    ));
                };
                let body = model.add_body(&format!("{name}_{tag}"), up);
                member_body.insert(name.clone(), body);
                let mut any = false;
                for (point, p) in [("chassis_front", f), ("chassis_back", bk)] {
                    if let Some(b) = bushing_at(name, point) {
                        push_bushing(model, axle, b, body, &p, side)?;
                        any = true;
                    }
                }
                if !any {
                    let (fp, bp) = (pick(&f, side), pick(&bk, side));
                    model.add_revolute(Anchor::body(body, fp), Anchor::chassis(fp), &(fp - bp));
                }
                join_upright(model, body, upright, &up, m.upright_joint);
            }
        }
    }
    // Keep the bushings in the vehicle file's order (members were visited by name).
    let mut side_bushings: Vec<Bushing> = model.bushings.drain(first_bushing..).collect();
    let mut ordered = Vec::with_capacity(side_bushings.len());
    for b in &input.bushings {
        if let Some(pos) = side_bushings.iter().position(|x| x.name == b.name) {
            ordered.push(side_bushings.remove(pos));
        }
    }
    model.bushings.extend(ordered);
    // In the rigid linkage a link member is a distance constraint, not a body: its spring and
    // bar attachment are then dropped (the rig's support prescribes the travel, so the
    // kinematics do not depend on them).
    match member_body.get(&input.spring_member) {
        Some(&spring_body) => model.springs.push(Spring {
            name: format!("spring_{tag}"),
            a: Anchor::chassis(pick(&input.spring_chassis, side)),
            b: Anchor::body(spring_body, pick(&input.spring_member_point, side)),
            rate_n_per_m: input.spring.rate_n_per_m,
            preload_n: input.spring.preload_n,
        }),
        None if joints == Joints::Rigid => {}
        None => {
            return Err(build_error(
                axle,
                format!(
                    "spring member `{}` is not a member with a bushing (a rigid body)",
                    input.spring_member
                ),
            ));
        }
    }
    let bar_body = if input.bar.member == "upright" {
        upright
    } else {
        match member_body.get(&input.bar.member) {
            Some(&b) => b,
            None if joints == Joints::Rigid => upright,
            None => {
                return Err(build_error(
                    axle,
                    format!(
                        "anti-roll bar member `{}` is not a member with a bushing",
                        input.bar.member
                    ),
                ));
            }
        }
    };
    Ok(Corner {
        side,
        knuckle: upright,
        wheel_centre: wc,
        spin_axis: spin,
        contact_patch: contact_patch(&wc, &spin, input.loaded_radius_m),
        first_bushing,
        bar_anchor: Anchor::body(bar_body, pick(&input.bar.point, side)),
    })
}

fn join_upright(
    model: &mut Model,
    member: usize,
    upright: usize,
    at: &Point3<f64>,
    joint: EndJoint,
) {
    let (a, b) = (Anchor::body(upright, *at), Anchor::body(member, *at));
    match joint {
        EndJoint::Ball => model.add_spherical(a, b),
        EndJoint::Rigid => model.add_rigid(a, b),
    }
}

/// Add the K&C rig's vertical support at a corner's wheel centre (offset 0).
pub fn add_support(model: &mut Model, corner: &Corner) -> usize {
    model.constraints.push(Constraint::Support {
        point: Anchor::body(corner.knuckle, corner.wheel_centre),
        direction: Unit::new_normalize(Vector3::z()),
        offset_m: 0.0,
    });
    model.constraints.len() - 1
}

/// Add an anti-roll bar between two corners, or from one corner to the chassis.
pub fn add_bar(model: &mut Model, left: &Corner, right: Option<&Corner>, rate_n_per_m: f64) {
    if rate_n_per_m <= 0.0 {
        return;
    }
    let right_anchor = right.map_or_else(
        || Anchor::chassis(mirror(&left.bar_anchor.design)),
        |r| r.bar_anchor,
    );
    model.bars.push(AntiRollBar {
        left: left.bar_anchor,
        right: right_anchor,
        rate_n_per_m,
    });
}
