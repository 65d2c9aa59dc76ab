//! The expander as a [`Unit`]: its parameter file and shaft input (the
//! load torque, or the imposed speed) from the archive's `resources/`, the
//! variables of [`expander::fmu::variables`] and [`FreeMachine`] or
//! [`ImposedSpeedMachine`].

use crate::unit::{Machine, Port, Ports, Unit};
use expander::error::ExpanderError;
use expander::fmu::{
    instantiation_token, variables, Causality, ShaftInput, PARAMS_RESOURCE, SHAFT_INPUT_RESOURCE,
};
use expander::imposed_speed::{ImposedInputs, ImposedSpeedMachine};
use expander::machine::{FreeMachine, MachineInputs, MachineOutputs};
use expander::ExpanderParams;
use std::path::Path;

/// The expander of one parameter file and shaft input.
pub struct ExpanderUnit {
    base: ExpanderParams,
    shaft: ShaftInput,
    ports: Ports,
}

impl ExpanderUnit {
    /// The unit of `resources/expander.toml` and its shaft input in `dir`,
    /// whose texts must give the description's `token`; `None` when the
    /// archive has no parameter file.
    pub fn load(dir: &Path, token: Option<&str>) -> Option<Result<Self, String>> {
        if !dir.join(PARAMS_RESOURCE).is_file() {
            return None;
        }
        Some((|| {
            let read = |name: &str| {
                let file = dir.join(name);
                std::fs::read_to_string(&file)
                    .map(|body| (file.display().to_string(), body))
                    .map_err(|e| format!("cannot read {}: {e}", file.display()))
            };
            let (file, body) = read(PARAMS_RESOURCE)?;
            let (shaft_file, shaft_text) = read(SHAFT_INPUT_RESOURCE)?;
            let shaft = ShaftInput::parse(&shaft_text).ok_or_else(|| {
                format!(
                    "{shaft_file} names the shaft input `{}`: the unit knows load_torque and \
                     imposed_speed",
                    shaft_text.trim()
                )
            })?;
            let expected = instantiation_token(shaft, &body);
            if token != Some(expected.as_str()) {
                return Err(format!(
                    "the instantiation token {} is not the one of {file} and {shaft_file} \
                     ({expected}): the description and the resources are of different exports",
                    token.unwrap_or("(none)"),
                ));
            }
            let base = ExpanderParams::from_toml_str(&body).map_err(|e| e.to_string())?;
            let mut ports = Ports::default();
            for v in variables(&base, shaft).map_err(|e| e.to_string())? {
                let port = Port {
                    name: v.name,
                    vr: v.vr,
                    start: v.start.unwrap_or(0.0),
                };
                match v.causality {
                    Causality::Input => ports.inputs.push(port),
                    Causality::Output => ports.outputs.push(port),
                    Causality::Parameter => ports.parameters.push(port),
                }
            }
            // The inputs' start values as the machine takes them.
            for (p, x) in ports.inputs.iter_mut().zip(shaft.start_inputs(&base)) {
                p.start = x;
            }
            Ok(ExpanderUnit { base, shaft, ports })
        })())
    }
}

impl Unit for ExpanderUnit {
    fn ports(&self) -> &Ports {
        &self.ports
    }

    fn build(&self, parameters: &[f64], inputs: &[f64]) -> Result<Box<dyn Machine>, String> {
        let values: Vec<(&str, f64)> = self
            .ports
            .parameters
            .iter()
            .zip(parameters)
            .map(|(v, &x)| (v.name.as_str(), x))
            .collect();
        let params = self.base.with_all(&values).map_err(|e| e.to_string())?;
        let machine =
            ShaftMachine::new(self.shaft, &params, four(inputs)?).map_err(|e| e.to_string())?;
        Ok(Box::new(machine))
    }
}

fn four(values: &[f64]) -> Result<[f64; 4], String> {
    values
        .try_into()
        .map_err(|_| format!("the expander takes 4 inputs, not {}", values.len()))
}

/// The machine of either variant.
#[derive(Debug)]
enum ShaftMachine {
    Free(FreeMachine),
    Imposed(ImposedSpeedMachine),
}

impl ShaftMachine {
    fn new(
        shaft: ShaftInput,
        params: &ExpanderParams,
        inputs: [f64; 4],
    ) -> Result<Self, ExpanderError> {
        Ok(match shaft {
            ShaftInput::LoadTorque => ShaftMachine::Free(FreeMachine::with_inputs(
                params,
                MachineInputs::from_values(inputs),
            )?),
            ShaftInput::ImposedSpeed => ShaftMachine::Imposed(ImposedSpeedMachine::with_inputs(
                params,
                ImposedInputs::from_values(inputs),
            )?),
        })
    }

    fn outputs(&self) -> &MachineOutputs {
        match self {
            ShaftMachine::Free(m) => m.outputs(),
            ShaftMachine::Imposed(m) => m.outputs(),
        }
    }
}

impl Machine for ShaftMachine {
    fn time(&self) -> f64 {
        match self {
            ShaftMachine::Free(m) => m.time(),
            ShaftMachine::Imposed(m) => m.time(),
        }
    }

    fn output(&self, k: usize) -> f64 {
        self.outputs().values()[k]
    }

    fn set_inputs(&mut self, inputs: &[f64]) -> Result<(), String> {
        let v = four(inputs)?;
        match self {
            ShaftMachine::Free(m) => m.set_inputs(MachineInputs::from_values(v)),
            ShaftMachine::Imposed(m) => m.set_inputs(ImposedInputs::from_values(v)),
        }
        .map_err(|e| format!("inputs refused: {e}"))
    }

    fn advance_to(&mut self, t: f64) -> Result<(), String> {
        match self {
            ShaftMachine::Free(m) => m.advance_to(t),
            ShaftMachine::Imposed(m) => m.advance_to(t),
        }
        .map_err(|e| e.to_string())
    }
}
