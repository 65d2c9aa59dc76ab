//! Work-precision table of the IFToMM benchmarks in `examples/benchmarks/`:
//! every file, with every integrator over a range of tolerances and steps,
//! the error of its benchmark quantity against the CPU time of the run,
//! as a markdown table (`work_precision.md`) and a figure
//! (`work_precision.svg`) in the output directory (default
//! `out/work_precision`).
//!
//! ```sh
//! cargo run --release --example work_precision -- [--out DIR] [FILTER...]
//! ```
//!
//! With FILTERs only the files whose names contain one of them run. The
//! references: A01 the closed form in elliptic functions, A03 the test
//! set's published solution at t = 0.03 s, A05 the minimal-coordinate
//! model, A02 its minimal coordinate (`crates/mbs/tests/support/iftomm.rs`);
//! any other file (A04) the largest difference over the rows of its world
//! positions (`*_world_*_m` columns) from a Dormand-Prince run of the same
//! file at rtol 1e-11.

#[path = "../crates/mbs/tests/support/iftomm.rs"]
mod iftomm;

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use mbs::run::{run_all, AnalysisResult};
use outputs::files::OutputSet;
use outputs::plot::{render, Panel, Series};

/// One row of the table: a benchmark run by one integrator setting.
struct Run {
    benchmark: String,
    method: &'static str,
    setting: String,
    outcome: Result<(f64, f64, usize), String>,
}

/// The process's CPU time [s] (user and system, all threads).
fn cpu_time() -> f64 {
    let mut t = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `t` is a valid timespec for clock_gettime to write.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_PROCESS_CPUTIME_ID, &mut t) };
    assert_eq!(rc, 0, "clock_gettime(CLOCK_PROCESS_CPUTIME_ID) failed");
    t.tv_sec as f64 + t.tv_nsec as f64 * 1e-9
}

/// How a benchmark's quantity is measured.
#[derive(Clone, Copy)]
enum Reference {
    /// A01: the mass's largest distance [m] from the closed form.
    Pendulum,
    /// A03: the seven angles' largest error [rad] at t = 0.03 s.
    Andrews,
    /// A05: the slider's largest height error [m] over the rows.
    Governor,
    /// A02 with this many windows: B0's largest distance [m] from the
    /// minimal coordinate over the rows.
    FourBars(usize),
    /// Any other: world positions against a tight run [m].
    TightRun,
}

/// A benchmark: its label, file, the overrides that make it, its
/// reference, and its integrator settings (method, label, `--set` value).
struct Benchmark {
    label: String,
    path: PathBuf,
    sets: Vec<String>,
    reference: Reference,
    settings: Vec<(&'static str, String, String)>,
}

fn dormand_prince(rtols: &[f64]) -> Vec<(&'static str, String, String)> {
    rtols
        .iter()
        .map(|r| {
            (
                "Dormand-Prince",
                format!("rtol {r:e}"),
                format!("{{ method = \"dormand_prince\", rtol = {r:e} }}"),
            )
        })
        .collect()
}

fn rk4(steps: &[f64]) -> Vec<(&'static str, String, String)> {
    steps
        .iter()
        .map(|h| {
            (
                "RK4",
                format!("h {h:e} s"),
                format!("{{ method = \"rk4\", step = {h:e} }}"),
            )
        })
        .collect()
}

fn alpha_fixed(steps: &[f64]) -> Vec<(&'static str, String, String)> {
    steps
        .iter()
        .map(|h| {
            (
                "generalized-alpha",
                format!("h {h:e} s"),
                format!("{{ method = \"generalized_alpha\", step = {h:e} }}"),
            )
        })
        .collect()
}

fn alpha_control(first: f64, rtols: &[f64]) -> Vec<(&'static str, String, String)> {
    rtols
        .iter()
        .map(|r| {
            (
                "generalized-alpha, error control",
                format!("rtol {r:e}"),
                format!(
                    "{{ method = \"generalized_alpha\", step = {first:e}, error_control = {{ rtol = {r:e} }} }}"
                ),
            )
        })
        .collect()
}

/// The benchmarks made of the file `path`.
fn benchmarks_of(path: &Path) -> Vec<Benchmark> {
    let stem = path.file_stem().unwrap().to_string_lossy().to_string();
    let make = |label: &str, sets: &[&str], reference, settings: Vec<Vec<_>>| Benchmark {
        label: label.to_string(),
        path: path.to_path_buf(),
        sets: sets.iter().map(|s| s.to_string()).collect(),
        reference,
        settings: settings.concat(),
    };
    if stem.starts_with("a01") {
        vec![
            make(
                "A01 pendulum, 10 s",
                &["parameters.end=10", "parameters.steps=1000"],
                Reference::Pendulum,
                vec![
                    dormand_prince(&[1e-4, 1e-6, 1e-8, 1e-10, 1e-12]),
                    rk4(&[1e-2, 1e-3, 1e-4]),
                    alpha_fixed(&[1e-2, 1e-3, 1e-4]),
                    alpha_control(1e-3, &[1e-4, 1e-6, 1e-8]),
                ],
            ),
            make(
                "A01 pendulum, 2000 s",
                &[],
                Reference::Pendulum,
                vec![
                    dormand_prince(&[1e-6, 1e-8, 1e-10]),
                    rk4(&[1e-2]),
                    alpha_control(1e-3, &[1e-8]),
                ],
            ),
        ]
    } else if stem.starts_with("a03") {
        vec![make(
            "A03 Andrews, 0.05 s",
            &[],
            Reference::Andrews,
            vec![
                dormand_prince(&[1e-4, 1e-6, 1e-8, 1e-10]),
                rk4(&[2e-5, 1e-5, 5e-6, 2.5e-6]),
                alpha_fixed(&[2e-5, 1e-5, 5e-6]),
                alpha_control(1e-5, &[1e-4, 1e-6, 1e-8]),
            ],
        )]
    } else if stem.starts_with("a05") {
        vec![make(
            "A05 flyball governor, 10 s",
            &[],
            Reference::Governor,
            vec![
                dormand_prince(&[1e-4, 1e-6, 1e-8]),
                rk4(&[2e-4, 1e-4]),
                alpha_fixed(&[1e-2, 1e-3, 1e-4]),
                alpha_control(1e-3, &[1e-4, 1e-6, 1e-8]),
            ],
        )]
    } else if stem.starts_with("a02") {
        let n = if stem.contains("n40") { 40 } else { 2 };
        let joints = if stem.contains("planar") {
            "planar joints"
        } else {
            "revolutes"
        };
        // RK4 at 1e-4 s and the finer implicit settings on 81 bodies take
        // minutes: left to the small model.
        let (rk4_steps, alpha_steps, alpha_rtols): (&[f64], &[f64], &[f64]) = if n == 40 {
            (&[1e-3], &[1e-2], &[1e-4])
        } else {
            (&[1e-3, 1e-4], &[1e-2, 1e-3], &[1e-4, 1e-6])
        };
        vec![make(
            &format!("A02 N-four-bar, N = {n}, {joints}, 10 s"),
            &[],
            Reference::FourBars(n),
            vec![
                dormand_prince(&[1e-6, 1e-8, 1e-10, 1e-12]),
                rk4(rk4_steps),
                alpha_fixed(alpha_steps),
                alpha_control(1e-3, alpha_rtols),
            ],
        )]
    } else {
        let label = stem.replace('_', " ");
        vec![make(
            &label,
            &[],
            Reference::TightRun,
            vec![
                dormand_prince(&[1e-4, 1e-6, 1e-8]),
                rk4(&[1e-2, 1e-3]),
                alpha_fixed(&[1e-2, 1e-3]),
                alpha_control(1e-3, &[1e-4, 1e-6]),
            ],
        )]
    }
}

/// Reads and runs `b` with `integrator`; its one analysis and the CPU time.
fn run(b: &Benchmark, integrator: &str) -> Result<(AnalysisResult, f64), String> {
    let mut sets = b.sets.clone();
    sets.push(format!("analyses[0].integrator={integrator}"));
    let file = mbs::read_with(&b.path, &sets).map_err(|e| e.to_string())?;
    let start = cpu_time();
    let mut results = run_all(&file, &mut |_, _, _| {}).map_err(|e| e.to_string())?;
    let cpu = cpu_time() - start;
    if results.len() != 1 {
        return Err(format!("{} analyses, not one", results.len()));
    }
    Ok((results.remove(0), cpu))
}

/// The world-position columns of a run, in order.
fn positions(r: &AnalysisResult) -> Vec<Vec<f64>> {
    r.columns
        .iter()
        .filter(|c| c.contains("_world_") && c.ends_with("_m"))
        .map(|c| iftomm::column(r, c))
        .collect()
}

fn error(reference: Reference, r: &AnalysisResult, tight: Option<&[Vec<f64>]>) -> f64 {
    match reference {
        Reference::Pendulum => iftomm::a01_error(r),
        Reference::Andrews => iftomm::a03_error(r).0,
        Reference::Governor => {
            static GOVERNOR: std::sync::OnceLock<Vec<f64>> = std::sync::OnceLock::new();
            iftomm::a05_error(r, GOVERNOR.get_or_init(iftomm::a05_reference))
        }
        Reference::FourBars(n) => iftomm::a02_error(r, n),
        Reference::TightRun => {
            let tight = tight.expect("the tight run");
            positions(r)
                .iter()
                .zip(tight)
                .flat_map(|(a, b)| a.iter().zip(b).map(|(x, y)| (x - y).abs()))
                .fold(0.0, f64::max)
        }
    }
}

fn steps_of(r: &AnalysisResult) -> usize {
    r.facts
        .iter()
        .find(|(k, _)| k == "steps")
        .and_then(|(_, v)| v.as_u64())
        .unwrap_or(0) as usize
}

fn main() {
    let mut out = PathBuf::from("out/work_precision");
    let mut filters = Vec::new();
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        if a == "--out" {
            out = PathBuf::from(args.next().unwrap_or_else(|| {
                eprintln!("error: --out needs a directory");
                std::process::exit(2)
            }));
        } else {
            filters.push(a);
        }
    }
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("examples/benchmarks");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| {
            eprintln!("error: {}: {e}", dir.display());
            std::process::exit(1)
        })
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .filter(|p| {
            let name = p.file_name().unwrap().to_string_lossy();
            filters.is_empty() || filters.iter().any(|f| name.contains(f.as_str()))
        })
        .collect();
    files.sort();
    let mut runs = Vec::new();
    for path in &files {
        for b in benchmarks_of(path) {
            let tight = match b.reference {
                Reference::TightRun => {
                    eprintln!(
                        "{}: the reference run (Dormand-Prince, rtol 1e-11)",
                        b.label
                    );
                    match run(&b, "{ method = \"dormand_prince\", rtol = 1e-11, atol_length = 1e-13, atol_angle = 1e-13 }") {
                        Ok((r, _)) => Some(positions(&r)),
                        Err(e) => {
                            eprintln!("{}: the reference run failed: {e}; left out", b.label);
                            continue;
                        }
                    }
                }
                _ => None,
            };
            for (method, setting, spec) in &b.settings {
                eprintln!("{}: {method}, {setting}", b.label);
                let outcome = run(&b, spec)
                    .map(|(r, cpu)| (error(b.reference, &r, tight.as_deref()), cpu, steps_of(&r)));
                runs.push(Run {
                    benchmark: b.label.clone(),
                    method,
                    setting: setting.clone(),
                    outcome,
                });
            }
        }
    }
    let table = markdown(&runs);
    print!("{table}");
    let svg = figure(&runs).unwrap_or_else(|e| {
        eprintln!("error: the figure: {e}");
        std::process::exit(1)
    });
    let written = (|| {
        let mut set = OutputSet::create(&out)?;
        set.write("work_precision.md", table.as_bytes())?;
        set.write("work_precision.svg", svg.as_bytes())?;
        set.commit()
    })();
    if let Err(e) = written {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
    eprintln!(
        "wrote work_precision.md and work_precision.svg into {}",
        out.display()
    );
    if runs.iter().any(|r| r.outcome.is_err()) {
        eprintln!("note: some runs failed; the table says which and why");
    }
}

/// The table: one row per run, the error and the CPU time.
fn markdown(runs: &[Run]) -> String {
    let mut s = String::new();
    let mut last = "";
    for r in runs {
        if r.benchmark != last {
            let unit = if r.benchmark.starts_with("A03") {
                "rad"
            } else {
                "m"
            };
            let _ = write!(
                s,
                "\n**{}**\n\n| integrator | setting | error [{unit}] | CPU time [s] | steps |\n|---|---|---|---|---|\n",
                r.benchmark
            );
            last = &r.benchmark;
        }
        match &r.outcome {
            Ok((e, cpu, steps)) => {
                let _ = writeln!(
                    s,
                    "| {} | {} | {e:.2e} | {cpu:.3} | {steps} |",
                    r.method, r.setting
                );
            }
            Err(message) => {
                let short: String = message.chars().take(120).collect();
                let _ = writeln!(
                    s,
                    "| {} | {} | failed: {} | | |",
                    r.method,
                    r.setting,
                    short.replace('|', "/")
                );
            }
        }
    }
    s
}

/// log10 of the error against log10 of the CPU time, a panel per benchmark
/// and a line per integrator.
fn figure(runs: &[Run]) -> Result<String, outputs::OutputError> {
    let mut names: Vec<&str> = Vec::new();
    for r in runs {
        if !names.contains(&r.benchmark.as_str()) {
            names.push(&r.benchmark);
        }
    }
    let panels: Vec<Panel> = names
        .iter()
        .map(|name| {
            let mut series: Vec<Series> = Vec::new();
            for r in runs.iter().filter(|r| r.benchmark == *name) {
                let Ok((e, cpu, _)) = r.outcome else { continue };
                if !(e > 0.0 && cpu > 0.0) {
                    continue;
                }
                let point = (cpu.log10(), e.log10());
                match series.iter_mut().find(|s| s.label == r.method) {
                    Some(s) => s.points.push(point),
                    None => series.push(Series {
                        label: r.method.to_string(),
                        points: vec![point],
                        shape: None,
                    }),
                }
            }
            for s in &mut series {
                s.points.sort_by(|a, b| a.0.total_cmp(&b.0));
            }
            Panel {
                title: name.to_string(),
                x_label: "log10 CPU time [s]".into(),
                y_label: "log10 error".into(),
                series,
                equal_aspect: false,
            }
        })
        .collect();
    let cols = 2.min(panels.len().max(1));
    let rows = panels.len().div_ceil(cols).max(1);
    render(
        "Work-precision: error of the benchmark quantity against CPU time",
        rows,
        cols,
        &panels,
        600 * cols as u32,
        420 * rows as u32,
    )
}
