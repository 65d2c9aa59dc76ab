//! Running a file's analyses: each from the model's initial state, one row
//! of the requested outputs per output time.

use crate::build::{build, listing, Built};
use crate::error::{analysis_error, invalid, Result};
use crate::schema::*;
use multibody::analysis::{
    assemble, equilibrium, hold_coordinates, inverse_dynamics_over_time, linearize, modes,
    project_velocities, simulate_with_progress, AssemblyOptions, Energies, EquilibriumOptions,
    EquilibriumReport, ErrorControl, ForwardOptions, Integrator, InverseDynamicsOptions,
    InverseOverTimeOptions, InverseOverTimeReport, LengthTolerance, LinearizeOptions, Measure,
    NewtonMethod, OutputTimes, RedundancyPolicy, Solution, DEFAULT_MAX_STEPS,
};
use multibody::output::Frame;
use multibody::{BodyId, DriverId, JointId, Model, State, Unit, Workspace};
use std::collections::HashSet;

/// The most rows one analysis may ask for.
pub const MAX_ROWS: usize = 10_000_000;

/// One group of columns, read together from a solution.
#[derive(Debug, Clone)]
enum Request {
    Reaction {
        joint: JointId,
        frame: Frame,
        gear: bool,
    },
    Relative {
        joint: JointId,
    },
    Coordinates {
        joint: JointId,
        names: Vec<&'static str>,
    },
    Effort {
        driver: DriverId,
    },
    Friction {
        joint: JointId,
    },
    Pose {
        body: BodyId,
    },
    Velocity {
        body: BodyId,
    },
    Energies {
        works: bool,
    },
    Sensor {
        marker: multibody::MarkerId,
        /// The frame's body (`None`: the world).
        frame: Option<BodyId>,
        quantities: Vec<SensorQuantity>,
    },
}

const XYZ: [&str; 3] = ["x", "y", "z"];

/// Whether a joint of the file has a friction table.
fn has_friction(j: &JointSpec) -> bool {
    j.friction().is_some()
}

fn frame_name(f: ReactionFrameSpec) -> &'static str {
    match f {
        ReactionFrameSpec::World => "world",
        ReactionFrameSpec::BodyI => "body_i",
        ReactionFrameSpec::BodyJ => "body_j",
        ReactionFrameSpec::MarkerI => "marker_i",
        ReactionFrameSpec::MarkerJ => "marker_j",
    }
}

fn frame_of(f: ReactionFrameSpec) -> Frame {
    match f {
        ReactionFrameSpec::World => Frame::World,
        ReactionFrameSpec::BodyI => Frame::BodyI,
        ReactionFrameSpec::BodyJ => Frame::BodyJ,
        ReactionFrameSpec::MarkerI => Frame::MarkerI,
        ReactionFrameSpec::MarkerJ => Frame::MarkerJ,
    }
}

/// What an analysis writes: its column names (time first, each ending in
/// its unit) and how to read them.
#[derive(Debug, Clone)]
pub struct Recorder {
    columns: Vec<String>,
    requests: Vec<Request>,
    /// What an animation reads after the columns, in no table.
    hidden: Vec<Hidden>,
}

/// A value an animation records beside a row.
#[derive(Debug, Clone, Copy)]
enum Hidden {
    /// A body's centre of mass (3) and orientation (4: w, x, y, z), world.
    Pose(BodyId),
    /// A joint's reaction force ON body i (3, world) and its marker i's
    /// origin (3, world).
    Force(JointId, multibody::MarkerId),
}

impl Recorder {
    /// The columns of `analysis` for the outputs of `file` on `built`
    /// (kinematic analyses write no reactions or efforts; forward dynamics
    /// adds the works to the energies). Names must come out unique.
    pub fn new(file: &ModelFile, built: &Built, analysis: &AnalysisSpec) -> Result<Recorder> {
        if let AnalysisSpec::Modes { .. } = analysis {
            let (columns, _) = mode_columns(file, built)?;
            return Ok(Recorder {
                columns,
                requests: Vec::new(),
                hidden: Vec::new(),
            });
        }
        if let AnalysisSpec::Campbell {
            driver,
            coordinates,
            ..
        } = analysis
        {
            let k = file
                .analyses
                .iter()
                .position(|a| std::ptr::eq(a, analysis))
                .unwrap_or(0);
            let (_, unit) =
                crate::campbell::driver_of(file, built, &format!("analyses[{k}]"), driver)?;
            return Ok(Recorder {
                columns: crate::campbell::columns(unit, coordinates.len()),
                requests: Vec::new(),
                hidden: Vec::new(),
            });
        }
        let dynamic = matches!(
            analysis,
            AnalysisSpec::InverseDynamics { .. }
                | AnalysisSpec::ForwardDynamics { .. }
                | AnalysisSpec::Equilibrium { .. }
        );
        let forward = matches!(analysis, AnalysisSpec::ForwardDynamics { .. });
        let o = &file.outputs;
        let m = &built.model;
        let mut columns = vec!["time_s".to_string()];
        let mut requests = Vec::new();
        let joint = |path: String, name: &str| -> Result<JointId> {
            built.joints.get(name).copied().ok_or_else(|| {
                invalid(
                    path,
                    format!(
                        "no joint named \"{name}\"; joints are: {}",
                        file.joints
                            .iter()
                            .map(|j| j.name())
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                )
            })
        };
        let body = |path: String, name: &str| -> Result<BodyId> {
            match built.bodies.get(name) {
                Some(b) if !b.is_ground() => Ok(*b),
                _ => Err(invalid(
                    path,
                    format!(
                        "no moving body named \"{name}\"; bodies are: {}",
                        file.bodies
                            .iter()
                            .map(|b| b.name.as_str())
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                )),
            }
        };
        if dynamic {
            for (k, r) in o.reactions.iter().enumerate() {
                let id = joint(format!("outputs.reactions[{k}].joint"), &r.joint)?;
                let f = frame_name(r.frame);
                for part in [("force", "n"), ("torque", "nm")] {
                    for a in XYZ {
                        columns.push(format!("{}.{}_{f}_{a}_{}", r.joint, part.0, part.1));
                    }
                }
                let j = m
                    .joint(id)
                    .map_err(|e| invalid(format!("outputs.reactions[{k}].joint"), e.to_string()))?;
                if j.bodies().len() != 2 {
                    return Err(invalid(
                        format!("outputs.reactions[{k}].joint"),
                        format!(
                            "joint \"{}\" ({}) acts on {} bodies, not on a body i and a body j; its effect shows in the reactions of the joints it couples",
                            r.joint,
                            j.kind(),
                            j.bodies().len()
                        ),
                    ));
                }
                let gear = j.kind() == "gear";
                if gear {
                    columns.push(format!("{}.tooth_force_n", r.joint));
                }
                requests.push(Request::Reaction {
                    joint: id,
                    frame: frame_of(r.frame),
                    gear,
                });
            }
        }
        for (k, name) in o.relative_motion.iter().enumerate() {
            let path = format!("outputs.relative_motion[{k}]");
            let id = joint(path.clone(), name)?;
            let j = m
                .joint(id)
                .map_err(|e| invalid(path.clone(), e.to_string()))?;
            if j.bodies().len() != 2 {
                return Err(invalid(
                    path,
                    format!(
                        "joint \"{name}\" ({}) acts on {} bodies; relative motion is that of two",
                        j.kind(),
                        j.bodies().len()
                    ),
                ));
            }
            for a in XYZ {
                columns.push(format!("{name}.slip_velocity_world_{a}_mps"));
            }
            for a in XYZ {
                columns.push(format!("{name}.relative_angular_velocity_world_{a}_rad_s"));
            }
            columns.push(format!("{name}.axial_speed_mps"));
            columns.push(format!("{name}.axial_rate_rad_s"));
            requests.push(Request::Relative { joint: id });
        }
        for (k, name) in o.coordinates.iter().enumerate() {
            let (id, j) = coordinate_joint(file, built, k, name)?;
            for c in j.coordinates() {
                let unit = match c.unit {
                    Unit::Angle => "rad",
                    Unit::Length => "m",
                };
                columns.push(format!("{name}.{}_{unit}", c.name));
            }
            requests.push(Request::Coordinates {
                joint: id,
                names: j.coordinates().iter().map(|c| c.name).collect(),
            });
        }
        if dynamic {
            for (k, name) in o.driver_efforts.iter().enumerate() {
                let path = format!("outputs.driver_efforts[{k}]");
                let id = built.drivers.get(name).copied().ok_or_else(|| {
                    invalid(
                        path.clone(),
                        format!(
                            "no driver named \"{name}\"; drivers are: {}",
                            file.drivers
                                .iter()
                                .map(|d| d.name.as_str())
                                .collect::<Vec<_>>()
                                .join(", ")
                        ),
                    )
                })?;
                let d = m
                    .driver(id)
                    .map_err(|e| invalid(path.clone(), e.to_string()))?;
                let j = m.joint(d.joint).map_err(|e| invalid(path, e.to_string()))?;
                let unit = match j.coordinates()[d.coordinate].unit {
                    Unit::Angle => "nm",
                    Unit::Length => "n",
                };
                columns.push(format!("{name}.effort_{unit}"));
                requests.push(Request::Effort { driver: id });
            }
        }
        if dynamic {
            for (k, name) in o.friction.iter().enumerate() {
                let path = format!("outputs.friction[{k}]");
                let id = joint(path.clone(), name)?;
                if m.friction_of(id).is_none() {
                    return Err(invalid(
                        path,
                        format!(
                            "joint \"{name}\" has no friction table; joints with one are: {}",
                            listing(
                                file.joints
                                    .iter()
                                    .filter(|j| has_friction(j))
                                    .map(|j| j.name())
                            )
                        ),
                    ));
                }
                for a in XYZ {
                    columns.push(format!("{name}.friction_force_world_{a}_n"));
                }
                for a in XYZ {
                    columns.push(format!("{name}.friction_torque_world_{a}_nm"));
                }
                columns.push(format!("{name}.friction_normal_load_n"));
                columns.push(format!("{name}.friction_sliding_speed_mps"));
                columns.push(format!("{name}.friction_power_w"));
                requests.push(Request::Friction { joint: id });
            }
        }
        for (k, name) in o.body_poses.iter().enumerate() {
            let id = body(format!("outputs.body_poses[{k}]"), name)?;
            for a in XYZ {
                columns.push(format!("{name}.position_world_{a}_m"));
            }
            for a in XYZ {
                columns.push(format!("{name}.rotation_vector_world_{a}_rad"));
            }
            requests.push(Request::Pose { body: id });
        }
        for (k, name) in o.body_velocities.iter().enumerate() {
            let id = body(format!("outputs.body_velocities[{k}]"), name)?;
            for a in XYZ {
                columns.push(format!("{name}.velocity_world_{a}_mps"));
            }
            for a in XYZ {
                columns.push(format!("{name}.angular_velocity_world_{a}_rad_s"));
            }
            requests.push(Request::Velocity { body: id });
        }
        if o.energies {
            columns.push("kinetic_energy_j".into());
            columns.push("potential_energy_j".into());
            if forward {
                columns.push("applied_work_j".into());
                columns.push("driver_work_j".into());
                columns.push("dissipated_energy_j".into());
                columns.push("energy_balance_j".into());
            }
            requests.push(Request::Energies { works: forward });
        }
        for (k, s) in o.sensors.iter().enumerate() {
            let path = format!("outputs.sensors[{k}]");
            let marker = m.marker_by_name(&s.marker).map_err(|_| {
                invalid(
                    format!("{path}.marker"),
                    format!(
                        "no marker named \"{}\"; markers are: {}",
                        s.marker,
                        listing(file.markers.iter().map(|m| m.name.as_str()))
                    ),
                )
            })?;
            let frame = if s.frame == "world" {
                None
            } else {
                Some(body(format!("{path}.frame"), &s.frame).map_err(|e| {
                    invalid(
                        format!("{path}.frame"),
                        format!("is neither \"world\" nor a moving body's name: {e}"),
                    )
                })?)
            };
            if s.quantities.is_empty() {
                return Err(invalid(format!("{path}.quantities"), "names no quantity"));
            }
            for q in &s.quantities {
                let (what, unit) = match q {
                    SensorQuantity::Position => ("position", "m"),
                    SensorQuantity::Velocity => ("velocity", "mps"),
                    SensorQuantity::Acceleration => ("acceleration", "mps2"),
                };
                for a in XYZ {
                    columns.push(format!("{}.{what}_{}_{a}_{unit}", s.marker, s.frame));
                }
            }
            requests.push(Request::Sensor {
                marker,
                frame,
                quantities: s.quantities.clone(),
            });
        }
        let mut seen = HashSet::new();
        if let Some(dup) = columns.iter().find(|c| !seen.insert(c.as_str())) {
            return Err(invalid(
                "outputs",
                format!(
                    "the column \"{dup}\" would appear twice (a name shared by elements of different kinds, or an output asked for twice)"
                ),
            ));
        }
        Ok(Recorder {
            columns,
            requests,
            hidden: Vec::new(),
        })
    }

    /// The recorder that also reads, after each row's columns, the poses of
    /// `bodies` (7 values each: position, then the orientation's w, x, y,
    /// z) and the reactions of `forces` (6 each: the force on body i, then
    /// marker i's origin, world). The columns stay as they were.
    pub fn with_animation(
        mut self,
        bodies: &[BodyId],
        forces: &[(JointId, multibody::MarkerId)],
    ) -> Recorder {
        self.hidden = bodies.iter().map(|&b| Hidden::Pose(b)).collect();
        self.hidden
            .extend(forces.iter().map(|&(j, m)| Hidden::Force(j, m)));
        self
    }

    /// The column names.
    pub fn columns(&self) -> &[String] {
        &self.columns
    }

    /// Reads one row from `sol` into `row` (cleared first): the columns'
    /// values, then any the animation reads. Public so that a caller can
    /// solve at times of its own (a list rather than a grid) and still
    /// write the file's columns.
    pub fn record(
        &self,
        sol: &Solution,
        energies: Option<&Energies>,
        row: &mut Vec<f64>,
    ) -> multibody::Result<()> {
        let state = sol.state();
        let model = sol.model();
        row.clear();
        row.push(sol.time());
        for r in &self.requests {
            match r {
                Request::Reaction { joint, frame, gear } => {
                    let x = sol.joint_reaction(*joint, *frame)?;
                    row.extend(x.force_on_i.iter());
                    row.extend(x.torque_on_i.iter());
                    if *gear {
                        row.push(sol.gear_tooth_force(*joint)?);
                    }
                }
                Request::Relative { joint } => {
                    let x = sol.relative_motion(*joint)?;
                    row.extend(x.velocity_w.iter());
                    row.extend(x.angular_velocity_w.iter());
                    row.push(x.axial_speed);
                    row.push(x.axial_rate);
                }
                Request::Coordinates { joint, names } => {
                    for n in names {
                        row.push(sol.coordinate(*joint, n)?);
                    }
                }
                Request::Effort { driver } => row.push(sol.driver_effort(*driver)?),
                Request::Friction { joint } => {
                    let f = sol.joint_friction(*joint)?;
                    row.extend(f.force_on_i_w.iter());
                    row.extend(f.torque_on_i_w.iter());
                    row.push(f.normal_load);
                    row.push(f.sliding_speed);
                    row.push(f.power);
                }
                Request::Pose { body } => {
                    row.extend(state.position_w(*body)?.iter());
                    row.extend(state.rot_wb(*body)?.scaled_axis().iter());
                }
                Request::Velocity { body } => {
                    row.extend(state.velocity_w(*body)?.iter());
                    row.extend(state.angular_velocity_w(*body)?.iter());
                }
                Request::Sensor {
                    marker,
                    frame,
                    quantities,
                } => {
                    let [p, v, a] = sensor(model, state, *marker, *frame)?;
                    for q in quantities {
                        row.extend(
                            match q {
                                SensorQuantity::Position => p,
                                SensorQuantity::Velocity => v,
                                SensorQuantity::Acceleration => a,
                            }
                            .iter(),
                        );
                    }
                }
                Request::Energies { works } => {
                    row.push(state.kinetic_energy(model));
                    row.push(state.gravity_potential_energy(model));
                    if *works {
                        let e = energies.copied().unwrap_or_default();
                        row.push(e.applied_work);
                        row.push(e.driver_work);
                        row.push(e.dissipated);
                        row.push(e.balance());
                    }
                }
            }
        }
        for h in &self.hidden {
            match *h {
                Hidden::Pose(body) => {
                    row.extend(state.position_w(body)?.iter());
                    let q = state.rot_wb(body)?;
                    row.extend([q.w, q.i, q.j, q.k]);
                }
                Hidden::Force(joint, marker) => {
                    row.extend(sol.joint_reaction(joint, Frame::World)?.force_on_i.iter());
                    row.extend(state.marker_point_w(model, marker)?.iter());
                }
            }
        }
        Ok(())
    }
}

/// The joint `name` of `outputs.coordinates[k]` and its description, or
/// an error at that path when there is no such joint or it has no
/// coordinates.
fn coordinate_joint<'m>(
    file: &ModelFile,
    built: &'m Built,
    k: usize,
    name: &str,
) -> Result<(JointId, &'m multibody::model::Joint)> {
    let path = format!("outputs.coordinates[{k}]");
    let id = built.joints.get(name).copied().ok_or_else(|| {
        invalid(
            path.clone(),
            format!(
                "no joint named \"{name}\"; joints are: {}",
                file.joints
                    .iter()
                    .map(|j| j.name())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        )
    })?;
    let j = built
        .model
        .joint(id)
        .map_err(|e| invalid(path.clone(), e.to_string()))?;
    if j.coordinates().is_empty() {
        return Err(invalid(
            path,
            format!("joint \"{name}\" ({}) has no coordinates", j.kind()),
        ));
    }
    Ok((id, j))
}

/// The columns of a modes table (the mode number first; each joint of
/// `outputs.coordinates` adds its coordinates' shapes, relative amplitudes
/// with the largest 1) and the coordinates of the shapes.
fn mode_columns(file: &ModelFile, built: &Built) -> Result<(Vec<String>, Vec<Measure>)> {
    let mut columns: Vec<String> = [
        "mode",
        "frequency_hz",
        "damped_frequency_hz",
        "damping_ratio",
        "eigenvalue_real_per_s",
        "eigenvalue_imaginary_rad_s",
    ]
    .iter()
    .map(|c| c.to_string())
    .collect();
    let mut measures = Vec::new();
    for (k, name) in file.outputs.coordinates.iter().enumerate() {
        let (id, j) = coordinate_joint(file, built, k, name)?;
        for c in j.coordinates() {
            columns.push(format!("{name}.{}_shape", c.name));
            measures.push(Measure::Coordinate {
                joint: id,
                name: c.name.to_string(),
            });
        }
    }
    Ok((columns, measures))
}

/// The summary's facts of an equilibrium.
fn equilibrium_facts(report: &EquilibriumReport, facts: &mut Vec<(String, serde_json::Value)>) {
    facts.push(("equilibrium_iterations".into(), report.iterations.into()));
    facts.push(("degrees_of_freedom".into(), report.dof.into()));
    facts.push(("stable".into(), report.stable().into()));
    facts.push((
        "unstable_directions".into(),
        report.negative_directions.into(),
    ));
    facts.push(("residual_load_n".into(), report.residual_n.into()));
    facts.push((
        "reduced_stiffness_eigenvalues_n_per_m".into(),
        report.stiffness_eigenvalues.clone().into(),
    ));
}

fn equilibrium_options(path: &str, max_iterations: Option<usize>) -> Result<EquilibriumOptions> {
    let mut options = EquilibriumOptions::default();
    match max_iterations {
        Some(0) => {
            return Err(invalid(
                format!("{path}.max_iterations"),
                "must be at least 1",
            ))
        }
        Some(n) => options.max_iterations = n,
        None => {}
    }
    Ok(options)
}

/// A body's position, velocity, acceleration, angular acceleration and
/// angular velocity at `state`, world components (zero for the ground).
fn body_motion(state: &State, body: BodyId) -> multibody::Result<[multibody::Vec3; 5]> {
    let kin = state.body_kin(body)?;
    let zero = multibody::Vec3::zeros();
    let (a, alpha_b) = match body.moving() {
        Some(k) => (state.acceleration_w(body)?, state.angular_acceleration_b[k]),
        None => (zero, zero),
    };
    Ok([
        kin.position_w,
        kin.velocity_w,
        a,
        kin.rot_wb * alpha_b,
        kin.omega_w,
    ])
}

/// A marker origin's position, velocity and acceleration relative to the
/// frame of body `frame` (the world if `None`): the derivatives seen from
/// that frame, components in it. With d the origin's offset from the
/// frame's origin, w and al the frame's angular velocity and acceleration:
/// r = R^T d, v = R^T (d' - w x d), a = R^T (d'' - al x d - w x (w x d)
/// - 2 w x (d' - w x d)).
fn sensor(
    model: &Model,
    state: &State,
    marker: multibody::MarkerId,
    frame: Option<BodyId>,
) -> multibody::Result<[multibody::Vec3; 3]> {
    let body = model.marker(marker)?.body;
    let [x, v, a, alpha, omega] = body_motion(state, body)?;
    let arm = state.marker_point_w(model, marker)? - x;
    let p = x + arm;
    let vp = v + omega.cross(&arm);
    let ap = a + alpha.cross(&arm) + omega.cross(&omega.cross(&arm));
    let Some(f) = frame else {
        return Ok([p, vp, ap]);
    };
    let [xf, vf, af, alf, wf] = body_motion(state, f)?;
    let rt = state.body_kin(f)?.rot_wb.transpose();
    let d = p - xf;
    let dv = vp - vf;
    let da = ap - af;
    let seen_v = dv - wf.cross(&d);
    let seen_a = da - alf.cross(&d) - wf.cross(&wf.cross(&d)) - 2.0 * wf.cross(&seen_v);
    Ok([rt * d, rt * seen_v, rt * seen_a])
}

/// What one analysis produced.
#[derive(Debug, Clone)]
pub struct AnalysisResult {
    /// Its name.
    pub name: String,
    /// Its type, as in the file.
    pub kind: &'static str,
    /// Column names.
    pub columns: Vec<String>,
    /// Rows, flattened (`columns.len()` values each).
    pub values: Vec<f64>,
    /// Facts for the summary (iterations, steps, dropped equations).
    pub facts: Vec<(String, serde_json::Value)>,
}

impl AnalysisResult {
    /// The number of rows.
    pub fn rows(&self) -> usize {
        self.values.len() / self.columns.len().max(1)
    }
    /// The values of column `name`, or `None` if there is none.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let k = self.columns.iter().position(|c| c == name)?;
        let n = self.columns.len();
        Some(self.values.chunks(n).map(|r| r[k]).collect())
    }
}

/// Checks a grid: finite ends in order and 1 to `MAX_ROWS - 1` steps.
pub fn check_grid(path: &str, g: &TimeGrid) -> Result<()> {
    if !(g.start.is_finite() && g.end.is_finite()) {
        return Err(invalid(path, "start and end must be finite"));
    }
    if g.end <= g.start {
        return Err(invalid(
            format!("{path}.end"),
            format!("must be after start ({} s), got {} s", g.start, g.end),
        ));
    }
    if g.steps == 0 || g.steps >= MAX_ROWS {
        return Err(invalid(
            format!("{path}.steps"),
            format!("must be 1 to {}, got {}", MAX_ROWS - 1, g.steps),
        ));
    }
    Ok(())
}

/// Time `k` of a checked grid (computed alone, so that a sweep need not
/// hold its times).
pub fn grid_time(g: &TimeGrid, k: usize) -> f64 {
    g.start + (g.end - g.start) * (k as f64 / g.steps as f64)
}

/// A grid's times as the integrator's output times, each from its index
/// by [`grid_time`] (the values a list of them would hold).
struct GridTimes<'a>(&'a TimeGrid);

impl OutputTimes for GridTimes<'_> {
    fn count(&self) -> usize {
        self.0.steps + 1
    }
    fn time(&self, k: usize) -> f64 {
        grid_time(self.0, k)
    }
}

/// The number of rows analysis `a` writes (once its grid is checked).
pub fn row_count(a: &AnalysisSpec) -> usize {
    match a {
        AnalysisSpec::Assemble { .. } | AnalysisSpec::Equilibrium { .. } => 1,
        // Known once the mechanism is linearised: at most 6 per body.
        AnalysisSpec::Modes { .. } => 1,
        AnalysisSpec::Campbell { speeds, .. } => speeds.len(),
        AnalysisSpec::Kinematics { time, .. }
        | AnalysisSpec::InverseDynamics { time, .. }
        | AnalysisSpec::ForwardDynamics { time, .. } => time.steps + 1,
    }
}

pub(crate) fn policy(r: RedundancySpec) -> RedundancyPolicy {
    match r {
        RedundancySpec::Error => RedundancyPolicy::Error,
        RedundancySpec::DropDependentRows => RedundancyPolicy::DropDependentRows,
    }
}

/// Checks what can be checked before running: names of analyses and plots,
/// grids, integrator settings, columns. Returns each analysis's recorder.
pub fn prepare(file: &ModelFile, built: &Built) -> Result<Vec<Recorder>> {
    let mut seen = std::collections::HashMap::new();
    let mut recorders = Vec::new();
    for (k, a) in file.analyses.iter().enumerate() {
        let path = format!("analyses[{k}]");
        if a.name().trim().is_empty() || a.name().contains(['/', '\\']) || a.name().starts_with('.')
        {
            return Err(invalid(
                format!("{path}.name"),
                "must be a plain file name (not empty, no '/', not starting with '.')",
            ));
        }
        if let Some(first) = seen.insert(a.name(), k) {
            return Err(invalid(
                format!("{path}.name"),
                format!("\"{}\" is already the name of analyses[{first}]", a.name()),
            ));
        }
        match a {
            AnalysisSpec::Equilibrium {
                time,
                max_iterations,
                ..
            } => {
                if !time.is_finite() {
                    return Err(invalid(format!("{path}.time"), "must be finite"));
                }
                equilibrium_options(&path, *max_iterations)?;
            }
            AnalysisSpec::Assemble { time, .. } | AnalysisSpec::Modes { time, .. } => {
                if !time.is_finite() {
                    return Err(invalid(format!("{path}.time"), "must be finite"));
                }
            }
            AnalysisSpec::Campbell {
                time,
                speeds,
                coordinates,
                driver,
                ..
            } => {
                if !time.is_finite() {
                    return Err(invalid(format!("{path}.time"), "must be finite"));
                }
                crate::campbell::check(&path, speeds, coordinates)?;
                crate::campbell::driver_of(file, built, &path, driver)?;
                crate::linear::linear_spec(built, &path, coordinates, &[], &[])?;
            }
            AnalysisSpec::Kinematics { time, .. } | AnalysisSpec::InverseDynamics { time, .. } => {
                check_grid(&format!("{path}.time"), time)?;
            }
            AnalysisSpec::ForwardDynamics {
                time,
                integrator,
                max_step,
                max_steps,
                ..
            } => {
                check_grid(&format!("{path}.time"), time)?;
                let opts = forward_options(&path, integrator, *max_step, *max_steps)?;
                check_step_count(&path, time, &opts)?;
            }
        }
        recorders.push(Recorder::new(file, built, a)?);
    }
    crate::visual::visuals(file, None)?;
    for (k, p) in file.plots.iter().enumerate() {
        let path = format!("plots[{k}]");
        if !p.file.ends_with(".svg") || p.file.contains(['/', '\\']) || p.file.starts_with('.') {
            return Err(invalid(
                format!("{path}.file"),
                format!(
                    "must be a plain file name ending in .svg, got \"{}\"",
                    p.file
                ),
            ));
        }
        // Each output file of a run has a name of its own.
        if let Some(first) = file.plots[..k].iter().position(|q| q.file == p.file) {
            return Err(invalid(
                format!("{path}.file"),
                format!("\"{}\" is already the file of plots[{first}]", p.file),
            ));
        }
        let Some(a) = file.analyses.iter().position(|a| a.name() == p.analysis) else {
            return Err(invalid(
                format!("{path}.analysis"),
                format!(
                    "no analysis named \"{}\"; analyses are: {}",
                    p.analysis,
                    file.analyses
                        .iter()
                        .map(|a| a.name())
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            ));
        };
        let columns = recorders[a].columns();
        let check = |field: String, c: &str| {
            if columns.iter().any(|x| x == c) {
                Ok(())
            } else {
                Err(invalid(
                    field,
                    format!(
                        "analysis \"{}\" has no column \"{c}\"; its columns are: {}",
                        p.analysis,
                        columns.join(", ")
                    ),
                ))
            }
        };
        check(format!("{path}.x"), &p.x)?;
        if p.y.is_empty() {
            return Err(invalid(format!("{path}.y"), "names no column"));
        }
        for (i, c) in p.y.iter().enumerate() {
            check(format!("{path}.y[{i}]"), c)?;
        }
    }
    Ok(recorders)
}

/// A number plain between 1e-4 and 1e7, else in exponent form.
fn short(x: f64) -> String {
    if x == 0.0 || (1e-4..1e7).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// Refuses a fixed step that cannot cross the time grid within the step
/// limit (the library would refuse it too, without the field's path).
fn check_step_count(path: &str, time: &TimeGrid, opts: &ForwardOptions) -> Result<()> {
    let (step, field) = match opts.integrator {
        Integrator::Rk4 { step } => (step, "integrator.step"),
        Integrator::GeneralizedAlpha {
            step,
            error_control: None,
            ..
        } => (step, "integrator.step"),
        _ => return Ok(()),
    };
    let (h, field) = if opts.max_step < step {
        (opts.max_step, "max_step")
    } else {
        (step, field)
    };
    let needed = (time.end - time.start) / h;
    if needed > opts.max_steps as f64 {
        return Err(invalid(
            format!("{path}.{field}"),
            format!(
                "a fixed step of {h:e} s takes {needed:.2e} steps over the {} s of the time grid, more than the limit of {} steps (max_steps in this analysis): take a larger step, a shorter time, or a larger max_steps",
                short(time.end - time.start),
                opts.max_steps
            ),
        ));
    }
    Ok(())
}

pub(crate) fn forward_options(
    path: &str,
    integrator: &IntegratorSpec,
    max_step: Option<f64>,
    max_steps: Option<usize>,
) -> Result<ForwardOptions> {
    let positive = |field: &str, v: f64| {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(invalid(
                format!("{path}.{field}"),
                format!("must be positive and finite, got {v}"),
            ))
        }
    };
    let integrator = match *integrator {
        IntegratorSpec::Rk4 { step } => Integrator::Rk4 {
            step: positive("integrator.step", step)?,
        },
        IntegratorSpec::DormandPrince {
            rtol,
            atol_length,
            atol_angle,
            initial_step,
            min_step,
        } => Integrator::DormandPrince {
            rtol: positive("integrator.rtol", rtol)?,
            atol_length: LengthTolerance::Relative(positive(
                "integrator.atol_length",
                atol_length,
            )?),
            atol_angle: positive("integrator.atol_angle", atol_angle)?,
            initial_step: positive("integrator.initial_step", initial_step)?,
            min_step: positive("integrator.min_step", min_step)?,
        },
        IntegratorSpec::GeneralizedAlpha {
            spectral_radius,
            step,
            ref error_control,
            newton,
        } => {
            if !(0.0..=1.0).contains(&spectral_radius) {
                return Err(invalid(
                    format!("{path}.integrator.spectral_radius"),
                    format!("must be in [0, 1], got {spectral_radius}"),
                ));
            }
            let error_control = match error_control {
                Some(ec) => {
                    let field = |f: &str| format!("integrator.error_control.{f}");
                    let rtol = positive(&field("rtol"), ec.rtol)?;
                    Some(ErrorControl {
                        rtol,
                        atol_length: LengthTolerance::Relative(positive(
                            &field("atol_length"),
                            ec.atol_length.unwrap_or(1e-3 * rtol),
                        )?),
                        atol_angle: positive(
                            &field("atol_angle"),
                            ec.atol_angle.unwrap_or(1e-3 * rtol),
                        )?,
                        min_step: positive(&field("min_step"), ec.min_step)?,
                    })
                }
                None => None,
            };
            Integrator::GeneralizedAlpha {
                spectral_radius,
                step: positive("integrator.step", step)?,
                error_control,
                newton: match newton {
                    NewtonSpec::Full => NewtonMethod::Full,
                    NewtonSpec::Modified => NewtonMethod::Modified,
                },
            }
        }
    };
    Ok(ForwardOptions {
        integrator,
        max_step: match max_step {
            Some(h) => positive("max_step", h)?,
            None => f64::INFINITY,
        },
        max_steps: match max_steps {
            Some(0) => return Err(invalid(format!("{path}.max_steps"), "must be at least 1")),
            Some(n) => n,
            None => DEFAULT_MAX_STEPS,
        },
        ..ForwardOptions::default()
    })
}

/// The initial state at time `t` (drivers' turns set there).
fn initial_state(model: &Model, t: f64) -> multibody::Result<State> {
    let mut s = State::initial(model);
    s.time = t;
    s.rebind(model)
}

/// Why [`solve_over_time`] ended early: the library's error, or the
/// output's own (a row that could not be written, say).
enum OverTimeError {
    Solver(multibody::MultibodyError),
    Output(crate::error::MbsError),
}

impl OverTimeError {
    /// The error as the command reports it, the library's through `failed`.
    fn into_error(
        self,
        failed: impl FnOnce(multibody::MultibodyError) -> crate::error::MbsError,
    ) -> crate::error::MbsError {
        match self {
            OverTimeError::Solver(e) => failed(e),
            OverTimeError::Output(e) => e,
        }
    }
}

/// Inverse dynamics at every time of `times` from `state` (assembled at the
/// first), each solution handed to `output`; an error of `output` stops the
/// run and is returned as it is.
fn solve_over_time<T: OutputTimes + ?Sized>(
    model: &Model,
    state: &mut State,
    ws: &mut Workspace,
    times: &T,
    mut output: impl FnMut(&Solution) -> Result<()>,
) -> std::result::Result<InverseOverTimeReport, OverTimeError> {
    let mut stopped = None;
    let run = inverse_dynamics_over_time(
        model,
        state,
        ws,
        &InverseOverTimeOptions::default(),
        times,
        |s| {
            output(&s.solution()).map_err(|e| {
                let why = e.to_string();
                stopped = Some(e);
                multibody::MultibodyError::Stopped(why.into())
            })
        },
    );
    match stopped {
        Some(e) => Err(OverTimeError::Output(e)),
        None => run.map_err(OverTimeError::Solver),
    }
}

/// The initial state of analysis `index` at time `t`: the model's, with
/// the consistent velocities of the file's initial conditions if it has
/// any; the given body velocities the projection changes are reported in
/// `facts` (`initial_velocity_changes`).
pub(crate) fn start_state(
    file: &ModelFile,
    built: &Built,
    index: usize,
    t: f64,
    redundancy: RedundancySpec,
    facts: &mut Vec<(String, serde_json::Value)>,
) -> Result<State> {
    let model = &built.model;
    let mut state = initial_state(model, t)
        .map_err(|e| analysis_error(index, file.analyses[index].name(), e))?;
    if crate::initial::gives_velocities(file) {
        let c =
            crate::initial::consistent_velocities(file, built, index, &state, policy(redundancy))?;
        if let Some((v, w)) = c.velocities {
            state.velocity_w = v;
            state.angular_velocity_b = w;
        }
        if !c.changes.is_empty() {
            facts.push((INITIAL_CHANGES.into(), c.changes.into()));
        }
    }
    Ok(state)
}

/// The fact of an analysis's summary that lists the given body velocities
/// its start changed (each also a warning of `mbs run`).
pub const INITIAL_CHANGES: &str = "initial_velocity_changes";

/// What one analysis reports beside its rows.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// Its type, as in the file.
    pub kind: &'static str,
    /// Facts for the summary (iterations, steps, dropped equations).
    pub facts: Vec<(String, serde_json::Value)>,
}

/// Runs analysis `index` of `file`, handing each row to `sink` as it is
/// computed (so that a long run holds one row, not its table);
/// `progress(done, total)` after each row. An error of `sink` ends the
/// analysis (forward dynamics integrates to its end first: the integrator
/// cannot be stopped from its output) and is returned as it is.
pub fn run_analysis(
    file: &ModelFile,
    built: &Built,
    recorder: &Recorder,
    index: usize,
    sink: &mut dyn FnMut(&[f64]) -> Result<()>,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Outcome> {
    let a = &file.analyses[index];
    let path = format!("analyses[{index}]");
    let model = &built.model;
    let failed = |source: multibody::MultibodyError| analysis_error(index, a.name(), source);
    let mut row = Vec::with_capacity(recorder.columns().len());
    let mut facts: Vec<(String, serde_json::Value)> = Vec::new();
    let mut ws = Workspace::new(model).map_err(failed)?;
    let started = std::time::Instant::now();
    let kind = match a {
        AnalysisSpec::Assemble {
            time, redundancy, ..
        } => {
            let mut state = start_state(file, built, index, *time, *redundancy, &mut facts)?;
            ws.set_redundancy(policy(*redundancy));
            let mut dropped = Vec::new();
            let report = solve_over_time(model, &mut state, &mut ws, &[*time], |sol| {
                dropped = sol
                    .assembly()
                    .map(|a| a.dropped.clone())
                    .unwrap_or_default();
                recorder.record(sol, None, &mut row).map_err(failed)?;
                sink(&row)
            })
            .map_err(|e| e.into_error(failed))?;
            facts.push(("iterations".into(), report.iterations.into()));
            facts.push((
                "dropped_equations".into(),
                dropped
                    .iter()
                    .map(|e| format!("{}[{}] ({})", e.element, e.row, e.description))
                    .collect::<Vec<_>>()
                    .into(),
            ));
            progress(1, 1);
            "assemble"
        }
        AnalysisSpec::Kinematics {
            time, redundancy, ..
        }
        | AnalysisSpec::InverseDynamics {
            time, redundancy, ..
        } => {
            check_grid(&format!("{path}.time"), time)?;
            let rows = time.steps + 1;
            let kinematic = matches!(a, AnalysisSpec::Kinematics { .. });
            let mut state = start_state(
                file,
                built,
                index,
                grid_time(time, 0),
                *redundancy,
                &mut facts,
            )?;
            ws.set_redundancy(policy(*redundancy));
            let mut dropped = 0;
            let mut done = 0;
            let report = solve_over_time(model, &mut state, &mut ws, &GridTimes(time), |sol| {
                if done == 0 {
                    dropped = sol.assembly().map_or(0, |a| a.dropped.len());
                    if kinematic {
                        let rank = model.equation_count() - dropped;
                        let free = model.coordinate_count() as i64 - rank as i64;
                        if free != 0 {
                            return Err(invalid(
                                format!("{path}.type"),
                                format!(
                                    "a kinematic analysis needs drivers that leave the mechanism no freedom; these leave {free} degree(s) of freedom (use inverse_dynamics or forward_dynamics)"
                                ),
                            ));
                        }
                    }
                }
                recorder.record(sol, None, &mut row).map_err(failed)?;
                sink(&row)?;
                done += 1;
                progress(done, rows);
                Ok(())
            })
            .map_err(|e| e.into_error(failed))?;
            facts.push(("newton_iterations".into(), report.iterations.into()));
            facts.push(("dropped_equations".into(), dropped.into()));
            if kinematic {
                "kinematics"
            } else {
                "inverse_dynamics"
            }
        }
        AnalysisSpec::Equilibrium {
            time,
            redundancy,
            max_iterations,
            ..
        } => {
            let options = equilibrium_options(&path, *max_iterations)?;
            let mut state = initial_state(model, *time).map_err(failed)?;
            ws.set_redundancy(policy(*redundancy));
            let report = equilibrium(model, &mut state, &mut ws, &options).map_err(failed)?;
            let sol = Solution::of(model, &state, &ws).map_err(failed)?;
            recorder.record(&sol, None, &mut row).map_err(failed)?;
            sink(&row)?;
            equilibrium_facts(&report, &mut facts);
            progress(1, 1);
            "equilibrium"
        }
        AnalysisSpec::Modes {
            time,
            redundancy,
            equilibrium: about_equilibrium,
            coordinates,
            inputs,
            outputs,
            ..
        } => {
            let spec = crate::linear::linear_spec(built, &path, coordinates, inputs, outputs)?;
            let mut state = initial_state(model, *time).map_err(failed)?;
            ws.set_redundancy(policy(*redundancy));
            if *about_equilibrium {
                let report =
                    equilibrium(model, &mut state, &mut ws, &EquilibriumOptions::default())
                        .map_err(failed)?;
                equilibrium_facts(&report, &mut facts);
            } else {
                assemble(model, &mut state, &mut ws, &AssemblyOptions::default())
                    .map_err(failed)?;
                let id = InverseDynamicsOptions::default();
                project_velocities(model, &mut state, &mut ws, &id).map_err(failed)?;
            }
            let (_, measures) = mode_columns(file, built)?;
            let shapes = measures.len();
            let mut options = LinearizeOptions {
                outputs: measures.into_iter().map(Into::into).collect(),
                coordinates: spec.coordinates.clone(),
                inputs: spec.inputs.clone(),
            };
            options.outputs.extend(spec.outputs.iter().cloned());
            let lin = linearize(model, &state, &mut ws, &options).map_err(failed)?;
            let found = modes(&lin).map_err(failed)?;
            let d = lin.dof();
            for (k, m) in found.iter().enumerate() {
                row.clear();
                row.extend_from_slice(&[
                    (k + 1) as f64,
                    m.frequency_hz,
                    m.damped_frequency_hz,
                    m.damping_ratio,
                    m.real,
                    m.imaginary,
                ]);
                let first = row.len();
                for i in 0..shapes {
                    row.push((0..d).map(|j| lin.c[(i, j)] * m.shape[j].0).sum());
                }
                let largest = row[first..].iter().fold(0.0f64, |a, x| a.max(x.abs()));
                if largest > 0.0 {
                    for x in &mut row[first..] {
                        *x /= largest;
                    }
                }
                sink(&row)?;
            }
            if !*about_equilibrium {
                facts.push(("degrees_of_freedom".into(), d.into()));
            }
            facts.push(("modes".into(), found.len().into()));
            if spec.requested() {
                facts.push((
                    "linear_model".into(),
                    crate::linear::linear_model_fact(&spec, &lin, shapes),
                ));
            }
            progress(1, 1);
            "modes"
        }
        AnalysisSpec::Campbell {
            driver,
            speeds,
            time,
            redundancy,
            coordinates,
            ..
        } => {
            let (di, unit) = crate::campbell::driver_of(file, built, &path, driver)?;
            let mut unstable = Vec::new();
            for (s, &speed) in speeds.iter().enumerate() {
                let f = crate::campbell::at_speed(file, di, speed);
                let b = build(&f, true)?;
                let spec = crate::linear::linear_spec(&b, &path, coordinates, &[], &[])?;
                let m = &b.model;
                let mut w = Workspace::new(m).map_err(failed)?;
                w.set_redundancy(policy(*redundancy));
                let mut scratch = Vec::new();
                let mut state = start_state(&f, &b, index, *time, *redundancy, &mut scratch)?;
                assemble(m, &mut state, &mut w, &AssemblyOptions::default()).map_err(failed)?;
                if let multibody::analysis::IndependentCoordinates::Chosen(measures) =
                    &spec.coordinates
                {
                    hold_coordinates(m, &mut state, &mut w, measures).map_err(failed)?;
                }
                let options = LinearizeOptions {
                    coordinates: spec.coordinates.clone(),
                    ..Default::default()
                };
                let lin = linearize(m, &state, &mut w, &options).map_err(failed)?;
                let found = modes(&lin).map_err(failed)?;
                crate::campbell::row(unit, speed, &found, coordinates.len(), &mut row);
                if found.iter().any(|m| m.real > 0.0) {
                    unstable.push(speed);
                }
                sink(&row)?;
                progress(s + 1, speeds.len());
            }
            facts.push(("degrees_of_freedom".into(), coordinates.len().into()));
            facts.push(("unstable_speeds".into(), unstable.into()));
            "campbell"
        }
        AnalysisSpec::ForwardDynamics {
            time,
            integrator,
            max_step,
            max_steps,
            redundancy,
            ..
        } => {
            check_grid(&format!("{path}.time"), time)?;
            ws.set_redundancy(policy(*redundancy));
            let opts = forward_options(&path, integrator, *max_step, *max_steps)?;
            let mut state = start_state(
                file,
                built,
                index,
                grid_time(time, 0),
                *redundancy,
                &mut facts,
            )?;
            let mut error = None;
            // The energy balance's drift from its first row, over the rows.
            let mut drift = EnergyDrift::default();
            // The output times are the grid's rule, not a list: memory does
            // not grow with the rows. Progress in millionths of the time grid, at every output and
            // every twentieth of a second in between.
            let span = time.end - time.start;
            let fraction = |t: f64| ((t - time.start) / span * 1e6).clamp(0.0, 1e6) as usize;
            let progress = std::cell::RefCell::new(progress);
            let mut shown = std::time::Instant::now();
            let report = simulate_with_progress(
                model,
                &mut state,
                &mut ws,
                &opts,
                &GridTimes(time),
                |sol, e| {
                    drift.add(e.balance());
                    let recorded = match recorder.record(sol, Some(e), &mut row) {
                        Ok(()) => sink(&row),
                        Err(x) => Err(failed(x)),
                    };
                    (progress.borrow_mut())(fraction(sol.time()), 1_000_000);
                    // A row that cannot be written stops the run there.
                    recorded.map_err(|x| {
                        let why = x.to_string();
                        error = Some(x);
                        multibody::MultibodyError::Stopped(why.into())
                    })
                },
                &mut |t| {
                    if shown.elapsed().as_millis() >= 50 {
                        shown = std::time::Instant::now();
                        (progress.borrow_mut())(fraction(t).min(999_999), 1_000_000);
                    }
                },
            );
            if let Some(e) = error {
                return Err(e);
            }
            let report = report.map_err(failed)?;
            facts.push(("steps".into(), report.steps.into()));
            facts.push(("rejected_steps".into(), report.rejected.into()));
            facts.push(("min_step_s".into(), report.min_step.into()));
            facts.push(("max_step_s".into(), report.max_step.into()));
            facts.push(("energy_balance_j".into(), report.energies.balance().into()));
            facts.push(("energy_drift_j".into(), drift.last.into()));
            facts.push(("max_energy_drift_j".into(), drift.largest.into()));
            facts.push(("evaluations".into(), report.evaluations.into()));
            facts.push(("factorizations".into(), report.factorizations.into()));
            facts.push(("linear_solves".into(), report.solves.into()));
            facts.push(("newton_iterations".into(), report.newton_iterations.into()));
            facts.push((
                "steps_placed_over_singular_positions".into(),
                report.placed_steps.into(),
            ));
            "forward_dynamics"
        }
    };
    facts.push(("run_time_s".into(), started.elapsed().as_secs_f64().into()));
    Ok(Outcome { kind, facts })
}

/// The drift of forward dynamics' energy balance (kinetic + potential -
/// works + dissipated, constant for an exact solution) from its value at
/// the first output row [J]: at the last row and the largest in magnitude.
#[derive(Debug, Default)]
struct EnergyDrift {
    first: Option<f64>,
    last: f64,
    largest: f64,
}

impl EnergyDrift {
    fn add(&mut self, balance: f64) {
        let first = *self.first.get_or_insert(balance);
        self.last = balance - first;
        if self.last.abs() > self.largest.abs() || self.last.is_nan() {
            self.largest = self.last;
        }
    }
}

/// The type of an analysis, as in the file.
pub fn analysis_kind(a: &AnalysisSpec) -> &'static str {
    match a {
        AnalysisSpec::Assemble { .. } => "assemble",
        AnalysisSpec::Kinematics { .. } => "kinematics",
        AnalysisSpec::InverseDynamics { .. } => "inverse_dynamics",
        AnalysisSpec::ForwardDynamics { .. } => "forward_dynamics",
        AnalysisSpec::Equilibrium { .. } => "equilibrium",
        AnalysisSpec::Modes { .. } => "modes",
        AnalysisSpec::Campbell { .. } => "campbell",
    }
}

/// An error when `file` has no analyses: a run would have nothing to do.
pub fn require_analyses(file: &ModelFile) -> Result<()> {
    if file.analyses.is_empty() {
        return Err(invalid(
            "analyses",
            "none given: there is nothing to run ([[analyses]] with its type, name and time)",
        ));
    }
    Ok(())
}

/// Builds `file` and runs every analysis in order, each table held in
/// memory (`mbs run` streams them to their files instead).
pub fn run_all(
    file: &ModelFile,
    progress: &mut dyn FnMut(&str, usize, usize),
) -> Result<Vec<AnalysisResult>> {
    let built = build(file, true)?;
    require_analyses(file)?;
    let recorders = prepare(file, &built)?;
    let mut results = Vec::with_capacity(recorders.len());
    for (k, r) in recorders.iter().enumerate() {
        let name = file.analyses[k].name().to_string();
        let mut values = Vec::new();
        let outcome = run_analysis(
            file,
            &built,
            r,
            k,
            &mut |row| {
                values.extend_from_slice(row);
                Ok(())
            },
            &mut |d, t| progress(&name, d, t),
        )?;
        progress(&name, 1, 1);
        results.push(AnalysisResult {
            name,
            kind: outcome.kind,
            columns: r.columns().to_vec(),
            values,
            facts: outcome.facts,
        });
    }
    Ok(results)
}
