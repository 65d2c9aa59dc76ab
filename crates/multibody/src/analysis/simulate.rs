//! Forward dynamics' entry points: a run with the explicit integrators
//! (`forward`) or the implicit generalized-alpha method (`implicit`), as
//! the options say. Above both, so that neither names the other.

use super::assemble::check_objects;
use super::forward::{
    simulate_explicit, ByRef, Energies, ForwardOptions, ForwardReport, Integrator, OutputTimes,
};
use super::implicit::simulate_implicit;
use super::solution::Solution;
use crate::error::Result;
use crate::model::Model;
use crate::state::State;
use crate::workspace::Workspace;

/// Integrates from `state.time` through every time of `output_times` (ascending,
/// not before the start). `on_output(solution, energies)` is called at each
/// output time (and after every internal step if `record_internal_steps`),
/// with positions and velocities on the constraints and accelerations,
/// reactions and driver efforts solved. The output times do not constrain
/// the steps (only the last step ends on the last time): an output inside
/// a step is the method's continuous extension there, projected onto the
/// constraints and solved in a workspace of its own, so that the steps
/// are the same whatever the outputs (`docs/dynamics.md`).
///
/// The callback returns a `Result`, so that it can read reactions with
/// `?`; an error stops the run at once and is what the run returns (a value
/// of the caller's own goes in [`MultibodyError::Stopped`](crate::error::MultibodyError::Stopped)). A callback that
/// cannot fail still says so:
///
/// ```compile_fail
/// use multibody::analysis::{simulate, ForwardOptions};
/// fn run(m: &multibody::Model, s: &mut multibody::State, w: &mut multibody::Workspace) {
///     let _ = simulate(m, s, w, &ForwardOptions::default(), &[1.0], |_, _| {});
/// }
/// ```
pub fn simulate<T: OutputTimes + ?Sized>(
    model: &Model,
    state: &mut State,
    ws: &mut Workspace,
    options: &ForwardOptions,
    output_times: &T,
    on_output: impl FnMut(&Solution, &Energies) -> Result<()>,
) -> Result<ForwardReport> {
    simulate_with_progress(
        model,
        state,
        ws,
        options,
        output_times,
        on_output,
        &mut |_| {},
    )
}

/// [`simulate`], with `on_step(t)` called at the start of every step
/// attempted from the time `t` reached, so that a caller can show the
/// progress of a run whose output times are far apart.
pub fn simulate_with_progress<T: OutputTimes + ?Sized>(
    model: &Model,
    state: &mut State,
    ws: &mut Workspace,
    options: &ForwardOptions,
    output_times: &T,
    mut on_output: impl FnMut(&Solution, &Energies) -> Result<()>,
    on_step: &mut dyn FnMut(f64),
) -> Result<ForwardReport> {
    check_objects(model, state, ws)?;
    let output_times: &dyn OutputTimes = &ByRef(output_times);
    if let Integrator::GeneralizedAlpha { .. } = options.integrator {
        return simulate_implicit(
            model,
            state,
            ws,
            options,
            output_times,
            &mut on_output,
            on_step,
        );
    }
    simulate_explicit(model, state, ws, options, output_times, on_output, on_step)
}
