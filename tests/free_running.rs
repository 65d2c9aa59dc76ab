//! The free-running expander settles where the mean steam torque equals the
//! brake torque, from any start speed, and a stall is reported early.

use expander::free_running::{run_free, FreeRun};
use expander::params::BrakeLaw;
use expander::steam::SteamModel;
use expander::ExpanderParams;
use std::f64::consts::TAU;
use std::time::{Duration, Instant};

fn params(start_rpm: f64, revolutions: usize) -> (ExpanderParams, f64) {
    let mut p = ExpanderParams::default();
    p.operation.filling_deg = Some(15.0);
    let c = 0.3;
    p.free_running.brake = BrakeLaw::Proportional {
        coefficient_nm_s: c,
    };
    p.free_running.start_speed_rpm = start_rpm;
    p.free_running.revolutions = revolutions;
    // Equilibrium: steam work per revolution = brake work = c * omega * 2 pi.
    let w = SteamModel::from_params(&p).total_work_per_revolution_j();
    let omega_eq = w / (TAU * c);
    (p, omega_eq * 60.0 / TAU)
}

/// The run, with the wall times of its progress reports and every sample's angle.
fn run(p: &ExpanderParams) -> (FreeRun, Vec<Duration>, Vec<f64>) {
    let start = Instant::now();
    let mut reports = Vec::new();
    let mut angles = Vec::new();
    let run = run_free(
        p,
        |s| {
            angles.push(s.phi_rad);
            Ok(())
        },
        |_, _| reports.push(start.elapsed()),
    )
    .unwrap();
    (run, reports, angles)
}

#[test]
fn the_mean_speed_settles_at_equilibrium() {
    // Start at the equilibrium mean speed; the speed at phi = 0 of the periodic
    // motion differs from its mean, so a transient decays first (time constant
    // J / c = 0.07 kg m^2 / 0.3 N m s, about 8 revolutions): run 40.
    let (mut p, rpm_eq) = params(2000.0, 40);
    p.free_running.start_speed_rpm = rpm_eq;
    let (run, _, _) = run(&p);
    assert_eq!(run.revolutions.len(), 40);
    let last = run.revolutions.last().unwrap();
    // The speed ripple (about 1 %) makes the time mean differ from the angle
    // mean by O(ripple^2): 0.02 % allows for it and the leftover transient.
    assert!(
        (last.mean_speed_rpm - rpm_eq).abs() < 2e-4 * rpm_eq,
        "{last:?} vs {rpm_eq}"
    );
    assert!(last.ripple > 1e-4 && last.ripple < 0.1, "{last:?}");
    // Over the whole run, 40 revolutions.
    let ke = 0.5 * 0.05 * (rpm_eq * TAU / 60.0).powi(2);
    assert!(
        run.energy_balance_error_j < 1e-5 * ke,
        "energy balance {}",
        run.energy_balance_error_j
    );
    // The samples of the last 8 revolutions are kept, one per degree.
    assert_eq!(run.last_samples.len(), 8 * 360);
}

#[test]
fn starting_slow_the_speed_rises_toward_equilibrium() {
    let (p, rpm_eq) = params(2000.0, 6);
    let mut p = p;
    p.free_running.start_speed_rpm = 0.9 * rpm_eq;
    let (run, _, _) = run(&p);
    let gaps: Vec<f64> = run
        .revolutions
        .iter()
        .map(|r| rpm_eq - r.mean_speed_rpm)
        .collect();
    assert!(gaps.iter().all(|g| *g > 0.0), "{gaps:?}");
    assert!(
        gaps.windows(2).all(|w| w[1] < w[0]),
        "the gap shrinks: {gaps:?}"
    );
    // First-order approach with time constant J / c (J the shaft-axis inertia
    // the brake sees): the gap shrinks by roughly exp(-c T_rev / J) per revolution.
    let ratio = gaps[5] / gaps[4];
    assert!(ratio > 0.5 && ratio < 0.99, "ratio {ratio}");
}

/// From 1 and 11 rpm the steam takes the shaft to about 1900 rpm within the
/// first revolutions: the angle is followed through it (samples never go
/// back, one per degree), the count is reached, and the ripple of the
/// settled motion is that of a start at the equilibrium speed.
#[test]
fn from_a_slow_start_the_revolutions_complete_and_the_ripple_is_unbiased() {
    let (mut p, rpm_eq) = params(rpm_eq_start(), 40);
    p.free_running.start_speed_rpm = rpm_eq;
    let (reference, _, _) = run(&p);
    let settled = reference.revolutions.last().unwrap().ripple;
    for start in [1.0, 11.0] {
        let (p, _) = params(start, 40);
        let (run, reports, angles) = run(&p);
        assert_eq!(run.revolutions.len(), 40, "from {start} rpm");
        assert!(angles.windows(2).all(|w| w[1] > w[0]), "from {start} rpm");
        // One per degree (a step across two whole degrees samples only one).
        assert!(angles.len() > 40 * 359, "{} samples", angles.len());
        let last = run.revolutions.last().unwrap();
        assert!(
            (last.mean_speed_rpm - rpm_eq).abs() < 1e-3 * rpm_eq,
            "{last:?}"
        );
        assert!(
            (last.ripple - settled).abs() < 0.01 * settled,
            "from {start} rpm: ripple {} vs {settled}",
            last.ripple
        );
        // Progress is reported early and often.
        assert!(reports[0] < Duration::from_secs(1), "{:?}", reports[0]);
        let gap = reports.windows(2).map(|w| w[1] - w[0]).max().unwrap();
        assert!(
            gap < Duration::from_secs(1),
            "a second without progress: {gap:?}"
        );
    }
}

fn rpm_eq_start() -> f64 {
    params(1.0, 1).1
}

/// A brake far stronger than the steam (100 N m s against about 64 N m of
/// mean steam torque) stops the shaft within a few revolutions: reported as
/// a stall within seconds.
#[test]
fn a_stall_is_reported_within_seconds() {
    for brake in [
        BrakeLaw::Proportional {
            coefficient_nm_s: 100.0,
        },
        BrakeLaw::Constant { torque_nm: 500.0 },
    ] {
        let (mut p, _) = params(2000.0, 40);
        p.free_running.brake = brake;
        let start = Instant::now();
        let e = run_free(&p, |_| Ok(()), |_, _| {}).unwrap_err().to_string();
        assert!(
            start.elapsed() < Duration::from_secs(5),
            "{:?}",
            start.elapsed()
        );
        assert!(e.contains("stalled") && e.contains("free_running"), "{e}");
    }
}

/// The implicit integrator, chosen in the parameter file, runs the same
/// machine to the same speeds: each revolution's mean speed within 0.1 rpm
/// (5e-5) of Dormand-Prince's, both at rtol 1e-7 (their errors against
/// Dormand-Prince at rtol 1e-10 are 0.016 and 0.029 rpm over ten
/// revolutions; `examples/free_running_integrators.rs`).
#[test]
fn the_implicit_integrator_runs_the_machine_to_the_same_speeds() {
    let (mut p, _) = params(2000.0, 3);
    let explicit = run_free(&p, |_| Ok(()), |_, _| {}).unwrap();
    let toml = p.to_toml_string().unwrap().replace(
        "integrator = \"dormand_prince\"",
        "integrator = \"generalized_alpha\"",
    );
    p = ExpanderParams::from_toml_str(&toml).unwrap();
    assert_eq!(
        p.free_running.integrator,
        expander::params::FreeRunningIntegrator::GeneralizedAlpha
    );
    let implicit = run_free(&p, |_| Ok(()), |_, _| {}).unwrap();
    assert_eq!(implicit.revolutions.len(), 3);
    for (a, b) in explicit.revolutions.iter().zip(&implicit.revolutions) {
        assert!(
            (a.mean_speed_rpm - b.mean_speed_rpm).abs() < 0.1,
            "{a:?} vs {b:?}"
        );
    }
}
