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

mod support;
use four_bar::*;
use multibody::analysis::{
    assemble, inverse_dynamics, inverse_dynamics_over_time, inverse_dynamics_step,
    project_velocities, simulate, AssemblyOptions, FnTimes, ForwardOptions, Integrator,
    InverseDynamicsOptions, InverseOverTimeOptions, RedundancyPolicy, Solution, Start,
};
use multibody::output::Frame;
use multibody::{MultibodyError, State, Workspace};
use std::f64::consts::TAU;
use support::{four_bar, start};

#[test]
fn non_redundant_four_bar_follows_freudenstein() {
    let sig = sigma();
    let m = build(Joints::Rrus);
    // An error here would mean the R-R-U-S four-bar is redundant.
    let (mut state, mut ws) = start(&m.model);
    let steps = 72;
    let dt = TAU / OMEGA / steps as f64;
    let mut rocker_range = (f64::MAX, f64::MIN);
    support::step_loop(&m.model, &mut state, &mut ws, steps, dt, |k, state, ws| {
        check_motion(&m, state, ws, k, sig);
        let th4 = freudenstein(THETA0 + OMEGA * state.time, sig).th4;
        rocker_range = (rocker_range.0.min(wrap(th4)), rocker_range.1.max(wrap(th4)));
        let sol = Solution::of(&m.model, state, ws).unwrap();
        for j in m.joints {
            assert!(sol.joint_reaction(j, Frame::World).unwrap().unique);
        }
        check_pin_forces(&m, &sol, k, sig, true);
    });
    // The rocker really rocks: the swing between the folded and extended
    // positions is acos(0.6) to acos(-1/3), 56 degrees (non-trivial motion).
    assert!(rocker_range.1 - rocker_range.0 > 0.9, "{rocker_range:?}");
}

#[test]
fn four_revolute_four_bar_is_redundant_by_three_equations() {
    let m = build(Joints::FourRevolutes);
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

/// The redundancy policy is set once, on the workspace: the error names that
/// setting, and once it is set, assembly, velocity projection, inverse
/// dynamics, the step and forward dynamics all follow it (none of them takes
/// a policy of its own to repeat), with the closed-form motion.
#[test]
fn one_policy_on_the_workspace_serves_every_analysis() {
    let sig = sigma();
    let m = build(Joints::FourRevolutes);
    let mut state = State::initial(&m.model);
    let mut ws = Workspace::new(&m.model).unwrap();
    let opts = AssemblyOptions::default();
    let err = assemble(&m.model, &mut state, &mut ws, &opts).expect_err("redundant");
    assert!(
        err.to_string().contains("Workspace::set_redundancy"),
        "the error must name the setting that works: {err}"
    );
    ws.set_redundancy(RedundancyPolicy::DropDependentRows);
    assert_eq!(ws.redundancy(), RedundancyPolicy::DropDependentRows);
    let mut state = State::initial(&m.model);
    let report = assemble(&m.model, &mut state, &mut ws, &opts).unwrap();
    assert_eq!(report.dropped.len(), 3);
    let id = InverseDynamicsOptions::default();
    project_velocities(&m.model, &mut state, &mut ws, &id).unwrap();
    let sol = inverse_dynamics(&m.model, &mut state, &mut ws, &id).unwrap();
    check_solution(&m, &sol, 0, sig);
    let dt = TAU / OMEGA / 72.0;
    let sol = inverse_dynamics_step(&m.model, &mut state, &mut ws, dt, &opts).unwrap();
    check_solution(&m, &sol, 1, sig);
    let times = [dt, 2.0 * dt, 3.0 * dt];
    let forward = ForwardOptions {
        integrator: Integrator::generalized_alpha(dt),
        ..Default::default()
    };
    let mut k = 1;
    simulate(&m.model, &mut state, &mut ws, &forward, &times, |sol, _| {
        check_solution(&m, sol, k, sig);
        k += 1;
        Ok(())
    })
    .unwrap();
    assert_eq!(k, 4);
}

#[test]
fn four_revolute_four_bar_with_dropped_rows_moves_exactly() {
    let sig = sigma();
    let m = build(Joints::FourRevolutes);
    let reference = build(Joints::Rrus);
    let mut state = State::initial(&m.model);
    let mut ws = Workspace::new(&m.model)
        .unwrap()
        .with_redundancy(RedundancyPolicy::DropDependentRows);
    let report = assemble(&m.model, &mut state, &mut ws, &AssemblyOptions::default()).unwrap();
    assert_eq!(report.dropped.len(), 3, "{:?}", report.dropped);
    // The workspace names the dependent equations as the report and the
    // errors do: the loop joints' out-of-plane rows (see the header).
    assert_eq!(ws.dependent_equations(&m.model).unwrap(), report.dropped);
    for eq in &report.dropped {
        assert!(JOINT_NAMES.contains(&eq.element.as_str()), "{eq}");
    }
    let id = InverseDynamicsOptions::default();
    project_velocities(&m.model, &mut state, &mut ws, &id).unwrap();
    inverse_dynamics(&m.model, &mut state, &mut ws, &id).unwrap();

    let steps = 72;
    let dt = TAU / OMEGA / steps as f64;
    let f_ref = MASS.iter().sum::<f64>() * (A * OMEGA * OMEGA + G);
    // The reference (a) over the turn first: its driver torque and joint
    // reactions at the start (k = 0) and after each step.
    let mut ref_state = State::initial(&reference.model);
    let mut ref_ws = Workspace::new(&reference.model).unwrap();
    let mut references = Vec::new();
    inverse_dynamics_over_time(
        &reference.model,
        &mut ref_state,
        &mut ref_ws,
        &InverseOverTimeOptions::default(),
        &FnTimes {
            count: steps + 1,
            time: |k| k as f64 * dt,
        },
        |s| {
            let ref_sol = s.solution();
            let ref_torque = ref_sol.driver_effort(reference.motor)?;
            let reactions = reference
                .joints
                .map(|rj| ref_sol.joint_reaction(rj, Frame::World).unwrap());
            references.push((ref_torque, reactions));
            Ok(())
        },
    )
    .unwrap();

    let check = |k: usize, state: &State, ws: &Workspace| {
        let torque = check_motion(&m, state, ws, k, sig);
        let sol = Solution::of(&m.model, state, ws).unwrap();
        let (ref_torque, ref_reactions) = &references[k];
        close("torque vs (a)", k, torque, *ref_torque, 1e-9 * f_ref * B);
        assert_eq!(ws.dependent_equations(&m.model).unwrap().len(), 3);
        for (j, r_ref) in m.joints.iter().zip(ref_reactions) {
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
            // Likewise the torques: about the plane's normal a revolute
            // carries none (determinate); about in-plane axes, one of many.
            assert_eq!(r.torque_unique, [false, false, true], "step {k}");
            close(
                "revolute torque about z",
                k,
                r.torque_on_i.z,
                0.0,
                1e-9 * f_ref * B,
            );
            let diff = (r.force_on_i.xy() - r_ref.force_on_i.xy()).norm();
            assert!(
                diff <= 1e-9 * f_ref,
                "step {k}: in-plane force of {}: {:?} vs {:?}",
                m.model.joint(*j).unwrap().name,
                r.force_on_i,
                r_ref.force_on_i
            );
        }
        // The determinate components against the hand Newton-Euler solution.
        check_pin_forces(&m, &sol, k, sig, false);
    };
    check(0, &state, &ws);
    let continued = InverseOverTimeOptions {
        start: Start::Step,
        ..Default::default()
    };
    let times = FnTimes {
        count: steps,
        time: |k| (k + 1) as f64 * dt,
    };
    inverse_dynamics_over_time(&m.model, &mut state, &mut ws, &continued, &times, |s| {
        assert!(s.assembly().max_residual_over_tolerance <= 1.0);
        let k = s.index() + 1;
        let (_, state, ws) = s.parts();
        check(k, state, ws);
        Ok(())
    })
    .unwrap();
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
    let m = build(Joints::FourRevolutes);
    let mut state = State::initial(&m.model);
    let mut ws = Workspace::new(&m.model)
        .unwrap()
        .with_redundancy(RedundancyPolicy::DropDependentRows);
    let steps = 36;
    let dt = std::f64::consts::PI / OMEGA / steps as f64;
    let times: Vec<f64> = (0..=steps).map(|k| k as f64 * dt).collect();
    let opts = ForwardOptions {
        integrator: Integrator::generalized_alpha(dt),
        ..Default::default()
    };
    let mut k = 0;
    let report = simulate(&m.model, &mut state, &mut ws, &opts, &times, |sol, _| {
        check_solution(&m, sol, k, sig);
        k += 1;
        Ok(())
    })
    .unwrap();
    assert_eq!(k, times.len());
    assert_eq!(ws.dependent_equations(&m.model).unwrap().len(), 3);
    println!("{report:?}");
}
