//! The exception hierarchy: `RanotorError` and one subclass per kind of
//! fault, chosen from the library's error variant, the message the
//! library's own. A panic is caught at the boundary and raised as a
//! `RanotorError` ("internal error: ..."), never an abort.

use expander::error::SweepError;
use expander::study::optimize::OptimizeError;
use expander::{ExpanderError, ParamError};
use mbs::MbsError;
use multibody::MultibodyError;
use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;
use std::panic::{catch_unwind, AssertUnwindSafe};

create_exception!(
    ranotor,
    RanotorError,
    PyException,
    "Every error of the package."
);
create_exception!(
    ranotor,
    ModelError,
    RanotorError,
    "A model that cannot be built: text that is not a model file (TOML/JSON, the schema), a repeated or unknown name in the builder."
);
create_exception!(
    ranotor,
    ParameterError,
    ModelError,
    "A value that cannot be right: out of its range, not finite, a field naming no element of the file, an unknown parameter path."
);
create_exception!(
    ranotor,
    AssemblyError,
    RanotorError,
    "The mechanism does not close: assembly did not converge, or a singular position."
);
create_exception!(
    ranotor,
    RedundancyError,
    RanotorError,
    "Dependent constraint equations where the analysis does not allow them."
);
create_exception!(
    ranotor,
    IntegrationError,
    RanotorError,
    "Forward dynamics failed: a step that cannot be taken, or more steps than allowed."
);
create_exception!(
    ranotor,
    SolverError,
    RanotorError,
    "A solve failed: a non-finite value, friction that does not converge, no static equilibrium."
);

/// Adds the classes to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("RanotorError", py.get_type::<RanotorError>())?;
    m.add("ModelError", py.get_type::<ModelError>())?;
    m.add("ParameterError", py.get_type::<ParameterError>())?;
    m.add("AssemblyError", py.get_type::<AssemblyError>())?;
    m.add("RedundancyError", py.get_type::<RedundancyError>())?;
    m.add("IntegrationError", py.get_type::<IntegrationError>())?;
    m.add("SolverError", py.get_type::<SolverError>())?;
    Ok(())
}

/// The class of a solver error, by its variant (every variant named, so
/// that a new one is a compile error here rather than a guess).
pub fn multibody_error(e: &MultibodyError, message: String) -> PyErr {
    use MultibodyError as E;
    match e {
        E::DuplicateName { .. }
        | E::UnknownName { .. }
        | E::InvalidHandle { .. }
        | E::ForeignObject { .. }
        | E::SelfJoint { .. } => ModelError::new_err(message),
        E::InvalidParameter { .. } | E::InvalidCoordinate { .. } => {
            ParameterError::new_err(message)
        }
        E::AssemblyFailed { .. } | E::SingularConfiguration { .. } => {
            AssemblyError::new_err(message)
        }
        E::RedundantConstraints { .. } => RedundancyError::new_err(message),
        E::StepLimit { .. } | E::IntegrationFailed { .. } => IntegrationError::new_err(message),
        E::NonFinite { .. }
        | E::StaleSolution(_)
        | E::LinearSolver(_)
        | E::FrictionNotConverged { .. }
        | E::NoEquilibrium { .. }
        | E::EquilibriumNotUnique { .. } => SolverError::new_err(message),
        E::Stopped(_) => RanotorError::new_err(message),
    }
}

/// The exception of a model file's error.
pub fn mbs_error(e: &MbsError) -> PyErr {
    mbs_error_with(e, e.to_string())
}

/// The class of a model file's error, by its variant: text that is not a
/// model file (`Parse`, a format or file that is not one) is a
/// `ModelError`; a field whose value cannot be right (`Invalid`: out of
/// range, not finite, or naming no element) a `ParameterError`, which is a
/// `ModelError` too; an analysis's failure the class of the solver's error;
/// a file, an output or a co-simulation unit's fault the base class.
fn mbs_error_with(e: &MbsError, message: String) -> PyErr {
    match e {
        MbsError::Parse { .. }
        | MbsError::UnknownFormat { .. }
        | MbsError::Directory { .. }
        | MbsError::TooLarge { .. } => ModelError::new_err(message),
        MbsError::Invalid { .. } => ParameterError::new_err(message),
        MbsError::Analysis { source, .. } | MbsError::Check { source, .. } => {
            multibody_error(source, message)
        }
        MbsError::Stopped { source, .. } => mbs_error_with(source, message),
        MbsError::Io { .. } | MbsError::Output { .. } | MbsError::Fmu(_) => {
            RanotorError::new_err(message)
        }
    }
}

/// The class of an expander error, by its variant.
pub fn expander_error(e: &ExpanderError) -> PyErr {
    let message = e.to_string();
    match e {
        ExpanderError::Param(_)
        | ExpanderError::NotDifferentiable { .. }
        | ExpanderError::UnknownFigure { .. } => ParameterError::new_err(message),
        ExpanderError::Assembly(_) => AssemblyError::new_err(message),
        ExpanderError::Step { source, .. } => multibody_error(source, message),
        ExpanderError::Solver(source) => multibody_error(source, message),
        ExpanderError::Model(source) => mbs_error_with(source, message),
        ExpanderError::Sweep(s) => match s {
            SweepError::Vary { .. }
            | SweepError::Shard { .. }
            | SweepError::Design(_)
            | SweepError::UnknownFigure { .. } => ParameterError::new_err(message),
            SweepError::AllFailed { .. } => SolverError::new_err(message),
            SweepError::File { .. } | SweepError::Merge(_) => RanotorError::new_err(message),
        },
        ExpanderError::Io { .. }
        | ExpanderError::Stdout(_)
        | ExpanderError::Output(_)
        | ExpanderError::Animation(_) => RanotorError::new_err(message),
    }
}

/// The class of an optimisation's error, by its variant: a problem that
/// is not well posed (figures, bounds, variables) is a `ParameterError`;
/// a model that fails at a point, or a minimiser that stops, a
/// `SolverError`; the expander's own errors their class.
pub fn optimize_error(e: &OptimizeError) -> PyErr {
    use OptimizeError as O;
    let message = e.to_string();
    match e {
        O::UnknownFigure { .. }
        | O::Bounds { .. }
        | O::NotContinuous(_)
        | O::Duplicate(_)
        | O::BoundOutOfLimits { .. }
        | O::NoEffect(_)
        | O::NotFinite { .. }
        | O::Empty(_)
        | O::NoDerivative(_) => ParameterError::new_err(message),
        O::ModelFailed { .. } | O::Infeasible(_) | O::Solver(_) => SolverError::new_err(message),
        O::Model(source) => expander_error(source),
    }
}

/// The exception of a parameter set's error.
pub fn param_error(e: &ParamError) -> PyErr {
    ParameterError::new_err(e.to_string())
}

/// Why a run stopped early: Ctrl-C (the pending `KeyboardInterrupt`, or
/// another exception a signal handler raised), or a progress callback's
/// own exception.
#[derive(Default)]
pub struct Interrupt(pub Option<PyErr>);

/// Runs `f`, a panic raised as `RanotorError` with its message.
pub fn guard<T>(f: impl FnOnce() -> PyResult<T>) -> PyResult<T> {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(r) => r,
        Err(payload) => {
            let text = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "no message".into());
            Err(RanotorError::new_err(format!("internal error: {text}")))
        }
    }
}
