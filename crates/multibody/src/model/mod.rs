//! What the user describes: bodies, markers, the joint graph, drivers, forces.
//! A [`Model`] is built once with a [`ModelBuilder`] and is immutable after.

pub mod body;
pub mod handles;
pub mod marker;

use crate::force::{Force, ForceElement};
use crate::joint::{
    DrivenCoordinate, Driver, GearGeometry, GearPair, Joint, JointKind, MotionProfile,
};
use crate::math::{finite3, Rot, Vec3};
use crate::{MultibodyError, Result};
pub use body::Body;
use handles::{BodyId, DriverId, ForceId, JointId, MarkerId};
pub use marker::Marker;
use std::collections::HashMap;

/// Which element owns a block of constraint equations.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ConstraintOwner {
    /// A joint.
    Joint(JointId),
    /// A driver.
    Driver(DriverId),
}

/// A block of consecutive constraint equations of one joint or driver.
#[derive(Debug, Clone, Copy)]
pub struct ConstraintBlock {
    /// The owner.
    pub owner: ConstraintOwner,
    /// Index of its first equation in the global list.
    pub first_row: usize,
    /// Number of equations.
    pub rows: usize,
    /// Body i (moving) of the equations.
    pub body_i: BodyId,
    /// Body j (reference) of the equations.
    pub body_j: BodyId,
}

/// An immutable mechanism description.
#[derive(Debug, Clone)]
pub struct Model {
    bodies: Vec<Body>,
    markers: Vec<Marker>,
    joints: Vec<Joint>,
    drivers: Vec<Driver>,
    forces: Vec<Force>,
    gravity_w: Vec3,
    blocks: Vec<ConstraintBlock>,
    row_count: usize,
}

impl Model {
    /// The moving bodies.
    pub fn bodies(&self) -> &[Body] {
        &self.bodies
    }
    /// The markers.
    pub fn markers(&self) -> &[Marker] {
        &self.markers
    }
    /// The joints.
    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }
    /// The drivers.
    pub fn drivers(&self) -> &[Driver] {
        &self.drivers
    }
    /// The applied force elements.
    pub fn forces(&self) -> &[Force] {
        &self.forces
    }
    /// Gravity acceleration in the world [m/s^2].
    pub fn gravity(&self) -> Vec3 {
        self.gravity_w
    }
    /// A body (panics on the ground or a foreign handle; handles come from this model).
    pub fn body(&self, id: BodyId) -> &Body {
        &self.bodies[id.0]
    }
    /// A marker.
    pub fn marker(&self, id: MarkerId) -> &Marker {
        &self.markers[id.0]
    }
    /// A joint.
    pub fn joint(&self, id: JointId) -> &Joint {
        &self.joints[id.0]
    }
    /// A driver.
    pub fn driver(&self, id: DriverId) -> &Driver {
        &self.drivers[id.0]
    }
    /// The blocks of constraint equations, joints first then drivers.
    pub fn constraint_blocks(&self) -> &[ConstraintBlock] {
        &self.blocks
    }
    /// Total number of scalar constraint equations.
    pub fn equation_count(&self) -> usize {
        self.row_count
    }
    /// Number of velocity coordinates (6 per moving body).
    pub fn coordinate_count(&self) -> usize {
        6 * self.bodies.len()
    }
    /// The block of a joint.
    pub fn joint_block(&self, id: JointId) -> &ConstraintBlock {
        &self.blocks[id.0]
    }
    /// The block of a driver.
    pub fn driver_block(&self, id: DriverId) -> &ConstraintBlock {
        &self.blocks[self.joints.len() + id.0]
    }
    /// Name of a body or "ground".
    pub fn body_name(&self, id: BodyId) -> &str {
        id.moving()
            .map_or("ground", |k| self.bodies[k].name.as_str())
    }
    /// Name of the owner of a block.
    pub fn owner_name(&self, owner: ConstraintOwner) -> &str {
        match owner {
            ConstraintOwner::Joint(j) => &self.joints[j.0].name,
            ConstraintOwner::Driver(d) => &self.drivers[d.0].name,
        }
    }
    /// Description of equation `row` of a block.
    pub fn equation_description(&self, owner: ConstraintOwner, row: usize) -> &'static str {
        match owner {
            ConstraintOwner::Joint(j) => self.joints[j.0].kind.equations()[row],
            ConstraintOwner::Driver(_) => crate::joint::driver::EQUATIONS[0],
        }
    }
    /// Looks a body up by name ("ground" is the ground).
    pub fn body_by_name(&self, name: &str) -> Result<BodyId> {
        if name == "ground" {
            return Ok(BodyId::GROUND);
        }
        find_by_name(&self.bodies, |b| &b.name, name, "body").map(BodyId)
    }
    /// The handle of the joint at position `index` of [`Model::joints`].
    pub fn joint_by_index(&self, index: usize) -> JointId {
        assert!(
            index < self.joints.len(),
            "joint index {index} out of range"
        );
        JointId(index)
    }
    /// The handle of the body at position `index` of [`Model::bodies`].
    pub fn body_by_index(&self, index: usize) -> BodyId {
        assert!(index < self.bodies.len(), "body index {index} out of range");
        BodyId(index)
    }
    /// Looks a joint up by name.
    pub fn joint_by_name(&self, name: &str) -> Result<JointId> {
        find_by_name(&self.joints, |j| &j.name, name, "joint").map(JointId)
    }
    /// Looks a driver up by name.
    pub fn driver_by_name(&self, name: &str) -> Result<DriverId> {
        find_by_name(&self.drivers, |d| &d.name, name, "driver").map(DriverId)
    }
    /// Looks a marker up by name.
    pub fn marker_by_name(&self, name: &str) -> Result<MarkerId> {
        find_by_name(&self.markers, |m| &m.name, name, "marker").map(MarkerId)
    }
    /// Total mass of the moving bodies [kg].
    pub fn total_mass(&self) -> f64 {
        self.bodies.iter().map(|b| b.mass).sum()
    }
}

/// The index of the element called `name`, or an error naming the kind.
fn find_by_name<T>(
    items: &[T],
    name_of: impl Fn(&T) -> &String,
    name: &str,
    kind: &'static str,
) -> Result<usize> {
    items
        .iter()
        .position(|x| name_of(x) == name)
        .ok_or_else(|| MultibodyError::UnknownName {
            kind,
            name: name.into(),
        })
}

/// Builds a [`Model`] element by element, checking each as it comes.
#[derive(Debug, Default)]
pub struct ModelBuilder {
    bodies: Vec<Body>,
    markers: Vec<Marker>,
    joints: Vec<Joint>,
    drivers: Vec<Driver>,
    forces: Vec<Force>,
    gravity_w: Vec3,
    names: HashMap<(&'static str, String), usize>,
}

impl ModelBuilder {
    /// An empty model without gravity.
    pub fn new() -> Self {
        Self::default()
    }

    fn claim(&mut self, kind: &'static str, name: &str, index: usize) -> Result<()> {
        if name.trim().is_empty() {
            return Err(MultibodyError::InvalidParameter {
                element: kind,
                name: name.into(),
                parameter: "name",
                problem: "is empty".into(),
            });
        }
        if (kind == "body" && name == "ground")
            || self.names.contains_key(&(kind, name.to_string()))
        {
            return Err(MultibodyError::DuplicateName {
                kind,
                name: name.into(),
            });
        }
        self.names.insert((kind, name.to_string()), index);
        Ok(())
    }

    fn check_body(&self, id: BodyId) -> Result<()> {
        if id.is_ground() || id.0 < self.bodies.len() {
            Ok(())
        } else {
            Err(MultibodyError::InvalidHandle {
                kind: "body",
                index: id.0,
            })
        }
    }

    fn check_marker(&self, id: MarkerId) -> Result<&Marker> {
        self.markers.get(id.0).ok_or(MultibodyError::InvalidHandle {
            kind: "marker",
            index: id.0,
        })
    }

    /// Sets gravity [m/s^2] (world).
    pub fn gravity(&mut self, gravity_w: Vec3) -> &mut Self {
        self.gravity_w = gravity_w;
        self
    }

    /// The ground body.
    pub fn ground(&self) -> BodyId {
        BodyId::GROUND
    }

    /// Adds a rigid body.
    pub fn add_body(&mut self, body: Body) -> Result<BodyId> {
        body.validate()?;
        self.claim("body", &body.name.clone(), self.bodies.len())?;
        self.bodies.push(body);
        Ok(BodyId(self.bodies.len() - 1))
    }

    /// Adds a marker on `body` at `position_b` (from the centre of mass, body
    /// frame; world for the ground) with orientation `orientation_b` (marker -> body).
    pub fn add_marker(
        &mut self,
        name: &str,
        body: BodyId,
        position_b: Vec3,
        orientation_b: Rot,
    ) -> Result<MarkerId> {
        self.check_body(body)?;
        if !finite3(&position_b) || !orientation_b.coords.iter().all(|x| x.is_finite()) {
            return Err(MultibodyError::InvalidParameter {
                element: "marker",
                name: name.into(),
                parameter: "placement",
                problem: "has a non-finite component".into(),
            });
        }
        self.claim("marker", name, self.markers.len())?;
        self.markers.push(Marker {
            name: name.into(),
            body,
            position_b,
            orientation_b,
            matrix_b: orientation_b.to_rotation_matrix().into_inner(),
        });
        Ok(MarkerId(self.markers.len() - 1))
    }

    /// Adds a marker whose z axis is `axis_b` (body frame; normalised here).
    pub fn add_axis_marker(
        &mut self,
        name: &str,
        body: BodyId,
        position_b: Vec3,
        axis_b: Vec3,
    ) -> Result<MarkerId> {
        let n = axis_b.norm();
        if !(n.is_finite() && n > 1e-12) {
            return Err(MultibodyError::InvalidParameter {
                element: "marker",
                name: name.into(),
                parameter: "axis",
                problem: format!("must be a finite non-zero vector, got {axis_b:?}"),
            });
        }
        self.add_marker(
            name,
            body,
            position_b,
            crate::math::frame_from_z_axis(&(axis_b / n)),
        )
    }

    /// Adds a joint of a two-marker kind between marker i (moving) and marker j (reference).
    pub fn add_joint(
        &mut self,
        name: &str,
        kind: JointKind,
        marker_i: MarkerId,
        marker_j: MarkerId,
    ) -> Result<JointId> {
        if matches!(kind, JointKind::Gear(_)) {
            return Err(MultibodyError::InvalidParameter {
                element: "joint",
                name: name.into(),
                parameter: "kind",
                problem: "a gear pair is added with add_gear".into(),
            });
        }
        let bi = self.check_marker(marker_i)?.body;
        let bj = self.check_marker(marker_j)?.body;
        if bi == bj {
            return Err(MultibodyError::SelfJoint {
                joint: name.into(),
                body: self.name_of(bi),
            });
        }
        self.claim("joint", name, self.joints.len())?;
        self.joints.push(Joint {
            name: name.into(),
            kind,
            marker_i,
            marker_j,
        });
        Ok(JointId(self.joints.len() - 1))
    }

    fn name_of(&self, b: BodyId) -> String {
        b.moving()
            .map_or("ground".into(), |k| self.bodies[k].name.clone())
    }

    /// Ball joint.
    pub fn ball(&mut self, name: &str, marker_i: MarkerId, marker_j: MarkerId) -> Result<JointId> {
        self.add_joint(name, JointKind::Ball, marker_i, marker_j)
    }
    /// Revolute joint about the markers' z axes.
    pub fn revolute(
        &mut self,
        name: &str,
        marker_i: MarkerId,
        marker_j: MarkerId,
    ) -> Result<JointId> {
        self.add_joint(name, JointKind::Revolute, marker_i, marker_j)
    }
    /// Prismatic joint along the markers' z axes.
    pub fn prismatic(
        &mut self,
        name: &str,
        marker_i: MarkerId,
        marker_j: MarkerId,
    ) -> Result<JointId> {
        self.add_joint(name, JointKind::Prismatic, marker_i, marker_j)
    }

    /// Adds a gear pair. Gear 1 is body i of the joint (its reaction is ON gear 1 BY gear 2).
    pub fn add_gear(&mut self, name: &str, pair: GearPair) -> Result<JointId> {
        let bad = |problem: String| MultibodyError::InvalidParameter {
            element: "joint",
            name: name.into(),
            parameter: "gear geometry",
            problem,
        };
        let ca1 = self.check_marker(pair.carrier_axis_1)?.clone();
        let ca2 = self.check_marker(pair.carrier_axis_2)?.clone();
        let g1 = self.check_marker(pair.gear_1)?.clone();
        let g2 = self.check_marker(pair.gear_2)?.clone();
        if ca1.body != ca2.body {
            return Err(bad(format!(
                "both carrier axis markers must be on one body (got '{}' and '{}')",
                self.name_of(ca1.body),
                self.name_of(ca2.body)
            )));
        }
        if g1.body == g2.body {
            return Err(MultibodyError::SelfJoint {
                joint: name.into(),
                body: self.name_of(g1.body),
            });
        }
        if g1.body == ca1.body || g2.body == ca1.body {
            return Err(bad("a gear cannot be its own carrier".into()));
        }
        if !finite3(&pair.pitch_point_b) {
            return Err(bad("pitch point is not finite".into()));
        }
        let c = pair.pitch_point_b;
        let a1 = ca1.orientation_b * Vec3::z();
        let a2 = ca2.orientation_b * Vec3::z();
        let t1 = a1.cross(&(c - ca1.position_b));
        let t2 = a2.cross(&(c - ca2.position_b));
        let (r1, r2) = (t1.norm(), t2.norm());
        if !(r1 > 1e-12 && r2 > 1e-12) {
            return Err(bad(format!(
                "the pitch point lies on a gear axis (pitch radii {r1:.3e} m, {r2:.3e} m)"
            )));
        }
        let (t1, t2) = (t1 / r1, t2 / r2);
        let s = t1.dot(&t2);
        if (s.abs() - 1.0).abs() > 1e-9 {
            return Err(bad(format!(
                "the two gears' tangents at the pitch point are not parallel (cosine {s:.6}): the pitch point must lie in the plane of both axes"
            )));
        }
        let geometry = GearGeometry {
            pair,
            carrier: ca1.body,
            tangent_b: t1,
            radius_1: r1,
            radius_2: r2,
            sign: s.signum(),
        };
        self.claim("joint", name, self.joints.len())?;
        self.joints.push(Joint {
            name: name.into(),
            kind: JointKind::Gear(geometry),
            marker_i: pair.gear_1,
            marker_j: pair.gear_2,
        });
        Ok(JointId(self.joints.len() - 1))
    }

    /// Adds a driver prescribing a joint coordinate.
    pub fn add_driver(
        &mut self,
        name: &str,
        joint: JointId,
        coordinate: DrivenCoordinate,
        profile: MotionProfile,
    ) -> Result<DriverId> {
        let j = self
            .joints
            .get(joint.0)
            .ok_or(MultibodyError::InvalidHandle {
                kind: "joint",
                index: joint.0,
            })?;
        if !j.kind.drivable(coordinate) {
            return Err(MultibodyError::InvalidDriver {
                driver: name.into(),
                joint: j.name.clone(),
                kind: j.kind.label(),
                problem: match coordinate {
                    DrivenCoordinate::Rotation => {
                        "only revolute and cylindrical joints have a rotation coordinate"
                    }
                    DrivenCoordinate::Translation => {
                        "only prismatic and cylindrical joints have a translation coordinate"
                    }
                },
            });
        }
        if let MotionProfile::ConstantVelocity { initial, rate } = profile {
            if !(initial.is_finite() && rate.is_finite()) {
                return Err(MultibodyError::InvalidParameter {
                    element: "driver",
                    name: name.into(),
                    parameter: "motion",
                    problem: "is not finite".into(),
                });
            }
        }
        self.claim("driver", name, self.drivers.len())?;
        self.drivers.push(Driver {
            name: name.into(),
            joint,
            coordinate,
            profile,
        });
        Ok(DriverId(self.drivers.len() - 1))
    }

    /// Adds an applied force element.
    pub fn add_force(&mut self, name: &str, element: ForceElement) -> Result<ForceId> {
        match &element {
            ForceElement::PointForce { marker, .. } => {
                self.check_marker(*marker)?;
            }
            ForceElement::BodyTorque { body, .. } => self.check_body(*body)?,
            ForceElement::TorqueBetween { body_i, body_j, .. } => {
                self.check_body(*body_i)?;
                self.check_body(*body_j)?;
            }
            ForceElement::SpringDamper {
                marker_i,
                marker_j,
                stiffness,
                damping,
                free_length,
            } => {
                self.check_marker(*marker_i)?;
                self.check_marker(*marker_j)?;
                for (p, v) in [
                    ("stiffness", stiffness),
                    ("damping", damping),
                    ("free length", free_length),
                ] {
                    if !v.is_finite() || *v < 0.0 {
                        return Err(MultibodyError::InvalidParameter {
                            element: "force",
                            name: name.into(),
                            parameter: p,
                            problem: format!("must be finite and non-negative, got {v}"),
                        });
                    }
                }
            }
        }
        self.claim("force", name, self.forces.len())?;
        self.forces.push(Force {
            name: name.into(),
            element,
        });
        Ok(ForceId(self.forces.len() - 1))
    }

    /// Finishes the model: lays out the constraint equations.
    pub fn build(self) -> Result<Model> {
        if !finite3(&self.gravity_w) {
            return Err(MultibodyError::InvalidParameter {
                element: "model",
                name: "gravity".into(),
                parameter: "gravity",
                problem: "is not finite".into(),
            });
        }
        let mut blocks = Vec::with_capacity(self.joints.len() + self.drivers.len());
        let mut row = 0;
        for (k, j) in self.joints.iter().enumerate() {
            let n = j.kind.equation_count();
            blocks.push(ConstraintBlock {
                owner: ConstraintOwner::Joint(JointId(k)),
                first_row: row,
                rows: n,
                body_i: self.markers[j.marker_i.0].body,
                body_j: self.markers[j.marker_j.0].body,
            });
            row += n;
        }
        for (k, d) in self.drivers.iter().enumerate() {
            let j = &self.joints[d.joint.0];
            blocks.push(ConstraintBlock {
                owner: ConstraintOwner::Driver(DriverId(k)),
                first_row: row,
                rows: 1,
                body_i: self.markers[j.marker_i.0].body,
                body_j: self.markers[j.marker_j.0].body,
            });
            row += 1;
        }
        Ok(Model {
            bodies: self.bodies,
            markers: self.markers,
            joints: self.joints,
            drivers: self.drivers,
            forces: self.forces,
            gravity_w: self.gravity_w,
            blocks,
            row_count: row,
        })
    }
}
