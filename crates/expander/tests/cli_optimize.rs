//! `expander optimize` and the counterweight parameters: help, files,
//! errors, and the default run unchanged by an empty or massless counterweight.

use std::path::Path;
use std::process::Output;

mod support;
use support::{bin, temp_dir};

fn run(args: &[&str], out: &Path) -> Output {
    bin()
        .arg("optimize")
        .args(args)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap()
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// A quick case: one counterweight at 6000 rpm without steam, 12 steps.
const CASE: [&str; 9] = [
    "--rpm",
    "6000",
    "--no-steam",
    "--steps",
    "12",
    "--counterweights",
    "1",
    "--vary",
    "bodies.counterweights[0].mass_kg=0:2",
];

#[test]
fn help_names_every_option_and_the_files() {
    let o = bin().args(["optimize", "--help"]).output().unwrap();
    assert!(o.status.success());
    let help = text(&o.stdout);
    for word in [
        "--minimize",
        "--weight",
        "--vary",
        "--subject-to",
        "--rpm",
        "--fill",
        "--no-steam",
        "--params",
        "--steps",
        "--counterweights",
        "--max-iterations",
        "--method",
        "--gradient",
        "--out",
        "optimum.toml",
        "optimize.json",
        "optimize_history.csv",
        "shaft_bearing_moment.svg",
    ] {
        assert!(help.contains(word), "--help lacks {word}:\n{help}");
    }
    let top = text(&bin().arg("--help").output().unwrap().stdout);
    assert!(top.contains("optimize"), "{top}");
}

/// Every example of `optimize --help` runs (at 12 steps per revolution)
/// and meets its limits: an example whose limit no point can meet (a total
/// mass below the machine's own 7.569 kg) would teach a failing command.
#[test]
fn help_examples_run_and_meet_their_limits() {
    let o = bin().args(["optimize", "--help"]).output().unwrap();
    let help = text(&o.stdout);
    let examples = help
        .split_once("Examples:")
        .and_then(|(_, rest)| rest.split_once("Figures of merit"))
        .map(|(examples, _)| examples)
        .expect("--help has an Examples block");
    let commands: Vec<String> = examples
        .split("\n\n")
        .map(|e| e.replace("\\\n", " "))
        .filter(|e| e.trim().starts_with("expander optimize"))
        .collect();
    assert!(commands.len() >= 2, "{examples}");
    for (k, command) in commands.iter().enumerate() {
        let words: Vec<String> = command
            .split_whitespace()
            .skip(2)
            .map(|w| w.trim_matches('\'').to_string())
            .collect();
        let out = temp_dir(&format!("example{k}"));
        let mut args: Vec<&str> = words.iter().map(String::as_str).collect();
        args.extend(["--steps", "12"]);
        let o = run(&args, &out);
        assert!(o.status.success(), "{command}: {}", text(&o.stderr));
        let _ = std::fs::remove_dir_all(&out);
    }
}

/// The files, and their content against the run's own constraints: the
/// optimum's parameter file holds the optimum of the JSON, the objective
/// does not rise, the history has one row per recorded iteration.
#[test]
fn writes_the_optimum_report_history_and_figures() {
    let out = temp_dir("files");
    let mut args = CASE.to_vec();
    args.extend([
        "--vary",
        "bodies.counterweights[0].angle_deg=-90:90",
        "--minimize",
        "shaft_bearing_moment_peak_nm",
    ]);
    let o = run(&args, &out);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let mut files: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n != ".outputs-manifest")
        .collect();
    files.sort();
    assert_eq!(
        files,
        [
            "optimize.json",
            "optimize_history.csv",
            "optimize_history.svg",
            "optimum.toml",
            "shaft_bearing_moment.svg"
        ]
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("optimize.json")).unwrap()).unwrap();
    let optimum = json["variables"][0]["optimum"].as_f64().unwrap();
    let params = expander::ExpanderParams::from_file(out.join("optimum.toml")).unwrap();
    assert_eq!(params.bodies.counterweights[0].mass_kg, optimum);
    let (start, end) = (
        json["objective"]["start"].as_f64().unwrap(),
        json["objective"]["optimum"].as_f64().unwrap(),
    );
    assert!(end < 1e-3 * start, "{start} -> {end}");
    assert_eq!(json["feasible"], true);
    // the trust region with exact gradients: one differentiated revolution
    // per iteration and the start's
    let (revolutions, iterations) = (
        json["revolutions"].as_u64().unwrap(),
        json["iterations"].as_u64().unwrap(),
    );
    assert!(
        iterations >= 1 && revolutions <= iterations + 1,
        "{revolutions} revolutions in {iterations} iterations"
    );
    assert!(json["method"].as_str().unwrap().starts_with("trust region"));
    let history = std::fs::read_to_string(out.join("optimize_history.csv")).unwrap();
    let rows: Vec<&str> = history.lines().collect();
    assert_eq!(
        rows[0],
        "pass,iteration,objective,violation,bodies.counterweights[0].mass_kg,bodies.counterweights[0].angle_deg"
    );
    assert_eq!(rows.len() - 1, json["history"].as_array().unwrap().len());
    for f in ["optimize_history.svg", "shaft_bearing_moment.svg"] {
        let svg = std::fs::read_to_string(out.join(f)).unwrap();
        assert!(svg.starts_with("<svg") && svg.contains("</svg>"), "{f}");
    }
    assert!(text(&o.stdout).contains("objective"));
    let _ = std::fs::remove_dir_all(&out);
}

/// Each bad invocation fails with a message naming what is wrong, and
/// writes nothing.
#[test]
fn errors_name_the_figure_path_or_bounds() {
    let cases: [(&[&str], &str); 7] = [
        (
            &["--minimize", "shaft_bearing_moment_peak_mn"],
            "unknown figure of merit `shaft_bearing_moment_peak_mn`; did you mean `shaft_bearing_moment_peak_nm`?",
        ),
        (
            &["--minimize", "total_mass_kg", "--vary", "bodies.counterweights[0].mas_kg=0:1"],
            "did you mean `bodies.counterweights[0].mass_kg`?",
        ),
        (
            &["--minimize", "total_mass_kg", "--vary", "geometry.tilt_deg=25:15"],
            "bounds of `geometry.tilt_deg` are reversed or empty: 25 to 15",
        ),
        (
            &["--minimize", "total_mass_kg", "--vary", "geometry.piston_count=3:7"],
            "`geometry.piston_count` is a whole number",
        ),
        (
            &["--minimize", "total_mass_kg", "--vary", "geometry.tilt_deg=15"],
            "expected PATH=LO:HI",
        ),
        (
            &["--minimize", "total_mass_kg", "--subject-to", "total_mass_kg<8kg"],
            "expected FIGURE<=VALUE or FIGURE>=VALUE",
        ),
        (
            &["--minimize", "total_mass_kg", "--gradient", "exactly"],
            "invalid value 'exactly' for '--gradient",
        ),
    ];
    for (k, (extra, message)) in cases.iter().enumerate() {
        let out = temp_dir(&format!("error{k}"));
        let mut args = CASE.to_vec();
        args.extend_from_slice(extra);
        let o = run(&args, &out);
        let err = text(&o.stderr);
        assert!(!o.status.success(), "{extra:?} succeeded");
        assert!(err.contains(message), "{extra:?}: {err}");
        let left = std::fs::read_dir(&out).map(|d| d.count()).unwrap_or(0);
        assert_eq!(left, 0, "{extra:?} left files");
        let _ = std::fs::remove_dir_all(&out);
    }
}

/// A run that could optimise nothing is refused before its first
/// revolution, with exit status 1 and no files: bounds outside a
/// parameter's limits, a path without effect, what exact gradients cannot
/// differentiate, a number that is not finite, a count beyond its limit,
/// a path with two spellings or none.
#[test]
fn a_run_that_cannot_optimise_is_refused_up_front() {
    let dir = temp_dir("refused");
    std::fs::create_dir_all(&dir).unwrap();
    let friction = dir.join("friction.toml");
    std::fs::write(
        &friction,
        "[tribology.shaft_bearing]\nfriction_coefficient = 0.05\n",
    )
    .unwrap();
    let friction = friction.to_str().unwrap();
    let mass = "bodies.counterweights[0].mass_kg=0:1";
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["--vary", "geometry.tilt_deg=-10:200"],
            "the lower bound of `geometry.tilt_deg` is outside its limits: invalid parameter \
             `geometry.tilt_deg` = -10",
        ),
        (
            vec!["--vary", "geometry.tilt_deg=10:200"],
            "the upper bound of `geometry.tilt_deg` is outside its limits",
        ),
        (
            vec!["--vary", "bodies.counterweights[0].mass_kg=-1:1"],
            "the lower bound of `bodies.counterweights[0].mass_kg` is outside its limits",
        ),
        (
            vec!["--vary", "free_running.start_speed_rpm=100:200"],
            "a revolution at constant speed does not read it",
        ),
        (
            vec!["--vary", "steam.kappa=1.1:1.4"],
            "`steam.kappa` changes nothing without steam",
        ),
        (
            vec![
                "--vary",
                "tribology.shaft_bearing.friction_coefficient=0:0.1",
            ],
            "cannot differentiate with respect to `tribology.shaft_bearing.friction_coefficient`",
        ),
        (
            vec!["--params", friction, "--vary", mass],
            "`tribology.shaft_bearing.friction_coefficient` is 0.05",
        ),
        (
            vec!["--vary", mass, "--weight", "shaft_bearing_pv_peak_pa_mps=1"],
            "`shaft_bearing_pv_peak_pa_mps` has no exact derivative",
        ),
        (
            vec!["--vary", mass, "--weight", "total_mass_kg=nan"],
            "weight of `total_mass_kg`: `nan` is not a finite number",
        ),
        (
            vec!["--vary", mass, "--subject-to", "total_mass_kg<=nan"],
            "limit on `total_mass_kg`: `nan` is not a finite number",
        ),
        (
            vec!["--vary", "bodies.counterweights[0].mass_kg=0:inf"],
            "`inf` is not a finite number",
        ),
        (
            vec!["--vary", mass, "--counterweights", "1000000000000"],
            "--counterweights 1000000000000: at most 1000 counterweights",
        ),
        (
            vec!["--vary", "bodies.counterweights[1].mass_kg=0:1"],
            "these parameters have 1 counterweight, [0]; add them with `--counterweights K`",
        ),
        (vec!["--vary", "=0:1"], "the parameter path is empty"),
        (
            vec![
                "--vary",
                "bodies.plate.inertia_kgm2[0]=3e-3:4e-3",
                "--vary",
                "bodies.plate.inertia_kgm2[00]=3e-3:4e-3",
            ],
            "an index is written without a sign or leading zeros",
        ),
    ];
    for (k, (extra, message)) in cases.iter().enumerate() {
        let out = dir.join(format!("out{k}"));
        let mut args = vec![
            "--rpm",
            "6000",
            "--no-steam",
            "--steps",
            "12",
            "--minimize",
            "shaft_bearing_moment_peak_nm",
        ];
        if !extra.contains(&"--counterweights") {
            args.extend(["--counterweights", "1"]);
        }
        args.extend(extra.iter());
        let o = run(&args, &out);
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{extra:?}: {err}");
        assert!(err.contains(message), "{extra:?}: {err}");
        assert!(!err.contains("did you mean"), "{extra:?}: {err}");
        let left = std::fs::read_dir(&out).map(|d| d.count()).unwrap_or(0);
        assert_eq!(left, 0, "{extra:?} left files");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// A limit no point can meet (the machine alone weighs 7.569 kg) is
/// reported as an error naming it and the best value reached; the files
/// are written, with `feasible` false.
#[test]
fn infeasible_limit_is_reported() {
    let out = temp_dir("infeasible");
    let mut args = CASE.to_vec();
    args.extend([
        "--minimize",
        "shaft_bearing_moment_peak_nm^2",
        "--subject-to",
        "total_mass_kg<=7",
        "--max-iterations",
        "10",
    ]);
    let o = run(&args, &out);
    assert!(!o.status.success());
    let err = text(&o.stderr);
    assert!(
        err.contains("no feasible point found: total_mass_kg <= 7 is not met")
            && err.contains("total_mass_kg = 7.569"),
        "{err}"
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("optimize.json")).unwrap()).unwrap();
    assert_eq!(json["feasible"], false);
    // the best it can do is no counterweight at all
    assert!(json["variables"][0]["optimum"].as_f64().unwrap() < 1e-6);
    let _ = std::fs::remove_dir_all(&out);
}

/// The default run's CSV is the same bytes with no counterweight, an empty
/// list and a massless counterweight (which goes through the shaft's
/// combined mass properties: with the centre of mass at O every added term
/// is an exact zero).
#[test]
fn default_run_is_unchanged_by_a_massless_counterweight() {
    let dir = temp_dir("default");
    std::fs::create_dir_all(&dir).unwrap();
    let massless = dir.join("massless.toml");
    std::fs::write(
        &massless,
        "[[bodies.counterweights]]\nmass_kg = 0.0\nradius_m = 0.05\nz_m = 0.1\nangle_deg = 30.0\n",
    )
    .unwrap();
    let csv = |params: Option<&Path>, name: &str| {
        let out = dir.join(name);
        let mut c = bin();
        c.args([
            "run",
            "--rpm",
            "6000",
            "--no-steam",
            "--steps",
            "36",
            "--out",
        ])
        .arg(&out);
        if let Some(p) = params {
            c.arg("--params").arg(p);
        }
        let o = c.output().unwrap();
        assert!(o.status.success(), "{}", text(&o.stderr));
        std::fs::read(out.join("n6000_no_steam.csv")).unwrap()
    };
    let plain = csv(None, "plain");
    assert_eq!(csv(Some(&massless), "massless"), plain);
    let _ = std::fs::remove_dir_all(&dir);
}

/// Counterweight values out of their limits name their path.
#[test]
fn counterweight_errors_name_the_path() {
    let base =
        "[[bodies.counterweights]]\nmass_kg = 0.1\nradius_m = 0.05\nz_m = 0.1\nangle_deg = 0.0\n";
    for (replace, with, path) in [
        (
            "mass_kg = 0.1",
            "mass_kg = -0.1",
            "bodies.counterweights[0].mass_kg",
        ),
        (
            "mass_kg = 0.1",
            "mass_kg = nan",
            "bodies.counterweights[0].mass_kg",
        ),
        (
            "radius_m = 0.05",
            "radius_m = -0.01",
            "bodies.counterweights[0].radius_m",
        ),
        (
            "radius_m = 0.05",
            "radius_m = 3.0",
            "bodies.counterweights[0].radius_m",
        ),
        ("z_m = 0.1", "z_m = inf", "bodies.counterweights[0].z_m"),
        (
            "angle_deg = 0.0",
            "angle_deg = nan",
            "bodies.counterweights[0].angle_deg",
        ),
        (
            "angle_deg = 0.0",
            "angle_deg = 0.0\ninertia_kgm2 = [1e-4, 1e-4, 3e-4]",
            "bodies.counterweights[0].inertia_kgm2[2]",
        ),
    ] {
        let text = format!("{base}{}", base.replace(replace, with));
        match expander::ExpanderParams::from_toml_str(&text) {
            Err(e) => {
                let path1 = path.replace("[0]", "[1]");
                assert!(e.to_string().contains(&path1), "{with}: {e}")
            }
            Ok(_) => panic!("{with} accepted"),
        }
    }
    // unknown keys and missing values are parse errors
    for bad in [
        base.replace("z_m = 0.1", "height_m = 0.1"),
        base.replace("angle_deg = 0.0\n", ""),
    ] {
        assert!(matches!(
            expander::ExpanderParams::from_toml_str(&bad),
            Err(expander::ParamError::Parse(_))
        ));
    }
    // the counterweights' values are addressable paths, and round-trip
    let p = expander::ExpanderParams::from_toml_str(base).unwrap();
    let paths = p.paths().unwrap();
    for leaf in ["mass_kg", "radius_m", "z_m", "angle_deg", "inertia_kgm2[2]"] {
        assert!(
            paths.contains(&format!("bodies.counterweights[0].{leaf}")),
            "{leaf}"
        );
    }
    let q = p.with("bodies.counterweights[0].z_m", -0.05).unwrap();
    assert_eq!(q.bodies.counterweights[0].z_m, -0.05);
    assert_eq!(
        expander::ExpanderParams::from_toml_str(&q.to_toml_string().unwrap()).unwrap(),
        q
    );
    assert!((q.total_mass_kg() - (7.569 + 0.1)).abs() < 1e-12);
}
