//! The trust-region method (the default): each iteration one evaluation of
//! the figures' step-by-step models at the current point, one convex
//! subproblem ([`super::subproblem`]) for the step within the trust region,
//! and the step taken when the merit falls as the model said it would.
//!
//! The merit is phi = J / |J_0| + rho sum_l max(0, g_l), g_l the scaled
//! limits (an exact l1 penalty: for rho above the limits' multipliers its
//! minimum is the constrained optimum). The ratio of phi's actual decrease
//! to the model's decides: below 1e-4 the step is refused, below 1/4 the
//! region shrinks to a quarter of the step, above 3/4 with the step on its
//! edge it doubles. rho grows tenfold (up to 1e8) while the subproblem's
//! step leaves a limit broken and the larger rho brings it nearer (the
//! steering rule: a limit whose linearisation cannot be met within the
//! region does not drown the objective). The step of each iteration is
//! evaluated with its models, which the next iteration's subproblem needs:
//! one evaluation per iteration, accepted or not (with exact gradients one
//! differentiated revolution, whose records also give every figure). Subproblems that need no
//! evaluation (a region shrunk after a solve that missed the model's
//! minimum) are not iterations.

use super::subproblem::Subproblem;
use super::{
    failure_message, figure_value, to_u, to_x, HistoryRow, Method, OptimizeError, Outcome, Problem,
    Settings,
};
use crate::error::short_number;
use crate::study::gradient::{Design, GradientSource, ModelEvaluation};
use crate::study::merit::Figure;

/// The first trust region, per range: a step of at most a quarter of
/// each variable's range.
const FIRST_RADIUS: f64 = 0.25;
/// A step is taken when phi falls by at least this part of the model's fall.
const ACCEPT: f64 = 1e-4;
/// The first and largest penalty of a broken limit.
const FIRST_PENALTY: f64 = 10.0;
const LARGEST_PENALTY: f64 = 1e8;

/// The current point and what is known there.
struct Point {
    x: Vec<f64>,
    u: Vec<f64>,
    evaluation: ModelEvaluation,
}

/// Minimises `problem` from `start` (checked) by the trust region.
pub(super) fn minimize(
    problem: &Problem,
    design: Design,
    start: Vec<f64>,
    source: &dyn GradientSource,
    settings: &Settings,
    tick: &(dyn Fn() + Sync),
    on_iteration: &mut dyn FnMut(&HistoryRow),
) -> Result<Outcome, OptimizeError> {
    let used = problem.used_figures();
    let mut revolutions = 0;
    // the start: every figure (a plain revolution beside the models when
    // these do not give them all) and the models
    let models_at = |x: &[f64]| source.evaluate_models(&design, x, &used, tick);
    let (plain, first) = if source.complete_models() {
        (None, models_at(&start)?)
    } else {
        let (plain, first) = rayon::join(
            || source.evaluate(&design, &start, false, tick),
            || models_at(&start),
        );
        (Some(plain?), first?)
    };
    revolutions += first.revolutions + plain.as_ref().map_or(0, |p| p.revolutions);
    check_models(&first)?;
    let figures_start = match plain {
        Some(p) => p.figures,
        None => first.figures.clone(),
    };
    for name in &used {
        figure_value(&figures_start, name)?;
    }
    let (objective_start, _) = problem.objective(&figures_start, None)?;
    let scale = if objective_start.abs() > 0.0 && objective_start.is_finite() {
        objective_start.abs()
    } else {
        1.0
    };
    let u0: Vec<f64> = (problem.variables.iter().zip(&start))
        .map(|(v, &x)| to_u(v, x))
        .collect();
    let mut at = Point {
        x: start.clone(),
        u: u0,
        evaluation: first,
    };
    let mut penalty = FIRST_PENALTY;
    let mut radius = FIRST_RADIUS;
    let mut history = Vec::new();
    let row = |iteration: u64, p: &Point| -> Result<HistoryRow, OptimizeError> {
        let (objective, _) = problem.objective(&p.evaluation.figures, None)?;
        Ok(HistoryRow {
            outer: 0,
            iteration,
            objective,
            violation: largest_violation(problem, &p.evaluation.figures)?,
            x: p.x.clone(),
        })
    };
    let first_row = row(0, &at)?;
    on_iteration(&first_row);
    history.push(first_row);
    let mut failure = None;
    let mut termination = format!("iteration limit ({}) reached", settings.max_iterations);
    let mut iteration = 0;
    while iteration < settings.max_iterations {
        let sub = Subproblem::new(problem, &used, &at.evaluation.models, &at.u, scale, radius);
        let merit = |figures: &[Figure], penalty: f64| -> Result<f64, OptimizeError> {
            let (j, _) = problem.objective(figures, None)?;
            let broken: f64 = (problem.violations(figures, None)?.iter())
                .map(|(g, _)| g.max(0.0))
                .sum();
            Ok(j / scale + penalty * broken)
        };
        let solve = |penalty: f64| sub.solve(radius, penalty);
        let mut step = match solve(penalty) {
            Ok(s) => s,
            Err(why) => {
                // ill-conditioned data (a cone's tip at round-off): a
                // smaller region, or the end
                radius *= 0.25;
                if radius <= settings.step_tolerance {
                    termination = why;
                    break;
                }
                continue;
            }
        };
        // Steering: a larger penalty while it brings the step's broken
        // limits nearer (not when the limits' linearisation cannot be met
        // within the region, where it would only drown the objective).
        while step.violation > settings.feasibility_tolerance && penalty < LARGEST_PENALTY {
            match solve(10.0 * penalty) {
                Ok(s) if s.violation < 0.9 * step.violation => {
                    penalty *= 10.0;
                    step = s;
                }
                _ => break,
            }
        }
        let length = step.du.iter().fold(0.0f64, |a, d| a.max(d.abs()));
        if step.predicted < -settings.cost_tolerance {
            // d = 0 is feasible: the solver missed the model's minimum
            // (round-off at large penalties or a cone's tip); a smaller
            // region is better conditioned
            radius *= 0.25;
            if radius <= settings.step_tolerance {
                termination = format!(
                    "converged: the trust region is below {} of every range",
                    short_number(settings.step_tolerance, 3)
                );
                break;
            }
            continue;
        }
        if step.predicted <= settings.cost_tolerance {
            termination = format!(
                "converged: the model's decrease is below {} of the start's objective",
                short_number(settings.cost_tolerance, 3)
            );
            break;
        }
        if length <= settings.step_tolerance {
            termination = format!(
                "converged: the step is below {} of every range",
                short_number(settings.step_tolerance, 3)
            );
            break;
        }
        let u: Vec<f64> = at.u.iter().zip(&step.du).map(|(u, d)| u + d).collect();
        let x: Vec<f64> = (problem.variables.iter().zip(&u))
            .map(|(v, &ui)| to_x(v, ui))
            .collect();
        let trial = match models_at(&x) {
            Ok(e) => e,
            Err(e) => {
                failure = Some((x, e.to_string()));
                termination = "the model failed at a step".into();
                break;
            }
        };
        revolutions += trial.revolutions;
        iteration += 1;
        check_models(&trial)?;
        let before = merit(&at.evaluation.figures, penalty)?;
        let after = merit(&trial.figures, penalty)?;
        let ratio = (before - after) / step.predicted;
        if ratio < 0.25 || !after.is_finite() {
            radius = 0.25 * length;
        } else if ratio > 0.75 && length > 0.5 * radius {
            radius = (2.0 * radius).min(1.0);
        }
        if ratio >= ACCEPT && after.is_finite() {
            at = Point {
                x,
                u,
                evaluation: trial,
            };
        }
        let r = row(iteration, &at)?;
        on_iteration(&r);
        history.push(r);
        if radius <= settings.step_tolerance {
            termination = format!(
                "converged: the trust region is below {} of every range",
                short_number(settings.step_tolerance, 3)
            );
            break;
        }
    }
    // every figure at the best point
    let figures = if at.evaluation.complete {
        at.evaluation.figures.clone()
    } else {
        let e = source.evaluate(&design, &at.x, false, tick)?;
        revolutions += e.revolutions;
        e.figures
    };
    let (objective, _) = problem.objective(&figures, None)?;
    let unmet: Vec<String> = (problem.limits.iter())
        .zip(problem.violations(&figures, None)?)
        .filter(|(_, (g, _))| *g > settings.feasibility_tolerance)
        .map(|(l, _)| {
            let reached = figure_value(&figures, &l.figure).unwrap_or(f64::NAN);
            format!(
                "{l} is not met: the best point reached has {} = {}",
                l.figure,
                short_number(reached, 6)
            )
        })
        .collect();
    let failure = failure_message(problem, failure, objective);
    Ok(Outcome {
        params: design.params(&at.x)?,
        start,
        x: at.x,
        objective_start,
        objective,
        figures_start,
        figures,
        history,
        termination,
        unmet,
        revolutions,
        gradient_source: source.describe(),
        method: Method::TrustRegion,
        failure,
    })
}

/// The largest scaled limit violation of `figures` (0 when all are met).
fn largest_violation(problem: &Problem, figures: &[Figure]) -> Result<f64, OptimizeError> {
    Ok(problem
        .violations(figures, None)?
        .iter()
        .fold(0.0f64, |a, (g, _)| a.max(*g)))
}

/// An error naming the first figure whose model is not a number (a figure
/// the source has no derivative of).
fn check_models(e: &ModelEvaluation) -> Result<(), OptimizeError> {
    match e.models.iter().find(|m| !m.is_finite()) {
        Some(m) => Err(OptimizeError::NoDerivative(m.name.clone())),
        None => Ok(()),
    }
}
