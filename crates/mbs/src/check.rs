//! `mbs check`: what the mechanism is made of, its degrees of freedom by
//! the rank of its constraint equations and by the mobility formula, the
//! dependent (redundant) equations by name, and whether each joint's
//! reactions are unique.
//!
//! The rank comes from an assembly at the first analysis's start time (or
//! t = 0) that drops dependent equations instead of stopping at them; the
//! joints are assessed alone (without drivers) and with the drivers.

use crate::build::{build, Built};
use crate::error::{MbsError, Result};
use crate::run::prepare;
use crate::schema::{AnalysisSpec, ModelFile};
use multibody::analysis::{inverse_dynamics_over_time, InverseOverTimeOptions, RedundancyPolicy};
use multibody::output::Frame;
use multibody::{EquationRef, State};
use std::fmt;

/// Whether a joint's reaction is determined.
#[derive(Debug, Clone, PartialEq)]
pub struct JointReport {
    /// The joint's name.
    pub name: String,
    /// Its kind.
    pub kind: &'static str,
    /// Its number of equations.
    pub equations: usize,
    /// The bodies it acts on (reactions are assessed for two).
    pub bodies: usize,
    /// Which force components (in world) are unique.
    pub force_unique: [bool; 3],
    /// Which torque components are unique.
    pub torque_unique: [bool; 3],
    /// Whether it has a friction element (loaded by its reaction, which
    /// must then be unique).
    pub friction: bool,
}

/// The result of `mbs check`.
#[derive(Debug, Clone, PartialEq)]
pub struct CheckReport {
    /// The model's name.
    pub model: String,
    /// Moving bodies.
    pub bodies: usize,
    /// Markers (with those gears add).
    pub markers: usize,
    /// Joints, gears and couplers.
    pub joints: Vec<JointReport>,
    /// Drivers.
    pub drivers: usize,
    /// Forces.
    pub forces: usize,
    /// Analyses (none: `mbs run` has nothing to run).
    pub analyses: usize,
    /// Equations of the joints.
    pub joint_equations: usize,
    /// Equations of the drivers.
    pub driver_equations: usize,
    /// 6 bodies - joint equations.
    pub mobility_formula_dof: i64,
    /// 6 bodies - rank of the joint equations.
    pub rank_dof: i64,
    /// 6 bodies - rank of all equations: what the drivers leave free.
    pub free_dof_with_drivers: i64,
    /// Dependent equations of the joints.
    pub redundant: Vec<EquationRef>,
    /// Further dependent equations once the drivers are added.
    pub redundant_with_drivers: Vec<EquationRef>,
    /// The time of the assessment [s].
    pub time: f64,
}

fn start_time(file: &ModelFile) -> f64 {
    match file.analyses.first() {
        Some(
            AnalysisSpec::Assemble { time, .. }
            | AnalysisSpec::Equilibrium { time, .. }
            | AnalysisSpec::Modes { time, .. }
            | AnalysisSpec::Campbell { time, .. },
        ) => *time,
        Some(
            AnalysisSpec::Kinematics { time, .. }
            | AnalysisSpec::InverseDynamics { time, .. }
            | AnalysisSpec::ForwardDynamics { time, .. },
        ) => time.start,
        None => 0.0,
    }
    .clamp(-1e300, 1e300)
}

fn assess(built: &Built, t: f64) -> multibody::Result<(Vec<EquationRef>, Vec<JointReport>)> {
    let model = &built.model;
    let mut state = State::initial(model);
    state.time = t;
    let mut state = state.rebind(model)?;
    let mut ws =
        multibody::Workspace::new(model)?.with_redundancy(RedundancyPolicy::DropDependentRows);
    // One time: assembled there, velocities projected, solved.
    let mut assessed = None;
    let options = InverseOverTimeOptions::default();
    inverse_dynamics_over_time(model, &mut state, &mut ws, &options, &[t], |s| {
        let report = s.assembly();
        let sol = s.solution();
        let mut joints = Vec::new();
        for (id, j) in model.joint_ids().zip(model.joints()) {
            let (force_unique, torque_unique) = if j.bodies().len() == 2 {
                let r = sol.joint_reaction(id, Frame::World)?;
                (r.force_unique, r.torque_unique)
            } else {
                // A coupler's single multiplier is unique unless its equation was dropped.
                let dropped = report.dropped.iter().any(|e| e.element == j.name);
                ([!dropped; 3], [!dropped; 3])
            };
            joints.push(JointReport {
                name: j.name.clone(),
                kind: j.kind(),
                equations: j.equations().len(),
                bodies: j.bodies().len(),
                force_unique,
                torque_unique,
                friction: model.friction_of(id).is_some(),
            });
        }
        assessed = Some((report.dropped.clone(), joints));
        Ok(())
    })?;
    Ok(assessed.unwrap_or_default())
}

/// Checks a model file: builds it, checks its analyses and outputs, and
/// assesses its equations.
pub fn check(file: &ModelFile) -> Result<CheckReport> {
    let with = build(file, true)?;
    prepare(file, &with)?;
    crate::fmu::plan(file, &with)?;
    let without = build(file, false)?;
    let t = start_time(file);
    let failed = |what| {
        move |source| MbsError::Check {
            time: t,
            what,
            source: Box::new(source),
        }
    };
    let (redundant, _) = assess(&without, t).map_err(failed(" without its drivers"))?;
    let (all_dropped, joints) = assess(&with, t).map_err(failed(""))?;
    let m = &with.model;
    let n6 = 6 * m.bodies().len() as i64;
    let joint_equations: usize = m.joints().iter().map(|j| j.equations().len()).sum();
    let driver_equations = m.equation_count() - joint_equations;
    let redundant_with_drivers = all_dropped
        .into_iter()
        .filter(|e| {
            !redundant
                .iter()
                .any(|r| r.element == e.element && r.row == e.row)
        })
        .collect::<Vec<_>>();
    Ok(CheckReport {
        model: m.name().to_string(),
        bodies: m.bodies().len(),
        markers: m.markers().len(),
        drivers: m.drivers().len(),
        forces: m.forces().len(),
        analyses: file.analyses.len(),
        joint_equations,
        driver_equations,
        mobility_formula_dof: n6 - joint_equations as i64,
        rank_dof: n6 - (joint_equations - redundant.len()) as i64,
        free_dof_with_drivers: n6
            - (m.equation_count() - redundant.len() - redundant_with_drivers.len()) as i64,
        joints,
        redundant,
        redundant_with_drivers,
        time: t,
    })
}

/// "1 body", "3 bodies".
fn count(n: usize, one: &str, many: &str) -> String {
    format!("{n} {}", if n == 1 { one } else { many })
}

fn components(unique: &[bool; 3], name: &str) -> String {
    let axes = ["x", "y", "z"];
    let not: Vec<&str> = (0..3).filter(|&k| !unique[k]).map(|k| axes[k]).collect();
    if not.is_empty() {
        String::new()
    } else {
        format!("{name} {}", not.join(""))
    }
}

impl fmt::Display for CheckReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "model '{}': {}, {}, {}, {}, {}",
            self.model,
            count(self.bodies, "body", "bodies"),
            count(self.markers, "marker", "markers"),
            count(self.joints.len(), "joint", "joints"),
            count(self.drivers, "driver", "drivers"),
            count(self.forces, "force", "forces")
        )?;
        if self.analyses == 0 {
            writeln!(f, "analyses: none; `mbs run` has nothing to run")?;
        }
        writeln!(
            f,
            "equations: {} of the joints, {} of the drivers",
            self.joint_equations, self.driver_equations
        )?;
        let n6 = 6 * self.bodies;
        writeln!(
            f,
            "degrees of freedom of the joints: {} by rank (6 x {} - {} independent equations), {} by the mobility formula (6 x {} - {} equations)",
            self.rank_dof,
            self.bodies,
            self.joint_equations - self.redundant.len(),
            self.mobility_formula_dof,
            self.bodies,
            self.joint_equations
        )?;
        writeln!(
            f,
            "left free by the drivers: {} (6 x {} = {n6} coordinates)",
            self.free_dof_with_drivers, self.bodies
        )?;
        if self.redundant.is_empty() {
            writeln!(f, "redundant equations: none")?;
        } else {
            writeln!(
                f,
                "redundant equations ({}; run with redundancy = \"drop_dependent_rows\"):",
                self.redundant.len()
            )?;
            for e in &self.redundant {
                writeln!(f, "  {}[{}]: {}", e.element, e.row, e.description)?;
            }
        }
        for e in &self.redundant_with_drivers {
            writeln!(
                f,
                "  driver conflict: {}[{}]: {} depends on the joints' equations",
                e.element, e.row, e.description
            )?;
        }
        writeln!(f, "joints (reactions at t = {} s):", self.time)?;
        for j in &self.joints {
            let not_force = components(&j.force_unique, "force");
            let not_torque = components(&j.torque_unique, "torque");
            let verdict = if j.bodies != 2 {
                if j.force_unique[0] {
                    format!("acts on {} bodies; its multiplier is unique", j.bodies)
                } else {
                    format!("acts on {} bodies; its multiplier is not unique", j.bodies)
                }
            } else if not_force.is_empty() && not_torque.is_empty() {
                "reactions unique".to_string()
            } else {
                let parts: Vec<String> = [not_force, not_torque]
                    .into_iter()
                    .filter(|s| !s.is_empty())
                    .collect();
                let verdict = format!("not unique: {} (world)", parts.join(", "));
                if j.friction {
                    format!("{verdict}; so is the normal load of its friction")
                } else {
                    verdict
                }
            };
            let friction = if j.friction { ", friction" } else { "" };
            writeln!(
                f,
                "  {} ({}, {} equations{friction}): {verdict}",
                j.name, j.kind, j.equations
            )?;
        }
        Ok(())
    }
}
