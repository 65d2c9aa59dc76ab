//! One kinematic/inverse-dynamics step of a driven mechanism: predict the state
//! at the new time, assemble (chord Newton on the last factorisation), project
//! velocities, solve accelerations and reactions. About one numeric
//! factorisation per step; no allocation after the first step.

use super::assemble::{assemble, AssemblyOptions, AssemblyReport};
use super::dynamics::{inverse_dynamics, project_velocities};
use crate::math::{exp_rotation, Vec3};
use crate::model::Model;
use crate::state::State;
use crate::workspace::Workspace;
use crate::Result;

/// Moves the state to time `t` by a second-order Taylor prediction of poses and
/// a first-order prediction of velocities (on the Lie group for rotations).
pub fn predict(state: &mut State, t: f64) {
    predict_with_jerk(state, t, None);
}

/// As [`predict`], one order higher when the previous step's accelerations are
/// given (`(acceleration_w, angular_acceleration_b, time)`): the jerk is their
/// finite difference. The rotation vector includes the third-order Magnus term
/// `w x w' dt^3 / 12` of q' = q (0, w / 2).
fn predict_with_jerk(state: &mut State, t: f64, previous: Option<(&[Vec3], &[Vec3], f64)>) {
    let dt = t - state.time;
    let inv = previous
        .map(|(_, _, tp)| state.time - tp)
        .filter(|h| *h > 0.0)
        .map(|h| 1.0 / h);
    for k in 0..state.position_w.len() {
        let (v, a) = (state.velocity_w[k], state.acceleration_w[k]);
        let (w, wd) = (state.angular_velocity_b[k], state.angular_acceleration_b[k]);
        let (j, wdd) = match (previous, inv) {
            (Some((pa, pw, _)), Some(s)) => ((a - pa[k]) * s, (wd - pw[k]) * s),
            _ => (Vec3::zeros(), Vec3::zeros()),
        };
        let (dt2, dt3) = (dt * dt, dt * dt * dt);
        state.position_w[k] += v * dt + 0.5 * a * dt2 + j * (dt3 / 6.0);
        state.velocity_w[k] = v + a * dt + 0.5 * j * dt2;
        state.orientation[k] = state.orientation[k]
            * exp_rotation(
                &(w * dt + 0.5 * wd * dt2 + wdd * (dt3 / 6.0) - w.cross(&wd) * (dt3 / 12.0)),
            );
        state.angular_velocity_b[k] = w + wd * dt + 0.5 * wdd * dt2;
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
    let t_now = state.time;
    let previous = ws.previous_time.map(|tp| {
        (
            &ws.previous_acceleration_w[..],
            &ws.previous_angular_acceleration_b[..],
            tp,
        )
    });
    predict_with_jerk(state, t, previous);
    ws.previous_acceleration_w
        .copy_from_slice(&state.acceleration_w);
    ws.previous_angular_acceleration_b
        .copy_from_slice(&state.angular_acceleration_b);
    ws.previous_time = Some(t_now);
    let mut opts = *options;
    opts.reuse_factorization = true;
    let report = assemble(model, state, ws, &opts)?;
    project_velocities(model, state, ws)?;
    inverse_dynamics(model, state, ws)?;
    Ok(report)
}
