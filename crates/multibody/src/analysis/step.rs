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

/// Accelerations of earlier steps (newest first), from which the predictor
/// estimates the jerk and the snap by divided differences.
#[derive(Debug, Clone)]
pub struct AccelerationHistory {
    times: [Option<f64>; 2],
    linear: [Vec<Vec3>; 2],
    angular: [Vec<Vec3>; 2],
}

impl AccelerationHistory {
    /// An empty history for `nb` bodies.
    pub fn new(nb: usize) -> Self {
        AccelerationHistory {
            times: [None, None],
            linear: [vec![Vec3::zeros(); nb], vec![Vec3::zeros(); nb]],
            angular: [vec![Vec3::zeros(); nb], vec![Vec3::zeros(); nb]],
        }
    }

    /// Pushes the accelerations at time `t`.
    fn push(&mut self, t: f64, linear: &[Vec3], angular: &[Vec3]) {
        self.times.swap(0, 1);
        self.linear.swap(0, 1);
        self.angular.swap(0, 1);
        self.times[0] = Some(t);
        self.linear[0].copy_from_slice(linear);
        self.angular[0].copy_from_slice(angular);
    }
}

/// Moves the state to time `t` by a second-order Taylor prediction of poses and
/// a first-order prediction of velocities (on the Lie group for rotations).
pub fn predict(state: &mut State, t: f64) {
    predict_from_history(state, t, None);
}

/// Derivatives of a quantity at `t0` from its value there and at earlier times:
/// (first, second) derivative by divided differences, zero where unknown.
fn divided(t0: f64, x0: Vec3, times: &[Option<f64>; 2], xs: [Vec3; 2]) -> (Vec3, Vec3) {
    match *times {
        [Some(t1), Some(t2)] if t0 > t1 && t1 > t2 => {
            let (h1, h2) = (t0 - t1, t1 - t2);
            let d1 = (x0 - xs[0]) / h1;
            let d0 = (xs[0] - xs[1]) / h2;
            let f2 = (d1 - d0) / (h1 + h2);
            (d1 + f2 * h1, 2.0 * f2)
        }
        [Some(t1), _] if t0 > t1 => ((x0 - xs[0]) / (t0 - t1), Vec3::zeros()),
        _ => (Vec3::zeros(), Vec3::zeros()),
    }
}

/// The Taylor prediction, to fourth order in the step when the history holds
/// two earlier steps (jerk and snap from divided differences of the
/// accelerations), with the Magnus term `w x w' dt^3 / 12` for rotations.
fn predict_from_history(state: &mut State, t: f64, history: Option<&AccelerationHistory>) {
    let dt = t - state.time;
    let (dt2, dt3, dt4) = (dt * dt, dt * dt * dt, dt * dt * dt * dt);
    for k in 0..state.position_w.len() {
        let (v, a) = (state.velocity_w[k], state.acceleration_w[k]);
        let (w, wd) = (state.angular_velocity_b[k], state.angular_acceleration_b[k]);
        let ((j, s), (wdd, wddd)) = match history {
            Some(h) => (
                divided(state.time, a, &h.times, [h.linear[0][k], h.linear[1][k]]),
                divided(state.time, wd, &h.times, [h.angular[0][k], h.angular[1][k]]),
            ),
            None => (
                (Vec3::zeros(), Vec3::zeros()),
                (Vec3::zeros(), Vec3::zeros()),
            ),
        };
        state.position_w[k] += v * dt + 0.5 * a * dt2 + j * (dt3 / 6.0) + s * (dt4 / 24.0);
        state.velocity_w[k] = v + a * dt + 0.5 * j * dt2 + s * (dt3 / 6.0);
        let theta = w * dt
            + 0.5 * wd * dt2
            + wdd * (dt3 / 6.0)
            + wddd * (dt4 / 24.0)
            + w.cross(&wd) * (dt3 / 12.0);
        state.orientation[k] = state.orientation[k] * exp_rotation(&theta);
        state.angular_velocity_b[k] = w + wd * dt + 0.5 * wdd * dt2 + wddd * (dt3 / 6.0);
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
    predict_from_history(state, t, Some(&ws.history));
    // The accelerations of t_now (still in the state) join the history.
    ws.history
        .push(t_now, &state.acceleration_w, &state.angular_acceleration_b);
    let mut opts = *options;
    opts.reuse_factorization = true;
    let report = assemble(model, state, ws, &opts)?;
    project_velocities(model, state, ws)?;
    inverse_dynamics(model, state, ws)?;
    Ok(report)
}
