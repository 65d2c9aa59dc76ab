//! `expander free`: the free-running machine.

use crate::{load_params, progress_bar, say, FreeArgs};
use expander::animate::Recording;
use expander::error::{short_number, ExpanderError};
use expander::free_running::{run_free_observed, SpeedSample, StateObserver};
use expander::machine::{FreeMachine, MachineInputs, INPUTS, OUTPUTS};
use expander::report::files::OutputSet;
use expander::report::free;
use expander::StepRecord;
use multibody::{Model, State};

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
    let arrows = args.animate.arrows();
    if let Some(table) = &args.inputs {
        if arrows.is_some() {
            return Err(ExpanderError::Output(
                "--animate: a run with --inputs is not animated (the animation follows the free run by shaft angle, without --inputs)".into(),
            ));
        }
        return free_with_inputs(&p, table, args);
    }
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
    let mut recording: Option<Recording> = None;
    // The animation's samples wait in a scratch file of the set.
    let mut store = match arrows {
        Some(_) => Some(set.scratch("animation.samples")?),
        None => None,
    };
    let mut observe = |s: &SpeedSample, model: &Model, state: &State, rec: &StepRecord| {
        let Some(forces) = &arrows else {
            return Ok(());
        };
        if let Some(store) = store.take() {
            recording = Some(Recording::free_run(
                &p,
                model,
                forces,
                &name,
                Box::new(store),
            )?);
        }
        match recording.as_mut() {
            Some(r) => r.add(model, state, rec, s.time_s),
            None => Ok(()),
        }
    };
    let observer: Option<StateObserver<'_>> = match arrows {
        Some(_) => Some(&mut observe),
        None => None,
    };
    let run = run_free_observed(
        &p,
        |s| free::write_sample(&mut csv, s),
        observer,
        |done, _| bar.set_position(done as u64),
    );
    bar.finish_and_clear();
    let run = run?;
    set.close(&csv_name, csv.finish()?)?;
    if let Some(mut r) = recording {
        r.write_files(&mut set, "animation")?;
    }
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

/// A run driven by an input table: the machine of the FMU, sampled by time.
fn free_with_inputs(
    p: &expander::ExpanderParams,
    table: &std::path::Path,
    args: &FreeArgs,
) -> Result<(), ExpanderError> {
    let (until, every) = (args.until, args.every);
    if !(until.is_finite() && until > 0.0) {
        return Err(ExpanderError::Output(format!(
            "--until {until}: must be a positive number of seconds"
        )));
    }
    if !(every.is_finite() && every > 0.0 && until / every <= 1e7) {
        return Err(ExpanderError::Output(format!(
            "--every {every}: must be positive, with at most 1e7 samples to --until {until}"
        )));
    }
    let rows = read_inputs(table, MachineInputs::of(p))?;
    // The first row's inputs from the start when it is at time 0.
    let first = match rows.first() {
        Some(&(0.0, inputs)) => inputs,
        _ => MachineInputs::of(p),
    };
    let mut machine = FreeMachine::with_inputs(p, first)?;
    let mut set = OutputSet::create(&args.out)?;
    let mut text = String::from("time_s");
    for (name, _, _) in OUTPUTS {
        text.push(',');
        text.push_str(name);
    }
    text.push('\n');
    let samples = (until / every).round() as usize;
    let bar = progress_bar("free_inputs (samples)".to_string(), samples);
    let mut next_row = 0;
    let result = (|| {
        for k in 0..=samples {
            let t = (k as f64 * every).min(until);
            // Every row up to this time, each at its own time.
            while next_row < rows.len() && rows[next_row].0 <= t {
                machine.advance_to(rows[next_row].0)?;
                machine.set_inputs(rows[next_row].1).map_err(|e| {
                    ExpanderError::Output(format!(
                        "{}: the row at time_s = {}: {e}",
                        table.display(),
                        short_number(rows[next_row].0, 15)
                    ))
                })?;
                next_row += 1;
            }
            machine.advance_to(t)?;
            text.push_str(&short_number(t, 17));
            for v in machine.outputs().values() {
                text.push(',');
                text.push_str(&short_number(v, 17));
            }
            text.push('\n');
            bar.set_position(k as u64);
        }
        Ok::<(), ExpanderError>(())
    })();
    bar.finish_and_clear();
    result?;
    set.write("free_inputs.csv", text.as_bytes())?;
    set.commit()?;
    let o = machine.outputs();
    say(&format!(
        "free_inputs: at t = {} s shaft speed {:.3} rpm\n",
        short_number(machine.time(), 12),
        o.shaft_speed_rad_s * 60.0 / std::f64::consts::TAU
    ))
}

/// The rows of an input table: (time, inputs), times increasing from 0 on;
/// the columns it lacks keep `start`'s values.
fn read_inputs(
    path: &std::path::Path,
    start: MachineInputs,
) -> Result<Vec<(f64, MachineInputs)>, ExpanderError> {
    let body = std::fs::read_to_string(path).map_err(|source| ExpanderError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    let at = |line: usize, what: String| {
        ExpanderError::Output(format!("{}: line {line}: {what}", path.display()))
    };
    let mut lines = body
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty() && !l.starts_with('#'));
    let Some((_, header)) = lines.next() else {
        return Err(at(1, "no header (time_s and input columns)".to_string()));
    };
    let names: Vec<&str> = header.split(',').map(str::trim).collect();
    let mut columns = Vec::new();
    for (c, name) in names.iter().enumerate() {
        if c == 0 {
            if *name != "time_s" {
                return Err(at(1, format!("the first column is `{name}`, not `time_s`")));
            }
            continue;
        }
        match INPUTS.iter().position(|(n, _, _)| n == name) {
            Some(k) if !columns.contains(&k) => columns.push(k),
            Some(_) => return Err(at(1, format!("the column `{name}` appears twice"))),
            None => {
                let known: Vec<&str> = INPUTS.iter().map(|(n, _, _)| *n).collect();
                return Err(at(
                    1,
                    format!(
                        "unknown column `{name}` (the inputs are {})",
                        known.join(", ")
                    ),
                ));
            }
        }
    }
    let mut rows = Vec::new();
    let mut values = start.values();
    let mut last = f64::NEG_INFINITY;
    for (i, line) in lines {
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        if cells.len() != names.len() {
            return Err(at(
                i + 1,
                format!("{} values for {} columns", cells.len(), names.len()),
            ));
        }
        let mut numbers = Vec::with_capacity(cells.len());
        for (c, cell) in cells.iter().enumerate() {
            let x: f64 = cell.parse().map_err(|_| {
                at(
                    i + 1,
                    format!("`{cell}` in column `{}` is not a number", names[c]),
                )
            })?;
            numbers.push(x);
        }
        let t = numbers[0];
        if !(t.is_finite() && t >= 0.0 && t > last) {
            return Err(at(
                i + 1,
                format!(
                    "time_s = {cell}: times start at 0 or later and increase",
                    cell = cells[0]
                ),
            ));
        }
        last = t;
        for (&k, &x) in columns.iter().zip(&numbers[1..]) {
            values[k] = x;
        }
        rows.push((t, MachineInputs::from_values(values)));
    }
    Ok(rows)
}
