//! The Ranotor axial-piston steam expander on the generic multibody crate:
//! parameters, closed-form kinematics, the steam model, the 12-body mechanism,
//! one revolution of inverse dynamics, and the files the `expander` command writes.

pub mod export;
pub mod free_running;
pub mod geometry;
pub mod model;
pub mod params;
pub mod report;
pub mod revolution;
pub mod steam;

pub use model::{build_expander, Expander, ShaftDrive};
pub use params::{ExpanderParams, ParamError};
pub use revolution::{run_revolution, Revolution, StepRecord};

/// Errors of the expander crate.
#[derive(Debug, thiserror::Error)]
pub enum ExpanderError {
    /// A parameter is out of its range.
    #[error(transparent)]
    Param(#[from] ParamError),
    /// The mechanism could not be assembled at phi = 0 (the geometry does not close).
    #[error("the mechanism does not close for these parameters: {0}")]
    Assembly(multibody::MultibodyError),
    /// A solver error during the run.
    #[error(transparent)]
    Solver(#[from] multibody::MultibodyError),
    /// A file could not be written or read.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The cause.
        source: std::io::Error,
    },
    /// Output formatting failed.
    #[error("{0}")]
    Output(String),
}
