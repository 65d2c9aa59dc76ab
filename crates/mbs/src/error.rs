//! The crate's error type: every variant says where the fault is (a line
//! and column of the file, a field path, an element's name, a path on disk).

use thiserror::Error;

/// Errors of reading, checking, running and writing a model file.
#[derive(Debug, Error)]
pub enum MbsError {
    /// The text is not valid TOML or JSON, or does not fit the schema.
    #[error("line {line}, column {column}: {}{message}", path_prefix(.path))]
    Parse {
        /// 1-based line.
        line: usize,
        /// 1-based column (characters).
        column: usize,
        /// The field path where it was found (empty at the top).
        path: String,
        /// What is wrong.
        message: String,
    },
    /// A value that parses but cannot be right, at a field path.
    #[error("{path}: {message}")]
    Invalid {
        /// The field path, e.g. `joints[3].marker_i`.
        path: String,
        /// What is wrong.
        message: String,
    },
    /// An analysis failed.
    #[error("analyses[{index}] ('{name}'): {source}{hint}")]
    Analysis {
        /// Its position in `analyses`.
        index: usize,
        /// Its name.
        name: String,
        /// The solver's error, which names the element.
        source: Box<multibody::MultibodyError>,
        /// What to change in the file, if the error says (else empty).
        hint: &'static str,
    },
    /// `mbs check` could not assemble the mechanism.
    #[error("the mechanism does not assemble at t = {time} s{what}: {source}")]
    Check {
        /// The time of the assembly [s].
        time: f64,
        /// " without its drivers" when the joints alone were assembled.
        what: &'static str,
        /// The solver's error, which names the equations.
        source: Box<multibody::MultibodyError>,
    },
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file or directory.
        path: String,
        /// The cause.
        source: std::io::Error,
    },
    /// The file's name says neither TOML nor JSON.
    #[error("{path}: unknown format (the name must end in .toml or .json)")]
    UnknownFormat {
        /// The file.
        path: String,
    },
    /// Writing a file's text or a plot failed.
    #[error("{what}: {message}")]
    Output {
        /// What was being written.
        what: String,
        /// The cause.
        message: String,
    },
}

impl From<outputs::OutputError> for MbsError {
    fn from(e: outputs::OutputError) -> Self {
        match e {
            outputs::OutputError::Io { path, source } => MbsError::Io {
                path: path.display().to_string(),
                source,
            },
            outputs::OutputError::Plot(message) => MbsError::Output {
                what: "a plot".into(),
                message,
            },
        }
    }
}

fn path_prefix(path: &str) -> String {
    if path.is_empty() || path == "." {
        String::new()
    } else {
        format!("{path}: ")
    }
}

/// An [`MbsError::Invalid`] at `path`.
pub(crate) fn invalid(path: impl Into<String>, message: impl Into<String>) -> MbsError {
    MbsError::Invalid {
        path: path.into(),
        message: message.into(),
    }
}

/// An [`MbsError::Analysis`], with the file's way out of redundant constraints.
pub(crate) fn analysis_error(
    index: usize,
    name: &str,
    source: multibody::MultibodyError,
) -> MbsError {
    let hint = match source {
        multibody::MultibodyError::RedundantConstraints { .. } => {
            " (in the file: redundancy = \"drop_dependent_rows\" in this analysis)"
        }
        _ => "",
    };
    MbsError::Analysis {
        index,
        name: name.to_string(),
        source: Box::new(source),
        hint,
    }
}

/// Result alias of this crate.
pub type Result<T> = std::result::Result<T, MbsError>;
