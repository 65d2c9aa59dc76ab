//! `[operation]`: operating point and time stepping (the paper's sections 4.3, 4.4).

use super::{ensure, finite};
use crate::error::ParamError;
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::f64::consts::PI;

/// Upper limit of `operation.steps_per_revolution`.
pub const MAX_STEPS_PER_REVOLUTION: usize = 1_000_000;
/// Upper limit of `operation.speed_rpm` and `free_running.start_speed_rpm`.
pub const MAX_SPEED_RPM: f64 = 100_000.0;
/// Lower limit of a non-zero `operation.speed_rpm`: below it the inertial
/// forces are less than 1e-10 of the weight (the run is the quasi-static
/// sweep of 0 rpm to round-off) and the solver's step predictor cannot follow
/// the steps of hours or years.
pub const MIN_SPEED_RPM: f64 = 1e-3;
/// Upper limit of |`operation.gravity_mps2`| (about 1000 g).
pub const MAX_GRAVITY_MPS2: f64 = 1e4;

/// Operating point and time stepping.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct OperationParams {
    /// n, constant shaft speed \[rpm\]: 0 (a quasi-static sweep) or in
    /// [1e-3, 1e5]. Default 2000 (cases 2000, 4000, 6000).
    pub speed_rpm: f64,
    /// phi_fill, crank angle of steam admission after top dead centre \[deg\],
    /// or `None` for no steam (p = 0 in every cylinder). Default `Some(15.0)`
    /// (the paper's range is 15..90 deg; cases 15, 45, 90). In TOML a number,
    /// or the string `"none"` for `None`.
    #[serde(
        serialize_with = "serialize_filling",
        deserialize_with = "deserialize_filling"
    )]
    pub filling_deg: Option<f64>,
    /// Time steps per shaft revolution. Default 360.
    pub steps_per_revolution: usize,
    /// g, magnitude of gravity, acting along ground -z [m/s^2], at most 1e4
    /// in magnitude. Default 9.81.
    pub gravity_mps2: f64,
}

impl Default for OperationParams {
    fn default() -> Self {
        Self {
            speed_rpm: 2000.0,
            filling_deg: Some(15.0),
            steps_per_revolution: 360,
            gravity_mps2: 9.81,
        }
    }
}

impl OperationParams {
    /// omega = 2 pi n / 60 [rad/s].
    pub fn omega_rad_s(&self) -> f64 {
        self.speed_rpm * PI / 30.0
    }

    /// phi_fill \[rad\], `None` for no steam.
    pub fn filling_rad(&self) -> Option<f64> {
        self.filling_deg.map(f64::to_radians)
    }

    /// Checks the limits; the filling angle's depends on `condenser_angle_deg`.
    pub fn validate(&self, condenser_angle_deg: f64) -> Result<(), ParamError> {
        let o = self;
        let n = o.speed_rpm;
        finite("operation.speed_rpm", n)?;
        let limit = format!(
            "0 (a quasi-static sweep) or in [{MIN_SPEED_RPM}, {MAX_SPEED_RPM}] rpm \
             (below {MIN_SPEED_RPM} rpm the inertial forces are under 1e-10 of the weight: use 0)"
        );
        let ok = n == 0.0 || (MIN_SPEED_RPM..=MAX_SPEED_RPM).contains(&n);
        ensure(ok, "operation.speed_rpm", n, limit)?;
        if let Some(fill) = o.filling_deg {
            finite("operation.filling_deg", fill)?;
            let outlet = 180.0 - 0.5 * condenser_angle_deg;
            let limit = format!(
                "in (0, 180 - steam.condenser_angle_deg / 2) = (0, {outlet}) deg: \
                 filling must end before the steam outlet"
            );
            ensure(
                fill > 0.0 && fill < outlet,
                "operation.filling_deg",
                fill,
                limit,
            )?;
        }
        let k = o.steps_per_revolution;
        let (ok, limit) = (
            (4..=MAX_STEPS_PER_REVOLUTION).contains(&k),
            format!("in [4, {MAX_STEPS_PER_REVOLUTION}]"),
        );
        ensure(ok, "operation.steps_per_revolution", k as f64, limit)?;
        let g = o.gravity_mps2;
        finite("operation.gravity_mps2", g)?;
        let limit = format!("at most {MAX_GRAVITY_MPS2:e} m/s^2 in magnitude (about 1000 g)");
        ensure(
            g.abs() <= MAX_GRAVITY_MPS2,
            "operation.gravity_mps2",
            g,
            limit,
        )
    }
}

/// The word that stands for "no steam" as `operation.filling_deg` in TOML.
const NO_STEAM: &str = "none";

fn serialize_filling<S: Serializer>(v: &Option<f64>, s: S) -> Result<S::Ok, S::Error> {
    match v {
        Some(x) => s.serialize_f64(*x),
        None => s.serialize_str(NO_STEAM),
    }
}

fn deserialize_filling<'de, D: Deserializer<'de>>(d: D) -> Result<Option<f64>, D::Error> {
    #[derive(Deserialize)]
    #[serde(untagged)]
    enum Filling {
        Deg(f64),
        Word(String),
    }
    match Filling::deserialize(d)? {
        Filling::Deg(x) => Ok(Some(x)),
        Filling::Word(w) if w.eq_ignore_ascii_case(NO_STEAM) => Ok(None),
        Filling::Word(w) => Err(serde::de::Error::custom(format!(
            "filling_deg must be a number of degrees or \"{NO_STEAM}\", not \"{w}\""
        ))),
    }
}
