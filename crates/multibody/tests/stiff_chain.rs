//! The tensioned hanging chain of ball-jointed rods, whose fastest mode
//! (the rods near the top rocking under the chain's weight) limits the
//! explicit integrators' step as the chain grows, integrated implicitly at
//! ten times that limit and more.

mod support;
use hanging_chain::{explicit_limit, hanging_chain, joint_gap, G, ROD_MASS};
use multibody::analysis::LengthTolerance;
use multibody::analysis::{simulate, ForwardOptions, ForwardReport, Integrator};
use multibody::output::Frame;
use multibody::{Model, State, Workspace};
use support::hanging_chain;

/// Energies (kinetic, and kinetic + potential) at each output, the top
/// joint's vertical reaction at the end, and the report.
struct Run {
    kinetic: Vec<f64>,
    total: Vec<f64>,
    top_force_z: f64,
    report: ForwardReport,
    state: State,
}

fn run(model: &Model, integrator: Integrator, times: &[f64]) -> multibody::Result<Run> {
    let mut state = State::initial(model);
    let mut ws = Workspace::new(model).unwrap();
    let (mut kinetic, mut total, mut top_force_z) = (Vec::new(), Vec::new(), 0.0);
    let top = model.joint_by_name("ball0").unwrap();
    let opts = ForwardOptions {
        integrator,
        ..Default::default()
    };
    let report = simulate(model, &mut state, &mut ws, &opts, times, |sol, e| {
        kinetic.push(e.kinetic);
        total.push(e.kinetic + e.potential);
        top_force_z = sol.joint_reaction(top, Frame::World).unwrap().force_on_i.z;
        Ok(())
    })?;
    Ok(Run {
        kinetic,
        total,
        top_force_z,
        report,
        state,
    })
}

/// Chains of 100 and 1000 rods at ten times the explicit limit
/// `2.8 / sqrt(12 n m g / (m L))` (8.2 and 2.6 ms; RK4 at 1.2 times that
/// limit fails on the 100-rod chain within 0.2 s, checked here), for ten
/// steps: every step is taken at full length (none rejected), the joints
/// stay closed to 1e-9 m, and the energy stays between the start's less
/// the start's kinetic energy (the chain starts in its equilibrium shape,
/// so its potential energy cannot fall below the start's) and the start's
/// plus 1 % of that kinetic energy (the outputs' velocities are projected
/// onto the velocity constraints, which moves their kinetic energy by
/// parts of a percent; an unstable integration would grow it by orders of
/// magnitude). The numerical damping takes the rocking modes the step
/// does not resolve. On the 100-rod chain, the top joint's vertical force
/// (the weight, and the lift of the rods' swinging) agrees with
/// Dormand-Prince at rtol 1e-10 to 1e-4 of the weight.
#[test]
fn tensioned_chains_take_ten_times_the_explicit_step() {
    let short = hanging_chain(100);
    let too_long = Integrator::Rk4 {
        step: 1.2 * explicit_limit(100),
    };
    assert!(
        run(&short, too_long, &[0.0, 0.5]).is_err(),
        "RK4 beyond the limit should fail"
    );
    for n in [100, 1000] {
        let model = hanging_chain(n);
        let h = 10.0 * explicit_limit(n);
        let times: Vec<f64> = (0..=10).map(|k| k as f64 * h).collect();
        let r = run(&model, Integrator::generalized_alpha(h), &times).unwrap();
        let gap = joint_gap(&model, &r.state);
        let weight = n as f64 * ROD_MASS * G;
        println!(
            "{n} rods at {h:.4} s: {} steps, {} rejected, {} iterations, gap {gap:.1e} m, energy {:.6e} -> {:.6e} J (kinetic at the start {:.2e} J), top force {:.6} N vs {weight} N",
            r.report.steps, r.report.rejected, r.report.newton_iterations, r.total[0], r.total[10], r.kinetic[0], r.top_force_z
        );
        assert_eq!(r.report.steps, 10);
        assert_eq!(r.report.rejected, 0);
        assert!(r.report.min_step >= h * (1.0 - 1e-12), "{:?}", r.report);
        assert!(gap < 1e-9, "joint gap {gap} m");
        for e in &r.total {
            assert!(
                *e <= r.total[0] + 0.01 * r.kinetic[0],
                "energy grew: {} -> {e}",
                r.total[0]
            );
            assert!(
                *e >= r.total[0] - r.kinetic[0],
                "energy lost beyond the kinetic energy: {e}"
            );
        }
        if n == 100 {
            let dp = Integrator::DormandPrince {
                rtol: 1e-10,
                atol_length: LengthTolerance::Relative(1e-12),
                atol_angle: 1e-12,
                initial_step: 1e-4,
                min_step: 1e-12,
            };
            let reference = run(&model, dp, &times).unwrap();
            println!(
                "top force {} N (Dormand-Prince {} N)",
                r.top_force_z, reference.top_force_z
            );
            assert!(
                (r.top_force_z - reference.top_force_z).abs() < 1e-4 * weight,
                "top force {} vs {}",
                r.top_force_z,
                reference.top_force_z
            );
        }
    }
}

/// The acceptance case: the tensioned 10 000-rod chain (fastest mode
/// 3431 rad/s: explicit limit 0.82 ms by the formula, 0.85 ms measured for
/// RK4 by `benches/integrators.rs`) runs 0.05 s in five implicit steps of
/// 10 ms, more than ten times the largest RK4 step that runs, with every
/// joint closed to 1e-9 m at the end. About 1 s of processor time in
/// release mode on the build machine (RK4 at its limit: 59 steps, 4.4 s).
#[test]
fn the_tensioned_10000_rod_chain_runs_at_ten_milliseconds() {
    let n = 10_000;
    let model = hanging_chain(n);
    let h = 0.01;
    let started = std::time::Instant::now();
    let r = run(&model, Integrator::generalized_alpha(h), &[0.0, 0.05]).unwrap();
    let gap = joint_gap(&model, &r.state);
    println!(
        "{n} rods: {} steps of {:.3e} s (explicit limit {:.2e} s), {} iterations, {} factorisations, gap {gap:.1e} m, {:.2} s",
        r.report.steps,
        r.report.min_step,
        explicit_limit(n),
        r.report.newton_iterations,
        r.report.factorizations,
        started.elapsed().as_secs_f64()
    );
    assert!(r.report.min_step >= 7e-3, "{:?}", r.report);
    assert!(
        r.report.min_step >= 10.0 * explicit_limit(n),
        "{:?}",
        r.report
    );
    assert_eq!(r.report.steps, 5);
    assert!(gap < 1e-9, "joint gap {gap} m");
}
