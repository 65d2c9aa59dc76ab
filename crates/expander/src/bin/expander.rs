//! `expander`: runs the Ranotor expander model and writes tables and plots.
//!
//! With no arguments it runs the paper's cases (no steam at 2000, 4000 and
//! 6000 rpm; filling 15, 45 and 90 deg at 2000 rpm) into `./out/`.
//!
//! A run's files appear together when it is done (or not at all); the lines
//! on standard output come after them, so a closed pipe (`| head -1`) ends
//! the command quietly with its files written.

use clap::{Args, Parser, Subcommand};
use expander::error::{short_number, ExpanderError};
use expander::free_running::run_free;
use expander::report::figures::{self, Trace};
use expander::report::files::{write_atomic, OutputSet};
use expander::report::summary::{to_json, SummaryBuilder};
use expander::report::{free, table::RevolutionTable};
use expander::revolution::run_revolution_with;
use expander::tribology::write_cycle;
use expander::ExpanderParams;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::Write;
use std::path::{Path, PathBuf};

#[derive(Parser)]
#[command(
    name = "expander",
    version,
    about = "Inverse dynamics of the Ranotor axial-piston steam expander over one shaft revolution (SI units)."
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Run the paper's six cases (the default when no subcommand is given).
    Paper(PaperArgs),
    /// Run one case.
    Run(RunArgs),
    /// Run the free-running machine (forward dynamics): shaft loaded by the
    /// brake law of `[free_running]` with a flywheel; reports mean speed and ripple.
    Free(FreeArgs),
    /// The contact interfaces over one revolution, the load cycles a rig
    /// must reproduce: per interface (piston skirts, ball joints, shaft and
    /// plate bearings, gear mesh) its normal load, sliding speed, contact
    /// pressure, PV and friction power, one CSV each; the losses and the
    /// mechanical efficiency (summary.json); load against sliding speed, PV
    /// and loss figures. Contact geometry and friction coefficients are the
    /// parameter file's `[tribology]` table (coefficients 0 by default:
    /// friction off).
    Tribology(RunArgs),
    /// Write the default parameters (the paper's values) as TOML to stdout or a file.
    Params {
        /// File to write (stdout if absent).
        #[arg(long)]
        out: Option<PathBuf>,
    },
}

/// Options shared by the revolution subcommands.
#[derive(Args, Default)]
struct PaperArgs {
    /// Parameter file (TOML); missing values take the paper's defaults.
    #[arg(long)]
    params: Option<PathBuf>,
    /// Steps per revolution (overrides the parameter file).
    #[arg(long)]
    steps: Option<usize>,
    /// Output directory.
    #[arg(long, default_value = "out")]
    out: PathBuf,
}

#[derive(Args)]
struct RunArgs {
    /// Shaft speed [rpm].
    #[arg(long, allow_negative_numbers = true)]
    rpm: f64,
    /// Filling angle [deg] (steam admission after top dead centre).
    #[arg(long, conflicts_with = "no_steam", allow_negative_numbers = true)]
    fill: Option<f64>,
    /// No steam: zero pressure in every cylinder.
    #[arg(long)]
    no_steam: bool,
    #[command(flatten)]
    common: PaperArgs,
}

#[derive(Args)]
struct FreeArgs {
    /// Filling angle [deg] (default: the parameter file's, 15 deg).
    #[arg(long, allow_negative_numbers = true)]
    fill: Option<f64>,
    /// Start speed [rpm] (overrides `free_running.start_speed_rpm`).
    #[arg(long, allow_negative_numbers = true)]
    start_rpm: Option<f64>,
    /// Revolutions to run (overrides `free_running.revolutions`).
    #[arg(long)]
    revolutions: Option<usize>,
    /// Parameter file (TOML); missing values take the defaults.
    #[arg(long)]
    params: Option<PathBuf>,
    /// Output directory.
    #[arg(long, default_value = "out")]
    out: PathBuf,
}

/// A progress bar on standard error (drawn only on a terminal; a closed
/// standard error is ignored).
fn progress_bar(label: String, total: usize) -> ProgressBar {
    let bar = ProgressBar::with_draw_target(Some(total as u64), ProgressDrawTarget::stderr());
    if let Ok(style) = ProgressStyle::with_template("{msg} {wide_bar} {pos}/{len} ({elapsed})") {
        bar.set_style(style);
    }
    bar.set_message(label);
    bar
}

/// Writes to standard output; a closed pipe or a full disk is an error the
/// caller can tell apart ([`ExpanderError::Stdout`]).
fn say(text: &str) -> Result<(), ExpanderError> {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())
        .and_then(|()| out.flush())
        .map_err(ExpanderError::Stdout)
}

fn load_params(path: Option<&Path>) -> Result<ExpanderParams, ExpanderError> {
    match path {
        Some(p) => Ok(ExpanderParams::from_file(p)?),
        None => Ok(ExpanderParams::default()),
    }
}

/// `n2000_fill45`, `n0_no_steam`: six significant digits at most.
fn case_name(p: &ExpanderParams) -> String {
    let rpm = short_number(p.operation.speed_rpm, 6);
    match p.operation.filling_deg {
        Some(f) => format!("n{rpm}_fill{}", short_number(f, 6)),
        None => format!("n{rpm}_no_steam"),
    }
}

/// Runs one case into `set` (CSV streamed, JSON); returns its line for
/// standard output and its trace for the figures.
fn run_case(
    params: &ExpanderParams,
    set: &mut OutputSet,
) -> Result<(String, Trace), ExpanderError> {
    let name = case_name(params);
    let csv_name = format!("{name}.csv");
    let file = set.file(&csv_name)?;
    let path = set.final_path(&csv_name);
    let pistons = params.geometry.piston_count;
    let mut table = None;
    let mut summary = SummaryBuilder::new(pistons);
    let mut trace = Trace::new(params);
    let bar = progress_bar(name.clone(), params.operation.steps_per_revolution);
    let mut file = Some(file);
    let info = run_revolution_with(
        params,
        |joints, rec| {
            if let Some(f) = file.take() {
                table = Some(RevolutionTable::new(f, path.clone(), pistons, joints)?);
            }
            if let Some(t) = table.as_mut() {
                t.write(rec)?;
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
    let s = summary.finish(&info)?;
    set.write(&format!("{name}.json"), &to_json(&s)?)?;
    let line = format!(
        "{name}: brake torque {:.3} .. {:.3} N m, peak lateral force on piston 1 {:.1} N, work balance error {:.2e}\n",
        s.quantities["brake_torque_nm"].min,
        s.quantities["brake_torque_nm"].max,
        s.quantities["piston1_lateral_magnitude_n"].max,
        s.work_balance.relative_error
    );
    Ok((line, trace))
}

fn paper(args: &PaperArgs) -> Result<(), ExpanderError> {
    let mut base = load_params(args.params.as_deref())?;
    if let Some(k) = args.steps {
        base.operation.steps_per_revolution = k;
    }
    base.validate()?;
    let mut set = OutputSet::create(&args.out)?;
    let mut lines = String::new();
    let mut case = |rpm: f64, fill: Option<f64>, set: &mut OutputSet| {
        let mut p = base.clone();
        p.operation.speed_rpm = rpm;
        p.operation.filling_deg = fill;
        run_case(&p, set).map(|(line, trace)| {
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

/// The parameters of a one-case command.
fn case_params(args: &RunArgs) -> Result<ExpanderParams, ExpanderError> {
    let c = &args.common;
    let mut p = load_params(c.params.as_deref())?;
    p.operation.speed_rpm = args.rpm;
    if args.no_steam {
        p.operation.filling_deg = None;
    } else if let Some(f) = args.fill {
        p.operation.filling_deg = Some(f);
    }
    if let Some(k) = c.steps {
        p.operation.steps_per_revolution = k;
    }
    p.validate()?;
    Ok(p)
}

fn run(args: &RunArgs) -> Result<(), ExpanderError> {
    let p = case_params(args)?;
    let mut set = OutputSet::create(&args.common.out)?;
    let (line, trace) = run_case(&p, &mut set)?;
    let name = case_name(&p);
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

fn tribology(args: &RunArgs) -> Result<(), ExpanderError> {
    let p = case_params(args)?;
    let mut set = OutputSet::create(&args.common.out)?;
    let name = case_name(&p);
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

fn free_run(args: &FreeArgs) -> Result<(), ExpanderError> {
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

fn params(out: Option<&Path>) -> Result<(), ExpanderError> {
    let text = ExpanderParams::default().to_toml_string()?;
    match out {
        Some(p) => write_atomic(p, text.as_bytes()),
        None => say(&text),
    }
}

fn main() {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            // Help and version go to standard output; a closed pipe is ignored.
            let _ = e.print();
            std::process::exit(e.exit_code());
        }
    };
    let result = match cli.command {
        None => paper(&PaperArgs {
            out: PathBuf::from("out"),
            ..Default::default()
        }),
        Some(Command::Paper(a)) => paper(&a),
        Some(Command::Run(a)) => run(&a),
        Some(Command::Free(a)) => free_run(&a),
        Some(Command::Tribology(a)) => tribology(&a),
        Some(Command::Params { out }) => params(out.as_deref()),
    };
    match result {
        Ok(()) => {}
        Err(ExpanderError::Stdout(e)) if e.kind() == std::io::ErrorKind::BrokenPipe => {}
        Err(e) => {
            let _ = writeln!(std::io::stderr(), "error: {e}");
            std::process::exit(1);
        }
    }
}
