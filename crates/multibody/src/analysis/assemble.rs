//! Position analysis: Newton's method on Phi(q, t) = 0 over the Lie group of
//! body poses, each correction the mass-weighted least-norm solution of
//! G dq = -Phi from the KKT system. Detects dependent equations.

use super::evaluate::{commit_memory, evaluate_rows, max_residual};
use super::rank::{factorize_checked, factorize_for_newton};
use crate::error::{Analysis, EquationRef, MultibodyError, Result};
use crate::math::exp_rotation;
use crate::model::Model;
use crate::state::State;
use crate::workspace::Workspace;

pub use crate::workspace::RedundancyPolicy;

/// A tolerance on lengths, in one of two meanings, so that the choice is
/// written where the number is.
///
/// ```compile_fail
/// // A bare number does not say whether it is metres or a fraction of L.
/// let options = multibody::analysis::AssemblyOptions { length_tolerance: 1e-11, ..Default::default() };
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LengthTolerance {
    /// A fraction of the model's length scale L ([`Model::length_scale`]: the
    /// largest distance of a marker from its body's centre of mass): the
    /// same digits whatever the unit of length, but adding a marker with a
    /// longer arm lengthens L and loosens the tolerance with it.
    Relative(f64),
    /// In the model's unit of length, whatever its markers.
    Absolute(f64),
}

impl LengthTolerance {
    /// The tolerance in the model's unit of length.
    pub fn in_model_units(self, model: &Model) -> f64 {
        match self {
            LengthTolerance::Relative(r) => r * model.length_scale(),
            LengthTolerance::Absolute(a) => a,
        }
    }

    /// The number as given (a fraction or a length), for validation.
    pub fn value(self) -> f64 {
        match self {
            LengthTolerance::Relative(v) | LengthTolerance::Absolute(v) => v,
        }
    }
}

/// Options of the position analysis.
#[derive(Debug, Clone, Copy)]
pub struct AssemblyOptions {
    /// Largest allowed residual of a length equation. By default relative
    /// to the model's length scale L ([`Model::length_scale`]), 1e-11 of it,
    /// which is 1e-12 m for a 0.1 m mechanism, so that results do not depend
    /// on the unit of length; [`LengthTolerance::Absolute`] for a length in
    /// the model's unit that adding markers does not change.
    pub length_tolerance: LengthTolerance,
    /// Largest allowed residual of an angle equation [rad].
    pub angle_tolerance: f64,
    /// Iteration limit.
    pub max_iterations: usize,
    /// Reuse the last factorisation for the corrections (a chord method: cheap
    /// when the start is close, as in a time step), falling back to full Newton
    /// when it does not contract fast enough.
    pub reuse_factorization: bool,
}

impl Default for AssemblyOptions {
    fn default() -> Self {
        AssemblyOptions {
            length_tolerance: LengthTolerance::Relative(1e-11),
            angle_tolerance: 1e-12,
            max_iterations: 60,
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
    /// Largest residual at the end divided by its tolerance (a length
    /// residual by [`AssemblyOptions::length_tolerance`] in the model's
    /// unit of length, an angle residual by [`AssemblyOptions::angle_tolerance`]): at
    /// most 1 once converged, above 1 only where round-off sets the floor.
    /// A ratio, not a length or an angle:
    ///
    /// ```compile_fail
    /// fn residual(report: &multibody::analysis::AssemblyReport) -> f64 {
    ///     report.max_residual
    /// }
    /// ```
    pub max_residual_over_tolerance: f64,
    /// Equations dropped as dependent (only with `DropDependentRows`).
    pub dropped: Vec<EquationRef>,
}

/// The largest residuals, worst first (allocates: error path only).
pub(crate) fn worst_equations(model: &Model, ws: &Workspace, count: usize) -> Vec<EquationRef> {
    let (wl, wa) = ws.rows.residual_weights();
    let weight = |r: usize| if ws.rows.is_length()[r] { wl } else { wa };
    let mut idx: Vec<usize> = (0..ws.rows.phi().len())
        .filter(|&r| ws.rows.row_active()[r])
        .collect();
    idx.sort_by(|&a, &b| {
        (ws.rows.phi()[b].abs() * weight(b)).total_cmp(&(ws.rows.phi()[a].abs() * weight(a)))
    });
    idx.into_iter()
        .take(count)
        .filter(|&r| ws.rows.phi()[r].abs() > 0.0 || ws.rows.phi()[r].is_nan())
        .map(|r| model.equation_ref(r, ws.rows.phi()[r]))
        .collect()
}

/// Applies the correction stored in `ws.kkt.rhs()[..n]` scaled by `step`.
fn apply_correction(state: &mut State, ws: &Workspace, step: f64) {
    for k in 0..state.position_w.len() {
        let d = &ws.kkt.rhs()[6 * k..6 * k + 6];
        state.position_w[k] += step * nalgebra::Vector3::new(d[0], d[1], d[2]);
        let rot = exp_rotation(&(step * nalgebra::Vector3::new(d[3], d[4], d[5])));
        state.rot_wb[k] *= rot;
    }
}

fn newton_rhs(ws: &mut Workspace) {
    let n = ws.kkt.n();
    let rhs = ws.kkt.rhs_mut();
    rhs[..n].fill(0.0);
    for r in 0..ws.rows.phi().len() {
        rhs[n + r] = if ws.rows.row_active()[r] {
            -ws.rows.phi()[r] * ws.rows.row_scale()[r]
        } else {
            0.0
        };
    }
}

/// An error unless `state` and `ws` belong to `model`.
pub(crate) fn check_objects(model: &Model, state: &State, ws: &Workspace) -> Result<()> {
    state.check(model)?;
    ws.check(model)
}

fn non_finite(model: &Model, state: &State, ws: &Workspace, what: &'static str) -> MultibodyError {
    MultibodyError::NonFinite {
        what,
        time: state.time,
        cause: super::diagnose::non_finite_cause(model, state, ws),
    }
}

/// The assembly of a nearby configuration in the rank test
/// ([`super::singular`]): with the default options.
pub(crate) fn probe(model: &Model, state: &mut State, ws: &mut Workspace) -> Result<()> {
    assemble(model, state, ws, &AssemblyOptions::default()).map(|_| ())
}

/// Assembles the mechanism at `state.time`: moves the poses of `state` onto the
/// constraints. Leaves the workspace factorised at the final configuration.
pub fn assemble(
    model: &Model,
    state: &mut State,
    ws: &mut Workspace,
    options: &AssemblyOptions,
) -> Result<AssemblyReport> {
    check_objects(model, state, ws)?;
    let f0 = ws.kkt.stats().factorizations;
    let mut chord = options.reuse_factorization && ws.kkt.factored_for().is_some();
    ws.rows.set_tolerances(
        options.length_tolerance.in_model_units(model),
        options.angle_tolerance,
    );
    evaluate_rows(model, state, ws);
    let (mut res, _) = max_residual(ws);
    if !res.is_finite() {
        return Err(non_finite(model, state, ws, "constraint residuals"));
    }
    // Below the round-off floor of the coordinates no residual can be reached:
    // 16 machine epsilons of the largest centre-of-mass coordinate (it matters
    // only for mechanisms far from the origin for their size).
    let extent = state
        .position_w
        .iter()
        .map(|p| p.amax())
        .fold(model.length_scale(), f64::max);
    let floor = 16.0
        * f64::EPSILON
        * (extent * ws.rows.residual_weights().0).max(ws.rows.residual_weights().1);
    let tolerance = 1.0_f64.max(floor);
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
            // Row scales from the factorised configuration stay in ws.rows.row_scale().
            newton_rhs(ws);
            ws.kkt.solve_rhs_unrefined();
            apply_correction(state, ws, 1.0);
            evaluate_rows(model, state, ws);
            let (new_res, _) = max_residual(ws);
            #[allow(clippy::neg_cmp_op_on_partial_ord)] // a NaN residual is not contracting
            if !(new_res <= 0.25 * res) {
                chord = false; // not contracting fast: full Newton from here
            }
            res = new_res;
            continue;
        }
        factorize_for_newton(model, ws)?;
        newton_rhs(ws);
        ws.kkt.solve_rhs_unrefined();
        if ws.kkt.rhs().iter().any(|x| !x.is_finite()) {
            return Err(non_finite(model, state, ws, "Newton correction"));
        }
        ws.step.save_poses(state);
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
            ws.step.restore_poses(state);
        }
        if !res.is_finite() {
            return Err(non_finite(model, state, ws, "constraint residuals"));
        }
    }
    commit_memory(model, state, ws);
    // The rows were just evaluated at this configuration: fill and factorise.
    let dropped_before = ws.rows.dropped_count();
    let policy = ws.redundancy();
    factorize_checked(model, state, ws, policy, Analysis::Assembly, probe)?;
    let dropped_now = ws.rows.dropped_count();
    Ok(AssemblyReport {
        iterations,
        factorizations: ws.kkt.stats().factorizations - f0,
        max_residual_over_tolerance: res,
        dropped: if dropped_now > dropped_before {
            ws.rows
                .dependent()
                .iter()
                .map(|&r| model.equation_ref(r, 0.0))
                .collect()
        } else {
            Vec::new()
        },
    })
}
