//! The mechanical model: rigid bodies, the elastic elements between them and the chassis, the
//! ideal joints, and the state (pose of every body).
//!
//! Every body has six degrees of freedom: the translation of its reference point and its
//! orientation, updated multiplicatively (`R <- exp([dxi]x) R`, [`crate::so3`]). Points are given
//! by their design position; a body point moves as `p = c0 + t + R (p0 - c0)`, with `c0` the
//! body's design reference point and `t` its translation. The chassis is fixed.

use kandc_bushing::{Bushing6, Direction};
use kandc_kinematics::geometry::any_perpendicular;
use nalgebra::{Point3, Rotation3, Unit, Vector3};

/// What a point or a direction is fixed to: the (fixed) chassis or a moving body (an index
/// into [`Model::bodies`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Attachment {
    /// The chassis (fixed: the K&C rig holds the body).
    Chassis,
    /// A moving rigid body.
    Body(usize),
}

/// A point fixed to a body or to the chassis, by its design position.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Anchor {
    /// What the point moves with.
    pub on: Attachment,
    /// Design position. Unit: m, axle frame.
    pub design: Point3<f64>,
}

impl Anchor {
    /// A point on the chassis.
    #[must_use]
    pub fn chassis(p: Point3<f64>) -> Self {
        Self {
            on: Attachment::Chassis,
            design: p,
        }
    }

    /// A point on body `body`.
    #[must_use]
    pub fn body(body: usize, p: Point3<f64>) -> Self {
        Self {
            on: Attachment::Body(body),
            design: p,
        }
    }
}

/// A rigid body (arm, link, knuckle): a name and its design reference point.
#[derive(Debug, Clone, PartialEq)]
pub struct Body {
    /// Name, e.g. `knuckle`, `lca`.
    pub name: String,
    /// Design position of the reference point about which moments are taken. Unit: m.
    pub reference: Point3<f64>,
}

/// A 6-DOF bushing between the chassis (outer sleeve) and a body (inner sleeve), paper eqs
/// 42-44 and 57-59: a [`kandc_bushing::Bushing6`] (local diagonal stiffness, orientation from
/// [`kandc_bushing::bush_frame_from_axis`], optional tables) mounted on a body, with a scale
/// factor per direction and a static preload.
///
/// The deflection is the body's motion at the bush centre, in the bush frame: translation
/// `d_l = R_b^T (p - p0)` and rotation `theta_l = R_b^T log(R)` (the rotation vector of the
/// body's rotation from design; the chassis does not rotate), `R_b` the element's orientation
/// (bush frame to global). The elastic potential is `U = sum_k k_k x_k^2 / 2 + w0 . x` with
/// `x = [d_l; theta_l]`, so the wrench the body exerts on the chassis through the bush (bush
/// frame) is `e = dU/dx = K x + w0`: at the design position it is the static preload `w0`
/// ([`Bushing::preload`]). The paper's linear law `F = K_g Q_g` with `K_g = R^T K_l R` (eq
/// 43-44, the paper's `R` global to local, i.e. `R_b^T`) is the small-angle form; the
/// rotation-vector potential is its conservative finite-rotation extension (so that the
/// tangent stiffness is symmetric at equilibrium).
#[derive(Debug, Clone, PartialEq)]
pub struct Bushing {
    /// Name (unique in the model), e.g. `lca_front`.
    pub name: String,
    /// The body carrying the inner sleeve.
    pub body: usize,
    /// Design position of the bush centre. Unit: m.
    pub at: Point3<f64>,
    /// The element at scale 1: local stiffness `[x, y, z, rx, ry, rz]` (N/m, N m/rad) as the
    /// vehicle gives it, the orientation (bush frame to global: column 0 is the bush axis), and
    /// optional non-linear force-deflection tables. Where a direction has a table, its elastic
    /// force is `scale * f(q)` and its rate `scale * f'(q)` instead of `k q` and `k` (each
    /// direction's force depends on its own deflection only, so the element stays
    /// conservative).
    pub element: Bushing6,
    /// Scale factor per direction applied to the element's forces (1 for the design bushing).
    pub scale: [f64; 6],
    /// The wrench `[force; moment]` the body exerts on the chassis through the bush at the
    /// design position (static preload), bush frame. Unit: N, N m.
    pub preload: [f64; 6],
}

impl Bushing {
    /// A bushing on `body` at `at` with the unscaled, unloaded `element`.
    #[must_use]
    pub fn new(name: &str, body: usize, at: Point3<f64>, element: Bushing6) -> Self {
        Self {
            name: name.to_owned(),
            body,
            at,
            element,
            scale: [1.0; 6],
            preload: [0.0; 6],
        }
    }

    /// Elastic force (N or N m, without preload) and rate of direction `i` at deflection `q`:
    /// the element's, times the scale factor.
    #[must_use]
    pub fn force_and_rate(&self, i: usize, q: f64) -> (f64, f64) {
        let (f, k) = self.element.generalised_force(Direction::ALL[i], q);
        (self.scale[i] * f, self.scale[i] * k)
    }

    /// The local rates at the design position (zero deflection): `stiffness * scale`, or the
    /// tables' slopes at zero times the scale.
    #[must_use]
    pub fn design_rates(&self) -> [f64; 6] {
        std::array::from_fn(|i| self.force_and_rate(i, 0.0).1)
    }

    /// Orientation of the bush frame, local to global (the element's).
    #[must_use]
    pub fn frame(&self) -> &Rotation3<f64> {
        &self.element.orientation
    }
}

/// A coil spring between two anchors, acting along the line joining them, with a preload
/// (paper eqs 51-52 and 63-64: `L' + dL - L = 0`, `dL = force / k`).
///
/// Force, compression positive: `F = preload + rate (L0 - L)`, `L0` the design length.
/// Potential `U = -preload (L - L0) + rate (L - L0)^2 / 2`; with the preload, the line's
/// rotation gives the geometric stiffness `-F/L (I - u u^T)`.
#[derive(Debug, Clone, PartialEq)]
pub struct Spring {
    /// Name, e.g. `spring`.
    pub name: String,
    /// Upper seat (usually on the chassis).
    pub a: Anchor,
    /// Lower seat (on an arm or link).
    pub b: Anchor,
    /// Rate along the line. Unit: N/m.
    pub rate_n_per_m: f64,
    /// Force at the design length, compression positive. Unit: N.
    pub preload_n: f64,
}

/// An anti-roll bar coupling the left and right sides through vertical drop links: the force
/// in each drop link is `rate (z_left - z_right)` of the attachment points (vehicle file,
/// `[front.anti_roll_bar]`), i.e. the potential `U = rate (dz_l - dz_r)^2 / 2` of their
/// vertical displacements from design. It pushes the higher side down and the lower side up.
#[derive(Debug, Clone, PartialEq)]
pub struct AntiRollBar {
    /// Left drop-link attachment point.
    pub left: Anchor,
    /// Right drop-link attachment point.
    pub right: Anchor,
    /// Rate at the drop links. Unit: N/m.
    pub rate_n_per_m: f64,
}

/// An ideal joint or prescribed motion, enforced with Lagrange multipliers.
#[derive(Debug, Clone, PartialEq)]
pub enum Constraint {
    /// Two points coincide (a spherical joint; 3 equations).
    Coincident {
        /// First point (must be on a body).
        a: Anchor,
        /// Second point (a body or the chassis).
        b: Anchor,
    },
    /// Two points stay at their design distance (a link with ball joints at both ends, e.g. a
    /// tie rod; paper eq 53: `L'_JH - L_JH = 0`; 1 equation).
    Distance {
        /// First point.
        a: Anchor,
        /// Second point.
        b: Anchor,
    },
    /// Two body-fixed directions keep their design dot product (1 equation); revolute,
    /// universal and rigid joints are built from these and [`Constraint::Coincident`].
    Perpendicular {
        /// First direction: what it is fixed to, and its design value.
        a: (Attachment, Vector3<f64>),
        /// Second direction.
        b: (Attachment, Vector3<f64>),
    },
    /// Vertical support of the K&C rig: the displacement of a body point along `direction`
    /// equals `offset` (1 equation; the multiplier is the support force).
    Support {
        /// The supported point.
        point: Anchor,
        /// Unit direction of the support.
        direction: Unit<Vector3<f64>>,
        /// Prescribed displacement from design along `direction`. Unit: m.
        offset_m: f64,
    },
}

impl Constraint {
    /// Number of scalar equations.
    #[must_use]
    pub fn rows(&self) -> usize {
        match self {
            Constraint::Coincident { .. } => 3,
            _ => 1,
        }
    }
}

/// A dead load (fixed in direction and magnitude) on a body: a force at a body point and a
/// moment. Unit: N, N m; global axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Load {
    /// Body loaded.
    pub body: usize,
    /// Design position of the point of application of `force`.
    pub at: Point3<f64>,
    /// Force. Unit: N.
    pub force: Vector3<f64>,
    /// Moment (a free couple). Unit: N m.
    pub moment: Vector3<f64>,
}

/// A complete static model: bodies, elements, constraints.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Model {
    /// Moving rigid bodies.
    pub bodies: Vec<Body>,
    /// Bushings to the chassis.
    pub bushings: Vec<Bushing>,
    /// Coil springs.
    pub springs: Vec<Spring>,
    /// Anti-roll bars.
    pub bars: Vec<AntiRollBar>,
    /// Ideal joints and supports.
    pub constraints: Vec<Constraint>,
    /// Length scale for moment residuals and rotation steps. Unit: m.
    pub length_scale_m: f64,
}

impl Model {
    /// Number of generalised coordinates (6 per body).
    #[must_use]
    pub fn n_dof(&self) -> usize {
        6 * self.bodies.len()
    }

    /// Number of scalar constraint equations.
    #[must_use]
    pub fn n_constraints(&self) -> usize {
        self.constraints.iter().map(Constraint::rows).sum()
    }

    /// Add a body and return its index.
    pub fn add_body(&mut self, name: &str, reference: Point3<f64>) -> usize {
        self.bodies.push(Body {
            name: name.to_owned(),
            reference,
        });
        self.bodies.len() - 1
    }

    /// A spherical joint (3 equations).
    pub fn add_spherical(&mut self, a: Anchor, b: Anchor) {
        self.constraints.push(Constraint::Coincident { a, b });
    }

    /// A revolute joint about `axis` through the design point of `a` (5 equations): the points
    /// coincide and two directions of `b` normal to the axis stay normal to `a`'s axis.
    pub fn add_revolute(&mut self, a: Anchor, b: Anchor, axis: &Vector3<f64>) {
        let u = axis.normalize();
        let v = any_perpendicular(&u);
        let w = u.cross(&v);
        self.constraints.push(Constraint::Coincident { a, b });
        self.constraints.push(Constraint::Perpendicular {
            a: (a.on, u),
            b: (b.on, v),
        });
        self.constraints.push(Constraint::Perpendicular {
            a: (a.on, u),
            b: (b.on, w),
        });
    }

    /// A universal (Hooke) joint with cross axes `axis_a` on `a` and `axis_b` on `b`, normal to
    /// each other (4 equations).
    pub fn add_universal(
        &mut self,
        a: Anchor,
        b: Anchor,
        axis_a: &Vector3<f64>,
        axis_b: &Vector3<f64>,
    ) {
        self.constraints.push(Constraint::Coincident { a, b });
        self.constraints.push(Constraint::Perpendicular {
            a: (a.on, axis_a.normalize()),
            b: (b.on, axis_b.normalize()),
        });
    }

    /// A rigid joint (6 equations): the points coincide and the relative orientation is locked
    /// by three dot-product conditions on the axes (`e1.e2`, `e2.e3`, `e3.e1` stay zero).
    pub fn add_rigid(&mut self, a: Anchor, b: Anchor) {
        let e = [Vector3::x(), Vector3::y(), Vector3::z()];
        self.constraints.push(Constraint::Coincident { a, b });
        for i in 0..3 {
            self.constraints.push(Constraint::Perpendicular {
                a: (a.on, e[i]),
                b: (b.on, e[(i + 1) % 3]),
            });
        }
    }

    /// Index of the bushing called `name`.
    #[must_use]
    pub fn bushing_index(&self, name: &str) -> Option<usize> {
        self.bushings.iter().position(|b| b.name == name)
    }
}

/// The pose of every body relative to design: translation of the reference point and rotation.
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    /// Translation of each body's reference point from design. Unit: m.
    pub translation: Vec<Vector3<f64>>,
    /// Rotation of each body from design (local to global; identity at design).
    pub rotation: Vec<Rotation3<f64>>,
}

impl State {
    /// The design state of `model` (every body at its design pose).
    #[must_use]
    pub fn design(model: &Model) -> Self {
        Self {
            translation: vec![Vector3::zeros(); model.bodies.len()],
            rotation: vec![Rotation3::identity(); model.bodies.len()],
        }
    }

    /// Current position of an anchor.
    #[must_use]
    pub fn position(&self, model: &Model, anchor: &Anchor) -> Point3<f64> {
        match anchor.on {
            Attachment::Chassis => anchor.design,
            Attachment::Body(b) => {
                let c0 = model.bodies[b].reference;
                c0 + self.translation[b] + self.rotation[b] * (anchor.design - c0)
            }
        }
    }

    /// Current lever arm `a = R (p0 - c0)` of an anchor from its body's reference point (zero
    /// on the chassis).
    #[must_use]
    pub fn lever(&self, model: &Model, anchor: &Anchor) -> Vector3<f64> {
        match anchor.on {
            Attachment::Chassis => Vector3::zeros(),
            Attachment::Body(b) => self.rotation[b] * (anchor.design - model.bodies[b].reference),
        }
    }

    /// Current direction of a body-fixed vector given at design.
    #[must_use]
    pub fn direction(&self, on: Attachment, design: &Vector3<f64>) -> Vector3<f64> {
        match on {
            Attachment::Chassis => *design,
            Attachment::Body(b) => self.rotation[b] * design,
        }
    }

    /// Apply a Newton step `[dt; dxi]` per body: `t += dt`, `R <- exp([dxi]x) R`.
    pub fn apply_step(&mut self, step: &[f64]) {
        for (b, (t, r)) in self
            .translation
            .iter_mut()
            .zip(self.rotation.iter_mut())
            .enumerate()
        {
            let s = &step[6 * b..6 * b + 6];
            *t += Vector3::new(s[0], s[1], s[2]);
            *r = crate::so3::exp(&Vector3::new(s[3], s[4], s[5])) * *r;
            // Re-orthonormalise against round-off drift over many steps.
            r.renormalize();
        }
    }
}
