//! The Campbell analysis of a model file: the example's slider on a
//! turning arm against its closed form at every speed, and the file's
//! mistakes reported at their field paths.

use mbs::run::run_all;
use mbs::ModelFile;
use std::f64::consts::TAU;
use std::path::PathBuf;

fn example() -> ModelFile {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/models/rotating_slider_campbell.toml");
    mbs::read(&path).unwrap()
}

/// Each row's frequency is sqrt(k/m - omega^2) / 2 pi below the critical
/// speed sqrt(k/m) = 10 rad/s, undamped and stable; above it the row is
/// unstable with the divergence's rate sqrt(omega^2 - k/m) as its largest
/// real part, and the summary lists those speeds.
#[test]
fn the_rotating_slider_table_follows_the_centrifugal_softening() {
    let file = example();
    let results = run_all(&file, &mut |_, _, _| {}).unwrap();
    let r = &results[0];
    assert_eq!(r.kind, "campbell");
    let col = |name: &str| {
        r.column(name)
            .unwrap_or_else(|| panic!("{name}: {:?}", r.columns))
    };
    let (speed, freq, zeta, stable, largest, running) = (
        col("speed_rad_s"),
        col("mode1_frequency_hz"),
        col("mode1_damping_ratio"),
        col("stable"),
        col("largest_real_part_per_s"),
        col("running_frequency_hz"),
    );
    let w0_sq = 100.0 / 1.0;
    assert_eq!(speed.len(), 14);
    let mut unstable = Vec::new();
    for k in 0..speed.len() {
        let w = speed[k];
        assert!((running[k] - w / TAU).abs() < 1e-15);
        if w * w < w0_sq {
            let want = (w0_sq - w * w).sqrt() / TAU;
            assert!(
                (freq[k] - want).abs() < 1e-9 * want,
                "{w}: {} vs {want}",
                freq[k]
            );
            assert!(zeta[k].abs() < 1e-9 && stable[k] == 1.0 && largest[k].abs() < 1e-8);
        } else {
            let rate = (w * w - w0_sq).sqrt();
            assert!(stable[k] == 0.0 && zeta[k] == -1.0 && freq[k] == 0.0, "{w}");
            assert!(
                (largest[k] - rate).abs() < 1e-9 * rate,
                "{w}: {} vs {rate}",
                largest[k]
            );
            unstable.push(w);
        }
    }
    let fact = r
        .facts
        .iter()
        .find(|(k, _)| k == "unstable_speeds")
        .map(|(_, v)| v.clone())
        .unwrap();
    assert_eq!(fact, serde_json::json!(unstable));
}

fn error_of(file: &ModelFile) -> String {
    match mbs::build::build(file, true).and_then(|b| mbs::run::prepare(file, &b)) {
        Ok(_) => "no error".into(),
        Err(e) => e.to_string(),
    }
}

/// An unknown driver, a driver that is not at constant speed, no speeds, a
/// speed that is not finite and no coordinates: each named at its field.
#[test]
fn campbell_mistakes_are_reported_at_their_fields() {
    use mbs::schema::{AnalysisSpec, MotionSpec};
    let with = |edit: &dyn Fn(&mut ModelFile)| {
        let mut f = example();
        edit(&mut f);
        error_of(&f)
    };
    let e = with(&|f| {
        if let AnalysisSpec::Campbell { driver, .. } = &mut f.analyses[0] {
            *driver = "brake".into();
        }
    });
    assert!(
        e.contains("analyses[0].driver") && e.contains("no driver named \"brake\""),
        "{e}"
    );
    let e = with(&|f| {
        f.drivers[0].motion = MotionSpec::Polynomial {
            coefficients: vec![0.0, 1.0],
        }
    });
    assert!(
        e.contains("analyses[0].driver") && e.contains("constant_speed"),
        "{e}"
    );
    let e = with(&|f| {
        if let AnalysisSpec::Campbell { speeds, .. } = &mut f.analyses[0] {
            speeds.clear();
        }
    });
    assert!(e.contains("analyses[0].speeds"), "{e}");
    let e = with(&|f| {
        if let AnalysisSpec::Campbell { speeds, .. } = &mut f.analyses[0] {
            speeds[2] = f64::NAN;
        }
    });
    assert!(e.contains("analyses[0].speeds[2]"), "{e}");
    let e = with(&|f| {
        if let AnalysisSpec::Campbell { coordinates, .. } = &mut f.analyses[0] {
            coordinates.clear();
        }
    });
    assert!(e.contains("analyses[0].coordinates"), "{e}");
    let e = with(&|f| {
        if let AnalysisSpec::Campbell { coordinates, .. } = &mut f.analyses[0] {
            coordinates[0] = "slide.rotation".into();
        }
    });
    assert!(e.contains("analyses[0].coordinates[0]"), "{e}");
}
