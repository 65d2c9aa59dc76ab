//! Energy bookkeeping: the power of applied forces, for balance checks.

use super::dynamics::generalized_forces;
use super::evaluate::{evaluate_rows, max_residual, update_kinematics};
use crate::model::Model;
use crate::state::State;
use crate::workspace::Workspace;

/// Power [W] of all applied forces and torques, gravity included (the gyroscopic
/// term does no work). Uses the workspace's buffers.
pub fn applied_power(model: &Model, state: &State, ws: &mut Workspace) -> f64 {
    update_kinematics(state, ws);
    let n = ws.pattern.n;
    let mut q = std::mem::take(&mut ws.rhs);
    q[..n].fill(0.0);
    generalized_forces(model, state, ws, &mut q[..n]);
    let mut p = 0.0;
    for (k, b) in model.bodies().iter().enumerate() {
        let w = state.angular_velocity_b[k];
        let gyro = -w.cross(&(b.inertia_b * w));
        for a in 0..3 {
            p += q[6 * k + a] * state.velocity_w[k][a] + (q[6 * k + 3 + a] - gyro[a]) * w[a];
        }
    }
    ws.rhs = q;
    p
}

/// Largest absolute constraint residual at `state`.
pub fn constraint_residual_norm(model: &Model, state: &State, ws: &mut Workspace) -> f64 {
    evaluate_rows(model, state, ws);
    max_residual(ws).0
}
