//! Small geometric helpers shared by joints, forces and analyses, and the
//! scalar type of evaluations ([`real`]).
//!
//! Conventions: `Vec3` columns; a rotation named `rot_ab` maps frame-b
//! components to frame-a components (`rot_wb`: body to world), as a unit
//! quaternion ([`Rot`]) or a matrix.

pub mod real;
pub mod table;

use nalgebra::{Matrix3, UnitQuaternion, Vector3};
pub use real::{cst3, cst33, lane3, mul3, norm3, re3, scale3, Dual, Real, LANES, M3, V3};
pub use table::{Interpolation, Table, TableError};

/// A 3-vector of `f64`.
pub type Vec3 = Vector3<f64>;
/// A 3x3 matrix of `f64`.
pub type Mat3 = Matrix3<f64>;
/// A rotation (body -> world when it is a body's orientation).
pub type Rot = UnitQuaternion<f64>;

/// Wraps an angle into (-pi, pi].
pub fn wrap_angle(angle: f64) -> f64 {
    let two_pi = std::f64::consts::TAU;
    let mut a = angle % two_pi;
    if a <= -std::f64::consts::PI {
        a += two_pi;
    } else if a > std::f64::consts::PI {
        a -= two_pi;
    }
    a
}

/// The twist angle of rotation `q` about the unit axis `axis` (expressed in the
/// same frame as `q`'s vector part), in (-pi, pi]: the angle of the twist part of
/// a swing-twist decomposition. For a rotation purely about `axis` it is the
/// rotation angle.
pub fn twist_angle(q: &Rot, axis: &Vec3) -> f64 {
    let q = q.quaternion();
    let s = q.imag().dot(axis);
    wrap_angle(2.0 * s.atan2(q.w))
}

/// The exponential map: rotation by the rotation vector `theta` (angle times unit axis).
pub fn exp_rotation(theta: &Vec3) -> Rot {
    UnitQuaternion::from_scaled_axis(*theta)
}

/// `true` when every component is finite.
pub fn finite3(v: &Vec3) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// `true` when every entry is finite.
pub fn finite33(m: &Mat3) -> bool {
    m.iter().all(|x| x.is_finite())
}

/// The twist angle about z of a rotation matrix `rot`, in (-pi, pi]: the
/// angle of the twist part of its swing-twist decomposition about z, the
/// rotation angle for a rotation about z. Generic, so that the exact
/// derivative is available.
pub fn twist_about_z<S: Real>(rot: &M3<S>) -> S {
    (rot[(1, 0)] - rot[(0, 1)]).atan2(rot[(0, 0)] + rot[(1, 1)])
}

/// The value of an angle that continues `previous` (an unwrapped angle)
/// with the wrapped reading `raw`: `previous + wrap(raw - previous)`.
pub fn unwrap_from(previous: f64, raw: f64) -> f64 {
    previous + wrap_angle(raw - previous)
}

/// The skew-symmetric matrix of `v`: `skew(v) x = v x x`.
pub fn skew<S: Real>(v: &V3<S>) -> M3<S> {
    let z = S::zero();
    M3::new(z, -v.z, v.y, v.z, z, -v.x, -v.y, v.x, z)
}

/// A unit vector orthogonal to `a` (which must be unit length).
pub fn any_orthogonal(a: &Vec3) -> Vec3 {
    let trial = if a.x.abs() < 0.9 {
        Vec3::x()
    } else {
        Vec3::y()
    };
    a.cross(&trial).normalize()
}

/// The rotation whose z axis is the unit vector `z` (x chosen arbitrarily but
/// deterministically): useful to build a marker from an axis.
pub fn frame_from_z_axis(z: &Vec3) -> Rot {
    let z = z.normalize();
    let x = any_orthogonal(&z);
    let y = z.cross(&x);
    let m = Mat3::from_columns(&[x, y, z]);
    UnitQuaternion::from_rotation_matrix(&nalgebra::Rotation3::from_matrix_unchecked(m))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_is_in_range() {
        for k in -20..20 {
            let a = 0.37 + k as f64 * 1.1;
            let w = wrap_angle(a);
            assert!(w > -std::f64::consts::PI && w <= std::f64::consts::PI);
            assert!(
                ((a - w) / std::f64::consts::TAU).fract().abs() < 1e-12
                    || ((a - w) / std::f64::consts::TAU).fract().abs() > 1.0 - 1e-12
            );
        }
    }

    #[test]
    fn twist_of_pure_rotation() {
        let axis = Vec3::new(1.0, 2.0, 2.0).normalize();
        for angle in [-3.0, -1.0, 0.0, 0.5, 3.1] {
            let q = UnitQuaternion::from_scaled_axis(axis * angle);
            assert!((twist_angle(&q, &axis) - angle).abs() < 1e-12);
        }
    }

    #[test]
    fn matrix_twist_equals_quaternion_twist() {
        for (axis, angle) in [
            (Vec3::new(0.3, -0.2, 0.9), 2.0),
            (Vec3::new(1.0, 0.0, 0.0), 0.4),
            (Vec3::new(0.1, 0.8, -0.5), -2.9),
        ] {
            let q = UnitQuaternion::from_scaled_axis(axis.normalize() * angle);
            let m = q.to_rotation_matrix().into_inner();
            assert!((twist_angle(&q, &Vec3::z()) - twist_about_z(&m)).abs() < 1e-14);
        }
    }

    #[test]
    fn frame_from_axis_is_proper() {
        let z = Vec3::new(0.3, -0.4, 0.8).normalize();
        let r = frame_from_z_axis(&z);
        assert!((r * Vec3::z() - z).norm() < 1e-12);
    }
}
