//! The FMU's functions, called in process as an importer calls them, give
//! the shaft speed of the free-running machine driven directly (as
//! `expander free --inputs` drives it from a table) with a step in the
//! load torque and one in the admission pressure.
//!
//! The importer here sets every input at every communication point, as
//! FMPy does, with the table's values. The two runs are one computation:
//! the same steps from the same states, so the speeds are equal to the
//! last bit, which is asserted (a bound of 1e-9 of the speed is what the
//! unit promises; a difference at all would mean the FMU steps, restarts
//! or projects differently). The inputs must be the same bits: a change
//! of the load in its last bit alone moves this run's speed by about 1e-9
//! (the adaptive steps then differ), see docs/fmu.md.

use expander::fmu::{
    instantiation_token, ShaftInput, INPUT_VR, OUTPUT_VR, PARAMS_RESOURCE, SHAFT_INPUT_RESOURCE,
};
use expander::machine::{FreeMachine, MachineInputs};
use expander::ExpanderParams;
use ranotor_fmu::*;
use std::ffi::{c_char, c_void, CStr, CString};

const PARAMS: &str = "[free_running]\nrtol = 1e-11\n\n[operation]\nfilling_deg = 15.0\n";
const EVERY: f64 = 1e-3;
const SAMPLES: usize = 120;
const LOAD_AT: usize = 50;
const PRESSURE_AT: usize = 90;
const LOAD_STEP_NM: f64 = 10.0;

unsafe extern "C" fn logger(
    _env: *mut c_void,
    _status: Status,
    _category: *const c_char,
    message: *const c_char,
) {
    eprintln!("{}", CStr::from_ptr(message).to_string_lossy());
}

/// The inputs of the table at sample `k`: the start values, the load up
/// by `LOAD_STEP_NM` from `LOAD_AT` on, the admission pressure up by a
/// tenth from `PRESSURE_AT` on.
fn table(k: usize, start: MachineInputs, steps: bool) -> MachineInputs {
    let mut inputs = start;
    if !steps {
        return inputs;
    }
    if k >= LOAD_AT {
        inputs.load_torque_nm += LOAD_STEP_NM;
    }
    if k >= PRESSURE_AT {
        inputs.admission_pressure_pa *= 1.1;
    }
    inputs
}

/// The shaft speed at every sample, through the FMU's functions.
fn through_fmu(params: &ExpanderParams) -> Vec<f64> {
    let dir = std::env::temp_dir().join(format!("ranotor-fmu-agreement-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join(PARAMS_RESOURCE), PARAMS).unwrap();
    let shaft = ShaftInput::LoadTorque;
    std::fs::write(dir.join(SHAFT_INPUT_RESOURCE), shaft.name()).unwrap();
    let token = CString::new(instantiation_token(shaft, PARAMS)).unwrap();
    let resources = CString::new(dir.to_str().unwrap()).unwrap();
    let start = MachineInputs::of(params);
    let speed_vr = OUTPUT_VR + 1;
    let mut speeds = Vec::new();
    unsafe {
        let inst = fmi3InstantiateCoSimulation(
            c"agreement".as_ptr(),
            token.as_ptr(),
            resources.as_ptr(),
            false,
            false,
            false,
            false,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            Some(logger),
            std::ptr::null_mut(),
        );
        assert!(!inst.is_null(), "instantiation failed");
        assert_eq!(
            fmi3EnterInitializationMode(inst, false, 0.0, 0.0, false, 0.0),
            OK
        );
        assert_eq!(fmi3ExitInitializationMode(inst), OK);
        let vrs: Vec<u32> = (0..4).map(|k| INPUT_VR + k).collect();
        let mut flags = [false; 3];
        let mut reached = 0.0;
        for k in 0..=SAMPLES {
            let mut w = 0.0;
            assert_eq!(fmi3GetFloat64(inst, &speed_vr, 1, &mut w, 1), OK);
            speeds.push(w);
            if k == SAMPLES {
                break;
            }
            let values = table(k, start, true).values();
            assert_eq!(
                fmi3SetFloat64(inst, vrs.as_ptr(), 4, values.as_ptr(), 4),
                OK
            );
            let t = k as f64 * EVERY;
            let h = (k + 1) as f64 * EVERY - t;
            let [a, b, c] = &mut flags;
            assert_eq!(
                fmi3DoStep(inst, t, h, true, a, b, c, &mut reached),
                OK,
                "doStep at t = {t} s"
            );
        }
        assert_eq!(fmi3Terminate(inst), OK);
        fmi3FreeInstance(inst);
    }
    let _ = std::fs::remove_dir_all(&dir);
    speeds
}

/// The shaft speed at every sample, the machine driven as `expander free
/// --inputs` drives it from the table with the step's two rows.
fn direct(params: &ExpanderParams, steps: bool) -> Vec<f64> {
    let start = MachineInputs::of(params);
    let mut m = FreeMachine::with_inputs(params, start).unwrap();
    let mut speeds = vec![m.outputs().shaft_speed_rad_s];
    for k in 1..=SAMPLES {
        // A row's inputs from its time on, as the command sets them.
        let row = table(k - 1, start, steps);
        if row != m.inputs() {
            m.set_inputs(row).unwrap();
        }
        m.advance_to(k as f64 * EVERY).unwrap();
        speeds.push(m.outputs().shaft_speed_rad_s);
    }
    speeds
}

#[test]
fn a_step_in_load_torque_gives_the_free_run_speed() {
    let params = ExpanderParams::from_toml_str(PARAMS).unwrap();
    let fmu = through_fmu(&params);
    let free = direct(&params, true);
    assert_eq!(fmu.len(), free.len());
    let mut worst = (0.0, 0);
    for (k, (a, b)) in fmu.iter().zip(&free).enumerate() {
        let d = (a - b).abs() / b.abs();
        if d > worst.0 {
            worst = (d, k);
        }
    }
    eprintln!(
        "worst relative difference {:.3e} at t = {} s",
        worst.0,
        worst.1 as f64 * EVERY
    );
    // The steps move the speed by far more than the bound.
    let steady = direct(&params, false);
    for at in [PRESSURE_AT, SAMPLES] {
        let moved = (free[at] - steady[at]).abs() / steady[at].abs();
        assert!(
            moved > 1e-5,
            "at sample {at} the steps moved the speed by {moved:.3e} only"
        );
    }
    assert!(
        worst.0 <= 1e-9,
        "the FMU's shaft speed differs from the free run's by {:.3e} of the speed at t = {} s",
        worst.0,
        worst.1 as f64 * EVERY
    );
    assert_eq!(fmu, free, "the FMU's run is not the free run's computation");
}
