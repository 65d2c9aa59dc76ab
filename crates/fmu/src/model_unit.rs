//! A model file as a [`Unit`]: the file from the archive's `resources/`
//! (`mbs fmu`), the variables of [`mbs::fmu::variables`] and
//! [`ModelMachine`].

use crate::unit::{Machine, Port, Ports, Unit};
use mbs::fmi::{instantiation_token, Causality};
use mbs::fmu::machine::ModelMachine;
use mbs::fmu::{numeric_parameters, resource_name, variables};
use mbs::Format;
use std::path::Path;

/// The unit of one model file.
pub struct ModelUnit {
    text: String,
    format: Format,
    /// The file's numeric parameters' names, in the ports' order.
    parameters: Vec<String>,
    ports: Ports,
}

impl ModelUnit {
    /// The unit of `resources/model.toml` (or `.json`) in `dir`, whose text
    /// must give the description's `token`; `None` when the archive has no
    /// such file.
    pub fn load(dir: &Path, token: Option<&str>) -> Option<Result<Self, String>> {
        let (file, format) = [Format::Toml, Format::Json]
            .into_iter()
            .map(|f| (dir.join(resource_name(f)), f))
            .find(|(p, _)| p.is_file())?;
        Some((|| {
            let text = std::fs::read_to_string(&file)
                .map_err(|e| format!("cannot read {}: {e}", file.display()))?;
            let own = instantiation_token(&text);
            if token != Some(own.as_str()) {
                return Err(format!(
                    "the instantiation token {} is not the one of {} ({own}): the description and \
                     the resources are of different exports",
                    token.unwrap_or("(none)"),
                    file.display(),
                ));
            }
            let (_, _, vars) = variables(&text, format).map_err(|e| e.to_string())?;
            let parameters = numeric_parameters(&text, format)
                .map_err(|e| e.to_string())?
                .into_iter()
                .map(|(n, _)| n)
                .collect();
            let mut ports = Ports::default();
            for v in vars {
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
            Ok(ModelUnit {
                text,
                format,
                parameters,
                ports,
            })
        })())
    }
}

impl Unit for ModelUnit {
    fn ports(&self) -> &Ports {
        &self.ports
    }

    fn build(&self, parameters: &[f64], inputs: &[f64]) -> Result<Box<dyn Machine>, String> {
        let values: Vec<(String, f64)> = self
            .parameters
            .iter()
            .cloned()
            .zip(parameters.iter().copied())
            .collect();
        let machine = ModelMachine::new(&self.text, self.format, &values, inputs)
            .map_err(|e| e.to_string())?;
        if machine.output_count() != self.ports.outputs.len() {
            return Err(format!(
                "with these parameters the file's [fmu] table has {} outputs, not the \
                 description's {}",
                machine.output_count(),
                self.ports.outputs.len()
            ));
        }
        Ok(Box::new(machine))
    }
}

impl Machine for ModelMachine {
    fn time(&self) -> f64 {
        ModelMachine::time(self)
    }

    fn output(&self, k: usize) -> f64 {
        ModelMachine::output(self, k)
    }

    fn set_inputs(&mut self, inputs: &[f64]) -> Result<(), String> {
        ModelMachine::set_inputs(self, inputs).map_err(|e| format!("inputs refused: {e}"))
    }

    fn advance_to(&mut self, t: f64) -> Result<(), String> {
        ModelMachine::advance_to(self, t).map_err(|e| e.to_string())
    }
}
