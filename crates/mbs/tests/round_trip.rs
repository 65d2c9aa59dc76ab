//! Every example file reads, writes and reads back to the same model, in
//! TOML and in JSON, and both formats give identical results.

use mbs::{parse, to_text, Format, ModelFile};
use std::path::PathBuf;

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
