//! The speed benches time a sweep through the library calls the command
//! makes (`benches/support/study.rs`): the files they write are the
//! command's, byte for byte (but the record's run time and thread count),
//! so the benches time the work the user waits for.

#[path = "../../../benches/support/study.rs"]
mod study;

use std::path::Path;
use std::process::Command;

/// The files of an output directory and their bytes (the manifest aside).
fn files(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.file_name().is_some_and(|n| n != ".outputs-manifest"))
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, std::fs::read(&p).unwrap())
        })
        .collect();
    v.sort();
    v
}

/// `sweep.json` without what depends on the run (its time, its threads).
fn record(bytes: &[u8]) -> serde_json::Value {
    let mut v: serde_json::Value = serde_json::from_slice(bytes).unwrap();
    for key in ["run_time_s", "threads"] {
        v.as_object_mut().unwrap().remove(key);
    }
    v
}

#[test]
fn the_benches_sweep_writes_what_the_command_writes() {
    let vary = [
        "operation.speed_rpm=1000:6000:3",
        "operation.filling_deg=15,45",
    ];
    let (base, design) = study::grid(&vary);
    let ours = study::scratch("bench-sweep");
    let theirs = study::scratch("command-sweep");
    assert_eq!(study::sweep(&base, &design, 2, &ours), 0);
    let out = Command::new(env!("CARGO_BIN_EXE_expander"))
        .args([
            "sweep",
            "--vary",
            vary[0],
            "--vary",
            vary[1],
            "--threads",
            "2",
            "--out",
        ])
        .arg(&theirs)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let (a, b) = (files(&ours), files(&theirs));
    study::remove_scratch(&ours);
    study::remove_scratch(&theirs);
    let names = |f: &[(String, Vec<u8>)]| f.iter().map(|x| x.0.clone()).collect::<Vec<_>>();
    assert_eq!(names(&a), names(&b));
    assert!(a.iter().any(|f| f.0.ends_with(".svg")), "{:?}", names(&a));
    for ((name, x), (_, y)) in a.iter().zip(&b) {
        if name == "sweep.json" {
            assert_eq!(record(x), record(y));
        } else {
            assert!(x == y, "{name} differs");
        }
    }
}
