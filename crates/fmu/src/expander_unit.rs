//! The free-running expander as a [`Unit`]: its parameter file from the
//! archive's `resources/`, the variables of [`expander::fmu::variables`]
//! and [`FreeMachine`].

use crate::unit::{Machine, Port, Ports, Unit};
use expander::fmu::{instantiation_token, variables, Causality, PARAMS_RESOURCE};
use expander::machine::{FreeMachine, MachineInputs};
use expander::ExpanderParams;
use std::path::Path;

/// The expander of one parameter file.
pub struct ExpanderUnit {
    base: ExpanderParams,
    ports: Ports,
}

impl ExpanderUnit {
    /// The unit of `resources/expander.toml` in `dir`, whose text must give
    /// the description's `token`; `None` when the archive has no such file.
    pub fn load(dir: &Path, token: Option<&str>) -> Option<Result<Self, String>> {
        let file = dir.join(PARAMS_RESOURCE);
        if !file.is_file() {
            return None;
        }
        Some((|| {
            let body = std::fs::read_to_string(&file)
                .map_err(|e| format!("cannot read {}: {e}", file.display()))?;
            let own = instantiation_token(&body);
            if token != Some(own.as_str()) {
                return Err(format!(
                    "the instantiation token {} is not the one of {} ({own}): the description and \
                     the resources are of different exports",
                    token.unwrap_or("(none)"),
                    file.display(),
                ));
            }
            let base = ExpanderParams::from_toml_str(&body).map_err(|e| e.to_string())?;
            let mut ports = Ports::default();
            for v in variables(&base).map_err(|e| e.to_string())? {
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
            Ok(ExpanderUnit { base, ports })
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
        let machine = FreeMachine::with_inputs(&params, machine_inputs(inputs)?)
            .map_err(|e| e.to_string())?;
        Ok(Box::new(machine))
    }
}

fn machine_inputs(values: &[f64]) -> Result<MachineInputs, String> {
    let v: [f64; 4] = values
        .try_into()
        .map_err(|_| format!("the expander takes 4 inputs, not {}", values.len()))?;
    Ok(MachineInputs::from_values(v))
}

impl Machine for FreeMachine {
    fn time(&self) -> f64 {
        FreeMachine::time(self)
    }

    fn output(&self, k: usize) -> f64 {
        self.outputs().values()[k]
    }

    fn set_inputs(&mut self, inputs: &[f64]) -> Result<(), String> {
        FreeMachine::set_inputs(self, machine_inputs(inputs)?)
            .map_err(|e| format!("inputs refused: {e}"))
    }

    fn advance_to(&mut self, t: f64) -> Result<(), String> {
        FreeMachine::advance_to(self, t).map_err(|e| e.to_string())
    }
}
