//! Optimisation of the expander: minimise a weighted sum of figures of merit
//! over chosen parameter paths within bounds, subject to limits on other
//! figures.
//!
//! Two methods ([`Method`]): the default, a trust-region method on the
//! figures' step-by-step models (`trust_region`: each iteration one
//! evaluation with exact derivatives and one convex subproblem), suited to
//! peaks over the revolution, which are not smooth; and the augmented
//! Lagrangian over L-BFGS (`lbfgs`), which needs only each figure's value
//! and gradient. Both work over the variables scaled to their ranges,
//! u = (x - lo) / (hi - lo), with the objective divided by its magnitude at
//! the start and each limit by its bound's, so that every tolerance is
//! relative.

mod lbfgs;
mod subproblem;
mod trust_region;

use super::gradient::{Design, GradientSource};
use super::merit::Figure;
use crate::error::{short_number, ExpanderError};
use crate::params::{ExpanderParams, ParamError, ValueKind};

/// Errors of an optimisation's set-up and run.
#[derive(Debug, thiserror::Error)]
pub enum OptimizeError {
    /// A figure of merit that does not exist, with the nearest that does.
    #[error("unknown figure of merit `{name}`{}", nearest.as_ref().map(|n| format!("; did you mean `{n}`?")).unwrap_or_default())]
    UnknownFigure {
        name: String,
        nearest: Option<String>,
    },
    /// Bounds of a variable that give no range.
    #[error("bounds of `{path}` are reversed or empty: {} to {} (the lower bound must be less than the upper)", short_number(*.lower, 12), short_number(*.upper, 12))]
    Bounds {
        path: String,
        lower: f64,
        upper: f64,
    },
    /// A variable that cannot vary continuously.
    #[error(
        "`{0}` is a whole number: it cannot be optimised by a gradient method (sweep it instead)"
    )]
    NotContinuous(String),
    /// A variable given twice.
    #[error("`{0}` is varied twice")]
    Duplicate(String),
    /// A bound outside the limits of its parameter: the box would hold
    /// points the model cannot run.
    #[error("the {side} bound of `{path}` is outside its limits: {source}")]
    BoundOutOfLimits {
        path: String,
        side: &'static str,
        source: ParamError,
    },
    /// A variable that cannot change the figures (nothing to optimise).
    #[error("{0}")]
    NoEffect(String),
    /// A weight or a limit that is not a finite number.
    #[error("{what} is {}: it must be a finite number", short_number(*.value, 12))]
    NotFinite { what: String, value: f64 },
    /// The model failed at a point the minimiser asked for: the run has no
    /// valid optimum.
    #[error("the minimiser stopped at a point the model cannot run ({x}): {message}")]
    ModelFailed { x: String, message: String },
    /// Nothing to minimise or nothing to vary.
    #[error("{0}")]
    Empty(&'static str),
    /// A limit that the optimum does not meet.
    #[error("no feasible point found: {}", .0.join("; "))]
    Infeasible(Vec<String>),
    /// The model failed (a parameter out of its limits, a geometry that does not close).
    #[error(transparent)]
    Model(#[from] ExpanderError),
    /// The minimiser itself failed.
    #[error("the minimiser stopped: {0}")]
    Solver(String),
    /// An objective or limit whose gradient the source could not give.
    #[error("`{0}` has no exact derivative (a contact interface's figure): use central differences (`--gradient differences`)")]
    NoDerivative(String),
}

impl From<ParamError> for OptimizeError {
    fn from(e: ParamError) -> Self {
        OptimizeError::Model(e.into())
    }
}

/// One term of the objective: `weight` times the figure (or its square).
#[derive(Debug, Clone, PartialEq)]
pub struct Term {
    /// Figure of merit name (`shaft_bearing_moment_peak_nm`).
    pub figure: String,
    /// Weight [1 / unit of the figure (squared)].
    pub weight: f64,
    /// The figure squared: smooth at a zero of an amplitude, whose own
    /// minimum is a cone (gradient methods converge on a cone slowly).
    pub squared: bool,
}

impl Term {
    /// `NAME` or `NAME^2` with weight `weight`.
    pub fn parse(text: &str, weight: f64) -> Self {
        let text = text.trim();
        match text.strip_suffix("^2") {
            Some(name) => Term {
                figure: name.trim().to_string(),
                weight,
                squared: true,
            },
            None => Term {
                figure: text.to_string(),
                weight,
                squared: false,
            },
        }
    }

    fn value_and_slope(&self, f: f64) -> (f64, f64) {
        if self.squared {
            (self.weight * f * f, 2.0 * self.weight * f)
        } else {
            (self.weight * f, self.weight)
        }
    }
}

impl std::fmt::Display for Term {
    fn fmt(&self, out: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let sq = if self.squared { "^2" } else { "" };
        write!(out, "{} {}{sq}", short_number(self.weight, 12), self.figure)
    }
}

/// Which side of its bound a limited figure must stay on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Relation {
    /// figure <= value
    AtMost,
    /// figure >= value
    AtLeast,
}

/// A limit on a figure of merit.
#[derive(Debug, Clone, PartialEq)]
pub struct Limit {
    pub figure: String,
    pub relation: Relation,
    /// Bound [unit of the figure].
    pub value: f64,
}

impl Limit {
    /// The scaled violation g (<= 0 when met) of the figure value `f`, and dg/df.
    fn scaled(&self, f: f64) -> (f64, f64) {
        let s = if self.value != 0.0 {
            self.value.abs()
        } else {
            1.0
        };
        match self.relation {
            Relation::AtMost => ((f - self.value) / s, 1.0 / s),
            Relation::AtLeast => ((self.value - f) / s, -1.0 / s),
        }
    }
}

impl std::fmt::Display for Limit {
    fn fmt(&self, out: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let op = match self.relation {
            Relation::AtMost => "<=",
            Relation::AtLeast => ">=",
        };
        write!(out, "{} {op} {}", self.figure, short_number(self.value, 12))
    }
}

/// A varied parameter and its bounds.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    pub path: String,
    pub lower: f64,
    pub upper: f64,
}

/// What to optimise.
#[derive(Debug, Clone)]
pub struct Problem {
    /// The parameters not varied, and the start of the varied ones.
    pub base: ExpanderParams,
    pub variables: Vec<Variable>,
    pub objective: Vec<Term>,
    pub limits: Vec<Limit>,
}

/// How the optimum is searched for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Method {
    /// Trust region on the figures' step-by-step models, each subproblem a
    /// second-order cone program (Clarabel): one evaluation per iteration.
    #[default]
    TrustRegion,
    /// Augmented Lagrangian over argmin's L-BFGS, bounds by projection.
    Lbfgs,
}

impl Method {
    /// The method as `optimize.json` names it.
    pub fn describe(self) -> &'static str {
        match self {
            Method::TrustRegion => "trust region on the figures' step-by-step models (epigraph of each peak, limits with an exact l1 penalty), each subproblem a second-order cone program solved by Clarabel",
            Method::Lbfgs => "augmented Lagrangian (PHR) over argmin L-BFGS (More-Thuente line search), bounds by projection with a box penalty",
        }
    }
}

/// The method and its stopping rules.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// The method.
    pub method: Method,
    /// Most iterations (of each inner solve with L-BFGS).
    pub max_iterations: u64,
    /// Most augmented-Lagrangian updates (without limits: one solve).
    pub max_outer: usize,
    /// L-BFGS stops when the gradient of the scaled merit (per unit of u,
    /// i.e. per half range) is below this.
    pub gradient_tolerance: f64,
    /// ... or when the scaled merit changes by less than this in an iteration.
    pub cost_tolerance: f64,
    /// A scaled limit is met when g <= this.
    pub feasibility_tolerance: f64,
    /// The trust region stops when a step is below this in every scaled
    /// variable (a fraction of its range).
    pub step_tolerance: f64,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            method: Method::TrustRegion,
            max_iterations: 100,
            max_outer: 12,
            gradient_tolerance: 1e-8,
            cost_tolerance: 1e-14,
            feasibility_tolerance: 1e-6,
            step_tolerance: 1e-12,
        }
    }
}

/// One iteration (or the start) as recorded.
#[derive(Debug, Clone, PartialEq)]
pub struct HistoryRow {
    /// Augmented-Lagrangian pass (0 without limits, and for the trust region).
    pub outer: usize,
    /// Iteration within the pass (0: its start).
    pub iteration: u64,
    /// The objective J = sum of the weighted terms [unit of the terms].
    pub objective: f64,
    /// Largest scaled limit violation (0 when every limit is met).
    pub violation: f64,
    /// The variables.
    pub x: Vec<f64>,
}

/// The result of an optimisation.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// The optimised parameters (the base with the variables at `x`).
    pub params: ExpanderParams,
    /// The variables at the start and at the optimum.
    pub start: Vec<f64>,
    pub x: Vec<f64>,
    /// Objective at the start and at the optimum.
    pub objective_start: f64,
    pub objective: f64,
    /// Every figure at the start and at the optimum.
    pub figures_start: Vec<Figure>,
    pub figures: Vec<Figure>,
    /// Every iteration, the start first.
    pub history: Vec<HistoryRow>,
    /// Why the run (with L-BFGS: its last inner solve) stopped.
    pub termination: String,
    /// Limits not met at the optimum (scaled violation above the tolerance).
    pub unmet: Vec<String>,
    /// Revolutions run (every point, every difference).
    pub revolutions: usize,
    /// How the gradients were had.
    pub gradient_source: String,
    /// The method that searched.
    pub method: Method,
    /// Why the run has no valid optimum (the model failed at a point the
    /// minimiser asked for, or the objective is not a number); `None` when
    /// it ended as the minimiser decided.
    pub failure: Option<String>,
}

/// The value of the figure `name` among `figures`, or the error naming the nearest.
/// What stopped a run short of a valid optimum, as the outcome states
/// it: the model's failure at a point the method asked for (the point
/// named by its paths), or an objective that is not a number.
pub(crate) fn failure_message(
    problem: &Problem,
    failure: Option<(Vec<f64>, String)>,
    objective: f64,
) -> Option<String> {
    let failure = failure.map(|(x, message)| {
        let x: Vec<String> = (problem.variables.iter().zip(&x))
            .map(|(v, &xi)| format!("{} = {}", v.path, short_number(xi, 8)))
            .collect();
        OptimizeError::ModelFailed {
            x: x.join(", "),
            message,
        }
        .to_string()
    });
    failure.or_else(|| {
        (!objective.is_finite())
            .then(|| format!("the objective at the best point is {objective}, not a number"))
    })
}

pub fn figure_value(figures: &[Figure], name: &str) -> Result<f64, OptimizeError> {
    figures
        .iter()
        .find(|f| f.name == name)
        .map(|f| f.value)
        .ok_or_else(|| OptimizeError::UnknownFigure {
            name: name.to_string(),
            nearest: figures
                .iter()
                .min_by_key(|f| strsim::levenshtein(&f.name, name))
                .map(|f| f.name.clone()),
        })
}

impl Problem {
    /// The variables' paths and bounds, in their order (what a [`Design`]
    /// borrows).
    pub fn paths_and_bounds(&self) -> (Vec<String>, Vec<(f64, f64)>) {
        self.variables
            .iter()
            .map(|v| (v.path.clone(), (v.lower, v.upper)))
            .unzip()
    }

    /// The design of this problem over `paths` and `bounds` (from
    /// [`Problem::paths_and_bounds`]).
    pub fn design<'a>(&'a self, paths: &'a [String], bounds: &'a [(f64, f64)]) -> Design<'a> {
        Design {
            base: &self.base,
            paths,
            bounds,
        }
    }

    /// Checks the variables (known, continuous, once each, bounds in order)
    /// and returns their start values, inside the bounds.
    pub fn check(&self) -> Result<Vec<f64>, OptimizeError> {
        if self.variables.is_empty() {
            return Err(OptimizeError::Empty(
                "nothing to vary: give at least one --vary",
            ));
        }
        if self.objective.is_empty() {
            return Err(OptimizeError::Empty("nothing to minimise"));
        }
        for t in &self.objective {
            if !t.weight.is_finite() {
                return Err(OptimizeError::NotFinite {
                    what: format!("the weight of `{}`", t.figure),
                    value: t.weight,
                });
            }
        }
        for l in &self.limits {
            if !l.value.is_finite() {
                return Err(OptimizeError::NotFinite {
                    what: format!("the limit on `{}`", l.figure),
                    value: l.value,
                });
            }
        }
        let paths = self.base.paths()?;
        let mut start = Vec::new();
        for (k, v) in self.variables.iter().enumerate() {
            if self.variables[..k].iter().any(|w| w.path == v.path) {
                return Err(OptimizeError::Duplicate(v.path.clone()));
            }
            let value = self.base.get(&v.path)?;
            // an integer path shows as a whole number in the TOML form
            let is_integer = crate::params::parameter_paths()?
                .iter()
                .any(|p| p.path == v.path && p.kind == ValueKind::Integer);
            if is_integer {
                return Err(OptimizeError::NotContinuous(v.path.clone()));
            }
            debug_assert!(paths.contains(&v.path));
            if let Some(reason) = super::sensitivity::no_effect(&self.base, &v.path) {
                return Err(OptimizeError::NoEffect(reason));
            }
            let ordered = v.lower.is_finite() && v.upper.is_finite() && v.lower < v.upper;
            if !ordered {
                return Err(OptimizeError::Bounds {
                    path: v.path.clone(),
                    lower: v.lower,
                    upper: v.upper,
                });
            }
            // Each bound within the parameter's limits, the others at the base.
            for (side, bound) in [("lower", v.lower), ("upper", v.upper)] {
                if let Err(source) = self.base.with(&v.path, bound) {
                    return Err(OptimizeError::BoundOutOfLimits {
                        path: v.path.clone(),
                        side,
                        source,
                    });
                }
            }
            let mid = 0.5 * (v.lower + v.upper);
            start.push(value.unwrap_or(mid).clamp(v.lower, v.upper));
        }
        Ok(start)
    }

    /// The figures the objective and the limits use, each once.
    fn used_figures(&self) -> Vec<&str> {
        let mut names: Vec<&str> = Vec::new();
        let all = self.objective.iter().map(|t| t.figure.as_str());
        for n in all.chain(self.limits.iter().map(|l| l.figure.as_str())) {
            if !names.contains(&n) {
                names.push(n);
            }
        }
        names
    }

    /// The objective J of a point's figures, and its gradient when given.
    fn objective(
        &self,
        figures: &[Figure],
        gradient: Option<&[Vec<f64>]>,
    ) -> Result<(f64, Vec<f64>), OptimizeError> {
        let n = self.variables.len();
        let (mut j, mut dj) = (0.0, vec![0.0; n]);
        for t in &self.objective {
            let k = figure_index(figures, &t.figure)?;
            let (v, slope) = t.value_and_slope(figures[k].value);
            j += v;
            if let Some(g) = gradient {
                let g = slopes(g, k, &t.figure)?;
                for (d, gk) in dj.iter_mut().zip(g) {
                    *d += slope * gk;
                }
            }
        }
        Ok((j, dj))
    }

    /// The scaled violations g_i and, when given, their gradients.
    fn violations(
        &self,
        figures: &[Figure],
        gradient: Option<&[Vec<f64>]>,
    ) -> Result<Vec<(f64, Vec<f64>)>, OptimizeError> {
        self.limits
            .iter()
            .map(|l| {
                let k = figure_index(figures, &l.figure)?;
                let (g, slope) = l.scaled(figures[k].value);
                let dg = match gradient {
                    Some(gr) => slopes(gr, k, &l.figure)?
                        .iter()
                        .map(|x| slope * x)
                        .collect(),
                    None => Vec::new(),
                };
                Ok((g, dg))
            })
            .collect()
    }
}

/// Row `k` of a gradient, the slopes of figure `name`: an error if any is
/// not finite (a figure the source has no derivative of).
fn slopes<'g>(gradient: &'g [Vec<f64>], k: usize, name: &str) -> Result<&'g [f64], OptimizeError> {
    let row = &gradient[k];
    if row.iter().all(|x| x.is_finite()) {
        Ok(row)
    } else {
        Err(OptimizeError::NoDerivative(name.to_string()))
    }
}

fn figure_index(figures: &[Figure], name: &str) -> Result<usize, OptimizeError> {
    figure_value(figures, name)?;
    Ok(figures
        .iter()
        .position(|f| f.name == name)
        .unwrap_or_default())
}

/// Minimises `problem` with gradients from `source`; `tick` is called after
/// every revolution, `on_iteration` after every recorded iteration.
pub fn optimize(
    problem: &Problem,
    source: &dyn GradientSource,
    settings: &Settings,
    tick: &(dyn Fn() + Sync),
    on_iteration: &mut dyn FnMut(&HistoryRow),
) -> Result<Outcome, OptimizeError> {
    let start = problem.check()?;
    let (paths, bounds) = problem.paths_and_bounds();
    let design = problem.design(&paths, &bounds);
    // Every figure and what the gradient source needs, before any revolution.
    let names = super::sweep::case_figure_names(&problem.base)?;
    for name in problem.used_figures() {
        if !names.iter().any(|n| n == name) {
            return Err(OptimizeError::UnknownFigure {
                name: name.to_string(),
                nearest: names
                    .iter()
                    .min_by_key(|n| strsim::levenshtein(n, name))
                    .cloned(),
            });
        }
    }
    source.check(&design, &problem.used_figures())?;
    match settings.method {
        Method::TrustRegion => {
            trust_region::minimize(problem, design, start, source, settings, tick, on_iteration)
        }
        Method::Lbfgs => {
            lbfgs::minimize(problem, design, start, source, settings, tick, on_iteration)
        }
    }
}

/// The scaled variable projected onto the box, mapped to x.
pub(super) fn to_x(v: &Variable, u: f64) -> f64 {
    v.lower + (v.upper - v.lower) * u.clamp(0.0, 1.0)
}
pub(super) fn to_u(v: &Variable, x: f64) -> f64 {
    (x - v.lower) / (v.upper - v.lower)
}

/// The report of an optimisation (`optimize.json` without the program and
/// the run time, which the caller adds), one for the command and the
/// Python package.
pub fn report(problem: &Problem, outcome: &Outcome) -> serde_json::Value {
    let value = |figures: &[Figure], name: &str| figure_value(figures, name).unwrap_or(f64::NAN);
    serde_json::json!({
        "objective": {
            "terms": problem.objective.iter().map(|t| serde_json::json!({
                "figure": t.figure,
                "weight": t.weight,
                "squared": t.squared,
                "start": value(&outcome.figures_start, &t.figure),
                "optimum": value(&outcome.figures, &t.figure),
            })).collect::<Vec<_>>(),
            "start": outcome.objective_start,
            "optimum": outcome.objective,
        },
        "variables": problem.variables.iter().enumerate().map(|(j, v)| serde_json::json!({
            "path": v.path,
            "lower": v.lower,
            "upper": v.upper,
            "start": outcome.start[j],
            "optimum": outcome.x[j],
        })).collect::<Vec<_>>(),
        "limits": problem.limits.iter().map(|l| serde_json::json!({
            "limit": l.to_string(),
            "start": value(&outcome.figures_start, &l.figure),
            "optimum": value(&outcome.figures, &l.figure),
        })).collect::<Vec<_>>(),
        "feasible": outcome.unmet.is_empty(),
        "failure": outcome.failure,
        "unmet": outcome.unmet,
        "termination": outcome.termination,
        "iterations": outcome.history.len().saturating_sub(1),
        "revolutions": outcome.revolutions,
        "gradient": outcome.gradient_source,
        "method": outcome.method.describe(),
        "history": outcome.history.iter().map(|r| serde_json::json!({
            "pass": r.outer,
            "iteration": r.iteration,
            "objective": r.objective,
            "violation": r.violation,
            "x": r.x,
        })).collect::<Vec<_>>(),
        "figures": outcome.figures.iter().map(|f| (f.name.clone(), serde_json::json!({
            "start": value(&outcome.figures_start, &f.name),
            "optimum": f.value,
        }))).collect::<serde_json::Map<_, _>>(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::gradient::Evaluation;

    /// total_mass_kg = (x - 1.5)^2 of the counterweight's mass x, and a
    /// model that fails above x = 1: the minimiser must reach the failing
    /// region on its way to the minimum.
    struct FailsAboveOne;

    impl GradientSource for FailsAboveOne {
        fn describe(&self) -> String {
            "a quadratic that fails above 1".into()
        }
        fn evaluate(
            &self,
            _: &Design,
            x: &[f64],
            with_gradient: bool,
            _: &(dyn Fn() + Sync),
        ) -> Result<Evaluation, ExpanderError> {
            if x[0] > 1.0 {
                return Err(ExpanderError::Output("the model broke".into()));
            }
            Ok(Evaluation {
                figures: vec![Figure {
                    name: "total_mass_kg".into(),
                    value: (x[0] - 1.5).powi(2),
                    at: None,
                    at_phi_deg: None,
                }],
                gradient: with_gradient.then(|| vec![vec![2.0 * (x[0] - 1.5)]]),
                revolutions: 1,
            })
        }
    }

    #[test]
    fn a_run_stopped_by_the_model_has_no_valid_optimum() {
        let mut base = ExpanderParams::default();
        base.bodies
            .counterweights
            .push(crate::params::Counterweight::point(0.0, 0.05, 0.0, 0.0));
        let problem = Problem {
            base,
            variables: vec![Variable {
                path: "bodies.counterweights[0].mass_kg".into(),
                lower: 0.0,
                upper: 2.0,
            }],
            objective: vec![Term::parse("total_mass_kg", 1.0)],
            limits: Vec::new(),
        };
        for method in [Method::TrustRegion, Method::Lbfgs] {
            let settings = Settings {
                method,
                ..Settings::default()
            };
            let outcome =
                optimize(&problem, &FailsAboveOne, &settings, &|| {}, &mut |_| {}).unwrap();
            let failure = outcome.failure.expect("the failure is reported");
            assert!(
                failure.contains("bodies.counterweights[0].mass_kg = ")
                    && failure.contains("the model broke"),
                "{method:?}: {failure}"
            );
            // the best point reached is a valid one
            assert!(outcome.x[0] <= 1.0, "{method:?}: {:?}", outcome.x);
        }
    }

    #[test]
    fn bound_map_round_trips_and_projects() {
        let v = Variable {
            path: "x".into(),
            lower: -2.0,
            upper: 3.0,
        };
        for x in [-2.0, 0.0, 2.5, 3.0] {
            assert!((to_x(&v, to_u(&v, x)) - x).abs() < 1e-14);
        }
        assert_eq!(to_x(&v, -0.5), -2.0);
        assert_eq!(to_x(&v, 7.0), 3.0);
    }

    #[test]
    fn terms_and_limits_parse_and_scale() {
        let t = Term::parse(" shaft_bearing_moment_h1_nm^2", 2.0);
        assert!(t.squared && t.figure == "shaft_bearing_moment_h1_nm");
        assert_eq!(t.value_and_slope(3.0), (18.0, 12.0));
        let t = Term::parse("total_mass_kg", 0.5);
        assert!(!t.squared);
        assert_eq!(t.value_and_slope(3.0), (1.5, 0.5));
        let l = Limit {
            figure: "total_mass_kg".into(),
            relation: Relation::AtMost,
            value: 8.0,
        };
        assert_eq!(l.scaled(10.0), (0.25, 0.125));
        let l = Limit {
            relation: Relation::AtLeast,
            ..l
        };
        assert_eq!(l.scaled(10.0), (-0.25, -0.125));
    }
}
