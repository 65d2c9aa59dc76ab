//! Forward dynamics against closed forms and conservation laws.

mod support;
use support::{double_pendulum, hanging_chain, slider_crank};

use multibody::analysis::LengthTolerance;
use multibody::analysis::{
    assemble, inverse_dynamics_over_time, simulate, AssemblyOptions, ForwardOptions, Integrator,
    InverseOverTimeOptions, Start,
};
use multibody::math::frame_from_z_axis;
use multibody::{Body, DrivenCoordinate, ModelBuilder, MotionProfile, Rot, State, Vec3, Workspace};

const G: f64 = 9.81;

use support::pendulum_period::{elliptic_k, period_from_zero_crossings};

#[test]
fn large_amplitude_pendulum_period_matches_the_elliptic_integral() {
    let (m, l, j, theta0) = (1.5, 0.6, 0.02, 2.6);
    let (model, _, _) = support::pendulum(theta0, (m, l, j, G), |b| b);
    let mut state = State::initial(&model);
    let mut ws = Workspace::new(&model).unwrap();
    let period = 4.0 * ((j + m * l * l) / (m * G * l)).sqrt() * elliptic_k((theta0 / 2.0).sin());
    let dt = 1e-4;
    let times: Vec<f64> = (0..=((1.1 * period / dt) as usize))
        .map(|k| k as f64 * dt)
        .collect();
    let mut angles = Vec::with_capacity(times.len());
    let opts = ForwardOptions {
        integrator: Integrator::DormandPrince {
            rtol: 1e-11,
            atol_length: LengthTolerance::Relative(1e-12),
            atol_angle: 1e-12,
            initial_step: 1e-4,
            min_step: 1e-12,
        },
        ..Default::default()
    };
    simulate(&model, &mut state, &mut ws, &opts, &times, |sol, _| {
        let s = sol.state();
        let x = s.position_w[0];
        angles.push((s.time, x.x.atan2(-x.z)));
        Ok(())
    })
    .unwrap();
    let measured = period_from_zero_crossings(&angles).expect("two zero crossings");
    assert!(
        (measured - period).abs() < 1e-6 * period,
        "period {measured} vs {period}"
    );
}

use double_pendulum::{double_pendulum, double_pendulum_with};

fn energy_drift(h: f64, t_end: f64) -> (f64, f64) {
    let model = double_pendulum();
    let mut state = State::initial(&model);
    let mut ws = Workspace::new(&model).unwrap();
    let opts = ForwardOptions {
        integrator: Integrator::Rk4 { step: h },
        ..Default::default()
    };
    let mut e0 = None;
    let mut worst = 0.0f64;
    let mut worst_residual = 0.0f64;
    let times: Vec<f64> = (0..=100).map(|k| k as f64 * t_end / 100.0).collect();
    let mut ws_check = Workspace::new(&model).unwrap();
    simulate(&model, &mut state, &mut ws, &opts, &times, |sol, e| {
        let total = e.kinetic + e.potential;
        let e0 = *e0.get_or_insert(total);
        worst = worst.max((total - e0).abs() / e0.abs().max(1.0));
        worst_residual = worst_residual.max(
            multibody::analysis::constraint_residual_norm(sol.model(), sol.state(), &mut ws_check)
                .unwrap(),
        );
        Ok(())
    })
    .unwrap();
    (worst, worst_residual)
}

#[test]
fn double_pendulum_conserves_energy_at_fourth_order() {
    let (e1, r1) = energy_drift(4e-3, 2.0);
    let (e2, r2) = energy_drift(2e-3, 2.0);
    let (e3, _) = energy_drift(1e-3, 2.0);
    let order1 = (e1 / e2).log2();
    let order2 = (e2 / e3).log2();
    println!("energy drift {e1:.3e} {e2:.3e} {e3:.3e}: orders {order1:.2} {order2:.2}");
    assert!(e1 < 1e-4, "drift {e1}");
    assert!(order1 > 3.5 && order2 > 3.5, "orders {order1} {order2}");
    assert!(r1 < 1e-10 && r2 < 1e-10, "constraint residuals {r1} {r2}");
}

#[test]
fn constraint_residuals_stay_small_over_ten_seconds() {
    let model = double_pendulum();
    let mut state = State::initial(&model);
    let mut ws = Workspace::new(&model).unwrap();
    let mut check = Workspace::new(&model).unwrap();
    let times: Vec<f64> = (0..=200).map(|k| k as f64 * 0.05).collect();
    let mut worst = 0.0f64;
    let mut e0 = None;
    let mut drift = 0.0f64;
    let report = simulate(
        &model,
        &mut state,
        &mut ws,
        &ForwardOptions::default(),
        &times,
        |sol, e| {
            worst = worst.max(
                multibody::analysis::constraint_residual_norm(sol.model(), sol.state(), &mut check)
                    .unwrap(),
            );
            let total = e.kinetic + e.potential;
            let e0 = *e0.get_or_insert(total);
            drift = drift.max((total - e0).abs() / e0.abs());
            Ok(())
        },
    )
    .unwrap();
    assert!(worst < 1e-10, "residual {worst}");
    assert!(drift < 1e-5, "energy drift {drift}");
    assert!(report.steps > 10);
}

/// A symmetric top on a ball joint, spinning fast, tilted: energy and the
/// vertical angular momentum about the pivot are conserved, and the energy
/// drift shrinks at fourth order with the step.
#[test]
fn spinning_symmetric_top_conserves_energy_and_vertical_momentum() {
    let (m, l) = (0.5, 0.05);
    let (jt, ja) = (2e-4, 3e-4);
    let mut drifts = Vec::new();
    for h in [4e-3, 2e-3, 1e-3] {
        let mut b = ModelBuilder::new();
        b.gravity(Vec3::new(0.0, 0.0, -G));
        let tilt = 0.4f64;
        let axis = Vec3::new(tilt.sin(), 0.0, tilt.cos());
        let rot = frame_from_z_axis(&axis);
        let spin = 60.0;
        let top = b
            .add_body(
                Body::new("top", m, [jt, jt, ja])
                    .at(l * axis, rot)
                    .moving(Vec3::zeros(), Vec3::new(0.0, 0.0, spin)),
            )
            .unwrap();
        let tip = b
            .add_marker("tip", top, Vec3::new(0.0, 0.0, -l), Rot::identity())
            .unwrap();
        let floor = b
            .add_marker("floor", b.ground(), Vec3::zeros(), Rot::identity())
            .unwrap();
        b.ball("pivot", tip, floor).unwrap();
        let model = b.build().unwrap();
        let mut state = State::initial(&model);
        let mut ws = Workspace::new(&model).unwrap();
        let opts = ForwardOptions {
            integrator: Integrator::Rk4 { step: h },
            ..Default::default()
        };
        let times: Vec<f64> = (0..=50).map(|k| k as f64 * 0.04).collect();
        let (mut e0, mut lz0) = (None, None);
        let (mut de, mut dl) = (0.0f64, 0.0f64);
        simulate(&model, &mut state, &mut ws, &opts, &times, |sol, e| {
            let (md, s) = (sol.model(), sol.state());
            let total = e.kinetic + e.potential;
            let e0 = *e0.get_or_insert(total);
            de = de.max((total - e0).abs() / e0.abs());
            // Angular momentum about the fixed pivot: m x_c x v_c + R J w.
            let body = &md.bodies()[0];
            let hc = s.rot_wb[0] * (body.inertia_b * s.angular_velocity_b[0]);
            let lz = (m * s.position_w[0].cross(&s.velocity_w[0]) + hc).z;
            let lz0 = *lz0.get_or_insert(lz);
            dl = dl.max((lz - lz0).abs() / lz0.abs());
            Ok(())
        })
        .unwrap();
        println!("top h = {h}: energy drift {de:.3e}, vertical momentum drift {dl:.3e}");
        assert!(de < 1e-4, "energy drift {de}");
        assert!(dl < 1e-4, "momentum drift {dl}");
        drifts.push(de);
    }
    let orders: Vec<f64> = drifts.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
    println!("top energy drift orders {orders:?}");
    assert!(orders.iter().all(|o| *o > 3.5), "orders {orders:?}");
}

/// A driven slider-crank: the driver effort from forward dynamics equals the
/// inverse-dynamics effort of the same motion.
#[test]
fn driven_slider_crank_effort_matches_inverse_dynamics() {
    let th: f64 = 0.6;
    let build = || {
        let mut sc =
            slider_crank::slider_crank(0.1, 0.35, th, Vec3::new(0.0, -G, 0.0), Rot::identity());
        sc.builder
            .add_driver(
                "motor",
                sc.crank_pin,
                DrivenCoordinate::Rotation,
                MotionProfile::ConstantVelocity {
                    initial: th,
                    rate: 12.0,
                },
            )
            .unwrap();
        sc.builder.build().unwrap()
    };
    let model = build();
    let motor = model.driver_by_name("motor").unwrap();
    let times: Vec<f64> = (0..=40).map(|k| k as f64 * 0.01).collect();
    let mut forward = Vec::new();
    let mut state = State::initial(&model);
    let mut ws = Workspace::new(&model).unwrap();
    let opts = ForwardOptions {
        integrator: Integrator::Rk4 { step: 1e-3 },
        ..Default::default()
    };
    simulate(&model, &mut state, &mut ws, &opts, &times, |sol, _| {
        forward.push(sol.driver_effort(motor).unwrap());
        Ok(())
    })
    .unwrap();
    let mut state = State::initial(&model);
    let mut ws = Workspace::new(&model).unwrap();
    let ao = AssemblyOptions::default();
    assemble(&model, &mut state, &mut ws, &ao).unwrap();
    // Steps to the later output times from the assembled start.
    let continued = InverseOverTimeOptions {
        assembly: ao,
        start: Start::Step,
        ..Default::default()
    };
    let mut scale = 0.0f64;
    inverse_dynamics_over_time(&model, &mut state, &mut ws, &continued, &times[1..], |s| {
        let k = s.index() + 1;
        let t = times[k];
        let inv = s.solution().driver_effort(motor).unwrap();
        scale = scale.max(inv.abs());
        assert!(
            (forward[k] - inv).abs() < 1e-8 * scale.max(1.0),
            "t = {t}: {} vs {inv}",
            forward[k]
        );
        Ok(())
    })
    .unwrap();
}

/// Mixed driving: the first joint of the double pendulum driven, the second
/// free. The energy balance KE + PE - W_driver stays constant, and a recorder
/// keeps the history.
#[test]
fn mixed_driving_balances_driver_work() {
    let profile = MotionProfile::Function(std::sync::Arc::new(|t: f64| {
        let w = 3.0;
        [
            0.5 * (w * t).sin(),
            0.5 * w * (w * t).cos(),
            -0.5 * w * w * (w * t).sin(),
        ]
    }));
    let model = double_pendulum_with(Some(profile));
    let mut state = State::initial(&model);
    let mut ws = Workspace::new(&model).unwrap();
    let times: Vec<f64> = (0..=60).map(|k| k as f64 * 0.05).collect();
    let mut history = multibody::output::TimeHistory::new();
    simulate(
        &model,
        &mut state,
        &mut ws,
        &ForwardOptions::default(),
        &times,
        |sol, e| {
            history.record(sol, e);
            Ok(())
        },
    )
    .unwrap();
    assert_eq!(history.samples.len(), times.len());
    let b0 = history.samples[0].energies.balance();
    let scale = history
        .samples
        .iter()
        .map(|s| s.energies.driver_work.abs() + s.energies.kinetic)
        .fold(1.0, f64::max);
    for s in &history.samples {
        assert!(
            (s.energies.balance() - b0).abs() < 1e-6 * scale,
            "balance drift at t = {}",
            s.time
        );
    }
    assert!(
        history
            .samples
            .iter()
            .any(|s| s.energies.driver_work.abs() > 1e-3),
        "the driver does work"
    );
}

/// A step that cannot meet its tolerance fails with the time and the step.
#[test]
fn an_unreachable_tolerance_is_a_clear_error() {
    let model = double_pendulum();
    let mut state = State::initial(&model);
    let mut ws = Workspace::new(&model).unwrap();
    let opts = ForwardOptions {
        integrator: Integrator::DormandPrince {
            rtol: 1e-16,
            atol_length: LengthTolerance::Relative(1e-20),
            atol_angle: 1e-20,
            initial_step: 1e-2,
            min_step: 1e-3,
        },
        ..Default::default()
    };
    let err = simulate(&model, &mut state, &mut ws, &opts, &[0.0, 1.0], |_, _| {
        Ok(())
    })
    .unwrap_err();
    let text = err.to_string();
    assert!(
        matches!(err, multibody::MultibodyError::IntegrationFailed { .. }),
        "{text}"
    );
    assert!(
        text.contains("integration failed at t = ") && text.contains("with step"),
        "{text}"
    );
}

/// A projection that fails (RK4 at 1.2 times the stability limit of a
/// 100-rod hanging chain) names the largest residuals once: the message
/// has one list, and each equation in it appears once in the message.
#[test]
fn a_failed_projection_lists_the_largest_residuals_once() {
    let model = hanging_chain::hanging_chain(100);
    let mut state = State::initial(&model);
    let mut ws = Workspace::new(&model).unwrap();
    let opts = ForwardOptions {
        integrator: Integrator::Rk4 {
            step: 1.2 * hanging_chain::explicit_limit(100),
        },
        ..Default::default()
    };
    let err = simulate(&model, &mut state, &mut ws, &opts, &[0.0, 0.5], |_, _| {
        Ok(())
    })
    .unwrap_err();
    let text = err.to_string();
    println!("{text}");
    assert!(
        text.contains("projection onto the constraints failed"),
        "{text}"
    );
    assert_eq!(text.matches("largest residuals").count(), 1, "{text}");
    let list = text.split("largest residuals: ").nth(1).unwrap();
    let names: Vec<&str> = list
        .split("; ")
        .map(|e| e.split(' ').next().unwrap())
        .collect();
    assert!(!names.is_empty(), "{text}");
    for name in names {
        assert_eq!(
            text.matches(&format!("{name} (")).count(),
            1,
            "{name} in {text}"
        );
    }
}
