//! `expander paper` and `expander run`: constant-speed revolutions.

use crate::{progress_bar, say, PaperCommand, RunArgs, RunCommand};
use expander::animate::{ForceArrows, Recording};
use expander::error::ExpanderError;
use expander::report::figures::{self, Trace};
use expander::report::files::OutputSet;
use expander::report::summary::{to_json, SummaryBuilder};
use expander::report::table::RevolutionTable;
use expander::revolution::run_revolution_observed;
use expander::ExpanderParams;

/// Runs one case into `set` (CSV streamed, JSON); returns its line for
/// standard output and its trace for the figures.
fn run_case(
    params: &ExpanderParams,
    set: &mut OutputSet,
    animate: Option<(&ForceArrows, &str)>,
) -> Result<(String, Trace), ExpanderError> {
    let name = params.case_name();
    let csv_name = format!("{name}.csv");
    let file = set.file(&csv_name)?;
    let path = set.final_path(&csv_name);
    let pistons = params.geometry.piston_count;
    let mut table = None;
    let mut summary = SummaryBuilder::new(pistons);
    let mut trace = Trace::new(params);
    let bar = progress_bar(name.clone(), params.operation.steps_per_revolution);
    let mut file = Some(file);
    let mut recording = None;
    // The animation's samples wait in a scratch file of the set.
    let mut store = match animate {
        Some((_, stem)) => Some(set.scratch(&format!("{stem}.samples"))?),
        None => None,
    };
    // A quasi-static sweep (0 rpm) takes no time: its animation's clock
    // is the shaft angle, one second per radian.
    let (_, time_per_rad) = expander::revolution::revolution_drive(params);
    let info = run_revolution_observed(
        params,
        |joints, rec, model, state| {
            if let Some(f) = file.take() {
                table = Some(RevolutionTable::new(f, path.clone(), pistons, joints)?);
                if let (Some((forces, _)), Some(store)) = (animate, store.take()) {
                    recording = Some(Recording::new(
                        params,
                        model,
                        forces,
                        &name,
                        Box::new(store),
                    )?);
                }
            }
            if let Some(t) = table.as_mut() {
                t.write(rec)?;
            }
            if let Some(r) = recording.as_mut() {
                r.add(model, state, rec, rec.phi_rad * time_per_rad)?;
            }
            summary.add(rec);
            trace.add(rec);
            Ok(())
        },
        |done, _| bar.set_position(done as u64),
    );
    bar.finish_and_clear();
    let info = info?;
    if let Some(t) = table {
        set.close(&csv_name, t.finish()?)?;
    }
    if let (Some(mut r), Some((_, stem))) = (recording, animate) {
        r.set_period(std::f64::consts::TAU * time_per_rad);
        r.write_files(set, stem)?;
    }
    let s = summary.finish(&info)?;
    set.write(&format!("{name}.json"), &to_json(&s)?)?;
    let line = format!(
        "{name}: brake torque {:.3} .. {:.3} N m, peak lateral force on piston 1 {:.1} N, work balance error {:.2e}\n",
        s.quantities["brake_torque_nm"].min,
        s.quantities["brake_torque_nm"].max,
        s.quantities["piston1.lateral_force_magnitude_n"].max,
        s.work_balance.relative_error
    );
    Ok((line, trace))
}

pub(crate) fn paper(command: &PaperCommand) -> Result<(), ExpanderError> {
    let args = &command.paper;
    let arrows = command.animate.arrows();
    let base = args.file.load()?;
    base.validate()?;
    let mut set = OutputSet::create(&args.out)?;
    let mut lines = String::new();
    let mut case = |rpm: f64, fill: Option<f64>, set: &mut OutputSet| {
        let mut p = base.clone();
        p.operation.speed_rpm = rpm;
        p.operation.filling_deg = fill;
        let stem = format!("{}_animation", p.case_name());
        let animate = arrows.as_ref().map(|a| (a, stem.as_str()));
        run_case(&p, set, animate).map(|(line, trace)| {
            lines.push_str(&line);
            trace
        })
    };
    let mut no_steam = Vec::new();
    for rpm in [2000.0, 4000.0, 6000.0] {
        no_steam.push(case(rpm, None, &mut set)?);
    }
    let mut fills = Vec::new();
    for fill in [15.0, 45.0, 90.0] {
        fills.push(case(2000.0, Some(fill), &mut set)?);
    }
    let ns: Vec<&Trace> = no_steam.iter().collect();
    let fs: Vec<&Trace> = fills.iter().collect();
    set.write(
        "figure8_lateral_force_no_steam.svg",
        &figures::figure8(&ns)?,
    )?;
    set.write(
        "figure9_filling_2000rpm.svg",
        &figures::figure9(&fs, Some(&no_steam[0]))?,
    )?;
    set.write("brake_torque.svg", &figures::brake_torque(&fs)?)?;
    set.commit()?;
    say(&format!(
        "{lines}wrote {} (CSV and JSON per case, SVG figures)\n",
        args.out.display()
    ))
}

/// The parameters of one operating point: the file's (or the defaults)
/// with the speed, filling and step count of the command line, validated.
pub(crate) fn operating_point(args: &RunArgs) -> Result<ExpanderParams, ExpanderError> {
    let mut p = args.common.file.load()?;
    p.operation.speed_rpm = args.rpm;
    args.steam.apply(&mut p);
    p.validate()?;
    Ok(p)
}

pub(crate) fn run(command: &RunCommand) -> Result<(), ExpanderError> {
    let args = &command.run;
    let c = &args.common;
    let p = operating_point(args)?;
    let mut set = OutputSet::create(&c.out)?;
    let arrows = command.animate.arrows();
    let animate = arrows.as_ref().map(|a| (a, "animation"));
    let (line, trace) = run_case(&p, &mut set, animate)?;
    let name = p.case_name();
    set.write(
        &format!("{name}_lateral_force.svg"),
        &figures::figure8(&[&trace])?,
    )?;
    set.write(
        &format!("{name}_brake_torque.svg"),
        &figures::brake_torque(&[&trace])?,
    )?;
    if p.operation.filling_deg.is_some() {
        set.write(
            &format!("{name}_pressure_lateral.svg"),
            &figures::figure9(&[&trace], None)?,
        )?;
    }
    set.commit()?;
    say(&line)
}
