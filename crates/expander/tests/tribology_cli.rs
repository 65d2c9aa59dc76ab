//! `expander tribology`: its files, their columns, the summary against the
//! CSVs, bad input, help; and `expander run` unchanged by a `[tribology]`
//! table without friction.

use std::collections::HashSet;
use std::path::Path;
use std::process::Output;

mod support;
use support::{bin, files_in, read_csv, stderr, temp_dir};

fn tribology(args: &[&str], params: Option<&Path>, out: &Path) -> Output {
    let mut c = bin();
    c.arg("tribology").args(args).arg("--out").arg(out);
    if let Some(p) = params {
        c.arg("--params").arg(p);
    }
    c.output().unwrap()
}

const FRICTION: &str = "[tribology.piston_cylinder]\nfriction_coefficient = 0.05\n\
    [tribology.rod_plate_ball]\nfriction_coefficient = 0.05\n\
    [tribology.rod_piston_ball]\nfriction_coefficient = 0.05\n\
    [tribology.shaft_bearing]\nfriction_coefficient = 0.01\n\
    [tribology.plate_bearing]\nfriction_coefficient = 0.01\n\
    [tribology.gear_mesh]\nfriction_coefficient = 0.05\n";

fn interface_names() -> Vec<String> {
    let mut names: Vec<String> = ["shaft_bearing", "plate_bearing", "gear_mesh"]
        .map(String::from)
        .to_vec();
    for k in 1..=5 {
        for n in ["rod{}_plate_ball", "rod{}_piston_ball", "piston{}_cylinder"] {
            names.push(n.replace("{}", &k.to_string()));
        }
    }
    names
}

/// One CSV per interface with the required columns first (unique names,
/// each ending in its SI unit), one row per step from phi = 0 with
/// time = phi / omega; the summary's energy per interface is the sum of
/// its CSV's friction power times the step's time (to the CSV's ten
/// digits), the total is their sum, and the efficiency is -W_brake / W_steam.
#[test]
fn tribology_writes_a_load_cycle_per_interface_a_summary_and_figures() {
    let out = temp_dir("files");
    let params = out.with_extension("toml");
    std::fs::write(&params, FRICTION).unwrap();
    let steps = 36;
    let o = tribology(
        &["--rpm", "2000", "--fill", "45", "--steps", "36"],
        Some(&params),
        &out,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let line = String::from_utf8_lossy(&o.stdout);
    assert!(line.contains("friction loss") && line.contains("mechanical efficiency"));
    let names = interface_names();
    let mut expected: Vec<String> = names.iter().map(|n| format!("{n}.csv")).collect();
    expected.extend(
        [
            "summary.json",
            "load_vs_sliding_speed.svg",
            "pv_over_revolution.svg",
            "losses.svg",
        ]
        .map(String::from),
    );
    expected.sort();
    assert_eq!(files_in(&out), expected);
    let json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("summary.json")).unwrap()).unwrap();
    let required = [
        "time_s",
        "phi_deg",
        "normal_load_n",
        "sliding_speed_mps",
        "contact_pressure_pa",
        "pv_pa_mps",
        "friction_power_w",
    ];
    let units = ["_s", "_deg", "_n", "_mps", "_pa", "_w", "_nm", "_rad_s"];
    let omega = 2000.0 * std::f64::consts::PI / 30.0;
    let dt = std::f64::consts::TAU / (steps as f64 * omega);
    let mut total = 0.0;
    for (k, name) in names.iter().enumerate() {
        let (header, rows) = read_csv(&out.join(format!("{name}.csv")));
        assert_eq!(&header[..7], &required, "{name}");
        let unique: HashSet<&String> = header.iter().collect();
        assert_eq!(unique.len(), header.len(), "{name}: repeated columns");
        for h in &header {
            assert!(
                units.iter().any(|u| h.ends_with(u)),
                "{name}: {h} has no unit"
            );
        }
        assert_eq!(rows.len(), steps, "{name}");
        assert_eq!(rows[0][1], 0.0, "{name}: the first row is phi = 0");
        for r in &rows {
            assert_eq!(r.len(), header.len());
            assert!((r[0] - r[1].to_radians() / omega).abs() < 1e-12);
            // pressure x speed = PV; power >= 0
            assert!((r[4] * r[3] - r[5]).abs() <= 1e-9 * r[5].abs() + 1e-12);
            assert!(r[6] >= 0.0 && r[2] >= 0.0 && r[3] >= 0.0);
        }
        let energy: f64 = rows.iter().map(|r| r[6] * dt).sum();
        let entry = &json["interfaces"][k];
        assert_eq!(entry["name"], name.as_str());
        let reported = entry["dissipated_energy_j"].as_f64().unwrap();
        assert!(
            (energy - reported).abs() <= 1e-9 * reported,
            "{name}: {energy} J from the CSV, {reported} J in the summary"
        );
        assert!(reported > 0.0, "{name}: friction on, energy dissipated");
        total += reported;
    }
    let loss = json["friction_loss_j"].as_f64().unwrap();
    assert!((loss - total).abs() <= 1e-12 * loss);
    let (steam, brake) = (
        json["steam_work_j"].as_f64().unwrap(),
        json["brake_work_j"].as_f64().unwrap(),
    );
    let efficiency = json["mechanical_efficiency"].as_f64().unwrap();
    assert!((efficiency + brake / steam).abs() < 1e-12);
    assert!(efficiency > 0.5 && efficiency < 1.0, "{efficiency}");
    assert_eq!(json["steps"], steps);
    for f in files_in(&out).iter().filter(|f| f.ends_with(".svg")) {
        let s = std::fs::read_to_string(out.join(f)).unwrap();
        assert!(
            s.starts_with("<svg") && s.trim_end().ends_with("</svg>"),
            "{f}"
        );
    }
    let losses = std::fs::read_to_string(out.join("losses.svg")).unwrap();
    assert!(losses.contains("shaft bearing") && losses.contains("(x5)"));
    let _ = std::fs::remove_dir_all(&out);
    let _ = std::fs::remove_file(&params);
}

/// Without steam there is no steam work and no efficiency (null); with the
/// default parameters there is no friction: every loss is 0.
#[test]
fn no_steam_has_no_efficiency_and_the_defaults_no_friction() {
    let out = temp_dir("nosteam");
    let o = tribology(
        &["--rpm", "3000", "--no-steam", "--steps", "24"],
        None,
        &out,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("summary.json")).unwrap()).unwrap();
    assert!(json["mechanical_efficiency"].is_null());
    assert_eq!(json["filling_deg"], serde_json::Value::Null);
    assert_eq!(json["friction_loss_j"], 0.0);
    let interfaces = json["interfaces"].as_array().unwrap();
    assert_eq!(interfaces.len(), 18);
    assert!(interfaces
        .iter()
        .all(|i| i["friction_power_w"]["max"] == 0.0
            && i["normal_load_n"]["max"].as_f64() > Some(0.0)));
    let _ = std::fs::remove_dir_all(&out);
}

/// Bad input is an error (exit 1) naming the parameter, and no file is written.
#[test]
fn bad_input_names_the_parameter_and_writes_nothing() {
    let out = temp_dir("bad");
    let params = out.with_extension("toml");
    // The parameter file (TOML, \n for new lines) | the parameter | the limit.
    let table = r"[tribology.piston_cylinder]\nfriction_coefficient = -0.1 | tribology.piston_cylinder.friction_coefficient | in [0, 1]
        [tribology.rod_plate_ball]\nball_radius_m = 0.0 | tribology.rod_plate_ball.ball_radius_m | in [1e-6, 10] m
        [tribology.shaft_bearing]\nwidth_m = -0.03 | tribology.shaft_bearing.width_m | in [1e-6, 10] m
        [tribology.gear_mesh]\nfriction_coefficient = nan | tribology.gear_mesh.friction_coefficient | finite
        [tribology]\ntransition_speed_mps = 0.0 | tribology.transition_speed_mps | in (0, 1] m/s
        [tribology.plate_bearing]\njournal_diameter = 0.04 | unknown field | journal_diameter_m";
    for line in table.lines() {
        let [toml, name, limit] = [0, 1, 2].map(|k| line.split(" | ").nth(k).unwrap().trim());
        std::fs::write(&params, toml.replace("\\n", "\n")).unwrap();
        let o = tribology(&["--rpm", "2000", "--fill", "45"], Some(&params), &out);
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(1), "{toml}: {e}");
        assert!(e.contains(name) && e.contains(limit), "{toml}: {e}");
        assert!(files_in(&out).is_empty(), "files written on error");
    }
    let o = tribology(&["--rpm", "2000", "--fill", "200"], None, &out);
    assert!(
        stderr(&o).contains("operation.filling_deg"),
        "{}",
        stderr(&o)
    );
    let o = tribology(&["--fill", "45"], None, &out);
    assert!(!o.status.success() && stderr(&o).contains("--rpm"));
    let o = tribology(&["--rpm", "2000", "--fill", "45", "--no-steam"], None, &out);
    assert!(!o.status.success() && stderr(&o).contains("cannot be used with"));
    assert!(files_in(&out).is_empty());
    let _ = std::fs::remove_file(&params);
}

#[test]
fn tribology_has_help() {
    let o = bin().args(["tribology", "--help"]).output().unwrap();
    assert!(o.status.success());
    let text = String::from_utf8_lossy(&o.stdout);
    for s in [
        "Usage",
        "--rpm",
        "--fill",
        "--no-steam",
        "--params",
        "--out",
        "[tribology]",
    ] {
        assert!(text.contains(s), "{s} not in the help");
    }
    let o = bin().arg("--help").output().unwrap();
    assert!(String::from_utf8_lossy(&o.stdout).contains("tribology"));
}

/// A `[tribology]` table without friction (any geometry, coefficients 0)
/// leaves `expander run`'s files byte for byte as without it.
#[test]
fn run_is_unchanged_by_a_tribology_table_without_friction() {
    let (plain, with) = (temp_dir("plain"), temp_dir("with"));
    let params = with.with_extension("toml");
    std::fs::write(
        &params,
        "[tribology]\ntransition_speed_mps = 0.5\n\
         [tribology.piston_cylinder]\nskirt_length_m = 0.09\nfriction_coefficient = 0.0\n\
         [tribology.shaft_bearing]\njournal_diameter_m = 0.07\n\
         [tribology.gear_mesh]\nmodule_m = 0.001\n",
    )
    .unwrap();
    let args = [
        "run", "--rpm", "2000", "--fill", "45", "--steps", "48", "--out",
    ];
    let o = bin().args(args).arg(&plain).output().unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let o = bin()
        .args(args)
        .arg(&with)
        .arg("--params")
        .arg(&params)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let files = files_in(&plain);
    assert_eq!(files, files_in(&with));
    for f in &files {
        assert_eq!(
            std::fs::read(plain.join(f)).unwrap(),
            std::fs::read(with.join(f)).unwrap(),
            "{f} differs"
        );
    }
    let json = std::fs::read_to_string(plain.join("n2000_fill45.json")).unwrap();
    assert!(
        !json.contains("friction"),
        "no friction key without friction"
    );
    for d in [&plain, &with] {
        let _ = std::fs::remove_dir_all(d);
    }
    let _ = std::fs::remove_file(&params);
}
