//! What the C interface runs, whatever the model: a unit's variables (the
//! inputs, outputs and parameters it serves, by value reference) and the
//! machine it builds from their values. The expander ([`crate::expander_unit`])
//! is one such unit.

/// One Float64 variable of a unit.
#[derive(Debug, Clone, PartialEq)]
pub struct Port {
    /// Its name in the model description (in messages).
    pub name: String,
    /// Its value reference.
    pub vr: u32,
    /// Its start value (inputs and parameters; 0 for outputs).
    pub start: f64,
}

/// The variables of a unit, each list in the order the machine takes or
/// gives its values.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Ports {
    /// Set by the importer at any communication point.
    pub inputs: Vec<Port>,
    /// Computed by the machine.
    pub outputs: Vec<Port>,
    /// Fixed after initialisation.
    pub parameters: Vec<Port>,
}

/// A kind of model the interface can run, read from the archive's resources.
pub trait Unit {
    /// Its variables.
    fn ports(&self) -> &Ports;
    /// The machine at the start time for the `parameters` and `inputs`
    /// values (in [`Ports`] order); the error is the library's message.
    fn build(&self, parameters: &[f64], inputs: &[f64]) -> Result<Box<dyn Machine>, String>;
}

/// A model advanced by the interface between communication points.
pub trait Machine {
    /// The present time [s], from 0 at the start.
    fn time(&self) -> f64;
    /// Output `k` (in [`Ports::outputs`] order) at the present time.
    fn output(&self, k: usize) -> f64;
    /// Sets the inputs (all of them, finite) from now on; a refused value
    /// leaves the machine's inputs as they were.
    fn set_inputs(&mut self, inputs: &[f64]) -> Result<(), String>;
    /// Integrates to `t` [s], at or after the present time.
    fn advance_to(&mut self, t: f64) -> Result<(), String>;
}

/// What an instance holds before its unit is read: no variables, no
/// machine (it can only log why it was not made).
pub struct NoUnit;

static NO_PORTS: Ports = Ports {
    inputs: Vec::new(),
    outputs: Vec::new(),
    parameters: Vec::new(),
};

impl Unit for NoUnit {
    fn ports(&self) -> &Ports {
        &NO_PORTS
    }

    fn build(&self, _: &[f64], _: &[f64]) -> Result<Box<dyn Machine>, String> {
        Err("the unit was not read".into())
    }
}
