//! SIGINT and SIGTERM. A run's temporary directories are removed and the
//! command exits with 130 (SIGINT) or 143 (SIGTERM), whether or not the
//! running loop ever asks [`interrupted`]: a thread of its own waits for the
//! signals, so a long computation needs no polling to be stopped cleanly.
//! A commit in progress is let finish first (it only renames), so the
//! output directory holds either the earlier set or the complete new one.
//!
//! The state here is process-wide by nature: the flag a signal sets and the
//! temporaries it must remove.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Mutex, MutexGuard, Once};

static INTERRUPTED: AtomicBool = AtomicBool::new(false);
/// The temporary directories of this process's output sets and the
/// commit locks it holds.
static LIVE: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());
/// Held by a commit while it renames; the signal thread waits for it.
static COMMITTING: Mutex<()> = Mutex::new(());
static INSTALL: Once = Once::new();

/// Whether SIGINT or SIGTERM has arrived: one atomic load, cheap enough
/// for a loop to ask at every step and stop early.
pub fn interrupted() -> bool {
    INTERRUPTED.load(Ordering::Relaxed)
}

/// Starts the thread that handles SIGINT and SIGTERM (once per process;
/// later calls do nothing). The commands call it at start; an output set
/// calls it when created. If the handlers cannot be registered the
/// signals keep their default action (the process ends; temporaries left
/// by it are removed by the next run into the directory).
pub fn install() {
    INSTALL.call_once(|| {
        use signal_hook::consts::{SIGINT, SIGTERM};
        let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGINT, SIGTERM]) else {
            return;
        };
        let spawned = std::thread::Builder::new()
            .name("signals".into())
            .spawn(move || {
                if let Some(signal) = signals.forever().next() {
                    INTERRUPTED.store(true, Ordering::Relaxed);
                    let _commit = lock(&COMMITTING);
                    let live = lock(&LIVE);
                    for path in live.iter() {
                        let _ = match std::fs::symlink_metadata(path) {
                            Ok(m) if m.is_dir() => std::fs::remove_dir_all(path),
                            Ok(_) => std::fs::remove_file(path),
                            Err(_) => Ok(()),
                        };
                    }
                    std::process::exit(128 + signal);
                }
            });
        drop(spawned);
    });
}

/// Ends the command after an error: the one-line `message` on standard
/// error and exit code 1, unless a signal has arrived, in which case the
/// signal thread ends the process with its own code (an error caused by the
/// removal of the temporaries is not reported as a failure of the run).
pub fn fail(message: &str) -> ! {
    if interrupted() {
        wait_for_exit();
    }
    let _ = std::io::stderr().lock().write_all(message.as_bytes());
    std::process::exit(1);
}

/// Ends the process with `code`, unless a signal has arrived (see [`fail`]).
pub fn exit(code: i32) -> ! {
    if interrupted() {
        wait_for_exit();
    }
    std::process::exit(code);
}

/// Parks this thread until the signal thread ends the process.
fn wait_for_exit() -> ! {
    loop {
        std::thread::park();
    }
}

fn lock<T>(m: &'static Mutex<T>) -> MutexGuard<'static, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}

/// Records a temporary directory (or a held lock file) to remove on a signal.
pub(crate) fn register(tmp: &Path) {
    lock(&LIVE).push(tmp.to_path_buf());
}

/// Forgets a path recorded by [`register`] (removed by its owner).
pub(crate) fn unregister(tmp: &Path) {
    lock(&LIVE).retain(|t| t != tmp);
}

/// Held while a commit renames its files: a signal waits for it.
pub(crate) fn committing() -> MutexGuard<'static, ()> {
    lock(&COMMITTING)
}

/// After a commit: if a signal arrived during it, waits for the signal
/// thread to end the process (so that the exit code is the signal's).
pub(crate) fn after_commit() {
    if interrupted() {
        wait_for_exit();
    }
}
