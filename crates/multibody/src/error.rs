//! The crate's one error type. Every variant names the element at fault.

use thiserror::Error;

/// One constraint equation, named for error messages and redundancy reports.
#[derive(Debug, Clone, PartialEq)]
pub struct EquationRef {
    /// Name of the joint or driver that owns the equation.
    pub element: String,
    /// Index of the equation within that element (0-based).
    pub row: usize,
    /// What the equation says, e.g. "ball: origins coincide along world x".
    pub description: &'static str,
    /// Magnitude of the residual or pivot that triggered the report.
    pub value: f64,
}

impl std::fmt::Display for EquationRef {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{}[{}] ({}): {:.3e}",
            self.element, self.row, self.description, self.value
        )
    }
}

fn list(eqs: &[EquationRef]) -> String {
    eqs.iter()
        .map(|e| e.to_string())
        .collect::<Vec<_>>()
        .join("; ")
}

/// Which analysis an error comes from, and where its redundancy option is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Analysis {
    /// [`crate::analysis::assemble`] (and the steps built on it).
    Assembly,
    /// [`crate::analysis::inverse_dynamics`].
    InverseDynamics,
    /// [`crate::analysis::simulate`].
    ForwardDynamics,
}

impl Analysis {
    /// Where the redundancy policy of this analysis is set: on the
    /// workspace, for every analysis alike.
    pub fn redundancy_option(self) -> &'static str {
        "the workspace's policy (Workspace::set_redundancy)"
    }
}

/// Errors of model building and of the analyses.
#[derive(Debug, Error)]
pub enum MultibodyError {
    /// Two elements of the same kind share a name.
    #[error("duplicate {kind} name '{name}'")]
    DuplicateName { kind: &'static str, name: String },
    /// A name that no element has.
    #[error("unknown {kind} '{name}'")]
    UnknownName { kind: &'static str, name: String },
    /// A handle whose index is out of range for its model.
    #[error("{kind} handle {index} does not exist in model '{model}'")]
    InvalidHandle {
        kind: &'static str,
        index: usize,
        model: String,
    },
    /// A handle, state or workspace made from another model.
    #[error("{kind} {what} belongs to another model than '{model}'")]
    ForeignObject {
        /// "body", "marker", "joint", "driver", "force", "state" or "workspace".
        kind: &'static str,
        /// The handle's index, or empty.
        what: String,
        model: String,
    },
    /// A joint whose two markers are on the same body.
    #[error("joint '{joint}' connects body '{body}' to itself")]
    SelfJoint { joint: String, body: String },
    /// A value of a body, marker, joint or force that cannot be right.
    #[error("{element} '{name}': {parameter} {problem}")]
    InvalidParameter {
        element: &'static str,
        name: String,
        parameter: &'static str,
        problem: String,
    },
    /// A driver or coupler on a coordinate the joint does not have.
    #[error("{element} '{name}': joint '{joint}' is a {kind} joint; {problem}")]
    InvalidCoordinate {
        element: &'static str,
        name: String,
        joint: String,
        kind: &'static str,
        problem: String,
    },
    /// Newton's method on the position constraints did not converge.
    #[error("position assembly did not converge after {iterations} iterations (largest scaled residual {max_residual:.3e}, tolerance {tolerance:.1e}); largest residuals: {}", list(.worst))]
    AssemblyFailed {
        iterations: usize,
        max_residual: f64,
        tolerance: f64,
        worst: Vec<EquationRef>,
    },
    /// Constraint equations that depend on others (an over-constrained loop).
    #[error("redundant constraints: {} equation(s) depend on the others: {}; set {} to RedundancyPolicy::DropDependentRows to solve with these rows removed (the reactions of the joints involved are then not unique)", .equations.len(), list(.equations), .analysis.redundancy_option())]
    RedundantConstraints {
        equations: Vec<EquationRef>,
        analysis: Analysis,
    },
    /// The constraint Jacobian lost rank at a configuration (a singular position).
    #[error("singular configuration at t = {time} s: the constraint Jacobian lost rank at {}", list(.equations))]
    SingularConfiguration {
        time: f64,
        equations: Vec<EquationRef>,
    },
    /// A solve produced non-finite numbers; `cause` names where they came from.
    #[error("non-finite value in {what} at t = {time} s: {cause}")]
    NonFinite {
        what: &'static str,
        time: f64,
        cause: String,
    },
    /// A result read for another state than the one it was solved at.
    #[error("stale solution: {0}")]
    StaleSolution(String),
    /// The linear solver failed; the message names the body or equation.
    #[error("linear solver: {0}")]
    LinearSolver(String),
    /// The fixed point of friction forces and reactions did not converge.
    #[error("friction did not converge at t = {time} s after {iterations} iterations (last change of a multiplier {change:.3e}, tolerance {tolerance:.0e} of the largest); the most loaded friction element is '{friction}' of joint '{joint}': its coefficient or geometry may make the joint self-locking")]
    FrictionNotConverged {
        friction: String,
        joint: String,
        tolerance: f64,
        iterations: usize,
        change: f64,
        time: f64,
    },
    /// A time integration step could not converge.
    #[error("integration failed at t = {time} s with step {step:.3e} s: {reason}")]
    IntegrationFailed {
        time: f64,
        step: f64,
        reason: String,
    },
    /// A run's output callback stopped it with a value of its own (recover
    /// it with `downcast`); errors of the library's own, such as a reaction
    /// read for a joint of another model, are returned as they are.
    #[error("the run was stopped by its output: {0}")]
    Stopped(Box<dyn std::error::Error + Send + Sync>),
}

/// Result alias of this crate.
pub type Result<T> = std::result::Result<T, MultibodyError>;
