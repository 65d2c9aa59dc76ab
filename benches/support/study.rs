//! The work of the design-study commands, through the library calls the
//! `expander` command makes (`crates/expander/src/bin/expander/`), so that
//! the benches time what a user waits for: `sweep` (its table, record and
//! figures written into a scratch directory, as the command does),
//! `optimize` of the counterweight of `docs/design-studies.md`, `sensitivity`
//! and the revolutions of `paper`.
#![allow(dead_code)]

use expander::params::Counterweight;
use expander::report::files::OutputSet;
use expander::revolution::run_revolution;
use expander::study::gradient::{CentralDifferences, ExactSensitivities, GradientSource};
use expander::study::optimize::{optimize, Outcome, Problem, Settings, Term, Variable};
use expander::study::sensitivity::{default_paths, run_revolution_sensitivities_with};
use expander::study::sweep::case::{figure_columns, run_cases};
use expander::study::sweep::plots::{draws, plot_figures, plots, PlotData};
use expander::study::sweep::table::{columns, row_cells};
use expander::study::sweep::{Axis, Design, Sampling, SweepRecord};
use expander::ExpanderParams;
use std::path::{Path, PathBuf};

/// A scratch output directory of this process, `name` in the system's
/// temporary directory (removed by [`remove_scratch`]).
pub fn scratch(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("ranotor-bench-{}-{name}", std::process::id()))
}

/// Removes a directory made by [`scratch`] (a leftover is harmless).
pub fn remove_scratch(dir: &Path) {
    let _ = std::fs::remove_dir_all(dir);
}

/// The grid of `expander sweep --vary A --vary B ...` over the defaults.
pub fn grid(vary: &[&str]) -> (ExpanderParams, Design) {
    let base = ExpanderParams::default();
    let axes = vary
        .iter()
        .map(|a| Axis::parse(a, &base).expect("a valid axis"))
        .collect();
    let design = Design::new(axes, Sampling::Grid).expect("a valid design");
    (base, design)
}

/// The bench's sweep: 100 speeds x 9 fillings, 900 revolutions of 360 steps.
pub const SWEEP_900: [&str; 2] = [
    "operation.speed_rpm=1000:6000:100",
    "operation.filling_deg=10:90:9",
];

/// The paper's design-study sweep: 11 speeds x 3 fillings.
pub const SWEEP_33: [&str; 2] = [
    "operation.speed_rpm=1000:6000:11",
    "operation.filling_deg=15,45,90",
];

/// `expander sweep` of `design` on `threads` threads into `out`: the cases
/// in parallel, `sweep.csv` written row by row in case order by the calling
/// thread, `sweep.json` and the default figures, committed. Returns the
/// number of cases that failed.
pub fn sweep(base: &ExpanderParams, design: &Design, threads: usize, out: &Path) -> usize {
    let figures = figure_columns(base, design).expect("figure columns");
    let names = columns(&design.paths(), &figures).expect("columns");
    let plotted = plot_figures(None, &figures).expect("default plots");
    let mut set = OutputSet::create(out).expect("scratch directory");
    let mut csv = set.table("sweep.csv", names.clone()).expect("sweep.csv");
    let mut data = PlotData::new(plotted);
    let mut failures = 0;
    let total = design.case_count();
    let started = std::time::Instant::now();
    let used = run_cases(base, design, 0..total, Some(threads), &|| {}, |o| {
        csv.cells(row_cells(&o, &figures), || format!("case {}", o.case))?;
        failures += usize::from(o.figures.is_err());
        if draws(design) {
            data.add(&o);
        }
        Ok(())
    })
    .expect("the sweep runs");
    set.close_table("sweep.csv", csv).expect("sweep.csv closes");
    let mut record = SweepRecord::new(base, design, names, None);
    record.cases_run = total;
    record.failures = failures;
    record.run_time_s = started.elapsed().as_secs_f64();
    record.threads = used;
    set.write("sweep.json", &record.to_json().expect("record"))
        .expect("sweep.json");
    for (name, svg) in plots(design, &data).expect("figures") {
        set.write(&name, &svg).expect("a figure");
    }
    set.commit().expect("the sweep's files are put in place");
    failures
}

/// The optimisation of `docs/design-studies.md`: one counterweight at 6000
/// rpm without steam, the shaft bearing's peak moment minimised over its
/// mass (0 to 2 kg) and angle (-90 to 90 deg), as
/// `expander optimize --rpm 6000 --no-steam --counterweights 1 ...` sets it.
pub fn counterweight_problem() -> Problem {
    let mut base = ExpanderParams::default();
    base.operation.speed_rpm = 6000.0;
    base.operation.filling_deg = None;
    let (r, l) = (base.geometry.plate_radius_m, base.geometry.rod_length_m);
    base.bodies
        .counterweights
        .push(Counterweight::point(0.0, r, 0.5 * (l + r), 0.0));
    base.validate().expect("the counterweight case is valid");
    Problem {
        base,
        variables: vec![
            Variable {
                path: "bodies.counterweights[0].mass_kg".into(),
                lower: 0.0,
                upper: 2.0,
            },
            Variable {
                path: "bodies.counterweights[0].angle_deg".into(),
                lower: -90.0,
                upper: 90.0,
            },
        ],
        objective: vec![Term::parse("shaft_bearing_moment_peak_nm", 1.0)],
        limits: Vec::new(),
    }
}

/// Where an optimisation's gradients come from.
#[derive(Clone, Copy, Debug)]
pub enum Gradients {
    Exact,
    Differences,
}

/// Runs `problem` with the command's default settings (the optimisation
/// alone: the command's files add two plain revolutions for its figure).
pub fn optimise(problem: &Problem, gradients: Gradients) -> Outcome {
    let differences = CentralDifferences::default();
    let source: &dyn GradientSource = match gradients {
        Gradients::Exact => &ExactSensitivities,
        Gradients::Differences => &differences,
    };
    optimize(problem, source, &Settings::default(), &|| {}, &mut |_| {})
        .expect("the counterweight optimisation runs")
}

/// The six revolutions of `expander paper` (no steam at 2000, 4000 and
/// 6000 rpm; fillings 15, 45 and 90 deg at 2000 rpm), every step's records
/// computed (their CSV and JSON are not written here). Returns the steps.
pub fn paper_revolutions() -> usize {
    let base = ExpanderParams::default();
    let cases = [
        (2000.0, None),
        (4000.0, None),
        (6000.0, None),
        (2000.0, Some(15.0)),
        (2000.0, Some(45.0)),
        (2000.0, Some(90.0)),
    ];
    cases
        .iter()
        .map(|&(rpm, fill)| {
            let mut p = base.clone();
            p.operation.speed_rpm = rpm;
            p.operation.filling_deg = fill;
            run_revolution(&p, |_, _| {})
                .expect("a paper case runs")
                .steps
                .len()
        })
        .sum()
}

/// `expander sensitivity --rpm 6000` (the default filling): the exact
/// derivatives of every step record and figure with respect to the default
/// paths, without writing the tables. Returns the number of paths.
pub fn sensitivity_6000() -> usize {
    let mut p = ExpanderParams::default();
    p.operation.speed_rpm = 6000.0;
    let paths = default_paths(&p).expect("default paths");
    run_revolution_sensitivities_with(&p, &paths, |_, _, _| Ok(()), |_, _| {})
        .expect("the sensitivities run");
    paths.len()
}
