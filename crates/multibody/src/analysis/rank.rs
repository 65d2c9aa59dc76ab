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

use super::evaluate::{evaluate_rows, fill_matrix, fingerprint, scaled_row, Metric};
use super::singular::{singular_rows, ProbeAssembly};
use crate::error::{Analysis, EquationRef, MultibodyError, Result};
use crate::kkt::FactorError;
use crate::model::{Model, MAX_CONSTRAINT_BODIES};
use crate::state::State;
use crate::workspace::RedundancyPolicy;
use crate::workspace::Workspace;

/// A factorisation error named with the model's unknowns.
pub(crate) fn factor_error(model: &Model, e: FactorError) -> MultibodyError {
    MultibodyError::LinearSolver(match e.unknown {
        Some(u) => format!("{} at {}", e.problem, model.unknown_name(u)),
        None => e.problem.to_string(),
    })
}

/// Numeric factorisation of the current matrix values (regularised or not).
fn factorize(model: &Model, ws: &mut Workspace, regularize: bool) -> Result<()> {
    ws.kkt
        .factorize(regularize)
        .map_err(|e| factor_error(model, e))
}

/// Refills and factorises the matrix of the rows' current evaluation in
/// the unit metric of the rank test (the body blocks are left in it: write
/// the masses back before the next factorisation of the dynamics).
pub(crate) fn factorize_unit_metric(model: &Model, ws: &mut Workspace) -> Result<()> {
    ws.kkt.write_body_blocks(model, Metric::Unit);
    fill_matrix(model, ws, Metric::Unit);
    factorize(model, ws, true)
}

/// Refills and factorises the matrix of the rows' current evaluation for a
/// Newton correction of the assembly: the factorisation belongs to no
/// configuration a later analysis may reuse.
pub(crate) fn factorize_for_newton(model: &Model, ws: &mut Workspace) -> Result<()> {
    fill_matrix(model, ws, Metric::Mass);
    factorize(model, ws, true)?;
    ws.kkt.set_factored_for(None);
    Ok(())
}

/// Makes sure the factorisation belongs to `state` and to the policy
/// (evaluates the rows and refactorises if not).
pub(crate) fn ensure_factorized(
    model: &Model,
    state: &State,
    ws: &mut Workspace,
    redundancy: RedundancyPolicy,
    analysis: Analysis,
    probe: ProbeAssembly,
) -> Result<()> {
    let dropped = ws.rows.any_dropped();
    let policy_holds = ws.rows.dependent().is_empty()
        || (redundancy == RedundancyPolicy::DropDependentRows && dropped);
    if ws.kkt.factored_for() != Some(fingerprint(state)) || !policy_holds {
        evaluate_rows(model, state, ws);
        factorize_checked(model, state, ws, redundancy, analysis, probe)?;
    }
    Ok(())
}

/// The equations a mass-free factorisation finds dependent at the rows'
/// current evaluation (every equation taken into account, dropped or not).
fn dependent_without_masses(model: &Model, ws: &mut Workspace) -> Result<Vec<usize>> {
    ws.kkt.count_rank_test();
    let all = vec![true; ws.rows.row_active().len()];
    let saved = ws.rows.replace_active(all);
    let result = factorize_unit_metric(model, ws);
    let rows = (0..ws.kkt.m())
        .filter(|&r| ws.kkt.is_dependent_row(r))
        .collect();
    ws.rows.replace_active(saved);
    ws.kkt.write_body_blocks(model, Metric::Mass);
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
    ws.kkt.set_factored_for(None);
    MultibodyError::SingularConfiguration {
        time: state.time,
        equations,
        elements,
    }
}

fn references(model: &Model, ws: &Workspace, rows: &[usize]) -> Vec<EquationRef> {
    rows.iter()
        .map(|&r| model.equation_ref(r, ws.kkt.row_pivot(r).abs()))
        .collect()
}

/// Fills and factorises the dynamics at `state` (rows already evaluated
/// there) and makes the factorisation trustworthy:
///
/// * on the first call, and whenever a pivot vanishes, the equations are
///   tested for dependency without the masses; as many dependent equations
///   as before but other ones are the dependency moving along the motion
///   (the rows are re-decided), more than before a singular configuration;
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
    probe: ProbeAssembly,
) -> Result<()> {
    let detects = ws.kkt.detects_dependency();
    apply_policy(model, ws, policy, analysis)?;
    fill_matrix(model, ws, Metric::Mass);
    factorize(model, ws, true)?;
    ws.kkt.set_factored_for(Some(fingerprint(state)));
    let (suspicious, mut smallest) = ws.kkt.row_pivot_summary(ws.rows.row_active());
    if detects && (!ws.kkt.rank_tested() || suspicious) {
        let found = dependent_without_masses(model, ws)?;
        if !ws.kkt.rank_tested() {
            // Dependent here but not nearby: a singular position, not redundancy.
            let singular = if found.is_empty() || ws.kkt.probing() {
                Vec::new()
            } else {
                singular_rows(model, state, &found, probe)
            };
            if !singular.is_empty() {
                let redundant: Vec<usize> = found
                    .iter()
                    .copied()
                    .filter(|r| !singular.contains(r))
                    .collect();
                return Err(singular_position(model, state, ws, &singular, &redundant));
            }
            ws.kkt.set_rank_tested();
            ws.rows.replace_dependent(found);
        } else if found.iter().any(|r| !ws.rows.dependent().contains(r)) {
            let known = ws.rows.dependent().len();
            let choice = if found.len() <= known {
                // As many dependent rows as before, but others: the
                // dependency moved along the motion (Bricard's loop).
                Some(found.clone())
            } else if found.len() == known + 1 {
                // One more small pivot: the dependency moving across the
                // elimination order, or a rank lost here.
                well_conditioned_choice(model, ws, &found)?.map(|(_, rows)| rows)
            } else {
                None
            };
            match choice {
                Some(rows) => {
                    ws.kkt.count_redecision();
                    ws.rows.redecide(rows);
                }
                None => {
                    let new: Vec<usize> = found
                        .into_iter()
                        .filter(|r| !ws.rows.dependent().contains(r))
                        .collect();
                    return Err(singular_position(model, state, ws, &new, &[]));
                }
            }
        }
        apply_policy(model, ws, policy, analysis)?;
        fill_matrix(model, ws, Metric::Mass);
        factorize(model, ws, true)?;
        if ws.kkt.row_pivot_summary(ws.rows.row_active()).0 {
            // Independent equations whose pivots vanish with these masses.
            factorize(model, ws, false)?;
        }
        ws.kkt.set_factored_for(Some(fingerprint(state)));
        smallest = ws.kkt.row_pivot_summary(ws.rows.row_active()).1;
    }
    ws.kkt.choose_refinement(smallest);
    Ok(())
}

/// Where the smallest pivot of the kept equations falls toward zero, tells
/// a dependency about to move to another row from a singular position
/// ahead, and in the first case re-decides the dependent rows now, at
/// `state` (rows evaluated there), before the pivot vanishes. Returns
/// whether it re-decided (the dynamics then refactorised at `state`).
///
/// Along Bricard's loop the rank of all the equations stays that of the
/// mechanism: the rows kept lose rank at some time only because the row
/// dropped for the redundancy no longer carries the dependency, and
/// dropping another row keeps the rest well conditioned. At a singular
/// position (the N-four-bar with its bars level) the rank of all the
/// equations falls, and every choice of dropped rows falls with it. The
/// test: of the equations with the smallest pivots in a mass-free
/// factorisation of all of them, one more than the redundancy, the choice
/// of dropped rows that leaves the others the largest smallest pivot
/// ([`well_conditioned_choice`]); it is taken when that pivot is
/// [`MOVING_GAIN`] times the present choice's or more.
pub(crate) fn redecide_ahead(
    model: &Model,
    state: &State,
    ws: &mut Workspace,
    policy: RedundancyPolicy,
    analysis: Analysis,
    probe: ProbeAssembly,
) -> Result<bool> {
    let known = ws.rows.dependent().to_vec();
    if known.is_empty() || policy != RedundancyPolicy::DropDependentRows {
        return Ok(false);
    }
    ws.kkt.count_rank_test();
    let result = factorize_unit_metric(model, ws);
    let present = ws.kkt.row_pivot_summary(ws.rows.row_active()).1;
    let all = vec![true; ws.rows.row_active().len()];
    let saved = ws.rows.replace_active(all);
    let result = result.and_then(|_| {
        ws.kkt.count_rank_test();
        factorize_unit_metric(model, ws)
    });
    let mut by_pivot: Vec<(f64, usize)> = (0..ws.kkt.m())
        .map(|r| (ws.kkt.row_pivot(r).abs(), r))
        .collect();
    ws.rows.replace_active(saved);
    ws.kkt.write_body_blocks(model, Metric::Mass);
    ws.kkt.set_factored_for(None);
    result?;
    by_pivot.sort_by(|a, b| a.0.total_cmp(&b.0));
    let found: Vec<usize> = by_pivot.iter().take(known.len() + 1).map(|p| p.1).collect();
    let choice = well_conditioned_choice(model, ws, &found)?;
    let moved = match choice {
        // As many rows as `known`: the same choice unless one is new.
        Some((smallest, rows))
            if smallest >= MOVING_GAIN * present && rows.iter().any(|r| !known.contains(r)) =>
        {
            ws.kkt.count_redecision();
            ws.rows.redecide(rows);
            true
        }
        _ => false,
    };
    evaluate_rows(model, state, ws);
    factorize_checked(model, state, ws, policy, analysis, probe)?;
    Ok(moved)
}

/// How much larger the smallest pivot of another choice of dropped rows
/// must be than the present one's for [`redecide_ahead`] to call the
/// falling pivot a dependency moving. On Bricard's loop, when the falling
/// pivot is announced, the present choice's is 4e-3 to 3e-2 while the
/// other keeps 0.12 to 0.27 (16 to 28 times more, and more as the pivot
/// falls); at A02's singular positions every other choice leaves a
/// vanishing pivot and the best is the present one (ratio 1).
const MOVING_GAIN: f64 = 4.0;

/// Of the equations `found` dependent in the rank test's order, one more
/// than the redundancy of the mechanism: the rows to drop, all of `found`
/// but one, that leave the others with the largest smallest pivot (unit
/// metric), if none of their pivots vanishes; `None` if every choice
/// leaves one that does (a rank lost at this configuration).
///
/// The test eliminates the rows in a fixed order, so the dependency's
/// last row takes the zero pivot however little it takes part: where the
/// dependency moves from one row to another (Bricard's loop, at
/// t = 1.248 s, from `pin_2[4]` to `pin_2[3]`), the row leaving it is
/// still exactly dependent while the one joining it is nearly so (pivot
/// 3e-9 below the 2e-8 of a dependent row). The rank of all the rows is
/// still theirs less the redundancy there, which one choice of dropped
/// rows shows: dropping the row that takes a large part leaves the others
/// well conditioned. At a singular position (the N-four-bar with its bars
/// level) no choice does, the rows having lost rank.
fn well_conditioned_choice(
    model: &Model,
    ws: &mut Workspace,
    found: &[usize],
) -> Result<Option<(f64, Vec<usize>)>> {
    let saved = ws.rows.row_active().to_vec();
    let mut best: Option<(f64, Vec<usize>)> = None;
    let mut result = Ok(());
    for keep in found {
        ws.kkt.count_rank_test();
        let drop: Vec<usize> = found.iter().copied().filter(|r| r != keep).collect();
        let mut active = vec![true; saved.len()];
        for &r in &drop {
            active[r] = false;
        }
        ws.rows.replace_active(active);
        if let Err(e) = factorize_unit_metric(model, ws) {
            result = Err(e);
            break;
        }
        let (vanishes, smallest) = ws.kkt.row_pivot_summary(ws.rows.row_active());
        if !vanishes && best.as_ref().is_none_or(|(s, _)| smallest > *s) {
            best = Some((smallest, drop));
        }
    }
    ws.rows.replace_active(saved);
    ws.kkt.write_body_blocks(model, Metric::Mass);
    ws.kkt.set_factored_for(None);
    result.map(|_| best)
}

/// Applies the policy to the known dependent equations: an error, or the
/// rows made inactive. Returns whether the active set changed.
fn apply_policy(
    model: &Model,
    ws: &mut Workspace,
    policy: RedundancyPolicy,
    analysis: Analysis,
) -> Result<bool> {
    if ws.rows.dependent().is_empty() {
        return Ok(false);
    }
    match policy {
        RedundancyPolicy::Error => Err(MultibodyError::RedundantConstraints {
            equations: ws
                .rows
                .dependent()
                .iter()
                .map(|&r| model.equation_ref(r, 0.0))
                .collect(),
            analysis,
        }),
        RedundancyPolicy::DropDependentRows => {
            let mut changed = false;
            for i in 0..ws.rows.dependent().len() {
                let r = ws.rows.dependent()[i];
                changed |= ws.rows.set_active(r, false);
            }
            Ok(changed)
        }
    }
}

/// The joints and drivers whose equations make up the dependency of each
/// of `rows` at the rows' current evaluation (error path; allocates), in
/// the model's order; the redundant rows `redundant` and those already
/// dropped stay out of the solves.
pub(crate) fn involved(
    model: &Model,
    ws: &mut Workspace,
    rows: &[usize],
    redundant: &[usize],
) -> Vec<String> {
    let saved_active = ws.rows.row_active().to_vec();
    let saved_dependent = ws.rows.replace_dependent(rows.to_vec());
    for &r in rows.iter().chain(redundant) {
        ws.rows.set_active(r, false);
    }
    let mut part = vec![false; ws.kkt.m()];
    if factorize_unit_metric(model, ws).is_ok() {
        compute_null_vectors(model, ws);
        for v in ws.rows.null_vectors().chunks(ws.kkt.m()) {
            let largest = v.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
            for (r, x) in v.iter().enumerate() {
                part[r] |= x.abs() > 1e-8 * largest;
            }
        }
    }
    for &r in rows {
        part[r] = true;
    }
    ws.kkt.write_body_blocks(model, Metric::Mass);
    ws.rows.replace_active(saved_active);
    ws.rows.replace_dependent(saved_dependent);
    ws.rows.clear_null_vectors();
    ws.kkt.set_factored_for(None);
    let mut names: Vec<String> = Vec::new();
    for (r, _) in part.iter().enumerate().filter(|(_, p)| **p) {
        let name = model.equation_ref(r, 0.0).element;
        if !names.contains(&name) {
            names.push(name);
        }
    }
    names
}

/// The null directions of the dependent rows for a solution an integrator
/// hands to its caller, computed once per set of dependent rows (they are
/// cleared when the set changes) rather than at every output: they cost one
/// solve per dependent row, which made the outputs of a redundant model
/// grow as the square of its loops. What they decide is which reaction
/// components are unique, a matter of which rows share a dependency, not
/// of the values along the motion; the reactions themselves are those of
/// each output's state.
pub(crate) fn prepare_report(model: &Model, ws: &mut Workspace) {
    if !ws.rows.dependent().is_empty() && ws.rows.null_vectors().is_empty() {
        compute_null_vectors(model, ws);
    }
}

/// For each dependent (dropped) equation d, the multiplier direction that
/// leaves every generalised force unchanged: `v_d = 1` and `v_s = -a_s` with
/// `G_d = sum_s a_s G_s` over the active equations (one KKT solve each, with
/// the dependent rows removed). Stored in the workspace, one row of m
/// values per dependent equation.
pub(crate) fn compute_null_vectors(model: &Model, ws: &mut Workspace) {
    let (n, m) = (ws.kkt.n(), ws.kkt.m());
    ws.rows.clear_null_vectors();
    for i in 0..ws.rows.dependent().len() {
        let d = ws.rows.dependent()[i];
        let (pattern, rhs) = ws.kkt.pattern_and_rhs_mut();
        rhs.fill(0.0);
        let block = model.block_of_row(d);
        let nb = block.bodies.len();
        let base = block.jac_offset + (d - block.first_row) * nb;
        for &(k, local) in pattern.row_bodies(d) {
            let (k, jac) = (k as usize, &ws.rows.jac()[base + local as usize]);
            let ang_b = ws.rows.kin()[k].rot_wb.transpose() * jac.ang_w;
            for a in 0..3 {
                rhs[6 * k + a] = jac.lin_w[a];
                rhs[6 * k + 3 + a] = ang_b[a];
            }
        }
        ws.kkt.solve_rhs();
        let solved = ws.kkt.rhs();
        let (v, active, scale) = ws.rows.push_null_vector();
        for r in 0..m {
            v[r] = if r == d {
                1.0
            } else if active[r] {
                -scale[r] * solved[n + r]
            } else {
                0.0
            };
        }
    }
}

/// A dropped row is exchanged for an active one only when that one's
/// coefficient in the dependency is this many times larger: a margin
/// against exchanging back and forth where two take equal parts.
const EXCHANGE_MARGIN: f64 = 2.0;

/// Re-decides the dropped rows at `state` for the conditioning of those
/// kept, and returns whether they changed. The rank test drops the last
/// row of each dependency in its fixed elimination order, and keeps that
/// choice until a pivot vanishes; along a motion a dropped row's part in
/// its dependency can shrink towards zero (Bricard's loop), leaving the
/// active rows nearly dependent long before any pivot vanishes: an
/// implicit step whose end lies beyond that point cannot converge with
/// them. Here each dependency is written over rows of unit norm (unit
/// metric), `g_d = sum_s c_s g_s`, from the null directions of the present
/// choice, and the dropped rows are chosen by elimination with complete
/// pivoting over the coefficients: each dependency drops the row with the
/// largest part in it (a present choice is kept unless another row's part
/// is [`EXCHANGE_MARGIN`] times larger), so that no kept row's part is
/// larger than the dropped one's. Allocates (rare: the caller's step
/// failed).
pub(crate) fn redecide_for_conditioning(
    model: &Model,
    state: &State,
    ws: &mut Workspace,
) -> Result<bool> {
    if ws.rows.dependent().is_empty() {
        return Ok(false);
    }
    evaluate_rows(model, state, ws);
    ws.kkt.count_rank_test();
    let factorized = factorize_unit_metric(model, ws);
    let chosen = factorized.map(|_| {
        compute_null_vectors(model, ws);
        exchanged_rows(model, ws)
    });
    ws.kkt.write_body_blocks(model, Metric::Mass);
    ws.kkt.set_factored_for(None);
    let old = ws.rows.dependent().to_vec();
    let new = chosen?;
    if new.iter().all(|r| old.contains(r)) {
        return Ok(false);
    }
    ws.kkt.count_redecision();
    ws.rows.redecide(new);
    for i in 0..ws.rows.dependent().len() {
        let r = ws.rows.dependent()[i];
        ws.rows.set_active(r, false);
    }
    Ok(true)
}

/// The rows to drop by elimination with complete pivoting over the
/// dependencies' coefficients on rows of unit norm (see
/// [`redecide_for_conditioning`]; the rows evaluated, the unit metric
/// factorised and the null directions of the present choice computed).
fn exchanged_rows(model: &Model, ws: &mut Workspace) -> Vec<usize> {
    let m = ws.kkt.m();
    let dependent = ws.rows.dependent().to_vec();
    let mut coef = [[0.0; 6]; MAX_CONSTRAINT_BODIES];
    // A dropped row's scale is not the factorisation's (it had none there).
    let mut scale = ws.rows.row_scale().to_vec();
    for &d in &dependent {
        let block = model.block_of_row(d);
        let base = block.jac_offset + (d - block.first_row) * block.bodies.len();
        let (pattern, _) = ws.kkt.pattern_and_rhs_mut();
        scale[d] = scaled_row::<false>(
            model,
            ws.rows.kin(),
            &ws.rows.jac()[base..],
            ws.rows.inv_inertia(),
            pattern.row_bodies(d),
            &mut coef,
        );
    }
    // w[i][r]: row r's part in dependency i on unit rows, 1 for its own row.
    let mut w: Vec<Vec<f64>> = ws
        .rows
        .null_vectors()
        .chunks(m)
        .zip(&dependent)
        .map(|(v, &d)| {
            (0..m)
                .map(|r| match scale[r] {
                    0.0 => 0.0,
                    s => scale[d] * v[r] / s,
                })
                .collect()
        })
        .collect();
    let mut was_dropped = vec![false; m];
    for &d in &dependent {
        was_dropped[d] = true;
    }
    let mut chosen = vec![false; m];
    let mut open: Vec<usize> = (0..w.len()).collect();
    while !open.is_empty() {
        let (mut best, mut at) = (0.0, (open[0], dependent[open[0]]));
        for &i in &open {
            for (r, x) in w[i].iter().enumerate() {
                let weight = if was_dropped[r] { EXCHANGE_MARGIN } else { 1.0 };
                if !chosen[r] && x.abs() * weight > best {
                    (best, at) = (x.abs() * weight, (i, r));
                }
            }
        }
        let (i, r) = at;
        open.retain(|&j| j != i);
        let pivot_row = std::mem::take(&mut w[i]);
        for &j in &open {
            let f = w[j][r] / pivot_row[r];
            if f != 0.0 && f.is_finite() {
                for (x, p) in w[j].iter_mut().zip(&pivot_row) {
                    *x -= f * p;
                }
            }
        }
        chosen[r] = true;
    }
    (0..m).filter(|&r| chosen[r]).collect()
}
