//! The free-running expander: the shaft is not held at constant speed but
//! loaded by a brake law, with a flywheel, and driven by the steam. Forward
//! dynamics from a start speed over a number of revolutions.
//!
//! The shaft angle is followed through every integration step (each turns
//! the shaft by about a degree at most), so it never runs backwards whatever
//! the speed does; samples are taken by shaft angle, at the first step on or
//! after each whole degree. A revolution's mean speed is 2 pi over its
//! duration (crossing times interpolated between steps), its ripple
//! (max - min) / mean of the speed over every step of the revolution.

use crate::error::{short_number, ExpanderError};
use crate::model::{build_expander, shaft_angle, ShaftDrive};
use crate::params::{ExpanderParams, FreeRunningIntegrator};
use crate::revolution::StepRecord;
use multibody::analysis::LengthTolerance;
use multibody::analysis::{
    inverse_dynamics_over_time, simulate, ErrorControl, ForwardOptions, Integrator,
    InverseOverTimeOptions, NewtonMethod,
};
use multibody::math::wrap_angle;
use multibody::{Model, MultibodyError, State, Workspace};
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
    /// (max - min) / mean of the speed over every integration step of the revolution.
    pub ripple: f64,
}

/// The result of a free run.
#[derive(Debug, Clone)]
pub struct FreeRun {
    /// The parameters used.
    pub params: ExpanderParams,
    /// The samples (one per degree of shaft angle) of the last
    /// [`KEPT_REVOLUTIONS`] revolutions (every sample went to `on_sample`).
    pub last_samples: Vec<SpeedSample>,
    /// Per completed revolution.
    pub revolutions: Vec<RevolutionSpeed>,
    /// Accepted integration steps.
    pub steps: usize,
    /// Energy balance error: max |KE + PE - W_applied - (KE + PE)_start| over
    /// the run [J] (integration error only).
    pub energy_balance_error_j: f64,
}

/// How many revolutions' samples [`FreeRun::last_samples`] keeps.
pub const KEPT_REVOLUTIONS: usize = 8;

/// The longest first chunk of a run [s], before the shaft's acceleration
/// is known: a tenth of a degree at 2000 rpm takes 8.3e-6 s, at 1e-4 rpm
/// 170 s.
const FIRST_CHUNK_S: f64 = 1e-3;

/// The shaft is taken as stalled once its speed is at most this fraction of
/// the highest speed of the run (or not positive).
pub const STALL_FRACTION: f64 = 1e-3;

/// Running per-revolution statistics.
struct Tracker {
    total: usize,
    phi: f64,
    last_raw: f64,
    last: SpeedSample,
    next_sample_deg: f64,
    rev_start_t: f64,
    lo: f64,
    hi: f64,
    highest: f64,
    revolutions: Vec<RevolutionSpeed>,
    kept: Vec<SpeedSample>,
    pending: Vec<SpeedSample>,
    stalled: Option<SpeedSample>,
}

impl Tracker {
    /// Takes one state: follows the angle, samples, closes revolutions.
    fn step(&mut self, s: SpeedSample, raw: f64) {
        let s = SpeedSample {
            phi_rad: self.phi + wrap_angle(raw - self.last_raw),
            ..s
        };
        self.last_raw = raw;
        self.phi = s.phi_rad;
        self.highest = self.highest.max(s.omega_rad_s);
        // Negated so that a NaN speed counts as a stall.
        #[allow(clippy::neg_cmp_op_on_partial_ord)]
        let slow = !(s.omega_rad_s > STALL_FRACTION * self.highest);
        if self.stalled.is_none() && slow {
            self.stalled = Some(s);
        }
        if self.revolutions.len() == self.total {
            return; // past the end of the run
        }
        let target = TAU * (self.revolutions.len() + 1) as f64;
        if s.phi_rad >= target {
            let a = self.last;
            let t_end =
                a.time_s + (s.time_s - a.time_s) * (target - a.phi_rad) / (s.phi_rad - a.phi_rad);
            let mean = TAU / (t_end - self.rev_start_t);
            self.revolutions.push(RevolutionSpeed {
                revolution: self.revolutions.len() + 1,
                mean_speed_rpm: mean * 60.0 / TAU,
                ripple: (self.hi - self.lo) / mean,
            });
            self.rev_start_t = t_end;
            (self.lo, self.hi) = (f64::MAX, f64::MIN);
        }
        self.lo = self.lo.min(s.omega_rad_s);
        self.hi = self.hi.max(s.omega_rad_s);
        if s.phi_rad.to_degrees() >= self.next_sample_deg && self.revolutions.len() < self.total {
            self.pending.push(s);
            if self.revolutions.len() + KEPT_REVOLUTIONS >= self.total {
                self.kept.push(s);
            }
            self.next_sample_deg = s.phi_rad.to_degrees().floor() + 1.0;
        }
        self.last = s;
    }
}

/// The start of a free run: the state of the constant-speed model (same
/// bodies and joints) assembled at angle 0 and time 0, turning at
/// `omega0_rad_s`, so that the free model starts with consistent
/// velocities. Rebind it to the free model before stepping.
pub fn start_state(params: &ExpanderParams, omega0_rad_s: f64) -> Result<State, ExpanderError> {
    let driven = build_expander(
        params,
        ShaftDrive::ConstantSpeed {
            omega: omega0_rad_s,
        },
    )?;
    let mut state = State::initial(&driven.model);
    let mut ws = Workspace::new(&driven.model)?;
    inverse_dynamics_over_time(
        &driven.model,
        &mut state,
        &mut ws,
        &InverseOverTimeOptions::default(),
        &[0.0],
        |_| Ok(()),
    )
    .map_err(crate::revolution::first_time_error)?;
    Ok(state)
}

/// What a free run hands out at each sample besides its row (for an
/// animation): the sample, the free model, its state and the step's record
/// (joint reactions, pressures, lateral forces; the brake's torque that of
/// the sample).
pub type StateObserver<'a> =
    &'a mut dyn FnMut(&SpeedSample, &Model, &State, &StepRecord) -> Result<(), ExpanderError>;

/// Runs the free-running machine with `params.operation.filling_deg` and
/// `params.free_running`. Every sample goes to `on_sample` as it is taken;
/// `progress(done, total)` reports whole degrees turned, after every few
/// degrees. A stall (the speed falls to [`STALL_FRACTION`] of its highest or
/// below) is an error.
pub fn run_free(
    params: &ExpanderParams,
    on_sample: impl FnMut(&SpeedSample) -> Result<(), ExpanderError>,
    progress: impl FnMut(usize, usize),
) -> Result<FreeRun, ExpanderError> {
    run_free_observed(params, on_sample, None, progress)
}

/// [`run_free`], with `observer` (if any) given every sample with the state
/// it was taken at, in the order of the samples, as the run takes it (the
/// rows go to `on_sample` after every chunk of integration). The first
/// sample's reactions are those solved at the start of the integration.
/// The observer does not change the run: the same steps, the same rows.
pub fn run_free_observed(
    params: &ExpanderParams,
    mut on_sample: impl FnMut(&SpeedSample) -> Result<(), ExpanderError>,
    mut observer: Option<StateObserver<'_>>,
    mut progress: impl FnMut(usize, usize),
) -> Result<FreeRun, ExpanderError> {
    params.validate()?;
    let fr = &params.free_running;
    let omega0 = fr.start_speed_rpm * TAU / 60.0;
    let state = start_state(params, omega0)?;
    let ex = build_expander(
        params,
        ShaftDrive::Free {
            flywheel_inertia_kgm2: fr.flywheel_inertia_kgm2,
            brake: fr.brake,
        },
    )?;
    let m = &ex.model;
    let mut state = state.rebind(m)?;
    state.time = 0.0;
    let mut ws = Workspace::new(m)?;
    let shaft = ex.shaft.index();
    let sample = |s: &State| {
        let w = (s.rot_wb[shaft] * s.angular_velocity_b[shaft]).z;
        SpeedSample {
            time_s: s.time,
            phi_rad: 0.0,
            omega_rad_s: w,
            brake_torque_nm: fr.brake.torque_nm(w),
        }
    };
    let total = fr.revolutions;
    let first = sample(&state);
    let mut tr = Tracker {
        total,
        phi: 0.0,
        last_raw: shaft_angle(&state, ex.shaft),
        last: first,
        next_sample_deg: 0.0,
        rev_start_t: 0.0,
        lo: f64::MAX,
        hi: f64::MIN,
        highest: omega0,
        revolutions: Vec::new(),
        kept: Vec::new(),
        pending: Vec::new(),
        stalled: None,
    };
    tr.step(first, tr.last_raw);
    // The first sample's, handed to the observer at the start of the
    // integration (where its reactions are solved).
    let mut first_pending = tr.pending.first().copied().filter(|_| observer.is_some());
    tr.pending.drain(..).try_for_each(|s| on_sample(&s))?;
    // The observer's error that stopped the integration.
    let mut stopped: Option<ExpanderError> = None;
    let (mut steps, mut drift, mut worst) = (0, 0.0f64, 0.0f64);
    // The first tenth of a degree finds the acceleration.
    let mut accel = 0.0f64;
    let mut span = 0.1f64.to_radians();
    while tr.revolutions.len() < total {
        // Ten degrees ahead at the present speed and acceleration (a bound of
        // the time if it slows down), steps of at most half a degree.
        let w = tr.last.omega_rad_s.max(0.0);
        let a = accel.abs();
        let mut dt = if a * span > 1e-12 * w * w {
            (2.0 * span) / (w + (w * w + 2.0 * a * span).sqrt())
        } else {
            span / w
        };
        if steps == 0 {
            // The acceleration is not known yet: near rest the turn-time
            // bound is hours, in which the steam would spin the shaft
            // through thousands of revolutions in one chunk.
            dt = dt.min(FIRST_CHUNK_S);
        }
        let integrator = match fr.integrator {
            FreeRunningIntegrator::DormandPrince => Integrator::DormandPrince {
                rtol: fr.rtol,
                atol_length: LengthTolerance::Relative(fr.rtol * 1e-3),
                atol_angle: fr.rtol * 1e-3,
                initial_step: dt / 20.0,
                min_step: 1e-13,
            },
            FreeRunningIntegrator::GeneralizedAlpha => Integrator::GeneralizedAlpha {
                spectral_radius: 0.8,
                step: dt / 20.0,
                error_control: Some(ErrorControl {
                    rtol: fr.rtol,
                    atol_length: LengthTolerance::Relative(fr.rtol * 1e-3),
                    atol_angle: fr.rtol * 1e-3,
                    min_step: 1e-13,
                }),
                newton: NewtonMethod::Modified,
            },
        };
        let opts = ForwardOptions {
            integrator,
            max_step: dt / 20.0,
            record_internal_steps: true,
            ..Default::default()
        };
        let b0 = state.kinetic_energy(m) + state.gravity_potential_energy(m);
        let mut chunk_drift = 0.0;
        let t_end = state.time + dt;
        // With an observer, the first chunk also outputs its start (the
        // output times do not change the steps).
        let start = [state.time, t_end];
        let times: &[f64] = if first_pending.is_some() {
            &start
        } else {
            &start[1..]
        };
        let mut observe = |smp: &SpeedSample, sol: &multibody::analysis::Solution| {
            let Some(obs) = observer.as_mut() else {
                return Ok(());
            };
            let result = crate::revolution::record(&ex, smp.phi_rad, smp.time_s, sol, 0)
                .map_err(ExpanderError::from)
                .and_then(|mut rec| {
                    rec.brake_torque_nm = smp.brake_torque_nm;
                    obs(smp, m, sol.state(), &rec)
                });
            result.map_err(|e| {
                let why = e.to_string();
                stopped = Some(e);
                MultibodyError::Stopped(why.into())
            })
        };
        let report = simulate(m, &mut state, &mut ws, &opts, times, |sol, e| {
            if let Some(smp) = first_pending.take() {
                return observe(&smp, sol);
            }
            let s = sol.state();
            let before = tr.pending.len();
            tr.step(sample(s), shaft_angle(s, ex.shaft));
            chunk_drift = e.balance() - b0;
            worst = worst.max((drift + chunk_drift).abs());
            match tr.pending.get(before) {
                Some(&smp) => observe(&smp, sol),
                None => Ok(()),
            }
        });
        if let Some(e) = stopped.take() {
            return Err(e);
        }
        let report = report?;
        drift += chunk_drift;
        steps += report.steps;
        accel = ex
            .shaft
            .moving()
            .map_or(0.0, |k| state.angular_acceleration_b[k].z);
        span = 10f64.to_radians();
        tr.pending.drain(..).try_for_each(|s| on_sample(&s))?;
        if let Some(s) = tr.stalled {
            return Err(ExpanderError::Output(format!(
                "free_running: the shaft stalled at t = {} s, after {} of {total} revolutions \
                 (speed {} rpm, at most {STALL_FRACTION} of its highest, {} rpm): the brake \
                 ({}) is stronger than the steam",
                short_number(s.time_s, 6),
                tr.revolutions.len(),
                short_number(s.omega_rad_s * 60.0 / TAU, 6),
                short_number(tr.highest * 60.0 / TAU, 6),
                fr.brake
            )));
        }
        progress(
            ((tr.phi.to_degrees()) as usize).min(360 * total),
            360 * total,
        );
    }
    Ok(FreeRun {
        params: params.clone(),
        last_samples: tr.kept,
        revolutions: tr.revolutions,
        steps,
        energy_balance_error_j: worst,
    })
}
