//! A planar double pendulum of two rods with revolute joints, released at
//! rest from 1.3 and 2.4 rad off the downward vertical (a chaotic, fast
//! motion), optionally driven at its first joint.
#![allow(dead_code)]

use multibody::math::frame_from_z_axis;
use multibody::{
    Body, DrivenCoordinate, ForceElement, Model, ModelBuilder, MotionProfile, Rot, Vec3,
};

/// Gravity [m/s^2], along -z.
pub const G: f64 = 9.81;

/// The double pendulum.
pub fn double_pendulum() -> Model {
    double_pendulum_with(None)
}

/// The double pendulum, with an optional driver on its first joint.
pub fn double_pendulum_with(driver: Option<MotionProfile>) -> Model {
    builder(driver).0.build().unwrap()
}

/// The double pendulum with a spring-damper (200 N/m, 2 N s/m, free length
/// 0.3 m) from the second rod's far end to a ground point beside the pivot.
pub fn double_pendulum_with_spring() -> Model {
    let (mut b, rod2) = builder(None);
    let end = b
        .add_marker("rod2_end", rod2, Vec3::new(0.2, 0.0, 0.0), Rot::identity())
        .unwrap();
    let post = b
        .add_marker(
            "post",
            b.ground(),
            Vec3::new(0.4, 0.0, 0.0),
            Rot::identity(),
        )
        .unwrap();
    b.add_force(
        "spring",
        ForceElement::SpringDamper {
            marker_i: end,
            marker_j: post,
            stiffness: 200.0,
            damping: 2.0,
            free_length: 0.3,
        },
    )
    .unwrap();
    b.build().unwrap()
}

/// The builder of the double pendulum and its second rod.
fn builder(driver: Option<MotionProfile>) -> (ModelBuilder, multibody::BodyId) {
    let mut b = ModelBuilder::new();
    b.gravity(Vec3::new(0.0, 0.0, -G));
    let axis = frame_from_z_axis(&Vec3::y());
    let (l1, l2) = (0.5, 0.4);
    let (a1, a2) = (1.3f64, 2.4f64);
    let d1 = Vec3::new(a1.sin(), 0.0, -a1.cos());
    let d2 = Vec3::new(a2.sin(), 0.0, -a2.cos());
    let c1 = 0.5 * l1 * d1;
    let c2 = l1 * d1 + 0.5 * l2 * d2;
    let b1 = b
        .add_body(Body::new("rod1", 1.0, [0.021, 0.021, 0.001]).at(c1, Rot::identity()))
        .unwrap();
    let b2 = b
        .add_body(Body::new("rod2", 0.7, [0.01, 0.01, 0.0007]).at(c2, Rot::identity()))
        .unwrap();
    let g0 = b.add_marker("g0", b.ground(), Vec3::zeros(), axis).unwrap();
    let m1a = b.add_marker("m1a", b1, -c1, axis).unwrap();
    let m1b = b.add_marker("m1b", b1, l1 * d1 - c1, axis).unwrap();
    let m2a = b.add_marker("m2a", b2, l1 * d1 - c2, axis).unwrap();
    let j1 = b.revolute("j1", m1a, g0).unwrap();
    b.revolute("j2", m2a, m1b).unwrap();
    if let Some(profile) = driver {
        b.add_driver("shoulder", j1, DrivenCoordinate::Rotation, profile)
            .unwrap();
    }
    (b, b2)
}
