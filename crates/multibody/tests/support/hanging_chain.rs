//! A straight chain of N rods joined end to end by ball joints, hanging
//! from the ground under gravity, in tension, with small transverse
//! velocities: stiff, its fastest mode (the top rod rocking under the
//! chain's weight) much faster than its swing.
#![allow(dead_code)]

use multibody::analysis::constraint_residual_norm;
use multibody::{Body, Model, ModelBuilder, Rot, State, Vec3, Workspace};

/// Rod length [m], mass [kg] and inertias about the centre [kg m^2] (a
/// slender rod: m L^2 / 12 across, small along).
pub const ROD_LENGTH: f64 = 0.1;
pub const ROD_MASS: f64 = 0.5;
pub const ROD_INERTIA: [f64; 3] = [4.2e-4, 4.2e-4, 6.25e-6];
/// Gravity [m/s^2], along -z.
pub const G: f64 = 9.81;
/// Amplitude of the transverse velocities [m/s].
pub const TRANSVERSE: f64 = 0.01;

/// The chain of `n` rods, rod k with transverse velocity
/// `TRANSVERSE sin(0.3 k)` along x (the start makes them consistent).
pub fn hanging_chain(n: usize) -> Model {
    chain("hanging chain", n, ROD_MASS, ROD_INERTIA)
}

/// The same chain of steel rods (7850 kg/m^3, 0.1 m long, 10 x 10 mm:
/// 0.0785 kg, `m (L^2 + a^2) / 12` across and `m a^2 / 6` along).
pub fn steel_chain(n: usize) -> Model {
    let side = 0.01;
    let mass = 7850.0 * ROD_LENGTH * side * side;
    let across = mass * (ROD_LENGTH * ROD_LENGTH + side * side) / 12.0;
    let along = mass * side * side / 6.0;
    chain("steel chain", n, mass, [across, across, along])
}

/// `n` rods of `mass` and principal `inertia` about their centres, each
/// `ROD_LENGTH` long, hanging end to end from the ground by ball joints.
fn chain(name: &str, n: usize, mass: f64, inertia: [f64; 3]) -> Model {
    let mut b = ModelBuilder::named(name);
    b.gravity(Vec3::new(0.0, 0.0, -G));
    let mut above = b
        .add_marker("anchor", b.ground(), Vec3::zeros(), Rot::identity())
        .unwrap();
    for k in 0..n {
        let centre = Vec3::new(0.0, 0.0, -ROD_LENGTH * (k as f64 + 0.5));
        let v = Vec3::new(TRANSVERSE * (0.3 * k as f64).sin(), 0.0, 0.0);
        let rod = b
            .add_body(
                Body::new(format!("rod{k}"), mass, inertia)
                    .at(centre, Rot::identity())
                    .moving(v, Vec3::zeros()),
            )
            .unwrap();
        let half = Vec3::new(0.0, 0.0, 0.5 * ROD_LENGTH);
        let top = b
            .add_marker(&format!("rod{k}_top"), rod, half, Rot::identity())
            .unwrap();
        let bottom = b
            .add_marker(&format!("rod{k}_bottom"), rod, -half, Rot::identity())
            .unwrap();
        b.ball(&format!("ball{k}"), top, above).unwrap();
        above = bottom;
    }
    b.build().unwrap()
}

/// The chain's fastest mode [rad/s]: the rods near the top turning in a
/// zigzag, alternately +theta and -theta about their centres, which then
/// stay in place. The joint forces stay along the chain (by symmetry their
/// transverse parts cancel), so a rod in tension T (about the chain's
/// weight n m g at the top) feels T at arm L theta / 2 at both ends:
/// `(m L^2 / 12) theta'' = -T L theta`, `omega^2 = 12 T / (m L)`.
pub fn fastest_mode(n: usize) -> f64 {
    let tension = n as f64 * ROD_MASS * G;
    (12.0 * tension / (ROD_MASS * ROD_LENGTH)).sqrt()
}

/// The largest stable step of classical fourth-order Runge-Kutta for that
/// mode: its stability interval on the imaginary axis is |omega h| < 2.83.
pub fn explicit_limit(n: usize) -> f64 {
    2.8 / fastest_mode(n)
}

/// The largest gap of any ball joint [m].
pub fn joint_gap(model: &Model, state: &State) -> f64 {
    let mut ws = Workspace::new(model).unwrap();
    constraint_residual_norm(model, state, &mut ws).unwrap()
}
