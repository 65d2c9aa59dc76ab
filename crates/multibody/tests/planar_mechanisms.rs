//! Planar mechanisms built in 3-D from planar joints (each link to one
//! reference plane, 3 equations) and in-line pins along the plane's normal
//! (2 equations): no equation is redundant, so assembly under the default
//! `RedundancyPolicy::Error` succeeds and every reaction is unique.
//!
//! * Four-bar (`support/four_bar.rs`): 3 planar joints and 4 pins, 9 + 8 = 17
//!   equations and the driver on 18 coordinates. Against Freudenstein's
//!   position solution, the closed-form velocities and accelerations, the
//!   driving torque from the power balance, and every pin force from the
//!   planar Newton-Euler analysis of the three links (9 equations, 9
//!   unknowns, solved by hand). The planar joints carry nothing: the loads
//!   are in the plane and the links' z axes are principal, so no
//!   out-of-plane force or moment arises. The same four-bar of four
//!   revolutes (3 dependent equations dropped) moves the same way and has the
//!   same determinate (in-plane) pin forces.
//! * Slider-crank (`support/planar_slider_crank.rs`): 3 planar joints, 3
//!   pins, the slider's wrist point held on the slide's line by an in-plane
//!   primitive (normal: world y) and its turning stopped by a perpendicular
//!   primitive (its y axis perpendicular to world x): 9 + 6 + 1 + 1 = 17
//!   equations and the driver. Against the textbook kinematics
//!   `x = r cos th + sqrt(l^2 - r^2 sin^2 th)` and its derivatives, and the
//!   hand planar Newton-Euler: pin forces, side force (the in-plane
//!   primitive's), the slide's moment (the perpendicular's), the driving
//!   torque.
//!
//! Coordinates: a link's planar "rotation" is its angle in the plane,
//! unwrapped over 2.5 crank turns (5 pi); its "x", "y" its centre of mass
//! (the planar marker is there); the slide's "x" the wrist's position.
//!
//! Tolerances: the states at the step times are assembled to 1e-12 and the
//! velocities and accelerations are exact linear solves, so we allow
//! round-off: 1e-10 on positions and angles, 1e-9 of the natural scale of
//! rates, forces and torques.

mod support;
use four_bar::{build, check_motion, check_pin_forces, freudenstein, sigma, Joints};
use multibody::analysis::{RedundancyPolicy, Solution};
use multibody::output::{Frame, JointReaction};
use multibody::{
    Body, BodyId, DrivenCoordinate, DriverId, JointId, Model, ModelBuilder, MotionProfile, Rot,
    State, Vec3, Workspace,
};
use planar_slider_crank as sc;
use std::f64::consts::{FRAC_PI_2, PI, TAU};
use support::solved_start_with;
use support::{close, close3};
use support::{four_bar, planar_slider_crank};

fn wrap(a: f64) -> f64 {
    (a + PI).rem_euclid(TAU) - PI
}

/// The start solved under `policy`; under the default one, nothing dropped.
fn start(model: &Model, policy: RedundancyPolicy) -> (State, Workspace) {
    let (state, ws) = solved_start_with(model, policy);
    if policy == RedundancyPolicy::Error {
        assert!(ws.dependent_equations(model).unwrap().is_empty());
    }
    (state, ws)
}

fn assert_all_unique(r: &JointReaction, what: &str) {
    assert!(
        r.unique && r.force_unique == [true; 3] && r.torque_unique == [true; 3],
        "{what}: {:?} {:?}",
        r.force_unique,
        r.torque_unique
    );
}

/// Steps of 5 degrees of crank over 2.5 turns.
const STEPS: usize = 180;

fn four_bar_time(k: usize) -> f64 {
    k as f64 * 2.5 * TAU / four_bar::OMEGA / STEPS as f64
}

#[test]
fn planar_four_bar_is_not_redundant_and_follows_freudenstein() {
    use four_bar::{A, B, G, KAPPA, MASS, OMEGA, THETA0};
    let sig = sigma();
    let m = build(Joints::Planar);
    assert_eq!(m.model.equation_count(), 18);
    let (mut state, mut ws) = start(&m.model, RedundancyPolicy::Error);
    let f_ref = MASS.iter().sum::<f64>() * (A * OMEGA * OMEGA + G);
    support::step_loop_at(
        &m.model,
        &mut state,
        &mut ws,
        STEPS,
        four_bar_time,
        |k, state, ws| {
            check_motion(&m, state, ws, k, sig);
            let sol = Solution::of(&m.model, state, ws).unwrap();
            check_pin_forces(&m, &sol, k, sig, true);
            for &j in m.joints.iter().chain(&m.planes) {
                let r = sol.joint_reaction(j, Frame::World).unwrap();
                assert_all_unique(&r, &m.model.joint(j).unwrap().name);
            }
            // The planar joints carry nothing under in-plane loads.
            for &j in &m.planes {
                let r = sol.joint_reaction(j, Frame::World).unwrap();
                close3("planar force", r.force_on_i, Vec3::zeros(), 1e-9 * f_ref);
                close3(
                    "planar torque",
                    r.torque_on_i,
                    Vec3::zeros(),
                    1e-9 * f_ref * B,
                );
            }
            // Coordinates: the crank's angle unwrapped, the other links' angles,
            // the links' centres of mass in the plane, the pins' (zero) slide.
            let th2 = THETA0 + OMEGA * state.time;
            let f = freudenstein(th2, sig);
            let crank_angle = sol.coordinate(m.planes[0], "rotation").unwrap();
            close("crank rotation", crank_angle, th2, 1e-10);
            let coupler = sol.coordinate(m.planes[1], "rotation").unwrap();
            close("coupler rotation", wrap(coupler - f.th3), 0.0, 1e-10);
            let rocker = sol.coordinate(m.planes[2], "rotation").unwrap();
            close("rocker rotation", wrap(rocker - f.th4), 0.0, 1e-10);
            let pa = A * four_bar::e(th2);
            let com = pa + KAPPA[1] * B * four_bar::e(f.th3);
            close(
                "coupler x",
                sol.coordinate(m.planes[1], "x").unwrap(),
                com.x,
                1e-10,
            );
            close(
                "coupler y",
                sol.coordinate(m.planes[1], "y").unwrap(),
                com.y,
                1e-10,
            );
            for &j in &m.joints {
                close(
                    "pin slide",
                    sol.coordinate(j, "translation").unwrap(),
                    0.0,
                    1e-11,
                );
            }
        },
    );
    // 2.5 turns: the crank's planar rotation reads 5 pi more than at the start.
    let end = multibody::output::coordinate(&m.model, &state, m.planes[0], "rotation").unwrap();
    close("unwrapped crank", end - THETA0, 5.0 * PI, 1e-9);
}

#[test]
fn planar_four_bar_equals_the_four_revolute_one() {
    use four_bar::{A, B, G, MASS, OMEGA};
    let sig = sigma();
    let planar = build(Joints::Planar);
    let revolutes = build(Joints::FourRevolutes);
    let drop = RedundancyPolicy::DropDependentRows;
    let (mut ps, mut pw) = start(&planar.model, RedundancyPolicy::Error);
    let (mut rs, mut rw) = start(&revolutes.model, drop);
    assert_eq!(rw.dependent_equations(&revolutes.model).unwrap().len(), 3);
    let f_ref = MASS.iter().sum::<f64>() * (A * OMEGA * OMEGA + G);
    // The four-revolute set over the half run first: its states, driver
    // torques and pin reactions at the start (k = 0) and after each step.
    let mut revolute_steps = Vec::new();
    support::step_loop_at(
        &revolutes.model,
        &mut rs,
        &mut rw,
        STEPS / 2,
        four_bar_time,
        |k, rs, rw| {
            let r = Solution::of(&revolutes.model, rs, rw).unwrap();
            check_pin_forces(&revolutes, &r, k, sig, false);
            let torque = r.driver_effort(revolutes.motor).unwrap();
            let reactions = revolutes
                .joints
                .map(|jr| r.joint_reaction(jr, Frame::World).unwrap());
            revolute_steps.push((rs.clone(), torque, reactions));
        },
    );
    support::step_loop_at(
        &planar.model,
        &mut ps,
        &mut pw,
        STEPS / 2,
        four_bar_time,
        |k, ps, pw| {
            let p = Solution::of(&planar.model, ps, pw).unwrap();
            let (rs, r_torque, r_reactions) = &revolute_steps[k];
            for (&a, &b) in planar.links.iter().zip(&revolutes.links) {
                close3(
                    "centre of mass",
                    ps.position_w(a).unwrap(),
                    rs.position_w(b).unwrap(),
                    1e-10,
                );
                let turn = (ps.rot_wb(a).unwrap().inverse() * rs.rot_wb(b).unwrap()).angle();
                close("orientation", turn, 0.0, 1e-10);
                close3(
                    "angular acceleration",
                    ps.rot_wb[a.index()] * ps.angular_acceleration_b[a.index()],
                    rs.rot_wb[b.index()] * rs.angular_acceleration_b[b.index()],
                    1e-9 * OMEGA * OMEGA,
                );
            }
            close(
                "torque",
                p.driver_effort(planar.motor).unwrap(),
                *r_torque,
                1e-9 * f_ref * B,
            );
            for (&jp, b) in planar.joints.iter().zip(r_reactions) {
                let a = p.joint_reaction(jp, Frame::World).unwrap();
                // Everything of the planar set is determinate ...
                assert_all_unique(&a, "planar set");
                // ... and equals what is determinate in the revolute set.
                assert!(!b.unique);
                for c in 0..3 {
                    if b.force_unique[c] {
                        close("force", a.force_on_i[c], b.force_on_i[c], 1e-9 * f_ref);
                    }
                    if b.torque_unique[c] {
                        close(
                            "torque",
                            a.torque_on_i[c],
                            b.torque_on_i[c],
                            1e-9 * f_ref * B,
                        );
                    }
                }
                assert_eq!(b.force_unique, [true, true, false]);
            }
        },
    );
}

// ---------------------------------------------------------------------------
// Slider-crank
// ---------------------------------------------------------------------------

struct SliderCrank {
    model: Model,
    links: [BodyId; 3],
    /// crank, rod, slider in the plane
    planes: [JointId; 3],
    pivot: JointId,
    pin: JointId,
    wrist: JointId,
    slide: JointId,
    no_turn: JointId,
    motor: DriverId,
}

/// The slider-crank of `support/planar_slider_crank.rs` from planar joints.
fn planar_slider_crank() -> SliderCrank {
    use sc::{A_CG, B_CG, D_SLIDER, G, J1, J2, J3, L, M1, M2, M3, OMEGA, R, THETA0};
    let p = sc::planar_newton_euler(THETA0);
    let mut b = ModelBuilder::named("planar slider-crank");
    b.gravity(Vec3::new(0.0, -G, 0.0));
    let rot_z = |a: f64| Rot::from_axis_angle(&Vec3::z_axis(), a);
    let e = Vec3::new(THETA0.cos(), THETA0.sin(), 0.0);
    let u = Vec3::new(p.beta[0].cos(), p.beta[0].sin(), 0.0);
    // Rough poses, in and out of the plane: the assembly pulls them in.
    let crank = b
        .add_body(Body::new("crank", M1, J1).at(
            A_CG * e + Vec3::new(1e-3, -2e-3, 1e-3),
            rot_z(THETA0 + 0.01) * Rot::from_axis_angle(&Vec3::y_axis(), 0.01),
        ))
        .unwrap();
    let rod = b
        .add_body(Body::new("rod", M2, J2).at(
            sc::v3(p.a) + B_CG * u + Vec3::new(-2e-3, 1e-3, -1e-3),
            rot_z(p.beta[0] - 0.01) * Rot::from_axis_angle(&Vec3::x_axis(), 0.01),
        ))
        .unwrap();
    let slider = b
        .add_body(Body::new("slider", M3, J3).at(
            sc::v3(p.b) + sc::v3(D_SLIDER) + Vec3::new(3e-3, 0.0, 2e-3),
            rot_z(0.005),
        ))
        .unwrap();
    let id = Rot::identity();
    let ground = b.ground();
    let plane = b.add_marker("plane", ground, Vec3::zeros(), id).unwrap();
    let links = [crank, rod, slider];
    let names = ["crank", "rod", "slider"];
    let planes = std::array::from_fn(|k| {
        let m = b
            .add_marker(&format!("{}_plane", names[k]), links[k], Vec3::zeros(), id)
            .unwrap();
        b.planar(&format!("{}_in_plane", names[k]), m, plane)
            .unwrap()
    });
    let x = |s: f64| Vec3::new(s, 0.0, 0.0);
    let o = b.add_marker("o", ground, Vec3::zeros(), id).unwrap();
    let crank_o = b.add_marker("crank_o", crank, x(-A_CG), id).unwrap();
    let crank_a = b.add_marker("crank_a", crank, x(R - A_CG), id).unwrap();
    let rod_a = b.add_marker("rod_a", rod, x(-B_CG), id).unwrap();
    let rod_b = b.add_marker("rod_b", rod, x(L - B_CG), id).unwrap();
    let wrist_b = -sc::v3(D_SLIDER);
    let slider_b = b.add_marker("slider_b", slider, wrist_b, id).unwrap();
    // The slide: z along the world y on the slider (at the wrist) and on
    // the ground; a ground marker with z along the world x.
    let z_along_y = Rot::from_axis_angle(&Vec3::x_axis(), -FRAC_PI_2);
    let slider_rail = b
        .add_marker("slider_rail", slider, wrist_b, z_along_y)
        .unwrap();
    let rail = b
        .add_marker("rail", ground, Vec3::zeros(), z_along_y)
        .unwrap();
    let rail_x = b
        .add_marker(
            "rail_x",
            ground,
            Vec3::zeros(),
            Rot::from_axis_angle(&Vec3::y_axis(), FRAC_PI_2),
        )
        .unwrap();
    let pivot = b.in_line("pivot", crank_o, o).unwrap();
    let pin = b.in_line("crank_pin", rod_a, crank_a).unwrap();
    let wrist = b.in_line("wrist_pin", rod_b, slider_b).unwrap();
    let slide = b.in_plane("slide", slider_rail, rail).unwrap();
    let no_turn = b.perpendicular("no_turn", slider_rail, rail_x).unwrap();
    let motor = b
        .add_driver(
            "motor",
            planes[0],
            DrivenCoordinate::Rotation,
            MotionProfile::ConstantVelocity {
                initial: THETA0,
                rate: OMEGA,
            },
        )
        .unwrap();
    SliderCrank {
        model: b.build().unwrap(),
        links,
        planes,
        pivot,
        pin,
        wrist,
        slide,
        no_turn,
        motor,
    }
}

#[test]
fn planar_slider_crank_is_not_redundant_and_matches_the_hand_analysis() {
    use sc::{D_SLIDER, G, L, M1, M2, M3, OMEGA, R, THETA0};
    let m = planar_slider_crank();
    assert_eq!(m.model.equation_count(), 18);
    let (mut state, mut ws) = start(&m.model, RedundancyPolicy::Error);
    let tol_x = 1e-10 * R;
    let tol_v = 1e-9 * R * OMEGA;
    let tol_a = 1e-9 * R * OMEGA * OMEGA;
    let f_ref = (M1 + M2 + M3) * (R * OMEGA * OMEGA + G);
    let (tol_f, tol_t) = (1e-9 * f_ref, 1e-9 * f_ref * L);
    let mut max_side: f64 = 0.0;
    support::step_loop_at(
        &m.model,
        &mut state,
        &mut ws,
        STEPS,
        |k| k as f64 * 2.5 * TAU / OMEGA / STEPS as f64,
        |_, state, ws| {
            let sol = Solution::of(&m.model, state, ws).unwrap();
            let th = THETA0 + OMEGA * state.time;
            let [x, xd, xdd] = sc::slider_closed_form(th);
            let p = sc::planar_newton_euler(th);
            close("jet x", p.b[0], x, 1e-15);

            // Kinematics: the slider's centre of mass is B + d.
            let s = m.links[2].index();
            close3(
                "slider position",
                state.position_w[s],
                Vec3::new(x + D_SLIDER[0], D_SLIDER[1], 0.0),
                tol_x,
            );
            close3(
                "slider velocity",
                state.velocity_w[s],
                Vec3::new(xd, 0.0, 0.0),
                tol_v,
            );
            close3(
                "slider acceleration",
                state.acceleration_w[s],
                Vec3::new(xdd, 0.0, 0.0),
                tol_a,
            );
            let r = m.links[1].index();
            close3(
                "rod w",
                state.angular_velocity_w(m.links[1]).unwrap(),
                Vec3::new(0.0, 0.0, p.beta[1]),
                1e-9 * OMEGA,
            );
            close3(
                "rod alpha",
                state.rot_wb[r] * state.angular_acceleration_b[r],
                Vec3::new(0.0, 0.0, p.beta[2]),
                1e-9 * OMEGA * OMEGA,
            );

            // Coordinates.
            close(
                "crank rotation",
                sol.coordinate(m.planes[0], "rotation").unwrap(),
                th,
                1e-10,
            );
            let rod_angle = sol.coordinate(m.planes[1], "rotation").unwrap();
            close("rod rotation", wrap(rod_angle - p.beta[0]), 0.0, 1e-10);
            let slider_angle = sol.coordinate(m.planes[2], "rotation").unwrap();
            close("slider rotation", slider_angle, 0.0, 1e-10);
            close(
                "slider x",
                sol.coordinate(m.planes[2], "x").unwrap(),
                x + D_SLIDER[0],
                tol_x,
            );
            close("slide x", sol.coordinate(m.slide, "x").unwrap(), x, tol_x);

            // Reactions against the hand Newton-Euler analysis.
            let rx = |j: JointId| sol.joint_reaction(j, Frame::World).unwrap();
            for j in [m.pivot, m.pin, m.wrist, m.slide, m.no_turn]
                .into_iter()
                .chain(m.planes)
            {
                assert_all_unique(&rx(j), &m.model.joint(j).unwrap().name);
            }
            let (pivot, pin, wrist) = (rx(m.pivot), rx(m.pin), rx(m.wrist));
            close3("F_O on crank", pivot.force_on_i, sc::v3(p.f_o), tol_f);
            close3("F_A on rod", pin.force_on_i, sc::v3(p.f_a), tol_f);
            close3("F_B on rod", wrist.force_on_i, sc::v3(p.f_b), tol_f);
            close3("F_B on slider", wrist.force_on_j, -sc::v3(p.f_b), tol_f);
            for r in [pivot, pin, wrist] {
                close3("pin torque", r.torque_on_i, Vec3::zeros(), tol_t);
            }
            let slide = rx(m.slide);
            close3(
                "side force",
                slide.force_on_i,
                Vec3::new(0.0, p.side_force, 0.0),
                tol_f,
            );
            close3(
                "side force at the wrist",
                slide.torque_on_i,
                Vec3::zeros(),
                tol_t,
            );
            let no_turn = rx(m.no_turn);
            close3("no-turn force", no_turn.force_on_i, Vec3::zeros(), tol_f);
            close3(
                "slide moment",
                no_turn.torque_on_i,
                Vec3::new(0.0, 0.0, p.slide_moment),
                tol_t,
            );
            for j in m.planes {
                let r = rx(j);
                close3("planar force", r.force_on_i, Vec3::zeros(), tol_f);
                close3("planar torque", r.torque_on_i, Vec3::zeros(), tol_t);
            }
            close(
                "crank torque",
                sol.driver_effort(m.motor).unwrap(),
                p.torque,
                tol_t,
            );
            max_side = max_side.max(p.side_force.abs());
        },
    );
    assert!(max_side > 0.1 * f_ref, "side force {max_side}");
    let end = multibody::output::coordinate(&m.model, &state, m.planes[0], "rotation").unwrap();
    close("unwrapped crank", end - THETA0, 5.0 * PI, 1e-9);
}
