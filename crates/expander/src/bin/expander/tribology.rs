//! `expander tribology`: the contact interfaces over one revolution, the
//! load cycles a test rig must reproduce.

use crate::revolution::operating_point;
use crate::{progress_bar, say, RunArgs};
use expander::error::ExpanderError;
use expander::report::files::OutputSet;
use expander::tribology::write_cycle;

pub(crate) fn tribology(args: &RunArgs) -> Result<(), ExpanderError> {
    let p = operating_point(args)?;
    let mut set = OutputSet::create(&args.common.out)?;
    let name = p.case_name();
    let bar = progress_bar(
        format!("{name} tribology"),
        p.operation.steps_per_revolution,
    );
    let summary = write_cycle(&p, &mut set, |done, _| bar.set_position(done as u64));
    bar.finish_and_clear();
    let s = summary?;
    set.commit()?;
    let peak = s
        .interfaces
        .iter()
        .max_by(|a, b| a.pv_pa_mps.max.total_cmp(&b.pv_pa_mps.max));
    let efficiency = s
        .mechanical_efficiency
        .map_or("none (no steam work)".into(), |e| format!("{e:.4}"));
    say(&format!(
        "{name}: friction loss {:.4} J per revolution, mechanical efficiency {efficiency}, highest PV {:.4e} Pa m/s ({}); wrote {}\n",
        s.friction_loss_j,
        peak.map_or(0.0, |i| i.pv_pa_mps.max),
        peak.map_or("", |i| i.name.as_str()),
        args.common.out.display()
    ))
}
