//! Parameters of the Ranotor expander model, read from and written to TOML.
//!
//! Every value of the reference definition (`shared/spec/expander.md`) is a
//! field here, with the spec's value as its default. SI units throughout;
//! angles are given in degrees (fields named `*_deg`) and converted with the
//! helper methods (`*_rad`). Values that the paper does not give and the spec
//! fixes by assumption are marked **assumed** in their docs.
//!
//! A TOML file only needs the values it changes: every missing table or key
//! takes its default, unknown keys are rejected, and [`ExpanderParams::validate`]
//! runs on everything read. Example:
//!
//! ```toml
//! \[geometry\]
//! tilt_deg = 18.0
//!
//! [bodies.plate]
//! mass_kg = 1.7          # the plate keeps its default inertia
//!
//! \[operation\]
//! speed_rpm = 4000
//! filling_deg = "none"   # no steam: p = 0 in every cylinder
//! ```

use std::f64::consts::PI;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// An invalid, unreadable or unparsable parameter set.
#[derive(Debug, thiserror::Error)]
pub enum ParamError {
    /// A value breaks a limit. `parameter` is its TOML path
    /// (e.g. `geometry.rod_length_m`), `limit` says what it must satisfy.
    #[error("invalid parameter `{parameter}` = {value}: must be {limit}")]
    Invalid {
        parameter: String,
        value: f64,
        limit: String,
    },
    /// The TOML text could not be parsed into parameters (syntax error,
    /// unknown key, wrong type).
    #[error("cannot parse parameters: {0}")]
    Parse(String),
    /// The parameters could not be written as TOML.
    #[error("cannot write parameters as TOML: {0}")]
    Serialize(String),
    /// A parameter file could not be read.
    #[error("cannot read parameter file {}: {source}", path.display())]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
}

impl ParamError {
    pub(crate) fn invalid(
        parameter: impl Into<String>,
        value: f64,
        limit: impl Into<String>,
    ) -> Self {
        ParamError::Invalid {
            parameter: parameter.into(),
            value,
            limit: limit.into(),
        }
    }
}

/// Mass and principal inertia of one rigid body.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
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
}

/// The four kinds of body (the paper's section 4.1, density 7900 kg/m^3).
///
/// In TOML each body is a table (`[bodies.shaft]`, ...); a table may give only
/// `mass_kg` or only `inertia_kgm2`, the other keeps its default.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(from = "BodyParamsToml")]
pub struct BodyParams {
    /// Engine shaft Z: 1.565 kg, (21e-3, 21e-3, 1e-3) kg m^2.
    pub shaft: RigidBodyParams,
    /// Wobble plate W: 1.639 kg, (3e-3, 3e-3, 6e-3) kg m^2.
    pub plate: RigidBodyParams,
    /// Each piston P_i: 0.408 kg, (0.437e-3, 0.437e-3, 0.093e-3) kg m^2.
    pub piston: RigidBodyParams,
    /// Each piston rod Pr_i: 0.465 kg, (0.754e-3, 0.754e-3, 0.034e-3) kg m^2.
    pub rod: RigidBodyParams,
}

impl Default for BodyParams {
    fn default() -> Self {
        Self {
            shaft: RigidBodyParams::new(1.565, [21e-3, 21e-3, 1e-3]),
            plate: RigidBodyParams::new(1.639, [3e-3, 3e-3, 6e-3]),
            piston: RigidBodyParams::new(0.408, [0.437e-3, 0.437e-3, 0.093e-3]),
            rod: RigidBodyParams::new(0.465, [0.754e-3, 0.754e-3, 0.034e-3]),
        }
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
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RigidBodyToml {
    mass_kg: Option<f64>,
    inertia_kgm2: Option<[f64; 3]>,
}

fn merge_body(given: Option<RigidBodyToml>, default: RigidBodyParams) -> RigidBodyParams {
    match given {
        None => default,
        Some(b) => RigidBodyParams {
            mass_kg: b.mass_kg.unwrap_or(default.mass_kg),
            inertia_kgm2: b.inertia_kgm2.unwrap_or(default.inertia_kgm2),
        },
    }
}

impl From<BodyParamsToml> for BodyParams {
    fn from(t: BodyParamsToml) -> Self {
        let d = BodyParams::default();
        Self {
            shaft: merge_body(t.shaft, d.shaft),
            plate: merge_body(t.plate, d.plate),
            piston: merge_body(t.piston, d.piston),
            rod: merge_body(t.rod, d.rod),
        }
    }
}

/// Geometry of the mechanism (the paper's Fig. 4 and section 4.2).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GeometryParams {
    /// l_pr, distance between a rod's two ball centres \[m\]. Default 0.2.
    pub rod_length_m: f64,
    /// alpha, tilt of the plate bearing axis against the shaft \[deg\]. Default 20.
    pub tilt_deg: f64,
    /// R, radius of the plate ball circle \[m\]. Default 0.0585.
    pub plate_radius_m: f64,
    /// R_c / R, the gear's pitch radius over the plate radius. Default 1.5.
    /// **Assumed** meaning of the paper's R_c: the pitch radius of the bevel pair.
    pub pitch_radius_factor: f64,
    /// y_cyl, distance of the cylinder axes from the shaft axis \[m\].
    /// `None` (the default) means the paper's eq. 2 value R (1 + cos alpha) / 2,
    /// for which the pistons move harmonically and the rods keep a constant
    /// deflection. In TOML, leave the key out for `None`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cylinder_radius_m: Option<f64>,
    /// z of the shaft's centre of mass in ground frame N \[m\]. Default 0
    /// (**assumed**: at O, the plate centre).
    pub shaft_com_z_m: f64,
    /// z of the plate's centre of mass along its axis, from O \[m\]. Default 0
    /// (**assumed**: at O; then the machine is fully mass-balanced).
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

    /// R_c = pitch_radius_factor * R \[m\].
    pub fn pitch_radius_m(&self) -> f64 {
        self.pitch_radius_factor * self.plate_radius_m
    }

    /// The paper's eq. 2 cylinder radius R (1 + cos alpha) / 2 \[m\]
    /// (0.0567360 m for the defaults).
    pub fn harmonic_cylinder_radius_m(&self) -> f64 {
        0.5 * self.plate_radius_m * (1.0 + self.tilt_rad().cos())
    }

    /// y_cyl \[m\]: the given value, or the eq. 2 value when `None`.
    pub fn cylinder_radius_m(&self) -> f64 {
        self.cylinder_radius_m
            .unwrap_or_else(|| self.harmonic_cylinder_radius_m())
    }

    /// e0 = y_cyl - R (1 + cos alpha) / 2 \[m\]: how far the cylinder axes sit
    /// outside the eq. 2 radius (0 by default).
    pub fn cylinder_radius_error_m(&self) -> f64 {
        self.cylinder_radius_m() - self.harmonic_cylinder_radius_m()
    }

    /// d = R (1 - cos alpha) / 2 \[m\] (1.764 mm for the defaults).
    ///
    /// Derivation: plate ball i is at W (R cos theta_i, R sin theta_i, 0) with
    /// W = Rz(phi) Rx(alpha) Rz(-phi); its xy projection is
    /// R (1 + cos alpha)/2 e(theta_i) + d e(2 phi - theta_i), with e(a) =
    /// (cos a, sin a). The piston ball lies on the cylinder axis y_cyl e(theta_i),
    /// so the rod's lateral offset (piston ball minus plate ball, in xy) is
    /// e0 e(theta_i) - d e(2 phi - theta_i), e0 = [`Self::cylinder_radius_error_m`].
    /// For the eq. 2 cylinder radius (e0 = 0) its length is the constant d
    /// returned here. For another y_cyl, d is only its rotating part: the
    /// length then varies between | |e0| - d | and |e0| + d
    /// ([`Self::max_rod_offset_m`]).
    pub fn rod_offset_m(&self) -> f64 {
        0.5 * self.plate_radius_m * (1.0 - self.tilt_rad().cos())
    }

    /// The largest lateral rod offset over a revolution, |e0| + d \[m\]
    /// (= d for the eq. 2 cylinder radius). The rod must be longer than this.
    pub fn max_rod_offset_m(&self) -> f64 {
        self.cylinder_radius_error_m().abs() + self.rod_offset_m()
    }

    /// S = 2 R sin(alpha), the piston stroke \[m\] (0.040016 m for the defaults).
    pub fn stroke_m(&self) -> f64 {
        2.0 * self.plate_radius_m * self.tilt_rad().sin()
    }

    /// h = sqrt(l_pr^2 - d^2) \[m\]: height of a piston ball above its plate
    /// ball, constant for the eq. 2 cylinder radius (for another y_cyl it
    /// varies with the shaft angle; see `crate::geometry`).
    pub fn piston_height_offset_m(&self) -> f64 {
        let l = self.rod_length_m;
        let r = self.rod_offset_m() / l;
        l * ((1.0 - r) * (1.0 + r)).max(0.0).sqrt()
    }

    /// The rod's deflection from the cylinder axis, asin(d / l_pr) \[rad\]
    /// (0.5054 deg for the defaults; constant for the eq. 2 cylinder radius).
    pub fn rod_deflection_rad(&self) -> f64 {
        (self.rod_offset_m() / self.rod_length_m)
            .clamp(-1.0, 1.0)
            .asin()
    }

    /// theta_i = 90 deg + (360 deg / N) i \[rad\] for the 0-based piston index i
    /// (piston 0 is the spec's piston 1, at top dead centre at phi = 0).
    pub fn theta_rad(&self, piston_index: usize) -> f64 {
        piston_theta_rad(piston_index, self.piston_count)
    }
}

/// theta_i = 90 deg + (360 deg / N) i \[rad\], 0-based index i, N = `piston_count`.
pub fn piston_theta_rad(piston_index: usize, piston_count: usize) -> f64 {
    let n = piston_count.max(1) as f64;
    0.5 * PI + 2.0 * PI * (piston_index as f64) / n
}

/// Steam and cylinder data (the paper's section 4.3).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SteamParams {
    /// p_adm, absolute admission pressure \[Pa\]. Default 250e5.
    pub admission_pressure_pa: f64,
    /// p_cond, absolute condenser pressure \[Pa\]. Default 1e5.
    pub condenser_pressure_pa: f64,
    /// kappa, isentropic exponent of expansion and recompression. Default 1.3.
    pub kappa: f64,
    /// phi_cond, crank angle spent at condenser pressure, centred on bottom
    /// dead centre \[deg\]. Default 18 (**assumed** reading of the paper's
    /// "symmetrically extended round BDC by 18 deg": 9 deg either side).
    pub condenser_angle_deg: f64,
    /// D, cylinder bore \[m\]. Default 0.040 (**assumed**).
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

    /// Check the steam limits (see [`ExpanderParams::validate`]).
    pub fn validate(&self) -> Result<(), ParamError> {
        let s = self;
        for (name, v) in [
            ("steam.admission_pressure_pa", s.admission_pressure_pa),
            ("steam.condenser_pressure_pa", s.condenser_pressure_pa),
            ("steam.back_pressure_pa", s.back_pressure_pa),
        ] {
            finite(name, v)?;
            if v < 0.0 {
                return Err(ParamError::invalid(name, v, "at least 0 Pa"));
            }
        }
        if s.condenser_pressure_pa > s.admission_pressure_pa {
            return Err(ParamError::invalid(
                "steam.condenser_pressure_pa",
                s.condenser_pressure_pa,
                format!(
                    "at most steam.admission_pressure_pa ({} Pa)",
                    s.admission_pressure_pa
                ),
            ));
        }
        finite("steam.kappa", s.kappa)?;
        if s.kappa <= 1.0 {
            return Err(ParamError::invalid(
                "steam.kappa",
                s.kappa,
                "greater than 1",
            ));
        }
        finite("steam.condenser_angle_deg", s.condenser_angle_deg)?;
        if !(s.condenser_angle_deg >= 0.0 && s.condenser_angle_deg < 180.0) {
            return Err(ParamError::invalid(
                "steam.condenser_angle_deg",
                s.condenser_angle_deg,
                "in [0, 180) deg",
            ));
        }
        positive("steam.bore_m", s.bore_m)?;
        positive("steam.clearance_ratio", s.clearance_ratio)?;
        Ok(())
    }

    /// A = pi D^2 / 4 [m^2].
    pub fn piston_area_m2(&self) -> f64 {
        0.25 * PI * self.bore_m * self.bore_m
    }
}

/// Operating point and time stepping (the paper's sections 4.3, 4.4).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct OperationParams {
    /// n, constant shaft speed \[rpm\]. Default 2000 (cases 2000, 4000, 6000).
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
    /// g, magnitude of gravity, acting along ground -z [m/s^2]. Default 9.81.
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

/// The whole parameter set of the expander model. `Default` gives the
/// paper's and spec's values.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct ExpanderParams {
    pub bodies: BodyParams,
    pub geometry: GeometryParams,
    pub steam: SteamParams,
    pub operation: OperationParams,
    /// The free-running machine (forward dynamics); not used by constant-speed runs.
    pub free_running: FreeRunningParams,
}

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

/// The free-running expander: shaft not driven, loaded by a brake law, with a
/// flywheel (all **assumed** values: the paper runs at constant speed only).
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
        if !(self.flywheel_inertia_kgm2.is_finite() && self.flywheel_inertia_kgm2 >= 0.0) {
            return Err(ParamError::invalid(
                "free_running.flywheel_inertia_kgm2",
                self.flywheel_inertia_kgm2,
                "finite and at least 0",
            ));
        }
        match self.brake {
            BrakeLaw::Constant { torque_nm } => {
                if !(torque_nm.is_finite() && torque_nm >= 0.0) {
                    return Err(ParamError::invalid(
                        "free_running.brake.torque_nm",
                        torque_nm,
                        "finite and at least 0",
                    ));
                }
            }
            BrakeLaw::Proportional { coefficient_nm_s } => {
                if !(coefficient_nm_s.is_finite() && coefficient_nm_s >= 0.0) {
                    return Err(ParamError::invalid(
                        "free_running.brake.coefficient_nm_s",
                        coefficient_nm_s,
                        "finite and at least 0",
                    ));
                }
            }
        }
        if !(self.start_speed_rpm.is_finite()
            && self.start_speed_rpm > 0.0
            && self.start_speed_rpm <= MAX_SPEED_RPM)
        {
            return Err(ParamError::invalid(
                "free_running.start_speed_rpm",
                self.start_speed_rpm,
                format!("in (0, {MAX_SPEED_RPM}]"),
            ));
        }
        if !(1..=10_000).contains(&self.revolutions) {
            return Err(ParamError::invalid(
                "free_running.revolutions",
                self.revolutions as f64,
                "in 1..=10000",
            ));
        }
        if !(self.rtol.is_finite() && self.rtol >= 1e-13 && self.rtol <= 1e-2) {
            return Err(ParamError::invalid(
                "free_running.rtol",
                self.rtol,
                "in [1e-13, 1e-2]",
            ));
        }
        Ok(())
    }
}

/// Upper limit of `geometry.piston_count`.
pub const MAX_PISTON_COUNT: usize = 1000;
/// Upper limit of `operation.steps_per_revolution`.
pub const MAX_STEPS_PER_REVOLUTION: usize = 1_000_000;
/// Upper limit of `operation.speed_rpm`.
pub const MAX_SPEED_RPM: f64 = 100_000.0;

impl ExpanderParams {
    /// Parse TOML text (missing values take their defaults) and validate it.
    pub fn from_toml_str(text: &str) -> Result<Self, ParamError> {
        let p: Self = toml::from_str(text).map_err(|e| ParamError::Parse(e.to_string()))?;
        p.validate()?;
        Ok(p)
    }

    /// Read, parse and validate a TOML parameter file.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Self, ParamError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|source| ParamError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Self::from_toml_str(&text).map_err(|e| match e {
            ParamError::Parse(m) => ParamError::Parse(format!("{}: {m}", path.display())),
            other => other,
        })
    }

    /// The full parameter set as TOML (every value written out).
    pub fn to_toml_string(&self) -> Result<String, ParamError> {
        toml::to_string(self).map_err(|e| ParamError::Serialize(e.to_string()))
    }

    /// Check every limit; the error names the first value that breaks one.
    pub fn validate(&self) -> Result<(), ParamError> {
        self.validate_bodies()?;
        self.validate_geometry()?;
        self.validate_steam()?;
        self.validate_operation()?;
        self.free_running.validate()
    }

    fn validate_bodies(&self) -> Result<(), ParamError> {
        let b = &self.bodies;
        for (name, body) in [
            ("shaft", &b.shaft),
            ("plate", &b.plate),
            ("piston", &b.piston),
            ("rod", &b.rod),
        ] {
            positive(&format!("bodies.{name}.mass_kg"), body.mass_kg)?;
            let j = body.inertia_kgm2;
            for (k, &jk) in j.iter().enumerate() {
                positive(&format!("bodies.{name}.inertia_kgm2[{k}]"), jk)?;
            }
            for k in 0..3 {
                let others = j[(k + 1) % 3] + j[(k + 2) % 3];
                // A small relative tolerance admits thin rods and flat discs
                // whose moments satisfy the inequality with equality.
                if j[k] > others * (1.0 + 1e-12) {
                    return Err(ParamError::invalid(
                        format!("bodies.{name}.inertia_kgm2[{k}]"),
                        j[k],
                        format!(
                            "at most the sum of the other two principal moments ({others}) \
                             (triangle inequality)"
                        ),
                    ));
                }
            }
        }
        Ok(())
    }

    fn validate_geometry(&self) -> Result<(), ParamError> {
        let g = &self.geometry;
        finite("geometry.rod_length_m", g.rod_length_m)?;
        finite("geometry.tilt_deg", g.tilt_deg)?;
        finite("geometry.plate_radius_m", g.plate_radius_m)?;
        finite("geometry.pitch_radius_factor", g.pitch_radius_factor)?;
        if let Some(y) = g.cylinder_radius_m {
            positive("geometry.cylinder_radius_m", y)?;
        }
        finite("geometry.shaft_com_z_m", g.shaft_com_z_m)?;
        finite("geometry.plate_com_z_m", g.plate_com_z_m)?;
        finite("geometry.rod_com_fraction", g.rod_com_fraction)?;

        if !(g.tilt_deg > 0.0 && g.tilt_deg < 90.0) {
            return Err(ParamError::invalid(
                "geometry.tilt_deg",
                g.tilt_deg,
                "in (0, 90) deg",
            ));
        }
        positive("geometry.plate_radius_m", g.plate_radius_m)?;
        positive("geometry.pitch_radius_factor", g.pitch_radius_factor)?;
        positive("geometry.rod_length_m", g.rod_length_m)?;
        let max_offset = g.max_rod_offset_m();
        if g.rod_length_m <= max_offset {
            return Err(ParamError::invalid(
                "geometry.rod_length_m",
                g.rod_length_m,
                format!(
                    "greater than the rod's largest lateral offset {max_offset} m \
                     (d = R (1 - cos alpha) / 2 plus |y_cyl - R (1 + cos alpha) / 2|)"
                ),
            ));
        }
        if !(0.0..=1.0).contains(&g.rod_com_fraction) {
            return Err(ParamError::invalid(
                "geometry.rod_com_fraction",
                g.rod_com_fraction,
                "in [0, 1]",
            ));
        }
        if !(1..=MAX_PISTON_COUNT).contains(&g.piston_count) {
            return Err(ParamError::invalid(
                "geometry.piston_count",
                g.piston_count as f64,
                format!("in [1, {MAX_PISTON_COUNT}]"),
            ));
        }
        Ok(())
    }

    fn validate_steam(&self) -> Result<(), ParamError> {
        self.steam.validate()
    }

    fn validate_operation(&self) -> Result<(), ParamError> {
        let o = &self.operation;
        finite("operation.speed_rpm", o.speed_rpm)?;
        if !(o.speed_rpm >= 0.0 && o.speed_rpm <= MAX_SPEED_RPM) {
            return Err(ParamError::invalid(
                "operation.speed_rpm",
                o.speed_rpm,
                format!("in [0, {MAX_SPEED_RPM}] rpm"),
            ));
        }
        if let Some(fill) = o.filling_deg {
            validate_filling_deg(fill, self.steam.condenser_angle_deg)?;
        }
        if !(4..=MAX_STEPS_PER_REVOLUTION).contains(&o.steps_per_revolution) {
            return Err(ParamError::invalid(
                "operation.steps_per_revolution",
                o.steps_per_revolution as f64,
                format!("in [4, {MAX_STEPS_PER_REVOLUTION}]"),
            ));
        }
        finite("operation.gravity_mps2", o.gravity_mps2)?;
        Ok(())
    }

    // ---- derived quantities ----

    /// alpha \[rad\].
    pub fn tilt_rad(&self) -> f64 {
        self.geometry.tilt_rad()
    }
    /// R_c \[m\].
    pub fn pitch_radius_m(&self) -> f64 {
        self.geometry.pitch_radius_m()
    }
    /// y_cyl \[m\], resolved (see [`GeometryParams::cylinder_radius_m`]).
    pub fn cylinder_radius_m(&self) -> f64 {
        self.geometry.cylinder_radius_m()
    }
    /// d \[m\] (see [`GeometryParams::rod_offset_m`]).
    pub fn rod_offset_m(&self) -> f64 {
        self.geometry.rod_offset_m()
    }
    /// S = 2 R sin(alpha) \[m\].
    pub fn stroke_m(&self) -> f64 {
        self.geometry.stroke_m()
    }
    /// h = sqrt(l_pr^2 - d^2) \[m\].
    pub fn piston_height_offset_m(&self) -> f64 {
        self.geometry.piston_height_offset_m()
    }
    /// A = pi D^2 / 4 [m^2].
    pub fn piston_area_m2(&self) -> f64 {
        self.steam.piston_area_m2()
    }
    /// phi_cond \[rad\].
    pub fn condenser_angle_rad(&self) -> f64 {
        self.steam.condenser_angle_rad()
    }
    /// phi_fill \[rad\], `None` for no steam.
    pub fn filling_rad(&self) -> Option<f64> {
        self.operation.filling_rad()
    }
    /// omega [rad/s].
    pub fn omega_rad_s(&self) -> f64 {
        self.operation.omega_rad_s()
    }
    /// theta_i \[rad\], 0-based piston index (see [`GeometryParams::theta_rad`]).
    pub fn theta_rad(&self, piston_index: usize) -> f64 {
        self.geometry.theta_rad(piston_index)
    }
    /// Mass of the 2 + 2N bodies: shaft + plate + N (piston + rod) \[kg\]
    /// (6.569 kg for the defaults).
    pub fn total_mass_kg(&self) -> f64 {
        let b = &self.bodies;
        b.shaft.mass_kg
            + b.plate.mass_kg
            + self.geometry.piston_count as f64 * (b.piston.mass_kg + b.rod.mass_kg)
    }
}

/// Check a filling angle \[deg\] against the condenser angle \[deg\]:
/// 0 < fill < 180 - cond / 2 (filling ends before the steam outlet).
pub(crate) fn validate_filling_deg(
    fill_deg: f64,
    condenser_angle_deg: f64,
) -> Result<(), ParamError> {
    finite("operation.filling_deg", fill_deg)?;
    let outlet = 180.0 - 0.5 * condenser_angle_deg;
    if !(fill_deg > 0.0 && fill_deg < outlet) {
        return Err(ParamError::invalid(
            "operation.filling_deg",
            fill_deg,
            format!(
                "in (0, 180 - steam.condenser_angle_deg / 2) = (0, {outlet}) deg: \
                 filling must end before the steam outlet"
            ),
        ));
    }
    Ok(())
}

pub(crate) fn finite(name: &str, v: f64) -> Result<(), ParamError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(ParamError::invalid(name, v, "a finite number"))
    }
}

pub(crate) fn positive(name: &str, v: f64) -> Result<(), ParamError> {
    finite(name, v)?;
    if v > 0.0 {
        Ok(())
    } else {
        Err(ParamError::invalid(name, v, "greater than 0"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err_of(p: &ExpanderParams) -> String {
        match p.validate() {
            Ok(()) => panic!("expected a validation error for {p:?}"),
            Err(e) => e.to_string(),
        }
    }

    fn assert_rejects(name: &str, change: impl Fn(&mut ExpanderParams)) {
        let mut p = ExpanderParams::default();
        change(&mut p);
        let msg = err_of(&p);
        assert!(msg.contains(name), "message {msg:?} does not name {name}");
    }

    #[test]
    fn defaults_are_the_spec_values_and_valid() {
        let p = ExpanderParams::default();
        p.validate().unwrap();
        assert_eq!(p.geometry.piston_count, 5);
        assert!((p.cylinder_radius_m() - 0.0567360).abs() < 5e-8);
        assert!((p.stroke_m() - 0.040016).abs() < 5e-7);
        assert!((p.rod_offset_m() - 1.764e-3).abs() < 5e-7);
        assert!((p.geometry.rod_deflection_rad().to_degrees() - 0.5054).abs() < 5e-5);
        assert!((p.pitch_radius_m() - 0.08775).abs() < 1e-15);
        assert!((p.total_mass_kg() - (1.565 + 1.639 + 5.0 * (0.408 + 0.465))).abs() < 1e-12);
        assert!((p.omega_rad_s() - 2000.0 * 2.0 * PI / 60.0).abs() < 1e-12);
        let h = (0.2f64.powi(2) - p.rod_offset_m().powi(2)).sqrt();
        assert!((p.piston_height_offset_m() - h).abs() < 1e-16);
        assert!((p.piston_area_m2() - PI * 0.0004).abs() < 1e-18);
        assert!((p.theta_rad(0) - PI / 2.0).abs() < 1e-15);
        assert!((p.theta_rad(1).to_degrees() - 162.0).abs() < 1e-12);
        assert!((p.theta_rad(4).to_degrees() - 378.0).abs() < 1e-12);
        assert_eq!(p.filling_rad(), Some(15f64.to_radians()));
    }

    #[test]
    fn default_round_trips_through_toml() {
        let p = ExpanderParams::default();
        let text = p.to_toml_string().unwrap();
        let q = ExpanderParams::from_toml_str(&text).unwrap();
        assert_eq!(p, q);
        // an empty file is the defaults
        assert_eq!(ExpanderParams::from_toml_str("").unwrap(), p);
    }

    #[test]
    fn non_default_values_round_trip() {
        let mut p = ExpanderParams::default();
        p.geometry.cylinder_radius_m = Some(0.058);
        p.operation.filling_deg = None;
        p.steam.back_pressure_pa = 1234.5;
        p.bodies.rod.inertia_kgm2 = [1e-3, 1.1e-3, 0.2e-3];
        let text = p.to_toml_string().unwrap();
        assert!(text.contains("filling_deg = \"none\""), "{text}");
        let q = ExpanderParams::from_toml_str(&text).unwrap();
        assert_eq!(p, q);
    }

    #[test]
    fn partial_toml_fills_defaults() {
        let text = r#"
            [geometry]
            tilt_deg = 18

            [bodies.plate]
            mass_kg = 1.7

            [bodies.rod]
            inertia_kgm2 = [1e-3, 1e-3, 1e-4]

            [operation]
            speed_rpm = 4000
            filling_deg = 45
        "#;
        let p = ExpanderParams::from_toml_str(text).unwrap();
        let d = ExpanderParams::default();
        assert_eq!(p.geometry.tilt_deg, 18.0);
        assert_eq!(p.geometry.rod_length_m, d.geometry.rod_length_m);
        assert_eq!(p.bodies.plate.mass_kg, 1.7);
        assert_eq!(p.bodies.plate.inertia_kgm2, d.bodies.plate.inertia_kgm2);
        assert_eq!(p.bodies.rod.mass_kg, d.bodies.rod.mass_kg);
        assert_eq!(p.bodies.rod.inertia_kgm2, [1e-3, 1e-3, 1e-4]);
        assert_eq!(p.bodies.shaft, d.bodies.shaft);
        assert_eq!(p.steam, d.steam);
        assert_eq!(p.operation.speed_rpm, 4000.0);
        assert_eq!(p.operation.filling_deg, Some(45.0));
        assert_eq!(p.operation.steps_per_revolution, 360);

        let none = ExpanderParams::from_toml_str("[operation]\nfilling_deg = \"none\"\n").unwrap();
        assert_eq!(none.operation.filling_deg, None);
        assert!(ExpanderParams::from_toml_str("[operation]\nfilling_deg = \"lots\"\n").is_err());
    }

    #[test]
    fn unknown_keys_are_rejected() {
        for text in [
            "speed_rpm = 3000\n",
            "[geometry]\nrod_lenght_m = 0.2\n",
            "[steam]\nkapa = 1.3\n",
            "[operation]\nrpm = 3000\n",
            "[bodies]\nflywheel = { mass_kg = 1.0, inertia_kgm2 = [1.0, 1.0, 1.0] }\n",
            "[bodies.shaft]\nmass = 1.0\n",
            "[extra]\nx = 1\n",
        ] {
            match ExpanderParams::from_toml_str(text) {
                Err(ParamError::Parse(m)) => assert!(m.contains("unknown"), "{text}: {m}"),
                other => panic!("{text}: expected a parse error, got {other:?}"),
            }
        }
        // wrong types and shapes are parse errors too
        assert!(matches!(
            ExpanderParams::from_toml_str("[bodies.shaft]\ninertia_kgm2 = [1.0, 1.0]\n"),
            Err(ParamError::Parse(_))
        ));
        assert!(matches!(
            ExpanderParams::from_toml_str("[geometry]\npiston_count = -1\n"),
            Err(ParamError::Parse(_))
        ));
        assert!(matches!(
            ExpanderParams::from_toml_str("not toml at all ["),
            Err(ParamError::Parse(_))
        ));
    }

    #[test]
    fn from_file_reads_and_reports_io_errors() {
        let dir = std::env::temp_dir().join(format!("expander-params-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let f = dir.join("p.toml");
        std::fs::write(&f, "[steam]\nkappa = 1.4\n").unwrap();
        assert_eq!(ExpanderParams::from_file(&f).unwrap().steam.kappa, 1.4);
        std::fs::write(&f, "[steam]\nkappa = 0.9\n").unwrap();
        assert!(ExpanderParams::from_file(&f)
            .unwrap_err()
            .to_string()
            .contains("steam.kappa"));
        let missing = dir.join("missing.toml");
        match ExpanderParams::from_file(&missing) {
            Err(ParamError::Io { path, .. }) => assert_eq!(path, missing),
            other => panic!("expected Io, got {other:?}"),
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn validation_rejects_bad_bodies() {
        for body in ["shaft", "plate", "piston", "rod"] {
            fn pick<'a>(p: &'a mut ExpanderParams, body: &str) -> &'a mut RigidBodyParams {
                match body {
                    "shaft" => &mut p.bodies.shaft,
                    "plate" => &mut p.bodies.plate,
                    "piston" => &mut p.bodies.piston,
                    _ => &mut p.bodies.rod,
                }
            }
            let mass = format!("bodies.{body}.mass_kg");
            for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
                assert_rejects(&mass, |p| pick(p, body).mass_kg = bad);
            }
            for k in 0..3 {
                let name = format!("bodies.{body}.inertia_kgm2[{k}]");
                for bad in [0.0, -1e-3, f64::NAN] {
                    assert_rejects(&name, |p| pick(p, body).inertia_kgm2[k] = bad);
                }
                // triangle inequality
                assert_rejects(&name, |p| {
                    pick(p, body).inertia_kgm2 = [1e-3, 1e-3, 1e-3];
                    pick(p, body).inertia_kgm2[k] = 2.5e-3;
                });
            }
        }
        // equality in the triangle inequality (thin disc) is accepted
        let mut p = ExpanderParams::default();
        p.bodies.plate.inertia_kgm2 = [3e-3, 3e-3, 6e-3];
        p.validate().unwrap();
    }

    #[test]
    fn validation_rejects_bad_geometry() {
        let g = "geometry.";
        for bad in [0.0, -0.2, f64::NAN, 1e-3] {
            assert_rejects(&format!("{g}rod_length_m"), |p| {
                p.geometry.rod_length_m = bad
            });
        }
        // longer than d but shorter than the offset of a displaced cylinder
        assert_rejects(&format!("{g}rod_length_m"), |p| {
            p.geometry.cylinder_radius_m = Some(0.5);
        });
        for bad in [0.0, -5.0, 90.0, 120.0, f64::NAN] {
            assert_rejects(&format!("{g}tilt_deg"), |p| p.geometry.tilt_deg = bad);
        }
        for bad in [0.0, -0.05, f64::INFINITY] {
            assert_rejects(&format!("{g}plate_radius_m"), |p| {
                p.geometry.plate_radius_m = bad
            });
        }
        for bad in [0.0, -1.5, f64::NAN] {
            assert_rejects(&format!("{g}pitch_radius_factor"), |p| {
                p.geometry.pitch_radius_factor = bad
            });
        }
        for bad in [0.0, -0.05, f64::NAN] {
            assert_rejects(&format!("{g}cylinder_radius_m"), |p| {
                p.geometry.cylinder_radius_m = Some(bad)
            });
        }
        for bad in [f64::NAN, f64::NEG_INFINITY] {
            assert_rejects(&format!("{g}shaft_com_z_m"), |p| {
                p.geometry.shaft_com_z_m = bad
            });
            assert_rejects(&format!("{g}plate_com_z_m"), |p| {
                p.geometry.plate_com_z_m = bad
            });
        }
        for bad in [-0.1, 1.1, f64::NAN] {
            assert_rejects(&format!("{g}rod_com_fraction"), |p| {
                p.geometry.rod_com_fraction = bad
            });
        }
        assert_rejects(&format!("{g}piston_count"), |p| p.geometry.piston_count = 0);
        assert_rejects(&format!("{g}piston_count"), |p| {
            p.geometry.piston_count = 1001
        });
        // limits themselves
        let mut p = ExpanderParams::default();
        p.geometry.rod_com_fraction = 1.0;
        p.geometry.piston_count = 1;
        p.geometry.cylinder_radius_m = Some(0.06);
        p.validate().unwrap();
    }

    #[test]
    fn validation_rejects_bad_steam() {
        let s = "steam.";
        for name in [
            "admission_pressure_pa",
            "condenser_pressure_pa",
            "back_pressure_pa",
        ] {
            let set = |p: &mut ExpanderParams, v: f64| match name {
                "admission_pressure_pa" => p.steam.admission_pressure_pa = v,
                "condenser_pressure_pa" => p.steam.condenser_pressure_pa = v,
                _ => p.steam.back_pressure_pa = v,
            };
            for bad in [-1.0, f64::NAN, f64::INFINITY] {
                assert_rejects(&format!("{s}{name}"), |p| set(p, bad));
            }
        }
        assert_rejects("steam.condenser_pressure_pa", |p| {
            p.steam.condenser_pressure_pa = 300e5
        });
        for bad in [1.0, 0.5, f64::NAN] {
            assert_rejects("steam.kappa", |p| p.steam.kappa = bad);
        }
        for bad in [-1.0, 180.0, 200.0, f64::NAN] {
            assert_rejects("steam.condenser_angle_deg", |p| {
                p.steam.condenser_angle_deg = bad
            });
        }
        for bad in [0.0, -0.04, f64::NAN] {
            assert_rejects("steam.bore_m", |p| p.steam.bore_m = bad);
            assert_rejects("steam.clearance_ratio", |p| p.steam.clearance_ratio = bad);
        }
        // zero pressures and a zero condenser angle are allowed
        let mut p = ExpanderParams::default();
        p.steam.condenser_pressure_pa = 0.0;
        p.steam.condenser_angle_deg = 0.0;
        p.validate().unwrap();
        p.steam.admission_pressure_pa = 0.0;
        p.validate().unwrap();
    }

    #[test]
    fn validation_rejects_bad_operation() {
        for bad in [-1.0, 100_001.0, f64::NAN] {
            assert_rejects("operation.speed_rpm", |p| p.operation.speed_rpm = bad);
        }
        // default condenser angle 18: filling must be in (0, 171)
        for bad in [0.0, -10.0, 171.0, 175.0, 180.0, f64::NAN] {
            assert_rejects("operation.filling_deg", |p| {
                p.operation.filling_deg = Some(bad)
            });
        }
        // the limit moves with the condenser angle
        assert_rejects("operation.filling_deg", |p| {
            p.steam.condenser_angle_deg = 60.0;
            p.operation.filling_deg = Some(155.0);
        });
        for bad in [0, 3, 1_000_001] {
            assert_rejects("operation.steps_per_revolution", |p| {
                p.operation.steps_per_revolution = bad
            });
        }
        for bad in [f64::NAN, f64::INFINITY] {
            assert_rejects("operation.gravity_mps2", |p| p.operation.gravity_mps2 = bad);
        }
        let mut p = ExpanderParams::default();
        for fill in [1e-3, 15.0, 45.0, 90.0, 170.9] {
            p.operation.filling_deg = Some(fill);
            p.validate().unwrap();
        }
        p.operation.filling_deg = None;
        p.operation.speed_rpm = 0.0;
        p.operation.steps_per_revolution = 4;
        p.operation.gravity_mps2 = 0.0;
        p.validate().unwrap();
    }

    #[test]
    fn error_message_names_parameter_and_limit() {
        let mut p = ExpanderParams::default();
        p.geometry.rod_length_m = -1.0;
        let e = p.validate().unwrap_err();
        match &e {
            ParamError::Invalid {
                parameter, value, ..
            } => {
                assert_eq!(parameter, "geometry.rod_length_m");
                assert_eq!(*value, -1.0);
            }
            other => panic!("{other:?}"),
        }
        assert_eq!(
            e.to_string(),
            "invalid parameter `geometry.rod_length_m` = -1: must be greater than 0"
        );
        // the TOML path reaches the user through from_toml_str
        let e = ExpanderParams::from_toml_str("[geometry]\ntilt_deg = 95\n").unwrap_err();
        assert!(e.to_string().contains("geometry.tilt_deg"), "{e}");
    }

    #[test]
    fn extreme_values_never_panic() {
        let base: toml::Table =
            toml::from_str(&ExpanderParams::default().to_toml_string().unwrap()).unwrap();
        let floats = [
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            0.0,
            -0.0,
            -1.0,
            1e308,
            -1e308,
            5e-324,
            1e-300,
        ];
        let ints = [0i64, 1, 2, 3, -1, i64::MAX, 1_000_000, 1_000_001];
        fn paths(t: &toml::Table, prefix: Vec<String>, out: &mut Vec<Vec<String>>) {
            for (k, v) in t {
                let mut p = prefix.clone();
                p.push(k.clone());
                match v {
                    toml::Value::Table(sub) => paths(sub, p, out),
                    _ => out.push(p),
                }
            }
        }
        let mut all = Vec::new();
        paths(&base, Vec::new(), &mut all);
        all.push(vec!["geometry".into(), "cylinder_radius_m".into()]);
        assert_eq!(all.len(), 35);
        let mut accepted = 0;
        for path in &all {
            let values: Vec<toml::Value> = floats
                .iter()
                .map(|&f| toml::Value::Float(f))
                .chain(ints.iter().map(|&i| toml::Value::Integer(i)))
                .chain([toml::Value::Array(vec![toml::Value::Float(f64::NAN); 3])])
                .collect();
            for v in values {
                let mut t = base.clone();
                let mut cur = &mut t;
                for k in &path[..path.len() - 1] {
                    cur = cur.get_mut(k).unwrap().as_table_mut().unwrap();
                }
                cur.insert(path[path.len() - 1].clone(), v);
                let text = toml::to_string(&t).unwrap();
                if let Ok(p) = ExpanderParams::from_toml_str(&text) {
                    accepted += 1;
                    let _ = p.total_mass_kg() + p.piston_height_offset_m() + p.omega_rad_s();
                    let m = crate::steam::SteamModel::from_params(&p).unwrap();
                    let _ = m.work_per_revolution_j() + m.gas_brake_torque_nm(0.3);
                    let g = crate::geometry::ExpanderGeometry::from_params(&p);
                    assert!(g.piston_z(0.7, 0).is_finite(), "{text}");
                }
            }
        }
        assert!(accepted > 0);
    }
}
