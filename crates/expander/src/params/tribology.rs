//! `[tribology]`: the geometry of the contact interfaces and their friction
//! coefficients. The paper gives none of these: every dimension is
//! **assumed** (a plausible design of the paper's machine, to be replaced by
//! the drawing's), and every coefficient is 0 by default, which leaves
//! friction out of the model altogether (the paper's cases).
//!
//! ```toml
//! [tribology.piston_cylinder]
//! friction_coefficient = 0.05
//!
//! [tribology.shaft_bearing]
//! journal_diameter_m = 0.045
//! friction_coefficient = 0.02
//! ```

use super::{ensure, finite};
use crate::error::ParamError;
use serde::{Deserialize, Serialize};

/// Upper limit of every friction coefficient: above 1 no lubricated contact
/// slides, and a skirt or a journal comes close to self-locking.
pub const MAX_FRICTION_COEFFICIENT: f64 = 1.0;
/// Range of every contact dimension [m]: no part of this machine is smaller
/// than a micrometre or larger than 10 m (the moment's share of a load,
/// `M / length`, and the sliding speed, `radius w`, stay finite).
pub const CONTACT_LENGTH_RANGE_M: (f64, f64) = (1e-6, 10.0);

/// The piston skirt in its cylinder (the bore is `steam.bore_m`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SkirtParams {
    /// Length of the skirt's guiding surface, centred on the wrist (ball)
    /// centre \[m\]; its two ends carry the lateral force and the tilting
    /// moment. Default 0.040 (**assumed**: one bore).
    pub skirt_length_m: f64,
    /// Coefficient of friction, skirt on bore. Default 0.
    pub friction_coefficient: f64,
}

/// A ball joint's ball in its socket (the plate's and the piston's alike:
/// a table that gives only some keys keeps these defaults for the rest).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct BallParams {
    /// Ball radius \[m\]. Default 0.010 (**assumed**).
    pub ball_radius_m: f64,
    /// Coefficient of friction, ball on socket. Default 0.
    pub friction_coefficient: f64,
}

/// A journal bearing (the shaft's and the plate's alike: a table that
/// gives only some keys keeps these defaults for the rest).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct JournalParams {
    /// Journal diameter \[m\]. Default 0.040 (**assumed**).
    pub journal_diameter_m: f64,
    /// Width along the axis over which the journal carries its load \[m\]:
    /// a plain bearing's length, or the span of a bearing pair. Its two
    /// edges carry the radial force and the bending moment. Default 0.050
    /// (**assumed**).
    pub width_m: f64,
    /// Coefficient of friction, journal on bearing. Default 0.
    pub friction_coefficient: f64,
}

/// The plate / crank-case bevel gear mesh (the pitch radius is
/// `geometry.pitch_radius_factor` R).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MeshParams {
    /// Face width of the teeth \[m\]. Default 0.012 (**assumed**).
    pub face_width_m: f64,
    /// Module \[m\]: the working depth of a tooth is 2 modules (the flank's
    /// projected height), and the flanks' mean distance from the pitch
    /// point along the path of contact is taken as 1 module. Default 0.003
    /// (**assumed**).
    pub module_m: f64,
    /// Coefficient of friction of the flanks. Default 0.
    pub friction_coefficient: f64,
}

/// The contact interfaces.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TribologyParams {
    /// Sliding speed below which the friction law is regularised (and the
    /// static coefficient, equal to the dynamic one here, holds) \[m/s\],
    /// in (0, 1]. Default 1e-3 (**assumed**: a numerical choice, far below
    /// the sliding speeds of a running machine).
    pub transition_speed_mps: f64,
    /// Every piston in its cylinder.
    pub piston_cylinder: SkirtParams,
    /// Every rod's ball in the plate.
    pub rod_plate_ball: BallParams,
    /// Every rod's ball in its piston.
    pub rod_piston_ball: BallParams,
    /// The shaft in the crank case at O (the shaft's only support, so it
    /// carries the rotating bending moment too).
    pub shaft_bearing: JournalParams,
    /// The plate on the shaft's tilted journal at O (it carries the plate's
    /// tilting moment).
    pub plate_bearing: JournalParams,
    /// The plate / crank-case gear mesh.
    pub gear_mesh: MeshParams,
}

impl Default for SkirtParams {
    fn default() -> Self {
        SkirtParams {
            skirt_length_m: 0.040,
            friction_coefficient: 0.0,
        }
    }
}

impl Default for BallParams {
    fn default() -> Self {
        BallParams {
            ball_radius_m: 0.010,
            friction_coefficient: 0.0,
        }
    }
}

impl Default for JournalParams {
    fn default() -> Self {
        JournalParams {
            journal_diameter_m: 0.040,
            width_m: 0.050,
            friction_coefficient: 0.0,
        }
    }
}

impl Default for MeshParams {
    fn default() -> Self {
        MeshParams {
            face_width_m: 0.012,
            module_m: 0.003,
            friction_coefficient: 0.0,
        }
    }
}

impl Default for TribologyParams {
    fn default() -> Self {
        TribologyParams {
            transition_speed_mps: 1e-3,
            piston_cylinder: SkirtParams::default(),
            rod_plate_ball: BallParams::default(),
            rod_piston_ball: BallParams::default(),
            shaft_bearing: JournalParams::default(),
            plate_bearing: JournalParams::default(),
            gear_mesh: MeshParams::default(),
        }
    }
}

impl TribologyParams {
    /// Every (TOML path, coefficient), interface order.
    pub fn coefficients(&self) -> [(&'static str, f64); 6] {
        [
            (
                "tribology.piston_cylinder.friction_coefficient",
                self.piston_cylinder.friction_coefficient,
            ),
            (
                "tribology.rod_plate_ball.friction_coefficient",
                self.rod_plate_ball.friction_coefficient,
            ),
            (
                "tribology.rod_piston_ball.friction_coefficient",
                self.rod_piston_ball.friction_coefficient,
            ),
            (
                "tribology.shaft_bearing.friction_coefficient",
                self.shaft_bearing.friction_coefficient,
            ),
            (
                "tribology.plate_bearing.friction_coefficient",
                self.plate_bearing.friction_coefficient,
            ),
            (
                "tribology.gear_mesh.friction_coefficient",
                self.gear_mesh.friction_coefficient,
            ),
        ]
    }

    /// Whether any coefficient is not 0 (friction is in the model).
    pub fn has_friction(&self) -> bool {
        self.coefficients().iter().any(|(_, mu)| *mu != 0.0)
    }

    /// Every (TOML path, dimension) [m].
    fn dimensions(&self) -> [(&'static str, f64); 9] {
        [
            (
                "tribology.piston_cylinder.skirt_length_m",
                self.piston_cylinder.skirt_length_m,
            ),
            (
                "tribology.rod_plate_ball.ball_radius_m",
                self.rod_plate_ball.ball_radius_m,
            ),
            (
                "tribology.rod_piston_ball.ball_radius_m",
                self.rod_piston_ball.ball_radius_m,
            ),
            (
                "tribology.shaft_bearing.journal_diameter_m",
                self.shaft_bearing.journal_diameter_m,
            ),
            (
                "tribology.shaft_bearing.width_m",
                self.shaft_bearing.width_m,
            ),
            (
                "tribology.plate_bearing.journal_diameter_m",
                self.plate_bearing.journal_diameter_m,
            ),
            (
                "tribology.plate_bearing.width_m",
                self.plate_bearing.width_m,
            ),
            (
                "tribology.gear_mesh.face_width_m",
                self.gear_mesh.face_width_m,
            ),
            ("tribology.gear_mesh.module_m", self.gear_mesh.module_m),
        ]
    }

    /// Checks every limit (errors name the TOML path).
    pub fn validate(&self) -> Result<(), ParamError> {
        let (lo, hi) = CONTACT_LENGTH_RANGE_M;
        for (name, v) in self.dimensions() {
            finite(name, v)?;
            let limit = format!("in [{lo:e}, {hi}] m");
            ensure((lo..=hi).contains(&v), name, v, limit)?;
        }
        for (name, mu) in self.coefficients() {
            finite(name, mu)?;
            let limit = format!("in [0, {MAX_FRICTION_COEFFICIENT}] (0: no friction)");
            ensure(
                (0.0..=MAX_FRICTION_COEFFICIENT).contains(&mu),
                name,
                mu,
                limit,
            )?;
        }
        let v = self.transition_speed_mps;
        let name = "tribology.transition_speed_mps";
        finite(name, v)?;
        ensure(v > 0.0 && v <= 1.0, name, v, "in (0, 1] m/s")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::ExpanderParams;

    /// A table that gives only its coefficient keeps every default
    /// dimension (a table's missing keys take the defaults of its type, so
    /// interfaces of one type must share their defaults).
    #[test]
    fn a_table_of_only_a_coefficient_keeps_the_default_geometry() {
        let defaults = TribologyParams::default();
        for table in [
            "piston_cylinder",
            "rod_plate_ball",
            "rod_piston_ball",
            "shaft_bearing",
            "plate_bearing",
            "gear_mesh",
        ] {
            let text = format!("[tribology.{table}]\nfriction_coefficient = 0.1\n");
            let p = ExpanderParams::from_toml_str(&text).unwrap().tribology;
            assert_eq!(p.dimensions(), defaults.dimensions(), "{table}");
            let set: Vec<f64> = p.coefficients().iter().map(|c| c.1).collect();
            assert_eq!(set.iter().filter(|&&mu| mu == 0.1).count(), 1, "{table}");
            assert!(p.has_friction() && !defaults.has_friction());
        }
    }
}
