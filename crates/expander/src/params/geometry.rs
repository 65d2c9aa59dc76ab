//! `[geometry]`: the mechanism's dimensions (the paper's Fig. 4 and section 4.2).
//! The derived quantities (y_cyl resolved, rod offset, stroke, ...) are in
//! `expander::geometry::ExpanderGeometry`, which is made from these.

use super::{ensure, finite, positive};
use crate::error::{short_number, ParamError};
use serde::{Deserialize, Serialize};

/// Upper limit of `geometry.piston_count`.
pub const MAX_PISTON_COUNT: usize = 1000;

/// Geometry of the mechanism.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GeometryParams {
    /// l_pr, distance between a rod's two ball centres \[m\], at most 1000 R. Default 0.2.
    pub rod_length_m: f64,
    /// alpha, tilt of the plate bearing axis against the shaft, in [1e-6, 90)
    /// \[deg\]. Default 20.
    pub tilt_deg: f64,
    /// R, radius of the plate ball circle \[m\]. Default 0.0585.
    pub plate_radius_m: f64,
    /// R_c / R, the gear's pitch radius over the plate radius, in [0.01, 100].
    /// Default 1.5.
    /// **Assumed** meaning of the paper's R_c: the pitch radius of the bevel pair.
    pub pitch_radius_factor: f64,
    /// y_cyl, distance of the cylinder axes from the shaft axis \[m\].
    /// `None` (the default) means the paper's eq. 2 value R (1 + cos alpha) / 2,
    /// for which the pistons move harmonically and the rods keep a constant
    /// deflection. In TOML, leave the key out for `None`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cylinder_radius_m: Option<f64>,
    /// z of the shaft's centre of mass in the world frame \[m\], at most
    /// l_pr + R from O (inside the machine). Default 0 (**assumed**: at O, the plate centre).
    pub shaft_com_z_m: f64,
    /// z of the plate's centre of mass along its axis, from O \[m\], at most R
    /// (inside the plate). Default 0 (**assumed**: at O; then the machine is
    /// fully mass-balanced).
    pub plate_com_z_m: f64,
    /// Position of a rod's centre of mass between its plate ball (0) and its
    /// piston ball (1). Default 0.5 (**assumed**: mid-length).
    pub rod_com_fraction: f64,
    /// Number of pistons N, evenly spaced, in [1, 1000]. Default 5. The model's checks
    /// (constant kinetic energy, zero brake torque without steam) rely on N >= 3.
    pub piston_count: usize,
}

impl Default for GeometryParams {
    fn default() -> Self {
        Self {
            rod_length_m: 0.2,
            tilt_deg: 20.0,
            plate_radius_m: 0.0585,
            pitch_radius_factor: 1.5,
            cylinder_radius_m: None,
            shaft_com_z_m: 0.0,
            plate_com_z_m: 0.0,
            rod_com_fraction: 0.5,
            piston_count: 5,
        }
    }
}

impl GeometryParams {
    /// alpha \[rad\].
    pub fn tilt_rad(&self) -> f64 {
        self.tilt_deg.to_radians()
    }

    /// Checks every limit (errors name the TOML path). `max_rod_offset_m`
    /// gives the rod's largest lateral offset over a revolution for these
    /// dimensions (`ExpanderGeometry::max_rod_offset_m`, a derived quantity
    /// of the layer above), which the rod must exceed.
    pub fn validate(
        &self,
        max_rod_offset_m: impl FnOnce(&GeometryParams) -> f64,
    ) -> Result<(), ParamError> {
        let g = self;
        for (name, v) in [
            ("geometry.rod_length_m", g.rod_length_m),
            ("geometry.tilt_deg", g.tilt_deg),
            ("geometry.plate_radius_m", g.plate_radius_m),
            ("geometry.pitch_radius_factor", g.pitch_radius_factor),
            ("geometry.shaft_com_z_m", g.shaft_com_z_m),
            ("geometry.plate_com_z_m", g.plate_com_z_m),
            ("geometry.rod_com_fraction", g.rod_com_fraction),
        ] {
            finite(name, v)?;
        }
        if let Some(y) = g.cylinder_radius_m {
            positive("geometry.cylinder_radius_m", y)?;
        }
        let tilt =
            "in [1e-6, 90) deg (at 0 the plate has no stroke and the pitch point is undefined)";
        ensure(
            g.tilt_deg >= 1e-6 && g.tilt_deg < 90.0,
            "geometry.tilt_deg",
            g.tilt_deg,
            tilt,
        )?;
        positive("geometry.plate_radius_m", g.plate_radius_m)?;
        let (factor, r) = (g.pitch_radius_factor, g.plate_radius_m);
        let limit = "in [0.01, 100] (a pitch point nearer a gear axis or farther out makes \
                     no gear pair of this plate)";
        ensure(
            (0.01..=100.0).contains(&factor),
            "geometry.pitch_radius_factor",
            factor,
            limit,
        )?;
        let (l, longest) = (g.rod_length_m, 1000.0 * r);
        positive("geometry.rod_length_m", l)?;
        let limit = format!(
            "at most 1000 geometry.plate_radius_m = {} m",
            short_number(longest, 12)
        );
        ensure(l <= longest, "geometry.rod_length_m", l, limit)?;
        let offset = max_rod_offset_m(g);
        let limit = format!(
            "greater than the rod's largest lateral offset {} m \
             (d = R (1 - cos alpha) / 2 plus |y_cyl - R (1 + cos alpha) / 2|)",
            short_number(offset, 12)
        );
        ensure(l > offset, "geometry.rod_length_m", l, limit)?;
        let (z, reach) = (g.shaft_com_z_m, l + r);
        let limit = format!(
            "at most geometry.rod_length_m + geometry.plate_radius_m = {} m \
             from O in magnitude (inside the machine)",
            short_number(reach, 12)
        );
        ensure(z.abs() <= reach, "geometry.shaft_com_z_m", z, limit)?;
        let z = g.plate_com_z_m;
        let limit = format!(
            "at most geometry.plate_radius_m = {} m from O in magnitude (inside the plate)",
            short_number(r, 12)
        );
        ensure(z.abs() <= r, "geometry.plate_com_z_m", z, limit)?;
        let f = g.rod_com_fraction;
        ensure(
            (0.0..=1.0).contains(&f),
            "geometry.rod_com_fraction",
            f,
            "in [0, 1]",
        )?;
        let n = g.piston_count;
        let limit = format!("in [1, {MAX_PISTON_COUNT}]");
        ensure(
            (1..=MAX_PISTON_COUNT).contains(&n),
            "geometry.piston_count",
            n as f64,
            limit,
        )
    }
}
