//! A planar crank-rocker four-bar built in 3-D, driven at constant crank
//! speed, against the closed-form (Freudenstein) position solution, the
//! closed-form angular velocities and accelerations and the driving torque
//! from the power balance on the closed-form motion.
//!
//! (a) Non-redundant joint set, counted: crank-ground revolute (5),
//!     rocker-ground revolute (5), coupler-crank universal (4; cross arms the
//!     crank's z and the coupler's in-plane normal, which blocks the coupler's
//!     spin about A-B), coupler-rocker ball (3): 17 equations on 18 coordinates,
//!     one degree of freedom, taken by the driver (1).
//! (b) Four revolutes with parallel axes: 20 + 1 rows on 18 coordinates and
//!     still one mobility, so 21 - 18 = 3 dependent rows. They are the
//!     out-of-plane ones: the z-coincidence and the two axis-parallelism rows
//!     of the 4 revolutes give 12 equations on the 3 x 3 out-of-plane
//!     coordinates (v_z, w_x, w_y) of the 3 links; the in-plane rows (8 + the
//!     driver on 9 coordinates) are independent. The out-of-plane and in-plane
//!     problems decouple exactly (diagonal inertias with z principal, planar
//!     configuration), so with the 3 rows dropped the motion, the driver torque
//!     and the in-plane reaction forces are still unique and must equal (a)'s.
//!
//! Tolerances: no discretisation enters (the states at the step times are
//! assembled to 1e-12 and velocities/accelerations are exact linear solves),
//! so we allow round-off: 1e-10 rad on angles, 1e-9 of w, w^2 and of the
//! natural torque/force scale.

use multibody::analysis::{
    assemble, inverse_dynamics, inverse_dynamics_step, project_velocities, simulate,
    AssemblyOptions, ForwardOptions, Integrator, InverseDynamicsOptions, RedundancyPolicy,
    Solution,
};
use multibody::output::Frame;
use multibody::{
    Body, BodyId, DrivenCoordinate, DriverId, JointId, JointKind, Model, ModelBuilder,
    MotionProfile, MultibodyError, Rot, State, Vec3, Workspace,
};
use std::f64::consts::{PI, TAU};

const A: f64 = 0.10; // crank O2-A
const B: f64 = 0.35; // coupler A-B
const C: f64 = 0.25; // rocker O4-B
const D: f64 = 0.30; // ground O2-O4 (along x)
const KAPPA: [f64; 3] = [0.3, 0.4, 0.6]; // centre of mass fraction along each link
const MASS: [f64; 3] = [0.5, 0.8, 0.6];
const INERTIA: [[f64; 3]; 3] = [
    [1.0e-4, 6.0e-4, 6.5e-4],
    [2.0e-4, 8.0e-3, 8.1e-3],
    [1.5e-4, 3.0e-3, 3.1e-3],
];
const OMEGA: f64 = 8.0;
const THETA0: f64 = 0.4;
const G: f64 = 9.81; // along -y, in the plane

fn e(a: f64) -> Vec3 {
    Vec3::new(a.cos(), a.sin(), 0.0)
}
fn e_perp(a: f64) -> Vec3 {
    Vec3::new(-a.sin(), a.cos(), 0.0)
}
fn wrap(a: f64) -> f64 {
    (a + PI).rem_euclid(TAU) - PI
}

/// Closed-form four-bar motion at crank angle th2 (constant speed OMEGA).
#[derive(Debug, Clone, Copy)]
struct FourBar {
    th3: f64,
    th4: f64,
    w3: f64,
    w4: f64,
    al3: f64,
    al4: f64,
}

/// Branch of the Freudenstein solution: +1 or -1, fixed by continuity.
fn freudenstein(th2: f64, sigma: f64) -> FourBar {
    // K1 cos th4 - K2 cos th2 + K3 = cos(th2 - th4), written
    // P cos th4 + Q sin th4 + R = 0 and solved with t = tan(th4 / 2).
    let k1 = D / A;
    let k2 = D / C;
    let k3 = (A * A - B * B + C * C + D * D) / (2.0 * A * C);
    let p = k1 - th2.cos();
    let q = -th2.sin();
    let r = k3 - k2 * th2.cos();
    let s = (p * p + q * q - r * r).sqrt();
    let th4 = 2.0 * (-q + sigma * s).atan2(r - p);
    let pa = A * e(th2);
    let pb = Vec3::new(D, 0.0, 0.0) + C * e(th4);
    let th3 = (pb.y - pa.y).atan2(pb.x - pa.x);
    // Velocity loop a w2 e2' + b w3 e3' = c w4 e4', dotted with e3 and e4.
    let w2 = OMEGA;
    let w4 = A * w2 * (th3 - th2).sin() / (C * (th3 - th4).sin());
    let w3 = A * w2 * (th4 - th2).sin() / (B * (th3 - th4).sin());
    // Acceleration loop (alpha2 = 0) dotted with e3 and e4.
    let al4 = (-A * w2 * w2 * (th2 - th3).cos() - B * w3 * w3 + C * w4 * w4 * (th4 - th3).cos())
        / (C * (th3 - th4).sin());
    let al3 = (A * w2 * w2 * (th2 - th4).cos() + B * w3 * w3 * (th3 - th4).cos() - C * w4 * w4)
        / (B * (th4 - th3).sin());
    FourBar {
        th3,
        th4,
        w3,
        w4,
        al3,
        al4,
    }
}

/// The branch with the coupler-rocker joint above the ground line at THETA0
/// (the open configuration).
fn sigma() -> f64 {
    let s = if freudenstein(THETA0, 1.0).th4.sin() > 0.0 {
        1.0
    } else {
        -1.0
    };
    assert!(freudenstein(THETA0, s).th4.sin() > 0.0);
    s
}

/// Driving torque from the power balance on the closed-form motion:
/// T w2 = sum (m v.a + J_z w alpha) - sum m g.v (gravity the only load).
fn closed_form_torque(th2: f64, f: &FourBar) -> f64 {
    let (va, aa) = (A * OMEGA * e_perp(th2), -A * OMEGA * OMEGA * e(th2));
    let (vb, ab) = (
        C * f.w4 * e_perp(f.th4),
        C * f.al4 * e_perp(f.th4) - C * f.w4 * f.w4 * e(f.th4),
    );
    // Points on a link's line: linear interpolation of the end kinematics.
    let v = [
        KAPPA[0] * va,
        (1.0 - KAPPA[1]) * va + KAPPA[1] * vb,
        KAPPA[2] * vb,
    ];
    let a = [
        KAPPA[0] * aa,
        (1.0 - KAPPA[1]) * aa + KAPPA[1] * ab,
        KAPPA[2] * ab,
    ];
    let w = [OMEGA, f.w3, f.w4];
    let al = [0.0, f.al3, f.al4];
    let g = Vec3::new(0.0, -G, 0.0);
    let mut p = 0.0;
    for k in 0..3 {
        p += MASS[k] * v[k].dot(&a[k]) + INERTIA[k][2] * w[k] * al[k] - MASS[k] * g.dot(&v[k]);
    }
    p / OMEGA
}

struct Mech {
    model: Model,
    links: [BodyId; 3],
    joints: [JointId; 4],
    motor: DriverId,
    /// coupler markers at A and B, rocker marker at B
    coupler_a: multibody::MarkerId,
    coupler_b: multibody::MarkerId,
    rocker_b: multibody::MarkerId,
}

const JOINT_NAMES: [&str; 4] = ["crank_pivot", "rocker_pivot", "coupler_A", "coupler_B"];

/// `all_revolute`: (b)'s four revolutes; otherwise (a)'s R-R-U-S set.
fn build(all_revolute: bool) -> Mech {
    let f = freudenstein(THETA0, sigma());
    let pa = A * e(THETA0);
    let o4 = Vec3::new(D, 0.0, 0.0);
    let angles = [THETA0, f.th3, f.th4];
    let starts = [Vec3::zeros(), pa, o4];
    let lengths = [A, B, C];
    let names = ["crank", "coupler", "rocker"];
    let mut b = ModelBuilder::new();
    b.gravity(Vec3::new(0.0, -G, 0.0));
    let mut links = [BodyId::GROUND; 3];
    for k in 0..3 {
        // Slightly rough poses, in and out of the plane; assembly pulls them
        // onto the loop (with (b)'s dependent rows still in the Newton steps).
        let kf = k as f64;
        let com = starts[k]
            + KAPPA[k] * lengths[k] * e(angles[k])
            + Vec3::new(1e-3, -1e-3, 2e-3 * (kf - 0.5));
        let rot = Rot::from_axis_angle(&Vec3::x_axis(), 0.01 * (kf + 1.0))
            * Rot::from_axis_angle(&Vec3::z_axis(), angles[k] + 0.004 * (kf - 1.0));
        links[k] = b
            .add_body(Body::new(names[k], MASS[k], INERTIA[k]).at(com, rot))
            .unwrap();
    }
    let id = Rot::identity();
    let x = |s: f64| Vec3::new(s, 0.0, 0.0);
    let g2 = b
        .add_marker("ground_O2", b.ground(), Vec3::zeros(), id)
        .unwrap();
    let g4 = b.add_marker("ground_O4", b.ground(), o4, id).unwrap();
    let crank_o = b
        .add_marker("crank_O", links[0], x(-KAPPA[0] * A), id)
        .unwrap();
    let crank_a = b
        .add_marker("crank_A", links[0], x((1.0 - KAPPA[0]) * A), id)
        .unwrap();
    let coupler_a = if all_revolute {
        b.add_marker("coupler_A", links[1], x(-KAPPA[1] * B), id)
            .unwrap()
    } else {
        b.add_axis_marker("coupler_A", links[1], x(-KAPPA[1] * B), Vec3::y())
            .unwrap()
    };
    let coupler_b = b
        .add_marker("coupler_B", links[1], x((1.0 - KAPPA[1]) * B), id)
        .unwrap();
    let rocker_o = b
        .add_marker("rocker_O", links[2], x(-KAPPA[2] * C), id)
        .unwrap();
    let rocker_b = b
        .add_marker("rocker_B", links[2], x((1.0 - KAPPA[2]) * C), id)
        .unwrap();
    let j0 = b.revolute(JOINT_NAMES[0], crank_o, g2).unwrap();
    let j1 = b.revolute(JOINT_NAMES[1], rocker_o, g4).unwrap();
    let (j2, j3) = if all_revolute {
        (
            b.revolute(JOINT_NAMES[2], coupler_a, crank_a).unwrap(),
            b.revolute(JOINT_NAMES[3], coupler_b, rocker_b).unwrap(),
        )
    } else {
        (
            b.add_joint(JOINT_NAMES[2], JointKind::Universal, coupler_a, crank_a)
                .unwrap(),
            b.ball(JOINT_NAMES[3], coupler_b, rocker_b).unwrap(),
        )
    };
    let motor = b
        .add_driver(
            "motor",
            j0,
            DrivenCoordinate::Rotation,
            MotionProfile::ConstantVelocity {
                initial: THETA0,
                rate: OMEGA,
            },
        )
        .unwrap();
    Mech {
        model: b.build().unwrap(),
        links,
        joints: [j0, j1, j2, j3],
        motor,
        coupler_a,
        coupler_b,
        rocker_b,
    }
}

fn drop_opts() -> AssemblyOptions {
    AssemblyOptions {
        redundancy: RedundancyPolicy::DropDependentRows,
        ..Default::default()
    }
}

fn close(what: &str, k: usize, got: f64, want: f64, tol: f64) {
    assert!(
        (got - want).abs() <= tol,
        "step {k}: {what}: got {got:.15e}, want {want:.15e} (|diff| {:.3e} > {tol:.1e})",
        (got - want).abs()
    );
}

/// Checks the solver's motion at step `k` against the closed form; returns the driver torque.
fn check_motion(m: &Mech, state: &State, ws: &Workspace, k: usize, sig: f64) -> f64 {
    check_solution(m, &Solution::of(&m.model, state, ws).unwrap(), k, sig)
}

/// [`check_motion`] of a solution.
fn check_solution(m: &Mech, sol: &Solution, k: usize, sig: f64) -> f64 {
    let state = sol.state();
    let th2 = THETA0 + OMEGA * state.time;
    let f = freudenstein(th2, sig);
    // My closed form closes the loop (|B - A| = b).
    let pa = A * e(th2);
    let pb = Vec3::new(D, 0.0, 0.0) + C * e(f.th4);
    close("closed form loop", k, (pb - pa).norm(), B, 1e-14);

    let ca = state.marker_point(&m.model, m.coupler_a).unwrap();
    let cb = state.marker_point(&m.model, m.coupler_b).unwrap();
    let rb = state.marker_point(&m.model, m.rocker_b).unwrap();
    let th3 = (cb.y - ca.y).atan2(cb.x - ca.x);
    let th4 = rb.y.atan2(rb.x - D);
    close("coupler angle", k, wrap(th3 - f.th3), 0.0, 1e-10);
    close("rocker angle", k, wrap(th4 - f.th4), 0.0, 1e-10);
    // The motion stays planar: all axes along z, all centres of mass at z = 0.
    for (n, &body) in m.links.iter().enumerate() {
        let q = state.rot_wb[body.index()];
        assert!(
            (q * Vec3::z() - Vec3::z()).norm() < 1e-11,
            "link {n} tilted"
        );
        assert!(
            state.position_w[body.index()].z.abs() < 1e-11,
            "link {n} off plane"
        );
    }
    let w = [OMEGA, f.w3, f.w4];
    let al = [0.0, f.al3, f.al4];
    for n in 0..3 {
        let body = m.links[n];
        let wv = state.angular_velocity_w(body).unwrap();
        let av = state.rot_wb[body.index()] * state.angular_acceleration_b[body.index()];
        close("w_z", k, wv.z, w[n], 1e-9 * OMEGA);
        close("|w_xy|", k, wv.xy().norm(), 0.0, 1e-9 * OMEGA);
        close("alpha_z", k, av.z, al[n], 1e-9 * OMEGA * OMEGA);
        close("|alpha_xy|", k, av.xy().norm(), 0.0, 1e-9 * OMEGA * OMEGA);
    }
    let torque = sol.driver_effort(m.motor).unwrap();
    let t_ref = MASS.iter().sum::<f64>() * (A * OMEGA * OMEGA + G) * B;
    close(
        "driver torque",
        k,
        torque,
        closed_form_torque(th2, &f),
        1e-9 * t_ref,
    );
    torque
}

#[test]
fn non_redundant_four_bar_follows_freudenstein() {
    let sig = sigma();
    let m = build(false);
    let mut state = State::initial(&m.model);
    let mut ws = Workspace::new(&m.model).unwrap();
    let report = assemble(&m.model, &mut state, &mut ws, &AssemblyOptions::default())
        .expect("the R-R-U-S four-bar is not redundant");
    assert!(report.dropped.is_empty() && ws.dependent_equations().is_empty());
    project_velocities(
        &m.model,
        &mut state,
        &mut ws,
        &InverseDynamicsOptions::default(),
    )
    .unwrap();
    inverse_dynamics(
        &m.model,
        &mut state,
        &mut ws,
        &InverseDynamicsOptions::default(),
    )
    .unwrap();
    let steps = 72;
    let dt = TAU / OMEGA / steps as f64;
    let mut rocker_range = (f64::MAX, f64::MIN);
    for k in 0..=steps {
        if k > 0 {
            inverse_dynamics_step(
                &m.model,
                &mut state,
                &mut ws,
                k as f64 * dt,
                &AssemblyOptions::default(),
            )
            .unwrap();
        }
        check_motion(&m, &state, &ws, k, sig);
        let th4 = freudenstein(THETA0 + OMEGA * state.time, sig).th4;
        rocker_range = (rocker_range.0.min(wrap(th4)), rocker_range.1.max(wrap(th4)));
        let sol = Solution::of(&m.model, &state, &ws).unwrap();
        for j in m.joints {
            assert!(sol.joint_reaction(j, Frame::World).unwrap().unique);
        }
    }
    // The rocker really rocks: the swing between the folded and extended
    // positions is acos(0.6) to acos(-1/3), 56 degrees (non-trivial motion).
    assert!(rocker_range.1 - rocker_range.0 > 0.9, "{rocker_range:?}");
}

#[test]
fn four_revolute_four_bar_is_redundant_by_three_equations() {
    let m = build(true);
    let mut state = State::initial(&m.model);
    let mut ws = Workspace::new(&m.model).unwrap();
    let err = assemble(&m.model, &mut state, &mut ws, &AssemblyOptions::default())
        .expect_err("four parallel revolutes are over-constrained");
    let text = err.to_string();
    match err {
        MultibodyError::RedundantConstraints { equations, .. } => {
            assert_eq!(equations.len(), 3, "{text}");
            for eq in &equations {
                assert!(
                    JOINT_NAMES.contains(&eq.element.as_str()),
                    "{} is not a loop joint: {text}",
                    eq.element
                );
                // The out-of-plane rows (see the header).
                assert!(
                    [
                        "revolute: origins coincide along world z",
                        "revolute: z_i perpendicular to x_j",
                        "revolute: z_i perpendicular to y_j",
                    ]
                    .contains(&eq.description),
                    "{eq}"
                );
                assert!(text.contains(&eq.element), "{text}");
            }
        }
        other => panic!("expected RedundantConstraints, got {other:?}"),
    }
}

#[test]
fn four_revolute_four_bar_with_dropped_rows_moves_exactly() {
    let sig = sigma();
    let m = build(true);
    let reference = build(false);
    let mut state = State::initial(&m.model);
    let mut ws = Workspace::new(&m.model).unwrap();
    let report = assemble(&m.model, &mut state, &mut ws, &drop_opts()).unwrap();
    assert_eq!(report.dropped.len(), 3, "{:?}", report.dropped);
    assert_eq!(ws.dependent_equations().len(), 3);
    for eq in &report.dropped {
        assert!(JOINT_NAMES.contains(&eq.element.as_str()), "{eq}");
    }
    let drop = InverseDynamicsOptions {
        redundancy: RedundancyPolicy::DropDependentRows,
    };
    project_velocities(&m.model, &mut state, &mut ws, &drop).unwrap();
    inverse_dynamics(&m.model, &mut state, &mut ws, &drop).unwrap();

    let mut ref_state = State::initial(&reference.model);
    let mut ref_ws = Workspace::new(&reference.model).unwrap();
    assemble(
        &reference.model,
        &mut ref_state,
        &mut ref_ws,
        &AssemblyOptions::default(),
    )
    .unwrap();
    project_velocities(
        &reference.model,
        &mut ref_state,
        &mut ref_ws,
        &InverseDynamicsOptions::default(),
    )
    .unwrap();
    inverse_dynamics(
        &reference.model,
        &mut ref_state,
        &mut ref_ws,
        &InverseDynamicsOptions::default(),
    )
    .unwrap();

    let steps = 72;
    let dt = TAU / OMEGA / steps as f64;
    let f_ref = MASS.iter().sum::<f64>() * (A * OMEGA * OMEGA + G);
    for k in 0..=steps {
        if k > 0 {
            let t = k as f64 * dt;
            let sol =
                inverse_dynamics_step(&m.model, &mut state, &mut ws, t, &drop_opts()).unwrap();
            assert!(sol.assembly().unwrap().max_residual <= 1.0);
            inverse_dynamics_step(
                &reference.model,
                &mut ref_state,
                &mut ref_ws,
                t,
                &AssemblyOptions::default(),
            )
            .unwrap();
        }
        let torque = check_motion(&m, &state, &ws, k, sig);
        let sol = Solution::of(&m.model, &state, &ws).unwrap();
        let ref_sol = Solution::of(&reference.model, &ref_state, &ref_ws).unwrap();
        let ref_torque = ref_sol.driver_effort(reference.motor).unwrap();
        close("torque vs (a)", k, torque, ref_torque, 1e-9 * f_ref * B);
        assert_eq!(ws.dependent_equations().len(), 3);
        for (j, rj) in m.joints.iter().zip(reference.joints) {
            let r = sol.joint_reaction(*j, Frame::World).unwrap();
            assert!(!r.unique, "joint reactions must say they are not unique");
            // In-plane forces are determinate (see the header), and say so;
            // the out-of-plane force is one of many.
            assert!(
                r.force_unique[0] && r.force_unique[1],
                "{:?}",
                r.force_unique
            );
            assert!(!r.force_unique[2], "{:?}", r.force_unique);
            let r_ref = ref_sol.joint_reaction(rj, Frame::World).unwrap();
            let diff = (r.force_on_i.xy() - r_ref.force_on_i.xy()).norm();
            assert!(
                diff <= 1e-9 * f_ref,
                "step {k}: in-plane force of {}: {:?} vs {:?}",
                m.model.joint(*j).unwrap().name,
                r.force_on_i,
                r_ref.force_on_i
            );
        }
    }
}

/// The redundant four-bar (four revolutes, three dependent equations
/// dropped) driven through implicit forward dynamics: at every output of a
/// half turn, at steps of 5 degrees of the crank, the positions, angular
/// velocities and accelerations follow Freudenstein's closed form and the
/// driver torque the power balance, to the tolerances of the
/// inverse-dynamics tests (the motion is prescribed, so the integrator's
/// dynamics must not show: positions meet the constraints to the
/// iterations' tolerance, and the outputs' velocities and accelerations
/// are solved at them).
#[test]
fn redundant_four_bar_driven_through_implicit_forward_dynamics() {
    let sig = sigma();
    let m = build(true);
    let mut state = State::initial(&m.model);
    let mut ws = Workspace::new(&m.model).unwrap();
    let steps = 36;
    let dt = PI / OMEGA / steps as f64;
    let times: Vec<f64> = (0..=steps).map(|k| k as f64 * dt).collect();
    let opts = ForwardOptions {
        integrator: Integrator::generalized_alpha(dt),
        redundancy: RedundancyPolicy::DropDependentRows,
        ..Default::default()
    };
    let mut k = 0;
    let report = simulate(&m.model, &mut state, &mut ws, &opts, &times, |sol, _| {
        check_solution(&m, sol, k, sig);
        k += 1;
    })
    .unwrap();
    assert_eq!(k, times.len());
    assert_eq!(ws.dependent_equations().len(), 3);
    println!("{report:?}");
}
