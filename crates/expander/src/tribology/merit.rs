//! The tribology's figures of merit for design studies, in the form of
//! [`crate::study::Figure`], so that a study lists them with the
//! revolution's other figures ([`crate::study::figures_of_merit`]).
//!
//! They go through each interface's friction law (end loads, the ball's
//! load direction), not through one signal of the step record, so they
//! carry no [`crate::study::Signal`] (`at` is `None`); a peak carries its
//! shaft angle and is followed by it as a figure, as the study's own peaks.

use super::cycle::CycleSummary;
use crate::report::summary::Extremes;
use crate::study::Figure;

fn plain(name: String, value: f64) -> Figure {
    Figure {
        name,
        value,
        at: None,
        at_phi_deg: None,
    }
}

/// A peak `{stem}_{unit}` and its angle `{stem}_phi_deg`.
fn peak(out: &mut Vec<Figure>, stem: &str, unit: &str, e: &Extremes) {
    out.push(Figure {
        name: format!("{stem}_{unit}"),
        value: e.max,
        at: None,
        at_phi_deg: Some(e.max_at_phi_deg),
    });
    out.push(plain(format!("{stem}_phi_deg"), e.max_at_phi_deg));
}

impl CycleSummary {
    /// The figures of merit, in a fixed order: per interface
    /// `{interface}_load_peak_n`, `_pressure_peak_pa`,
    /// `_sliding_speed_peak_mps`, `_pv_peak_pa_mps` (each followed by its
    /// `..._peak_phi_deg`), `_pv_mean_pa_mps`, `_loss_j` (energy per
    /// revolution); then `friction_loss_j`, `friction_power_mean_w` (loss
    /// over the revolution's period, 0 in a quasi-static sweep),
    /// `brake_work_j` and `mechanical_efficiency` (NaN without steam work).
    /// Every run of one machine (same piston count) gives the same names in
    /// the same order.
    pub fn figures(&self) -> Vec<Figure> {
        let mut out = Vec::with_capacity(10 * self.interfaces.len() + 4);
        for i in &self.interfaces {
            let n = &i.name;
            peak(&mut out, &format!("{n}_load_peak"), "n", &i.normal_load_n);
            peak(
                &mut out,
                &format!("{n}_pressure_peak"),
                "pa",
                &i.contact_pressure_pa,
            );
            peak(
                &mut out,
                &format!("{n}_sliding_speed_peak"),
                "mps",
                &i.sliding_speed_mps,
            );
            peak(&mut out, &format!("{n}_pv_peak"), "pa_mps", &i.pv_pa_mps);
            out.push(plain(format!("{n}_pv_mean_pa_mps"), i.pv_pa_mps.mean));
            out.push(plain(format!("{n}_loss_j"), i.dissipated_energy_j));
        }
        let mean_power = if self.speed_rpm > 0.0 {
            self.friction_loss_j * self.speed_rpm / 60.0
        } else {
            0.0
        };
        out.extend([
            plain("friction_loss_j".into(), self.friction_loss_j),
            plain("friction_power_mean_w".into(), mean_power),
            plain("brake_work_j".into(), self.brake_work_j),
            plain(
                "mechanical_efficiency".into(),
                self.mechanical_efficiency.unwrap_or(f64::NAN),
            ),
        ]);
        out
    }
}
