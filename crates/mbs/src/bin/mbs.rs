//! `mbs`: check, run and convert multibody model files (TOML or JSON).

use clap::{Parser, Subcommand};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use mbs::animate::{AnimateOptions, ForceArrows};
use mbs::{check::check, file, output, Format, MbsError};
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

#[derive(Parser)]
#[command(
    name = "mbs",
    version,
    about = "Rigid multibody mechanisms from model files (TOML or JSON, SI units): check them, run their analyses, convert them."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Read a model file and report its bodies, joints, equations, degrees
    /// of freedom (by rank and by the mobility formula), redundant equations
    /// and whether each joint's reactions are unique.
    Check {
        /// The model file (.toml or .json).
        file: PathBuf,
        /// Replace the value at a field path of the file (`bodies[2].mass=1.5`,
        /// `parameters.n=40`), VALUE read as TOML; may be repeated.
        #[arg(long = "set", value_name = "PATH=VALUE")]
        set: Vec<String>,
    },
    /// Run the file's analyses: one CSV table per analysis, summary.json and
    /// the SVG plots the file asks for, written whole or not at all.
    Run {
        /// The model file (.toml or .json).
        file: PathBuf,
        /// Output directory.
        #[arg(long, default_value = "out")]
        out: PathBuf,
        /// Replace the value at a field path of the file (`bodies[2].mass=1.5`,
        /// `parameters.n=40`), VALUE read as TOML; may be repeated.
        #[arg(long = "set", value_name = "PATH=VALUE")]
        set: Vec<String>,
        /// Also write the first time history as a 3-D animation:
        /// animation.glb (glTF 2.0) and animation.html (a page that plays it).
        #[arg(long)]
        animate: bool,
        /// Draw the reaction forces of these joints (or `all`) as arrows in
        /// the animation (implies --animate).
        #[arg(long, value_name = "JOINT,...|all", value_delimiter = ',')]
        animate_forces: Vec<String>,
    },
    /// Write the file as an FMI 3.0 co-simulation unit (FMU): the forward
    /// dynamics of the analysis its [fmu] table names, with that table's
    /// inputs and outputs and the file's numeric parameters.
    Fmu {
        /// The model file (.toml or .json), with an [fmu] table.
        file: PathBuf,
        /// The FMU to write.
        #[arg(long, default_value = "model.fmu")]
        out: PathBuf,
    },
    /// Convert a model file between TOML and JSON (formats from the names).
    Convert {
        /// The file to read.
        input: PathBuf,
        /// The file to write.
        output: PathBuf,
    },
    /// Print the JSON Schema of model files.
    Schema {
        /// File to write (stdout if absent).
        #[arg(long)]
        out: Option<PathBuf>,
    },
}

/// A progress bar on stderr (drawn only on a terminal), shown once a run
/// has taken more than a second: rows of a grid, or the share of the time
/// grid a simulation has crossed.
struct Progress {
    start: Instant,
    bar: Option<ProgressBar>,
}

impl Progress {
    fn update(&mut self, analysis: &str, done: usize, total: usize) {
        if self.bar.is_none() && self.start.elapsed() > Duration::from_secs(1) && done < total {
            let bar =
                ProgressBar::with_draw_target(Some(total as u64), ProgressDrawTarget::stderr());
            if let Ok(style) =
                ProgressStyle::with_template("{msg} {wide_bar} {percent}% ({elapsed}, eta {eta})")
            {
                bar.set_style(style);
            }
            self.bar = Some(bar);
        }
        if let Some(bar) = &self.bar {
            bar.set_message(analysis.to_string());
            bar.set_length(total as u64);
            bar.set_position(done as u64);
            if done == total {
                bar.finish_and_clear();
                self.bar = None;
                self.start = Instant::now();
            }
        }
    }
}

/// Writes to stdout: a closed pipe (`mbs check f | head`) ends the command
/// quietly, a full disk with a one-line error.
fn say(text: &str) {
    if let Err(e) = outputs::stdout::write(text) {
        outputs::stdout::exit_after(&e);
    }
}

fn run_command(cli: Cli) -> Result<(), (Option<PathBuf>, MbsError)> {
    let at = |p: &Path| {
        let p = p.to_path_buf();
        move |e| (Some(p), e)
    };
    match cli.command {
        Command::Check { file: path, set } => {
            let model = file::read_with(&path, &set).map_err(at(&path))?;
            let report = check(&model).map_err(at(&path))?;
            say(&report.to_string());
        }
        Command::Run {
            file: path,
            out,
            set,
            animate,
            animate_forces,
        } => {
            let model = file::read_with(&path, &set).map_err(at(&path))?;
            let mut progress = Progress {
                start: Instant::now(),
                bar: None,
            };
            // The output files' errors name their own path.
            let animate = (animate || !animate_forces.is_empty()).then(|| AnimateOptions {
                dir: path.parent().map(Path::to_path_buf).unwrap_or_default(),
                forces: match animate_forces.as_slice() {
                    [] => ForceArrows::None,
                    [all] if all == "all" => ForceArrows::All,
                    names => ForceArrows::Joints(names.to_vec()),
                },
            });
            let written = output::run_into_with(&model, &out, animate.as_ref(), &mut |a, d, t| {
                progress.update(a, d, t)
            })
            .map_err(|e| match e {
                MbsError::Io { .. } | MbsError::Output { .. } => (None, e),
                e => (Some(path.clone()), e),
            })?;
            for w in &written.warnings {
                // A closed stderr does not stop the run.
                let _ = writeln!(std::io::stderr(), "warning: {}: {w}", path.display());
            }
            for (name, rows, columns) in &written.tables {
                say(&format!(
                    "{name}: {rows} rows x {columns} columns -> {}\n",
                    out.join(format!("{name}.csv")).display()
                ));
            }
            say(&format!(
                "wrote {} files into {}\n",
                written.files,
                out.display()
            ));
        }
        Command::Fmu { file: path, out } => {
            file::read(&path).map_err(at(&path))?;
            let text = std::fs::read_to_string(&path).map_err(|source| {
                (
                    None,
                    MbsError::Io {
                        path: path.display().to_string(),
                        source,
                    },
                )
            })?;
            let format = Format::of_path(&path).map_err(at(&path))?;
            let library =
                std::fs::read(library_path().map_err(|e| (None, e))?).map_err(|source| {
                    (
                        None,
                        MbsError::Io {
                            path: mbs::fmu::library_file_name(mbs::fmu::LIBRARY),
                            source,
                        },
                    )
                })?;
            let made = mbs::fmu::export(&text, format, &library).map_err(at(&path))?;
            outputs::files::write_atomic(&out, &made.bytes).map_err(|e| (None, e.into()))?;
            let count = |c| made.variables.iter().filter(|v| v.causality == c).count();
            use mbs::fmi::Causality;
            say(&format!(
                "{}: FMI 3.0 co-simulation, {} input(s), {} output(s), {} parameter(s)\n",
                out.display(),
                count(Causality::Input),
                count(Causality::Output),
                count(Causality::Parameter)
            ));
        }
        Command::Convert { input, output } => {
            let model = file::read(&input).map_err(at(&input))?;
            let format = Format::of_path(&output).map_err(|e| (None, e))?;
            let text = file::to_text(&model, format).map_err(|e| (None, e))?;
            output::write_file(&output, &text).map_err(|e| (None, e))?;
        }
        Command::Schema { out } => {
            let schema = schemars::schema_for!(mbs::ModelFile);
            let text = serde_json::to_string_pretty(&schema).unwrap_or_default() + "\n";
            match out {
                Some(p) => output::write_file(&p, &text).map_err(|e| (None, e))?,
                None => say(&text),
            }
        }
    }
    Ok(())
}

/// The FMU's shared library next to this executable (or, for a test
/// binary in `deps/`, one folder up), with the command that builds it when
/// absent.
fn library_path() -> Result<PathBuf, MbsError> {
    let name = mbs::fmu::library_file_name(mbs::fmu::LIBRARY);
    let exe = std::env::current_exe().map_err(|source| MbsError::Io {
        path: "(this program)".into(),
        source,
    })?;
    let mut tried = Vec::new();
    for dir in exe
        .parent()
        .into_iter()
        .flat_map(|d| [d.to_path_buf(), d.join("..")])
    {
        let p = dir.join(&name);
        if p.is_file() {
            return Ok(p);
        }
        tried.push(p.display().to_string());
    }
    Err(MbsError::Fmu(format!(
        "the FMU's shared library {name} is not next to this program (looked for {}): build it \
         with `cargo build --release -p ranotor-fmu` (a plain `cargo build --release` builds it too)",
        tried.join(", ")
    )))
}

fn main() {
    let cli: Cli = outputs::stdout::parse_args();
    if let Err((path, e)) = run_command(cli) {
        outputs::interrupt::fail(&match path {
            Some(p) if !e.names_its_file() => format!("error: {}: {e}\n", p.display()),
            _ => format!("error: {e}\n"),
        });
    }
}
