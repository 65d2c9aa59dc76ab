//! The figures of a tribology run: each contact's load against its sliding
//! speed over the revolution (the contact's own "Figure 8"), PV over the
//! revolution, and a bar chart of the energy each group of interfaces
//! dissipates per revolution. Interfaces of one `[tribology]` table (the
//! five skirts, ...) share a panel, one line each. Loads are plotted in kN
//! and PV in MPa m/s (the CSVs keep N and Pa m/s).

use super::contact::{ContactSample, Contacts};
use super::cycle::CycleSummary;
use crate::error::{short_number, ExpanderError};
use crate::params::ExpanderParams;
use crate::report::figures::MAX_TRACE_POINTS;
use crate::report::plot::{render, render_bars, Panel, Series};
use crate::revolution::StepRecord;

/// The panel title of a group of interfaces.
fn group_title(group: &str) -> &'static str {
    match group {
        "shaft_bearing" => "shaft bearing (shaft / crank case)",
        "plate_bearing" => "plate bearing (plate / shaft)",
        "gear_mesh" => "gear mesh (plate / crank case)",
        "piston_cylinder" => "piston skirts in their cylinders",
        "rod_plate_ball" => "rod balls in the plate",
        "rod_piston_ball" => "rod balls in the pistons",
        _ => "interface",
    }
}

/// One interface's points: (phi [deg], sliding speed [m/s], load [kN], PV [MPa m/s]).
#[derive(Debug, Clone)]
struct Trace {
    name: String,
    group: &'static str,
    points: Vec<[f64; 4]>,
}

/// What the figures plot, kept as the steps stream by (at most
/// [`MAX_TRACE_POINTS`] points per interface).
#[derive(Debug, Clone)]
pub struct Traces {
    case: String,
    stride: usize,
    step: usize,
    traces: Vec<Trace>,
}

impl Traces {
    /// Empty traces of the case `params`.
    pub fn new(params: &ExpanderParams) -> Self {
        let o = &params.operation;
        let rpm = short_number(o.speed_rpm, 6);
        let case = match o.filling_deg {
            Some(f) => format!("{rpm} rpm, fill {} deg", short_number(f, 6)),
            None => format!("{rpm} rpm, no steam"),
        };
        Traces {
            case,
            stride: o.steps_per_revolution.max(1).div_ceil(MAX_TRACE_POINTS),
            step: 0,
            traces: Vec::new(),
        }
    }

    /// Adds the next step.
    pub fn add(&mut self, rec: &StepRecord, contacts: &Contacts, samples: &[ContactSample]) {
        if self.traces.is_empty() {
            self.traces = contacts
                .interfaces()
                .iter()
                .map(|i| Trace {
                    name: i.name.clone(),
                    group: i.group,
                    points: Vec::new(),
                })
                .collect();
        }
        if self.step % self.stride == 0 {
            for (t, s) in self.traces.iter_mut().zip(samples) {
                t.points.push([
                    rec.phi_rad.to_degrees(),
                    s.sliding_speed_mps,
                    s.normal_load_n * 1e-3,
                    s.pv_pa_mps * 1e-6,
                ]);
            }
        }
        self.step += 1;
    }

    /// The groups in order of appearance, each with its traces.
    fn groups(&self) -> Vec<(&'static str, Vec<&Trace>)> {
        let mut out: Vec<(&'static str, Vec<&Trace>)> = Vec::new();
        for t in &self.traces {
            match out.iter_mut().find(|g| g.0 == t.group) {
                Some(g) => g.1.push(t),
                None => out.push((t.group, vec![t])),
            }
        }
        out
    }

    fn figure(
        &self,
        title: &str,
        x: usize,
        y: usize,
        close: bool,
        labels: (&str, &str),
    ) -> Result<Vec<u8>, ExpanderError> {
        let panels: Vec<Panel> = self
            .groups()
            .into_iter()
            .map(|(group, traces)| {
                // A speed constant but for round-off (a bearing at constant
                // shaft speed) is drawn as one: a vertical locus.
                let xs = traces.iter().flat_map(|t| t.points.iter().map(|p| p[x]));
                let (lo, hi) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                    (lo.min(v), hi.max(v))
                });
                let constant = hi - lo <= 1e-9 * hi.abs();
                let at = |p: &[f64; 4]| if constant { 0.5 * (lo + hi) } else { p[x] };
                Panel {
                    title: group_title(group).into(),
                    x_label: labels.0.into(),
                    y_label: labels.1.into(),
                    series: traces
                        .iter()
                        .map(|t| Series {
                            label: if traces.len() > 1 {
                                t.name.clone()
                            } else {
                                String::new()
                            },
                            points: t
                                .points
                                .iter()
                                .chain(t.points.first().filter(|_| close))
                                .map(|p| (at(p), p[y]))
                                .collect(),
                            shape: None,
                        })
                        .collect(),
                    equal_aspect: false,
                }
            })
            .collect();
        let cols = 2;
        let rows = panels.len().div_ceil(cols).max(1);
        render(
            &format!("{title}, {}", self.case),
            rows,
            cols,
            &panels,
            1200,
            420 * rows as u32,
        )
        .map(String::into_bytes)
        .map_err(|e| ExpanderError::Output(format!("figure \"{title}\": {e}")))
    }

    /// Normal load against sliding speed over the revolution, per interface.
    pub fn load_against_speed(&self) -> Result<Vec<u8>, ExpanderError> {
        self.figure(
            "Contact load against sliding speed over one revolution",
            1,
            2,
            true,
            ("sliding speed [m/s]", "normal load [kN]"),
        )
    }

    /// PV over the revolution, per interface.
    pub fn pv_over_revolution(&self) -> Result<Vec<u8>, ExpanderError> {
        self.figure(
            "Contact pressure times sliding speed",
            0,
            3,
            false,
            ("shaft angle [deg]", "PV [MPa m/s]"),
        )
    }
}

/// The energy dissipated per revolution by each group of interfaces (the
/// sum over its interfaces), as a bar chart.
pub fn losses(summary: &CycleSummary) -> Result<Vec<u8>, ExpanderError> {
    let mut bars: Vec<(String, f64)> = Vec::new();
    let mut groups: Vec<&str> = Vec::new();
    for i in &summary.interfaces {
        match groups.iter().position(|g| *g == i.group) {
            Some(k) => bars[k].1 += i.dissipated_energy_j,
            None => {
                groups.push(i.group);
                bars.push((String::new(), i.dissipated_energy_j));
            }
        }
    }
    for (bar, group) in bars.iter_mut().zip(&groups) {
        let n = summary
            .interfaces
            .iter()
            .filter(|i| i.group == *group)
            .count();
        bar.0 = match n {
            1 => group.replace('_', " "),
            n => format!("{} (x{n})", group.replace('_', " ")),
        };
    }
    let efficiency = summary.mechanical_efficiency.map_or(String::new(), |e| {
        format!(", mechanical efficiency {}", short_number(e, 4))
    });
    let title = format!(
        "Friction loss per revolution: {} J{efficiency}",
        short_number(summary.friction_loss_j, 4)
    );
    render_bars(&title, "energy per revolution [J]", &bars, 1100, 600)
        .map(String::into_bytes)
        .map_err(|e| ExpanderError::Output(format!("figure \"{title}\": {e}")))
}
