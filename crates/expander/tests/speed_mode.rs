//! The free-running machine's speed mode against its closed form and
//! against the decay of a speed disturbance in free runs.

use expander::free_running::run_free;
use expander::params::BrakeLaw;
use expander::speed_mode::speed_mode;
use expander::ExpanderParams;
use std::f64::consts::TAU;

/// The reduced inertia of the linear model is 2 E_kin / omega^2 of each
/// state (1e-9), and the eigenvalue, the mean of the speed rate over the
/// revolution, is the brake's slope times the mean of 1/J: the inertia's
/// J'/J term integrates to zero over the revolution (72 uniform angles
/// sum its Fourier series exactly up to the 72nd harmonic: 1e-9).
#[test]
fn the_speed_mode_is_the_brake_slope_over_the_inertia() {
    let p = ExpanderParams::default();
    let mode = speed_mode(&p, 2000.0 * TAU / 60.0, 72, |_, _| {}).unwrap();
    for s in &mode.samples {
        assert!(
            (s.inertia_kgm2 - s.kinetic_inertia_kgm2).abs() < 1e-9 * s.inertia_kgm2,
            "{s:?}"
        );
    }
    let BrakeLaw::Proportional { coefficient_nm_s } = p.free_running.brake else {
        panic!("the default brake is proportional");
    };
    assert_eq!(mode.brake_slope_nm_s, -coefficient_nm_s);
    let mean_inverse = mode
        .samples
        .iter()
        .map(|s| 1.0 / s.kinetic_inertia_kgm2)
        .sum::<f64>()
        / 72.0;
    let want = -coefficient_nm_s * mean_inverse;
    assert!(
        (mode.eigenvalue_per_s - want).abs() < 1e-9 * want.abs(),
        "{} vs {want}",
        mode.eigenvalue_per_s
    );
}

/// Two free runs started 0.2 % apart in speed: the difference of their
/// revolutions' mean speeds decays as exp(lambda t) between revolutions 2
/// and 8, lambda the speed mode's eigenvalue (1 %: the disturbance's own
/// square and the ripple's modulation of it).
#[test]
fn a_speed_disturbance_decays_at_the_speed_mode_rate() {
    let mut p = ExpanderParams::default();
    p.free_running.revolutions = 8;
    let rpm = p.free_running.start_speed_rpm;
    let mode = speed_mode(&p, rpm * TAU / 60.0, 72, |_, _| {}).unwrap();
    let a = run_free(&p, |_| Ok(()), |_, _| {}).unwrap();
    p.free_running.start_speed_rpm = rpm * 1.002;
    let b = run_free(&p, |_| Ok(()), |_, _| {}).unwrap();
    let diff = |n: usize| b.revolutions[n].mean_speed_rpm - a.revolutions[n].mean_speed_rpm;
    // The time between the middles of revolutions 2 and 8 of run a.
    let duration = |n: usize| 60.0 / a.revolutions[n].mean_speed_rpm;
    let elapsed: f64 = 0.5 * duration(1) + (2..7).map(duration).sum::<f64>() + 0.5 * duration(7);
    let measured = (diff(7) / diff(1)).ln() / elapsed;
    assert!(
        (measured - mode.eigenvalue_per_s).abs() < 1e-2 * mode.eigenvalue_per_s.abs(),
        "measured {measured} 1/s vs {} 1/s",
        mode.eigenvalue_per_s
    );
}
