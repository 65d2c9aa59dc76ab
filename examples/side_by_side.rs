//! Our half of the side-by-side with Exudyn (`examples/exudyn_side_by_side.py`):
//! one constant-speed revolution of the expander without steam, timed as
//! `examples/revolutions` runs it (the per-revolution set-up and every
//! joint's records included), and, as JSON on standard output, what the
//! other code needs to run the same motion and what it must reproduce:
//! every body's assembled pose and velocities at phi = 0, and per step the
//! brake torque and the reactions of the joints compared.
//!
//! `side_by_side [RPM] [STEPS] [REPEATS]` (defaults 2000, 360, 20). The
//! times reported are the medians of the repeats [s]: the thread's
//! processor time (what another process's load changes least) and wall time.

use expander::revolution::run_revolution_observed;
use expander::ExpanderParams;
use serde_json::{json, Value};
use std::time::Instant;

/// The joints whose reactions the comparison checks (ON body i BY body j,
/// world frame): the rods and cylinders do not depend on how the other
/// code holds the plate's spin.
const COMPARED: [&str; 4] = [
    "rod1_plate_ball",
    "rod1_piston_ball",
    "piston1_cylinder",
    "rod3_plate_ball",
];

/// The calling thread's processor time [s] (`CLOCK_THREAD_CPUTIME_ID`),
/// or `None` where the clock is missing.
fn thread_time() -> Option<f64> {
    let mut t = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `t` is a valid timespec for the call to write.
    let ok = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut t) } == 0;
    ok.then_some(t.tv_sec as f64 + t.tv_nsec as f64 * 1e-9)
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn vec3(v: &multibody::Vec3) -> Value {
    json!([v.x, v.y, v.z])
}

fn arg(k: usize, default: f64) -> Result<f64, String> {
    match std::env::args().nth(k) {
        None => Ok(default),
        Some(s) => match s.parse::<f64>() {
            Ok(v) if v.is_finite() && v > 0.0 => Ok(v),
            _ => Err(format!(
                "argument {k} `{s}`: expected a positive number (usage: side_by_side [RPM] [STEPS] [REPEATS])"
            )),
        },
    }
}

fn run() -> Result<Value, String> {
    let rpm = arg(1, 2000.0)?;
    let steps = arg(2, 360.0)? as usize;
    let repeats = (arg(3, 20.0)? as usize).max(1);
    let mut p = ExpanderParams::default();
    p.operation.speed_rpm = rpm;
    p.operation.filling_deg = None;
    p.operation.steps_per_revolution = steps;
    p.validate().map_err(|e| e.to_string())?;
    let mut bodies = Vec::new();
    let mut phi = Vec::new();
    let mut brake = Vec::new();
    let mut reactions: Vec<Vec<Value>> = vec![Vec::new(); COMPARED.len()];
    let mut columns: Option<Vec<usize>> = None;
    let info = run_revolution_observed(
        &p,
        |names, rec, model, state| {
            if bodies.is_empty() {
                for (id, body) in model.body_ids().zip(model.bodies()) {
                    let q = state.rot_wb(id)?;
                    bodies.push(json!({
                        "name": body.name,
                        "position_m": vec3(&state.position_w(id)?),
                        "quaternion_wxyz": [q.w, q.i, q.j, q.k],
                        "velocity_mps": vec3(&state.velocity_w(id)?),
                        "angular_velocity_rad_s": vec3(&state.angular_velocity_w(id)?),
                    }));
                }
            }
            let index = columns.get_or_insert_with(|| {
                COMPARED
                    .iter()
                    .map(|c| names.iter().position(|n| n == c).unwrap_or(usize::MAX))
                    .collect()
            });
            phi.push(rec.phi_rad);
            brake.push(rec.brake_torque_nm);
            for (out, &k) in reactions.iter_mut().zip(index.iter()) {
                if let Some(j) = rec.joints.get(k) {
                    out.push(vec3(&j.force_on_i_w_n));
                }
            }
            Ok(())
        },
        |_, _| {},
    )
    .map_err(|e| e.to_string())?;
    if reactions.iter().any(|r| r.len() != phi.len()) {
        return Err(format!("a joint of {COMPARED:?} is not in the model"));
    }
    let mut wall = Vec::with_capacity(repeats);
    let mut cpu = Vec::with_capacity(repeats);
    for _ in 0..repeats {
        let (t, c) = (Instant::now(), thread_time());
        let rev = expander::run_revolution(&p, |_, _| {}).map_err(|e| e.to_string())?;
        wall.push(t.elapsed().as_secs_f64());
        if let (Some(c0), Some(c1)) = (c, thread_time()) {
            cpu.push(c1 - c0);
        }
        std::hint::black_box(rev.steps.len());
    }
    let cpu = if cpu.len() == repeats {
        Some(median(cpu))
    } else {
        None
    };
    let joints: serde_json::Map<String, Value> = COMPARED
        .iter()
        .zip(reactions)
        .map(|(n, r)| (n.to_string(), json!({ "force_on_i_w_n": r })))
        .collect();
    Ok(json!({
        "rpm": rpm,
        "omega_rad_s": p.omega_rad_s(),
        "steps": steps,
        "repeats": repeats,
        "revolution_s_median": median(wall),
        "revolution_cpu_s_median": cpu,
        "work_balance_error": info.work_balance_error(),
        "bodies": bodies,
        "phi_rad": phi,
        "brake_torque_nm": brake,
        "joints": joints,
    }))
}

fn main() {
    match run() {
        Ok(v) => println!("{v}"),
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(1);
        }
    }
}
