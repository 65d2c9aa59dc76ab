//! The commit lock of an output directory: a file held with `flock`, so a
//! lock whose process died is free at once (the kernel releases it), and a
//! live holder is waited for with a message naming its process. The file is
//! removed by its holder before it unlocks, so no lock is left behind; a
//! taker checks that the file it locked is still the one in the directory.
//! Waiting for the lock does not hold back a signal: the process ends and
//! the kernel releases what it held.

use crate::OutputError;
use std::fs::{File, OpenOptions};
use std::io::{Read, Seek, Write};
use std::os::unix::fs::MetadataExt;
use std::os::unix::io::AsRawFd;
use std::path::{Path, PathBuf};

/// The lock's name in the output directory.
pub(crate) const LOCK: &str = ".outputs-commit.lock";

/// A held commit lock; dropping it removes the file and unlocks.
#[derive(Debug)]
pub(crate) struct CommitLock {
    path: PathBuf,
    _file: File,
}

/// `flock` on `f`: `Ok(false)` when another process holds it and `wait` is false.
fn flock(f: &File, wait: bool) -> std::io::Result<bool> {
    let op = libc::LOCK_EX | if wait { 0 } else { libc::LOCK_NB };
    loop {
        // SAFETY: flock on a file descriptor this `File` owns.
        if unsafe { libc::flock(f.as_raw_fd(), op) } == 0 {
            return Ok(true);
        }
        let e = std::io::Error::last_os_error();
        match e.raw_os_error() {
            Some(libc::EINTR) => continue,
            Some(libc::EWOULDBLOCK) if !wait => return Ok(false),
            _ => return Err(e),
        }
    }
}

impl CommitLock {
    /// Takes the lock of `dir`, waiting (with one message on standard error)
    /// while another live process holds it.
    pub(crate) fn take(dir: &Path) -> Result<Self, OutputError> {
        let path = dir.join(LOCK);
        let io = |e| OutputError::io(&path, e);
        let mut told = false;
        loop {
            // The lock of an earlier version was a directory: empty, and
            // never held across a crash for longer than its renames.
            if std::fs::symlink_metadata(&path).is_ok_and(|m| m.is_dir()) {
                let _ = std::fs::remove_dir(&path);
            }
            let mut file = OpenOptions::new()
                .read(true)
                .write(true)
                .create(true)
                .truncate(false)
                .open(&path)
                .map_err(io)?;
            if !flock(&file, false).map_err(io)? {
                if !told {
                    let mut holder = String::new();
                    let _ = file.read_to_string(&mut holder);
                    let holder = holder.trim();
                    let who = if holder.is_empty() {
                        "another process".to_string()
                    } else {
                        format!("process {holder}")
                    };
                    let _ = writeln!(
                        std::io::stderr(),
                        "waiting for {who} to finish writing into {}",
                        dir.display()
                    );
                    told = true;
                }
                flock(&file, true).map_err(io)?;
            }
            // The holder before us may have removed the file we locked.
            let same = std::fs::metadata(&path)
                .ok()
                .zip(file.metadata().ok())
                .is_some_and(|(a, b)| a.dev() == b.dev() && a.ino() == b.ino());
            if !same {
                continue;
            }
            file.set_len(0).map_err(io)?;
            file.rewind().map_err(io)?;
            file.write_all(format!("{}\n", std::process::id()).as_bytes())
                .map_err(io)?;
            // Removed by the signal thread if a signal ends the process now.
            crate::interrupt::register(&path);
            return Ok(CommitLock { path, _file: file });
        }
    }
}

impl Drop for CommitLock {
    fn drop(&mut self) {
        // Forgotten first, so that the signal thread never removes a lock
        // file that is no longer ours; removed while held, then unlocked
        // when the file closes.
        crate::interrupt::unregister(&self.path);
        let _ = std::fs::remove_file(&self.path);
    }
}
