//! Analyses as free functions over (model, state, workspace).

pub(crate) mod applied;
pub mod assemble;
pub(crate) mod budget;
pub(crate) mod crossing;
pub mod derivatives;
pub(crate) mod diagnose;
pub mod dynamics;
pub mod energy;
pub mod equilibrium;
pub(crate) mod evaluate;
pub mod forward;
pub mod friction;
pub mod implicit;
pub mod inverse_over_time;
pub mod linearize;
pub(crate) mod measure;
pub mod modes;
pub(crate) mod rank;
pub(crate) mod rates;
pub(crate) mod reaction;
pub(crate) mod relative;
pub mod sensitivity;
mod simulate;
pub(crate) mod singular;
pub mod solution;
pub mod step;
pub(crate) mod tangent;

pub use assemble::{assemble, AssemblyOptions, AssemblyReport, LengthTolerance, RedundancyPolicy};
pub use dynamics::{inverse_dynamics, project_velocities, InverseDynamicsOptions};
pub use energy::{applied_power, constraint_residual_norm};
pub use equilibrium::{equilibrium, EquilibriumOptions, EquilibriumReport};
pub use forward::{
    Energies, ErrorControl, ForwardOptions, ForwardReport, Integrator, NewtonMethod, OutputTimes,
    DEFAULT_MAX_STEPS,
};
pub use implicit::AlphaCoefficients;
pub use inverse_over_time::{
    inverse_dynamics_over_time, inverse_dynamics_over_time_with_progress, FnTimes,
    InverseOverTimeOptions, InverseOverTimeReport, Solved, Start, UniformTimes,
};
pub use linearize::{
    hold_coordinates, linearize, Derivative, IndependentCoordinates, LinearInput, LinearOutput,
    Linearization, LinearizeOptions, Measure,
};
pub use modes::{modes, VibrationMode};
pub use sensitivity::{
    sensitivity_step, Parameter, ReactionDerivative, Seed, Sensitivity, StepSensitivities,
};
pub use simulate::{simulate, simulate_with_progress};
pub use solution::{Solution, SolutionStamp};
pub use step::{inverse_dynamics_step, predict};
