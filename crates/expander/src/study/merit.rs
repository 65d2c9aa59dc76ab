//! Figures of merit of one revolution: the numbers a design study compares
//! between cases (peak joint loads with their shaft angle, brake torque,
//! the shaft bearing's load turning with the shaft, steam work, mass, and
//! the contact interfaces' peaks, losses and the mechanical efficiency of
//! [`crate::tribology`]).
//!
//! Each peak is a signal of the step records taken at one step, so that the
//! derivative of a peak with respect to a parameter is the derivative of its
//! signal at that step ([`Signal::derivative`]): the peak's angle moves, but
//! to first order the value at the moved peak changes as the value at the
//! old one (the signal's slope is zero at a smooth interior maximum).

pub use super::figure::{Figure, Signal};
use super::harmonic::FirstHarmonic;
use crate::revolution::{RevolutionInfo, StepRecord};
use crate::tribology::CycleBuilder;

/// How a figure reduces its signals over the revolution.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reduction {
    /// Largest value over the steps (and over the figure's signals).
    Max,
    /// Smallest value.
    Min,
    /// Mean over the steps (one signal).
    Mean,
}

/// The figures that are not reductions over the steps, in the order
/// [`MeritBuilder::finish`] appends them.
const OTHER_FIGURES: [&str; 2] = ["steam_work_j", "total_mass_kg"];

/// A figure being reduced over the steps.
struct Tracker {
    name: String,
    signals: Vec<Signal>,
    reduction: Reduction,
    /// Best value so far, its signal and step; the first of equal extremes wins.
    best: Option<(f64, Signal, usize, f64)>,
    sum: f64,
    count: usize,
    /// Per parameter: the derivative of the best value's signal at its step
    /// (peaks), or the sum of the signal's derivatives (means).
    rates: Vec<f64>,
}

impl Tracker {
    fn new(name: String, signals: Vec<Signal>, reduction: Reduction) -> Self {
        Tracker {
            name,
            signals,
            reduction,
            best: None,
            sum: -0.0,
            count: 0,
            rates: Vec::new(),
        }
    }

    /// Adds a step; `rates` are the records of its derivatives, one per
    /// parameter (none for the figures alone).
    fn add(&mut self, step: usize, rec: &StepRecord, rates: &[StepRecord]) {
        self.rates.resize(rates.len(), 0.0);
        for &s in &self.signals {
            let x = s.value(rec);
            let better = match (self.best, self.reduction) {
                (None, _) => true,
                (Some((b, ..)), Reduction::Max) => x > b,
                (Some((b, ..)), Reduction::Min) => x < b,
                (Some(_), Reduction::Mean) => false,
            };
            if better {
                self.best = Some((x, s, step, rec.phi_rad.to_degrees()));
                if self.reduction != Reduction::Mean {
                    for (r, rate) in self.rates.iter_mut().zip(rates) {
                        *r = s.derivative(rec, rate);
                    }
                }
            }
            self.sum += x;
            if self.reduction == Reduction::Mean {
                for (r, rate) in self.rates.iter_mut().zip(rates) {
                    *r += s.derivative(rec, rate);
                }
            }
        }
        self.count += 1;
    }

    /// The name of a peak's angle: the figure's name with `_phi_deg` for its unit.
    fn angle_name(&self) -> String {
        let stem = self.name.rsplit_once('_').map_or("", |s| s.0);
        format!("{stem}_phi_deg")
    }

    /// The names [`Tracker::finish`] gives (a peak and its angle, or a mean).
    fn names(&self) -> Vec<String> {
        match self.reduction {
            Reduction::Mean => vec![self.name.clone()],
            Reduction::Max | Reduction::Min => vec![self.name.clone(), self.angle_name()],
        }
    }

    /// The figures with their derivatives (none for a peak's angle).
    fn finish(self, out: &mut Vec<(Figure, Vec<f64>)>) {
        match (self.reduction, self.best) {
            (Reduction::Mean, _) => {
                let n = self.count.max(1) as f64;
                out.push((
                    Figure {
                        name: self.name,
                        value: self.sum / n,
                        at: None,
                        at_phi_deg: None,
                    },
                    self.rates.iter().map(|r| r / n).collect(),
                ))
            }
            (_, Some((value, signal, step, phi_deg))) => {
                let angle = self.angle_name();
                out.push((
                    Figure {
                        name: self.name,
                        value,
                        at: Some((signal, step)),
                        at_phi_deg: Some(phi_deg),
                    },
                    self.rates,
                ));
                out.push((
                    Figure {
                        name: angle,
                        value: phi_deg,
                        at: None,
                        at_phi_deg: None,
                    },
                    Vec::new(),
                ));
            }
            (_, None) => {}
        }
    }
}

/// The figures of merit of a revolution, reduced one record at a time
/// (memory independent of the step count).
pub struct MeritBuilder {
    trackers: Vec<Tracker>,
    /// First harmonics of the shaft bearing's moment and force (what
    /// counterweights balance), by [`MeritBuilder::HARMONICS`].
    harmonics: [FirstHarmonic; 2],
    /// The same harmonics of the derivative records, one pair per parameter
    /// (the harmonic is linear in the samples; the angles do not move).
    harmonic_rates: Vec<[FirstHarmonic; 2]>,
    step: usize,
    contacts: Option<CycleBuilder>,
}

impl MeritBuilder {
    /// For a machine whose joints are `joint_names` (model order) and which
    /// has `pistons` pistons.
    pub fn new(joint_names: &[String], pistons: usize) -> Self {
        let mut t = Vec::new();
        for (j, name) in joint_names.iter().enumerate() {
            let force = vec![Signal::JointForce(j)];
            let moment = vec![Signal::JointMoment(j)];
            t.push(Tracker::new(
                format!("{name}_force_peak_n"),
                force,
                Reduction::Max,
            ));
            t.push(Tracker::new(
                format!("{name}_moment_peak_nm"),
                moment,
                Reduction::Max,
            ));
        }
        let lateral = (0..pistons).map(Signal::LateralForce).collect();
        t.push(Tracker::new(
            "piston_lateral_force_peak_n".into(),
            lateral,
            Reduction::Max,
        ));
        let gear = vec![Signal::GearToothForce];
        t.push(Tracker::new(
            "gear_tooth_force_peak_n".into(),
            gear,
            Reduction::Max,
        ));
        let brake = || vec![Signal::BrakeTorque];
        t.push(Tracker::new(
            "brake_torque_max_nm".into(),
            brake(),
            Reduction::Max,
        ));
        t.push(Tracker::new(
            "brake_torque_min_nm".into(),
            brake(),
            Reduction::Min,
        ));
        t.push(Tracker::new(
            "brake_torque_mean_nm".into(),
            brake(),
            Reduction::Mean,
        ));
        MeritBuilder {
            trackers: t,
            harmonics: [FirstHarmonic::default(); 2],
            harmonic_rates: Vec::new(),
            step: 0,
            contacts: None,
        }
    }

    /// For the machine of `params` whose joints are `joint_names`, with the
    /// figures of its contact interfaces ([`crate::tribology::CycleSummary::figures`])
    /// after the others.
    pub fn with_contacts(
        params: &crate::ExpanderParams,
        joint_names: &[String],
    ) -> Result<Self, crate::ExpanderError> {
        let mut b = MeritBuilder::new(joint_names, params.geometry.piston_count);
        b.contacts = Some(CycleBuilder::new(params, joint_names)?);
        Ok(b)
    }

    /// Names of the first-harmonic figures: the magnitude of the shaft
    /// bearing's transverse moment and force turning with the shaft
    /// ([`FirstHarmonic`]).
    pub const HARMONICS: [&'static str; 2] =
        ["shaft_bearing_moment_h1_nm", "shaft_bearing_force_h1_n"];

    /// The names of the figures that have derivatives, in output order:
    /// the reductions, the first harmonics, then the steam work and the
    /// total mass (not the peaks' angles).
    pub fn differentiable_names(&self) -> Vec<String> {
        let mut out: Vec<String> = self.trackers.iter().map(|t| t.name.clone()).collect();
        out.extend(Self::HARMONICS.map(String::from));
        out.extend(OTHER_FIGURES.map(String::from));
        out
    }

    /// How the figure `name` reduces which signals over the steps; `None`
    /// for a figure that is not such a reduction (the harmonics, the steam
    /// work, the mass, a peak's angle, the contacts' figures).
    pub fn reduction_of(&self, name: &str) -> Option<(Reduction, &[Signal])> {
        self.trackers
            .iter()
            .find(|t| t.name == name)
            .map(|t| (t.reduction, t.signals.as_slice()))
    }

    /// Adds the next step.
    pub fn add(&mut self, rec: &StepRecord) {
        self.add_with_rates(rec, &[]);
    }

    /// Adds the next step with the records of its derivatives with respect
    /// to each parameter (`rates[p]`: every field d/dp): a peak's derivative
    /// is its signal's at the peak's step, a mean's the mean of the
    /// derivatives.
    pub fn add_with_rates(&mut self, rec: &StepRecord, rates: &[StepRecord]) {
        for t in &mut self.trackers {
            t.add(self.step, rec, rates);
        }
        if let Some(c) = self.contacts.as_mut() {
            c.add(rec);
        }
        let bearing = rec.shaft_bearing();
        self.harmonics[0].add(rec.phi_rad, bearing.torque_on_i_w_nm);
        self.harmonics[1].add(rec.phi_rad, bearing.force_on_i_w_n);
        self.harmonic_rates
            .resize(rates.len(), [FirstHarmonic::default(); 2]);
        for (h, rate) in self.harmonic_rates.iter_mut().zip(rates) {
            let d = rate.shaft_bearing();
            h[0].add(rec.phi_rad, d.torque_on_i_w_nm);
            h[1].add(rec.phi_rad, d.force_on_i_w_n);
        }
        self.step += 1;
    }

    /// The names of the figures [`MeritBuilder::finish`] gives, in its order
    /// (known before the first step).
    pub fn names(&self) -> Vec<String> {
        let mut out: Vec<String> = self.trackers.iter().flat_map(Tracker::names).collect();
        out.extend(Self::HARMONICS.map(String::from));
        out.extend(OTHER_FIGURES.map(String::from));
        if let Some(c) = &self.contacts {
            let interfaces = c.contacts().interfaces();
            out.extend(super::contact_merit::figure_names(
                interfaces.iter().map(|i| i.name.as_str()),
            ));
        }
        out
    }

    /// The figures: the reductions in the order of [`MeritBuilder::new`], each
    /// peak followed by its angle, then the first harmonics, the steam work
    /// per revolution and the total mass, then (built
    /// [`MeritBuilder::with_contacts`]) the contact interfaces' figures.
    pub fn finish(self, info: &RevolutionInfo) -> Vec<Figure> {
        self.finish_with_rates(info)
            .into_iter()
            .map(|(f, _)| f)
            .collect()
    }

    /// [`MeritBuilder::finish`] with each figure's derivatives from
    /// [`MeritBuilder::add_with_rates`]: one per parameter for the
    /// reductions, none for a peak's angle (piecewise constant on the step
    /// grid) and for the steam work and the mass (closed forms of the
    /// parameters, not reductions of the records).
    pub fn finish_with_rates(self, info: &RevolutionInfo) -> Vec<(Figure, Vec<f64>)> {
        let mut out = Vec::new();
        for t in self.trackers {
            t.finish(&mut out);
        }
        for (k, (name, h)) in Self::HARMONICS.iter().zip(&self.harmonics).enumerate() {
            let rates = self
                .harmonic_rates
                .iter()
                .map(|r| h.magnitude_rate(&r[k]))
                .collect();
            out.push((
                Figure {
                    name: name.to_string(),
                    value: h.magnitude(),
                    at: None,
                    at_phi_deg: None,
                },
                rates,
            ));
        }
        let values = [info.steam_work_j, info.params.total_mass_kg()];
        for (name, value) in OTHER_FIGURES.into_iter().zip(values) {
            out.push((
                Figure {
                    name: name.into(),
                    value,
                    at: None,
                    at_phi_deg: None,
                },
                Vec::new(),
            ));
        }
        if let Some(c) = self.contacts {
            let summary = c.finish(&info.params, info.steam_work_j, info.brake_work_j);
            // Through the friction laws: no derivatives from the records.
            out.extend(summary.figures().into_iter().map(|f| (f, Vec::new())));
        }
        out
    }
}

/// The figures of merit of `params`' revolution, the contact interfaces'
/// included (run here, nothing kept but the figures).
pub fn figures_of_merit(
    params: &crate::ExpanderParams,
    progress: impl FnMut(usize, usize),
) -> Result<Vec<Figure>, crate::ExpanderError> {
    let mut builder: Option<MeritBuilder> = None;
    let info = crate::revolution::run_revolution_with(
        params,
        |joints, rec| {
            if builder.is_none() {
                builder = Some(MeritBuilder::with_contacts(params, joints)?);
            }
            if let Some(b) = builder.as_mut() {
                b.add(rec);
            }
            Ok(())
        },
        progress,
    )?;
    let builder = match builder {
        Some(b) => b,
        None => MeritBuilder::with_contacts(params, &info.joint_names)?,
    };
    Ok(builder.finish(&info))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::revolution::run_revolution;
    use crate::ExpanderParams;
    use multibody::Vec3;

    /// Every figure recomputed by brute force over the records held in memory.
    #[test]
    fn figures_are_the_extremes_of_the_records() {
        let mut p = ExpanderParams::default();
        p.operation.steps_per_revolution = 72;
        let rev = run_revolution(&p, |_, _| {}).unwrap();
        let figures = figures_of_merit(&p, |_, _| {}).unwrap();
        let get = |n: &str| {
            figures
                .iter()
                .find(|f| f.name == n)
                .unwrap_or_else(|| panic!("{n}"))
        };
        let mut names: Vec<&str> = figures.iter().map(|f| f.name.as_str()).collect();
        names.sort();
        let before = names.len();
        names.dedup();
        assert_eq!(names.len(), before, "figure names are unique");
        let known = MeritBuilder::with_contacts(&p, &rev.joint_names)
            .unwrap()
            .names();
        let given: Vec<&str> = figures.iter().map(|f| f.name.as_str()).collect();
        assert_eq!(known, given, "names known before the run");
        for (j, name) in rev.joint_names.iter().enumerate() {
            let (k, peak) = rev
                .steps
                .iter()
                .map(|s| s.joints[j].force_on_i_w_n.norm())
                .enumerate()
                .fold(
                    (0, f64::NEG_INFINITY),
                    |a, (k, x)| if x > a.1 { (k, x) } else { a },
                );
            let f = get(&format!("{name}_force_peak_n"));
            assert_eq!(f.value, peak, "{name}");
            assert_eq!(f.at, Some((Signal::JointForce(j), k)));
            let phi = get(&format!("{name}_force_peak_phi_deg")).value;
            assert_eq!(phi, rev.steps[k].phi_rad.to_degrees());
        }
        let lateral = rev
            .steps
            .iter()
            .flat_map(|s| (0..5).map(|i| s.lateral_radial_n[i].hypot(s.lateral_tangential_n[i])))
            .fold(f64::NEG_INFINITY, f64::max);
        assert!((get("piston_lateral_force_peak_n").value - lateral).abs() <= 1e-12 * lateral);
        let torques: Vec<f64> = rev.steps.iter().map(|s| s.brake_torque_nm).collect();
        let mean = torques.iter().sum::<f64>() / torques.len() as f64;
        assert!((get("brake_torque_mean_nm").value - mean).abs() <= 1e-12 * mean.abs());
        // The mean brake torque is the steam work per revolution over 2 pi
        // (the work balance, first order in the step).
        let w = get("steam_work_j").value;
        assert!(
            (mean + w / std::f64::consts::TAU).abs() < 0.05 * w.abs() / 6.3,
            "{mean} {w}"
        );
        assert_eq!(get("total_mass_kg").value, p.total_mass_kg());
    }

    /// The derivative of a norm signal against a difference quotient of records.
    #[test]
    fn signal_derivatives_follow_the_chain_rule() {
        let p = ExpanderParams {
            operation: crate::params::OperationParams {
                steps_per_revolution: 8,
                ..Default::default()
            },
            ..Default::default()
        };
        let rev = run_revolution(&p, |_, _| {}).unwrap();
        let (a, b) = (&rev.steps[1], &rev.steps[2]);
        // rate = b - a: the signal of a + t (b - a) has slope s'(a; b - a) at t = 0
        let mut rate = a.clone();
        let sub = |x: Vec3, y: Vec3| y - x;
        for (j, r) in rate.joints.iter_mut().enumerate() {
            r.force_on_i_w_n = sub(a.joints[j].force_on_i_w_n, b.joints[j].force_on_i_w_n);
            r.torque_on_i_w_nm = sub(a.joints[j].torque_on_i_w_nm, b.joints[j].torque_on_i_w_nm);
        }
        for i in 0..5 {
            rate.lateral_radial_n[i] = b.lateral_radial_n[i] - a.lateral_radial_n[i];
            rate.lateral_tangential_n[i] = b.lateral_tangential_n[i] - a.lateral_tangential_n[i];
        }
        rate.gear_tooth_force_n = b.gear_tooth_force_n - a.gear_tooth_force_n;
        rate.brake_torque_nm = b.brake_torque_nm - a.brake_torque_nm;
        let blend = |t: f64| {
            let mut r = a.clone();
            for (j, s) in r.joints.iter_mut().enumerate() {
                s.force_on_i_w_n += t * rate.joints[j].force_on_i_w_n;
                s.torque_on_i_w_nm += t * rate.joints[j].torque_on_i_w_nm;
            }
            for i in 0..5 {
                r.lateral_radial_n[i] += t * rate.lateral_radial_n[i];
                r.lateral_tangential_n[i] += t * rate.lateral_tangential_n[i];
            }
            r.gear_tooth_force_n += t * rate.gear_tooth_force_n;
            r.brake_torque_nm += t * rate.brake_torque_nm;
            r
        };
        let h = 1e-6;
        let signals = [
            Signal::JointForce(3),
            Signal::JointMoment(1),
            Signal::LateralForce(2),
            Signal::GearToothForce,
            Signal::BrakeTorque,
        ];
        for s in signals {
            let fd = (s.value(&blend(h)) - s.value(&blend(-h))) / (2.0 * h);
            let exact = s.derivative(a, &rate);
            assert!(
                (fd - exact).abs() <= 1e-7 * (1.0 + exact.abs()),
                "{s:?}: {exact} against {fd}"
            );
        }
    }
}
