//! The state of a mechanism: plain data, separate from the model and the
//! workspace. It carries its model's identity, so that an analysis refuses
//! a state of another model.

use crate::error::{MultibodyError, Result};
use crate::kinematics::{BodyKin, MarkerKin};
use crate::math::{Rot, Vec3};
use crate::model::handles::{BodyId, MarkerId, ModelTag};
use crate::model::Model;

/// Poses, velocities and accelerations of every moving body at one time.
///
/// Velocities: `velocity_w` is the centre-of-mass velocity in the world,
/// `angular_velocity_b` the angular velocity in the body frame (so the mass
/// matrix is constant). Accelerations likewise. Orientations `rot_wb` map
/// body to world.
#[derive(Debug, Clone)]
pub struct State {
    /// Time [s].
    pub time: f64,
    /// Centre-of-mass positions [m].
    pub position_w: Vec<Vec3>,
    /// Orientations, body to world.
    pub rot_wb: Vec<Rot>,
    /// Centre-of-mass velocities [m/s].
    pub velocity_w: Vec<Vec3>,
    /// Angular velocities in the body frames [rad/s].
    pub angular_velocity_b: Vec<Vec3>,
    /// Centre-of-mass accelerations [m/s^2].
    pub acceleration_w: Vec<Vec3>,
    /// Angular accelerations in the body frames [rad/s^2].
    pub angular_acceleration_b: Vec<Vec3>,
    /// Memory of the constraints (unwrapped angles), committed at each
    /// converged configuration.
    pub(crate) memory: Vec<f64>,
    /// Accelerations of the earlier steps of this motion, for the step
    /// predictor. Part of the state, so that a cloned state carries its own
    /// past and a workspace can serve several motions.
    pub(crate) history: crate::analysis::step::AccelerationHistory,
    pub(crate) tag: ModelTag,
}

impl State {
    /// The initial state the model's bodies were given (accelerations zero).
    pub fn initial(model: &Model) -> State {
        let b = model.bodies();
        let mut s = State {
            time: 0.0,
            position_w: b.iter().map(|b| b.position_w).collect(),
            rot_wb: b.iter().map(|b| b.rot_wb).collect(),
            velocity_w: b.iter().map(|b| b.velocity_w).collect(),
            angular_velocity_b: b.iter().map(|b| b.angular_velocity_b).collect(),
            acceleration_w: vec![Vec3::zeros(); b.len()],
            angular_acceleration_b: vec![Vec3::zeros(); b.len()],
            memory: vec![0.0; model.memory_len],
            history: crate::analysis::step::AccelerationHistory::new(b.len()),
            tag: model.tag(),
        };
        crate::analysis::evaluate::init_memory(model, &mut s);
        s
    }

    /// The same poses, velocities, accelerations and time as a state of
    /// another model with the same bodies (another set of drivers or forces,
    /// say): the constraints' memory is set from these poses.
    pub fn rebind(&self, model: &Model) -> Result<State> {
        if self.position_w.len() != model.bodies().len() {
            return Err(MultibodyError::ForeignObject {
                kind: "state",
                what: format!("of {} bodies", self.position_w.len()),
                model: model.name().to_string(),
            });
        }
        let mut s = self.clone();
        s.tag = model.tag();
        s.memory = vec![0.0; model.memory_len];
        s.history = crate::analysis::step::AccelerationHistory::new(self.position_w.len());
        crate::analysis::evaluate::init_memory(model, &mut s);
        Ok(s)
    }

    /// An error unless this state belongs to `model`.
    pub fn check(&self, model: &Model) -> Result<()> {
        if self.tag == model.tag() && self.position_w.len() == model.bodies().len() {
            Ok(())
        } else {
            Err(MultibodyError::ForeignObject {
                kind: "state",
                what: String::new(),
                model: model.name().to_string(),
            })
        }
    }

    fn index(&self, body: BodyId) -> Result<Option<usize>> {
        match body.moving() {
            None => Ok(None),
            Some(k) if body.model != self.tag => Err(MultibodyError::ForeignObject {
                kind: "body",
                what: format!("handle {k}"),
                model: "this state's model".into(),
            }),
            Some(k) if k >= self.position_w.len() => Err(MultibodyError::InvalidHandle {
                kind: "body",
                index: k,
                model: "this state's model".into(),
            }),
            Some(k) => Ok(Some(k)),
        }
    }

    /// Kinematics of moving body `k` (an index).
    pub(crate) fn kin(&self, k: usize) -> BodyKin<f64> {
        let rot_wb = self.rot_wb[k].to_rotation_matrix().into_inner();
        BodyKin {
            position_w: self.position_w[k],
            rot_wb,
            velocity_w: self.velocity_w[k],
            omega_w: rot_wb * self.angular_velocity_b[k],
        }
    }

    /// Kinematics of a body (identity and zero for the ground).
    pub fn body_kin(&self, body: BodyId) -> Result<BodyKin<f64>> {
        Ok(self.index(body)?.map_or(BodyKin::GROUND, |k| self.kin(k)))
    }

    /// Kinematics of a marker frame.
    pub fn marker_kin(&self, model: &Model, marker: MarkerId) -> Result<MarkerKin<f64>> {
        let m = model.marker(marker)?;
        Ok(MarkerKin::new(
            self.body_kin(m.body)?,
            &m.position_b,
            &m.rot_bm_matrix,
        ))
    }

    /// Centre-of-mass position of a body (origin for the ground) [m].
    pub fn position(&self, body: BodyId) -> Result<Vec3> {
        Ok(self
            .index(body)?
            .map_or(Vec3::zeros(), |k| self.position_w[k]))
    }

    /// Orientation of a body, body to world (identity for the ground).
    pub fn rotation(&self, body: BodyId) -> Result<Rot> {
        Ok(self
            .index(body)?
            .map_or(Rot::identity(), |k| self.rot_wb[k]))
    }

    /// Centre-of-mass velocity of a body [m/s].
    pub fn velocity(&self, body: BodyId) -> Result<Vec3> {
        Ok(self
            .index(body)?
            .map_or(Vec3::zeros(), |k| self.velocity_w[k]))
    }

    /// Angular velocity of a body in the world frame [rad/s].
    pub fn angular_velocity_w(&self, body: BodyId) -> Result<Vec3> {
        Ok(self.index(body)?.map_or(Vec3::zeros(), |k| {
            self.rot_wb[k] * self.angular_velocity_b[k]
        }))
    }

    /// Centre-of-mass acceleration of a body [m/s^2].
    pub fn acceleration(&self, body: BodyId) -> Result<Vec3> {
        Ok(self
            .index(body)?
            .map_or(Vec3::zeros(), |k| self.acceleration_w[k]))
    }

    /// World position of a marker origin [m].
    pub fn marker_point(&self, model: &Model, marker: MarkerId) -> Result<Vec3> {
        Ok(self.marker_kin(model, marker)?.point_w)
    }

    /// Kinetic energy of all bodies [J].
    pub fn kinetic_energy(&self, model: &Model) -> f64 {
        model
            .bodies()
            .iter()
            .enumerate()
            .map(|(k, b)| {
                let w = self.angular_velocity_b[k];
                0.5 * b.mass * self.velocity_w[k].norm_squared() + 0.5 * w.dot(&(b.inertia_b * w))
            })
            .sum()
    }

    /// Potential energy of gravity, zero at the world origin [J].
    pub fn gravity_potential_energy(&self, model: &Model) -> f64 {
        let g = model.gravity();
        model
            .bodies()
            .iter()
            .enumerate()
            .map(|(k, b)| -b.mass * g.dot(&self.position_w[k]))
            .sum()
    }
}
