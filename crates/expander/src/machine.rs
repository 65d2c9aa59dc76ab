//! The free-running expander as a component advanced by its caller: the
//! forward dynamics of `expander free`, with the steam's pressures, the
//! filling and the load torque as inputs that the caller may change between
//! calls (piecewise constant in time), and the signals a drivetrain or
//! steam-cycle model needs as outputs. The co-simulation unit (FMU) and
//! `expander free --inputs` both drive it.
//!
//! A change of input rebuilds the mechanism with the new steam law and load
//! and carries the state over (same bodies and joints), so that the
//! integrator restarts at the discontinuity instead of stepping across it.

use crate::error::{short_number, ExpanderError};
use crate::model::{build_expander, shaft_angle, Expander, ShaftDrive};
use crate::params::{BrakeLaw, ExpanderParams, FreeRunningIntegrator};
use multibody::analysis::{
    simulate, ErrorControl, ForwardOptions, Integrator, LengthTolerance, NewtonMethod, Solution,
};
use multibody::math::wrap_angle;
use multibody::output::Frame;
use multibody::{State, Workspace};
use std::f64::consts::TAU;

/// What the caller sets between steps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MachineInputs {
    /// Admission (boiler-side) pressure [Pa], `steam.admission_pressure_pa`.
    pub admission_pressure_pa: f64,
    /// Back pressure under the pistons [Pa], `steam.back_pressure_pa`.
    pub back_pressure_pa: f64,
    /// Filling angle [deg], `operation.filling_deg`; 0 for no steam.
    pub filling_deg: f64,
    /// Torque the load takes from the shaft [N m]: it acts on the shaft as
    /// -load about +z (positive brakes the shaft, negative motors it).
    pub load_torque_nm: f64,
}

/// The names of the inputs (as the table columns and the FMU's variables), in
/// [`MachineInputs::values`] order, with their units.
pub const INPUTS: [(&str, &str, &str); 4] = [
    (
        "admission_pressure_pa",
        "Pa",
        "admission pressure of the steam (absolute)",
    ),
    (
        "back_pressure_pa",
        "Pa",
        "pressure under the pistons (absolute)",
    ),
    (
        "filling_deg",
        "deg",
        "filling angle: admission from top dead centre to this crank angle; 0 for no steam",
    ),
    (
        "load_torque_nm",
        "N.m",
        "torque the load takes from the shaft (positive brakes it)",
    ),
];

impl MachineInputs {
    /// The values in [`INPUTS`] order.
    pub fn values(&self) -> [f64; 4] {
        [
            self.admission_pressure_pa,
            self.back_pressure_pa,
            self.filling_deg,
            self.load_torque_nm,
        ]
    }

    /// From values in [`INPUTS`] order.
    pub fn from_values(v: [f64; 4]) -> Self {
        MachineInputs {
            admission_pressure_pa: v[0],
            back_pressure_pa: v[1],
            filling_deg: v[2],
            load_torque_nm: v[3],
        }
    }

    /// The inputs of a parameter set: its steam and filling, and as load the
    /// brake's torque at the start speed.
    pub fn of(params: &ExpanderParams) -> Self {
        let omega0 = params.free_running.start_speed_rpm * TAU / 60.0;
        MachineInputs {
            admission_pressure_pa: params.steam.admission_pressure_pa,
            back_pressure_pa: params.steam.back_pressure_pa,
            filling_deg: params.operation.filling_deg.unwrap_or(0.0),
            load_torque_nm: -params.free_running.brake.torque_nm(omega0),
        }
    }
}

/// The signals at the present time.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct MachineOutputs {
    /// Shaft angle, unwrapped, 0 at piston 1's top dead centre [rad].
    pub shaft_angle_rad: f64,
    /// Shaft speed about +z [rad/s].
    pub shaft_speed_rad_s: f64,
    /// Torque the shaft delivers to the load [N m] (the load torque input).
    pub shaft_torque_nm: f64,
    /// Indicated power: the steam forces' power on the pistons [W].
    pub indicated_power_w: f64,
    /// Energy dissipated by joint friction since the start [J] (0 without
    /// friction coefficients in `[tribology]`).
    pub friction_loss_j: f64,
    /// |force| ON the shaft BY the ground at the shaft bearing [N].
    pub shaft_bearing_force_n: f64,
    /// |force| ON the plate BY the shaft at the plate bearing [N].
    pub plate_bearing_force_n: f64,
    /// Largest shaft-bearing force over every integration step so far [N].
    pub shaft_bearing_force_peak_n: f64,
    /// Largest plate-bearing force over every integration step so far [N].
    pub plate_bearing_force_peak_n: f64,
    /// Force ON piston 1 BY its cylinder, radial (outward) [N].
    pub piston1_lateral_force_radial_n: f64,
    /// Force ON piston 1 BY its cylinder, tangential [N].
    pub piston1_lateral_force_tangential_n: f64,
}

/// The names of the outputs, in [`MachineOutputs::values`] order, with
/// their units and descriptions.
pub const OUTPUTS: [(&str, &str, &str); 11] = [
    (
        "shaft_angle_rad",
        "rad",
        "shaft angle, unwrapped, 0 at piston 1's top dead centre",
    ),
    ("shaft_speed_rad_s", "rad/s", "shaft speed about +z"),
    (
        "shaft_torque_nm",
        "N.m",
        "torque the shaft delivers to the load",
    ),
    (
        "indicated_power_w",
        "W",
        "power of the steam forces on the pistons",
    ),
    (
        "friction_loss_j",
        "J",
        "energy dissipated by joint friction since the start",
    ),
    (
        "shaft_bearing_force_n",
        "N",
        "magnitude of the force on the shaft by the ground at the shaft bearing",
    ),
    (
        "plate_bearing_force_n",
        "N",
        "magnitude of the force on the plate by the shaft at the plate bearing",
    ),
    (
        "shaft_bearing_force_peak_n",
        "N",
        "largest shaft-bearing force over every integration step so far",
    ),
    (
        "plate_bearing_force_peak_n",
        "N",
        "largest plate-bearing force over every integration step so far",
    ),
    (
        "piston1_lateral_force_radial_n",
        "N",
        "force on piston 1 by its cylinder, radial (outward)",
    ),
    (
        "piston1_lateral_force_tangential_n",
        "N",
        "force on piston 1 by its cylinder, tangential (toward increasing theta)",
    ),
];

impl MachineOutputs {
    /// The values in [`OUTPUTS`] order.
    pub fn values(&self) -> [f64; 11] {
        [
            self.shaft_angle_rad,
            self.shaft_speed_rad_s,
            self.shaft_torque_nm,
            self.indicated_power_w,
            self.friction_loss_j,
            self.shaft_bearing_force_n,
            self.plate_bearing_force_n,
            self.shaft_bearing_force_peak_n,
            self.plate_bearing_force_peak_n,
            self.piston1_lateral_force_radial_n,
            self.piston1_lateral_force_tangential_n,
        ]
    }
}

/// The parameter paths that are not fixed during a co-simulation run: the
/// inputs' paths, and those of a constant-speed or counted run (the speed,
/// the steps, the revolutions, the brake law that the load replaces).
pub fn is_run_parameter(path: &str) -> bool {
    !matches!(
        path,
        "steam.admission_pressure_pa"
            | "steam.back_pressure_pa"
            | "operation.filling_deg"
            | "operation.speed_rpm"
            | "operation.steps_per_revolution"
            | "free_running.revolutions"
    ) && !path.starts_with("free_running.brake.")
}

/// The free-running machine, advanced by its caller.
#[derive(Debug)]
pub struct FreeMachine {
    params: ExpanderParams,
    inputs: MachineInputs,
    ex: Expander,
    state: State,
    ws: Workspace,
    outputs: MachineOutputs,
    last_raw_angle: f64,
    /// Friction energy of the finished calls of `simulate` [J].
    dissipated_before: f64,
}

impl FreeMachine {
    /// The machine at rest angle 0, turning at
    /// `params.free_running.start_speed_rpm`, with `params`' inputs
    /// ([`MachineInputs::of`]). Errors are the parameters' own messages.
    pub fn new(params: &ExpanderParams) -> Result<Self, ExpanderError> {
        Self::with_inputs(params, MachineInputs::of(params))
    }

    /// [`FreeMachine::new`] with other inputs from the start.
    pub fn with_inputs(
        params: &ExpanderParams,
        inputs: MachineInputs,
    ) -> Result<Self, ExpanderError> {
        params.validate()?;
        let p = with_inputs(params, &inputs)?;
        let omega0 = p.free_running.start_speed_rpm * TAU / 60.0;
        let state = crate::free_running::start_state(&p, omega0)?;
        let ex = build_free(&p, &inputs)?;
        let mut state = state.rebind(&ex.model)?;
        state.time = 0.0;
        let ws = Workspace::new(&ex.model)?;
        let last_raw_angle = shaft_angle(&state, ex.shaft);
        let mut machine = FreeMachine {
            params: params.clone(),
            inputs,
            ex,
            state,
            ws,
            outputs: MachineOutputs::default(),
            last_raw_angle,
            dissipated_before: 0.0,
        };
        // The outputs at the start: one solve at the start time.
        machine.integrate_to(0.0)?;
        Ok(machine)
    }

    /// The parameters the machine was made with.
    pub fn params(&self) -> &ExpanderParams {
        &self.params
    }

    /// The inputs in force.
    pub fn inputs(&self) -> MachineInputs {
        self.inputs
    }

    /// The present time [s].
    pub fn time(&self) -> f64 {
        self.state.time
    }

    /// The outputs at the present time.
    pub fn outputs(&self) -> &MachineOutputs {
        &self.outputs
    }

    /// Sets the inputs from now on. A value out of its limits is refused
    /// with the parameter's message (`steam.admission_pressure_pa = -1: ...`)
    /// and the machine keeps its inputs. The outputs are those of the new
    /// inputs at the present time.
    pub fn set_inputs(&mut self, inputs: MachineInputs) -> Result<(), ExpanderError> {
        if inputs == self.inputs {
            return Ok(());
        }
        let p = with_inputs(&self.params, &inputs)?;
        let ex = build_free(&p, &inputs)?;
        let state = self.state.rebind(&ex.model)?;
        self.ws = Workspace::new(&ex.model)?;
        self.state = state;
        self.ex = ex;
        self.inputs = inputs;
        // The outputs under the new inputs, at the same time.
        self.integrate_to(self.state.time)
    }

    /// Integrates to `t_end` [s] (at or after the present time) with the
    /// parameters' integrator and error control, and computes the outputs
    /// there. An integration failure is an error naming the time; the
    /// machine is then left at the time it reached. At the present time it
    /// does nothing (a solve there would project the state once more, and
    /// callers that ask for the present time must not see a different run).
    pub fn advance_to(&mut self, t_end: f64) -> Result<(), ExpanderError> {
        if t_end == self.state.time {
            return Ok(());
        }
        self.integrate_to(t_end)
    }

    /// [`FreeMachine::advance_to`], solving the outputs at `t_end` even at
    /// the present time.
    fn integrate_to(&mut self, t_end: f64) -> Result<(), ExpanderError> {
        let t0 = self.state.time;
        if !(t_end.is_finite() && t_end >= t0) {
            return Err(ExpanderError::Output(format!(
                "the machine cannot go from t = {} s to t = {} s: time only runs forward",
                short_number(t0, 12),
                short_number(t_end, 12)
            )));
        }
        let fr = &self.params.free_running;
        let h = t_end - t0;
        // Steps of at most half a degree at the present speed, and at most
        // the interval itself.
        let w = self.outputs.shaft_speed_rad_s.abs().max(1e-3);
        let longest = if h > 0.0 {
            h.min(0.5f64.to_radians() / w)
        } else {
            1e-6
        };
        let initial = longest / 20.0;
        let integrator = match fr.integrator {
            FreeRunningIntegrator::DormandPrince => Integrator::DormandPrince {
                rtol: fr.rtol,
                atol_length: LengthTolerance::Relative(fr.rtol * 1e-3),
                atol_angle: fr.rtol * 1e-3,
                initial_step: initial,
                min_step: 1e-13,
            },
            FreeRunningIntegrator::GeneralizedAlpha => Integrator::GeneralizedAlpha {
                spectral_radius: 0.8,
                step: initial,
                error_control: Some(ErrorControl {
                    rtol: fr.rtol,
                    atol_length: LengthTolerance::Relative(fr.rtol * 1e-3),
                    atol_angle: fr.rtol * 1e-3,
                    min_step: 1e-13,
                }),
                newton: NewtonMethod::Modified,
            },
        };
        let defaults = ForwardOptions::default();
        // The projection onto the constraints as tight as the integrator
        // (its default, 1e-10 of the size, would floor the accuracy there).
        let projection = multibody::analysis::AssemblyOptions {
            length_tolerance: LengthTolerance::Relative((fr.rtol * 1e-2).min(1e-10)),
            angle_tolerance: (fr.rtol * 1e-2).min(1e-11),
            ..defaults.projection
        };
        let opts = ForwardOptions {
            integrator,
            max_step: longest,
            projection,
            record_internal_steps: true,
            ..defaults
        };
        let ex = &self.ex;
        let mut out = self.outputs;
        let mut raw = self.last_raw_angle;
        let mut dissipated = 0.0;
        let load = self.inputs.load_torque_nm;
        let before = self.dissipated_before;
        let result = simulate(
            &ex.model,
            &mut self.state,
            &mut self.ws,
            &opts,
            &[t_end],
            |sol, e| {
                dissipated = e.dissipated;
                signals(ex, sol, &mut out, &mut raw)?;
                out.shaft_torque_nm = load;
                out.friction_loss_j = before + e.dissipated;
                Ok(())
            },
        );
        self.dissipated_before += dissipated;
        self.last_raw_angle = raw;
        self.outputs = out;
        result?;
        let bad = out.values().iter().position(|v| !v.is_finite());
        if let Some(k) = bad {
            return Err(ExpanderError::Output(format!(
                "the output {} is not finite at t = {} s",
                OUTPUTS[k].0,
                short_number(t_end, 12)
            )));
        }
        Ok(())
    }
}

/// The parameters with the inputs' steam and filling, validated (the load
/// is the mechanism's brake, see [`build_free`]).
fn with_inputs(
    params: &ExpanderParams,
    inputs: &MachineInputs,
) -> Result<ExpanderParams, ExpanderError> {
    let mut p = params.clone();
    p.steam.admission_pressure_pa = inputs.admission_pressure_pa;
    p.steam.back_pressure_pa = inputs.back_pressure_pa;
    p.operation.filling_deg = if inputs.filling_deg == 0.0 {
        None
    } else {
        Some(inputs.filling_deg)
    };
    p.validate()?;
    let t = inputs.load_torque_nm;
    if !t.is_finite() {
        return Err(ExpanderError::Output(format!(
            "load_torque_nm = {}: must be finite",
            short_number(t, 12)
        )));
    }
    Ok(p)
}

/// The free mechanism of `p` with the load torque as its brake.
fn build_free(p: &ExpanderParams, inputs: &MachineInputs) -> Result<Expander, ExpanderError> {
    build_expander(
        p,
        ShaftDrive::Free {
            flywheel_inertia_kgm2: p.free_running.flywheel_inertia_kgm2,
            brake: BrakeLaw::Constant {
                torque_nm: inputs.load_torque_nm,
            },
        },
    )
}

/// The outputs of one solved state, into `out` (the peaks kept).
pub(crate) fn signals(
    ex: &Expander,
    sol: &Solution,
    out: &mut MachineOutputs,
    raw: &mut f64,
) -> multibody::error::Result<()> {
    let s = sol.state();
    let k = ex.shaft.index();
    let angle = shaft_angle(s, ex.shaft);
    out.shaft_angle_rad += wrap_angle(angle - *raw);
    *raw = angle;
    out.shaft_speed_rad_s = (s.rot_wb[k] * s.angular_velocity_b[k]).z;
    out.indicated_power_w = ex
        .pistons
        .iter()
        .enumerate()
        .map(|(i, p)| -ex.steam.gas_force_n(angle, i) * s.velocity_w[p.index()].z)
        .sum();
    // The bearings are the first two joints (`StepRecord::shaft_bearing`).
    let mut ids = ex.model.joint_ids();
    let load = |id: Option<multibody::JointId>| match id {
        Some(id) => Ok(sol.joint_reaction(id, Frame::World)?.force_on_i.norm()),
        None => Ok(0.0),
    };
    let shaft_bearing = load(ids.next())?;
    let plate_bearing = load(ids.next())?;
    out.shaft_bearing_force_n = shaft_bearing;
    out.plate_bearing_force_n = plate_bearing;
    out.shaft_bearing_force_peak_n = out.shaft_bearing_force_peak_n.max(shaft_bearing);
    out.plate_bearing_force_peak_n = out.plate_bearing_force_peak_n.max(plate_bearing);
    let f = sol
        .joint_reaction(ex.cylinders[0], Frame::World)?
        .force_on_i;
    out.piston1_lateral_force_radial_n = f.dot(&ex.geometry.radial_direction(0));
    out.piston1_lateral_force_tangential_n = f.dot(&ex.geometry.tangential_direction(0));
    Ok(())
}
