//! The output directory of the outputs crate: a run's files appear together
//! at its commit or not at all.

use outputs::files::{write_atomic, OutputSet};
use std::io::Write;

mod support;
use support::{fresh as scratch, listing};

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
    assert_eq!(listing(&dir), [".outputs-manifest", "a.csv", "b.json"]);
    let mut failed = OutputSet::create(&dir).unwrap();
    failed.write("a.csv", b"2\n").unwrap();
    drop(failed);
    assert_eq!(listing(&dir), [".outputs-manifest", "a.csv", "b.json"]);
    assert_eq!(std::fs::read(dir.join("a.csv")).unwrap(), b"1\n");
    write_atomic(&dir.join("c.txt"), b"c").unwrap();
    assert_eq!(
        listing(&dir),
        [".outputs-manifest", "a.csv", "b.json", "c.txt"]
    );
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

/// A run that names one file twice is refused at the second name, by its
/// path; the set goes on and commits the first file only, and a failed
/// set after the first byte of a file leaves the directory as it was.
#[test]
fn a_name_is_written_once_per_run() {
    let dir = scratch("twice");
    let mut set = OutputSet::create(&dir).unwrap();
    set.write("angle.svg", b"first").unwrap();
    let e = set.write("angle.svg", b"second").unwrap_err();
    assert_eq!(
        e.to_string(),
        format!(
            "{}: written twice by one run: each file of a run needs a name of its own",
            dir.join("angle.svg").display()
        )
    );
    assert!(set.file("angle.svg").is_err());
    set.commit().unwrap();
    assert_eq!(std::fs::read(dir.join("angle.svg")).unwrap(), b"first");
    let before = listing(&dir);
    let mut failed = OutputSet::create(&dir).unwrap();
    let mut f = failed.file("table.csv").unwrap();
    f.write_all(b"a,b\n1,2\n").unwrap();
    assert!(failed.write("table.csv", b"again").is_err());
    drop(f);
    drop(failed);
    assert_eq!(listing(&dir), before);
    assert_eq!(std::fs::read(dir.join("angle.svg")).unwrap(), b"first");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Names that are not plain file names are refused: they would land
/// outside the directory or clash with the directory's own files.
#[test]
fn a_name_must_be_a_plain_file_name() {
    let dir = scratch("names");
    let mut set = OutputSet::create(&dir).unwrap();
    for bad in [
        "",
        ".",
        "..",
        "a/b.csv",
        "../up.csv",
        "tab\tname",
        "line\nname",
        ".outputs-manifest",
    ] {
        let e = set.write(bad, b"x").unwrap_err().to_string();
        assert!(e.contains("not a plain file name"), "{bad:?}: {e}");
    }
    drop(set);
    assert!(listing(&dir).is_empty());
    std::fs::remove_dir_all(&dir).unwrap();
}
