//! A rigid multibody constraint solver.
//!
//! A [`Model`] (bodies, markers, joints, drivers, forces) is described once
//! with a [`ModelBuilder`]. A [`State`] holds poses and velocities. A
//! [`Workspace`] holds the one sparse KKT system of the model, its symbolic
//! factorisation and every buffer. Analyses are free functions over the three:
//! [`analysis::assemble`], [`analysis::project_velocities`],
//! [`analysis::inverse_dynamics`], [`analysis::inverse_dynamics_step`].
//! Results are read with [`output::joint_reaction`], [`output::driver_effort`],
//! [`output::relative_motion`]. SI units throughout.

pub mod analysis;
pub mod error;
pub mod force;
pub mod joint;
pub mod kkt;
pub mod math;
pub mod model;
pub mod output;
pub mod state;
pub mod workspace;

pub use error::{EquationRef, MultibodyError, Result};
pub use force::{Force, ForceElement, VectorFn};
pub use joint::{DrivenCoordinate, GearPair, JointKind, MotionProfile};
pub use math::{Rot, Vec3};
pub use model::handles::{BodyId, DriverId, ForceId, JointId, MarkerId};
pub use model::{Body, Model, ModelBuilder};
pub use state::State;
pub use workspace::{SolverStats, Workspace};
