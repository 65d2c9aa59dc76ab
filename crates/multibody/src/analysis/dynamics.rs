//! Velocity projection, applied forces and inverse dynamics (accelerations and
//! multipliers), all with the factorisation of the current configuration.

pub(crate) use super::applied::generalized_forces;
use super::assemble::check_objects;
use super::evaluate::{evaluate_rates, motion_fingerprint};
use super::solution::Solution;
use crate::error::{Analysis, MultibodyError, Result};
use crate::math::Vec3;
use crate::model::Model;
use crate::state::State;
use crate::workspace::{RedundancyPolicy, Workspace};

/// Options of inverse dynamics (and of the velocity projection). None at
/// present: the redundancy policy is the workspace's
/// ([`Workspace::set_redundancy`]), so that these analyses follow the rows an
/// assembly dropped. Kept so that options can come without changing every call.
#[derive(Debug, Clone, Copy, Default)]
#[non_exhaustive]
pub struct InverseDynamicsOptions {}

/// Makes sure the factorisation belongs to `state` and to the policy (as
/// [`super::rank::ensure_factorized`], whose rank test assembles a nearby
/// configuration with [`super::assemble::probe`]).
pub(crate) fn ensure_factorized(
    model: &Model,
    state: &State,
    ws: &mut Workspace,
    redundancy: RedundancyPolicy,
    analysis: Analysis,
) -> Result<()> {
    super::rank::ensure_factorized(
        model,
        state,
        ws,
        redundancy,
        analysis,
        super::assemble::probe,
    )
}

/// Re-decides the dependent rows at `state` when the kept rows' falling
/// pivot is a dependency moving to another row, not a singular position
/// ahead (as [`super::rank::redecide_ahead`]); whether it did.
pub(crate) fn redecide_ahead(
    model: &Model,
    state: &State,
    ws: &mut Workspace,
    redundancy: RedundancyPolicy,
) -> Result<bool> {
    super::rank::redecide_ahead(
        model,
        state,
        ws,
        redundancy,
        Analysis::ForwardDynamics,
        super::assemble::probe,
    )
}

/// Checks that `state` and `ws` belong to `model` and makes sure the
/// factorisation is that of `state` under the options' policy: what the
/// velocity projection and inverse dynamics start from.
fn factorize_for_inverse_dynamics(
    model: &Model,
    state: &State,
    ws: &mut Workspace,
    _options: &InverseDynamicsOptions,
) -> Result<()> {
    check_objects(model, state, ws)?;
    let policy = ws.redundancy();
    ensure_factorized(model, state, ws, policy, Analysis::InverseDynamics)
}

/// Replaces the velocities of `state` by the consistent velocities closest to
/// them in the kinetic-energy norm: solves [M G^T; G 0][nu; mu] = [M nu_guess; b].
/// Free motions the constraints do not fix (a rod spinning between two ball
/// joints) keep the guess's value.
pub fn project_velocities(
    model: &Model,
    state: &mut State,
    ws: &mut Workspace,
    options: &InverseDynamicsOptions,
) -> Result<()> {
    factorize_for_inverse_dynamics(model, state, ws, options)?;
    project_velocities_factorized(model, state, ws)
}

/// [`project_velocities`] when the workspace is known to be factorised at
/// `state` (inside a step, right after the assembly).
pub(crate) fn project_velocities_factorized(
    model: &Model,
    state: &mut State,
    ws: &mut Workspace,
) -> Result<()> {
    let n = ws.kkt.n();
    for (k, b) in model.bodies().iter().enumerate() {
        let v = b.mass * state.velocity_w[k];
        let h = b.inertia_b * state.angular_velocity_b[k];
        ws.kkt.rhs_mut()[6 * k..6 * k + 6].copy_from_slice(&[v.x, v.y, v.z, h.x, h.y, h.z]);
    }
    for r in 0..ws.kkt.m() {
        ws.kkt.rhs_mut()[n + r] = ws.rows.vel_rhs_scaled()[r];
    }
    ws.kkt.solve_rhs();
    ws.kkt.touch();
    for k in 0..state.velocity_w.len() {
        let d = &ws.kkt.rhs()[6 * k..6 * k + 6];
        state.velocity_w[k] = Vec3::new(d[0], d[1], d[2]);
        state.angular_velocity_b[k] = Vec3::new(d[3], d[4], d[5]);
    }
    if ws.kkt.rhs()[..n].iter().any(|x| !x.is_finite()) {
        return Err(MultibodyError::NonFinite {
            what: "velocities",
            time: state.time,
            cause: super::diagnose::non_finite_cause(model, state, ws),
        });
    }
    Ok(())
}

/// Inverse dynamics at the current state (positions and velocities
/// consistent): solves [M G^T; G 0][nu_dot; lambda] = [Q; gamma], stores the
/// accelerations in `state`, and returns the solution, from which
/// reactions, efforts and relative motion are read.
pub fn inverse_dynamics<'a>(
    model: &'a Model,
    state: &'a mut State,
    ws: &'a mut Workspace,
    options: &InverseDynamicsOptions,
) -> Result<Solution<'a>> {
    factorize_for_inverse_dynamics(model, state, ws, options)?;
    inverse_dynamics_factorized(model, state, ws)?;
    super::rank::compute_null_vectors(model, ws);
    let solve = ws.kkt.solved();
    Ok(Solution::of_solve(model, state, ws, None, solve))
}

/// [`inverse_dynamics`] when the workspace is known to be factorised at
/// `state`, without the null directions of the dependent rows (one solve
/// each): an integrator's stages need none, the solutions handed to a
/// caller do ([`super::rank::compute_null_vectors`]).
pub(crate) fn inverse_dynamics_factorized(
    model: &Model,
    state: &mut State,
    ws: &mut Workspace,
) -> Result<()> {
    // Re-evaluate for gamma at the current velocities (positions are unchanged).
    evaluate_rates(model, state, ws);
    let n = ws.kkt.n();
    let m = ws.kkt.m();
    let rhs = ws.kkt.rhs_mut();
    generalized_forces(model, state, ws.rows.kin(), &mut rhs[..n]);
    for r in 0..m {
        rhs[n + r] = ws.rows.row_scale()[r] * ws.rows.gamma()[r];
    }
    let friction = !model.frictions().is_empty();
    if friction {
        ws.friction.q_base_mut().copy_from_slice(&rhs[..n]);
    }
    ws.kkt.solve_rhs();
    for r in 0..ws.kkt.m() {
        ws.rows.lambda_mut()[r] = ws.rows.row_scale()[r] * ws.kkt.rhs()[n + r];
    }
    if friction {
        super::friction::iterate(model, state, ws)?;
    }
    for k in 0..state.velocity_w.len() {
        let d = &ws.kkt.rhs()[6 * k..6 * k + 6];
        state.acceleration_w[k] = Vec3::new(d[0], d[1], d[2]);
        state.angular_acceleration_b[k] = Vec3::new(d[3], d[4], d[5]);
    }
    if ws.kkt.rhs().iter().any(|x| !x.is_finite()) {
        ws.kkt.set_solved(None);
        return Err(MultibodyError::NonFinite {
            what: "accelerations and multipliers",
            time: state.time,
            cause: super::diagnose::non_finite_cause(model, state, ws),
        });
    }
    ws.kkt.set_solved(Some(motion_fingerprint(state)));
    // The evaluation above, at this state, is the workspace's last.
    ws.rows.mark_kin_of_solve();
    Ok(())
}
