//! What the user describes: bodies, markers, the joint graph, drivers, forces.
//! A [`Model`] is built once with a [`ModelBuilder`] and is immutable after.

pub mod body;
mod builder;
pub(crate) mod frames;
pub mod handles;
pub mod marker;
mod states;

use crate::error::{MultibodyError, Result};
use crate::force::Force;
use crate::ids::{BodyId, DriverId, ForceId, FrictionId, JointId, MarkerId, ModelTag};
use crate::joint::constraint::{Coordinate, DynConstraint, Equation};
use crate::joint::MotionProfile;
use crate::math::Vec3;
pub use body::Body;
pub use builder::ModelBuilder;
pub use marker::Marker;
use std::ops::Range;
use std::sync::Arc;

/// Which element owns a block of constraint equations.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ConstraintOwner {
    /// A joint.
    Joint(JointId),
    /// A driver.
    Driver(DriverId),
}

/// The most markers one constraint may read.
pub const MAX_CONSTRAINT_MARKERS: usize = 8;
/// The most bodies one constraint's equations may involve.
pub const MAX_CONSTRAINT_BODIES: usize = 6;

/// A block of consecutive constraint equations of one joint or driver, and
/// where its data sit in the model's and the solver's flat arrays.
#[derive(Debug, Clone)]
pub struct ConstraintBlock {
    /// The owner.
    pub owner: ConstraintOwner,
    /// The constraint.
    pub constraint: Arc<dyn DynConstraint>,
    /// Index of its first equation in the global list.
    pub first_row: usize,
    /// Number of equations.
    pub rows: usize,
    /// Its bodies, in [`Model::block_bodies`].
    pub bodies: Range<usize>,
    /// Its markers, in [`Model::block_markers`].
    pub markers: Range<usize>,
    /// Whether its markers need their axes.
    pub axes: bool,
    /// Its first Jacobian block (`rows x bodies` blocks, row-major).
    pub jac_offset: usize,
    /// Its parameters, in [`Model::parameter_values`].
    pub params: Range<usize>,
    /// The constraint's own memory, in the state's memory.
    pub memory: Range<usize>,
    /// One [`crate::math::AngleTrack`] per coordinate (its unwrapped value,
    /// rate and time), in the state's memory.
    pub coordinate_memory: Range<usize>,
    /// Per body of the block, [`Model::report_marker`]: found once when the
    /// model is built, as it depends on the model alone (outputs read it
    /// for every joint at every step).
    pub report_markers: [Option<usize>; MAX_CONSTRAINT_BODIES],
}

/// A joint of the model.
#[derive(Debug, Clone)]
pub struct Joint {
    /// Unique name.
    pub name: String,
    /// The constraint.
    pub constraint: Arc<dyn DynConstraint>,
}

impl Joint {
    /// The kind's name ("revolute", "gear", ...).
    pub fn kind(&self) -> &'static str {
        self.constraint.kind()
    }
    /// The markers it reads.
    pub fn markers(&self) -> &[MarkerId] {
        self.constraint.markers()
    }
    /// Its bodies; the reaction of a two-body joint is ON body 0 BY body 1.
    pub fn bodies(&self) -> &[BodyId] {
        self.constraint.bodies()
    }
    /// Its coordinates.
    pub fn coordinates(&self) -> &[Coordinate] {
        self.constraint.coordinates()
    }
    /// Its equations.
    pub fn equations(&self) -> &[Equation] {
        self.constraint.equations()
    }
    /// The index of the coordinate called `name`.
    pub fn coordinate_index(&self, name: &str) -> Option<usize> {
        self.coordinates().iter().position(|c| c.name == name)
    }
}

/// A driver of the model.
#[derive(Debug, Clone)]
pub struct DriverInfo {
    /// Unique name.
    pub name: String,
    /// The driven joint.
    pub joint: JointId,
    /// The index of the driven coordinate among the joint's.
    pub coordinate: usize,
    /// The prescribed motion.
    pub profile: MotionProfile,
}

/// A friction element of the model.
#[derive(Debug, Clone)]
pub struct FrictionInfo {
    /// Unique name.
    pub name: String,
    /// The joint whose reaction loads it.
    pub joint: JointId,
    /// Its law and geometry.
    pub friction: crate::friction::JointFriction,
}

/// An immutable mechanism description.
#[derive(Debug, Clone)]
pub struct Model {
    pub(crate) tag: ModelTag,
    pub(crate) name: String,
    pub(crate) bodies: Vec<Body>,
    pub(crate) markers: Vec<Marker>,
    pub(crate) joints: Vec<Joint>,
    pub(crate) drivers: Vec<DriverInfo>,
    pub(crate) forces: Vec<Force>,
    pub(crate) force_params: Vec<f64>,
    pub(crate) frictions: Vec<FrictionInfo>,
    pub(crate) gravity_w: Vec3,
    pub(crate) blocks: Vec<ConstraintBlock>,
    pub(crate) block_bodies: Vec<BodyId>,
    pub(crate) block_markers: Vec<MarkerId>,
    pub(crate) parameter_values: Vec<f64>,
    pub(crate) memory_len: usize,
    pub(crate) row_count: usize,
    pub(crate) jac_len: usize,
    pub(crate) length_scale: f64,
}

/// `index` into the `len` objects of `kind` of the model `model` (tagged
/// `own`), checked the same way by the model and by its builder: a handle
/// of another model, or one past the end, is an error.
fn checked_index(
    model: &str,
    own: ModelTag,
    kind: &'static str,
    tag: ModelTag,
    index: usize,
    len: usize,
) -> Result<usize> {
    if tag != own {
        Err(MultibodyError::ForeignObject {
            kind,
            what: format!("handle {index}"),
            model: model.into(),
        })
    } else if index >= len {
        Err(MultibodyError::InvalidHandle {
            kind,
            index,
            model: model.into(),
        })
    } else {
        Ok(index)
    }
}

impl Model {
    /// The model's name (used in error messages).
    pub fn name(&self) -> &str {
        &self.name
    }
    /// The model's identity, shared by its handles, states and workspaces.
    pub fn tag(&self) -> ModelTag {
        self.tag
    }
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
    pub fn drivers(&self) -> &[DriverInfo] {
        &self.drivers
    }
    /// The applied force elements.
    pub fn forces(&self) -> &[Force] {
        &self.forces
    }
    /// The friction elements.
    pub fn frictions(&self) -> &[FrictionInfo] {
        &self.frictions
    }
    /// The friction element on `joint`, if any.
    pub fn friction_of(&self, joint: JointId) -> Option<FrictionId> {
        self.frictions
            .iter()
            .position(|f| f.joint == joint)
            .map(|k| FrictionId::new(self.tag, k))
    }
    /// A friction element.
    pub fn friction(&self, id: FrictionId) -> Result<&FrictionInfo> {
        let k = self.check(FrictionId::KIND, id.model, id.index(), self.frictions.len())?;
        Ok(&self.frictions[k])
    }
    /// Gravity acceleration in the world [m/s^2].
    pub fn gravity_w(&self) -> Vec3 {
        self.gravity_w
    }
    /// The mechanism's characteristic length L, in the model's unit of
    /// length: the largest distance of a marker from its body's centre of
    /// mass (or of a body from the others' centroid, or 1 if all are zero).
    /// It is fixed when the model is built, so adding a marker with a longer
    /// arm changes it. `LengthTolerance::Relative` tolerances are fractions
    /// of it, so that results do not depend on the unit of length;
    /// `LengthTolerance::Absolute` ones are lengths and do not depend on it.
    pub fn length_scale(&self) -> f64 {
        self.length_scale
    }

    fn check(&self, kind: &'static str, tag: ModelTag, index: usize, len: usize) -> Result<usize> {
        checked_index(&self.name, self.tag, kind, tag, index, len)
    }

    /// The index of a moving body, `None` for the ground; an error for a foreign handle.
    pub fn body_index(&self, id: BodyId) -> Result<Option<usize>> {
        if id.is_ground() {
            return Ok(None);
        }
        self.check(BodyId::KIND, id.model, id.index(), self.bodies.len())
            .map(Some)
    }
    /// A moving body (an error for the ground or a foreign handle).
    pub fn body(&self, id: BodyId) -> Result<&Body> {
        match self.body_index(id)? {
            Some(k) => Ok(&self.bodies[k]),
            None => Err(MultibodyError::InvalidParameter {
                element: "body",
                name: "ground".into(),
                parameter: "handle",
                problem: "is the ground, which has no mass properties".into(),
            }),
        }
    }
    /// A marker.
    pub fn marker(&self, id: MarkerId) -> Result<&Marker> {
        let k = self.check(MarkerId::KIND, id.model, id.index(), self.markers.len())?;
        Ok(&self.markers[k])
    }
    /// A joint.
    pub fn joint(&self, id: JointId) -> Result<&Joint> {
        let k = self.check(JointId::KIND, id.model, id.index(), self.joints.len())?;
        Ok(&self.joints[k])
    }
    /// A driver.
    pub fn driver(&self, id: DriverId) -> Result<&DriverInfo> {
        let k = self.check(DriverId::KIND, id.model, id.index(), self.drivers.len())?;
        Ok(&self.drivers[k])
    }
    /// A force element.
    pub fn force(&self, id: ForceId) -> Result<&Force> {
        let k = self.check(ForceId::KIND, id.model, id.index(), self.forces.len())?;
        Ok(&self.forces[k])
    }
    /// The blocks of constraint equations, joints first then drivers.
    pub fn constraint_blocks(&self) -> &[ConstraintBlock] {
        &self.blocks
    }
    /// The bodies of a block.
    pub fn block_bodies(&self, block: &ConstraintBlock) -> &[BodyId] {
        &self.block_bodies[block.bodies.clone()]
    }
    /// The markers of a block.
    pub fn block_markers(&self, block: &ConstraintBlock) -> &[MarkerId] {
        &self.block_markers[block.markers.clone()]
    }
    /// The marker (index among the block's markers) at whose origin the
    /// reaction on the block's body `t` is reported, if any (else the
    /// body's centre of mass).
    pub fn report_marker(&self, block: &ConstraintBlock, t: usize) -> Option<usize> {
        block.report_markers.get(t).copied().flatten()
    }
    /// The values of every force law's parameters, force by force.
    pub fn force_parameter_values(&self) -> &[f64] {
        &self.force_params
    }
    /// The values of every constraint's parameters, block by block.
    pub fn parameter_values(&self) -> &[f64] {
        &self.parameter_values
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
    pub fn joint_block(&self, id: JointId) -> Result<&ConstraintBlock> {
        let k = self.check(JointId::KIND, id.model, id.index(), self.joints.len())?;
        Ok(&self.blocks[k])
    }
    /// The block of a driver.
    pub fn driver_block(&self, id: DriverId) -> Result<&ConstraintBlock> {
        let k = self.check(DriverId::KIND, id.model, id.index(), self.drivers.len())?;
        Ok(&self.blocks[self.joints.len() + k])
    }
    /// The block that owns equation `row` (binary search; error paths and
    /// outputs). `row` must be below [`Model::equation_count`].
    pub(crate) fn block_of_row(&self, row: usize) -> &ConstraintBlock {
        let k = self.blocks.partition_point(|b| b.first_row + b.rows <= row);
        &self.blocks[k]
    }
    /// Name of a body or "ground" (or "unknown body" for a foreign handle).
    pub fn body_name(&self, id: BodyId) -> &str {
        match self.body_index(id) {
            Ok(Some(k)) => &self.bodies[k].name,
            Ok(None) => "ground",
            Err(_) => "unknown body",
        }
    }
    /// Name of the owner of a block ("unknown joint" or "unknown driver"
    /// for a handle of another model or out of range).
    pub fn owner_name(&self, owner: ConstraintOwner) -> &str {
        match owner {
            ConstraintOwner::Joint(j) => self.joint(j).map_or("unknown joint", |j| &j.name),
            ConstraintOwner::Driver(d) => self.driver(d).map_or("unknown driver", |d| &d.name),
        }
    }
    /// Looks a body up by name ("ground" is the ground).
    pub fn body_by_name(&self, name: &str) -> Result<BodyId> {
        if name == "ground" {
            return Ok(BodyId::GROUND);
        }
        find_by_name(&self.bodies, |b| &b.name, name, "body").map(|k| BodyId::new(self.tag, k))
    }
    /// The handle of the joint at position `index` of [`Model::joints`].
    pub fn joint_by_index(&self, index: usize) -> Result<JointId> {
        self.check(JointId::KIND, self.tag, index, self.joints.len())
            .map(|k| JointId::new(self.tag, k))
    }
    /// The handle of the body at position `index` of [`Model::bodies`].
    pub fn body_by_index(&self, index: usize) -> Result<BodyId> {
        self.check(BodyId::KIND, self.tag, index, self.bodies.len())
            .map(|k| BodyId::new(self.tag, k))
    }
    /// The handle of the driver at position `index` of [`Model::drivers`].
    pub fn driver_by_index(&self, index: usize) -> Result<DriverId> {
        self.check(DriverId::KIND, self.tag, index, self.drivers.len())
            .map(|k| DriverId::new(self.tag, k))
    }
    /// Every joint handle, in model order.
    pub fn joint_ids(&self) -> impl Iterator<Item = JointId> + '_ {
        (0..self.joints.len()).map(|k| JointId::new(self.tag, k))
    }
    /// Every body handle, in model order.
    pub fn body_ids(&self) -> impl Iterator<Item = BodyId> + '_ {
        (0..self.bodies.len()).map(|k| BodyId::new(self.tag, k))
    }
    /// Every driver handle, in model order.
    pub fn driver_ids(&self) -> impl Iterator<Item = DriverId> + '_ {
        (0..self.drivers.len()).map(|k| DriverId::new(self.tag, k))
    }
    /// Looks a joint up by name.
    pub fn joint_by_name(&self, name: &str) -> Result<JointId> {
        find_by_name(&self.joints, |j| &j.name, name, "joint").map(|k| JointId::new(self.tag, k))
    }
    /// Looks a driver up by name.
    pub fn driver_by_name(&self, name: &str) -> Result<DriverId> {
        find_by_name(&self.drivers, |d| &d.name, name, "driver").map(|k| DriverId::new(self.tag, k))
    }
    /// Looks a marker up by name.
    pub fn marker_by_name(&self, name: &str) -> Result<MarkerId> {
        find_by_name(&self.markers, |m| &m.name, name, "marker").map(|k| MarkerId::new(self.tag, k))
    }
    /// Total mass of the moving bodies [kg].
    pub fn total_mass(&self) -> f64 {
        self.bodies.iter().map(|b| b.mass).sum()
    }
    /// The equation `row` (global index, below [`Model::equation_count`]) as a
    /// reference for messages.
    pub(crate) fn equation_ref(&self, row: usize, value: f64) -> crate::error::EquationRef {
        let block = self.block_of_row(row);
        let local = row - block.first_row;
        crate::error::EquationRef {
            element: self.owner_name(block.owner).to_string(),
            row: local,
            description: block.constraint.equations()[local].description,
            value,
        }
    }
    /// What unknown `index` of the KKT system is: a body coordinate or an
    /// equation, named (for solver messages).
    pub fn unknown_name(&self, index: usize) -> String {
        let n = self.coordinate_count();
        if index < n {
            const PARTS: [&str; 6] = ["vx", "vy", "vz", "wx", "wy", "wz"];
            format!(
                "coordinate {} of body '{}'",
                PARTS[index % 6],
                self.bodies[index / 6].name
            )
        } else if index - n < self.row_count {
            let e = self.equation_ref(index - n, 0.0);
            format!("equation {}[{}] ({})", e.element, e.row, e.description)
        } else {
            format!("unknown {index}")
        }
    }
}

/// The index of the element called `name`, or an error naming the kind.
pub(crate) fn find_by_name<T>(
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
