//! The expander with its shaft speed imposed, advanced by its caller: the
//! inverse dynamics of `expander run` (the shaft held by the brake driver
//! at the speed given) at every time, with the speed, the steam's
//! pressures and the filling as inputs that the caller may change between
//! calls (piecewise constant in time), and the torque the shaft delivers
//! as output. The co-simulation unit's imposed-speed variant drives it.
//!
//! Over an interval of constant speed the shaft angle grows linearly and
//! every time is the constant-speed model solved at that angle: the same
//! computation as a revolution of `expander run`, so that at the
//! revolution's angles the torque is the revolution's. A change of speed
//! is a jump of the velocities (no impulse is computed: the importer's
//! drivetrain carries the inertia that a change of speed accelerates).

use crate::error::{short_number, ExpanderError};
use crate::machine::{signals, MachineOutputs};
use crate::model::{build_expander, shaft_angle, Expander, ShaftDrive};
use crate::params::ExpanderParams;
use multibody::analysis::{inverse_dynamics_over_time, InverseOverTimeOptions, Start};
use multibody::error::MultibodyError;
use multibody::math::wrap_angle;
use multibody::{State, Workspace};

/// What the caller sets between steps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ImposedInputs {
    /// Admission (boiler-side) pressure [Pa], `steam.admission_pressure_pa`.
    pub admission_pressure_pa: f64,
    /// Back pressure under the pistons [Pa], `steam.back_pressure_pa`.
    pub back_pressure_pa: f64,
    /// Filling angle [deg], `operation.filling_deg`; 0 for no steam.
    pub filling_deg: f64,
    /// Shaft speed about +z [rad/s], at least 0 (the machine turns one way).
    pub speed_rad_s: f64,
}

/// The names of the inputs (the FMU's variables), in
/// [`ImposedInputs::values`] order, with their units.
pub const IMPOSED_INPUTS: [(&str, &str, &str); 4] = [
    crate::machine::INPUTS[0],
    crate::machine::INPUTS[1],
    crate::machine::INPUTS[2],
    (
        "imposed_speed_rad_s",
        "rad/s",
        "shaft speed about +z imposed by the drivetrain (at least 0)",
    ),
];

impl ImposedInputs {
    /// The values in [`IMPOSED_INPUTS`] order.
    pub fn values(&self) -> [f64; 4] {
        [
            self.admission_pressure_pa,
            self.back_pressure_pa,
            self.filling_deg,
            self.speed_rad_s,
        ]
    }

    /// From values in [`IMPOSED_INPUTS`] order.
    pub fn from_values(v: [f64; 4]) -> Self {
        ImposedInputs {
            admission_pressure_pa: v[0],
            back_pressure_pa: v[1],
            filling_deg: v[2],
            speed_rad_s: v[3],
        }
    }

    /// The inputs of a parameter set: its steam, filling and speed
    /// (`operation.speed_rpm`).
    pub fn of(params: &ExpanderParams) -> Self {
        ImposedInputs {
            admission_pressure_pa: params.steam.admission_pressure_pa,
            back_pressure_pa: params.steam.back_pressure_pa,
            filling_deg: params.operation.filling_deg.unwrap_or(0.0),
            speed_rad_s: params.omega_rad_s(),
        }
    }
}

/// The parameter paths that are not fixed during an imposed-speed run: the
/// inputs' paths, the counted revolution's steps and everything of a free
/// run (`free_running.*`: its flywheel, start speed, brake and integrator
/// play no part when the speed is imposed).
pub fn is_imposed_run_parameter(path: &str) -> bool {
    !matches!(
        path,
        "steam.admission_pressure_pa"
            | "steam.back_pressure_pa"
            | "operation.filling_deg"
            | "operation.speed_rpm"
            | "operation.steps_per_revolution"
    ) && !path.starts_with("free_running.")
}

/// Largest shaft angle between two solved times [rad]: the bearing loads'
/// peaks and the friction loss are taken over these internal times.
const MAX_TURN_RAD: f64 = 0.5 * std::f64::consts::PI / 180.0;

/// The machine with its shaft speed imposed.
#[derive(Debug)]
pub struct ImposedSpeedMachine {
    params: ExpanderParams,
    inputs: ImposedInputs,
    ex: Expander,
    state: State,
    ws: Workspace,
    /// The machine's time [s].
    time: f64,
    /// The machine's time at the last change of input [s], and the model's
    /// time then: the model's time runs with the machine's from there.
    since: (f64, f64),
    outputs: MachineOutputs,
    last_raw_angle: f64,
    /// Friction power at the present time [W].
    friction_power_w: f64,
}

impl ImposedSpeedMachine {
    /// The machine at angle 0 and time 0 with `params`' inputs
    /// ([`ImposedInputs::of`]). Errors are the parameters' own messages.
    pub fn new(params: &ExpanderParams) -> Result<Self, ExpanderError> {
        Self::with_inputs(params, ImposedInputs::of(params))
    }

    /// [`ImposedSpeedMachine::new`] with other inputs from the start.
    pub fn with_inputs(
        params: &ExpanderParams,
        inputs: ImposedInputs,
    ) -> Result<Self, ExpanderError> {
        params.validate()?;
        let (ex, state) = held_at(params, &inputs, None)?;
        let ws = Workspace::new(&ex.model)?;
        let mut machine = ImposedSpeedMachine {
            params: params.clone(),
            inputs,
            ex,
            last_raw_angle: 0.0,
            state,
            ws,
            time: 0.0,
            since: (0.0, 0.0),
            outputs: MachineOutputs::default(),
            friction_power_w: 0.0,
        };
        machine.last_raw_angle = shaft_angle(&machine.state, machine.ex.shaft);
        machine.solve_first()?;
        Ok(machine)
    }

    /// The parameters the machine was made with.
    pub fn params(&self) -> &ExpanderParams {
        &self.params
    }

    /// The inputs in force.
    pub fn inputs(&self) -> ImposedInputs {
        self.inputs
    }

    /// The present time [s].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The outputs at the present time.
    pub fn outputs(&self) -> &MachineOutputs {
        &self.outputs
    }

    /// Sets the inputs from now on, at the present shaft angle. A value out
    /// of its limits is refused with the parameter's message and the
    /// machine keeps its inputs. The outputs are those of the new inputs
    /// at the present time.
    pub fn set_inputs(&mut self, inputs: ImposedInputs) -> Result<(), ExpanderError> {
        if inputs == self.inputs {
            return Ok(());
        }
        let (ex, state) = held_at(&self.params, &inputs, Some(&self.state))?;
        let ws = Workspace::new(&ex.model)?;
        let kept = (
            std::mem::replace(&mut self.ex, ex),
            std::mem::replace(&mut self.state, state),
            std::mem::replace(&mut self.ws, ws),
            self.since,
            self.outputs,
        );
        self.since = (self.time, self.state.time);
        match self.solve_first() {
            Ok(()) => {
                self.inputs = inputs;
                Ok(())
            }
            Err(e) => {
                (self.ex, self.state, self.ws, self.since, self.outputs) = kept;
                Err(e)
            }
        }
    }

    /// Solves at the model's present time from the state's poses, and takes
    /// the outputs there.
    fn solve_first(&mut self) -> Result<(), ExpanderError> {
        let opts = InverseOverTimeOptions {
            start: Start::Assemble,
            ..Default::default()
        };
        let t = self.state.time;
        self.solve(&opts, &[t])
    }

    /// Advances to `t_end` [s] (at or after the present time): the shaft
    /// turns at the imposed speed, solved at most half a degree apart (the
    /// peaks and the friction loss are taken over these times). A failed
    /// solve is an error naming the time; the machine is then at the last
    /// time solved.
    pub fn advance_to(&mut self, t_end: f64) -> Result<(), ExpanderError> {
        let t0 = self.time;
        if !(t_end.is_finite() && t_end >= t0) {
            return Err(ExpanderError::Output(format!(
                "the machine cannot go from t = {} s to t = {} s: time only runs forward",
                short_number(t0, 12),
                short_number(t_end, 12)
            )));
        }
        if t_end == t0 {
            return Ok(());
        }
        let omega = self.inputs.speed_rad_s;
        if omega == 0.0 {
            // At rest the solution does not change with time.
            self.time = t_end;
            return Ok(());
        }
        let n = ((omega * (t_end - t0) / MAX_TURN_RAD).ceil() as usize).max(1);
        let (t_since, tau_since) = self.since;
        // The model's time at the machine's time t, from the last change.
        let tau = |t: f64| tau_since + (t - t_since);
        let times: Vec<f64> = (1..=n)
            .map(|j| {
                if j == n {
                    tau(t_end)
                } else {
                    tau(t0 + (t_end - t0) * j as f64 / n as f64)
                }
            })
            .collect();
        let opts = InverseOverTimeOptions {
            start: Start::Step,
            ..Default::default()
        };
        let result = self.solve(&opts, &times);
        self.time = t_since + (self.state.time - tau_since);
        if result.is_ok() {
            self.time = t_end;
        }
        result
    }

    /// Solves at `times` (model times), updating the outputs, the peaks and
    /// the friction loss at each.
    fn solve(&mut self, opts: &InverseOverTimeOptions, times: &[f64]) -> Result<(), ExpanderError> {
        let ex = &self.ex;
        let mut out = self.outputs;
        let mut raw = self.last_raw_angle;
        let mut power = self.friction_power_w;
        let mut last_tau = self.state.time;
        let first = opts.start == Start::Assemble;
        let run = inverse_dynamics_over_time(
            &ex.model,
            &mut self.state,
            &mut self.ws,
            opts,
            times,
            |s| {
                let sol = s.solution();
                signals(ex, &sol, &mut out, &mut raw)?;
                out.shaft_torque_nm = match ex.brake {
                    Some(d) => -sol.driver_effort(d)?,
                    None => 0.0,
                };
                let p = sol.friction_power();
                if !first {
                    // The trapezoidal rule over the internal times.
                    out.friction_loss_j += 0.5 * (power + p) * (sol.time() - last_tau);
                }
                power = p;
                last_tau = sol.time();
                Ok(())
            },
        );
        self.last_raw_angle = raw;
        self.friction_power_w = power;
        self.outputs = out;
        run.map_err(|e| solve_error(e, self.state.time))?;
        let bad = out.values().iter().position(|v| !v.is_finite());
        if let Some(k) = bad {
            return Err(ExpanderError::Output(format!(
                "the output {} is not finite at t = {} s",
                crate::machine::OUTPUTS[k].0,
                short_number(self.time, 12)
            )));
        }
        Ok(())
    }
}

/// A failed solve, naming the model's time.
fn solve_error(e: MultibodyError, tau: f64) -> ExpanderError {
    ExpanderError::Output(format!(
        "the solve at the shaft's model time {} s failed: {e}",
        short_number(tau, 12)
    ))
}

/// The mechanism of `params` with the inputs' steam and filling, held at
/// the inputs' speed (a quasi-static sweep at 0), and its state: at angle 0
/// and time 0 for a start (`from` = None), or the poses of `from` at the
/// model time whose prescribed angle is `from`'s shaft angle.
fn held_at(
    params: &ExpanderParams,
    inputs: &ImposedInputs,
    from: Option<&State>,
) -> Result<(Expander, State), ExpanderError> {
    let mut p = params.clone();
    p.steam.admission_pressure_pa = inputs.admission_pressure_pa;
    p.steam.back_pressure_pa = inputs.back_pressure_pa;
    p.operation.filling_deg = if inputs.filling_deg == 0.0 {
        None
    } else {
        Some(inputs.filling_deg)
    };
    p.validate()?;
    let omega = inputs.speed_rad_s;
    if !(omega.is_finite() && omega >= 0.0) {
        return Err(ExpanderError::Output(format!(
            "imposed_speed_rad_s = {}: must be finite and at least 0 rad/s (the machine turns one \
             way)",
            short_number(omega, 12)
        )));
    }
    let drive = if omega > 0.0 {
        ShaftDrive::ConstantSpeed { omega }
    } else {
        ShaftDrive::QuasiStatic
    };
    let ex = build_expander(&p, drive)?;
    let state = match from {
        None => State::initial(&ex.model),
        Some(s) => {
            // The driver prescribes omega tau (tau itself at rest): the time
            // whose angle is the present (wrapped) angle, from which the
            // angle trackers start.
            let angle = wrap_angle(shaft_angle(s, ex.shaft));
            let mut s = s.clone();
            s.time = if omega > 0.0 { angle / omega } else { angle };
            s.rebind(&ex.model)?
        }
    };
    Ok((ex, state))
}
