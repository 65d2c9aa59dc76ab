//! A spatial slider-crank in the xy plane without redundant equations:
//! crank revolute to ground about z (5), crank-rod ball (3), rod-slider
//! universal (4), slider prismatic along x (5): 17 equations for 18
//! coordinates, one freedom left for a driver.

use multibody::math::frame_from_z_axis;
use multibody::{Body, BodyId, JointId, JointKind, MarkerId, ModelBuilder, Rot, Vec3};

/// Adds a two-marker joint called `name` between `markers` (on `bodies`).
pub type MakeJoint = fn(&mut ModelBuilder, &str, [MarkerId; 2], [BodyId; 2]) -> JointId;

/// How the crank pin (a revolute) and the crank-rod joint (a ball) are made.
pub struct PinJoints {
    pub revolute: MakeJoint,
    pub ball: MakeJoint,
}

/// The built-in shortcuts.
pub const BUILT_IN: PinJoints = PinJoints {
    revolute: |b, name, m, _| b.revolute(name, m[0], m[1]).unwrap(),
    ball: |b, name, m, _| b.ball(name, m[0], m[1]).unwrap(),
};

/// The rod's mass [kg] and its moment of inertia about its centre of mass
/// across its length (y and z) [kg m^2]; along it, 1e-4 kg m^2.
pub struct Rod {
    pub mass: f64,
    pub inertia: f64,
}

/// The rod of [`slider_crank`].
pub const ROD: Rod = Rod {
    mass: 0.8,
    inertia: 8e-3,
};

/// The builder (no driver yet), the joints, and the slider's marker.
pub struct SliderCrank {
    pub builder: ModelBuilder,
    pub crank_pin: JointId,
    pub crank_rod: JointId,
    pub rod_slider: JointId,
    pub slide: JointId,
    /// On the slider at its centre of mass, z along world x.
    pub slider_marker: MarkerId,
    /// Slider position at the start [m].
    pub x0: f64,
}

/// Crank `r`, rod `l`, crank angle `th` at the start (away from the dead
/// centres, which are singular). The crank-pin marker on the crank is aligned
/// with the ground's, so the joint angle starts at 0 (`crank_marker_rot` lets
/// a caller choose otherwise).
pub fn slider_crank(r: f64, l: f64, th: f64, gravity: Vec3, crank_marker_rot: Rot) -> SliderCrank {
    slider_crank_with(r, l, th, gravity, crank_marker_rot, &BUILT_IN)
}

/// As [`slider_crank`], with the crank pin and the crank-rod joint made by `pins`.
pub fn slider_crank_with(
    r: f64,
    l: f64,
    th: f64,
    gravity: Vec3,
    crank_marker_rot: Rot,
    pins: &PinJoints,
) -> SliderCrank {
    slider_crank_of(r, l, th, gravity, crank_marker_rot, &ROD, pins)
}

/// As [`slider_crank_with`], with the rod `rod`.
pub fn slider_crank_of(
    r: f64,
    l: f64,
    th: f64,
    gravity: Vec3,
    crank_marker_rot: Rot,
    rod: &Rod,
    pins: &PinJoints,
) -> SliderCrank {
    let mut b = ModelBuilder::new();
    b.gravity(gravity);
    let tip = Vec3::new(r * th.cos(), r * th.sin(), 0.0);
    let x0 = r * th.cos() + (l * l - (r * th.sin()).powi(2)).sqrt();
    let beta = -(r * th.sin() / l).asin();
    let crank_rot = Rot::from_scaled_axis(Vec3::new(0.0, 0.0, th));
    let crank = b
        .add_body(Body::new("crank", 1.0, [1e-3, 1e-3, 2e-3]).at(0.5 * tip, crank_rot))
        .unwrap();
    let rod_rot = Rot::from_scaled_axis(Vec3::new(0.0, 0.0, beta));
    let rod_body = b
        .add_body(
            Body::new("rod", rod.mass, [1e-4, rod.inertia, rod.inertia])
                .at(0.5 * (tip + Vec3::new(x0, 0.0, 0.0)), rod_rot),
        )
        .unwrap();
    let slider = b
        .add_body(
            Body::new("slider", 2.0, [1e-3, 1e-3, 1e-3])
                .at(Vec3::new(x0, 0.0, 0.0), Rot::identity()),
        )
        .unwrap();
    let g0 = b
        .add_marker("g0", b.ground(), Vec3::zeros(), Rot::identity())
        .unwrap();
    let c0 = b
        .add_marker("c0", crank, Vec3::new(-0.5 * r, 0.0, 0.0), crank_marker_rot)
        .unwrap();
    let c1 = b
        .add_marker("c1", crank, Vec3::new(0.5 * r, 0.0, 0.0), Rot::identity())
        .unwrap();
    let r0 = b
        .add_marker(
            "r0",
            rod_body,
            Vec3::new(-0.5 * l, 0.0, 0.0),
            Rot::identity(),
        )
        .unwrap();
    // The universal's arms: z of the rod marker (world z) and z of the slider marker (world x).
    let r1 = b
        .add_marker(
            "r1",
            rod_body,
            Vec3::new(0.5 * l, 0.0, 0.0),
            rod_rot.inverse(),
        )
        .unwrap();
    let s0 = b
        .add_marker("s0", slider, Vec3::zeros(), frame_from_z_axis(&Vec3::x()))
        .unwrap();
    let gx = b
        .add_marker(
            "gx",
            b.ground(),
            Vec3::zeros(),
            frame_from_z_axis(&Vec3::x()),
        )
        .unwrap();
    let crank_pin = (pins.revolute)(&mut b, "crank_pin", [c0, g0], [crank, BodyId::GROUND]);
    let crank_rod = (pins.ball)(&mut b, "crank_rod", [r0, c1], [rod_body, crank]);
    let rod_slider = b
        .add_joint("rod_slider", JointKind::Universal, r1, s0)
        .unwrap();
    let slide = b.prismatic("slide", s0, gx).unwrap();
    SliderCrank {
        builder: b,
        crank_pin,
        crank_rod,
        rod_slider,
        slide,
        slider_marker: s0,
        x0,
    }
}
