//! Whole-or-nothing file writing.

use crate::ExpanderError;
use std::io::Write;
use std::path::Path;

/// Writes `bytes` to `path` through a temporary file in the same directory and
/// a rename, so that readers never see a partial file.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), ExpanderError> {
    let io = |source| ExpanderError::Io {
        path: path.display().to_string(),
        source,
    };
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = dir.join(format!(".{name}.partial"));
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result.map_err(io)
}

/// Creates the output directory (and parents).
pub fn ensure_dir(dir: &Path) -> Result<(), ExpanderError> {
    std::fs::create_dir_all(dir).map_err(|source| ExpanderError::Io {
        path: dir.display().to_string(),
        source,
    })
}
