//! The JSON summary of a run: peaks with the angle where they occur, means over
//! the revolution, the work balance (the paper's check 1) and the steam phases.

use crate::revolution::Revolution;
use serde::Serialize;
use std::collections::BTreeMap;

/// Extremes and mean of one quantity over the revolution.
#[derive(Debug, Clone, Serialize)]
pub struct Extremes {
    /// Largest value.
    pub max: f64,
    /// Shaft angle of the largest value [deg].
    pub max_at_phi_deg: f64,
    /// Smallest value.
    pub min: f64,
    /// Shaft angle of the smallest value [deg].
    pub min_at_phi_deg: f64,
    /// Mean over the steps.
    pub mean: f64,
}

fn extremes(phi_deg: &[f64], v: &[f64]) -> Extremes {
    let (mut imax, mut imin) = (0, 0);
    for (i, x) in v.iter().enumerate() {
        if *x > v[imax] {
            imax = i;
        }
        if *x < v[imin] {
            imin = i;
        }
    }
    Extremes {
        max: v[imax],
        max_at_phi_deg: phi_deg[imax],
        min: v[imin],
        min_at_phi_deg: phi_deg[imin],
        mean: v.iter().sum::<f64>() / v.len().max(1) as f64,
    }
}

/// The work balance over one revolution.
#[derive(Debug, Clone, Serialize)]
pub struct WorkBalance {
    /// Steam work on all pistons, the closed-form integral of p dV [J].
    pub steam_work_j: f64,
    /// Work of the brake torque, sum of T_zz dphi over the steps [J].
    pub brake_work_j: f64,
    /// |steam + brake| / max(|steam|, 1 J); converges to 0 (first order) with the step count.
    pub relative_error: f64,
}

/// The summary file.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    /// Shaft speed [rpm].
    pub speed_rpm: f64,
    /// Filling angle [deg], null for no steam.
    pub filling_deg: Option<f64>,
    /// Steps per revolution.
    pub steps: usize,
    /// Extremes of the main outputs (keys are CSV column names, or `*_magnitude_n`).
    pub quantities: BTreeMap<String, Extremes>,
    /// Work balance.
    pub work_balance: WorkBalance,
    /// Steam phase boundaries of cylinder 1 as shaft angles [deg] (null without steam).
    pub phase_boundaries_deg: Option<BTreeMap<String, f64>>,
    /// Sign conventions of the outputs.
    pub conventions: &'static str,
}

/// Builds the summary of a revolution.
pub fn summarize(rev: &Revolution) -> Summary {
    let steam = crate::steam::SteamModel::from_params(&rev.params).ok();
    let phi: Vec<f64> = rev.steps.iter().map(|s| s.phi_rad.to_degrees()).collect();
    let mut q = BTreeMap::new();
    let mut add = |name: String, v: Vec<f64>| {
        q.insert(name, extremes(&phi, &v));
    };
    let n = rev.steps.first().map_or(0, |s| s.pressure_pa.len());
    for i in 0..n {
        let k = i + 1;
        add(
            format!("piston{k}_lateral_radial_n"),
            rev.steps.iter().map(|s| s.lateral_radial_n[i]).collect(),
        );
        add(
            format!("piston{k}_lateral_tangential_n"),
            rev.steps
                .iter()
                .map(|s| s.lateral_tangential_n[i])
                .collect(),
        );
        add(
            format!("piston{k}_lateral_magnitude_n"),
            rev.steps
                .iter()
                .map(|s| s.lateral_radial_n[i].hypot(s.lateral_tangential_n[i]))
                .collect(),
        );
        add(
            format!("piston{k}_vz_mps"),
            rev.steps.iter().map(|s| s.piston_vz_mps[i]).collect(),
        );
        add(
            format!("p{k}_pa"),
            rev.steps.iter().map(|s| s.pressure_pa[i]).collect(),
        );
    }
    add(
        "brake_torque_nm".into(),
        rev.steps.iter().map(|s| s.brake_torque_nm).collect(),
    );
    add(
        "gear_tooth_force_n".into(),
        rev.steps.iter().map(|s| s.gear_tooth_force_n).collect(),
    );
    add(
        "shaft_bearing_magnitude_n".into(),
        rev.steps
            .iter()
            .map(|s| s.shaft_bearing_force_n.norm())
            .collect(),
    );
    add(
        "shaft_bearing_moment_magnitude_nm".into(),
        rev.steps
            .iter()
            .map(|s| s.shaft_bearing_moment_nm.norm())
            .collect(),
    );
    add(
        "plate_bearing_magnitude_n".into(),
        rev.steps
            .iter()
            .map(|s| s.plate_bearing_force_n.norm())
            .collect(),
    );
    add(
        "plate_bearing_moment_magnitude_nm".into(),
        rev.steps
            .iter()
            .map(|s| s.plate_bearing_moment_nm.norm())
            .collect(),
    );
    let phase_boundaries_deg = steam
        .as_ref()
        .and_then(|s| s.phase_boundaries_shaft_rad(0))
        .map(|b| {
            BTreeMap::from([
                (
                    "end_of_filling".to_string(),
                    b.end_of_filling_rad.to_degrees(),
                ),
                ("steam_outlet".to_string(), b.steam_outlet_rad.to_degrees()),
                (
                    "start_of_recompression".to_string(),
                    b.start_of_recompression_rad.to_degrees(),
                ),
                (
                    "end_of_recompression".to_string(),
                    b.end_of_recompression_rad.to_degrees(),
                ),
            ])
        });
    Summary {
        speed_rpm: rev.params.operation.speed_rpm,
        filling_deg: rev.params.operation.filling_deg,
        steps: rev.steps.len(),
        quantities: q,
        work_balance: WorkBalance {
            steam_work_j: rev.steam_work_j,
            brake_work_j: rev.brake_work_j,
            relative_error: rev.work_balance_error(),
        },
        phase_boundaries_deg,
        conventions: "SI units, ground frame N (z along the shaft toward the cylinder head). Lateral force: ON the piston BY the cylinder, radial outward, tangential toward increasing theta. brake_torque_nm: ON the shaft BY the brake about +z. gear_tooth_force_n: ON the plate BY the crank-case gear at the pitch point along Rz(phi) e_x. Bearing forces: ON the shaft BY the ground and ON the plate BY the shaft, at O. Joint columns {joint}_f*: ON the joint's first body BY its second.",
    }
}

/// The summary as pretty JSON.
pub fn to_json(summary: &Summary) -> Result<Vec<u8>, crate::ExpanderError> {
    serde_json::to_vec_pretty(summary)
        .map_err(|e| crate::ExpanderError::Output(format!("JSON: {e}")))
}
