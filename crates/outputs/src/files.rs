//! Whole-or-nothing output: a run writes its files into a temporary directory
//! of its own inside the output directory, and [`OutputSet::commit`] renames
//! them into place together (under a lock, so that two runs into one directory
//! leave one run's complete set). A run that fails, panics or is dropped
//! before the commit leaves nothing behind.

use crate::OutputError;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant, SystemTime};

/// The lock taken by a commit, in the output directory.
const LOCK: &str = ".outputs-commit.lock";
/// A lock older than this is left over from a run that died while renaming.
const STALE_LOCK: Duration = Duration::from_secs(30);

/// The files of one run, written in a temporary directory until committed.
#[derive(Debug)]
pub struct OutputSet {
    dir: PathBuf,
    tmp: PathBuf,
    names: Vec<String>,
}

fn unique_suffix() -> String {
    static COUNTER: AtomicUsize = AtomicUsize::new(0);
    format!(
        "{}-{}",
        std::process::id(),
        COUNTER.fetch_add(1, Ordering::Relaxed)
    )
}

impl OutputSet {
    /// Creates `dir` (and its parents) if needed and a temporary directory in
    /// it: this checks up front that `dir` is a writable directory.
    pub fn create(dir: &Path) -> Result<Self, OutputError> {
        if dir.exists() && !dir.is_dir() {
            return Err(OutputError::io(
                dir,
                std::io::Error::other("not a directory"),
            ));
        }
        std::fs::create_dir_all(dir).map_err(|e| OutputError::io(dir, e))?;
        let tmp = dir.join(format!(".outputs-{}.partial", unique_suffix()));
        std::fs::create_dir(&tmp).map_err(|e| OutputError::io(dir, e))?;
        Ok(OutputSet {
            dir: dir.to_path_buf(),
            tmp,
            names: Vec::new(),
        })
    }

    /// The final path of file `name`.
    pub fn final_path(&self, name: &str) -> PathBuf {
        self.dir.join(name)
    }

    /// A new file `name` of the set, buffered; errors name its final path.
    pub fn file(&mut self, name: &str) -> Result<BufWriter<File>, OutputError> {
        let f = File::create(self.tmp.join(name))
            .map_err(|e| OutputError::io(self.final_path(name), e))?;
        self.names.push(name.to_string());
        Ok(BufWriter::with_capacity(1 << 16, f))
    }

    /// Flushes and syncs a file made by [`OutputSet::file`].
    pub fn close(&self, name: &str, f: BufWriter<File>) -> Result<(), OutputError> {
        let io = |e| OutputError::io(self.final_path(name), e);
        f.into_inner()
            .map_err(|e| io(e.into_error()))?
            .sync_all()
            .map_err(io)
    }

    /// Writes file `name` of the set whole.
    pub fn write(&mut self, name: &str, bytes: &[u8]) -> Result<(), OutputError> {
        let mut f = self.file(name)?;
        f.write_all(bytes)
            .map_err(|e| OutputError::io(self.final_path(name), e))?;
        self.close(name, f)
    }

    /// Renames every file into the output directory, then removes the
    /// temporary directory.
    pub fn commit(self) -> Result<(), OutputError> {
        let lock = self.dir.join(LOCK);
        let start = Instant::now();
        loop {
            match std::fs::create_dir(&lock) {
                Ok(()) => break,
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                    let age = std::fs::metadata(&lock)
                        .and_then(|m| m.modified())
                        .map(|t| SystemTime::now().duration_since(t).unwrap_or_default());
                    if age.is_ok_and(|a| a > STALE_LOCK) || start.elapsed() > 2 * STALE_LOCK {
                        let _ = std::fs::remove_dir(&lock);
                    }
                    std::thread::sleep(Duration::from_millis(5));
                }
                Err(e) => return Err(OutputError::io(lock, e)),
            }
        }
        let renamed = self.names.iter().try_for_each(|n| {
            std::fs::rename(self.tmp.join(n), self.final_path(n))
                .map_err(|e| OutputError::io(self.final_path(n), e))
        });
        let _ = std::fs::remove_dir(&lock);
        renamed
        // Drop removes the (now empty) temporary directory.
    }
}

impl Drop for OutputSet {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.tmp);
    }
}

/// Writes `bytes` to `path` whole or not at all (a one-file [`OutputSet`]
/// in the file's directory).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), OutputError> {
    let name = path
        .file_name()
        .ok_or_else(|| OutputError::io(path, std::io::Error::other("not a file name")))?
        .to_string_lossy()
        .into_owned();
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let mut set = OutputSet::create(dir)?;
    set.write(&name, bytes)?;
    set.commit()
}
