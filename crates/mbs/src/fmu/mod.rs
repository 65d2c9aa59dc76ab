//! A model file as an FMI 3.0 co-simulation unit (`mbs fmu`): the file's
//! `[fmu]` table names the forward-dynamics analysis the unit integrates,
//! the inputs (components of constant forces) and the outputs (columns of
//! that analysis's table). This module checks the table at its field paths
//! ([`plan`]) and makes the unit's variables and description; the machine
//! the shared library advances is [`machine::ModelMachine`].

pub mod input_load;
pub mod machine;

use crate::build::{build, listing, Built};
use crate::error::{invalid, MbsError, Result};
use crate::fmi::{column_unit, Causality, Header, Variable};
use crate::run::Recorder;
use crate::schema::{AnalysisSpec, ForceSpec, LoadComponent, ModelFile};
use crate::Format;

/// The model identifier of a model file's unit: the shared library's name
/// in the archive.
pub const MODEL_IDENTIFIER: &str = "ranotor_model";

/// The model file inside the archive's `resources/`, by format.
pub fn resource_name(format: Format) -> &'static str {
    match format {
        Format::Toml => "model.toml",
        Format::Json => "model.json",
    }
}

/// One input: a component of a constant force.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct InputPlan {
    /// The force's index in the file's `forces`.
    pub force: usize,
    /// The component (0-2 force, 3-5 torque, in the force's frame).
    pub component: usize,
}

/// The `[fmu]` table checked against the file: what the unit integrates,
/// sets and reads.
#[derive(Debug, Clone)]
pub struct Plan {
    /// The index of the forward-dynamics analysis.
    pub analysis: usize,
    /// The inputs, in the table's order.
    pub inputs: Vec<InputPlan>,
    /// The outputs' column indices in the analysis's table.
    pub outputs: Vec<usize>,
    /// The analysis's table.
    pub recorder: Recorder,
}

/// A component's index among a constant force's six (force x, y, z, then
/// torque x, y, z).
fn component_index(c: LoadComponent) -> usize {
    let (torque, axis) = c.split();
    axis + if torque { 3 } else { 0 }
}

/// The value of component `k` of the file's constant force, if it is one.
pub fn component_value(force: &ForceSpec, k: usize) -> Option<f64> {
    match force {
        ForceSpec::Constant { force, torque, .. } => {
            Some(if k < 3 { force[k] } else { torque[k - 3] })
        }
        _ => None,
    }
}

fn force_kind(f: &ForceSpec) -> &'static str {
    match f {
        ForceSpec::SpringDamper { .. } => "spring_damper",
        ForceSpec::Constant { .. } => "constant",
        ForceSpec::Harmonic { .. } => "harmonic",
        ForceSpec::TimeTable { .. } => "time_table",
        ForceSpec::CoordinateTable { .. } => "coordinate_table",
    }
}

/// Checks the file's `[fmu]` table on its built model, each fault at its
/// field path; `None` when the file has none.
pub fn plan(file: &ModelFile, built: &Built) -> Result<Option<Plan>> {
    let Some(spec) = &file.fmu else {
        return Ok(None);
    };
    let forward = |a: &AnalysisSpec| matches!(a, AnalysisSpec::ForwardDynamics { .. });
    let analysis = match &spec.analysis {
        Some(name) => {
            let k = file
                .analyses
                .iter()
                .position(|a| a.name() == name)
                .ok_or_else(|| {
                    invalid(
                        "fmu.analysis",
                        format!(
                            "no analysis named \"{name}\"; analyses are: {}",
                            listing(file.analyses.iter().map(|a| a.name()))
                        ),
                    )
                })?;
            if !forward(&file.analyses[k]) {
                return Err(invalid(
                    "fmu.analysis",
                    format!(
                        "\"{name}\" is an analysis of type {}; the unit integrates a forward_dynamics one",
                        crate::run::analysis_kind(&file.analyses[k])
                    ),
                ));
            }
            k
        }
        None => {
            let all: Vec<usize> = (0..file.analyses.len())
                .filter(|&k| forward(&file.analyses[k]))
                .collect();
            match all[..] {
                [k] => k,
                [] => {
                    return Err(invalid(
                        "fmu",
                        "the unit integrates a forward_dynamics analysis (its integrator, options, start time and initial state) and the file has none",
                    ))
                }
                _ => {
                    return Err(invalid(
                        "fmu.analysis",
                        format!(
                            "the file has {} forward_dynamics analyses ({}): name the unit's",
                            all.len(),
                            listing(all.iter().map(|&k| file.analyses[k].name()))
                        ),
                    ))
                }
            }
        }
    };
    let mut names: Vec<(String, String)> = vec![("time".into(), "the unit's time variable".into())];
    let mut unique = |name: &str, path: String| -> Result<()> {
        if name.trim().is_empty() {
            return Err(invalid(path, "must not be empty"));
        }
        if let Some((_, first)) = names.iter().find(|(n, _)| *n == name) {
            return Err(invalid(path, format!("\"{name}\" is already {first}")));
        }
        names.push((name.to_string(), format!("the name of {path}")));
        Ok(())
    };
    let mut inputs = Vec::new();
    for (k, input) in spec.inputs.iter().enumerate() {
        let path = format!("fmu.inputs[{k}]");
        unique(&input.name, format!("{path}.name"))?;
        let force = file
            .forces
            .iter()
            .position(|f| f.name() == input.force)
            .ok_or_else(|| {
                invalid(
                    format!("{path}.force"),
                    format!(
                        "no force named \"{}\"; forces are: {}",
                        input.force,
                        listing(file.forces.iter().map(|f| f.name()))
                    ),
                )
            })?;
        if component_value(&file.forces[force], 0).is_none() {
            return Err(invalid(
                format!("{path}.force"),
                format!(
                    "\"{}\" is a {} force; an input sets a component of a constant force",
                    input.force,
                    force_kind(&file.forces[force])
                ),
            ));
        }
        let plan = InputPlan {
            force,
            component: component_index(input.component),
        };
        if let Some(j) = inputs.iter().position(|p| *p == plan) {
            return Err(invalid(
                format!("{path}.component"),
                format!(
                    "fmu.inputs[{j}] sets this component of \"{}\" already",
                    input.force
                ),
            ));
        }
        inputs.push(plan);
    }
    let recorder = Recorder::new(file, built, &file.analyses[analysis])?;
    let mut outputs = Vec::new();
    for (k, name) in spec.outputs.iter().enumerate() {
        let path = format!("fmu.outputs[{k}]");
        let column = recorder
            .columns()
            .iter()
            .skip(1)
            .position(|c| c == name)
            .ok_or_else(|| {
                invalid(
                    path.clone(),
                    format!(
                        "no column \"{name}\" in the table of analysis \"{}\" (the file's [outputs] decide its columns); its columns are: {}",
                        file.analyses[analysis].name(),
                        listing(recorder.columns().iter().skip(1).map(String::as_str))
                    ),
                )
            })?;
        unique(name, path)?;
        outputs.push(column + 1);
    }
    if outputs.is_empty() {
        return Err(invalid(
            "fmu.outputs",
            "the unit needs at least one output (a column of the analysis's table)",
        ));
    }
    Ok(Some(Plan {
        analysis,
        inputs,
        outputs,
        recorder,
    }))
}

/// The file's parameters that are numbers (those given as expressions
/// follow them), by name, in the file's order: the unit's parameters.
pub fn numeric_parameters(text: &str, format: Format) -> Result<Vec<(String, f64)>> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let doc: serde_json::Value = match format {
        Format::Toml => toml::from_str(text).map_err(|e| MbsError::Fmu(e.to_string()))?,
        Format::Json => serde_json::from_str(text).map_err(|e| MbsError::Fmu(e.to_string()))?,
    };
    let mut out = Vec::new();
    if let Some(serde_json::Value::Object(map)) = doc.get("parameters") {
        for (name, value) in map {
            if let Some(x) = value.as_f64() {
                out.push((name.clone(), x));
            }
        }
    }
    Ok(out)
}

/// The name of a file parameter as a variable of the unit.
pub fn parameter_variable(name: &str) -> String {
    format!("parameters.{name}")
}

/// The unit of a model file's text: the file read, its `[fmu]` plan, and
/// the variables (value references 1 on: inputs, outputs, then
/// parameters).
pub fn variables(text: &str, format: Format) -> Result<(ModelFile, Plan, Vec<Variable>)> {
    let file = crate::parse(text, format)?;
    let built = build(&file, true)?;
    crate::run::prepare(&file, &built)?;
    let plan = plan(&file, &built)?.ok_or_else(|| {
        invalid(
            "fmu",
            "the file has no [fmu] table: it names the unit's inputs and outputs",
        )
    })?;
    let spec = file.fmu.as_ref().expect("plan checked it");
    let mut vars = Vec::new();
    let mut vr = 1;
    for (input, p) in spec.inputs.iter().zip(&plan.inputs) {
        let torque = p.component >= 3;
        vars.push(Variable {
            name: input.name.clone(),
            vr,
            causality: Causality::Input,
            unit: Some(if torque { "N.m" } else { "N" }.into()),
            start: component_value(&file.forces[p.force], p.component),
            description: format!(
                "{} {} of the constant force \"{}\" ({} components), held between communication points",
                if torque { "torque" } else { "force" },
                ["x", "y", "z"][p.component % 3],
                input.force,
                match &file.forces[p.force] {
                    ForceSpec::Constant { frame: crate::schema::LoadFrameSpec::Marker, .. } => "marker",
                    _ => "world",
                }
            ),
        });
        vr += 1;
    }
    for name in &spec.outputs {
        vars.push(Variable {
            name: name.clone(),
            vr,
            causality: Causality::Output,
            unit: column_unit(name).map(str::to_string),
            start: None,
            description: format!(
                "column {name} of analysis \"{}\" (docs/columns.md)",
                file.analyses[plan.analysis].name()
            ),
        });
        vr += 1;
    }
    for (name, value) in numeric_parameters(text, format)? {
        let variable = parameter_variable(&name);
        if vars.iter().any(|v| v.name == variable) {
            return Err(invalid(
                format!("parameters.{name}"),
                format!("\"{variable}\" is also the name of an input or output of [fmu]"),
            ));
        }
        vars.push(Variable {
            name: variable,
            vr,
            causality: Causality::Parameter,
            unit: None,
            start: Some(value),
            description: format!("the file's parameter {name} (its expressions follow it)"),
        });
        vr += 1;
    }
    Ok((file, plan, vars))
}

/// The description of a model file's unit.
pub fn description(file: &ModelFile, plan: &Plan, vars: &[Variable], token: &str) -> String {
    let (start, stop, step) = match &file.analyses[plan.analysis] {
        AnalysisSpec::ForwardDynamics { time, .. } => (
            0.0,
            time.end - time.start,
            (time.end - time.start) / time.steps.max(1) as f64,
        ),
        _ => (0.0, 1.0, 1e-3),
    };
    let about = format!(
        "{}: the forward dynamics of analysis \"{}\" of a model file, inputs held between communication points",
        file.name,
        file.analyses[plan.analysis].name()
    );
    crate::fmi::model_description(
        &Header {
            identifier: MODEL_IDENTIFIER,
            model_name: &file.name,
            description: &about,
            token,
            generation_tool: concat!("mbs ", env!("CARGO_PKG_VERSION")),
            experiment: [start, stop, step],
        },
        vars,
    )
}

/// The library's name as cargo builds it from `crates/fmu`
/// (`libranotor_fmu.so`).
pub const LIBRARY: &str = "ranotor_fmu";

/// The shared library's file name on this platform.
pub fn library_file_name(name: &str) -> String {
    format!(
        "{}{name}{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    )
}

/// What [`export`] made.
#[derive(Debug, Clone)]
pub struct Exported {
    /// The archive's bytes.
    pub bytes: Vec<u8>,
    /// The variables (time not counted).
    pub variables: Vec<Variable>,
}

/// The FMU of the model file `text` (read as `format`) with the shared
/// library `library`: the description, the library and the text as the
/// resource the library reads.
pub fn export(text: &str, format: Format, library: &[u8]) -> Result<Exported> {
    let (file, plan, variables) = variables(text, format)?;
    let token = crate::fmi::instantiation_token(text);
    let xml = description(&file, &plan, &variables, &token);
    let bytes = crate::fmi::archive(
        &xml,
        crate::fmi::platform()?,
        MODEL_IDENTIFIER,
        library,
        &[(resource_name(format), text.as_bytes())],
    )?;
    Ok(Exported { bytes, variables })
}
