//! The paper's figures from revolutions: Figure 8 (lateral piston force loci
//! without steam), Figure 9 (pressure with phase markers over lateral force
//! loci for three filling angles) and the brake torque over a revolution.

use super::plot::{write_figure, MarkerShape, Markers, Panel, Series};
use crate::revolution::Revolution;
use crate::steam::SteamModel;
use crate::ExpanderError;
use std::path::Path;

fn out(e: String) -> ExpanderError {
    ExpanderError::Output(e)
}

/// A short label of a case, e.g. "2000 rpm, fill 45 deg".
pub fn case_label(rev: &Revolution) -> String {
    let o = &rev.params.operation;
    match o.filling_deg {
        Some(f) => format!("{} rpm, fill {} deg", o.speed_rpm, f),
        None => format!("{} rpm, no steam", o.speed_rpm),
    }
}

fn lateral_locus(rev: &Revolution, piston: usize, label: String) -> Series {
    Series {
        label,
        points: rev
            .steps
            .iter()
            .map(|s| (s.lateral_radial_n[piston], s.lateral_tangential_n[piston]))
            .chain(
                // close the loop
                rev.steps
                    .first()
                    .map(|s| (s.lateral_radial_n[piston], s.lateral_tangential_n[piston])),
            )
            .collect(),
    }
}

/// Figure 8: lateral force on piston 1, radial against tangential, one loop per case.
pub fn figure8(path: &Path, revs: &[&Revolution]) -> Result<(), ExpanderError> {
    let panel = Panel {
        title: "Lateral force ON piston 1 BY its cylinder, no steam".into(),
        x_label: "radial force [N] (outward)".into(),
        y_label: "tangential force [N]".into(),
        series: revs
            .iter()
            .map(|r| lateral_locus(r, 0, format!("{} rpm", r.params.operation.speed_rpm)))
            .collect(),
        markers: Vec::new(),
        equal_aspect: true,
    };
    write_figure(
        path,
        "Figure 8: lateral piston force over one revolution",
        1,
        1,
        &[panel],
        900,
        800,
    )
    .map_err(out)
}

fn phase_markers(rev: &Revolution, steam: &SteamModel) -> Vec<Markers> {
    // Cylinder 1's crank angle is the shaft angle; unwrapped, TDC at 360 deg.
    let Some(b) = steam.phase_boundaries() else {
        return Vec::new();
    };
    let at = |phi: f64| {
        let p = steam.cylinder_pressure_pa(phi, 0);
        (phi.to_degrees(), p)
    };
    let _ = rev;
    vec![
        Markers {
            label: "end of filling".into(),
            shape: MarkerShape::Circle,
            points: vec![at(b.end_of_filling_rad)],
        },
        Markers {
            label: "steam outlet".into(),
            shape: MarkerShape::Rhomb,
            points: vec![(
                b.steam_outlet_rad.to_degrees(),
                steam.cylinder_pressure_pa(b.steam_outlet_rad - 1e-9, 0),
            )],
        },
        Markers {
            label: "start of recompression".into(),
            shape: MarkerShape::Square,
            points: vec![at(b.start_of_recompression_rad)],
        },
        Markers {
            label: "end of recompression".into(),
            shape: MarkerShape::Diamond,
            points: vec![(
                b.end_of_recompression_rad.to_degrees(),
                steam.cylinder_pressure_pa(b.end_of_recompression_rad - 1e-9, 0),
            )],
        },
    ]
}

fn lateral_markers(rev: &Revolution, steam: &SteamModel) -> Vec<Markers> {
    let Some(b) = steam.phase_boundaries_shaft_rad(0) else {
        return Vec::new();
    };
    let steps = rev.steps.len();
    let at = |phi: f64| {
        let k = ((phi / std::f64::consts::TAU * steps as f64).round() as usize) % steps.max(1);
        let s = &rev.steps[k];
        vec![(s.lateral_radial_n[0], s.lateral_tangential_n[0])]
    };
    vec![
        Markers {
            label: "end of filling".into(),
            shape: MarkerShape::Circle,
            points: at(b.end_of_filling_rad),
        },
        Markers {
            label: "steam outlet".into(),
            shape: MarkerShape::Rhomb,
            points: at(b.steam_outlet_rad),
        },
        Markers {
            label: "start of recompression".into(),
            shape: MarkerShape::Square,
            points: at(b.start_of_recompression_rad),
        },
        Markers {
            label: "end of recompression".into(),
            shape: MarkerShape::Diamond,
            points: at(b.end_of_recompression_rad),
        },
    ]
}

/// Figure 9: top, the pressure in cylinder 1 against the shaft angle for each
/// filling case with the phase markers; bottom, the lateral force on piston 1,
/// with the no-steam loop of the same speed for reference.
pub fn figure9(
    path: &Path,
    fills: &[&Revolution],
    no_steam: Option<&Revolution>,
) -> Result<(), ExpanderError> {
    let mut top = Vec::new();
    let mut bottom = Vec::new();
    for rev in fills {
        let steam = SteamModel::from_params(&rev.params)?;
        top.push(Panel {
            title: case_label(rev),
            x_label: "shaft angle [deg]".into(),
            y_label: "pressure p1 [Pa]".into(),
            series: vec![Series {
                label: "cylinder 1".into(),
                points: rev
                    .steps
                    .iter()
                    .map(|s| (s.phi_rad.to_degrees(), s.pressure_pa[0]))
                    .collect(),
            }],
            markers: phase_markers(rev, &steam),
            equal_aspect: false,
        });
        let mut series = vec![lateral_locus(rev, 0, "with steam".into())];
        if let Some(ns) = no_steam {
            series.push(lateral_locus(ns, 0, "no steam".into()));
        }
        bottom.push(Panel {
            title: format!("lateral force, {}", case_label(rev)),
            x_label: "radial force [N]".into(),
            y_label: "tangential force [N]".into(),
            series,
            markers: lateral_markers(rev, &steam),
            equal_aspect: true,
        });
    }
    let cols = fills.len().max(1);
    top.extend(bottom);
    write_figure(
        path,
        "Figure 9: cylinder pressure (top) and lateral piston force (bottom)",
        2,
        cols,
        &top,
        600 * cols as u32,
        1100,
    )
    .map_err(out)
}

/// The brake torque T_zz over a revolution, one line per case.
pub fn brake_torque(path: &Path, revs: &[&Revolution]) -> Result<(), ExpanderError> {
    let panel = Panel {
        title: "Torque ON the shaft BY the brake about +z".into(),
        x_label: "shaft angle [deg]".into(),
        y_label: "brake torque T_zz [N m]".into(),
        series: revs
            .iter()
            .map(|r| Series {
                label: case_label(r),
                points: r
                    .steps
                    .iter()
                    .map(|s| (s.phi_rad.to_degrees(), s.brake_torque_nm))
                    .collect(),
            })
            .collect(),
        markers: Vec::new(),
        equal_aspect: false,
    };
    write_figure(
        path,
        "Brake torque over one revolution",
        1,
        1,
        &[panel],
        1000,
        650,
    )
    .map_err(out)
}
