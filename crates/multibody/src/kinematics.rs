//! World kinematics of bodies and markers at one state, generic over the
//! scalar so that constraints evaluated on them can be differentiated.
//!
//! Names carry frames: `_w` world components. A rotation matrix `rot_ab`
//! maps frame-b components to frame-a components.

use crate::math::{cst3, Real, M3, V3};

/// Kinematics of one body (or the ground) in world components.
#[derive(Debug, Clone, Copy)]
pub struct BodyKin<S: Real> {
    /// Centre of mass [m].
    pub position_w: V3<S>,
    /// Orientation, body to world.
    pub rot_wb: M3<S>,
    /// Centre-of-mass velocity [m/s].
    pub velocity_w: V3<S>,
    /// Angular velocity [rad/s].
    pub omega_w: V3<S>,
}

impl<S: Real> BodyKin<S> {
    /// The ground: at rest, at the origin, axes of the world.
    pub fn ground() -> Self {
        BodyKin {
            position_w: V3::zeros(),
            rot_wb: M3::identity(),
            velocity_w: V3::zeros(),
            omega_w: V3::zeros(),
        }
    }

    /// Velocity of the material point at world arm `arm_w` from the centre of mass.
    #[inline(always)]
    pub fn point_velocity_w(&self, arm_w: &V3<S>) -> V3<S> {
        self.velocity_w + self.omega_w.cross(arm_w)
    }
}

impl BodyKin<f64> {
    /// The ground, as a constant.
    pub const GROUND: BodyKin<f64> = BodyKin {
        position_w: V3::new(0.0, 0.0, 0.0),
        rot_wb: M3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
        velocity_w: V3::new(0.0, 0.0, 0.0),
        omega_w: V3::new(0.0, 0.0, 0.0),
    };
}

/// A marker frame on a body, in world components.
#[derive(Debug, Clone, Copy)]
pub struct MarkerKin<S: Real> {
    /// The kinematics of the body the marker is fixed on.
    pub body: BodyKin<S>,
    /// Arm from the body's centre of mass to the marker origin [m].
    pub arm_w: V3<S>,
    /// The marker origin [m].
    pub point_w: V3<S>,
    /// The marker axes as columns: marker to world.
    pub rot_wm: M3<S>,
}

impl<S: Real> MarkerKin<S> {
    /// The marker frame from its body's kinematics and its placement on the
    /// body: origin `position_b` from the centre of mass and orientation
    /// `rot_bm` (marker to body), both in the body frame.
    #[inline(always)]
    pub fn new(body: BodyKin<S>, position_b: &V3<S>, rot_bm: &M3<S>) -> Self {
        MarkerKin {
            rot_wm: body.rot_wb * rot_bm,
            ..Self::origin_only(body, position_b)
        }
    }

    /// As [`MarkerKin::new`] without the axes (left NaN, so that a use shows
    /// as a non-finite residual): for constraints on the origin alone.
    #[inline(always)]
    pub fn origin_only(body: BodyKin<S>, position_b: &V3<S>) -> Self {
        let arm_w = body.rot_wb * position_b;
        MarkerKin {
            body,
            arm_w,
            point_w: body.position_w + arm_w,
            rot_wm: M3::from_element(S::cst(f64::NAN)),
        }
    }

    /// A marker at the ground's origin with the world axes.
    pub fn ground_origin() -> Self {
        Self::new(
            BodyKin::ground(),
            &cst3(&crate::math::Vec3::zeros()),
            &M3::identity(),
        )
    }

    /// The marker's x axis (world).
    #[inline(always)]
    pub fn x_w(&self) -> V3<S> {
        self.rot_wm.column(0).into()
    }
    /// The marker's y axis (world).
    #[inline(always)]
    pub fn y_w(&self) -> V3<S> {
        self.rot_wm.column(1).into()
    }
    /// The marker's z axis (world).
    #[inline(always)]
    pub fn z_w(&self) -> V3<S> {
        self.rot_wm.column(2).into()
    }
    /// Velocity of the material point at the marker origin [m/s].
    #[inline(always)]
    pub fn velocity_w(&self) -> V3<S> {
        self.body.point_velocity_w(&self.arm_w)
    }
}
