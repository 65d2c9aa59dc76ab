//! `expander`: runs the Ranotor expander model and writes tables and plots.
//!
//! With no arguments it runs the paper's cases (no steam at 2000, 4000 and
//! 6000 rpm; filling 15, 45 and 90 deg at 2000 rpm) into `./out/`.
//!
//! A run's files appear together when it is done (or not at all); the lines
//! on standard output come after them, so a closed pipe (`| head -1`) ends
//! the command quietly with its files written.

mod fmu;
mod free;
mod modes;
mod optimize;
mod params;
mod revolution;
mod sensitivity;
mod sweep;
mod tribology;

use clap::{Args, Parser, Subcommand};
use expander::error::ExpanderError;
use expander::ExpanderParams;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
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
    Paper(PaperCommand),
    /// Run one case.
    Run(RunCommand),
    /// Run the free-running machine (forward dynamics): shaft loaded by the
    /// brake law of `[free_running]` with a flywheel; reports mean speed and ripple.
    Free(FreeArgs),
    /// The free-running machine's speed mode about its operating speed
    /// (flywheel and brake of `[free_running]`): its eigenvalue, the mean
    /// over a revolution of the linear model's speed rate, against the
    /// closed form (brake and steam slopes) x mean(1/J), its time constant
    /// and decay per revolution (`speed_mode.json`), and per shaft angle the
    /// reduced inertia and the rate (`speed_mode.csv`).
    Modes(ModesArgs),
    /// Write the free-running machine as an FMI 3.0 co-simulation unit
    /// (FMU): inputs admission and back pressure, filling angle and load
    /// torque; outputs shaft angle, speed and torque, indicated power,
    /// friction loss, bearing loads, piston 1's lateral force; every
    /// parameter path fixed during a run as a parameter (docs/fmu.md).
    Fmu(FmuArgs),
    /// The contact interfaces over one revolution, the load cycles a rig
    /// must reproduce: per interface (piston skirts, ball joints, shaft and
    /// plate bearings, gear mesh) its normal load, sliding speed, contact
    /// pressure, PV and friction power, one CSV each; the losses and the
    /// mechanical efficiency (summary.json); load against sliding speed, PV
    /// and loss figures. Contact geometry and friction coefficients are the
    /// parameter file's `[tribology]` table (coefficients 0 by default:
    /// friction off).
    Tribology(RunArgs),
    /// Write the model file (for `mbs run`) of one case: the 12 bodies, the
    /// brake driver, the steam forces tabulated against the shaft angle,
    /// the joints' friction.
    Export(ExportArgs),
    /// Minimise a figure of merit (or a weighted sum) over parameter paths
    /// within bounds, subject to limits on other figures: shaft
    /// counterweights against the shaft bearing's moment, for example.
    Optimize(optimize::OptimizeArgs),
    /// Exact derivatives of every signal and figure of merit of one
    /// revolution with respect to parameter paths, raw and normalised
    /// (p/y dy/dp): a CSV per signal family, a JSON table of the figures of
    /// merit and a tornado chart (SVG) of the largest influences on one figure.
    Sensitivity(SensitivityArgs),
    /// Write the default parameters (the paper's values) as TOML to stdout or
    /// a file, or list every parameter path with its unit, default and limits.
    Params {
        /// File to write (stdout if absent).
        #[arg(long)]
        out: Option<PathBuf>,
        /// List the parameter paths (`bodies.piston.mass_kg`, ...) that
        /// `sweep`, `sensitivity` and `optimize` take, instead of the TOML.
        #[arg(long)]
        list: bool,
    },
    /// Run many cases: vary parameters over a grid (`--vary PATH=START:STOP:N`,
    /// `--vary PATH=v1,v2,...`) or a Latin hypercube (`--samples N`), in
    /// parallel, into one table of figures of merit per case (`sweep.csv`),
    /// `sweep.json` and figures; `sweep merge` joins the shards of a split sweep.
    Sweep(sweep::SweepCli),
}

/// The parameter file and the step count that overrides it.
#[derive(Args, Default, Clone)]
pub(crate) struct ParamsArgs {
    /// Parameter file (TOML); missing values take the paper's defaults.
    #[arg(long)]
    params: Option<PathBuf>,
    /// Steps per revolution (overrides the parameter file).
    #[arg(long)]
    steps: Option<usize>,
}

impl ParamsArgs {
    /// The file's parameters (the paper's without one) with `--steps` applied.
    pub(crate) fn load(&self) -> Result<ExpanderParams, ExpanderError> {
        let mut p = load_params(self.params.as_deref())?;
        if let Some(k) = self.steps {
            p.operation.steps_per_revolution = k;
        }
        Ok(p)
    }
}

/// The steam admission of a case.
#[derive(Args, Default, Clone, Copy)]
pub(crate) struct SteamArgs {
    /// Filling angle [deg] (steam admission after top dead centre; default:
    /// the parameter file's).
    #[arg(long, conflicts_with = "no_steam", allow_negative_numbers = true)]
    fill: Option<f64>,
    /// No steam: zero pressure in every cylinder.
    #[arg(long)]
    no_steam: bool,
}

impl SteamArgs {
    /// Sets the filling of `p` as asked (leaves the file's when neither is given).
    pub(crate) fn apply(&self, p: &mut ExpanderParams) {
        if self.no_steam {
            p.operation.filling_deg = None;
        } else if let Some(f) = self.fill {
            p.operation.filling_deg = Some(f);
        }
    }
}

/// Options shared by the revolution subcommands.
#[derive(Args, Default)]
pub(crate) struct PaperArgs {
    #[command(flatten)]
    file: ParamsArgs,
    /// Output directory.
    #[arg(long, default_value = "out")]
    out: PathBuf,
}

/// The 3-D animation of a run.
#[derive(Args, Default, Clone)]
pub(crate) struct AnimateArgs {
    /// Also write the run as a 3-D animation: animation.glb (glTF 2.0) and
    /// animation.html (a page that plays it), with the bearings' reaction
    /// forces as arrows.
    #[arg(long)]
    pub(crate) animate: bool,
    /// The joints whose reaction forces are drawn (or `all`; default the
    /// shaft and plate bearings); implies --animate.
    #[arg(long, value_name = "JOINT,...|all", value_delimiter = ',')]
    pub(crate) animate_forces: Vec<String>,
}

impl AnimateArgs {
    /// The arrows asked for, or `None` without an animation.
    pub(crate) fn arrows(&self) -> Option<expander::animate::ForceArrows> {
        use expander::animate::ForceArrows;
        (self.animate || !self.animate_forces.is_empty()).then(|| {
            match self.animate_forces.as_slice() {
                [] => ForceArrows::Bearings,
                [all] if all == "all" => ForceArrows::All,
                names => ForceArrows::Joints(names.to_vec()),
            }
        })
    }
}

/// `expander paper`.
#[derive(Args, Default)]
pub(crate) struct PaperCommand {
    #[command(flatten)]
    pub(crate) paper: PaperArgs,
    #[command(flatten)]
    pub(crate) animate: AnimateArgs,
}

/// `expander run`.
#[derive(Args)]
pub(crate) struct RunCommand {
    #[command(flatten)]
    pub(crate) run: RunArgs,
    #[command(flatten)]
    pub(crate) animate: AnimateArgs,
}

#[derive(Args)]
pub(crate) struct RunArgs {
    /// Shaft speed [rpm].
    #[arg(long, allow_negative_numbers = true)]
    rpm: f64,
    #[command(flatten)]
    steam: SteamArgs,
    #[command(flatten)]
    common: PaperArgs,
}

/// The options of `run`, with `--out` naming the model file.
#[derive(Args)]
pub(crate) struct ExportArgs {
    /// Shaft speed [rpm] (positive).
    #[arg(long, allow_negative_numbers = true)]
    rpm: f64,
    #[command(flatten)]
    steam: SteamArgs,
    #[command(flatten)]
    file: ParamsArgs,
    /// The model file to write (.toml or .json).
    #[arg(long, default_value = "expander.toml")]
    out: PathBuf,
}

impl ExportArgs {
    fn as_run(&self) -> RunArgs {
        RunArgs {
            rpm: self.rpm,
            steam: self.steam,
            common: PaperArgs {
                file: self.file.clone(),
                out: PathBuf::new(),
            },
        }
    }
}

#[derive(Args)]
pub(crate) struct SensitivityArgs {
    /// The operating point (at 0 rpm a quasi-static sweep, without the
    /// speed among the parameters), the parameter file and the output.
    #[command(flatten)]
    case: RunArgs,
    /// Parameter paths to differentiate with respect to, comma-separated
    /// (default: every continuous path that changes the revolution; see
    /// `expander params --list`).
    #[arg(long, value_delimiter = ',')]
    wrt: Option<Vec<String>>,
    /// The figure of merit of the tornado chart (a name of
    /// `sensitivity_figures.json`, e.g. `shaft_bearing_moment_peak_nm`).
    #[arg(long, default_value = sensitivity::DEFAULT_TORNADO)]
    tornado: String,
}

#[derive(Args)]
pub(crate) struct FreeArgs {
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
    /// Input table (CSV): a `time_s` column and any of
    /// `admission_pressure_pa`, `back_pressure_pa`, `filling_deg`,
    /// `load_torque_nm`, each row's values holding until the next row's
    /// time (piecewise constant); the load replaces the brake law. The run
    /// then goes by time (`--until`, `--every`) into `free_inputs.csv`,
    /// the FMU's outputs at every sample time.
    #[arg(long)]
    inputs: Option<PathBuf>,
    /// End time of a run with `--inputs` [s].
    #[arg(long, default_value_t = 0.5)]
    until: f64,
    /// Sample interval of a run with `--inputs` [s].
    #[arg(long, default_value_t = 1e-3)]
    every: f64,
    /// Output directory.
    #[arg(long, default_value = "out")]
    out: PathBuf,
    #[command(flatten)]
    pub(crate) animate: AnimateArgs,
}

#[derive(Args)]
pub(crate) struct ModesArgs {
    /// Filling angle [deg] (default: the parameter file's, 15 deg).
    #[arg(long, allow_negative_numbers = true)]
    fill: Option<f64>,
    /// Operating speed [rpm] (default: `free_running.start_speed_rpm`).
    #[arg(long, allow_negative_numbers = true)]
    rpm: Option<f64>,
    /// Shaft angles sampled over the revolution.
    #[arg(long, default_value_t = 72)]
    angles: usize,
    /// Parameter file (TOML); missing values take the defaults.
    #[arg(long)]
    params: Option<PathBuf>,
    /// Output directory.
    #[arg(long, default_value = "out")]
    out: PathBuf,
}

#[derive(clap::Args, Debug)]
pub(crate) struct FmuArgs {
    /// Parameter file (TOML); missing values take the defaults. Its values
    /// are the FMU parameters' start values.
    #[arg(long)]
    params: Option<PathBuf>,
    /// The FMU file to write.
    #[arg(long, default_value = "expander.fmu")]
    out: PathBuf,
    /// The shaft speed as input instead of the load torque: the machine
    /// held at that speed (the inverse dynamics of `expander run`), the
    /// shaft torque an output (docs/fmu.md).
    #[arg(long)]
    imposed_speed: bool,
    /// The version of the standard the description declares: 3 (FMI 3.0)
    /// or 2 (FMI 2.0, for importers that speak only 2.0; the same library
    /// carries both interfaces).
    #[arg(long, default_value_t = 3, value_parser = clap::value_parser!(u8).range(2..=3))]
    fmi_version: u8,
}

/// A progress bar on standard error (drawn only on a terminal; a closed
/// standard error is ignored).
pub(crate) fn progress_bar(label: String, total: usize) -> ProgressBar {
    let bar = ProgressBar::with_draw_target(Some(total as u64), ProgressDrawTarget::stderr());
    if let Ok(style) = ProgressStyle::with_template("{msg} {wide_bar} {pos}/{len} ({elapsed})") {
        bar.set_style(style);
    }
    bar.set_message(label);
    bar
}

/// Writes to standard output; a closed pipe or a full disk is an error the
/// caller can tell apart ([`ExpanderError::Stdout`]).
pub(crate) fn say(text: &str) -> Result<(), ExpanderError> {
    outputs::stdout::write(text).map_err(ExpanderError::Stdout)
}

/// `Ok` if `path` can name a file to write (`example`: a file name to suggest): not a directory, and not
/// written as one (`newdir/`, whose last component would otherwise become
/// the file's name).
pub(crate) fn file_path(path: &Path, example: &str) -> Result<(), ExpanderError> {
    let text = path.as_os_str().to_string_lossy();
    let dir_like = text.ends_with('/') || text.ends_with(std::path::MAIN_SEPARATOR);
    if dir_like || path.is_dir() {
        return Err(ExpanderError::Output(format!(
            "--out `{text}` names a directory: give the file to write (e.g. `{}`)",
            Path::new(text.trim_end_matches('/'))
                .join(example)
                .display()
        )));
    }
    Ok(())
}

pub(crate) fn load_params(path: Option<&Path>) -> Result<ExpanderParams, ExpanderError> {
    match path {
        Some(p) => Ok(ExpanderParams::from_file(p)?),
        None => Ok(ExpanderParams::default()),
    }
}

fn main() {
    let cli: Cli = outputs::stdout::parse_args();
    let result = match cli.command {
        None => revolution::paper(&PaperCommand {
            paper: PaperArgs {
                out: PathBuf::from("out"),
                ..Default::default()
            },
            ..Default::default()
        }),
        Some(Command::Paper(a)) => revolution::paper(&a),
        Some(Command::Run(a)) => revolution::run(&a),
        Some(Command::Free(a)) => free::free_run(&a),
        Some(Command::Modes(a)) => modes::modes(&a),
        Some(Command::Fmu(a)) => fmu::fmu(&a),
        Some(Command::Tribology(a)) => tribology::tribology(&a),
        Some(Command::Export(a)) => file_path(&a.out, "expander.toml")
            .and_then(|()| revolution::operating_point(&a.as_run()))
            .and_then(|p| expander::export::write_model_file(&p, &a.out)),
        Some(Command::Optimize(a)) => optimize::optimize_command(&a),
        Some(Command::Sensitivity(a)) => sensitivity::sensitivity(&a),
        Some(Command::Params { out, list }) => params::params(out.as_deref(), list),
        Some(Command::Sweep(a)) => sweep::sweep(&a),
    };
    match result {
        Ok(()) => {}
        Err(ExpanderError::Stdout(e)) => outputs::stdout::exit_after(&e),
        Err(e) => outputs::interrupt::fail(&format!("error: {e}\n")),
    }
}
