//! Whole-or-nothing output. A run writes its files into a temporary
//! directory of its own inside the output directory, and
//! [`OutputSet::commit`] renames them into place together, under the
//! directory's commit lock, so that two runs into one directory leave one
//! run's complete set. A run that fails, panics, is dropped or interrupted
//! (SIGINT, SIGTERM) before the commit leaves the directory as it was.
//!
//! A run owns its output directory: after its commit the directory holds
//! exactly the files it wrote, beside files the program never wrote, which
//! are left alone. The manifest ([`crate::manifest`]) records what the
//! program wrote, so that the commit removes an earlier run's files that
//! this run did not write again; a file the manifest does not record is
//! never removed or replaced (a run that would replace one is refused),
//! and nothing but a regular file is ever renamed over.
//!
//! Temporaries left by a process that died (SIGKILL, a power cut) are
//! removed by the next run into the directory.

use crate::interrupt;
use crate::lock::CommitLock;
use crate::manifest::{self, plain_name, Entry, Owner};
use crate::table::CsvWriter;
use crate::OutputError;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

/// The files of one run, written in a temporary directory until committed.
#[derive(Debug)]
pub struct OutputSet {
    dir: PathBuf,
    tmp: PathBuf,
    names: Vec<String>,
    owner: Owner,
}

fn error(path: impl Into<PathBuf>, message: impl Into<String>) -> OutputError {
    OutputError::io(path, std::io::Error::other(message.into()))
}

/// This machine's name as it may appear in a file name (several machines
/// may write into one shared directory: a temporary is only ever judged by
/// a process of the machine that made it).
fn host() -> String {
    let mut buf = [0u8; 256];
    // SAFETY: gethostname writes at most `buf.len()` bytes into `buf`.
    let ok = unsafe { libc::gethostname(buf.as_mut_ptr().cast(), buf.len()) } == 0;
    let end = buf.iter().position(|&b| b == 0).unwrap_or(buf.len());
    let name: String = String::from_utf8_lossy(&buf[..end])
        .chars()
        .filter(|c| c.is_ascii_alphanumeric() || *c == '.' || *c == '_')
        .collect();
    if ok && !name.is_empty() {
        name
    } else {
        "localhost".into()
    }
}

/// Whether process `pid` of this machine is alive (a process of another
/// user counts as alive).
fn alive(pid: u32) -> bool {
    let Ok(pid) = libc::pid_t::try_from(pid) else {
        return true;
    };
    // SAFETY: signal 0 only checks that the process exists.
    let signalled = unsafe { libc::kill(pid, 0) };
    signalled == 0 || std::io::Error::last_os_error().raw_os_error() != Some(libc::ESRCH)
}

/// The machine and process of temporary directory `name`
/// (`.outputs-HOST-PID-N.partial`; `.outputs-PID-N.partial` of earlier
/// versions, taken as this machine's).
fn temporary_owner(name: &str) -> Option<(Option<&str>, u32)> {
    let middle = name.strip_prefix(".outputs-")?.strip_suffix(".partial")?;
    let mut parts = middle.rsplitn(3, '-');
    parts.next()?.parse::<u64>().ok()?;
    let pid = parts.next()?.parse().ok()?;
    Some((parts.next(), pid))
}

/// Removes the temporaries in `dir` of processes of this machine that are
/// gone. Best effort: one that cannot be removed is left for a later run.
fn remove_dead_temporaries(dir: &Path, host: &str) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let name = e.file_name().to_string_lossy().into_owned();
        let Some((h, pid)) = temporary_owner(&name) else {
            continue;
        };
        let ours = h.is_none_or(|h| h == host);
        if ours && pid != std::process::id() && !alive(pid) {
            let _ = std::fs::remove_dir_all(e.path());
        }
    }
}

/// Checks that file `name` of `dir` may be replaced by a run: absent, or a
/// regular file the manifest `entries` record.
fn check_target(dir: &Path, entries: &[Entry], name: &str) -> Result<(), OutputError> {
    let path = dir.join(name);
    match std::fs::symlink_metadata(&path) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
        Err(e) => Err(OutputError::io(path, e)),
        Ok(m) if m.is_file() => {
            if entries.iter().any(|e| e.name == name) {
                Ok(())
            } else {
                Err(error(
                    path,
                    format!(
                        "exists and was not written by this program (no earlier run recorded it in {}): \
                         a run never replaces a file it did not write; remove it or choose another output directory",
                        manifest::MANIFEST
                    ),
                ))
            }
        }
        Ok(m) => Err(error(
            path,
            format!(
                "is {}: a run replaces only the regular files it wrote",
                kind(&m)
            ),
        )),
    }
}

/// What a file that is not a regular file is, for a message.
fn kind(m: &std::fs::Metadata) -> &'static str {
    use std::os::unix::fs::FileTypeExt;
    let t = m.file_type();
    if t.is_dir() {
        "a directory"
    } else if t.is_symlink() {
        "a symbolic link"
    } else if t.is_fifo() {
        "a named pipe"
    } else if t.is_char_device() {
        "a character device"
    } else if t.is_block_device() {
        "a block device"
    } else if t.is_socket() {
        "a socket"
    } else {
        "not a regular file"
    }
}

impl OutputSet {
    /// Creates `dir` (and its parents) if needed and a temporary directory in
    /// it: this checks up front that `dir` is a writable directory. The run
    /// owns `dir`: its commit removes the files of earlier runs it does not
    /// write again.
    pub fn create(dir: &Path) -> Result<Self, OutputError> {
        Self::new(dir, None)
    }

    /// As [`OutputSet::create`], for one `part` of a `group` of runs that
    /// share `dir` (the shards of one sweep): the commit removes the files
    /// that an earlier run of the same part, a whole run or a part of
    /// another group wrote and this run does not, and leaves the other parts'
    /// of the group.
    pub fn create_part(dir: &Path, group: &str, part: &str) -> Result<Self, OutputError> {
        for s in [group, part] {
            if s.contains('\t') || s.chars().any(char::is_control) {
                return Err(error(dir, format!("a part's name cannot hold {s:?}")));
            }
        }
        Self::new(dir, Some((group.to_string(), part.to_string())))
    }

    fn new(dir: &Path, owner: Owner) -> Result<Self, OutputError> {
        interrupt::install();
        if dir.exists() && !dir.is_dir() {
            return Err(error(dir, "not a directory"));
        }
        std::fs::create_dir_all(dir).map_err(|e| OutputError::io(dir, e))?;
        let host = host();
        remove_dead_temporaries(dir, &host);
        static COUNTER: AtomicUsize = AtomicUsize::new(0);
        let tmp = dir.join(format!(
            ".outputs-{host}-{}-{}.partial",
            std::process::id(),
            COUNTER.fetch_add(1, Ordering::Relaxed)
        ));
        // Registered first, so a signal at any moment finds it.
        interrupt::register(&tmp);
        if let Err(e) = std::fs::create_dir(&tmp) {
            interrupt::unregister(&tmp);
            return Err(OutputError::io(dir, e));
        }
        Ok(OutputSet {
            dir: dir.to_path_buf(),
            tmp,
            names: Vec::new(),
            owner,
        })
    }

    /// The final path of file `name`.
    pub fn final_path(&self, name: &str) -> PathBuf {
        self.dir.join(name)
    }

    /// A new file `name` of the set, buffered; errors name its final path.
    /// A run writes each name once; a name that is not a plain file name,
    /// or that would replace a file the program did not write, is refused
    /// here, before anything is computed into it. A file may be written
    /// piece by piece (a table row by row) and closed with
    /// [`OutputSet::close`] when done; it appears at the commit.
    pub fn file(&mut self, name: &str) -> Result<BufWriter<File>, OutputError> {
        let path = self.final_path(name);
        if !plain_name(name) {
            return Err(error(
                path,
                "not a plain file name (empty, a path, a control character or a name of the output directory's own)",
            ));
        }
        if self.names.iter().any(|n| n == name) {
            return Err(error(
                path,
                "written twice by one run: each file of a run needs a name of its own",
            ));
        }
        {
            let _lock = CommitLock::take(&self.dir)?;
            check_target(&self.dir, &manifest::read(&self.dir)?, name)?;
        }
        let f = File::create(self.tmp.join(name)).map_err(|e| OutputError::io(&path, e))?;
        self.names.push(name.to_string());
        Ok(BufWriter::with_capacity(1 << 16, f))
    }

    /// A scratch file of the run (read and write), in its temporary
    /// directory beside its files but none of them: never committed, and
    /// removed with the temporary directory. For data too large to keep in
    /// memory until the files are written from it (an animation's samples).
    pub fn scratch(&mut self, name: &str) -> Result<File, OutputError> {
        let path = self.tmp.join(format!(".outputs-scratch-{name}"));
        if !plain_name(name) {
            return Err(error(path, "a scratch file needs a plain file name"));
        }
        std::fs::OpenOptions::new()
            .read(true)
            .write(true)
            .create_new(true)
            .open(&path)
            .map_err(|e| OutputError::io(&path, e))
    }

    /// Flushes and syncs a file made by [`OutputSet::file`].
    pub fn close(&self, name: &str, f: BufWriter<File>) -> Result<(), OutputError> {
        let io = |e| OutputError::io(self.final_path(name), e);
        f.into_inner()
            .map_err(|e| io(e.into_error()))?
            .sync_all()
            .map_err(io)
    }

    /// A new table `name` of the set with columns `names` (its header
    /// written), to be written row by row and closed with
    /// [`OutputSet::close_table`].
    pub fn table(
        &mut self,
        name: &str,
        names: Vec<String>,
    ) -> Result<CsvWriter<BufWriter<File>>, OutputError> {
        let f = self.file(name)?;
        CsvWriter::new(f, self.final_path(name), names)
    }

    /// Flushes and syncs a table made by [`OutputSet::table`].
    pub fn close_table(
        &self,
        name: &str,
        table: CsvWriter<BufWriter<File>>,
    ) -> Result<(), OutputError> {
        self.close(name, table.finish()?)
    }

    /// Writes file `name` of the set whole.
    pub fn write(&mut self, name: &str, bytes: &[u8]) -> Result<(), OutputError> {
        let mut f = self.file(name)?;
        f.write_all(bytes)
            .map_err(|e| OutputError::io(self.final_path(name), e))?;
        self.close(name, f)
    }

    /// Puts the set in place: every file renamed into the output directory,
    /// the earlier runs' files it does not write again removed, the manifest
    /// updated. On an error the directory is left as it was.
    pub fn commit(self) -> Result<(), OutputError> {
        let committed = CommitLock::take(&self.dir).and_then(|lock| {
            // A signal from here on waits for the renames.
            let signals_wait = interrupt::committing();
            let result = self.put_in_place();
            drop(lock);
            drop(signals_wait);
            result
        });
        // Drop removes the temporary directory (and the replaced files in it).
        drop(self);
        interrupt::after_commit();
        committed
    }

    /// The commit's work, under the lock: the replaced and the stale files
    /// are moved into the temporary directory (removed with it), so that a
    /// failure part way can put every file back.
    fn put_in_place(&self) -> Result<(), OutputError> {
        let earlier = manifest::read(&self.dir)?;
        for n in &self.names {
            check_target(&self.dir, &earlier, n)?;
        }
        let kept: Vec<Entry> = earlier
            .iter()
            .filter(|e| !self.names.contains(&e.name))
            .filter(|e| match (&self.owner, &e.owner) {
                (Some((group, part)), Some((g, p))) => g == group && p != part,
                _ => false,
            })
            .cloned()
            .collect();
        let stale: Vec<&Entry> = earlier
            .iter()
            .filter(|e| !self.names.contains(&e.name) && !kept.contains(e))
            .collect();
        let mut now = kept;
        now.extend(self.names.iter().map(|n| Entry {
            name: n.clone(),
            owner: self.owner.clone(),
        }));
        // Until the end, the manifest records every file of either set.
        let mut both = now.clone();
        both.extend(stale.iter().map(|e| (*e).clone()));
        manifest::write(&self.dir, &self.tmp, &both)?;
        // A name no file of the set can have (see `plain_name`).
        let aside = self.tmp.join(".outputs-replaced");
        std::fs::create_dir(&aside).map_err(|e| OutputError::io(&self.dir, e))?;
        // (final path, where the earlier file went if there was one)
        let mut done: Vec<(PathBuf, Option<PathBuf>)> = Vec::new();
        let moved = self.move_all(&aside, &stale, &mut done);
        if moved.is_err() {
            for (path, old) in done.iter().rev() {
                match old {
                    Some(old) => {
                        let _ = std::fs::rename(old, path);
                    }
                    None => {
                        let _ = std::fs::remove_file(path);
                    }
                }
            }
            let _ = if earlier.is_empty() {
                std::fs::remove_file(self.dir.join(manifest::MANIFEST))
            } else {
                manifest::write(&self.dir, &self.tmp, &earlier).map_err(std::io::Error::other)
            };
            return moved;
        }
        manifest::write(&self.dir, &self.tmp, &now)
    }

    /// Moves the earlier files aside and the new ones into place, noting
    /// each step in `done` so that it can be undone.
    fn move_all(
        &self,
        aside: &Path,
        stale: &[&Entry],
        done: &mut Vec<(PathBuf, Option<PathBuf>)>,
    ) -> Result<(), OutputError> {
        let io = |p: &Path| {
            let p = p.to_path_buf();
            move |e| OutputError::io(p, e)
        };
        for (k, n) in self.names.iter().enumerate() {
            let target = self.final_path(n);
            let old = if std::fs::symlink_metadata(&target).is_ok() {
                let old = aside.join(format!("{k}"));
                std::fs::rename(&target, &old).map_err(io(&target))?;
                Some(old)
            } else {
                None
            };
            if let Err(e) = std::fs::rename(self.tmp.join(n), &target) {
                if let Some(old) = &old {
                    let _ = std::fs::rename(old, &target);
                }
                return Err(OutputError::io(target, e));
            }
            done.push((target, old));
        }
        for (k, e) in stale.iter().enumerate() {
            let path = self.final_path(&e.name);
            // Only a regular file is removed: anything else put there since
            // is not the program's.
            if std::fs::symlink_metadata(&path).is_ok_and(|m| m.is_file()) {
                let old = aside.join(format!("stale{k}"));
                std::fs::rename(&path, &old).map_err(io(&path))?;
                done.push((path, Some(old)));
            }
        }
        Ok(())
    }
}

impl Drop for OutputSet {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.tmp);
        interrupt::unregister(&self.tmp);
    }
}

/// Writes `bytes` to `path` whole or not at all: a regular file (or a new
/// one) is replaced by a rename in its directory, through a symbolic link
/// at the link's target; a character device (`/dev/null`, a terminal,
/// `/dev/stdout` on one) or a pipe is written through, never replaced;
/// anything else (a directory, a block device, a socket) is refused. The
/// file's directory is not owned: no manifest is read or written.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), OutputError> {
    use std::os::unix::fs::FileTypeExt;
    let mut target = path.to_path_buf();
    match std::fs::metadata(path) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            if std::fs::symlink_metadata(path).is_ok() {
                return Err(error(
                    path,
                    "is a symbolic link to nothing: only a regular file, a character device or a pipe can be written",
                ));
            }
        }
        Err(e) => return Err(OutputError::io(path, e)),
        Ok(m) if m.is_file() => {
            if std::fs::symlink_metadata(path).is_ok_and(|l| l.file_type().is_symlink()) {
                target = std::fs::canonicalize(path).map_err(|e| OutputError::io(path, e))?;
            }
        }
        Ok(m) if m.file_type().is_char_device() || m.file_type().is_fifo() => {
            let io = |e| OutputError::io(path, e);
            let mut f = std::fs::OpenOptions::new()
                .write(true)
                .open(path)
                .map_err(io)?;
            return f.write_all(bytes).and_then(|()| f.flush()).map_err(io);
        }
        Ok(m) => {
            return Err(error(
                path,
                format!(
                    "is {}: only a regular file, a character device or a pipe can be written",
                    kind(&m)
                ),
            ))
        }
    }
    let name = target
        .file_name()
        .ok_or_else(|| error(path, "not a file name"))?
        .to_string_lossy()
        .into_owned();
    let dir = match target.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let set = OutputSet::create(dir)?;
    let staged = set.tmp.join("file");
    let io = |e| OutputError::io(path, e);
    let mut f = File::create(&staged).map_err(io)?;
    f.write_all(bytes).map_err(io)?;
    f.sync_all().map_err(io)?;
    {
        let _signals_wait = interrupt::committing();
        std::fs::rename(&staged, dir.join(&name)).map_err(io)?;
    }
    drop(set);
    interrupt::after_commit();
    Ok(())
}
