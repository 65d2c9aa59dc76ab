//! The free-running expander settles where the mean steam torque equals the
//! brake torque.

use expander::free_running::run_free;
use expander::params::BrakeLaw;
use expander::steam::SteamModel;
use expander::ExpanderParams;
use std::f64::consts::TAU;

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
    let w = SteamModel::from_params(&p)
        .unwrap()
        .total_work_per_revolution_j();
    let omega_eq = w / (TAU * c);
    (p, omega_eq * 60.0 / TAU)
}

#[test]
fn the_mean_speed_settles_at_equilibrium() {
    // Start at the equilibrium mean speed; the speed at phi = 0 of the periodic
    // motion differs from its mean, so a transient decays first (time constant
    // J / c = 0.07 kg m^2 / 0.3 N m s, about 8 revolutions): run 40.
    let (mut p, rpm_eq) = params(2000.0, 40);
    p.free_running.start_speed_rpm = rpm_eq;
    let run = run_free(&p, |_, _| {}).unwrap();
    assert_eq!(run.revolutions.len(), 40);
    let means: Vec<f64> = run.revolutions.iter().map(|r| r.mean_speed_rpm).collect();
    println!("mean speeds {means:?}");
    let last = run.revolutions.last().unwrap();
    // The speed ripple (about 1 %) makes the time mean differ from the angle
    // mean by O(ripple^2): 0.02 % allows for it and the leftover transient.
    assert!(
        (last.mean_speed_rpm - rpm_eq).abs() < 2e-4 * rpm_eq,
        "{last:?} vs {rpm_eq}"
    );
    assert!(last.ripple > 1e-4 && last.ripple < 0.1, "{last:?}");
    let ke = 0.5 * 0.05 * (rpm_eq * TAU / 60.0).powi(2);
    assert!(
        run.energy_balance_error_j < 1e-5 * ke,
        "energy balance {}",
        run.energy_balance_error_j
    );
}

#[test]
fn starting_slow_the_speed_rises_toward_equilibrium() {
    let (p, rpm_eq) = params(2000.0, 6);
    let mut p = p;
    p.free_running.start_speed_rpm = 0.9 * rpm_eq;
    let run = run_free(&p, |_, _| {}).unwrap();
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

/// The implicit integrator, chosen in the parameter file, runs the same
/// machine to the same speeds: each revolution's mean speed within 0.1 rpm
/// (5e-5) of Dormand-Prince's, both at rtol 1e-7 (their errors against
/// Dormand-Prince at rtol 1e-10 are 0.016 and 0.029 rpm over ten
/// revolutions; `examples/free_running_integrators.rs`).
#[test]
fn the_implicit_integrator_runs_the_machine_to_the_same_speeds() {
    let (mut p, _) = params(2000.0, 3);
    let explicit = run_free(&p, |_, _| {}).unwrap();
    let toml = p.to_toml_string().unwrap().replace(
        "integrator = \"dormand_prince\"",
        "integrator = \"generalized_alpha\"",
    );
    p = ExpanderParams::from_toml_str(&toml).unwrap();
    assert_eq!(
        p.free_running.integrator,
        expander::params::FreeRunningIntegrator::GeneralizedAlpha
    );
    let implicit = run_free(&p, |_, _| {}).unwrap();
    assert_eq!(implicit.revolutions.len(), 3);
    for (a, b) in explicit.revolutions.iter().zip(&implicit.revolutions) {
        assert!(
            (a.mean_speed_rpm - b.mean_speed_rpm).abs() < 0.1,
            "{a:?} vs {b:?}"
        );
    }
}
