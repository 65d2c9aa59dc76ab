//! A recorder for forward dynamics: keeps what the callback of
//! [`crate::analysis::simulate`] sees at each output time.

use crate::analysis::forward::Energies;
use crate::math::{Rot, Vec3};
use crate::model::handles::{DriverId, JointId};
use crate::model::Model;
use crate::output::reaction::{driver_effort, joint_reaction, Frame};
use crate::state::State;
use crate::workspace::Workspace;

/// One recorded output time.
#[derive(Debug, Clone)]
pub struct Sample {
    /// Time [s].
    pub time: f64,
    /// Centre-of-mass positions [m].
    pub position_w: Vec<Vec3>,
    /// Orientations (body -> world).
    pub orientation: Vec<Rot>,
    /// Centre-of-mass velocities [m/s].
    pub velocity_w: Vec<Vec3>,
    /// Angular velocities, body frames [rad/s].
    pub angular_velocity_b: Vec<Vec3>,
    /// Force and torque ON body i BY body j of every joint (world, at the joint point of i).
    pub reactions: Vec<(Vec3, Vec3)>,
    /// Every driver's effort (torque [N m] or force [N]).
    pub driver_efforts: Vec<f64>,
    /// Energies and works.
    pub energies: Energies,
}

/// Collects samples; pass `|m, s, w, e| history.record(m, s, w, e)` as the callback.
#[derive(Debug, Clone, Default)]
pub struct TimeHistory {
    /// The samples, in time order.
    pub samples: Vec<Sample>,
}

impl TimeHistory {
    /// An empty history.
    pub fn new() -> Self {
        Self::default()
    }

    /// Records the current output.
    pub fn record(&mut self, model: &Model, state: &State, ws: &Workspace, energies: &Energies) {
        let reactions = (0..model.joints().len())
            .map(|k| {
                let r = joint_reaction(model, state, ws, JointId(k), Frame::World);
                (r.force_on_i, r.torque_on_i)
            })
            .collect();
        self.samples.push(Sample {
            time: state.time,
            position_w: state.position_w.clone(),
            orientation: state.orientation.clone(),
            velocity_w: state.velocity_w.clone(),
            angular_velocity_b: state.angular_velocity_b.clone(),
            reactions,
            driver_efforts: (0..model.drivers().len())
                .map(|d| driver_effort(model, ws, DriverId(d)))
                .collect(),
            energies: *energies,
        });
    }
}
