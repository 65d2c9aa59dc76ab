//! `expander`: runs the Ranotor expander model and writes tables and plots.
//!
//! With no arguments it runs the paper's cases (no steam at 2000, 4000 and
//! 6000 rpm; filling 15, 45 and 90 deg at 2000 rpm) into `./out/`.

use clap::{Args, Parser, Subcommand};
use expander::report::{figures, files, summary, table};
use expander::{run_revolution, ExpanderError, ExpanderParams, Revolution};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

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
    /// Write the model file (for `mbs run`) of one case: the 12 bodies, the
    /// brake driver, the steam forces tabulated against the shaft angle.
    Export(ExportArgs),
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

/// The options of `run`, with `--out` naming the model file.
#[derive(Args)]
struct ExportArgs {
    /// Shaft speed [rpm] (positive).
    #[arg(long, allow_negative_numbers = true)]
    rpm: f64,
    /// Filling angle [deg] (steam admission after top dead centre).
    #[arg(long, conflicts_with = "no_steam", allow_negative_numbers = true)]
    fill: Option<f64>,
    /// No steam: zero pressure in every cylinder.
    #[arg(long)]
    no_steam: bool,
    /// Parameter file (TOML); missing values take the paper's defaults.
    #[arg(long)]
    params: Option<PathBuf>,
    /// Steps per revolution (overrides the parameter file).
    #[arg(long)]
    steps: Option<usize>,
    /// The model file to write (.toml or .json).
    #[arg(long, default_value = "expander.toml")]
    out: PathBuf,
}

impl ExportArgs {
    fn as_run(&self) -> RunArgs {
        RunArgs {
            rpm: self.rpm,
            fill: self.fill,
            no_steam: self.no_steam,
            common: PaperArgs {
                params: self.params.clone(),
                steps: self.steps,
                out: PathBuf::new(),
            },
        }
    }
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

/// Prints progress on stderr once a run has taken more than a second.
struct Progress {
    start: Instant,
    label: String,
    shown: bool,
}

impl Progress {
    fn new(label: String) -> Self {
        Progress {
            start: Instant::now(),
            label,
            shown: false,
        }
    }
    fn update(&mut self, done: usize, total: usize) {
        if self.start.elapsed().as_secs_f64() > 1.0 && (done % 10 == 0 || done == total) {
            eprint!("\r{}: {done}/{total}", self.label);
            let _ = std::io::stderr().flush();
            self.shown = true;
        }
    }
    fn finish(self) {
        if self.shown {
            eprintln!();
        }
    }
}

fn load_params(path: Option<&Path>) -> Result<ExpanderParams, ExpanderError> {
    match path {
        Some(p) => Ok(ExpanderParams::from_file(p)?),
        None => Ok(ExpanderParams::default()),
    }
}

fn case_name(p: &ExpanderParams) -> String {
    let rpm = p.operation.speed_rpm;
    match p.operation.filling_deg {
        Some(f) => format!("n{rpm}_fill{f}"),
        None => format!("n{rpm}_no_steam"),
    }
}

fn run_case(params: &ExpanderParams, out: &Path) -> Result<Revolution, ExpanderError> {
    params.validate()?;
    let name = case_name(params);
    let mut progress = Progress::new(name.clone());
    let rev = run_revolution(params, |d, t| progress.update(d, t))?;
    progress.finish();
    files::write_atomic(&out.join(format!("{name}.csv")), &table::to_csv(&rev)?)?;
    let s = summary::summarize(&rev);
    files::write_atomic(&out.join(format!("{name}.json")), &summary::to_json(&s)?)?;
    println!(
        "{name}: brake torque {:.3} .. {:.3} N m, peak lateral force on piston 1 {:.1} N, work balance error {:.2e}",
        s.quantities["brake_torque_nm"].min,
        s.quantities["brake_torque_nm"].max,
        s.quantities["piston1_lateral_magnitude_n"].max,
        s.work_balance.relative_error
    );
    Ok(rev)
}

fn paper(args: &PaperArgs) -> Result<(), ExpanderError> {
    let mut base = load_params(args.params.as_deref())?;
    if let Some(k) = args.steps {
        base.operation.steps_per_revolution = k;
    }
    base.validate()?;
    files::ensure_dir(&args.out)?;
    let mut no_steam = Vec::new();
    for rpm in [2000.0, 4000.0, 6000.0] {
        let mut p = base.clone();
        p.operation.speed_rpm = rpm;
        p.operation.filling_deg = None;
        no_steam.push(run_case(&p, &args.out)?);
    }
    let mut fills = Vec::new();
    for fill in [15.0, 45.0, 90.0] {
        let mut p = base.clone();
        p.operation.speed_rpm = 2000.0;
        p.operation.filling_deg = Some(fill);
        fills.push(run_case(&p, &args.out)?);
    }
    let ns: Vec<&Revolution> = no_steam.iter().collect();
    let fs: Vec<&Revolution> = fills.iter().collect();
    figures::figure8(&args.out.join("figure8_lateral_force_no_steam.svg"), &ns)?;
    figures::figure9(
        &args.out.join("figure9_filling_2000rpm.svg"),
        &fs,
        Some(&no_steam[0]),
    )?;
    figures::brake_torque(&args.out.join("brake_torque.svg"), &fs)?;
    println!(
        "wrote {} (CSV and JSON per case, SVG figures)",
        args.out.display()
    );
    Ok(())
}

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
    let c = &args.common;
    let p = case_params(args)?;
    files::ensure_dir(&c.out)?;
    let rev = run_case(&p, &c.out)?;
    let name = case_name(&p);
    figures::figure8(&c.out.join(format!("{name}_lateral_force.svg")), &[&rev])?;
    figures::brake_torque(&c.out.join(format!("{name}_brake_torque.svg")), &[&rev])?;
    if p.operation.filling_deg.is_some() {
        figures::figure9(
            &c.out.join(format!("{name}_pressure_lateral.svg")),
            &[&rev],
            None,
        )?;
    }
    Ok(())
}

fn free(args: &FreeArgs) -> Result<(), ExpanderError> {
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
    files::ensure_dir(&args.out)?;
    let name = match p.operation.filling_deg {
        Some(f) => format!("free_fill{f}"),
        None => "free_no_steam".to_string(),
    };
    let mut progress = Progress::new(format!("{name} (revolutions)"));
    let run = expander::free_running::run_free(&p, |d, t| progress.update(d, t))?;
    progress.finish();
    files::write_atomic(
        &args.out.join(format!("{name}.csv")),
        &expander::report::free::to_csv(&run)?,
    )?;
    files::write_atomic(
        &args.out.join(format!("{name}.json")),
        &expander::report::free::to_json(&run)?,
    )?;
    expander::report::free::speed_plot(&args.out.join(format!("{name}_speed.svg")), &run)?;
    if let Some(last) = run.revolutions.last() {
        println!(
            "{name}: revolution {}: mean speed {:.2} rpm, ripple {:.3} % ({} steps)",
            last.revolution,
            last.mean_speed_rpm,
            100.0 * last.ripple,
            run.steps
        );
    }
    Ok(())
}

fn main() {
    let cli = Cli::parse();
    let result = match cli.command {
        None => paper(&PaperArgs {
            out: PathBuf::from("out"),
            ..Default::default()
        }),
        Some(Command::Paper(a)) => paper(&a),
        Some(Command::Run(a)) => run(&a),
        Some(Command::Free(a)) => free(&a),
        Some(Command::Export(a)) => {
            case_params(&a.as_run()).and_then(|p| expander::export::write_model_file(&p, &a.out))
        }
        Some(Command::Params { out }) => ExpanderParams::default()
            .to_toml_string()
            .map_err(ExpanderError::from)
            .and_then(|t| match out {
                Some(p) => files::write_atomic(&p, t.as_bytes()),
                None => {
                    print!("{t}");
                    Ok(())
                }
            }),
    };
    if let Err(e) = result {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}
