//! The FMI 2.0 co-simulation functions of the same instances as the FMI 3.0
//! ones, for importers that speak only 2.0 (`expander fmu --fmi-version 2`
//! writes the 2.0 description of the same library). Each function is the
//! 3.0 one's work with 2.0's arguments: the resources come as a file URI,
//! the logger takes the instance name and a printf format, the step has no
//! early return; the status codes are the same numbers.

use crate::{instantiate, text, with_instance, Logger, Mode, Status, ERROR, OK};
use std::ffi::{c_char, c_int, c_void};

/// `fmi2CallbackLogger`: C-variadic, its message a printf format.
pub type CallbackLogger = Option<
    unsafe extern "C" fn(
        env: *mut c_void,
        instance_name: *const c_char,
        status: Status,
        category: *const c_char,
        message: *const c_char,
        ...
    ),
>;

/// `fmi2CallbackFunctions`: the unit calls only the logger (it allocates
/// with its own allocator, as `canNotUseMemoryManagementFunctions` says).
#[repr(C)]
pub struct CallbackFunctions {
    /// `logger`.
    pub logger: CallbackLogger,
    /// `allocateMemory` (not called).
    pub allocate_memory: *mut c_void,
    /// `freeMemory` (not called).
    pub free_memory: *mut c_void,
    /// `stepFinished` (not called: steps are synchronous).
    pub step_finished: *mut c_void,
    /// `componentEnvironment`, handed back to the logger.
    pub component_environment: *mut c_void,
}

/// `fmi2CoSimulation` of `fmi2Type`.
const CO_SIMULATION: c_int = 1;
/// `fmi2LastSuccessfulTime` of `fmi2StatusKind`.
const LAST_SUCCESSFUL_TIME: c_int = 2;
/// `fmi2Terminated` of `fmi2StatusKind`.
const TERMINATED: c_int = 3;

/// The local path of a `file:` URI (`file:///a/b%20c` is `/a/b c`; the
/// forms `file:/a` and `file://localhost/a` too); `None` for another scheme
/// or a bad escape. Hand-written: the unit needs this one conversion, not
/// a URL library's dependencies.
fn file_uri_path(uri: &str) -> Option<String> {
    let rest = uri.strip_prefix("file:")?;
    let path = match rest.strip_prefix("//") {
        Some(after) if after.starts_with('/') => after,
        Some(after) => after.strip_prefix("localhost")?,
        None => rest,
    };
    let bytes = path.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = std::str::from_utf8(bytes.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// `fmi2GetTypesPlatform`.
#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`.
#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2Instantiate`: a co-simulation instance reading the resources at
/// the URI; null (with the reason logged) when it cannot.
///
/// # Safety
/// The arguments are as the standard states them.
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: *const c_char,
    fmu_type: c_int,
    guid: *const c_char,
    resource_location: *const c_char,
    functions: *const CallbackFunctions,
    _visible: c_int,
    _logging_on: c_int,
) -> *mut c_void {
    let name = text(instance_name).unwrap_or("expander").to_string();
    let (logger, env) = match functions.as_ref() {
        Some(f) => (f.logger, f.component_environment),
        None => (None, std::ptr::null_mut()),
    };
    let token = text(guid).map(str::to_string);
    let location = text(resource_location);
    let resources = location.and_then(file_uri_path);
    if fmu_type != CO_SIMULATION || (location.is_some() && resources.is_none()) {
        // An instance only to log the refusal through.
        let why = if fmu_type != CO_SIMULATION {
            "the unit is for co-simulation only (fmuType = fmi2CoSimulation)".to_string()
        } else {
            format!(
                "fmuResourceLocation {} is not a file URI",
                location.unwrap_or_default()
            )
        };
        if let Some(log) = logger {
            let clean = |s: &str| std::ffi::CString::new(s.replace(['\0', '%'], " "));
            if let (Ok(n), Ok(c), Ok(m)) = (clean(&name), clean("logStatusError"), clean(&why)) {
                log(env, n.as_ptr(), ERROR, c.as_ptr(), m.as_ptr());
            }
        }
        return std::ptr::null_mut();
    }
    instantiate(name, env, Logger::Fmi2(logger), token, resources)
}

/// `fmi2FreeInstance`.
///
/// # Safety
/// `c` is null or from fmi2Instantiate, freed once.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: *mut c_void) {
    crate::fmi3FreeInstance(c)
}

/// `fmi2SetDebugLogging`: errors are logged whatever it says.
#[no_mangle]
pub extern "C" fn fmi2SetDebugLogging(
    c: *mut c_void,
    _logging_on: c_int,
    _n_categories: usize,
    _categories: *const *const c_char,
) -> Status {
    with_instance(c, |_| OK)
}

/// `fmi2SetupExperiment`: the start time (the tolerance is the parameter
/// file's `free_running.rtol`).
#[no_mangle]
pub extern "C" fn fmi2SetupExperiment(
    c: *mut c_void,
    _tolerance_defined: c_int,
    _tolerance: f64,
    start_time: f64,
    _stop_time_defined: c_int,
    _stop_time: f64,
) -> Status {
    with_instance(c, |inst| {
        if inst.mode != Mode::Instantiated {
            return inst.error("fmi2SetupExperiment is allowed after instantiation only");
        }
        if !start_time.is_finite() {
            return inst.error("startTime is not a finite number");
        }
        inst.start_time = start_time;
        OK
    })
}

/// `fmi2EnterInitializationMode`.
#[no_mangle]
pub extern "C" fn fmi2EnterInitializationMode(c: *mut c_void) -> Status {
    with_instance(c, |inst| {
        if inst.mode != Mode::Instantiated {
            return inst.error("fmi2EnterInitializationMode is allowed once, after instantiation");
        }
        inst.mode = Mode::Initialization;
        OK
    })
}

/// `fmi2ExitInitializationMode`: builds the machine, refusing a parameter
/// outside its limits with the library's message.
#[no_mangle]
pub extern "C" fn fmi2ExitInitializationMode(c: *mut c_void) -> Status {
    crate::fmi3ExitInitializationMode(c)
}

/// `fmi2Terminate`.
#[no_mangle]
pub extern "C" fn fmi2Terminate(c: *mut c_void) -> Status {
    crate::fmi3Terminate(c)
}

/// `fmi2Reset`: back to the start values, as after instantiation.
#[no_mangle]
pub extern "C" fn fmi2Reset(c: *mut c_void) -> Status {
    crate::fmi3Reset(c)
}

/// `fmi2GetReal`.
///
/// # Safety
/// The arrays hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: *mut c_void,
    vr: *const u32,
    nvr: usize,
    value: *mut f64,
) -> Status {
    crate::fmi3GetFloat64(c, vr, nvr, value, nvr)
}

/// `fmi2SetReal`.
///
/// # Safety
/// The arrays hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: *mut c_void,
    vr: *const u32,
    nvr: usize,
    value: *const f64,
) -> Status {
    crate::fmi3SetFloat64(c, vr, nvr, value, nvr)
}

/// `fmi2DoStep`: integrates from the communication point over the step.
#[no_mangle]
pub extern "C" fn fmi2DoStep(
    c: *mut c_void,
    current_communication_point: f64,
    communication_step_size: f64,
    _no_set_fmu_state_prior_to_current_point: c_int,
) -> Status {
    let mut reached = current_communication_point;
    with_instance(c, |inst| {
        inst.do_step(
            current_communication_point,
            communication_step_size,
            &mut reached,
        )
    })
}

/// `fmi2GetRealStatus`: the last successful time.
///
/// # Safety
/// `value` is null or valid.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(c: *mut c_void, kind: c_int, value: *mut f64) -> Status {
    with_instance(c, |inst| {
        if kind != LAST_SUCCESSFUL_TIME || value.is_null() {
            return inst.error("fmi2GetRealStatus gives fmi2LastSuccessfulTime only");
        }
        let t = inst.machine.as_ref().map_or(0.0, |m| m.time());
        *value = inst.start_time + t;
        OK
    })
}

/// `fmi2GetBooleanStatus`: fmi2Terminated, always false (the unit never
/// asks to stop; a failed step is an error status).
///
/// # Safety
/// `value` is null or valid.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: *mut c_void,
    kind: c_int,
    value: *mut c_int,
) -> Status {
    with_instance(c, |inst| {
        if kind != TERMINATED || value.is_null() {
            return inst.error("fmi2GetBooleanStatus gives fmi2Terminated only");
        }
        *value = 0;
        OK
    })
}

/// The functions of capabilities the 2.0 description says the unit does
/// not have, and of variable types it has none of: `fmi2Error` with the
/// function named in the log (the arguments after the instance are not
/// read, as for the 3.0 ones).
macro_rules! unsupported2 {
    ($($name:ident: $why:literal;)*) => {$(
        #[doc = concat!("`", stringify!($name), "`: not provided (", $why, ").")]
        #[no_mangle]
        pub extern "C" fn $name(c: *mut c_void) -> Status {
            with_instance(c, |inst| {
                inst.error(concat!(stringify!($name), " is not provided: ", $why))
            })
        }
    )*};
}

unsupported2! {
    fmi2GetInteger: "the unit has no Integer variables";
    fmi2GetBoolean: "the unit has no Boolean variables";
    fmi2GetString: "the unit has no String variables";
    fmi2SetInteger: "the unit has no Integer variables";
    fmi2SetBoolean: "the unit has no Boolean variables";
    fmi2SetString: "the unit has no String variables";
    fmi2GetFMUstate: "canGetAndSetFMUstate is false";
    fmi2SetFMUstate: "canGetAndSetFMUstate is false";
    fmi2FreeFMUstate: "canGetAndSetFMUstate is false";
    fmi2SerializedFMUstateSize: "canSerializeFMUstate is false";
    fmi2SerializeFMUstate: "canSerializeFMUstate is false";
    fmi2DeSerializeFMUstate: "canSerializeFMUstate is false";
    fmi2GetDirectionalDerivative: "providesDirectionalDerivative is false";
    fmi2SetRealInputDerivatives: "canInterpolateInputs is false";
    fmi2GetRealOutputDerivatives: "maxOutputDerivativeOrder is 0";
    fmi2CancelStep: "canRunAsynchronuously is false: steps are synchronous";
    fmi2GetStatus: "the unit has no asynchronous step to report on";
    fmi2GetIntegerStatus: "the unit has no integer status";
    fmi2GetStringStatus: "the unit has no pending status";
}

#[cfg(test)]
mod tests {
    use super::file_uri_path;

    #[test]
    fn file_uris_give_their_paths() {
        assert_eq!(
            file_uri_path("file:///tmp/a%20b/resources").as_deref(),
            Some("/tmp/a b/resources")
        );
        assert_eq!(file_uri_path("file:/tmp/r").as_deref(), Some("/tmp/r"));
        assert_eq!(
            file_uri_path("file://localhost/tmp/r").as_deref(),
            Some("/tmp/r")
        );
        assert_eq!(file_uri_path("http://host/r"), None);
        assert_eq!(file_uri_path("file:///tmp/%zz"), None);
    }
}
