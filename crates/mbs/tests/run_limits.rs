//! `mbs run` on models whose integration cannot end in reasonable time:
//! each is refused up front or stops early with the time reached and the
//! step, within a deadline (a run still going then fails the test); a long
//! run shows its progress on a terminal within a second or two.

use std::io::Read;
use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Longer than any of these runs takes on a loaded machine (they stop
/// within 3 s alone), far shorter than the hours they ran before.
const DEADLINE: Duration = Duration::from_secs(60);

fn example(name: &str) -> String {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/models")
        .join(name);
    std::fs::read_to_string(path).unwrap()
}

/// `text` with `from` replaced by `to` (which must occur).
fn edit(text: &str, from: &str, to: &str) -> String {
    assert!(text.contains(from), "{from:?} not in the model");
    text.replacen(from, to, 1)
}

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("mbs-limits-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs `mbs run` on `model`; the process is killed and the test fails
/// if it has not ended by the deadline. Returns (success, stderr).
fn run_within_deadline(name: &str, model: &str) -> (bool, String) {
    let dir = temp_dir(name);
    let file = dir.join("model.toml");
    std::fs::write(&file, model).unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_mbs"))
        .arg("run")
        .arg(&file)
        .arg("--out")
        .arg(dir.join("out"))
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stderr = child.stderr.take().unwrap();
    let reader = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = stderr.read_to_string(&mut s);
        s
    });
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if start.elapsed() > DEADLINE {
            let _ = child.kill();
            let _ = child.wait();
            panic!("{name}: still running after {DEADLINE:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let text = reader.join().unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    (status.success(), text)
}

/// A stop for the step limit: says how many steps the end would take,
/// the limit, the time reached and the step there.
fn assert_step_limit(name: &str, ok: bool, err: &str, end: &str) {
    assert!(!ok, "{name}: exit 0");
    assert!(
        err.contains(&format!(
            "steps to reach t = {end} s, more than its limit of 10000000 steps (max_steps)"
        )),
        "{name}: {err}"
    );
    assert!(
        err.contains(" steps of ") && err.contains(" s have reached t = "),
        "{name}: {err}"
    );
}

/// The compound pendulum spun at 1e12 rad/s about its hinge: steps of
/// 1e-12 s over 2 s, stopped after its first steps.
#[test]
fn a_spin_of_1e12_rad_s_stops_at_the_step_limit() {
    let model = edit(
        &example("pendulum.toml"),
        "position = [0.5, 0.0, 0.0]",
        "position = [0.5, 0.0, 0.0]\nangular_velocity = [0.0, 0.0, 1e12]",
    );
    let (ok, err) = run_within_deadline("spin", &model);
    assert_step_limit("spin", ok, &err, "2");
}

/// The free pendulum with a pin friction coefficient of 1e6: the friction
/// law near rest is stiffer than Dormand-Prince can follow but with steps
/// of nanoseconds.
#[test]
fn a_self_locking_pin_stops_at_the_step_limit() {
    let model = edit(
        &example("pendulum.toml"),
        "marker_j = \"hinge\"",
        "marker_j = \"hinge\"\nfriction = { mu_static = 1e6, transition_speed_mps = 1e-4, radius_m = 0.01, length_m = 0.02 }",
    );
    let (ok, err) = run_within_deadline("mu", &model);
    assert_step_limit("mu", ok, &err, "2");
}

/// An end time of 1e300 s: no step of the pendulum gets there.
#[test]
fn an_end_time_of_1e300_s_stops_at_the_step_limit() {
    let model = edit(
        &example("pendulum.toml"),
        "end = 2.0, steps = 2000",
        "end = 1e300, steps = 2000",
    );
    let (ok, err) = run_within_deadline("end", &model);
    assert_step_limit("end", ok, &err, "1e300");
}

/// A fixed step of 1e-12 s over 2 s is 2e12 steps: refused before the
/// first, by `run` and by `check`, with the field.
#[test]
fn a_fixed_step_of_1e_12_s_is_refused_up_front() {
    let model = edit(
        &example("pendulum.toml"),
        "integrator = { method = \"dormand_prince\", rtol = 1e-10 }",
        "integrator = { method = \"rk4\", step = 1e-12 }",
    );
    let (ok, err) = run_within_deadline("rk4", &model);
    assert!(!ok);
    let expected = "analyses[0].integrator.step: a fixed step of 1e-12 s takes 2.00e12 steps over the 2 s of the time grid, more than the limit of 10000000 steps (max_steps in this analysis)";
    assert!(err.contains(expected), "{err}");
    // Within the limit when the file raises it (the run then would take
    // hours, so only `check` is asked).
    let raised = edit(
        &model,
        "name = \"swing\"",
        "name = \"swing\"\nmax_steps = 3000000000000",
    );
    let dir = temp_dir("rk4-check");
    let file = dir.join("model.toml");
    std::fs::write(&file, &raised).unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_mbs"))
        .arg("check")
        .arg(&file)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let _ = std::fs::remove_dir_all(&dir);
}

/// A slider on a spring of 1e12 N/m (110 kHz) under Dormand-Prince: 4.8e6
/// steps for one second, within the default limit (it runs for about a
/// minute and a half); with a limit of 100 000 steps in the file it stops
/// early.
fn stiff_spring(end: f64, steps: usize, max_steps: Option<usize>) -> String {
    let limit = max_steps.map_or(String::new(), |n| format!("max_steps = {n}\n"));
    format!(
        r#"name = "stiff spring"
gravity = [0.0, -9.81, 0.0]

[[bodies]]
name = "slider"
mass = 2.0
inertia = [1e-3, 1e-3, 1e-3]
position = [0.3, 0.0, 0.0]

[[markers]]
name = "anchor"
body = "ground"

[[markers]]
name = "guide"
body = "ground"
orientation = {{ axes = {{ z = [1.0, 0.0, 0.0], x = [0.0, 1.0, 0.0] }} }}

[[markers]]
name = "on_slider"
body = "slider"
orientation = {{ axes = {{ z = [1.0, 0.0, 0.0], x = [0.0, 1.0, 0.0] }} }}

[[joints]]
type = "prismatic"
name = "slide"
marker_i = "on_slider"
marker_j = "guide"

[[forces]]
type = "spring_damper"
name = "spring"
marker_i = "on_slider"
marker_j = "anchor"
stiffness = 1e12
damping = 0.0
free_length = 0.25

[[analyses]]
type = "forward_dynamics"
name = "ring"
time = {{ start = 0.0, end = {end:?}, steps = {steps} }}
integrator = {{ method = "dormand_prince" }}
{limit}
[outputs]
coordinates = ["slide"]
"#
    )
}

#[test]
fn a_1e12_n_per_m_spring_stops_at_the_file_s_step_limit() {
    let (ok, err) = run_within_deadline("spring", &stiff_spring(1.0, 100, Some(100_000)));
    assert!(!ok);
    assert!(
        err.contains("steps to reach t = 1 s, more than its limit of 100000 steps (max_steps)"),
        "{err}"
    );
    // The projection is of the mean step: 1 s over steps of about 2e-7 s.
    let about = err
        .split("would take about ")
        .nth(1)
        .and_then(|s| s.split(' ').next())
        .and_then(|s| s.parse::<f64>().ok())
        .unwrap_or_else(|| panic!("no projected count in {err}"));
    assert!((1e6..3e7).contains(&about), "{about}: {err}");
}

/// On a terminal, a run between two distant output times shows its
/// progress within about a second (before, nothing until its first row).
#[test]
fn a_long_run_shows_its_progress_on_a_terminal() {
    let dir = temp_dir("progress");
    let file = dir.join("model.toml");
    std::fs::write(&file, stiff_spring(1.0, 1, None)).unwrap();
    let command = format!(
        "{} run {} --out {}",
        env!("CARGO_BIN_EXE_mbs"),
        file.display(),
        dir.join("out").display()
    );
    // `script` gives the command a pseudo-terminal as its standard error.
    let mut child = Command::new("script")
        .args(["-qfec", &command, "/dev/null"])
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("script (util-linux) runs a command on a pseudo-terminal");
    let mut out = child.stdout.take().unwrap();
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let mut buf = [0u8; 4096];
        while let Ok(n) = out.read(&mut buf) {
            if n == 0 || tx.send(buf[..n].to_vec()).is_err() {
                break;
            }
        }
    });
    let start = Instant::now();
    let mut seen = Vec::new();
    let shown = loop {
        if let Ok(chunk) = rx.recv_timeout(Duration::from_millis(50)) {
            seen.extend(chunk);
        }
        let text = String::from_utf8_lossy(&seen);
        if text.contains("ring") && text.contains("% (") {
            break true;
        }
        if start.elapsed() > Duration::from_secs(15) {
            break false;
        }
    };
    let _ = child.kill();
    let _ = child.wait();
    let _ = std::fs::remove_dir_all(&dir);
    assert!(
        shown,
        "no progress within 15 s: {:?}",
        String::from_utf8_lossy(&seen)
    );
}
