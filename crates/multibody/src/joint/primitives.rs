//! The scalar equations the built-in joints are made of (Haug's basic
//! constraints), each with its residual, its Jacobian row and its
//! acceleration right-hand side gamma, for two markers: marker i on body i
//! (the first) and marker j on body j.
//!
//! Names: a vector fixed on body j is `..._of_j_w` (world components);
//! `omega_i_w` is body i's angular velocity.

use super::constraint::{ConstraintInput, ConstraintRows, CoordinateRow, Jac, Need, Row2};
use crate::kinematics::MarkerKin;
use crate::math::{twist_about_z, Real, V3};

/// Coincidence of the two marker origins along a fixed world direction `e_w`:
/// `phi = e . (x_i - x_j)`.
#[inline(always)]
pub fn point_along<S: Real>(
    e_w: &V3<S>,
    mi: &MarkerKin<S>,
    mj: &MarkerKin<S>,
    need: Need,
) -> Row2<S> {
    let mut r = Row2::default();
    if need.gamma() {
        let (wi, wj) = (mi.body.omega_w, mj.body.omega_w);
        let centripetal = wi.cross(&wi.cross(&mi.arm_w)) - wj.cross(&wj.cross(&mj.arm_w));
        r.gamma = -e_w.dot(&centripetal);
    }
    if need.positions() {
        r.phi = e_w.dot(&(mi.point_w - mj.point_w));
    }
    if need.jacobian() {
        r.i = Jac {
            lin_w: *e_w,
            ang_w: mi.arm_w.cross(e_w),
        };
        r.j = Jac {
            lin_w: -e_w,
            ang_w: -mj.arm_w.cross(e_w),
        };
    }
    r
}

/// Perpendicularity of a vector `a` fixed on body j and a vector `b` fixed on
/// body i: `phi = a . b` (Haug's dot-1).
#[inline(always)]
pub fn dot1<S: Real>(
    a_of_j_w: &V3<S>,
    omega_j_w: &V3<S>,
    b_of_i_w: &V3<S>,
    omega_i_w: &V3<S>,
    need: Need,
) -> Row2<S> {
    let mut r = Row2::default();
    if need.gamma() {
        let ad = omega_j_w.cross(a_of_j_w);
        let bd = omega_i_w.cross(b_of_i_w);
        let add = omega_j_w.cross(&ad);
        let bdd = omega_i_w.cross(&bd);
        r.gamma = -(add.dot(b_of_i_w) + (ad.dot(&bd) + ad.dot(&bd)) + a_of_j_w.dot(&bdd));
    }
    if need.positions() {
        r.phi = a_of_j_w.dot(b_of_i_w);
    }
    if need.jacobian() {
        r.i.ang_w = b_of_i_w.cross(a_of_j_w);
        r.j.ang_w = a_of_j_w.cross(b_of_i_w);
    }
    r
}

/// Distance along a vector `a` fixed on body j between the marker origins:
/// `phi = a . (x_i - x_j)` (Haug's dot-2).
#[inline(always)]
pub fn dot2<S: Real>(
    a_of_j_w: &V3<S>,
    mi: &MarkerKin<S>,
    mj: &MarkerKin<S>,
    need: Need,
) -> Row2<S> {
    let mut r = Row2::default();
    let d = mi.point_w - mj.point_w;
    if need.gamma() {
        let (wi, wj) = (mi.body.omega_w, mj.body.omega_w);
        let d_dot = mi.velocity_w() - mj.velocity_w();
        let ad = wj.cross(a_of_j_w);
        let add = wj.cross(&ad);
        let centripetal = wi.cross(&wi.cross(&mi.arm_w)) - wj.cross(&wj.cross(&mj.arm_w));
        r.gamma = -(add.dot(&d) + (ad.dot(&d_dot) + ad.dot(&d_dot)) + a_of_j_w.dot(&centripetal));
    }
    if need.positions() {
        r.phi = a_of_j_w.dot(&d);
    }
    if need.jacobian() {
        r.i = Jac {
            lin_w: *a_of_j_w,
            ang_w: mi.arm_w.cross(a_of_j_w),
        };
        r.j = Jac {
            lin_w: -a_of_j_w,
            ang_w: a_of_j_w.cross(&(d + mj.arm_w)),
        };
    }
    r
}

/// Which body an axis is fixed on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FixedOn {
    /// Body i (the first).
    I,
    /// Body j (the second).
    J,
}

/// The relative rotation rate of body i against body j about an axis `a`
/// fixed on one of them: the velocity row `a . (w_i - w_j)` and its gamma.
#[inline(always)]
pub fn rotation_rate<S: Real>(
    a_w: &V3<S>,
    fixed_on: FixedOn,
    omega_i_w: &V3<S>,
    omega_j_w: &V3<S>,
) -> (Jac<S>, Jac<S>, S) {
    let carrier = match fixed_on {
        FixedOn::I => omega_i_w,
        FixedOn::J => omega_j_w,
    };
    let gamma = -carrier.cross(a_w).dot(&(omega_i_w - omega_j_w));
    (
        Jac {
            lin_w: V3::zeros(),
            ang_w: *a_w,
        },
        Jac {
            lin_w: V3::zeros(),
            ang_w: -a_w,
        },
        gamma,
    )
}

/// The rotation of marker i relative to marker j about z_j (the twist of
/// their relative rotation), with its rate row `z_j . (w_i - w_j)`.
#[inline(always)]
pub fn twist_coordinate<S: Real>(mi: &MarkerKin<S>, mj: &MarkerKin<S>) -> CoordinateRow<S> {
    let rel = mj.rot_wm.transpose() * mi.rot_wm;
    let (i, j, gamma) = rotation_rate(&mj.z_w(), FixedOn::J, &mi.body.omega_w, &mj.body.omega_w);
    CoordinateRow {
        value: twist_about_z(&rel),
        i,
        j,
        gamma,
    }
}

/// The angle about `axis` (fixed on one body) of a vector `b` fixed on the
/// other, measured from `x_ref` toward `y_ref` (both fixed with `axis`, the
/// three right-handed): the universal joint's angles. Its rate is the
/// relative rotation rate about `axis` (`b` perpendicular to `axis`); the
/// sign is that of body i turning against body j.
#[inline(always)]
pub fn arm_angle_coordinate<S: Real>(
    axis_w: &V3<S>,
    x_ref_w: &V3<S>,
    y_ref_w: &V3<S>,
    b_w: &V3<S>,
    fixed_on: FixedOn,
    omega_i_w: &V3<S>,
    omega_j_w: &V3<S>,
) -> CoordinateRow<S> {
    let angle = b_w.dot(y_ref_w).atan2(b_w.dot(x_ref_w));
    let (i, j, gamma) = rotation_rate(axis_w, fixed_on, omega_i_w, omega_j_w);
    CoordinateRow {
        // The arm b is on body i when the axis is on j (it turns with i), on j otherwise.
        value: match fixed_on {
            FixedOn::J => angle,
            FixedOn::I => -angle,
        },
        i,
        j,
        gamma,
    }
}

/// The displacement `a . (x_i - x_j)` along a vector fixed on body j, as a coordinate.
#[inline(always)]
pub fn displacement_coordinate<S: Real>(
    a_of_j_w: &V3<S>,
    mi: &MarkerKin<S>,
    mj: &MarkerKin<S>,
) -> CoordinateRow<S> {
    let r = dot2(a_of_j_w, mi, mj, Need::All);
    CoordinateRow {
        value: r.phi,
        i: r.i,
        j: r.j,
        gamma: r.gamma,
    }
}

/// The world axes as constants.
#[inline(always)]
pub fn world_axes<S: Real>() -> [V3<S>; 3] {
    let (z, o) = (S::zero(), S::one());
    [V3::new(o, z, z), V3::new(z, o, z), V3::new(z, z, o)]
}

/// Marker i and marker j of a two-marker joint at one evaluation, with the
/// equation groups the built-in joints are assembled from.
#[derive(Clone, Copy)]
pub struct MarkerPairKin<'a, S: Real> {
    /// Marker i (on body i, the first).
    pub mi: &'a MarkerKin<S>,
    /// Marker j (on body j, the reference).
    pub mj: &'a MarkerKin<S>,
    /// What to compute.
    pub need: Need,
}

impl<'a, S: Real> MarkerPairKin<'a, S> {
    /// The first two markers of `input`.
    #[inline(always)]
    pub fn of(input: &ConstraintInput<'a, S>) -> Self {
        MarkerPairKin {
            mi: &input.markers[0],
            mj: &input.markers[1],
            need: input.need,
        }
    }

    /// [`dot1`]: `a` fixed on body j perpendicular to `b` fixed on body i.
    #[inline(always)]
    pub fn perpendicular(&self, a_of_j_w: &V3<S>, b_of_i_w: &V3<S>) -> Row2<S> {
        let (wi, wj) = (self.mi.body.omega_w, self.mj.body.omega_w);
        dot1(a_of_j_w, &wj, b_of_i_w, &wi, self.need)
    }

    /// [`dot2`]: the distance between the origins along `a` fixed on body j.
    #[inline(always)]
    pub fn along_j(&self, a_of_j_w: &V3<S>) -> Row2<S> {
        dot2(a_of_j_w, self.mi, self.mj, self.need)
    }

    /// Rows `first..first + 3`: the origins coincide along world x, y, z.
    #[inline(always)]
    pub fn put_origins_coincide(&self, rows: &mut ConstraintRows<S>, first: usize) {
        let [ex, ey, ez] = world_axes::<S>();
        rows.put(first, &point_along(&ex, self.mi, self.mj, self.need));
        rows.put(first + 1, &point_along(&ey, self.mi, self.mj, self.need));
        rows.put(first + 2, &point_along(&ez, self.mi, self.mj, self.need));
    }

    /// Rows `first`, `first + 1`: origin i on axis z_j (along x_j, along y_j).
    #[inline(always)]
    pub fn put_origin_on_z_axis(&self, rows: &mut ConstraintRows<S>, first: usize) {
        rows.put(first, &self.along_j(&self.mj.x_w()));
        rows.put(first + 1, &self.along_j(&self.mj.y_w()));
    }

    /// Rows `first`, `first + 1`: z_i parallel to z_j (z_i perpendicular to
    /// x_j and to y_j).
    #[inline(always)]
    pub fn put_z_axes_parallel(&self, rows: &mut ConstraintRows<S>, first: usize) {
        rows.put(first, &self.perpendicular(&self.mj.x_w(), &self.mi.z_w()));
        rows.put(
            first + 1,
            &self.perpendicular(&self.mj.y_w(), &self.mi.z_w()),
        );
    }

    /// Row `first`: no twist about z (y_i perpendicular to x_j).
    #[inline(always)]
    pub fn put_no_twist(&self, rows: &mut ConstraintRows<S>, first: usize) {
        rows.put(first, &self.perpendicular(&self.mj.x_w(), &self.mi.y_w()));
    }

    /// Rows `first..first + 3`: the same orientation of both markers (z axes
    /// parallel, then no twist).
    #[inline(always)]
    pub fn put_same_orientation(&self, rows: &mut ConstraintRows<S>, first: usize) {
        self.put_z_axes_parallel(rows, first);
        self.put_no_twist(rows, first + 2);
    }

    /// [`displacement_coordinate`] along `a` fixed on body j.
    #[inline(always)]
    pub fn displacement(&self, a_of_j_w: &V3<S>) -> CoordinateRow<S> {
        displacement_coordinate(a_of_j_w, self.mi, self.mj)
    }

    /// [`twist_coordinate`]: the rotation of marker i about z_j.
    #[inline(always)]
    pub fn twist(&self) -> CoordinateRow<S> {
        twist_coordinate(self.mi, self.mj)
    }

    /// [`arm_angle_coordinate`] about the z axis of the marker on the body
    /// `axis_on` (from its x axis toward its y axis) of the other marker's
    /// z axis: the universal joint's angles.
    #[inline(always)]
    pub fn arm_angle(&self, axis_on: FixedOn) -> CoordinateRow<S> {
        let (axis, arm) = match axis_on {
            FixedOn::J => (self.mj, self.mi),
            FixedOn::I => (self.mi, self.mj),
        };
        arm_angle_coordinate(
            &axis.z_w(),
            &axis.x_w(),
            &axis.y_w(),
            &arm.z_w(),
            axis_on,
            &self.mi.body.omega_w,
            &self.mj.body.omega_w,
        )
    }
}
