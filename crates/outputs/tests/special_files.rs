//! A one-file output never renames over anything but a regular file: a
//! character device or a pipe is written through, a symbolic link keeps
//! pointing where it did, anything else is refused by its path. The tests
//! make their devices in a temporary directory; the machine's /dev/null is
//! only written through, in a way that cannot replace it.

use outputs::files::{write_atomic, OutputSet};
use std::ffi::CString;
use std::io::Read;
use std::os::unix::ffi::OsStrExt;
use std::os::unix::fs::{FileTypeExt, MetadataExt};
use std::path::Path;

mod support;
use support::{listing, scratch};

/// What comes through the named pipe `fifo`, read by a thread of its own;
/// the receiver gives up after 20 s (when the pipe was replaced, nothing
/// ever comes).
fn read_in_background(fifo: &Path) -> std::sync::mpsc::Receiver<String> {
    let (send, receive) = std::sync::mpsc::channel();
    let fifo = fifo.to_path_buf();
    std::thread::spawn(move || {
        let mut s = String::new();
        if let Ok(mut f) = std::fs::File::open(fifo) {
            let _ = f.read_to_string(&mut s);
        }
        let _ = send.send(s);
    });
    receive
}

/// The text read by [`read_in_background`].
fn received(r: &std::sync::mpsc::Receiver<String>) -> String {
    r.recv_timeout(std::time::Duration::from_secs(20))
        .expect("nothing came through the pipe")
}

fn mknod(path: &Path, mode: libc::mode_t, dev: libc::dev_t) -> bool {
    let c = CString::new(path.as_os_str().as_bytes()).unwrap();
    // SAFETY: a NUL-terminated path; mknod only creates a node.
    unsafe { libc::mknod(c.as_ptr(), mode, dev) == 0 }
}

/// A named pipe is written through: the reader gets the bytes, the pipe
/// stays a pipe, and nothing else appears beside it.
#[test]
fn a_pipe_is_written_through() {
    let dir = scratch("fifo");
    let fifo = dir.join("pipe");
    assert!(mknod(&fifo, libc::S_IFIFO | 0o600, 0), "mkfifo");
    let reader = read_in_background(&fifo);
    write_atomic(&fifo, b"through the pipe\n").unwrap();
    assert_eq!(received(&reader), "through the pipe\n");
    assert!(std::fs::symlink_metadata(&fifo)
        .unwrap()
        .file_type()
        .is_fifo());
    assert_eq!(listing(&dir), ["pipe"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A character device is written through, never replaced: one made here
/// (the null device's numbers; needs root, else the test says so and
/// checks /dev/null alone), and /dev/null itself, whose node must be the
/// same after.
#[test]
fn a_character_device_is_written_through() {
    let dir = scratch("chr");
    let node = dir.join("null");
    let dev = libc::makedev(1, 3);
    if mknod(&node, libc::S_IFCHR | 0o666, dev) {
        write_atomic(&node, b"gone").unwrap();
        let m = std::fs::symlink_metadata(&node).unwrap();
        assert!(m.file_type().is_char_device());
        assert_eq!(m.rdev(), dev);
        assert_eq!(listing(&dir), ["null"]);
        // Through a symbolic link to it too.
        std::os::unix::fs::symlink(&node, dir.join("link")).unwrap();
        write_atomic(&dir.join("link"), b"gone").unwrap();
        assert!(std::fs::symlink_metadata(dir.join("link"))
            .unwrap()
            .file_type()
            .is_symlink());
        assert!(std::fs::symlink_metadata(&node)
            .unwrap()
            .file_type()
            .is_char_device());
    } else {
        eprintln!("mknod of a character device failed (not root?): checking /dev/null only");
    }
    let before = std::fs::symlink_metadata("/dev/null").unwrap();
    assert!(before.file_type().is_char_device());
    write_atomic(Path::new("/dev/null"), b"gone").unwrap();
    let after = std::fs::symlink_metadata("/dev/null").unwrap();
    assert!(after.file_type().is_char_device());
    assert_eq!((after.ino(), after.rdev()), (before.ino(), before.rdev()));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A device that refuses the bytes is an error, by the path given.
#[test]
fn a_full_device_is_an_error() {
    let dir = scratch("full");
    let node = dir.join("full");
    if !mknod(&node, libc::S_IFCHR | 0o666, libc::makedev(1, 7)) {
        eprintln!("mknod of a character device failed (not root?): skipped");
        return;
    }
    let e = write_atomic(&node, b"x").unwrap_err().to_string();
    assert!(e.starts_with(&format!("{}: ", node.display())), "{e}");
    assert!(std::fs::symlink_metadata(&node)
        .unwrap()
        .file_type()
        .is_char_device());
    assert_eq!(listing(&dir), ["full"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A directory and a socket are refused with what they are; a symbolic
/// link to a regular file stays a link and its target gets the bytes.
#[test]
fn other_files_are_refused_and_links_are_kept() {
    let dir = scratch("other");
    let sub = dir.join("sub");
    std::fs::create_dir(&sub).unwrap();
    let e = write_atomic(&sub, b"x").unwrap_err().to_string();
    assert_eq!(
        e,
        format!(
            "{}: is a directory: only a regular file, a character device or a pipe can be written",
            sub.display()
        )
    );
    let sock = dir.join("sock");
    let _listener = std::os::unix::net::UnixListener::bind(&sock).unwrap();
    let e = write_atomic(&sock, b"x").unwrap_err().to_string();
    assert!(e.contains("is a socket"), "{e}");
    assert!(std::fs::symlink_metadata(&sock)
        .unwrap()
        .file_type()
        .is_socket());
    std::fs::write(sub.join("target.toml"), "old").unwrap();
    let link = dir.join("link.toml");
    std::os::unix::fs::symlink(sub.join("target.toml"), &link).unwrap();
    write_atomic(&link, b"new").unwrap();
    let dangling = dir.join("dangling.toml");
    std::os::unix::fs::symlink(dir.join("nothing"), &dangling).unwrap();
    let e = write_atomic(&dangling, b"x").unwrap_err().to_string();
    assert!(e.contains("is a symbolic link to nothing"), "{e}");
    assert!(std::fs::symlink_metadata(&dangling)
        .unwrap()
        .file_type()
        .is_symlink());
    assert!(std::fs::symlink_metadata(&link)
        .unwrap()
        .file_type()
        .is_symlink());
    assert_eq!(
        std::fs::read_to_string(sub.join("target.toml")).unwrap(),
        "new"
    );
    assert_eq!(listing(&dir), ["dangling.toml", "link.toml", "sock", "sub"]);
    assert_eq!(listing(&sub), ["target.toml"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// In an output directory, a name of the run that is a pipe is refused.
#[test]
fn a_set_does_not_rename_over_a_pipe() {
    let dir = scratch("setfifo");
    assert!(mknod(&dir.join("a.csv"), libc::S_IFIFO | 0o600, 0));
    let mut set = OutputSet::create(&dir).unwrap();
    let e = set.write("a.csv", b"x").unwrap_err().to_string();
    assert!(e.contains("is a named pipe"), "{e}");
    drop(set);
    assert_eq!(listing(&dir), ["a.csv"]);
    std::fs::remove_dir_all(&dir).unwrap();
}
