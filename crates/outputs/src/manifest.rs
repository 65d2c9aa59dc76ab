//! The manifest of an output directory, `.outputs-manifest`: the files the
//! program wrote there, so that a later run can remove those it does not
//! write again, and can tell them from files it did not write (which it
//! never removes or replaces).
//!
//! Text, one file a line after a `#` comment: its name, and for a file of
//! one part of a shared directory (a shard of a sweep) a tab, the group of
//! the parts and a tab and the part (`sweep_shard1of4.csv<TAB>of4<TAB>sweep_shard1of4`).

use crate::OutputError;
use std::io::Write;
use std::path::Path;

/// The manifest's name in the output directory.
pub const MANIFEST: &str = ".outputs-manifest";

const HEADER: &str =
    "# files written here by the program; a later run removes those it does not write again\n";

/// Whose file an entry is: a whole run's (`None`) or one part of a group of
/// runs that share the directory.
pub(crate) type Owner = Option<(String, String)>;

/// One file of the manifest.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Entry {
    pub name: String,
    pub owner: Owner,
}

/// A plain file name of an output set: not empty, not `.` or `..`, no
/// path separator or control character, not one of this crate's own names.
pub(crate) fn plain_name(name: &str) -> bool {
    !name.is_empty()
        && name != "."
        && name != ".."
        && !name.contains(['/', '\\'])
        && !name.chars().any(char::is_control)
        && !name.starts_with(".outputs-")
}

/// The entries of `dir`'s manifest (none without one). A line that does not
/// name a plain file is skipped: it can never make a run remove something
/// outside the directory or one of this crate's own files.
pub(crate) fn read(dir: &Path) -> Result<Vec<Entry>, OutputError> {
    let path = dir.join(MANIFEST);
    let text = match std::fs::read(&path) {
        Ok(bytes) => String::from_utf8_lossy(&bytes).into_owned(),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(OutputError::io(path, e)),
    };
    Ok(text
        .lines()
        .filter(|l| !l.starts_with('#'))
        .filter_map(|l| {
            let mut fields = l.split('\t');
            let name = fields.next()?.to_string();
            let owner = match (fields.next(), fields.next()) {
                (Some(g), Some(p)) => Some((g.to_string(), p.to_string())),
                _ => None,
            };
            plain_name(&name).then_some(Entry { name, owner })
        })
        .collect())
}

/// Writes `entries` as `dir`'s manifest: into `tmp` (a directory of the same
/// file system) and renamed into place, so it is always whole.
pub(crate) fn write(dir: &Path, tmp: &Path, entries: &[Entry]) -> Result<(), OutputError> {
    let mut text = String::from(HEADER);
    for e in entries {
        text.push_str(&e.name);
        if let Some((group, part)) = &e.owner {
            text.push_str(&format!("\t{group}\t{part}"));
        }
        text.push('\n');
    }
    let staged = tmp.join(MANIFEST);
    let final_path = dir.join(MANIFEST);
    let io = |e| OutputError::io(&final_path, e);
    let mut f = std::fs::File::create(&staged).map_err(io)?;
    f.write_all(text.as_bytes()).map_err(io)?;
    f.sync_all().map_err(io)?;
    std::fs::rename(&staged, &final_path).map_err(io)
}
