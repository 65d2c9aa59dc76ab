//! The `expander` command: files, columns, errors, help.

use std::path::{Path, PathBuf};
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_expander"))
}

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("expander-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn files_in(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .map(|r| {
            r.filter_map(|e| e.ok())
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    v.sort();
    v
}

#[test]
fn run_writes_csv_json_and_svg_with_the_required_columns() {
    let out = temp_dir("run");
    let status = bin()
        .args([
            "run", "--rpm", "2000", "--fill", "45", "--steps", "36", "--out",
        ])
        .arg(&out)
        .status()
        .unwrap();
    assert!(status.success());
    let csv = std::fs::read_to_string(out.join("n2000_fill45.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let mut required: Vec<String> = vec!["phi_deg".into()];
    for k in 1..=5 {
        required.push(format!("p{k}_pa"));
        required.push(format!("piston{k}_z_m"));
        required.push(format!("piston{k}_vz_mps"));
        required.push(format!("piston{k}_lateral_radial_n"));
        required.push(format!("piston{k}_lateral_tangential_n"));
    }
    for c in ["brake_torque_nm", "gear_tooth_force_n"] {
        required.push(c.into());
    }
    for b in ["shaft", "plate"] {
        for c in ["x", "y", "z"] {
            required.push(format!("{b}_bearing_f{c}_n"));
        }
    }
    for r in &required {
        assert!(header.contains(&r.as_str()), "missing column {r}");
    }
    let units = [
        "_deg", "_s", "_pa", "_m", "_mps", "_mps2", "_n", "_nm", "_rad_s", "_j",
    ];
    for h in &header {
        assert!(
            units.iter().any(|u| h.ends_with(u)),
            "column {h} has no unit suffix"
        );
    }
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 36);
    let first: Vec<f64> = rows[0].split(',').map(|x| x.parse().unwrap()).collect();
    assert_eq!(first[0], 0.0, "the first row is phi = 0");
    assert_eq!(first.len(), header.len());
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("n2000_fill45.json")).unwrap())
            .unwrap();
    assert!(json["work_balance"]["steam_work_j"].as_f64().unwrap() > 0.0);
    assert!(json["quantities"]["brake_torque_nm"]["min_at_phi_deg"].is_number());
    for f in files_in(&out) {
        assert!(!f.starts_with('.'), "a temporary file was left: {f}");
        if f.ends_with(".svg") {
            let s = std::fs::read_to_string(out.join(&f)).unwrap();
            assert!(s.starts_with("<svg") || s.starts_with("<?xml"), "{f}");
        }
    }
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn bad_input_names_the_parameter_and_writes_nothing() {
    let out = temp_dir("bad");
    let o = bin()
        .args(["run", "--rpm", "2000", "--fill", "200", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("operation.filling_deg"), "{err}");
    assert!(files_in(&out).is_empty(), "files written on error");

    let params = std::env::temp_dir().join(format!(
        "expander-cli-{}-short-rod.toml",
        std::process::id()
    ));
    std::fs::write(&params, "[geometry]\nrod_length_m = 0.001\n").unwrap();
    let o = bin()
        .args(["run", "--rpm", "2000", "--no-steam", "--params"])
        .arg(&params)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("geometry.rod_length_m"), "{err}");
    assert!(files_in(&out).is_empty());

    let o = bin()
        .args(["run", "--rpm", "-5", "--no-steam", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("operation.speed_rpm"));
    let _ = std::fs::remove_file(&params);
}

#[test]
fn every_subcommand_has_help() {
    for args in [
        vec!["--help"],
        vec!["run", "--help"],
        vec!["paper", "--help"],
        vec!["params", "--help"],
    ] {
        let o = bin().args(&args).output().unwrap();
        assert!(o.status.success(), "{args:?}");
        assert!(
            String::from_utf8_lossy(&o.stdout).contains("Usage"),
            "{args:?}"
        );
    }
}

#[test]
fn default_params_round_trip_through_the_command() {
    let o = bin().args(["params"]).output().unwrap();
    assert!(o.status.success());
    let text = String::from_utf8(o.stdout).unwrap();
    let p = expander::ExpanderParams::from_toml_str(&text).unwrap();
    assert_eq!(p, expander::ExpanderParams::default());
}
