//! `expander optimize`: minimise figures of merit over parameter paths.

use crate::{say, ParamsArgs, SteamArgs};
use clap::Args;
use expander::error::{short_number, ExpanderError};
use expander::params::{Counterweight, MAX_COUNTERWEIGHTS};
use expander::report::files::OutputSet;
use expander::report::plot::{render, Panel, Series};
use expander::revolution::run_revolution;
use expander::study::gradient::{CentralDifferences, ExactSensitivities, GradientSource};
use expander::study::optimize::{
    optimize, HistoryRow, Limit, Method, Outcome, Problem, Relation, Settings, Term, Variable,
};
use expander::ExpanderParams;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use outputs::table::Cell;
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

/// The optimiser's method.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum MethodArg {
    /// Trust region on the figures' step-by-step models (one evaluation per iteration).
    TrustRegion,
    /// Augmented Lagrangian over L-BFGS.
    Lbfgs,
}

/// The optimiser's source of gradients.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum Gradient {
    /// Exact sensitivities.
    Exact,
    /// Central differences of whole revolutions.
    Differences,
}

#[derive(Args)]
#[command(after_long_help = "\
Examples:
  expander optimize --rpm 6000 --no-steam --counterweights 1 \\
      --minimize shaft_bearing_moment_peak_nm \\
      --vary 'bodies.counterweights[0].mass_kg=0:2' \\
      --vary 'bodies.counterweights[0].angle_deg=-90:90'

  expander optimize --rpm 6000 --no-steam --counterweights 2 \\
      --minimize shaft_bearing_moment_peak_nm --weight shaft_bearing_force_h1_n=1 \\
      --vary 'bodies.counterweights[0].mass_kg=0:1' \\
      --vary 'bodies.counterweights[1].mass_kg=0:1' --subject-to 'total_mass_kg<=8'

Figures of merit: every joint's `{joint}_force_peak_n` and `{joint}_moment_peak_nm`,
`shaft_bearing_moment_h1_nm` and `shaft_bearing_force_h1_n` (the load turning with the
shaft), `piston_lateral_force_peak_n`, `gear_tooth_force_peak_n`, `brake_torque_{max,min,mean}_nm`,
`steam_work_j`, `total_mass_kg`. A figure written NAME^2 enters squared (smooth where an
amplitude reaches zero). Parameter paths: `expander params --list` (a parameter file's
counterweights add `bodies.counterweights[k].*`).

Writes optimum.toml (the optimised parameter file), optimize.json (optimum, objective,
limits, history, termination, revolutions run), optimize_history.csv, optimize_history.svg
(objective per iteration) and shaft_bearing_moment.svg (the shaft bearing's moment over the
revolution before and after). Every variable, bound and figure is checked before the first
revolution. A limit not met, or a run stopped at a point the model cannot run, is an error
(exit status 1) reported after the files are written.")]
pub(crate) struct OptimizeArgs {
    /// Figure of merit to minimise (weight 1); NAME^2 for its square.
    #[arg(long, value_name = "FIGURE")]
    minimize: String,
    /// A further term of the objective: W times FIGURE (or FIGURE^2); repeatable.
    #[arg(long, value_name = "FIGURE=W")]
    weight: Vec<String>,
    /// A parameter path to vary between bounds [its unit]; repeatable.
    #[arg(long, value_name = "PATH=LO:HI", required = true)]
    vary: Vec<String>,
    /// A limit on a figure of merit (FIGURE<=VALUE or FIGURE>=VALUE); repeatable.
    #[arg(long, value_name = "FIGURE<=VALUE")]
    subject_to: Vec<String>,
    /// Shaft speed [rpm] (default: the parameter file's).
    #[arg(long, allow_negative_numbers = true)]
    rpm: Option<f64>,
    #[command(flatten)]
    steam: SteamArgs,
    #[command(flatten)]
    file: ParamsArgs,
    /// Add K point counterweights of zero mass to the parameters, to be
    /// varied: at radius R (the plate radius) and z = +-(l_pr + R) / 2,
    /// alternately on the plate's high side above O (angle 0) and on its
    /// low side below O (angle 180 deg).
    #[arg(long, value_name = "K", default_value_t = 0)]
    counterweights: usize,
    /// Most iterations (with `--method lbfgs`: per augmented-Lagrangian
    /// pass with limits).
    #[arg(long, default_value_t = 100)]
    max_iterations: u64,
    /// How the optimum is searched for: `trust-region` (each iteration one
    /// evaluation of every step's loads and their derivatives, and a convex
    /// subproblem with each peak in epigraph form; suited to peaks) or
    /// `lbfgs` (augmented Lagrangian over L-BFGS on the figures' values
    /// and gradients).
    #[arg(long, value_enum, default_value_t = MethodArg::TrustRegion)]
    method: MethodArg,
    /// Where the gradients come from: `exact` (one differentiated
    /// revolution per gradient; the machine without joint friction) or
    /// `differences` (central differences, 2n + 1 revolutions for n
    /// variables; any figure, friction included).
    #[arg(long, value_enum, default_value_t = Gradient::Exact)]
    gradient: Gradient,
    /// Output directory.
    #[arg(long, default_value = "out")]
    out: PathBuf,
}

fn usage(text: String) -> ExpanderError {
    ExpanderError::Output(text)
}

/// A number of the command line, checked as a parameter file's are: a
/// finite number (`nan` and `inf` parse, but mean no bound or weight).
fn number(text: &str, what: &str) -> Result<f64, ExpanderError> {
    match text.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(usage(format!(
            "{what}: `{}` is not a finite number",
            text.trim()
        ))),
        Err(_) => Err(usage(format!("{what}: `{text}` is not a number"))),
    }
}

/// `PATH=LO:HI`.
fn parse_vary(text: &str) -> Result<Variable, ExpanderError> {
    let bad = || usage(format!("--vary `{text}`: expected PATH=LO:HI"));
    let (path, range) = text.split_once('=').ok_or_else(bad)?;
    let (lo, hi) = range.split_once(':').ok_or_else(bad)?;
    Ok(Variable {
        path: path.trim().to_string(),
        lower: number(lo, &format!("lower bound of `{}`", path.trim()))?,
        upper: number(hi, &format!("upper bound of `{}`", path.trim()))?,
    })
}

/// `FIGURE<=VALUE` or `FIGURE>=VALUE`.
fn parse_limit(text: &str) -> Result<Limit, ExpanderError> {
    let (figure, relation, value) = if let Some((f, v)) = text.split_once("<=") {
        (f, Relation::AtMost, v)
    } else if let Some((f, v)) = text.split_once(">=") {
        (f, Relation::AtLeast, v)
    } else {
        return Err(usage(format!(
            "--subject-to `{text}`: expected FIGURE<=VALUE or FIGURE>=VALUE"
        )));
    };
    Ok(Limit {
        figure: figure.trim().to_string(),
        relation,
        value: number(value, &format!("limit on `{}`", figure.trim()))?,
    })
}

/// The case: parameter file, then the options that override it.
fn base_params(args: &OptimizeArgs) -> Result<ExpanderParams, ExpanderError> {
    let mut p = args.file.load()?;
    if let Some(rpm) = args.rpm {
        p.operation.speed_rpm = rpm;
    }
    args.steam.apply(&mut p);
    let (r, l) = (p.geometry.plate_radius_m, p.geometry.rod_length_m);
    // Counted before any is made.
    let have = p.bodies.counterweights.len();
    if args.counterweights > MAX_COUNTERWEIGHTS.saturating_sub(have) {
        return Err(usage(format!(
            "--counterweights {}: at most {MAX_COUNTERWEIGHTS} counterweights in all \
             (the parameter file has {have})",
            args.counterweights
        )));
    }
    for k in 0..args.counterweights {
        let (z, angle) = if k % 2 == 0 {
            (1.0, 0.0)
        } else {
            (-1.0, 180.0)
        };
        p.bodies
            .counterweights
            .push(Counterweight::point(0.0, r, z * 0.5 * (l + r), angle));
    }
    p.validate()?;
    Ok(p)
}

/// A progress line on standard error, drawn once the run has taken a second.
struct Progress {
    bar: ProgressBar,
    started: Instant,
    revolutions: AtomicUsize,
}

impl Progress {
    fn new() -> Self {
        let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::hidden());
        if let Ok(style) = ProgressStyle::with_template("{spinner} {msg} ({elapsed})") {
            bar.set_style(style);
        }
        Progress {
            bar,
            started: Instant::now(),
            revolutions: AtomicUsize::new(0),
        }
    }

    fn show(&self) {
        if self.bar.is_hidden() && self.started.elapsed() > Duration::from_secs(1) {
            self.bar.set_draw_target(ProgressDrawTarget::stderr());
        }
    }

    fn revolution(&self) {
        let n = self.revolutions.fetch_add(1, Ordering::Relaxed) + 1;
        self.show();
        self.bar.set_position(n as u64);
    }

    fn iteration(&self, row: &HistoryRow) {
        self.show();
        self.bar.set_message(format!(
            "pass {} iteration {}: objective {}, {} revolutions",
            row.outer,
            row.iteration,
            short_number(row.objective, 8),
            self.revolutions.load(Ordering::Relaxed)
        ));
    }
}

pub(crate) fn optimize_command(args: &OptimizeArgs) -> Result<(), ExpanderError> {
    let base = base_params(args)?;
    let mut objective = vec![Term::parse(&args.minimize, 1.0)];
    for w in &args.weight {
        let (figure, weight) = w
            .rsplit_once('=')
            .ok_or_else(|| usage(format!("--weight `{w}`: expected FIGURE=W")))?;
        objective.push(Term::parse(
            figure,
            number(weight, &format!("weight of `{figure}`"))?,
        ));
    }
    let problem = Problem {
        base,
        variables: args
            .vary
            .iter()
            .map(|v| parse_vary(v))
            .collect::<Result<_, _>>()?,
        objective,
        limits: args
            .subject_to
            .iter()
            .map(|l| parse_limit(l))
            .collect::<Result<_, _>>()?,
    };
    let settings = Settings {
        max_iterations: args.max_iterations,
        method: match args.method {
            MethodArg::TrustRegion => Method::TrustRegion,
            MethodArg::Lbfgs => Method::Lbfgs,
        },
        ..Settings::default()
    };
    let set = OutputSet::create(&args.out)?;
    let started = Instant::now();
    let progress = Progress::new();
    let tick = || progress.revolution();
    let source: &dyn GradientSource = match args.gradient {
        Gradient::Exact => &ExactSensitivities,
        Gradient::Differences => &CentralDifferences::default(),
    };
    let outcome = optimize(&problem, source, &settings, &tick, &mut |row| {
        progress.iteration(row)
    })
    .map_err(|e| usage(e.to_string()))?;
    progress.bar.finish_and_clear();
    write_outputs(set, &problem, &outcome, started.elapsed())?;
    let line = format!(
        "objective {} -> {} after {} iterations ({} revolutions): {}\n",
        short_number(outcome.objective_start, 8),
        short_number(outcome.objective, 8),
        outcome.history.len().saturating_sub(1),
        outcome.revolutions,
        outcome.termination
    );
    say(&line)?;
    if let Some(why) = &outcome.failure {
        return Err(usage(format!("no valid optimum: {why}")));
    }
    if outcome.unmet.is_empty() {
        Ok(())
    } else {
        Err(usage(format!(
            "no feasible point found: {}",
            outcome.unmet.join("; ")
        )))
    }
}

/// The shaft bearing's transverse moment |M| over the revolution [deg, N m].
fn bearing_moment_curve(params: &ExpanderParams) -> Result<Vec<(f64, f64)>, ExpanderError> {
    let rev = run_revolution(params, |_, _| {})?;
    Ok(rev
        .steps
        .iter()
        .map(|s| {
            (
                s.phi_rad.to_degrees(),
                s.shaft_bearing().torque_on_i_w_nm.norm(),
            )
        })
        .collect())
}

fn svg(panels: &[Panel]) -> Result<Vec<u8>, ExpanderError> {
    render("", 1, 1, panels, 900, 520)
        .map(String::into_bytes)
        .map_err(|e| usage(format!("cannot draw the figure: {e}")))
}

fn write_outputs(
    mut set: OutputSet,
    problem: &Problem,
    outcome: &Outcome,
    elapsed: Duration,
) -> Result<(), ExpanderError> {
    set.write("optimum.toml", outcome.params.to_toml_string()?.as_bytes())?;
    // history table
    let mut names: Vec<String> = ["pass", "iteration", "objective", "violation"]
        .map(String::from)
        .to_vec();
    names.extend(problem.variables.iter().map(|v| v.path.clone()));
    let name = "optimize_history.csv";
    let mut csv = set.table(name, names)?;
    for row in &outcome.history {
        let mut cells = vec![
            Cell::Count(row.outer as u64),
            Cell::Count(row.iteration),
            Cell::Number(row.objective),
            Cell::Number(row.violation),
        ];
        cells.extend(row.x.iter().map(|&x| Cell::Number(x)));
        let at = || format!("pass {} iteration {}", row.outer, row.iteration);
        csv.cells(cells, at)?;
    }
    set.close_table(name, csv)?;
    // the report
    let mut json = expander::study::optimize::report(problem, outcome);
    json["program"] = format!("expander {}", env!("CARGO_PKG_VERSION")).into();
    json["run_time_s"] = elapsed.as_secs_f64().into();
    let text = serde_json::to_string_pretty(&json)
        .map_err(|e| usage(format!("cannot write optimize.json: {e}")))?;
    set.write("optimize.json", text.as_bytes())?;
    // figures
    let history = Panel {
        title: "Objective per iteration".into(),
        x_label: "iteration (all passes)".into(),
        y_label: "objective".into(),
        series: vec![Series {
            label: problem
                .objective
                .iter()
                .map(ToString::to_string)
                .collect::<Vec<_>>()
                .join(" + "),
            points: (outcome.history.iter().enumerate())
                .map(|(k, r)| (k as f64, r.objective))
                .collect(),
            shape: None,
        }],
        equal_aspect: false,
    };
    set.write("optimize_history.svg", &svg(&[history])?)?;
    let start_params = problem.base.with_all(
        &(problem.variables.iter().map(|v| v.path.as_str()))
            .zip(outcome.start.iter().copied())
            .collect::<Vec<_>>(),
    )?;
    // the two revolutions side by side
    let (before, after) = rayon::join(
        || bearing_moment_curve(&start_params),
        || bearing_moment_curve(&outcome.params),
    );
    let moment = Panel {
        title: "Shaft bearing moment over the revolution".into(),
        x_label: "shaft angle phi [deg]".into(),
        y_label: "|M| ON the shaft BY the ground at O [N m]".into(),
        series: vec![
            Series {
                label: "start".into(),
                points: before?,
                shape: None,
            },
            Series {
                label: "optimum".into(),
                points: after?,
                shape: None,
            },
        ],
        equal_aspect: false,
    };
    set.write("shaft_bearing_moment.svg", &svg(&[moment])?)?;
    Ok(set.commit()?)
}
