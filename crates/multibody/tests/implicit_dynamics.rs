//! The implicit generalized-alpha integrator against closed forms, its own
//! linear theory, an explicit reference, and stiff mechanisms that the
//! explicit integrators can only take at tiny steps.

mod support;
use pendulum_period::{elliptic_k, period_from_zero_crossings};
use spring_block::spring_block;
use support::{double_pendulum, pendulum_period, spring_block};

use multibody::analysis::LengthTolerance;
use multibody::analysis::{
    simulate, AlphaCoefficients, ErrorControl, ForwardOptions, ForwardReport, Integrator,
    NewtonMethod,
};
use multibody::math::{exp_rotation, frame_from_z_axis};
use multibody::{Body, ForceElement, Model, ModelBuilder, Rot, State, Vec3, Workspace};

const G: f64 = 9.81;

fn alpha(
    rho: f64,
    step: f64,
    error_control: Option<ErrorControl>,
    newton: NewtonMethod,
) -> ForwardOptions {
    ForwardOptions {
        integrator: Integrator::GeneralizedAlpha {
            spectral_radius: rho,
            step,
            error_control,
            newton,
        },
        ..Default::default()
    }
}

/// Runs `model` from its initial state through `times`, keeping the state at each.
fn run(model: &Model, opts: &ForwardOptions, times: &[f64]) -> (Vec<State>, ForwardReport) {
    let mut state = State::initial(model);
    let mut ws = Workspace::new(model).unwrap();
    let mut out = Vec::new();
    let report = simulate(model, &mut state, &mut ws, opts, times, |sol, _| {
        out.push(sol.state().clone());
        Ok(())
    })
    .unwrap();
    (out, report)
}

/// A body falling from rest at x0 with velocity v0 while spinning about its
/// principal axis z (no torque: the spin stays constant), and a block
/// sliding from rest down a frictionless incline of angle 0.4 rad (a
/// prismatic joint along the slope, through the origin).
fn falling_and_sliding() -> (Model, Vec3, Vec3, Vec3, Vec3) {
    let mut b = ModelBuilder::new();
    b.gravity(Vec3::new(0.0, 0.0, -G));
    let (x0, v0, spin) = (
        Vec3::new(0.3, -0.2, 1.0),
        Vec3::new(1.5, 0.5, 4.0),
        Vec3::new(0.0, 0.0, 7.0),
    );
    b.add_body(
        Body::new("stone", 2.0, [0.01, 0.02, 0.03])
            .at(x0, Rot::identity())
            .moving(v0, spin),
    )
    .unwrap();
    let slope = Vec3::new(0.4f64.cos(), 0.0, -0.4f64.sin());
    let rail = frame_from_z_axis(&slope);
    let block = b
        .add_body(Body::new("block", 1.0, [0.01, 0.01, 0.01]).at(Vec3::zeros(), rail))
        .unwrap();
    let on_block = b
        .add_marker("on_block", block, Vec3::zeros(), Rot::identity())
        .unwrap();
    let track = b
        .add_marker("track", b.ground(), Vec3::zeros(), rail)
        .unwrap();
    b.prismatic("slide", on_block, track).unwrap();
    (b.build().unwrap(), x0, v0, spin, slope)
}

/// Free fall and a slide down an incline have constant accelerations (g;
/// `(g . s) s` along the slope s, the normal force constant), which
/// generalized-alpha integrates exactly at any step: the
/// pseudo-accelerations start equal to the accelerations (the shifted
/// start solves at a state on the exact parabola), stay so, the position
/// update `h v + h^2 ((1/2 - beta) a + beta a)` is Taylor's and the spin
/// turns by `exp(h omega)`. Compared with `x0 + v0 t + g t^2 / 2` and
/// `exp(omega t)` at fixed steps, and with error control across the step
/// changes that irregular output times and the controller make. The
/// tolerance, 1e-12 of the distances, is round-off.
#[test]
fn free_fall_and_a_frictionless_slide_are_exact_at_any_step() {
    let (model, x0, v0, spin, slope) = falling_and_sliding();
    let times = [0.0, 0.013, 0.05, 0.051, 0.2, 0.37, 0.5, 0.9];
    let g = Vec3::new(0.0, 0.0, -G);
    let controlled = ErrorControl {
        rtol: 1e-6,
        atol_length: LengthTolerance::Relative(1e-9),
        atol_angle: 1e-9,
        min_step: 1e-9,
    };
    for (rho, step, control) in [
        (0.8, 0.1, None),
        (0.3, 0.037, None),
        (1.0, 0.25, None),
        (0.8, 1e-3, Some(controlled)),
    ] {
        let mut opts = alpha(rho, step, control, NewtonMethod::Modified);
        opts.max_step = 0.15;
        let (states, report) = run(&model, &opts, &times);
        assert_eq!(states.len(), times.len());
        for (s, &t) in states.iter().zip(&times) {
            let x = x0 + v0 * t + 0.5 * g * t * t;
            assert!(
                (s.position_w[0] - x).norm() < 1e-12 * x.norm(),
                "rho {rho}: stone at t = {t}: {} vs {x}",
                s.position_w[0]
            );
            let rot = exp_rotation(&(spin * t));
            assert!(
                s.rot_wb[0].angle_to(&rot) < 1e-12,
                "rho {rho}: stone turned {} off at t = {t}",
                s.rot_wb[0].angle_to(&rot)
            );
            let along = 0.5 * g.dot(&slope) * t * t;
            assert!(
                (s.position_w[1] - along * slope).norm() < 1e-12 * along.abs().max(1e-3),
                "rho {rho}: block at t = {t}: {} vs {}",
                s.position_w[1],
                along * slope
            );
        }
        if control.is_some() {
            // Nothing to control: the error estimate is zero and the step
            // doubles up to the largest allowed (reached in the last
            // interval; the shorter ones end in two equal steps).
            assert!(report.max_step == 0.15, "{report:?}");
            assert_eq!(report.rejected, 0, "{report:?}");
        }
    }
}

/// Largest distance between the bodies' positions of two states [m].
fn position_gap(a: &State, b: &State) -> f64 {
    a.position_w
        .iter()
        .zip(&b.position_w)
        .map(|(x, y)| (x - y).norm())
        .fold(0.0, f64::max)
}

/// Largest difference of the bodies' velocities [m/s].
fn velocity_gap(a: &State, b: &State) -> f64 {
    a.velocity_w
        .iter()
        .zip(&b.velocity_w)
        .map(|(x, y)| (x - y).norm())
        .fold(0.0, f64::max)
}

/// The double pendulum's positions and velocities after 1 s, at fixed
/// steps of 4, 2 and 1 ms, against Dormand-Prince at rtol 1e-12 (an error
/// below 1e-9, a thousandth of the smallest error measured here): the
/// errors fall by 4 per halving, second order (the fitted orders must
/// exceed 1.9). Full and modified Newton converge to the same steps within
/// the iterations' tolerance, here 5e-14 m (1e-13 of the length scale), so
/// that the chaotic motion keeps their difference within 1e-3 of the
/// truncation error over the run.
#[test]
fn generalized_alpha_is_second_order() {
    let model = double_pendulum::double_pendulum();
    let dp = ForwardOptions {
        integrator: Integrator::DormandPrince {
            rtol: 1e-12,
            atol_length: LengthTolerance::Relative(1e-13),
            atol_angle: 1e-13,
            initial_step: 1e-4,
            min_step: 1e-12,
        },
        ..Default::default()
    };
    let times = [0.0, 1.0];
    let (reference, _) = run(&model, &dp, &times);
    let mut errors = Vec::new();
    let tight = |newton, h| {
        let mut opts = alpha(0.8, h, None, newton);
        opts.projection.length_tolerance = LengthTolerance::Relative(1e-13);
        opts.projection.angle_tolerance = 1e-13;
        opts
    };
    for h in [4e-3, 2e-3, 1e-3] {
        let (full, _) = run(&model, &tight(NewtonMethod::Full, h), &times);
        let (modified, _) = run(&model, &tight(NewtonMethod::Modified, h), &times);
        let e = position_gap(&full[1], &reference[1]);
        let ev = velocity_gap(&full[1], &reference[1]);
        let between = position_gap(&full[1], &modified[1]);
        println!("h = {h}: position error {e:.3e} m, velocity error {ev:.3e} m/s, full vs modified {between:.1e} m");
        assert!(
            between < 1e-3 * e,
            "full and modified Newton differ by {between} at h = {h}"
        );
        errors.push((e, ev));
    }
    for w in errors.windows(2) {
        let (p, v) = ((w[0].0 / w[1].0).log2(), (w[0].1 / w[1].1).log2());
        assert!(
            p > 1.9 && v > 1.9,
            "orders {p} (positions), {v} (velocities)"
        );
    }
}

/// The spring-loaded block (`support/spring_block.rs`) at rest height
/// 0.5 m, the spring anchored 1000 m below: linear for |u| < 1000 m, which
/// covers the first guesses of the iterations at the stiffest steps tried
/// here.
fn oscillator(omega: f64, zeta: f64, amplitude: f64) -> Model {
    spring_block(omega, zeta, 0.5, amplitude, 1000.0)
        .0
        .build()
        .unwrap()
}

/// Options for the oscillator: iterations converged to 1e-13 m (the
/// model's length scale is 1 m), far below the amplitudes compared.
fn oscillator_options(rho: f64, h: f64, newton: NewtonMethod) -> ForwardOptions {
    let mut opts = alpha(rho, h, None, newton);
    opts.projection.length_tolerance = LengthTolerance::Relative(1e-13);
    opts.projection.angle_tolerance = 1e-13;
    opts
}

/// Generalized-alpha applied by hand to `u'' = -omega^2 u - 2 zeta omega u'`
/// with step h from (u0, 0): the start's pseudo-acceleration is its
/// acceleration, then each step's linear equation for the new acceleration
/// is solved in closed form. Returns (u, u') at every step.
fn oscillator_recurrence(
    omega: f64,
    zeta: f64,
    u0: f64,
    h: f64,
    rho: f64,
    steps: usize,
) -> Vec<(f64, f64)> {
    let c = AlphaCoefficients::new(rho);
    let (w2, d) = (omega * omega, 2.0 * zeta * omega);
    let (mut u, mut v) = (u0, 0.0);
    let mut acc = -w2 * u - d * v;
    let mut a = acc;
    let p = (1.0 - c.alpha_f) / (1.0 - c.alpha_m);
    let mut out = vec![(u, v)];
    for _ in 0..steps {
        let r = (c.alpha_f * acc - c.alpha_m * a) / (1.0 - c.alpha_m);
        let b = u + h * v + h * h * ((0.5 - c.beta) * a + c.beta * r);
        let vv = v + h * ((1.0 - c.gamma) * a + c.gamma * r);
        let acc1 = (-w2 * b - d * vv) / (1.0 + w2 * h * h * c.beta * p + d * h * c.gamma * p);
        let a1 = p * acc1 + r;
        u = b + h * h * c.beta * p * acc1;
        v += h * ((1.0 - c.gamma) * a + c.gamma * a1);
        (acc, a) = (acc1, a1);
        out.push((u, v));
    }
    out
}

/// The spring-loaded block follows the method's own recurrence, computed
/// by hand, step by step: at a resolved step (omega h = 0.3) and at a stiff
/// one (omega h = 10), damped and not, for two spectral radii. The
/// mechanism's iterations stop within 1e-13 m of their solution, 1e-10 of
/// the amplitude; the spring's force is computed from lengths of 1000 m,
/// whose round-off (2e-13 m) is of the same size: 1e-8 of the amplitude
/// is allowed.
#[test]
fn a_linear_oscillator_follows_the_recurrence_of_the_method() {
    let (omega, amplitude) = (2.0 * std::f64::consts::PI * 50.0, 1e-3);
    for (omega_h, zeta, rho) in [
        (0.3, 0.0, 0.8),
        (10.0, 0.0, 0.8),
        (0.3, 0.1, 0.5),
        (10.0, 0.1, 0.5),
    ] {
        let h = omega_h / omega;
        let steps = 30;
        let model = oscillator(omega, zeta, amplitude);
        let times: Vec<f64> = (0..=steps).map(|k| k as f64 * h).collect();
        let (states, _) = run(
            &model,
            &oscillator_options(rho, h, NewtonMethod::Modified),
            &times,
        );
        let expected = oscillator_recurrence(omega, zeta, amplitude, h, rho, steps);
        for (k, (s, (u, v))) in states.iter().zip(&expected).enumerate() {
            let (us, vs) = (s.position_w[0].z - 0.5, s.velocity_w[0].z);
            assert!(
                (us - u).abs() < 1e-8 * amplitude,
                "omega h {omega_h}, zeta {zeta}, step {k}: u {us} vs {u}"
            );
            assert!(
                (vs - v).abs() < 1e-8 * amplitude * omega,
                "omega h {omega_h}, zeta {zeta}, step {k}: u' {vs} vs {v}"
            );
        }
    }
}

/// The spectral radius of generalized-alpha's amplification matrix on
/// `u'' = -omega^2 u` at `Omega = omega h`, in the variables
/// `(u, h u', h^2 a)`: `A_1 = -(Omega^2 (U_0 + (1 - alpha_f) V_0) +
/// ((1 - alpha_f)(1/2 - beta) Omega^2 + alpha_m) A_0) / D`,
/// `D = 1 - alpha_m + (1 - alpha_f) beta Omega^2`,
/// `U_1 = U_0 + V_0 + (1/2 - beta) A_0 + beta A_1`,
/// `V_1 = V_0 + (1 - gamma) A_0 + gamma A_1`.
fn spectral_radius(rho: f64, omega_h: f64) -> f64 {
    let c = AlphaCoefficients::new(rho);
    let w2 = omega_h * omega_h;
    let d = 1.0 - c.alpha_m + (1.0 - c.alpha_f) * c.beta * w2;
    let a1 = [
        -w2 / d,
        -(1.0 - c.alpha_f) * w2 / d,
        -((1.0 - c.alpha_f) * (0.5 - c.beta) * w2 + c.alpha_m) / d,
    ];
    let u1 = [
        1.0 + c.beta * a1[0],
        1.0 + c.beta * a1[1],
        0.5 - c.beta + c.beta * a1[2],
    ];
    let v1 = [
        c.gamma * a1[0],
        1.0 + c.gamma * a1[1],
        1.0 - c.gamma + c.gamma * a1[2],
    ];
    let m = nalgebra::Matrix3::new(
        u1[0], u1[1], u1[2], v1[0], v1[1], v1[2], a1[0], a1[1], a1[2],
    );
    m.complex_eigenvalues()
        .iter()
        .map(|l| l.norm())
        .fold(0.0, f64::max)
}

/// Energy as the chosen spectral radius says: with radius 1 (no numerical
/// damping) the undamped block keeps its energy `m u'^2 / 2 + k u^2 / 2` at
/// any step, even 1000 times the period over 2 pi (the trapezoidal rule
/// conserves the quadratic invariant of a linear system), to the
/// iterations' tolerance; with radius 0.8 or 0.5 its energy shrinks per
/// step by the square of the spectral radius of the amplification matrix
/// at omega h (computed from the matrix): almost 1 at a resolved step
/// (omega h = 0.2), much less at stiff ones (3 and 10), tending to the
/// chosen radius far beyond the resolution. The measured rate is the
/// geometric mean over steps 10 to 30, once the start's transient (the
/// other eigenvalues) has gone; the energy of a rotating and shrinking
/// amplitude swings within a step, which the 20-step mean keeps within 2 %.
/// (Far beyond the resolution the three eigenvalues meet at -rho, where a
/// rate over a window is no longer the radius; there the test checks the
/// matrix's radius itself.)
#[test]
fn energy_decays_as_the_spectral_radius_says() {
    let (omega, amplitude) = (2.0 * std::f64::consts::PI * 50.0, 1e-3);
    let energy = |s: &State| {
        let u = s.position_w[0].z - 0.5;
        0.5 * s.velocity_w[0].z.powi(2) + 0.5 * omega * omega * u * u
    };
    for (rho, omega_h) in [
        (1.0, 1000.0),
        (1.0, 10.0),
        (1.0, 0.2),
        (0.8, 10.0),
        (0.8, 3.0),
        (0.8, 0.2),
        (0.5, 10.0),
        (0.5, 3.0),
        (0.5, 0.2),
    ] {
        let h = omega_h / omega;
        let model = oscillator(omega, 0.0, amplitude);
        let times: Vec<f64> = (0..=30).map(|k| k as f64 * h).collect();
        let (states, _) = run(
            &model,
            &oscillator_options(rho, h, NewtonMethod::Full),
            &times,
        );
        let e: Vec<f64> = states.iter().map(energy).collect();
        let theory = spectral_radius(rho, omega_h).powi(2);
        let measured = (e[30] / e[10]).powf(1.0 / 20.0);
        println!("rho {rho}, omega h {omega_h}: energy ratio per step {measured:.6} (theory {theory:.6})");
        if rho == 1.0 {
            assert!((theory - 1.0).abs() < 1e-9, "{theory}");
            for (k, ek) in e.iter().enumerate() {
                assert!(
                    (ek - e[0]).abs() < 1e-8 * e[0],
                    "omega h {omega_h}, step {k}: energy {ek} vs {}",
                    e[0]
                );
            }
        } else {
            assert!(theory < 1.0, "{theory}");
            assert!(
                (measured - theory).abs() < 0.02 * theory,
                "rho {rho}, omega h {omega_h}: {measured} vs {theory}"
            );
        }
    }
    for rho in [0.5, 0.8, 1.0] {
        let far = spectral_radius(rho, 1e8);
        assert!(
            (far - rho).abs() < 1e-3,
            "radius {far} at omega h = 1e8 for {rho}"
        );
    }
}

/// The slow mechanism with a stiff spring-damper: a rod (1 kg, 0.5 m)
/// swinging about a pin at its top, released from 1 rad, with a bob of
/// 1 kg sliding on a prismatic joint along the rod's axis, 0.05 m beyond
/// its end, held there by a spring-damper of natural period 1e-4 s
/// (k = m (2 pi / 1e-4 s)^2 = 3.9e9 N/m, damping ratio 0.1).
fn stiff_pendulum(theta0: f64) -> (Model, f64) {
    let (m_rod, length, m_bob, gap) = (1.0, 0.5, 1.0, 0.05);
    let j_rod = m_rod * length * length / 12.0;
    let j_bob = 1e-4;
    let omega_spring = 2.0 * std::f64::consts::PI / 1e-4;
    let mut b = ModelBuilder::new();
    b.gravity(Vec3::new(0.0, 0.0, -G));
    let rot = Rot::from_axis_angle(&Vec3::y_axis(), -theta0);
    let along = rot * Vec3::new(0.0, 0.0, -1.0);
    let rod = b
        .add_body(Body::new("rod", m_rod, [j_rod, j_rod, 1e-4]).at(0.5 * length * along, rot))
        .unwrap();
    let bob = b
        .add_body(Body::new("bob", m_bob, [j_bob, j_bob, j_bob]).at((length + gap) * along, rot))
        .unwrap();
    let pin_axis = frame_from_z_axis(&Vec3::y());
    let rod_top = b
        .add_marker("rod_top", rod, Vec3::new(0.0, 0.0, 0.5 * length), pin_axis)
        .unwrap();
    let pin = b
        .add_marker("pin", b.ground(), Vec3::zeros(), pin_axis)
        .unwrap();
    let rod_end = b
        .add_marker(
            "rod_end",
            rod,
            Vec3::new(0.0, 0.0, -0.5 * length),
            Rot::identity(),
        )
        .unwrap();
    let on_bob = b
        .add_marker("on_bob", bob, Vec3::zeros(), Rot::identity())
        .unwrap();
    b.revolute("pin", rod_top, pin).unwrap();
    b.prismatic("slide", on_bob, rod_end).unwrap();
    b.add_force(
        "spring",
        ForceElement::SpringDamper {
            marker_i: on_bob,
            marker_j: rod_end,
            stiffness: m_bob * omega_spring * omega_spring,
            damping: 2.0 * 0.1 * m_bob * omega_spring,
            free_length: gap,
        },
    )
    .unwrap();
    // The rigid limit: a compound pendulum with the bob at length + gap.
    let arm = length + gap;
    let inertia = j_rod + m_rod * (0.5 * length).powi(2) + j_bob + m_bob * arm * arm;
    let moment = (m_rod * 0.5 * length + m_bob * arm) * G;
    let period = 4.0 * (inertia / moment).sqrt() * elliptic_k((0.5 * theta0).sin());
    (b.build().unwrap(), period)
}

/// The stiff spring-damper in the slow pendulum, integrated with error
/// control at rtol 1e-6, steps set by the swing: the period, from the zero
/// crossings of the rod's angle sampled every 5 ms (linear interpolation:
/// at the bottom the angle's second derivative vanishes, so its error is
/// O(theta''' dt^3), 1e-7 of the period), agrees with the rigid compound
/// pendulum's `4 sqrt(I_O / (M g l)) K(sin(theta0 / 2))` to 1e-5 (the
/// spring's static stretch, m g / k = 2.5e-9 m, changes I_O by 1e-8; the
/// rest is the integration error, about 3e-6). The mean step is more than
/// 10 times the largest stable explicit step of the spring, 2.8 / omega =
/// 4.5e-5 s (RK4's stability bound), although the error control first
/// resolves the spring's start from its free length. The energy balance
/// KE + PE - W_applied (the damper's work included) drifts by less than
/// 1e-4 of the swing's energy M g l (1 - cos theta0): the numerical damping
/// of a resolved motion is of high order in omega h.
#[test]
fn a_stiff_spring_damper_in_a_slow_pendulum_takes_the_pendulums_steps() {
    let theta0 = 1.0;
    let (model, period) = stiff_pendulum(theta0);
    let dt = 5e-3;
    let times: Vec<f64> = (0..=((1.1 * period / dt) as usize))
        .map(|k| k as f64 * dt)
        .collect();
    let mut state = State::initial(&model);
    let mut ws = Workspace::new(&model).unwrap();
    let mut angles = Vec::new();
    let opts = ForwardOptions {
        integrator: Integrator::generalized_alpha_adaptive(1e-6, 1e-4),
        ..Default::default()
    };
    let mut balance0 = None;
    let mut drift = 0.0f64;
    let report = simulate(&model, &mut state, &mut ws, &opts, &times, |sol, e| {
        let x = sol.state().position_w[0];
        angles.push((sol.state().time, x.x.atan2(-x.z)));
        let b = *balance0.get_or_insert(e.balance());
        drift = drift.max((e.balance() - b).abs());
        Ok(())
    })
    .unwrap();
    let measured = period_from_zero_crossings(&angles).expect("two zero crossings");
    let mean_step = times[times.len() - 1] / report.steps as f64;
    let explicit_limit = 2.8 / (2.0 * std::f64::consts::PI / 1e-4);
    let swing = (1.0 * 0.25 + 1.0 * 0.55) * G * (1.0 - theta0.cos());
    println!(
        "period {measured} s vs {period} s; {} steps (mean {mean_step:.2e} s, {:.0} explicit limits), {} rejected, {} iterations; balance drift {drift:.2e} J",
        report.steps,
        mean_step / explicit_limit,
        report.rejected,
        report.newton_iterations
    );
    assert!(
        (measured - period).abs() < 1e-5 * period,
        "period {measured} vs {period}"
    );
    assert!(mean_step > 10.0 * explicit_limit, "mean step {mean_step}");
    assert!(drift < 1e-4 * swing, "energy balance drift {drift} J");
}
