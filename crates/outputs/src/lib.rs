//! What the commands of the workspace write, knowing nothing of what they
//! compute: an output directory whose files appear together or not at all
//! and that holds one run's files ([`files`], [`manifest`]), a clean end on
//! SIGINT and SIGTERM ([`interrupt`]), numbers in their shortest form ([`number`]), SVG figures
//! over plotters ([`plot`]), and standard output that reports a full disk
//! and ends quietly on a closed pipe ([`stdout`]).

pub mod files;
pub mod interrupt;
mod lock;
pub mod manifest;
pub mod number;
pub mod plot;
pub mod stdout;

use std::path::PathBuf;

/// Errors of writing outputs; each names the file or the figure at fault.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// A file or directory could not be written.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// A figure that cannot be drawn (a layout that does not fit, a
    /// drawing error), with the reason.
    #[error("{0}")]
    Plot(String),
}

impl OutputError {
    /// An I/O error on `path`.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        OutputError::Io {
            path: path.into(),
            source,
        }
    }
}
