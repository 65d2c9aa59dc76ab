//! The state of a mechanism: plain data, separate from the model and the workspace.

use crate::joint::primitives::{BodyKin, MarkerKin};
use crate::math::{Rot, Vec3};
use crate::model::handles::{BodyId, MarkerId};
use crate::model::Model;

/// Poses, velocities and accelerations of every moving body at one time.
///
/// Velocities: `velocity_w` is the centre-of-mass velocity in the world,
/// `angular_velocity_b` the angular velocity in the body frame (so the mass
/// matrix is constant). Accelerations likewise.
#[derive(Debug, Clone)]
pub struct State {
    /// Time [s].
    pub time: f64,
    /// Centre-of-mass positions [m].
    pub position_w: Vec<Vec3>,
    /// Orientations, body -> world.
    pub orientation: Vec<Rot>,
    /// Centre-of-mass velocities [m/s].
    pub velocity_w: Vec<Vec3>,
    /// Angular velocities in the body frames [rad/s].
    pub angular_velocity_b: Vec<Vec3>,
    /// Centre-of-mass accelerations [m/s^2].
    pub acceleration_w: Vec<Vec3>,
    /// Angular accelerations in the body frames [rad/s^2].
    pub angular_acceleration_b: Vec<Vec3>,
    /// Unwrapped gear angles (theta_1, theta_2) per joint (zero for other kinds).
    pub(crate) gear_angles: Vec<(f64, f64)>,
    /// Accelerations of the earlier steps of this motion, for the step
    /// predictor. Part of the state, so that a cloned state carries its own
    /// past and a workspace can serve several motions.
    pub(crate) history: crate::analysis::step::AccelerationHistory,
}

impl State {
    /// The initial state the model's bodies were given (accelerations zero).
    pub fn initial(model: &Model) -> State {
        let b = model.bodies();
        let mut s = State {
            time: 0.0,
            position_w: b.iter().map(|b| b.position_w).collect(),
            orientation: b.iter().map(|b| b.orientation).collect(),
            velocity_w: b.iter().map(|b| b.velocity_w).collect(),
            angular_velocity_b: b.iter().map(|b| b.angular_velocity_b).collect(),
            acceleration_w: vec![Vec3::zeros(); b.len()],
            angular_acceleration_b: vec![Vec3::zeros(); b.len()],
            gear_angles: vec![(0.0, 0.0); model.joints().len()],
            history: crate::analysis::step::AccelerationHistory::new(b.len()),
        };
        crate::analysis::evaluate::reset_gear_angles(model, &mut s);
        s
    }

    /// Kinematics of a body (identity and zero for the ground).
    pub fn body_kin(&self, body: BodyId) -> BodyKin {
        match body.moving() {
            None => BodyKin::GROUND,
            Some(k) => {
                let rotation = self.orientation[k];
                let matrix = rotation.to_rotation_matrix().into_inner();
                BodyKin {
                    position: self.position_w[k],
                    rotation,
                    matrix,
                    velocity: self.velocity_w[k],
                    omega: matrix * self.angular_velocity_b[k],
                }
            }
        }
    }

    /// Kinematics of a marker frame.
    pub fn marker_kin(&self, model: &Model, marker: MarkerId) -> MarkerKin {
        let m = model.marker(marker);
        MarkerKin::with_matrix(
            self.body_kin(m.body),
            &m.position_b,
            &m.orientation_b,
            &m.matrix_b,
        )
    }

    /// Centre-of-mass position of a body (origin for the ground) [m].
    pub fn position(&self, body: BodyId) -> Vec3 {
        body.moving().map_or(Vec3::zeros(), |k| self.position_w[k])
    }

    /// Orientation of a body (identity for the ground).
    pub fn rotation(&self, body: BodyId) -> Rot {
        body.moving()
            .map_or(Rot::identity(), |k| self.orientation[k])
    }

    /// Centre-of-mass velocity of a body [m/s].
    pub fn velocity(&self, body: BodyId) -> Vec3 {
        body.moving().map_or(Vec3::zeros(), |k| self.velocity_w[k])
    }

    /// Angular velocity of a body in the world frame [rad/s].
    pub fn angular_velocity_w(&self, body: BodyId) -> Vec3 {
        body.moving().map_or(Vec3::zeros(), |k| {
            self.orientation[k] * self.angular_velocity_b[k]
        })
    }

    /// Centre-of-mass acceleration of a body [m/s^2].
    pub fn acceleration(&self, body: BodyId) -> Vec3 {
        body.moving()
            .map_or(Vec3::zeros(), |k| self.acceleration_w[k])
    }

    /// World position of a marker origin [m].
    pub fn marker_point(&self, model: &Model, marker: MarkerId) -> Vec3 {
        self.marker_kin(model, marker).point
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
