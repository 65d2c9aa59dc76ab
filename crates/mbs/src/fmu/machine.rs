//! A model file's unit advanced by its caller: the forward dynamics of the
//! `[fmu]` table's analysis, from that analysis's initial state, with its
//! integrator and options, the inputs held constant between calls, and the
//! outputs read from the analysis's table row at the present time. Each
//! call of [`ModelMachine::advance_to`] is one run of the integrator (which
//! restarts there with the analysis's first step): a run to the end in one
//! call takes the steps of `mbs run` and ends on its last row.

use super::input_load::{InputLoad, LoadValues};
use super::{component_value, numeric_parameters, parameter_variable, plan, Plan};
use crate::build::{build_with, Built, Laws};
use crate::error::{analysis_error, invalid, MbsError, Result};
use crate::run::{forward_options, grid_time, policy, start_state};
use crate::schema::{AnalysisSpec, ForceSpec, LoadFrameSpec, ModelFile};
use crate::Format;
use multibody::analysis::{simulate, Energies, ForwardOptions};
use multibody::force::LoadFrame;
use multibody::{ForceElement, State, Workspace};
use std::sync::Arc;

/// The machine of one model file with its parameters and inputs.
pub struct ModelMachine {
    file: ModelFile,
    plan: Plan,
    built: Built,
    options: ForwardOptions,
    state: State,
    ws: Workspace,
    /// The analysis's start time [s]: the machine's time 0.
    start: f64,
    /// The loads the inputs set, one per force with inputs, with the
    /// force's index in the file.
    loads: Vec<(usize, Arc<LoadValues>)>,
    inputs: Vec<f64>,
    /// The analysis's table row at the present time.
    row: Vec<f64>,
    /// Applied work, driver work and dissipated energy of the finished
    /// integrator runs [J].
    works: [f64; 3],
}

impl std::fmt::Debug for ModelMachine {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "ModelMachine({}, t = {} s)", self.file.name, self.time())
    }
}

impl ModelMachine {
    /// The machine of the model file `text` with its numeric parameters
    /// (`parameters`, by name, as `mbs run --set parameters.NAME=VALUE`:
    /// only those that differ from the file's are applied) and `inputs` (in
    /// the `[fmu]` table's order), at the analysis's start.
    pub fn new(
        text: &str,
        format: Format,
        parameters: &[(String, f64)],
        inputs: &[f64],
    ) -> Result<Self> {
        let given = numeric_parameters(text, format)?;
        let mut sets = Vec::new();
        for (name, value) in parameters {
            let Some((_, start)) = given.iter().find(|(n, _)| n == name) else {
                return Err(invalid(
                    format!("parameters.{name}"),
                    "is not a numeric parameter of the file",
                ));
            };
            if !value.is_finite() {
                return Err(invalid(
                    parameter_variable(name),
                    format!("must be a finite number, got {value}"),
                ));
            }
            if value.to_bits() != start.to_bits() {
                sets.push(format!("parameters.{name}={value:?}"));
            }
        }
        let file = crate::parse_with(text, format, &sets)?;
        let plain = crate::build::build(&file, true)?;
        crate::run::prepare(&file, &plain)?;
        let first =
            plan(&file, &plain)?.ok_or_else(|| invalid("fmu", "the file has no [fmu] table"))?;
        drop(plain);
        // One load per force with inputs, from the file's values.
        let mut loads: Vec<(usize, Arc<LoadValues>)> = Vec::new();
        for p in &first.inputs {
            if !loads.iter().any(|(f, _)| *f == p.force) {
                let f = &file.forces[p.force];
                let v = std::array::from_fn(|k| component_value(f, k).unwrap_or(0.0));
                loads.push((p.force, LoadValues::new(v)));
            }
        }
        let mut laws = Laws::new();
        for (force, values) in &loads {
            let ForceSpec::Constant {
                name,
                marker,
                frame,
                ..
            } = &file.forces[*force]
            else {
                unreachable!("the plan holds constant forces only");
            };
            let frame = match frame {
                LoadFrameSpec::World => LoadFrame::World,
                LoadFrameSpec::Marker => LoadFrame::Marker,
            };
            let marker = marker.clone();
            let values = values.clone();
            laws.force(name.clone(), move |at: &crate::build::Elements| {
                let m = at.marker(&marker)?;
                Ok(ForceElement::Law(Arc::new(InputLoad::new(
                    m,
                    frame,
                    values.clone(),
                ))))
            });
        }
        let built = build_with(&file, true, &laws)?;
        let plan = plan(&file, &built)?.expect("checked above");
        let index = plan.analysis;
        let AnalysisSpec::ForwardDynamics {
            time,
            integrator,
            max_step,
            max_steps,
            redundancy,
            ..
        } = &file.analyses[index]
        else {
            unreachable!("the plan's analysis is a forward_dynamics one");
        };
        let path = format!("analyses[{index}]");
        let options = forward_options(&path, integrator, *max_step, *max_steps)?;
        let start = grid_time(time, 0);
        let state = start_state(&file, &built, index, start, *redundancy, &mut Vec::new())?;
        let mut ws = Workspace::new(&built.model)
            .map_err(|e| analysis_error(index, file.analyses[index].name(), e))?;
        ws.set_redundancy(policy(*redundancy));
        let mut machine = ModelMachine {
            inputs: plan
                .inputs
                .iter()
                .map(|p| component_value(&file.forces[p.force], p.component).unwrap_or(0.0))
                .collect(),
            file,
            plan,
            built,
            options,
            state,
            ws,
            start,
            loads,
            row: Vec::new(),
            works: [0.0; 3],
        };
        machine.set_input_values(inputs)?;
        // The row at the start: the analysis's first.
        machine.probe()?;
        Ok(machine)
    }

    /// The file as read, with its parameters applied.
    pub fn file(&self) -> &ModelFile {
        &self.file
    }

    /// The present time from the analysis's start [s].
    pub fn time(&self) -> f64 {
        self.state.time - self.start
    }

    /// The number of outputs.
    pub fn output_count(&self) -> usize {
        self.plan.outputs.len()
    }

    /// Output `k` (in the `[fmu]` table's order) at the present time.
    pub fn output(&self, k: usize) -> f64 {
        self.row[self.plan.outputs[k]]
    }

    /// The analysis's whole table row at the present time (time first).
    pub fn row(&self) -> &[f64] {
        &self.row
    }

    /// The inputs in force.
    pub fn inputs(&self) -> &[f64] {
        &self.inputs
    }

    /// Checks and stores the input values in the loads.
    fn set_input_values(&mut self, inputs: &[f64]) -> Result<()> {
        let spec = self.file.fmu.as_ref().expect("the plan read it");
        if inputs.len() != self.plan.inputs.len() {
            return Err(MbsError::Fmu(format!(
                "the unit takes {} input(s), not {}",
                self.plan.inputs.len(),
                inputs.len()
            )));
        }
        if let Some(k) = inputs.iter().position(|x| !x.is_finite()) {
            return Err(MbsError::Fmu(format!(
                "input {} = {}: must be a finite number",
                spec.inputs[k].name, inputs[k]
            )));
        }
        for (force, values) in &self.loads {
            let mut v = values.get();
            for (p, &x) in self.plan.inputs.iter().zip(inputs) {
                if p.force == *force {
                    v[p.component] = x;
                }
            }
            values.set(v);
        }
        self.inputs = inputs.to_vec();
        Ok(())
    }

    /// Sets the inputs from now on (finite, in the `[fmu]` table's order);
    /// the outputs are those of the new inputs at the present time. A
    /// refused value leaves the inputs as they were.
    pub fn set_inputs(&mut self, inputs: &[f64]) -> Result<()> {
        if inputs == self.inputs.as_slice() {
            return Ok(());
        }
        let before = self.inputs.clone();
        self.set_input_values(inputs)?;
        if let Err(e) = self.probe() {
            self.set_input_values(&before)?;
            return Err(e);
        }
        Ok(())
    }

    /// Integrates to `t` [s from the start], at or after the present time,
    /// with the analysis's integrator and error control. At the present
    /// time it does nothing. An integration failure is the analysis's
    /// error (naming the time and the step).
    pub fn advance_to(&mut self, t: f64) -> Result<()> {
        let target = self.start + t;
        if !(target.is_finite() && target >= self.state.time) {
            return Err(MbsError::Fmu(format!(
                "the machine cannot go from t = {} s to t = {t} s: time only runs forward",
                self.time()
            )));
        }
        if target == self.state.time {
            return Ok(());
        }
        self.integrate_to(target)
    }

    /// The table's row at the present time, solved on a copy of the state
    /// in a workspace of its own: the state the integrator goes on from is
    /// left as it was (a solve projects the velocities once more, which
    /// would change the run in its last digits).
    fn probe(&mut self) -> Result<()> {
        let mut state = self.state.clone();
        let mut ws = Workspace::new(&self.built.model).map_err(|e| self.failed(e))?;
        ws.set_redundancy(self.ws.redundancy());
        let t = state.time;
        let (row, _) = record_run(self, &mut state, &mut ws, t).map_err(|e| self.failed(e))?;
        self.row = row;
        self.check_row()
    }

    fn failed(&self, e: multibody::MultibodyError) -> MbsError {
        let index = self.plan.analysis;
        analysis_error(index, self.file.analyses[index].name(), e)
    }

    /// One run of the integrator to model time `target`, recording the
    /// table's row there.
    fn integrate_to(&mut self, target: f64) -> Result<()> {
        let Self { state, ws, .. } = self;
        let (row, e) = record_run_split(
            &self.built.model,
            &self.options,
            &self.plan.recorder,
            self.works,
            state,
            ws,
            target,
        )
        .map_err(|e| self.failed(e))?;
        self.row = row;
        self.works[0] += e.applied_work;
        self.works[1] += e.driver_work;
        self.works[2] += e.dissipated;
        self.check_row()
    }

    /// An error unless every value of the row is finite.
    fn check_row(&self) -> Result<()> {
        if let Some(k) = self.row.iter().position(|x| !x.is_finite()) {
            let index = self.plan.analysis;
            return Err(MbsError::Fmu(format!(
                "analyses[{index}] ('{}'): {} is {} at t = {} s",
                self.file.analyses[index].name(),
                self.plan.recorder.columns()[k],
                self.row[k],
                self.state.time
            )));
        }
        Ok(())
    }
}

/// One run of the integrator from `state` to model time `target`: the
/// table's row there and the run's energies (works of this run only; the
/// row's are `works` more).
fn record_run(
    m: &ModelMachine,
    state: &mut State,
    ws: &mut Workspace,
    target: f64,
) -> multibody::Result<(Vec<f64>, Energies)> {
    record_run_split(
        &m.built.model,
        &m.options,
        &m.plan.recorder,
        m.works,
        state,
        ws,
        target,
    )
}

/// [`record_run`] of the machine's parts.
fn record_run_split(
    model: &multibody::Model,
    options: &ForwardOptions,
    recorder: &crate::run::Recorder,
    works: [f64; 3],
    state: &mut State,
    ws: &mut Workspace,
    target: f64,
) -> multibody::Result<(Vec<f64>, Energies)> {
    let mut row = Vec::with_capacity(recorder.columns().len());
    let report = simulate(model, state, ws, options, &[target], |sol, e| {
        let total = Energies {
            applied_work: works[0] + e.applied_work,
            driver_work: works[1] + e.driver_work,
            dissipated: works[2] + e.dissipated,
            ..*e
        };
        recorder.record(sol, Some(&total), &mut row)
    })?;
    Ok((row, report.energies))
}
