//! Inverse dynamics over time: a driven mechanism solved at every time of a
//! rule (assemble, project velocities, solve accelerations and reactions,
//! hand the solution to the output), so that callers do not write the loop
//! and its warm starts out again. The counterpart of
//! [`simulate`](super::simulate) for mechanisms whose motion is prescribed.

use super::assemble::{assemble, check_objects, AssemblyOptions, AssemblyReport};
use super::dynamics::{inverse_dynamics, project_velocities, InverseDynamicsOptions};
use super::forward::OutputTimes;
use super::solution::Solution;
use super::step::step_to;
use crate::error::{MultibodyError, Result};
use crate::model::Model;
use crate::state::State;
use crate::workspace::Workspace;

/// How the first time of a run is reached.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum Start {
    /// The state is set to the first time and assembled there from its
    /// poses by full Newton, its velocities projected and its accelerations
    /// and reactions solved: a run from an initial state (default).
    #[default]
    Assemble,
    /// Every time, the first included, is a step from the state as it
    /// stands: a run that continues one already solved.
    Step,
}

/// Options of [`inverse_dynamics_over_time`].
#[derive(Debug, Clone, Copy, Default)]
pub struct InverseOverTimeOptions {
    /// The tolerances and iteration limit of every assembly. The first
    /// assembly (with [`Start::Assemble`]) is as given; the steps after it
    /// start from the prediction of the earlier accelerations and always
    /// reuse the last factorisation (a chord method with a fallback to full
    /// Newton), whatever [`AssemblyOptions::reuse_factorization`] says.
    pub assembly: AssemblyOptions,
    /// The velocity projection and inverse dynamics of the first time.
    pub dynamics: InverseDynamicsOptions,
    /// How the first time is reached.
    pub start: Start,
}

/// What a run did.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct InverseOverTimeReport {
    /// Times solved and handed to the output (all of the rule's).
    pub solved: usize,
    /// Newton corrections over every assembly of the run.
    pub iterations: usize,
}

/// One solved time of a run, lent to the output: the solution, and the
/// state and workspace it was solved in for analyses that reuse its
/// factorisation (a sensitivity step, say).
#[derive(Debug)]
pub struct Solved<'a> {
    model: &'a Model,
    state: &'a State,
    ws: &'a mut Workspace,
    assembly: &'a AssemblyReport,
    index: usize,
    /// The workspace's solve stamp of this time (see [`Solution::of_solve`]).
    solve: Option<(u64, u64)>,
}

impl Solved<'_> {
    /// The index `k` of this time in the rule.
    pub fn index(&self) -> usize {
        self.index
    }
    /// The time [s].
    pub fn time(&self) -> f64 {
        self.state.time
    }
    /// What the assembly at this time did.
    pub fn assembly(&self) -> &AssemblyReport {
        self.assembly
    }
    /// The state solved at (accelerations included).
    pub fn state(&self) -> &State {
        self.state
    }
    /// The solution: reactions, efforts, relative motion (its
    /// [`Solution::assembly`] is this time's).
    pub fn solution(&self) -> Solution<'_> {
        Solution::of_solve(
            self.model,
            self.state,
            self.ws,
            Some(self.assembly.clone()),
            self.solve,
        )
    }
    /// The model, the state and its workspace, for an analysis that uses
    /// the workspace's factorisation of this state. What it leaves in the
    /// workspace the next step replaces.
    pub fn parts(&mut self) -> (&Model, &State, &mut Workspace) {
        (self.model, self.state, self.ws)
    }
}

/// Solves inverse dynamics at every time of `times` (a slice, an array, a
/// `Vec` or a rule giving the `k`-th time), in order, and hands each solved
/// time to `on_output`. With [`Start::Assemble`] the first time is assembled
/// from the state's poses; every later time is a step
/// ([`inverse_dynamics_step`](super::inverse_dynamics_step)): a prediction
/// from the earlier accelerations, a chord-Newton assembly on the last
/// factorisation, the velocity projection and the solve. The steps allocate
/// nothing after the first.
///
/// The output returns a `Result`, so that it can read reactions with `?`;
/// an error stops the run at once and is what the run returns (a value of
/// the caller's own goes in [`MultibodyError::Stopped`]). An error of a
/// solve is returned as it is, with the state at the time that failed.
pub fn inverse_dynamics_over_time<T: OutputTimes + ?Sized>(
    model: &Model,
    state: &mut State,
    ws: &mut Workspace,
    options: &InverseOverTimeOptions,
    times: &T,
    on_output: impl FnMut(&mut Solved<'_>) -> Result<()>,
) -> Result<InverseOverTimeReport> {
    inverse_dynamics_over_time_with_progress(
        model,
        state,
        ws,
        options,
        times,
        on_output,
        &mut |_| {},
    )
}

/// [`inverse_dynamics_over_time`], with `on_step(t)` called before every
/// time is solved with the time `t` reached (as
/// [`simulate_with_progress`](super::simulate_with_progress) does), so that a
/// caller can show progress apart from its outputs.
pub fn inverse_dynamics_over_time_with_progress<T: OutputTimes + ?Sized>(
    model: &Model,
    state: &mut State,
    ws: &mut Workspace,
    options: &InverseOverTimeOptions,
    times: &T,
    mut on_output: impl FnMut(&mut Solved<'_>) -> Result<()>,
    on_step: &mut dyn FnMut(f64),
) -> Result<InverseOverTimeReport> {
    check_objects(model, state, ws)?;
    let mut report = InverseOverTimeReport::default();
    for k in 0..times.count() {
        let t = times.time(k);
        if !t.is_finite() {
            return Err(MultibodyError::InvalidParameter {
                element: "analysis",
                name: "inverse dynamics over time".into(),
                parameter: "times",
                problem: format!("time {k} must be finite (got {t} s)"),
            });
        }
        on_step(state.time);
        let assembly = if k == 0 && options.start == Start::Assemble {
            state.time = t;
            let assembly = assemble(model, state, ws, &options.assembly)?;
            project_velocities(model, state, ws, &options.dynamics)?;
            inverse_dynamics(model, state, ws, &options.dynamics)?;
            assembly
        } else {
            step_to(model, state, ws, t, &options.assembly)?
        };
        report.iterations += assembly.iterations;
        report.solved += 1;
        let solve = ws.kkt.solved();
        on_output(&mut Solved {
            model,
            state,
            ws,
            assembly: &assembly,
            index: k,
            solve,
        })?;
    }
    Ok(report)
}

/// `count` times `step` apart from `start`: the `k`-th is
/// `start + k step` (computed alone, so that no list is held).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UniformTimes {
    /// The first time [s].
    pub start: f64,
    /// The spacing [s].
    pub step: f64,
    /// How many times.
    pub count: usize,
}

impl OutputTimes for UniformTimes {
    fn count(&self) -> usize {
        self.count
    }
    fn time(&self, k: usize) -> f64 {
        self.start + k as f64 * self.step
    }
}

/// `count` times, the `k`-th given by `time(k)`: a rule written in place
/// (`k as f64 * dt` from `k = 1`, say).
#[derive(Debug, Clone, Copy)]
pub struct FnTimes<F> {
    /// How many times.
    pub count: usize,
    /// The `k`-th time [s].
    pub time: F,
}

impl<F: Fn(usize) -> f64> OutputTimes for FnTimes<F> {
    fn count(&self) -> usize {
        self.count
    }
    fn time(&self, k: usize) -> f64 {
        (self.time)(k)
    }
}
