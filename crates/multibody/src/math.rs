//! Small geometric helpers shared by joints, forces and analyses.
//!
//! Conventions: `Vec3` columns, rotations as unit quaternions that map body (or
//! marker) coordinates to world coordinates.

use nalgebra::{Matrix3, UnitQuaternion, Vector3};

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
    fn frame_from_axis_is_proper() {
        let z = Vec3::new(0.3, -0.4, 0.8).normalize();
        let r = frame_from_z_axis(&z);
        assert!((r * Vec3::z() - z).norm() < 1e-12);
    }
}
