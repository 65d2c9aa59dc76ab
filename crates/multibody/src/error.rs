//! The crate's one error type. Every variant names the element at fault.

use thiserror::Error;

/// One constraint equation, named for error messages and redundancy reports.
#[derive(Debug, Clone, PartialEq)]
pub struct EquationRef {
    /// Name of the joint or driver that owns the equation.
    pub element: String,
    /// Index of the equation within that element (0-based).
    pub row: usize,
    /// What the equation says, e.g. "ball: x coincidence (world x)".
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

/// Errors of model building and of the analyses.
#[derive(Debug, Error)]
pub enum MultibodyError {
    /// Two elements of the same kind share a name.
    #[error("duplicate {kind} name '{name}'")]
    DuplicateName { kind: &'static str, name: String },
    /// A name that no element has.
    #[error("unknown {kind} '{name}'")]
    UnknownName { kind: &'static str, name: String },
    /// A handle that does not belong to this model.
    #[error("{kind} handle {index} does not belong to this model")]
    InvalidHandle { kind: &'static str, index: usize },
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
    /// A driver attached to a joint kind it cannot drive.
    #[error("driver '{driver}': joint '{joint}' is a {kind} joint; {problem}")]
    InvalidDriver {
        driver: String,
        joint: String,
        kind: &'static str,
        problem: &'static str,
    },
    /// Newton's method on the position constraints did not converge.
    #[error("position assembly did not converge after {iterations} iterations (largest residual {max_residual:.3e}, tolerance {tolerance:.1e}); largest residuals: {}", list(.worst))]
    AssemblyFailed {
        iterations: usize,
        max_residual: f64,
        tolerance: f64,
        worst: Vec<EquationRef>,
    },
    /// Constraint equations that depend on others (an over-constrained loop).
    #[error("redundant constraints: {} equation(s) depend on the others: {}; use RedundancyPolicy::DropDependentRows to solve with these rows removed (their reactions are then not unique)", .equations.len(), list(.equations))]
    RedundantConstraints { equations: Vec<EquationRef> },
    /// The constraint Jacobian lost rank at a configuration (a singular position).
    #[error("singular configuration at t = {time} s: the constraint Jacobian lost rank at {}", list(.equations))]
    SingularConfiguration {
        time: f64,
        equations: Vec<EquationRef>,
    },
    /// A solve produced non-finite numbers (NaN or infinite input reached the solver).
    #[error("non-finite value in {what} at t = {time} s")]
    NonFinite { what: &'static str, time: f64 },
    /// The sparse factorisation failed for a structural reason.
    #[error("linear solver: {0}")]
    LinearSolver(String),
    /// A time integration step could not converge.
    #[error("integration failed at t = {time} s with step {step:.3e} s: {reason}; largest residuals: {}", list(.worst))]
    IntegrationFailed {
        time: f64,
        step: f64,
        reason: String,
        worst: Vec<EquationRef>,
    },
}

/// Result alias of this crate.
pub type Result<T> = std::result::Result<T, MultibodyError>;
