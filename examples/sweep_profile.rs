//! Where a sweep's time goes per case: the cases of `expander sweep --vary
//! operation.speed_rpm=1000:6000:100 --vary operation.filling_deg=10:90:9`
//! (every `STRIDE`-th of the 900, default 10), each split into its stages on
//! one thread, in the thread's processor time:
//!
//! * parameters: the case's values set and validated;
//! * model build: `build_expander` (the description, mbs's builder, the
//!   steam law);
//! * pattern and symbolic: `Workspace::new` (the KKT pattern, the
//!   elimination order, the symbolic factorisation, the buffers);
//! * assembly at phi = 0;
//! * steps: the 360 inverse-dynamics steps with every joint's records (a
//!   whole revolution, `run_revolution_with`, less the three stages above);
//! * figures: the figures of merit from the records (`figures_of_merit`,
//!   less the plain revolution);
//! * writing: the case's row of `sweep.csv` (and, printed apart, what a
//!   sweep writes once: `sweep.json` and the figures).
//!
//! `sweep_profile [STRIDE]`.

#[path = "../benches/support/study.rs"]
mod study;

use expander::report::files::OutputSet;
use expander::revolution::{revolution_drive, run_revolution_with};
use expander::study::merit::figures_of_merit;
use expander::study::sweep::case::{figure_columns, CaseOutcome};
use expander::study::sweep::plots::{plot_figures, plots, PlotData};
use expander::study::sweep::table::{columns, row_cells};
use expander::study::sweep::SweepRecord;
use multibody::analysis::{assemble, AssemblyOptions};
use multibody::{State, Workspace};

/// The calling thread's processor time [s] (`CLOCK_THREAD_CPUTIME_ID`;
/// wall-clock time from the first call where the clock is missing).
fn now() -> f64 {
    let mut t = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `t` is a valid timespec for the call to write.
    if unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut t) } == 0 {
        t.tv_sec as f64 + t.tv_nsec as f64 * 1e-9
    } else {
        static START: std::sync::OnceLock<std::time::Instant> = std::sync::OnceLock::new();
        START
            .get_or_init(std::time::Instant::now)
            .elapsed()
            .as_secs_f64()
    }
}

/// Times `f` [s] and hands back its value.
fn timed<T>(f: impl FnOnce() -> T) -> (f64, T) {
    let t = now();
    let v = f();
    (now() - t, v)
}

const STAGES: [&str; 7] = [
    "parameters",
    "model build",
    "pattern and symbolic",
    "assembly at phi = 0",
    "steps with records (360)",
    "figures of merit",
    "writing",
];

fn run() -> Result<(), String> {
    let stride = match std::env::args().nth(1) {
        None => 10,
        Some(s) => s.parse::<usize>().ok().filter(|&n| n > 0).ok_or(format!(
            "`{s}`: expected a positive stride (usage: sweep_profile [STRIDE])"
        ))?,
    };
    let (base, design) = study::grid(&study::SWEEP_900);
    let figures = figure_columns(&base, &design).map_err(|e| e.to_string())?;
    let names = columns(&design.paths(), &figures).map_err(|e| e.to_string())?;
    let out = study::scratch("sweep-profile");
    let mut set = OutputSet::create(&out).map_err(|e| e.to_string())?;
    let mut csv = set
        .table("sweep.csv", names.clone())
        .map_err(|e| e.to_string())?;
    let mut data = PlotData::new(plot_figures(None, &figures).map_err(|e| e.to_string())?);
    let cases: Vec<usize> = (0..design.case_count()).step_by(stride).collect();
    let mut total = [0.0f64; STAGES.len()];
    let paths = design.paths();
    let started = std::time::Instant::now();
    for &case in &cases {
        let values = design.case_values(case);
        let pairs: Vec<(&str, f64)> = paths.iter().copied().zip(values.clone()).collect();
        let (t_params, p) = timed(|| base.with_all(&pairs));
        let p = p.map_err(|e| format!("case {case}: {e}"))?;
        let (t_build, ex) = timed(|| expander::build_expander(&p, revolution_drive(&p).0));
        let ex = ex.map_err(|e| format!("case {case}: {e}"))?;
        let (t_symbolic, ws) = timed(|| Workspace::new(&ex.model));
        let mut ws = ws.map_err(|e| format!("case {case}: {e}"))?;
        let mut state = State::initial(&ex.model);
        let (t_assembly, a) =
            timed(|| assemble(&ex.model, &mut state, &mut ws, &AssemblyOptions::default()));
        a.map_err(|e| format!("case {case}: {e}"))?;
        let (t_revolution, r) = timed(|| run_revolution_with(&p, |_, _| Ok(()), |_, _| {}));
        r.map_err(|e| format!("case {case}: {e}"))?;
        let (t_merit, f) = timed(|| figures_of_merit(&p, |_, _| {}));
        let outcome = CaseOutcome {
            case,
            values,
            figures: f.map_err(|e| e.to_string()),
        };
        let (t_write, w) = timed(|| {
            data.add(&outcome);
            csv.cells(row_cells(&outcome, &figures), || format!("case {case}"))
        });
        w.map_err(|e| e.to_string())?;
        let stages = [
            t_params,
            t_build,
            t_symbolic,
            t_assembly,
            t_revolution - t_build - t_symbolic - t_assembly,
            t_merit - t_revolution,
            t_write,
        ];
        for (sum, t) in total.iter_mut().zip(stages) {
            *sum += t;
        }
    }
    // What a sweep writes once: its record and figures, shared by its cases.
    let (t_once, w) = timed(|| -> Result<(), String> {
        set.close_table("sweep.csv", csv)
            .map_err(|e| e.to_string())?;
        let record = SweepRecord::new(&base, &design, names, None);
        set.write("sweep.json", &record.to_json().map_err(|e| e.to_string())?)
            .map_err(|e| e.to_string())?;
        for (name, svg) in plots(&design, &data).map_err(|e| e.to_string())? {
            set.write(&name, &svg).map_err(|e| e.to_string())?;
        }
        set.commit().map_err(|e| e.to_string())
    });
    study::remove_scratch(&out);
    w?;
    let n = cases.len() as f64;
    let sum: f64 = total.iter().sum();
    println!(
        "{} cases of the 900 (one in {stride}), one thread, processor time per case ({:.1} s wall in all):",
        cases.len(),
        started.elapsed().as_secs_f64()
    );
    println!("| stage | per case | share |");
    println!("|---|---|---|");
    for (name, t) in STAGES.iter().zip(total) {
        println!(
            "| {name} | {:.3} ms | {:.1} % |",
            t / n * 1e3,
            100.0 * t / sum
        );
    }
    println!("| a case in all | {:.3} ms | 100 % |", sum / n * 1e3);
    println!(
        "once per sweep: sweep.json and the figures over {} cases, {:.1} ms",
        cases.len(),
        t_once * 1e3
    );
    Ok(())
}

fn main() {
    if let Err(e) = run() {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}
