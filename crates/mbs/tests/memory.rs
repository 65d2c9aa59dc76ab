//! `mbs run` writes each table as its rows are computed: the memory of a
//! run does not grow with its rows (the peak resident set of the command,
//! from the kernel's accounting of the child, at 1e4 and 1e6 rows); nor
//! does that of `mbs run --animate`, whose samples wait in a scratch file
//! until the `.glb` and the page are written from it.

use std::path::PathBuf;
use std::process::Command;

/// Runs `mbs run` on `model` (TOML text) and returns the child's peak
/// resident set [bytes] and the rows its summary counts.
fn peak_memory_of_run(name: &str, model: &str) -> (f64, u64) {
    peak_memory_of_run_with(name, model, &[])
}

/// [`peak_memory_of_run`] with more arguments to `mbs run`.
#[allow(clippy::zombie_processes)] // reaped by wait4
fn peak_memory_of_run_with(name: &str, model: &str, more: &[&str]) -> (f64, u64) {
    let dir = std::env::temp_dir().join(format!("mbs-memory-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("model.toml");
    std::fs::write(&file, model).unwrap();
    let out = dir.join("out");
    let child = Command::new(env!("CARGO_BIN_EXE_mbs"))
        .args([
            "run",
            file.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ])
        .args(more)
        .stdout(std::process::Stdio::null())
        .spawn()
        .unwrap();
    // wait4 gives this child's own usage (its peak resident set in KiB);
    // std's wait would reap it without.
    let mut status = 0;
    // SAFETY: an all-zero rusage is a valid value, and wait4 writes only
    // into the two locals it is given.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let pid = unsafe { libc::wait4(child.id() as libc::pid_t, &mut status, 0, &mut usage) };
    assert_eq!(pid, child.id() as libc::pid_t);
    assert!(
        libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0,
        "{name}: {status}"
    );
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let rows = summary["analyses"][0]["rows"].as_u64().unwrap();
    // An animation is written, and its scratch file is gone with the
    // temporary directory.
    let names: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(
        names.iter().any(|n| n == "animation.glb"),
        more.contains(&"--animate"),
        "{names:?}"
    );
    assert!(
        names
            .iter()
            .all(|n| !n.starts_with(".outputs-") || n == ".outputs-manifest"),
        "{names:?}"
    );
    let _ = std::fs::remove_dir_all(&dir);
    (usage.ru_maxrss as f64 * 1024.0, rows)
}

fn pendulum() -> String {
    std::fs::read_to_string(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/models/pendulum.toml"),
    )
    .unwrap()
}

/// `text` with `from` (which must occur once) replaced by `to`.
fn edit(text: &str, from: &str, to: &str) -> String {
    assert_eq!(text.matches(from).count(), 1, "{from:?}");
    text.replacen(from, to, 1)
}

#[test]
fn memory_of_a_run_does_not_grow_with_its_rows() {
    // The pendulum driven at constant speed, by inverse dynamics: every
    // row computed and written alone.
    let driven = edit(
        &pendulum(),
        "[[analyses]]\ntype = \"forward_dynamics\"\nname = \"swing\"\ntime = { start = 0.0, end = 2.0, steps = 2000 }\nintegrator = { method = \"dormand_prince\", rtol = 1e-10 }",
        "[[drivers]]\nname = \"motor\"\njoint = \"pivot\"\nmotion = { type = \"constant_speed\", rate = 1.0 }\n\n[[analyses]]\ntype = \"inverse_dynamics\"\nname = \"swing\"\ntime = { start = 0.0, end = 2.0, steps = STEPS }",
    );
    // The pendulum's swing by RK4 in steps of 1 ms, its rows interpolated
    // between the steps.
    let swing = edit(
        &pendulum(),
        "steps = 2000 }\nintegrator = { method = \"dormand_prince\", rtol = 1e-10 }",
        "steps = STEPS }\nintegrator = { method = \"rk4\", step = 1e-3 }",
    );
    for (name, model) in [("inverse_dynamics", driven), ("forward_dynamics", swing)] {
        let (small, rows) =
            peak_memory_of_run(&format!("{name}-1e4"), &model.replace("STEPS", "9999"));
        assert_eq!(rows, 10_000);
        let (large, rows) =
            peak_memory_of_run(&format!("{name}-1e6"), &model.replace("STEPS", "999999"));
        assert_eq!(rows, 1_000_000);
        let allowed = 1.2 * small;
        assert!(
            large <= allowed,
            "{name}: {:.1} MB at 1e6 rows, {:.1} MB at 1e4 (allowed {:.1} MB)",
            large / 1e6,
            small / 1e6,
            allowed / 1e6
        );
    }
}

/// The pendulum's swing animated with its pivot's force: at 3e5 rows the
/// peak resident set is that of 1e4 rows (kept in memory, each row's
/// poses, force and signals took about 1.3 kB: 145 MB at 1e5 rows, against
/// 26 MB at 1e4).
#[test]
fn memory_of_an_animated_run_does_not_grow_with_its_rows() {
    let swing = edit(
        &pendulum(),
        "steps = 2000 }\nintegrator = { method = \"dormand_prince\", rtol = 1e-10 }",
        "steps = STEPS }\nintegrator = { method = \"rk4\", step = 1e-3 }",
    );
    let animate = ["--animate", "--animate-forces", "pivot"];
    let (small, rows) =
        peak_memory_of_run_with("animate-1e4", &swing.replace("STEPS", "9999"), &animate);
    assert_eq!(rows, 10_000);
    let (large, rows) =
        peak_memory_of_run_with("animate-3e5", &swing.replace("STEPS", "299999"), &animate);
    assert_eq!(rows, 300_000);
    let allowed = 1.2 * small;
    assert!(
        large <= allowed,
        "{:.1} MB at 3e5 rows, {:.1} MB at 1e4 (allowed {:.1} MB)",
        large / 1e6,
        small / 1e6,
        allowed / 1e6
    );
}
