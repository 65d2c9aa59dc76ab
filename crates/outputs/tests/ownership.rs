//! A run owns its output directory: after its commit the directory holds
//! exactly its files (and the manifest), beside files the program did not
//! write, which are never removed or replaced.

use outputs::files::OutputSet;
use outputs::manifest::MANIFEST;
use std::path::{Path, PathBuf};

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("outputs-own-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// Every entry of `dir` but the manifest.
fn listing(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n != MANIFEST)
        .collect();
    names.sort();
    names
}

fn commit(set: OutputSet, files: &[&str]) {
    let mut set = set;
    for f in files {
        set.write(f, f.as_bytes()).unwrap();
    }
    set.commit().unwrap();
}

/// A second run with other names removes the first run's files it does
/// not write again; the manifest names the second run's files.
#[test]
fn a_second_run_replaces_the_first_runs_set() {
    let dir = scratch("second");
    commit(
        OutputSet::create(&dir).unwrap(),
        &["a.csv", "a.json", "a.svg"],
    );
    commit(OutputSet::create(&dir).unwrap(), &["a.csv", "b.svg"]);
    assert_eq!(listing(&dir), ["a.csv", "b.svg"]);
    let manifest = std::fs::read_to_string(dir.join(MANIFEST)).unwrap();
    let named: Vec<&str> = manifest.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(named, ["a.csv", "b.svg"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A file the program did not write is left alone by a run, and a run
/// that would replace one is refused at that name, before any of its files
/// is written, and leaves the directory as it was.
#[test]
fn a_file_the_program_did_not_write_is_never_removed_or_replaced() {
    let dir = scratch("user");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("notes.txt"), "mine").unwrap();
    std::fs::write(dir.join("b.csv"), "mine too").unwrap();
    commit(OutputSet::create(&dir).unwrap(), &["a.csv"]);
    commit(OutputSet::create(&dir).unwrap(), &["c.csv"]);
    assert_eq!(listing(&dir), ["b.csv", "c.csv", "notes.txt"]);
    let mut set = OutputSet::create(&dir).unwrap();
    set.write("d.csv", b"d").unwrap();
    let e = set.write("b.csv", b"theirs").unwrap_err().to_string();
    assert!(
        e.starts_with(&format!(
            "{}: exists and was not written by this program",
            dir.join("b.csv").display()
        )),
        "{e}"
    );
    drop(set);
    assert_eq!(listing(&dir), ["b.csv", "c.csv", "notes.txt"]);
    assert_eq!(
        std::fs::read_to_string(dir.join("b.csv")).unwrap(),
        "mine too"
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("notes.txt")).unwrap(),
        "mine"
    );
    // The same check at the commit: a file put there while the run ran.
    let mut set = OutputSet::create(&dir).unwrap();
    set.write("e.csv", b"e").unwrap();
    std::fs::write(dir.join("e.csv"), "put there meanwhile").unwrap();
    assert!(set.commit().is_err());
    assert_eq!(listing(&dir), ["b.csv", "c.csv", "e.csv", "notes.txt"]);
    assert_eq!(
        std::fs::read_to_string(dir.join("e.csv")).unwrap(),
        "put there meanwhile"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A file of an earlier run that something else replaced (here by a
/// directory) is no longer the program's: it is neither removed nor
/// renamed over.
#[test]
fn only_regular_files_are_removed_or_replaced() {
    let dir = scratch("kinds");
    commit(OutputSet::create(&dir).unwrap(), &["a.csv", "b.csv"]);
    std::fs::remove_file(dir.join("a.csv")).unwrap();
    std::fs::create_dir(dir.join("a.csv")).unwrap();
    std::fs::remove_file(dir.join("b.csv")).unwrap();
    std::os::unix::fs::symlink("/dev/null", dir.join("b.csv")).unwrap();
    commit(OutputSet::create(&dir).unwrap(), &["c.csv"]);
    assert_eq!(listing(&dir), ["a.csv", "b.csv", "c.csv"]);
    assert!(dir.join("a.csv").is_dir());
    let mut set = OutputSet::create(&dir).unwrap();
    let e = set.write("a.csv", b"x").unwrap_err().to_string();
    assert!(
        e.ends_with("is a directory: a run replaces only the regular files it wrote"),
        "{e}"
    );
    let e = set.write("b.csv", b"x").unwrap_err().to_string();
    assert!(e.contains("is a symbolic link"), "{e}");
    drop(set);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The parts of one group (the shards of a sweep) share a directory: each
/// replaces only its own earlier files; a part of another group, or a
/// whole run, replaces them all.
#[test]
fn the_parts_of_one_group_share_a_directory() {
    let dir = scratch("parts");
    commit(OutputSet::create(&dir).unwrap(), &["whole.csv"]);
    commit(
        OutputSet::create_part(&dir, "of2", "1").unwrap(),
        &["s1of2.csv"],
    );
    commit(
        OutputSet::create_part(&dir, "of2", "2").unwrap(),
        &["s2of2.csv"],
    );
    assert_eq!(listing(&dir), ["s1of2.csv", "s2of2.csv"]);
    commit(
        OutputSet::create_part(&dir, "of2", "1").unwrap(),
        &["s1of2.csv", "s1of2.json"],
    );
    commit(
        OutputSet::create_part(&dir, "of2", "1").unwrap(),
        &["s1of2.csv"],
    );
    assert_eq!(listing(&dir), ["s1of2.csv", "s2of2.csv"]);
    commit(
        OutputSet::create_part(&dir, "of3", "1").unwrap(),
        &["s1of3.csv"],
    );
    assert_eq!(listing(&dir), ["s1of3.csv"]);
    commit(OutputSet::create(&dir).unwrap(), &["whole.csv"]);
    assert_eq!(listing(&dir), ["whole.csv"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A manifest line that names a path outside the directory, or the
/// directory's own files, is ignored: nothing outside is removed.
#[test]
fn a_manifest_cannot_make_a_run_remove_anything_outside() {
    let dir = scratch("hostile");
    let outside = scratch("hostile-outside");
    std::fs::create_dir_all(&outside).unwrap();
    std::fs::write(outside.join("keep.txt"), "k").unwrap();
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join(MANIFEST),
        format!(
            "# written by hand\n{}\n../{}/keep.txt\n..\n.outputs-manifest\nold.csv\n",
            outside.join("keep.txt").display(),
            outside.file_name().unwrap().to_string_lossy()
        ),
    )
    .unwrap();
    std::fs::write(dir.join("old.csv"), "o").unwrap();
    commit(OutputSet::create(&dir).unwrap(), &["new.csv"]);
    assert_eq!(listing(&dir), ["new.csv"]);
    assert_eq!(
        std::fs::read_to_string(outside.join("keep.txt")).unwrap(),
        "k"
    );
    std::fs::remove_dir_all(&dir).unwrap();
    std::fs::remove_dir_all(&outside).unwrap();
}
