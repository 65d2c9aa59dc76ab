//! One kinematic/inverse-dynamics step of a driven mechanism: predict the state
//! at the new time, assemble (chord Newton on the last factorisation), project
//! velocities, solve accelerations and reactions. About one numeric
//! factorisation per step; no allocation after the first step.

use super::assemble::{assemble, AssemblyOptions, AssemblyReport};
use super::dynamics::{inverse_dynamics, project_velocities};
use crate::math::exp_rotation;
use crate::model::Model;
use crate::state::State;
use crate::workspace::Workspace;
use crate::Result;

/// Moves the state to time `t` by a second-order Taylor prediction of poses and
/// a first-order prediction of velocities (on the Lie group for rotations).
pub fn predict(state: &mut State, t: f64) {
    let dt = t - state.time;
    for k in 0..state.position_w.len() {
        let (v, a) = (state.velocity_w[k], state.acceleration_w[k]);
        let (w, wd) = (state.angular_velocity_b[k], state.angular_acceleration_b[k]);
        state.position_w[k] += v * dt + 0.5 * a * dt * dt;
        state.velocity_w[k] = v + a * dt;
        state.orientation[k] = state.orientation[k] * exp_rotation(&(w * dt + 0.5 * wd * dt * dt));
        state.angular_velocity_b[k] = w + wd * dt;
    }
    state.time = t;
}

/// Predicts, assembles, projects velocities and solves inverse dynamics at time `t`.
pub fn inverse_dynamics_step(
    model: &Model,
    state: &mut State,
    ws: &mut Workspace,
    t: f64,
    options: &AssemblyOptions,
) -> Result<AssemblyReport> {
    predict(state, t);
    let mut opts = *options;
    opts.reuse_factorization = true;
    let report = assemble(model, state, ws, &opts)?;
    project_velocities(model, state, ws)?;
    inverse_dynamics(model, state, ws)?;
    Ok(report)
}
