//! Parameters of the Ranotor expander model, read from and written to TOML,
//! one module per TOML table.
//!
//! Every value of the reference definition (`shared/spec/expander.md`) is a
//! field here, with the spec's value as its default. SI units throughout;
//! angles are given in degrees (fields named `*_deg`). Values that the paper
//! does not give and the spec fixes by assumption are marked **assumed** in
//! their docs. Derived geometry is in [`crate::geometry::ExpanderGeometry`].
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

mod bodies;
mod counterweight;
mod free_running;
mod geometry;
mod operation;
mod paths;
mod steam;
mod tribology;

pub use bodies::{BodyParams, RigidBodyParams};
pub use counterweight::{Counterweight, MAX_COUNTERWEIGHTS};
pub use free_running::{BrakeLaw, FreeRunningIntegrator, FreeRunningParams};
pub mod resolved;
pub use geometry::{GeometryParams, MAX_PISTON_COUNT};
pub use operation::{
    OperationParams, MAX_GRAVITY_MPS2, MAX_SPEED_RPM, MAX_STEPS_PER_REVOLUTION, MIN_SPEED_RPM,
};
pub use paths::{parameter_paths, unit_of, ParameterPath, ValueKind};
pub use steam::{SteamParams, MAX_KAPPA, MAX_PRESSURE_PA};
pub use tribology::{
    BallParams, JournalParams, MeshParams, SkirtParams, TribologyParams, CONTACT_LENGTH_RANGE_M,
    MAX_FRICTION_COEFFICIENT,
};

pub use crate::error::ParamError;

/// Body masses \[kg\]: twelve decades either side of the paper's (0.4 to
/// 1.6 kg), the mass ratios the scaling tests hold to the paper's checks
/// (pistons 1e-12 and 1e12 times their mass); a piston of 1e15 kg or a
/// shaft of 1e-15 kg already stops the position assembly converging: the
/// KKT matrix then mixes scales that double precision cannot resolve.
pub const MASS_RANGE_KG: (f64, f64) = (1e-13, 1e12);

/// The largest principal moment of inertia \[kg m^2\]: the paper's are
/// 3e-5 to 2e-2; a plate or rod of 1e12 kg m^2 stops the position assembly
/// converging. No lower limit but 0: pistons of 1e-12 times their inertia
/// (9.3e-17) pass the scaling tests, while a shaft's fails near 1e-16 at
/// some speeds; such a failure names the shaft angle and the joints.
pub const MAX_INERTIA_KGM2: f64 = 1e9;
use crate::geometry::ExpanderGeometry;
use serde::{Deserialize, Serialize};
use std::path::Path;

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
    /// The contact interfaces and their friction (off by default).
    pub tribology: TribologyParams,
}

impl ExpanderParams {
    /// The case's name in file names and model files: `n{speed}_fill{filling}`
    /// or `n{speed}_no_steam`, speed in rpm and filling in degrees, each in
    /// its shortest exact form (`n2000_fill45`, `n1234.56789_fill22.5`,
    /// `n2000_fill1e-300`; -0 is 0), so that cases of different values never
    /// share a name.
    pub fn case_name(&self) -> String {
        let exact = |v: f64| outputs::number::num(if v == 0.0 { 0.0 } else { v });
        let rpm = exact(self.operation.speed_rpm);
        match self.operation.filling_deg {
            Some(f) => format!("n{rpm}_fill{}", exact(f)),
            None => format!("n{rpm}_no_steam"),
        }
    }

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
        for (name, body) in self.bodies.named() {
            body.validate(name)?;
        }
        self.geometry
            .validate(|g| resolved::ExpanderGeometry::new(g).max_rod_offset_m())?;
        let reach = self.geometry.rod_length_m + self.geometry.plate_radius_m;
        let count = self.bodies.counterweights.len();
        ensure(
            count <= MAX_COUNTERWEIGHTS,
            "bodies.counterweights",
            count as f64,
            format!("at most {MAX_COUNTERWEIGHTS} counterweights"),
        )?;
        for (k, c) in self.bodies.counterweights.iter().enumerate() {
            c.validate(k, reach)?;
        }
        self.steam.validate()?;
        let (bore, max_bore) = (
            self.steam.bore_m,
            2.0 * ExpanderGeometry::new(&self.geometry).cylinder_radius_m,
        );
        let limit = format!(
            "less than twice the cylinder radius y_cyl, {} m \
             (a cylinder cannot reach across the shaft axis)",
            crate::error::short_number(max_bore, 12)
        );
        ensure(bore < max_bore, "steam.bore_m", bore, limit)?;
        self.operation.validate(self.steam.condenser_angle_deg)?;
        self.free_running.validate()?;
        self.tribology.validate()
    }

    /// phi_fill \[rad\], `None` for no steam.
    pub fn filling_rad(&self) -> Option<f64> {
        self.operation.filling_rad()
    }
    /// omega [rad/s].
    pub fn omega_rad_s(&self) -> f64 {
        self.operation.omega_rad_s()
    }
    /// Mass of the 2 + 2N bodies: shaft + plate + N (piston + rod), and of
    /// the shaft's counterweights \[kg\] (7.569 kg for the defaults).
    pub fn total_mass_kg(&self) -> f64 {
        let b = &self.bodies;
        let machine = b.shaft.mass_kg
            + b.plate.mass_kg
            + self.geometry.piston_count as f64 * (b.piston.mass_kg + b.rod.mass_kg);
        b.counterweights.iter().fold(machine, |m, c| m + c.mass_kg)
    }
}

/// `Ok` if `ok`, else the error that `parameter` = `value` must be `limit`.
pub(crate) fn ensure(
    ok: bool,
    parameter: &str,
    value: f64,
    limit: impl Into<String>,
) -> Result<(), ParamError> {
    if ok {
        Ok(())
    } else {
        Err(ParamError::invalid(parameter, value, limit))
    }
}

pub(crate) fn finite(name: &str, v: f64) -> Result<(), ParamError> {
    ensure(v.is_finite(), name, v, "a finite number")
}

pub(crate) fn positive(name: &str, v: f64) -> Result<(), ParamError> {
    finite(name, v)?;
    ensure(v > 0.0, name, v, "greater than 0")
}

/// Each principal moment of `j` [kg m^2] at most the sum of the other two;
/// `name` is the array's TOML path. A small relative tolerance admits thin
/// rods and flat discs whose moments satisfy the inequality with equality.
pub(crate) fn triangle_inequality(name: &str, j: [f64; 3]) -> Result<(), ParamError> {
    for k in 0..3 {
        let others = j[(k + 1) % 3] + j[(k + 2) % 3];
        let ok = j[k] <= others * (1.0 + 1e-12);
        // The name and limit are written only for a value at fault.
        if !ok {
            let limit = format!(
                "at most the sum of the other two principal moments ({}) \
                 (triangle inequality)",
                crate::error::short_number(others, 12)
            );
            ensure(ok, &format!("{name}[{k}]"), j[k], limit)?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::summary::{to_json, SummaryBuilder};

    /// No null (a NaN or infinity in serde_json) but the two optional entries.
    fn finite_json(v: &serde_json::Value, key: &str) -> bool {
        match v {
            serde_json::Value::Null => key == "filling_deg" || key == "phase_boundaries_deg",
            serde_json::Value::Object(m) => m.iter().all(|(k, x)| finite_json(x, k)),
            serde_json::Value::Array(a) => a.iter().all(|x| finite_json(x, key)),
            _ => true,
        }
    }

    #[test]
    fn defaults_are_the_spec_values_and_valid() {
        let p = ExpanderParams::default();
        p.validate().unwrap();
        assert_eq!(p.geometry.piston_count, 5);
        assert!((p.total_mass_kg() - (1.565 + 1.639 + 5.0 * (0.408 + 0.465))).abs() < 1e-12);
        assert!((p.omega_rad_s() - 2000.0 * std::f64::consts::TAU / 60.0).abs() < 1e-12);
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
        // wrong types and shapes are parse errors too; a wrong length names
        // the key and the expected length
        for (body, values) in [
            ("shaft", "[1.0, 1.0]"),
            ("rod", "[1e-3, 1e-3, 1e-4, 1e-3]"),
            ("plate", "[1e-3, 1e-3, 1e-3, 1e-3, nan]"),
            ("piston", "[]"),
        ] {
            let text = format!("[bodies.{body}]\ninertia_kgm2 = {values}\n");
            match ExpanderParams::from_toml_str(&text) {
                Err(ParamError::Parse(m)) => assert!(
                    m.contains(&format!("`bodies.{body}.inertia_kgm2` has"))
                        && m.contains("it must have 3"),
                    "{m}"
                ),
                other => panic!("{text}: {other:?}"),
            }
        }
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

    /// Each TOML snippet is rejected with an error naming the parameter.
    #[test]
    fn validation_names_the_parameter_at_fault() {
        // table.key | bad values | the parameter named (if not the key)
        let table = "
            geometry.rod_length_m | 0.0; -0.2; nan; 1e-3; 58.6; 1e6
            geometry.cylinder_radius_m | 0.5 | geometry.rod_length_m
            geometry.cylinder_radius_m | 0.0; -0.05; nan
            geometry.tilt_deg | 0.0; -5.0; 9e-7; 90.0; 120.0; nan
            geometry.plate_radius_m | 0.0; -0.05; inf
            geometry.pitch_radius_factor | 0.0; -1.5; nan; 9e-3; 101.0
            geometry.shaft_com_z_m | nan; -inf; 0.26; -0.26; 1e3
            geometry.plate_com_z_m | nan; 0.059; -0.06; 1e3
            geometry.rod_com_fraction | -0.1; 1.1; nan
            geometry.piston_count | 0; 1001
            steam.admission_pressure_pa | -1.0; nan; inf; 1.0001e9; 1e100
            steam.condenser_pressure_pa | -1.0; nan; inf; 1.0001e9; 1e100; 300e5
            steam.back_pressure_pa | -1.0; nan; inf; 1.0001e9; 1e100; 1e9; 2.5000001e7
            steam.kappa | 1.0; 0.5; nan; 1.67; 100.0
            steam.bore_m | 0.0; -0.04; nan; 9e-7; 1e-300; 0.1135; 1.0; 1e10
            steam.condenser_angle_deg | -1.0; 180.0; 200.0; nan
            steam.clearance_ratio | 0.0; -0.04; nan
            operation.speed_rpm | -1.0; 100001.0; nan; 1e-6; 5e-324; 9.9e-4
            operation.filling_deg | 0.0; -10.0; 171.0; 175.0; 180.0; nan
            operation.steps_per_revolution | 0; 3; 1000001
            operation.gravity_mps2 | nan; inf; 1.0001e4; -1e12
            tribology.transition_speed_mps | 0.0; -1e-3; nan; 1.5
            tribology.piston_cylinder.skirt_length_m | 0.0; -0.04; nan; 9e-7; 11.0
            tribology.piston_cylinder.friction_coefficient | -0.1; nan; inf; 1.01
            tribology.rod_plate_ball.ball_radius_m | 0.0; -0.01; nan
            tribology.rod_plate_ball.friction_coefficient | -1e-300; 2.0
            tribology.rod_piston_ball.ball_radius_m | 0.0; inf
            tribology.rod_piston_ball.friction_coefficient | -0.1
            tribology.shaft_bearing.journal_diameter_m | 0.0; -0.03
            tribology.shaft_bearing.width_m | 0.0; nan
            tribology.shaft_bearing.friction_coefficient | -0.1; nan
            tribology.plate_bearing.journal_diameter_m | 0.0
            tribology.plate_bearing.width_m | -1.0
            tribology.plate_bearing.friction_coefficient | 1.5
            tribology.gear_mesh.face_width_m | 0.0
            tribology.gear_mesh.module_m | 0.0; 1e3
            tribology.gear_mesh.friction_coefficient | -0.2";
        let mut cases: Vec<(String, String)> = Vec::new();
        for line in table.trim().lines() {
            let cols: Vec<&str> = line.split(" | ").map(str::trim).collect();
            let (t, key) = cols[0].rsplit_once('.').unwrap();
            for v in cols[1].split("; ") {
                let name = cols.get(2).unwrap_or(&cols[0]);
                cases.push((format!("[{t}]\n{key} = {v}\n"), name.to_string()));
            }
        }
        for b in ["shaft", "plate", "piston", "rod"] {
            let t = format!("bodies.{b}");
            // beyond [1e-13, 1e12] kg the solve fails in double precision
            for v in [
                "0.0", "-1.0", "nan", "inf", "1e-300", "9e-14", "1.1e12", "1e300",
            ] {
                cases.push((format!("[{t}]\nmass_kg = {v}\n"), format!("{t}.mass_kg")));
            }
            for v in ["1.1e9", "1e300"] {
                let text = format!("[{t}]\ninertia_kgm2 = [{v}, {v}, {v}]\n");
                cases.push((text, format!("{t}.inertia_kgm2[0]")));
            }
            for k in 0..3 {
                // non-positive, NaN, and against the triangle inequality
                for bad in ["0.0", "-1e-3", "nan", "2.5e-3"] {
                    let mut j = ["1e-3"; 3];
                    j[k] = bad;
                    let text = format!("[{t}]\ninertia_kgm2 = [{}]\n", j.join(", "));
                    cases.push((text, format!("{t}.inertia_kgm2[{k}]")));
                }
            }
        }
        // a counterweight of 1e300 kg passes "at least 0" but not the solve
        for v in ["1e300", "1.1e12"] {
            cases.push((
                format!(
                    "[[bodies.counterweights]]\nmass_kg = {v}\nradius_m = 0.05\nz_m = 0.0\n\
                     angle_deg = 0.0\n"
                ),
                "bodies.counterweights[0].mass_kg".into(),
            ));
        }
        cases.push((
            "[[bodies.counterweights]]\nmass_kg = 1.0\nradius_m = 0.05\nz_m = 0.0\n\
             angle_deg = 0.0\ninertia_kgm2 = [1e300, 1e300, 1e300]\n"
                .into(),
            "bodies.counterweights[0].inertia_kgm2[0]".into(),
        ));
        // the filling limit moves with the condenser angle
        cases.push((
            "[steam]\ncondenser_angle_deg = 60.0\n[operation]\nfilling_deg = 155.0\n".into(),
            "operation.filling_deg".into(),
        ));
        for (text, name) in &cases {
            match ExpanderParams::from_toml_str(text) {
                Err(e @ ParamError::Invalid { .. }) => {
                    assert!(e.to_string().contains(name.as_str()), "{text}: {e}")
                }
                other => panic!("{text}: expected an error naming {name}, got {other:?}"),
            }
        }
        // the limits themselves, and equality in the triangle inequality (thin disc)
        for text in [
            "[bodies.piston]\nmass_kg = 1e-13\ninertia_kgm2 = [1e-300, 1e-300, 1e-300]",
            "[bodies.rod]\nmass_kg = 1e12\ninertia_kgm2 = [1e9, 1e9, 1e9]",
            "[steam]\nback_pressure_pa = 2.5e7",
            "[bodies.plate]\ninertia_kgm2 = [3e-3, 3e-3, 6e-3]",
            "[geometry]\ntilt_deg = 1e-6\npitch_radius_factor = 0.01\nrod_length_m = 58.5",
            "[geometry]\npitch_radius_factor = 100.0\n[steam]\nbore_m = 1e-6",
            "[geometry]\nrod_com_fraction = 1.0\npiston_count = 1\ncylinder_radius_m = 0.06\n\
             shaft_com_z_m = -0.2585\nplate_com_z_m = 0.0585",
            "[steam]\ncondenser_pressure_pa = 0.0\ncondenser_angle_deg = 0.0\n\
             kappa = 1.6666666666666667\nbore_m = 0.1134\nadmission_pressure_pa = 1e9",
            "[steam]\nadmission_pressure_pa = 0.0\ncondenser_pressure_pa = 0.0",
            "[operation]\nfilling_deg = 1e-3",
            "[operation]\nfilling_deg = 170.9",
            "[operation]\nfilling_deg = \"none\"\nspeed_rpm = 0.0\nsteps_per_revolution = 4\n\
             gravity_mps2 = 0.0",
            "[operation]\nspeed_rpm = 1e-3\ngravity_mps2 = -1e4",
        ] {
            ExpanderParams::from_toml_str(text).unwrap();
        }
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
        // a limit computed from a huge value is written short, not in 300 digits
        let e = ExpanderParams::from_toml_str("[geometry]\nplate_radius_m = 1e300\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("offset 3.0153689607e298 m"), "{e}");
        // very small and very large values are written short
        p.geometry.rod_length_m = -1e-300;
        assert!(p
            .validate()
            .unwrap_err()
            .to_string()
            .contains("= -1e-300: must"));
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
        assert_eq!(all.len(), 51);
        let (mut accepted, mut ran) = (0, 0);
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
                if let Ok(mut p) = ExpanderParams::from_toml_str(&text) {
                    accepted += 1;
                    let g = crate::geometry::ExpanderGeometry::from_params(&p);
                    assert!(g.piston_z(0.7, 0).is_finite(), "{text}");
                    // A short revolution either fails with an error or gives
                    // a summary of finite numbers only.
                    p.operation.steps_per_revolution = 4;
                    let mut summary = SummaryBuilder::new(p.geometry.piston_count);
                    let run = crate::revolution::run_revolution_with(
                        &p,
                        |_, r| {
                            summary.add(r);
                            Ok(())
                        },
                        |_, _| {},
                    );
                    if let Ok(json) = run
                        .and_then(|info| summary.finish(&info))
                        .and_then(|s| to_json(&s))
                    {
                        let v: serde_json::Value = serde_json::from_slice(&json).unwrap();
                        assert!(finite_json(&v, ""), "{text}: {v}");
                        ran += 1;
                    }
                }
            }
        }
        assert!(
            accepted > 100 && ran > 100,
            "{accepted} accepted, {ran} ran"
        );
    }
}
