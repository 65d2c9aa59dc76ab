//! Kinematics, inverse dynamics and sensitivities at a list of times (any
//! ascending times, not only a file's uniform grid): the model file's
//! columns, solved by the library's `inverse_dynamics_over_time` over the
//! times as a slice, the file's initial conditions honoured as `mbs run`
//! honours them.

use crate::errors::{guard, mbs_error, ParameterError};
use crate::model_api::table;
use crate::progress::Watch;
use expander::study::sensitivity_report::path_slug;
use mbs::build::Built;
use mbs::schema::{AnalysisSpec, ReactionFrameSpec, RedundancySpec, TimeGrid};
use mbs::{Format, MbsError, ModelFile};
use multibody::analysis::{
    inverse_dynamics_over_time, sensitivity_step, InverseOverTimeOptions, Parameter,
    RedundancyPolicy, Sensitivity, Solved,
};
use multibody::{DriverId, JointId, MultibodyError, State, Workspace};
use numpy::PyReadonlyArray1;
use pyo3::prelude::*;
use std::cell::RefCell;

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(model_solve_at, m)?)?;
    m.add_function(wrap_pyfunction!(model_sensitivities, m)?)?;
    Ok(())
}

/// The analysis a list of times serves.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Kind {
    Kinematics,
    InverseDynamics,
}

fn kind_of(name: &str) -> PyResult<Kind> {
    match name {
        "kinematics" => Ok(Kind::Kinematics),
        "inverse_dynamics" => Ok(Kind::InverseDynamics),
        other => Err(ParameterError::new_err(format!(
            "analysis '{other}': at a list of times, 'kinematics' or 'inverse_dynamics'"
        ))),
    }
}

fn redundancy_of(name: &str) -> PyResult<RedundancySpec> {
    match name {
        "error" => Ok(RedundancySpec::Error),
        "drop_dependent_rows" => Ok(RedundancySpec::DropDependentRows),
        other => Err(ParameterError::new_err(format!(
            "redundancy '{other}': 'error' or 'drop_dependent_rows'"
        ))),
    }
}

/// The times, checked: at least one, finite, strictly ascending (the first
/// at fault named), at most the rows an analysis may have.
fn checked_times(times: PyReadonlyArray1<'_, f64>) -> PyResult<Vec<f64>> {
    let times = times.as_slice()?.to_vec();
    if times.is_empty() {
        return Err(ParameterError::new_err(
            "times: at least one time is needed",
        ));
    }
    if times.len() > mbs::run::MAX_ROWS {
        return Err(ParameterError::new_err(format!(
            "times: at most {} times, got {}",
            mbs::run::MAX_ROWS,
            times.len()
        )));
    }
    for (k, &t) in times.iter().enumerate() {
        if !t.is_finite() {
            return Err(ParameterError::new_err(format!(
                "times[{k}]: must be finite, got {t}"
            )));
        }
        if k > 0 && t <= times[k - 1] {
            return Err(ParameterError::new_err(format!(
                "times[{k}]: must be after times[{}] ({} s), got {t} s",
                k - 1,
                times[k - 1]
            )));
        }
    }
    Ok(times)
}

/// The file with its analyses replaced by the one these times serve: the
/// recorder's columns follow its kind, the initial conditions' velocities
/// are those of its index 0.
fn with_analysis(
    mut file: ModelFile,
    kind: Kind,
    times: &[f64],
    redundancy: RedundancySpec,
) -> ModelFile {
    let last = times[times.len() - 1];
    let time = TimeGrid {
        start: times[0],
        end: last,
        steps: (times.len() - 1).max(1),
    };
    let name = match kind {
        Kind::Kinematics => "kinematics",
        Kind::InverseDynamics => "inverse_dynamics",
    }
    .to_string();
    file.analyses = vec![match kind {
        Kind::Kinematics => AnalysisSpec::Kinematics {
            name,
            time,
            redundancy,
        },
        Kind::InverseDynamics => AnalysisSpec::InverseDynamics {
            name,
            time,
            redundancy,
        },
    }];
    file.plots.clear();
    file
}

/// What a run at listed times produced.
struct Listed {
    columns: Vec<String>,
    values: Vec<f64>,
    facts: serde_json::Map<String, serde_json::Value>,
}

/// Solves `file`'s one analysis (from [`with_analysis`]) at every time,
/// recording the file's columns; `extra(solved)` after each row (a
/// sensitivity step). Ctrl-C (seen by `watch`) stops it at the next time.
fn solve_listed(
    file: &ModelFile,
    built: &Built,
    kind: Kind,
    times: &[f64],
    redundancy: RedundancySpec,
    watch: &RefCell<Watch>,
    mut extra: impl FnMut(&mut Solved<'_>) -> multibody::Result<()>,
) -> Result<Listed, MbsError> {
    let a = &file.analyses[0];
    let failed = |e: MultibodyError| MbsError::Analysis {
        index: 0,
        name: a.name().to_string(),
        source: Box::new(e),
    };
    let recorder = mbs::run::Recorder::new(file, built, a)?;
    let model = &built.model;
    let policy = match redundancy {
        RedundancySpec::Error => RedundancyPolicy::Error,
        RedundancySpec::DropDependentRows => RedundancyPolicy::DropDependentRows,
    };
    let mut state = State::initial(model);
    state.time = times[0];
    let mut state = state.rebind(model).map_err(failed)?;
    let mut facts = serde_json::Map::new();
    if mbs::initial::gives_velocities(file) {
        let c = mbs::initial::consistent_velocities(file, built, 0, &state, policy)?;
        if let Some((v, w)) = c.velocities {
            state.velocity_w = v;
            state.angular_velocity_b = w;
        }
        if !c.changes.is_empty() {
            facts.insert(mbs::run::INITIAL_CHANGES.into(), c.changes.into());
        }
    }
    let mut ws = Workspace::new(model).map_err(failed)?;
    ws.set_redundancy(policy);
    let mut values = Vec::with_capacity(times.len() * recorder.columns().len());
    let mut row = Vec::with_capacity(recorder.columns().len());
    let mut dropped = 0;
    let mut refused: Option<MbsError> = None;
    let report = inverse_dynamics_over_time(
        model,
        &mut state,
        &mut ws,
        &InverseOverTimeOptions::default(),
        times,
        |s| {
            if s.index() == 0 {
                dropped = s.assembly().dropped.len();
                let free =
                    model.coordinate_count() as i64 - (model.equation_count() - dropped) as i64;
                if kind == Kind::Kinematics && free != 0 {
                    let e = MbsError::Invalid {
                        path: "kinematics".into(),
                        message: format!(
                            "a kinematic analysis needs drivers that leave the mechanism no freedom; these leave {free} degree(s) of freedom (use inverse_dynamics)"
                        ),
                    };
                    let why = e.to_string();
                    refused = Some(e);
                    return Err(MultibodyError::Stopped(why.into()));
                }
            }
            recorder.record(&s.solution(), None, &mut row)?;
            values.extend_from_slice(&row);
            extra(s)?;
            if watch.borrow_mut().tick(s.index() + 1, times.len(), false) {
                return Err(MultibodyError::Stopped("interrupted".into()));
            }
            Ok(())
        },
    );
    if let Some(e) = refused {
        return Err(e);
    }
    let report = report.map_err(failed)?;
    facts.insert("newton_iterations".into(), report.iterations.into());
    facts.insert("dropped_equations".into(), dropped.into());
    Ok(Listed {
        columns: recorder.columns().to_vec(),
        values,
        facts,
    })
}

/// One analysis's table at listed times: (name, columns, rows, facts JSON).
type ListedOut<'py> = (String, Vec<String>, Bound<'py, PyAny>, String);

/// Kinematics or inverse dynamics (`kind`) of a model file's text at every
/// time of `times` (ascending, not necessarily uniform): the columns of the
/// file's outputs, one row per time.
#[pyfunction]
#[pyo3(signature = (text, fmt, kind, times, redundancy="error", progress=None))]
fn model_solve_at<'py>(
    py: Python<'py>,
    text: &str,
    fmt: &str,
    kind: &str,
    times: PyReadonlyArray1<'py, f64>,
    redundancy: &str,
    progress: Option<Py<PyAny>>,
) -> PyResult<ListedOut<'py>> {
    guard(|| {
        let kind = kind_of(kind)?;
        let redundancy = redundancy_of(redundancy)?;
        let times = checked_times(times)?;
        let file = with_analysis(parse(text, fmt)?, kind, &times, redundancy);
        let name = file.analyses[0].name().to_string();
        let watch = Watch::new(progress);
        let (run, mut watch) = py.detach(move || {
            let watch = RefCell::new(watch);
            let run = mbs::build::build(&file, true).and_then(|built| {
                solve_listed(&file, &built, kind, &times, redundancy, &watch, |_| Ok(()))
            });
            (run, watch.into_inner())
        });
        if let Some(e) = watch.interrupt.0.take() {
            return Err(e);
        }
        let listed = run.map_err(|e| mbs_error(&e))?;
        let facts = serde_json::Value::Object(listed.facts).to_string();
        let (columns, array) = table(py, listed.columns, listed.values)?;
        Ok((name, columns, array, facts))
    })
}

fn parse(text: &str, fmt: &str) -> PyResult<ModelFile> {
    let format = match fmt {
        "toml" => Format::Toml,
        "json" => Format::Json,
        other => {
            return Err(crate::errors::ModelError::new_err(format!(
                "unknown format '{other}': 'toml' or 'json'"
            )))
        }
    };
    mbs::parse(text, format).map_err(|e| mbs_error(&e))
}

/// One derivative column's source.
#[derive(Clone, Copy)]
enum Quantity {
    /// A body's centre-of-mass position (world), axis.
    Position(usize, usize),
    /// A body's centre-of-mass velocity (world), axis.
    Velocity(usize, usize),
    /// A joint's force ON body i (world), axis.
    Force(JointId, usize),
    /// A joint's torque ON body i (world), axis.
    Torque(JointId, usize),
    /// A driver's effort.
    Effort(DriverId),
    /// The kinetic energy.
    KineticEnergy,
}

const XYZ: [&str; 3] = ["x", "y", "z"];

/// The derivative columns of the file's outputs that sensitivities have:
/// body positions and velocities, world reactions, driver efforts, the
/// kinetic energy (the quantity's column name, and where it comes from).
fn quantities(
    file: &ModelFile,
    built: &Built,
    base_columns: &[String],
) -> Result<Vec<(String, Quantity)>, MbsError> {
    let o = &file.outputs;
    let mut out = Vec::new();
    let moving = |path: String, name: &str| -> Result<usize, MbsError> {
        built
            .bodies
            .get(name)
            .and_then(|b| b.moving())
            .ok_or_else(|| MbsError::Invalid {
                path,
                message: format!("no moving body named \"{name}\""),
            })
    };
    for (k, name) in o.body_poses.iter().enumerate() {
        let b = moving(format!("outputs.body_poses[{k}]"), name)?;
        for (a, x) in XYZ.iter().enumerate() {
            out.push((
                format!("{name}.position_world_{x}_m"),
                Quantity::Position(b, a),
            ));
        }
    }
    for (k, name) in o.body_velocities.iter().enumerate() {
        let b = moving(format!("outputs.body_velocities[{k}]"), name)?;
        for (a, x) in XYZ.iter().enumerate() {
            out.push((
                format!("{name}.velocity_world_{x}_mps"),
                Quantity::Velocity(b, a),
            ));
        }
    }
    for (k, r) in o.reactions.iter().enumerate() {
        let path = format!("outputs.reactions[{k}]");
        if r.frame != ReactionFrameSpec::World {
            return Err(MbsError::Invalid {
                path: format!("{path}.frame"),
                message:
                    "sensitivities of a reaction are in world components only (frame = \"world\")"
                        .into(),
            });
        }
        let j = *built
            .joints
            .get(&r.joint)
            .ok_or_else(|| MbsError::Invalid {
                path: format!("{path}.joint"),
                message: format!("no joint named \"{}\"", r.joint),
            })?;
        for (a, x) in XYZ.iter().enumerate() {
            out.push((
                format!("{}.force_world_{x}_n", r.joint),
                Quantity::Force(j, a),
            ));
        }
        for (a, x) in XYZ.iter().enumerate() {
            out.push((
                format!("{}.torque_world_{x}_nm", r.joint),
                Quantity::Torque(j, a),
            ));
        }
    }
    for (k, name) in o.driver_efforts.iter().enumerate() {
        let d = *built.drivers.get(name).ok_or_else(|| MbsError::Invalid {
            path: format!("outputs.driver_efforts[{k}]"),
            message: format!("no driver named \"{name}\""),
        })?;
        // The recorder's own column (its unit from the coordinate).
        let prefix = format!("{name}.effort_");
        if let Some(c) = base_columns.iter().find(|c| c.starts_with(&prefix)) {
            out.push((c.clone(), Quantity::Effort(d)));
        }
    }
    if o.energies {
        out.push(("kinetic_energy_j".into(), Quantity::KineticEnergy));
    }
    Ok(out)
}

/// A parameter as the models built around it: (name, the model files'
/// JSON texts at p - 2h, p - h, p + h, p + 2h, h).
type AroundSpec = (String, Vec<String>, f64);

/// Sensitivities: (columns, rows, derivative columns, derivative rows, facts JSON).
type SensitivityOut<'py> = (
    Vec<String>,
    Bound<'py, PyAny>,
    Vec<String>,
    Bound<'py, PyAny>,
    String,
);

/// Inverse dynamics of a model file's text at `times` with the exact
/// derivatives of its outputs (body positions and velocities, world
/// reactions, driver efforts, kinetic energy) with respect to each
/// parameter: the library's sensitivity analysis, each parameter's seeds
/// from the models built around it (`Parameter::from_models`). Derivative
/// columns are `d_<column>_d_<parameter>`, per column every parameter.
#[pyfunction]
#[pyo3(signature = (text, fmt, parameters, times, redundancy="error", progress=None))]
fn model_sensitivities<'py>(
    py: Python<'py>,
    text: &str,
    fmt: &str,
    parameters: Vec<AroundSpec>,
    times: PyReadonlyArray1<'py, f64>,
    redundancy: &str,
    progress: Option<Py<PyAny>>,
) -> PyResult<SensitivityOut<'py>> {
    guard(|| {
        let redundancy = redundancy_of(redundancy)?;
        let times = checked_times(times)?;
        if parameters.is_empty() {
            return Err(ParameterError::new_err(
                "parameters: at least one parameter is needed",
            ));
        }
        let kind = Kind::InverseDynamics;
        let file = with_analysis(parse(text, fmt)?, kind, &times, redundancy);
        let mut around = Vec::with_capacity(parameters.len());
        for (name, texts, h) in &parameters {
            let [a, b, c, d]: [&String; 4] =
                texts.iter().collect::<Vec<_>>().try_into().map_err(|_| {
                    ParameterError::new_err(format!(
                        "parameter '{name}': four models (p - 2h, p - h, p + h, p + 2h) are needed"
                    ))
                })?;
            if !(h.is_finite() && *h > 0.0) {
                return Err(ParameterError::new_err(format!(
                    "parameter '{name}': the step h must be positive and finite, got {h}"
                )));
            }
            let files = [a, b, c, d]
                .map(|t| parse(t, "json").map(|f| with_analysis(f, kind, &times, redundancy)));
            let [a, b, c, d] = files;
            around.push((name.clone(), [a?, b?, c?, d?], *h));
        }
        let watch = Watch::new(progress);
        let (run, mut watch) = py.detach(move || {
            let watch = RefCell::new(watch);
            let run = sensitivities(&file, &around, &times, redundancy, &watch);
            (run, watch.into_inner())
        });
        if let Some(e) = watch.interrupt.0.take() {
            return Err(e);
        }
        let (listed, dcolumns, dvalues, mut facts) = run.map_err(|e| mbs_error(&e))?;
        let names: Vec<serde_json::Value> = parameters.iter().map(|p| p.0.clone().into()).collect();
        facts.insert("parameters".into(), names.into());
        let facts = serde_json::Value::Object(facts).to_string();
        let (columns, array) = table(py, listed.columns, listed.values)?;
        let (dcolumns, darray) = table(py, dcolumns, dvalues)?;
        Ok((columns, array, dcolumns, darray, facts))
    })
}

type Around = (String, [ModelFile; 4], f64);
type SensitivityRun = (
    Listed,
    Vec<String>,
    Vec<f64>,
    serde_json::Map<String, serde_json::Value>,
);

fn sensitivities(
    file: &ModelFile,
    around: &[Around],
    times: &[f64],
    redundancy: RedundancySpec,
    watch: &RefCell<Watch>,
) -> Result<SensitivityRun, MbsError> {
    let failed = |e: MultibodyError| MbsError::Analysis {
        index: 0,
        name: "sensitivities".into(),
        source: Box::new(e),
    };
    let built = mbs::build::build(file, true)?;
    let mut params = Vec::with_capacity(around.len());
    for (name, files, h) in around {
        let models = files
            .iter()
            .map(|f| mbs::build::build(f, true))
            .collect::<Result<Vec<_>, _>>()?;
        params.push(
            Parameter::from_models(
                name,
                &built.model,
                [
                    &models[0].model,
                    &models[1].model,
                    &models[2].model,
                    &models[3].model,
                ],
                *h,
            )
            .map_err(failed)?,
        );
    }
    let mut sens = Sensitivity::new(&built.model, &params).map_err(failed)?;
    let base_columns = mbs::run::Recorder::new(file, &built, &file.analyses[0])?
        .columns()
        .to_vec();
    let wanted = quantities(file, &built, &base_columns)?;
    let np = params.len();
    let mut dcolumns = vec!["time_s".to_string()];
    for (c, _) in &wanted {
        for (name, _, _) in around {
            dcolumns.push(format!("d_{c}_d_{}", path_slug(name)));
        }
    }
    let mut dvalues = Vec::with_capacity(times.len() * dcolumns.len());
    let listed = solve_listed(
        file,
        &built,
        Kind::InverseDynamics,
        times,
        redundancy,
        watch,
        |s| {
            let (m, st, ws) = s.parts();
            sensitivity_step(m, st, ws, &mut sens)?;
            let at = sens.at(m, st)?;
            dvalues.push(st.time);
            for (_, q) in &wanted {
                for p in 0..np {
                    dvalues.push(match *q {
                        Quantity::Position(b, a) => sens.position_w(p, b)[a],
                        Quantity::Velocity(b, a) => sens.velocity_w(p, b)[a],
                        Quantity::Force(j, a) => at.joint_reaction(j)?[p].force_on_i_w[a],
                        Quantity::Torque(j, a) => at.joint_reaction(j)?[p].torque_on_i_w[a],
                        Quantity::Effort(d) => at.driver_effort(d)?[p],
                        Quantity::KineticEnergy => at.kinetic_energy()[p],
                    });
                }
            }
            Ok(())
        },
    )?;
    let facts = listed.facts.clone();
    Ok((listed, dcolumns, dvalues, facts))
}
