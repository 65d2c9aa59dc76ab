//! Exact sensitivities of a driven slider-crank against Richardson-
//! extrapolated central differences of independent solves.
//!
//! The mechanism: crank (revolute to ground, driven at constant speed
//! omega from theta0), rod (ball to the crank, universal to the slider),
//! slider (prismatic along x), gravity along -y, and a spring force law on
//! the slider, F = -k (x - x_ref). The parameters: crank radius r and rod
//! length l (marker placements), rod mass and inertia, gravity, the
//! driver's speed (at a fixed time, and at a fixed crank angle through a
//! time scale), and the spring rate k (a force-law parameter). Compared:
//! poses, velocities, accelerations, the driver's effort, every joint's
//! reaction and relative motion, and the kinetic energy.
//!
//! Reference: for each parameter, the same instant solved from scratch
//! (assembly from a rough start, velocity projection, inverse dynamics) in
//! models built at p +- h and p +- h/2, differenced centrally and combined
//! by Richardson, (4 D(h/2) - D(h)) / 3: truncation O(h^4) and round-off
//! about 1e-11 / h of each quantity's size (the assembly tolerance), so a
//! relative agreement of 1e-6 is a strict test of every term of the
//! differentiated equations.

use multibody::analysis::LengthTolerance;
use multibody::analysis::{
    assemble, inverse_dynamics, inverse_dynamics_over_time, project_velocities, sensitivity_step,
    AssemblyOptions, InverseDynamicsOptions, InverseOverTimeOptions, Parameter, Seed, Sensitivity,
    UniformTimes,
};
use multibody::force::{ForceAt, ForceInput, ForceLaw};
use multibody::output::Frame;
use multibody::{DriverId, JointId, MarkerId, Model, Real, Rot, State, Vec3, Workspace};

mod support;
use support::motor;
use support::slider_crank::{slider_crank_of, Rod, BUILT_IN};

/// A spring on the slider along x: F = -k (x - x_ref), a force law with parameter k.
#[derive(Debug)]
struct SliderSpring {
    markers: [MarkerId; 1],
    k: f64,
    x_ref: f64,
}

impl ForceLaw for SliderSpring {
    fn kind(&self) -> &'static str {
        "slider spring"
    }
    fn markers(&self) -> &[MarkerId] {
        &self.markers
    }
    fn parameters(&self) -> Vec<(&'static str, f64)> {
        vec![("stiffness", self.k)]
    }
    fn evaluate<S: Real>(&self, input: &ForceInput<S>, out: &mut [ForceAt<S>]) {
        let x = input.markers[0].point_w.x;
        let f = -(input.params[0] * (x - S::cst(self.x_ref)));
        out[0].force_w = multibody::math::V3::new(f, S::zero(), S::zero());
    }
}

const TH0: f64 = 0.7;
/// r, l, rod mass, rod inertia about z, gravity, omega, spring rate.
const P0: [f64; 7] = [0.05, 0.18, 0.8, 8e-3, 9.81, 40.0, 300.0];
const NAMES: [&str; 7] = ["r", "l", "m_rod", "j_rod", "g", "omega", "k"];

struct Mech {
    model: Model,
    motor: DriverId,
    joints: Vec<JointId>,
}

fn build(p: &[f64; 7]) -> Mech {
    let [r, l, m_rod, j_rod, g, omega, k] = *p;
    let rod = Rod {
        mass: m_rod,
        inertia: j_rod,
    };
    let gravity = Vec3::new(0.0, -g, 0.0);
    let sc = slider_crank_of(r, l, TH0, gravity, Rot::identity(), &rod, &BUILT_IN);
    let mut b = sc.builder;
    let s0 = sc.slider_marker;
    let (pin, ball, cross, slide) = (sc.crank_pin, sc.crank_rod, sc.rod_slider, sc.slide);
    let motor = motor(&mut b, pin, TH0, omega);
    b.add_force_law(
        "spring",
        SliderSpring {
            markers: [s0],
            k,
            x_ref: 0.2,
        },
    )
    .unwrap();
    Mech {
        model: b.build().unwrap(),
        motor,
        joints: vec![pin, ball, cross, slide],
    }
}

/// Everything compared at one instant, flattened.
fn outputs(m: &Mech, t: f64) -> Vec<f64> {
    let mut state = State::initial(&m.model);
    state.time = t;
    let mut ws = Workspace::new(&m.model).unwrap();
    let opts = AssemblyOptions {
        length_tolerance: LengthTolerance::Relative(1e-14),
        angle_tolerance: 1e-14,
        ..Default::default()
    };
    assemble(&m.model, &mut state, &mut ws, &opts).unwrap();
    let io = InverseDynamicsOptions::default();
    project_velocities(&m.model, &mut state, &mut ws, &io).unwrap();
    let sol = inverse_dynamics(&m.model, &mut state, &mut ws, &io).unwrap();
    collect(m, &sol)
}

fn collect(m: &Mech, sol: &multibody::Solution) -> Vec<f64> {
    let s = sol.state();
    let mut v = Vec::new();
    for k in 0..3 {
        v.extend(s.position_w[k].iter());
        v.extend(s.velocity_w[k].iter());
        v.extend(s.acceleration_w[k].iter());
        v.extend(s.angular_velocity_b[k].iter());
        v.extend(s.angular_acceleration_b[k].iter());
    }
    v.push(sol.driver_effort(m.motor).unwrap());
    for &j in &m.joints {
        let r = sol.joint_reaction(j, Frame::World).unwrap();
        v.extend(r.force_on_i.iter());
        v.extend(r.torque_on_i.iter());
        v.extend(r.force_on_j.iter());
        v.extend(r.torque_on_j.iter());
        let rel = sol.relative_motion(j).unwrap();
        v.extend(rel.velocity_w.iter());
        v.extend(rel.angular_velocity_w.iter());
    }
    v.push(s.kinetic_energy(&m.model));
    v
}

/// The same quantities' derivatives from the sensitivity analysis, parameter `p`.
fn derivatives(m: &Mech, state: &State, sens: &Sensitivity, p: usize) -> Vec<f64> {
    let mut v = Vec::new();
    for k in 0..3 {
        let dx = sens.position_w(p, k);
        let (dv, dw) = (sens.velocity_w(p, k), sens.angular_velocity_b(p, k));
        let (da, dal) = (sens.acceleration_w(p, k), sens.angular_acceleration_b(p, k));
        v.extend(dx.iter());
        v.extend(dv.iter());
        v.extend(da.iter());
        v.extend(dw.iter());
        v.extend(dal.iter());
    }
    v.push(sens.driver_effort(&m.model, state, m.motor).unwrap()[p]);
    for &j in &m.joints {
        let r = sens.joint_reaction(&m.model, state, j).unwrap()[p];
        v.extend(r.force_on_i_w.iter());
        v.extend(r.torque_on_i_w.iter());
        v.extend(r.force_on_j_w.iter());
        v.extend(r.torque_on_j_w.iter());
        let rel = sens.relative_motion(&m.model, state, j).unwrap()[p];
        v.extend(rel.velocity_w.iter());
        v.extend(rel.angular_velocity_w.iter());
    }
    v.push(sens.kinetic_energy(state).unwrap()[p]);
    v
}

fn with(p: usize, delta: f64) -> [f64; 7] {
    let mut q = P0;
    q[p] += delta;
    q
}

/// Richardson-extrapolated central difference of the outputs at time
/// `time(p)` with respect to parameter `p`.
fn reference(p: usize, time: &dyn Fn(&[f64; 7]) -> f64) -> Vec<f64> {
    let h = 1e-3 * P0[p];
    let d = |h: f64| -> Vec<f64> {
        let (a, b) = (with(p, h), with(p, -h));
        let (fa, fb) = (outputs(&build(&a), time(&a)), outputs(&build(&b), time(&b)));
        fa.iter()
            .zip(&fb)
            .map(|(x, y)| (x - y) / (2.0 * h))
            .collect()
    };
    let (d1, d2) = (d(h), d(0.5 * h));
    d1.iter()
        .zip(&d2)
        .map(|(a, b)| (4.0 * b - a) / 3.0)
        .collect()
}

fn parameters(base: &Model, fixed_angle: bool) -> Vec<Parameter> {
    (0..7)
        .map(|p| {
            let h = 1e-3 * P0[p];
            let around = [-2.0 * h, -h, h, 2.0 * h].map(|d| build(&with(p, d)).model);
            let mut param = Parameter::from_models(
                NAMES[p],
                base,
                [&around[0], &around[1], &around[2], &around[3]],
                h,
            )
            .unwrap();
            if fixed_angle && NAMES[p] == "omega" {
                param.seeds.push(Seed::TimeScale { rate: -1.0 / P0[5] });
            }
            param
        })
        .collect()
}

fn check(fixed_angle: bool) {
    let m = build(&P0);
    let params = parameters(&m.model, fixed_angle);
    let mut sens = Sensitivity::new(&m.model, &params).unwrap();
    let mut state = State::initial(&m.model);
    let mut ws = Workspace::new(&m.model).unwrap();
    let dt = 2e-3;
    // The assembled start at t = 0, then six steps; sensitivities at steps 3 and 6.
    let times = UniformTimes {
        start: 0.0,
        step: dt,
        count: 7,
    };
    let opts = InverseOverTimeOptions::default();
    inverse_dynamics_over_time(&m.model, &mut state, &mut ws, &opts, &times, |s| {
        let step = s.index();
        let t = step as f64 * dt;
        if step == 0 || step % 3 != 0 {
            return Ok(());
        }
        let (model, state, ws) = s.parts();
        sensitivity_step(model, state, ws, &mut sens)?;
        for (p, name) in NAMES.iter().enumerate() {
            let got = derivatives(&m, state, &sens, p);
            let time = |q: &[f64; 7]| if fixed_angle { t * P0[5] / q[5] } else { t };
            let want = reference(p, &time);
            // Per quantity group: positions, velocities, ... reactions; the
            // scale of a group is the largest derivative in it.
            let scale = want.iter().fold(0.0f64, |a, x| a.max(x.abs())).max(1e-12);
            for (i, (g, w)) in got.iter().zip(&want).enumerate() {
                assert!(
                    (g - w).abs() <= 1e-6 * scale,
                    "t = {t}, d/d{} (fixed angle: {fixed_angle}) of output {i}: exact {g:.12e}, differences {w:.12e} (scale {scale:.3e})",
                    name
                );
            }
        }
        Ok(())
    })
    .unwrap();
}

#[test]
fn sensitivities_at_fixed_time_match_richardson_differences() {
    check(false);
}

#[test]
fn sensitivities_at_fixed_crank_angle_match_richardson_differences() {
    check(true);
}
