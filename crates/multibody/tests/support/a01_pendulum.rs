//! The IFToMM A01 pendulum and an independent reference for its bob: the
//! dense-output and generalized-alpha tests share both.

use multibody::math::frame_from_z_axis;
use multibody::{Body, Model, ModelBuilder, Rot, Vec3};

/// The pendulum: a 1 m massless rod, a 1 kg bob (a sphere of radius
/// 1 cm: 2/5 m r^2 about its centre, so that the inertia is positive
/// definite), released from rest with the rod horizontal, g = 9.81 m/s^2.
pub const LENGTH: f64 = 1.0;
pub const MASS: f64 = 1.0;
pub const BOB_INERTIA: f64 = 0.4 * MASS * 0.01 * 0.01;
pub const G: f64 = 9.81;

pub fn pendulum() -> Model {
    let mut b = ModelBuilder::named("A01 pendulum");
    b.gravity(Vec3::new(0.0, 0.0, -G));
    let com = Vec3::new(LENGTH, 0.0, 0.0);
    let bob = b
        .add_body(Body::new("bob", MASS, [BOB_INERTIA; 3]).at(com, Rot::identity()))
        .unwrap();
    let axis = frame_from_z_axis(&Vec3::y());
    let mb = b.add_marker("bob_pivot", bob, -com, axis).unwrap();
    let mg = b
        .add_marker("ground_pivot", b.ground(), Vec3::zeros(), axis)
        .unwrap();
    b.revolute("pin", mb, mg).unwrap();
    b.build().unwrap()
}

/// The bob's position at `times`, from an independent integration of the
/// pendulum's minimal coordinate: theta (from the downward vertical, the
/// bob at (L sin theta, 0, -L cos theta)) with
/// theta'' = -m g L / (m L^2 + J) sin theta, classical Runge-Kutta at
/// 1e-5 s (its error, of order (1e-5 s)^4 times the motion's fourth
/// derivative, is far below the errors measured here).
pub fn reference(times: &[f64]) -> Vec<Vec3> {
    let k = MASS * G * LENGTH / (MASS * LENGTH * LENGTH + BOB_INERTIA);
    let f = |th: f64, om: f64| (om, -k * th.sin());
    let (mut t, mut th, mut om) = (0.0, std::f64::consts::FRAC_PI_2, 0.0);
    let mut out = Vec::new();
    for &t_out in times {
        while t_out - t > 1e-12 {
            let h = (t_out - t).min(1e-5);
            let (k1t, k1o) = f(th, om);
            let (k2t, k2o) = f(th + 0.5 * h * k1t, om + 0.5 * h * k1o);
            let (k3t, k3o) = f(th + 0.5 * h * k2t, om + 0.5 * h * k2o);
            let (k4t, k4o) = f(th + h * k3t, om + h * k3o);
            th += h / 6.0 * (k1t + 2.0 * k2t + 2.0 * k3t + k4t);
            om += h / 6.0 * (k1o + 2.0 * k2o + 2.0 * k3o + k4o);
            t += h;
        }
        out.push(Vec3::new(LENGTH * th.sin(), 0.0, -LENGTH * th.cos()));
    }
    out
}
