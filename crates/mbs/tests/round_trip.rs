//! Every example file reads, writes and reads back to the same model, in
//! TOML and in JSON, and both formats give identical results.

use mbs::{parse, to_text, Format, ModelFile};
use std::path::PathBuf;

mod support;
use support::{body, joint, marker};

fn examples() -> Vec<PathBuf> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/models");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| {
            matches!(
                p.extension().and_then(|e| e.to_str()),
                Some("toml" | "json")
            )
        })
        .collect();
    files.sort();
    assert!(files.len() >= 10, "{files:?}");
    files
}

/// Written in either format and read back, a file is the same model:
/// equal field by field (numbers included, to the bit), and writing the
/// read-back model again gives the same text.
#[test]
fn every_example_reads_writes_and_reads_back_the_same() {
    for path in examples() {
        let model = mbs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        for format in [Format::Toml, Format::Json] {
            let text = to_text(&model, format).unwrap();
            let back: ModelFile = parse(&text, format)
                .unwrap_or_else(|e| panic!("{} as {format:?}: {e}\n{text}", path.display()));
            assert_eq!(back, model, "{} as {format:?}", path.display());
            assert_eq!(to_text(&back, format).unwrap(), text);
        }
    }
}

/// The same model read from TOML and from JSON runs to bit-identical tables.
#[test]
fn toml_and_json_give_identical_results() {
    for path in examples() {
        let model = mbs::read(&path).unwrap();
        let mut tables = Vec::new();
        for format in [Format::Toml, Format::Json] {
            let file = parse(&to_text(&model, format).unwrap(), format).unwrap();
            let results = mbs::run::run_all(&file, &mut |_, _, _| {})
                .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            tables.push(
                results
                    .iter()
                    .map(|r| {
                        (
                            r.columns.clone(),
                            r.values.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
                        )
                    })
                    .collect::<Vec<_>>(),
            );
        }
        assert_eq!(tables[0], tables[1], "{}", path.display());
        assert!(!tables[0].is_empty());
    }
}

/// The JSON example is the TOML example of the same name, converted.
#[test]
fn the_json_example_is_its_toml_twin() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/models");
    let toml = mbs::read(&dir.join("pendulum.toml")).unwrap();
    let json = mbs::read(&dir.join("pendulum.json")).unwrap();
    assert_eq!(toml, json);
}

/// A file with friction on each joint kind's own contact (every field given, a dynamic
/// coefficient and a preload among them) and a generalized-alpha analysis
/// with error control: written in either format and read back, it is the
/// same file, and both build the friction elements the file states.
#[test]
fn friction_and_generalized_alpha_read_write_and_read_back_the_same() {
    use multibody::{FrictionGeometry, JointFriction};
    let mut text = String::from("name = \"frictions\"\n");
    for b in ["slider", "wheel", "knob"] {
        text += &body(b, 0.01);
    }
    text += &marker("o", "ground");
    for b in ["slider", "wheel", "knob"] {
        text += &marker(&format!("on_{b}"), b);
    }
    let joints = [
        ("prismatic", "guide", "on_slider", "o", "mu_static = 0.3, mu_dynamic = 0.2, transition_speed_mps = 1e-3, preload_n = 5.0, contact_length_m = 0.08"),
        ("cylindrical", "axle", "on_wheel", "on_slider", "mu_static = 0.1, transition_speed_mps = 2e-3, radius_m = 0.01, length_m = 0.03"),
        ("ball", "socket", "on_knob", "on_wheel", "mu_static = 0.05, mu_dynamic = 0.04, transition_speed_mps = 1e-4, radius_m = 0.012"),
    ];
    for (kind, name, marker_i, marker_j, friction) in joints {
        text += &joint(kind, name, marker_i, marker_j);
        text += &format!("friction = {{ {friction} }}\n");
    }
    text += r#"
[[analyses]]
type = "forward_dynamics"
name = "run"
time = { end = 1.0, steps = 10 }
integrator = { method = "generalized_alpha", spectral_radius = 0.6, step = 1e-3, newton = "full", error_control = { rtol = 1e-6, atol_angle = 1e-8 } }

[outputs]
friction = ["guide", "axle", "socket"]
energies = true
"#;
    let model = parse(&text, Format::Toml).unwrap();
    for format in [Format::Toml, Format::Json] {
        let written = to_text(&model, format).unwrap();
        let back: ModelFile = parse(&written, format).unwrap();
        assert_eq!(back, model, "{format:?}");
        assert_eq!(to_text(&back, format).unwrap(), written);
    }
    let law = |mu_static, mu_dynamic, transition_speed, preload, geometry| JointFriction {
        mu_static,
        mu_dynamic,
        transition_speed,
        preload,
        geometry,
    };
    let expected = [
        (
            "guide",
            law(
                0.3,
                0.2,
                1e-3,
                5.0,
                FrictionGeometry::Slider { length: 0.08 },
            ),
        ),
        (
            "axle",
            law(
                0.1,
                0.1,
                2e-3,
                0.0,
                FrictionGeometry::Pin {
                    radius: 0.01,
                    length: 0.03,
                },
            ),
        ),
        (
            "socket",
            law(
                0.05,
                0.04,
                1e-4,
                0.0,
                FrictionGeometry::Ball { radius: 0.012 },
            ),
        ),
    ];
    let built = mbs::build::build(&model, true).unwrap();
    let frictions = built.model.frictions();
    assert_eq!(frictions.len(), expected.len());
    for (name, want) in expected {
        let joint = built.joints[name];
        let f = frictions.iter().find(|f| f.joint == joint).unwrap();
        assert_eq!(f.friction, want, "{name}");
    }
}

/// Every friction geometry as a friction table and back: `friction_table`
/// names the contact and its fields, and `joint_friction` on a joint kind
/// that takes the contact reads the same law.
#[test]
fn every_friction_geometry_writes_a_table_that_reads_back_the_same_law() {
    use mbs::build::{friction_table, joint_friction};
    use mbs::schema::ContactSpec;
    use multibody::{FrictionGeometry as G, JointFriction};
    let cases = [
        (
            "revolute",
            G::Pin {
                radius: 0.01,
                length: 0.03,
            },
            ContactSpec::Pin,
        ),
        (
            "prismatic",
            G::Sleeve {
                radius: 0.04,
                length: 0.05,
            },
            ContactSpec::Sleeve,
        ),
        ("ball", G::Ball { radius: 0.012 }, ContactSpec::Ball),
        (
            "ball",
            G::LoadedBall { radius: 0.008 },
            ContactSpec::LoadedBall,
        ),
        ("prismatic", G::Slider { length: 0.08 }, ContactSpec::Slider),
        ("gear", G::Mesh { sliding_arm: 0.003 }, ContactSpec::Mesh),
    ];
    for (kind, geometry, contact) in cases {
        for mu_dynamic in [0.2, 0.3] {
            let law = JointFriction {
                mu_static: 0.3,
                mu_dynamic,
                transition_speed: 1e-3,
                preload: 2.0,
                geometry,
            };
            let table = friction_table(&law);
            assert_eq!(table.contact, Some(contact));
            assert_eq!(table.mu_dynamic.is_some(), mu_dynamic != 0.3);
            assert_eq!(joint_friction("f", kind, &table).unwrap(), law, "{kind}");
        }
    }
}
