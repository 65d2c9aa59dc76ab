//! The FMI 3.0 (and 2.0, [`fmi2`]) co-simulation functions: the shared
//! library an importing tool loads from the FMUs that `expander fmu` and
//! `mbs fmu` write. The library reads its unit ([`unit::Unit`]) from the
//! archive's `resources/`: the expander's parameter file and shaft input
//! ([`expander_unit`], advancing [`expander::machine::FreeMachine`] or
//! [`expander::imposed_speed::ImposedSpeedMachine`]) or a model file
//! ([`model_unit`], advancing [`mbs::fmu::machine::ModelMachine`]), and
//! advances its machine at every `fmi3DoStep`.
//!
//! Written by hand over the C interface rather than with a derive-macro
//! exporter, because the variables are not known when the library is
//! compiled: they are the parameter paths of the file in the archive
//! (counterweights add paths). No panic crosses the interface: every
//! function runs under `catch_unwind`, and every refusal is a status code
//! with the message sent to the importer's logger.

pub mod expander_unit;
pub mod model_unit;
pub mod unit;

use expander::error::short_number;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::Path;
pub(crate) use unit::Machine;
use unit::Unit;

pub mod fmi2;

/// `fmi3Status` (and `fmi2Status`: the same numbers).
pub type Status = c_int;
/// `fmi3OK`.
pub const OK: Status = 0;
/// `fmi3Error`.
pub const ERROR: Status = 3;
/// `fmi3Fatal`.
pub const FATAL: Status = 4;

/// `fmi3LogMessageCallback`.
pub type LogMessage = Option<
    unsafe extern "C" fn(
        env: *mut c_void,
        status: Status,
        category: *const c_char,
        message: *const c_char,
    ),
>;

/// The importer's logger, of either version of the standard.
#[derive(Clone, Copy)]
pub(crate) enum Logger {
    Fmi3(LogMessage),
    Fmi2(fmi2::CallbackLogger),
}

/// Where an instance is in the standard's state machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Mode {
    Instantiated,
    Initialization,
    Step,
    Terminated,
    /// After a failed step: only getting values, reset and free.
    Failed,
}

/// What a value reference names.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Slot {
    Time,
    Input(usize),
    Output(usize),
    Parameter(usize),
}

/// One instance: the unit it runs, the parameters and inputs set so far,
/// and the machine once initialised.
pub(crate) struct Instance {
    name: String,
    env: *mut c_void,
    log: Logger,
    unit: Box<dyn Unit>,
    parameter_values: Vec<f64>,
    inputs: Vec<f64>,
    start_time: f64,
    machine: Option<Box<dyn Machine>>,
    mode: Mode,
}

impl Instance {
    /// Sends `message` to the importer's logger (errors always, whatever
    /// the debug-logging flag says: they are what the importer needs).
    fn log(&self, status: Status, message: &str) {
        let clean = |s: &str| CString::new(s.replace('\0', " ")).unwrap_or_default();
        let category = clean("logStatusError");
        match self.log {
            Logger::Fmi3(Some(log)) => {
                let text = clean(&format!("{}: {message}", self.name));
                // SAFETY: the importer gave the callback and its environment
                // for this instance's lifetime; the strings live across the call.
                unsafe { log(self.env, status, category.as_ptr(), text.as_ptr()) };
            }
            Logger::Fmi2(Some(log)) => {
                // FMI 2.0's message is a printf format: a literal % doubled.
                let text = clean(&message.replace('%', "%%"));
                let name = clean(&self.name);
                // SAFETY: as above (FMI 2.0's callback takes the instance name).
                unsafe {
                    log(
                        self.env,
                        name.as_ptr(),
                        status,
                        category.as_ptr(),
                        text.as_ptr(),
                    )
                };
            }
            Logger::Fmi3(None) | Logger::Fmi2(None) => {}
        }
    }

    /// Logs `message` and returns `fmi3Error`.
    fn error(&self, message: &str) -> Status {
        self.log(ERROR, message);
        ERROR
    }

    /// The start values of every variable, as the description has them.
    fn restart(&mut self) {
        let ports = self.unit.ports();
        self.parameter_values = ports.parameters.iter().map(|p| p.start).collect();
        self.inputs = ports.inputs.iter().map(|p| p.start).collect();
        self.machine = None;
        self.start_time = 0.0;
        self.mode = Mode::Instantiated;
    }

    /// What `vr` names.
    fn slot(&self, vr: u32) -> Option<Slot> {
        if vr == 0 {
            return Some(Slot::Time);
        }
        let ports = self.unit.ports();
        let find = |list: &[unit::Port]| list.iter().position(|p| p.vr == vr);
        find(&ports.inputs)
            .map(Slot::Input)
            .or_else(|| find(&ports.outputs).map(Slot::Output))
            .or_else(|| find(&ports.parameters).map(Slot::Parameter))
    }

    /// The machine of the parameters and inputs set: the parameters'
    /// validation refuses a value with the library's message.
    fn build(&mut self) -> Result<(), String> {
        if self.machine.is_some() {
            return Ok(());
        }
        self.machine = Some(self.unit.build(&self.parameter_values, &self.inputs)?);
        Ok(())
    }

    fn get(&mut self, vr: u32) -> Result<f64, String> {
        match self.slot(vr) {
            Some(Slot::Time) => {
                let t = self.machine.as_ref().map_or(0.0, |m| m.time());
                Ok(self.start_time + t)
            }
            Some(Slot::Input(k)) => Ok(self.inputs[k]),
            Some(Slot::Output(k)) => {
                let name = &self.unit.ports().outputs[k].name;
                if self.mode == Mode::Instantiated {
                    return Err(format!("the output {name} is known from initialisation on"));
                }
                let name = name.clone();
                if self.mode == Mode::Initialization {
                    self.build()?;
                }
                match &self.machine {
                    Some(m) => Ok(m.output(k)),
                    None => Err(format!("the output {name} is not available")),
                }
            }
            Some(Slot::Parameter(k)) => Ok(self.parameter_values[k]),
            None => Err(format!("no Float64 variable has value reference {vr}")),
        }
    }

    /// Sets the values; inputs are applied together (once per call), so
    /// that a table's row rebuilds the machine once.
    fn set(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        if matches!(self.mode, Mode::Terminated | Mode::Failed) {
            return self.error("values cannot be set after termination or a failed step");
        }
        let mut inputs = self.inputs.clone();
        let mut changed_parameter = false;
        for (&vr, &x) in vrs.iter().zip(values) {
            match self.slot(vr) {
                Some(Slot::Input(k)) => {
                    if !x.is_finite() {
                        return self.error(&format!(
                            "input {} = {}: must be a finite number",
                            self.unit.ports().inputs[k].name,
                            short_number(x, 12)
                        ));
                    }
                    inputs[k] = x;
                }
                Some(Slot::Parameter(k)) => {
                    if self.mode == Mode::Step {
                        return self.error(&format!(
                            "the parameter {} is fixed after initialisation",
                            self.unit.ports().parameters[k].name
                        ));
                    }
                    self.parameter_values[k] = x;
                    changed_parameter = true;
                }
                Some(Slot::Time | Slot::Output(_)) => {
                    return self.error(&format!(
                        "value reference {vr} is the time or an output: it cannot be set"
                    ));
                }
                None => {
                    return self.error(&format!("no Float64 variable has value reference {vr}"))
                }
            }
        }
        if changed_parameter {
            self.machine = None;
        }
        if let Some(m) = &mut self.machine {
            if let Err(e) = m.set_inputs(&inputs) {
                return self.error(&e);
            }
        }
        self.inputs = inputs;
        OK
    }

    fn do_step(&mut self, point: f64, h: f64, reached: &mut f64) -> Status {
        *reached = point;
        if self.mode != Mode::Step {
            return self.error("doStep is allowed in step mode only (after initialisation)");
        }
        if !(h.is_finite() && h >= 0.0) {
            return self.error(&format!(
                "communicationStepSize = {}: must be a finite number of at least 0 s",
                short_number(h, 12)
            ));
        }
        if !point.is_finite() {
            return self.error("currentCommunicationPoint is not a finite number");
        }
        let Some(m) = &mut self.machine else {
            return self.error("the machine is not initialised");
        };
        let now = self.start_time + m.time();
        if (point - now).abs() > 1e-9 * now.abs().max(1.0) {
            let message = format!(
                "currentCommunicationPoint = {} s is not the unit's time, {} s",
                short_number(point, 15),
                short_number(now, 15)
            );
            return self.error(&message);
        }
        // From the importer's time, so that its points do not drift.
        let target = (point - self.start_time + h).max(m.time());
        let result = m.advance_to(target);
        *reached = self.start_time + m.time();
        match result {
            Ok(()) => OK,
            Err(e) => {
                self.mode = Mode::Failed;
                self.error(&format!(
                    "the step to t = {} s failed: {e}",
                    short_number(point + h, 15)
                ))
            }
        }
    }
}

/// Runs `f` on the instance behind `ptr`, catching a panic (reported as
/// `fmi3Fatal` with its message logged).
fn with_instance(ptr: *mut c_void, f: impl FnOnce(&mut Instance) -> Status) -> Status {
    if ptr.is_null() {
        return ERROR;
    }
    let inst = ptr.cast::<Instance>();
    // SAFETY: `ptr` is an instance made by fmi3InstantiateCoSimulation and
    // not yet freed; the standard forbids concurrent calls on one instance.
    let outcome = catch_unwind(AssertUnwindSafe(|| f(unsafe { &mut *inst })));
    match outcome {
        Ok(status) => status,
        Err(panic) => {
            let what = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_default();
            // SAFETY: as above; the closure's borrow ended with the unwind.
            let inst = unsafe { &mut *inst };
            inst.mode = Mode::Failed;
            inst.log(FATAL, &format!("internal error: {what}"));
            FATAL
        }
    }
}

/// A C string argument, `None` when null or not UTF-8.
///
/// # Safety
/// `p` is null or a NUL-terminated string.
unsafe fn text<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        CStr::from_ptr(p).to_str().ok()
    }
}

/// `fmi3GetVersion`.
#[no_mangle]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// `fmi3InstantiateCoSimulation`: reads `resources/expander.toml`, checks
/// it against the description's token; null (with the reason logged) when
/// it cannot.
///
/// # Safety
/// The arguments are as the standard states them.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instance_name: *const c_char,
    instantiation_token: *const c_char,
    resource_path: *const c_char,
    _visible: bool,
    _logging_on: bool,
    _event_mode_used: bool,
    _early_return_allowed: bool,
    _required_intermediate_variables: *const u32,
    _n_required_intermediate_variables: usize,
    instance_environment: *mut c_void,
    log_message: LogMessage,
    _intermediate_update: *mut c_void,
) -> *mut c_void {
    let name = text(instance_name).unwrap_or("expander").to_string();
    let token = text(instantiation_token).map(str::to_string);
    let resources = text(resource_path).map(str::to_string);
    instantiate(
        name,
        instance_environment,
        Logger::Fmi3(log_message),
        token,
        resources,
    )
}

/// A new instance reading its files from the `resources` folder, checked
/// against the description's `token`: null (with the reason logged) when
/// it cannot.
pub(crate) fn instantiate(
    name: String,
    env: *mut c_void,
    log: Logger,
    token: Option<String>,
    resources: Option<String>,
) -> *mut c_void {
    let made = catch_unwind(AssertUnwindSafe(|| {
        let loaded = resources
            .ok_or_else(|| "no resource path was given: the unit reads its model there".to_string())
            .and_then(|dir| load_unit(Path::new(&dir), token.as_deref()));
        let mut inst = Instance {
            name,
            env,
            log,
            unit: Box::new(unit::NoUnit),
            parameter_values: Vec::new(),
            inputs: Vec::new(),
            start_time: 0.0,
            machine: None,
            mode: Mode::Instantiated,
        };
        match loaded {
            Ok(unit) => {
                inst.unit = unit;
                inst.restart();
                Box::into_raw(Box::new(inst)).cast::<c_void>()
            }
            Err(message) => {
                inst.log(ERROR, &message);
                std::ptr::null_mut()
            }
        }
    }));
    made.unwrap_or(std::ptr::null_mut())
}

/// The unit of the archive's resources in `dir`, the one whose file is
/// there, checked against the description's `token`.
fn load_unit(dir: &Path, token: Option<&str>) -> Result<Box<dyn Unit>, String> {
    if let Some(unit) = expander_unit::ExpanderUnit::load(dir, token) {
        return Ok(Box::new(unit?));
    }
    if let Some(unit) = model_unit::ModelUnit::load(dir, token) {
        return Ok(Box::new(unit?));
    }
    Err(format!(
        "{} holds no file the unit reads ({}, {} or {})",
        dir.display(),
        expander::fmu::PARAMS_RESOURCE,
        mbs::fmu::resource_name(mbs::Format::Toml),
        mbs::fmu::resource_name(mbs::Format::Json)
    ))
}

/// `fmi3FreeInstance`.
///
/// # Safety
/// `instance` is null or from fmi3InstantiateCoSimulation, freed once.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeInstance(instance: *mut c_void) {
    if !instance.is_null() {
        let _ = catch_unwind(AssertUnwindSafe(|| {
            drop(Box::from_raw(instance.cast::<Instance>()));
        }));
    }
}

/// `fmi3SetDebugLogging`: errors are logged whatever it says.
#[no_mangle]
pub extern "C" fn fmi3SetDebugLogging(
    instance: *mut c_void,
    _logging_on: bool,
    _n_categories: usize,
    _categories: *const *const c_char,
) -> Status {
    with_instance(instance, |_| OK)
}

/// `fmi3EnterInitializationMode`.
#[no_mangle]
pub extern "C" fn fmi3EnterInitializationMode(
    instance: *mut c_void,
    _tolerance_defined: bool,
    _tolerance: f64,
    start_time: f64,
    _stop_time_defined: bool,
    _stop_time: f64,
) -> Status {
    with_instance(instance, |inst| {
        if inst.mode != Mode::Instantiated {
            return inst.error("fmi3EnterInitializationMode is allowed once, after instantiation");
        }
        if !start_time.is_finite() {
            return inst.error("startTime is not a finite number");
        }
        inst.start_time = start_time;
        inst.mode = Mode::Initialization;
        OK
    })
}

/// `fmi3ExitInitializationMode`: builds the machine, refusing a parameter
/// outside its limits with the library's message.
#[no_mangle]
pub extern "C" fn fmi3ExitInitializationMode(instance: *mut c_void) -> Status {
    with_instance(instance, |inst| {
        if inst.mode != Mode::Initialization {
            return inst.error("fmi3ExitInitializationMode is allowed in initialisation mode only");
        }
        match inst.build() {
            Ok(()) => {
                inst.mode = Mode::Step;
                OK
            }
            Err(e) => inst.error(&format!("initialisation refused: {e}")),
        }
    })
}

/// `fmi3EnterStepMode` (nothing to do: the unit has no event mode).
#[no_mangle]
pub extern "C" fn fmi3EnterStepMode(instance: *mut c_void) -> Status {
    with_instance(instance, |_| OK)
}

/// `fmi3Terminate`.
#[no_mangle]
pub extern "C" fn fmi3Terminate(instance: *mut c_void) -> Status {
    with_instance(instance, |inst| {
        inst.mode = Mode::Terminated;
        OK
    })
}

/// `fmi3Reset`: back to the start values, as after instantiation.
#[no_mangle]
pub extern "C" fn fmi3Reset(instance: *mut c_void) -> Status {
    with_instance(instance, |inst| {
        inst.restart();
        OK
    })
}

/// `fmi3GetFloat64`.
///
/// # Safety
/// The arrays hold `n_vr` and `n_values` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFloat64(
    instance: *mut c_void,
    vrs: *const u32,
    n_vr: usize,
    values: *mut f64,
    n_values: usize,
) -> Status {
    with_instance(instance, |inst| {
        if n_vr != n_values || (n_vr > 0 && (vrs.is_null() || values.is_null())) {
            return inst.error(
                "fmi3GetFloat64: the unit's variables are scalars (nValues = nValueReferences)",
            );
        }
        if n_vr == 0 {
            return OK;
        }
        let vrs = std::slice::from_raw_parts(vrs, n_vr);
        let out = std::slice::from_raw_parts_mut(values, n_values);
        for (o, &vr) in out.iter_mut().zip(vrs) {
            match inst.get(vr) {
                Ok(x) => *o = x,
                Err(e) => return inst.error(&e),
            }
        }
        OK
    })
}

/// `fmi3SetFloat64`.
///
/// # Safety
/// The arrays hold `n_vr` and `n_values` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFloat64(
    instance: *mut c_void,
    vrs: *const u32,
    n_vr: usize,
    values: *const f64,
    n_values: usize,
) -> Status {
    with_instance(instance, |inst| {
        if n_vr != n_values || (n_vr > 0 && (vrs.is_null() || values.is_null())) {
            return inst.error(
                "fmi3SetFloat64: the unit's variables are scalars (nValues = nValueReferences)",
            );
        }
        if n_vr == 0 {
            return OK;
        }
        let vrs = std::slice::from_raw_parts(vrs, n_vr);
        let values = std::slice::from_raw_parts(values, n_values);
        inst.set(vrs, values)
    })
}

/// `fmi3DoStep`: integrates from the communication point over the step.
///
/// # Safety
/// The output pointers are null or valid.
#[no_mangle]
pub unsafe extern "C" fn fmi3DoStep(
    instance: *mut c_void,
    current_communication_point: f64,
    communication_step_size: f64,
    _no_set_fmu_state_prior_to_current_point: bool,
    event_handling_needed: *mut bool,
    terminate_simulation: *mut bool,
    early_return: *mut bool,
    last_successful_time: *mut f64,
) -> Status {
    for flag in [event_handling_needed, terminate_simulation, early_return] {
        if !flag.is_null() {
            *flag = false;
        }
    }
    let mut reached = current_communication_point;
    let status = with_instance(instance, |inst| {
        inst.do_step(
            current_communication_point,
            communication_step_size,
            &mut reached,
        )
    });
    if !last_successful_time.is_null() {
        *last_successful_time = reached;
    }
    status
}

/// The instantiation functions of the interfaces the unit does not
/// provide: null, as the standard has it.
#[no_mangle]
pub extern "C" fn fmi3InstantiateModelExchange() -> *mut c_void {
    std::ptr::null_mut()
}

/// See [`fmi3InstantiateModelExchange`].
#[no_mangle]
pub extern "C" fn fmi3InstantiateScheduledExecution() -> *mut c_void {
    std::ptr::null_mut()
}

/// The functions of capabilities the description says the unit does not
/// have, and of variable types it has none of: `fmi3Error` with the
/// function named in the log. Each takes the instance, its first argument
/// in the standard; the rest are not read, which the C calling conventions
/// of the supported platforms allow (the caller owns its arguments).
macro_rules! unsupported {
    ($($name:ident: $why:literal;)*) => {$(
        #[doc = concat!("`", stringify!($name), "`: not provided (", $why, ").")]
        #[no_mangle]
        pub extern "C" fn $name(instance: *mut c_void) -> Status {
            with_instance(instance, |inst| {
                inst.error(concat!(stringify!($name), " is not provided: ", $why))
            })
        }
    )*};
}

unsupported! {
    fmi3EnterEventMode: "the unit has no event mode";
    fmi3EnterConfigurationMode: "the unit has no structural parameters";
    fmi3ExitConfigurationMode: "the unit has no structural parameters";
    fmi3GetFloat32: "the unit has no Float32 variables";
    fmi3GetInt8: "the unit has no Int8 variables";
    fmi3GetUInt8: "the unit has no UInt8 variables";
    fmi3GetInt16: "the unit has no Int16 variables";
    fmi3GetUInt16: "the unit has no UInt16 variables";
    fmi3GetInt32: "the unit has no Int32 variables";
    fmi3GetUInt32: "the unit has no UInt32 variables";
    fmi3GetInt64: "the unit has no Int64 variables";
    fmi3GetUInt64: "the unit has no UInt64 variables";
    fmi3GetBoolean: "the unit has no Boolean variables";
    fmi3GetString: "the unit has no String variables";
    fmi3GetBinary: "the unit has no Binary variables";
    fmi3GetClock: "the unit has no clocks";
    fmi3SetFloat32: "the unit has no Float32 variables";
    fmi3SetInt8: "the unit has no Int8 variables";
    fmi3SetUInt8: "the unit has no UInt8 variables";
    fmi3SetInt16: "the unit has no Int16 variables";
    fmi3SetUInt16: "the unit has no UInt16 variables";
    fmi3SetInt32: "the unit has no Int32 variables";
    fmi3SetUInt32: "the unit has no UInt32 variables";
    fmi3SetInt64: "the unit has no Int64 variables";
    fmi3SetUInt64: "the unit has no UInt64 variables";
    fmi3SetBoolean: "the unit has no Boolean variables";
    fmi3SetString: "the unit has no String variables";
    fmi3SetBinary: "the unit has no Binary variables";
    fmi3SetClock: "the unit has no clocks";
    fmi3GetNumberOfVariableDependencies: "the description lists no dependencies";
    fmi3GetVariableDependencies: "the description lists no dependencies";
    fmi3GetFMUState: "canGetAndSetFMUState is false";
    fmi3SetFMUState: "canGetAndSetFMUState is false";
    fmi3FreeFMUState: "canGetAndSetFMUState is false";
    fmi3SerializedFMUStateSize: "canSerializeFMUState is false";
    fmi3SerializeFMUState: "canSerializeFMUState is false";
    fmi3DeserializeFMUState: "canSerializeFMUState is false";
    fmi3GetDirectionalDerivative: "providesDirectionalDerivatives is false";
    fmi3GetAdjointDerivative: "providesAdjointDerivatives is false";
    fmi3GetIntervalDecimal: "the unit has no clocks";
    fmi3GetIntervalFraction: "the unit has no clocks";
    fmi3GetShiftDecimal: "the unit has no clocks";
    fmi3GetShiftFraction: "the unit has no clocks";
    fmi3SetIntervalDecimal: "the unit has no clocks";
    fmi3SetIntervalFraction: "the unit has no clocks";
    fmi3SetShiftDecimal: "the unit has no clocks";
    fmi3SetShiftFraction: "the unit has no clocks";
    fmi3EvaluateDiscreteStates: "the unit has no clocks";
    fmi3UpdateDiscreteStates: "the unit has no event mode";
    fmi3GetOutputDerivatives: "the unit gives no output derivatives";
    fmi3ActivateModelPartition: "the unit is not for scheduled execution";
    fmi3EnterContinuousTimeMode: "the unit is not for model exchange";
    fmi3CompletedIntegratorStep: "the unit is not for model exchange";
    fmi3SetTime: "the unit is not for model exchange";
    fmi3SetContinuousStates: "the unit is not for model exchange";
    fmi3GetContinuousStateDerivatives: "the unit is not for model exchange";
    fmi3GetEventIndicators: "the unit is not for model exchange";
    fmi3GetContinuousStates: "the unit is not for model exchange";
    fmi3GetNominalsOfContinuousStates: "the unit is not for model exchange";
    fmi3GetNumberOfEventIndicators: "the unit is not for model exchange";
    fmi3GetNumberOfContinuousStates: "the unit is not for model exchange";
}
