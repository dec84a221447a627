//! What the suspension builders need, in plain types (SI units, left side, axle frame).
//!
//! `kandc-vehicle` fills them from the vehicle file; any other caller may fill them from its
//! own data.

use kandc_kinematics::hardpoints::{DoubleWishboneHardpoints, MultiLinkMembers, UprightHardpoints};
use nalgebra::{Point3, Vector3};

/// One bushing of an axle (left side; the right side is its mirror image).
#[derive(Debug, Clone, PartialEq)]
pub struct BushingInput {
    /// Name, unique in the axle.
    pub name: String,
    /// Where it sits: a hardpoint name of the double wishbone (`lca_chassis_front`) or
    /// `<member>.<point>` of a multi-link (`upper_arm.chassis_front`).
    pub at: String,
    /// Bush axis (local x), any non-zero length.
    pub axis: Vector3<f64>,
    /// Local diagonal stiffness `[x, y, z, rx, ry, rz]`. Unit: N/m, N m/rad.
    pub stiffness: [f64; 6],
}

/// Coil spring data.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpringInput {
    /// Rate. Unit: N/m.
    pub rate_n_per_m: f64,
    /// Force at design, compression positive. Unit: N.
    pub preload_n: f64,
}

/// Anti-roll bar data (vehicle file `[*.anti_roll_bar]`).
#[derive(Debug, Clone, PartialEq)]
pub struct BarInput {
    /// The member carrying the drop link (`lca`, `uca`, or a multi-link member name).
    pub member: String,
    /// Drop-link attachment point (left). Unit: m.
    pub point: Point3<f64>,
    /// Rate at the drop links. Unit: N/m.
    pub rate_n_per_m: f64,
}

/// A front double wishbone (paper Fig. 10, eq 54).
#[derive(Debug, Clone, PartialEq)]
pub struct DoubleWishboneInput {
    /// Hardpoints (left).
    pub hardpoints: DoubleWishboneHardpoints,
    /// Spring between `spring_chassis` and `spring_arm` (lower arm).
    pub spring: SpringInput,
    /// Anti-roll bar.
    pub bar: BarInput,
    /// Bushings at the arm pivots.
    pub bushings: Vec<BushingInput>,
    /// Tyre loaded radius: the contact patch is this far below the wheel centre. Unit: m.
    pub loaded_radius_m: f64,
}

/// A multi-link (paper Fig. 13, eq 65).
#[derive(Debug, Clone, PartialEq)]
pub struct MultiLinkInput {
    /// Wheel centre and spin axis.
    pub upright: UprightHardpoints,
    /// Arms and links.
    pub members: MultiLinkMembers,
    /// Member carrying the spring's lower seat.
    pub spring_member: String,
    /// Spring upper seat on the chassis. Unit: m.
    pub spring_chassis: Point3<f64>,
    /// Spring lower seat on the member. Unit: m.
    pub spring_member_point: Point3<f64>,
    /// Spring rate and preload.
    pub spring: SpringInput,
    /// Anti-roll bar.
    pub bar: BarInput,
    /// Bushings at the chassis ends of members.
    pub bushings: Vec<BushingInput>,
    /// Tyre loaded radius. Unit: m.
    pub loaded_radius_m: f64,
}

/// The suspension of one axle.
#[derive(Debug, Clone, PartialEq)]
pub enum SuspensionInput {
    /// Double wishbone.
    DoubleWishbone(DoubleWishboneInput),
    /// Multi-link.
    MultiLink(MultiLinkInput),
}

impl SuspensionInput {
    /// The bushings of the axle (left side), in the order of the vehicle file.
    #[must_use]
    pub fn bushings(&self) -> &[BushingInput] {
        match self {
            SuspensionInput::DoubleWishbone(d) => &d.bushings,
            SuspensionInput::MultiLink(m) => &m.bushings,
        }
    }
}
