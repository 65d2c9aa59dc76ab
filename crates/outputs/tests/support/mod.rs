//! What the output-directory tests share: scratch directories of the test
//! process's own and the listing of a directory.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

/// The path of a scratch directory `name` of this test process, removed
/// if an earlier run left it (not created).
pub fn fresh(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("outputs-test-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// [`fresh`], created empty.
pub fn scratch(name: &str) -> PathBuf {
    let dir = fresh(name);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Every entry of `dir`, hidden ones (temporary directories, the lock, the
/// manifest) too, sorted.
pub fn listing(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}
