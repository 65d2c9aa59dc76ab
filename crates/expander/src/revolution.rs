//! One shaft revolution at constant speed: inverse dynamics at every step, and
//! the quantities the paper asks for, in the spec's sign conventions.

use crate::error::ExpanderError;
use crate::model::{build_expander, shaft_angle, Expander, ShaftDrive};
use crate::params::ExpanderParams;
use multibody::analysis::{
    inverse_dynamics_over_time, InverseOverTimeOptions, OutputTimes, Solution,
};
use multibody::error::MultibodyError;
use multibody::{Model, State, Vec3, Workspace};
use std::f64::consts::TAU;

/// One joint's reaction and relative motion at one step (world frame w, the ground's).
#[derive(Debug, Clone, Copy)]
pub struct JointSample {
    /// Force ON body i BY body j [N].
    pub force_on_i_w_n: Vec3,
    /// Torque ON body i BY body j about the joint point of i [N m].
    pub torque_on_i_w_nm: Vec3,
    /// Slip velocity of body i relative to body j at the joint point [m/s].
    pub slip_velocity_w_mps: Vec3,
    /// Angular velocity of body i relative to body j [rad/s].
    pub relative_angular_velocity_w_rad_s: Vec3,
    /// The joint's axis, the z axis of its second marker (unit; for the
    /// gear, the plate's reference marker's).
    pub axis_w: Vec3,
}

/// Everything recorded at one step.
#[derive(Debug, Clone)]
pub struct StepRecord {
    /// Shaft angle [rad] (0 at piston 1's top dead centre).
    pub phi_rad: f64,
    /// Time [s].
    pub time_s: f64,
    /// Cylinder pressures [Pa].
    pub pressure_pa: Vec<f64>,
    /// Piston ball-centre heights above O [m].
    pub piston_z_m: Vec<f64>,
    /// Piston velocities along z [m/s].
    pub piston_vz_mps: Vec<f64>,
    /// Piston accelerations along z [m/s^2].
    pub piston_az_mps2: Vec<f64>,
    /// Lateral force ON piston BY cylinder, radial (outward) [N].
    pub lateral_radial_n: Vec<f64>,
    /// Lateral force ON piston BY cylinder, tangential (toward increasing theta) [N].
    pub lateral_tangential_n: Vec<f64>,
    /// Torque ON the shaft BY the brake about +z [N m].
    pub brake_torque_nm: f64,
    /// Tooth force ON the plate BY the crank-case gear at the pitch point [N].
    pub gear_tooth_force_n: f64,
    /// Every joint, in model order.
    pub joints: Vec<JointSample>,
    /// Kinetic energy [J].
    pub kinetic_energy_j: f64,
    /// Newton corrections used at this step.
    pub newton_iterations: usize,
}

impl StepRecord {
    /// The shaft bearing (the first joint): ON the shaft BY the ground at O,
    /// the moment without the brake's z torque.
    pub fn shaft_bearing(&self) -> &JointSample {
        &self.joints[0]
    }
    /// The plate bearing (the second joint): ON the plate BY the shaft at O.
    pub fn plate_bearing(&self) -> &JointSample {
        &self.joints[1]
    }
}

/// What a run of one revolution gives besides its step records.
#[derive(Debug, Clone)]
pub struct RevolutionInfo {
    /// The parameters used.
    pub params: ExpanderParams,
    /// Joint names, model order (matches `StepRecord::joints`).
    pub joint_names: Vec<String>,
    /// Steam work on all pistons over the revolution, closed form [J].
    pub steam_work_j: f64,
    /// Work of the brake torque over the revolution, sum of T_zz dphi [J].
    pub brake_work_j: f64,
    /// Energy dissipated by the model's friction elements over the
    /// revolution, sum of P dt [J] (0 without friction, and in a
    /// quasi-static sweep, where no time passes).
    pub friction_loss_j: f64,
    /// Largest kinetic energy over the revolution [J]: the scale of the work
    /// balance when there is no steam.
    pub max_kinetic_energy_j: f64,
}

impl RevolutionInfo {
    /// Relative work balance error |W_steam + W_brake - W_friction| /
    /// max(|W_steam|, max KE): relative to the steam work, or without steam
    /// to the machine's kinetic energy (a ratio of energies, whatever the
    /// units); the bare error when both are 0 (a machine at rest without
    /// steam).
    pub fn work_balance_error(&self) -> f64 {
        let scale = self.steam_work_j.abs().max(self.max_kinetic_energy_j);
        let error = (self.steam_work_j + self.brake_work_j - self.friction_loss_j).abs();
        if scale > 0.0 {
            error / scale
        } else {
            error
        }
    }
}

/// One revolution held in memory (for tests and small runs; the command
/// streams its records with [`run_revolution_with`]). The fields of its
/// [`RevolutionInfo`] are reached through it (`rev.joint_names`).
#[derive(Debug, Clone)]
pub struct Revolution {
    /// What the run gives besides its records.
    pub info: RevolutionInfo,
    /// One record per step, phi = 0 first; `steps_per_revolution` records.
    pub steps: Vec<StepRecord>,
}

impl std::ops::Deref for Revolution {
    type Target = RevolutionInfo;
    fn deref(&self) -> &RevolutionInfo {
        &self.info
    }
}

pub(crate) fn record(
    ex: &Expander,
    phi: f64,
    time_s: f64,
    sol: &Solution,
    newton_iterations: usize,
) -> Result<StepRecord, MultibodyError> {
    let m = &ex.model;
    let g = &ex.geometry;
    let state = sol.state();
    let at = |p: multibody::BodyId| p.index();
    let phi_state = shaft_angle(state, ex.shaft);
    let n = ex.pistons.len();
    let mut rec = StepRecord {
        phi_rad: phi,
        time_s,
        pressure_pa: (0..n)
            .map(|i| ex.steam.cylinder_pressure_pa(phi_state, i))
            .collect(),
        piston_z_m: ex
            .pistons
            .iter()
            .map(|&p| state.position_w[at(p)].z)
            .collect(),
        piston_vz_mps: ex
            .pistons
            .iter()
            .map(|&p| state.velocity_w[at(p)].z)
            .collect(),
        piston_az_mps2: ex
            .pistons
            .iter()
            .map(|&p| state.acceleration_w[at(p)].z)
            .collect(),
        lateral_radial_n: Vec::with_capacity(n),
        lateral_tangential_n: Vec::with_capacity(n),
        brake_torque_nm: match ex.brake {
            Some(d) => sol.driver_effort(d)?,
            None => 0.0,
        },
        gear_tooth_force_n: sol.gear_tooth_force(ex.gear)?,
        joints: Vec::with_capacity(m.joints().len()),
        kinetic_energy_j: state.kinetic_energy(m),
        newton_iterations,
    };
    // One evaluation of each joint's frames for its reaction, motion and
    // axis; the cylinders' lateral forces are read from their joints' records.
    for id in m.joint_ids() {
        let o = sol.joint_outputs(id)?;
        rec.joints.push(JointSample {
            force_on_i_w_n: o.reaction.force_on_i,
            torque_on_i_w_nm: o.reaction.torque_on_i,
            slip_velocity_w_mps: o.motion.velocity_w,
            relative_angular_velocity_w_rad_s: o.motion.angular_velocity_w,
            axis_w: o.axis_j_w,
        });
    }
    for (i, &c) in ex.cylinders.iter().enumerate() {
        let f = rec.joints[c.index()].force_on_i_w_n;
        rec.lateral_radial_n.push(f.dot(&g.radial_direction(i)));
        rec.lateral_tangential_n
            .push(f.dot(&g.tangential_direction(i)));
    }
    Ok(rec)
}

/// How a revolution at `params`' speed holds the shaft, and the time per
/// radian of shaft angle: the brake driver at constant speed, or at zero
/// speed a quasi-static sweep (time variable = angle).
pub fn revolution_drive(params: &ExpanderParams) -> (ShaftDrive, f64) {
    let omega = params.omega_rad_s();
    if omega > 0.0 {
        (ShaftDrive::ConstantSpeed { omega }, 1.0 / omega)
    } else {
        (ShaftDrive::QuasiStatic, 1.0)
    }
}

/// Runs one revolution at the speed and filling of `params.operation` (at zero
/// speed, a quasi-static sweep of the shaft angle, whose records have
/// `time_s` = 0: no time passes), `steps_per_revolution` steps from phi = 0,
/// handing each step's record to `on_step(joint_names, record)` as it is
/// computed (nothing is kept; the joint names are in model order, as
/// `record.joints`). `progress(done, total)` is called after every step.
pub fn run_revolution_with(
    params: &ExpanderParams,
    mut on_step: impl FnMut(&[String], &StepRecord) -> Result<(), ExpanderError>,
    progress: impl FnMut(usize, usize),
) -> Result<RevolutionInfo, ExpanderError> {
    run_revolution_observed(params, |names, rec, _, _| on_step(names, rec), progress)
}

/// [`run_revolution_with`], handing `on_step` also the model and the state
/// each record was taken at (the bodies' poses of an animation).
pub fn run_revolution_observed(
    params: &ExpanderParams,
    mut on_step: impl FnMut(&[String], &StepRecord, &Model, &State) -> Result<(), ExpanderError>,
    progress: impl FnMut(usize, usize),
) -> Result<RevolutionInfo, ExpanderError> {
    let ex = build_expander(params, revolution_drive(params).0)?;
    let joint_names = joint_names(&ex);
    solve_revolution(
        params,
        &ex,
        |state, _, rec| on_step(&joint_names, rec, &ex.model, state),
        progress,
    )
}

/// The joint names of the model, in model order.
pub(crate) fn joint_names(ex: &Expander) -> Vec<String> {
    ex.model.joints().iter().map(|j| j.name.clone()).collect()
}

/// The times of a revolution's steps: step `k` at shaft angle
/// `2 pi k / steps`, `time_per_rad` seconds per radian.
struct RevolutionTimes {
    steps: usize,
    time_per_rad: f64,
}

impl RevolutionTimes {
    /// The shaft angle of step `k` [rad].
    fn phi(&self, k: usize) -> f64 {
        TAU * k as f64 / self.steps as f64
    }
}

impl OutputTimes for RevolutionTimes {
    fn count(&self) -> usize {
        self.steps
    }
    fn time(&self, k: usize) -> f64 {
        self.phi(k) * self.time_per_rad
    }
}

/// A failure of the first time of a constant-speed run: the assembly's (the
/// mechanism does not close at phi = 0), or the velocity projection's or
/// the inverse dynamics' after it (a solver error).
pub(crate) fn first_time_error(e: MultibodyError) -> ExpanderError {
    match e {
        MultibodyError::FrictionNotConverged { .. }
        | MultibodyError::NonFinite {
            what: "velocities" | "accelerations and multipliers",
            ..
        } => ExpanderError::Solver(e),
        e => ExpanderError::Assembly(e),
    }
}

/// The revolution of `ex` (built for `params` with [`revolution_drive`]):
/// each step's record handed to `each(state, workspace, record)` with the
/// state and workspace it was solved at (the workspace's solution is that
/// of the state, for analyses that reuse its factorisation).
pub(crate) fn solve_revolution(
    params: &ExpanderParams,
    ex: &Expander,
    mut each: impl FnMut(&State, &mut Workspace, &StepRecord) -> Result<(), ExpanderError>,
    mut progress: impl FnMut(usize, usize),
) -> Result<RevolutionInfo, ExpanderError> {
    let omega = params.omega_rad_s();
    let time_per_rad = revolution_drive(params).1;
    let m = &ex.model;
    let steps = params.operation.steps_per_revolution;
    let times = RevolutionTimes {
        steps,
        time_per_rad,
    };
    let dphi = TAU / steps as f64;
    let dt = if omega > 0.0 { dphi / omega } else { 0.0 };
    let mut state = State::initial(m);
    let mut ws = Workspace::new(m)?;
    // The same order of additions as a sum over the records (from -0).
    let mut brake_work_j = -0.0;
    let mut friction_loss_j = -0.0;
    let mut max_kinetic_energy_j = 0.0f64;
    // Steps done, and the error of the output that stopped the run.
    let mut done = 0;
    let mut stopped = None;
    let run = inverse_dynamics_over_time(
        m,
        &mut state,
        &mut ws,
        &InverseOverTimeOptions::default(),
        &times,
        |s| {
            let k = s.index();
            let mut output = || -> Result<(), ExpanderError> {
                let sol = s.solution();
                let time_s = if omega > 0.0 { sol.time() } else { 0.0 };
                let rec = record(ex, times.phi(k), time_s, &sol, s.assembly().iterations)?;
                brake_work_j += rec.brake_torque_nm * dphi;
                friction_loss_j += sol.friction_power() * dt;
                max_kinetic_energy_j = if k == 0 {
                    rec.kinetic_energy_j
                } else {
                    max_kinetic_energy_j.max(rec.kinetic_energy_j)
                };
                let (_, state, ws) = s.parts();
                each(state, ws, &rec)
            };
            if let Err(e) = output() {
                let why = e.to_string();
                stopped = Some(e);
                return Err(MultibodyError::Stopped(why.into()));
            }
            done = k + 1;
            progress(done, steps);
            Ok(())
        },
    );
    if let Some(e) = stopped {
        return Err(e);
    }
    run.map_err(|source| match done {
        0 => first_time_error(source),
        k => ExpanderError::Step {
            phi_deg: times.phi(k).to_degrees(),
            step: k,
            steps,
            source: Box::new(source),
        },
    })?;
    Ok(RevolutionInfo {
        params: params.clone(),
        joint_names: joint_names(ex),
        steam_work_j: ex.steam.total_work_per_revolution_j(),
        brake_work_j,
        friction_loss_j,
        max_kinetic_energy_j,
    })
}

/// [`run_revolution_with`] keeping every record in memory.
pub fn run_revolution(
    params: &ExpanderParams,
    progress: impl FnMut(usize, usize),
) -> Result<Revolution, ExpanderError> {
    let mut steps = Vec::with_capacity(params.operation.steps_per_revolution);
    let info = run_revolution_with(
        params,
        |_, r| {
            steps.push(r.clone());
            Ok(())
        },
        progress,
    )?;
    Ok(Revolution { info, steps })
}

/// Euclidean norm and its derivative along `dv`: |v|' = v . dv / |v| (0 at v = 0,
/// the one-sided value of a norm's kink is not a derivative).
pub(crate) fn norm_and_rate(v: Vec3, dv: Vec3) -> (f64, f64) {
    let n = v.norm();
    let rate = if n > 0.0 { v.dot(&dv) / n } else { 0.0 };
    (n, rate)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::build_validated;

    /// A solve that fails says at which shaft angle (the validation keeps
    /// such masses out; built here past it).
    #[test]
    fn a_failed_solve_names_the_shaft_angle() {
        let mut p = ExpanderParams::default();
        p.bodies.piston.mass_kg = 1e15;
        p.operation.steps_per_revolution = 36;
        let ex = build_validated(&p, revolution_drive(&p).0).unwrap();
        let e = solve_revolution(&p, &ex, |_, _, _| Ok(()), |_, _| {})
            .unwrap_err()
            .to_string();
        assert!(e.contains("at shaft angle phi = "), "{e}");
        assert!(e.contains("piston") || e.contains("rod"), "{e}");
    }
}
