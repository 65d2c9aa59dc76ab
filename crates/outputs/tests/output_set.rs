//! The output directory of the outputs crate: a run's files appear together
//! at its commit or not at all.

use outputs::files::{write_atomic, OutputSet};
use std::io::Write;
use std::path::{Path, PathBuf};

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("outputs-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// Every entry of `dir`, hidden ones (temporary directories, the lock) too.
fn listing(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// A set's files appear at its commit, not before; a set dropped before
/// its commit (a failed run) changes nothing; neither leaves a
/// temporary directory or the lock behind.
#[test]
fn a_set_appears_at_its_commit_or_not_at_all() {
    let dir = scratch("set");
    let mut set = OutputSet::create(&dir).unwrap();
    set.write("a.csv", b"1\n").unwrap();
    let mut f = set.file("b.json").unwrap();
    f.write_all(b"{}").unwrap();
    set.close("b.json", f).unwrap();
    assert!(!dir.join("a.csv").exists(), "nothing before the commit");
    set.commit().unwrap();
    assert_eq!(listing(&dir), ["a.csv", "b.json"]);
    let mut failed = OutputSet::create(&dir).unwrap();
    failed.write("a.csv", b"2\n").unwrap();
    drop(failed);
    assert_eq!(listing(&dir), ["a.csv", "b.json"]);
    assert_eq!(std::fs::read(dir.join("a.csv")).unwrap(), b"1\n");
    write_atomic(&dir.join("c.txt"), b"c").unwrap();
    assert_eq!(listing(&dir), ["a.csv", "b.json", "c.txt"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// An output directory that is a file is refused up front, by its path.
#[test]
fn a_file_is_not_an_output_directory() {
    let dir = scratch("file");
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("x");
    std::fs::write(&file, "").unwrap();
    let e = OutputSet::create(&file).unwrap_err();
    assert_eq!(
        e.to_string(),
        format!("{}: not a directory", file.display())
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
