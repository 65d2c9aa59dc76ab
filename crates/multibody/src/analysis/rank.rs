//! Which equations depend on the others, decided by the constraint equations
//! alone, and what a factorisation of the dynamics needs to be exact.
//!
//! The dependency test factorises the KKT matrix with a unit metric in place
//! of the masses (mass 1 and inertia `L^2` for every body, L the model's
//! length scale), rows scaled to a unit diagonal of `G W^-1 G^T`: its pivots
//! measure how far each equation is from the span of those eliminated
//! before it, in a measure that is dimensionless and free of the masses, so
//! that neither a mass ratio of 1e12 nor the unit of length changes which
//! equations are called dependent.
//!
//! The factorisation of the dynamics (with the masses) then only has to be
//! accurate: where a mass ratio makes one of its pivots vanish although the
//! equations are independent, it is repeated without regularisation and the
//! solves are refined in extended precision ([`crate::kkt::refine`]).

use super::evaluate::{fill_matrix, fingerprint, write_body_blocks, Metric};
use super::singular::{involved, singular_rows};
use crate::analysis::assemble::RedundancyPolicy;
use crate::error::{Analysis, EquationRef, MultibodyError, Result};
use crate::kkt::refine::{REFINE_BELOW, SPREAD_REFINE_ABOVE};
use crate::kkt::FactorError;
use crate::model::Model;
use crate::state::State;
use crate::workspace::Workspace;

/// A factorisation error named with the model's unknowns.
pub(crate) fn factor_error(model: &Model, e: FactorError) -> MultibodyError {
    MultibodyError::LinearSolver(match e.unknown {
        Some(u) => format!("{} at {}", e.problem, model.unknown_name(u)),
        None => e.problem.to_string(),
    })
}

/// Numeric factorisation of the current matrix values (regularised or not).
pub(crate) fn factorize(model: &Model, ws: &mut Workspace, regularize: bool) -> Result<()> {
    ws.stats.factorizations += 1;
    ws.generation += 1;
    ws.solver
        .factorize(&ws.pattern, regularize)
        .map_err(|e| factor_error(model, e))
}

/// Whether the pivot of equation `r` was regularised.
fn regularised(ws: &Workspace, r: usize) -> bool {
    ws.solver.is_dependent(&ws.pattern, ws.pattern.n + r)
}

/// The equations a mass-free factorisation finds dependent at the rows'
/// current evaluation (every equation taken into account, dropped or not).
fn dependent_without_masses(model: &Model, ws: &mut Workspace) -> Result<Vec<usize>> {
    ws.stats.rank_tests += 1;
    let saved = std::mem::take(&mut ws.row_active);
    ws.row_active = vec![true; saved.len()];
    write_body_blocks(model, ws, Metric::Unit);
    fill_matrix(model, ws, Metric::Unit);
    let result = factorize(model, ws, true);
    let rows = (0..ws.pattern.m).filter(|&r| regularised(ws, r)).collect();
    ws.row_active = saved;
    write_body_blocks(model, ws, Metric::Mass);
    result.map(|_| rows)
}

/// The error of equations `rows` that lost their rank at `state`, beside
/// the `redundant` ones (the pivots are read before the joints involved
/// are found, which refactorises).
fn singular_position(
    model: &Model,
    state: &State,
    ws: &mut Workspace,
    rows: &[usize],
    redundant: &[usize],
) -> MultibodyError {
    let equations = references(model, ws, rows);
    let elements = involved(model, ws, rows, redundant);
    ws.factored_for = None;
    MultibodyError::SingularConfiguration {
        time: state.time,
        equations,
        elements,
    }
}

fn references(model: &Model, ws: &Workspace, rows: &[usize]) -> Vec<EquationRef> {
    rows.iter()
        .map(|&r| model.equation_ref(r, ws.solver.pivot(ws.pattern.n + r).abs()))
        .collect()
}

/// Fills and factorises the dynamics at `state` (rows already evaluated
/// there) and makes the factorisation trustworthy:
///
/// * on the first call, and whenever a pivot vanishes, the equations are
///   tested for dependency without the masses; dependent equations found
///   later than the first test are a singular configuration;
/// * dependent equations are an error under [`RedundancyPolicy::Error`]
///   (naming the option of `analysis`), or dropped under
///   [`RedundancyPolicy::DropDependentRows`];
/// * a vanishing pivot of an independent equation (a mass ratio) is
///   refactorised without regularisation, and solves are refined when any
///   pivot is small.
pub(crate) fn factorize_checked(
    model: &Model,
    state: &State,
    ws: &mut Workspace,
    policy: RedundancyPolicy,
    analysis: Analysis,
) -> Result<()> {
    let detects = ws.solver.detects_dependency();
    apply_policy(model, ws, policy, analysis)?;
    fill_matrix(model, ws, Metric::Mass);
    factorize(model, ws, true)?;
    ws.factored_for = Some(fingerprint(state));
    let (suspicious, mut smallest) = ws.solver.row_pivot_summary(&ws.pattern, &ws.row_active);
    if detects && (!ws.rank_tested || suspicious) {
        let found = dependent_without_masses(model, ws)?;
        if !ws.rank_tested {
            // Dependent here but not nearby: a singular position, not redundancy.
            let singular = if found.is_empty() || ws.probing {
                Vec::new()
            } else {
                singular_rows(model, state, &found)
            };
            if !singular.is_empty() {
                let redundant: Vec<usize> = found
                    .iter()
                    .copied()
                    .filter(|r| !singular.contains(r))
                    .collect();
                return Err(singular_position(model, state, ws, &singular, &redundant));
            }
            ws.rank_tested = true;
            ws.dependent = found;
        } else {
            let new: Vec<usize> = found
                .into_iter()
                .filter(|r| !ws.dependent.contains(r))
                .collect();
            if !new.is_empty() {
                return Err(singular_position(model, state, ws, &new, &[]));
            }
        }
        apply_policy(model, ws, policy, analysis)?;
        fill_matrix(model, ws, Metric::Mass);
        factorize(model, ws, true)?;
        if ws.solver.row_pivot_summary(&ws.pattern, &ws.row_active).0 {
            // Independent equations whose pivots vanish with these masses.
            factorize(model, ws, false)?;
        }
        ws.factored_for = Some(fingerprint(state));
        smallest = ws.solver.row_pivot_summary(&ws.pattern, &ws.row_active).1;
    }
    ws.refine = smallest < REFINE_BELOW || ws.mass_spread > SPREAD_REFINE_ABOVE;
    Ok(())
}

/// Applies the policy to the known dependent equations: an error, or the
/// rows made inactive. Returns whether the active set changed.
fn apply_policy(
    model: &Model,
    ws: &mut Workspace,
    policy: RedundancyPolicy,
    analysis: Analysis,
) -> Result<bool> {
    if ws.dependent.is_empty() {
        return Ok(false);
    }
    match policy {
        RedundancyPolicy::Error => Err(MultibodyError::RedundantConstraints {
            equations: ws
                .dependent
                .iter()
                .map(|&r| model.equation_ref(r, 0.0))
                .collect(),
            analysis,
        }),
        RedundancyPolicy::DropDependentRows => {
            let mut changed = false;
            for &r in &ws.dependent {
                changed |= std::mem::replace(&mut ws.row_active[r], false);
            }
            Ok(changed)
        }
    }
}
