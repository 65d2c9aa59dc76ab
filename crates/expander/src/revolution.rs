//! One shaft revolution at constant speed: inverse dynamics at every step, and
//! the quantities the paper asks for, in the spec's sign conventions.

use crate::model::{build_expander, shaft_angle, Expander, ShaftDrive};
use crate::params::ExpanderParams;
use crate::ExpanderError;
use multibody::analysis::{
    assemble, inverse_dynamics, inverse_dynamics_step, project_velocities, AssemblyOptions,
    InverseDynamicsOptions, Solution,
};
use multibody::output::Frame;
use multibody::{MultibodyError, State, Vec3, Workspace};
use std::f64::consts::TAU;

/// One joint's reaction and relative motion at one step (ground frame N).
#[derive(Debug, Clone, Copy)]
pub struct JointSample {
    /// Force ON body i BY body j [N].
    pub force_on_i_n: Vec3,
    /// Torque ON body i BY body j about the joint point of i [N m].
    pub torque_on_i_nm: Vec3,
    /// Slip velocity of body i relative to body j at the joint point [m/s].
    pub slip_velocity_mps: Vec3,
    /// Angular velocity of body i relative to body j [rad/s].
    pub relative_angular_velocity_rad_s: Vec3,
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
    /// Force ON the shaft BY the ground at O [N].
    pub shaft_bearing_force_n: Vec3,
    /// Moment ON the shaft BY the ground bearing about O (brake excluded) [N m].
    pub shaft_bearing_moment_nm: Vec3,
    /// Force ON the plate BY the shaft at O [N].
    pub plate_bearing_force_n: Vec3,
    /// Moment ON the plate BY the shaft about O [N m].
    pub plate_bearing_moment_nm: Vec3,
    /// Every joint, in model order.
    pub joints: Vec<JointSample>,
    /// Kinetic energy [J].
    pub kinetic_energy_j: f64,
    /// Newton corrections used at this step.
    pub newton_iterations: usize,
}

/// The result of one revolution.
#[derive(Debug, Clone)]
pub struct Revolution {
    /// The parameters used.
    pub params: ExpanderParams,
    /// Joint names, model order (matches `StepRecord::joints`).
    pub joint_names: Vec<String>,
    /// One record per step, phi = 0 first; `steps_per_revolution` records.
    pub steps: Vec<StepRecord>,
    /// Steam work on all pistons over the revolution, closed form [J].
    pub steam_work_j: f64,
    /// Work of the brake torque over the revolution, sum of T_zz dphi [J].
    pub brake_work_j: f64,
}

impl Revolution {
    /// Relative work balance error |W_steam + W_brake| / max(|W_steam|, 1 J).
    pub fn work_balance_error(&self) -> f64 {
        (self.steam_work_j + self.brake_work_j).abs() / self.steam_work_j.abs().max(1.0)
    }
}

fn record(
    ex: &Expander,
    phi: f64,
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
        time_s: state.time,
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
        shaft_bearing_force_n: Vec3::zeros(),
        shaft_bearing_moment_nm: Vec3::zeros(),
        plate_bearing_force_n: Vec3::zeros(),
        plate_bearing_moment_nm: Vec3::zeros(),
        joints: Vec::with_capacity(m.joints().len()),
        kinetic_energy_j: state.kinetic_energy(m),
        newton_iterations,
    };
    for (i, &c) in ex.cylinders.iter().enumerate() {
        let f = sol.joint_reaction(c, Frame::World)?.force_on_i;
        rec.lateral_radial_n.push(f.dot(&g.radial_direction(i)));
        rec.lateral_tangential_n
            .push(f.dot(&g.tangential_direction(i)));
    }
    let sb = sol.joint_reaction(ex.shaft_bearing, Frame::World)?;
    rec.shaft_bearing_force_n = sb.force_on_i;
    rec.shaft_bearing_moment_nm = sb.torque_on_i;
    let pb = sol.joint_reaction(ex.plate_bearing, Frame::World)?;
    rec.plate_bearing_force_n = pb.force_on_i;
    rec.plate_bearing_moment_nm = pb.torque_on_i;
    for id in m.joint_ids() {
        let r = sol.joint_reaction(id, Frame::World)?;
        let rel = sol.relative_motion(id)?;
        rec.joints.push(JointSample {
            force_on_i_n: r.force_on_i,
            torque_on_i_nm: r.torque_on_i,
            slip_velocity_mps: rel.velocity_w,
            relative_angular_velocity_rad_s: rel.angular_velocity_w,
        });
    }
    Ok(rec)
}

/// Runs one revolution at the speed and filling of `params.operation` (at zero
/// speed, a quasi-static sweep of the shaft angle),
/// `steps_per_revolution` steps from phi = 0. `progress(done, total)` is called
/// after every step.
pub fn run_revolution(
    params: &ExpanderParams,
    mut progress: impl FnMut(usize, usize),
) -> Result<Revolution, ExpanderError> {
    let omega = params.omega_rad_s();
    // At zero speed the revolution is a quasi-static sweep (time variable = angle).
    let (drive, time_per_rad) = if omega > 0.0 {
        (ShaftDrive::ConstantSpeed { omega }, 1.0 / omega)
    } else {
        (ShaftDrive::QuasiStatic, 1.0)
    };
    let ex = build_expander(params, drive)?;
    let m = &ex.model;
    let steps = params.operation.steps_per_revolution;
    let mut state = State::initial(m);
    let mut ws = Workspace::new(m)?;
    let opts = AssemblyOptions::default();
    let rep = assemble(m, &mut state, &mut ws, &opts).map_err(ExpanderError::Assembly)?;
    let id_opts = InverseDynamicsOptions::default();
    project_velocities(m, &mut state, &mut ws, &id_opts)?;
    let sol = inverse_dynamics(m, &mut state, &mut ws, &id_opts)?;
    let mut records = Vec::with_capacity(steps);
    records.push(record(&ex, 0.0, &sol, rep.iterations)?);
    progress(1, steps);
    for k in 1..steps {
        let phi = TAU * k as f64 / steps as f64;
        let sol = inverse_dynamics_step(m, &mut state, &mut ws, phi * time_per_rad, &opts)?;
        let iterations = sol.assembly().map_or(0, |a| a.iterations);
        records.push(record(&ex, phi, &sol, iterations)?);
        progress(k + 1, steps);
    }
    let dphi = TAU / steps as f64;
    let brake_work_j = records.iter().map(|r| r.brake_torque_nm * dphi).sum();
    Ok(Revolution {
        params: params.clone(),
        joint_names: m.joints().iter().map(|j| j.name.clone()).collect(),
        steps: records,
        steam_work_j: ex.steam.total_work_per_revolution_j(),
        brake_work_j,
    })
}
