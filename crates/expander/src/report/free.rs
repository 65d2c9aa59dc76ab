//! Files of a free run: speed samples (CSV), per-revolution mean speed and
//! ripple (JSON), and the speed against the shaft angle (SVG).

use super::plot::{write_figure, Panel, Series};
use crate::free_running::FreeRun;
use crate::ExpanderError;
use std::f64::consts::TAU;
use std::path::Path;

/// CSV: `time_s, phi_deg, speed_rpm, brake_torque_nm`.
pub fn to_csv(run: &FreeRun) -> Result<Vec<u8>, ExpanderError> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let e = |e: csv::Error| ExpanderError::Output(format!("CSV: {e}"));
    w.write_record(["time_s", "phi_deg", "speed_rpm", "brake_torque_nm"])
        .map_err(e)?;
    for s in &run.samples {
        w.write_record(
            [
                s.time_s,
                s.phi_rad.to_degrees(),
                s.omega_rad_s * 60.0 / TAU,
                s.brake_torque_nm,
            ]
            .map(|v| format!("{v:.10e}")),
        )
        .map_err(e)?;
    }
    w.into_inner()
        .map_err(|e| ExpanderError::Output(format!("CSV: {e}")))
}

#[derive(serde::Serialize)]
struct FreeSummary<'a> {
    filling_deg: Option<f64>,
    start_speed_rpm: f64,
    flywheel_inertia_kgm2: f64,
    brake: crate::params::BrakeLaw,
    integration_steps: usize,
    energy_balance_error_j: f64,
    revolutions: &'a [crate::free_running::RevolutionSpeed],
}

/// JSON: per-revolution mean speed and ripple.
pub fn to_json(run: &FreeRun) -> Result<Vec<u8>, ExpanderError> {
    let fr = &run.params.free_running;
    let s = FreeSummary {
        filling_deg: run.params.operation.filling_deg,
        start_speed_rpm: fr.start_speed_rpm,
        flywheel_inertia_kgm2: fr.flywheel_inertia_kgm2,
        brake: fr.brake,
        integration_steps: run.steps,
        energy_balance_error_j: run.energy_balance_error_j,
        revolutions: &run.revolutions,
    };
    serde_json::to_vec_pretty(&s).map_err(|e| ExpanderError::Output(format!("JSON: {e}")))
}

/// The speed against the shaft angle within the revolution, one line per revolution.
pub fn speed_plot(path: &Path, run: &FreeRun) -> Result<(), ExpanderError> {
    let n = run.revolutions.len().max(1);
    let mut series: Vec<Series> = (0..n)
        .map(|k| Series {
            label: format!("revolution {}", k + 1),
            points: Vec::new(),
        })
        .collect();
    for s in &run.samples {
        let k = (s.phi_rad / TAU).floor() as usize;
        if k < n {
            series[k].points.push((
                (s.phi_rad - TAU * k as f64).to_degrees(),
                s.omega_rad_s * 60.0 / TAU,
            ));
        }
    }
    // Keep the legend readable: at most 8 revolutions, the last ones.
    let skip = series.len().saturating_sub(8);
    let series = series.into_iter().skip(skip).collect();
    let panel = Panel {
        title: "Free-running shaft speed".into(),
        x_label: "shaft angle within the revolution [deg]".into(),
        y_label: "shaft speed [rpm]".into(),
        series,
        markers: Vec::new(),
        equal_aspect: false,
    };
    write_figure(
        path,
        "Speed ripple of the free-running expander",
        1,
        1,
        &[panel],
        1000,
        650,
    )
    .map_err(ExpanderError::Output)
}
