//! The result of an inverse-dynamics solve: a view of the model, the state
//! it was solved at and the workspace holding its multipliers. Reactions,
//! efforts and relative motion are read through it, so they can only be
//! read for the state they were solved at: while a `Solution` lives, its
//! state and workspace cannot change; after, [`Solution::resume`] checks
//! that nothing has.

use super::evaluate::{coordinate_value, motion_fingerprint};
use super::reaction::{self, Frame, JointOutputs, JointReaction, Wrench};
use super::relative::{self, RelativeMotion};
use super::AssemblyReport;
use crate::error::{MultibodyError, Result};
use crate::ids::{DriverId, JointId, ModelTag};
use crate::kinematics::BodyKin;
use crate::model::Model;
use crate::state::State;
use crate::workspace::Workspace;

/// What identifies a solution after its view is gone.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SolutionStamp {
    model: ModelTag,
    generation: u64,
    motion: u64,
}

/// A solved state: accelerations in the state, multipliers in the workspace.
#[derive(Debug, Clone)]
pub struct Solution<'a> {
    model: &'a Model,
    state: &'a State,
    ws: &'a Workspace,
    assembly: Option<AssemblyReport>,
    /// The bodies' kinematics at `state`, when the workspace still holds
    /// them from the solve (else outputs compute them from the state).
    kin: Option<&'a [BodyKin<f64>]>,
}

impl<'a> Solution<'a> {
    pub(crate) fn new(
        model: &'a Model,
        state: &'a State,
        ws: &'a Workspace,
        assembly: Option<AssemblyReport>,
    ) -> Self {
        Solution {
            model,
            state,
            ws,
            assembly,
            kin: None,
        }
    }

    /// The solution of `state` when the workspace's solve stamp
    /// (`Workspace`'s `kkt.solved()`) was `solve` right after solving at
    /// it: while the stamp is unchanged (no evaluation or solve since) and
    /// the bodies' kinematics were not updated, the outputs read the
    /// kinematics the solve evaluated instead of computing them again.
    pub(crate) fn of_solve(
        model: &'a Model,
        state: &'a State,
        ws: &'a Workspace,
        assembly: Option<AssemblyReport>,
        solve: Option<(u64, u64)>,
    ) -> Self {
        let current = solve.is_some() && ws.kkt.solved() == solve;
        Solution {
            kin: ws.rows.kin_of_solve().filter(|_| current),
            ..Self::new(model, state, ws, assembly)
        }
    }

    /// The model.
    pub fn model(&self) -> &'a Model {
        self.model
    }
    /// The state solved at (accelerations included).
    pub fn state(&self) -> &'a State {
        self.state
    }
    /// Time [s].
    pub fn time(&self) -> f64 {
        self.state.time
    }
    /// What the position analysis of this step did (steps only).
    pub fn assembly(&self) -> Option<&AssemblyReport> {
        self.assembly.as_ref()
    }
    /// Operation counters of the workspace.
    pub fn stats(&self) -> crate::workspace::SolverStats {
        self.ws.kkt.stats()
    }

    /// A stamp to read this solution again later with [`Solution::resume`].
    pub fn stamp(&self) -> SolutionStamp {
        let (generation, motion) = self.ws.kkt.solved().unwrap_or((u64::MAX, 0));
        SolutionStamp {
            model: self.model.tag(),
            generation,
            motion,
        }
    }

    /// The solution the workspace holds for `state`: an error if the
    /// workspace's last inverse-dynamics solve was at another state (poses,
    /// velocities or time), or it has evaluated or solved anything since.
    pub fn of(model: &'a Model, state: &'a State, ws: &'a Workspace) -> Result<Self> {
        state.check(model)?;
        ws.check(model)?;
        match ws.kkt.solved() {
            None => Err(MultibodyError::StaleSolution(
                "the workspace holds no inverse-dynamics solution".into(),
            )),
            Some((g, _)) if g != ws.kkt.generation() => Err(MultibodyError::StaleSolution(
                "the workspace has been used by another analysis since its last solution".into(),
            )),
            Some((_, motion)) if motion != motion_fingerprint(state) => {
                Err(MultibodyError::StaleSolution(
                    "the workspace's solution is for another state (poses, velocities or time)"
                        .into(),
                ))
            }
            Some(_) => Ok(Solution::of_solve(model, state, ws, None, ws.kkt.solved())),
        }
    }

    /// The solution of `stamp`, if `state` and `ws` still hold it: an error
    /// if the workspace has solved, evaluated or factorised anything since,
    /// or the state has moved (poses, velocities, time).
    pub fn resume(
        model: &'a Model,
        state: &'a State,
        ws: &'a Workspace,
        stamp: SolutionStamp,
    ) -> Result<Self> {
        state.check(model)?;
        ws.check(model)?;
        if stamp.model != model.tag() {
            return Err(MultibodyError::ForeignObject {
                kind: "solution",
                what: "stamp".into(),
                model: model.name().into(),
            });
        }
        match ws.kkt.solved() {
            None => Err(MultibodyError::StaleSolution(
                "the workspace holds no solution".into(),
            )),
            // The workspace must still hold this very solve: nothing
            // evaluated, factorised or solved since, and solved at the
            // stamp's state (another workspace may have done as much work
            // at another state).
            Some((g, motion))
                if g != stamp.generation || ws.kkt.generation() != g || motion != stamp.motion =>
            {
                Err(MultibodyError::StaleSolution(
                    "the workspace has been used by another analysis since this solution, or holds another"
                        .into(),
                ))
            }
            Some(_) if motion_fingerprint(state) != stamp.motion => {
                Err(MultibodyError::StaleSolution(
                    "the state has changed since this solution (poses, velocities or time)".into(),
                ))
            }
            Some(_) => Ok(Solution::of_solve(model, state, ws, None, ws.kkt.solved())),
        }
    }

    /// The reaction of `joint`: ON body 0 BY body 1 and the opposite, at the
    /// joint's points, components in `frame`.
    pub fn joint_reaction(&self, joint: JointId, frame: Frame) -> Result<JointReaction> {
        reaction::joint_reaction(self.model, self.state, self.ws, joint, frame)
    }

    /// The reaction of `joint` in the world frame, its relative motion and
    /// its second marker's z axis, from one evaluation of its markers'
    /// frames: the numbers of [`Solution::joint_reaction`] (world),
    /// [`Solution::relative_motion`] and the marker's axis, for a third of
    /// the work.
    pub fn joint_outputs(&self, joint: JointId) -> Result<JointOutputs> {
        reaction::joint_outputs(self.model, self.state, self.ws, self.kin, joint)
    }

    /// The wrench that `joint` applies on each of its bodies (world), at its
    /// report points: for constraints on more than two bodies.
    pub fn constraint_wrenches(&self, joint: JointId) -> Result<Vec<Wrench>> {
        reaction::constraint_wrenches(self.model, self.state, self.ws, joint)
    }

    /// The multipliers of a joint's equations (one per equation, unscaled).
    pub fn joint_multipliers(&self, joint: JointId) -> Result<&'a [f64]> {
        let b = self.model.joint_block(joint)?;
        Ok(&self.ws.rows.lambda()[b.first_row..b.first_row + b.rows])
    }

    /// The effort of a driver: the torque [N m] or force [N] along its
    /// coordinate that the driver applies ON body 0 of its joint.
    pub fn driver_effort(&self, driver: DriverId) -> Result<f64> {
        Ok(-self.ws.rows.lambda()[self.model.driver_block(driver)?.first_row])
    }

    /// The tooth force of a gear pair [N]: the component along the common
    /// tangent of the force ON gear 1 BY gear 2 at the pitch point.
    pub fn gear_tooth_force(&self, joint: JointId) -> Result<f64> {
        let j = self.model.joint(joint)?;
        if j.kind() != "gear" {
            return Err(MultibodyError::InvalidParameter {
                element: "joint",
                name: j.name.clone(),
                parameter: "kind",
                problem: format!("is a {} joint, not a gear", j.kind()),
            });
        }
        Ok(-self.ws.rows.lambda()[self.model.joint_block(joint)?.first_row])
    }

    /// The friction of a joint that has a friction element (see
    /// [`crate::friction`]): normal load, sliding speed, the friction force
    /// and torque ON body 0 BY body 1, the dissipated power.
    pub fn joint_friction(&self, joint: JointId) -> Result<crate::friction::FrictionState> {
        let j = self.model.joint(joint)?;
        let f = self
            .model
            .friction_of(joint)
            .ok_or_else(|| MultibodyError::InvalidParameter {
                element: "joint",
                name: j.name.clone(),
                parameter: "friction",
                problem: "has no friction element".into(),
            })?;
        Ok(self.ws.friction.states()[f.index()])
    }

    /// The power dissipated by every friction element [W].
    pub fn friction_power(&self) -> f64 {
        self.ws.friction.states().iter().map(|f| f.power).sum()
    }

    /// The motion of body 0 relative to body 1 at the joint.
    pub fn relative_motion(&self, joint: JointId) -> Result<RelativeMotion> {
        relative::relative_motion(self.model, self.state, joint)
    }

    /// The value of a joint's coordinate (angles unwrapped over the motion).
    pub fn coordinate(&self, joint: JointId, name: &str) -> Result<f64> {
        coordinate(self.model, self.state, joint, name)
    }
}

/// The value of coordinate `name` of `joint` at `state` [m or rad], angles
/// unwrapped over the motion (continued from the last converged configuration).
pub fn coordinate(model: &Model, state: &State, joint: JointId, name: &str) -> Result<f64> {
    state.check(model)?;
    let j = model.joint(joint)?;
    let k = j
        .coordinate_index(name)
        .ok_or_else(|| MultibodyError::InvalidCoordinate {
            element: "output",
            name: "coordinate".into(),
            joint: j.name.clone(),
            kind: j.kind(),
            problem: format!(
                "it has no coordinate '{name}' (it has: {})",
                j.coordinates()
                    .iter()
                    .map(|c| c.name)
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        })?;
    Ok(coordinate_value(model, state, model.joint_block(joint)?, k))
}
