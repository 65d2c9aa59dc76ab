//! The free-running expander: the shaft is not held at constant speed but
//! loaded by a brake law, with a flywheel, and driven by the steam. Forward
//! dynamics from a start speed over a number of revolutions.

use crate::model::{brake_torque_nm, build_expander, shaft_angle, ShaftDrive};
use crate::params::{ExpanderParams, FreeRunningIntegrator};
use crate::ExpanderError;
use multibody::analysis::{
    assemble, project_velocities, simulate, AssemblyOptions, ErrorControl, ForwardOptions,
    Integrator, InverseDynamicsOptions, NewtonMethod,
};
use multibody::{State, Workspace};
use std::f64::consts::TAU;

/// One output sample.
#[derive(Debug, Clone, Copy)]
pub struct SpeedSample {
    /// Time [s].
    pub time_s: f64,
    /// Unwrapped shaft angle [rad].
    pub phi_rad: f64,
    /// Shaft speed [rad/s].
    pub omega_rad_s: f64,
    /// Torque ON the shaft BY the brake [N m].
    pub brake_torque_nm: f64,
}

/// Mean speed and ripple of one revolution.
#[derive(Debug, Clone, Copy, serde::Serialize)]
pub struct RevolutionSpeed {
    /// Revolution number (1-based).
    pub revolution: usize,
    /// 2 pi over the revolution's duration, in rpm.
    pub mean_speed_rpm: f64,
    /// (max - min) / mean of the speed over the revolution.
    pub ripple: f64,
}

/// The result of a free run.
#[derive(Debug, Clone)]
pub struct FreeRun {
    /// The parameters used.
    pub params: ExpanderParams,
    /// Samples at 1 deg of the start speed (about one per degree).
    pub samples: Vec<SpeedSample>,
    /// Per completed revolution.
    pub revolutions: Vec<RevolutionSpeed>,
    /// Accepted integration steps.
    pub steps: usize,
    /// Energy balance error: max |KE + PE - W_applied - (KE + PE)_start| over
    /// each chunk of 360 outputs [J] (integration error only).
    pub energy_balance_error_j: f64,
}

/// Runs the free-running machine with `params.operation.filling_deg` and
/// `params.free_running`. `progress(done, total)` reports revolutions.
pub fn run_free(
    params: &ExpanderParams,
    mut progress: impl FnMut(usize, usize),
) -> Result<FreeRun, ExpanderError> {
    params.validate()?;
    let fr = &params.free_running;
    let omega0 = fr.start_speed_rpm * TAU / 60.0;
    // Consistent start velocities from the constant-speed model (same bodies and joints).
    let driven = build_expander(params, ShaftDrive::ConstantSpeed { omega: omega0 })?;
    let mut start = State::initial(&driven.model);
    let mut ws = Workspace::new(&driven.model)?;
    assemble(
        &driven.model,
        &mut start,
        &mut ws,
        &AssemblyOptions::default(),
    )
    .map_err(ExpanderError::Assembly)?;
    project_velocities(
        &driven.model,
        &mut start,
        &mut ws,
        &InverseDynamicsOptions::default(),
    )?;
    let ex = build_expander(
        params,
        ShaftDrive::Free {
            flywheel_inertia_kgm2: fr.flywheel_inertia_kgm2,
            brake: fr.brake,
        },
    )?;
    let m = &ex.model;
    let mut state = start.rebind(m)?;
    state.time = 0.0;
    let mut ws = Workspace::new(m)?;
    let dt = TAU / omega0 / 360.0;
    // Output times: one per degree at the start speed, over a generous duration;
    // the run stops once the revolutions are complete.
    let total = fr.revolutions;
    let integrator = match fr.integrator {
        FreeRunningIntegrator::DormandPrince => Integrator::DormandPrince {
            rtol: fr.rtol,
            atol_length: fr.rtol * 1e-3,
            atol_angle: fr.rtol * 1e-3,
            initial_step: dt / 10.0,
            min_step: 1e-13,
        },
        FreeRunningIntegrator::GeneralizedAlpha => Integrator::GeneralizedAlpha {
            spectral_radius: 0.8,
            step: dt / 10.0,
            error_control: Some(ErrorControl {
                rtol: fr.rtol,
                atol_length: fr.rtol * 1e-3,
                atol_angle: fr.rtol * 1e-3,
                min_step: 1e-13,
            }),
            newton: NewtonMethod::Modified,
        },
    };
    let opts = ForwardOptions {
        integrator,
        max_step: dt,
        ..Default::default()
    };
    let mut samples = Vec::new();
    let mut phi_unwrapped = 0.0;
    let mut last_raw = shaft_angle(&state, ex.shaft);
    let mut worst = 0.0f64;
    let mut t = 0.0;
    let mut steps = 0;
    let chunk = 360;
    while phi_unwrapped < TAU * total as f64 {
        // Works restart at each call: the balance is taken from the chunk's start.
        let b0 = state.kinetic_energy(m) + state.gravity_potential_energy(m);
        let times: Vec<f64> = (1..=chunk).map(|k| t + k as f64 * dt).collect();
        let report = simulate(m, &mut state, &mut ws, &opts, &times, |sol, e| {
            let s = sol.state();
            let raw = shaft_angle(s, ex.shaft);
            phi_unwrapped += multibody::math::wrap_angle(raw - last_raw);
            last_raw = raw;
            let k = ex.shaft.index();
            let w = (s.rot_wb[k] * s.angular_velocity_b[k]).z;
            samples.push(SpeedSample {
                time_s: s.time,
                phi_rad: phi_unwrapped,
                omega_rad_s: w,
                brake_torque_nm: brake_torque_nm(&fr.brake, w),
            });
            worst = worst.max((e.balance() - b0).abs());
        })?;
        steps += report.steps;
        t = state.time;
        progress(((phi_unwrapped / TAU) as usize).min(total), total);
        if t > 1e3 {
            break;
        }
        if samples.last().is_some_and(|s| s.omega_rad_s <= 0.0) {
            return Err(ExpanderError::Output(
                "the shaft stopped: the brake is stronger than the steam".into(),
            ));
        }
    }
    let revolutions = per_revolution(&samples, total);
    Ok(FreeRun {
        params: params.clone(),
        samples,
        revolutions,
        steps,
        energy_balance_error_j: worst,
    })
}

/// Mean speed (2 pi over the duration) and ripple of each completed revolution,
/// with crossing times interpolated linearly between samples.
pub fn per_revolution(samples: &[SpeedSample], count: usize) -> Vec<RevolutionSpeed> {
    let mut out = Vec::new();
    let mut start_t = 0.0;
    let mut k0 = 0;
    for rev in 1..=count {
        let target = TAU * rev as f64;
        let Some(k) = samples.iter().position(|s| s.phi_rad >= target) else {
            break;
        };
        let t_end = if k == 0 {
            samples[0].time_s
        } else {
            let (a, b) = (&samples[k - 1], &samples[k]);
            a.time_s + (b.time_s - a.time_s) * (target - a.phi_rad) / (b.phi_rad - a.phi_rad)
        };
        let w = samples[k0..=k].iter().map(|s| s.omega_rad_s);
        let (lo, hi) = w.fold((f64::MAX, f64::MIN), |(lo, hi), x| (lo.min(x), hi.max(x)));
        let mean = TAU / (t_end - start_t);
        out.push(RevolutionSpeed {
            revolution: rev,
            mean_speed_rpm: mean * 60.0 / TAU,
            ripple: (hi - lo) / mean,
        });
        start_t = t_end;
        k0 = k;
    }
    out
}
