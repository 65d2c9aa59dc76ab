//! `mbs run` writes each table as its rows are computed: the memory of a
//! run does not grow with its rows (the peak resident set of the command,
//! from the kernel's accounting of the child, at 1e4 and 1e6 rows).

use std::path::PathBuf;
use std::process::Command;

/// Runs `mbs run` on `model` (TOML text) and returns the child's peak
/// resident set [bytes] and the rows its summary counts.
#[allow(clippy::zombie_processes)] // reaped by wait4
fn peak_memory_of_run(name: &str, model: &str) -> (f64, u64) {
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
