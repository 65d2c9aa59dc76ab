//! Position analysis: Newton's method on Phi(q, t) = 0 over the Lie group of
//! body poses, each correction the mass-weighted least-norm solution of
//! G dq = -Phi from the KKT system. Detects dependent equations.

use super::evaluate::{commit_gear_angles, evaluate_rows, factorize_at, fill_matrix, max_residual};
use crate::error::EquationRef;
use crate::math::exp_rotation;
use crate::model::Model;
use crate::state::State;
use crate::workspace::Workspace;
use crate::{MultibodyError, Result};

/// What to do with dependent (redundant) constraint equations.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum RedundancyPolicy {
    /// Return [`MultibodyError::RedundantConstraints`] naming them (default).
    #[default]
    Error,
    /// Remove the dependent equations (their multipliers are set to zero). The
    /// motion is still exact; the reactions in the loop are one solution of
    /// many, and results say so ([`Workspace::reactions_unique`]).
    DropDependentRows,
}

/// Options of the position analysis.
#[derive(Debug, Clone, Copy)]
pub struct AssemblyOptions {
    /// Largest allowed absolute residual (metres, radians, or metres for gears).
    /// The floor is 16 machine epsilons of the largest centre-of-mass coordinate.
    pub tolerance: f64,
    /// Iteration limit.
    pub max_iterations: usize,
    /// Dependent equations.
    pub redundancy: RedundancyPolicy,
    /// Reuse the last factorisation for the corrections (a chord method: cheap
    /// when the start is close, as in a time step), falling back to full Newton
    /// when it does not contract fast enough.
    pub reuse_factorization: bool,
}

impl Default for AssemblyOptions {
    fn default() -> Self {
        AssemblyOptions {
            tolerance: 1e-12,
            max_iterations: 60,
            redundancy: RedundancyPolicy::Error,
            reuse_factorization: false,
        }
    }
}

/// What the position analysis did.
#[derive(Debug, Clone, PartialEq)]
pub struct AssemblyReport {
    /// Newton corrections applied.
    pub iterations: usize,
    /// Numeric factorisations used.
    pub factorizations: usize,
    /// Largest residual at the end.
    pub max_residual: f64,
    /// Equations dropped as dependent (only with `DropDependentRows`).
    pub dropped: Vec<EquationRef>,
}

fn equation_ref(model: &Model, row: usize, value: f64) -> EquationRef {
    let block = model
        .constraint_blocks()
        .iter()
        .find(|b| row >= b.first_row && row < b.first_row + b.rows)
        .expect("every row belongs to a block");
    EquationRef {
        element: model.owner_name(block.owner).to_string(),
        row: row - block.first_row,
        description: model.equation_description(block.owner, row - block.first_row),
        value,
    }
}

/// The largest residuals, worst first (allocates: error path only).
pub(crate) fn worst_equations(model: &Model, ws: &Workspace, count: usize) -> Vec<EquationRef> {
    let mut idx: Vec<usize> = (0..ws.rows.len()).filter(|&r| ws.row_active[r]).collect();
    idx.sort_by(|&a, &b| ws.rows[b].phi.abs().total_cmp(&ws.rows[a].phi.abs()));
    idx.into_iter()
        .take(count)
        .filter(|&r| ws.rows[r].phi.abs() > 0.0 || ws.rows[r].phi.is_nan())
        .map(|r| equation_ref(model, r, ws.rows[r].phi))
        .collect()
}

/// Applies the correction stored in `ws.rhs[..n]` scaled by `step`.
fn apply_correction(state: &mut State, ws: &Workspace, step: f64) {
    for k in 0..state.position_w.len() {
        let d = &ws.rhs[6 * k..6 * k + 6];
        state.position_w[k] += step * nalgebra::Vector3::new(d[0], d[1], d[2]);
        let rot = exp_rotation(&(step * nalgebra::Vector3::new(d[3], d[4], d[5])));
        state.orientation[k] = state.orientation[k] * rot;
    }
}

fn newton_rhs(ws: &mut Workspace) {
    let n = ws.pattern.n;
    ws.rhs[..n].fill(0.0);
    for (r, row) in ws.rows.iter().enumerate() {
        ws.rhs[n + r] = if ws.row_active[r] {
            -row.phi * ws.row_scale[r]
        } else {
            0.0
        };
    }
}

/// Assembles the mechanism at `state.time`: moves the poses of `state` onto the
/// constraints. Leaves the workspace factorised at the final configuration.
pub fn assemble(
    model: &Model,
    state: &mut State,
    ws: &mut Workspace,
    options: &AssemblyOptions,
) -> Result<AssemblyReport> {
    let f0 = ws.stats.factorizations;
    let mut chord = options.reuse_factorization && ws.factored_for.is_some();
    evaluate_rows(model, state, ws);
    let (mut res, _) = max_residual(ws);
    if !res.is_finite() {
        return Err(MultibodyError::NonFinite {
            what: "constraint residuals",
            time: state.time,
        });
    }
    // Below the round-off floor of the coordinates no residual can be reached:
    // 16 machine epsilons of the largest centre-of-mass coordinate (1e-14 m for
    // a 1 m machine; it matters only for kilometre-long chains).
    let extent = state
        .position_w
        .iter()
        .map(|p| p.amax())
        .fold(1.0, f64::max);
    let tolerance = options.tolerance.max(16.0 * f64::EPSILON * extent);
    let mut iterations = 0;
    while res > tolerance {
        if iterations >= options.max_iterations {
            return Err(MultibodyError::AssemblyFailed {
                iterations,
                max_residual: res,
                tolerance,
                worst: worst_equations(model, ws, 5),
            });
        }
        iterations += 1;
        if chord {
            // Row scales from the factorised configuration stay in ws.row_scale.
            newton_rhs(ws);
            ws.stats.solves += 1;
            ws.solver.solve_in_place(&ws.pattern, &mut ws.rhs);
            apply_correction(state, ws, 1.0);
            evaluate_rows(model, state, ws);
            let (new_res, _) = max_residual(ws);
            if !(new_res <= 0.25 * res) {
                chord = false; // not contracting fast: full Newton from here
            }
            res = new_res;
            continue;
        }
        fill_matrix(model, ws);
        ws.stats.factorizations += 1;
        ws.solver.factorize(&ws.pattern)?;
        ws.factored_for = None;
        newton_rhs(ws);
        ws.stats.solves += 1;
        ws.solver.solve_in_place(&ws.pattern, &mut ws.rhs);
        if ws.rhs.iter().any(|x| !x.is_finite()) {
            return Err(MultibodyError::NonFinite {
                what: "Newton correction",
                time: state.time,
            });
        }
        for k in 0..state.position_w.len() {
            ws.backup_position[k] = state.position_w[k];
            ws.backup_orientation[k] = state.orientation[k];
        }
        // Backtracking on the largest residual keeps rough starts from diverging.
        let mut step = 1.0;
        loop {
            apply_correction(state, ws, step);
            evaluate_rows(model, state, ws);
            let (new_res, _) = max_residual(ws);
            if new_res < res || step < 1.0 / 64.0 {
                res = new_res;
                break;
            }
            step *= 0.5;
            for k in 0..state.position_w.len() {
                state.position_w[k] = ws.backup_position[k];
                state.orientation[k] = ws.backup_orientation[k];
            }
        }
        if !res.is_finite() {
            return Err(MultibodyError::NonFinite {
                what: "constraint residuals",
                time: state.time,
            });
        }
    }
    commit_gear_angles(state, ws);
    // The rows were just evaluated at this configuration: fill and factorise.
    fill_matrix(model, ws);
    ws.stats.factorizations += 1;
    ws.solver.factorize(&ws.pattern)?;
    ws.factored_for = Some(super::evaluate::fingerprint(state));
    let first_check = !ws.redundancy_checked;
    check_rank(model, state, ws, options)?;
    Ok(AssemblyReport {
        iterations,
        factorizations: ws.stats.factorizations - f0,
        max_residual: res,
        dropped: if first_check {
            ws.dropped.clone()
        } else {
            Vec::new()
        },
    })
}

/// Finds equations whose pivots were regularised: dependent rows.
fn dependent_rows(ws: &Workspace) -> impl Iterator<Item = usize> + '_ {
    let n = ws.pattern.n;
    (0..ws.pattern.m)
        .filter(move |&r| ws.row_active[r] && ws.solver.is_dependent(&ws.pattern, n + r))
}

fn check_rank(
    model: &Model,
    state: &State,
    ws: &mut Workspace,
    options: &AssemblyOptions,
) -> Result<()> {
    if dependent_rows(ws).next().is_none() {
        ws.redundancy_checked = true;
        return Ok(());
    }
    let n = ws.pattern.n;
    let rows: Vec<usize> = dependent_rows(ws).collect();
    let eqs: Vec<EquationRef> = rows
        .iter()
        .map(|&r| equation_ref(model, r, ws.solver.pivot(n + r).abs()))
        .collect();
    if ws.redundancy_checked {
        return Err(MultibodyError::SingularConfiguration {
            time: state.time,
            equations: eqs,
        });
    }
    match options.redundancy {
        RedundancyPolicy::Error => Err(MultibodyError::RedundantConstraints { equations: eqs }),
        RedundancyPolicy::DropDependentRows => {
            for &r in &rows {
                ws.row_active[r] = false;
            }
            ws.dropped = eqs;
            ws.redundancy_checked = true;
            factorize_at(model, state, ws)?;
            if dependent_rows(ws).next().is_some() {
                let eqs = dependent_rows(ws)
                    .map(|r| equation_ref(model, r, ws.solver.pivot(n + r).abs()))
                    .collect();
                return Err(MultibodyError::SingularConfiguration {
                    time: state.time,
                    equations: eqs,
                });
            }
            Ok(())
        }
    }
}
