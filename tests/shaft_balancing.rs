//! Balancing the expander's shaft with counterweights: what they do to the
//! joints, the closed-form balancing condition, and the optimiser finding it.
//!
//! Derivation (docs/design-studies.md, "Optimisation", at more length).
//!
//! 1. What a counterweight changes. The shaft's motion is prescribed
//!    (phi = omega t), and the plate, rods and pistons alone fix the plate
//!    bearing, gear, ball and cylinder reactions: their 61 equations (66
//!    Newton-Euler equations less the 5 rod spins, 0 = 0) in the 61 unknowns
//!    of those joints do not contain the shaft's mass. A counterweight of
//!    mass m fixed to the shaft at r_b = (-r sin beta, r cos beta, z) (shaft
//!    frame Rz(phi), beta from the plate's high side) changes only the shaft's
//!    own equations, so the shaft bearing (ON the shaft BY the ground, at O)
//!    takes its d'Alembert load and nothing else changes:
//!
//!    ```text
//!    dF = m (a - g_vec) = m (-omega^2 r e(phi + beta + 90 deg) + g e_z),
//!    dM = r_w x dF = m r (g + omega^2 z) e(phi + beta),
//!    ```
//!
//!    e(a) = (cos a, sin a, 0); a small body with principal axes along the
//!    shaft's adds omega x (J omega) = 0. In complex form (M_x + i M_y) the
//!    counterweights add H e^{i phi}, H = sum_k m_k r_k (g + omega^2 z_k) e^{i beta_k}.
//!
//! 2. The unbalance. Without steam at constant speed the shaft bearing's
//!    moment of the machine is c_1 e^{i phi}: the plate nutates (W = Rz(phi)
//!    Rx(alpha) Rz(-phi)), so in the shaft's frame every body's motion repeats
//!    at every angle and, the pistons being equally spaced and moving
//!    harmonically, the harmonics 1 -+ 5 j of the rotating load cancel (checked
//!    below to 1e-10). To leading order in d / l_pr (rods as point masses on
//!    the cylinder radius, moving up and down with the plate balls), c_1 is
//!    the machine's rate of angular momentum about O:
//!
//!    ```text
//!    c_1 ~ -omega^2 sin(alpha) [J_z - (J_z - J_x) cos(alpha)
//!                               + (m_p + m_r) y_cyl R N / 2],
//!    ```
//!
//!    the plate's part from H_W = omega (J_x e_z + ((J_z - J_x) cos(alpha) - J_z) n),
//!    dn/dt = omega e_z x n, and the pistons' and rods' from sum r x m a with
//!    z_i = R sin(alpha) sin(theta_i - phi) + h. This is 0.8 % above the exact
//!    c_1 (the rods' own rotation and lateral motion, and the lateral piston
//!    forces at height ~ l_pr, make the rest); the exact c_1 is the reference
//!    Newton-Euler solution's (tests/support/newton_euler.rs).
//!
//! 3. Balancing condition: H = -c_1. For one counterweight at (r, z):
//!    m = |c_1| / (r (g + omega^2 z)), beta = arg(-c_1) (0: on the high side,
//!    above O). Since the whole moment is the first harmonic, its peak over
//!    the revolution is |c_1 + H| at every angle: the smallest peak is zero,
//!    reached exactly at the balancing condition.

#[path = "support/newton_euler.rs"]
mod newton_euler;
// The library's test helpers, shared by path rather than copied.
#[path = "../crates/multibody/tests/support/mod.rs"]
mod support;

use expander::params::Counterweight;
use expander::study::gradient::{CentralDifferences, ExactSensitivities, GradientSource};
use expander::study::harmonic::FirstHarmonic;
use expander::study::optimize::{
    optimize, Limit, Method, Outcome, Problem, Relation, Settings, Term, Variable,
};
use expander::{run_revolution, ExpanderParams};
use multibody::Vec3;
use std::f64::consts::TAU;

const G: f64 = 9.81;

fn case(rpm: f64, fill: Option<f64>, steps: usize) -> ExpanderParams {
    let mut p = ExpanderParams::default();
    p.operation.speed_rpm = rpm;
    p.operation.filling_deg = fill;
    p.operation.steps_per_revolution = steps;
    p
}

fn omega(p: &ExpanderParams) -> f64 {
    p.operation.speed_rpm * TAU / 60.0
}

/// c_1 of the reference Newton-Euler solution, from `n` angles [N m].
fn reference_harmonic(omega: f64, n: usize) -> [f64; 2] {
    let reference = newton_euler::Params::default();
    let mut h = FirstHarmonic::default();
    for k in 0..n {
        let phi = TAU * k as f64 / n as f64;
        let m = newton_euler::reactions(&reference, phi, omega, [0.0; 5]).shaft_bearing_moment_nm;
        h.add(phi, Vec3::new(m[0], m[1], m[2]));
    }
    h.amplitude()
}

/// The single counterweight at (r, z) that cancels c_1 (item 3): (m, beta [deg]).
fn balancing_counterweight(c1: [f64; 2], r: f64, z: f64, omega: f64) -> (f64, f64) {
    let mass = c1[0].hypot(c1[1]) / (r * (G + omega * omega * z));
    (mass, (-c1[1]).atan2(-c1[0]).to_degrees())
}

/// Item 1 at every step, with steam and without: with two counterweights
/// (one a small body), every joint but the shaft bearing, and the brake
/// torque, are unchanged, and the shaft bearing changes by the
/// counterweights' d'Alembert force and moment. Tolerance: both runs solve
/// the same equations to the assembly tolerance (1e-12 relative); 1e-9 of
/// the largest load of the case leaves room for the conditioning.
#[test]
fn counterweights_load_only_the_shaft_bearing_with_their_dalembert_force() {
    for (rpm, fill) in [(6000.0, None), (2000.0, Some(45.0))] {
        let base = case(rpm, fill, 48);
        let mut with = base.clone();
        with.bodies.counterweights = vec![
            Counterweight::point(0.4, 0.05, 0.11, 15.0),
            Counterweight {
                inertia_kgm2: [2e-4, 2e-4, 3e-4],
                ..Counterweight::point(0.25, 0.03, -0.08, 200.0)
            },
        ];
        let a = run_revolution(&base, |_, _| {}).unwrap();
        let b = run_revolution(&with, |_, _| {}).unwrap();
        let w = omega(&base);
        let scale = a
            .steps
            .iter()
            .chain(&b.steps)
            .flat_map(|s| s.joints.iter())
            .map(|j| j.force_on_i_w_n.norm().max(j.torque_on_i_w_nm.norm()))
            .fold(1.0, f64::max);
        let tol = 1e-9 * scale;
        for (sa, sb) in a.steps.iter().zip(&b.steps) {
            let at = format!("{rpm} rpm, phi = {:.1} deg", sa.phi_rad.to_degrees());
            for (j, name) in a.joint_names.iter().enumerate().skip(1) {
                let (ja, jb) = (&sa.joints[j], &sb.joints[j]);
                support::close3(
                    format!("{name} force, {at}"),
                    jb.force_on_i_w_n,
                    ja.force_on_i_w_n,
                    tol,
                );
                support::close3(
                    format!("{name} moment, {at}"),
                    jb.torque_on_i_w_nm,
                    ja.torque_on_i_w_nm,
                    tol,
                );
            }
            support::close(
                format!("brake, {at}"),
                sb.brake_torque_nm,
                sa.brake_torque_nm,
                tol,
            );
            let rot = nalgebra::Rotation3::from_axis_angle(&Vec3::z_axis(), sa.phi_rad);
            let (mut df, mut dm) = (Vec3::zeros(), Vec3::zeros());
            for c in &with.bodies.counterweights {
                let r_w = rot * Vec3::from(c.position_b());
                let f =
                    c.mass_kg * (-w * w * Vec3::new(r_w.x, r_w.y, 0.0) + Vec3::new(0.0, 0.0, G));
                df += f;
                dm += r_w.cross(&f);
            }
            let (ba, bb) = (sa.shaft_bearing(), sb.shaft_bearing());
            support::close3(
                format!("shaft bearing force, {at}"),
                bb.force_on_i_w_n - ba.force_on_i_w_n,
                df,
                tol,
            );
            support::close3(
                format!("shaft bearing moment, {at}"),
                bb.torque_on_i_w_nm - ba.torque_on_i_w_nm,
                dm,
                tol,
            );
        }
    }
}

/// Item 2: the model's shaft bearing moment at 6000 rpm without steam is a
/// pure first harmonic (its magnitude constant to 1e-10 of itself, the solver's
/// round-off), c_1
/// agrees with the reference solution's (1e-9, the two solvers' agreement,
/// tests/expander_reference.rs), and the leading-order closed form is within
/// 1 % of it, on the same side (it keeps the rods' translation only).
#[test]
fn the_unbalance_is_a_first_harmonic_as_the_reference_and_the_closed_form_say() {
    let p = case(6000.0, None, 72);
    let rev = run_revolution(&p, |_, _| {}).unwrap();
    let w = omega(&p);
    let mut h = FirstHarmonic::default();
    for s in &rev.steps {
        h.add(s.phi_rad, s.shaft_bearing().torque_on_i_w_nm);
    }
    let c1 = h.amplitude();
    let size = h.magnitude();
    for s in &rev.steps {
        let m = s.shaft_bearing().torque_on_i_w_nm;
        support::close(
            format!("|M| at {:.0} deg", s.phi_rad.to_degrees()),
            m.norm(),
            size,
            1e-10 * size,
        );
    }
    let reference = reference_harmonic(w, 72);
    support::close("c_1 x", c1[0], reference[0], 1e-9 * size);
    support::close("c_1 y", c1[1], reference[1], 1e-9 * size);
    let (a, r) = (20f64.to_radians(), 0.0585);
    let (jx, jz) = (3e-3, 6e-3);
    let y_cyl = r * (1.0 + a.cos()) / 2.0;
    let leading = -w * w * a.sin() * (jz - (jz - jx) * a.cos() + (0.408 + 0.465) * y_cyl * r * 2.5);
    assert!(
        c1[1].abs() < 1e-9 * size,
        "c_1 lies along -x at phi = 0: {c1:?}"
    );
    assert!(
        leading < c1[0] && c1[0] < 0.99 * leading,
        "{leading} against {c1:?}"
    );
}

fn one_counterweight_problem(rpm: f64, r: f64, z: f64) -> Problem {
    let mut base = case(rpm, None, 36);
    base.bodies.counterweights = vec![Counterweight::point(0.0, r, z, 0.0)];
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

/// The optimum of `problem` by `method`, with the gradients of `source`.
fn optimum_by(problem: &Problem, source: &dyn GradientSource, method: Method) -> Outcome {
    let settings = Settings {
        method,
        ..Settings::default()
    };
    optimize(problem, source, &settings, &|| {}, &mut |_| {}).unwrap()
}

/// The optimum of `problem` by the default method (the trust region).
fn optimum(problem: &Problem, source: &dyn GradientSource) -> Outcome {
    optimum_by(problem, source, Method::default())
}

/// Iterations of an outcome (the history's first row is the start).
fn iterations(out: &Outcome) -> usize {
    out.history.len() - 1
}

/// The trust region with exact gradients runs one differentiated
/// revolution per iteration and one at the start (whose records give every
/// figure too).
fn assert_one_revolution_per_iteration(out: &Outcome) {
    assert!(
        out.revolutions <= iterations(out) + 1,
        "{} revolutions in {} iterations",
        out.revolutions,
        iterations(out)
    );
}

/// The exact gradients agree with central differences of whole
/// revolutions at a point inside the bounds (m = 0.3 kg, 10 deg), for the
/// figures the balancing problems use. The differences' error is
/// O(h^2 f^(3)) with h = 1e-5 of the range, plus 1e-13 of the figure over
/// h: below 1e-6 of the largest slope of each figure.
#[test]
fn exact_gradients_agree_with_central_differences() {
    let problem = one_counterweight_problem(6000.0, 0.05, 0.1);
    let (paths, bounds) = problem.paths_and_bounds();
    let design = problem.design(&paths, &bounds);
    let x = [0.3, 10.0];
    let exact = ExactSensitivities
        .evaluate(&design, &x, true, &|| {})
        .unwrap();
    let differences = CentralDifferences::default()
        .evaluate(&design, &x, true, &|| {})
        .unwrap();
    // Both run the same revolution at x (the same figures, NaN included).
    let same = |a: &[expander::study::merit::Figure], b: &[expander::study::merit::Figure]| {
        a.len() == b.len()
            && a.iter()
                .zip(b)
                .all(|(f, g)| f.name == g.name && f.value.to_bits() == g.value.to_bits())
    };
    assert!(same(&exact.figures, &differences.figures));
    for name in [
        "shaft_bearing_moment_peak_nm",
        "shaft_bearing_moment_h1_nm",
        "shaft_bearing_force_peak_n",
        "total_mass_kg",
    ] {
        let k = exact.figures.iter().position(|f| f.name == name).unwrap();
        let (e, d) = (
            &exact.gradient.as_ref().unwrap()[k],
            &differences.gradient.as_ref().unwrap()[k],
        );
        let scale = d.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        for (j, (a, b)) in e.iter().zip(d).enumerate() {
            assert!(
                (a - b).abs() <= 1e-6 * scale,
                "{name} by {}: exact {a}, differences {b}",
                paths[j]
            );
        }
    }
}

/// Asserts the optimum's counterweight (mass [kg], angle [deg]): its mass
/// `mass` to `mass_tol`, its angle `beta` [deg] to 1e-6 rad.
fn assert_counterweight(out: &Outcome, mass: f64, mass_tol: f64, beta: f64) {
    support::close("mass [kg]", out.x[0], mass, mass_tol);
    support::close(
        "angle [rad]",
        out.x[1].to_radians(),
        beta.to_radians(),
        1e-6,
    );
}

/// The counterweight the optimiser finds (both methods, exact gradients and
/// central differences) for the smallest peak shaft-bearing moment at
/// 6000 rpm without steam is item 3's. The peak is |c_1 + H|,
/// H = m r (g + omega^2 z) e^{i beta}, so at the optimum |dm| / m* and
/// |d beta| [rad] are each at most peak / |c_1| (to first order). L-BFGS
/// stops when the scaled objective changes by less than 1e-14 or its
/// gradient is below 1e-8 per half range, the trust region when its step
/// is below 1e-12 of the ranges; 1e-6 on both leaves room for the central
/// differences' noise (1e-13 of the figure over a step of 2e-5). The
/// trust region's model of the peak is |v_k + J_k dx| at every step: H is
/// linear in m at beta = 0, so the first step lands on the tip to
/// round-off, and at most 3 iterations are allowed.
#[test]
fn optimiser_finds_the_closed_form_counterweight() {
    let (r, z) = (0.05, 0.1);
    let problem = one_counterweight_problem(6000.0, r, z);
    let w = omega(&problem.base);
    let c1 = reference_harmonic(w, 36);
    let (mass, beta) = balancing_counterweight(c1, r, z, w);
    let size = c1[0].hypot(c1[1]);
    let differences = CentralDifferences::default();
    let sources: [&dyn GradientSource; 2] = [&ExactSensitivities, &differences];
    for method in [Method::TrustRegion, Method::Lbfgs] {
        let mut revolutions = Vec::new();
        for source in sources {
            let out = optimum_by(&problem, source, method);
            let what = format!("{method:?}, {}", source.describe());
            assert!(
                out.objective < 1e-6 * size,
                "{what}: peak {} of {size}",
                out.objective
            );
            assert_counterweight(&out, mass, 1e-6 * mass, beta);
            assert!(out.unmet.is_empty() && out.history.len() >= 2, "{what}");
            // the peak is the first harmonic: both figures agree at the optimum
            let h1 = out
                .figures
                .iter()
                .find(|f| f.name == "shaft_bearing_moment_h1_nm")
                .unwrap();
            assert!((h1.value - out.objective).abs() < 1e-9 * size, "{what}");
            revolutions.push(out.revolutions);
            if method == Method::TrustRegion {
                // the cone's tip in one linearised step, then round-off
                assert!(
                    iterations(&out) <= 3,
                    "{what}: {} iterations",
                    iterations(&out)
                );
            }
            if method == Method::TrustRegion && revolutions.len() == 1 {
                assert_one_revolution_per_iteration(&out);
            }
        }
        if method == Method::TrustRegion {
            assert!(
                revolutions[0] <= revolutions[1],
                "exact {} against differences {} revolutions",
                revolutions[0],
                revolutions[1]
            );
        }
    }
}

/// With a limit on the total mass below the balancing counterweight's, the
/// optimum puts the whole allowance into the counterweight on the balancing
/// angle: the peak is |c_1| - m r (g + omega^2 z), decreasing in m, so the
/// limit is active (within the feasibility tolerance, 1e-6 of the limit) and
/// the angle is item 3's (to 1e-6 rad, as above).
#[test]
fn mass_limit_is_active_at_the_optimum() {
    let (r, z) = (0.05, 0.1);
    let mut problem = one_counterweight_problem(6000.0, r, z);
    let machine = problem.base.total_mass_kg();
    let allowance = 0.3;
    problem.limits.push(Limit {
        figure: "total_mass_kg".into(),
        relation: Relation::AtMost,
        value: machine + allowance,
    });
    let w = omega(&problem.base);
    let (mass, beta) = balancing_counterweight(reference_harmonic(w, 36), r, z, w);
    assert!(mass > allowance);
    // the peak and its square (which L-BFGS needs, its passes then never
    // sitting on the cone's tip)
    for objective in [
        "shaft_bearing_moment_peak_nm",
        "shaft_bearing_moment_peak_nm^2",
    ] {
        problem.objective = vec![Term::parse(objective, 1.0)];
        let methods: &[Method] = if objective.ends_with("^2") {
            &[Method::TrustRegion, Method::Lbfgs]
        } else {
            &[Method::TrustRegion]
        };
        for &method in methods {
            let out = optimum_by(&problem, &ExactSensitivities, method);
            assert!(
                out.unmet.is_empty(),
                "{objective} {method:?}: {:?}",
                out.unmet
            );
            let total = out.params.total_mass_kg();
            assert!(
                total <= (machine + allowance) * (1.0 + 1e-6),
                "{objective} {method:?}: {total} kg"
            );
            assert_counterweight(&out, allowance, 1e-6 * (machine + allowance), beta);
            if method == Method::TrustRegion {
                assert_one_revolution_per_iteration(&out);
            }
        }
    }
}

/// The peak shaft-bearing moment |M| [N m] and force |F| [N] over the
/// revolution of `p`, straight from the step records.
fn bearing_peaks(p: &ExpanderParams) -> (f64, f64) {
    let rev = run_revolution(p, |_, _| {}).unwrap();
    rev.steps.iter().fold((0.0, 0.0), |(m, f), s| {
        let b = s.shaft_bearing();
        (
            m.max(b.torque_on_i_w_nm.norm()),
            f.max(b.force_on_i_w_n.norm()),
        )
    })
}

/// With steam (6000 rpm, 45 deg filling) the moment is no first harmonic
/// and has no closed-form balance: the optimum is checked against a
/// brute-force grid of the peaks over the two variables (0.1 kg by 10 deg,
/// 399 revolutions). The optimiser's point must be no worse than the best
/// grid point (its tolerance the figures' round-off, 1e-9) and lie within
/// one grid cell of it; with a limit on the peak force (half way between the
/// start's and the unconstrained optimum's, so that it binds), no worse
/// than the best feasible grid point and within the limit (1e-6, the
/// feasibility tolerance). The default needs no more revolutions than
/// differences, and one per iteration.
#[test]
fn steam_optimum_is_no_worse_than_a_grid_and_meets_its_limit() {
    let mut problem = one_counterweight_problem(6000.0, 0.05, 0.1);
    problem.base.operation.filling_deg = Some(45.0);
    let masses: Vec<f64> = (0..=20).map(|k| 0.1 * k as f64).collect();
    let angles: Vec<f64> = (0..=18).map(|k| -90.0 + 10.0 * k as f64).collect();
    let mut grid = Vec::new();
    for &m in &masses {
        for &a in &angles {
            let p = problem
                .base
                .with_all(&[
                    ("bodies.counterweights[0].mass_kg", m),
                    ("bodies.counterweights[0].angle_deg", a),
                ])
                .unwrap();
            let (moment, force) = bearing_peaks(&p);
            grid.push((m, a, moment, force));
        }
    }
    let best = |feasible: &dyn Fn(f64) -> bool| {
        grid.iter()
            .filter(|g| feasible(g.3))
            .fold((0.0, 0.0, f64::INFINITY, 0.0), |b, g| {
                if g.2 < b.2 {
                    *g
                } else {
                    b
                }
            })
    };
    let check = |problem: &Problem, limit: f64| -> Outcome {
        let exact = optimum(problem, &ExactSensitivities);
        let differences = optimum(problem, &CentralDifferences::default());
        assert!(exact.unmet.is_empty(), "{:?}", exact.unmet);
        let (moment, force) = bearing_peaks(&exact.params);
        assert!((moment - exact.objective).abs() <= 1e-12 * moment);
        assert!(
            force <= limit * (1.0 + 1e-6),
            "peak force {force} N above {limit}"
        );
        let (m, a, grid_moment, _) = best(&|f| f <= limit);
        assert!(
            exact.objective <= grid_moment * (1.0 + 1e-9),
            "optimum {} N m at {:?} above the grid's {grid_moment} at ({m}, {a})",
            exact.objective,
            exact.x
        );
        assert!(
            (exact.x[0] - m).abs() <= 0.1 && (exact.x[1] - a).abs() <= 10.0,
            "optimum at {:?}, the grid's at ({m}, {a})",
            exact.x
        );
        assert_one_revolution_per_iteration(&exact);
        assert!(
            exact.revolutions <= differences.revolutions,
            "exact {} against differences {} revolutions",
            exact.revolutions,
            differences.revolutions
        );
        support::close(
            "the two gradients' optima [N m]",
            differences.objective,
            exact.objective,
            1e-6 * exact.objective,
        );
        exact
    };
    let free = check(&problem, f64::INFINITY);
    let (_, start_force) = bearing_peaks(&problem.base);
    let (_, free_force) = bearing_peaks(&free.params);
    assert!(free_force > start_force, "{free_force} {start_force}");
    let limit = 0.5 * (start_force + free_force);
    problem.limits.push(Limit {
        figure: "shaft_bearing_force_peak_n".into(),
        relation: Relation::AtMost,
        value: limit,
    });
    let limited = check(&problem, limit);
    assert!(limited.objective > free.objective);
}
