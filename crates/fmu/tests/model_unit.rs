//! A model file's unit through the C interface, in process as an importer
//! calls it: instantiation from the resources, stepping against the
//! machine the library wraps (`mbs::fmu::machine::ModelMachine`, itself
//! tested against `mbs run`), and refusals with an error status and a
//! logged message.

use mbs::fmi::instantiation_token;
use mbs::fmu::machine::ModelMachine;
use mbs::Format;
use ranotor_fmu::*;
use std::ffi::{c_char, c_void, CStr, CString};
use std::path::PathBuf;

const FILE: &str = include_str!("../../../examples/models/slider_crank_fmu.toml");

/// Value references of the unit of FILE: inputs, outputs, parameters.
const TORQUE: u32 = 1;
const ANGLE: u32 = 2;
const SPEED: u32 = 3;
const MASS: u32 = 7;

unsafe extern "C" fn logger(
    env: *mut c_void,
    _status: Status,
    _c: *const c_char,
    m: *const c_char,
) {
    let log = &mut *env.cast::<Vec<String>>();
    log.push(CStr::from_ptr(m).to_string_lossy().into_owned());
}

/// A unit instance of `text` (written into a resources folder of its own),
/// logging into `log`.
fn instance(text: &str, log: &mut Vec<String>, tag: &str) -> *mut c_void {
    let dir: PathBuf =
        std::env::temp_dir().join(format!("model-unit-{}-{tag}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("model.toml"), text).unwrap();
    let name = CString::new("crank").unwrap();
    let token = CString::new(instantiation_token(text)).unwrap();
    let res = CString::new(dir.to_str().unwrap()).unwrap();
    let inst = unsafe {
        fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            res.as_ptr(),
            false,
            true,
            false,
            false,
            std::ptr::null(),
            0,
            (log as *mut Vec<String>).cast(),
            Some(logger),
            std::ptr::null_mut(),
        )
    };
    assert!(!inst.is_null(), "instantiation: {log:?}");
    inst
}

fn start(inst: *mut c_void) -> Status {
    let s = fmi3EnterInitializationMode(inst, false, 0.0, 0.0, false, 0.0);
    if s != OK {
        return s;
    }
    fmi3ExitInitializationMode(inst)
}

fn get(inst: *mut c_void, vr: u32) -> f64 {
    let mut x = f64::NAN;
    assert_eq!(unsafe { fmi3GetFloat64(inst, &vr, 1, &mut x, 1) }, OK);
    x
}

fn set(inst: *mut c_void, vr: u32, x: f64) -> Status {
    unsafe { fmi3SetFloat64(inst, &vr, 1, &x, 1) }
}

fn step(inst: *mut c_void, t: f64, h: f64) -> Status {
    let (mut a, mut b, mut c, mut last) = (false, false, false, 0.0);
    unsafe { fmi3DoStep(inst, t, h, true, &mut a, &mut b, &mut c, &mut last) }
}

#[test]
fn the_unit_steps_as_its_machine_with_a_step_in_the_torque() {
    let mut log = Vec::new();
    let inst = instance(FILE, &mut log, "steps");
    assert_eq!(set(inst, MASS, 0.4), OK);
    assert_eq!(start(inst), OK, "{log:?}");
    let mut m =
        ModelMachine::new(FILE, Format::Toml, &[("slider_mass".into(), 0.4)], &[0.2]).unwrap();
    let h = 0.01;
    for k in 0..50 {
        let t = k as f64 * h;
        if k == 20 {
            assert_eq!(set(inst, TORQUE, -0.3), OK);
            m.set_inputs(&[-0.3]).unwrap();
        }
        assert_eq!(step(inst, t, h), OK, "{log:?}");
        m.advance_to(t + h).unwrap();
        assert_eq!(get(inst, ANGLE), m.output(0), "angle at {t} s");
        assert_eq!(get(inst, SPEED), m.output(1), "speed at {t} s");
    }
    assert!(log.is_empty(), "{log:?}");
    assert_eq!(fmi3Terminate(inst), OK);
    unsafe { fmi3FreeInstance(inst) };
}

#[test]
fn bad_values_are_error_statuses_with_the_reason_logged() {
    let mut log = Vec::new();
    let inst = instance(FILE, &mut log, "bad");
    assert_eq!(
        set(inst, MASS, -1.0),
        OK,
        "parameters are checked at initialisation"
    );
    assert_eq!(start(inst), ERROR);
    assert!(log.last().unwrap().contains("bodies[2].mass"), "{log:?}");
    assert_eq!(fmi3Reset(inst), OK);
    assert_eq!(start(inst), OK, "{log:?}");
    assert_eq!(set(inst, TORQUE, f64::NAN), ERROR);
    assert!(log.last().unwrap().contains("drive_torque_nm"), "{log:?}");
    assert_eq!(step(inst, 0.0, -1e-3), ERROR);
    assert!(
        log.last().unwrap().contains("communicationStepSize"),
        "{log:?}"
    );
    assert_eq!(set(inst, MASS, 0.5), ERROR);
    assert!(
        log.last().unwrap().contains("parameters.slider_mass"),
        "{log:?}"
    );
    assert_eq!(
        step(inst, 0.0, 1e-3),
        OK,
        "the unit goes on after refusals: {log:?}"
    );
    unsafe { fmi3FreeInstance(inst) };
}

#[test]
fn a_failed_integration_is_an_error_status_with_the_analysis_named() {
    let limited = FILE.replacen(
        "integrator = { method = \"dormand_prince\", rtol = 1e-10 }",
        "integrator = { method = \"dormand_prince\", rtol = 1e-10 }\nmax_steps = 20",
        1,
    );
    let mut log = Vec::new();
    let inst = instance(&limited, &mut log, "fails");
    assert_eq!(start(inst), OK);
    assert_eq!(step(inst, 0.0, 0.5), ERROR);
    assert!(
        log.last().unwrap().contains("analyses[0] ('run')"),
        "{log:?}"
    );
    assert_eq!(step(inst, 0.5, 0.1), ERROR, "no step after a failed one");
    unsafe { fmi3FreeInstance(inst) };
}

#[test]
fn a_token_of_another_text_is_refused_at_instantiation() {
    let dir = std::env::temp_dir().join(format!("model-unit-{}-token", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("model.toml"), FILE).unwrap();
    let mut log: Vec<String> = Vec::new();
    let name = CString::new("crank").unwrap();
    let token = CString::new(instantiation_token("another text")).unwrap();
    let res = CString::new(dir.to_str().unwrap()).unwrap();
    let inst = unsafe {
        fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            res.as_ptr(),
            false,
            true,
            false,
            false,
            std::ptr::null(),
            0,
            (&mut log as *mut Vec<String>).cast(),
            Some(logger),
            std::ptr::null_mut(),
        )
    };
    assert!(inst.is_null());
    assert!(log[0].contains("instantiation token"), "{log:?}");
}
