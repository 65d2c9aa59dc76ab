//! Per-revolution figures of merit by name, for design studies: a plain
//! list of (name, value) that a sweep can write as columns. Names end in
//! their unit; every run of one machine (same piston count) gives the same
//! names in the same order.

use super::cycle::{run_cycle, CycleSummary};
use crate::error::ExpanderError;
use crate::params::ExpanderParams;

impl CycleSummary {
    /// The figures of merit, in a fixed order: per interface
    /// `{interface}_load_peak_n`, `_pressure_peak_pa`,
    /// `_sliding_speed_peak_mps`, `_pv_mean_pa_mps`, `_pv_peak_pa_mps`,
    /// `_loss_j` (energy per revolution); then `friction_loss_j`,
    /// `friction_power_mean_w` (loss over the revolution's period, 0 in a
    /// quasi-static sweep), `steam_work_j`, `brake_work_j` and
    /// `mechanical_efficiency` (NaN without steam work).
    pub fn named(&self) -> Vec<(String, f64)> {
        let mut out = Vec::with_capacity(6 * self.interfaces.len() + 5);
        for i in &self.interfaces {
            let n = &i.name;
            out.extend([
                (format!("{n}_load_peak_n"), i.normal_load_n.max),
                (format!("{n}_pressure_peak_pa"), i.contact_pressure_pa.max),
                (
                    format!("{n}_sliding_speed_peak_mps"),
                    i.sliding_speed_mps.max,
                ),
                (format!("{n}_pv_mean_pa_mps"), i.pv_pa_mps.mean),
                (format!("{n}_pv_peak_pa_mps"), i.pv_pa_mps.max),
                (format!("{n}_loss_j"), i.dissipated_energy_j),
            ]);
        }
        let period_s = 60.0 / self.speed_rpm;
        let mean_power = if self.speed_rpm > 0.0 {
            self.friction_loss_j / period_s
        } else {
            0.0
        };
        out.extend([
            ("friction_loss_j".to_string(), self.friction_loss_j),
            ("friction_power_mean_w".to_string(), mean_power),
            ("steam_work_j".to_string(), self.steam_work_j),
            ("brake_work_j".to_string(), self.brake_work_j),
            (
                "mechanical_efficiency".to_string(),
                self.mechanical_efficiency.unwrap_or(f64::NAN),
            ),
        ]);
        out
    }
}

/// Runs one revolution of `params` and returns its figures of merit
/// ([`CycleSummary::named`]).
pub fn figures_of_merit(params: &ExpanderParams) -> Result<Vec<(String, f64)>, ExpanderError> {
    Ok(run_cycle(params)?.named())
}
