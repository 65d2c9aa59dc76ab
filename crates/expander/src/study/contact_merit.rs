//! The tribology's figures of merit for design studies, in the form of
//! [`crate::study::Figure`], so that a study lists them with the
//! revolution's other figures (`figures_of_merit`).
//!
//! They go through each interface's friction law (end loads, the ball's
//! load direction), not through one signal of the step record, so they
//! carry no [`crate::study::Signal`] (`at` is `None`); a peak carries its
//! shaft angle and is followed by it as a figure, as the study's own peaks.

use super::merit::Figure;
use crate::tribology::cycle::CycleSummary;

/// Each interface's figures, `{interface}_{suffix}`, in order.
pub const INTERFACE_FIGURES: [&str; 10] = [
    "load_peak_n",
    "load_peak_phi_deg",
    "pressure_peak_pa",
    "pressure_peak_phi_deg",
    "sliding_speed_peak_mps",
    "sliding_speed_peak_phi_deg",
    "pv_peak_pa_mps",
    "pv_peak_phi_deg",
    "pv_mean_pa_mps",
    "loss_j",
];

/// The machine's figures after the interfaces'.
pub const MACHINE_FIGURES: [&str; 4] = [
    "friction_loss_j",
    "friction_power_mean_w",
    "brake_work_j",
    "mechanical_efficiency",
];

/// The names of [`CycleSummary::figures`] for interfaces named `interfaces`.
pub fn figure_names<'a>(interfaces: impl IntoIterator<Item = &'a str>) -> Vec<String> {
    let mut out: Vec<String> = interfaces
        .into_iter()
        .flat_map(|n| INTERFACE_FIGURES.map(|s| format!("{n}_{s}")))
        .collect();
    out.extend(MACHINE_FIGURES.map(String::from));
    out
}

impl CycleSummary {
    /// The figures of merit, named by [`figure_names`]: per interface the
    /// peak load, contact pressure, sliding speed and PV (each followed by
    /// its shaft angle), the mean PV and the energy dissipated per
    /// revolution; then the total friction loss, its mean power (loss over
    /// the revolution's period, 0 in a quasi-static sweep), the brake work
    /// and the mechanical efficiency (NaN without steam work). Every run of
    /// one machine (same piston count) gives the same names in the same
    /// order.
    pub fn figures(&self) -> Vec<Figure> {
        let names = figure_names(self.interfaces.iter().map(|i| i.name.as_str()));
        let mut values: Vec<(f64, Option<f64>)> = Vec::with_capacity(names.len());
        for i in &self.interfaces {
            for e in [
                &i.normal_load_n,
                &i.contact_pressure_pa,
                &i.sliding_speed_mps,
                &i.pv_pa_mps,
            ] {
                values.push((e.max, Some(e.max_at_phi_deg)));
                values.push((e.max_at_phi_deg, None));
            }
            values.push((i.pv_pa_mps.mean, None));
            values.push((i.dissipated_energy_j, None));
        }
        let mean_power = if self.speed_rpm > 0.0 {
            self.friction_loss_j * self.speed_rpm / 60.0
        } else {
            0.0
        };
        values.extend([
            (self.friction_loss_j, None),
            (mean_power, None),
            (self.brake_work_j, None),
            (self.mechanical_efficiency.unwrap_or(f64::NAN), None),
        ]);
        names
            .into_iter()
            .zip(values)
            .map(|(name, (value, at_phi_deg))| Figure {
                name,
                value,
                at: None,
                at_phi_deg,
            })
            .collect()
    }
}
