//! The IFToMM A-series benchmarks of `examples/benchmarks/`: each file's
//! benchmark quantity against a reference computed independently of the
//! file's own formulation (minimal coordinates written here, or a tight run
//! of a formulation without redundant equations), with every explicit
//! integrator, through the redundant equations whose dependency moves along
//! the motion and the singular positions the motion passes.

use multibody::analysis::{
    simulate, ForwardOptions, Integrator, LengthTolerance, RedundancyPolicy,
};
use multibody::{SolverStats, State, Vec3, Workspace};
use std::path::PathBuf;

#[path = "support/iftomm.rs"]
mod iftomm;

/// The text of the benchmark file `name` (`examples/benchmarks/`).
fn benchmark_text(name: &str) -> String {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/benchmarks")
        .join(name);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn dormand_prince(rtol: f64) -> Integrator {
    Integrator::DormandPrince {
        rtol,
        atol_length: LengthTolerance::Relative(1e-3 * rtol),
        atol_angle: 1e-3 * rtol,
        initial_step: 1e-4,
        min_step: 1e-12,
    }
}

/// What a run gives: the world position of `point` (body frame of `body`)
/// at every time of `times`, the largest drift of the energy balance [J],
/// and the workspace's counters.
struct Run {
    points: Vec<Vec3>,
    drift: f64,
    stats: SolverStats,
    steps: usize,
    placed: usize,
}

/// Dormand-Prince as a model file sets it with only `rtol` given (the
/// work-precision table's settings): absolute tolerances 1e-10 (of the
/// length scale, and rad).
fn dormand_prince_file(rtol: f64) -> Integrator {
    Integrator::DormandPrince {
        rtol,
        atol_length: LengthTolerance::Relative(1e-10),
        atol_angle: 1e-10,
        initial_step: 1e-4,
        min_step: 1e-12,
    }
}

fn run(
    text: &str,
    integrator: Integrator,
    times: &[f64],
    body: &str,
    point: Vec3,
) -> multibody::Result<Run> {
    let file = mbs::parse(text, mbs::Format::Toml).unwrap();
    let built = mbs::build::build(&file, true).unwrap();
    let model = &built.model;
    let id = built.bodies[body];
    let mut state = State::initial(model);
    let mut ws = Workspace::new(model)?.with_redundancy(RedundancyPolicy::DropDependentRows);
    let options = ForwardOptions {
        integrator,
        ..Default::default()
    };
    let mut points = Vec::new();
    let mut first = None;
    let mut drift: f64 = 0.0;
    let report = simulate(model, &mut state, &mut ws, &options, times, |sol, e| {
        let s = sol.state();
        let k = id.moving().expect("a moving body");
        points.push(s.position_w[k] + s.rot_wb[k] * point);
        let b = *first.get_or_insert(e.balance());
        drift = drift.max((e.balance() - b).abs());
        Ok(())
    })?;
    Ok(Run {
        points,
        drift,
        stats: ws.stats(),
        steps: report.steps,
        placed: report.placed_steps,
    })
}

fn largest_distance(a: &[Vec3], b: &[Vec3]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).norm())
        .fold(0.0, f64::max)
}

fn grid(end: f64, rows: usize) -> Vec<f64> {
    (0..=rows).map(|k| end * k as f64 / rows as f64).collect()
}

/// A04 with six revolutes under every integrator, against the same loop
/// with its last joint cylindrical (4 equations in place of 5: no
/// redundant equation, the same motion, as the loop's rod 5 cannot slide
/// along the axis without breaking the other joints) run with
/// Dormand-Prince at rtol 1e-11. The quantity is P3, the far end of rod 3,
/// over the benchmark's 10 s. Along this motion the dependent equation
/// moves to another row (at t = 1.25 s the row first found dependent
/// becomes independent): the runs must re-decide the rows, not stop at a
/// "singular position". RK4 used to stop there at 1e-3 and 1e-4 s: a stage
/// landed where the row joining the dependency (`pin_2[3]`) had a pivot
/// of 3e-9, below the 2e-8 of a dependent row, while the row leaving it
/// was still exactly dependent.
#[test]
fn a04_bricard_with_six_revolutes_matches_its_non_redundant_twin() {
    let text = benchmark_text("a04_bricard.toml");
    let twin = text.replace(
        "type = \"revolute\"\nname = \"pin_top\"",
        "type = \"cylindrical\"\nname = \"pin_top\"",
    );
    assert_ne!(twin, text, "the twin's joint was not found");
    let times = grid(10.0, 20);
    let p3 = Vec3::new(0.0, 0.0, 0.5);
    let reference = run(&twin, dormand_prince(1e-11), &times, "rod_3", p3).unwrap();
    assert_eq!(reference.stats.redecisions, 0);
    // The motion is a large one: P3 travels 2 m in x and back.
    let xs: Vec<f64> = reference.points.iter().map(|p| p.x).collect();
    let span =
        xs.iter().cloned().fold(f64::MIN, f64::max) - xs.iter().cloned().fold(f64::MAX, f64::min);
    assert!(span > 1.9, "P3 moves {span} m in x");
    // (what, integrator, largest error of P3 [m], largest energy drift [J]):
    // the explicit methods within their tolerances' reach (RK4's h^4 error
    // is below the 1e-10 m of the projections), generalized-alpha within
    // its second order's and its numerical damping's (spectral radius 0.8).
    for (what, integrator, tolerance, drift) in [
        (
            "Dormand-Prince at its defaults",
            ForwardOptions::default().integrator,
            1e-6,
            1e-6,
        ),
        ("Dormand-Prince 1e-6", dormand_prince(1e-6), 1e-3, 1e-3),
        ("Dormand-Prince 1e-10", dormand_prince(1e-10), 1e-7, 1e-7),
        ("RK4 1e-3 s", Integrator::Rk4 { step: 1e-3 }, 1e-8, 1e-8),
        // 1e5 steps, each projected onto the joints to 1e-10 m: the
        // projections' errors, not the method's, bound this one.
        ("RK4 1e-4 s", Integrator::Rk4 { step: 1e-4 }, 1e-8, 1e-8),
        (
            "generalized-alpha 1e-3 s",
            Integrator::generalized_alpha(1e-3),
            1e-4,
            1e-4,
        ),
        (
            "generalized-alpha adaptive 1e-6",
            Integrator::generalized_alpha_adaptive(1e-6, 1e-4),
            5e-4,
            2e-4,
        ),
    ] {
        let got =
            run(&text, integrator, &times, "rod_3", p3).unwrap_or_else(|e| panic!("{what}: {e}"));
        let error = largest_distance(&got.points, &reference.points);
        println!(
            "{what}: P3 within {error:.2e} m, {} steps, {} re-decisions, energy drift {:.2e} J",
            got.steps, got.stats.redecisions, got.drift
        );
        assert!(error < tolerance, "{what}: P3 off by {error} m");
        // The explicit methods' stages land near the crossing; the
        // implicit one's iteration matrix holds its rows through it.
        if !what.starts_with("generalized") {
            assert!(
                got.stats.redecisions >= 1,
                "{what}: the dependent row never moved"
            );
        }
        assert!(got.drift < drift, "{what}: energy drift {} J", got.drift);
    }
}

/// B0 from the A02 minimal coordinate (`support/iftomm.rs`, shared with
/// the work-precision example), as points in the plane z = 0.
fn a02_reference(n: usize, times: &[f64]) -> Vec<Vec3> {
    iftomm::a02_reference(n, times)
        .into_iter()
        .map(|[x, y]| Vec3::new(x, y, 0.0))
        .collect()
}

/// Runs the A02 file `file` with each of `settings` (what, integrator,
/// bound on B0's error [m], bound on the energy drift [J]) and checks B0,
/// the top of bar 0, against `reference` at `times`.
fn check_b0(
    file: &str,
    times: &[f64],
    reference: &[Vec3],
    settings: impl IntoIterator<Item = (&'static str, Integrator, f64, f64)>,
) {
    let b0 = Vec3::new(0.0, 0.5, 0.0);
    for (what, integrator, bound, drift) in settings {
        let got = run(&benchmark_text(file), integrator, times, "bar_0", b0)
            .unwrap_or_else(|e| panic!("{file}, {what}: {e}"));
        let error = largest_distance(&got.points, reference);
        println!(
            "{file}, {what}: B0 within {error:.2e} m, {} steps ({} placed), energy drift {:.2e} J",
            got.steps, got.placed, got.drift
        );
        assert!(error < bound, "{file}, {what}: B0 off by {error} m");
        assert!(
            got.drift < drift,
            "{file}, {what}: energy drift {} J",
            got.drift
        );
    }
}

/// A02 with N = 2, with revolutes (6 redundant equations) and with planar
/// joints and in-line pins (none): B0 over 10 s against the minimal
/// coordinate, with every explicit setting of the work-precision table
/// (Dormand-Prince 1e-8 with absolute tolerances 1e-3 of rtol, as the
/// other tests here; 1e-6, 1e-10 and 1e-12 as the files set it).
/// The bars lie level ten times (theta passes odd multiples of pi/2),
/// where two more equations are dependent: a singular position the
/// motion passes. RK4 at 1e-4 s and Dormand-Prince at 1e-10 and 1e-12
/// used to stop there (a stage within about 1e-4 rad of it), and RK4 at
/// 1e-3 s passed 7e-5 m off; the steps are now placed so that none lands
/// there (`analysis/crossing.rs`). Between crossings the bars pass
/// upright, where an error grows about tenfold in 0.7 s, so each bound is
/// the setting's error with that growth (measured, revolutes and planar:
/// Dormand-Prince 1e-6 2.2e-4 and 8.7e-4 m; 1e-8 3e-7 and 9e-6 m; 1e-10
/// 4.4e-8 and 2.3e-7 m; 1e-12 6.7e-9 and 1.6e-7 m; RK4 1e-3 s 1.9e-8 and
/// 2.5e-9 m; 1e-4 s 2.8e-8 and 3.1e-9 m).
#[test]
fn a02_two_four_bars_match_the_minimal_coordinate() {
    let times = grid(10.0, 100);
    let reference = a02_reference(2, &times);
    for file in ["a02_four_bars_n2.toml", "a02_four_bars_n2_planar.toml"] {
        let settings = [
            ("Dormand-Prince 1e-6", dormand_prince_file(1e-6), 1e-2, 1e-3),
            ("Dormand-Prince 1e-8", dormand_prince(1e-8), 1e-4, 1e-4),
            (
                "Dormand-Prince 1e-10",
                dormand_prince_file(1e-10),
                2e-6,
                1e-4,
            ),
            (
                "Dormand-Prince 1e-12",
                dormand_prince_file(1e-12),
                2e-6,
                1e-4,
            ),
            ("RK4 1e-3 s", Integrator::Rk4 { step: 1e-3 }, 1e-6, 1e-4),
            ("RK4 1e-4 s", Integrator::Rk4 { step: 1e-4 }, 1e-6, 1e-4),
        ];
        check_b0(file, &times, &reference, settings);
    }
}

/// A02 with N = 40 (81 bodies; 120 redundant equations with revolutes,
/// none with planar joints), B0 over 10 s against the minimal coordinate
/// with the explicit settings of the work-precision table, as the files
/// set them. All 40 windows reach their change points at once, 40 more
/// equations dependent there. Dormand-Prince 1e-10 and 1e-12 and RK4
/// 1e-3 s used to stop at the first. Bounds as for N = 2 (measured,
/// revolutes and planar: 1e-6 2.0e-4 and 1.0e-3 m; 1e-8 3.1e-7 and
/// 1.1e-5 m; 1e-10 2.3e-8 and 2.6e-7 m; 1e-12 1.1e-8 and 2.0e-7 m; RK4
/// 1e-3 s 1.4e-8 and 9.1e-9 m).
#[test]
fn a02_forty_four_bars_match_the_minimal_coordinate() {
    let times = grid(10.0, 100);
    let reference = a02_reference(40, &times);
    for file in ["a02_four_bars_n40.toml", "a02_four_bars_n40_planar.toml"] {
        let settings = [
            ("Dormand-Prince 1e-6", dormand_prince_file(1e-6), 1e-2, 1e-2),
            ("Dormand-Prince 1e-8", dormand_prince_file(1e-8), 1e-4, 1e-3),
            (
                "Dormand-Prince 1e-10",
                dormand_prince_file(1e-10),
                2e-6,
                1e-3,
            ),
            (
                "Dormand-Prince 1e-12",
                dormand_prince_file(1e-12),
                2e-6,
                1e-3,
            ),
            ("RK4 1e-3 s", Integrator::Rk4 { step: 1e-3 }, 1e-6, 1e-3),
        ];
        check_b0(file, &times, &reference, settings);
    }
}

/// The cost of redundant equations: A02 with 40 windows (81 bodies; 120
/// redundant equations with revolutes) against the same mechanism with
/// planar joints and in-line pins, Dormand-Prince 1e-8 over 0.6 s (before
/// the bars first lie level). Per step, the revolutes' run may take at
/// most twice the planar one's factorisations and solves, and at most
/// twice its rank tests in all. (Each solve of the stages used to be
/// followed by one more per redundant equation, for the reactions' null
/// directions: 120 solves a stage, a run 100 times slower.)
#[test]
fn a02_forty_four_bars_cost_per_step_within_twice_the_non_redundant_model() {
    let times = grid(0.6, 10);
    let b0 = Vec3::new(0.0, 0.5, 0.0);
    let reference = a02_reference(40, &times);
    let mut per_step = Vec::new();
    for file in ["a02_four_bars_n40.toml", "a02_four_bars_n40_planar.toml"] {
        let got = run(
            &benchmark_text(file),
            dormand_prince(1e-8),
            &times,
            "bar_0",
            b0,
        )
        .unwrap_or_else(|e| panic!("{file}: {e}"));
        let error = largest_distance(&got.points, &reference);
        let steps = got.steps as f64;
        let s = got.stats;
        println!(
            "{file}: {} steps, {:.1} factorisations, {:.1} solves a step, {} rank tests, B0 within {error:.1e} m",
            got.steps,
            s.factorizations as f64 / steps,
            s.solves as f64 / steps,
            s.rank_tests
        );
        assert!(error < 1e-5, "{file}: B0 off by {error} m");
        per_step.push((
            s.factorizations as f64 / steps,
            s.solves as f64 / steps,
            s.rank_tests,
        ));
    }
    let (redundant, planar) = (per_step[0], per_step[1]);
    assert!(
        redundant.0 <= 2.0 * planar.0,
        "factorisations a step: {redundant:?} against {planar:?}"
    );
    assert!(
        redundant.1 <= 2.0 * planar.1,
        "solves a step: {redundant:?} against {planar:?}"
    );
    assert!(
        redundant.2 as f64 <= 2.0 * planar.2.max(1) as f64,
        "rank tests: {redundant:?} against {planar:?}"
    );
}

/// A04 under generalized-alpha at the work-precision table's settings
/// (defaults otherwise: spectral radius 0.8, modified Newton): fixed steps
/// of 1e-2 and 1e-3 s, error control at rtol 1e-4, against the same
/// reference as above (the non-redundant twin, Dormand-Prince 1e-11),
/// over the table's 1 001 rows. At 1e-2 s the steps used to fail at
/// t = 6.24 s ("the Newton iterations did not converge"): the row dropped
/// since the start (`pin_2[4]`) takes a vanishing part in the dependency
/// there, the smallest pivot of the rows kept falls from 3e-3 to 4e-13,
/// and the rows re-decided at that output then met a factorisation made
/// with the old ones and, in the geometric stiffness, the old multiplier
/// of the row newly dropped. With 21 rows no output falls near the
/// change: the failed step itself re-decides the rows and is retried.
/// The method is second order: the 1e-2 s error must be 100x the 1e-3 s
/// one within a factor of 4 (order 1.4 to 2.6), and the 1e-3 s error
/// below 1e-4 m as in the test above.
#[test]
fn a04_bricard_with_six_revolutes_under_generalized_alpha_at_the_tables_settings() {
    let text = benchmark_text("a04_bricard.toml");
    let twin = text.replace(
        "type = \"revolute\"\nname = \"pin_top\"",
        "type = \"cylindrical\"\nname = \"pin_top\"",
    );
    assert_ne!(twin, text, "the twin's joint was not found");
    let p3 = Vec3::new(0.0, 0.0, 0.5);
    let mut errors = Vec::new();
    for rows in [1000, 20] {
        let times = grid(10.0, rows);
        let reference = run(&twin, dormand_prince(1e-11), &times, "rod_3", p3).unwrap();
        for (what, integrator, tolerance) in [
            ("1e-2 s", Integrator::generalized_alpha(1e-2), 4e-3),
            ("1e-3 s", Integrator::generalized_alpha(1e-3), 1e-4),
            (
                "error control 1e-4",
                Integrator::generalized_alpha_adaptive(1e-4, 1e-3),
                1e-2,
            ),
        ] {
            let what = format!("generalized-alpha {what}, {} rows", rows + 1);
            let got = run(&text, integrator, &times, "rod_3", p3)
                .unwrap_or_else(|e| panic!("{what}: {e}"));
            let error = largest_distance(&got.points, &reference.points);
            println!(
                "{what}: P3 within {error:.2e} m, {} steps, {} re-decisions, energy drift {:.2e} J",
                got.steps, got.stats.redecisions, got.drift
            );
            assert!(error < tolerance, "{what}: P3 off by {error} m");
            errors.push(error);
        }
    }
    let ratio = errors[0] / errors[1];
    assert!(
        (25.0..=400.0).contains(&ratio),
        "the 1e-2 s error is {ratio} times the 1e-3 s one, not about 100"
    );
}

/// The bars' absolute angles [rad] about z (each body's x axis from the
/// world's) and B0 at every row of a run of an A02 file with `bars` bars,
/// and the energy the run lost from its first row to its last [J].
struct BarsRun {
    angles: Vec<Vec<f64>>,
    b0: Vec<Vec3>,
    loss: f64,
    steps: usize,
}

fn run_bars(text: &str, integrator: Integrator, times: &[f64], bars: usize) -> BarsRun {
    let file = mbs::parse(text, mbs::Format::Toml).unwrap();
    let built = mbs::build::build(&file, true).unwrap();
    let model = &built.model;
    let ids: Vec<usize> = (0..bars)
        .map(|i| built.bodies[&format!("bar_{i}")].moving().unwrap())
        .collect();
    let mut state = State::initial(model);
    let mut ws = Workspace::new(model)
        .unwrap()
        .with_redundancy(RedundancyPolicy::DropDependentRows);
    let options = ForwardOptions {
        integrator,
        ..Default::default()
    };
    let (mut angles, mut b0, mut balances) = (Vec::new(), Vec::new(), Vec::new());
    let report = simulate(model, &mut state, &mut ws, &options, times, |sol, e| {
        let s = sol.state();
        angles.push(
            ids.iter()
                .map(|&k| {
                    let x = s.rot_wb[k] * Vec3::x();
                    x.y.atan2(x.x)
                })
                .collect(),
        );
        b0.push(s.position_w[ids[0]] + s.rot_wb[ids[0]] * Vec3::new(0.0, 0.5, 0.0));
        balances.push(e.balance());
        Ok(())
    })
    .unwrap_or_else(|e| panic!("{e}"));
    BarsRun {
        angles,
        b0,
        loss: balances[0] - balances[balances.len() - 1],
        steps: report.steps,
    }
}

/// B0 from the A02 minimal coordinate with the viscous damping [1/s] that
/// takes `loss` [J] out of the mechanism by the last of `times`. The loss
/// is nearly proportional to a small damping (the damping times the
/// integral of the mechanism's inertia times its rate squared), so the
/// damping is found by a few steps of `c <- c loss / lost(c)`.
fn a02_damped_reference(n: usize, times: &[f64], loss: f64) -> Vec<Vec3> {
    let end = *times.last().unwrap();
    let start = iftomm::a02_energy(n, 0.0, 1.0);
    let lost = |c: f64| {
        let [th, om] = iftomm::a02_minimal_coordinate(n, &[end], c)[0];
        start - iftomm::a02_energy(n, th, om)
    };
    assert!(loss > 0.0, "the run lost {loss} J");
    let mut c = 1e-4;
    for _ in 0..4 {
        c *= loss / lost(c);
    }
    let got = lost(c);
    assert!(
        (got - loss).abs() <= 1e-2 * loss,
        "a damping of {c} /s takes out {got} J, not {loss} J"
    );
    iftomm::a02_minimal_coordinate(n, times, c)
        .into_iter()
        .map(|[th, _]| Vec3::new(th.sin(), th.cos(), 0.0))
        .collect()
}

/// A02 under generalized-alpha with error control at the work-precision
/// table's tolerances (rtol 1e-4 and 1e-6, N = 2 with revolutes and with
/// planar joints; rtol 1e-4 at N = 40), where B0 ends up to 0.9 m from the
/// minimal coordinate at rtol 1e-4. That is a phase error, not a change of
/// branch:
///
/// * at the level positions each window could fold over into its crossed
///   branch, where its two bars no longer turn alike: every bar's angle
///   stays bar 0's (to 1e-9 rad) at every row;
/// * the lag is that of the energy the method's numerical damping
///   (spectral radius 0.8) takes out. The bars pass close to upright, an
///   unstable position where their kinetic energy is only 1.5 J of the
///   35.8 J in all (N = 2), so that a small loss slows every revolution:
///   the minimal coordinate with a viscous damping that takes out the
///   same energy over the 10 s as the run lost (0.25 J at rtol 1e-4,
///   1.07e-3 J at 1e-6, N = 2, revolutes) lags the undamped one by about
///   as much as the run does (0.71 m against the run's 0.77 m, 2.9e-3 m
///   against 3.6e-3 m; at N = 40, 0.89 m against 0.89 m, 5.7 J lost).
///   B0's error must be that lag within a factor of 2 either
///   way (the method's damping is not viscous: it grows with the step and
///   the bars' rates): a change of branch, or an error that the energy
///   lost does not explain, fails it.
///
/// The loss itself falls with the tolerance: it must be at least 50 times
/// smaller at 1e-6 than at 1e-4 (measured 236 and 200 times).
#[test]
fn a02_generalized_alpha_with_error_control_stays_on_its_branch_and_lags_by_its_energy_loss() {
    let times = grid(10.0, 1000);
    for (file, n, rtols) in [
        ("a02_four_bars_n2.toml", 2, &[1e-4, 1e-6][..]),
        ("a02_four_bars_n2_planar.toml", 2, &[1e-4, 1e-6][..]),
        ("a02_four_bars_n40.toml", 40, &[1e-4][..]),
    ] {
        let text = benchmark_text(file);
        let reference = a02_reference(n, &times);
        let mut losses = Vec::new();
        for &rtol in rtols {
            let got = run_bars(
                &text,
                Integrator::generalized_alpha_adaptive(rtol, 1e-3),
                &times,
                n + 1,
            );
            let branch = got
                .angles
                .iter()
                .flat_map(|a| a.iter().map(move |x| (x - a[0]).abs()))
                .fold(0.0, f64::max);
            assert!(
                branch < 1e-9,
                "{file} rtol {rtol}: the bars' angles differ by {branch} rad"
            );
            let lag = largest_distance(&a02_damped_reference(n, &times, got.loss), &reference);
            let error = largest_distance(&got.b0, &reference);
            println!(
                "{file} rtol {rtol}: B0 within {error:.3e} m, the energy lost ({:.3e} J) lags by {lag:.3e} m, {} steps, bars alike to {branch:.1e} rad",
                got.loss, got.steps
            );
            assert!(
                (0.5 * lag..=2.0 * lag).contains(&error),
                "{file} rtol {rtol}: B0 off by {error} m, the {} J lost lag by {lag} m",
                got.loss
            );
            losses.push(got.loss);
        }
        if losses.len() == 2 {
            assert!(
                losses[1] * 50.0 <= losses[0],
                "{file}: energy lost {losses:?} J at rtol 1e-4 and 1e-6"
            );
        }
    }
}
