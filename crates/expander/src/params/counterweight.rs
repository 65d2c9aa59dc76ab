//! `[[bodies.counterweights]]`: balancing masses fixed to the shaft, an
//! addition beyond the paper (whose machine has none; the default list is
//! empty, so the paper's cases are unchanged).
//!
//! Each counterweight is a point mass, or a small body with its own principal
//! inertia, at a radius from the shaft axis, an axial position and an angle
//! about the shaft. The angle is measured about +z in the shaft frame from
//! the plate's high side: the direction, seen from the axis, of the plate's
//! highest point (where the piston at top dead centre sits; at phi = 0 the
//! ground +y axis, toward piston 1). The model adds the counterweights' mass
//! and inertia to the shaft body (the crate's `balancing` module).

use super::{ensure, finite, triangle_inequality};
use crate::error::short_number;
use serde::{Deserialize, Serialize};

/// One counterweight on the shaft.
/// The most counterweights a parameter set may have (each is one more
/// body of the shaft's inertia sum, and one more set of optimisation
/// variables): as many as the most pistons.
pub const MAX_COUNTERWEIGHTS: usize = 1000;

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Counterweight {
    /// Mass \[kg\] (0 admitted: a counterweight an optimisation may remove).
    pub mass_kg: f64,
    /// Distance of its centre of mass from the shaft axis \[m\].
    pub radius_m: f64,
    /// Axial position of its centre of mass along the shaft, from O \[m\]
    /// (positive toward the cylinder head).
    pub z_m: f64,
    /// Angle about +z from the plate's high side, in the shaft frame \[deg\].
    pub angle_deg: f64,
    /// Principal moments of inertia about its own centre of mass, axes
    /// parallel to the shaft frame's x, y, z [kg m^2]; zero for a point
    /// mass (the default).
    #[serde(default)]
    pub inertia_kgm2: [f64; 3],
}

impl Counterweight {
    /// A point mass.
    pub const fn point(mass_kg: f64, radius_m: f64, z_m: f64, angle_deg: f64) -> Self {
        Self {
            mass_kg,
            radius_m,
            z_m,
            angle_deg,
            inertia_kgm2: [0.0; 3],
        }
    }

    /// Centre of mass in the shaft frame at phi = 0 (the shaft frame is
    /// Rz(phi)) \[m\]: r (-sin beta, cos beta, 0) + z e_z, beta the angle.
    pub fn position_b(&self) -> [f64; 3] {
        let beta = self.angle_deg.to_radians();
        [
            -self.radius_m * beta.sin(),
            self.radius_m * beta.cos(),
            self.z_m,
        ]
    }

    /// Checks every value; `k` is its index in `bodies.counterweights` and
    /// `reach` the largest distance from O inside the machine
    /// (l_pr + R, as for the shaft's centre of mass) \[m\].
    pub fn validate(&self, k: usize, reach: f64) -> Result<(), crate::error::ParamError> {
        let path = |field: &str| format!("bodies.counterweights[{k}].{field}");
        let non_negative = |field: &str, v: f64| {
            finite(&path(field), v)?;
            ensure(v >= 0.0, &path(field), v, "at least 0")
        };
        non_negative("mass_kg", self.mass_kg)?;
        let heaviest = super::MASS_RANGE_KG.1;
        let limit = "at most 1e12 kg (heavier, the solver's matrix mixes scales that \
                     double precision cannot resolve)";
        ensure(
            self.mass_kg <= heaviest,
            &path("mass_kg"),
            self.mass_kg,
            limit,
        )?;
        non_negative("radius_m", self.radius_m)?;
        let inside = format!(
            "at most geometry.rod_length_m + geometry.plate_radius_m = {} m \
             in magnitude (inside the machine)",
            short_number(reach, 12)
        );
        ensure(
            self.radius_m <= reach,
            &path("radius_m"),
            self.radius_m,
            inside.clone(),
        )?;
        finite(&path("z_m"), self.z_m)?;
        ensure(self.z_m.abs() <= reach, &path("z_m"), self.z_m, inside)?;
        finite(&path("angle_deg"), self.angle_deg)?;
        ensure(
            self.angle_deg.abs() <= 1e6,
            &path("angle_deg"),
            self.angle_deg,
            "at most 1e6 deg in magnitude",
        )?;
        let j = self.inertia_kgm2;
        for (i, &ji) in j.iter().enumerate() {
            non_negative(&format!("inertia_kgm2[{i}]"), ji)?;
            let limit = "at most 1e9 kg m^2 (larger, the solver's matrix mixes scales that \
                         double precision cannot resolve)";
            let largest = super::MAX_INERTIA_KGM2;
            ensure(
                ji <= largest,
                &path(&format!("inertia_kgm2[{i}]")),
                ji,
                limit,
            )?;
        }
        triangle_inequality(&path("inertia_kgm2"), j)?;
        Ok(())
    }
}
