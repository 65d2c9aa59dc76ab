//! The Ranotor axial-piston steam expander on the generic multibody crate:
//! parameters, closed-form kinematics, the steam model, the 12-body mechanism,
//! one revolution of inverse dynamics, and the files the `expander` command writes.

pub mod animate;
pub mod balancing;
pub mod brake;
pub mod description;
pub mod error;
pub mod export;
pub mod fmu;
pub mod free_running;
pub mod imposed_speed;
pub mod interface;
pub mod machine;
pub mod model;
pub mod params;
pub mod report;
pub mod revolution;
pub mod speed_mode;
pub mod steam;
pub mod study;
pub mod tribology;

pub use error::{ExpanderError, ParamError};
pub use model::{build_expander, Expander, ShaftDrive};
/// The geometry resolved from the parameters (a part of [`params`]).
pub use params::resolved as geometry;
pub use params::ExpanderParams;
pub use revolution::{run_revolution, Revolution, StepRecord};
