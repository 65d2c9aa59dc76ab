//! The Jacobian rows, velocity right-hand sides and gammas of every
//! constraint against exact derivatives of the constraint's own evaluation
//! (`multibody::analysis::derivatives`, dual numbers), for every built-in
//! joint kind, the gear pair, drivers (rotation, translation, a universal's
//! arm angle, a planar joint's "x"; constant-rate and function profiles) and
//! couplers (rack and pinion, screw, differential: rows on up to six bodies).
//!
//! A direction moves body k by `dx_k` (world) and turns it by the world
//! rotation vector `dtheta_k`. For each equation, with `G_k = [lin_k, ang_k]`
//! its Jacobian blocks (against the world velocity and angular velocity),
//! `Phi` its residual, `b` its velocity right-hand side and `gamma` its
//! acceleration right-hand side:
//!
//! 1. `dPhi = sum_k lin_k . dx_k + ang_k . dtheta_k` along random pose
//!    directions: the rows are the gradient of the residual;
//! 2. `dPhi/dt (explicit) = -b`: the time lane alone (a driver's
//!    `Phi = q - q_p(t)` has `b = q_p'`);
//! 3. `gamma = db/dt - (dG/dt) nu` along the motion (pose direction
//!    `(v_k, w_k)`, time direction 1) at random velocities nu (not
//!    consistent ones: the identity holds for any nu), the definition that
//!    makes `G nu' = gamma` the second derivative of the constraint.
//!
//! (1) and (2) hold everywhere for the equations whose rows are the exact
//! gradients of their residuals: every built-in joint kind's (point
//! coincidence, dot-1, dot-2) and translation drivers'. They hold only on
//! the constraint manifold for the twist-based rows: the rotation
//! coordinates of revolute, cylindrical, planar and parallel-axes joints
//! (value: the twist of the relative rotation about z_j; row:
//! `z_j . (w_i - w_j)`, its rate only while z_i stays along z_j), a
//! universal joint's arm angles (rate only while the arms stay
//! perpendicular), and so the rotation drivers, the couplers of angles and
//! the gear pair (row: no slip at the pitch point, the rate of
//! `r1 theta1 - s r2 theta2` only while the gears sit on their axes, and
//! along motions that keep them there: the carrier and the gears moving
//! together, each gear turning about its axis; the row has no carrier
//! block, since the tooth force acts between the gears only). So (1) is
//! checked for every equation on an assembled configuration (for the gear
//! along such motions), and again, off the manifold, for the exact ones,
//! where the twist-based ones must be seen to differ. (3) is the derivative
//! of the implemented velocity row and holds everywhere for all.
//!
//! Tolerances: round-off of sums of products of O(1) terms: 1e-12 of the
//! size of the terms; on the manifold the twist-based rows differ from the
//! gradient by O(residual) = O(1e-12).

use multibody::analysis::derivatives::{BodySeed, DualDirections, DualRows};
use multibody::analysis::{assemble, AssemblyOptions};
use multibody::math::{Dual, LANES};
use multibody::model::ConstraintBlock;
use multibody::{
    Body, CouplerTerm, DrivenCoordinate, GearPair, JointKind, Model, ModelBuilder, MotionProfile,
    Need, Rot, State, Unit, Vec3, Workspace,
};
use std::sync::Arc;

/// A small deterministic generator (xorshift64*), uniform in [-1, 1).
struct Random(u64);

impl Random {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let x = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D);
        (x >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
    fn vec(&mut self, scale: f64) -> Vec3 {
        Vec3::new(self.next(), self.next(), self.next()) * scale
    }
    fn rot(&mut self) -> Rot {
        Rot::from_scaled_axis(self.vec(2.0))
    }
}

/// The time of the checks: drivers' profiles are not at their start.
const TIME: f64 = 0.3;

/// A model of every constraint kind, each on bodies of its own, posed near
/// its constraints at random (markers with random arms and frames).
struct Zoo {
    b: ModelBuilder,
    rng: Random,
}

impl Zoo {
    /// Two moving bodies joined by `kind`; the joint's coordinates start
    /// near 0 (near -pi/2 for a universal's, whose z_i is a quarter turn
    /// from z_j).
    fn pair(&mut self, kind: JointKind, tag: &str) -> multibody::JointId {
        let rng = &mut self.rng;
        let (x_j, rot_j) = (rng.vec(1.0), rng.rot());
        let body_j = self
            .b
            .add_body(Body::new(format!("{tag}_j"), 1.0, [1.0, 1.2, 1.5]).at(x_j, rot_j))
            .unwrap();
        let (p_i, r_i, p_j, r_j) = (rng.vec(0.3), rng.rot(), rng.vec(0.3), rng.rot());
        let quarter = Rot::from_axis_angle(&Vec3::x_axis(), std::f64::consts::FRAC_PI_2);
        let rot_wm = match kind {
            JointKind::Universal | JointKind::Perpendicular => rot_j * r_j * quarter,
            _ => rot_j * r_j,
        };
        let rot_wb = rot_wm * r_i.inverse();
        let at = x_j + rot_j * p_j - rot_wb * p_i + rng.vec(0.01);
        let near = Rot::from_scaled_axis(rng.vec(0.01));
        let body_i = self
            .b
            .add_body(Body::new(format!("{tag}_i"), 2.0, [0.5, 0.7, 0.9]).at(at, near * rot_wb))
            .unwrap();
        let mi = self
            .b
            .add_marker(&format!("{tag}_mi"), body_i, p_i, r_i)
            .unwrap();
        let mj = self
            .b
            .add_marker(&format!("{tag}_mj"), body_j, p_j, r_j)
            .unwrap();
        self.b.add_joint(tag, kind, mi, mj).unwrap()
    }

    /// A gear pair on a moving carrier: two gears on revolutes about
    /// parallel carrier axes, external mesh.
    fn gears(&mut self) {
        let rng = &mut self.rng;
        let (x_c, rot_c) = (rng.vec(1.0), rng.rot());
        let carrier = self
            .b
            .add_body(Body::new("carrier", 3.0, [1.0, 1.1, 1.2]).at(x_c, rot_c))
            .unwrap();
        let (r1, r2) = (0.1, 0.25);
        let axis = rng.rot();
        let o1 = rng.vec(0.2);
        let o2 = o1 + axis * Vec3::new(r1 + r2, 0.0, 0.0);
        let pitch = o1 + axis * Vec3::new(r1, 0.0, 0.05);
        let mut hubs = Vec::new();
        for (k, o) in [o1, o2].into_iter().enumerate() {
            let ca = self
                .b
                .add_marker(&format!("gear_axis_{k}"), carrier, o, axis)
                .unwrap();
            let (p, r) = (self.rng.vec(0.05), self.rng.rot());
            let rot_wb = rot_c * axis * r.inverse();
            let gear = self
                .b
                .add_body(
                    Body::new(format!("gear_{k}"), 0.5, [0.1, 0.1, 0.15])
                        .at(x_c + rot_c * o - rot_wb * p, rot_wb),
                )
                .unwrap();
            let hub = self
                .b
                .add_marker(&format!("gear_hub_{k}"), gear, p, r)
                .unwrap();
            self.b
                .revolute(&format!("gear_bearing_{k}"), hub, ca)
                .unwrap();
            hubs.push((ca, hub));
        }
        self.b
            .gear(
                "mesh",
                GearPair {
                    carrier_axis_1: hubs[0].0,
                    gear_1: hubs[0].1,
                    carrier_axis_2: hubs[1].0,
                    gear_2: hubs[1].1,
                    pitch_point_b: pitch,
                },
            )
            .unwrap();
    }
}

/// `q = q0 + a (sin u + cos u - 1)`, `u = 5 (t - TIME)`: value q0 at TIME,
/// first and second rates non-zero there.
fn wobble(q0: f64, a: f64) -> MotionProfile {
    MotionProfile::Function(Arc::new(move |t: f64| {
        let (s, c) = (5.0 * (t - TIME)).sin_cos();
        [
            q0 + a * (s + c - 1.0),
            5.0 * a * (c - s),
            -25.0 * a * (s + c),
        ]
    }))
}

fn zoo() -> Model {
    let mut z = Zoo {
        b: ModelBuilder::named("zoo"),
        rng: Random(0x9E37_79B9_7F4A_7C15),
    };
    z.b.gravity(Vec3::new(0.0, -9.81, 0.0));
    let kinds: Vec<_> = JointKind::ALL
        .iter()
        .map(|&k| (k, z.pair(k, &format!("{k:?}"))))
        .collect();
    let of = |kind: JointKind| kinds.iter().find(|k| k.0 == kind).unwrap().1;
    let constant = |rate: f64| MotionProfile::ConstantVelocity {
        initial: -rate * TIME,
        rate,
    };
    let drivers = [
        (
            JointKind::Revolute,
            DrivenCoordinate::Rotation,
            constant(2.0),
        ),
        (
            JointKind::Prismatic,
            DrivenCoordinate::Translation,
            wobble(0.0, 0.01),
        ),
        (
            JointKind::Planar,
            DrivenCoordinate::Named("x"),
            constant(-0.5),
        ),
        (
            JointKind::Universal,
            DrivenCoordinate::Named("rotation_i"),
            wobble(-std::f64::consts::FRAC_PI_2, 0.02),
        ),
        (
            JointKind::Cylindrical,
            DrivenCoordinate::Rotation,
            wobble(0.0, 0.03),
        ),
    ];
    for (k, (kind, coordinate, profile)) in drivers.into_iter().enumerate() {
        z.b.add_driver(&format!("driver_{k}"), of(kind), coordinate, profile)
            .unwrap();
    }
    z.gears();
    let rack = z.pair(JointKind::Prismatic, "rack");
    let pinion = z.pair(JointKind::Revolute, "pinion");
    z.b.rack_and_pinion("rack_and_pinion", rack, pinion, 0.04)
        .unwrap();
    let nut = z.pair(JointKind::Cylindrical, "nut");
    z.b.screw("screw", nut, 0.01).unwrap();
    let outputs: Vec<_> = (0..3)
        .map(|k| z.pair(JointKind::Revolute, &format!("differential_{k}")))
        .collect();
    z.b.differential("differential", outputs[0], outputs[1], outputs[2])
        .unwrap();
    // A coupler of a translation and two rotations of different kinds.
    z.b.coupler(
        "mixed",
        &[
            CouplerTerm {
                joint: of(JointKind::InLine),
                coordinate: "translation",
                coefficient: 1.5,
            },
            CouplerTerm {
                joint: of(JointKind::ParallelAxes),
                coordinate: "rotation",
                coefficient: -0.2,
            },
            CouplerTerm {
                joint: of(JointKind::InPlane),
                coordinate: "y",
                coefficient: 0.7,
            },
        ],
        0.0,
    )
    .unwrap();
    z.b.build().unwrap()
}

/// Whether a block's rows are the exact gradients of its residuals
/// everywhere (see the header), or only on the constraint manifold.
fn exact_everywhere(block: &ConstraintBlock) -> bool {
    let c = &block.constraint;
    match c.kind() {
        "gear" | "coupler" => false,
        "driver" => c.equations()[0].unit == Unit::Length,
        _ => true,
    }
}

/// The largest relative mismatch of each identity over a block's equations:
/// (1) pose derivatives, (2) time derivative, (3) gamma. The pose
/// directions are random, for a gear pair with `gears_on_axes` those that
/// keep the gears on their axes.
fn mismatches(
    model: &Model,
    state: &State,
    block: &ConstraintBlock,
    rng: &mut Random,
    gears_on_axes: bool,
) -> [f64; 3] {
    const POSE_LANES: usize = LANES - 2;
    const TIME_LANE: usize = LANES - 2;
    const MOTION_LANE: usize = LANES - 1;
    let nb = state.position_w.len();
    // Per body: lanes 0..6 random pose directions, lane 6 nothing (time
    // alone), lane 7 the motion (v, w).
    let mut seeds = vec![BodySeed::default(); nb];
    for (k, seed) in seeds.iter_mut().enumerate() {
        for l in 0..POSE_LANES {
            seed.dx_w[l] = rng.vec(1.0);
            seed.dtheta_w[l] = rng.vec(1.0);
        }
        seed.dx_w[MOTION_LANE] = state.velocity_w[k];
        seed.dtheta_w[MOTION_LANE] = state.rot_wb[k] * state.angular_velocity_b[k];
    }
    if gears_on_axes && block.constraint.kind() == "gear" {
        keep_gears_on_their_axes(model, state, block, rng, &mut seeds);
    }
    let mut time_du = [0.0; LANES];
    time_du[TIME_LANE] = 1.0;
    time_du[MOTION_LANE] = 1.0;
    let mut out = DualRows::for_block(block);
    let dirs = DualDirections {
        bodies: &|k| seeds[k],
        markers: &|_| None,
        time_du,
        params_du: &|_| [0.0; LANES],
    };
    dirs.evaluate_block(model, state, block, Need::All, &mut out)
        .unwrap();
    let bodies = model.block_bodies(block);
    let n = bodies.len();
    let re = |v: &multibody::math::V3<Dual>| Vec3::new(v.x.re, v.y.re, v.z.re);
    let du = |v: &multibody::math::V3<Dual>, l: usize| Vec3::new(v.x.du[l], v.y.du[l], v.z.du[l]);
    let mut worst = [0.0_f64; 3];
    let mut record = |which: usize, got: f64, want: f64, size: f64| {
        let e = (got - want).abs() / size.max(1e-300);
        worst[which] = worst[which].max(e);
    };
    for r in 0..block.rows {
        let blocks = &out.jac[r * n..(r + 1) * n];
        // (1) along random pose directions.
        for l in 0..POSE_LANES {
            let (mut sum, mut size) = (0.0, out.phi[r].du[l].abs());
            for (jac, body) in blocks.iter().zip(bodies) {
                if let Some(k) = body.moving() {
                    let (a, b) = (
                        re(&jac.lin_w).dot(&seeds[k].dx_w[l]),
                        re(&jac.ang_w).dot(&seeds[k].dtheta_w[l]),
                    );
                    sum += a + b;
                    size += a.abs() + b.abs();
                }
            }
            record(0, out.phi[r].du[l], sum, size);
        }
        // (2) the explicit time derivative is minus the velocity rhs.
        let b = out.vel_rhs[r].re;
        record(1, out.phi[r].du[TIME_LANE], -b, b.abs().max(1.0));
        // (3) gamma = db/dt - (dG/dt) nu along the motion.
        let (mut g_dot_nu, mut size) = (0.0, 0.0);
        for (jac, body) in blocks.iter().zip(bodies) {
            if let Some(k) = body.moving() {
                let (v, w) = (seeds[k].dx_w[MOTION_LANE], seeds[k].dtheta_w[MOTION_LANE]);
                let (a, c) = (
                    du(&jac.lin_w, MOTION_LANE).dot(&v),
                    du(&jac.ang_w, MOTION_LANE).dot(&w),
                );
                g_dot_nu += a + c;
                size += a.abs() + c.abs();
            }
        }
        let b_dot = out.vel_rhs[r].du[MOTION_LANE];
        let gamma = out.gamma[r].re;
        record(2, gamma, b_dot - g_dot_nu, size + b_dot.abs() + gamma.abs());
    }
    worst
}

/// Replaces the pose lanes of a gear pair's carrier and gears by motions
/// that keep the gears on their axes: the carrier moves by `(dx_c,
/// dtheta_c)`, everything on it with it, and gear k turns besides by
/// `beta_k` about its axis `a_k` through `O_k`:
/// `dtheta_k = dtheta_c + beta_k a_k`,
/// `dx_k = dx_c + dtheta_c x (x_k - x_c) + beta_k a_k x (x_k - O_k)`.
fn keep_gears_on_their_axes(
    model: &Model,
    state: &State,
    block: &ConstraintBlock,
    rng: &mut Random,
    seeds: &mut [BodySeed],
) {
    let markers = model.block_markers(block);
    let frame = |k: usize| state.marker_kin(model, markers[k]).unwrap();
    let carrier = model.marker(markers[0]).unwrap().body.moving().unwrap();
    let x_c = state.position_w[carrier];
    let gears = model.block_bodies(block);
    for l in 0..LANES - 2 {
        let (dx_c, dth_c) = (rng.vec(1.0), rng.vec(1.0));
        seeds[carrier].dx_w[l] = dx_c;
        seeds[carrier].dtheta_w[l] = dth_c;
        for (side, gear) in gears.iter().enumerate() {
            let axis = frame(2 * side);
            let k = gear.moving().unwrap();
            let beta = rng.next();
            let x_k = state.position_w[k];
            seeds[k].dtheta_w[l] = dth_c + beta * axis.z_w();
            seeds[k].dx_w[l] =
                dx_c + dth_c.cross(&(x_k - x_c)) + beta * axis.z_w().cross(&(x_k - axis.point_w));
        }
    }
}

fn name(model: &Model, block: &ConstraintBlock) -> String {
    format!(
        "{} ({})",
        model.owner_name(block.owner),
        block.constraint.kind()
    )
}

/// The zoo assembled at TIME, with random velocities (not consistent).
fn assembled_with_random_velocities() -> (Model, State) {
    let model = zoo();
    let mut state = State::initial(&model);
    state.time = TIME;
    let mut ws = Workspace::new(&model).unwrap();
    // Not redundant: every constraint has bodies of its own.
    assemble(&model, &mut state, &mut ws, &AssemblyOptions::default()).unwrap();
    let mut rng = Random(7);
    for k in 0..state.position_w.len() {
        state.velocity_w[k] = rng.vec(2.0);
        state.angular_velocity_b[k] = rng.vec(5.0);
    }
    (model, state)
}

#[test]
fn rows_and_gammas_are_the_derivatives_of_the_constraints_on_the_manifold() {
    let (model, state) = assembled_with_random_velocities();
    let mut rng = Random(11);
    let mut kinds = std::collections::BTreeSet::new();
    for block in model.constraint_blocks() {
        let [rows, time, gamma] = mismatches(&model, &state, block, &mut rng, true);
        let what = name(&model, block);
        // On the manifold the twist-based rows differ from the gradient by
        // the assembly's residual (1e-12): allow 1e-10 there.
        let tol = if exact_everywhere(block) {
            1e-12
        } else {
            1e-10
        };
        assert!(rows <= tol, "{what}: rows vs pose derivatives {rows:.3e}");
        assert!(time <= 1e-12, "{what}: time derivative vs -b {time:.3e}");
        assert!(gamma <= 1e-12, "{what}: gamma vs derivative {gamma:.3e}");
        kinds.insert(block.constraint.kind());
    }
    // Every built-in kind, the gear, the drivers and the couplers were seen.
    for k in [
        "ball",
        "revolute",
        "prismatic",
        "universal",
        "cylindrical",
        "fixed",
        "planar",
        "in-line",
        "in-plane",
        "orientation",
        "parallel axes",
        "perpendicular",
        "gear",
        "driver",
        "coupler",
    ] {
        assert!(kinds.contains(k), "{k} not checked: {kinds:?}");
    }
}

#[test]
fn off_the_manifold_only_the_exact_rows_are_gradients_and_gamma_always_holds() {
    let (model, mut state) = assembled_with_random_velocities();
    // Move every body off its constraints by about 1e-2.
    let mut rng = Random(13);
    for k in 0..state.position_w.len() {
        state.position_w[k] += rng.vec(1e-2);
        state.rot_wb[k] *= Rot::from_scaled_axis(rng.vec(1e-2));
    }
    let mut twist_based = 0;
    for block in model.constraint_blocks() {
        let [rows, time, gamma] = mismatches(&model, &state, block, &mut rng, false);
        let what = name(&model, block);
        if exact_everywhere(block) {
            assert!(rows <= 1e-12, "{what}: rows vs pose derivatives {rows:.3e}");
            assert!(time <= 1e-12, "{what}: time derivative vs -b {time:.3e}");
        } else {
            // The twist-based rows are rates of the coordinates only on the
            // manifold: here they differ far beyond round-off.
            assert!(rows > 1e-8, "{what}: expected a mismatch, got {rows:.3e}");
            twist_based += 1;
        }
        assert!(gamma <= 1e-12, "{what}: gamma vs derivative {gamma:.3e}");
    }
    // Three rotation drivers (revolute, universal arm, cylindrical), the
    // gear and four couplers.
    assert_eq!(twist_based, 8);
}
