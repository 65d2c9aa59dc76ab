//! What the `expander` commands leave in their output directory: after an
//! interrupt, the directory as it was (exit 130 or 143); after a second
//! run, that run's files only; a device or a pipe as `--out` of a one-file
//! command written through, never replaced.

use std::ffi::CString;
use std::io::Read;
use std::os::unix::ffi::OsStrExt;
use std::os::unix::fs::{FileTypeExt, MetadataExt};
use std::path::Path;
use std::process::Stdio;
use std::time::{Duration, Instant};

mod support;
use support::{bin, files_in, stderr, temp_dir};

/// Every entry of `dir` (hidden ones too) with its bytes.
fn contents(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .map(|r| {
            r.map(|e| {
                let e = e.unwrap();
                let bytes = std::fs::read(e.path()).unwrap_or_default();
                (e.file_name().to_string_lossy().into_owned(), bytes)
            })
            .collect()
        })
        .unwrap_or_default();
    v.sort();
    v
}

fn run(args: &[&str]) -> std::process::Output {
    bin().args(args).output().unwrap()
}

fn run_into(args: &[&str], out: &Path) {
    let o = bin().args(args).arg("--out").arg(out).output().unwrap();
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
}

/// SIGINT and SIGTERM during a long revolution (a million steps, whose
/// table is written as it is computed) end the command with 130 and 143
/// within a second; the directory holds the earlier run's files unchanged
/// and no temporary. A run killed outright (SIGKILL) leaves its temporary,
/// which the next run into the directory removes.
#[test]
fn an_interrupted_run_leaves_the_directory_as_it_was() {
    let out = temp_dir("interrupt");
    let short = ["run", "--rpm", "2000", "--fill", "45", "--steps", "36"];
    run_into(&short, &out);
    let before = contents(&out);
    let long = ["run", "--rpm", "2000", "--fill", "45", "--steps", "1000000"];
    for (signal, code) in [
        (libc::SIGINT, Some(130)),
        (libc::SIGTERM, Some(143)),
        (libc::SIGKILL, None),
    ] {
        let child = bin()
            .args(long)
            .arg("--out")
            .arg(&out)
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        // Until its temporary holds part of the table.
        let start = Instant::now();
        let tmp = loop {
            let partial = files_in(&out).into_iter().find(|n| n.ends_with(".partial"));
            if let Some(t) = partial.map(|t| out.join(t).join("n2000_fill45.csv")) {
                if std::fs::metadata(&t).is_ok_and(|m| m.len() > 100_000) {
                    break t;
                }
            }
            assert!(start.elapsed() < Duration::from_secs(60), "no temporary");
            std::thread::sleep(Duration::from_millis(20));
        };
        // SAFETY: a signal to our own child.
        assert_eq!(unsafe { libc::kill(child.id() as libc::pid_t, signal) }, 0);
        let signalled = Instant::now();
        let o = child.wait_with_output().unwrap();
        assert_eq!(o.status.code(), code, "{}", stderr(&o));
        assert!(signalled.elapsed() < Duration::from_secs(1));
        if code.is_some() {
            assert_eq!(contents(&out), before, "after signal {signal}");
        } else {
            assert!(tmp.exists(), "SIGKILL cannot remove anything");
            run_into(&short, &out);
            assert_eq!(contents(&out), before, "after the next run");
        }
    }
    let _ = std::fs::remove_dir_all(&out);
}

/// A second sweep with other figures into one directory leaves its own
/// figures only (as into an empty directory); a file the program did not
/// write is left alone, and one that a run would replace is refused before
/// the run, leaving everything as it was.
#[test]
fn a_second_sweep_into_one_directory_leaves_its_files_only() {
    let dir = temp_dir("sweeps");
    let (shared, alone) = (dir.join("shared"), dir.join("alone"));
    let sweep = |figure: &'static str| {
        vec![
            "sweep",
            "--vary",
            "operation.speed_rpm=2000,4000",
            "--steps",
            "24",
            "--plot",
            figure,
        ]
    };
    run_into(&sweep("steam_work_j"), &shared);
    assert!(files_in(&shared).contains(&"sweep_steam_work_j.svg".to_string()));
    std::fs::write(shared.join("notes.txt"), "mine").unwrap();
    run_into(&sweep("brake_torque_mean_nm"), &shared);
    run_into(&sweep("brake_torque_mean_nm"), &alone);
    let mut expected = files_in(&alone);
    expected.push("notes.txt".into());
    expected.sort();
    assert_eq!(files_in(&shared), expected);
    assert_eq!(
        std::fs::read(shared.join("sweep.csv")).unwrap(),
        std::fs::read(alone.join("sweep.csv")).unwrap()
    );
    // A file of a name the run writes, not written by the program.
    std::fs::remove_file(alone.join(".outputs-manifest")).unwrap();
    let before = contents(&alone);
    let o = bin()
        .args(sweep("steam_work_j"))
        .arg("--out")
        .arg(&alone)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains(&format!(
            "{}: exists and was not written by this program",
            alone.join("sweep.csv").display()
        )),
        "{}",
        stderr(&o)
    );
    assert_eq!(contents(&alone), before);
    let _ = std::fs::remove_dir_all(&dir);
}

/// The shards of one sweep share a directory; a whole sweep into it
/// replaces them.
#[test]
fn shards_share_a_directory_and_a_whole_sweep_replaces_them() {
    let dir = temp_dir("shards");
    let sweep = [
        "sweep",
        "--vary",
        "operation.speed_rpm=2000,3000,4000",
        "--steps",
        "24",
    ];
    for k in ["1/2", "2/2", "1/2"] {
        let mut args = sweep.to_vec();
        args.extend(["--shard", k]);
        run_into(&args, &dir);
    }
    assert_eq!(
        files_in(&dir),
        [
            "sweep_shard1of2.csv",
            "sweep_shard1of2.json",
            "sweep_shard2of2.csv",
            "sweep_shard2of2.json"
        ]
    );
    run_into(&sweep, &dir);
    assert!(files_in(&dir)
        .iter()
        .all(|f| f.starts_with("sweep.") || f.ends_with(".svg")));
    let _ = std::fs::remove_dir_all(&dir);
}

/// What comes through the named pipe `fifo`, read by a thread of its own;
/// the receiver gives up after 20 s (when the pipe was replaced, nothing
/// ever comes).
fn read_in_background(fifo: &Path) -> std::sync::mpsc::Receiver<String> {
    let (send, receive) = std::sync::mpsc::channel();
    let fifo = fifo.to_path_buf();
    std::thread::spawn(move || {
        let mut s = String::new();
        if let Ok(mut f) = std::fs::File::open(fifo) {
            let _ = f.read_to_string(&mut s);
        }
        let _ = send.send(s);
    });
    receive
}

/// The text read by [`read_in_background`].
fn received(r: &std::sync::mpsc::Receiver<String>) -> String {
    r.recv_timeout(std::time::Duration::from_secs(20))
        .expect("nothing came through the pipe")
}

fn mknod(path: &Path, mode: libc::mode_t, dev: libc::dev_t) -> bool {
    let c = CString::new(path.as_os_str().as_bytes()).unwrap();
    // SAFETY: a NUL-terminated path; mknod only creates a node.
    unsafe { libc::mknod(c.as_ptr(), mode, dev) == 0 }
}

/// `params --out` and `export --out` write through a pipe and a character
/// device (made here; /dev/null itself is only written through) and leave
/// them as they were; a socket and a directory are refused by their path;
/// a directory command refuses a device as its directory.
#[test]
fn devices_and_pipes_are_written_through_never_replaced() {
    let dir = temp_dir("devices");
    std::fs::create_dir_all(&dir).unwrap();
    let fifo = dir.join("pipe");
    assert!(mknod(&fifo, libc::S_IFIFO | 0o600, 0));
    let reader = read_in_background(&fifo);
    let o = run(&["params", "--out", fifo.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(received(&reader).contains("[bodies.shaft]"));
    assert!(std::fs::symlink_metadata(&fifo)
        .unwrap()
        .file_type()
        .is_fifo());
    let node = dir.join("null.toml");
    if mknod(&node, libc::S_IFCHR | 0o666, libc::makedev(1, 3)) {
        let o = run(&[
            "export", "--rpm", "2000", "--fill", "45", "--steps", "8", "--out",
        ]
        .iter()
        .copied()
        .chain([node.to_str().unwrap()])
        .collect::<Vec<_>>());
        assert!(o.status.success(), "{}", stderr(&o));
        let m = std::fs::symlink_metadata(&node).unwrap();
        assert!(m.file_type().is_char_device());
        assert_eq!(m.rdev(), libc::makedev(1, 3));
    } else {
        eprintln!("mknod of a character device failed (not root?): /dev/null only");
    }
    let null = std::fs::symlink_metadata("/dev/null").unwrap();
    let o = run(&["params", "--out", "/dev/null"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let after = std::fs::symlink_metadata("/dev/null").unwrap();
    assert!(after.file_type().is_char_device());
    assert_eq!((after.ino(), after.rdev()), (null.ino(), null.rdev()));
    let sock = dir.join("sock");
    let _listener = std::os::unix::net::UnixListener::bind(&sock).unwrap();
    let o = run(&["params", "--out", sock.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains(&format!("{}: is a socket", sock.display())),
        "{}",
        stderr(&o)
    );
    let o = run(&["run", "--rpm", "2000", "--steps", "8", "--out", "/dev/null"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("/dev/null: not a directory"),
        "{}",
        stderr(&o)
    );
    let mut names = files_in(&dir);
    names.sort();
    assert_eq!(
        names,
        if node.exists() {
            vec!["null.toml", "pipe", "sock"]
        } else {
            vec!["pipe", "sock"]
        }
    );
    let _ = std::fs::remove_dir_all(&dir);
}
