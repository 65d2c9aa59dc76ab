//! `[bodies.*]`: mass and principal inertia of the four kinds of body.

use super::{
    ensure, positive, triangle_inequality, Counterweight, MASS_RANGE_KG, MAX_INERTIA_KGM2,
};
use crate::error::ParamError;

use serde::{Deserialize, Serialize};

/// The limit of a mass, as the error states it.
pub(crate) const MASS_LIMIT: &str = "in [1e-13, 1e12] kg (beyond, the solver's matrix mixes \
     scales that double precision cannot resolve)";

/// The limit of a principal moment of inertia, as the error states it.
pub(crate) const INERTIA_LIMIT: &str = "at most 1e9 kg m^2 (larger, the solver's matrix \
     mixes scales that double precision cannot resolve)";

/// Mass and principal inertia of one rigid body.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RigidBodyParams {
    /// Mass \[kg\].
    pub mass_kg: f64,
    /// Principal moments of inertia (Jxx, Jyy, Jzz) [kg m^2] about the centre
    /// of mass, in the body frame (z = the body's axis of symmetry).
    pub inertia_kgm2: [f64; 3],
}

impl RigidBodyParams {
    /// A body of mass `mass_kg` and principal inertia `inertia_kgm2`.
    pub const fn new(mass_kg: f64, inertia_kgm2: [f64; 3]) -> Self {
        Self {
            mass_kg,
            inertia_kgm2,
        }
    }

    /// Checks the mass and the inertia (positive, triangle inequality);
    /// `name` is the body's TOML table under `bodies`.
    pub fn validate(&self, name: &str) -> Result<(), ParamError> {
        // The names and limits are written only for a value at fault.
        let mass = || format!("bodies.{name}.mass_kg");
        let (lo, hi) = MASS_RANGE_KG;
        if !(self.mass_kg.is_finite() && self.mass_kg > 0.0) {
            positive(&mass(), self.mass_kg)?;
        }
        if !(lo..=hi).contains(&self.mass_kg) {
            ensure(false, &mass(), self.mass_kg, MASS_LIMIT)?;
        }
        let j = self.inertia_kgm2;
        let inertia = |k: usize| format!("bodies.{name}.inertia_kgm2[{k}]");
        for (k, &jk) in j.iter().enumerate() {
            if !(jk.is_finite() && jk > 0.0) {
                positive(&inertia(k), jk)?;
            }
            if jk > MAX_INERTIA_KGM2 {
                ensure(false, &inertia(k), jk, INERTIA_LIMIT)?;
            }
        }
        triangle_inequality(&format!("bodies.{name}.inertia_kgm2"), j)?;
        Ok(())
    }
}

/// The four kinds of body (the paper's section 4.1, density 7900 kg/m^3).
///
/// In TOML each body is a table (`[bodies.shaft]`, ...); a table may give only
/// `mass_kg` or only `inertia_kgm2` (exactly three values), the other keeps its default.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "BodyParamsToml")]
pub struct BodyParams {
    /// Engine shaft Z: 1.565 kg, (21e-3, 21e-3, 1e-3) kg m^2.
    pub shaft: RigidBodyParams,
    /// Wobble plate W: 1.639 kg, (3e-3, 3e-3, 6e-3) kg m^2.
    pub plate: RigidBodyParams,
    /// Each piston P_i: 0.408 kg, (0.437e-3, 0.437e-3, 0.093e-3) kg m^2.
    pub piston: RigidBodyParams,
    /// Each piston rod Pr_i: 0.465 kg, (0.754e-3, 0.754e-3, 0.034e-3) kg m^2.
    pub rod: RigidBodyParams,
    /// Balancing masses fixed to the shaft (`[[bodies.counterweights]]`);
    /// none by default (the paper's machine), and then not written.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub counterweights: Vec<Counterweight>,
}

impl Default for BodyParams {
    fn default() -> Self {
        Self {
            shaft: RigidBodyParams::new(1.565, [21e-3, 21e-3, 1e-3]),
            plate: RigidBodyParams::new(1.639, [3e-3, 3e-3, 6e-3]),
            piston: RigidBodyParams::new(0.408, [0.437e-3, 0.437e-3, 0.093e-3]),
            rod: RigidBodyParams::new(0.465, [0.754e-3, 0.754e-3, 0.034e-3]),
            counterweights: Vec::new(),
        }
    }
}

impl BodyParams {
    /// The bodies with their TOML table names.
    pub fn named(&self) -> [(&'static str, &RigidBodyParams); 4] {
        [
            ("shaft", &self.shaft),
            ("plate", &self.plate),
            ("piston", &self.piston),
            ("rod", &self.rod),
        ]
    }
}

/// TOML form of [`BodyParams`]: every table and key optional.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct BodyParamsToml {
    shaft: Option<RigidBodyToml>,
    plate: Option<RigidBodyToml>,
    piston: Option<RigidBodyToml>,
    rod: Option<RigidBodyToml>,
    counterweights: Option<Vec<Counterweight>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RigidBodyToml {
    mass_kg: Option<f64>,
    inertia_kgm2: Option<Vec<f64>>,
}

fn merge_body(
    name: &str,
    given: Option<RigidBodyToml>,
    default: RigidBodyParams,
) -> Result<RigidBodyParams, String> {
    let Some(b) = given else {
        return Ok(default);
    };
    let inertia_kgm2 = match b.inertia_kgm2 {
        None => default.inertia_kgm2,
        Some(v) => v.as_slice().try_into().map_err(|_| {
            format!(
                "`bodies.{name}.inertia_kgm2` has {} values: it must have 3 (Jxx, Jyy, Jzz) [kg m^2]",
                v.len()
            )
        })?,
    };
    Ok(RigidBodyParams {
        mass_kg: b.mass_kg.unwrap_or(default.mass_kg),
        inertia_kgm2,
    })
}

impl TryFrom<BodyParamsToml> for BodyParams {
    type Error = String;
    fn try_from(t: BodyParamsToml) -> Result<Self, String> {
        let d = BodyParams::default();
        Ok(Self {
            shaft: merge_body("shaft", t.shaft, d.shaft)?,
            plate: merge_body("plate", t.plate, d.plate)?,
            piston: merge_body("piston", t.piston, d.piston)?,
            rod: merge_body("rod", t.rod, d.rod)?,
            counterweights: t.counterweights.unwrap_or_default(),
        })
    }
}
