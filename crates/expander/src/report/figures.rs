//! The paper's figures: Figure 8 (lateral piston force loci without steam),
//! Figure 9 (pressure with phase markers over lateral force loci for three
//! filling angles) and the brake torque over a revolution. Each case's
//! [`Trace`] keeps what they plot as the records stream by: at most
//! [`MAX_TRACE_POINTS`] points per revolution (every step up to that many).
//! Pressures are plotted in MPa (the CSV keeps Pa).

use super::plot::{render, MarkerShape, Panel, Series};
use crate::error::{short_number, ExpanderError};
use crate::params::ExpanderParams;
use crate::revolution::StepRecord;
use crate::steam::{PhaseBoundaries, SteamModel};
use std::f64::consts::TAU;

/// The most points a trace keeps per revolution.
pub const MAX_TRACE_POINTS: usize = 3600;

/// The markers of the phase boundaries, in the order of [`PhaseBoundaries::NAMES`].
const SHAPES: [MarkerShape; 4] = [
    MarkerShape::Circle,
    MarkerShape::Rhomb,
    MarkerShape::Square,
    MarkerShape::Diamond,
];

/// Markers at the phase boundaries, one point (or none) each.
fn phase_markers(points: impl IntoIterator<Item = Option<(f64, f64)>>) -> Vec<Series> {
    let names = PhaseBoundaries::NAMES.map(|n| n.replace('_', " "));
    (names.into_iter().zip(SHAPES).zip(points))
        .map(|((label, shape), p)| Series {
            label,
            points: p.into_iter().collect(),
            shape: Some(shape),
        })
        .collect()
}

/// What the figures plot of one case.
#[derive(Debug, Clone)]
pub struct Trace {
    params: ExpanderParams,
    stride: usize,
    step: usize,
    /// (phi [deg], p1 [MPa], lateral radial 1 [N], lateral tangential 1 [N], T_zz [N m]).
    points: Vec<[f64; 5]>,
    /// The step indices nearest to cylinder 1's phase boundaries, and the
    /// lateral force there once reached.
    marks: Vec<(usize, Option<(f64, f64)>)>,
}

impl Trace {
    /// An empty trace of the case `params`.
    pub fn new(params: &ExpanderParams) -> Self {
        let steps = params.operation.steps_per_revolution.max(1);
        let marks = SteamModel::from_params(params)
            .phase_boundaries_shaft_rad(0)
            .map(|b| {
                b.angles()
                    .map(|phi| (((phi / TAU * steps as f64).round() as usize) % steps, None))
                    .to_vec()
            })
            .unwrap_or_default();
        Trace {
            params: params.clone(),
            stride: steps.div_ceil(MAX_TRACE_POINTS),
            step: 0,
            points: Vec::new(),
            marks,
        }
    }

    /// Adds the next step's record.
    pub fn add(&mut self, s: &StepRecord) {
        let lateral = (s.lateral_radial_n[0], s.lateral_tangential_n[0]);
        for m in &mut self.marks {
            if m.0 == self.step {
                m.1 = Some(lateral);
            }
        }
        if self.step % self.stride == 0 {
            self.points.push([
                s.phi_rad.to_degrees(),
                s.pressure_pa[0] * 1e-6,
                lateral.0,
                lateral.1,
                s.brake_torque_nm,
            ]);
        }
        self.step += 1;
    }

    /// A short label of the case, e.g. "2000 rpm, fill 45 deg".
    pub fn label(&self) -> String {
        let o = &self.params.operation;
        let rpm = short_number(o.speed_rpm, 6);
        match o.filling_deg {
            Some(f) => format!("{rpm} rpm, fill {} deg", short_number(f, 6)),
            None => format!("{rpm} rpm, no steam"),
        }
    }

    fn series(&self, label: String, x: usize, y: usize, close: bool) -> Series {
        let first = self.points.first().filter(|_| close);
        Series {
            label,
            points: self
                .points
                .iter()
                .chain(first)
                .map(|p| (p[x], p[y]))
                .collect(),
            shape: None,
        }
    }

    fn lateral_locus(&self, label: String) -> Series {
        self.series(label, 2, 3, true)
    }
}

fn svg(
    title: &str,
    rows: usize,
    cols: usize,
    panels: &[Panel],
    w: u32,
    h: u32,
) -> Result<Vec<u8>, ExpanderError> {
    render(title, rows, cols, panels, w, h)
        .map(String::into_bytes)
        .map_err(|e| ExpanderError::Output(format!("figure \"{title}\": {e}")))
}

/// Figure 8: lateral force on piston 1, radial against tangential, one loop per case.
pub fn figure8(cases: &[&Trace]) -> Result<Vec<u8>, ExpanderError> {
    let panel = Panel {
        title: "Lateral force ON piston 1 BY its cylinder, no steam".into(),
        x_label: "radial force [N] (outward)".into(),
        y_label: "tangential force [N]".into(),
        series: cases
            .iter()
            .map(|c| {
                c.lateral_locus(format!(
                    "{} rpm",
                    short_number(c.params.operation.speed_rpm, 6)
                ))
            })
            .collect(),
        equal_aspect: true,
    };
    svg(
        "Figure 8: lateral piston force over one revolution",
        1,
        1,
        &[panel],
        900,
        800,
    )
}

/// Figure 9: top, the pressure in cylinder 1 against the shaft angle for each
/// filling case with the phase markers; bottom, the lateral force on piston 1,
/// with the no-steam loop of the same speed for reference.
pub fn figure9(fills: &[&Trace], no_steam: Option<&Trace>) -> Result<Vec<u8>, ExpanderError> {
    let mut top = Vec::new();
    let mut bottom = Vec::new();
    for c in fills {
        let steam = SteamModel::from_params(&c.params);
        // Cylinder 1's crank angle is the shaft angle; the outlet and the end
        // of recompression show the pressure just before the jump.
        let pressure_marks = steam.phase_boundaries().map_or(Vec::new(), |b| {
            let at = |(phi, before): (f64, f64)| {
                Some((
                    phi.to_degrees(),
                    steam.cylinder_pressure_pa(phi - before, 0) * 1e-6,
                ))
            };
            phase_markers(b.angles().into_iter().zip([0.0, 1e-9, 0.0, 1e-9]).map(at))
        });
        top.push(Panel {
            title: c.label(),
            x_label: "shaft angle [deg]".into(),
            y_label: "pressure p1 [MPa]".into(),
            series: [
                vec![c.series("cylinder 1".into(), 0, 1, false)],
                pressure_marks,
            ]
            .concat(),
            equal_aspect: false,
        });
        let mut series = vec![c.lateral_locus("with steam".into())];
        series.extend(no_steam.map(|n| n.lateral_locus("no steam".into())));
        series.extend(phase_markers(c.marks.iter().map(|m| m.1)));
        bottom.push(Panel {
            title: format!("lateral force, {}", c.label()),
            x_label: "radial force [N]".into(),
            y_label: "tangential force [N]".into(),
            series,
            equal_aspect: true,
        });
    }
    let cols = fills.len().max(1);
    top.extend(bottom);
    svg(
        "Figure 9: cylinder pressure (top) and lateral piston force (bottom)",
        2,
        cols,
        &top,
        600 * cols as u32,
        1100,
    )
}

/// The brake torque T_zz over a revolution, one line per case.
pub fn brake_torque(cases: &[&Trace]) -> Result<Vec<u8>, ExpanderError> {
    let panel = Panel {
        title: "Torque ON the shaft BY the brake about +z".into(),
        x_label: "shaft angle [deg]".into(),
        y_label: "brake torque T_zz [N m]".into(),
        series: cases
            .iter()
            .map(|c| c.series(c.label(), 0, 4, false))
            .collect(),
        equal_aspect: false,
    };
    svg(
        "Brake torque over one revolution",
        1,
        1,
        &[panel],
        1000,
        650,
    )
}
