//! The augmented-Lagrangian method over argmin's L-BFGS (`--method lbfgs`):
//! the limits by a Powell-Hestenes-Rockafellar augmented Lagrangian, each
//! inner problem solved by L-BFGS with the More-Thuente line search over
//! the variables scaled to their ranges, the bounds by projection and a
//! stiff penalty outside the box. It needs only each figure's value and
//! gradient, and converges slowly on a peak's kinks (see the trust-region
//! method, the default).

use super::{
    failure_message, figure_value, to_u, to_x, HistoryRow, Method, OptimizeError, Outcome, Problem,
    Settings,
};
use crate::error::short_number;
use crate::study::gradient::{Design, Evaluation, GradientSource};
use argmin::core::observers::{Observe, ObserverMode};
use argmin::core::{CostFunction, Executor, Gradient, State, TerminationStatus, KV};
use argmin::solver::linesearch::MoreThuenteLineSearch;
use argmin::solver::quasinewton::LBFGS;
use std::sync::{Arc, Mutex};

/// Stiffness of the box penalty, per scaled range squared: a step 1e-3 of
/// the range outside costs 1 (the scaled objective's size).
const BOX_PENALTY: f64 = 1e6;

/// Evaluations kept by point (the line search asks for the cost and then
/// the gradient at the same point).
#[derive(Default)]
struct Memo {
    points: Vec<(Vec<f64>, Evaluation)>,
    revolutions: usize,
    /// The first point at which the model failed, and why: the minimiser
    /// stops there (argmin reports it as a line search's end).
    failure: Option<(Vec<f64>, String)>,
}

/// One inner problem for argmin: the augmented Lagrangian in u.
struct Merit<'a> {
    problem: &'a Problem,
    design: Design<'a>,
    source: &'a dyn GradientSource,
    objective_scale: f64,
    multipliers: Vec<f64>,
    penalty: f64,
    memo: &'a Mutex<Memo>,
    tick: &'a (dyn Fn() + Sync),
}

impl Merit<'_> {
    fn x_of(&self, u: &[f64]) -> Vec<f64> {
        self.problem
            .variables
            .iter()
            .zip(u)
            .map(|(v, &ui)| to_x(v, ui))
            .collect()
    }

    /// The evaluation at u (from the memo when it has what is asked).
    fn evaluation(&self, u: &[f64], with_gradient: bool) -> Result<Evaluation, OptimizeError> {
        let x = self.x_of(u);
        let memo = |m: &Memo| {
            m.points
                .iter()
                .find(|(p, e)| *p == x && (e.gradient.is_some() || !with_gradient))
                .map(|(_, e)| e.clone())
        };
        let known = memo(&*self.memo.lock().map_err(poisoned)?);
        if let Some(e) = known {
            return Ok(e);
        }
        let e = match self
            .source
            .evaluate(&self.design, &x, with_gradient, self.tick)
        {
            Ok(e) => e,
            Err(e) => {
                let mut m = self.memo.lock().map_err(poisoned)?;
                m.failure.get_or_insert_with(|| (x.clone(), e.to_string()));
                return Err(e.into());
            }
        };
        let mut m = self.memo.lock().map_err(poisoned)?;
        m.revolutions += e.revolutions;
        m.points.push((x, e.clone()));
        Ok(e)
    }

    /// L(u) and dL/du.
    fn merit(&self, u: &[f64], with_gradient: bool) -> Result<(f64, Vec<f64>), OptimizeError> {
        let e = self.evaluation(u, with_gradient)?;
        let g = e.gradient.as_deref();
        let (j, dj) = self.problem.objective(&e.figures, g)?;
        let mut l = j / self.objective_scale;
        let mut dl: Vec<f64> = dj.iter().map(|d| d / self.objective_scale).collect();
        let mu = self.penalty;
        for ((gi, dgi), &lambda) in self
            .problem
            .violations(&e.figures, g)?
            .into_iter()
            .zip(&self.multipliers)
        {
            let active = (gi + lambda / mu).max(0.0);
            l += 0.5 * mu * (active * active - (lambda / mu) * (lambda / mu));
            for (d, dg) in dl.iter_mut().zip(&dgi) {
                *d += mu * active * dg;
            }
        }
        // inside the box dx/du is the range; outside, the projection holds x
        let mut du = Vec::with_capacity(u.len());
        for ((v, &ui), &d) in self.problem.variables.iter().zip(u).zip(&dl) {
            let outside = ui - ui.clamp(0.0, 1.0);
            l += 0.5 * BOX_PENALTY * outside * outside;
            let inside = if outside == 0.0 {
                d * (v.upper - v.lower)
            } else {
                0.0
            };
            du.push(inside + BOX_PENALTY * outside);
        }
        Ok((l, du))
    }
}

fn poisoned<T>(_: std::sync::PoisonError<T>) -> OptimizeError {
    OptimizeError::Solver("an evaluation thread panicked".into())
}

impl CostFunction for Merit<'_> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, u: &Vec<f64>) -> Result<f64, argmin::core::Error> {
        Ok(self.merit(u, false)?.0)
    }
}

impl Gradient for Merit<'_> {
    type Param = Vec<f64>;
    type Gradient = Vec<f64>;
    fn gradient(&self, u: &Vec<f64>) -> Result<Vec<f64>, argmin::core::Error> {
        Ok(self.merit(u, true)?.1)
    }
}

/// The iterates as (iteration, point), shared with the observer.
type IterateLog = Arc<Mutex<Vec<(u64, Vec<f64>)>>>;

/// Records the start and the point of every iteration, numbered from 0.
struct Iterates(IterateLog);

impl Iterates {
    fn record<I: State<Param = Vec<f64>>>(&self, state: &I) {
        if let (Some(p), Ok(mut v)) = (state.get_param(), self.0.lock()) {
            let k = v.len() as u64;
            v.push((k, p.clone()));
        }
    }
}

impl<I: State<Param = Vec<f64>>> Observe<I> for Iterates {
    fn observe_init(&mut self, _: &str, state: &I, _: &KV) -> Result<(), argmin::core::Error> {
        self.record(state);
        Ok(())
    }
    fn observe_iter(&mut self, state: &I, _: &KV) -> Result<(), argmin::core::Error> {
        self.record(state);
        Ok(())
    }
}

/// Minimises `problem` from `start` (checked) by the augmented Lagrangian
/// over L-BFGS.
pub(super) fn minimize(
    problem: &Problem,
    design: Design,
    start: Vec<f64>,
    source: &dyn GradientSource,
    settings: &Settings,
    tick: &(dyn Fn() + Sync),
    on_iteration: &mut dyn FnMut(&HistoryRow),
) -> Result<Outcome, OptimizeError> {
    let memo = Mutex::new(Memo::default());
    // the start itself (the figures before)
    let first = source.evaluate(&design, &start, false, tick)?;
    memo.lock().map_err(poisoned)?.revolutions += first.revolutions;
    for name in problem.used_figures() {
        figure_value(&first.figures, name)?;
    }
    let (objective_start, _) = problem.objective(&first.figures, None)?;
    let objective_scale = if objective_start.abs() > 0.0 && objective_start.is_finite() {
        objective_start.abs()
    } else {
        1.0
    };
    let mut u: Vec<f64> = (problem.variables.iter().zip(&start))
        .map(|(v, &x)| to_u(v, x))
        .collect();
    let mut multipliers = vec![0.0; problem.limits.len()];
    let mut penalty = 100.0;
    let mut previous_violation = f64::INFINITY;
    let mut history: Vec<HistoryRow> = Vec::new();
    let mut termination = String::new();
    let outer_passes = if problem.limits.is_empty() {
        1
    } else {
        settings.max_outer.max(1)
    };
    for outer in 0..outer_passes {
        // The merit of this pass's multipliers and penalty.
        let pass_merit = || Merit {
            problem,
            design,
            source,
            objective_scale,
            multipliers: multipliers.clone(),
            penalty,
            memo: &memo,
            tick,
        };
        let merit = pass_merit();
        let iterates = Arc::new(Mutex::new(Vec::new()));
        let solver = LBFGS::new(MoreThuenteLineSearch::new(), 7)
            .with_tolerance_grad(settings.gradient_tolerance)
            .and_then(|s| s.with_tolerance_cost(settings.cost_tolerance))
            .map_err(|e| OptimizeError::Solver(e.to_string()))?;
        let run = Executor::new(merit, solver)
            .configure(|state| state.param(u.clone()).max_iters(settings.max_iterations))
            .add_observer(Iterates(Arc::clone(&iterates)), ObserverMode::Always)
            .run();
        let points = std::mem::take(&mut *iterates.lock().map_err(poisoned)?);
        let merit = pass_merit();
        for (iteration, p) in &points {
            let x = merit.x_of(p);
            let e = merit.evaluation(p, false)?;
            let (objective, _) = problem.objective(&e.figures, None)?;
            let violation = problem
                .violations(&e.figures, None)?
                .iter()
                .fold(0.0f64, |a, (g, _)| a.max(*g));
            let row = HistoryRow {
                outer,
                iteration: *iteration,
                objective,
                violation,
                x,
            };
            on_iteration(&row);
            history.push(row);
        }
        match run {
            Ok(result) => {
                let state = result.state();
                if let Some(best) = state.get_best_param() {
                    u = best.clone();
                }
                termination = match state.get_termination_status() {
                    TerminationStatus::Terminated(r) => r.text().to_string(),
                    TerminationStatus::NotTerminated => "running".to_string(),
                };
            }
            // A line search that finds no descent near the optimum ends the
            // pass at its last iterate (noise in the gradient, a kink).
            Err(e) => {
                if let Some((_, last)) = points.last() {
                    u = last.clone();
                }
                termination = format!("line search stopped: {e}");
            }
        }
        if problem.limits.is_empty() {
            break;
        }
        let e = merit.evaluation(&u, false)?;
        let g = problem.violations(&e.figures, None)?;
        let violation = g.iter().fold(0.0f64, |a, (gi, _)| a.max(*gi));
        for (lambda, (gi, _)) in multipliers.iter_mut().zip(&g) {
            *lambda = (*lambda + penalty * gi).max(0.0);
        }
        if violation <= settings.feasibility_tolerance
            && outer > 0
            && (violation - previous_violation).abs() <= settings.feasibility_tolerance
        {
            break;
        }
        if violation > 0.25 * previous_violation {
            penalty *= 10.0;
        }
        previous_violation = violation;
    }
    let x: Vec<f64> = (problem.variables.iter().zip(&u))
        .map(|(v, &ui)| to_x(v, ui))
        .collect();
    let params = design.params(&x)?;
    let last = Merit {
        problem,
        design,
        source,
        objective_scale,
        multipliers,
        penalty,
        memo: &memo,
        tick,
    }
    .evaluation(&u, false)?;
    let (objective, _) = problem.objective(&last.figures, None)?;
    let unmet: Vec<String> = (problem.limits.iter())
        .zip(problem.violations(&last.figures, None)?)
        .filter(|(_, (g, _))| *g > settings.feasibility_tolerance)
        .map(|(l, _)| {
            let reached = figure_value(&last.figures, &l.figure).unwrap_or(f64::NAN);
            format!(
                "{l} is not met: the best point reached has {} = {}",
                l.figure,
                short_number(reached, 6)
            )
        })
        .collect();
    let (revolutions, failure) = {
        let m = memo.lock().map_err(poisoned)?;
        (m.revolutions, m.failure.clone())
    };
    let failure = failure_message(problem, failure, objective);
    Ok(Outcome {
        params,
        start,
        x,
        objective_start,
        objective,
        figures_start: first.figures,
        figures: last.figures,
        history,
        termination,
        unmet,
        revolutions,
        gradient_source: source.describe(),
        method: Method::Lbfgs,
        failure,
    })
}
