//! Shaft counterweights: the mass properties of the shaft with its
//! counterweights, and the load they put on the shaft bearing.
//!
//! The counterweights are added to the shaft body itself (mass, centre of
//! mass and inertia tensor, by the parallel-axis theorem) rather than welded
//! to it as bodies of their own. The joint list, and so every output column,
//! stays that of the paper's machine; and the shaft bearing carries the
//! counterweights' loads exactly as the real bearing of a shaft with bolted-on
//! masses does. The other joints' reactions do not change at all: the
//! shaft's motion is prescribed, and the plate, rods and pistons alone fix
//! the plate bearing, gear, ball and cylinder reactions (their 61 equations
//! in 61 unknowns do not contain the shaft's mass), so only the shaft's own
//! Newton-Euler equations, which give the shaft bearing and the brake, see
//! the counterweights.
//!
//! The load: a counterweight of mass m at r_b = (-r sin beta, r cos beta, z)
//! in the shaft frame Rz(phi), at constant speed omega, has the acceleration
//! -omega^2 r e(phi + beta + 90 deg) and weight -m g e_z. The bearing must
//! supply m (a - g_vec) at its centre, whose moment about O is
//!
//!   r_w x m (a - g_vec) = -m r (g + omega^2 z) e(phi + beta + 180 deg)
//!                       =  m r (g + omega^2 z) e(phi + beta),
//!
//! with e(a) = (cos a, sin a, 0): a pure first harmonic turning with the
//! shaft; its own principal inertia with axes parallel to the shaft's adds
//! omega x (J omega) = 0 (J omega is along e_z). In complex form
//! (M_x + i M_y) the counterweights add sum_k m_k r_k (g + omega^2 z_k)
//! e^{i beta_k} times e^{i phi} to the shaft bearing's moment, and
//! sum_k m_k r_k omega^2 i e^{i beta_k} e^{i phi} to its force (plus the weight
//! sum_k m_k g along +z). See docs/design-studies.md for the balancing
//! condition that follows.

use crate::params::Counterweight;
use multibody::math::Mat3;
use multibody::Vec3;

/// Mass, centre of mass and inertia (about that centre, body axes) of a rigid body.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassProperties {
    /// Mass \[kg\].
    pub mass_kg: f64,
    /// Centre of mass in the body's reference frame \[m\].
    pub com_b: Vec3,
    /// Inertia tensor about the centre of mass [kg m^2].
    pub inertia_b: Mat3,
}

/// The parallel-axis term m (|d|^2 I - d d^T) of a mass m at offset d from a point.
fn parallel_axis(mass_kg: f64, d: Vec3) -> Mat3 {
    mass_kg * (Mat3::identity() * d.norm_squared() - d * d.transpose())
}

impl MassProperties {
    /// The body with `counterweights` fixed to it (positions in its reference
    /// frame). With no counterweight it is returned unchanged, bit for bit.
    pub fn with_counterweights(self, counterweights: &[Counterweight]) -> Self {
        if counterweights.is_empty() {
            return self;
        }
        let parts: Vec<(f64, Vec3, Mat3)> =
            std::iter::once((self.mass_kg, self.com_b, self.inertia_b))
                .chain(counterweights.iter().map(|c| {
                    (
                        c.mass_kg,
                        Vec3::from(c.position_b()),
                        Mat3::from_diagonal(&Vec3::from(c.inertia_kgm2)),
                    )
                }))
                .collect();
        let mass_kg: f64 = parts.iter().map(|p| p.0).sum();
        let com_b = parts.iter().map(|p| p.0 * p.1).sum::<Vec3>() / mass_kg;
        let inertia_b = parts
            .iter()
            .map(|&(m, at, j)| j + parallel_axis(m, at - com_b))
            .sum();
        MassProperties {
            mass_kg,
            com_b,
            inertia_b,
        }
    }
}

/// The first harmonic (complex amplitude of e^{i phi}, as (re, im) = (x, y)
/// at phi = 0) that `counterweights` add to the shaft bearing's moment ON the
/// shaft BY the ground about O, at constant speed `omega_rad_s` with gravity
/// `gravity_mps2` along -z [N m]: sum m r (g + omega^2 z) e^{i beta}.
pub fn bearing_moment_harmonic_nm(
    counterweights: &[Counterweight],
    omega_rad_s: f64,
    gravity_mps2: f64,
) -> [f64; 2] {
    counterweights.iter().fold([0.0, 0.0], |[x, y], c| {
        let beta = c.angle_deg.to_radians();
        let k = c.mass_kg * c.radius_m * (gravity_mps2 + omega_rad_s * omega_rad_s * c.z_m);
        [x + k * beta.cos(), y + k * beta.sin()]
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The combined tensor against the inertia summed point by point: a body
    /// made of point masses, split into a "shaft" and "counterweights".
    #[test]
    fn combined_properties_are_those_of_the_union() {
        let points = [
            (0.7, Vec3::new(0.0, 0.0, 0.01)),
            (0.4, Vec3::new(0.03, -0.02, 0.1)),
            (0.2, Vec3::new(-0.05, 0.01, -0.08)),
        ];
        let union = |pts: &[(f64, Vec3)]| {
            let m: f64 = pts.iter().map(|p| p.0).sum();
            let c = pts.iter().map(|p| p.0 * p.1).sum::<Vec3>() / m;
            let j: Mat3 = pts.iter().map(|&(mi, p)| parallel_axis(mi, p - c)).sum();
            (m, c, j)
        };
        // the "shaft" is the first point with a small inertia of its own
        let own = Mat3::from_diagonal(&Vec3::new(2e-4, 2e-4, 1e-4));
        let shaft = MassProperties {
            mass_kg: points[0].0,
            com_b: points[0].1,
            inertia_b: own,
        };
        // counterweights at the other two points, given by radius, z and angle
        let cws: Vec<Counterweight> = points[1..]
            .iter()
            .map(|&(m, p)| {
                let r = p.x.hypot(p.y);
                // position_b = r (-sin beta, cos beta): beta = atan2(-x, y)
                let beta = (-p.x).atan2(p.y).to_degrees();
                Counterweight::point(m, r, p.z, beta)
            })
            .collect();
        for (c, &(_, p)) in cws.iter().zip(&points[1..]) {
            let at = Vec3::from(c.position_b());
            assert!((at - p).norm() < 1e-15, "{at} {p}");
        }
        let got = shaft.with_counterweights(&cws);
        let (m, c, j) = union(&points);
        assert!((got.mass_kg - m).abs() < 1e-15);
        assert!((got.com_b - c).norm() < 1e-15);
        assert!((got.inertia_b - (j + own)).abs().max() < 1e-15);
        // and none: the same bits
        assert_eq!(shaft.with_counterweights(&[]), shaft);
    }

    /// The moment of a counterweight's d'Alembert force about O, computed as
    /// a cross product, against the harmonic's closed form.
    #[test]
    fn bearing_harmonic_is_the_counterweights_dalembert_moment() {
        let (omega, g) = (300.0, 9.81);
        let cws = [
            Counterweight::point(0.3, 0.04, 0.12, 20.0),
            Counterweight::point(0.5, 0.03, -0.07, 200.0),
        ];
        let [hx, hy] = bearing_moment_harmonic_nm(&cws, omega, g);
        for phi in [0.0f64, 0.4, 2.5] {
            let rot = nalgebra::Rotation3::from_axis_angle(&Vec3::z_axis(), phi);
            let mut moment = Vec3::zeros();
            for c in &cws {
                let p = rot * Vec3::from(c.position_b());
                let a = -omega * omega * Vec3::new(p.x, p.y, 0.0);
                moment += p.cross(&(c.mass_kg * (a + Vec3::new(0.0, 0.0, g))));
            }
            // M_x + i M_y = (hx + i hy) e^{i phi}
            let (re, im) = (
                hx * phi.cos() - hy * phi.sin(),
                hx * phi.sin() + hy * phi.cos(),
            );
            assert!((moment.x - re).abs() < 1e-12 * moment.norm(), "{moment}");
            assert!((moment.y - im).abs() < 1e-12 * moment.norm(), "{moment}");
            assert!(moment.z.abs() < 1e-12 * moment.norm());
        }
    }
}
