//! `expander free`: the free-running machine.

use crate::{load_params, progress_bar, say, FreeArgs};
use expander::error::{short_number, ExpanderError};
use expander::free_running::run_free;
use expander::report::files::OutputSet;
use expander::report::free;

pub(crate) fn free_run(args: &FreeArgs) -> Result<(), ExpanderError> {
    let mut p = load_params(args.params.as_deref())?;
    if let Some(f) = args.fill {
        p.operation.filling_deg = Some(f);
    }
    if let Some(r) = args.start_rpm {
        p.free_running.start_speed_rpm = r;
    }
    if let Some(n) = args.revolutions {
        p.free_running.revolutions = n;
    }
    p.validate()?;
    let mut set = OutputSet::create(&args.out)?;
    let name = match p.operation.filling_deg {
        Some(f) => format!("free_fill{}", short_number(f, 6)),
        None => "free_no_steam".to_string(),
    };
    let csv_name = format!("{name}.csv");
    let mut csv = free::csv(set.file(&csv_name)?, set.final_path(&csv_name))?;
    let bar = progress_bar(
        format!("{name} (degrees)"),
        360 * p.free_running.revolutions,
    );
    let run = run_free(
        &p,
        |s| free::write_sample(&mut csv, s),
        |done, _| bar.set_position(done as u64),
    );
    bar.finish_and_clear();
    let run = run?;
    set.close(&csv_name, csv.finish()?)?;
    set.write(&format!("{name}.json"), &free::to_json(&run)?)?;
    set.write(&format!("{name}_speed.svg"), &free::speed_plot(&run)?)?;
    set.commit()?;
    match run.revolutions.last() {
        Some(last) => say(&format!(
            "{name}: revolution {}: mean speed {:.2} rpm, ripple {:.3} % ({} steps)\n",
            last.revolution,
            last.mean_speed_rpm,
            100.0 * last.ripple,
            run.steps
        )),
        None => Ok(()),
    }
}
