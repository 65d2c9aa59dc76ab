//! The usual start of a test: a model assembled at its initial state, its
//! velocities projected and its accelerations and multipliers solved; and
//! forward-dynamics options tight enough for closed-form comparisons.
#![allow(dead_code)]

use multibody::analysis::{
    assemble, inverse_dynamics, project_velocities, AssemblyOptions, ForwardOptions, Integrator,
    InverseDynamicsOptions, RedundancyPolicy,
};
use multibody::{Model, State, Workspace};

/// The initial state assembled, projected and solved under `policy`.
pub fn solved_start_with(model: &Model, policy: RedundancyPolicy) -> (State, Workspace) {
    let mut state = State::initial(model);
    let mut ws = Workspace::new(model).unwrap();
    let assembly = AssemblyOptions {
        redundancy: policy,
        ..Default::default()
    };
    assemble(model, &mut state, &mut ws, &assembly).unwrap();
    let opts = InverseDynamicsOptions { redundancy: policy };
    project_velocities(model, &mut state, &mut ws, &opts).unwrap();
    inverse_dynamics(model, &mut state, &mut ws, &opts).unwrap();
    (state, ws)
}

/// [`solved_start_with`] under the default policy (redundant equations are errors).
pub fn solved_start(model: &Model) -> (State, Workspace) {
    solved_start_with(model, RedundancyPolicy::Error)
}

/// Dormand-Prince at 1e-12 (relative, lengths relative to the model's size,
/// angles): errors of order 1e-10 over a second of smooth motion.
pub fn tight_forward_options() -> ForwardOptions {
    ForwardOptions {
        integrator: Integrator::DormandPrince {
            rtol: 1e-12,
            atol_length: 1e-12,
            atol_angle: 1e-12,
            initial_step: 1e-4,
            min_step: 1e-12,
        },
        ..Default::default()
    }
}
