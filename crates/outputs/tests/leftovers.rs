//! What a dead process leaves in an output directory does not stop the
//! next run: its temporaries are removed, its commit lock is free at once;
//! a live process's lock is waited for, with a message.

use outputs::files::OutputSet;
use std::os::unix::io::AsRawFd;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

mod support;
use support::{listing, scratch};

/// The id of a process that has ended.
fn dead_pid() -> u32 {
    let mut c = Command::new("true").spawn().unwrap();
    let pid = c.id();
    c.wait().unwrap();
    pid
}

/// The temporaries of dead processes of this machine (in this version's
/// names and in the earlier `.outputs-PID-N.partial`) are removed when a
/// set is created; a live process's and another machine's are left.
#[test]
fn temporaries_of_dead_processes_are_removed_at_the_start() {
    let dir = scratch("tmp");
    // This machine's name as the sets spell it, from a set of our own.
    let ours = OutputSet::create(&dir).unwrap();
    let own = listing(&dir).pop().unwrap();
    let me = format!("-{}-", std::process::id());
    let host = own
        .strip_prefix(".outputs-")
        .and_then(|s| s.rsplit_once(&me))
        .map(|(host, _)| host.to_string())
        .unwrap_or_else(|| panic!("{own}"));
    drop(ours);
    let mut live = Command::new("sleep").arg("30").spawn().unwrap();
    let dead = dead_pid();
    let names = [
        format!(".outputs-{host}-{dead}-0.partial"),
        format!(".outputs-{dead}-3.partial"),
        format!(".outputs-{host}-{}-0.partial", live.id()),
        format!(".outputs-elsewhere-{dead}-0.partial"),
    ];
    for n in &names {
        std::fs::create_dir(dir.join(n)).unwrap();
        std::fs::write(dir.join(n).join("big.csv"), "x").unwrap();
    }
    let set = OutputSet::create(&dir).unwrap();
    let left = listing(&dir);
    live.kill().unwrap();
    live.wait().unwrap();
    drop(set);
    let mut expected = vec![names[2].clone(), names[3].clone()];
    expected.sort();
    assert_eq!(listing(&dir), expected, "after the set: {left:?}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A lock file left by a process that died while committing, and the lock
/// directory of an earlier version, are taken over at once; no lock is
/// left after a commit.
#[test]
fn a_dead_processs_lock_is_taken_at_once() {
    for legacy in [false, true] {
        let dir = scratch(&format!("lock{legacy}"));
        let lock = dir.join(".outputs-commit.lock");
        if legacy {
            std::fs::create_dir(&lock).unwrap();
        } else {
            std::fs::write(&lock, format!("{}\n", dead_pid())).unwrap();
        }
        let start = Instant::now();
        let mut set = OutputSet::create(&dir).unwrap();
        set.write("a.csv", b"a").unwrap();
        set.commit().unwrap();
        assert!(
            start.elapsed() < Duration::from_secs(2),
            "{:?}",
            start.elapsed()
        );
        assert_eq!(listing(&dir), [".outputs-manifest", "a.csv"]);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

/// The child's part of the next test: one set into the directory named by
/// the environment.
fn commit_as_child(dir: &Path) {
    let mut set = OutputSet::create(dir).unwrap();
    set.write("a.csv", b"a").unwrap();
    set.commit().unwrap();
}

/// A lock held by a live process is waited for: the run says for whom on
/// standard error and commits once the lock is free.
#[test]
fn a_live_lock_is_waited_for_with_a_message() {
    if let Some(dir) = std::env::var_os("OUTPUTS_LOCK_CHILD_DIR") {
        commit_as_child(Path::new(&dir));
        return;
    }
    let dir = scratch("live");
    let lock = dir.join(".outputs-commit.lock");
    std::fs::write(&lock, "4242\n").unwrap();
    let held = std::fs::File::open(&lock).unwrap();
    // SAFETY: flock on a file descriptor `held` owns.
    assert_eq!(unsafe { libc::flock(held.as_raw_fd(), libc::LOCK_EX) }, 0);
    let mut child = Command::new(std::env::current_exe().unwrap())
        .args([
            "a_live_lock_is_waited_for_with_a_message",
            "--exact",
            "--nocapture",
            "--test-threads=1",
        ])
        .env("OUTPUTS_LOCK_CHILD_DIR", &dir)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_millis(700));
    assert!(child.try_wait().unwrap().is_none(), "did not wait");
    assert!(!dir.join("a.csv").exists());
    drop(held);
    let released = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if released.elapsed() > Duration::from_secs(20) {
            child.kill().unwrap();
            panic!("still waiting 20 s after the lock was released");
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    let o = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(
        err.contains(&format!(
            "waiting for process 4242 to finish writing into {}",
            dir.display()
        )),
        "{err}"
    );
    assert_eq!(std::fs::read(dir.join("a.csv")).unwrap(), b"a");
    assert!(!lock.exists(), "the lock was left");
    std::fs::remove_dir_all(&dir).unwrap();
}
