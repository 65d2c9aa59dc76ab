//! `[steam]`: steam and cylinder data (the paper's section 4.3).

use super::{ensure, finite, positive};
use crate::error::ParamError;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Upper limit of every pressure [Pa]: 1 GPa, beyond the strength of any cylinder.
pub const MAX_PRESSURE_PA: f64 = 1e9;
/// Upper limit of `steam.kappa`: 5/3, a monatomic ideal gas (no gas has more;
/// the closed-form work overflows from about 50 on).
pub const MAX_KAPPA: f64 = 5.0 / 3.0;

/// Steam and cylinder data.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SteamParams {
    /// p_adm, absolute admission pressure \[Pa\]. Default 250e5.
    pub admission_pressure_pa: f64,
    /// p_cond, absolute condenser pressure \[Pa\]. Default 1e5.
    pub condenser_pressure_pa: f64,
    /// kappa, isentropic exponent of expansion and recompression, in (1, 5/3]. Default 1.3.
    pub kappa: f64,
    /// phi_cond, crank angle spent at condenser pressure, centred on bottom
    /// dead centre \[deg\]. Default 18 (**assumed** reading of the paper's
    /// "symmetrically extended round BDC by 18 deg": 9 deg either side).
    pub condenser_angle_deg: f64,
    /// D, cylinder bore \[m\], at least 1e-6 and less than 2 y_cyl (a
    /// cylinder does not reach the shaft axis). Default 0.040 (**assumed**).
    pub bore_m: f64,
    /// c, clearance volume over swept volume (clearance height / stroke).
    /// Default 0.02 (**assumed**).
    pub clearance_ratio: f64,
    /// p_back, pressure on the piston's other face \[Pa\]. Default 0
    /// (**assumed**: absolute pressure acts on one face).
    pub back_pressure_pa: f64,
}

impl Default for SteamParams {
    fn default() -> Self {
        Self {
            admission_pressure_pa: 250e5,
            condenser_pressure_pa: 1e5,
            kappa: 1.3,
            condenser_angle_deg: 18.0,
            bore_m: 0.040,
            clearance_ratio: 0.02,
            back_pressure_pa: 0.0,
        }
    }
}

impl SteamParams {
    /// phi_cond \[rad\].
    pub fn condenser_angle_rad(&self) -> f64 {
        self.condenser_angle_deg.to_radians()
    }

    /// A = pi D^2 / 4 [m^2].
    pub fn piston_area_m2(&self) -> f64 {
        0.25 * PI * self.bore_m * self.bore_m
    }

    /// Checks the limits of the table's own values (the bore's limit, which
    /// depends on the geometry, is checked by [`super::ExpanderParams::validate`]).
    pub fn validate(&self) -> Result<(), ParamError> {
        let s = self;
        let (pa, pc) = (s.admission_pressure_pa, s.condenser_pressure_pa);
        for (name, v) in [
            ("steam.admission_pressure_pa", pa),
            ("steam.condenser_pressure_pa", pc),
            ("steam.back_pressure_pa", s.back_pressure_pa),
        ] {
            finite(name, v)?;
            let limit = format!("in [0, {MAX_PRESSURE_PA:e}] Pa");
            ensure((0.0..=MAX_PRESSURE_PA).contains(&v), name, v, limit)?;
        }
        let limit = format!(
            "at most steam.admission_pressure_pa ({} Pa)",
            crate::error::short_number(pa, 12)
        );
        ensure(pc <= pa, "steam.condenser_pressure_pa", pc, limit.clone())?;
        // Above the admission pressure the back face would push every
        // piston back at every angle: a compressor, not an expander.
        let back = s.back_pressure_pa;
        let limit = format!(
            "{limit}: a back face above the admission pressure pushes every piston \
             back at every angle"
        );
        ensure(back <= pa, "steam.back_pressure_pa", back, limit)?;
        let (k, cond) = (s.kappa, s.condenser_angle_deg);
        finite("steam.kappa", k)?;
        let limit = "greater than 1 and at most 5/3 (a monatomic ideal gas)";
        ensure(k > 1.0 && k <= MAX_KAPPA, "steam.kappa", k, limit)?;
        finite("steam.condenser_angle_deg", cond)?;
        let in_range = (0.0..180.0).contains(&cond);
        ensure(
            in_range,
            "steam.condenser_angle_deg",
            cond,
            "in [0, 180) deg",
        )?;
        let limit = "at least 1e-6 m (the swept volume of a smaller bore underflows)";
        ensure(s.bore_m >= 1e-6, "steam.bore_m", s.bore_m, limit)?;
        positive("steam.clearance_ratio", s.clearance_ratio)
    }
}
