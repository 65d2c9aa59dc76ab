//! The parts of an FMI 3.0 co-simulation unit (FMU) that do not depend on
//! the model: its variables, the model description that declares them,
//! the token that ties the description to the resources, and the archive.
//! `mbs fmu` writes a model file's unit with them (module fmu), and the
//! expander's unit is declared and packed by the same functions.

use crate::error::{MbsError, Result};
use std::io::Write;

/// What a variable is to the importer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set by the importer at any communication point.
    Input,
    /// Computed by the unit.
    Output,
    /// Fixed during a run, settable before initialisation.
    Parameter,
}

/// One Float64 variable.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Name.
    pub name: String,
    /// Value reference (0 is time).
    pub vr: u32,
    /// Input, output or parameter.
    pub causality: Causality,
    /// Unit as the description names it (`N.m`), `None` when dimensionless.
    pub unit: Option<String>,
    /// Start value (inputs and parameters).
    pub start: Option<f64>,
    /// Description.
    pub description: String,
}

/// What the description says of the unit beside its variables.
#[derive(Debug, Clone, PartialEq)]
pub struct Header<'a> {
    /// The model identifier: the shared library's file name in the archive.
    pub identifier: &'a str,
    /// The model's name.
    pub model_name: &'a str,
    /// One sentence on what it computes.
    pub description: &'a str,
    /// The instantiation token ([`instantiation_token`]).
    pub token: &'a str,
    /// The program that wrote the description, with its version.
    pub generation_tool: &'a str,
    /// The default experiment: start, stop and step [s].
    pub experiment: [f64; 3],
}

/// The token that ties the description to the file the library reads: a
/// 64-bit FNV-1a hash of the file's text, in the standard's brace form.
pub fn instantiation_token(text: &str) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in text.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    let g = h.to_be_bytes();
    format!(
        "{{{:02x}{:02x}{:02x}{:02x}-{:02x}{:02x}-{:02x}{:02x}-0000-000000000000}}",
        g[0], g[1], g[2], g[3], g[4], g[5], g[6], g[7]
    )
}

/// Text with the XML attribute specials escaped.
pub fn xml(text: &str) -> String {
    let mut s = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => s.push_str("&amp;"),
            '<' => s.push_str("&lt;"),
            '>' => s.push_str("&gt;"),
            '"' => s.push_str("&quot;"),
            '\'' => s.push_str("&apos;"),
            c => s.push(c),
        }
    }
    s
}

/// The SI base units of a unit name, with its factor to them; `None` for
/// a name without a known decomposition (declared without one).
fn base_unit(unit: &str) -> Option<(&'static str, f64)> {
    use std::f64::consts::PI;
    Some(match unit {
        "Pa" => (r#"kg="1" m="-1" s="-2""#, 1.0),
        "deg" => (r#"rad="1""#, PI / 180.0),
        "rad" => (r#"rad="1""#, 1.0),
        "rad/s" => (r#"rad="1" s="-1""#, 1.0),
        "rpm" => (r#"rad="1" s="-1""#, PI / 30.0),
        "N.m" | "J" => (r#"kg="1" m="2" s="-2""#, 1.0),
        "W" => (r#"kg="1" m="2" s="-3""#, 1.0),
        "N" => (r#"kg="1" m="1" s="-2""#, 1.0),
        "kg" => (r#"kg="1""#, 1.0),
        "m" => (r#"m="1""#, 1.0),
        "s" => (r#"s="1""#, 1.0),
        "kg.m2" => (r#"kg="1" m="2""#, 1.0),
        "N.m.s" => (r#"kg="1" m="2" s="-1""#, 1.0),
        "m/s" => (r#"m="1" s="-1""#, 1.0),
        "m/s2" => (r#"m="1" s="-2""#, 1.0),
        "Pa.m/s" => (r#"kg="1" s="-3""#, 1.0),
        _ => return None,
    })
}

/// The description's unit of a table column, from its name's last part
/// (`docs/columns.md`: `_nm`, `_rad_s`, ...); `None` when dimensionless.
pub fn column_unit(column: &str) -> Option<&'static str> {
    const SUFFIXES: [(&str, &str); 16] = [
        ("_rad_s", "rad/s"),
        ("_pa_mps", "Pa.m/s"),
        ("_mps2", "m/s2"),
        ("_mps", "m/s"),
        ("_kgm2", "kg.m2"),
        ("_nm", "N.m"),
        ("_rad", "rad"),
        ("_deg", "deg"),
        ("_rpm", "rpm"),
        ("_kg", "kg"),
        ("_pa", "Pa"),
        ("_n", "N"),
        ("_m", "m"),
        ("_j", "J"),
        ("_w", "W"),
        ("_s", "s"),
    ];
    SUFFIXES
        .iter()
        .find(|(s, _)| column.ends_with(s))
        .map(|&(_, u)| u)
}

/// The shortest text that reads back as `x` (`0.1`, `1e-300`).
fn number(x: f64) -> String {
    let plain = format!("{x}");
    let exp = format!("{x:e}");
    if exp.len() < plain.len() {
        exp
    } else {
        plain
    }
}

/// The FMI 3.0 model description of a co-simulation unit with `variables`.
pub fn model_description(header: &Header, variables: &[Variable]) -> String {
    let mut units: Vec<&str> = variables.iter().filter_map(|v| v.unit.as_deref()).collect();
    units.push("s");
    units.sort_unstable();
    units.dedup();
    let mut s = String::new();
    s.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    s.push_str(&format!(
        "<fmiModelDescription fmiVersion=\"3.0\" modelName=\"{}\" instantiationToken=\"{}\" \
         description=\"{}\" generationTool=\"{}\" variableNamingConvention=\"flat\">\n",
        xml(header.model_name),
        xml(header.token),
        xml(header.description),
        xml(header.generation_tool)
    ));
    s.push_str(&format!(
        "  <CoSimulation modelIdentifier=\"{}\" \
         canHandleVariableCommunicationStepSize=\"true\" canGetAndSetFMUState=\"false\" \
         canSerializeFMUState=\"false\" providesDirectionalDerivatives=\"false\" \
         providesAdjointDerivatives=\"false\" hasEventMode=\"false\" \
         canReturnEarlyAfterIntermediateUpdate=\"false\" needsExecutionTool=\"false\" \
         canBeInstantiatedOnlyOncePerProcess=\"false\"/>\n",
        xml(header.identifier)
    ));
    s.push_str("  <UnitDefinitions>\n");
    for u in &units {
        match base_unit(u) {
            Some((base, factor)) if factor != 1.0 => s.push_str(&format!(
                "    <Unit name=\"{}\"><BaseUnit {base} factor=\"{}\"/></Unit>\n",
                xml(u),
                number(factor)
            )),
            Some((base, _)) => s.push_str(&format!(
                "    <Unit name=\"{}\"><BaseUnit {base}/></Unit>\n",
                xml(u)
            )),
            None => s.push_str(&format!("    <Unit name=\"{}\"/>\n", xml(u))),
        }
    }
    s.push_str("  </UnitDefinitions>\n");
    s.push_str(
        "  <LogCategories>\n    <Category name=\"logStatusError\" description=\"refused \
         values, failed steps and calls out of order\"/>\n  </LogCategories>\n",
    );
    let [start, stop, step] = header.experiment;
    s.push_str(&format!(
        "  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\" stepSize=\"{}\"/>\n",
        number(start),
        number(stop),
        number(step)
    ));
    s.push_str("  <ModelVariables>\n");
    s.push_str(
        "    <Float64 name=\"time\" valueReference=\"0\" causality=\"independent\" \
         variability=\"continuous\" unit=\"s\" description=\"time\"/>\n",
    );
    for v in variables {
        let (causality, variability) = match v.causality {
            Causality::Input => ("input", "continuous"),
            Causality::Output => ("output", "continuous"),
            Causality::Parameter => ("parameter", "fixed"),
        };
        s.push_str(&format!(
            "    <Float64 name=\"{}\" valueReference=\"{}\" causality=\"{causality}\" \
             variability=\"{variability}\"",
            xml(&v.name),
            v.vr
        ));
        if let Some(u) = &v.unit {
            s.push_str(&format!(" unit=\"{}\"", xml(u)));
        }
        if let Some(x) = v.start {
            s.push_str(&format!(" start=\"{}\"", number(x)));
        }
        s.push_str(&format!(" description=\"{}\"/>\n", xml(&v.description)));
    }
    s.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    let outputs = variables
        .iter()
        .filter(|v| v.causality == Causality::Output);
    for v in outputs.clone() {
        s.push_str(&format!("    <Output valueReference=\"{}\"/>\n", v.vr));
    }
    for v in outputs {
        s.push_str(&format!(
            "    <InitialUnknown valueReference=\"{}\"/>\n",
            v.vr
        ));
    }
    s.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    s
}

/// The platform folder of the archive's `binaries/` for this build.
pub fn platform() -> Result<&'static str> {
    match (std::env::consts::ARCH, std::env::consts::OS) {
        ("x86_64", "linux") => Ok("x86_64-linux"),
        ("aarch64", "linux") => Ok("aarch64-linux"),
        ("x86_64", "macos") => Ok("x86_64-darwin"),
        ("aarch64", "macos") => Ok("aarch64-darwin"),
        ("x86_64", "windows") => Ok("x86_64-windows"),
        (arch, os) => Err(MbsError::Fmu(format!(
            "an FMU for {arch}-{os} has no platform folder in the FMI standard"
        ))),
    }
}

/// The platform folder of an FMI 2.0 archive's `binaries/` for this build
/// (2.0 names only the operating system and the word size).
pub fn platform_fmi2() -> Result<&'static str> {
    match (std::env::consts::ARCH, std::env::consts::OS) {
        ("x86_64", "linux") => Ok("linux64"),
        ("x86_64", "macos") | ("aarch64", "macos") => Ok("darwin64"),
        ("x86_64", "windows") => Ok("win64"),
        (arch, os) => Err(MbsError::Fmu(format!(
            "an FMI 2.0 unit for {arch}-{os} has no platform folder in the standard"
        ))),
    }
}

/// The FMU archive: the description, the library as
/// `binaries/PLATFORM/IDENTIFIER.so` ([`platform`] or [`platform_fmi2`])
/// and the resources, in memory, for the caller to write atomically.
pub fn archive(
    description: &str,
    platform: &str,
    identifier: &str,
    library: &[u8],
    resources: &[(&str, &[u8])],
) -> Result<Vec<u8>> {
    let fail = |e: String| MbsError::Fmu(format!("the FMU archive: {e}"));
    let mut zip = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Stored)
        .unix_permissions(0o644);
    let lib_name = format!(
        "binaries/{platform}/{identifier}{}",
        std::env::consts::DLL_SUFFIX
    );
    let mut files: Vec<(String, &[u8])> = vec![
        ("modelDescription.xml".to_string(), description.as_bytes()),
        (lib_name, library),
    ];
    for (name, bytes) in resources {
        files.push((format!("resources/{name}"), bytes));
    }
    for (name, bytes) in files {
        zip.start_file(name.as_str(), opts)
            .map_err(|e| fail(e.to_string()))?;
        zip.write_all(bytes).map_err(|e| fail(e.to_string()))?;
    }
    let cursor = zip.finish().map_err(|e| fail(e.to_string()))?;
    Ok(cursor.into_inner())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn column_units_follow_the_last_suffix() {
        assert_eq!(column_unit("crank.rotation_rad"), Some("rad"));
        assert_eq!(
            column_unit("crank.angular_velocity_world_z_rad_s"),
            Some("rad/s")
        );
        assert_eq!(column_unit("slide.force_world_y_n"), Some("N"));
        assert_eq!(column_unit("motor.effort_nm"), Some("N.m"));
        assert_eq!(column_unit("tip.acceleration_world_x_mps2"), Some("m/s2"));
        assert_eq!(column_unit("kinetic_energy_j"), Some("J"));
        assert_eq!(column_unit("mechanical_efficiency"), None);
    }

    #[test]
    fn the_token_changes_with_the_text() {
        let a = instantiation_token("a = 1");
        assert_eq!(a.len(), 38);
        assert_ne!(a, instantiation_token("a = 2"));
    }
}
