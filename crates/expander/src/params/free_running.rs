//! `[free_running]`: the shaft not driven but loaded by a brake law, with a
//! flywheel (all **assumed** values: the paper runs at constant speed only).

use super::ensure;
use super::operation::MAX_SPEED_RPM;
use crate::error::ParamError;
use serde::{Deserialize, Serialize};

/// The load on the shaft when it is not held at constant speed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum BrakeLaw {
    /// A constant torque opposing the rotation [N m].
    Constant {
        /// Torque magnitude [N m].
        torque_nm: f64,
    },
    /// A torque proportional to the shaft speed, T = -c omega [N m s].
    Proportional {
        /// Coefficient c [N m s].
        coefficient_nm_s: f64,
    },
}

impl std::fmt::Display for BrakeLaw {
    /// As a parameter file writes it (`free_running.brake.coefficient_nm_s = 0.3`).
    fn fmt(&self, out: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let (field, value) = match *self {
            BrakeLaw::Constant { torque_nm } => ("torque_nm", torque_nm),
            BrakeLaw::Proportional { coefficient_nm_s } => ("coefficient_nm_s", coefficient_nm_s),
        };
        let value = crate::error::short_number(value, 12);
        write!(out, "free_running.brake.{field} = {value}")
    }
}

impl BrakeLaw {
    /// The torque ON the shaft BY the brake about +z [N m] at shaft speed `omega` [rad/s].
    pub fn torque_nm(&self, omega: f64) -> f64 {
        match *self {
            BrakeLaw::Constant { torque_nm } => -torque_nm,
            BrakeLaw::Proportional { coefficient_nm_s } => -coefficient_nm_s * omega,
        }
    }
}

/// The free-running machine.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FreeRunningParams {
    /// Flywheel inertia about the shaft axis, added to the shaft's Jzz [kg m^2].
    /// Default 0.05.
    pub flywheel_inertia_kgm2: f64,
    /// The brake. Default proportional, 0.3 N m s (about the mean steam
    /// torque of a 15 deg filling at 2000 rpm, 64.4 N m / 209.4 rad/s).
    pub brake: BrakeLaw,
    /// Shaft speed at the start [rpm]. Default 2000.
    pub start_speed_rpm: f64,
    /// Revolutions to run. Default 10.
    pub revolutions: usize,
    /// Relative tolerance of the adaptive integrator. Default 1e-7.
    pub rtol: f64,
    /// The integrator (both with error control at `rtol`). Default
    /// `dormand_prince`, the faster at this model's accuracy (the machine
    /// is not stiff; `docs/dynamics.md` has the measurement).
    pub integrator: FreeRunningIntegrator,
}

/// The integrator of the free-running machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FreeRunningIntegrator {
    /// Explicit Dormand-Prince 5(4).
    #[default]
    DormandPrince,
    /// Implicit generalized-alpha (spectral radius 0.8), for stiff additions.
    GeneralizedAlpha,
}

impl Default for FreeRunningParams {
    fn default() -> Self {
        FreeRunningParams {
            flywheel_inertia_kgm2: 0.05,
            brake: BrakeLaw::Proportional {
                coefficient_nm_s: 0.3,
            },
            start_speed_rpm: 2000.0,
            revolutions: 10,
            rtol: 1e-7,
            integrator: FreeRunningIntegrator::default(),
        }
    }
}

impl FreeRunningParams {
    /// Checks the values (errors name the TOML path).
    pub fn validate(&self) -> Result<(), ParamError> {
        let (brake_name, brake_value) = match self.brake {
            BrakeLaw::Constant { torque_nm } => ("free_running.brake.torque_nm", torque_nm),
            BrakeLaw::Proportional { coefficient_nm_s } => {
                ("free_running.brake.coefficient_nm_s", coefficient_nm_s)
            }
        };
        let flywheel = (
            "free_running.flywheel_inertia_kgm2",
            self.flywheel_inertia_kgm2,
        );
        for (name, v) in [flywheel, (brake_name, brake_value)] {
            ensure(v.is_finite() && v >= 0.0, name, v, "finite and at least 0")?;
        }
        let n = self.start_speed_rpm;
        let ok = n.is_finite() && n > 0.0 && n <= MAX_SPEED_RPM;
        let limit = format!("in (0, {MAX_SPEED_RPM}]");
        ensure(ok, "free_running.start_speed_rpm", n, limit)?;
        let revs = self.revolutions;
        let ok = (1..=10_000).contains(&revs);
        ensure(ok, "free_running.revolutions", revs as f64, "in 1..=10000")?;
        let ok = self.rtol.is_finite() && self.rtol >= 1e-13 && self.rtol <= 1e-2;
        ensure(ok, "free_running.rtol", self.rtol, "in [1e-13, 1e-2]")
    }
}
