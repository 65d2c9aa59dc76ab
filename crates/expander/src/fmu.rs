//! The expander as an FMI 3.0 co-simulation unit (FMU): its variables, the
//! model description that declares them, and the archive that carries the
//! description, the shared library (`crates/fmu`, which runs
//! [`crate::machine::FreeMachine`], or with the shaft speed as input
//! [`crate::imposed_speed::ImposedSpeedMachine`]) and the files it reads.
//!
//! The variables are made from one parameter set by [`variables`], here
//! for the description and in the shared library for the value references,
//! so that the two agree whatever paths the set has (counterweights).

use crate::error::{short_number, ExpanderError};
use crate::imposed_speed::{is_imposed_run_parameter, ImposedInputs, IMPOSED_INPUTS};
use crate::machine::{is_run_parameter, MachineInputs, INPUTS, OUTPUTS};
use crate::params::{parameter_paths, unit_of};
use crate::ExpanderParams;
use mbs::fmi::{xml, Header};
pub use mbs::fmi::{Causality, Variable};

/// The model identifier: the shared library's file name in the archive
/// and the prefix of nothing (the functions are the standard's names).
pub const MODEL_IDENTIFIER: &str = "ranotor_expander";

/// The parameter file inside the archive's `resources/`.
pub const PARAMS_RESOURCE: &str = "expander.toml";

/// The file inside the archive's `resources/` that names the shaft's
/// input ([`ShaftInput::name`]).
pub const SHAFT_INPUT_RESOURCE: &str = "shaft_input.txt";

/// What the importer sets on the shaft: the variant of the unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShaftInput {
    /// The load torque: the free-running machine (forward dynamics).
    LoadTorque,
    /// The shaft speed: the machine held at that speed (inverse dynamics),
    /// the shaft torque an output.
    ImposedSpeed,
}

impl ShaftInput {
    /// The name in [`SHAFT_INPUT_RESOURCE`].
    pub fn name(self) -> &'static str {
        match self {
            ShaftInput::LoadTorque => "load_torque",
            ShaftInput::ImposedSpeed => "imposed_speed",
        }
    }

    /// The variant of a [`SHAFT_INPUT_RESOURCE`] text.
    pub fn parse(text: &str) -> Option<Self> {
        match text.trim() {
            "load_torque" => Some(ShaftInput::LoadTorque),
            "imposed_speed" => Some(ShaftInput::ImposedSpeed),
            _ => None,
        }
    }

    /// The inputs' names, units and descriptions.
    pub fn inputs(self) -> [(&'static str, &'static str, &'static str); 4] {
        match self {
            ShaftInput::LoadTorque => INPUTS,
            ShaftInput::ImposedSpeed => IMPOSED_INPUTS,
        }
    }

    /// The inputs' start values from a parameter set.
    pub fn start_inputs(self, params: &ExpanderParams) -> [f64; 4] {
        match self {
            ShaftInput::LoadTorque => MachineInputs::of(params).values(),
            ShaftInput::ImposedSpeed => ImposedInputs::of(params).values(),
        }
    }

    /// Whether a parameter path is fixed during a run of this variant.
    pub fn is_parameter(self, path: &str) -> bool {
        match self {
            ShaftInput::LoadTorque => is_run_parameter(path),
            ShaftInput::ImposedSpeed => is_imposed_run_parameter(path),
        }
    }
}

/// First value reference of the inputs, outputs and parameters (0 is time).
pub const INPUT_VR: u32 = 1;
/// See [`INPUT_VR`].
pub const OUTPUT_VR: u32 = 101;
/// See [`INPUT_VR`].
pub const PARAMETER_VR: u32 = 1001;

/// The unit names of the parameter listing (`kg m^2`) as the description's
/// (`kg.m2`); `None` for dimensionless.
fn fmi_unit(unit: &str) -> Option<String> {
    if unit == "1" || unit.is_empty() {
        return None;
    }
    Some(unit.replace(' ', ".").replace('^', ""))
}

/// The variables of the FMU made from `params`: the inputs (start values
/// from `params`), the outputs, and every path of `params` fixed during a
/// run with a value (an absent optional value, the derived cylinder radius,
/// is left to its derivation).
pub fn variables(
    params: &ExpanderParams,
    shaft: ShaftInput,
) -> Result<Vec<Variable>, ExpanderError> {
    let mut out = Vec::new();
    let starts = shaft.start_inputs(params);
    for (k, ((name, unit, description), start)) in shaft.inputs().iter().zip(starts).enumerate() {
        out.push(Variable {
            name: name.to_string(),
            vr: INPUT_VR + k as u32,
            causality: Causality::Input,
            unit: fmi_unit(unit),
            start: Some(start),
            description: description.to_string(),
        });
    }
    for (k, (name, unit, description)) in OUTPUTS.iter().enumerate() {
        out.push(Variable {
            name: name.to_string(),
            vr: OUTPUT_VR + k as u32,
            causality: Causality::Output,
            unit: fmi_unit(unit),
            start: None,
            description: description.to_string(),
        });
    }
    let listed = parameter_paths()?;
    let mut vr = PARAMETER_VR;
    for path in params.paths()? {
        if !shaft.is_parameter(&path) {
            continue;
        }
        let Some(value) = params.get(&path)? else {
            continue;
        };
        let field = path.rsplit('.').next().unwrap_or(&path);
        let field = field.split('[').next().unwrap_or(field);
        let unit = unit_of(field).unwrap_or("1");
        let limits = listed
            .iter()
            .find(|p| p.path == path)
            .map(|p| p.limits.join("; "))
            .unwrap_or_default();
        let integer = params.kind_of(&path)? == crate::params::ValueKind::Integer;
        let description = match (integer, limits.is_empty()) {
            (true, _) => format!("whole number; {limits}"),
            (false, false) => limits,
            (false, true) => "as the parameter file's validation states".to_string(),
        };
        out.push(Variable {
            name: path.clone(),
            vr,
            causality: Causality::Parameter,
            unit: fmi_unit(unit),
            start: Some(value),
            description,
        });
        vr += 1;
    }
    Ok(out)
}

/// The token that ties the description to the files the library reads:
/// the shared token ([`mbs::fmi::instantiation_token`]) of the shaft
/// input's name, a new line and the parameter file's text.
pub fn instantiation_token(shaft: ShaftInput, params_text: &str) -> String {
    mbs::fmi::instantiation_token(&format!("{}\n{params_text}", shaft.name()))
}

/// The FMI 3.0 model description of the variables.
pub fn model_description(variables: &[Variable], token: &str, shaft: ShaftInput) -> String {
    let what = match shaft {
        ShaftInput::LoadTorque => {
            "free running: the 12-body forward dynamics of `expander free` with steam pressures, \
             filling and load torque as inputs"
        }
        ShaftInput::ImposedSpeed => {
            "shaft speed imposed: the 12-body inverse dynamics of `expander run` at the speed \
             given, with steam pressures, filling and shaft speed as inputs and the shaft torque \
             as output"
        }
    };
    let description = format!("The Ranotor axial-piston steam expander, {what}");
    mbs::fmi::model_description(
        &Header {
            identifier: MODEL_IDENTIFIER,
            model_name: MODEL_IDENTIFIER,
            description: &description,
            token,
            generation_tool: concat!("expander ", env!("CARGO_PKG_VERSION")),
            experiment: [0.0, 0.5, 0.001],
        },
        variables,
    )
}

/// The FMI 2.0 model description of the same variables (value references
/// and names as in 3.0; no time variable, 2.0 has none in co-simulation),
/// for the same library's `fmi2` functions.
pub fn model_description_fmi2(variables: &[Variable], token: &str, shaft: ShaftInput) -> String {
    let three = model_description(variables, token, shaft);
    // The header's description and the unit definitions are those of 3.0.
    let description = three
        .split("description=\"")
        .nth(1)
        .and_then(|d| d.split('"').next())
        .unwrap_or_default()
        .to_string();
    let units = three
        .split("<UnitDefinitions>")
        .nth(1)
        .and_then(|u| u.split("</UnitDefinitions>").next())
        .unwrap_or_default()
        .to_string();
    let mut s = String::new();
    s.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    s.push_str(&format!(
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{MODEL_IDENTIFIER}\" \
         guid=\"{token}\" description=\"{description}\" generationTool=\"expander {}\" \
         variableNamingConvention=\"flat\" numberOfEventIndicators=\"0\">\n",
        env!("CARGO_PKG_VERSION")
    ));
    s.push_str(&format!(
        "  <CoSimulation modelIdentifier=\"{MODEL_IDENTIFIER}\" needsExecutionTool=\"false\" \
         canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"false\" \
         maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\" \
         canBeInstantiatedOnlyOncePerProcess=\"false\" \
         canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"false\" \
         canSerializeFMUstate=\"false\" providesDirectionalDerivative=\"false\"/>\n"
    ));
    s.push_str(&format!("  <UnitDefinitions>{units}</UnitDefinitions>\n"));
    s.push_str(
        "  <LogCategories>\n    <Category name=\"logStatusError\" description=\"refused \
         values, failed steps and calls out of order\"/>\n  </LogCategories>\n",
    );
    s.push_str("  <DefaultExperiment startTime=\"0\" stopTime=\"0.5\" stepSize=\"0.001\"/>\n");
    s.push_str("  <ModelVariables>\n");
    let mut outputs = Vec::new();
    for (k, v) in variables.iter().enumerate() {
        let (causality, variability, initial) = match v.causality {
            Causality::Input => ("input", "continuous", ""),
            Causality::Output => {
                outputs.push(k + 1);
                ("output", "continuous", " initial=\"calculated\"")
            }
            Causality::Parameter => ("parameter", "fixed", " initial=\"exact\""),
        };
        s.push_str(&format!(
            "    <ScalarVariable name=\"{}\" valueReference=\"{}\" causality=\"{causality}\" \
             variability=\"{variability}\"{initial} description=\"{}\">\n      <Real",
            xml(&v.name),
            v.vr,
            xml(&v.description)
        ));
        if let Some(u) = &v.unit {
            s.push_str(&format!(" unit=\"{}\"", xml(u)));
        }
        if let Some(x) = v.start {
            s.push_str(&format!(" start=\"{}\"", short_number(x, 17)));
        }
        s.push_str("/>\n    </ScalarVariable>\n");
    }
    s.push_str("  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n");
    for k in &outputs {
        s.push_str(&format!("      <Unknown index=\"{k}\"/>\n"));
    }
    s.push_str("    </Outputs>\n    <InitialUnknowns>\n");
    for k in &outputs {
        s.push_str(&format!("      <Unknown index=\"{k}\"/>\n"));
    }
    s.push_str("    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n");
    s
}

/// The platform folder of the archive's `binaries/` for this build.
pub fn platform() -> Result<&'static str, ExpanderError> {
    mbs::fmi::platform().map_err(|e| ExpanderError::Output(e.to_string()))
}

/// The platform folder of an FMI 2.0 archive's `binaries/` for this build.
pub fn platform_fmi2() -> Result<&'static str, ExpanderError> {
    mbs::fmi::platform_fmi2().map_err(|e| ExpanderError::Output(e.to_string()))
}

pub use mbs::fmu::library_file_name;

/// The FMU archive ([`mbs::fmi::archive`]), in memory, for the caller to
/// write atomically.
pub fn archive(
    description: &str,
    platform: &str,
    identifier: &str,
    library: &[u8],
    resources: &[(&str, &[u8])],
) -> Result<Vec<u8>, ExpanderError> {
    mbs::fmi::archive(description, platform, identifier, library, resources)
        .map_err(|e| ExpanderError::Output(e.to_string()))
}
