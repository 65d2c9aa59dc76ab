//! The model builder: adds and checks elements one by one, then lays out
//! the constraint equations.

use super::{
    Body, ConstraintBlock, ConstraintOwner, DriverInfo, FrictionInfo, Joint, Marker, Model,
    MAX_CONSTRAINT_BODIES, MAX_CONSTRAINT_MARKERS,
};
use crate::error::{MultibodyError, Result};
use crate::force::{DynForceLaw, Force, ForceElement};
use crate::ids::{BodyId, DriverId, ForceId, FrictionId, JointId, MarkerId, ModelTag};
use crate::joint::constraint::{Constraint, DynConstraint};
use crate::joint::coupler::{CoupledCoordinate, Coupler, CouplerTerm, MAX_TERMS};
use crate::joint::driver::{DrivenCoordinate, Driver, MotionProfile};
use crate::joint::gear::{Gear, GearPair};
use crate::joint::{JointKind, MarkerPair};

/// One [`ModelBuilder`] method per built-in joint kind (`b.revolute(..)`), from
/// [`crate::builtin_joint_kinds!`].
macro_rules! joint_methods {
    ($($variant:ident $module:ident $doc:literal),+) => {
        $(
            #[doc = concat!("Adds a joint between marker i (on body i) and marker j. ", $doc)]
            pub fn $module(
                &mut self,
                name: &str,
                marker_i: MarkerId,
                marker_j: MarkerId,
            ) -> Result<JointId> {
                self.add_joint(name, JointKind::$variant, marker_i, marker_j)
            }
        )+
    };
}
use crate::math::{finite3, AngleTrack, Rot, Vec3};
use std::collections::HashMap;
use std::sync::Arc;

/// Builds a [`Model`] element by element, checking each as it comes.
#[derive(Debug)]
pub struct ModelBuilder {
    tag: ModelTag,
    name: String,
    bodies: Vec<Body>,
    markers: Vec<Marker>,
    joints: Vec<Joint>,
    drivers: Vec<(DriverInfo, Arc<dyn DynConstraint>)>,
    forces: Vec<Force>,
    force_params: Vec<f64>,
    frictions: Vec<FrictionInfo>,
    gravity_w: Vec3,
    names: HashMap<(&'static str, String), usize>,
}

impl Default for ModelBuilder {
    fn default() -> Self {
        Self::new()
    }
}

impl ModelBuilder {
    /// An empty model called "model", without gravity.
    pub fn new() -> Self {
        Self::named("model")
    }

    /// An empty model with a name (used in error messages), without gravity.
    pub fn named(name: &str) -> Self {
        ModelBuilder {
            tag: ModelTag::fresh(),
            name: name.to_string(),
            bodies: Vec::new(),
            markers: Vec::new(),
            joints: Vec::new(),
            drivers: Vec::new(),
            forces: Vec::new(),
            force_params: Vec::new(),
            frictions: Vec::new(),
            gravity_w: Vec3::zeros(),
            // Room for a model of some tens of elements without rehashing.
            names: HashMap::with_capacity(64),
        }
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
        let duplicate = || MultibodyError::DuplicateName {
            kind,
            name: name.into(),
        };
        if kind == "body" && name == "ground" {
            return Err(duplicate());
        }
        // One hash and one copy of the name per element.
        match self.names.entry((kind, name.to_string())) {
            std::collections::hash_map::Entry::Occupied(_) => Err(duplicate()),
            std::collections::hash_map::Entry::Vacant(slot) => {
                slot.insert(index);
                Ok(())
            }
        }
    }

    fn check(&self, kind: &'static str, tag: ModelTag, index: usize, len: usize) -> Result<usize> {
        super::checked_index(&self.name, self.tag, kind, tag, index, len)
    }

    fn check_body(&self, id: BodyId) -> Result<()> {
        if id.is_ground() {
            return Ok(());
        }
        self.check(BodyId::KIND, id.model, id.index(), self.bodies.len())
            .map(|_| ())
    }

    fn check_marker(&self, id: MarkerId) -> Result<&Marker> {
        let k = self.check(MarkerId::KIND, id.model, id.index(), self.markers.len())?;
        Ok(&self.markers[k])
    }

    fn check_joint(&self, id: JointId) -> Result<&Joint> {
        let k = self.check(JointId::KIND, id.model, id.index(), self.joints.len())?;
        Ok(&self.joints[k])
    }

    fn name_of(&self, b: BodyId) -> String {
        b.moving()
            .map_or("ground".into(), |k| self.bodies[k].name.clone())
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
        Ok(BodyId::new(self.tag, self.bodies.len() - 1))
    }

    /// Adds a marker on `body` at `position_b` (from the centre of mass, body
    /// frame; world for the ground) with orientation `rot_bm` (marker to body).
    pub fn add_marker(
        &mut self,
        name: &str,
        body: BodyId,
        position_b: Vec3,
        rot_bm: Rot,
    ) -> Result<MarkerId> {
        self.check_body(body)?;
        if !finite3(&position_b) || !rot_bm.coords.iter().all(|x| x.is_finite()) {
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
            rot_bm,
            rot_bm_matrix: rot_bm.to_rotation_matrix().into_inner(),
        });
        Ok(MarkerId::new(self.tag, self.markers.len() - 1))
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

    fn pair(&self, name: &str, marker_i: MarkerId, marker_j: MarkerId) -> Result<MarkerPair> {
        let bi = self.check_marker(marker_i)?.body;
        let bj = self.check_marker(marker_j)?.body;
        if bi == bj {
            return Err(MultibodyError::SelfJoint {
                joint: name.into(),
                body: self.name_of(bi),
            });
        }
        Ok(MarkerPair {
            markers: [marker_i, marker_j],
            bodies: [bi, bj],
        })
    }

    fn push_joint(&mut self, name: &str, constraint: Arc<dyn DynConstraint>) -> Result<JointId> {
        self.claim("joint", name, self.joints.len())?;
        self.joints.push(Joint {
            name: name.into(),
            constraint,
        });
        Ok(JointId::new(self.tag, self.joints.len() - 1))
    }

    /// Adds a built-in two-marker joint between marker i (on body i) and marker j.
    pub fn add_joint(
        &mut self,
        name: &str,
        kind: JointKind,
        marker_i: MarkerId,
        marker_j: MarkerId,
    ) -> Result<JointId> {
        let pair = self.pair(name, marker_i, marker_j)?;
        self.push_joint(name, kind.constraint(pair))
    }

    /// Adds a constraint defined outside the crate (see [`Constraint`]).
    pub fn add_constraint(&mut self, name: &str, constraint: impl Constraint) -> Result<JointId> {
        let bad = |problem: String| MultibodyError::InvalidParameter {
            element: "joint",
            name: name.into(),
            parameter: "constraint",
            problem,
        };
        let c: Arc<dyn DynConstraint> = Arc::new(constraint);
        for &m in c.markers() {
            self.check_marker(m)?;
        }
        for &b in c.bodies() {
            self.check_body(b)?;
        }
        let (nm, nb) = (c.markers().len(), c.bodies().len());
        if nm > MAX_CONSTRAINT_MARKERS {
            return Err(bad(format!(
                "reads {nm} markers, at most {MAX_CONSTRAINT_MARKERS} are allowed"
            )));
        }
        if nb == 0 || nb > MAX_CONSTRAINT_BODIES {
            return Err(bad(format!(
                "involves {nb} bodies, 1 to {MAX_CONSTRAINT_BODIES} are allowed"
            )));
        }
        if c.bodies().iter().all(|b| b.is_ground()) {
            return Err(bad("involves no moving body".into()));
        }
        for (k, b) in c.bodies().iter().enumerate() {
            if c.bodies()[..k].contains(b) {
                return Err(MultibodyError::SelfJoint {
                    joint: name.into(),
                    body: self.name_of(*b),
                });
            }
        }
        if c.equations().is_empty() {
            return Err(bad("has no equations".into()));
        }
        if !c.coordinates().is_empty() && nb != 2 {
            return Err(bad(
                "offers coordinates but does not involve exactly two bodies".into(),
            ));
        }
        if c.parameters().iter().any(|(_, v)| !v.is_finite()) {
            return Err(bad("has a non-finite parameter".into()));
        }
        self.push_joint(name, c)
    }

    crate::builtin_joint_kinds!(joint_methods);

    /// Adds a gear pair. Gear 1 is body 0 of the joint (its reaction is ON gear
    /// 1 BY gear 2). A marker `"{name}.pitch_point"` is added on the carrier.
    pub fn gear(&mut self, name: &str, pair: GearPair) -> Result<JointId> {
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
        let a1 = ca1.rot_bm * Vec3::z();
        let a2 = ca2.rot_bm * Vec3::z();
        let t1 = a1.cross(&(c - ca1.position_b));
        let t2 = a2.cross(&(c - ca2.position_b));
        let (r1, r2) = (t1.norm(), t2.norm());
        if !(r1 > 1e-12 && r2 > 1e-12) {
            return Err(bad(format!(
                "the pitch point lies on a gear axis (pitch radii {r1:.3e} m, {r2:.3e} m)"
            )));
        }
        let s = (t1 / r1).dot(&(t2 / r2));
        if (s.abs() - 1.0).abs() > 1e-9 {
            return Err(bad(format!(
                "the two gears' tangents at the pitch point are not parallel (cosine {s:.6}): the pitch point must lie in the plane of both axes"
            )));
        }
        if self.names.contains_key(&("joint", name.to_string())) {
            return Err(MultibodyError::DuplicateName {
                kind: "joint",
                name: name.into(),
            });
        }
        let pitch =
            self.add_marker(&format!("{name}.pitch_point"), ca1.body, c, Rot::identity())?;
        let gear = Gear::new(
            [
                pair.carrier_axis_1,
                pair.gear_1,
                pair.carrier_axis_2,
                pair.gear_2,
                pitch,
            ],
            [g1.body, g2.body],
            s.signum(),
        );
        self.push_joint(name, Arc::new(gear))
    }

    /// The index of coordinate `coordinate` of `joint`, or an error listing the joint's.
    fn coordinate_of(
        &self,
        element: &'static str,
        name: &str,
        joint: JointId,
        coordinate: &str,
    ) -> Result<(Arc<dyn DynConstraint>, usize)> {
        let j = self.check_joint(joint)?;
        let coords = j.constraint.coordinates();
        match coords.iter().position(|c| c.name == coordinate) {
            Some(k) => Ok((Arc::clone(&j.constraint), k)),
            None => Err(MultibodyError::InvalidCoordinate {
                element,
                name: name.into(),
                joint: j.name.clone(),
                kind: j.constraint.kind(),
                problem: if coords.is_empty() {
                    format!("it has no coordinate ('{coordinate}' was asked for)")
                } else {
                    format!(
                        "it has no coordinate '{coordinate}' (it has: {})",
                        coords.iter().map(|c| c.name).collect::<Vec<_>>().join(", ")
                    )
                },
            }),
        }
    }

    /// The constraint of a joint added so far (for force laws that read a
    /// joint's coordinate, as [`crate::force::CoordinateTableLoad`]).
    pub fn joint_constraint(&self, joint: JointId) -> Result<Arc<dyn DynConstraint>> {
        Ok(Arc::clone(&self.check_joint(joint)?.constraint))
    }

    /// Adds a coupler `sum_k c_k q_k = offset` of two or three joint coordinates.
    pub fn coupler(&mut self, name: &str, terms: &[CouplerTerm], offset: f64) -> Result<JointId> {
        let bad = |problem: String| MultibodyError::InvalidParameter {
            element: "coupler",
            name: name.into(),
            parameter: "terms",
            problem,
        };
        if !(2..=MAX_TERMS).contains(&terms.len()) {
            return Err(bad(format!(
                "a coupler takes 2 to {MAX_TERMS} terms, got {}",
                terms.len()
            )));
        }
        let mut resolved = Vec::with_capacity(terms.len());
        for t in terms {
            if !(t.coefficient.is_finite() && t.coefficient != 0.0) {
                return Err(bad(format!(
                    "the coefficient of joint '{}' must be finite and non-zero, got {}",
                    self.check_joint(t.joint)?.name,
                    t.coefficient
                )));
            }
            let (target, coordinate) =
                self.coordinate_of("coupler", name, t.joint, t.coordinate)?;
            let body_markers = std::array::from_fn(|side| {
                let body = target.bodies()[side];
                target
                    .markers()
                    .iter()
                    .position(|m| !body.is_ground() && self.markers[m.index()].body == body)
            });
            resolved.push(CoupledCoordinate {
                target,
                coordinate,
                coefficient: t.coefficient,
                body_markers,
            });
        }
        if !offset.is_finite() {
            return Err(bad(format!("the offset must be finite, got {offset}")));
        }
        let coupler = Coupler::new(&resolved, offset);
        if Constraint::markers(&coupler).len() > crate::joint::coupler::COUPLER_MAX_MARKERS {
            return Err(bad(
                "the coupled joints read too many markers together".into()
            ));
        }
        self.push_joint(name, Arc::new(coupler))
    }

    /// Rack and pinion: the rack's translation equals the pinion's rotation
    /// times its pitch radius, `x - r theta = 0` (both zero together).
    pub fn rack_and_pinion(
        &mut self,
        name: &str,
        rack: JointId,
        pinion: JointId,
        pitch_radius: f64,
    ) -> Result<JointId> {
        self.coupler(
            name,
            &[
                CouplerTerm {
                    joint: rack,
                    coordinate: "translation",
                    coefficient: 1.0,
                },
                CouplerTerm {
                    joint: pinion,
                    coordinate: "rotation",
                    coefficient: -pitch_radius,
                },
            ],
            0.0,
        )
    }

    /// Screw: the translation of a cylindrical joint advances `lead` per turn
    /// of its rotation, `x - lead theta / (2 pi) = 0`.
    pub fn screw(&mut self, name: &str, joint: JointId, lead: f64) -> Result<JointId> {
        self.coupler(
            name,
            &[
                CouplerTerm {
                    joint,
                    coordinate: "translation",
                    coefficient: 1.0,
                },
                CouplerTerm {
                    joint,
                    coordinate: "rotation",
                    coefficient: -lead / std::f64::consts::TAU,
                },
            ],
            0.0,
        )
    }

    /// Differential: the carrier's rotation is the mean of the two outputs',
    /// `theta_a + theta_b - 2 theta_carrier = 0`.
    pub fn differential(
        &mut self,
        name: &str,
        output_a: JointId,
        output_b: JointId,
        carrier: JointId,
    ) -> Result<JointId> {
        let term = |joint, coefficient| CouplerTerm {
            joint,
            coordinate: "rotation",
            coefficient,
        };
        self.coupler(
            name,
            &[
                term(output_a, 1.0),
                term(output_b, 1.0),
                term(carrier, -2.0),
            ],
            0.0,
        )
    }

    /// Adds a driver prescribing a joint coordinate.
    pub fn add_driver(
        &mut self,
        name: &str,
        joint: JointId,
        coordinate: DrivenCoordinate,
        profile: MotionProfile,
    ) -> Result<DriverId> {
        let (target, k) = self.coordinate_of("driver", name, joint, coordinate.name())?;
        if profile.parameters().iter().any(|(_, v)| !v.is_finite()) {
            return Err(MultibodyError::InvalidParameter {
                element: "driver",
                name: name.into(),
                parameter: "motion",
                problem: "is not finite".into(),
            });
        }
        self.claim("driver", name, self.drivers.len())?;
        let driver = Driver::new(joint, target, k, profile.clone());
        self.drivers.push((
            DriverInfo {
                name: name.into(),
                joint,
                coordinate: k,
                profile,
            },
            Arc::new(driver),
        ));
        Ok(DriverId::new(self.tag, self.drivers.len() - 1))
    }

    /// Adds a friction element on a joint: its reaction, through the
    /// geometry, is the normal load (see [`crate::friction`]). One per joint;
    /// the geometry must fit the joint's kind (pin: revolute or cylindrical;
    /// sleeve: revolute, cylindrical or prismatic; ball and loaded ball:
    /// ball; slider: prismatic; mesh: gear).
    pub fn add_friction(
        &mut self,
        name: &str,
        joint: JointId,
        friction: crate::friction::JointFriction,
    ) -> Result<FrictionId> {
        let j = self.check_joint(joint)?;
        let kind = j.constraint.kind();
        let joint_name = j.name.clone();
        friction.validate(name)?;
        let contact = friction.geometry.contact();
        if !j.constraint.friction_contacts().contains(&contact) {
            return Err(MultibodyError::InvalidParameter {
                element: "friction",
                name: name.into(),
                parameter: "geometry",
                problem: format!(
                    "a {} contact does not fit joint '{joint_name}', a {kind} joint ({})",
                    contact.name(),
                    crate::joint::friction_fits_listing()
                ),
            });
        }
        if self.frictions.iter().any(|f| f.joint == joint) {
            return Err(MultibodyError::InvalidParameter {
                element: "friction",
                name: name.into(),
                parameter: "joint",
                problem: format!("joint '{joint_name}' already has a friction element"),
            });
        }
        self.claim("friction", name, self.frictions.len())?;
        self.frictions.push(FrictionInfo {
            name: name.into(),
            joint,
            friction,
        });
        Ok(FrictionId::new(self.tag, self.frictions.len() - 1))
    }

    /// Adds a force law (see [`crate::force::ForceLaw`]).
    pub fn add_force_law(
        &mut self,
        name: &str,
        law: impl crate::force::ForceLaw,
    ) -> Result<ForceId> {
        self.add_law(name, Arc::new(law), ParameterCheck::Finite)
    }

    /// Adds an applied force element, as its law (a spring-damper's
    /// parameters must be finite and non-negative).
    pub fn add_force(&mut self, name: &str, element: ForceElement) -> Result<ForceId> {
        let check = match element {
            ForceElement::SpringDamper { .. } => ParameterCheck::NonNegative,
            _ => ParameterCheck::Finite,
        };
        self.add_law(name, element.into_law(), check)
    }

    /// Adds a force as its law: checks its markers, bodies and parameters,
    /// and keeps the parameters' values.
    fn add_law(
        &mut self,
        name: &str,
        law: Arc<dyn DynForceLaw>,
        check: ParameterCheck,
    ) -> Result<ForceId> {
        for &m in law.markers() {
            self.check_marker(m)?;
        }
        for &body in law.bodies() {
            self.check_body(body)?;
        }
        if law.markers().len() + law.bodies().len() > MAX_CONSTRAINT_MARKERS {
            return Err(MultibodyError::InvalidParameter {
                element: "force",
                name: name.into(),
                parameter: "markers",
                problem: format!("at most {MAX_CONSTRAINT_MARKERS} are allowed"),
            });
        }
        let params = law.parameters();
        match check {
            ParameterCheck::Finite => {
                if params.iter().any(|(_, v)| !v.is_finite()) {
                    return Err(MultibodyError::InvalidParameter {
                        element: "force",
                        name: name.into(),
                        parameter: "parameters",
                        problem: "has a non-finite value".into(),
                    });
                }
            }
            ParameterCheck::NonNegative => {
                if let Some(&(p, v)) = params.iter().find(|(_, v)| !v.is_finite() || *v < 0.0) {
                    return Err(MultibodyError::InvalidParameter {
                        element: "force",
                        name: name.into(),
                        parameter: p,
                        problem: format!("must be finite and non-negative, got {v}"),
                    });
                }
            }
        }
        self.claim("force", name, self.forces.len())?;
        let start = self.force_params.len();
        self.force_params.extend(params.into_iter().map(|(_, v)| v));
        self.forces.push(Force {
            name: name.into(),
            law,
            params: start..self.force_params.len(),
        });
        Ok(ForceId::new(self.tag, self.forces.len() - 1))
    }

    /// The characteristic length: the largest marker arm on a moving body,
    /// else the largest distance of a body from the bodies' centroid, else 1 m.
    fn length_scale(&self) -> f64 {
        let arms = self
            .markers
            .iter()
            .filter(|m| !m.body.is_ground())
            .map(|m| m.position_b.norm())
            .fold(0.0, f64::max);
        if arms > 0.0 {
            return arms;
        }
        let n = self.bodies.len().max(1) as f64;
        let centroid = self.bodies.iter().map(|b| b.position_w).sum::<Vec3>() / n;
        let spread = self
            .bodies
            .iter()
            .map(|b| (b.position_w - centroid).norm())
            .fold(0.0, f64::max);
        if spread > 0.0 {
            spread
        } else {
            1.0
        }
    }

    /// Finishes the model: lays out the constraint equations.
    pub fn build(self) -> Result<Model> {
        if !finite3(&self.gravity_w) {
            return Err(MultibodyError::InvalidParameter {
                element: "model",
                name: self.name.clone(),
                parameter: "gravity",
                problem: "is not finite".into(),
            });
        }
        let length_scale = self.length_scale();
        let owners = self
            .joints
            .iter()
            .enumerate()
            .map(|(k, j)| {
                (
                    ConstraintOwner::Joint(JointId::new(self.tag, k)),
                    &j.constraint,
                )
            })
            .chain(
                self.drivers
                    .iter()
                    .enumerate()
                    .map(|(k, d)| (ConstraintOwner::Driver(DriverId::new(self.tag, k)), &d.1)),
            );
        let mut blocks = Vec::with_capacity(self.joints.len() + self.drivers.len());
        let (mut block_bodies, mut block_markers, mut parameter_values) =
            (Vec::new(), Vec::new(), Vec::new());
        let (mut row, mut jac, mut memory) = (0, 0, 0);
        for (owner, c) in owners {
            let rows = c.equations().len();
            let nb = c.bodies().len();
            let b0 = block_bodies.len();
            block_bodies.extend_from_slice(c.bodies());
            let m0 = block_markers.len();
            block_markers.extend_from_slice(c.markers());
            let p0 = parameter_values.len();
            parameter_values.extend(c.parameters().into_iter().map(|(_, v)| v));
            let own = c.memory_len();
            let coords = c.coordinates().len();
            // Where each body's reaction is reported: the constraint's own
            // marker, else the first of the block's markers on the body.
            let mut report_markers = [None; MAX_CONSTRAINT_BODIES];
            for (t, slot) in report_markers.iter_mut().enumerate() {
                *slot = c.reaction_marker(t).or_else(|| {
                    let body = *c.bodies().get(t)?;
                    c.markers()
                        .iter()
                        .position(|m| self.markers[m.index()].body == body)
                });
            }
            blocks.push(ConstraintBlock {
                owner,
                constraint: Arc::clone(c),
                first_row: row,
                rows,
                bodies: b0..block_bodies.len(),
                markers: m0..block_markers.len(),
                axes: c.needs_marker_axes(),
                jac_offset: jac,
                params: p0..parameter_values.len(),
                memory: memory..memory + own,
                coordinate_memory: memory + own..memory + own + AngleTrack::LEN * coords,
                report_markers,
            });
            row += rows;
            jac += rows * nb;
            memory += own + AngleTrack::LEN * coords;
        }
        Ok(Model {
            tag: self.tag,
            name: self.name,
            bodies: self.bodies,
            markers: self.markers,
            joints: self.joints,
            drivers: self.drivers.into_iter().map(|d| d.0).collect(),
            forces: self.forces,
            force_params: self.force_params,
            frictions: self.frictions,
            gravity_w: self.gravity_w,
            blocks,
            block_bodies,
            block_markers,
            parameter_values,
            memory_len: memory,
            row_count: row,
            jac_len: jac,
            length_scale,
        })
    }
}

/// What a force's parameters must be.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum ParameterCheck {
    /// Finite (a law's).
    Finite,
    /// Finite and non-negative (a spring-damper element's).
    NonNegative,
}
